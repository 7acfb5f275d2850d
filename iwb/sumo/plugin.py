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
all equipped vehicles.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import TypedDict, Unpack

import numpy as np
from traci.step import StepListener

from iwb.core.decision import Controller, Decision
from iwb.core.params import IWBConfig, VehicleProfile, load_profile
from iwb.core.pedestrians import PedestrianScript
from iwb.core.perception import Observation, Perceive, Percept, Perception
from iwb.core.record import Collision, Outcome, Recorder, RunLog
from iwb.core.registry import make_controller
from iwb.sumo.adapter import (
    CMD_GET_PERSON_VARIABLE,
    VAR_POSITION,
    EgoDriver,
    EgoSensor,
    ScriptedPedestrians,
    yaw_from_sumo,
)
from iwb.sumo.backend import Simulation, SumoError, traci_exceptions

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


class Observe:
    """The observe stage of one vehicle: its state (front bumper -> CoM, navigational angle ->
    yaw, ay = v * yaw rate) and every person within ``sense_range_m`` (a context
    subscription). Scripted pedestrians are reported at their scripted (true) positions, since
    SUMO misplaces persons on walking areas (docs/sumo.md section 4)."""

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

    def subscribe(self, api: ModuleType) -> None:
        api.vehicle.subscribeContext(
            self.vehicle_id, CMD_GET_PERSON_VARIABLE, self.sense_range_m, [VAR_POSITION]
        )

    def __call__(self, api: ModuleType, t_s: float) -> Observation:
        ego = self.sensor.read(api, t_s)
        ctx = api.vehicle.getContextSubscriptionResults(self.vehicle_id) or {}
        ids = sorted(str(p) for p in ctx)
        xy = np.empty((len(ids), 2))
        for i, pid in enumerate(ids):
            script = self.scripts.get(pid)
            xy[i] = script.state(t_s)[:2] if script is not None else ctx[pid][VAR_POSITION][:2]
        radius = np.array([self.radii.get(p, self.r_p_m) for p in ids], dtype=np.float64)

        def motion(pid: str) -> tuple[float, float]:
            script = self.scripts.get(pid)
            if script is not None:
                return script.state(t_s)[2:]
            return yaw_from_sumo(float(api.person.getAngle(pid))), float(api.person.getSpeed(pid))

        return Observation(t_s, ego, self.sensor.front_xy, tuple(ids), xy, radius, motion)


class Act:
    """The act stage of one vehicle: the driver model sets the speed SUMO applies in the next
    step (distracted driver, or the brake model while the automatic brake is engaged, held at
    standstill); in sumo-gui the vehicle is coloured by state."""

    def __init__(self, driver: EgoDriver, colour: bool) -> None:
        self.driver = driver
        self.colour = colour
        self._state = ""

    def __call__(self, api: ModuleType, dec: Decision, v_mps: float, ay_mps2: float) -> bool:
        """Act on ``dec``; True when this command brings the vehicle to a stop."""
        was_stopped = self.driver.stopped
        self.driver.command(api, dec.braking, v_mps, ay_mps2)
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
    """How long [s] a stopped vehicle is held before its run ends."""


class EquippedVehicle:
    """One vehicle with IWB: its five stages, its controller state and its outcome."""

    def __init__(
        self,
        vehicle_id: str,
        settings: Settings,
        controller: Controller,
        scripted: ScriptedPedestrians,
        cruise_mps: float | None = None,
        perception: Perception | None = None,
    ) -> None:
        prof, cfg = settings.profile, settings.config
        self.vehicle_id = vehicle_id
        self.settings = settings
        self.controller = controller
        self.observe = Observe(
            vehicle_id, prof.geometry.front_m, settings.sense_range_m, scripted, cfg.r_p_m
        )
        self.perceive = Perceive(perception)
        self.act = Act(
            EgoDriver(vehicle_id, prof.brake_model, cfg.ts_s, cruise_mps), settings.colour
        )
        self.recorder = Recorder(prof.geometry, settings.log_pedestrians)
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

    def step(
        self, api: ModuleType, t_s: float, present: bool, collisions: Sequence[Collision]
    ) -> None:
        """One step after SUMO's; ``present``: the vehicle is in the simulation."""
        if not present:
            if self.seen:
                self.finish("ego left the simulation")
            return
        if not self.seen:
            self.seen = True
            self.observe.subscribe(api)
            self.act.driver.take_over(api, float(api.vehicle.getSpeed(self.vehicle_id)))
        obs = self.observe(api, t_s)
        percept: Percept = self.perceive(obs)
        dec = self.controller.step(obs.ego, percept.peds, percept.ped_ids)
        decel_cmd = self.act.driver.decel_cmd_mps2  # commanded for the step just ended
        stopped = self.act(api, dec, obs.ego.v, obs.ego.ay)
        ts = self.settings.config.ts_s
        self.recorder.record(
            obs, percept, dec, decel_cmd, collisions, t_s + ts if stopped else None
        )
        t_stop = self.outcome.t_stop_s
        if math.isfinite(t_stop) and t_s >= t_stop + self.settings.hold_s:
            self.finish("ego stopped")


class IWBPlugin(StepListener):  # type: ignore[misc]
    """IWB as a SUMO StepListener for one or more equipped vehicles (module docstring).

    ``api`` is the libsumo or traci module the simulation runs in. ``vehicle_id`` is equipped
    at once (more with :meth:`equip`). ``controller``: a registry name (``iwb``, ``none``,
    ``rss``, ``ttc1.5``, ...; :mod:`iwb.core.registry`) or a controller object.
    ``cruise_mps``: the distracted driver's speed (None: the vehicle's speed when the plug-in
    takes over). A vehicle that has not appeared ``wait_s`` after attaching raises SumoError;
    a vehicle's run ends (``finished`` once all have ended) when it leaves the simulation, or
    ``hold_s`` after it stopped. ``perception`` (e.g. :class:`iwb.core.perception.Occlusion`)
    decides which pedestrians the controller sees; default: all within ``sense_range_m``.
    ``scripted`` pedestrians are added and moved by the plug-in."""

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
    ) -> None:
        self.api = api
        self.settings = Settings(
            profile=profile if profile is not None else load_profile(),
            config=config if config is not None else IWBConfig(),
            sense_range_m=sense_range_m,
            log_pedestrians=log_pedestrians,
            colour=colour,
            wait_s=wait_s,
            hold_s=hold_s,
        )
        self.ts_s = self.settings.config.ts_s
        self.scripted = ScriptedPedestrians(scripted)
        self.perception = perception
        self.vehicles: dict[str, EquippedVehicle] = {}
        self.errors = traci_exceptions(api)
        self._t_attach: float | None = None
        if vehicle_id is not None:
            self.equip(vehicle_id, controller=controller, cruise_mps=cruise_mps)

    def equip(
        self,
        vehicle_id: str,
        *,
        controller: Controller | str = "iwb",
        cruise_mps: float | None = None,
        perception: Perception | None = None,
    ) -> EquippedVehicle:
        """Equip ``vehicle_id`` (present now or later) with its own controller and stages."""
        if vehicle_id in self.vehicles:
            raise SumoError(f"vehicle '{vehicle_id}' is already equipped")
        s = self.settings
        ctrl = (
            make_controller(controller, s.profile, s.config)
            if isinstance(controller, str)
            else controller
        )
        vehicle = EquippedVehicle(
            vehicle_id,
            s,
            ctrl,
            self.scripted,
            cruise_mps,
            perception if perception is not None else self.perception,
        )
        self.vehicles[vehicle_id] = vehicle
        return vehicle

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

    # ------------------------------------------------------------------ StepListener
    def cleanUp(self) -> None:  # noqa: N802 - traci's StepListener API
        """Called by traci/libsumo when the listener is removed."""

    def begin(self) -> None:
        """Create the scripted pedestrians at the current time (before the first step), and
        show occluders (obstacles of a line-of-sight perception) as polygons in sumo-gui."""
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
        if self.finished:
            return False
        try:
            self._step()
        except self.errors as exc:
            raise SumoError(f"IWB plug-in: {exc}") from exc
        return not self.finished

    def _step(self) -> None:
        api = self.api
        t = float(api.simulation.getTime())
        if self._t_attach is None:
            self._t_attach = t - self.ts_s
        present = set(api.vehicle.getIDList())
        collisions = self._collisions()
        for vid, vehicle in self.vehicles.items():
            if vehicle.finished:
                continue
            if vid not in present and not vehicle.seen:
                self._check_waiting(vid, t)
            try:
                vehicle.step(api, t, vid in present, collisions.get(vid, ()))
            except self.errors as exc:
                raise SumoError(f"IWB plug-in, vehicle '{vid}': {exc}") from exc
        self.scripted.check_and_place(api, t, t + self.ts_s)

    def _check_waiting(self, vehicle_id: str, t_s: float) -> None:
        assert self._t_attach is not None
        wait_s = self.settings.wait_s
        if t_s - self._t_attach > wait_s:
            raise SumoError(
                f"unknown ego vehicle '{vehicle_id}': not in the simulation after {wait_s:g} s"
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


def attach(
    sim: Simulation | ModuleType, vehicle_id: str, **options: Unpack[PluginOptions]
) -> IWBPlugin:
    """Create an :class:`IWBPlugin` for ``vehicle_id`` (``options`` as for the plug-in), create
    its scripted pedestrians and register it as a StepListener of ``sim`` (an
    :class:`iwb.sumo.backend.Simulation`, which removes it again on close, or the libsumo/traci
    module itself). Returns the plug-in; its ``log`` and ``outcome`` fill as SUMO steps."""
    api = sim.api if isinstance(sim, Simulation) else sim
    plugin = IWBPlugin(api, vehicle_id, **options)
    plugin.begin()
    if isinstance(sim, Simulation):
        sim.add_step_listener(plugin)
    else:
        api.addStepListener(plugin)
    return plugin
