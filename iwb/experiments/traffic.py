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

import dataclasses
import math
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pandas as pd

from iwb.batch import BatchError, file_sha256
from iwb.core.contacts import EgoTrajectory, contact_verdict
from iwb.core.params import STANDSTILL_MPS, load_profile
from iwb.core.path import points_along
from iwb.core.record import Activation
from iwb.core.sensing import SensingSpec, load_sensing
from iwb.core.state import FloatArray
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
from iwb.sumo import generated, nets
from iwb.sumo.adapter import ATTENTIVE, EyesOffRoad, PedestrianBlind
from iwb.sumo.backend import Simulation, SumoRun, sumo_home
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.fleet import SUMO_LANE_CHANGE_MODE
from iwb.sumo.pipeline import EquippedVehicle
from iwb.sumo.plugin import DEFAULT_PROFILE, IWBPlugin
from iwb.sumo.sumocfg import departures, pick_egos
from iwb.tables import Table, schema

OUT_DIR = project_dir("results") / "traffic"
CONTROLLERS = ("none", "iwb", "iwb_route", "iwb_robust", "ttc1.5", "rss")
"""Compared on exactly the same simulations (``none`` is the twin), with the default driver."""
SENSED = ("iwb", "iwb_route", "iwb_robust", "ttc1.5", "rss")
"""Also run with realistic knowledge (:data:`ONBOARD`)."""
STRESS = ("none", "iwb", "iwb_route", "iwb_robust")
"""Also run with the stress test's always pedestrian-blind driver."""
DRIVERS = ("attentive", "pedestrian_blind")
"""The default driver (SUMO's, eyes-off-road lapses, alert after an activation) and the stress
test (SUMO's, always blind to pedestrians); both with SUMO's lane changes."""
KNOWLEDGE = ("truth", "onboard")
NETWORKS = ("intersection", "braunschweig", "grid")
PED_MODELS = ("striping", "jupedsim")
WARRANTED_M = 0.5
"""An activation is warranted when the unassisted twin comes this close [m] to its trigger."""
APPROACH_BINS = ("contact", "0-0.5m", "0.5-2m", ">2m")
"""The twin's closest approach to an activation's trigger (beyond the pedestrian's disc)."""
MATCH_M, MATCH_MPS = 1.0, 1.0
"""An activation is compared with the twin only while the ego's path still matches the
twin's: at the activation the twin's same ego is within MATCH_M [m] of the ego's front
bumper and MATCH_MPS [m/s] of its speed (the same place at the same time: nothing has made
them diverge yet, e.g. an earlier stop or another ego's)."""
TRACK_EVERY_S = 0.5
"""The twin's egos are sampled this often [s] for the comparison (linear in between)."""
MOVING_OFF_MPS, MOVING_OFF_S = 3.0, 5.0
"""An activation below MOVING_OFF_MPS [m/s] within MOVING_OFF_S [s] of a standstill is a
moving-off one."""
LOOP_WINDOW_S, LOOP_MAX = 10.0, 2
"""A brake loop: more than LOOP_MAX activations for one pedestrian within LOOP_WINDOW_S [s]."""
CLEAR_AHEAD_M, CLEAR_SIDE_M, CLEAR_FUTURE_S = 10.0, 1.0, 2.0
"""A stopped ego's way is clear when no person is within its half width + CLEAR_SIDE_M [m] of
its path's centre line over the CLEAR_AHEAD_M [m] beyond its front bumper, now or at constant
velocity within CLEAR_FUTURE_S [s] (checked every 0.1 s; the time held after that)."""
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
BS_FIRST_EGO_S = 54150.0
"""The first walker appears at 54139 s; egos are the passenger cars departing from here on."""
GRID_FIRST_EGO_S = 300.0
"""The generated grid's egos depart from here on (its demand starts at 0 s: 5 minutes of
warm-up fill it with about 40 cars and 140 walkers)."""
CFG_SLACK_S = 400.0
"""Simulated time [s] after the last ego's departure on a ``.sumocfg`` network (a crossing
takes about 90 s; the rest is for waiting at signals and for pedestrians)."""
ONBOARD_SENSING = project_dir("scenarios") / "sensing" / "radar_20hz.toml"
ONBOARD_DELAY_S = 0.1
"""Realistic knowledge: the shipped onboard sensor (latency, noise, dropouts, field of view,
occlusion by other vehicles) and a brake actuation delay [s] (the robustness study's)."""


@dataclass(frozen=True, slots=True)
class TrafficRun:
    """One simulation of the suite: a network (a name of :data:`NETWORKS`, or the stem of
    ``sumocfg``), a SUMO seed, a controller for every ego, the pedestrian model (``striping``
    or ``jupedsim``), the egos' share (a count), the driver (:data:`DRIVERS`) and the system's
    knowledge (:data:`KNOWLEDGE`)."""

    network: str
    seed: int
    controller: str
    ped_model: str
    egos: int
    t_end_s: float | None = None
    """Simulation end [s] (None: when the last ego has left, or a network's time limit)."""
    driver: str = "attentive"
    knowledge: str = "truth"
    sumocfg: str | None = None
    """Any SUMO configuration (``--sumocfg``): its first passenger cars departing from its
    first person's departure are the egos."""


def onboard_spec(seed: int) -> SensingSpec:
    """:data:`ONBOARD_SENSING` with the actuation delay :data:`ONBOARD_DELAY_S`, seeded."""
    spec = load_sensing(ONBOARD_SENSING)
    ego = dataclasses.replace(spec.ego, actuation_delay_s=ONBOARD_DELAY_S)
    return dataclasses.replace(spec, ego=ego, seed=seed)


def driver_spec(name: str, seed: int) -> PedestrianBlind:
    """The driver of :data:`DRIVERS` ``name`` (lapses drawn from ``seed``)."""
    if name == "attentive":
        lapses = dataclasses.replace(ATTENTIVE.lapses or EyesOffRoad(), seed=seed)
        return dataclasses.replace(ATTENTIVE, lapses=lapses, lane_change_mode=SUMO_LANE_CHANGE_MODE)
    if name == "pedestrian_blind":
        return PedestrianBlind(lane_change_mode=SUMO_LANE_CHANGE_MODE)
    raise ValueError(f"unknown driver {name!r}: one of {', '.join(DRIVERS)}")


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


def network_config(tr: TrafficRun) -> tuple[Path, float | None]:
    """The SUMO configuration of a ``.sumocfg`` network and its first ego departure [s]
    (None: the first person's)."""
    if tr.sumocfg is not None:
        return Path(tr.sumocfg), None
    if tr.network == "braunschweig":
        return braunschweig_config(), BS_FIRST_EGO_S
    if tr.network == "grid":
        path = generated.sumocfg_path("grid")
        if not path.exists():
            raise FileNotFoundError(f"the generated grid is not built (make nets): {path}")
        return path, GRID_FIRST_EGO_S
    raise ValueError(f"unknown traffic network {tr.network!r}: one of {', '.join(NETWORKS)}")


def _check(tr: TrafficRun) -> None:
    if tr.sumocfg is None and tr.network not in NETWORKS:
        raise ValueError(f"unknown traffic network {tr.network!r}: one of {', '.join(NETWORKS)}")
    if tr.ped_model not in PED_MODELS:
        raise ValueError(
            f"unknown pedestrian model {tr.ped_model!r}: one of {', '.join(PED_MODELS)}"
        )
    if tr.knowledge not in KNOWLEDGE:
        raise ValueError(f"unknown knowledge {tr.knowledge!r}: one of {', '.join(KNOWLEDGE)}")
    driver_spec(tr.driver, tr.seed)


def _setup(tr: TrafficRun, tmp: Path) -> tuple[SumoRun, list[str], float]:
    """The SUMO run, the egos and the end time [s] of one simulation."""
    extra = ("--pedestrian.model", "jupedsim") if tr.ped_model == "jupedsim" else ()
    if tr.network == "intersection" and tr.sumocfg is None:
        walkers = write_intersection_walkers(tmp / "walkers.rou.xml", WALKER_PERIOD_S, 0.0, 400.0)
        egos_file, egos = _intersection_routes(tmp / "egos.rou.xml", 20.0, EGO_GAP_S)
        run = SumoRun(
            net=nets.net_path("intersection"),
            routes=(walkers, egos_file),
            seed=tr.seed,
            extra_options=extra,
        )
        t_end = 20.0 + EGO_GAP_S * 12 + 90.0
        egos = egos[: tr.egos]
    else:
        cfg, first_s = network_config(tr)
        egos = pick_egos(cfg, tr.egos, from_s=first_s)
        departs = dict((vid, t) for t, vid in departures(cfg)[1])
        run = SumoRun(sumocfg=cfg, seed=tr.seed, extra_options=extra)
        t_end = max(departs[v] for v in egos) + CFG_SLACK_S
    return run, egos, tr.t_end_s if tr.t_end_s is not None else t_end


def run_simulation(tr: TrafficRun) -> dict[str, list[dict[str, Any]]]:
    """One simulation with every ego equipped: its rows by table (``egos``: one per ego,
    ``activations``, ``contacts``: one per contact while moving, ``track``: the twin's egos
    every :data:`TRACK_EVERY_S`)."""
    _check(tr)
    sensing = onboard_spec(tr.seed) if tr.knowledge == "onboard" else None
    with tempfile.TemporaryDirectory(prefix="iwb-traffic-") as tmp:
        run, egos, t_end = _setup(tr, Path(tmp))
        with Simulation(run) as sim:
            plugin = IWBPlugin(
                sim.api,
                None,
                log_pedestrians=False,
                colour=False,
                wait_s=1e9,
                driver=driver_spec(tr.driver, tr.seed),
                per_pedestrian=True,
                sense_range_m=SENSE_RANGE_M,
                adaptive_range=True,
                sensing=sensing,
            )
            for vid in egos:
                plugin.equip(vid, controller=tr.controller)
            plugin.begin()
            sim.add_step_listener(plugin)
            watch = EgoWatch(plugin, egos, track=tr.controller == "none")
            while not plugin.finished and sim.time_s < t_end:
                sim.step()
                watch.step(sim.api, sim.time_s)
            watch.finish(sim.time_s)
    return {
        "egos": [_ego_row(tr, vid, plugin, watch) for vid in egos],
        "activations": [r for vid in egos for r in _activation_rows(tr, vid, plugin, watch)],
        "contacts": [r for vid in egos for r in _contact_rows(tr, vid, plugin)],
        "track": [{**_key(tr), **row} for row in watch.track or ()],
    }


DIRECTIONS = {"s": "straight", "l": "left", "L": "left", "r": "right", "R": "right", "t": "u-turn"}
"""SUMO's link directions -> manoeuvres."""


def manoeuvre(api: ModuleType, vehicle_id: str) -> str:
    """The manoeuvre at the vehicle's next (or current) junction: the direction of the link
    from its route's current edge to the next (straight at the route's end)."""
    route, i = api.vehicle.getRoute(vehicle_id), int(api.vehicle.getRouteIndex(vehicle_id))
    if i < 0 or i + 1 >= len(route):
        return "straight"
    edge, nxt = route[i], route[i + 1]
    for k in range(int(api.edge.getLaneNumber(edge))):
        for link in api.lane.getLinks(f"{edge}_{k}"):
            if str(link[0]).rpartition("_")[0] == nxt:
                return DIRECTIONS.get(str(link[6]), "straight")
    return "straight"


class EgoWatch:
    """What the study observes of its egos besides their outcomes, after every step: each
    activation's manoeuvre and place, how long a stopped ego is held once its way is clear
    (:data:`CLEAR_AHEAD_M`), SUMO's collisions with other vehicles and, for the twin, the egos'
    places every :data:`TRACK_EVERY_S`."""

    def __init__(self, plugin: IWBPlugin, egos: Sequence[str], track: bool) -> None:
        self.plugin, self.egos = plugin, list(egos)
        self.acts: dict[str, list[tuple[str, float, float]]] = {v: [] for v in egos}
        """Per ego, per activation: (manoeuvre, front x m, front y m)."""
        self.held_clear: dict[str, dict[int, float]] = {v: {} for v in egos}
        """Per ego, by activation: time [s] its stop was held after its way became clear."""
        self.vehicle_hits: dict[str, set[str]] = {v: set() for v in egos}
        self.track: list[dict[str, Any]] | None = [] if track else None
        self._clear_since: dict[str, tuple[int, float | None]] = {}
        self._next_track_s = -math.inf
        self._next_clear_s = -math.inf

    def step(self, api: ModuleType, t_s: float) -> None:
        present = set(api.vehicle.getIDList())
        for vid in self.egos:
            v = self.plugin.vehicles[vid]
            new = v.outcome.activations[len(self.acts[vid]) :]
            for _ in new:
                x, y = api.vehicle.getPosition(vid) if vid in present else (math.nan, math.nan)
                self.acts[vid].append((manoeuvre(api, vid), float(x), float(y)))
        self._vehicle_collisions(api)
        if t_s >= self._next_clear_s - 1e-9:
            self._next_clear_s = t_s + 0.1
            self._held(api, t_s, present)
        if self.track is not None and t_s >= self._next_track_s - 1e-9:
            self._next_track_s = t_s + TRACK_EVERY_S
            for vid in sorted(present & set(self.egos)):
                x, y = api.vehicle.getPosition(vid)
                v_mps = float(api.vehicle.getSpeed(vid))
                self.track.append(
                    {"ego": vid, "t_s": round(t_s, 2), "x_m": round(float(x), 3),
                     "y_m": round(float(y), 3), "v_mps": round(v_mps, 3)}
                )  # fmt: skip

    def _vehicle_collisions(self, api: ModuleType) -> None:
        """This step's collisions between an ego and another vehicle."""
        cols = self.plugin.collisions_now
        if not cols:
            return
        persons = set(api.person.getIDList())
        for c in cols:
            for ego, other in ((c.collider, c.victim), (c.victim, c.collider)):
                if ego in self.vehicle_hits and other not in persons:
                    self.vehicle_hits[ego].add(str(other))

    def _held(self, api: ModuleType, t_s: float, present: set[str]) -> None:
        """Track, for egos stopped by the automatic brake, since when their way is clear."""
        stopped = [
            vid
            for vid in self.egos
            if vid in present and self.plugin.vehicles[vid].act.driver.stopped
        ]
        for vid in list(self._clear_since):
            if vid not in stopped:  # handed back (or gone): the hold is over
                i, since = self._clear_since.pop(vid)
                self.held_clear[vid][i] = 0.0 if since is None else t_s - since
        if not stopped:
            return
        persons = _persons(api)
        for vid in stopped:
            clear = _way_clear(api, self.plugin.vehicles[vid], persons)
            i = len(self.plugin.vehicles[vid].outcome.activations) - 1
            since = self._clear_since.get(vid, (i, None))[1]
            self._clear_since[vid] = (i, (since if since is not None else t_s) if clear else None)

    def finish(self, t_s: float) -> None:
        """Close the holds still running at the end."""
        for vid, (i, since) in self._clear_since.items():
            self.held_clear[vid][i] = 0.0 if since is None else t_s - since
        self._clear_since = {}


def _persons(api: ModuleType) -> FloatArray:
    """(N, 4) every person's x, y [m] and velocity vx, vy [m/s]."""
    rows = []
    for pid in api.person.getIDList():
        x, y = api.person.getPosition(pid)
        v = float(api.person.getSpeed(pid))
        a = math.radians(90.0 - float(api.person.getAngle(pid)))
        rows.append((float(x), float(y), v * math.cos(a), v * math.sin(a)))
    return np.array(rows, dtype=np.float64).reshape(-1, 4)


def _way_clear(api: ModuleType, vehicle: EquippedVehicle, persons: FloatArray) -> bool:
    """No person near the stopped vehicle's path ahead, now or soon (:data:`CLEAR_AHEAD_M`)."""
    g = vehicle.recorder.geometry
    rule = vehicle.act.restart
    path = rule.path(api, g.front_m + CLEAR_AHEAD_M) if rule is not None else None
    if path is None or not persons.shape[0]:
        return True
    s = np.arange(g.front_m, g.front_m + CLEAR_AHEAD_M + 1e-9, 0.5)
    px, py = points_along(path, s)
    reach = g.half_width_m + CLEAR_SIDE_M
    for dt in (0.0, 0.5 * CLEAR_FUTURE_S, CLEAR_FUTURE_S):
        qx = persons[:, 0] + persons[:, 2] * dt
        qy = persons[:, 1] + persons[:, 3] * dt
        d = np.hypot(qx[:, None] - px[None, :], qy[:, None] - py[None, :])
        if (d <= reach).any():
            return False
    return True


def _key(tr: TrafficRun) -> dict[str, Any]:
    """The columns that name a simulation's rows."""
    return {
        "network": tr.network,
        "ped_model": tr.ped_model,
        "driver": tr.driver,
        "knowledge": tr.knowledge,
        "seed": tr.seed,
        "controller": tr.controller,
    }


def _loop_max(acts: Sequence[Activation]) -> int:
    """The most activations for one pedestrian within :data:`LOOP_WINDOW_S`."""
    best = 0
    for i, a in enumerate(acts):
        same = [b for b in acts[i:] if b.trigger_id == a.trigger_id]
        best = max(best, sum(b.t_onset_s - a.t_onset_s <= LOOP_WINDOW_S for b in same))
    return best


def _ego_row(tr: TrafficRun, vid: str, plugin: IWBPlugin, watch: EgoWatch) -> dict[str, Any]:
    v = plugin.vehicles[vid]
    o = v.outcome
    t = v.log.column("t_s")
    front = v.recorder.geometry.front_m - plugin.settings.config.r_p_m
    moving = [(tc, pid, sp, a) for tc, pid, sp, a in o.contacts if sp > STANDSTILL_MPS]
    held = list(watch.held_clear[vid].values())
    return {
        **_key(tr),
        "ego": vid,
        "drive_s": round(float(t[-1] - t[0]), 2) if t.size else 0.0,
        "end_reason": o.end_reason or "end time",
        "activations": len(o.activations),
        "triggers": " ".join(a.trigger_id or "?" for a in o.activations),
        "contacts_moving": len(moving),
        "frontal_contacts": sum(a >= front for *_, a in moving),
        "impact_speeds_kmh": " ".join(f"{mps_to_kmh(sp):.1f}" for _, _, sp, _ in moving),
        "contact_peds": " ".join(pid for _, pid, _, _ in moving),
        "vehicle_collisions": len(watch.vehicle_hits[vid]),
        "clamped_steps": v.clamped,
        "near_peds": " ".join(
            f"{p}:{d:.3f}" for p, d in sorted(o.min_distance_by_ped_m.items()) if d <= 2.0
        ),
        "loop_max": _loop_max(o.activations),
        "held_clear_max_s": round(max(held), 2) if held else 0.0,
        "restart_checks": v.act.restart.checks if v.act.restart is not None else 0,
    }


def _activation_rows(
    tr: TrafficRun, vid: str, plugin: IWBPlugin, watch: EgoWatch
) -> list[dict[str, Any]]:
    """One row per activation: time, trigger, speed, manoeuvre, place (front bumper), stop,
    hand-back and how long it was held once clear."""
    v = plugin.vehicles[vid]
    t, speed = v.log.column("t_s"), v.log.column("v_mps")
    rows = []
    held = watch.held_clear[vid]
    for i, (a, (move, x, y)) in enumerate(zip(v.outcome.activations, watch.acts[vid], strict=True)):
        before = (t <= a.t_onset_s) & (t >= a.t_onset_s - MOVING_OFF_S)
        stood = bool((speed[before] <= STANDSTILL_MPS).any())
        if a.speed_at_onset_mps < MOVING_OFF_MPS and stood:
            move = "moving_off"
        rows.append(
            {
                **_key(tr),
                "ego": vid,
                "index": i,
                "t_onset_s": round(a.t_onset_s, 2),
                "trigger": a.trigger_id or "?",
                "speed_kmh": round(mps_to_kmh(a.speed_at_onset_mps), 2),
                "manoeuvre": move,
                "x_m": round(x, 3),
                "y_m": round(y, 3),
                "t_stop_s": round(a.t_stop_s, 2),
                "t_restart_s": round(a.t_restart_s, 2),
                "held_clear_s": round(held[i], 2) if i in held else -1.0,
            }
        )
    return rows


def _contact_rows(tr: TrafficRun, vid: str, plugin: IWBPlugin) -> list[dict[str, Any]]:
    """One row per contact while moving, with its verdict (:func:`contact_verdict`)."""
    v = plugin.vehicles[vid]
    tracks = v.recorder.tracks.tracks() if v.recorder.tracks is not None else {}
    cfg, prof = plugin.settings.config, plugin.settings.profile
    front = v.recorder.geometry.front_m - cfg.r_p_m
    ego = EgoTrajectory.from_log(v.log) if v.outcome.contacts else None
    rows = []
    for t_c, pid, sp, ahead in v.outcome.contacts:
        if sp <= STANDSTILL_MPS or ego is None:
            continue
        track = tracks.get(pid)
        verdict = None
        if track is not None:
            verdict = contact_verdict(
                ego, track, v.recorder.geometry, cfg.r_p_m, prof.brake_model, cfg.ts_s
            )
        rows.append(
            {
                **_key(tr),
                "ego": vid,
                "t_s": round(t_c, 2),
                "ped": pid,
                "impact_kmh": round(mps_to_kmh(sp), 1),
                "frontal": bool(ahead >= front),
                "verdict": verdict.kind if verdict is not None else "no track",
                "timeline": verdict.timeline() if verdict is not None else "",
            }
        )
    return rows


@dataclass(frozen=True, slots=True)
class SuiteSize:
    """How much of the suite to run: intersection seeds and egos per intersection simulation
    (of 12; all 12: about 0.17 h of unassisted driving per seed), Braunschweig egos with
    striping walkers (about 86 s of driving each) and with JuPedSim (0: none), egos on the
    generated grid (per seed), or egos of any ``sumocfg`` (then only that network)."""

    seeds: int = 1
    int_egos: int = 4
    bs_egos: int = 6
    jps_egos: int = 0
    int_end_s: float | None = None
    """End [s] of the intersection's simulations (None: when the last ego has left)."""
    grid_egos: int = 4
    sumocfg: str | None = None
    cfg_egos: int = 0

    def label(self) -> str:
        if self.sumocfg is not None:
            return f"--sumocfg {self.sumocfg} --egos {self.cfg_egos} --seeds {self.seeds}"
        text = (
            f"--seeds {self.seeds} --int-egos {self.int_egos} --bs-egos {self.bs_egos} "
            f"--jps-egos {self.jps_egos} --grid-egos {self.grid_egos}"
        )
        return text if self.int_end_s is None else f"{text} --int-end {self.int_end_s!r}"


QUICK = SuiteSize()
"""``make traffic``: within 15 minutes on 2 cores (results/traffic/quick/); JuPedSim only in
the full suite (SUMO with JuPedSim runs the Braunschweig scenario at about 2x real time at
0.01 s, from its start at 54000 s, whatever the number of egos)."""
FULL = SuiteSize(seeds=6, int_egos=12, bs_egos=56, jps_egos=12, grid_egos=12)
"""``make traffic FULL=1``: at least an hour of unassisted driving per network."""


def matrix() -> list[tuple[str, str, str]]:
    """(driver, knowledge, controller) of every simulation of one network and seed: every
    controller with the default driver, the truth and realistic knowledge; the stress test's
    driver with the truth."""
    rows = [("attentive", "truth", c) for c in CONTROLLERS]
    rows += [("attentive", "onboard", c) for c in SENSED]
    return rows + [("pedestrian_blind", "truth", c) for c in STRESS]


def suite(size: SuiteSize = QUICK) -> list[TrafficRun]:
    """The simulations of ``size``, the :func:`matrix` on each network: JuPedSim (the
    slowest) first, then Braunschweig, then the grid and the intersection seed by seed (a
    suite stopped early has whole seeds). A network with 0 egos is left out."""
    m = matrix()
    if size.sumocfg is not None:
        name = Path(size.sumocfg).stem
        return [
            TrafficRun(name, s, c, "striping", size.cfg_egos, None, d, k, size.sumocfg)
            for s in range(1, size.seeds + 1)
            for d, k, c in m
        ]
    sims = [
        TrafficRun("braunschweig", 1, c, "jupedsim", size.jps_egos, None, d, k) for d, k, c in m
    ]
    sims = sims if size.jps_egos else []
    if size.bs_egos:
        sims += [
            TrafficRun("braunschweig", 1, c, "striping", size.bs_egos, None, d, k) for d, k, c in m
        ]
    for s in range(1, size.seeds + 1):
        if size.grid_egos:
            sims += [
                TrafficRun("grid", s, c, "striping", size.grid_egos, None, d, k) for d, k, c in m
            ]
        if size.int_egos:
            sims += [
                TrafficRun("intersection", s, c, "striping", size.int_egos, size.int_end_s, d, k)
                for d, k, c in m
            ]
    return sims


FILES = {
    "egos": "egos.csv",
    "activations": "activations.csv",
    "contacts": "contacts.csv",
    "track": "track.csv",
}
"""One simulation's tables in its unit folder (``track``: the twin's only)."""
ROWS_FILE = FILES["egos"]


def label(tr: TrafficRun) -> str:
    """A simulation's name (its folder under ``runs/`` adds the key's first digits)."""
    end = "" if tr.t_end_s is None else f"_to{tr.t_end_s:g}s"
    who = (
        ""
        if (tr.driver, tr.knowledge) == ("attentive", "truth")
        else f"_{tr.driver}_{tr.knowledge}"
    )
    return f"{tr.network}_{tr.ped_model}_s{tr.seed}_{tr.egos}egos_{tr.controller}{who}{end}"


def sim_inputs(run: Any, network: str, module: str, sumocfg: str | None = None) -> dict[str, Any]:
    """Everything that determines one simulation of the traffic or fleet study
    (:mod:`iwb.study`): the ``run``'s fields (a dataclass), the model, the study ``module``'s
    source, the SUMO version, the ego profile's content, the ``network``'s input files (the
    intersection's net; a configuration's file and every file it names) and the onboard
    sensing spec's file."""
    files: dict[str, str] = {}
    if sumocfg is not None:
        files = sumocfg_inputs(Path(sumocfg))
    elif network == "intersection":
        files = {"net": file_sha256(nets.net_path("intersection"))}
    elif network == "braunschweig":
        files = sumocfg_inputs(braunschweig_config())
    elif network == "grid":
        files = sumocfg_inputs(generated.sumocfg_path("grid"))
    return {
        "run": asdict(run),
        **common_inputs(module),
        "profile": profile_inputs(DEFAULT_PROFILE),
        "files": files,
        "sensing": file_sha256(ONBOARD_SENSING),
    }


def unit_inputs(tr: TrafficRun) -> dict[str, Any]:
    """Everything that determines one simulation (:func:`sim_inputs`)."""
    return sim_inputs(tr, tr.network, "iwb.experiments.traffic", tr.sumocfg)


def units(size: SuiteSize = QUICK) -> list[Unit[TrafficRun]]:
    """The keyed simulations of ``size`` (:func:`suite`)."""
    return [Unit(label(tr), tr, unit_inputs(tr)) for tr in suite(size)]


KEY_COLS = "network:str ped_model:str driver:str knowledge:str seed:int controller:str ego:text "
EGOS_SPEC = KEY_COLS + (
    "drive_s:float end_reason:str activations:int triggers:text contacts_moving:int "
    "frontal_contacts:int impact_speeds_kmh:text contact_peds:text vehicle_collisions:int "
    "clamped_steps:int near_peds:text loop_max:int held_clear_max_s:float restart_checks:int"
)
EGOS_TABLE = Table("egos.csv", schema(EGOS_SPEC), missing="none")
"""One row per ego (each simulation's in its unit folder; the suite's, with ``time_lost_s``
and ``twin_not_left``, in ``egos.csv``)."""
ACTIVATIONS_SPEC = KEY_COLS + (
    "index:int t_onset_s:float trigger:text speed_kmh:float manoeuvre:str x_m:float y_m:float "
    "t_stop_s:float t_restart_s:float held_clear_s:float"
)
"""``held_clear_s``: -1 for an activation whose stop was never watched (the run ended)."""
ACTIVATIONS_TABLE = Table("activations.csv", schema(ACTIVATIONS_SPEC), missing="none")
"""One row per activation (the suite's adds ``comparable``, ``twin_min_m``, ``approach``)."""
CONTACTS_TABLE = Table(
    "contacts.csv",
    schema(KEY_COLS + "t_s:float ped:text impact_kmh:float frontal:bool verdict:str timeline:text"),
    missing="none",
)
"""One row per contact while moving, with the oracle's verdict and time line."""
TRACK_TABLE = Table(
    "track.csv",
    schema(KEY_COLS + "t_s:float x_m:float y_m:float v_mps:float"),
    missing="none",
)
"""The twin's egos every :data:`TRACK_EVERY_S` (front bumper, speed)."""
TABLES = {
    "egos": EGOS_TABLE,
    "activations": ACTIVATIONS_TABLE,
    "contacts": CONTACTS_TABLE,
    "track": TRACK_TABLE,
}


def _run_one(args: tuple[TrafficRun, Path]) -> dict[str, Any]:
    """Run one simulation and write its tables into ``folder`` (a worker); returns its status
    row (a failure is an error line, no rows)."""
    tr, folder = args
    try:
        tables = run_simulation(tr)
    except Exception as exc:  # one failed simulation must not stop the suite
        return {"status": "error", "error": f"{type(exc).__name__}: {exc}".splitlines()[0]}
    for name, rows in tables.items():
        cols = list(TABLES[name].columns)
        pd.DataFrame(rows, columns=cols).to_csv(
            folder / FILES[name], index=False, lineterminator="\n"
        )
    return {"status": "ok", "error": "", "egos": len(tables["egos"])}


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
        done = [
            store.folder(u)
            for u, row in zip(todo, report.rows, strict=True)
            if row.get("status") == "ok"
        ]
        if not done:
            raise BatchError(f"no simulation finished ({report.failed[0]})")
        frames = {
            name: _typed(pd.concat([table.read(f / FILES[name]) for f in done]), table)
            for name, table in TABLES.items()
        }
        summary = _write_tables(out_dir, frames, size, report.failed)
    return summary, report


def _typed(df: pd.DataFrame, table: Table) -> pd.DataFrame:
    """``df`` with its numeric and bool columns of their kinds (a simulation without rows of
    a table reads as text columns, which concatenation would keep)."""
    casts = {"int": "int64", "float": "float64", "bool": "bool"}
    out = df.reset_index(drop=True)
    for col, kind in table.columns.items():
        if kind == "bool" and out[col].dtype.kind != "b":
            out[col] = out[col].astype(str) == "True"
        elif kind in casts:
            out[col] = out[col].astype(casts[kind])
    return out


SUITE_EGOS_TABLE = Table(
    "egos.csv", schema(EGOS_SPEC + " time_lost_s:float twin_not_left:bool"), missing="empty"
)
SUITE_ACTIVATIONS_TABLE = Table(
    "activations.csv",
    schema(ACTIVATIONS_SPEC + " comparable:bool twin_min_m:float approach:text"),
    missing="empty",
)
SUMMARY_TABLE = Table(
    "summary.csv",
    schema(
        "network:str ped_model:str driver:str knowledge:str controller:str egos:int "
        "not_left:int twin_not_left:int hours:float activations:int first:int re:int "
        "comparable:int warranted:int unwarranted:int unwarranted_per_h:float "
        "approach_contact:int approach_0_0.5m:int approach_0.5_2m:int approach_over_2m:int "
        "unwarranted_straight:int unwarranted_left:int unwarranted_right:int "
        "unwarranted_moving_off:int unwarranted_first:int unwarranted_re:int "
        "loop_egos:int loop_max:int held_clear_max_s:float contacts_moving:int "
        "frontal_contacts:int avoidable:int avoidable_before_change:int unavoidable_front:int "
        "unavoidable_side:int max_impact_kmh:float vehicle_collisions:int clamped_steps:int "
        "time_lost_s_per_h:float"
    ),
)
"""Per network, walkers, driver, knowledge and controller."""
SUMMARY_CONTACTS_TABLE = CONTACTS_TABLE


def _write_tables(
    out_dir: Path, frames: dict[str, pd.DataFrame], size: SuiteSize, failed: Sequence[str]
) -> pd.DataFrame:
    """``egos.csv``, ``activations.csv``, ``contacts.csv``, ``summary.csv``, ``SUMMARY.md``
    and the plot from the simulations' rows."""
    order = ["network", "ped_model", "driver", "knowledge", "seed", "controller", "ego"]
    egos = _with_twin(frames["egos"].sort_values(order, kind="stable"))
    acts = compare(frames["activations"], frames["track"], frames["egos"])
    acts = acts.sort_values([*order, "index"], kind="stable")
    contacts = frames["contacts"].sort_values([*order, "t_s"], kind="stable")
    to_csv_atomic(egos, out_dir / "egos.csv")
    to_csv_atomic(acts, out_dir / "activations.csv")
    to_csv_atomic(contacts, out_dir / "contacts.csv")
    summary = summarise(egos, acts, contacts)
    to_csv_atomic(summary, out_dir / "summary.csv")
    write_atomic(out_dir / "SUMMARY.md", summary_markdown(summary, contacts, size, failed))
    from iwb.experiments import plots

    plots.traffic_plot(out_dir / "summary.csv", out_dir / "traffic.png")
    return summary


TWIN_KEY = ["network", "ped_model", "driver", "seed", "ego"]
"""An ego's unassisted twin: the same ego of the same simulation with controller ``none``
(knowledge plays no part for it)."""


def _twins(frame: pd.DataFrame) -> pd.DataFrame:
    """The twins' rows (controller ``none``, the truth), indexed by :data:`TWIN_KEY`."""
    t = frame[(frame.controller == "none") & (frame.knowledge == "truth")]
    return t.set_index(TWIN_KEY)


def _with_twin(egos: pd.DataFrame) -> pd.DataFrame:
    """Each ego's time lost against its twin (both left the network) and whether the twin
    was stuck too."""
    twin = _twins(egos)
    lost, twin_stuck = [], []
    for _, r in egos.iterrows():
        k = tuple(r[c] for c in TWIN_KEY)
        t = twin.loc[k] if k in twin.index else None
        left = "ego left the simulation"
        ok = t is not None and r["end_reason"] == t["end_reason"] == left
        lost.append(
            round(float(r["drive_s"] - t["drive_s"]), 2) if t is not None and ok else math.nan
        )
        twin_stuck.append(bool(t is not None and t["end_reason"] == "end time"))
    return egos.assign(time_lost_s=lost, twin_not_left=twin_stuck)


def _twin_min(near_peds: str) -> dict[str, float]:
    """``pid:distance`` pairs of an egos row (distances up to 2 m)."""
    out = {}
    for item in str(near_peds).split():
        pid, _, d = item.rpartition(":")
        out[pid] = float(d)
    return out


def approach_bin(d_m: float) -> str:
    """The :data:`APPROACH_BINS` bin of a closest approach [m] beyond the disc."""
    if d_m <= 0.0:
        return "contact"
    if d_m <= WARRANTED_M:
        return "0-0.5m"
    return "0.5-2m" if d_m <= 2.0 else ">2m"


def compare(acts: pd.DataFrame, track: pd.DataFrame, egos: pd.DataFrame) -> pd.DataFrame:
    """Each activation compared with the twin (:data:`MATCH_M`): ``comparable``, the twin's
    closest approach to the trigger over its drive (``twin_min_m``, inf beyond 2 m) and its
    :func:`approach_bin` (empty when not comparable)."""
    twin_egos = _twins(egos)
    tracks = (
        {k: g.sort_values("t_s") for k, g in track.groupby(TWIN_KEY, sort=False)}
        if len(track)
        else {}
    )
    comparable, dmin, bins = [], [], []
    for _, r in acts.iterrows():
        k = tuple(r[c] for c in TWIN_KEY)
        g = tracks.get(k)
        ok = False
        if (
            g is not None
            and k in twin_egos.index
            and g.t_s.iloc[0] <= r.t_onset_s <= g.t_s.iloc[-1]
        ):
            x = float(np.interp(r.t_onset_s, g.t_s, g.x_m))
            y = float(np.interp(r.t_onset_s, g.t_s, g.y_m))
            v = float(np.interp(r.t_onset_s, g.t_s, g.v_mps))
            near = math.hypot(x - r.x_m, y - r.y_m) <= MATCH_M
            ok = near and abs(v - kmh_to_mps(float(r.speed_kmh))) <= MATCH_MPS
        d = (
            _twin_min(twin_egos.loc[k, "near_peds"]).get(str(r.trigger), math.inf)
            if ok
            else math.nan
        )
        comparable.append(ok)
        dmin.append(d)
        bins.append(approach_bin(d) if ok else "")
    return acts.assign(comparable=comparable, twin_min_m=dmin, approach=bins)


VERDICTS = ("avoidable", "avoidable_before_change", "unavoidable_front", "unavoidable_side")


def summarise(egos: pd.DataFrame, acts: pd.DataFrame, contacts: pd.DataFrame) -> pd.DataFrame:
    """One row per (network, pedestrian model, driver, knowledge, controller)."""
    group = ["network", "ped_model", "driver", "knowledge", "controller"]
    by_acts = dict(iter(acts.groupby(group, sort=False))) if len(acts) else {}
    by_contacts = dict(iter(contacts.groupby(group, sort=False))) if len(contacts) else {}
    rows = []
    for k, g in egos.groupby(group, sort=True):
        a = by_acts.get(k, acts.iloc[0:0])
        c = by_contacts.get(k, contacts.iloc[0:0])
        hours = float(g.drive_s.sum()) / 3600.0
        comp = a[a.comparable.astype(bool)]
        unw = comp[comp.approach.isin(["0.5-2m", ">2m"])]
        speeds = [float(x) for s in g.impact_speeds_kmh for x in str(s).split()]
        row: dict[str, Any] = dict(zip(group, k, strict=True))
        row.update(
            egos=len(g),
            not_left=int((g.end_reason == "end time").sum()),
            twin_not_left=int(g.twin_not_left.sum()),
            hours=round(hours, 3),
            activations=len(a),
            first=int((a["index"] == 0).sum()),
            re=int((a["index"] > 0).sum()),
            comparable=len(comp),
            warranted=int(comp.approach.isin(["contact", "0-0.5m"]).sum()),
            unwarranted=len(unw),
            unwarranted_per_h=round(len(unw) / hours, 1) if hours else math.nan,
            **{
                f"approach_{b.replace('-', '_').replace('>', 'over_')}": int(
                    (comp.approach == b).sum()
                )
                for b in APPROACH_BINS
            },
            **{
                f"unwarranted_{m}": int((unw.manoeuvre == m).sum())
                for m in ("straight", "left", "right", "moving_off")
            },
            unwarranted_first=int((unw["index"] == 0).sum()),
            unwarranted_re=int((unw["index"] > 0).sum()),
            loop_egos=int((g.loop_max > LOOP_MAX).sum()),
            loop_max=int(g.loop_max.max()) if len(g) else 0,
            held_clear_max_s=round(float(g.held_clear_max_s.max()), 2) if len(g) else 0.0,
            contacts_moving=int(g.contacts_moving.sum()),
            frontal_contacts=int(g.frontal_contacts.sum()),
            **{v: int((c.verdict == v).sum()) for v in VERDICTS},
            max_impact_kmh=round(max(speeds), 1) if speeds else 0.0,
            vehicle_collisions=int(g.vehicle_collisions.sum()),
            clamped_steps=int(g.clamped_steps.sum()),
            time_lost_s_per_h=round(float(np.nansum(g.time_lost_s)) / hours, 1)
            if hours
            else math.nan,
        )
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUMMARY_TABLE.columns))


SUMMARY_COLS = (
    "network", "ped_model", "driver", "knowledge", "controller", "egos", "not_left",
    "twin_not_left", "hours", "activations", "comparable", "unwarranted", "unwarranted_per_h",
    "approach_over_2m", "loop_egos", "held_clear_max_s", "contacts_moving", "avoidable",
    "max_impact_kmh", "vehicle_collisions", "time_lost_s_per_h",
)  # fmt: skip
"""The columns of SUMMARY.md's table (summary.csv has them all)."""


def summary_markdown(
    summary: pd.DataFrame,
    contacts: pd.DataFrame | None = None,
    size: SuiteSize | None = None,
    failed: Sequence[str] = (),
) -> str:
    cols: Sequence[str] = SUMMARY_COLS
    lines = ["# Real SUMO traffic: activations and contacts per hour of driving", ""]
    if size is not None:
        lines += [f"Suite: `python -m iwb.experiments.traffic {size.label()}`.", ""]
    lines += ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in summary.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in cols) + " |")
    lines += ["", NOTES, ""]
    if contacts is not None and len(contacts):
        lines += ["Contacts while moving (every one, with the oracle's verdict):", ""]
        lines += [
            "| network / driver / knowledge | controller | ego | pedestrian | km/h | verdict "
            "| time line |",
            "|---|---|---|---|---|---|---|",
        ]
        for _, r in contacts.iterrows():
            lines.append(
                f"| {r.network} {r.ped_model} / {r.driver} / {r.knowledge} | {r.controller} | "
                f"{r.ego} | {r.ped} | {r.impact_kmh} | {r.verdict} | {r.timeline} |"
            )
        lines.append("")
    if failed:
        lines += ["Failed simulations (left out):", ""] + [f"- {f}" for f in failed] + [""]
    return "\n".join(lines)


NOTES = (
    f"Drivers: `attentive` (the default: SUMO's driver, which yields at crossings, blind to "
    f"pedestrians only during eyes-off-road episodes, alert after an activation until past the "
    f"junction) and `pedestrian_blind` (the stress test: always blind to pedestrians). "
    f"Knowledge: `truth` or `onboard` (the shipped radar spec, {ONBOARD_DELAY_S:g} s brake "
    f"actuation delay). Comparable: an activation while the ego still drove where its twin "
    f"drove (within {MATCH_M:g} m and {MATCH_MPS:g} m/s at that time); warranted: the twin "
    f"came within {WARRANTED_M} m of the trigger; unwarranted: comparable, the twin stayed "
    f"more than {WARRANTED_M} m away (approach_over_2m: more than 2 m). Loop egos: more than "
    f"{LOOP_MAX} activations for one pedestrian within {LOOP_WINDOW_S:g} s. Held clear: the "
    f"longest an ego was held stopped once its way was clear (no person within its half "
    f"width + {CLEAR_SIDE_M:g} m of its path over {CLEAR_AHEAD_M:g} m, now or within "
    f"{CLEAR_FUTURE_S:g} s). Not left: egos still in the network at the end (twin_not_left: "
    f"those whose twin was too). Contacts while moving: ego above standstill; avoidable: a "
    f"full-braking oracle knowing what the truth-knowing system knows (each walker's track "
    f"from its first observation) avoids it (docs/sumo.md section 3.1; with onboard "
    f"knowledge the system knew less, so some of those were not avoidable for it). "
    f"Vehicle collisions: SUMO's collisions of an ego with another vehicle. Time lost: "
    f"against the twin, egos that left in both."
)


@study_main("traffic")
def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwb.experiments.traffic [--full | --seeds N --int-egos N --bs-egos N
    --jps-egos N --grid-egos N --int-end S | --sumocfg FILE --egos N] [--workers N]
    [--out DIR]``."""
    import argparse

    parser = argparse.ArgumentParser(prog="iwb-traffic", description=__doc__)
    parser.add_argument("--full", action="store_true", help="an hour of driving per network")
    parser.add_argument("--seeds", type=int, default=None)
    parser.add_argument("--int-egos", type=int, default=None)
    parser.add_argument("--bs-egos", type=int, default=None)
    parser.add_argument("--jps-egos", type=int, default=None)
    parser.add_argument("--grid-egos", type=int, default=None)
    parser.add_argument("--int-end", type=float, default=None, help="intersection end [s]")
    parser.add_argument("--sumocfg", type=Path, default=None, help="any SUMO configuration")
    parser.add_argument("--egos", type=int, default=6, help="egos of --sumocfg")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)
    base = FULL if args.full else QUICK

    def pick(name: str) -> Any:
        value = getattr(args, name)
        return getattr(base, name) if value is None else value

    if args.sumocfg is not None:
        if not args.sumocfg.is_file():
            raise BatchError(f"no SUMO configuration {args.sumocfg}")
        cfg = str(args.sumocfg.resolve())
        size = SuiteSize(seeds=pick("seeds"), sumocfg=cfg, cfg_egos=args.egos)
        default_out = OUT_DIR / args.sumocfg.stem
    else:
        size = SuiteSize(
            pick("seeds"), pick("int_egos"), pick("bs_egos"), pick("jps_egos"),
            base.int_end_s if args.int_end is None else args.int_end, pick("grid_egos"),
        )  # fmt: skip
        default_out = OUT_DIR if size != QUICK else OUT_DIR / "quick"
    out = args.out if args.out is not None else default_out
    summary, report = run_traffic_report(out, size=size, workers=args.workers)
    print(summary_markdown(summary, None, size, report.failed))
    print(report.line())
    return 0


UNWARRANTED_PER_H = 2.0
"""Target: unwarranted activations per hour of driving (the default controller and driver)."""
DEFAULT_CONTROLLER = "iwb"
"""The traffic targets' controller (the plug-in's default)."""
HELD_CLEAR_S = 10.0
TIME_LOST_S_PER_H = 30.0


def _verdict(value: float, target: float) -> str:
    """``met`` or by how much a target is missed."""
    return "met" if value <= target else f"missed by {md.num(value - target)}"


def _target_rows(df: pd.DataFrame) -> list[list[str]]:
    """The real-traffic targets per network and walkers for the default controller, driver
    and the truth (``df``: the summary with ``where``)."""
    rows = []
    main = df[(df.driver == "attentive") & (df.knowledge == "truth")]
    for where, g in main.groupby("where", sort=True):
        r = g.set_index("controller")
        if DEFAULT_CONTROLLER not in r.index:
            continue
        c = r.loc[DEFAULT_CONTROLLER]
        u = float(c.unwarranted_per_h)
        checks = [
            ("unwarranted activations per hour", f"<= {md.num(UNWARRANTED_PER_H)}",
             f"{md.num(u)} ({int(c.unwarranted)} in {c.hours:.2f} h)", u, UNWARRANTED_PER_H),
            ("unwarranted with the twin > 2 m beyond the disc", "0",
             str(int(c.approach_over_2m)), int(c.approach_over_2m), 0),
            ("avoidable contacts", "0", f"{int(c.avoidable)} (contacts while moving: "
             f"{int(c.contacts_moving)}; unassisted: {int(r.contacts_moving.get('none', 0))})",
             int(c.avoidable), 0),
            ("egos in a brake loop", "0", str(int(c.loop_egos)), int(c.loop_egos), 0),
            ("longest hold once the way is clear [s]", f"<= {md.num(HELD_CLEAR_S)}",
             md.num(float(c.held_clear_max_s)), float(c.held_clear_max_s), HELD_CLEAR_S),
            ("stuck egos beyond the twin's", "0",
             f"{int(c.not_left)} (twin {int(c.twin_not_left)})",
             int(c.not_left) - int(c.twin_not_left), 0),
            ("time lost against the twin [s/h]", f"<= {md.num(TIME_LOST_S_PER_H)}",
             md.num(float(c.time_lost_s_per_h)), float(c.time_lost_s_per_h), TIME_LOST_S_PER_H),
            ("collisions with vehicles", "0", str(int(c.vehicle_collisions)),
             int(c.vehicle_collisions), 0),
        ]  # fmt: skip
        for name, goal, measured, value, target in checks:
            rows.append(
                [f"{name}, {DEFAULT_CONTROLLER}, {where}", goal, measured, _verdict(value, target)]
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
    """One row per network / walkers, driver, knowledge and controller of the summary."""
    per = []
    for _, r in df.iterrows():
        per.append(
            [
                str(r["where"]),
                f"{r.driver} / {r.knowledge}",
                str(r.controller),
                f"{int(r.egos)} ({int(r.not_left)}; twin {int(r.twin_not_left)})",
                f"{r.hours:.2f}",
                f"{int(r.activations)} ({int(r.re)} re)",
                f"{int(r.unwarranted)} ({md.num(float(r.unwarranted_per_h))}/h; "
                f"> 2 m: {int(r.approach_over_2m)})",
                str(int(r.loop_egos)),
                md.num(float(r.held_clear_max_s)),
                f"{int(r.contacts_moving)} / {int(r.avoidable)}",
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
    suite_line = next((ln for ln in summary.splitlines() if ln.startswith("Suite:")), "")
    df["where"] = df.network + " / " + df.ped_model
    head = ["target", "goal", "measured", ""]
    per_head = [
        "network / walkers",
        "driver / knowledge",
        "controller",
        "egos (not left)",
        "hours",
        "activations",
        "unwarranted",
        "loop egos",
        "held clear s",
        "contacts / avoidable",
        "max impact km/h",
        "vehicle collisions",
        "time lost s/h",
    ]
    return md.paragraphs(
        f"{suite_line} Targets (driver `attentive`, knowledge `truth`):",
        md.md_table(head, _target_rows(df)),
        "Per controller (`results/traffic/summary.csv`; one row per ego in `egos.csv`, per "
        "activation in `activations.csv`, per contact with its verdict in `contacts.csv`):",
        md.md_table(per_head, _per_controller(df)),
    )


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: avoidable contacts and unwarranted activations per hour of
    the default controller and driver, per network."""
    tr = md.read_results(results_dir, "traffic/summary.csv", "headline", SUMMARY_TABLE)
    tr = tr[
        (tr.driver == "attentive")
        & (tr.knowledge == "truth")
        & (tr.controller == DEFAULT_CONTROLLER)
    ]
    tr["where"] = tr.network + " / " + tr.ped_model
    cells = [
        f"{r['where']} {int(r.avoidable)} / {md.num(float(r.unwarranted_per_h))}"
        for _, r in tr.sort_values("where").iterrows()
    ]
    return md.headline(
        f"real SUMO traffic ({DEFAULT_CONTROLLER}, attentive driver): avoidable contacts / "
        "unwarranted activations per hour",
        "; ".join(cells),
        "Real SUMO traffic",
    )


STUDY = Study(
    "traffic",
    tables=(
        EGOS_TABLE,
        ACTIVATIONS_TABLE,
        CONTACTS_TABLE,
        TRACK_TABLE,
        SUITE_EGOS_TABLE,
        SUITE_ACTIVATIONS_TABLE,
        SUMMARY_TABLE,
    ),
    blocks={"traffic": readme_block},
    headline=headline_rows,
)
"""Egos in real SUMO traffic."""


if __name__ == "__main__":
    raise SystemExit(main())
