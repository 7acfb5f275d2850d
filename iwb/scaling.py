"""``make bench`` part "scaling": the plug-in's cost per SUMO step beside bare SUMO.

Every row is one pair of simulations of the same scene, one bare (no plug-in) and one with
IWB, run at the same time, one per core, from a common start (a barrier after the warm-up),
each timing its own CPU (``time.process_time``) over the same simulated window: the ratio of
the two is measured side by side, so a machine that slows down for everyone (a shared host)
slows both. Each row also records the machine (CPU model, cores) and its 1-minute load before
the pair started.

Scenes:

- ``pedestrians``: one car (IWB, attentive driver) driving at 5 m/s on the straight net with
  N walkers (10-800) on the sidewalks within reach of its 150 m range; the row gives the
  median number in range.
- ``vehicles``: M cars (1-50, all equipped: a fleet) on the straight net with 100 walkers.
- ``one car``: one equipped car on SUMO's Braunschweig scenario (15:02:30-15:03) and on the
  busy intersection (turning left through its walkers).
- ``fleet``: the fleet study's demand, the intersection with every car equipped
  (0:01:40-0:02:10) and Braunschweig with 25 % (15:02:30-15:03:30), SSM off.
- ``floor``: the four network scenes' floor, what any plug-in that sees every walker pays
  before it computes anything: the person field's lasting subscription and one read of all
  persons per step (:class:`iwb.sumo.pipeline.PersonField`), no vehicle equipped; a fleet
  scene's floor also has the fleet study's pedestrian-blind drivers (the same cars as in its
  IWB run, :class:`_BlindDrivers`). A target below a scene's floor cannot be met by the
  plug-in's own code.

The bare side is always SUMO alone (no plug-in, no blind drivers). The IWB side's traffic
differs from it (its cars brake and wait, the fleet's blind drivers do not wait for walkers),
so no bare run isolates the plug-in's own cost exactly; the floor row bounds what the
plug-in's code can save.

Writes ``results/bench/scaling.csv``. Not a test: figures vary by machine.
"""

from __future__ import annotations

import logging
import math
import multiprocessing as mp
import os
import platform
import statistics
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from traci.step import StepListener

from iwb.core.record import STEP_COLUMNS
from iwb.sumo import nets
from iwb.sumo.backend import Simulation, SumoRun
from iwb.tables import Table, schema

PEDESTRIANS = (10, 25, 50, 100, 200, 400, 800)
"""Walkers within range of the one car (the ``pedestrians`` rows)."""
VEHICLES = (1, 5, 10, 20, 35, 50)
"""Equipped cars (the ``vehicles`` rows)."""
N_PEDS = STEP_COLUMNS.index("n_peds")
"""Column of the observed walkers in a run log's step rows (iwb.core.record)."""
WARM_S = 5.0
"""Seconds an equipped car of a network scene runs before the timed window (the kernels'
first calls, the sound regions of its speeds)."""
WINDOW_S = 5.0
"""Simulated seconds timed in the synthetic scenes (after a 2 s warm-up)."""

SCALING_TABLE = Table(
    "scaling.csv",
    schema(
        "scene:str n:int label:str in_range:float equipped:float bare_ms:float iwb_ms:float "
        "ratio:float overhead_pct:float steps:int load_1min:float cpu:str cores:int "
        "repeats:int ratio_min:float ratio_max:float"
    ),
)
"""One row per scene: CPU ms per SUMO step bare and with IWB, their ratio (the overhead in %
is 100 (ratio - 1)), the median walkers in range of an equipped car and equipped cars. Each
scene's pair is run :data:`REPEATS` times (:data:`SYNTHETIC_REPEATS` for the synthetic
scenes): ``bare_ms`` and ``iwb_ms`` are each side's smallest CPU time over the repeats (the
least disturbed run, as ``timeit`` reports), ``ratio`` theirs; ``ratio_min`` / ``ratio_max``
the spread of the pairs' own ratios."""
REPEATS = 5
"""Pairs per network scene (one car, fleets, floors): a pair's ratio was seen to vary by up to
2x from one run to the next on a shared 2-core machine (the same deterministic fleet run
alone: 3.9, 4.8 and 7.2 ms per step in three runs; a bare Braunschweig side at 0.20-0.37 ms
in one bench), and a disturbed side only ever runs slower: the row takes each side's
fastest."""
SYNTHETIC_REPEATS = 3
"""Pairs per synthetic scene (pedestrians, vehicles: a few seconds each)."""


@dataclass(frozen=True)
class Scene:
    """One pair's scene: ``kind`` (pedestrians, vehicles, one_car, fleet), its size ``n``
    and, for the networks, which (``net``) and the equipped share."""

    kind: str
    n: int
    net: str = "straight"
    share: float = 1.0
    label: str = ""
    of: str = ""
    """For a ``floor`` scene: the kind of the scene it is the floor of (one_car, fleet)."""


def _in_range(plugin: Any) -> Callable[[], tuple[float, float]]:
    """The probe of a one-car plug-in: the walkers its car observed at the last step."""

    def probe() -> tuple[float, float]:
        steps = plugin.ego.log.steps
        return (float(steps[-1][N_PEDS]) if steps else math.nan), 1.0

    return probe


def _walkers(api: Any, n: int, rng: np.random.Generator) -> None:
    """``n`` walkers on the straight net's sidewalks within 200 m west of its middle
    (positions uniform, half walking east, half west; SUMO's default pedestrian)."""
    for i in range(n):
        east = i % 2 == 0
        edges = ["WM", "ME"] if east else ["MW"]
        pos = float(rng.uniform(100.0, 298.0)) if east else float(rng.uniform(0.0, 200.0))
        pid = f"w{i}"
        api.person.add(pid, edges[0], pos, depart=-3)  # -3: now
        api.person.appendWalkingStage(pid, edges, arrivalPos=-1)


def _cars(api: Any, m: int) -> None:
    """``m`` cars at 5 m/s, 10 m apart (tau 0.5 s, minGap 1 m: they keep their speed), half
    eastbound on the west arm towards the middle (the first 250 m into it, the walkers ahead),
    half westbound away from it (none reaches the arm's end in the window)."""
    api.vehicletype.copy("DEFAULT_VEHTYPE", "bench_car")
    api.vehicletype.setMaxSpeed("bench_car", 5.0)
    api.vehicletype.setTau("bench_car", 0.5)
    api.vehicletype.setMinGap("bench_car", 1.0)
    api.route.add("bench_east", ["WM", "ME"])
    api.route.add("bench_west", ["MW"])
    for i in range(m):
        east = i % 2 == 0
        j = i // 2
        pos = 250.0 - 10.0 * j if east else 10.0 + 10.0 * j
        api.vehicle.add(
            f"car{i}",
            "bench_east" if east else "bench_west",
            typeID="bench_car",
            departPos=str(pos),
            departSpeed="5",
            departLane="1",
        )


def _synthetic(scene: Scene, iwb: bool) -> tuple[Simulation, Callable[[], tuple[float, float]]]:
    """The straight net with walkers and cars; the plug-in (one car or a fleet) with ``iwb``.
    Returns the simulation and a probe of (walkers in range of car0, equipped cars)."""
    from iwb.sumo.fleet import EquipPolicy, FleetPlugin
    from iwb.sumo.plugin import attach

    rng = np.random.default_rng(scene.n)
    sim = Simulation(SumoRun(net=nets.net_path("straight"), seed=1)).__enter__()
    api = sim.api
    walkers = scene.n if scene.kind == "pedestrians" else 100
    _walkers(api, walkers, rng)
    _cars(api, 1 if scene.kind == "pedestrians" else scene.n)
    sim.step()
    probe: Callable[[], tuple[float, float]] = lambda: (math.nan, 0.0)  # noqa: E731
    if iwb and scene.kind == "pedestrians":
        plugin = attach(sim, "car0", driver="attentive", **_measured())
        probe = _in_range(plugin)
    elif iwb:
        fleet = FleetPlugin(
            api, EquipPolicy(share=1.0, vclasses=None, controller="iwb"), ssm=None, **_profile()
        )
        fleet.begin()
        sim.add_step_listener(fleet)
        probe = lambda: (math.nan, float(len(fleet.vehicles)))  # noqa: E731
    return sim, probe


def _profile() -> dict[str, Any]:
    """The measured car: the thesis's (``sumo_ego``), as in every committed figure."""
    from iwb.core.params import load_profile
    from iwb.sumo.pipeline import DEFAULT_PROFILE

    return {"profile": load_profile(DEFAULT_PROFILE)}


def _measured() -> dict[str, Any]:
    """The measured plug-in: the thesis's IWB on :func:`_profile`'s car, no log, no colour
    (the recommended ``iwb_safe`` is the plug-in's default; its cost is the bench's)."""
    return {"controller": "iwb", "log_pedestrians": False, "colour": False, **_profile()}


Probe = Callable[[], tuple[float, float]]
"""(walkers in range of the equipped car, equipped cars) at the moment."""


class _FloorReader(StepListener):  # type: ignore[misc]
    """A ``floor`` scene's listener: the person field subscribed and read after every SUMO
    step (what a plug-in that sees every person pays before computing anything)."""

    def __init__(self, api: Any) -> None:
        from iwb.sumo.adapter import ScriptedPedestrians
        from iwb.sumo.pipeline import PersonField

        self.api = api
        self.field = PersonField(ScriptedPedestrians(()), 0.25, 2.5)
        self.field.subscribe_new(api)

    def step(self, t: float = 0.0) -> bool:
        self.field.read(self.api, float(self.api.simulation.getTime()))
        return True

    def probe(self) -> tuple[float, float]:
        """(persons read at the last step, 0 equipped)."""
        return float(len(self.field.ids)), 0.0


class _BlindDrivers(StepListener):  # type: ignore[misc]
    """A fleet scene's floor: the fleet study's pedestrian-blind drivers set as they depart
    (``junctionModel.ignoreTypes``, as :class:`iwb.sumo.fleet.FleetPlugin` does for them)."""

    def __init__(self, api: Any, policy: Any) -> None:
        self.api, self.policy = api, policy

    def step(self, t: float = 0.0) -> bool:
        from iwb.sumo.adapter import ignore_persons, person_types

        api = self.api
        for vid in api.simulation.getDepartedIDList():
            if self.policy.blind(vid, str(api.vehicle.getVehicleClass(vid))):
                ignore_persons(api, vid, " ".join(person_types(api)))
        return True


def _floor(sim: Simulation) -> Probe:
    """Register a :class:`_FloorReader` on ``sim``; its probe."""
    reader = _FloorReader(sim.api)
    sim.add_step_listener(reader)
    return reader.probe


def _network(scene: Scene, iwb: bool, tmp: Path) -> tuple[Simulation, Probe, float, float]:
    """A network scene: (simulation, probe, start of the timed window s, its end s); a
    ``floor`` scene is the scene :attr:`Scene.of` with :func:`_floor` for IWB."""
    from iwb.experiments import fleet as study
    from iwb.sumo.fleet import EquipPolicy, FleetPlugin
    from iwb.sumo.plugin import attach

    floor = scene.kind == "floor"
    kind = scene.of if floor else scene.kind
    if scene.net == "intersection" and kind == "one_car":
        from iwb.sumo.demand import write_intersection_walkers

        walkers = write_intersection_walkers(tmp / "w.rou.xml", period_s=2.0)
        sim = Simulation(SumoRun(net=nets.net_path("intersection"), routes=[walkers])).__enter__()
        while sim.time_s < 20.0:
            sim.step()
        sim.api.route.add("ego_route", ["WC", "CN"])
        sim.api.vehicle.add("ego", "ego_route", departPos="60", departSpeed="8", departLane="2")
        sim.step()  # equipped 1 s before the window (the kernels' first calls)
        probe: Callable[[], tuple[float, float]] = lambda: (math.nan, 0.0)  # noqa: E731
        if iwb and floor:
            probe = _floor(sim)
        elif iwb:
            plugin = attach(sim, "ego", **_measured())
            probe = _in_range(plugin)
        return sim, probe, 21.0, 31.0
    if scene.net == "intersection":
        fr = study.FleetRun("intersection", 1, scene.share, 0.0, 130.0)
        t0 = 100.0
    else:
        end = 54180.0 if kind == "one_car" else 54210.0
        fr = study.FleetRun("braunschweig", 1, scene.share, 54000.0, end)
        t0 = 54150.0
    sim = Simulation(study._sumo_run(fr, tmp, tmp / "trips.xml")).__enter__()
    probe = lambda: (math.nan, 0.0)  # noqa: E731
    if iwb and kind == "fleet":
        policy = EquipPolicy(
            share=scene.share, seed=1, blind_share=study.BLIND_SHARE, controller="iwb"
        )
        if floor:
            sim.add_step_listener(_BlindDrivers(sim.api, policy))
            probe = _floor(sim)
        else:
            fleet = FleetPlugin(sim.api, policy, ssm=None, **_profile())
            fleet.begin()
            sim.add_step_listener(fleet)
            probe = lambda: (math.nan, float(len(fleet.vehicles)))  # noqa: E731
    elif kind == "one_car":
        ego = _newest_car(sim, t0 - WARM_S)  # equipped WARM_S before the window
        if iwb and floor:
            probe = _floor(sim)
        elif iwb:
            plugin = attach(sim, ego, driver="attentive", **_measured())
            probe = _in_range(plugin)
    return sim, probe, t0, fr.t_end_s


def _newest_car(sim: Simulation, t0_s: float) -> str:
    """Step to ``t0_s``; the last passenger car that departed in the 10 s before (the same
    car bare and with IWB: SUMO is deterministic)."""
    api = sim.api
    last = ""
    while sim.time_s < t0_s - 1e-9:
        sim.step()
        if sim.time_s >= t0_s - 10.0:
            for vid in api.simulation.getDepartedIDList():
                if api.vehicle.getVehicleClass(vid) == "passenger":
                    last = str(vid)
    if not last:
        raise RuntimeError(f"no passenger car departed in the 10 s before {t0_s:g} s")
    return last


def _measure(scene: Scene, iwb: bool, barrier: Any, out: Any) -> None:
    """One side of a pair, in its own process: build, warm up, wait for the other side, time
    the window (CPU), put (ms per step, steps, median in range, mean equipped) on ``out``."""
    logging.getLogger("iwb").setLevel(logging.ERROR)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            if scene.kind in ("pedestrians", "vehicles"):
                sim, probe = _synthetic(scene, iwb)
                while sim.time_s < 2.0 - 1e-9:
                    sim.step()
                t0, t1 = sim.time_s, 2.0 + WINDOW_S
            else:
                sim, probe, t0, t1 = _network(scene, iwb, Path(tmp))
                while sim.time_s < t0 - 1e-9:
                    sim.step()
            barrier.wait()
            in_range: list[float] = []
            equipped: list[float] = []
            steps = 0
            cpu = 0.0
            while sim.time_s < t1 - 1e-9:
                c0 = time.process_time()
                sim.step()
                cpu += time.process_time() - c0
                steps += 1
                if steps % 10 == 0:
                    r, e = probe()
                    in_range.append(r)
                    equipped.append(e)
            sim.__exit__(None, None, None)
        med = statistics.median(in_range) if in_range else math.nan
        out.put((iwb, 1e3 * cpu / max(steps, 1), steps, med, float(np.mean(equipped or [0.0]))))
    except BaseException as exc:  # the parent reports it
        barrier.abort()
        out.put((iwb, math.nan, 0, math.nan, math.nan, repr(exc)))


def _machine() -> tuple[str, int]:
    cpu = platform.processor() or "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return cpu, os.cpu_count() or 1


def pair(scene: Scene) -> dict[str, Any]:
    """Run ``scene`` bare and with IWB at the same time (one process each); the row."""
    ctx = mp.get_context("spawn")
    barrier = ctx.Barrier(2)
    out = ctx.Queue()
    load = os.getloadavg()[0]
    procs = [ctx.Process(target=_measure, args=(scene, iwb, barrier, out)) for iwb in (False, True)]
    for p in procs:
        p.start()
    got = {}
    for _ in procs:
        res = out.get()
        if len(res) > 5:
            raise RuntimeError(f"bench scene {scene}: {res[5]}")
        got[res[0]] = res
    for p in procs:
        p.join()
    bare, iwb = got[False], got[True]
    cpu, cores = _machine()
    ratio = iwb[1] / bare[1]
    return {
        "repeats": 1,
        "ratio_min": ratio,
        "ratio_max": ratio,
        "scene": scene.kind,
        "n": scene.n,
        "label": scene.label or f"{scene.kind} {scene.n}",
        "in_range": iwb[3],
        "equipped": iwb[4],
        "bare_ms": bare[1],
        "iwb_ms": iwb[1],
        "ratio": ratio,
        "overhead_pct": 100.0 * (ratio - 1.0),
        "steps": iwb[2],
        "load_1min": load,
        "cpu": cpu,
        "cores": cores,
    }


def repeated(scene: Scene, repeats: int) -> dict[str, Any]:
    """``repeats`` pairs of ``scene``: each side's fastest (:data:`REPEATS`), the spread of
    the pairs' ratios; the other columns from the pair with the median ratio."""
    got = sorted((pair(scene) for _ in range(repeats)), key=lambda r: float(r["ratio"]))
    row = got[len(got) // 2]
    bare = min(float(r["bare_ms"]) for r in got)
    iwb = min(float(r["iwb_ms"]) for r in got)
    row.update(
        repeats=repeats,
        bare_ms=bare,
        iwb_ms=iwb,
        ratio=iwb / bare,
        overhead_pct=100.0 * (iwb / bare - 1.0),
        ratio_min=got[0]["ratio"],
        ratio_max=got[-1]["ratio"],
    )
    return row


def scenes() -> list[Scene]:
    """Every pair of the table, in its order."""
    out = [Scene("pedestrians", n) for n in PEDESTRIANS]
    out += [Scene("vehicles", m) for m in VEHICLES]
    out += [
        Scene("one_car", 1, "braunschweig", 0.0, "one car, Braunschweig"),
        Scene("one_car", 1, "intersection", 0.0, "one car, busy intersection"),
        Scene("fleet", 25, "braunschweig", 0.25, "fleet 25 %, Braunschweig"),
        Scene("fleet", 100, "intersection", 1.0, "fleet 100 %, intersection"),
    ]
    out += [
        Scene("floor", s.n, s.net, s.share, f"floor: {s.label}", s.kind)
        for s in out
        if s.kind in ("one_car", "fleet")
    ]
    return out


def run(out_dir: Path = Path("results/bench"), only: str | None = None) -> list[dict[str, Any]]:
    """Every pair (or those of scene kind ``only``), printed as they finish; the table."""
    rows = []
    for scene in scenes():
        if only is not None and scene.kind != only:
            continue
        t0 = time.perf_counter()
        synthetic = scene.kind in ("pedestrians", "vehicles")
        row = repeated(scene, SYNTHETIC_REPEATS if synthetic else REPEATS)
        rows.append(row)
        print(
            f"{row['label']:32s} bare {row['bare_ms']:7.3f} ms  iwb {row['iwb_ms']:7.3f} ms  "
            f"x{row['ratio']:5.2f}  in range {row['in_range']:6.1f}  equipped "
            f"{row['equipped']:5.1f}  load {row['load_1min']:.2f}  "
            f"({time.perf_counter() - t0:.0f} s)",
            flush=True,
        )
    if only is None:
        out_dir.mkdir(parents=True, exist_ok=True)
        cols = list(SCALING_TABLE.columns)
        frame = pd.DataFrame(rows, columns=cols)
        frame.to_csv(out_dir / SCALING_TABLE.name, index=False, float_format="%.4g")
    return rows


SCALING_TARGETS = {
    "one car, Braunschweig": ("ratio", 1.5, "<= 1.5x"),
    "one car, busy intersection": ("ratio", 3.0, "<= 3x"),
    "fleet 25 %, Braunschweig": ("overhead_pct", 50.0, "<= +50 %"),
    "fleet 100 %, intersection": ("overhead_pct", 250.0, "<= +250 %"),
}
"""The targets of the network rows: (column, bound, as written)."""
KNEE_FACTOR = 2.0
"""A knee: the plug-in's cost per walker in range grows by more than this factor from one
``pedestrians`` row to the next."""


def knee_below(rows: pd.DataFrame, limit: int = 400) -> int | None:
    """The first ``pedestrians`` row below ``limit`` walkers in range where the plug-in's
    added cost per walker in range [ms] grows by more than :data:`KNEE_FACTOR` over the
    previous row's (None: no knee)."""
    ped = rows[rows.scene == "pedestrians"].sort_values("n")
    per = ((ped.iwb_ms - ped.bare_ms) / ped.in_range.clip(lower=1.0)).tolist()
    sizes = ped.n.tolist()
    for i in range(1, len(per)):
        if sizes[i] < limit and per[i] > KNEE_FACTOR * max(per[i - 1], 1e-6):
            return int(sizes[i])
    return None


def readme_block(results_dir: Path) -> str:
    """The scaling table from ``bench/scaling.csv`` (targets: :data:`SCALING_TARGETS`, no
    knee below 400 walkers in range)."""
    from iwb.experiments import markdown as md

    b = "scaling"
    df = md.read_results(results_dir, "bench/scaling.csv", b, SCALING_TABLE)
    head = [
        *("scene", "in range", "equipped", "bare SUMO", "with IWB"),
        *("ratio", "floor", "target", "met"),
    ]
    floors = {str(r.label)[len("floor: ") :]: r for r in df.itertuples() if r.scene == "floor"}
    rows = []
    for r in df.itertuples():
        if r.scene == "floor":
            continue
        target = SCALING_TARGETS.get(str(r.label))
        fl = floors.get(str(r.label))
        met = ""
        if target is not None:
            col, bound, _ = target
            met = "yes" if float(getattr(r, col)) <= bound else "**no**"
        rows.append(
            [
                str(r.label),
                "" if r.in_range != r.in_range else f"{r.in_range:.0f}",
                f"{r.equipped:.0f}",
                f"{r.bare_ms:.3f} ms",
                f"{r.iwb_ms:.3f} ms",
                f"{r.ratio:.2f}x (+{r.overhead_pct:.0f} %)"
                + (f" [{r.ratio_min:.2f}-{r.ratio_max:.2f}]" if r.repeats > 1 else ""),
                "" if fl is None else f"{fl.ratio:.2f}x [{fl.ratio_min:.2f}-{fl.ratio_max:.2f}]",
                target[2] if target is not None else "",
                met,
            ]
        )
    knee = knee_below(df)
    cpu, cores, load = df.cpu.iloc[0], int(df.cores.iloc[0]), df.load_1min
    tail = (
        f"\n\nMachine: {cpu}, {cores} cores; 1-minute load before each pair "
        f"{load.min():.2f}-{load.max():.2f}. CPU time per SUMO step, each pair bare and with "
        f"IWB at the same time, one per core; each side's fastest of {REPEATS} pairs "
        f"({SYNTHETIC_REPEATS} for the synthetic scenes) [smallest-largest ratio of a pair]; "
        "floor: the same scene with only the plug-in's person "
        "subscription and one read of all persons per step (no vehicle equipped), what any "
        "plug-in that sees every walker pays before computing anything (fleet scenes: with "
        "the fleet study's pedestrian-blind drivers, as their IWB side). Knee (cost per walker "
        "in range more than doubling "
        f"from one row to the next) below 400 walkers in range: "
        f"{'none' if knee is None else f'at {knee}'}."
    )
    return md.md_table(head, rows) + tail
