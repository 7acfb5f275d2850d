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
``SUMMARY.md`` and ``traffic.png``; each simulation's rows in ``runs/<simulation>-<key>/``
with its key record (:mod:`iwb.study`: a simulation is run again only when something that
determines it changed).
"""

from __future__ import annotations

import gzip
import math
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import pandas as pd

from iwb.batch import BatchError, file_sha256
from iwb.core.params import STANDSTILL_MPS, load_profile
from iwb.core.units import kmh_to_mps, mps_to_kmh
from iwb.experiments import markdown as md
from iwb.paths import project_dir
from iwb.study import (
    FolderStore,
    Study,
    Unit,
    UnitReport,
    common_inputs,
    profile_inputs,
    run_units,
    study_lock,
    study_main,
    sumocfg_inputs,
    to_csv_atomic,
    write_atomic,
)
from iwb.sumo import nets
from iwb.sumo.backend import Simulation, SumoRun, sumo_home
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.plugin import DEFAULT_PROFILE, IWBPlugin
from iwb.tables import Table, schema

OUT_DIR = project_dir("results") / "traffic"
CONTROLLERS = ("none", "iwb", "iwb_route", "ttc1.5", "rss")
"""Compared on exactly the same simulations (``none`` is the twin)."""
NETWORKS = ("intersection", "braunschweig")
PED_MODELS = ("striping", "jupedsim")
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


BS_SLACK_S = 400.0
"""Simulated time [s] after the last Braunschweig ego's departure (a crossing takes about
90 s; the rest is for waiting at signals and for pedestrians)."""


def _bs_trips(cfg: Path) -> list[tuple[float, str]]:
    """(depart s, id) of the scenario's passenger-car trips from :data:`BS_FIRST_EGO_S`."""
    trips = cfg.parent / "fokr_bs_demo" / "15_16_veh.trips.xml.gz"
    with gzip.open(trips) as fh:
        root = ET.parse(fh).getroot()
    return sorted(
        (float(t.get("depart", "0")), t.get("id", ""))
        for t in root.iter("trip")
        if t.get("type") == "veh_car" and float(t.get("depart", "0")) >= BS_FIRST_EGO_S
    )


def _bs_last_depart(cfg: Path, egos: Sequence[str]) -> float:
    want = set(egos)
    return max(t for t, vid in _bs_trips(cfg) if vid in want)


def _bs_egos(cfg: Path, n: int) -> list[str]:
    """The first ``n`` passenger cars departing at or after :data:`BS_FIRST_EGO_S`."""
    return [vid for _, vid in _bs_trips(cfg)[:n]]


def run_simulation(tr: TrafficRun) -> list[dict[str, Any]]:
    """One simulation with every ego equipped; one row per ego (see :func:`_ego_row`)."""
    if tr.network not in NETWORKS:
        raise ValueError(f"unknown traffic network {tr.network!r}: one of {', '.join(NETWORKS)}")
    if tr.ped_model not in PED_MODELS:
        raise ValueError(
            f"unknown pedestrian model {tr.ped_model!r}: one of {', '.join(PED_MODELS)}"
        )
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
            t_end = _bs_last_depart(cfg, egos) + BS_SLACK_S
        if tr.t_end_s is not None:
            t_end = tr.t_end_s
        hits: dict[str, set[str]] = {vid: set() for vid in egos}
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
                _vehicle_collisions(sim.api, hits)
    return [_ego_row(tr, vid, plugin, len(hits[vid])) for vid in egos]


def _vehicle_collisions(api: ModuleType, hits: dict[str, set[str]]) -> None:
    """Add this step's collisions between an ego and another vehicle to ``hits``."""
    cols = api.simulation.getCollisions()
    if not cols:
        return
    persons = set(api.person.getIDList())
    for c in cols:
        for ego, other in ((c.collider, c.victim), (c.victim, c.collider)):
            if ego in hits and other not in persons:
                hits[ego].add(str(other))


def _ego_row(tr: TrafficRun, vid: str, plugin: IWBPlugin, vehicle_hits: int) -> dict[str, Any]:
    v = plugin.vehicles[vid]
    o = v.outcome
    t = v.log.column("t_s")
    front = plugin.settings.profile.geometry.front_m - plugin.settings.config.r_p_m
    moving = [(tc, pid, sp, a) for tc, pid, sp, a in o.contacts if sp > STANDSTILL_MPS]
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
        "frontal_contacts": sum(a >= front for *_, a in moving),
        "impact_speeds_kmh": " ".join(f"{mps_to_kmh(sp):.1f}" for _, _, sp, _ in moving),
        "contact_peds": " ".join(pid for _, pid, _, _ in moving),
        "vehicle_collisions": vehicle_hits,
        "clamped_steps": v.clamped,
        "near_peds": " ".join(
            sorted(p for p, d in o.min_distance_by_ped_m.items() if d <= WARRANTED_M)
        ),
    }


@dataclass(frozen=True, slots=True)
class SuiteSize:
    """How much of the suite to run: intersection seeds, egos per intersection simulation
    (of 12; all 12: about 0.17 h of unassisted driving per seed), Braunschweig egos with
    striping walkers (about 86 s of driving each) and with JuPedSim (0: none)."""

    seeds: int = 1
    int_egos: int = 4
    bs_egos: int = 6
    jps_egos: int = 0
    int_end_s: float | None = None
    """End [s] of the intersection's simulations (None: when the last ego has left)."""

    def label(self) -> str:
        text = (
            f"--seeds {self.seeds} --int-egos {self.int_egos} --bs-egos {self.bs_egos} "
            f"--jps-egos {self.jps_egos}"
        )
        return text if self.int_end_s is None else f"{text} --int-end {self.int_end_s!r}"


QUICK = SuiteSize()
"""``make traffic``: a few minutes on 2 cores (results/traffic/quick/); JuPedSim only in the
full suite (SUMO with JuPedSim runs the Braunschweig scenario at about 2x real time at 0.01 s,
from its start at 54000 s, whatever the number of egos)."""
FULL = SuiteSize(seeds=6, int_egos=12, bs_egos=56, jps_egos=12)
"""``make traffic FULL=1``: at least an hour of unassisted driving per network."""


def suite(size: SuiteSize = QUICK) -> list[TrafficRun]:
    """The simulations of ``size``, every controller on each: JuPedSim (the slowest) first,
    then Braunschweig, then the intersection seed by seed (a suite stopped early has whole
    seeds). A network with 0 egos is left out."""
    sims = [TrafficRun("braunschweig", 1, c, "jupedsim", size.jps_egos) for c in CONTROLLERS]
    sims = sims if size.jps_egos else []
    if size.bs_egos:
        sims += [TrafficRun("braunschweig", 1, c, "striping", size.bs_egos) for c in CONTROLLERS]
    sims += [
        TrafficRun("intersection", s, c, "striping", size.int_egos, size.int_end_s)
        for s in range(1, size.seeds + 1)
        for c in CONTROLLERS
    ]
    return sims


ROWS_FILE = "egos.csv"
"""One simulation's rows (one per ego) in its unit folder."""


def label(tr: TrafficRun) -> str:
    """A simulation's name (its folder under ``runs/`` adds the key's first digits)."""
    end = "" if tr.t_end_s is None else f"_to{tr.t_end_s:g}s"
    return f"{tr.network}_{tr.ped_model}_s{tr.seed}_{tr.egos}egos_{tr.controller}{end}"


def sim_inputs(run: Any, network: str, module: str) -> dict[str, Any]:
    """Everything that determines one simulation of the traffic or fleet study
    (:mod:`iwb.study`): the ``run``'s fields (a dataclass), the model, the study ``module``'s
    source, the SUMO version, the ego profile's content and the ``network``'s input files
    (the intersection's net; Braunschweig's configuration and every file it names)."""
    files: dict[str, str] = {}
    if network == "intersection":
        files = {"net": file_sha256(nets.net_path("intersection"))}
    elif network == "braunschweig":
        files = sumocfg_inputs(braunschweig_config())
    return {
        "run": asdict(run),
        **common_inputs(module),
        "profile": profile_inputs(DEFAULT_PROFILE),
        "files": files,
    }


def unit_inputs(tr: TrafficRun) -> dict[str, Any]:
    """Everything that determines one simulation (:func:`sim_inputs`)."""
    return sim_inputs(tr, tr.network, "iwb.experiments.traffic")


def units(size: SuiteSize = QUICK) -> list[Unit[TrafficRun]]:
    """The keyed simulations of ``size`` (:func:`suite`)."""
    return [Unit(label(tr), tr, unit_inputs(tr)) for tr in suite(size)]


EGO_ROWS_TABLE = Table(
    "egos.csv",
    schema(
        "network:text ped_model:text seed:text controller:text ego:text drive_s:text "
        "end_reason:text activations:text triggers:text contacts_moving:text frontal_contacts:text "
        "impact_speeds_kmh:text contact_peds:text vehicle_collisions:text clamped_steps:text "
        "near_peds:text"
    ),
    missing="none",
)
"""One simulation's rows (its unit folder), read as text."""


def _run_one(args: tuple[TrafficRun, Path]) -> dict[str, Any]:
    """Run one simulation and write its rows to ``folder/egos.csv`` (a worker); returns its
    status row (a failure is an error line, no rows)."""
    tr, folder = args
    try:
        rows = run_simulation(tr)
    except Exception as exc:  # one failed simulation must not stop the suite
        return {"status": "error", "error": f"{type(exc).__name__}: {exc}".splitlines()[0]}
    pd.DataFrame(rows).to_csv(folder / ROWS_FILE, index=False, lineterminator="\n")
    return {"status": "ok", "error": "", "egos": len(rows)}


def run_traffic(
    out_dir: Path = OUT_DIR / "quick", *, size: SuiteSize = QUICK, workers: int = 2
) -> pd.DataFrame:
    """Run the suite and write the tables, the summary and the plot; returns the summary
    (:func:`run_traffic_report`)."""
    return run_traffic_report(out_dir, size=size, workers=workers)[0]


def run_traffic_report(
    out_dir: Path = OUT_DIR / "quick", *, size: SuiteSize = QUICK, workers: int = 2
) -> tuple[pd.DataFrame, UnitReport]:
    """Run the suite (a simulation whose folder under ``runs/`` holds its current key is
    reused; the folder is locked while it runs) and write the tables, the summary and the
    plot; returns the summary and what was reused. A simulation that fails is reported and
    left out (its twin comparison then has no row)."""
    with study_lock(out_dir, "traffic"):
        store = FolderStore(out_dir / "runs")
        todo = units(size)
        report = run_units(
            todo, store, _run_one, name="traffic", noun="simulations", workers=workers, verbose=True
        )
        frames = [
            EGO_ROWS_TABLE.read(store.folder(u) / ROWS_FILE)
            for u, row in zip(todo, report.rows, strict=True)
            if row.get("status") == "ok"
        ]
        if not frames:
            raise BatchError(f"no simulation finished ({report.failed[0]})")
        summary = _write_tables(out_dir, frames, size, report.failed)
    return summary, report


EGOS_TABLE = Table(
    "egos.csv",
    schema(
        "network:str ped_model:str seed:int controller:str ego:str drive_s:float end_reason:str "
        "activations:int triggers:str contacts_moving:int frontal_contacts:int "
        "impact_speeds_kmh:str contact_peds:str vehicle_collisions:int clamped_steps:int "
        "near_peds:str warranted:int time_lost_s:float"
    ),
)
"""One row per ego of the suite."""

SUMMARY_TABLE = Table(
    "summary.csv",
    schema(
        "network:str ped_model:str controller:str egos:int not_left:int hours:float "
        "activations:int warranted:int unwarranted:int unwarranted_per_h:float contacts_moving:int "
        "frontal_contacts:int max_impact_kmh:float vehicle_collisions:int clamped_steps:int "
        "time_lost_s_per_h:float"
    ),
)
"""Per network, walkers and controller."""


def _write_tables(
    out_dir: Path, frames: list[pd.DataFrame], size: SuiteSize, failed: Sequence[str]
) -> pd.DataFrame:
    """``egos.csv``, ``summary.csv``, ``SUMMARY.md`` and the plot from the simulations' rows."""
    egos = pd.concat(frames, ignore_index=True)
    for col in (
        "seed",
        "activations",
        "contacts_moving",
        "frontal_contacts",
        "vehicle_collisions",
        "clamped_steps",
    ):
        egos[col] = egos[col].astype(int)
    egos["drive_s"] = egos["drive_s"].astype(float)
    egos = egos.sort_values(["network", "ped_model", "seed", "controller", "ego"], kind="stable")
    egos = _warranted(egos)
    to_csv_atomic(egos, out_dir / "egos.csv")
    summary = summarise(egos)
    to_csv_atomic(summary, out_dir / "summary.csv")
    write_atomic(out_dir / "SUMMARY.md", summary_markdown(summary, size, failed))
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
        triggers = str(r["triggers"]).split()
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
        speeds = [float(x) for s in g.impact_speeds_kmh for x in str(s).split()]
        rows.append(
            {
                "network": net,
                "ped_model": model,
                "controller": ctrl,
                "egos": len(g),
                "not_left": int((g.end_reason == "end time").sum()),
                "hours": round(hours, 3),
                "activations": int(g.activations.sum()),
                "warranted": int(g.warranted.sum()),
                "unwarranted": unwarranted,
                "unwarranted_per_h": round(unwarranted / hours, 1) if hours else math.nan,
                "contacts_moving": int(g.contacts_moving.sum()),
                "frontal_contacts": int(g.frontal_contacts.sum()),
                "max_impact_kmh": round(max(speeds), 1) if speeds else 0.0,
                "vehicle_collisions": int(g.vehicle_collisions.sum()),
                "clamped_steps": int(g.clamped_steps.sum()),
                "time_lost_s_per_h": round(float(g.time_lost_s.sum()) / hours, 1)
                if hours
                else math.nan,
            }
        )
    return pd.DataFrame(rows)


def summary_markdown(
    summary: pd.DataFrame, size: SuiteSize | None = None, failed: Sequence[str] = ()
) -> str:
    cols: Sequence[str] = list(summary.columns)
    lines = [
        "# Real SUMO traffic: activations and contacts per hour of driving",
        "",
    ]
    if size is not None:
        lines += [f"Suite: `python -m iwb.experiments.traffic {size.label()}`.", ""]
    lines += ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in summary.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in cols) + " |")
    lines += [
        "",
        f"Warranted: the unassisted twin's same ego came within {WARRANTED_M} m of the "
        "triggering pedestrian. Contacts while moving: ego speed above standstill; frontal: "
        "the pedestrian's centre at most r_p behind the front bumper line (the others walked "
        "into the car's side). Vehicle collisions: SUMO's collisions of an ego with another "
        "vehicle. Hours: time in the network, stops included; not left: egos still in the "
        "network at the simulation's end (held at a crossing by the drive-off check while walkers "
        "keep coming, or stuck in SUMO's traffic as in the twin). Clamped "
        "steps: pedestrian estimates above the controller's bound (0: none ever reached it). "
        "Time lost: against the twin, for egos that left the network in "
        "both.",
        "",
    ]
    if failed:
        lines += ["Failed simulations (left out):", ""] + [f"- {f}" for f in failed] + [""]
    return "\n".join(lines)


@study_main("traffic")
def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwb.experiments.traffic [--full | --seeds N --int-egos N --bs-egos N
    --jps-egos N --int-end S] [--workers N] [--out DIR]``."""
    import argparse

    parser = argparse.ArgumentParser(prog="iwb-traffic", description=__doc__)
    parser.add_argument("--full", action="store_true", help="an hour of driving per network")
    parser.add_argument("--seeds", type=int, default=None)
    parser.add_argument("--int-egos", type=int, default=None)
    parser.add_argument("--bs-egos", type=int, default=None)
    parser.add_argument("--jps-egos", type=int, default=None)
    parser.add_argument("--int-end", type=float, default=None, help="intersection end [s]")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)
    base = FULL if args.full else QUICK
    size = SuiteSize(
        base.seeds if args.seeds is None else args.seeds,
        base.int_egos if args.int_egos is None else args.int_egos,
        base.bs_egos if args.bs_egos is None else args.bs_egos,
        base.jps_egos if args.jps_egos is None else args.jps_egos,
        base.int_end_s if args.int_end is None else args.int_end,
    )
    custom = size != QUICK
    out = args.out if args.out is not None else (OUT_DIR if custom else OUT_DIR / "quick")
    summary, report = run_traffic_report(out, size=size, workers=args.workers)
    print(summary_markdown(summary, size, report.failed))
    print(report.line())
    return 0


UNWARRANTED_PER_H = 2.0
"""Target: unwarranted activations per hour of driving with the route-aware prediction."""


def _verdict(value: float, target: float) -> str:
    """``met`` or by how much a target is missed."""
    return "met" if value <= target else f"missed by {md.num(value - target)}"


def _target_rows(df: pd.DataFrame) -> list[list[str]]:
    """The real-traffic targets per network and walkers (``df``: the summary with ``where``)."""
    rows = []
    for where, g in df.groupby("where", sort=True):
        r = g.set_index("controller")
        if "iwb_route" in r.index:
            u = float(r.unwarranted_per_h["iwb_route"])
            rows.append(
                [
                    f"unwarranted activations per hour, iwb_route, {where}",
                    f"<= {md.num(UNWARRANTED_PER_H)}",
                    f"{md.num(u)} ({int(r.unwarranted['iwb_route'])} in "
                    f"{r.hours['iwb_route']:.2f} h)",
                    _verdict(u, UNWARRANTED_PER_H),
                ]
            )
        for c in ("iwb", "iwb_route"):
            if c in r.index:
                f = int(r.frontal_contacts[c])
                rows.append(
                    [
                        f"frontal contacts while moving, {c}, {where}",
                        "0",
                        f"{f} (all contacts while moving: {int(r.contacts_moving[c])}; "
                        f"unassisted: {int(r.contacts_moving['none'])})",
                        _verdict(f, 0),
                    ]
                )
        if "none" in r.index:
            v = int(r.vehicle_collisions["none"])
            rows.append(
                [f"unassisted ego collisions with vehicles, {where}", "0", str(v), _verdict(v, 0)]
            )
    clamped = int(df.clamped_steps.sum())
    rows.append(
        [
            "steps with a pedestrian estimate above the controller's bound (all runs)",
            "0",
            str(clamped),
            _verdict(clamped, 0),
        ]
    )
    return rows


def _per_controller(df: pd.DataFrame) -> list[list[str]]:
    """One row per network / walkers and controller of the summary."""
    per = []
    for where, g in df.groupby("where", sort=True):
        for _, r in g.iterrows():
            per.append(
                [
                    str(where),
                    str(r.controller),
                    f"{int(r.egos)} ({int(r.not_left)})",
                    f"{r.hours:.2f}",
                    str(int(r.activations)),
                    f"{int(r.unwarranted)} ({md.num(float(r.unwarranted_per_h))}/h)",
                    f"{int(r.contacts_moving)} / {int(r.frontal_contacts)}",
                    md.num(float(r.max_impact_kmh)),
                    str(int(r.vehicle_collisions)),
                    md.num(float(r.time_lost_s_per_h)),
                ]
            )
    return per


def readme_block(results_dir: Path) -> str:
    """The real-traffic targets (measured, met or missed by how much) and the per-controller
    table of ``make traffic FULL=1`` (results/traffic/summary.csv)."""
    b = "traffic"
    df = md.read_results(results_dir, "traffic/summary.csv", b, SUMMARY_TABLE)
    summary = md.results_file(results_dir, "traffic/SUMMARY.md", b).read_text()
    suite = next((ln for ln in summary.splitlines() if ln.startswith("Suite:")), "")
    df["where"] = df.network + " / " + df.ped_model
    head = ["target", "goal", "measured", ""]
    per_head = [
        "network / walkers",
        "controller",
        "egos (not left)",
        "hours",
        "activations",
        "unwarranted",
        "contacts / frontal",
        "max impact km/h",
        "vehicle collisions",
        "time lost s/h",
    ]
    return md.paragraphs(
        f"{suite} Targets:",
        md.md_table(head, _target_rows(df)),
        "Per controller (`results/traffic/summary.csv`, one row per ego in `egos.csv`):",
        md.md_table(per_head, _per_controller(df)),
    )


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: frontal contacts while moving per network and controller."""
    tr = md.read_results(results_dir, "traffic/summary.csv", "headline", SUMMARY_TABLE)
    tr["where"] = tr.network + " / " + tr.ped_model
    cells = []
    for where, g in tr.groupby("where", sort=True):
        r = g.set_index("controller").frontal_contacts
        cells.append(
            f"{where} {' / '.join(str(int(r[c])) for c in ('iwb', 'iwb_route', 'none') if c in r)}"
        )
    return md.headline(
        "real SUMO traffic: frontal contacts while moving, iwb / iwb_route / unassisted",
        "; ".join(cells),
        "Real SUMO traffic",
    )


STUDY = Study(
    "traffic",
    tables=(EGO_ROWS_TABLE, EGOS_TABLE, SUMMARY_TABLE),
    blocks={"traffic": readme_block},
    headline=headline_rows,
)
"""Egos in real SUMO traffic."""


if __name__ == "__main__":
    raise SystemExit(main())
