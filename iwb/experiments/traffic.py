"""The driving suite on real SUMO traffic (``make traffic``): phantom braking and contacts per
hour of driving, IWB against baselines, each simulation with its unassisted twin.

Two networks: the project's ``intersection`` with ordinary SUMO walkers (12 flows, one walker
per flow every 2 s) and egos on all 12 movements (straight 40, left 25, right 15 km/h), and SUMO's
own Braunschweig research intersection (``tools/game/fokr_bs_demo.sumocfg`` from the installed
SUMO package: real-data demand 15:00-16:00, signal plans, walkers), where passenger cars of the
demand become egos as they depart. Every ego has the pedestrian-blind driver (SUMO's driver
towards vehicles and signals, blind to persons; docs/sumo.md section 1.2), so the unassisted
twin (controller ``none``, same SUMO seed) shows the contacts a system must prevent.

Per controller: activations (brake onsets), warranted ones (the unassisted twin's same ego
comes within :data:`WARRANTED_M` of the triggering pedestrian), unwarranted activations per
hour of driving, contacts while moving and their impact speeds, and the time lost against the
twin. Writes ``results/traffic/egos.csv`` (one row per ego and controller), ``summary.csv``,
``SUMMARY.md`` and ``traffic.png``.
"""

from __future__ import annotations

import concurrent.futures as cf
import gzip
import math
import multiprocessing
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from iwb.core.params import STANDSTILL_MPS, load_profile
from iwb.core.units import kmh_to_mps, mps_to_kmh
from iwb.paths import project_dir
from iwb.sumo import nets
from iwb.sumo.backend import Simulation, SumoRun, sumo_home
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.plugin import IWBPlugin

OUT_DIR = project_dir("results") / "traffic"
CONTROLLERS = ("none", "iwb", "iwb_route", "ttc1.5", "rss")
"""Compared on exactly the same simulations (``none`` is the twin)."""
WARRANTED_M = 0.5
"""An activation is warranted when the unassisted twin comes this close [m] to its trigger."""
MOVEMENTS = {"straight": 40.0, "left": 25.0, "right": 15.0}
"""Ego speed [km/h] by movement on the intersection."""
EXITS = {  # arm -> (straight, left, right) exit edges
    "W": ("CE", "CN", "CS"),
    "E": ("CW", "CS", "CN"),
    "N": ("CS", "CE", "CW"),
    "S": ("CN", "CW", "CE"),
}
WALKER_PERIOD_S = 4.0
"""One walker per flow every 4 s (3 walkers/s over 12 flows; with 2 s the intersection holds
over 1,000 walkers after 200 s and SUMO plus 12 observers run at 0.4x real time)."""
EGO_GAP_S = 8.0
"""Departure gap [s] between the intersection's egos."""
SENSE_RANGE_M = 80.0
"""Persons observed per ego [m]: at <= 40 km/h the sound Information region and a 4 m/s
pedestrian's reach stay well inside it, and every observed person costs Python work."""
BS_CONFIG = Path("tools") / "game" / "fokr_bs_demo.sumocfg"
BS_BEGIN_S = 54000.0
BS_FIRST_EGO_S = 54150.0
"""The first walker appears at 54139 s; egos are the passenger cars departing from here on."""


@dataclass(frozen=True, slots=True)
class TrafficRun:
    """One simulation of the suite: a network, a SUMO seed, a controller for every ego, the
    pedestrian model (``striping`` or ``jupedsim``) and the egos' share (a count)."""

    network: str
    seed: int
    controller: str
    ped_model: str
    egos: int
    t_end_s: float | None = None
    """Simulation end [s] (None: when the last ego has left, or a network's time limit)."""


def _intersection_routes(path: Path, first_s: float, gap_s: float) -> tuple[Path, list[str]]:
    """Ego vehicles on all 12 movements, one every ``gap_s`` from ``first_s``."""
    root = ET.Element("routes")
    g = load_profile("sumo_ego").geometry
    for move, kmh in MOVEMENTS.items():
        ET.SubElement(
            root,
            "vType",
            id=f"ego_{move}",
            vClass="passenger",
            length=repr(g.front_m + g.rear_m),
            width=repr(2.0 * g.half_width_m),
            maxSpeed=repr(kmh_to_mps(kmh)),
            speedFactor="1",
            speedDev="0",
            sigma="0",
        )
    ids = []
    t = first_s
    for arm, exits in EXITS.items():
        for (move, kmh), exit_edge in zip(MOVEMENTS.items(), exits, strict=True):
            vid = f"ego_{arm}_{move}"
            veh = ET.SubElement(
                root,
                "vehicle",
                id=vid,
                type=f"ego_{move}",
                depart=repr(t),
                departPos="20",
                departSpeed=repr(kmh_to_mps(kmh)),
                departLane="2" if move == "left" else "1",
            )
            ET.SubElement(veh, "route", edges=f"{arm}C {exit_edge}")
            ids.append(vid)
            t += gap_s
    ET.indent(root)
    path.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return path, ids


def braunschweig_config() -> Path:
    """The Braunschweig scenario of the installed SUMO package."""
    path = Path(sumo_home()) / BS_CONFIG
    if not path.exists():
        raise FileNotFoundError(f"SUMO's Braunschweig scenario is missing: {path}")
    return path


def _bs_egos(cfg: Path, n: int) -> list[str]:
    """The first ``n`` passenger cars departing at or after :data:`BS_FIRST_EGO_S`."""
    trips = cfg.parent / "fokr_bs_demo" / "15_16_veh.trips.xml.gz"
    with gzip.open(trips) as fh:
        root = ET.parse(fh).getroot()
    cars = [
        (float(t.get("depart", "0")), t.get("id", ""))
        for t in root.iter("trip")
        if t.get("type") == "veh_car" and float(t.get("depart", "0")) >= BS_FIRST_EGO_S
    ]
    return [vid for _, vid in sorted(cars)[:n]]


def run_simulation(tr: TrafficRun) -> list[dict[str, Any]]:
    """One simulation with every ego equipped; one row per ego (see :func:`_ego_row`)."""
    extra: list[str] = []
    if tr.ped_model == "jupedsim":
        extra += ["--pedestrian.model", "jupedsim"]
    with tempfile.TemporaryDirectory(prefix="iwb-traffic-") as tmp:
        if tr.network == "intersection":
            walkers = write_intersection_walkers(
                Path(tmp) / "walkers.rou.xml", WALKER_PERIOD_S, 0.0, 400.0
            )
            egos_file, egos = _intersection_routes(Path(tmp) / "egos.rou.xml", 20.0, EGO_GAP_S)
            egos = egos[: tr.egos]
            run = SumoRun(
                net=nets.net_path("intersection"),
                routes=(walkers, egos_file),
                seed=tr.seed,
                extra_options=tuple(extra),
            )
            t_end = 20.0 + EGO_GAP_S * 12 + 90.0
        else:
            cfg = braunschweig_config()
            egos = _bs_egos(cfg, tr.egos)
            run = SumoRun(sumocfg=cfg, seed=tr.seed, extra_options=tuple(extra))
            t_end = BS_FIRST_EGO_S + 600.0
        if tr.t_end_s is not None:
            t_end = tr.t_end_s
        with Simulation(run) as sim:
            plugin = IWBPlugin(
                sim.api,
                None,
                log_pedestrians=False,
                colour=False,
                wait_s=1e9,
                driver="pedestrian_blind",
                per_pedestrian=True,
                sense_range_m=SENSE_RANGE_M,
                adaptive_range=True,
            )
            for vid in egos:
                plugin.equip(vid, controller=tr.controller)
            plugin.begin()
            sim.add_step_listener(plugin)
            while not plugin.finished and sim.time_s < t_end:
                sim.step()
    return [_ego_row(tr, vid, plugin) for vid in egos]


def _ego_row(tr: TrafficRun, vid: str, plugin: IWBPlugin) -> dict[str, Any]:
    v = plugin.vehicles[vid]
    o = v.outcome
    t = v.log.column("t_s")
    moving = [(tc, pid, sp) for tc, pid, sp in o.contacts if sp > STANDSTILL_MPS]
    return {
        "network": tr.network,
        "ped_model": tr.ped_model,
        "seed": tr.seed,
        "controller": tr.controller,
        "ego": vid,
        "drive_s": round(float(t[-1] - t[0]), 2) if t.size else 0.0,
        "end_reason": o.end_reason or "end time",
        "activations": len(o.activations),
        "triggers": " ".join(a.trigger_id or "?" for a in o.activations),
        "contacts_moving": len(moving),
        "impact_speeds_kmh": " ".join(f"{mps_to_kmh(sp):.1f}" for _, _, sp in moving),
        "contact_peds": " ".join(pid for _, pid, _ in moving),
        "near_peds": " ".join(
            sorted(p for p, d in o.min_distance_by_ped_m.items() if d <= WARRANTED_M)
        ),
    }


def suite(full: bool = False) -> list[TrafficRun]:
    """The simulations: default (about 0.25 h of ego driving per network) or ``full`` (at
    least an hour per network)."""
    seeds = range(1, 9) if full else range(1, 3)
    bs_egos = 60 if full else 20
    sims = [TrafficRun("intersection", s, c, "striping", 12) for s in seeds for c in CONTROLLERS]
    sims += [TrafficRun("braunschweig", 1, c, "striping", bs_egos) for c in CONTROLLERS]
    sims += [TrafficRun("braunschweig", 1, c, "jupedsim", bs_egos // 2) for c in CONTROLLERS]
    return sims


def _context() -> multiprocessing.context.BaseContext:
    return multiprocessing.get_context("forkserver")


def run_traffic(out_dir: Path = OUT_DIR, *, full: bool = False, workers: int = 2) -> pd.DataFrame:
    """Run the suite and write the tables, the summary and the plot; returns the summary."""
    out_dir.mkdir(parents=True, exist_ok=True)
    sims = suite(full)
    rows: list[dict[str, Any]] = []
    with cf.ProcessPoolExecutor(max_workers=max(1, workers), mp_context=_context()) as ex:
        for res in ex.map(run_simulation, sims):
            rows += res
    egos = pd.DataFrame(rows).sort_values(["network", "ped_model", "seed", "controller", "ego"])
    egos = _warranted(egos)
    egos.to_csv(out_dir / "egos.csv", index=False, lineterminator="\n")
    summary = summarise(egos)
    summary.to_csv(out_dir / "summary.csv", index=False, lineterminator="\n")
    (out_dir / "SUMMARY.md").write_text(summary_markdown(summary))
    from iwb.experiments import plots

    plots.traffic_plot(out_dir / "summary.csv", out_dir / "traffic.png")
    return summary


def _warranted(egos: pd.DataFrame) -> pd.DataFrame:
    """Each ego's warranted activations: triggers its unassisted twin came near."""
    key = ["network", "ped_model", "seed", "ego"]
    twin = egos[egos.controller == "none"].set_index(key)
    warranted, lost = [], []
    for _, r in egos.iterrows():
        k = tuple(r[c] for c in key)
        t = twin.loc[k] if k in twin.index else None
        near = set(str(t["near_peds"]).split()) if t is not None else set()
        triggers = str(r["triggers"]).split() if r["activations"] else []
        warranted.append(sum(p in near for p in triggers))
        ok = t is not None and r["end_reason"] == t["end_reason"] == "ego left the simulation"
        lost.append(
            round(float(r["drive_s"] - t["drive_s"]), 2) if t is not None and ok else math.nan
        )
    return egos.assign(warranted=warranted, time_lost_s=lost)


def summarise(egos: pd.DataFrame) -> pd.DataFrame:
    """One row per (network, pedestrian model, controller)."""
    rows = []
    for (net, model, ctrl), g in egos.groupby(["network", "ped_model", "controller"], sort=True):
        hours = float(g.drive_s.sum()) / 3600.0
        unwarranted = int((g.activations - g.warranted).sum())
        speeds = [float(x) for s in g.impact_speeds_kmh.dropna() for x in str(s).split()]
        rows.append(
            {
                "network": net,
                "ped_model": model,
                "controller": ctrl,
                "egos": len(g),
                "hours": round(hours, 3),
                "activations": int(g.activations.sum()),
                "warranted": int(g.warranted.sum()),
                "unwarranted": unwarranted,
                "unwarranted_per_h": round(unwarranted / hours, 1) if hours else math.nan,
                "contacts_moving": int(g.contacts_moving.sum()),
                "mean_impact_kmh": round(sum(speeds) / len(speeds), 1) if speeds else 0.0,
                "time_lost_s_per_h": round(float(g.time_lost_s.sum()) / hours, 1)
                if hours
                else math.nan,
            }
        )
    return pd.DataFrame(rows)


def summary_markdown(summary: pd.DataFrame) -> str:
    cols: Sequence[str] = list(summary.columns)
    lines = [
        "# Real SUMO traffic: activations and contacts per hour of driving",
        "",
        "| " + " | ".join(cols) + " |",
        "|" + "---|" * len(cols),
    ]
    for _, r in summary.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in cols) + " |")
    lines += [
        "",
        f"Warranted: the unassisted twin's same ego came within {WARRANTED_M} m of the "
        "triggering pedestrian. Contacts while moving: ego speed above standstill.",
        "",
    ]
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwb.experiments.traffic [--full] [--workers N] [--out DIR]``."""
    import argparse

    parser = argparse.ArgumentParser(prog="iwb-traffic", description=__doc__)
    parser.add_argument("--full", action="store_true", help="an hour of driving per network")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=OUT_DIR)
    args = parser.parse_args(argv)
    print(summary_markdown(run_traffic(args.out, full=args.full, workers=args.workers)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
