"""The plug-in face: IWB attached to any SUMO simulation as a StepListener.

    import traci  # or: import libsumo as traci
    from iwb.sumo.plugin import attach
    traci.start(["sumo-gui", "-c", "my.sumocfg", "--step-length", "0.01"])
    plugin = attach(traci, "ego")
    while traci.simulation.getMinExpectedNumber() > 0 and not plugin.finished:
        traci.simulationStep()
    traci.close()
    plugin.log.write_csv("out/")

After every SUMO step each equipped vehicle runs five stages (docs/sumo.md section 2):

    observe  (SUMO truth: the vehicle at its CoM, persons in range)   -> Observation
    perceive (what the system knows: perfect, line of sight)          -> Percept
    decide   (the controller: IWB, a baseline, none)                   -> Decision
    act      (driver and brake model set the speed for the next step)
    record   (contact, outcome, per-step log)

``observe`` and ``act`` talk to SUMO (this module); ``perceive``, ``decide`` and ``record`` are
SUMO-free (:mod:`iwb.core.perception`, :mod:`iwb.core.decision`, :mod:`iwb.core.record`).
Simulation-wide work (scripted pedestrians, SUMO's collision list) is done once per step for
all equipped vehicles. Guards (docs/sumo.md section 2.1): SUMO's step length must be the
controller's ``ts``; a vehicle removed by the user ends its run ("ego removed"); a vType
whose decel is below the brake model's peak is raised, and one whose footprint differs from the
profile's is used for contact (a notice each in ``notices``); one plug-in drives a vehicle
(a second plug-in equipping it is refused until the first is detached, its run has ended or the
simulation was restarted); an id that is a person, or that never appears, is a one-line
SumoError. ``driver=``: the distracted driver (default) or SUMO's pedestrian-blind one, which
drives on after each stop.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import difflib
import logging
import math
import os
import warnings
import weakref
import zlib
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import TypedDict, Unpack

import numpy as np
from traci.step import StepListener

from iwb.core.controller import IWBController
from iwb.core.decision import Controller, Decision, PerceptAware, RangeLimited
from iwb.core.params import TIME_EPS_S, ConfigError, IWBConfig, VehicleProfile, load_profile
from iwb.core.pedestrians import PedestrianScript
from iwb.core.perception import Observation, Perceive, Percept, Perception
from iwb.core.record import PER_PED_NEAR_M, Collision, Outcome, Recorder, RunLog
from iwb.core.registry import make_controller
from iwb.core.robust import RobustIWBController
from iwb.core.sensing import SensedPerceive, SensingSpec, load_sensing
from iwb.core.state import PED_V, EgoState, FloatArray, StateError, ped_speed_limit
from iwb.sumo.adapter import (
    CMD_GET_PERSON_VARIABLE,
    VAR_POSITION,
    DriverName,
    EgoDriver,
    EgoSensor,
    PedestrianBlind,
    PedestrianBlindDriver,
    ScriptedPedestrians,
    sumo_footprint,
    yaw_from_sumo,
    yaw_from_sumo_array,
)
from iwb.sumo.backend import DRIVERS, Simulation, SumoError, simulation_key, traci_exceptions
from iwb.sumo.path_ahead import PathAheadBuilder

COLOURS: dict[str, tuple[int, int, int, int]] = {
    "off": (160, 160, 160, 255),
    "information": (240, 220, 0, 255),
    "warning": (255, 140, 0, 255),
    "braking": (220, 0, 0, 255),
    "stopped": (120, 0, 160, 255),
}
"""Ego colour in sumo-gui by state."""
SENSE_RANGE_M = 150.0
"""Default radius [m] of the persons each equipped vehicle observes."""
DEFAULT_PROFILE = "sumo_ego"
"""The plug-in's default vehicle profile: the ego calibrated in SUMO (docs/model.md 9.2)."""
DRIVE_OFF_MPS = 3.0
"""A vehicle the automatic brake stopped (pedestrian-blind driver) is handed back to SUMO only
once its way is clear: its controller, evaluated on the vehicle as if it were moving off at
this speed [m/s] (about 11 km/h, reached within about 1.5 s at SUMO's default acceleration)
with the same pedestrians, neither warns nor brakes. Without the check the car moved off,
braked again for the same walker within a metre and stopped, up to 99 times in a drive
(docs/sumo.md section 1.2)."""
LOG = logging.getLogger("iwb")
"""Where the plug-in's notices go (as warnings), besides ``IWBPlugin.notices``."""
SensingOption = SensingSpec | str | os.PathLike[str] | None
"""The ``sensing=`` option: a spec, or the path of a sensing TOML file (as ``iwb run
--sensing`` takes it; :func:`iwb.core.sensing.load_sensing`)."""

MAX_KNOWN_IDS = 100_000
"""At most this many departed vehicle ids are kept for the hint of an unknown-id error."""


def known_ids(wanted: str, ids: Collection[str], kind: str = "vehicles") -> str:
    """A short hint for an unknown ``wanted`` id: the closest of ``ids`` and a few others."""
    if not ids:
        return f"no {kind}"
    close = difflib.get_close_matches(wanted, ids, n=3)
    rest = [i for i in sorted(ids)[:5] if i not in close]
    shown = (close + rest)[:5]
    more = ", ..." if len(ids) > len(shown) else ""
    guess = f"did you mean {close[0]!r}? " if close else ""
    return f"{guess}{kind}: {', '.join(shown)}{more} ({len(ids)} in all)"


class Observe:
    """The observe stage of one vehicle: its state (front bumper -> CoM, navigational angle ->
    yaw, ay = v * yaw rate) and every person within ``sense_range_m`` (a one-step context
    subscription, renewed every step: a lasting one makes SUMO's next step fail once the user
    removes the vehicle, docs/sumo.md section 4, item 23). Scripted pedestrians are reported at
    their scripted (true) positions, since SUMO misplaces persons on walking areas. The same
    subscription carries SUMO's speed and angle of every person: the observation's
    ``ped_sumo_speed_mps`` / ``ped_sumo_heading_rad`` (NaN for scripted pedestrians, whose
    SUMO speed is wrong after moveToXY) for the walker tracker (docs/sumo.md section 2.2)."""

    VAR_SPEED = 0x40
    """TraCI variable id of a speed (traci.constants.VAR_SPEED)."""
    VAR_ANGLE = 0x43
    """TraCI variable id of an angle (traci.constants.VAR_ANGLE)."""
    VAR_LENGTH = 0x44
    VAR_WIDTH = 0x4D
    CMD_GET_VEHICLE_VARIABLE = 0xA4

    def __init__(
        self,
        vehicle_id: str,
        front_m: float,
        sense_range_m: float,
        scripted: ScriptedPedestrians,
        r_p_m: float,
    ) -> None:
        self.vehicle_id = vehicle_id
        self.sensor = EgoSensor(vehicle_id, front_m)
        self.sense_range_m = sense_range_m
        self.scripts = scripted.scripts
        self.r_p_m = r_p_m
        self.radii = {pid: s.radius_m for pid, s in self.scripts.items() if s.radius_m is not None}
        self.range_m: Callable[[EgoState], float] | None = None
        """Observed radius [m] around the front bumper for the vehicle's state (None:
        ``sense_range_m``); set by :class:`EquippedVehicle` with ``adaptive_range``."""
        self.vehicles_range_m = 0.0
        """Radius [m] of the other vehicles whose footprints the observation carries (0:
        none; an onboard sensor with occlusion sets it to its range)."""
        self.vehicles_due: Callable[[float], bool] = lambda t_s: True
        """Whether the footprints are needed at ``t_s`` (the sensor's frame times)."""

    def __call__(self, api: ModuleType, t_s: float) -> Observation:
        ego = self.sensor.read(api, t_s)
        vid = self.vehicle_id
        r_m = self.sense_range_m if self.range_m is None else self.range_m(ego)
        # begin = end = now: answered at once, dropped by SUMO before its next step.
        var_v, var_a = self.VAR_SPEED, self.VAR_ANGLE
        api.vehicle.subscribeContext(
            vid, CMD_GET_PERSON_VARIABLE, r_m, [VAR_POSITION, var_v, var_a], t_s, t_s
        )
        ctx = api.vehicle.getContextSubscriptionResults(vid) or {}
        ids = sorted(ctx)
        res = [ctx[p] for p in ids]
        xy = np.array([r[VAR_POSITION] for r in res], dtype=np.float64).reshape(-1, 2)
        speed = np.array([r[var_v] for r in res], dtype=np.float64)
        ang = np.array([r[var_a] for r in res], dtype=np.float64)  # navigational degrees
        radius = np.full(len(ids), self.r_p_m)
        scripts = self.scripts
        for i, pid in enumerate(ids) if scripts else ():
            script = scripts.get(pid)
            if script is not None:  # at its scripted (true) place; no SUMO kinematics
                st = script.state(t_s)
                xy[i] = st[0], st[1]
                speed[i] = ang[i] = math.nan
                radius[i] = self.radii.get(pid, self.r_p_m)
        heading = yaw_from_sumo_array(ang)

        def motion(pid: str) -> tuple[float, float]:
            script = self.scripts.get(pid)
            if script is not None:
                return script.state(t_s)[2:]
            i = ids.index(pid)  # only at a first sighting
            return yaw_from_sumo(float(ang[i])), float(speed[i])

        need = self.vehicles_range_m > 0 and self.vehicles_due(t_s)
        vehicles = self._vehicles(api, t_s) if need else None
        return Observation(
            t_s, ego, self.sensor.front_xy, tuple(ids), xy, radius, motion, speed, heading,
            vehicles,
        )  # fmt: skip

    def _vehicles(self, api: ModuleType, t_s: float) -> FloatArray:
        """(M, 4, 2) footprint corners [m] of every other vehicle within
        ``vehicles_range_m`` of the front bumper (SUMO: position = front-bumper centre,
        navigational angle; the vType's length and width)."""
        vid = self.vehicle_id
        var = [VAR_POSITION, self.VAR_ANGLE, self.VAR_LENGTH, self.VAR_WIDTH]
        api.vehicle.subscribeContext(
            vid, self.CMD_GET_VEHICLE_VARIABLE, self.vehicles_range_m, var, t_s, t_s
        )
        ctx = api.vehicle.getContextSubscriptionResults(vid) or {}
        length_key = self.VAR_LENGTH  # the results also hold this step's persons
        others = [ctx[v] for v in sorted(ctx) if v != vid and length_key in ctx[v]]
        out = np.empty((len(others), 4, 2))
        for i, r in enumerate(others):
            (x, y), psi = r[VAR_POSITION], yaw_from_sumo(float(r[self.VAR_ANGLE]))
            length, half = float(r[self.VAR_LENGTH]), 0.5 * float(r[self.VAR_WIDTH])
            c, sn = math.cos(psi), math.sin(psi)
            for j, (a, b) in enumerate(
                ((0.0, half), (0.0, -half), (-length, -half), (-length, half))
            ):
                out[i, j] = x + a * c - b * sn, y + a * sn + b * c
        return out


DriverOption = DriverName | PedestrianBlind
"""The ``driver=`` option: "distracted" (:class:`EgoDriver`, default), "pedestrian_blind"
(always blind) or a :class:`PedestrianBlind` with distraction windows (docs/sumo.md 1.2)."""


def make_driver(
    option: DriverOption,
    vehicle_id: str,
    profile: VehicleProfile,
    ts_s: float,
    cruise_mps: float | None,
    hold_s: float,
) -> EgoDriver:
    """The driver model named by ``option`` (ConfigError for an unknown name)."""
    if option == "distracted":
        return EgoDriver(vehicle_id, profile.brake_model, ts_s, cruise_mps)
    spec = PedestrianBlind() if option == "pedestrian_blind" else option
    if not isinstance(spec, PedestrianBlind):
        raise ConfigError(
            f"unknown driver {option!r}: 'distracted', 'pedestrian_blind' or PedestrianBlind(...)"
        )
    return PedestrianBlindDriver(vehicle_id, profile.brake_model, ts_s, spec, hold_s)


class Act:
    """The act stage of one vehicle: the driver model sets the speed SUMO applies in the next
    step (distracted driver or SUMO's pedestrian-blind one, or the brake model while the
    automatic brake is engaged, held at standstill); in sumo-gui the vehicle is coloured by
    state."""

    def __init__(self, driver: EgoDriver, colour: bool, delay_steps: int = 0) -> None:
        self.driver = driver
        self.colour = colour
        self.delay_steps = delay_steps
        """Brake-actuation delay [steps]: the brake engages this many steps after the
        decision (:class:`iwb.core.sensing.EgoNoiseSpec`); 0: at once."""
        self._braking_steps = 0
        self._state = ""

    def __call__(
        self, api: ModuleType, dec: Decision, v_mps: float, ay_mps2: float, hold: bool = False
    ) -> bool:
        """Act on ``dec`` (``hold``: keep a stopped vehicle stopped); True when this command
        brings the vehicle to a stop."""
        was_stopped = self.driver.stopped
        self._braking_steps = self._braking_steps + 1 if dec.braking else 0
        braking = dec.braking and self._braking_steps > self.delay_steps
        self.driver.command(api, braking or hold, v_mps, ay_mps2)
        if self.colour:
            self._paint(api, dec)
        return self.driver.stopped and not was_stopped

    def _paint(self, api: ModuleType, dec: Decision) -> None:
        if self.driver.stopped:
            state = "stopped"
        elif dec.braking:
            state = "braking"
        elif dec.warning:
            state = "warning"
        elif dec.information:
            state = "information"
        else:
            state = "off"
        if state != self._state:
            self._state = state
            api.vehicle.setColor(self.driver.ego_id, COLOURS[state])


@dataclass
class Settings:
    """How vehicles are equipped (one object shared by all vehicles of a plug-in)."""

    profile: VehicleProfile
    config: IWBConfig
    sense_range_m: float = SENSE_RANGE_M
    log_pedestrians: bool = True
    colour: bool = True
    wait_s: float = 60.0
    """How long [s] a vehicle may take to appear before the plug-in raises SumoError."""
    hold_s: float = 0.5
    """How long [s] a stopped vehicle is held before its run ends (distracted driver) or it is
    handed back to SUMO's driver (pedestrian-blind driver)."""
    driver: DriverOption = "distracted"
    """The default driver model of equipped vehicles."""
    per_pedestrian: bool = False
    """Keep each pedestrian's minimum distance and first contact in the outcomes."""
    drive_off_mps: float = DRIVE_OFF_MPS
    """The pedestrian-blind driver's drive-off check speed [m/s] (:data:`DRIVE_OFF_MPS`)."""
    adaptive_range: bool = False
    """Observe, each step, only the persons that can matter: within the controller's
    ``observe_range_m`` (IWB: the sound Information region's extent at the current speed, also
    at ``drive_off_mps``; :class:`iwb.core.decision.RangeLimited`) plus the front overhang,
    at least the recorder's :data:`iwb.core.record.PER_PED_NEAR_M` around the car, at most
    ``sense_range_m``. Decisions are unchanged, since Information is off beyond that; a
    pedestrian entering the range is first seen with its simulator velocity. Slow cars in
    dense walker traffic then cost a fraction (the traffic suite; default off)."""
    skip_standstill: bool = False
    """Do not run IWB while its vehicle stands and it is not braking (it cannot trigger; the
    fleet's default, which saves the predictor for cars queuing at signals)."""
    sensing: SensingSpec | None = None
    """Imperfect knowledge (onboard sensor, V2X, ego noise, actuation delay;
    :mod:`iwb.core.sensing`); None or a perfect spec: the truth, as without it."""


def _config_of(controller: Controller) -> IWBConfig | None:
    """The controller's own IWBConfig, if it has one (IWB and the baselines do)."""
    own = getattr(controller, "config", None)
    return own if isinstance(own, IWBConfig) else None


class EquippedVehicle:
    """One vehicle with IWB: its five stages, its controller state, its outcome and its
    ``notices`` (one line each, also logged as warnings to the ``iwb`` logger)."""

    def __init__(
        self,
        vehicle_id: str,
        settings: Settings,
        controller: Controller,
        scripted: ScriptedPedestrians,
        cruise_mps: float | None = None,
        perception: Perception | None = None,
        driver: DriverOption | None = None,
    ) -> None:
        prof, cfg = settings.profile, settings.config
        self.vehicle_id = vehicle_id
        self.settings = settings
        self.controller = controller
        self.controller_name = type(controller).__name__
        """The controller's registry name (set by :meth:`IWBPlugin.equip`) or class name."""
        self.observe = Observe(
            vehicle_id, prof.geometry.front_m, settings.sense_range_m, scripted, cfg.r_p_m
        )
        option = settings.driver if driver is None else driver
        sensing = settings.sensing
        delay = sensing.ego.actuation_delay_s if sensing is not None else 0.0
        self.act = Act(
            make_driver(option, vehicle_id, prof, cfg.ts_s, cruise_mps, settings.hold_s),
            settings.colour,
            round(delay / cfg.ts_s),
        )
        self.recorder = Recorder(prof.geometry, settings.log_pedestrians, settings.per_pedestrian)
        g = prof.geometry
        route = isinstance(controller, IWBController) and controller.config.prediction == "route"
        self.route_ctrl = controller if route and isinstance(controller, IWBController) else None
        """The controller when it predicts along the route (it then gets the path ahead)."""
        self.path_ahead = (
            PathAheadBuilder(vehicle_id, g.front_m, heading_window_m=g.front_m + g.rear_m)
            if self.route_ctrl is not None
            else None
        )
        self._range_ctrl = controller if isinstance(controller, RangeLimited) else None
        self.robust = controller if isinstance(controller, PerceptAware) else None
        """The controller when it takes the whole percept (tracks' covariances and ages)."""
        if self.robust is not None and settings.sensing is not None:
            self.robust.assume(settings.sensing)
        self._risk_ctrl: RobustIWBController | None = None
        if isinstance(controller, RobustIWBController) and settings.log_pedestrians:
            self._risk_ctrl = controller
        """The robust IWB whose per-pedestrian risk is logged each step (RunLog.risk)."""
        self._range_key: tuple[float, float, int] | None = None
        self._range_m = math.inf
        if settings.adaptive_range:
            self.observe.range_m = self._observe_range
        ctrl_cfg = _config_of(controller) or cfg  # whose speed bounds apply
        self.perceive: Perceive | SensedPerceive = Perceive(
            perception, vp_max_mps=ctrl_cfg.vp_max_mps
        )
        if sensing is not None and not sensing.perfect:
            obstacles = perception.obstacles if perception is not None else ()
            seed = (sensing.seed * 1_000_003 + zlib.crc32(vehicle_id.encode())) & 0xFFFFFFFF
            self.perceive = SensedPerceive(
                sensing, cfg.ts_s, ctrl_cfg.vp_max_mps, obstacles, seed=seed
            )
            if sensing.onboard is not None and sensing.onboard.occlusion:
                self.observe.vehicles_range_m = sensing.onboard.range_m
                self.observe.vehicles_due = self.perceive.frame_due
        self.vp_limit_mps = ped_speed_limit(ctrl_cfg.vp_max_mps)
        self._skip_iwb = (
            controller if settings.skip_standstill and type(controller) is IWBController else None
        )
        """The IWB not run at standstill (:attr:`Settings.skip_standstill`)."""
        self.probe = (
            copy.deepcopy(controller)
            if isinstance(self.act.driver, PedestrianBlindDriver)
            else None
        )
        """A copy of the controller for the drive-off check (:data:`DRIVE_OFF_MPS`)."""
        self.notices: list[str] = []
        self.clamped = 0
        """Steps whose pedestrian speed estimates were clamped to ``vp_limit_mps``."""
        self.finished = False
        self.seen = False

    @property
    def outcome(self) -> Outcome:
        return self.recorder.outcome

    @property
    def log(self) -> RunLog:
        return self.recorder.log

    def finish(self, reason: str) -> None:
        self.finished = True
        self.outcome.end_reason = reason

    def notice(self, text: str) -> None:
        """Keep a one-line notice and log it as a warning."""
        self.notices.append(text)
        LOG.warning("%s", text)

    def step(self, api: ModuleType, t_s: float, collisions: Sequence[Collision]) -> None:
        """One step after SUMO's, the vehicle being in the simulation."""
        self.first_sight(api)
        obs = self.observe(api, t_s)
        self.step_percept(api, t_s, obs, self.perceive(obs), collisions)

    def first_sight(self, api: ModuleType) -> None:
        """Take the vehicle over at its first step (driver, footprint; notices)."""
        if not self.seen:
            self.seen = True
            raised = self.act.driver.take_over(api, float(api.vehicle.getSpeed(self.vehicle_id)))
            if raised:
                self.notice(raised)
            footprint, mismatch = sumo_footprint(
                api, self.vehicle_id, self.settings.profile.geometry
            )
            self.recorder.geometry = footprint  # contact with SUMO's footprint
            if mismatch:
                self.notice(mismatch)

    def step_percept(
        self,
        api: ModuleType,
        t_s: float,
        obs: Observation,
        percept: Percept,
        collisions: Sequence[Collision],
    ) -> None:
        """Decide, act and record on this step's observation and percept (the stages after
        perceive; a fleet observes and perceives all its vehicles at once)."""
        peds = percept.peds
        ego = obs.ego if percept.ego is None else percept.ego  # as the system knows it
        try:
            dec = self._decide(api, ego, peds, percept.ped_ids, percept)
        except StateError:  # no cost on the hot path: only a rejected step pays
            clamped = self._clamped(percept, t_s)
            if clamped is None:
                raise
            peds = clamped
            dec = self._decide(api, ego, peds, percept.ped_ids, percept)
        driver = self.act.driver
        decel_cmd = driver.decel_cmd_mps2  # commanded for the step just ended
        hold = (
            isinstance(driver, PedestrianBlindDriver)
            and driver.restart_due
            and not self._way_clear(api, ego, peds, percept.ped_ids)
        )
        stopped = self.act(api, dec, obs.ego.v, obs.ego.ay, hold)
        if self._risk_ctrl is not None:
            self._log_risk(t_s, percept.ped_ids, self._risk_ctrl)
        ts = self.settings.config.ts_s
        if isinstance(driver, PedestrianBlindDriver):  # runs on after a stop
            self.recorder.record(
                obs,
                percept,
                dec,
                decel_cmd,
                collisions,
                t_s + ts if stopped else None,
                t_s if driver.restarted else None,
            )
            return
        self.recorder.record(
            obs, percept, dec, decel_cmd, collisions, t_s + ts if stopped else None
        )
        t_stop = self.outcome.t_stop_s
        if math.isfinite(t_stop) and t_s >= t_stop + self.settings.hold_s:
            self.finish("ego stopped")

    def _log_risk(self, t_s: float, ids: Sequence[str], ctrl: RobustIWBController) -> None:
        """One ``risk.csv`` row per pedestrian whose Information is on (RunLog.risk)."""
        p, risk, infl = ctrl.p_collision, ctrl.risk, ctrl.inflation_m
        if p.shape[0] != len(ids):
            return
        for i in np.flatnonzero(risk > 0).tolist():
            self.log.risk.append(
                (t_s, ids[i], float(p[i]), int(risk[i]), float(infl[i]), ctrl.warning_level)
            )

    def _decide(
        self,
        api: ModuleType,
        ego: EgoState,
        peds: FloatArray,
        ids: Sequence[str],
        percept: Percept | None = None,
    ) -> Decision:
        """The decide stage on the ego state the system knows; a route-predicting IWB also
        gets the path ahead from SUMO. With ``Settings.skip_standstill`` an IWB that is not
        braking is not run while its vehicle stands and its driver is not held by it: it
        cannot trigger then (no onset at standstill, thesis 3.3), so the outcome is the same."""
        if (
            self._skip_iwb is not None
            and ego.v <= self._skip_iwb.config.standstill_mps
            and not self._skip_iwb.latched
            and not self.act.driver.stopped
        ):
            return Decision.flags(len(ids))
        if self.robust is not None and percept is not None:
            return self.robust.step_percept(ego, dataclasses.replace(percept, peds=peds))
        if self.route_ctrl is None or self.path_ahead is None:
            return self.controller.step(ego, peds, ids)
        path = self.path_ahead(api, self.route_ctrl.reach_m(ego))
        return self.route_ctrl.step(ego, peds, ids, path=path)

    def _observe_range(self, ego: EgoState) -> float:
        """The observed radius with ``adaptive_range`` (:attr:`Settings.adaptive_range`); the
        last value is reused while the speed and lateral acceleration it depends on repeat
        (a car standing in a queue)."""
        key = (ego.v, ego.ay, id(self.recorder.geometry))
        if key == self._range_key:
            return self._range_m
        self._range_key, self._range_m = key, self._observe_range_of(ego)
        return self._range_m

    def _observe_range_of(self, ego: EgoState) -> float:
        s, g = self.settings, self.recorder.geometry
        front = self.settings.profile.geometry.front_m  # CoM -> front bumper (SUMO's position)
        r_car = math.hypot(max(g.front_m, g.rear_m), g.half_width_m)
        floor = front + r_car + PER_PED_NEAR_M + max([s.config.r_p_m, *self.observe.radii.values()])
        ctrl = self._range_ctrl
        if ctrl is None:
            return s.sense_range_m
        need = ctrl.observe_range_m(ego)
        if self.probe is not None and ego.v < s.drive_off_mps:
            need = max(need, ctrl.observe_range_m(EgoState(ego.x, ego.y, ego.psi, s.drive_off_mps)))
        return min(s.sense_range_m, max(floor, front + need))

    def _way_clear(
        self, api: ModuleType, ego: EgoState, peds: FloatArray, ids: Sequence[str]
    ) -> bool:
        """The drive-off check of a stopped vehicle (:data:`DRIVE_OFF_MPS`): True when its
        controller (a fresh copy), given the vehicle at its pose moving at ``drive_off_mps``
        with ax = ay = 0 and this step's pedestrians, neither warns nor brakes (IWB: the
        Warning module finds no collision, thesis 3.2.2; a baseline: it would not trigger)."""
        probe = self.probe
        if probe is None:
            return True
        moving = EgoState(ego.x, ego.y, ego.psi, self.settings.drive_off_mps)
        probe.reset()
        if isinstance(probe, IWBController) and self.route_ctrl is not None:
            path = self.path_ahead(api, probe.reach_m(moving)) if self.path_ahead else None
            dec = probe.step(moving, peds, ids, path=path)
        else:
            dec = probe.step(moving, peds, ids)
        return not (dec.warning or dec.braking)

    def _clamped(self, percept: Percept, t_s: float) -> FloatArray | None:
        """The percept's states with speed estimates above ``vp_limit_mps`` clamped to it, or
        None if none is above. Such estimates come from position jumps, not walking: SUMO
        walkers jump up to 3.5 m in a step at walking areas (measured up to 355 m/s at the
        intersection). The log keeps the estimates; the controller gets the clamped copy."""
        vp = percept.peds[:, PED_V]
        fast = vp > self.vp_limit_mps
        if not fast.any():
            return None
        self.clamped += 1
        if self.clamped == 1:
            i = int(np.flatnonzero(fast)[0])
            self.notice(
                f"vehicle '{self.vehicle_id}': pedestrian '{percept.ped_ids[i]}' speed estimate "
                f"{float(vp[i]):.4g} m/s at t = {t_s:.2f} s is above {self.vp_limit_mps:g} m/s "
                f"(a position jump); such estimates are clamped to {self.vp_limit_mps:g} m/s "
                "for the controller (count: EquippedVehicle.clamped)"
            )
        peds = percept.peds.copy()
        peds[fast, PED_V] = self.vp_limit_mps
        return peds


class IWBPlugin(StepListener):  # type: ignore[misc]
    """IWB as a SUMO StepListener for one or more equipped vehicles (module docstring).

    ``api`` is the libsumo or traci module the simulation runs in. ``vehicle_id`` is equipped
    at once (more with :meth:`equip`). ``controller``: a registry name (``iwb``, ``none``,
    ``rss``, ``ttc1.5``, ...; :mod:`iwb.core.registry`) or a controller object. ``profile``:
    default ``sumo_ego`` (the car calibrated in SUMO); ``config``: default ``IWBConfig()``,
    whose ``ts_s`` SUMO's step length must equal (SumoError otherwise, at :meth:`begin` or the
    first step).
    ``driver``: "distracted" (default: holds ``cruise_mps``, ignores pedestrians, speed mode 0;
    the thesis experiments' driver), "pedestrian_blind" (SUMO drives, blind to pedestrians
    only) or :class:`PedestrianBlind` (blind during given windows; docs/sumo.md section 1.2).
    ``cruise_mps``: the distracted driver's speed (None: the vehicle's speed when the plug-in
    takes over). A vehicle that has not appeared ``wait_s`` after attaching raises SumoError;
    a vehicle's run ends (``finished`` once all have ended) when it leaves the simulation at
    the end of its route ("ego left the simulation"), is removed ("ego removed"), or, with the
    distracted driver, ``hold_s`` after it stopped ("ego stopped"); the pedestrian-blind driver
    is handed back to SUMO ``hold_s`` after each stop and drives on (every activation in
    ``outcome.activations``). ``perception`` (e.g.
    :class:`iwb.core.perception.Occlusion`) decides which pedestrians the controller sees;
    default: all within ``sense_range_m``. ``sensing`` (:class:`iwb.core.sensing.SensingSpec`):
    imperfect knowledge (onboard sensor whose line of sight other SUMO vehicles and the
    perception's obstacles block, V2X messages, a tracker, ego localisation noise, brake
    actuation delay; docs/sensing.md), or the path of its TOML file; default None: the truth.
    ``scripted`` pedestrians are added and moved by the plug-in. ``notices`` lists what the
    plug-in changed or worked around (one line each).

    One plug-in per vehicle (docs/sumo.md section 2.1): equipping a vehicle that another
    plug-in drives in the same simulation is a SumoError until that one is detached
    (:meth:`detach`, ``removeStepListener``, closing the simulation), its vehicle's run has
    ended, or the simulation was restarted or reloaded (a plug-in then ends its runs,
    "simulation reloaded", instead of driving the new simulation's vehicles). An id that is
    a person, or that is still not a vehicle when the simulation has nothing left to insert,
    is a SumoError naming the id."""

    def __init__(
        self,
        api: ModuleType,
        vehicle_id: str | None,
        *,
        controller: Controller | str = "iwb",
        profile: VehicleProfile | None = None,
        config: IWBConfig | None = None,
        cruise_mps: float | None = None,
        sense_range_m: float = SENSE_RANGE_M,
        scripted: Sequence[PedestrianScript] = (),
        log_pedestrians: bool = True,
        colour: bool = True,
        wait_s: float = 60.0,
        hold_s: float = 0.5,
        perception: Perception | None = None,
        driver: DriverOption = "distracted",
        per_pedestrian: bool = False,
        adaptive_range: bool = False,
        sensing: SensingOption = None,
    ) -> None:
        if isinstance(sensing, (str, os.PathLike)):
            sensing = load_sensing(sensing)
        elif sensing is not None and not isinstance(sensing, SensingSpec):
            raise ConfigError(
                "sensing must be a SensingSpec or the path of a sensing TOML file, got "
                f"{type(sensing).__name__} {sensing!r}"
            )
        self.api = api
        self.settings = Settings(
            profile=profile if profile is not None else load_profile(DEFAULT_PROFILE),
            config=config if config is not None else IWBConfig(),
            sense_range_m=sense_range_m,
            log_pedestrians=log_pedestrians,
            colour=colour,
            wait_s=wait_s,
            hold_s=hold_s,
            driver=driver,
            per_pedestrian=per_pedestrian,
            adaptive_range=adaptive_range,
            sensing=sensing,
        )
        self.ts_s = self.settings.config.ts_s
        self.scripted = ScriptedPedestrians(scripted)
        self.perception = perception
        self.vehicles: dict[str, EquippedVehicle] = {}
        self.errors = traci_exceptions(api)
        self._t_attach: float | None = None
        self._sim_key = simulation_key(api)
        self._t_known = self._sim_time()
        """The simulation time [s] the plug-in last saw: a later, smaller one means SUMO was
        restarted or reloaded."""
        self._detached = False
        self._listener_id: int | None = None
        self._notices: list[str] = []
        self._departed: set[str] = set()
        """Vehicles seen departing while an equipped one had not appeared (error hints)."""
        if vehicle_id is not None:
            self.equip(vehicle_id, controller=controller, cruise_mps=cruise_mps)

    def _sim_time(self) -> float:
        """SUMO's time [s], or -inf without a simulation."""
        try:
            return float(self.api.simulation.getTime())
        except self.errors:
            return -math.inf

    def equip(
        self,
        vehicle_id: str,
        *,
        controller: Controller | str = "iwb",
        cruise_mps: float | None = None,
        perception: Perception | None = None,
        driver: DriverOption | None = None,
    ) -> EquippedVehicle:
        """Equip ``vehicle_id`` (present now or later) with its own controller, driver (None:
        the plug-in's) and stages. SumoError if it is a person, if it is not a vehicle and the
        simulation has nothing left to insert, or if another plug-in drives it."""
        self._check_vehicle_id(vehicle_id)
        return self._equip(vehicle_id, controller, cruise_mps, perception, driver)

    def _check_vehicle_id(self, vehicle_id: str) -> None:
        """SumoError if ``vehicle_id`` cannot be a vehicle of the running simulation (none
        running: checked at the steps). An id that is neither present nor pending may still
        come (SUMO reads routes ahead of time, flows and TraCI add vehicles later)."""
        api = self.api
        try:
            present = api.vehicle.getIDList()
            if vehicle_id in present or vehicle_id in api.simulation.getPendingVehicles():
                return
            persons = api.person.getIDList()
            expected = int(api.simulation.getMinExpectedNumber())
        except self.errors:
            return
        if vehicle_id in persons:
            raise SumoError(self._person_error(vehicle_id, present))
        if expected == 0:
            raise SumoError(
                f"no vehicle '{vehicle_id}' in the simulation, which has nothing left to "
                f"insert ({known_ids(vehicle_id, present)})"
            )

    @staticmethod
    def _person_error(vehicle_id: str, vehicles: Collection[str]) -> str:
        return (
            f"'{vehicle_id}' is a person, not a vehicle: IWB equips vehicles "
            f"({known_ids(vehicle_id, vehicles)})"
        )

    def _equip(
        self,
        vehicle_id: str,
        controller: Controller | str,
        cruise_mps: float | None,
        perception: Perception | None,
        driver: DriverOption | None,
    ) -> EquippedVehicle:
        """Equip without checking the id against the simulation (:meth:`equip`)."""
        if vehicle_id in self.vehicles:
            raise SumoError(f"vehicle '{vehicle_id}' is already equipped")
        other = self.driven_by(vehicle_id)
        if other is not None:
            raise SumoError(self._driven_error(vehicle_id, other))
        s = self.settings
        ctrl = (
            make_controller(controller, s.profile, s.config)
            if isinstance(controller, str)
            else controller
        )
        own = _config_of(ctrl)
        if own is not None and abs(own.ts_s - self.ts_s) > TIME_EPS_S:
            raise SumoError(
                f"controller for '{vehicle_id}' has ts {own.ts_s:g} s, the plug-in's config "
                f"{self.ts_s:g} s: pass the same IWBConfig to both"
            )
        vehicle = EquippedVehicle(
            vehicle_id,
            s,
            ctrl,
            self.scripted,
            cruise_mps,
            perception if perception is not None else self.perception,
            driver,
        )
        if isinstance(controller, str):
            vehicle.controller_name = controller
        self.vehicles[vehicle_id] = vehicle
        DRIVERS.setdefault(self._sim_key, {})[vehicle_id] = weakref.ref(self)
        return vehicle

    # ------------------------------------------------------------------ one plug-in per vehicle
    def drives(self, vehicle_id: str) -> bool:
        """Whether this plug-in drives ``vehicle_id``: equipped, its run not ended, the plug-in
        not detached, its simulation not closed (:class:`iwb.sumo.backend.Simulation`),
        restarted or reloaded since its last step."""
        vehicle = self.vehicles.get(vehicle_id)
        if vehicle is None or vehicle.finished or self._detached:
            return False
        now_s = self._sim_time()
        ref = DRIVERS.get(self._sim_key, {}).get(vehicle_id)
        holder: object = ref() if ref is not None else None
        return holder is self and now_s + TIME_EPS_S >= self._t_known

    def driven_by(self, vehicle_id: str) -> IWBPlugin | None:
        """The other plug-in that drives ``vehicle_id`` in this simulation, or None."""
        ref = DRIVERS.get(self._sim_key, {}).get(vehicle_id)
        other = ref() if ref is not None else None
        if not isinstance(other, IWBPlugin) or other is self or not other.drives(vehicle_id):
            return None
        return other

    @staticmethod
    def _driven_error(vehicle_id: str, other: IWBPlugin) -> str:
        name = other.vehicles[vehicle_id].controller_name
        return (
            f"vehicle '{vehicle_id}' is already driven by an iwb plug-in (controller "
            f"'{name}'); detach it first (plugin.detach())"
        )

    def detach(self) -> None:
        """Stop driving: remove the plug-in's StepListener (if registered) and release its
        vehicles, which another plug-in may then equip (they keep the last speed this one
        set until another driver sets one). The vehicles' logs and outcomes stay."""
        self._detached = True
        listener_id, self._listener_id = self._listener_id, None
        if listener_id is not None:
            with warnings.catch_warnings(), contextlib.suppress(*self.errors):
                warnings.simplefilter("ignore")  # already removed by traci
                self.api.removeStepListener(listener_id)

    @property
    def detached(self) -> bool:
        """Detached (:meth:`detach`) or removed as a StepListener: the plug-in does not step
        again."""
        return self._detached

    # ------------------------------------------------------------ single-vehicle shortcuts
    @property
    def ego(self) -> EquippedVehicle:
        """The equipped vehicle, when there is exactly one."""
        if len(self.vehicles) != 1:
            raise SumoError(f"the plug-in equips {len(self.vehicles)} vehicles, not one")
        return next(iter(self.vehicles.values()))

    @property
    def log(self) -> RunLog:
        return self.ego.log

    @property
    def outcome(self) -> Outcome:
        return self.ego.outcome

    @property
    def finished(self) -> bool:
        """All equipped vehicles have ended their runs."""
        return all(v.finished for v in self.vehicles.values())

    @property
    def notices(self) -> list[str]:
        """The plug-in's one-line notices and those of all equipped vehicles (also logged to
        ``iwb`` as warnings)."""
        return [*self._notices, *(n for v in self.vehicles.values() for n in v.notices)]

    def notice(self, text: str) -> None:
        """Keep a one-line notice of the plug-in itself and log it as a warning."""
        self._notices.append(text)
        LOG.warning("%s", text)

    # ------------------------------------------------------------------ StepListener
    def setID(self, ID: int) -> None:  # noqa: N802 - traci's StepListener API
        """Called by traci/libsumo when the listener is added (its id, for :meth:`detach`)."""
        super().setID(ID)
        self._listener_id = ID

    def cleanUp(self) -> None:  # noqa: N802 - traci's StepListener API
        """Called by traci/libsumo when the listener is removed (also when traci closes its
        connection): the plug-in is detached."""
        self._detached = True
        self._listener_id = None

    def begin(self) -> None:
        """Check SUMO's step length, create the scripted pedestrians at the current time (before
        the first step), and show occluders (obstacles of a line-of-sight perception) as
        polygons in sumo-gui."""
        self._check_step_length()
        try:
            self.scripted.add_to(self.api, float(self.api.simulation.getTime()) + self.ts_s)
            obstacles = self.perception.obstacles if self.perception is not None else ()
            for i, poly in enumerate(obstacles):
                self.api.polygon.add(
                    f"iwb_occluder_{i}", poly, (90, 90, 110, 255), fill=True, layer=1
                )
        except self.errors as exc:
            raise SumoError(f"cannot add scripted pedestrians or occluders: {exc}") from exc

    def step(self, t: float = 0.0) -> bool:
        """One plug-in step after SUMO's step; returns False once finished (traci then removes
        the listener)."""
        if self.finished or self._detached:
            return False
        try:
            t_s = float(self.api.simulation.getTime())
            if t_s + TIME_EPS_S < self._t_known:  # SUMO restarted or reloaded since
                self._end_runs("simulation reloaded")
                return False
            self._t_known = t_s
            self._step()
        except self.errors as exc:
            raise SumoError(f"IWB plug-in: {exc}") from exc
        return not self.finished

    def _end_runs(self, reason: str) -> None:
        """End every open run with ``reason`` and stop stepping."""
        for vehicle in self.vehicles.values():
            if not vehicle.finished:
                vehicle.finish(reason)
        self._detached = True

    def _check_step_length(self) -> None:
        """SumoError unless SUMO's step length is the controller's ts (a 0.1 s step with the
        0.01 s controller would brake ten times too weakly)."""
        dt = float(self.api.simulation.getDeltaT())
        if abs(dt - self.ts_s) > TIME_EPS_S:
            raise SumoError(
                f"SUMO step length {dt:g} s differs from the controller's ts {self.ts_s:g} s "
                f"(config.ts_s): start SUMO with --step-length {self.ts_s:g}"
            )

    def _step(self) -> None:
        api = self.api
        t = float(api.simulation.getTime())
        if self._t_attach is None:
            self._check_step_length()  # also when begin() was not called
            self._t_attach = t - self.ts_s
        present = set(api.vehicle.getIDList())
        collisions = self._collisions()
        arrived: set[str] | None = None
        waiting: tuple[set[str], int] | None = None
        for vid, vehicle in self.vehicles.items():
            if vehicle.finished:
                continue
            if vid not in present:
                if not vehicle.seen:
                    if waiting is None:
                        waiting = self._waiting_news(present)
                    self._check_waiting(vid, t, *waiting)
                    continue
                # Arrived in this step (end of route, or removed by SUMO) or removed by the
                # user since the last step: SUMO lists the latter as arrived only until the
                # next step starts (docs/sumo.md section 4, item 23).
                if arrived is None:
                    arrived = set(api.simulation.getArrivedIDList())
                vehicle.finish("ego left the simulation" if vid in arrived else "ego removed")
                continue
            try:
                vehicle.step(api, t, collisions.get(vid, ()))
            except self.errors as exc:
                raise SumoError(f"IWB plug-in, vehicle '{vid}': {exc}") from exc
            except StateError as exc:
                raise StateError(f"IWB plug-in, vehicle '{vid}': {exc}") from exc
        self.scripted.check_and_place(api, t, t + self.ts_s)

    def _waiting_news(self, present: set[str]) -> tuple[set[str], int]:
        """For vehicles not yet seen, once per step: the persons that departed in this step
        and how many vehicles and persons SUMO still expects (the vehicles that ran are kept
        for the error's hint)."""
        api = self.api
        if not self._departed:
            self._departed.update(present)
        if len(self._departed) < MAX_KNOWN_IDS:
            self._departed.update(api.simulation.getDepartedIDList())
        persons = set(api.simulation.getDepartedPersonIDList())
        return persons, int(api.simulation.getMinExpectedNumber())

    def _check_waiting(self, vehicle_id: str, t_s: float, persons: set[str], expected: int) -> None:
        """SumoError for a vehicle not yet seen that is a person, that cannot come any more
        (nothing left to insert) or that has not come within ``wait_s``."""
        assert self._t_attach is not None
        if vehicle_id in persons:
            raise SumoError(self._person_error(vehicle_id, self._departed))
        if expected == 0:
            raise SumoError(
                f"vehicle '{vehicle_id}' never appeared: the simulation has nothing left to "
                f"insert at t = {t_s:.2f} s ({known_ids(vehicle_id, self._departed)})"
            )
        wait_s = self.settings.wait_s
        if t_s - self._t_attach > wait_s:
            raise SumoError(
                f"unknown ego vehicle '{vehicle_id}': not in the simulation after {wait_s:g} s "
                f"({known_ids(vehicle_id, self._departed)})"
            )

    def _collisions(self) -> Mapping[str, list[Collision]]:
        """This step's SUMO collisions, by equipped vehicle."""
        out: dict[str, list[Collision]] = {}
        for c in self.api.simulation.getCollisions():
            for vid, other in ((c.collider, c.victim), (c.victim, c.collider)):
                if vid in self.vehicles:
                    out.setdefault(vid, []).append(
                        Collision(str(other), str(c.type), float(c.colliderSpeed))
                    )
        return out


class PluginOptions(TypedDict, total=False):
    """The keyword options of :class:`IWBPlugin` (and :func:`attach`)."""

    controller: Controller | str
    profile: VehicleProfile | None
    config: IWBConfig | None
    cruise_mps: float | None
    sense_range_m: float
    scripted: Sequence[PedestrianScript]
    log_pedestrians: bool
    colour: bool
    wait_s: float
    hold_s: float
    perception: Perception | None
    driver: DriverOption
    per_pedestrian: bool
    adaptive_range: bool
    sensing: SensingOption


def attach(
    sim: Simulation | ModuleType, vehicle_id: str, **options: Unpack[PluginOptions]
) -> IWBPlugin:
    """Create an :class:`IWBPlugin` for ``vehicle_id`` (``options`` as for the plug-in; the
    profile defaults to ``sumo_ego``), check SUMO's step length against ``config.ts_s``
    (SumoError), create its scripted pedestrians and register it as a StepListener of ``sim``
    (an :class:`iwb.sumo.backend.Simulation`, which removes it again on close, or the
    libsumo/traci module itself). Returns the plug-in; its ``log``, ``outcome`` and
    ``notices`` fill as SUMO steps. SumoError for a vehicle another plug-in drives (one
    plug-in per vehicle; :meth:`IWBPlugin.detach` the other first) or an id that is a person
    (:meth:`IWBPlugin.equip`)."""
    api = sim.api if isinstance(sim, Simulation) else sim
    plugin = IWBPlugin(api, vehicle_id, **options)
    try:
        plugin.begin()
    except BaseException:
        plugin.detach()  # a refused plug-in drives nothing
        raise
    if isinstance(sim, Simulation):
        sim.add_step_listener(plugin)
    else:
        api.addStepListener(plugin)
    return plugin
