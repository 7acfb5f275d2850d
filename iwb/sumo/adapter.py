"""SUMO conventions converted once (docs/sumo.md section 1).

- Positions: SUMO gives a vehicle's FRONT-bumper centre; the predictor wants the CoM, which
  lies ``front_m`` behind it along the body axis.
- Angles: SUMO's are navigational degrees (clockwise from north, 90 = east) of the rear-to-front
  chord; the predictor's yaw is mathematical radians (counter-clockwise from east).
- Lateral acceleration: ``ay = v * yaw_rate`` with a wrap-safe yaw difference between steps
  (SUMO's getLateralSpeed is 0 outside lane changes).
- Pedestrian speed and direction come from the motion between steps (``person.getSpeed`` is wrong
  after moveToXY); a pedestrian seen for the first time takes SUMO's own speed and angle.

- Drivers: the distracted ``EgoDriver`` (speed mode 0) or SUMO's own driver made blind to
  pedestrians only (``PedestrianBlindDriver``, section 1.2); footprint from the vType
  (``sumo_footprint``, section 1.4).

The classes here take the ``api`` module (libsumo or traci) as an argument; none imports it.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import zlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import Literal

import numpy as np

from iwb.core.brake import BrakeActuator
from iwb.core.params import BrakeModel, ConfigError, Geometry
from iwb.core.pedestrians import PedestrianScript
from iwb.core.state import EgoState, FloatArray
from iwb.sumo.backend import traci_exceptions

VAR_POSITION = 0x42
"""TraCI variable id of a position (traci.constants.VAR_POSITION)."""
CMD_GET_PERSON_VARIABLE = 0xAE
"""TraCI command id for person variables (traci.constants.CMD_GET_PERSON_VARIABLE)."""


def wrap_angle(a_rad: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (a_rad + math.pi) % (2.0 * math.pi) - math.pi


def yaw_from_sumo(angle_deg: float) -> float:
    """SUMO navigational angle [deg, clockwise from north] -> yaw [rad, CCW from east]."""
    return wrap_angle(math.radians(90.0 - angle_deg))


def yaw_from_sumo_array(angle_deg: FloatArray) -> FloatArray:
    """:func:`yaw_from_sumo` for an array of angles (NaN stays NaN)."""
    return np.asarray((np.radians(90.0 - angle_deg) + math.pi) % (2.0 * math.pi) - math.pi)


def sumo_from_yaw(yaw_rad: float) -> float:
    """Yaw [rad, CCW from east] -> SUMO navigational angle [deg, 0..360)."""
    return (90.0 - math.degrees(yaw_rad)) % 360.0


def com_from_front(x_m: float, y_m: float, yaw_rad: float, front_m: float) -> tuple[float, float]:
    """CoM position from the front-bumper centre: ``front_m`` back along the body axis."""
    return x_m - front_m * math.cos(yaw_rad), y_m - front_m * math.sin(yaw_rad)


class EgoSensor:
    """Reads the ego's state in the predictor's frame (docs/model.md section 1) every step.

    ``ay`` is the median of the last three ``v * yaw rate`` samples: SUMO's angle (the chord
    between the bumpers' lane positions) jumps for one step when a bumper crosses a lane
    boundary (up to 40 % of v^2/R at R = 5 m); the median removes such single-step spikes and
    delays a genuine change by one step (0.01 s)."""

    def __init__(self, ego_id: str, front_m: float) -> None:
        self.ego_id = ego_id
        self.front_m = front_m
        self._last: tuple[float, float] | None = None  # (time s, yaw rad)
        self._ay_raw: list[float] = []
        self.front_xy: tuple[float, float] = (math.nan, math.nan)

    def read(self, api: ModuleType, t_s: float) -> EgoState:
        veh, vid = api.vehicle, self.ego_id
        fx, fy = veh.getPosition(vid)
        angle = veh.getAngle(vid)
        v, ax = float(veh.getSpeed(vid)), float(veh.getAcceleration(vid))
        yaw = yaw_from_sumo(angle)
        yaw_rate = 0.0
        if self._last is not None and t_s > self._last[0]:
            yaw_rate = wrap_angle(yaw - self._last[1]) / (t_s - self._last[0])
        self._last = (t_s, yaw)
        self.front_xy = (float(fx), float(fy))
        x, y = com_from_front(float(fx), float(fy), yaw, self.front_m)
        raw = self._ay_raw
        raw.append(v * yaw_rate)
        if len(raw) > 3:
            del raw[0]
        ay = sorted(raw)[1] if len(raw) == 3 else raw[-1]
        return EgoState(x, y, yaw, v, ax, ay)


class EgoDriver:
    """The ego's longitudinal control (docs/sumo.md section 1).

    A distracted driver holds ``cruise_mps`` and ignores pedestrians (speedMode 0: SUMO's own
    safety checks off; the speed is set every step). When the automatic brake is engaged the
    brake actuator (jerk-limited ramp + friction circle, parameters from the vehicle profile)
    sets the deceleration; once stopped the ego is held at standstill and its run ends
    (``hands_back`` False: it is never handed back)."""

    hands_back = False
    """Whether the driver takes the vehicle back after a stop (then a drive can have several
    activations, and the act stage's restart rule decides when)."""
    restarted = False
    """The last command handed the vehicle back (never, for this driver)."""
    creep_mps: float | None = None
    """The speed cap [m/s] while the vehicle creeps after a hand-back (None: not creeping)."""

    def __init__(self, ego_id: str, model: BrakeModel, ts_s: float, cruise_mps: float | None):
        if cruise_mps is not None and not (math.isfinite(cruise_mps) and cruise_mps >= 0.0):
            raise ConfigError(f"cruise speed must be a finite speed >= 0 m/s, got {cruise_mps!r}")
        self.ego_id = ego_id
        self.ts_s = ts_s
        self.cruise_mps = cruise_mps
        self.actuator = BrakeActuator(model, ts_s)
        self.stopped = False
        self.decel_cmd_mps2 = 0.0

    @property
    def restart_due(self) -> bool:
        """Stopped long enough to be handed back at the next command (never, for this
        driver)."""
        return False

    @property
    def idle(self) -> bool:
        """SUMO drives the vehicle and a command without braking changes nothing but the
        driver's view (never, for this driver: it sets the cruise speed every step)."""
        return False

    def release(self, api: ModuleType, creep_mps: float | None) -> None:
        """Hand the vehicle back to its driver (this one never is: RuntimeError)."""
        raise RuntimeError(f"the distracted driver of '{self.ego_id}' is never handed back")

    def take_over(self, api: ModuleType, v_mps: float) -> str | None:
        """Switch SUMO's driver off for the ego (speed and lane-change modes 0), and raise its
        decel and emergencyDecel to the brake model's peak where they are lower (SUMO's
        default vType has 4.5 and 9 m/s^2 and would report every full brake as "emergency
        braking"; docs/sumo.md section 1.2). Returns a one-line notice when it raised them."""
        veh, vid = api.vehicle, self.ego_id
        veh.setSpeedMode(vid, 0)
        veh.setLaneChangeMode(vid, 0)
        if self.cruise_mps is None:
            self.cruise_mps = v_mps
        peak = self.actuator.model.peak_decel_mps2
        decel, emergency = float(veh.getDecel(vid)), float(veh.getEmergencyDecel(vid))
        if decel >= peak and emergency >= peak:
            return None
        veh.setEmergencyDecel(vid, max(emergency, peak))  # first: never below decel
        veh.setDecel(vid, max(decel, peak))
        return (
            f"vehicle '{vid}': decel {decel:g} and emergencyDecel {emergency:g} m/s^2 raised to "
            f"the brake model's peak {peak:g} m/s^2 (else SUMO reports emergency braking)"
        )

    def command(self, api: ModuleType, braking: bool, v_mps: float, ay_mps2: float) -> float:
        """Set the speed SUMO applies during the next step; returns the commanded deceleration
        [m/s^2, >= 0] for that step."""
        if self.stopped:
            decel, v_next = 0.0, 0.0
        elif braking or self.actuator.decel_mps2 > 0.0:
            decel = self.actuator.step(True, ay_mps2)
            v_next = max(v_mps - decel * self.ts_s, 0.0)
            decel = (v_mps - v_next) / self.ts_s
            self.stopped = v_next <= 0.0
        else:
            assert self.cruise_mps is not None
            v_next, decel = self.cruise_mps, 0.0
        api.vehicle.setSpeed(self.ego_id, v_next)
        self.decel_cmd_mps2 = decel
        return decel


FOOTPRINT_TOL_M = 1e-6
"""vType and profile footprints within this of each other [m] count as equal."""


def sumo_footprint(
    api: ModuleType, vehicle_id: str, profile: Geometry
) -> tuple[Geometry, str | None]:
    """The vehicle's footprint from its vType (docs/sumo.md section 1.4): ``vehicle.getLength``
    and ``getWidth``, placed from the front bumper (SUMO's reference point). The CoM stays where
    the sensor puts it, the profile's ``front_m`` behind the front bumper, so ``rear_m = length
    - front_m`` and ``half_width_m = width / 2``; the rectangle is then exactly SUMO's. Returns
    ``profile`` itself when the two agree within FOOTPRINT_TOL_M (else a one-line notice);
    ConfigError for a vType not longer than the profile's front overhang."""
    length = float(api.vehicle.getLength(vehicle_id))
    width = float(api.vehicle.getWidth(vehicle_id))
    p_len, p_width = profile.front_m + profile.rear_m, 2.0 * profile.half_width_m
    if abs(length - p_len) <= FOOTPRINT_TOL_M and abs(width - p_width) <= FOOTPRINT_TOL_M:
        return profile, None
    if not (length > profile.front_m and width > 0.0):
        raise ConfigError(
            f"vehicle '{vehicle_id}': vType footprint {length:g} x {width:g} m cannot hold the "
            f"profile's CoM {profile.front_m:g} m behind the front bumper"
        )
    geometry = dataclasses.replace(
        profile, rear_m=length - profile.front_m, half_width_m=0.5 * width
    )
    return geometry, (
        f"vehicle '{vehicle_id}': vType footprint {length:g} x {width:g} m differs from the "
        f"profile's {p_len:g} x {p_width:g} m: prediction and contact use the vType's (CoM "
        f"{profile.front_m:g} m behind the front bumper), the dynamics stay the profile's"
    )


def person_types(api: ModuleType) -> list[str]:
    """Ids of every vType whose vehicle class is ``pedestrian`` (sorted)."""
    vt = api.vehicletype
    return sorted(str(t) for t in vt.getIDList() if vt.getVehicleClass(t) == "pedestrian")


def ignore_persons(api: ModuleType, vehicle_id: str, person_vtypes: str) -> None:
    """Make SUMO's driver of ``vehicle_id`` blind to persons of the space-separated
    ``person_vtypes`` at junctions and crossings (``junctionModel.ignoreTypes``; "" to see
    them again; docs/sumo.md section 1.2)."""
    api.vehicle.setParameter(vehicle_id, "junctionModel.ignoreTypes", person_vtypes)


DriverName = Literal["distracted", "pedestrian_blind", "attentive"]
"""Driver names of the plug-in's ``driver=`` option (docs/sumo.md section 1.2)."""


@dataclass(frozen=True, slots=True)
class EyesOffRoad:
    """Eyes-off-road episodes of an attentive driver (docs/sumo.md section 1.2): glances away
    whose durations are lognormal (median ``median_s``, log-sd ``sigma``, cut at ``max_s``)
    separated by eyes-on-road intervals that are exponential (mean ``mean_gap_s``); drawn
    per vehicle from ``seed`` and the vehicle id, so a vehicle and its unassisted twin have
    the same episodes. Defaults: median 0.8 s and sigma 0.45 (85 % of glances under 1.3 s,
    2 % over 2 s), a gap of 5 s on average (eyes off the road about 15 % of the time), in
    the range of the off-road glance statistics of naturalistic driving (100-Car study,
    Klauer et al. 2006, NHTSA DOT HS 810 594; SHRP2, Victor et al. 2015, report S2-S08A-RW-1)
    and of the NHTSA (2013) distraction guideline's 2 s glance criterion; chosen, not
    fitted."""

    median_s: float = 0.8
    sigma: float = 0.45
    max_s: float = 4.0
    mean_gap_s: float = 5.0
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("median_s", "sigma", "max_s", "mean_gap_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f"EyesOffRoad.{name} must be a finite value > 0, got {value!r}")

    def episodes(self, vehicle_id: str, t0_s: float) -> Iterator[tuple[float, float]]:
        """The episodes [start, end] (simulation seconds) of ``vehicle_id`` after ``t0_s``,
        drawn lazily, in order."""
        rng = np.random.default_rng([self.seed, zlib.crc32(vehicle_id.encode())])
        t = t0_s
        while True:
            t += float(rng.exponential(self.mean_gap_s))
            length = min(float(rng.lognormal(math.log(self.median_s), self.sigma)), self.max_s)
            yield t, t + length
            t += length

    def windows(self, vehicle_id: str, t0_s: float, t1_s: float) -> tuple[tuple[float, float], ...]:
        """The episodes of ``vehicle_id`` starting in [t0_s, t1_s]."""
        return tuple(itertools.takewhile(lambda w: w[0] <= t1_s, self.episodes(vehicle_id, t0_s)))


@dataclass(frozen=True, slots=True)
class PedestrianBlind:
    """SUMO's driver with right of way, signals and car-following, missing pedestrians
    (docs/sumo.md section 1.2) during ``windows`` (closed intervals [start, end] in
    simulation seconds) or during its ``lapses`` (eyes-off-road episodes), always when
    neither is given (the stress test's pedestrian-blind driver). ``alert_after_activation``:
    after an activation of the automatic brake the driver sees pedestrians (yields) until it
    has cleared the junction or crossing ahead, as a driver is after an emergency brake.
    ``lane_change_mode`` is SUMO's (0: keeps its lane; otherwise it overtakes a stopped
    leader)."""

    windows: tuple[tuple[float, float], ...] | None = None
    lane_change_mode: int = 0
    lapses: EyesOffRoad | None = None
    alert_after_activation: bool = False

    def __post_init__(self) -> None:
        for w in self.windows or ():
            if len(w) != 2 or not all(math.isfinite(x) for x in w) or w[0] > w[1]:
                raise ConfigError(f"distraction window must be finite (start, end), got {w!r}")

    @property
    def always(self) -> bool:
        """Blind all the time (no windows, no lapses)."""
        return self.windows is None and self.lapses is None

    def blind_at(self, t_s: float, lapse: tuple[float, float] | None = None) -> bool:
        """Whether the driver misses pedestrians at ``t_s`` (``lapse``: its current
        eyes-off-road episode)."""
        if self.always:
            return True
        if lapse is not None and lapse[0] <= t_s <= lapse[1]:
            return True
        return any(a <= t_s <= b for a, b in self.windows or ())


ATTENTIVE = PedestrianBlind(lapses=EyesOffRoad(), alert_after_activation=True)
"""The ``attentive`` driver: SUMO's (it yields at crossings by its junction model), blind to
pedestrians only during its eyes-off-road episodes, alert after an activation."""


class Lapses:
    """One vehicle's eyes-off-road episodes as time goes on (:class:`EyesOffRoad`)."""

    def __init__(self, model: EyesOffRoad, vehicle_id: str, t0_s: float) -> None:
        self._episodes = model.episodes(vehicle_id, t0_s)
        self.current = next(self._episodes)
        """The episode [start, end] in progress or next."""

    def at(self, t_s: float) -> tuple[float, float]:
        """The episode in progress or next at ``t_s`` (times must not go back)."""
        while t_s > self.current[1]:
            self.current = next(self._episodes)
        return self.current


EMERGENCY_MARGIN_MPS2 = 0.1
"""emergencyDecel is set this much [m/s^2] above the brake model's peak for SUMO's own driver
(SUMO warns of emergency braking at a deceleration of emergencyDecel or more)."""
SPEED_MODE_SUMO = 31
"""SUMO's default speed mode: all safety checks on (signals, leader, right of way)."""


class PedestrianBlindDriver(EgoDriver):
    """SUMO drives, blind to pedestrians when its :class:`PedestrianBlind` spec says
    (``junctionModel.ignoreTypes`` = every person vType, refreshed when vTypes are added;
    speed mode 31; ``setSpeed(-1)``). When the automatic brake engages: speed mode 0 and the
    brake model's speed every step (as :class:`EgoDriver`); at standstill held at least
    ``hold_s``, then handed back to SUMO by :meth:`release` when the act stage's restart rule
    says so, possibly creeping at a capped speed first (docs/sumo.md section 1.2): a drive
    can have several activations. ``restarted`` is True after the step that handed back; with
    ``alert_after_activation`` the driver sees pedestrians from the activation until it is
    on a normal edge other than the one it braked on (past the junction or crossing)."""

    hands_back = True

    def __init__(
        self, ego_id: str, model: BrakeModel, ts_s: float, spec: PedestrianBlind, hold_s: float
    ) -> None:
        super().__init__(ego_id, model, ts_s, None)
        if not (math.isfinite(hold_s) and hold_s >= 0.0):
            raise ConfigError(f"hold_s must be a finite time >= 0 s, got {hold_s!r}")
        self.spec = spec
        self.hold_steps = round(hold_s / ts_s)
        self.engaged = False
        self.restarted = False
        self.blind = False
        self.alert_on: str | None = None
        """The road the driver braked on while alert after an activation (None: not alert)."""
        self.lapses: Lapses | None = None
        self._held = 0
        self._n_types = -1
        self._ignored = ""

    @property
    def restart_due(self) -> bool:
        """Stopped and held longer than ``hold_s``: the restart rule may hand the ego back."""
        return self.stopped and self._held > self.hold_steps

    @property
    def idle(self) -> bool:
        """SUMO drives (not stopped, not engaged, no creeping cap, the brake released): a
        command without braking only updates the driver's view of pedestrians."""
        return not (self.stopped or self.engaged or self.creep_mps is not None) and (
            self.actuator.decel_mps2 <= 0.0
        )

    def take_over(self, api: ModuleType, v_mps: float) -> str | None:
        """Hand the ego to SUMO's driver, which keeps the vType's decel for its own braking;
        only emergencyDecel is raised, just above the brake model's peak where it is lower
        (SUMO reports a deceleration at or above emergencyDecel as "emergency braking";
        docs/sumo.md section 1.2). Returns a one-line notice when it raised it."""
        veh, vid = api.vehicle, self.ego_id
        peak = self.actuator.model.peak_decel_mps2 + EMERGENCY_MARGIN_MPS2
        emergency = float(veh.getEmergencyDecel(vid))
        notice = None
        if emergency < peak:
            veh.setEmergencyDecel(vid, peak)
            notice = (
                f"vehicle '{vid}': emergencyDecel {emergency:g} m/s^2 raised to {peak:g} m/s^2, "
                "above the brake model's peak (else SUMO reports emergency braking)"
            )
        if self.spec.lapses is not None:
            self.lapses = Lapses(self.spec.lapses, vid, float(api.simulation.getTime()))
        veh.setLaneChangeMode(vid, self.spec.lane_change_mode)
        veh.setSpeedMode(vid, SPEED_MODE_SUMO)
        veh.setSpeed(vid, -1.0)
        self._see(api)
        return notice

    def _see(self, api: ModuleType) -> None:
        """Set ``junctionModel.ignoreTypes`` for the current time and person vTypes."""
        spec = self.spec
        if self.alert_on is not None:
            road = str(api.vehicle.getRoadID(self.ego_id))
            if road and not road.startswith(":") and road != self.alert_on:
                self.alert_on = None  # cleared the junction or crossing
        t_s = float(api.simulation.getTime()) if not spec.always else 0.0
        lapse = self.lapses.at(t_s) if self.lapses is not None else None
        blind = spec.blind_at(t_s, lapse) and self.alert_on is None
        n = int(api.vehicletype.getIDCount()) if blind else self._n_types
        if blind == self.blind and n == self._n_types:
            return
        ignored = " ".join(person_types(api)) if blind else ""
        self.blind, self._n_types = blind, n
        if ignored != self._ignored:
            self._ignored = ignored
            ignore_persons(api, self.ego_id, ignored)

    def command(self, api: ModuleType, braking: bool, v_mps: float, ay_mps2: float) -> float:
        """Brake model while braking, hold at standstill, SUMO otherwise; returns the
        commanded deceleration [m/s^2] (0 while SUMO drives or the ego is held)."""
        self.restarted = False
        veh, vid = api.vehicle, self.ego_id
        engage = braking or self.actuator.decel_mps2 > 0.0
        if engage and not self.stopped and not self.engaged:
            self.engaged = True
            self.creep_mps = None
            veh.setSpeedMode(vid, 0)
            if self.spec.alert_after_activation:
                road = str(veh.getRoadID(vid))
                self.alert_on = road if not road.startswith(":") else ""
        self._see(api)
        if self.stopped:
            self._held += 1
            self.decel_cmd_mps2 = 0.0
            return 0.0
        if self.engaged:
            return super().command(api, True, v_mps, ay_mps2)
        self.decel_cmd_mps2 = 0.0
        return 0.0

    def release(self, api: ModuleType, creep_mps: float | None) -> None:
        """Hand the ego back to SUMO's driver (speed mode 31), at most at ``creep_mps`` [m/s]
        while creeping (None: free; also lifts an earlier cap)."""
        veh, vid = api.vehicle, self.ego_id
        if self.stopped:
            veh.setSpeedMode(vid, SPEED_MODE_SUMO)
            self.stopped = self.engaged = False
            self.restarted = True
            self._held = 0
            self.actuator.reset()
        self.creep_mps = creep_mps
        veh.setSpeed(vid, -1.0 if creep_mps is None else creep_mps)


class ScriptedPedestrians:
    """Adds scripted pedestrians to SUMO and places them exactly with moveToXY(keepRoute=2)
    each step (docs/sumo.md section 1). Each gets a long, very slow walking stage on its
    nearest footway so that SUMO never ends it. Known SUMO limit: on a *walking area* (the
    sidewalk corner of a crossing) SUMO 1.28 does not put the person where moveToXY says
    (metres off); placement errors are measured every step in ``max_error_m``."""

    PERSON_TYPE = "iwb_scripted"

    def __init__(self, scripts: Sequence[PedestrianScript]) -> None:
        ids = [s.pid for s in scripts]
        if len(set(ids)) != len(ids):
            raise ConfigError(f"duplicate scripted pedestrian ids: {ids}")
        self.scripts = {s.pid: s for s in scripts}
        self.max_error_m: dict[str, float] = {s.pid: 0.0 for s in scripts}
        self.gone: set[str] = set()
        self._errors: tuple[type[BaseException], ...] = ()

    def add_to(self, api: ModuleType, t_next_s: float) -> None:
        """Create the persons, placed where they must be after the coming step (which ends at
        ``t_next_s``); call before that step."""
        if not self.scripts:
            return
        if self.PERSON_TYPE not in api.vehicletype.getIDList():
            api.vehicletype.copy("DEFAULT_PEDTYPE", self.PERSON_TYPE)
        for pid, script in self.scripts.items():
            x, y, heading, _ = script.state(t_next_s)
            edge, pos = self._footway(api, x, y)
            api.person.add(pid, edge, pos, depart=-3, typeID=self.PERSON_TYPE)
            length = api.lane.getLength(f"{edge}_0")
            api.person.appendWalkingStage(
                pid, [edge], length if pos < length / 2 else 0.0, -1, 1e-4
            )
            api.person.moveToXY(pid, "", x, y, sumo_from_yaw(heading), 2)

    @staticmethod
    def _footway(api: ModuleType, x: float, y: float) -> tuple[str, float]:
        edge, pos, _ = api.simulation.convertRoad(x, y, False, "pedestrian")
        if not edge.startswith(":"):
            return str(edge), float(pos)
        for cand in api.edge.getIDList():
            if not cand.startswith(":") and "pedestrian" in api.lane.getAllowed(f"{cand}_0"):
                return str(cand), 0.0
        raise ConfigError("the net has no footway for scripted pedestrians")

    def check_and_place(self, api: ModuleType, t_s: float, t_next_s: float) -> None:
        """Measure where SUMO put each pedestrian at ``t_s``, then place it for ``t_next_s``."""
        errors = self._errors or traci_exceptions(api)
        self._errors = errors
        for pid, script in self.scripts.items():
            if pid in self.gone:
                continue
            try:  # cheaper than person.getIDList (0.7 ms with 150 walkers)
                px, py = api.person.getPosition(pid)
            except errors:
                self.gone.add(pid)  # removed or arrived
                continue
            x, y, _, _ = script.state(t_s)
            err = math.hypot(px - x, py - y)
            if err > self.max_error_m[pid]:
                self.max_error_m[pid] = err
            x, y, heading, _ = script.state(t_next_s)
            api.person.moveToXY(pid, "", x, y, sumo_from_yaw(heading), 2)
