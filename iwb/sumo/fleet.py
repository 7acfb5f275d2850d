"""Fleets: IWB on any share of a simulation's vehicles, and pedestrian surrogate safety
measures for every vehicle-person encounter (docs/fleet.md).

    import libsumo as traci
    from iwb.sumo.fleet import EquipPolicy, FleetPlugin
    traci.start(["sumo", "-c", "city.sumocfg", "--step-length", "0.01"])
    fleet = FleetPlugin(traci, EquipPolicy(share=0.25, seed=1)); traci.addStepListener(fleet)
    while traci.simulation.getMinExpectedNumber() > 0: traci.simulationStep()
    fleet.close(); fleet.ssm.write_xml("ssm.xml"); traci.close()

:class:`EquipPolicy` says which vehicles get IWB: listed ids, vehicle types, and a share of the
eligible vehicles (vehicle classes, default passenger cars) drawn from a seed, as SUMO's
``--device.<name>.probability`` (``deterministic``: exactly every 1/share-th eligible vehicle in
departure order, as ``.deterministic``). Each draw is a hash of (seed, vehicle id), so it does not
depend on departure order, and the vehicles equipped at a share are among those equipped at any
larger share (penetration studies compare nested fleets). ``blind_share`` makes a share of all
eligible vehicles' drivers pedestrian-blind (SUMO's driver towards vehicles and signals, blind
to persons; docs/sumo.md section 1.2), drawn independently of the equipment, so that there are
conflicts to avoid. Vehicles are equipped as they depart; each has its own controller, driver
and outcome; an equipped vehicle that leaves is summarised in :attr:`FleetPlugin.retired` and
its stages are dropped; each keeps only its last step row (``log_steps`` off), so memory does
not grow with the hour (docs/fleet.md section 1). Unknown vehicle classes in the policy
are ConfigErrors, so are vehicle types that are near misses of the simulation's (others get a
notice: SUMO may load them later); a vehicle another plug-in already drives (``attach`` by
hand) is left to it and to its driver, with a notice; a policy that equipped none of the
departed vehicles gets a notice at :meth:`FleetPlugin.close`.

:class:`SSMObserver` measures every vehicle-person encounter within ``SSMSpec.range_m`` of any
vehicle (equipped or not) every ``SSMSpec.period_s`` (:mod:`iwb.core.ssm`), takes SUMO's own
person collisions every step and the equipped vehicles' brake activations.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import heapq
import math
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from iwb.core.params import ConfigError
from iwb.core.recommended import RECOMMENDED_CONTROLLER
from iwb.core.registry import check_name
from iwb.core.ssm import PedestrianSSM, PersonSample, SSMSpec, VehicleSample
from iwb.core.units import mps_to_kmh
from iwb.sumo.adapter import (
    EyesOffRoad,
    Lapses,
    PedestrianBlind,
    ignore_persons,
    person_types,
    yaw_from_sumo_array,
)
from iwb.sumo.pipeline import EquippedVehicle, PersonField, PluginOptions
from iwb.sumo.plugin import IWBPlugin

DEFAULT_SSM = SSMSpec()
"""The fleet's default pedestrian SSM settings (SUMO's device.ssm thresholds)."""
SUMO_LANE_CHANGE_MODE = 1621
"""SUMO's default lane-change mode: equipped vehicles change lanes as the others do."""


@functools.cache
def sumo_vehicle_classes() -> frozenset[str]:
    """SUMO's vehicle classes (sumolib's list, from SUMO's SUMOVehicleClass.cpp: passenger,
    bus, truck, bicycle, pedestrian, ...; the deprecated names, which SUMO maps to others,
    left out)."""
    from sumolib.net.lane import SUMO_VEHICLE_CLASSES, SUMO_VEHICLE_CLASSES_DEPRECATED

    return frozenset(SUMO_VEHICLE_CLASSES) - frozenset(SUMO_VEHICLE_CLASSES_DEPRECATED)


def _unknown(field: str, what: str, name: str, known: Collection[str]) -> ConfigError:
    """The one-line error for an unknown ``what`` ``name`` in ``EquipPolicy.<field>``."""
    close = difflib.get_close_matches(name, known, n=1)
    guess = f"did you mean {close[0]!r}? " if close else ""
    return ConfigError(
        f"EquipPolicy.{field}: unknown {what} {name!r} ({guess}known: {', '.join(sorted(known))})"
    )


def draw(seed: int, stream: str, vehicle_id: str) -> float:
    """A uniform number in [0, 1) for ``vehicle_id``, fixed by (seed, stream, id) alone."""
    key = f"{seed}\x00{stream}\x00{vehicle_id}".encode()
    return int.from_bytes(hashlib.blake2b(key, digest_size=8).digest(), "big") / 2.0**64


@dataclass(frozen=True, slots=True)
class EquipPolicy:
    """Which vehicles get IWB (module docstring): ``ids``, any vehicle of ``vtypes``, and a
    ``share`` (0..1) of the vehicles whose vehicle class is in ``vclasses`` (None: any
    class), drawn from ``seed`` (``deterministic``: every 1/share-th in departure order).
    ``controller``: a registry name (:mod:`iwb.core.registry`). ``blind_share``: the share
    of the ``vclasses`` vehicles (equipped or not) whose drivers are pedestrian-blind.
    ``lapses``: the other drivers' eyes-off-road episodes (:class:`EyesOffRoad`, drawn per
    vehicle; equipped ones are also alert after an activation; None: always attentive)."""

    ids: tuple[str, ...] = ()
    vtypes: tuple[str, ...] = ()
    share: float = 0.0
    vclasses: tuple[str, ...] | None = ("passenger",)
    seed: int = 0
    deterministic: bool = False
    controller: str = RECOMMENDED_CONTROLLER
    blind_share: float = 0.0
    lapses: EyesOffRoad | None = None

    def __post_init__(self) -> None:
        for name in ("share", "blind_share"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and 0.0 <= value <= 1.0):
                raise ConfigError(f"EquipPolicy.{name} must be a share in [0, 1], got {value!r}")
        given: tuple[object, object] = (self.ids, self.vtypes)
        if any(isinstance(g, str) for g in given):
            raise ConfigError("EquipPolicy.ids and .vtypes are tuples of ids, not one string")
        if isinstance(self.vclasses, str):
            raise ConfigError(
                f"EquipPolicy.vclasses is a tuple of vehicle classes, not one string: "
                f"({self.vclasses!r},)"
            )
        if self.vclasses is not None:
            known = sumo_vehicle_classes()
            for name in self.vclasses:
                if name not in known:
                    raise _unknown("vclasses", "vehicle class", str(name), known)
        # One spelling per controller (ttc1.50 -> ttc1.5); an unknown name fails here, not at
        # the first departure.
        object.__setattr__(self, "controller", check_name(self.controller))

    def check_vtypes(self, known: Collection[str]) -> list[str]:
        """The names in ``vtypes`` that are not (yet) among the simulation's vehicle types
        ``known`` (``vehicletype.getIDList()``); ConfigError for one that is a near miss of a
        known name (a typo: "cars" for "car"). SUMO reads route files ahead (200 s by
        default), so a type declared later in a route file is not known at the start: such a
        name is returned, not refused."""
        unknown = [str(n) for n in self.vtypes if n not in known]
        for name in unknown:
            if difflib.get_close_matches(name, known, n=1):
                raise _unknown("vtypes", "vehicle type", name, known)
        return unknown

    @property
    def selects(self) -> bool:
        """Whether the policy equips anything at all (ids, vtypes or a share)."""
        return bool(self.ids or self.vtypes or self.share > 0.0)

    def eligible(self, vclass: str) -> bool:
        """Whether a vehicle of ``vclass`` counts for ``share`` and ``blind_share``."""
        return self.vclasses is None or vclass in self.vclasses

    def blind(self, vehicle_id: str, vclass: str) -> bool:
        """Whether the vehicle's driver is pedestrian-blind."""
        return self.eligible(vclass) and draw(self.seed, "blind", vehicle_id) < self.blind_share


@dataclass(frozen=True, slots=True)
class Departure:
    """What :class:`FleetPlugin` decided for one departing vehicle."""

    vehicle_id: str
    vtype: str
    vclass: str
    t_depart_s: float
    equipped: bool
    blind: bool


class SSMObserver:
    """The SUMO side of the pedestrian SSM (:mod:`iwb.core.ssm`): at every multiple of
    ``spec.period_s`` each tracked vehicle's pose (front bumper, navigational angle, speed)
    and every person within ``spec.range_m`` of it (from the fleet's :class:`PersonField`;
    the person's disc is half its SUMO width), every step SUMO's collisions with persons.
    Vehicles of ``exclude_vclasses`` are not tracked (default bicycles)."""

    def __init__(
        self,
        spec: SSMSpec,
        ts_s: float,
        exclude_vclasses: Collection[str] = ("bicycle",),
    ) -> None:
        self.spec = spec
        self.ssm = PedestrianSSM(spec)
        self.ts_s = ts_s
        self.period_steps = max(1, round(spec.period_s / ts_s))
        if abs(self.period_steps * ts_s - spec.period_s) > 1e-9:
            raise ConfigError(
                f"SSM period {spec.period_s:g} s is not a whole number of {ts_s:g} s steps"
            )
        self.exclude = frozenset(exclude_vclasses)
        self.dims: dict[str, tuple[float, float]] = {}
        """Tracked vehicles: id -> (length m, width m)."""
        self._reported: set[tuple[str, str]] = set()
        self.samples = 0

    def depart(self, api: ModuleType, vehicle_id: str, vclass: str) -> None:
        """Track ``vehicle_id`` from now on (unless its class is excluded)."""
        if vclass in self.exclude:
            return
        veh = api.vehicle
        self.dims[vehicle_id] = (float(veh.getLength(vehicle_id)), float(veh.getWidth(vehicle_id)))

    def collisions(self, t_s: float, collisions: Sequence[Any], persons: set[str]) -> None:
        """SUMO's collisions of this step: each vehicle-person pair's first one."""
        for c in collisions:
            veh, per = str(c.collider), str(c.victim)
            if per not in persons:
                veh, per = per, veh
                if per not in persons:
                    continue
            if veh in self.dims and (veh, per) not in self._reported:
                self._reported.add((veh, per))
                speed = c.colliderSpeed if str(c.collider) == veh else c.victimSpeed
                self.ssm.contact_reported(t_s, veh, per, float(speed))

    def due(self, t_s: float) -> bool:
        """Whether ``t_s`` is a sample time."""
        return round(t_s / self.ts_s) % self.period_steps == 0

    def sample(
        self,
        api: ModuleType,
        t_s: float,
        present: Sequence[str],
        field: PersonField,
        equipped: Collection[str],
    ) -> None:
        """One sample: every tracked vehicle in ``present`` (SUMO's getters: cheaper than a
        lasting subscription of every vehicle, which SUMO answers at every step, not only at
        the samples) with the persons near it."""
        self.samples += 1
        veh = api.vehicle
        vids = [v for v in present if v in self.dims]
        n = len(vids)
        front = np.empty((n, 2))
        ang = np.empty(n)
        speed = np.empty(n)
        dims = np.array([self.dims[v] for v in vids], dtype=np.float64).reshape(-1, 2)
        for i, vid in enumerate(vids):
            front[i], ang[i], speed[i] = veh.getPosition(vid), veh.getAngle(vid), veh.getSpeed(vid)

        r_m = self.spec.range_m
        if n and field.ids:
            dx = field.xy[None, :, 0] - front[:, None, 0]
            dy = field.xy[None, :, 1] - front[:, None, 1]
            near = dx * dx + dy * dy <= r_m * r_m
        else:
            near = np.zeros((n, len(field.ids)), dtype=np.bool_)
        pv, pp = np.nonzero(near)  # by vehicle, then person
        hit = near.any(axis=0)
        used = np.flatnonzero(hit)  # the persons in some pair, ascending
        remap = np.cumsum(hit, dtype=np.int64) - 1
        vs = VehicleSample(
            tuple(vids), front, yaw_from_sumo_array(ang), speed, dims[:, 0], dims[:, 1]
        )
        kin = field.speed[used]
        walking = kin == kin  # SUMO walkers; scripted persons move on their script
        heading = np.where(walking, field.heading[used], field.states[used, 2])
        ps = PersonSample(
            tuple(field.ids[i] for i in used.tolist()),
            field.xy[used],
            heading,
            np.where(walking, kin, field.states[used, 3]),
            field.sumo_radius(api, used),
        )
        self.ssm.sample(t_s, vs, ps, pv.astype(np.int64), remap[pp].astype(np.int64), equipped)


FLEET_OPTIONS: dict[str, Any] = {
    "colour": False,
    "log_pedestrians": False,
    "log_steps": False,
    "per_pedestrian": False,
    "adaptive_range": True,
    "wait_s": math.inf,
    "skip_standstill": True,
    "skip_standing": True,
    "lane_fallback": True,
}
"""A fleet's default plug-in options (:class:`iwb.sumo.pipeline.PluginOptions`): no colours,
no per-pedestrian log, only each vehicle's last step row, ``adaptive_range``,
``skip_standstill``, ``skip_standing`` and ``lane_fallback`` on; every vehicle's driver is
SUMO's (pedestrian-blind for the policy's blind share, attentive otherwise) with SUMO's lane
changes."""


class LapseClock:
    """The eyes-off-road episodes of the vehicles no plug-in drives (:class:`Lapses`): each
    one's ``junctionModel.ignoreTypes`` set to every person vType at an episode's start and
    cleared at its end, by a queue of those times (one event per change, no per-step work)."""

    def __init__(self) -> None:
        self._queue: list[tuple[float, str, bool]] = []
        self._lapses: dict[str, Lapses] = {}

    def add(self, vehicle_id: str, lapses: Lapses) -> None:
        """Follow ``vehicle_id`` from its next episode on."""
        self._lapses[vehicle_id] = lapses
        heapq.heappush(self._queue, (lapses.current[0], vehicle_id, True))

    def step(
        self,
        api: ModuleType,
        t_s: float,
        person_types: Callable[[], str],
        errors: tuple[type[BaseException], ...],
    ) -> None:
        """Apply the changes due at ``t_s`` (a vehicle that has left is dropped)."""
        queue = self._queue
        while queue and queue[0][0] <= t_s:
            _, vid, blind = heapq.heappop(queue)
            lapses = self._lapses[vid]
            try:
                ignore_persons(api, vid, person_types() if blind else "")
            except errors:  # left the simulation
                del self._lapses[vid]
                continue
            if blind:
                heapq.heappush(queue, (lapses.current[1], vid, False))
            else:
                start = lapses.at(lapses.current[1] + 1e-9)[0]
                heapq.heappush(queue, (start, vid, True))


class FleetPlugin(IWBPlugin):
    """IWB on the vehicles an :class:`EquipPolicy` selects, equipped as they depart, plus the
    pedestrian SSM of all vehicles (``ssm``; None: off): the plug-in with the fleet's
    :class:`~iwb.sumo.plugin.StepHooks` (this object: the equip policy, retiring vehicles,
    the SSM) and, with ``batched`` (default), a shared :class:`PersonField` (the persons read
    and tracked once per step for all vehicles whose knowledge is the truth; vehicles with a
    ``perception`` or ``sensing`` model keep their own stages). ``options`` are the plug-in's
    (:class:`iwb.sumo.pipeline.PluginOptions`), on top of :data:`FLEET_OPTIONS`. Register it
    as a StepListener (or call :meth:`step` after every SUMO step); it never finishes by
    itself. :meth:`close` ends open encounters and summarises the vehicles still equipped.
    The policy's ``vtypes`` are checked against the simulation's vehicle types (ConfigError)
    when the fleet is created in a running simulation, else at its first step. A departing
    vehicle that another plug-in already drives (one plug-in per vehicle) is not equipped
    (a notice; its :class:`Departure` says ``equipped=False``)."""

    open_ended = True

    def __init__(
        self,
        api: ModuleType,
        policy: EquipPolicy,
        *,
        ssm: SSMSpec | None = DEFAULT_SSM,
        ssm_exclude_vclasses: Collection[str] = ("bicycle",),
        batched: bool = True,
        **options: Any,
    ) -> None:
        super().__init__(
            api,
            None,
            PluginOptions.of(**{**FLEET_OPTIONS, **options}),
            hooks=self,
            shared=batched,
        )
        self.policy = policy
        self.observer = (
            SSMObserver(ssm, self.ts_s, ssm_exclude_vclasses) if ssm is not None else None
        )
        self.departures: dict[str, Departure] = {}
        self.retired: list[dict[str, Any]] = []
        """One summary per equipped vehicle that has left (:meth:`summary`)."""
        self._n_eligible = 0
        self._n_equipped = 0
        self._person_types = ""
        self._n_vtypes = -1
        self._lapse_clock = LapseClock()
        self._activations: dict[str, int] = {}
        self._started = False
        self.batched = batched
        self._vtypes_checked = False
        self._check_vtypes()

    def _check_vtypes(self) -> None:
        """The policy's vtypes against the simulation's (once, when a simulation runs)."""
        if self._vtypes_checked or not self.policy.vtypes:
            return
        try:
            # Without SUMO's per-vehicle clones ("<vtype>@<vehicle>").
            known = [t for t in self.api.vehicletype.getIDList() if "@" not in t]
        except self.errors:  # no simulation yet: at the first step
            return
        self._vtypes_checked = True
        for name in self.policy.check_vtypes(known):
            self.notice(
                f"EquipPolicy.vtypes: vehicle type {name!r} is not known to the simulation yet "
                f"(known: {', '.join(sorted(known))}); it equips vehicles only if SUMO loads it "
                "later"
            )

    @property
    def ssm(self) -> PedestrianSSM:
        """The encounters measured so far (RuntimeError without ``ssm``)."""
        if self.observer is None:
            raise RuntimeError("this fleet was created with ssm=None")
        return self.observer.ssm

    def equipped_ids(self) -> list[str]:
        """Every vehicle equipped so far (in the simulation or left)."""
        return sorted(d.vehicle_id for d in self.departures.values() if d.equipped)

    # ------------------------------------------------------------------ departures
    def _selects(self, vid: str, vtype: str, vclass: str) -> bool:
        p = self.policy
        if vid in p.ids or vtype in p.vtypes:
            return True
        if not p.eligible(vclass) or p.share <= 0.0:
            return False
        if p.deterministic:  # SUMO's .deterministic: equipped / eligible follows the share
            self._n_eligible += 1
            want = math.floor(self._n_eligible * p.share + 1e-9)
            if want > self._n_equipped:
                self._n_equipped += 1
                return True
            return False
        return draw(p.seed, "equip", vid) < p.share

    def _person_type_list(self) -> str:
        n = int(self.api.vehicletype.getIDCount())
        if n != self._n_vtypes:
            self._n_vtypes = n
            self._person_types = " ".join(person_types(self.api))
        return self._person_types

    def _depart(self, vid: str, t_s: float) -> None:
        api = self.api
        vtype = str(api.vehicle.getTypeID(vid))
        if vtype.endswith("@" + vid):  # SUMO's per-vehicle clone (another plug-in's decel)
            vtype = vtype[: -len(vid) - 1]
        vclass = str(api.vehicle.getVehicleClass(vid))
        equip = self._selects(vid, vtype, vclass)
        blind = self.policy.blind(vid, vclass)
        other = self.driven_by(vid) if equip or blind else None
        if other is not None:  # its own plug-in's driver and controller decide, not the fleet
            equip = blind = False
            self.notice(
                f"vehicle '{vid}' is already driven by another iwb plug-in (controller "
                f"'{other.vehicles[vid].controller_name}'): the fleet leaves it to that one"
            )
        self.departures[vid] = Departure(vid, vtype, vclass, t_s, equip, blind)
        lapses = None if blind else self.policy.lapses
        if equip:
            driver = PedestrianBlind(
                None if blind else (),
                SUMO_LANE_CHANGE_MODE,
                lapses=lapses,
                alert_after_activation=lapses is not None,
            )
            self._equip(vid, self.policy.controller, None, None, driver)
            self._activations[vid] = 0
        elif blind:
            ignore_persons(api, vid, self._person_type_list())
        elif lapses is not None and self.policy.eligible(vclass):
            self._lapse_clock.add(vid, Lapses(lapses, vid, t_s))
        if self.observer is not None:
            self.observer.depart(api, vid, vclass)

    # ------------------------------------------------------------------ step hooks
    def on_step_start(self, plugin: IWBPlugin, t_s: float) -> None:
        """Equip the vehicles that departed (all present ones at the first step) and
        subscribe the persons that departed."""
        api = self.api
        if not self._started:  # vehicles already in the network when the fleet attaches
            self._check_vtypes()
            self._started = True
            new = sorted(set(api.vehicle.getIDList()) | set(api.simulation.getDepartedIDList()))
        else:
            new = sorted(api.simulation.getDepartedIDList())
        for vid in new:
            if vid not in self.departures:
                self._depart(vid, t_s)
        self._lapse_clock.step(api, t_s, self._person_type_list, self.errors)

    def on_vehicle_stepped(self, plugin: IWBPlugin, vehicle: EquippedVehicle) -> None:
        """Pass new brake activations to the SSM; retire a vehicle whose run ended."""
        vid = vehicle.vehicle_id
        acts = vehicle.outcome.activations
        if self.observer is not None and len(acts) > self._activations[vid]:
            for a in acts[self._activations[vid] :]:
                if a.trigger_id is not None:
                    self.observer.ssm.activation(a.t_onset_s, vid, a.trigger_id)
        self._activations[vid] = len(acts)
        if vehicle.finished:
            self.retired.append(self.summary(vehicle))
            del self.vehicles[vid]

    def on_step_end(self, plugin: IWBPlugin, t_s: float, present: list[str]) -> None:
        """The SSM: SUMO's person collisions of this step, and a sample when one is due."""
        obs = self.observer
        if obs is None:
            return
        if self.collisions_now:
            obs.collisions(t_s, self.collisions_now, set(self.api.person.getIDList()))
        if obs.due(t_s):
            self.field.update(self.api, t_s)
            obs.sample(self.api, t_s, present, self.field, self.vehicles.keys())

    def _check_equipped_some(self) -> None:
        """A notice when the policy selects vehicles but equipped none of those that departed
        (ids that never departed, or classes and types the simulation's vehicles do not
        have)."""
        deps = self.departures.values()
        if not deps or not self.policy.selects or any(d.equipped for d in deps):
            return
        p = self.policy
        wanted = []
        if p.ids:
            wanted.append(f"ids {', '.join(p.ids)}")
        if p.vtypes:
            wanted.append(f"vtypes {', '.join(p.vtypes)}")
        if p.share > 0.0:
            classes = "any class" if p.vclasses is None else ", ".join(p.vclasses)
            wanted.append(f"share {p.share:g} of {classes}")
        n = len(deps)
        vtypes = ", ".join(sorted({d.vtype for d in deps}))
        vclasses = ", ".join(sorted({d.vclass for d in deps}))
        self.notice(
            f"the fleet equipped none of the {n} vehicle{'s' if n != 1 else ''} that departed "
            f"(policy: {'; '.join(wanted)}; their vtypes: {vtypes}; vclasses: {vclasses})"
        )

    def summary(self, vehicle: EquippedVehicle) -> dict[str, Any]:
        """One equipped vehicle's row: driver, time equipped, activations (time and trigger),
        contacts while moving (time, person, speed km/h), how its run ended."""
        o = vehicle.outcome
        d = self.departures[vehicle.vehicle_id]
        return {
            "vehicle": vehicle.vehicle_id,
            "vtype": d.vtype,
            "blind": d.blind,
            "t_depart_s": d.t_depart_s,
            "equipped_s": round(vehicle.t_last_s - vehicle.t_first_s, 2) if vehicle.seen else 0.0,
            "end_reason": o.end_reason or "end time",
            "activations": len(o.activations),
            "activation_times_s": " ".join(f"{a.t_onset_s:.2f}" for a in o.activations),
            "triggers": " ".join(a.trigger_id or "?" for a in o.activations),
            "contacts": len(o.contacts),
            "contact_speeds_kmh": " ".join(f"{mps_to_kmh(c[2]):.1f}" for c in o.contacts),
            "clamped_steps": vehicle.clamped,
            "notices": len(vehicle.notices),
        }

    def close(self) -> None:
        """End the fleet: summarise the vehicles still equipped, close open encounters."""
        if self.closed:
            return
        for vehicle in self.vehicles.values():
            vehicle.finish(vehicle.outcome.end_reason or "end time")
            self.retired.append(self.summary(vehicle))
        self.vehicles.clear()
        self._check_equipped_some()
        if self.observer is not None:
            self.observer.ssm.close(float(self.api.simulation.getTime()))
        self.closed = True
