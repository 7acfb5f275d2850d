"""The plug-in face: IWB attached to any SUMO simulation as a StepListener (issue 3).

    import traci  # or: import libsumo as traci
    from iwb.sumo.plugin import IWBPlugin
    traci.start(["sumo-gui", "-c", "my.sumocfg", "--step-length", "0.01"])
    plugin = IWBPlugin(traci, "ego")
    traci.addStepListener(plugin)
    while traci.simulation.getMinExpectedNumber() > 0 and not plugin.finished:
        traci.simulationStep()
    traci.close()
    plugin.log.write_csv("out/")

After every SUMO step the plug-in reads the ego (front bumper -> CoM, navigational angle -> yaw,
ay = v * yaw rate) and the pedestrians within ``sense_range_m`` (a context subscription; speed
and direction from their motion), runs the IWB controller (thesis 3.2-3.3), sets the ego's speed
for the next step (distracted driver, or the brake model while braking, held at standstill),
computes car-rectangle / pedestrian-disc contact itself (SUMO reports car-person collisions only
on crossings), records SUMO's collisions of the ego, colours the ego by state and logs the step.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt
from traci.step import StepListener

from iwb.core.geometry import distcarped
from iwb.core.params import IWBConfig, VehicleProfile, load_profile
from iwb.core.state import EgoState, FloatArray
from iwb.sumo.adapter import (
    CMD_GET_PERSON_VARIABLE,
    VAR_POSITION,
    EgoDriver,
    EgoSensor,
    PedestrianScript,
    PedestrianTracker,
    Perception,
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


class Decides(Protocol):
    """What the plug-in needs from a controller (IWBController or a baseline)."""

    def step(self, ego: EgoState, peds: npt.ArrayLike, ped_ids: Sequence[Hashable] | None) -> Any:
        """Return an object with bool ``information``, ``warning``, ``braking``,
        ``brake_onset`` and per-pedestrian bool arrays ``info``, ``warn``, ``brake``."""

    def reset(self) -> None: ...


STEP_COLUMNS = (
    "t_s",
    "x_m",
    "y_m",
    "psi_rad",
    "v_mps",
    "ax_mps2",
    "ay_mps2",
    "information",
    "warning",
    "braking",
    "brake_onset",
    "decel_cmd_mps2",
    "decel_mps2",
    "n_peds",
    "min_distcarped_m",
    "contact",
    "sumo_collision",
)
PED_COLUMNS = (
    "t_s",
    "ped_id",
    "x_m",
    "y_m",
    "phi_rad",
    "vp_mps",
    "distcarped_m",
    "info",
    "warn",
    "brake",
)


def _cell(v: object) -> str:
    if isinstance(v, bool):
        return str(int(v))
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("inf" if v > 0 else "-inf" if v < 0 else "nan")
    return str(v)


@dataclass
class RunLog:
    """Per-step log of a run. ``steps``: one row per step (STEP_COLUMNS; ``decel_cmd_mps2`` is
    what was commanded for the step ending at ``t_s``, ``decel_mps2`` what SUMO did in it);
    ``pedestrians``: one row per pedestrian in range per step (PED_COLUMNS)."""

    steps: list[tuple[object, ...]] = field(default_factory=list)
    pedestrians: list[tuple[object, ...]] = field(default_factory=list)
    collisions: list[tuple[float, str, str, float]] = field(default_factory=list)
    """SUMO collision records involving the ego: (t s, victim id, type, ego speed m/s)."""

    def column(self, name: str) -> FloatArray:
        i = STEP_COLUMNS.index(name)
        return np.array([row[i] for row in self.steps], dtype=np.float64)

    def write_csv(self, directory: str | Path) -> tuple[Path, Path]:
        """Write ``steps.csv`` and ``pedestrians.csv`` into ``directory``."""
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        paths = (out / "steps.csv", out / "pedestrians.csv")
        for path, cols, rows in (
            (paths[0], STEP_COLUMNS, self.steps),
            (paths[1], PED_COLUMNS, self.pedestrians),
        ):
            with path.open("w", newline="") as fh:
                w = csv.writer(fh, lineterminator="\n")
                w.writerow(cols)
                w.writerows([_cell(v) for v in row] for row in rows)
        return paths


@dataclass
class Outcome:
    """Run summary (times in simulation seconds, inf when it never happened)."""

    t_information_s: float = math.inf
    t_warning_s: float = math.inf
    t_brake_s: float = math.inf
    speed_at_brake_mps: float = math.nan
    a_exp_at_brake_mps2: float = math.nan
    """The controller's expected deceleration a_exp (< 0) at the braking instant."""
    trigger_id: str | None = None
    t_contact_s: float = math.inf
    impact_speed_mps: float = 0.0
    contact_ped: str | None = None
    min_distance_m: float = math.inf
    """Smallest distcarped to any pedestrian over the run."""
    min_distance_braking_m: float = math.inf
    """Smallest distcarped while the automatic brake was engaged (inf if it never was)."""
    t_sumo_collision_s: float = math.inf
    t_stop_s: float = math.inf
    end_reason: str = ""

    @property
    def contact(self) -> bool:
        """Car rectangle and pedestrian disc touched (at any ego speed)."""
        return math.isfinite(self.t_contact_s)


class IWBPlugin(StepListener):  # type: ignore[misc]
    """IWB as a SUMO StepListener for the vehicle ``ego_id`` (see the module docstring).

    ``api`` is the libsumo or traci module the simulation runs in. ``controller=None`` runs the
    distracted driver alone (the 'none' baseline), still logging contacts. ``cruise_mps``: the
    distracted driver's speed (None: the ego's speed when the plug-in takes over). The plug-in
    waits up to ``wait_s`` for the ego to appear, then raises SumoError; it finishes
    (``finished``) when the ego leaves the simulation, or ``hold_s`` after it stopped.
    ``perception`` (e.g. :class:`iwb.sumo.adapter.Occlusion`) decides which pedestrians the
    controller sees; default: all within ``sense_range_m`` (perfect information, V2X)."""

    def __init__(
        self,
        api: ModuleType,
        ego_id: str,
        *,
        controller: Decides | str | None = "iwb",
        profile: VehicleProfile | None = None,
        config: IWBConfig | None = None,
        cruise_mps: float | None = None,
        sense_range_m: float = 150.0,
        scripted: Sequence[PedestrianScript] = (),
        log_pedestrians: bool = True,
        colour: bool = True,
        wait_s: float = 60.0,
        hold_s: float = 0.5,
        perception: Perception | None = None,
    ) -> None:
        self.api = api
        self.ego_id = ego_id
        self.profile = profile if profile is not None else load_profile()
        self.config = config if config is not None else IWBConfig()
        if controller == "iwb":
            from iwb.core.controller import IWBController

            self.controller: Decides | None = IWBController(self.profile, self.config)
        elif controller is None or controller == "none":
            self.controller = None
        elif isinstance(controller, str):
            raise SumoError(f"unknown controller '{controller}' (use 'iwb' or 'none')")
        else:
            self.controller = controller
        self.ts_s = self.config.ts_s
        self.sensor = EgoSensor(ego_id, self.profile.geometry.front_m)
        self.driver = EgoDriver(ego_id, self.profile.brake_model, self.ts_s, cruise_mps)
        self.tracker = PedestrianTracker()
        self.scripted = ScriptedPedestrians(scripted)
        self.sense_range_m = sense_range_m
        self.log_pedestrians = log_pedestrians
        self.colour = colour
        self.wait_s = wait_s
        self.hold_s = hold_s
        self.perception = perception
        self.log = RunLog()
        self.outcome = Outcome()
        self.finished = False
        self.errors = traci_exceptions(api)
        self._t_attach: float | None = None
        self._ego_seen = False
        self._state = ""
        self._radii: dict[str, float] = {
            s.pid: s.radius_m for s in scripted if s.radius_m is not None
        }

    def cleanUp(self) -> None:  # noqa: N802 - traci's StepListener API
        """Called by traci/libsumo when the listener is removed."""

    def begin(self) -> None:
        """Create the scripted pedestrians at the current time (before the first step), and
        show occluders (parked cars of an onboard perception) as polygons in sumo-gui."""
        try:
            self.scripted.add_to(self.api, float(self.api.simulation.getTime()) + self.ts_s)
            for i, poly in enumerate(getattr(self.perception, "obstacles", [])):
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
            raise SumoError(f"IWB plug-in, vehicle '{self.ego_id}': {exc}") from exc
        return not self.finished

    # ------------------------------------------------------------------ the work
    def _step(self) -> None:
        api, out, cfg = self.api, self.outcome, self.config
        t = float(api.simulation.getTime())
        if self._t_attach is None:
            self._t_attach = t - self.ts_s
        if self.ego_id not in api.vehicle.getIDList():
            if self._ego_seen:
                self._finish("ego left the simulation")
                return
            if t - self._t_attach > self.wait_s:
                raise SumoError(
                    f"unknown ego vehicle '{self.ego_id}': not in the simulation after "
                    f"{self.wait_s:g} s"
                )
            self.scripted.check_and_place(api, t, t + self.ts_s)
            return
        if not self._ego_seen:
            self._ego_seen = True
            api.vehicle.subscribeContext(
                self.ego_id, CMD_GET_PERSON_VARIABLE, self.sense_range_m, [VAR_POSITION]
            )
            self.driver.take_over(api, float(api.vehicle.getSpeed(self.ego_id)))
        ego = self.sensor.read(api, t)
        decel_cmd = self.driver.decel_cmd_mps2
        # Pedestrians in range; scripted ones at their scripted (true) positions, since SUMO
        # misplaces persons on walking areas. Velocity from motion.
        ctx = api.vehicle.getContextSubscriptionResults(self.ego_id) or {}
        positions = {str(p): tuple(v[VAR_POSITION])[:2] for p, v in ctx.items()}
        for pid in positions:
            script = self.scripted.scripts.get(pid)
            if script is not None:
                positions[pid] = script.state(t)[:2]
        all_ids = sorted(positions)
        all_xy = np.array([positions[p] for p in all_ids], dtype=np.float64).reshape(-1, 2)
        seen = positions
        if self.perception is not None:
            vis = self.perception.visible(self.sensor.front_xy, all_xy)
            seen = {p: positions[p] for p, v in zip(all_ids, vis, strict=True) if v}
        first: dict[str, tuple[float, float]] = {}
        for pid in seen:
            if self.tracker.knows(pid):
                continue
            script = self.scripted.scripts.get(pid)
            if self.perception is not None and not self.perception.velocity_at_first_sight:
                first[pid] = (0.0, 0.0)  # an onboard sensor sees a position, not a velocity
            elif script is not None:
                first[pid] = script.state(t)[2:]
            else:
                first[pid] = (
                    yaw_from_sumo(float(api.person.getAngle(pid))),
                    float(api.person.getSpeed(pid)),
                )
        ids, peds = self.tracker.update(t, seen, first)
        self.scripted.check_and_place(api, t, t + self.ts_s)
        # Contact (our own, with every pedestrian in range, seen or not) and SUMO's records.
        g = self.profile.geometry
        r_all = np.array([self._radii.get(p, cfg.r_p_m) for p in all_ids])
        d_all = distcarped(ego.x, ego.y, ego.psi, all_xy[:, 0], all_xy[:, 1], g, 0.0) - r_all
        d_min = float(d_all.min()) if d_all.size else math.inf
        contact = d_min <= 0.0
        if contact and not out.contact:
            out.t_contact_s, out.impact_speed_mps = t, ego.v
            out.contact_ped = all_ids[int(np.argmin(d_all))]
        if self.perception is None:
            dist = d_all  # the tracker saw every pedestrian in range, in the same order
        else:
            r_p = np.array([self._radii.get(p, cfg.r_p_m) for p in ids])
            dist = distcarped(ego.x, ego.y, ego.psi, peds[:, 0], peds[:, 1], g, 0.0) - r_p
        sumo_coll = False
        for c in api.simulation.getCollisions():
            if self.ego_id in (c.collider, c.victim):
                other = c.victim if c.collider == self.ego_id else c.collider
                self.log.collisions.append((t, str(other), str(c.type), float(c.colliderSpeed)))
                sumo_coll = True
        if sumo_coll and not math.isfinite(out.t_sumo_collision_s):
            out.t_sumo_collision_s = t
        out.min_distance_m = min(out.min_distance_m, d_min)
        # Decide, then act for the next step.
        dec = self.controller.step(ego, peds, ids) if self.controller is not None else None
        braking = bool(dec.braking) if dec is not None else False
        if dec is not None:
            if dec.information and not math.isfinite(out.t_information_s):
                out.t_information_s = t
            if dec.warning and not math.isfinite(out.t_warning_s):
                out.t_warning_s = t
            if dec.brake_onset and not math.isfinite(out.t_brake_s):
                out.t_brake_s, out.speed_at_brake_mps = t, ego.v
                out.a_exp_at_brake_mps2 = float(getattr(dec, "a_exp_mps2", math.nan))
                out.trigger_id = None if dec.trigger_id is None else str(dec.trigger_id)
        if math.isfinite(out.t_brake_s):
            out.min_distance_braking_m = min(out.min_distance_braking_m, d_min)
        was_stopped = self.driver.stopped
        self.driver.command(api, braking, ego.v, ego.ay)
        if self.driver.stopped and not was_stopped:
            out.t_stop_s = t + self.ts_s
        if self.colour:
            self._paint(dec)
        self.log.steps.append(
            (
                t,
                ego.x,
                ego.y,
                ego.psi,
                ego.v,
                ego.ax,
                ego.ay,
                bool(dec.information) if dec is not None else False,
                bool(dec.warning) if dec is not None else False,
                braking,
                bool(dec.brake_onset) if dec is not None else False,
                decel_cmd,
                0.0 - ego.ax,  # no "-0.0" in the log
                len(ids),
                d_min,
                contact,
                sumo_coll,
            )
        )
        if self.log_pedestrians:
            flags = (
                (dec.info, dec.warn, dec.brake)
                if dec is not None
                else (np.zeros(len(ids), bool),) * 3
            )
            for i, pid in enumerate(ids):
                self.log.pedestrians.append(
                    (
                        t,
                        pid,
                        float(peds[i, 0]),
                        float(peds[i, 1]),
                        float(peds[i, 2]),
                        float(peds[i, 3]),
                        float(dist[i]),
                        bool(flags[0][i]),
                        bool(flags[1][i]),
                        bool(flags[2][i]),
                    )
                )
        if math.isfinite(out.t_stop_s) and t >= out.t_stop_s + self.hold_s:
            self._finish("ego stopped")

    def _paint(self, dec: Any) -> None:
        if self.driver.stopped:
            state = "stopped"
        elif dec is None:
            state = "off"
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
            self.api.vehicle.setColor(self.ego_id, COLOURS[state])

    def _finish(self, reason: str) -> None:
        self.finished = True
        self.outcome.end_reason = reason


def attach(sim: Simulation | ModuleType, ego_id: str, **kwargs: Any) -> IWBPlugin:
    """Create an :class:`IWBPlugin` for ``ego_id``, create its scripted pedestrians and register
    it as a StepListener of ``sim`` (an :class:`iwb.sumo.backend.Simulation`, which removes it
    again on close, or the libsumo/traci module itself). Returns the plug-in; its ``log`` and
    ``outcome`` fill as SUMO steps."""
    api = sim.api if isinstance(sim, Simulation) else sim
    plugin = IWBPlugin(api, ego_id, **kwargs)
    plugin.begin()
    if isinstance(sim, Simulation):
        sim.add_step_listener(plugin)
    else:
        api.addStepListener(plugin)
    return plugin
