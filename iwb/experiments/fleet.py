"""Penetration-rate study (``make fleet``): what the recommended AEB (``iwb_safe`` on
``sumo_ego_aeb``, docs/recommended.md) does for a whole network when 0, 10, 25, 50 or 100 % of
the cars have it (docs/fleet.md).

Two networks: the project's ``intersection`` with walker flows (12 person flows, 12 vehicle
flows: every movement) and SUMO's Braunschweig research intersection
(``tools/game/fokr_bs_demo.sumocfg`` from the installed SUMO package, real-data demand). In every
simulation :data:`BLIND_SHARE` of all passenger cars have pedestrian-blind drivers (drawn from
the seed, the same cars at every penetration), so there are conflicts to avoid; the equipped
cars are drawn independently and nested (those equipped at 10 % are equipped at 25 %, ...).
Every other car's driver is attentive with eyes-off-road lapses (:data:`LAPSES`; equipped ones
alert after an activation; docs/sumo.md section 1.2), the same lapses at every penetration.
Every vehicle-person encounter of every car is measured (:mod:`iwb.core.ssm`).

Per simulation and per level: contacts while moving and conflicts (min TTC < 1.5 s or min
distance < 0.5 m) per 1000 vehicle-km, brake activations and unwarranted ones (the same car in
the 0 % run of the same seed never came within :data:`WARRANTED_M` of the trigger) per equipped
vehicle-hour, mean time loss per vehicle (SUMO's tripinfo ``timeLoss``). Writes
``results/fleet/{sims,levels}.csv``, ``SUMMARY.md``, ``fleet.png`` and per simulation
``runs/<sim>-<key>/{trips,equipped,encounters,row}.csv`` plus the SUMO-SSM-style ``ssm.xml``
and its key record ``key.json`` (:mod:`iwb.study`: a simulation is run again only when
something that determines it changed).
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import math
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from iwb.batch import BatchError
from iwb.bench import BENCH_TABLE
from iwb.core.params import STANDSTILL_MPS, load_profile
from iwb.core.recommended import RECOMMENDED_CONTROLLER
from iwb.core.ssm import SSMSpec
from iwb.experiments import markdown as md
from iwb.experiments.traffic import PROFILE, braunschweig_config, sim_inputs
from iwb.paths import project_dir
from iwb.study import (
    FolderStore,
    Study,
    Unit,
    UnitReport,
    run_units,
    study_lock,
    study_main,
    to_csv_atomic,
    write_atomic,
)
from iwb.sumo import nets
from iwb.sumo.adapter import EyesOffRoad
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.demand import write_intersection_vehicles, write_intersection_walkers
from iwb.sumo.fleet import EquipPolicy, FleetPlugin
from iwb.tables import Table, schema

OUT_DIR = project_dir("results") / "fleet"
LEVELS = (0.0, 0.10, 0.25, 0.50, 1.0)
"""Penetration rates (share of passenger cars equipped)."""
BLIND_SHARE = 0.25
"""Share of all passenger cars whose drivers are pedestrian-blind (equipped or not)."""
LAPSES = EyesOffRoad()
"""The other drivers' eyes-off-road episodes (drawn per vehicle from the run's seed)."""
WARRANTED_M = 0.5
"""An activation is warranted when the car, in the 0 % run, came this close [m] to the trigger."""
CONFLICT_TTC_S = 1.5
CONFLICT_DISTANCE_M = 0.5
KEEP_ENCOUNTER_M = 3.0
"""Encounters written per simulation: conflicts of the SSM's thresholds, or nearer than this."""
WALKER_PERIOD_S = 5.0
"""Intersection: one walker per person flow every 5 s (2.4 walkers/s; about 300 walkers on
the network after 2 min)."""
VEHICLE_PERIOD_S = 40.0
"""Intersection: one car per vehicle flow every 40 s (1,080 cars/h in all)."""
NETWORKS = ("intersection", "braunschweig")


@dataclass(frozen=True, slots=True)
class FleetRun:
    """One simulation of the study."""

    network: str
    seed: int
    penetration: float
    t_begin_s: float
    t_end_s: float
    blind_share: float = BLIND_SHARE
    controller: str = RECOMMENDED_CONTROLLER

    @property
    def label(self) -> str:
        """A name for humans (the unit's folder adds its key's first digits; the key, not
        the name, decides what is reused)."""
        return (
            f"{self.network}_s{self.seed}_p{round(100 * self.penetration):03d}_"
            f"{self.controller}_{self.t_begin_s:g}-{self.t_end_s:g}"
        )


@dataclass(frozen=True, slots=True)
class StudySize:
    """Seeds and simulated windows [s] per network."""

    int_seeds: int = 3
    int_end_s: float = 120.0
    bs_seeds: int = 2
    bs_begin_s: float = 54000.0
    bs_end_s: float = 54240.0
    levels: tuple[float, ...] = LEVELS

    def label(self) -> str:
        shares = " ".join(f"{p:g}" for p in self.levels)
        levels = "" if self.levels == LEVELS else f" --levels {shares}"
        return (
            f"--int-seeds {self.int_seeds} --int-end {self.int_end_s:g} --bs-seeds "
            f"{self.bs_seeds} --bs-window {self.bs_begin_s:g} {self.bs_end_s:g}{levels}"
        )


DEFAULT = StudySize()
"""``make fleet``: 25 simulations, about 16 min on 2 cores (the intersection's first 120 s,
walkers building up to about 300; Braunschweig 15:00-15:04, walkers from 15:02:19)."""
FULL = StudySize(int_seeds=0, bs_seeds=1, bs_end_s=57600.0, levels=(0.0, 0.25))
"""``make fleet FULL=1``: SUMO's Braunschweig hour (15:00-16:00, up to ~100 passenger cars
at once) at 25 % equipped, and at 0 % (the yardstick of warranted activations), seed 1: two
simulations, one per core (their wall time: docs/fleet.md). More seeds, levels or the
intersection: ``--bs-seeds``, ``--levels``, ``--int-seeds``."""


def study(size: StudySize = DEFAULT) -> list[FleetRun]:
    """Every simulation of ``size``: Braunschweig (the slowest) first."""
    runs = [
        FleetRun("braunschweig", s, p, size.bs_begin_s, size.bs_end_s)
        for s in range(1, size.bs_seeds + 1)
        for p in size.levels
    ]
    runs += [
        FleetRun("intersection", s, p, 0.0, size.int_end_s)
        for s in range(1, size.int_seeds + 1)
        for p in size.levels
    ]
    return runs


def _sumo_run(fr: FleetRun, tmp: Path, tripinfo: Path) -> SumoRun:
    extra = ["--tripinfo-output", str(tripinfo), "--tripinfo-output.write-unfinished", "true"]
    if fr.network == "intersection":
        g = load_profile(PROFILE).geometry
        walkers = write_intersection_walkers(
            tmp / "walkers.rou.xml", WALKER_PERIOD_S, 0.0, fr.t_end_s
        )
        cars = write_intersection_vehicles(
            tmp / "cars.rou.xml",
            VEHICLE_PERIOD_S,
            0.0,
            fr.t_end_s,
            g.front_m + g.rear_m,
            2.0 * g.half_width_m,
        )
        return SumoRun(
            net=nets.net_path("intersection"),
            routes=(walkers, cars),
            seed=fr.seed,
            extra_options=tuple(extra),
        )
    if fr.network == "braunschweig":
        extra += ["--begin", repr(fr.t_begin_s)]
        return SumoRun(sumocfg=braunschweig_config(), seed=fr.seed, extra_options=tuple(extra))
    raise ValueError(f"unknown fleet network {fr.network!r}: one of {', '.join(NETWORKS)}")


def _trips(path: Path, fleet: FleetPlugin) -> pd.DataFrame:
    """SUMO's tripinfo of every vehicle (unfinished ones included), with the fleet's draws."""
    rows = []
    for t in ET.parse(path).getroot().iter("tripinfo"):
        vid = t.get("id", "")
        d = fleet.departures.get(vid)
        rows.append(
            {
                "vehicle": vid,
                "vtype": t.get("vType", ""),
                "vclass": d.vclass if d is not None else "",
                "equipped": bool(d and d.equipped),
                "blind": bool(d and d.blind),
                "depart_s": float(t.get("depart", "nan")),
                "arrived": float(t.get("arrival", "-1")) >= 0.0,
                "route_m": float(t.get("routeLength", "0")),
                "duration_s": float(t.get("duration", "0")),
                "time_loss_s": float(t.get("timeLoss", "0")),
            }
        )
    return pd.DataFrame(rows).sort_values("vehicle", kind="stable").reset_index(drop=True)


TRIPS_TABLE = Table(
    "trips.csv",
    schema(
        "vehicle:text vtype:str vclass:str equipped:bool blind:bool depart_s:float arrived:bool "
        "route_m:float duration_s:float time_loss_s:float"
    ),
    missing="none",
)
"""A simulation's trips."""

EQUIPPED_TABLE = Table(
    "equipped.csv",
    schema(
        "vehicle:text vtype:str blind:bool t_depart_s:float equipped_s:float end_reason:str "
        "activations:int activation_times_s:str triggers:str contacts:int contact_speeds_kmh:str "
        "clamped_steps:int notices:int"
    ),
    missing="none",
)
"""A simulation's equipped cars."""

ENCOUNTERS_TABLE = Table(
    "encounters.csv",
    schema(
        "ego:text foe:text begin_s:float end_s:float min_distance_m:float t_min_distance_s:float "
        "min_distance_x_m:float min_distance_y_m:float min_ttc_s:float t_min_ttc_s:float "
        "min_ttc_x_m:float min_ttc_y_m:float min_ttc_speed_mps:float max_drac_mps2:float "
        "t_max_drac_s:float max_drac_x_m:float max_drac_y_m:float max_drac_speed_mps:float "
        "pet_s:float t_pet_s:float pet_x_m:float pet_y_m:float contact:bool t_contact_s:float "
        "impact_speed_mps:float sumo_contact:bool t_sumo_contact_s:float "
        "sumo_impact_speed_mps:float activations:int t_activations_s:str equipped:bool "
        "conflict:bool"
    ),
    missing="none",
)
"""A simulation's SSM encounters."""


def run_simulation(fr: FleetRun, out: Path) -> dict[str, Any]:
    """One simulation; writes ``out/{trips,equipped,encounters}.csv`` and ``ssm.xml``;
    returns its summary row (without the unwarranted count, which needs the 0 % run)."""
    logging.getLogger("iwb").setLevel(logging.ERROR)  # one notice per car would flood
    policy = EquipPolicy(
        share=fr.penetration,
        seed=fr.seed,
        controller=fr.controller,
        blind_share=fr.blind_share,
        lapses=dataclasses.replace(LAPSES, seed=fr.seed),
    )
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="iwb-fleet-") as tmp_name:
        tmp = Path(tmp_name)
        tripinfo = tmp / "tripinfo.xml"
        with Simulation(_sumo_run(fr, tmp, tripinfo)) as sim:
            fleet = FleetPlugin(sim.api, policy, profile=load_profile(PROFILE))
            fleet.begin()
            sim.add_step_listener(fleet)
            while sim.time_s < fr.t_end_s - 1e-9:
                sim.step()
            fleet.close()
        trips = _trips(tripinfo, fleet)
    equipped = pd.DataFrame(fleet.retired)
    if not equipped.empty:
        equipped = equipped.sort_values("vehicle", kind="stable")
    enc = fleet.ssm.table()
    spec = fleet.ssm.spec
    keep = enc[enc["conflict"] | (enc["min_distance_m"] < KEEP_ENCOUNTER_M)]
    trips.to_csv(out / "trips.csv", index=False, lineterminator="\n")
    equipped.to_csv(out / "equipped.csv", index=False, lineterminator="\n")
    keep.to_csv(out / "encounters.csv", index=False, lineterminator="\n", float_format="%.4f")
    fleet.ssm.write_xml(out / "ssm.xml")
    return sim_row(fr, trips, equipped, enc, spec)


def sim_row(
    fr: FleetRun, trips: pd.DataFrame, equipped: pd.DataFrame, enc: pd.DataFrame, spec: SSMSpec
) -> dict[str, Any]:
    """The measures of one simulation (docs/fleet.md)."""
    cars = trips[trips.vclass == "passenger"]
    vkm = float(trips.route_m.sum()) / 1000.0
    moving = enc[enc["contact"] & (enc["impact_speed_mps"] > STANDSTILL_MPS)]
    conflict = (enc["min_ttc_s"] < CONFLICT_TTC_S) | (enc["min_distance_m"] < CONFLICT_DISTANCE_M)
    sumo = enc[enc["sumo_contact"]]
    eq_h = float(equipped.equipped_s.sum()) / 3600.0 if not equipped.empty else 0.0
    acts = int(equipped.activations.sum()) if not equipped.empty else 0
    return {
        **{k: v for k, v in asdict(fr).items() if k != "blind_share"},
        "blind_share": fr.blind_share,
        "vehicles": len(trips),
        "cars": len(cars),
        "equipped": len(equipped),
        "vehicle_km": round(vkm, 3),
        "equipped_h": round(eq_h, 4),
        "encounters": len(enc),
        "ssm_conflicts": int(enc["conflict"].sum()),
        "contacts_moving": len(moving),
        "max_impact_kmh": round(float(moving.impact_speed_mps.max()) * 3.6, 1)
        if len(moving)
        else 0.0,
        "conflicts": int(conflict.sum()),
        "sumo_contacts": len(sumo),
        "sumo_contacts_found": int(sumo["contact"].sum()),
        "activations": acts,
        "mean_time_loss_s": round(float(trips.time_loss_s.mean()), 3) if len(trips) else math.nan,
        "mean_time_loss_equipped_s": round(float(trips[trips.equipped].time_loss_s.mean()), 3)
        if trips.equipped.any()
        else math.nan,
        "ttc_threshold_s": spec.ttc_threshold_s,
    }


ROW_FILE = "row.csv"
"""A simulation's summary row in its unit folder."""


ROW_TABLE = Table(
    "row.csv",
    schema(
        "network:str seed:int penetration:float t_begin_s:float t_end_s:float controller:str "
        "blind_share:float vehicles:int cars:int equipped:int vehicle_km:float equipped_h:float "
        "encounters:int ssm_conflicts:int contacts_moving:int max_impact_kmh:float conflicts:int "
        "sumo_contacts:int sumo_contacts_found:int activations:int mean_time_loss_s:float "
        "mean_time_loss_equipped_s:float ttc_threshold_s:float"
    ),
)
"""A simulation's summary row in its unit folder."""


def _run_one(args: tuple[FleetRun, Path]) -> dict[str, Any]:
    """One simulation into folder ``out`` (a worker): its files and ``row.csv``; returns the
    row with ``status`` and ``error``."""
    fr, out = args
    try:
        row = run_simulation(fr, out)
        pd.DataFrame([row]).to_csv(out / ROW_FILE, index=False, lineterminator="\n")
        row.update(status="ok", error="")
    except Exception as exc:  # one failed simulation must not stop the study
        row = {
            **asdict(fr),
            "status": "error",
            "error": f"{type(exc).__name__}: {exc}".splitlines()[0],
        }
    return row


def _crashed(fr: FleetRun, why: str) -> dict[str, Any]:
    """The row of a simulation that killed its worker."""
    return {**asdict(fr), "status": "error", "error": why}


def unwarranted(
    sims: pd.DataFrame, runs: Sequence[FleetRun], folders: Mapping[FleetRun, Path]
) -> pd.DataFrame:
    """Add ``unwarranted``: activations whose trigger the same car never came within
    :data:`WARRANTED_M` of in the 0 % run of the same network and seed (``runs``: the
    simulation of each row of ``sims``; ``folders``: each finished simulation's folder)."""
    out = []
    missing = Path("/nonexistent")
    for fr in runs:
        eq = _read(folders[fr] / "equipped.csv", EQUIPPED_TABLE)
        twin = FleetRun(
            fr.network, fr.seed, 0.0, fr.t_begin_s, fr.t_end_s, fr.blind_share, fr.controller
        )
        twin_dir = folders.get(twin, missing)
        enc0 = _read(twin_dir / "encounters.csv", ENCOUNTERS_TABLE)
        near = set()
        if not enc0.empty:
            close = enc0[enc0.min_distance_m.astype(float) <= WARRANTED_M]
            near = set(zip(close.ego.astype(str), close.foe.astype(str), strict=True))
        n = 0
        for _, e in eq.iterrows() if not eq.empty else ():
            for trig in str(e.get("triggers", "")).split():
                n += (str(e.vehicle), trig) not in near
        out.append(n if (twin_dir / "encounters.csv").exists() else math.nan)
    return sims.assign(unwarranted=out)


def _read(path: Path, table: Table) -> pd.DataFrame:
    """A simulation's table file ``path`` (empty when there is none or it holds no header)."""
    if not path.exists() or path.stat().st_size == 0:
        return pd.DataFrame()
    try:
        return table.read(path)
    except pd.errors.EmptyDataError:
        return pd.DataFrame()


def rates(sims: pd.DataFrame) -> pd.DataFrame:
    """Per-simulation rates: per 1000 vehicle-km and per equipped vehicle-hour."""
    vkm = sims.vehicle_km.where(sims.vehicle_km > 0)
    eqh = sims.equipped_h.where(sims.equipped_h > 0)
    return sims.assign(
        contacts_per_1000vkm=(1000.0 * sims.contacts_moving / vkm).round(2),
        conflicts_per_1000vkm=(1000.0 * sims.conflicts / vkm).round(2),
        activations_per_eq_h=(sims.activations / eqh).round(2),
        unwarranted_per_eq_h=(sims.unwarranted / eqh).round(2),
    )


MEASURES = (
    "contacts_per_1000vkm",
    "conflicts_per_1000vkm",
    "activations_per_eq_h",
    "unwarranted_per_eq_h",
    "mean_time_loss_s",
)


def levels(sims: pd.DataFrame) -> pd.DataFrame:
    """One row per (network, penetration): mean, min and max over seeds of each measure, and
    totals."""
    rows = []
    for (net, p), g in sims.groupby(["network", "penetration"], sort=True):
        row: dict[str, Any] = {"network": net, "penetration": p, "seeds": len(g)}
        row["vehicle_km"] = round(float(g.vehicle_km.sum()), 2)
        row["equipped_h"] = round(float(g.equipped_h.sum()), 3)
        for col in ("contacts_moving", "conflicts", "activations", "unwarranted", "sumo_contacts"):
            row[col] = int(g[col].sum()) if g[col].notna().all() else math.nan
        for m in MEASURES:
            v = g[m].dropna()
            row[f"{m}_mean"] = round(float(v.mean()), 2) if len(v) else math.nan
            row[f"{m}_min"] = round(float(v.min()), 2) if len(v) else math.nan
            row[f"{m}_max"] = round(float(v.max()), 2) if len(v) else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def unit_inputs(fr: FleetRun) -> dict[str, Any]:
    """Everything that determines one simulation (:func:`iwb.experiments.traffic.sim_inputs`:
    its fields, exact times and ``blind_share`` included; the car profile's content sets the
    intersection's car sizes and every equipped car's IWB)."""
    return sim_inputs(fr, fr.network, "iwb.experiments.fleet")


def units(size: StudySize = DEFAULT) -> list[Unit[FleetRun]]:
    """The keyed simulations of ``size`` (:func:`study`)."""
    return [Unit(fr.label, fr, unit_inputs(fr)) for fr in study(size)]


def run_study(
    out_dir: Path = OUT_DIR,
    *,
    size: StudySize = DEFAULT,
    workers: int = 2,
    scheduler: str | None = None,
) -> pd.DataFrame:
    """Run the study and write its outputs; returns the per-level table
    (:func:`run_study_report`)."""
    return run_study_report(out_dir, size=size, workers=workers, scheduler=scheduler)[0]


SIMS_TABLE = Table(
    "sims.csv",
    schema(
        "network:str seed:int penetration:float t_begin_s:float t_end_s:float controller:str "
        "blind_share:float vehicles:int cars:int equipped:int vehicle_km:float equipped_h:float "
        "encounters:int ssm_conflicts:int contacts_moving:int max_impact_kmh:float conflicts:int "
        "sumo_contacts:int sumo_contacts_found:int activations:int mean_time_loss_s:float "
        "mean_time_loss_equipped_s:float ttc_threshold_s:float unwarranted:int "
        "contacts_per_1000vkm:float conflicts_per_1000vkm:float activations_per_eq_h:float "
        "unwarranted_per_eq_h:float"
    ),
)
"""One row per simulation."""

LEVELS_TABLE = Table(
    "levels.csv",
    schema(
        "network:str penetration:float seeds:int vehicle_km:float equipped_h:float "
        "contacts_moving:int conflicts:int activations:int unwarranted:int sumo_contacts:int "
        "contacts_per_1000vkm_mean:float contacts_per_1000vkm_min:float "
        "contacts_per_1000vkm_max:float conflicts_per_1000vkm_mean:float "
        "conflicts_per_1000vkm_min:float conflicts_per_1000vkm_max:float "
        "activations_per_eq_h_mean:float activations_per_eq_h_min:float "
        "activations_per_eq_h_max:float unwarranted_per_eq_h_mean:float "
        "unwarranted_per_eq_h_min:float unwarranted_per_eq_h_max:float mean_time_loss_s_mean:float "
        "mean_time_loss_s_min:float mean_time_loss_s_max:float"
    ),
)
"""Per network and penetration level."""


def run_study_report(
    out_dir: Path = OUT_DIR,
    *,
    size: StudySize = DEFAULT,
    workers: int = 2,
    scheduler: str | None = None,
) -> tuple[pd.DataFrame, UnitReport]:
    """Run the study (a simulation whose folder under ``runs/`` holds its current key is
    reused; failed ones are reported, kept out of the tables, tried again next time; the
    folder is locked while it runs) and write the tables, the summary and the plot; returns
    the per-level table and what was reused."""
    with study_lock(out_dir, "fleet"):
        store = FolderStore(out_dir / "runs")
        todo = units(size)
        report = run_units(
            todo,
            store,
            _run_one,
            name="fleet",
            noun="simulations",
            workers=workers,
            scheduler=scheduler,
            crashed_of=_crashed,
            verbose=True,
        )
        done = [u for u, row in zip(todo, report.rows, strict=True) if row.get("status") == "ok"]
        if not done:
            raise BatchError(f"no simulation finished ({report.failed[0]})")
        frames = [ROW_TABLE.read(store.folder(u) / ROW_FILE) for u in done]
        folders = {u.task: store.folder(u) for u in done}
        table = pd.concat(frames, ignore_index=True)
        table = rates(unwarranted(table, [u.task for u in done], folders))
        table = table.sort_values(["network", "penetration", "seed"], kind="stable")
        to_csv_atomic(table, out_dir / "sims.csv")
        lv = levels(table)
        to_csv_atomic(lv, out_dir / "levels.csv")
        write_atomic(out_dir / "SUMMARY.md", summary_markdown(lv, size, report.failed))
        from iwb.experiments import plots

        plots.fleet_plot(out_dir / "sims.csv", out_dir / "fleet.png")
    return lv, report


def level_table_markdown(lv: pd.DataFrame) -> list[str]:
    """The per-level table as markdown lines (mean over seeds, [min, max] for the rates)."""
    head = [
        "network",
        "equipped",
        "seeds",
        "vehicle-km",
        "contacts",
        "contacts / 1000 vkm",
        "conflicts / 1000 vkm",
        "activations / eq. h",
        "unwarranted / eq. h",
        "time loss / vehicle [s]",
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]

    def cell(r: pd.Series, m: str) -> str:
        mean, lo, hi = r[f"{m}_mean"], r[f"{m}_min"], r[f"{m}_max"]
        if not math.isfinite(mean):
            return "-"
        return f"{mean:g} [{lo:g}, {hi:g}]"

    for _, r in lv.iterrows():
        lines.append(
            "| "
            + " | ".join(
                [
                    str(r.network),
                    f"{100 * r.penetration:.0f} %",
                    str(r.seeds),
                    f"{r.vehicle_km:g}",
                    str(r.contacts_moving),
                    *(cell(r, m) for m in MEASURES),
                ]
            )
            + " |"
        )
    return lines


def summary_markdown(lv: pd.DataFrame, size: StudySize, failed: Sequence[str] = ()) -> str:
    lines = [
        "# Fleets: the recommended AEB at 0-100 % penetration",
        "",
        f"Study: `python -m iwb.experiments.fleet {size.label()}`; equipped cars: "
        f"`{RECOMMENDED_CONTROLLER}` on `{PROFILE}`; "
        f"{100 * BLIND_SHARE:.0f} % of the passenger cars have pedestrian-blind drivers.",
        "",
        *level_table_markdown(lv),
        "",
        "Mean over seeds [min, max]. Contacts: vehicle-person contacts with the vehicle moving "
        "(SSM footprint distance <= 0); conflicts: encounters with min TTC < "
        f"{CONFLICT_TTC_S:g} s or min distance < {CONFLICT_DISTANCE_M:g} m (contacts included); "
        "activations: automatic brake onsets of the equipped cars; unwarranted: the same car in "
        f"the 0 % run of the seed never came within {WARRANTED_M:g} m of the trigger; time "
        "loss: SUMO's tripinfo timeLoss, mean over all vehicles (unfinished ones included).",
        "",
    ]
    if failed:
        lines += ["Failed simulations (left out):", ""] + [f"- {f}" for f in failed] + [""]
    return "\n".join(lines)


@study_main("fleet")
def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwb.experiments.fleet [--full] [--int-seeds N] [--int-end S]
    [--bs-seeds N] [--bs-window BEGIN END] [--levels P ...] [--workers N]
    [--scheduler ADDRESS | --dask] [--out DIR]``: each simulation a task, on a local process
    pool, an existing Dask scheduler or (``--dask``) a local Dask cluster of ``--workers``
    single-threaded workers."""
    import argparse

    parser = argparse.ArgumentParser(prog="iwb-fleet", description=__doc__)
    parser.add_argument("--full", action="store_true", help="the Braunschweig hour")
    parser.add_argument("--int-seeds", type=int, default=None)
    parser.add_argument("--int-end", type=float, default=None)
    parser.add_argument("--bs-seeds", type=int, default=None)
    parser.add_argument("--bs-window", type=float, nargs=2, default=None)
    parser.add_argument("--levels", type=float, nargs="+", default=None, help="shares, 0..1")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--scheduler", default=None, help="Dask scheduler address")
    parser.add_argument("--dask", action="store_true", help="run on a local Dask cluster")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)
    base = FULL if args.full else DEFAULT
    bs = args.bs_window or (base.bs_begin_s, base.bs_end_s)
    size = StudySize(
        base.int_seeds if args.int_seeds is None else args.int_seeds,
        base.int_end_s if args.int_end is None else args.int_end,
        base.bs_seeds if args.bs_seeds is None else args.bs_seeds,
        bs[0],
        bs[1],
        base.levels if args.levels is None else tuple(args.levels),
    )
    named = {DEFAULT: OUT_DIR, FULL: OUT_DIR / "full"}
    out = args.out if args.out is not None else named.get(size, OUT_DIR / "custom")
    with contextlib.ExitStack() as stack:
        scheduler = args.scheduler
        if args.dask and scheduler is None:
            from iwb.experiments.doe import dask_cluster

            scheduler = stack.enter_context(dask_cluster(args.workers))
        lv, report = run_study_report(out, size=size, workers=args.workers, scheduler=scheduler)
    print(summary_markdown(lv, size, report.failed))
    print(report.line())
    return 0


FLEET_OVERHEAD_PCT = 50.0
"""Target: IWB on the fleet adds at most this much [%] to SUMO's own step time."""


def readme_block(results_dir: Path) -> str:
    """The penetration study (``make fleet``, results/fleet/levels.csv and sims.csv): the
    contact targets and the per-level table; the scale figures from bench/bench.csv when
    ``make bench`` measured them."""
    b = "fleet"
    lv = md.read_results(results_dir, "fleet/levels.csv", b, LEVELS_TABLE)
    sims = md.read_results(results_dir, "fleet/sims.csv", b, SIMS_TABLE)
    summary = md.results_file(results_dir, "fleet/SUMMARY.md", b).read_text()
    head_line = next((ln for ln in summary.splitlines() if ln.startswith("Study:")), "")
    rows = []
    for net, g in lv.groupby("network", sort=True):
        g = g.sort_values("penetration")
        m = g.contacts_per_1000vkm_mean.to_numpy()
        hi = g.contacts_per_1000vkm_max.to_numpy()
        rises = [
            f"{100 * a:g} -> {100 * c:g} %"
            for a, c, x, y, top in zip(
                g.penetration[:-1], g.penetration[1:], m[:-1], m[1:], hi[:-1], strict=True
            )
            if y > x and y > top
        ]
        zero = g[g.penetration == 0.0].iloc[0]
        full = g.iloc[-1]
        rows.append(
            [
                f"contacts while moving fall with penetration, {net}",
                "monotonic within the seed spread",
                f"{md.num(zero.contacts_per_1000vkm_mean)} -> "
                f"{md.num(full.contacts_per_1000vkm_mean)} "
                f"per 1000 vkm ({int(zero.contacts_moving)} -> {int(full.contacts_moving)} "
                f"contacts, 0 -> {100 * full.penetration:g} %)",
                "no contacts at any level in this window (nothing to fall)"
                if not g.contacts_moving.any()
                else "met"
                if not rises
                else "missed: rises " + ", ".join(rises),
            ]
        )
    bench = results_dir / "bench" / "bench.csv"
    if bench.exists():
        bf = BENCH_TABLE.read(bench).set_index("metric")
        for net, pct in (("intersection", "100pct"), ("braunschweig", "25pct")):
            key = f"fleet_{net}_{pct}_overhead"
            if key in bf.index:
                over = float(bf.value[key])
                bare = float(bf.value[f"fleet_{net}_bare_step"])
                iwb = float(bf.value[f"fleet_{net}_{pct}_iwb_step"])
                ssm = float(bf.value[f"fleet_{net}_{pct}_ssm_step"])
                n_eq = float(bf.value[f"fleet_{net}_{pct}_equipped"])
                n_p = float(bf.value[f"fleet_{net}_persons"])
                rows.append(
                    [
                        f"IWB's cost over bare SUMO, {net}, {pct[:-3]} % equipped "
                        f"({n_eq:.0f} equipped cars, {n_p:.0f} persons on average; make bench)",
                        f"<= +{md.num(FLEET_OVERHEAD_PCT)} %",
                        f"+{over:.0f} % ({bare:.2f} -> {iwb:.2f} ms per step; with the SSM "
                        f"{ssm:.2f} ms)",
                        "met" if over <= FLEET_OVERHEAD_PCT else "missed",
                    ]
                )
    n_fail = summary.count("\n- ")
    return md.paragraphs(
        f"{head_line} {len(sims)} simulations ({n_fail} failed). Targets:",
        md.md_table(["target", "goal", "measured", ""], rows),
        "Per level (`results/fleet/levels.csv`; per simulation in `sims.csv`):",
        "\n".join(level_table_markdown(lv)),
    )


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: contacts while moving, no car and every car equipped."""
    lv = md.read_results(results_dir, "fleet/levels.csv", "headline", LEVELS_TABLE)
    fl = []
    for net, g in lv.groupby("network", sort=True):
        g = g.sort_values("penetration")
        lo, hi = g.iloc[0], g.iloc[-1]
        fl.append(f"{net} {int(lo.contacts_moving)} -> {int(hi.contacts_moving)}")
    return md.headline(
        "fleet: contacts while moving, no car -> every car equipped (sum over seeds)",
        "; ".join(fl),
        "Fleets",
    )


STUDY = Study(
    "fleet",
    tables=(TRIPS_TABLE, EQUIPPED_TABLE, ENCOUNTERS_TABLE, ROW_TABLE, SIMS_TABLE, LEVELS_TABLE),
    blocks={"fleet": readme_block},
    headline=headline_rows,
)
"""Fleets: penetration levels of equipped cars."""


if __name__ == "__main__":
    raise SystemExit(main())
