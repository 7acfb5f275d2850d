"""Pedestrian state estimation error on ordinary SUMO walkers (docs/sumo.md section 2.2).

Runs SUMO at 0.01 s with real (striping-model) walkers, feeds every walker's position and SUMO's
own speed and angle to the old :class:`PedestrianTracker` (backward difference, kept here as
the baseline) and the :class:`~iwb.core.perception.WalkerTracker`, and compares both with the
truth: the walker's displacement over a centred 0.5 s window (speed, heading). Heading errors
count only where the truth speed is above 0.2 m/s. Prints one table; writes nothing.

    python -m iwb.experiments.estimator_error            # intersection, 60 s
    python -m iwb.experiments.estimator_error --bs       # + Braunschweig (several minutes)
"""

from __future__ import annotations

import argparse
import gzip
import math
import shutil
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Hashable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from iwb.core.params import IWBConfig
from iwb.core.perception import MOVED_EPS_M, WalkerTracker
from iwb.core.state import FloatArray
from iwb.sumo import nets
from iwb.sumo.adapter import VAR_POSITION, yaw_from_sumo
from iwb.sumo.backend import Simulation, SumoRun, sumo_home
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.pipeline import Observe

STEP_S = 0.01
WINDOW_STEPS = 25
"""Half the truth window in steps (0.25 s each side: 0.5 s centred)."""
MOVING_MPS = 0.2
"""Truth speed [m/s] above which heading errors count."""


class PedestrianTracker:
    """The old estimator, this experiment's baseline (and the scalar reference of
    tests/test_walker_estimator.py): pedestrian states [x m, y m, phi rad, vp m/s] from positions
    seen at successive steps, by the backward difference alone (docs/sumo.md section 2.2).

    ``update(t, positions, first_sight)`` takes this step's positions by id and returns the ids
    and the (N, 4) state array. Velocity is the backward difference over the time since the
    pedestrian was last seen; a standing pedestrian keeps its last direction. ``first_sight``
    gives (phi, vp) for pedestrians not seen before (the truth, or nothing for a sensor that
    sees only positions)."""

    def __init__(self) -> None:
        self._seen: dict[Hashable, tuple[float, float, float, float]] = {}  # t, x, y, phi

    def knows(self, pid: Hashable) -> bool:
        return pid in self._seen

    def update(
        self,
        t_s: float,
        positions: Mapping[str, tuple[float, float]],
        first_sight: Mapping[str, tuple[float, float]],
    ) -> tuple[list[str], FloatArray]:
        ids = sorted(positions)
        out = np.empty((len(ids), 4))
        seen = self._seen
        for i, pid in enumerate(ids):
            x, y = positions[pid]
            prev = seen.get(pid)
            if prev is None or t_s <= prev[0]:
                phi, vp = first_sight.get(pid, (0.0, 0.0))
            else:
                dt = t_s - prev[0]
                dx, dy = x - prev[1], y - prev[2]
                dist = math.hypot(dx, dy)
                vp = dist / dt
                phi = math.atan2(dy, dx) if dist > MOVED_EPS_M else prev[3]
            seen[pid] = (t_s, x, y, phi)
            out[i] = (x, y, phi, vp)
        for gone in [p for p in seen if p not in positions]:
            del seen[gone]
        return ids, out


@dataclass
class Samples:
    """One row per walker and step: ids, step index, position and both trackers' states."""

    pid: FloatArray
    step: FloatArray
    xy: FloatArray
    old: FloatArray  # (N, 2) phi rad, vp m/s
    new: FloatArray


def record(run: SumoRun, t_begin_s: float | None, duration_s: float, vp_max_mps: float) -> Samples:
    """Step ``run`` for ``duration_s`` after ``t_begin_s`` (None: from the start) and track
    every walker with both trackers."""
    old, new = PedestrianTracker(), WalkerTracker(vp_max_mps)
    vars_ = [VAR_POSITION, Observe.VAR_SPEED, Observe.VAR_ANGLE]
    pids: dict[str, int] = {}
    rows: list[tuple[float, float, float, float, float, float, float, float]] = []
    with Simulation(run) as sim:
        api = sim.api
        t0 = sim.time_s if t_begin_s is None else t_begin_s
        k = 0
        while sim.time_s < t0 + duration_s - 1e-9:
            sim.step()
            t = sim.time_s
            for p in api.simulation.getDepartedPersonIDList():
                api.person.subscribe(p, vars_)
            if t < t0:
                continue
            res = api.person.getAllSubscriptionResults()
            pos = {str(p): (r[VAR_POSITION][0], r[VAR_POSITION][1]) for p, r in res.items()}
            kin = {
                str(p): (yaw_from_sumo(r[Observe.VAR_ANGLE]), float(r[Observe.VAR_SPEED]))
                for p, r in res.items()
            }
            first = {p: kin[p] for p in pos if not old.knows(p)}
            ids_o, st_o = old.update(t, pos, first)
            ids_n, st_n = new.update(t, pos, first, kin)
            assert ids_o == ids_n
            for i, p in enumerate(ids_o):
                j = pids.setdefault(p, len(pids))
                x, y = pos[p]
                rows.append((j, k, x, y, st_o[i, 2], st_o[i, 3], st_n[i, 2], st_n[i, 3]))
            k += 1
    a = np.array(rows, dtype=np.float64).reshape(-1, 8)
    return Samples(a[:, 0], a[:, 1], a[:, 2:4], a[:, 4:6], a[:, 6:8])


def _wrap(a: FloatArray) -> FloatArray:
    return np.asarray((a + math.pi) % (2 * math.pi) - math.pi, dtype=np.float64)


def errors(s: Samples, vp_max_mps: float) -> list[tuple[str, list[float]]]:
    """Per tracker: speed error p50/p95/p99/max [m/s], heading error p50/p95/p99/max [deg],
    the max speed it reports [m/s] and its states above ``vp_max_mps``."""
    order = np.lexsort((s.step, s.pid))
    pid, step, xy = s.pid[order], s.step[order], s.xy[order]
    n, w = len(pid), WINDOW_STEPS
    ok = np.zeros(n, dtype=np.bool_)
    d = np.zeros((n, 2))
    if n > 2 * w:
        same = pid[2 * w :] == pid[: n - 2 * w]
        ok[w : n - w] = same & (step[2 * w :] - step[: n - 2 * w] == 2 * w)
        d[w : n - w] = xy[2 * w :] - xy[: n - 2 * w]
    v_true = np.hypot(d[:, 0], d[:, 1]) / (2 * w * STEP_S)
    h_true = np.arctan2(d[:, 1], d[:, 0])
    moving = ok & (v_true > MOVING_MPS)
    out = []
    for name, est in (("backward difference", s.old[order]), ("WalkerTracker", s.new[order])):
        ev = np.abs(est[ok, 1] - v_true[ok])
        eh = np.degrees(np.abs(_wrap(est[moving, 0] - h_true[moving])))
        row = [*np.percentile(ev, [50, 95, 99, 100]), *np.percentile(eh, [50, 95, 99, 100])]
        row += [float(est[:, 1].max()), float(np.sum(est[:, 1] > vp_max_mps))]
        out.append((name, [float(v) for v in row]))
    return out


def _print(title: str, s: Samples, vp_max_mps: float) -> None:
    print(f"\n{title}: {len(s.pid)} walker-steps, {len(set(s.pid.tolist()))} walkers")
    print(
        f"{'tracker':20s} {'speed err m/s: p50':>18s} {'p95':>6s} {'p99':>6s} {'max':>7s}"
        f" {'heading err deg: p50':>20s} {'p95':>6s} {'p99':>6s} {'max':>6s}"
        f" {'max vp m/s':>10s} {'> vp_max':>8s}"
    )
    for name, r in errors(s, vp_max_mps):
        print(
            f"{name:20s} {r[0]:18.3f} {r[1]:6.3f} {r[2]:6.3f} {r[3]:7.2f} {r[4]:20.2f}"
            f" {r[5]:6.2f} {r[6]:6.2f} {r[7]:6.1f} {r[8]:10.2f} {int(r[9]):8d}"
        )


def plain_config(cfg: Path, tmp: Path) -> Path:
    """A copy of the sumocfg ``cfg`` in ``tmp`` whose gzipped inputs are unpacked there
    (the project's XML check reads plain files only); paths made absolute."""
    root = ET.parse(cfg).getroot()
    for tag in ("net-file", "route-files", "additional-files"):
        el = root.find(f"input/{tag}")
        if el is None:
            continue
        files = []
        for name in el.get("value", "").split(","):
            src = (cfg.parent / name).resolve()
            if src.suffix == ".gz":
                dst = tmp / src.stem
                with gzip.open(src, "rb") as fin, dst.open("wb") as fout:
                    shutil.copyfileobj(fin, fout)
                src = dst
            files.append(str(src))
        el.set("value", ",".join(files))
    for gui in root.findall("gui_only"):
        root.remove(gui)
    out = tmp / cfg.name
    ET.ElementTree(root).write(out)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--duration", type=float, default=60.0, help="s of walkers measured")
    ap.add_argument("--bs", action="store_true", help="also the Braunschweig scenario")
    ap.add_argument("--bs-duration", type=float, default=300.0, help="s measured in Braunschweig")
    args = ap.parse_args(argv)
    vp_max = IWBConfig().vp_max_mps
    nets.build_all()
    with tempfile.TemporaryDirectory() as tmp:
        walkers = write_intersection_walkers(Path(tmp) / "w.rou.xml", period_s=2.0)
        run = SumoRun(net=nets.net_path("intersection"), routes=[walkers])
        s = record(run, 20.0, args.duration, vp_max)  # 20 s: walkers spread (iwb.bench)
    _print(f"intersection, walkers every 2 s per flow, {args.duration:g} s", s, vp_max)
    if args.bs:
        cfg = Path(sumo_home()) / "tools" / "game" / "fokr_bs_demo.sumocfg"
        with tempfile.TemporaryDirectory() as tmp:
            run = SumoRun(sumocfg=plain_config(cfg, Path(tmp)))
            s = record(run, 54150.0, args.bs_duration, vp_max)  # first walker at 54139 s
        _print(f"Braunschweig fokr_bs_demo at 0.01 s, {args.bs_duration:g} s", s, vp_max)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
