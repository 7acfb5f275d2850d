"""The plug-in face: IWB attached to any SUMO simulation as a StepListener.

    import traci  # or: import libsumo as traci
    from iwb.sumo.plugin import attach
    traci.start(["sumo-gui", "-c", "my.sumocfg", "--step-length", "0.01"])
    plugin = attach(traci, "ego")
    while traci.simulation.getMinExpectedNumber() > 0 and not plugin.finished:
        traci.simulationStep()
    traci.close()
    plugin.log.write_csv("out/")

After every SUMO step each equipped vehicle runs its pipeline of five stages, observe ->
perceive -> decide -> act -> record, built once per vehicle from the plug-in's
:class:`~iwb.sumo.pipeline.PluginOptions` (:mod:`iwb.sumo.pipeline`; docs/sumo.md section 2).
Simulation-wide work (scripted pedestrians, SUMO's collision list, and what a fleet adds through
:class:`StepHooks`: an equip policy, one read of all persons, the SSM) is done once per step
for all equipped vehicles. Guards (docs/sumo.md section 2.1): SUMO's step length must be the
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
import difflib
import math
import warnings
import weakref
from collections.abc import Collection, Mapping, Sequence
from types import ModuleType
from typing import Any, Protocol

from traci.step import StepListener

from iwb.core.decision import Controller
from iwb.core.params import TIME_EPS_S, ConfigError
from iwb.core.perception import Perception
from iwb.core.record import Collision, Outcome, RunLog
from iwb.core.registry import make_controller
from iwb.core.state import StateError
from iwb.sumo.adapter import ScriptedPedestrians
from iwb.sumo.backend import DRIVERS, Simulation, SumoError, simulation_key, traci_exceptions
from iwb.sumo.pipeline import (
    COLOURS,
    CREEP_MPS,
    DEFAULT_PROFILE,
    LOG,
    SENSE_RANGE_M,
    DriverOption,
    EquippedVehicle,
    PersonField,
    PluginOptions,
    SensingOption,
    build_vehicle,
    make_driver,
)

__all__ = [
    "COLOURS",
    "CREEP_MPS",
    "DEFAULT_PROFILE",
    "SENSE_RANGE_M",
    "DriverOption",
    "EquippedVehicle",
    "IWBPlugin",
    "PluginOptions",
    "SensingOption",
    "StepHooks",
    "attach",
    "make_driver",
]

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


class StepHooks(Protocol):
    """What a fleet adds to the plug-in's step (:class:`iwb.sumo.fleet.FleetPlugin`): an
    equip policy before the vehicles step, something after each vehicle, simulation-wide
    observers after all of them. ``open_ended``: vehicles may be equipped at any time, so
    the plug-in finishes only when closed."""

    open_ended: bool

    def on_step_start(self, plugin: IWBPlugin, t_s: float) -> None:
        """Before the equipped vehicles step (e.g. equip the vehicles that departed)."""
        ...

    def on_vehicle_stepped(self, plugin: IWBPlugin, vehicle: EquippedVehicle) -> None:
        """After one equipped vehicle stepped or ended its run."""
        ...

    def on_step_end(self, plugin: IWBPlugin, t_s: float, present: list[str]) -> None:
        """After every equipped vehicle stepped (``present``: SUMO's vehicles)."""
        ...


class IWBPlugin(StepListener):  # type: ignore[misc]
    """IWB as a SUMO StepListener for one or more equipped vehicles (module docstring).

    ``api`` is the libsumo or traci module the simulation runs in. ``vehicle_id`` is equipped
    at once (more with :meth:`equip`) with ``options.controller``. ``options``: a
    :class:`~iwb.sumo.pipeline.PluginOptions` (every option, documented there), and/or its
    fields as keywords (``attach(traci, "ego", controller="ttc1.5", driver=...)``); an
    unknown keyword is a ConfigError. A vehicle that has not appeared ``wait_s`` after
    attaching raises SumoError; a vehicle's run ends (``finished`` once all have ended) when
    it leaves the simulation at the end of its route ("ego left the simulation"), is removed
    ("ego removed"), or, with the distracted driver, ``hold_s`` after it stopped ("ego
    stopped"); the pedestrian-blind driver is handed back to SUMO ``hold_s`` after each stop
    and drives on (every activation in ``outcome.activations``). ``notices`` lists what the
    plug-in changed or worked around (one line each). The plug-in reads every person once
    per step through lasting person subscriptions (its ``field``, a
    :class:`~iwb.sumo.pipeline.PersonField`) and each vehicle takes those within its range;
    ``shared`` (a fleet's) also tracks them once for all vehicles whose knowledge is the truth.
    ``hooks`` (:class:`StepHooks`) are what a fleet injects.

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
        options: PluginOptions | None = None,
        *,
        shared: bool = False,
        hooks: StepHooks | None = None,
        **overrides: Any,
    ) -> None:
        self.api = api
        self.settings = PluginOptions.of(options, **overrides)
        """The plug-in's options (shared by all its vehicles)."""
        self.ts_s = self.settings.config.ts_s
        self.scripted = ScriptedPedestrians(self.settings.scripted)
        self.perception = self.settings.perception
        cfg = self.settings.config
        self.field = PersonField(self.scripted, cfg.r_p_m, cfg.vp_max_mps)
        """Every person, read once per step (lasting person subscriptions)."""
        self.shared = shared
        self.hooks = hooks
        self.vehicles: dict[str, EquippedVehicle] = {}
        self.errors = traci_exceptions(api)
        self.collisions_now: list[Any] = []
        """SUMO's collisions of the last step (all of them, equipped vehicles or not)."""
        self.closed = False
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
            opts = self.settings
            self.equip(vehicle_id, controller=opts.controller, cruise_mps=opts.cruise_mps)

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
        if not isinstance(ctrl, Controller):
            raise ConfigError(
                f"controller {type(ctrl).__name__} for '{vehicle_id}' is not an "
                "iwb.core.decision.Controller (the decide contract: subclass it and implement "
                "decide(ego, percept, path=None) and reset())"
            )
        own_ts = getattr(getattr(ctrl, "config", None), "ts_s", self.ts_s)
        if abs(own_ts - self.ts_s) > TIME_EPS_S:
            raise SumoError(
                f"controller for '{vehicle_id}' has ts {own_ts:g} s, the plug-in's config "
                f"{self.ts_s:g} s: pass the same IWBConfig to both"
            )
        vehicle = build_vehicle(
            vehicle_id,
            s,
            ctrl,
            self.scripted,
            cruise_mps,
            perception if perception is not None else self.perception,
            driver,
            self.field if self.shared else None,
            self.field,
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
        """All equipped vehicles have ended their runs (open-ended hooks, a fleet: closed)."""
        if self.hooks is not None and self.hooks.open_ended:
            return self.closed
        return self.closed or all(v.finished for v in self.vehicles.values())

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
            self._step(t_s)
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

    def _step(self, t: float) -> None:
        """One step of every equipped vehicle at SUMO time ``t`` [s], then the scripted
        pedestrians, with the hooks around (:class:`StepHooks`)."""
        api, hooks = self.api, self.hooks
        if self._t_attach is None:
            self._check_step_length()  # also when begin() was not called
            self._t_attach = t - self.ts_s
        if hooks is not None:
            hooks.on_step_start(self, t)
        self.field.subscribe_new(api)
        present_list = list(api.vehicle.getIDList())
        present = set(present_list)
        collisions = self._collisions()
        arrived: set[str] | None = None
        waiting: tuple[set[str], int] | None = None
        for vid, vehicle in list(self.vehicles.items()):
            if vehicle.finished:
                continue
            if vid in present:
                self._step_vehicle(vehicle, t, collisions.get(vid, ()))
            elif not vehicle.seen:
                if waiting is None:
                    waiting = self._waiting_news(present)
                self._check_waiting(vid, t, *waiting)
                continue
            else:
                # Arrived in this step (end of route, or removed by SUMO) or removed by the
                # user since the last step: SUMO lists the latter as arrived only until the
                # next step starts (docs/sumo.md section 4, item 23).
                if arrived is None:
                    arrived = set(api.simulation.getArrivedIDList())
                vehicle.finish("ego left the simulation" if vid in arrived else "ego removed")
            if hooks is not None:
                hooks.on_vehicle_stepped(self, vehicle)
        self.scripted.check_and_place(api, t, t + self.ts_s)
        if hooks is not None:
            hooks.on_step_end(self, t, present_list)

    def _step_vehicle(
        self, vehicle: EquippedVehicle, t_s: float, collisions: Sequence[Collision]
    ) -> None:
        """One vehicle's pipeline; errors name the vehicle."""
        try:
            vehicle.step(self.api, t_s, collisions)
        except self.errors as exc:
            raise SumoError(f"IWB plug-in, vehicle '{vehicle.vehicle_id}': {exc}") from exc
        except StateError as exc:
            raise StateError(f"IWB plug-in, vehicle '{vehicle.vehicle_id}': {exc}") from exc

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
        """This step's SUMO collisions (kept in ``collisions_now``), by equipped vehicle."""
        self.collisions_now = list(self.api.simulation.getCollisions())
        out: dict[str, list[Collision]] = {}
        for c in self.collisions_now:
            for vid, other in ((c.collider, c.victim), (c.victim, c.collider)):
                if vid in self.vehicles:
                    out.setdefault(vid, []).append(
                        Collision(str(other), str(c.type), float(c.colliderSpeed))
                    )
        return out


def attach(
    sim: Simulation | ModuleType,
    vehicle_id: str,
    options: PluginOptions | None = None,
    **overrides: Any,
) -> IWBPlugin:
    """Create an :class:`IWBPlugin` for ``vehicle_id`` (``options`` and/or ``overrides`` as
    for the plug-in, :class:`~iwb.sumo.pipeline.PluginOptions`; the profile defaults to
    ``sumo_ego``), check SUMO's step length against ``config.ts_s``
    (SumoError), create its scripted pedestrians and register it as a StepListener of ``sim``
    (an :class:`iwb.sumo.backend.Simulation`, which removes it again on close, or the
    libsumo/traci module itself). Returns the plug-in; its ``log``, ``outcome`` and
    ``notices`` fill as SUMO steps. SumoError for a vehicle another plug-in drives (one
    plug-in per vehicle; :meth:`IWBPlugin.detach` the other first) or an id that is a person
    (:meth:`IWBPlugin.equip`)."""
    api = sim.api if isinstance(sim, Simulation) else sim
    plugin = IWBPlugin(api, vehicle_id, options, **overrides)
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
