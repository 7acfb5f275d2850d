"""One equipped vehicle's pipeline, built once from the plug-in's options (docs/sumo.md
section 2):

    observe  (SUMO truth: the vehicle at its CoM, persons in range)   -> Observation
    perceive (what the system knows: perfect, line of sight, sensing) -> Percept
    decide   (the controller's decide contract, iwb.core.decision)    -> Decision
    act      (driver and brake model set the speed; the driver's restart after a stop)
    record   (contact, outcome, per-step log)

:func:`build_vehicle` picks every stage from the options, the controller's declared needs
(path ahead, idle speed, observed range) and the observation source (the plug-in's
:class:`PersonField`, one read of all persons per step, with the vehicle's own tracker or the
field's shared one for a fleet); no stage asks what type another is.
``observe`` and ``act`` talk to SUMO; ``perceive``, ``decide`` and ``record`` are SUMO-free
(:mod:`iwb.core.perception`, :mod:`iwb.core.decision`, :mod:`iwb.core.record`).
"""

from __future__ import annotations

import dataclasses
import logging
import math
import os
import zlib
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field
from itertools import chain
from operator import itemgetter
from types import ModuleType
from typing import Any, cast

import numpy as np
import numpy.typing as npt

from iwb.core.decision import BoolArray, Controller, Decision
from iwb.core.params import ConfigError, IWBConfig, VehicleProfile, load_profile
from iwb.core.path import PathAhead, poses_along
from iwb.core.pedestrians import PedestrianScript
from iwb.core.perception import (
    Observation,
    Perceive,
    Percept,
    Perception,
    PerfectPerception,
    RowIds,
    WalkerTracker,
)
from iwb.core.recommended import RECOMMENDED_CONTROLLER, RECOMMENDED_PROFILE
from iwb.core.record import PER_PED_NEAR_M, Collision, Outcome, Recorder, RunLog
from iwb.core.sensing import SensedPerceive, SensingSpec, load_sensing
from iwb.core.state import PED_V, EgoState, FloatArray, StateError, ped_speed_limit
from iwb.sumo.adapter import (
    ATTENTIVE,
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
from iwb.sumo.path_ahead import PathAheadBuilder

VAR_SPEED, VAR_ANGLE = 0x40, 0x43
"""TraCI variable ids of a speed and an angle (traci.constants)."""
PERSON_VARS = [VAR_POSITION, VAR_SPEED, VAR_ANGLE]
"""What the plug-in reads of every person each step."""
_POSITION, _SPEED, _ANGLE = itemgetter(VAR_POSITION), itemgetter(VAR_SPEED), itemgetter(VAR_ANGLE)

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
"""The experiments' and studies' vehicle profile: the ego calibrated in SUMO (docs/model.md
9.2). The plug-in's own default is the recommended one (:data:`RECOMMENDED_PROFILE`)."""
GO_HORIZON_S = 4.0
"""A stopped vehicle whose driver hands back is "clear to go" when its controller would not
need to brake anywhere on its moving-off trajectory over this horizon [s] (at SUMO's default
2.6 m/s^2 the car covers 21 m and reaches 37 km/h: past the crossing or junction it waits
at; :class:`RestartRule`, docs/sumo.md section 1.2)."""
GO_SAMPLE_S = 0.2
"""Spacing [s] of the moving-off trajectory's checked states."""
GO_CHECK_S = 0.1
"""How often [s] a waiting or creeping vehicle asks the restart rule."""
CREEP_MPS = 1.0
"""Speed cap [m/s] of a vehicle handed back to creep: when moving off at full acceleration
is not clear but creeping at this speed is."""
UNCHANGED_M = 0.5
"""A pedestrian accepted at a go decision keeps being ignored by the controller while it is
within this distance [m] of where it was predicted to be (constant velocity from the go
decision) and its velocity within :data:`UNCHANGED_MPS` of the one it had."""
UNCHANGED_MPS = 0.5
WARY_WINDOW_S = 10.0
"""A pedestrian that triggered two activations within this time [s] is treated warily by the
restart rule until this long after the last one (a walker who stops and goes at the kerb)."""
WARY_MPS = 1.5
"""A wary pedestrian may start walking at this speed [m/s] at any moment, in any of four
directions (across the car's heading either way, towards it, along it)."""
PLAUSIBLE_AY_MPS2 = 8.0
"""The lane fallback's bound [m/s^2]: about the most lateral acceleration tyres give on dry
asphalt (friction coefficient about 0.8). SUMO moves a car along its lane's polyline, and where
a lane's shape jumps sideways (a widening road, a short internal lane) the car's heading swings
by tens of degrees within metres: ay from its heading then reads 10-70 m/s^2 at 35-50 km/h on
SUMO's Braunschweig scenario, an arc no real car drives (docs/sumo.md section 1.5)."""
PLAUSIBLE_WINDOW_S = 0.5
"""The lane fallback stays on this long [s] after the last implausible ay (the swing's
counter-swing reads lower but is no arc of the car's motion either)."""
LOG = logging.getLogger("iwb")
"""Where the plug-in's notices go (as warnings), besides ``IWBPlugin.notices``."""

DriverOption = DriverName | PedestrianBlind
"""The ``driver=`` option: "distracted" (:class:`EgoDriver`, default), "attentive" (with
eyes-off-road lapses), "pedestrian_blind" (always blind) or a :class:`PedestrianBlind`
(docs/sumo.md 1.2)."""
SensingOption = SensingSpec | str | os.PathLike[str] | None
"""The ``sensing=`` option: a spec, or the path of a sensing TOML file (as ``iwb run
--sensing`` takes it; :func:`iwb.core.sensing.load_sensing`)."""


def _default_profile() -> VehicleProfile:
    return load_profile(RECOMMENDED_PROFILE)


@dataclass
class PluginOptions:
    """Every option of the plug-in (:class:`iwb.sumo.plugin.IWBPlugin`, :func:`attach
    <iwb.sumo.plugin.attach>` and :class:`iwb.sumo.fleet.FleetPlugin` take them as keywords),
    documented here once; one object shared by all vehicles of a plug-in."""

    controller: Controller | str = RECOMMENDED_CONTROLLER
    """The controller of the vehicle equipped at creation: a registry name (default
    ``iwb_safe``, the recommended configuration; ``iwb`` the thesis's, ``none``, ``rss``,
    ``ttc1.5``, ...; :mod:`iwb.core.registry`) or a controller object."""
    profile: VehicleProfile = field(default_factory=_default_profile)
    """The vehicle profile (default ``sumo_ego_aeb``: the car calibrated in SUMO with a
    brake chain's dead time, :mod:`iwb.core.recommended`)."""
    config: IWBConfig = field(default_factory=IWBConfig)
    """The predictor's settings; SUMO's step length must equal its ``ts_s`` (SumoError)."""
    cruise_mps: float | None = None
    """The distracted driver's speed [m/s] (None: the vehicle's speed at take-over)."""
    sense_range_m: float = SENSE_RANGE_M
    """Radius [m] around the front bumper of the persons each vehicle observes."""
    scripted: Sequence[PedestrianScript] = ()
    """Pedestrians added and moved by the plug-in (exact positions, moveToXY)."""
    log_pedestrians: bool = True
    """Keep the per-step, per-pedestrian log (RunLog.peds, risk rows)."""
    colour: bool = True
    """Colour equipped vehicles by state in sumo-gui (:data:`COLOURS`)."""
    wait_s: float = 60.0
    """How long [s] a vehicle may take to appear before the plug-in raises SumoError."""
    hold_s: float = 0.5
    """How long [s] a stopped vehicle is held before its run ends (distracted driver) or it is
    handed back to SUMO's driver (pedestrian-blind driver)."""
    perception: Perception | None = None
    """Which pedestrians the controller sees (e.g. :class:`iwb.core.perception.Occlusion`);
    None: all within ``sense_range_m``."""
    driver: DriverOption = "distracted"
    """The default driver model: "distracted" (holds ``cruise_mps``, ignores pedestrians,
    speed mode 0; the thesis experiments' driver), "attentive" (SUMO drives and yields,
    blind to pedestrians only during eyes-off-road episodes, alert after an activation;
    :data:`iwb.sumo.adapter.ATTENTIVE`), "pedestrian_blind" (SUMO drives, always blind to
    pedestrians: the stress test) or a :class:`PedestrianBlind` (docs/sumo.md section 1.2).
    The last three are handed back after each stop by the :class:`RestartRule`."""
    per_pedestrian: bool = False
    """Keep each pedestrian's minimum distance and first contact in the outcomes."""
    log_steps: bool = True
    """Keep every step's row of each vehicle's log (``RunLog.steps``); off: only the last one
    (a fleet's default: a car's rows grow with the time it drives, about 0.4 kB per step, so
    a retired vehicle, freed only by the cyclic garbage collector, held them: docs/fleet.md)."""
    adaptive_range: bool = False
    """Observe, each step, only the persons that can matter: within the controller's
    ``observe_range_m`` (IWB: the sound Information region's extent at the current speed, for
    a stopped vehicle whose driver hands back also over its moving-off trajectory) plus the
    front overhang, at least the
    recorder's :data:`iwb.core.record.PER_PED_NEAR_M` around the car, at most
    ``sense_range_m``. Decisions are unchanged, since Information is off beyond that; a
    pedestrian entering the range is first seen with its simulator velocity. Slow cars in
    dense walker traffic then cost a fraction (the traffic suite; default off)."""
    sensing: SensingOption = None
    """Imperfect knowledge (onboard sensor whose line of sight other SUMO vehicles and the
    perception's obstacles block, V2X, ego noise, actuation delay; :mod:`iwb.core.sensing`,
    docs/sensing.md), or the path of its TOML file; None or a perfect spec: the truth."""
    skip_standstill: bool = False
    """Do not run a controller while its vehicle stands and it is not braking, where it
    cannot trigger (:attr:`iwb.core.decision.Controller.idle_below_mps`; the fleet's default,
    which saves the predictor for cars queuing at signals)."""
    skip_standing: bool = False
    """With ``skip_standstill`` and a shared person field (a fleet's default): a vehicle that
    stands (speed 0) while SUMO drives it (not braking, held or creeping) is only read and
    its driver's view of pedestrians updated; it is not observed, decided or recorded in
    that step (its log has no row; :attr:`EquippedVehicle.quiet_steps` counts them). Its
    decisions are unchanged: a controller that does not run at standstill cannot trigger
    there, and the shared tracker keeps every person's track. Off with the pedestrian logs,
    per-pedestrian outcomes or colours, which such steps would miss."""
    creep_mps: float | None = CREEP_MPS
    """The restart rule's creeping speed cap [m/s] (:data:`CREEP_MPS`; None: no creeping,
    a stopped vehicle is held until moving off at full acceleration is clear)."""
    lane_fallback: bool = False
    """While the car's ay has been implausible (above :data:`PLAUSIBLE_AY_MPS2` within
    :data:`PLAUSIBLE_WINDOW_S`), a controller that can predicts along the path ahead (SUMO's
    lanes, :meth:`iwb.core.decision.Controller.decide_along`) instead of the arc of the car's
    state (docs/sumo.md section 1.5). Off for the thesis experiments, whose curves are driven
    at up to 30 m/s^2 on purpose; on in the traffic and fleet studies and ``iwb-sumo``."""
    spec: SensingSpec | None = field(init=False, default=None, repr=False)
    """``sensing`` loaded (None: the truth)."""

    def __post_init__(self) -> None:
        if cast(VehicleProfile | None, self.profile) is None:  # an explicit None: the default
            self.profile = _default_profile()
        if cast(IWBConfig | None, self.config) is None:
            self.config = IWBConfig()
        sensing = self.sensing
        if isinstance(sensing, (str, os.PathLike)):
            sensing = load_sensing(sensing)
        elif sensing is not None and not isinstance(sensing, SensingSpec):
            raise ConfigError(
                "sensing must be a SensingSpec or the path of a sensing TOML file, got "
                f"{type(sensing).__name__} {sensing!r}"
            )
        self.sensing = self.spec = sensing

    @classmethod
    def of(cls, base: PluginOptions | None = None, **overrides: Any) -> PluginOptions:
        """``base`` (default: all defaults) with ``overrides``; ConfigError for an unknown
        option, naming it."""
        names = {f.name for f in dataclasses.fields(cls) if f.init}
        unknown = sorted(set(overrides) - names)
        if unknown:
            raise ConfigError(
                f"unknown plug-in option {unknown[0]!r} (options: {', '.join(sorted(names))})"
            )
        return dataclasses.replace(base, **overrides) if base else cls(**overrides)


# ---------------------------------------------------------------------------------- observe
def network_context(
    api: ModuleType, domain: int, variables: list[int], which: int = 0
) -> str | None:
    """Subscribe ``variables`` of every object of ``domain`` (a TraCI context domain) for
    good, by one context subscription around the network's junction ``which`` (an index into
    its junction ids) whose range covers the network's boundary twice over; returns that
    junction (None: the network has no such junction). SUMO merges the results of every
    context subscription around one object, so each domain gets its own junction.
    A subscription around a junction outlives every vehicle, so a vehicle the user removes
    costs nothing (a lasting subscription of, or around, that vehicle makes SUMO's next
    step fail; measured with libsumo 1.28, docs/sumo.md section 4, item 23)."""
    junctions = sorted(api.junction.getIDList())
    if not -len(junctions) <= which < len(junctions):
        return None
    (x0, y0), (x1, y1) = api.simulation.getNetBoundary()
    reach_m = 2.0 * math.hypot(x1 - x0, y1 - y0) + 1000.0
    anchor = str(junctions[which])
    api.junction.subscribeContext(anchor, domain, reach_m, variables)
    return anchor


class PersonField:
    """Every person of the simulation, read once per step for all of a plug-in's vehicles: one
    lasting context subscription (position, speed, angle) around a junction that covers the
    whole network (:meth:`subscribe_new`), its results once per step (:meth:`read`); with
    :meth:`update` also one :class:`iwb.core.perception.WalkerTracker` for all (a fleet's
    shared truth, states bounded by ``vp_max_mps``). Scripted pedestrians are placed at their
    scripted (true) positions with their radius and NaN speed and heading (SUMO misplaces
    persons on walking areas; their SUMO speed is wrong after moveToXY). Each vehicle takes
    the persons within its observed radius (:meth:`near`, the circle a context subscription
    covers). No subscription is tied to a vehicle, so a vehicle the user removes costs
    nothing (a lasting context subscription around it makes SUMO's next step fail, docs/sumo.md
    section 4, item 23); persons removed through TraCI by the user between steps are not
    supported. The subscription replaces a person context subscription the user made around
    the same junction (the network's first by id)."""

    def __init__(self, scripted: ScriptedPedestrians, r_p_m: float, vp_max_mps: float) -> None:
        self.scripts = scripted.scripts
        self.r_p_m = r_p_m
        self.tracker = WalkerTracker(vp_max_mps)
        self.t_read_s = -math.inf
        self.t_s = -math.inf
        self.ids: tuple[str, ...] = ()
        self.xy: FloatArray = np.zeros((0, 2))
        self.speed: FloatArray = np.zeros(0)
        self.angle: FloatArray = np.zeros(0)
        """SUMO's navigational angles [deg] (NaN for scripted pedestrians)."""
        self.heading: FloatArray = np.zeros(0)
        self.radius: FloatArray = np.zeros(0)
        self.states: FloatArray = np.zeros((0, 4))
        self._row: dict[str, int] = {}
        self._width: dict[str, float] = {}
        self._started = False
        self._anchor: str | None = None
        """The junction the persons' context subscription is around (None: per person)."""

    def subscribe_new(self, api: ModuleType) -> None:
        """Subscribe, at the first call, every person of the network for good: one context
        subscription (position, speed, angle) around a junction whose range covers the
        network's boundary twice over, which SUMO answers with each step (measured on the busy
        intersection, 300 walkers: SUMO's step +59 %, where one subscription per person costs
        +136 %). A network without junctions falls back to one subscription per person, made
        as it departs."""
        if not self._started:
            self._started = True
            self._anchor = network_context(api, CMD_GET_PERSON_VARIABLE, PERSON_VARS)
            if self._anchor is not None:
                return
            new = sorted(
                set(api.person.getIDList()) | set(api.simulation.getDepartedPersonIDList())
            )
        elif self._anchor is not None:
            return
        else:
            new = list(api.simulation.getDepartedPersonIDList())
        for pid in new:
            api.person.subscribe(pid, PERSON_VARS)

    def _results(self, api: ModuleType) -> dict[str, dict[int, Any]]:
        """This step's subscription results: person id -> variable id -> value."""
        if self._anchor is not None:
            out: dict[str, dict[int, Any]] = api.junction.getContextSubscriptionResults(
                self._anchor
            )
            return out or {}
        every: dict[str, dict[int, Any]] = api.person.getAllSubscriptionResults()
        return every

    def read(self, api: ModuleType, t_s: float) -> None:
        """Read every person at ``t_s`` (once per step at most)."""
        if t_s <= self.t_read_s:
            return
        self.t_read_s = t_s
        res = self._results(api)
        ids = (
            sorted(res)
            if self._anchor is not None
            else sorted(p for p in res if VAR_POSITION in res[p])
        )
        rows = list(map(res.__getitem__, ids))
        n = len(ids)
        xy = np.fromiter(chain.from_iterable(map(_POSITION, rows)), np.float64, 2 * n).reshape(n, 2)
        speed = np.fromiter(map(_SPEED, rows), dtype=np.float64, count=n)
        ang = np.fromiter(map(_ANGLE, rows), dtype=np.float64, count=n)
        radius = np.full(n, self.r_p_m)
        if self.scripts:
            for i, pid in enumerate(ids):
                script = self.scripts.get(pid)
                if script is not None:
                    st = script.state(t_s)
                    xy[i] = st[0], st[1]
                    speed[i] = ang[i] = math.nan
                    if script.radius_m is not None:
                        radius[i] = script.radius_m
        names = tuple(ids)
        if names != self.ids:  # the same persons keep the same tuple (trackers map by rows)
            self.ids = names
        self.xy, self.speed, self.angle, self.radius = xy, speed, ang, radius
        self.heading = yaw_from_sumo_array(ang)
        self._row = {}

    def update(self, api: ModuleType, t_s: float) -> None:
        """Read and track every person at ``t_s`` (once per step at most)."""
        self.read(api, t_s)
        if t_s <= self.t_s:
            return
        self.t_s = t_s
        self.states = self.tracker.track(
            t_s, self.ids, self.xy, self.heading, self.speed, self.motion
        )

    def row(self, pid: str) -> int:
        """The row of ``pid`` in this step's arrays (KeyError if absent)."""
        if not self._row:
            self._row = {p: i for i, p in enumerate(self.ids)}
        return self._row[pid]

    def motion(self, pid: str) -> tuple[float, float]:
        """(heading rad, speed m/s) of ``pid`` at its first sighting (script or SUMO, the
        heading from SUMO's angle as :func:`yaw_from_sumo`)."""
        script = self.scripts.get(pid)
        if script is not None:
            return script.state(self.t_read_s)[2:]
        i = self.row(pid)
        return yaw_from_sumo(float(self.angle[i])), float(self.speed[i])

    def near(self, x_m: float, y_m: float, r_m: float) -> npt.NDArray[np.int64]:
        """Rows of the persons within ``r_m`` of (x, y) (a context subscription's circle)."""
        if not self.ids:
            return np.zeros(0, dtype=np.int64)
        d2 = (self.xy[:, 0] - x_m) ** 2 + (self.xy[:, 1] - y_m) ** 2
        return np.flatnonzero(d2 <= r_m * r_m)

    def sumo_radius(self, api: ModuleType, rows: npt.NDArray[np.int64]) -> FloatArray:
        """Half the SUMO width [m] of the persons ``rows`` (their footprint for the SSM)."""
        out = np.empty(rows.shape[0])
        for k, i in enumerate(rows.tolist()):
            pid = self.ids[i]
            w = self._width.get(pid)
            if w is None:
                w = self._width[pid] = float(api.person.getWidth(pid))
            out[k] = 0.5 * w
        return out


class Observe:
    """The observe stage of one vehicle: its state (front bumper -> CoM, navigational angle ->
    yaw, ay = v * yaw rate) and every person within its observed radius around the front
    bumper, taken from the plug-in's :class:`PersonField` (one read of all persons per step,
    no subscription per vehicle). The same read carries SUMO's speed and angle of every
    person: the observation's ``ped_sumo_speed_mps`` / ``ped_sumo_heading_rad`` (NaN for
    scripted pedestrians) for the walker tracker (docs/sumo.md section 2.2)."""

    VAR_SPEED = VAR_SPEED
    VAR_ANGLE = VAR_ANGLE
    VAR_LENGTH = 0x44
    VAR_WIDTH = 0x4D
    CMD_GET_VEHICLE_VARIABLE = 0xA4

    def __init__(
        self,
        field: PersonField,
        vehicle_id: str,
        front_m: float,
        sense_range_m: float,
        scripted: ScriptedPedestrians,
    ) -> None:
        self.field = field
        self.vehicle_id = vehicle_id
        self.sensor = EgoSensor(vehicle_id, front_m)
        self.sense_range_m = sense_range_m
        self.radii = {p: s.radius_m for p, s in scripted.scripts.items() if s.radius_m is not None}
        self.rows: npt.NDArray[np.int64] = np.zeros(0, dtype=np.int64)
        """The field's rows this step's observation holds."""
        self._ego: tuple[float, EgoState] | None = None
        self.range_m: Callable[[EgoState], float] | None = None
        """Observed radius [m] around the front bumper for the vehicle's state (None:
        ``sense_range_m``; :class:`ObserveRange` with ``adaptive_range``)."""
        self.vehicles_range_m = 0.0
        """Radius [m] of the other vehicles whose footprints the observation carries (0:
        none; an onboard sensor with occlusion sets it to its range)."""
        self.vehicles_due: Callable[[float], bool] = lambda t_s: True
        """Whether the footprints are needed at ``t_s`` (the sensor's frame times)."""

    def radius_m(self, ego: EgoState) -> float:
        """This step's observed radius [m] around the front bumper."""
        return self.sense_range_m if self.range_m is None else self.range_m(ego)

    def _persons(self, api: ModuleType, t_s: float) -> None:
        self.field.read(api, t_s)

    def read_ego(self, api: ModuleType, t_s: float) -> EgoState:
        """The vehicle's state at ``t_s`` (read once per step; the observation reuses it)."""
        if self._ego is None or self._ego[0] != t_s:
            self._ego = (t_s, self.sensor.read(api, t_s))
        return self._ego[1]

    def __call__(self, api: ModuleType, t_s: float) -> Observation:
        f = self.field
        self._persons(api, t_s)
        ego = self.read_ego(api, t_s)
        fx, fy = self.sensor.front_xy
        rows = self.rows = f.near(fx, fy, self.radius_m(ego))
        need = self.vehicles_range_m > 0 and self.vehicles_due(t_s)
        vehicles = self._vehicles(api, t_s) if need else None
        return Observation(
            t_s, ego, (fx, fy), RowIds(f.ids, rows), f.xy[rows], f.radius[rows], f.motion,
            f.speed[rows], f.heading[rows], vehicles,
        )  # fmt: skip

    def _vehicles(self, api: ModuleType, t_s: float) -> FloatArray:
        """(M, 4, 2) footprint corners [m] of every other vehicle within
        ``vehicles_range_m`` of the front bumper (SUMO: position = front-bumper centre,
        navigational angle; the vType's length and width), by a one-step context
        subscription (begin = end = now: answered at once, dropped by SUMO before its next
        step, so a vehicle the user removes leaves none behind)."""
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


PersonSource = PersonField
"""The shared source of a fleet's truth (:class:`PersonField` with its tracker)."""


class SharedObserve(Observe):
    """The observe stage on a shared, tracked :class:`PersonField`: the vehicle's own state,
    and the persons of the field within its observed radius; their tracked states go to
    :class:`SharedPerceive`."""

    def _persons(self, api: ModuleType, t_s: float) -> None:
        self.field.update(api, t_s)


class SharedPerceive:
    """The perceive stage on a shared source: the truth, as the source tracked it."""

    def __init__(self, observe: SharedObserve) -> None:
        self.observe = observe

    def __call__(self, obs: Observation) -> Percept:
        states = self.observe.field.states[self.observe.rows]
        return Percept(obs.ped_ids, states, obs.ped_radius_m, True)


PerceiveStage = Callable[[Observation], Percept]


class ObserveRange:
    """The observed radius with ``adaptive_range`` (:attr:`PluginOptions.adaptive_range`);
    the last value is reused while the speed and lateral acceleration it depends on repeat (a
    car standing in a queue)."""

    def __init__(
        self,
        options: PluginOptions,
        controller: Controller,
        recorder: Recorder,
        radii: Sequence[float],
        restart: RestartRule | None,
    ) -> None:
        self.options, self.controller, self.recorder = options, controller, recorder
        self.r_p_max_m = max([options.config.r_p_m, *radii])
        self.restart = restart
        self._key: tuple[float, float, int] | None = None
        self._range_m = math.inf

    def __call__(self, ego: EgoState) -> float:
        key = (ego.v, ego.ay, id(self.recorder.geometry))
        if key != self._key:
            self._key, self._range_m = key, self._of(ego)
        return self._range_m

    def _of(self, ego: EgoState) -> float:
        s, g, ctrl = self.options, self.recorder.geometry, self.controller
        front = s.profile.geometry.front_m  # CoM -> front bumper (SUMO's position)
        r_car = math.hypot(max(g.front_m, g.rear_m), g.half_width_m)
        floor = front + r_car + PER_PED_NEAR_M + self.r_p_max_m
        need = ctrl.observe_range_m(ego)
        if self.restart is not None:  # the moving-off trajectory the restart rule checks
            s_go, v_go = self.restart.reach()
            if ego.v < v_go:
                moving = EgoState(ego.x, ego.y, ego.psi, v_go)
                need = max(need, s_go + ctrl.observe_range_m(moving))
        return min(s.sense_range_m, max(floor, front + need))


# ---------------------------------------------------------------------------------- decide
PathSource = Callable[[ModuleType, float], PathAhead | None]
"""The path ahead [m] of a given length for the vehicle (None without route prediction)."""


def _no_path(api: ModuleType, reach_m: float) -> None:
    return None


class Decide:
    """The decide stage: the controller's :meth:`decide <iwb.core.decision.Controller.decide>`
    on the ego state the system knows and the percept, with the path ahead when the
    controller predicts along it. With ``skip_standstill`` a controller is not run while its
    vehicle stands at or below its ``idle_below_mps``, it is not latched and its driver is not
    held by it: it cannot trigger then (no onset at standstill, thesis 3.3), so the outcome is
    the same. Pedestrian speed estimates above the controller's bound are clamped
    (:meth:`_clamped`)."""

    def __init__(
        self,
        vehicle_id: str,
        controller: Controller,
        path: PathSource,
        skip_standstill: bool,
        vp_max_mps: float,
        notice: Callable[[str], None],
    ) -> None:
        self.vehicle_id, self.controller, self.path = vehicle_id, controller, path
        self.idle_mps = controller.idle_below_mps if skip_standstill else -math.inf
        self.vp_limit_mps = ped_speed_limit(vp_max_mps)
        self.notice = notice
        self.clamped = 0
        """Steps whose pedestrian speed estimates were clamped to ``vp_limit_mps``."""
        self.visible: Callable[[float, EgoState, Percept], BoolArray | None] | None = None
        """Which pedestrians the controller sees (None: all; the restart rule's hysteresis,
        :meth:`RestartRule.visible`)."""
        self.lanes: PathSource | None = None
        """The lane fallback's path source (None: off; :attr:`PluginOptions.lane_fallback`)."""
        self.implausible_s = -math.inf
        """When [s] the car's ay was last above :data:`PLAUSIBLE_AY_MPS2`."""
        self.fallback_steps = 0
        """Steps decided along the lanes by the fallback."""

    def __call__(
        self, api: ModuleType, t_s: float, ego: EgoState, percept: Percept, held: bool
    ) -> tuple[Decision, Percept]:
        """The decision, and the percept it was taken on (clamped speeds); ``held``: the
        driver holds the vehicle stopped."""
        ctrl = self.controller
        if ego.v <= self.idle_mps and not ctrl.latched and not held:
            return Decision.flags(len(percept.ped_ids)), percept
        keep = self.visible(t_s, ego, percept) if self.visible is not None else None
        along = self.lanes is not None and self._implausible(t_s, ego)
        try:
            return self._decide(api, ego, percept, keep, along), percept
        except StateError:  # no cost on the hot path: only a rejected step pays
            clamped = self._clamped(percept, t_s)
            if clamped is None:
                raise
            return self._decide(api, ego, clamped, keep, along), clamped

    def _implausible(self, t_s: float, ego: EgoState) -> bool:
        """Whether the lane fallback is on at ``t_s`` (:data:`PLAUSIBLE_AY_MPS2`)."""
        if abs(ego.ay) > PLAUSIBLE_AY_MPS2:
            self.implausible_s = t_s
        return t_s - self.implausible_s <= PLAUSIBLE_WINDOW_S + 1e-9

    def _decide(
        self,
        api: ModuleType,
        ego: EgoState,
        percept: Percept,
        keep: BoolArray | None,
        along: bool = False,
    ) -> Decision:
        """The controller's decision on the pedestrians ``keep`` (None: all) shows it, with
        per-pedestrian flags (False for the hidden) and trigger for all of ``percept``;
        ``along``: predicted along the lanes (the fallback)."""
        rows = None if keep is None else np.flatnonzero(keep)
        sub = percept if rows is None else _subset(percept, rows)
        if along and self.lanes is not None:
            self.fallback_steps += 1
            path = self.lanes(api, self.controller.reach_m(ego))
            dec = self.controller.decide_along(ego, sub, path)
        else:
            dec = self.controller.decide(ego, sub, self._path(api, ego))
        if rows is None:
            return dec
        n = len(percept.ped_ids)
        flags = []
        for arr in (dec.info, dec.warn, dec.brake):
            full = np.zeros(n, dtype=np.bool_)
            full[rows] = arr
            flags.append(full)
        trigger = None if dec.trigger is None else int(rows[dec.trigger])
        return dataclasses.replace(
            dec, info=flags[0], warn=flags[1], brake=flags[2], trigger=trigger
        )

    def _path(self, api: ModuleType, ego: EgoState) -> PathAhead | None:
        """The path ahead the controller needs this step (None if it needs none)."""
        ctrl = self.controller
        return self.path(api, ctrl.reach_m(ego)) if ctrl.needs_path else None

    def _clamped(self, percept: Percept, t_s: float) -> Percept | None:
        """The percept with speed estimates above ``vp_limit_mps`` clamped to it, or None if
        none is above. Such estimates come from position jumps, not walking: SUMO walkers
        jump up to 3.5 m in a step at walking areas (measured up to 355 m/s at the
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
        return dataclasses.replace(percept, peds=peds)


def _subset(percept: Percept, rows: npt.NDArray[np.int64]) -> Percept:
    """The pedestrians ``rows`` of ``percept`` (no longer complete)."""

    def pick(a: FloatArray | None) -> FloatArray | None:
        return None if a is None else a[rows]

    given = percept.ped_ids
    ids = given.take(rows) if isinstance(given, RowIds) else [given[i] for i in rows.tolist()]
    return Percept(
        ids, percept.peds[rows], percept.ped_radius_m[rows], False, pick(percept.cov),
        pick(percept.age_s), percept.ego, pick(percept.meas_xy),
    )  # fmt: skip


# ---------------------------------------------------------------------------------- act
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
    named = {"pedestrian_blind": PedestrianBlind(), "attentive": ATTENTIVE}
    spec = named.get(option, option) if isinstance(option, str) else option
    if not isinstance(spec, PedestrianBlind):
        raise ConfigError(
            f"unknown driver {option!r}: 'distracted', 'attentive', 'pedestrian_blind' or "
            "PedestrianBlind(...)"
        )
    return PedestrianBlindDriver(vehicle_id, profile.brake_model, ts_s, spec, hold_s)


@dataclass(frozen=True, slots=True)
class GoDecision:
    """A hand-back by the :class:`RestartRule` at ``t_s`` from the CoM ``xy`` at ``v_mps``,
    checked clear for accelerations ``accel_mps2`` (low, high) up to ``cap_mps`` (None: the
    free moving-off), with the pedestrians it accepted: id -> (x m, y m, vx m/s, vy m/s)."""

    t_s: float
    xy: tuple[float, float]
    v_mps: float
    accel_mps2: tuple[float, float]
    cap_mps: float | None
    accepted: dict[Hashable, tuple[float, float, float, float]]


class RestartRule:
    """The restart rule of a driver that hands back (docs/sumo.md section 1.2), part of the
    act stage: a stopped (or creeping) vehicle is "clear to go" when its controller would not
    need to brake anywhere on its moving-off trajectory: at every state of the car moving off
    from its pose along the path ahead with the driver's real acceleration (the vType's
    ``accel``, and half of it for a driver who dawdles or follows a slower leader) over
    :data:`GO_HORIZON_S`, every :data:`GO_SAMPLE_S`, with the pedestrians moved on at their
    constant velocities, :meth:`Controller.brake_needed
    <iwb.core.decision.Controller.brake_needed>` (the same prediction that triggers braking)
    is False, for the pedestrians that reach past the front bumper line of that state (those
    beside or behind it a forward-moving car cannot run into: walking into its side is not a
    braking matter; in SUMO they walk through a car that stands on their crossing). Not clear
    at full acceleration but clear creeping at ``creep_mps``: handed back
    with that speed cap, lifted once moving off is clear. Hysteresis: the pedestrians a go
    decision accepted stay hidden from the controller (:meth:`visible`) while their state is
    unchanged (within :data:`UNCHANGED_M` of their predicted place and :data:`UNCHANGED_MPS`
    of their velocity), the car moves within the checked trajectories and the horizon lasts,
    so a decision to go is not reversed for the same pedestrian unless it changes while it
    reaches past the front bumper line (beside the car it cannot be run into). A pedestrian
    that triggered two activations within :data:`WARY_WINDOW_S` is, until that long after the
    last, also checked as if walking off at :data:`WARY_MPS` in four directions: a third
    activation for it within the window would be a brake loop."""

    def __init__(
        self,
        controller: Controller,
        path: PathSource,
        creep_mps: float | None,
        ts_s: float,
        front_reach_m: float,
    ) -> None:
        self.controller, self.path, self.creep_mps = controller, path, creep_mps
        self.front_reach_m = front_reach_m
        """A pedestrian centre this far [m] ahead of the CoM or more reaches past the front
        bumper line (front overhang minus the disc radius)."""
        self.accel_mps2 = 2.6
        """The driver's acceleration [m/s^2] (the vType's, set when the vehicle appears)."""
        self.go: GoDecision | None = None
        self.onsets: dict[Hashable, list[float]] = {}
        """Brake onset times [s] by trigger (:meth:`onset`)."""
        self._wary: set[Hashable] = set()
        self.checks = 0
        """How often the rule was asked."""
        self.evaluated = 0
        """How often it evaluated the moving-off trajectories (asked with inputs other than
        those of the last check, which found the way not clear: :meth:`_inputs`)."""
        self._last_inputs: tuple[Any, ...] | None = None
        self._checked_path: bytes | None = None
        """The points of the path ahead the last evaluation checked (None: none)."""
        self._next_s = -math.inf
        self._eps_s = 0.5 * ts_s
        self._tau = np.arange(1, round(GO_HORIZON_S / GO_SAMPLE_S) + 1) * GO_SAMPLE_S

    def onset(self, t_s: float, trigger: Hashable | None) -> None:
        """An activation of the automatic brake at ``t_s`` for ``trigger``."""
        if trigger is not None:
            self.onsets.setdefault(trigger, []).append(t_s)

    def wary(self, t_s: float) -> set[Hashable]:
        """The pedestrians treated warily at ``t_s`` (class docstring)."""
        out = set()
        for pid, times in self.onsets.items():
            last = times[-1]
            if (
                len(times) >= 2
                and last - times[-2] <= WARY_WINDOW_S
                and t_s - last <= WARY_WINDOW_S
            ):
                out.add(pid)
        return out

    def reach(self) -> tuple[float, float]:
        """(distance m, speed m/s) the moving-off car reaches from standstill by the horizon."""
        t = GO_HORIZON_S
        return 0.5 * self.accel_mps2 * t * t, self.accel_mps2 * t

    def __call__(
        self, api: ModuleType, t_s: float, ego: EgoState, percept: Percept, driver: EgoDriver
    ) -> None:
        """Ask (every :data:`GO_CHECK_S`) for a vehicle held after its stop or creeping, and
        release it when it is clear."""
        waiting = driver.restart_due
        if not (waiting or driver.creep_mps is not None) or t_s < self._next_s:
            return
        self._next_s = t_s + GO_CHECK_S - self._eps_s
        self.checks += 1
        self._wary = self.wary(t_s) if self.onsets else set()
        inputs = self._inputs(ego, percept, waiting, driver.creep_mps)
        if inputs == self._last_inputs and self._same_path(api, ego):
            return  # what the answer depends on is as at the last check: still not clear
        self._last_inputs = inputs
        self.evaluated += 1
        if self._clear(api, ego, percept, None):
            self._release(api, t_s, ego, percept, driver, None)
        elif (
            waiting
            and self.creep_mps is not None
            and self._clear(api, ego, percept, self.creep_mps)
        ):
            self._release(api, t_s, ego, percept, driver, self.creep_mps)

    def _inputs(
        self, ego: EgoState, percept: Percept, waiting: bool, creep_mps: float | None
    ) -> tuple[Any, ...]:
        """What the answer of a check depends on besides the path ahead
        (:meth:`_same_path`): the car's state, the pedestrians (ids, states, radii, ages),
        the wary ones and whether the car waits or creeps (the controller, its footprint and
        the driver's acceleration are fixed once the vehicle is in the simulation). Equal
        inputs give the same answer, so a check with the inputs of the last one, which found
        the way not clear, is skipped."""
        age = percept.age_s
        return (
            (ego.x, ego.y, ego.psi, ego.v, ego.ax, ego.ay, waiting, creep_mps),
            tuple(percept.ped_ids),
            percept.peds.tobytes(),
            percept.ped_radius_m.tobytes(),
            None if age is None else age.tobytes(),
            percept.complete,
            frozenset(self._wary),
        )

    def _same_path(self, api: ModuleType, ego: EgoState) -> bool:
        """The path ahead is the one the last evaluation checked (asked only when the other
        inputs are the same: pedestrians that move change those first)."""
        path = self.path(api, self._reach_m(ego, None)[1])
        return (None if path is None else path.xy.tobytes()) == self._checked_path

    def _release(
        self,
        api: ModuleType,
        t_s: float,
        ego: EgoState,
        percept: Percept,
        driver: EgoDriver,
        cap: float | None,
    ) -> None:
        peds = percept.peds
        vx, vy = peds[:, PED_V] * np.cos(peds[:, 2]), peds[:, PED_V] * np.sin(peds[:, 2])
        accepted = {
            pid: (float(peds[i, 0]), float(peds[i, 1]), float(vx[i]), float(vy[i]))
            for i, pid in enumerate(percept.ped_ids)
        }
        a = self.accel_mps2
        self.go = GoDecision(t_s, (ego.x, ego.y), ego.v, (0.5 * a, a), cap, accepted)
        self._last_inputs = None
        driver.release(api, cap)

    def _profile(
        self, v0_mps: float, a_mps2: float, cap: float | None
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(s m, v m/s, ax m/s^2) at the sample times, accelerating at ``a_mps2`` from
        ``v0_mps`` up to ``cap`` (None: no cap)."""
        tau, top = self._tau, math.inf if cap is None else max(cap, v0_mps)
        t_top = max(top - v0_mps, 0.0) / a_mps2 if a_mps2 > 0 else math.inf
        v = np.minimum(v0_mps + a_mps2 * tau, top)
        s = v0_mps * tau + 0.5 * a_mps2 * tau * tau
        if math.isfinite(t_top):
            s_top = v0_mps * t_top + 0.5 * a_mps2 * t_top * t_top
            s = np.where(tau <= t_top, s, s_top + top * (tau - t_top))
        return s, v, np.where(tau < t_top, a_mps2, 0.0)

    def _reach_m(
        self, ego: EgoState, cap: float | None
    ) -> tuple[list[tuple[FloatArray, FloatArray, FloatArray]], float]:
        """The moving-off profiles (full and half acceleration, up to ``cap``) and the length
        [m] of path ahead their checks need."""
        a = self.accel_mps2
        profiles = [self._profile(ego.v, acc, cap) for acc in (a, 0.5 * a)]
        v_end = max(float(p[1][-1]) for p in profiles)
        s_end = max(float(p[0][-1]) for p in profiles)
        top = EgoState(ego.x, ego.y, ego.psi, v_end, a)
        return profiles, s_end + self.controller.reach_m(top) + 2.0

    def _clear(self, api: ModuleType, ego: EgoState, percept: Percept, cap: float | None) -> bool:
        """Whether moving off (up to ``cap``) needs no braking over the horizon."""
        profiles, reach = self._reach_m(ego, cap)
        path = self.path(api, reach)
        if cap is None:  # the longest path a check uses (:meth:`_same_path`)
            self._checked_path = None if path is None else path.xy.tobytes()
        if path is None:
            c, sn = math.cos(ego.psi), math.sin(ego.psi)
            path = PathAhead.from_points([(ego.x, ego.y), (ego.x + reach * c, ego.y + reach * sn)])
        return all(
            self._clear_for(path, profiles, variant) for variant in self._variants(ego, percept)
        )

    def _variants(self, ego: EgoState, percept: Percept) -> list[Percept]:
        """``percept``, and with each wary pedestrian walking off at :data:`WARY_MPS` in each
        of four directions."""
        out = [percept]
        for i, pid in enumerate(percept.ped_ids):
            if pid not in self._wary:
                continue
            for turn in (0.5 * math.pi, -0.5 * math.pi, math.pi, 0.0):
                peds = percept.peds.copy()
                peds[i, 2], peds[i, PED_V] = ego.psi + turn, WARY_MPS
                out.append(dataclasses.replace(percept, peds=peds))
        return out

    def _clear_for(
        self,
        path: PathAhead,
        profiles: list[tuple[FloatArray, FloatArray, FloatArray]],
        percept: Percept,
    ) -> bool:
        """No braking needed along ``path`` for any of the speed ``profiles``."""
        ctrl, peds = self.controller, percept.peds
        for s, v, ax in profiles:
            x, y, psi = poses_along(path, s)
            psib = poses_along(path, np.concatenate((s - 1.0, s + 1.0)))[2]
            kappa = np.angle(np.exp(1j * (psib[s.size :] - psib[: s.size]))) / 2.0
            for k, tau in enumerate(self._tau.tolist()):
                moved = peds.copy()
                moved[:, 0] += peds[:, PED_V] * np.cos(peds[:, 2]) * tau
                moved[:, 1] += peds[:, PED_V] * np.sin(peds[:, 2]) * tau
                age = None if percept.age_s is None else percept.age_s + tau
                future = dataclasses.replace(percept, peds=moved, age_s=age, complete=False)
                vk = float(v[k])
                state = EgoState(
                    float(x[k]), float(y[k]), float(psi[k]), vk, float(ax[k]),
                    vk * vk * float(kappa[k]),
                )  # fmt: skip
                c, sn = math.cos(state.psi), math.sin(state.psi)
                front = (moved[:, 0] - state.x) * c + (moved[:, 1] - state.y) * sn
                rows = np.flatnonzero(front >= self.front_reach_m)
                if not rows.size:
                    continue
                if rows.size < moved.shape[0]:
                    future = _subset(future, rows)
                ahead = _path_from(path, float(s[k]), state) if ctrl.needs_path else None
                if ctrl.brake_needed(state, future, ahead):
                    return False
        return True

    def visible(self, t_s: float, ego: EgoState, percept: Percept) -> npt.NDArray[np.bool_] | None:
        """Which pedestrians of ``percept`` the controller sees (None: all): those a go
        decision accepted are hidden while unchanged (class docstring)."""
        go = self.go
        if go is None:
            return None
        dt = t_s - go.t_s
        lo, hi = go.accel_mps2
        s_lo = go.v_mps * dt + 0.5 * lo * dt * dt
        s_hi = go.v_mps * dt + 0.5 * hi * dt * dt
        if go.cap_mps is not None:
            s_lo, s_hi = min(s_lo, go.cap_mps * dt), min(s_hi, max(go.cap_mps, go.v_mps) * dt)
        moved = math.hypot(ego.x - go.xy[0], ego.y - go.xy[1])
        if dt > GO_HORIZON_S or not (0.8 * s_lo - 1.0 <= moved <= s_hi + 1.0):
            self.go = None  # the horizon is over, or the car left the checked trajectories
            return None
        peds = percept.peds
        keep = np.ones(peds.shape[0], dtype=np.bool_)
        c, sn = math.cos(ego.psi), math.sin(ego.psi)
        for i, pid in enumerate(percept.ped_ids):
            was = go.accepted.get(pid)
            if was is None:
                continue
            px, py = float(peds[i, 0]), float(peds[i, 1])
            if (px - ego.x) * c + (py - ego.y) * sn < self.front_reach_m:
                keep[i] = False  # beside or behind the car: it cannot be run into
                continue
            x0, y0, vx0, vy0 = was
            vx, vy = peds[i, PED_V] * math.cos(peds[i, 2]), peds[i, PED_V] * math.sin(peds[i, 2])
            near = math.hypot(px - x0 - vx0 * dt, py - y0 - vy0 * dt)
            keep[i] = near > UNCHANGED_M or math.hypot(vx - vx0, vy - vy0) > UNCHANGED_MPS
        return None if keep.all() else keep


def _path_from(path: PathAhead, s_m: float, state: EgoState) -> PathAhead | None:
    """The part of ``path`` beyond arc length ``s_m``, starting at ``state``'s CoM."""
    rest = path.xy[path.s > s_m + 1e-6]
    if not rest.shape[0]:
        return None
    return PathAhead.from_points(
        np.vstack(([state.x, state.y], rest)), heading_window_m=path.heading_window_m
    )


class Act:
    """The act stage of one vehicle: the driver model sets the speed SUMO applies in the next
    step (distracted driver or SUMO's own one, or the brake model while the automatic brake is
    engaged, held at standstill); a driver that hands back does so when its
    :class:`RestartRule` says the way is clear; in sumo-gui the vehicle is coloured by
    state."""

    def __init__(
        self,
        driver: EgoDriver,
        colour: bool,
        delay_steps: int = 0,
        restart: RestartRule | None = None,
    ) -> None:
        self.driver = driver
        self.colour = colour
        self.delay_steps = delay_steps
        """Brake-actuation delay [steps]: the brake engages this many steps after the
        decision (the profile's ``brake_model.dead_time_s`` plus the sensing spec's
        :class:`iwb.core.sensing.EgoNoiseSpec` delay); 0: at once."""
        self.restart = restart
        self._braking_steps = 0
        self._state = ""

    def __call__(
        self,
        api: ModuleType,
        t_s: float,
        dec: Decision,
        true_ego: EgoState,
        ego: EgoState,
        percept: Percept,
    ) -> bool:
        """Act on ``dec`` at ``t_s`` for the vehicle at ``true_ego`` (known to the system as
        ``ego``, with ``percept``); True when this command brings the vehicle to a stop."""
        driver = self.driver
        was_stopped = driver.stopped
        self._braking_steps = self._braking_steps + 1 if dec.braking else 0
        braking = dec.braking and self._braking_steps > self.delay_steps
        driver.command(api, braking, true_ego.v, true_ego.ay)
        if self.restart is not None:
            if dec.brake_onset:
                self.restart.onset(t_s, dec.trigger_id)
            elif not dec.braking:
                self.restart(api, t_s, ego, percept, driver)
        if self.colour:
            self._paint(api, dec)
        return driver.stopped and not was_stopped

    def idle(self, api: ModuleType, ego: EgoState) -> None:
        """A step of a standing vehicle SUMO drives (``driver.idle``, nothing decided): the
        command without braking, as :meth:`__call__` gives it then."""
        self._braking_steps = 0
        self.driver.command(api, False, ego.v, ego.ay)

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


# ---------------------------------------------------------------------------------- vehicle
class EquippedVehicle:
    """One vehicle with IWB: its five stages (:func:`build_vehicle`), its outcome and its
    ``notices`` (one line each, also logged as warnings to the ``iwb`` logger)."""

    def __init__(self, vehicle_id: str, options: PluginOptions, controller: Controller) -> None:
        self.vehicle_id = vehicle_id
        self.settings = options
        self.controller = controller
        self.controller_name = type(controller).__name__
        """The controller's registry name (set by :meth:`IWBPlugin.equip`) or class name."""
        self.notices: list[str] = []
        self.finished = False
        self.seen = False
        self.recorder = Recorder(
            options.profile.geometry,
            options.log_pedestrians,
            options.per_pedestrian,
            options.log_steps,
        )
        # the stages, set by build_vehicle
        self.observe: Observe
        self.perceive: PerceiveStage
        self.decide: Decide
        self.act: Act
        self.log_risk = False
        self.quiet_standing = False
        """Whether standing steps are skipped (:attr:`PluginOptions.skip_standing`)."""
        self.quiet_steps = 0
        """Steps skipped standing (:attr:`PluginOptions.skip_standing`)."""
        self.t_first_s = math.nan
        self.t_last_s = math.nan
        """The first and last time [s] the vehicle stepped with IWB."""

    @property
    def outcome(self) -> Outcome:
        return self.recorder.outcome

    @property
    def log(self) -> RunLog:
        return self.recorder.log

    @property
    def clamped(self) -> int:
        """Steps whose pedestrian speed estimates were clamped (:meth:`Decide._clamped`)."""
        return self.decide.clamped

    def finish(self, reason: str) -> None:
        self.finished = True
        self.outcome.end_reason = reason

    def notice(self, text: str) -> None:
        """Keep a one-line notice and log it as a warning."""
        self.notices.append(text)
        LOG.warning("%s", text)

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
                self.controller.fit_footprint(footprint)  # and the prediction
                self.notice(mismatch)
            if self.act.restart is not None:
                self.act.restart.accel_mps2 = float(api.vehicle.getAccel(self.vehicle_id))

    def step(self, api: ModuleType, t_s: float, collisions: Sequence[Collision]) -> None:
        """One step after SUMO's, the vehicle being in the simulation: the five stages (only
        the state and the driver's view while it stands quiet, :meth:`_quiet`)."""
        self.first_sight(api)
        if self.t_first_s != self.t_first_s:
            self.t_first_s = t_s
        self.t_last_s = t_s
        if self.quiet_standing and not collisions and self._quiet(api, t_s):
            return
        obs = self.observe(api, t_s)
        percept = self.perceive(obs)
        ego = obs.ego if percept.ego is None else percept.ego  # as the system knows it
        driver = self.act.driver
        dec, seen = self.decide(api, t_s, ego, percept, driver.stopped)
        decel_cmd = driver.decel_cmd_mps2  # commanded for the step just ended
        stopped = self.act(api, t_s, dec, obs.ego, ego, seen)
        if self.log_risk:
            self.log.risk.extend(self.controller.risk_rows(t_s, percept.ped_ids))
        ts = self.settings.config.ts_s
        restarted = t_s if driver.restarted else None
        self.recorder.record(
            obs, percept, dec, decel_cmd, collisions, t_s + ts if stopped else None, restarted
        )
        t_stop = self.outcome.t_stop_s
        if not driver.hands_back and t_s >= t_stop + self.settings.hold_s:
            self.finish("ego stopped")

    def _quiet(self, api: ModuleType, t_s: float) -> bool:
        """Whether this is a quiet standing step, then done (:attr:`PluginOptions.skip_standing`):
        the vehicle stands, SUMO drives it and its controller holds nothing, so deciding would
        give the idle decision (:class:`Decide`) and acting the plain command."""
        act = self.act
        if not act.driver.idle or self.controller.latched:
            return False
        ego = self.observe.read_ego(api, t_s)
        if ego.v != 0.0 or ego.v > self.decide.idle_mps:
            return False
        act.idle(api, ego)
        self.quiet_steps += 1
        return True


def _predicts_along(controller: Controller) -> bool:
    """Whether ``controller`` can predict along a path it is given (overrides
    :meth:`~iwb.core.decision.Controller.decide_along`): only those take the lane fallback."""
    return type(controller).decide_along is not Controller.decide_along


def build_vehicle(
    vehicle_id: str,
    options: PluginOptions,
    controller: Controller,
    scripted: ScriptedPedestrians,
    cruise_mps: float | None = None,
    perception: Perception | None = None,
    driver: DriverOption | None = None,
    source: PersonSource | None = None,
    field: PersonField | None = None,
) -> EquippedVehicle:
    """The pipeline of one equipped vehicle, chosen once from ``options``, the controller's
    declared needs and the observation ``source`` (None: the vehicle's own tracker; a shared,
    tracked :class:`PersonField` serves vehicles whose knowledge is the truth). ``field``:
    the plug-in's person reader the vehicle's own stages observe through (None: ``source``,
    else a new one, which the caller subscribes, :meth:`PersonField.subscribe_new`)."""
    prof, cfg, sensing = options.profile, options.config, options.spec
    vehicle = EquippedVehicle(vehicle_id, options, controller)
    g = prof.geometry
    builder = PathAheadBuilder(vehicle_id, g.front_m, heading_window_m=g.front_m + g.rear_m)
    path: PathSource = builder if controller.needs_path else _no_path
    ctrl_cfg = getattr(controller, "config", None)
    vp_max = ctrl_cfg.vp_max_mps if isinstance(ctrl_cfg, IWBConfig) else cfg.vp_max_mps
    if sensing is not None:
        controller.assume(sensing)
    if field is None:
        field = source if source is not None else PersonField(scripted, cfg.r_p_m, cfg.vp_max_mps)
    _build_sense(vehicle, scripted, perception, field, source is not None, vp_max)
    option = options.driver if driver is None else driver
    drv = make_driver(option, vehicle_id, prof, cfg.ts_s, cruise_mps, options.hold_s)
    rule = None
    if drv.hands_back:
        front_reach = g.front_m - cfg.r_p_m
        rule = RestartRule(controller, builder, options.creep_mps, cfg.ts_s, front_reach)
    # the brake chain's dead time (the profile's) plus the sensing spec's actuation delay
    delay = sensing.ego.actuation_delay_s if sensing is not None else 0.0
    steps = round(prof.brake_model.dead_time_s / cfg.ts_s) + round(delay / cfg.ts_s)
    vehicle.act = Act(drv, options.colour, steps, rule)
    vehicle.decide = Decide(
        vehicle_id, controller, path, options.skip_standstill, vp_max, vehicle.notice
    )
    if options.lane_fallback and _predicts_along(controller):
        vehicle.decide.lanes = builder
    if rule is not None:
        vehicle.decide.visible = rule.visible
    vehicle.log_risk = options.log_pedestrians
    vehicle.quiet_standing = (
        options.skip_standing
        and source is not None
        and isinstance(vehicle.observe, SharedObserve)
        and vehicle.decide.idle_mps >= 0.0
        and not (options.log_pedestrians or options.per_pedestrian or options.colour)
    )
    if options.adaptive_range:
        radii = list(vehicle.observe.radii.values())
        vehicle.observe.range_m = ObserveRange(options, controller, vehicle.recorder, radii, rule)
    return vehicle


def _build_sense(
    vehicle: EquippedVehicle,
    scripted: ScriptedPedestrians,
    perception: Perception | None,
    field: PersonField,
    shared: bool,
    vp_max_mps: float,
) -> None:
    """The observe and perceive stages: the shared source for the truth, else the vehicle's
    own subscription with its perception model or sensing (:mod:`iwb.core.sensing`)."""
    s, vid = vehicle.settings, vehicle.vehicle_id
    sensing = s.spec
    args = (field, vid, s.profile.geometry.front_m, s.sense_range_m, scripted)
    truth = perception is None or isinstance(perception, PerfectPerception)
    if shared and truth and (sensing is None or sensing.perfect):
        observe = SharedObserve(*args)
        vehicle.observe, vehicle.perceive = observe, SharedPerceive(observe)
        return
    vehicle.observe = Observe(*args)
    if sensing is None or sensing.perfect:
        vehicle.perceive = Perceive(perception, vp_max_mps=vp_max_mps)
        return
    obstacles = perception.obstacles if perception is not None else ()
    seed = (sensing.seed * 1_000_003 + zlib.crc32(vid.encode())) & 0xFFFFFFFF
    sensed = SensedPerceive(sensing, s.config.ts_s, vp_max_mps, obstacles, seed=seed)
    vehicle.perceive = sensed
    if sensing.onboard is not None and sensing.onboard.occlusion:
        vehicle.observe.vehicles_range_m = sensing.onboard.range_m
        vehicle.observe.vehicles_due = sensed.frame_due
