"""``make bench``: performance figures, measured side by side in one invocation.

1. Predictor per step (all three modules, ts = 0.01 s) for 1, 10 and 100 pedestrians in
   realistic positions (one on a collision course, the rest near the road or far away), with
   the compiled kernels and with the pure-numpy path: median and p95 microseconds.
2. Closed loop: one scenario-1 run (50 km/h, pedestrian 1.5 m/s) for a fixed 6 s, IWB attached
   vs detached (the plug-in still reads every state), median wall time and their ratio.
3. Batch throughput: the scenario-1 grid with 1 and 2 workers, runs per second, speed-up.
4. Peak memory (max RSS) of a batch worker.
5. Busy intersection: the 4-arm net with >= 100 SUMO walkers and the ego turning left through
   them, IWB on at 0.01 s: real-time factor (and without IWB).
6. Imperfect knowledge: the robust IWB per step for 1 pedestrian (a tracked percept, bounds
   of a 100 ms / 0.3 m sensor; collision probability off) beside IWB on the same state, and
   the collision probability per pedestrian and step (512 draws) on a straight and a turning
   prediction, with its largest difference to a 10^4-sample Monte Carlo.
7. Scaling (``iwb.scaling``, ``--only scaling``): CPU time per SUMO step bare and with IWB,
   each pair at the same time, vs walkers in range (10-800) and equipped cars (1-50), and
   one car / a fleet on the intersection and Braunschweig -> ``results/bench/scaling.csv``.
8. Fleets: wall time per SUMO step of the same simulation bare (no plug-in), with IWB on the
   equipped cars (fleet, SSM off) and with the pedestrian SSM too: the intersection with its
   walker and car flows (about 300 walkers) and every car equipped, and Braunschweig
   (15:02:30-15:05) with 25 % equipped (``--only fleet`` updates these rows alone).
Writes ``results/bench/bench.csv`` (metric, value, unit). Not a test: figures vary by machine.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import re
import resource
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from iwb.batch import RunSpec, execute, run_batch, specs_for
from iwb.cases import build_case
from iwb.core.controller import IWBController
from iwb.core.params import STEP_S, IWBConfig, load_profile
from iwb.core.state import EgoState
from iwb.core.units import kmh_to_mps
from iwb.experiments import markdown as md
from iwb.scenario import load_scenario
from iwb.study import Study
from iwb.sumo import nets
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.plugin import attach
from iwb.sumo.run import run_closed_loop
from iwb.tables import Table, schema

Row = tuple[str, float, str]


def realistic_pedestrians(n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 4) pedestrians for an ego at the origin heading +x at 50 km/h: one on a collision
    course 30 m ahead, a third walking on the sidewalks beside the road within 60 m, the rest
    scattered over 400 m x 400 m (mostly far)."""
    peds = np.empty((n, 4))
    peds[0] = [30.0, -3.0, math.pi / 2, 1.4]
    n_side = (n - 1) // 3
    for i in range(1, n):
        if i <= n_side:
            side = rng.choice([-1.0, 1.0])
            peds[i] = [
                rng.uniform(-20, 60),
                side * rng.uniform(3.5, 6.0),
                rng.choice([0.0, math.pi]),
                rng.uniform(0.8, 1.6),
            ]
        else:
            peds[i] = [
                rng.uniform(-200, 200),
                rng.uniform(-200, 200),
                rng.uniform(-math.pi, math.pi),
                rng.uniform(0.0, 2.0),
            ]
    return peds


def _time_us(fn: Callable[[], Any], repeat: int) -> tuple[float, float]:
    for _ in range(min(200, repeat)):
        fn()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    us = np.array(ts) * 1e6
    return float(np.median(us)), float(np.percentile(us, 95))


def _time_side_by_side(fns: dict[str, Callable[[], Any]], repeat: int) -> dict[str, float]:
    """Median wall time [us] of each of ``fns``, timed in rounds (each round calls every one
    once), so a change of the machine's load shifts all of them alike and their ratios hold."""
    for fn in fns.values():
        for _ in range(min(200, repeat)):
            fn()
    ts: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeat):
        for name, fn in fns.items():
            t0 = time.perf_counter()
            fn()
            ts[name].append(time.perf_counter() - t0)
    return {name: float(np.median(t)) * 1e6 for name, t in ts.items()}


def predictor(repeat: int = 3000) -> list[Row]:
    profile = load_profile("sumo_ego")
    ego = EgoState(0.0, 0.0, 0.0, kmh_to_mps(50))
    rows: list[Row] = []
    for kernel in ("numba", "numpy"):
        ctrl = IWBController(profile, IWBConfig(kernel=kernel))
        for n in (1, 10, 100):
            peds = realistic_pedestrians(n, np.random.default_rng(n))

            def step(peds: np.ndarray = peds, ctrl: IWBController = ctrl) -> None:
                ctrl.step(ego, peds)
                ctrl.reset()

            med, p95 = _time_us(step, repeat if kernel == "numba" else repeat // 5)
            dec = ctrl.step(ego, peds)
            ctrl.reset()
            label = f"predictor_{kernel}_{n}ped"
            rows += [(f"{label}_median", med, "us/step"), (f"{label}_p95", p95, "us/step")]
            rows.append((f"{label}_information_on", float(dec.info.sum()), "pedestrians"))
    return rows


def closed_loop(repeat: int = 5) -> list[Row]:
    sc = load_scenario("scenario1")
    case = dataclasses.replace(sc.case, car_speed_kmh=50.0, ped_speed_mps=1.5)
    net, ego, peds = build_case(sc, case)
    profile = sc.vehicle_profile()
    walls: dict[str, list[float]] = {"iwb": [], "none": []}
    for _ in range(repeat):
        for ctrl in ("iwb", "none"):  # interleaved, so drifts hit both
            t0 = time.perf_counter()
            run_closed_loop(
                net,
                ego,
                peds,
                controller=ctrl,
                profile=profile,
                t_end_s=6.0,
                log_pedestrians=False,
                fixed_duration=True,
            )
            walls[ctrl].append(time.perf_counter() - t0)
    on, off = statistics.median(walls["iwb"]), statistics.median(walls["none"])
    return [
        ("closed_loop_iwb_wall", on, "s per 6 s run"),
        ("closed_loop_detached_wall", off, "s per 6 s run"),
        ("closed_loop_ratio", on / off, "iwb / detached"),
        ("closed_loop_iwb_real_time_factor", 6.0 / on, "x real time"),
    ]


def _measured(spec: RunSpec) -> dict[str, Any]:
    row = execute(spec)
    row["maxrss_kb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return row


def batch() -> list[Row]:
    specs = specs_for(load_scenario("scenario1"))
    rows: list[Row] = []
    rates = {}
    rss = 0
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as tmp:
            table = Path(tmp) / "s1.csv"
            t0 = time.perf_counter()
            rep = run_batch(specs, table, workers=workers, progress=False, runner=_measured)
            wall = time.perf_counter() - t0
            journal = Path(tmp) / "s1.journal.jsonl"
            for line in journal.read_text().splitlines():
                rss = max(rss, int(json.loads(line).get("maxrss_kb", 0)))
        rates[workers] = rep.total / wall
        rows += [
            (f"batch_scenario1_{workers}w_wall", wall, f"s for {rep.total} runs"),
            (f"batch_scenario1_{workers}w_rate", rates[workers], "runs/s"),
        ]
    rows.append(("batch_speedup_2w", rates[2] / rates[1], "x"))
    rows.append(("batch_worker_peak_rss", rss / 1024.0, "MiB"))
    return rows


def busy_intersection(period_s: float = 2.0, t_s: float = 20.0) -> list[Row]:
    rows: list[Row] = []
    with tempfile.TemporaryDirectory() as tmp:
        walkers = write_intersection_walkers(Path(tmp) / "w.rou.xml", period_s=period_s)
        for ctrl in ("iwb", "none"):
            with Simulation(SumoRun(net=nets.net_path("intersection"), routes=[walkers])) as sim:
                api = sim.api
                while sim.time_s < 20.0:  # let the walkers spread over the sidewalks
                    sim.step()
                api.route.add("ego_route", ["WC", "CN"])
                api.vehicle.add("ego", "ego_route", departPos="60", departSpeed="8", departLane="2")
                plugin = attach(
                    sim,
                    "ego",
                    controller=ctrl,
                    profile=load_profile("sumo_ego"),
                    log_pedestrians=False,
                    hold_s=math.inf,
                )
                n_walkers = len(api.person.getIDList())
                t0 = time.perf_counter()
                steps = 0
                while sim.time_s < 20.0 + t_s and not plugin.finished:
                    sim.step()
                    steps += 1
                wall = time.perf_counter() - t0
                in_range = plugin.log.column("n_peds")
                rows += [
                    (f"intersection_{ctrl}_real_time_factor", steps * STEP_S / wall, "x real time"),
                    (f"intersection_{ctrl}_walkers", float(n_walkers), "walkers in the net"),
                    (
                        f"intersection_{ctrl}_in_range_median",
                        float(np.median(in_range)),
                        "walkers within 150 m",
                    ),
                ]
    return rows


def robust(repeat: int = 3000) -> list[Row]:
    from iwb.core import kernels
    from iwb.core.perception import Percept
    from iwb.core.risk import collision_probability, monte_carlo_probability
    from iwb.core.robust import RobustIWBController
    from iwb.core.sensing import OnboardSpec, SensingSpec

    profile = load_profile("sumo_ego")
    ego = EgoState(0.0, 0.0, 0.0, kmh_to_mps(50))
    peds = realistic_pedestrians(1, np.random.default_rng(1))
    cov = np.diag([0.09, 0.09, 0.09, 0.09])[None]
    pc = Percept(
        ["p"],
        peds,
        np.array([0.5]),
        True,
        cov=cov,
        age_s=np.array([0.1]),
        meas_xy=peds[:, :2].copy(),
    )
    iwb = IWBController(profile, IWBConfig())
    rob = RobustIWBController(profile, IWBConfig(), probability=False)
    rob.assume(SensingSpec(onboard=OnboardSpec(latency_s=0.1, pos_sigma_m=0.3)))
    rows: list[Row] = []

    def plain() -> None:
        iwb.step(ego, peds, ["p"])
        iwb.reset()

    def robust_step() -> None:
        rob.decide(ego, pc)
        rob.reset()

    for name, fn in (("iwb", plain), ("iwb_robust", robust_step)):
        med, p95 = _time_us(fn, repeat)
        rows += [(f"{name}_1ped_median", med, "us/step"), (f"{name}_1ped_p95", p95, "us/step")]
    g = profile.geometry
    poses = np.empty((400, 6))
    side: dict[str, Callable[[], Any]] = {"iwb": plain, "iwb_robust": robust_step}
    for label, ay in (("straight", 0.0), ("turn", 2.0)):
        v = kmh_to_mps(40)
        radius = math.inf if ay == 0 else v * v / ay
        n = kernels.predict_poses(
            0.0, 0.0, 0.0, v, 0.0, False, -8.0, 0.0, radius, 1.0 if ay else 0.0, STEP_S, 250, poses
        )
        mean = np.array([16.0, -2.5, 0.0, 1.4])
        if ay:
            mean[:2] = poses[120, 1], poses[120, 2] - 2.5
        c = np.diag([0.09, 0.09, 0.04, 0.04])

        def prob(mean: np.ndarray = mean, c: np.ndarray = c, n: int = n) -> None:
            collision_probability(
                poses, n, mean[None], c[None], g.front_m, g.rear_m, g.half_width_m, 0.5
            )

        side[label] = prob
        med, p95 = _time_us(prob, repeat // 3)
        p = collision_probability(
            poses, n, mean[None], c[None], g.front_m, g.rear_m, g.half_width_m, 0.5
        )[0]
        ref = monte_carlo_probability(poses, n, mean, c, g.front_m, g.rear_m, g.half_width_m, 0.5)
        rows += [
            (f"collision_probability_{label}_median", med, "us/pedestrian-step"),
            (f"collision_probability_{label}_p95", p95, "us/pedestrian-step"),
            (f"collision_probability_{label}_value", p, "p (512 draws)"),
            (f"collision_probability_{label}_mc_diff", abs(p - ref), "vs 10^4-sample MC"),
        ]
    both = _time_side_by_side(side, repeat)
    rows += [
        ("iwb_robust_over_iwb", both["iwb_robust"] / both["iwb"], "x an iwb step (side by side)"),
        ("probability_turn_over_iwb", both["turn"] / both["iwb"], "x an iwb step (side by side)"),
    ]
    return rows


def _fleet_window(network: str, share: float, mode: str) -> tuple[float, float, float]:
    """(ms per step, mean equipped cars, mean persons) over the measured window of one
    simulation: ``mode`` "bare" (no plug-in), "iwb" (fleet, SSM off) or "ssm" (both)."""
    import logging

    from iwb.core.ssm import SSMSpec
    from iwb.experiments import fleet as study
    from iwb.sumo.fleet import EquipPolicy, FleetPlugin

    logging.getLogger("iwb").setLevel(logging.ERROR)  # a decel notice per equipped car

    if network == "intersection":
        fr = study.FleetRun("intersection", 1, share, 0.0, 150.0)
        t_measure = 100.0
    else:
        fr = study.FleetRun("braunschweig", 1, share, 54000.0, 54300.0)
        t_measure = 54150.0
    with tempfile.TemporaryDirectory() as tmp:
        run = study._sumo_run(fr, Path(tmp), Path(tmp) / "trips.xml")
        with Simulation(run) as sim:
            fleet = None
            if mode != "bare":
                policy = EquipPolicy(
                    share=share, seed=1, blind_share=study.BLIND_SHARE, controller="iwb"
                )
                ssm = SSMSpec() if mode == "ssm" else None
                fleet = FleetPlugin(sim.api, policy, ssm=ssm, profile=load_profile("sumo_ego"))
                fleet.begin()
                sim.add_step_listener(fleet)
            while sim.time_s < t_measure - 1e-9:
                sim.step()
            eq: list[int] = []
            persons: list[int] = []
            wall = 0.0
            steps = 0
            while sim.time_s < fr.t_end_s - 1e-9:
                t0 = time.perf_counter()
                sim.step()
                wall += time.perf_counter() - t0
                steps += 1
                if steps % 100 == 0:
                    eq.append(len(fleet.vehicles) if fleet is not None else 0)
                    persons.append(len(sim.api.person.getIDList()))  # IDCount counts loaded ones
    return 1e3 * wall / steps, float(np.mean(eq)), float(np.mean(persons))


def fleet_scale() -> list[Row]:
    rows: list[Row] = []
    for network, share in (("intersection", 1.0), ("braunschweig", 0.25)):
        pct = f"{round(100 * share)}pct"
        bare, _, persons = _fleet_window(network, share, "bare")
        iwb, n_eq, _ = _fleet_window(network, share, "iwb")
        ssm, _, _ = _fleet_window(network, share, "ssm")
        rows += [
            (f"fleet_{network}_bare_step", bare, "ms per SUMO step, no plug-in"),
            (f"fleet_{network}_{pct}_iwb_step", iwb, "ms per SUMO step, fleet without SSM"),
            (f"fleet_{network}_{pct}_ssm_step", ssm, "ms per SUMO step, fleet with SSM"),
            (f"fleet_{network}_{pct}_equipped", n_eq, "equipped cars in the network (mean)"),
            (f"fleet_{network}_persons", persons, "persons in the simulation (mean)"),
            (f"fleet_{network}_{pct}_overhead", 100.0 * (iwb / bare - 1.0), "% over bare SUMO"),
        ]
    return rows


PARTS: dict[str, Callable[[], list[Row]]] = {
    "predictor": lambda: predictor(),
    "closed loop": lambda: closed_loop(),
    "batch": batch,
    "busy intersection": lambda: busy_intersection(),
    "imperfect knowledge": lambda: robust(),
    "fleet": fleet_scale,
}
"""The parts of bench.csv; the scaling table (iwb.scaling) is the part "scaling"."""


BENCH_TABLE = Table(
    "bench.csv",
    schema("metric:str value:float unit:str"),
)
"""One row per metric."""


def main(argv: list[str] | None = None, out: Path = Path("results/bench/bench.csv")) -> int:
    """``python -m iwb.bench [--only PART]``: all parts, or one part whose rows replace its
    old rows in ``out``."""
    import argparse

    ap = argparse.ArgumentParser(prog="python -m iwb.bench")
    ap.add_argument("--only", choices=sorted([*PARTS, "scaling"]), default=None)
    args = ap.parse_args(argv)
    nets.build_all()
    if args.only in (None, "scaling"):
        from iwb import scaling

        t0 = time.perf_counter()
        print("-- scaling (pairs bare / IWB at the same time, CPU ms per SUMO step)")
        scaling.run(out.parent)
        print(f"-- scaling ({time.perf_counter() - t0:.0f} s)")
        if args.only == "scaling":
            return 0
    rows: list[Row] = []
    for name, fn in PARTS.items():
        if args.only is not None and name != args.only:
            continue
        t0 = time.perf_counter()
        part = fn()
        print(f"-- {name} ({time.perf_counter() - t0:.0f} s)")
        for metric, value, unit in part:
            print(f"{metric:42s} {value:12.2f}  {unit}")
        rows += part
    table = [(m, f"{v:.4g}", u) for m, v, u in rows]
    if args.only is not None and out.exists():
        with out.open(newline="") as fh:
            old = list(csv.reader(fh))[1:]
        new = {m for m, _, _ in table}
        table = [(m, v, u) for m, v, u in old if m not in new] + table
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["metric", "value", "unit"])
        w.writerows(table)
    print(f"wrote {out}")
    return 0


TARGETS = {
    "predictor_1ped": "<= 25 us",
    "predictor_100ped": "<= 1 ms",
    "closed_loop": "<= 3x",
    "batch": "< 30 s with 2",
    "intersection": "> 1x",
    "robust_1ped": "<= 1.3x IWB",
    "probability": "<= 100 us",
    "probability_turn": "<= 1 IWB step",
}


def _unit_number(unit: str, pattern: str, block: str) -> str:
    m = re.search(pattern, unit)
    if m is None:
        raise md.ReadmeError(f"generated:{block}: unit {unit!r} does not match {pattern!r}")
    return m.group(1)


Metric = Callable[[str], float]
"""A bench.csv metric's value by name."""


def _on(v: Metric, n: int) -> int:
    """How many of ``n`` pedestrians pass the Information module."""
    return round(v(f"predictor_numba_{n}ped_information_on"))


def _predictor_rows(v: Metric) -> list[list[str]]:
    """The predictor's step time with 1, 10 and 100 pedestrians, compiled and numpy."""
    t = TARGETS
    return [
        [
            "predictor, 1 pedestrian on a collision course (all 3 modules)",
            f"**{md.us(v('predictor_numba_1ped_median'))} us** median "
            f"(p95 {round(v('predictor_numba_1ped_p95')):,})",
            f"{md.us(v('predictor_numpy_1ped_median'))} us",
            t["predictor_1ped"],
        ],
        [
            f"predictor, 10 pedestrians ({_on(v, 10)} pass Information)",
            f"{md.us(v('predictor_numba_10ped_median'))} us",
            f"{md.us(v('predictor_numpy_10ped_median'))} us",
            "",
        ],
        [
            f"predictor, 100 pedestrians ({_on(v, 100)} pass Information, the rest culled)",
            f"**{md.us(v('predictor_numba_100ped_median'))} us** "
            f"(p95 {round(v('predictor_numba_100ped_p95')):,})",
            f"{md.us(v('predictor_numpy_100ped_median'))} us",
            t["predictor_100ped"],
        ],
    ]


def _loop_rows(v: Metric, run_s: str, grid: str, rng: str) -> list[list[str]]:
    """The closed loop, the batch grid, a worker's memory and the busy intersection."""
    t = TARGETS
    return [
        [
            f"closed loop, scenario-1 run of {run_s} s, IWB attached / detached",
            f"**{v('closed_loop_ratio'):.2f}x** (IWB run "
            f"{v('closed_loop_iwb_real_time_factor'):.0f}x faster than real time)",
            "",
            t["closed_loop"],
        ],
        [
            f"scenario-1 grid, {grid} runs",
            f"{v('batch_scenario1_1w_wall'):.1f} s with 1 worker, "
            f"**{v('batch_scenario1_2w_wall'):.1f} s with 2** "
            f"(speed-up {v('batch_speedup_2w'):.2f})",
            "",
            t["batch"],
        ],
        [
            "peak memory of a batch worker",
            f"{v('batch_worker_peak_rss'):.0f} MiB max RSS",
            "",
            "",
        ],
        [
            f"busy intersection: {round(v('intersection_iwb_walkers'))} SUMO walkers at the start "
            f"(median {round(v('intersection_iwb_in_range_median'))} within {rng} m), ego "
            "turning left, IWB every SUMO step",
            f"**{v('intersection_iwb_real_time_factor'):.1f}x faster than real time** "
            f"({v('intersection_none_real_time_factor'):.1f}x without IWB)",
            "",
            t["intersection"],
        ],
    ]


def _robust_rows(v: Metric) -> list[list[str]]:
    """iwb_robust beside IWB and the collision probability's cost."""
    t = TARGETS
    rows: list[list[str]] = []
    rows.append(
        [
            "iwb_robust, 1 tracked pedestrian (bounds of a 100 ms / 0.3 m sensor), beside "
            "IWB on the same state",
            f"**{md.us(v('iwb_robust_1ped_median'))} us** (IWB "
            f"{md.us(v('iwb_1ped_median'))} us; timed side by side "
            f"**{v('iwb_robust_over_iwb'):.2f}x**)",
            "",
            t["robust_1ped"],
        ]
    )
    for label in ("straight", "turn"):
        rows.append(
            [
                f"collision probability, 512 draws, {label} prediction",
                f"**{md.us(v(f'collision_probability_{label}_median'))} us** per "
                f"pedestrian-step (p {v(f'collision_probability_{label}_value'):.3f}, "
                f"{v(f'collision_probability_{label}_mc_diff'):.3f} from 10^4-sample MC"
                + (
                    f"; timed side by side **{v('probability_turn_over_iwb'):.2f}** IWB steps)"
                    if label == "turn"
                    else ")"
                ),
                "",
                t["probability" if label == "straight" else "probability_turn"],
            ]
        )
    return rows


def readme_block(results_dir: Path) -> str:
    """Performance table from ``bench/bench.csv`` (targets: :data:`TARGETS`)."""
    b = "bench"
    df = md.read_results(results_dir, "bench/bench.csv", b, BENCH_TABLE).set_index("metric")

    def v(name: str) -> float:
        if name not in df.index:
            raise md.ReadmeError(f"generated:{b}: metric {name} missing from bench/bench.csv")
        return float(df.value[name])

    def unit(name: str) -> str:
        v(name)
        return str(df.unit[name])

    run_s = _unit_number(unit("closed_loop_iwb_wall"), r"per (\S+) s run", b)
    grid = _unit_number(unit("batch_scenario1_1w_wall"), r"for (\d+) runs", b)
    rng = _unit_number(unit("intersection_iwb_in_range_median"), r"within (\S+) m", b)
    rows = _predictor_rows(v) + _loop_rows(v, run_s, grid, rng)
    if "iwb_robust_1ped_median" in df.index:
        rows += _robust_rows(v)
    head = ["figure", "compiled kernels (default)", 'pure numpy (`kernel = "numpy"`)', "target"]
    return md.md_table(head, rows)


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: the predictor's median step time with 100 pedestrians."""
    bench = md.read_results(results_dir, "bench/bench.csv", "headline", BENCH_TABLE).set_index(
        "metric"
    )
    if "predictor_numba_100ped_median" not in bench.index:
        return []
    return md.headline(
        "predictor, 100 pedestrians, median per step",
        f"{md.us(float(bench.value['predictor_numba_100ped_median']))} us "
        f"(target {TARGETS['predictor_100ped']})",
        "Performance",
    )


def _scaling_block(results_dir: Path) -> str:
    from iwb import scaling

    return scaling.readme_block(results_dir)


STUDY = Study(
    "bench",
    tables=(BENCH_TABLE,),
    blocks={"bench": readme_block, "scaling": _scaling_block},
    headline=headline_rows,
)
"""The performance figures."""


if __name__ == "__main__":
    raise SystemExit(main())
