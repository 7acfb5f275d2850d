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
import math
from collections.abc import Sequence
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
        veh = api.vehicle
        fx, fy = veh.getPosition(self.ego_id)
        yaw = yaw_from_sumo(veh.getAngle(self.ego_id))
        v = float(veh.getSpeed(self.ego_id))
        ax = float(veh.getAcceleration(self.ego_id))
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
        return EgoState(x=x, y=y, psi=yaw, v=v, ax=ax, ay=ay)


class EgoDriver:
    """The ego's longitudinal control (docs/sumo.md section 1).

    A distracted driver holds ``cruise_mps`` and ignores pedestrians (speedMode 0: SUMO's own
    safety checks off; the speed is set every step). When the automatic brake is engaged the
    brake actuator (jerk-limited ramp + friction circle, parameters from the vehicle profile)
    sets the deceleration; once stopped the ego is held at standstill and its run ends
    (``hands_back`` False: it is never handed back)."""

    hands_back = False
    """Whether the driver takes the vehicle back after a stop (then a drive can have several
    activations, and the plug-in's drive-off check decides when)."""
    restarted = False
    """The last command handed the vehicle back (never, for this driver)."""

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
    ``profile`` itself when the two agree within FOOTPRINT_TOL_M (else a one-line notice)."""
    length = float(api.vehicle.getLength(vehicle_id))
    width = float(api.vehicle.getWidth(vehicle_id))
    p_len, p_width = profile.front_m + profile.rear_m, 2.0 * profile.half_width_m
    if abs(length - p_len) <= FOOTPRINT_TOL_M and abs(width - p_width) <= FOOTPRINT_TOL_M:
        return profile, None
    geometry = dataclasses.replace(
        profile, rear_m=length - profile.front_m, half_width_m=0.5 * width
    )
    return geometry, (
        f"vehicle '{vehicle_id}': vType footprint {length:g} x {width:g} m differs from the "
        f"profile's {p_len:g} x {p_width:g} m: contact uses the vType's (CoM {profile.front_m:g} m "
        "behind the front bumper), the controller's prediction the profile's"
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


DriverName = Literal["distracted", "pedestrian_blind"]
"""Driver names of the plug-in's ``driver=`` option (docs/sumo.md section 1.2)."""


@dataclass(frozen=True, slots=True)
class PedestrianBlind:
    """A driver who misses pedestrians only (docs/sumo.md section 1.2): SUMO's driver with
    right of way, signals and car-following, blind to persons during ``windows`` (closed
    intervals [start, end] in simulation seconds; None: always). ``lane_change_mode`` is
    SUMO's (0: keeps its lane; otherwise it overtakes a stopped leader)."""

    windows: tuple[tuple[float, float], ...] | None = None
    lane_change_mode: int = 0

    def __post_init__(self) -> None:
        for w in self.windows or ():
            if len(w) != 2 or not all(math.isfinite(x) for x in w) or w[0] > w[1]:
                raise ConfigError(f"distraction window must be finite (start, end), got {w!r}")

    def blind_at(self, t_s: float) -> bool:
        """Whether the driver misses pedestrians at ``t_s``."""
        if self.windows is None:
            return True
        return any(a <= t_s <= b for a, b in self.windows)


SPEED_MODE_SUMO = 31
"""SUMO's default speed mode: all safety checks on (signals, leader, right of way)."""


class PedestrianBlindDriver(EgoDriver):
    """SUMO drives, blind to pedestrians (``junctionModel.ignoreTypes`` = every person vType,
    refreshed when vTypes are added; speed mode 31; ``setSpeed(-1)``). When the automatic
    brake engages: speed mode 0 and the brake model's speed every step (as :class:`EgoDriver`);
    at standstill held ``hold_s`` and, while the plug-in's drive-off check says the way is not
    clear, longer (``command(braking=True)``); then handed back to SUMO (``setSpeed(-1)``,
    speed mode 31), which moves off: a drive can have several activations
    (docs/sumo.md section 1.2). ``restarted`` is True after the command that handed back."""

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
        self._held = 0
        self._n_types = -1
        self._ignored = ""

    @property
    def restart_due(self) -> bool:
        """Stopped and held ``hold_s``: the next command hands the ego back to SUMO unless it
        is told to keep braking (the plug-in's drive-off check)."""
        return self.stopped and self._held >= self.hold_steps

    def take_over(self, api: ModuleType, v_mps: float) -> str | None:
        """Raise decel as :meth:`EgoDriver.take_over`, then hand the ego to SUMO's driver."""
        notice = super().take_over(api, v_mps)
        veh, vid = api.vehicle, self.ego_id
        veh.setLaneChangeMode(vid, self.spec.lane_change_mode)
        veh.setSpeedMode(vid, SPEED_MODE_SUMO)
        veh.setSpeed(vid, -1.0)
        self._see(api)
        return notice

    def _see(self, api: ModuleType) -> None:
        """Set ``junctionModel.ignoreTypes`` for the current time and person vTypes."""
        t_s = float(api.simulation.getTime()) if self.spec.windows is not None else 0.0
        blind = self.spec.blind_at(t_s)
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
        self._see(api)
        veh, vid = api.vehicle, self.ego_id
        if self.stopped:
            self._held += 1
            if self._held > self.hold_steps and not braking:
                veh.setSpeed(vid, -1.0)
                veh.setSpeedMode(vid, SPEED_MODE_SUMO)
                self.stopped = self.engaged = False
                self.restarted = True
                self._held = 0
                self.actuator.reset()
            self.decel_cmd_mps2 = 0.0
            return 0.0
        if braking or self.actuator.decel_mps2 > 0.0:
            if not self.engaged:
                self.engaged = True
                veh.setSpeedMode(vid, 0)
            return super().command(api, True, v_mps, ay_mps2)
        self.decel_cmd_mps2 = 0.0
        return 0.0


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
