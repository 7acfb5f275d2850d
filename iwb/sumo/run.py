"""One closed-loop SUMO run: net + generated ego route + scripted pedestrians + plug-in.

``run_closed_loop`` starts SUMO (libsumo by default), attaches :class:`IWBPlugin`, steps until
the plug-in finishes (ego stopped and held, or left) or ``t_end_s``, closes SUMO and returns the
log and outcome. The batch runner of the experiments builds on it.
"""

from __future__ import annotations

import math
import tempfile
import time
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from iwb.core.decision import Controller
from iwb.core.params import TIME_EPS_S, ConfigError, IWBConfig, VehicleProfile, load_profile
from iwb.core.pedestrians import PedestrianScript
from iwb.core.perception import Perception
from iwb.core.record import Outcome, RunLog
from iwb.core.sensing import SensingSpec
from iwb.sumo.backend import BackendName, Simulation, SumoError, SumoRun
from iwb.sumo.plugin import DEFAULT_PROFILE, IWBPlugin

EGO_ID = "ego"
EGO_TYPE = "iwb_ego"


@dataclass(frozen=True, slots=True)
class EgoSpec:
    """The ego's route (edge ids), where it departs on the first edge [m from the edge start],
    its lane index (sidewalks are 0) and its speed [m/s] (departure and cruise)."""

    route: tuple[str, ...]
    depart_pos_m: float
    speed_mps: float
    lane: int = 1

    def __post_init__(self) -> None:
        if not self.route:
            raise ConfigError("ego route is empty")
        for name, v in (("depart_pos_m", self.depart_pos_m), ("speed_mps", self.speed_mps)):
            if not math.isfinite(v) or v < 0.0:
                raise ConfigError(f"ego {name} must be a finite number >= 0, got {v!r}")


def write_ego_routes(path: Path, ego: EgoSpec, profile: VehicleProfile) -> Path:
    """A route file with the ego's vType (the profile's footprint; exact speeds:
    speedFactor 1, speedDev 0) and the ego vehicle departing at t = 0."""
    g = profile.geometry
    root = ET.Element("routes")
    ET.SubElement(
        root,
        "vType",
        id=EGO_TYPE,
        vClass="passenger",
        length=repr(g.front_m + g.rear_m),
        width=repr(2.0 * g.half_width_m),
        minGap="0",
        accel=repr(profile.limits.ax_max_mps2),
        decel=repr(profile.brake_model.peak_decel_mps2),
        emergencyDecel=repr(profile.brake_model.peak_decel_mps2),
        maxSpeed="70",
        speedFactor="1",
        speedDev="0",
    )
    veh = ET.SubElement(
        root,
        "vehicle",
        id=EGO_ID,
        type=EGO_TYPE,
        depart="0",
        departPos=repr(ego.depart_pos_m),
        departSpeed=repr(ego.speed_mps),
        departLane=str(ego.lane),
    )
    ET.SubElement(veh, "route", edges=" ".join(ego.route))
    ET.indent(root)
    path.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return path


@dataclass
class RunResult:
    """A finished run: its per-step log, outcome, the scripted pedestrians' worst placement
    error [m], steps taken and wall time [s]."""

    log: RunLog
    outcome: Outcome
    placement_error_m: dict[str, float] = field(default_factory=dict)
    steps: int = 0
    wall_s: float = 0.0
    sim_s: float = 0.0

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.sim_s / self.wall_s if self.wall_s > 0 else math.inf


def _check_no_step_length(extra_options: Sequence[str], ts_s: float) -> None:
    """SumoError if ``extra_options`` set SUMO's step length, which a run takes from
    ``config.ts_s`` (SUMO would refuse the duplicate option at start-up, and traci would retry
    for a minute; the plug-in refuses any step length but ts, docs/sumo.md section 2.1)."""
    for i, opt in enumerate(extra_options):
        if opt == "--step-length" or opt.startswith("--step-length="):
            value = opt.partition("=")[2] or (
                extra_options[i + 1] if i + 1 < len(extra_options) else "?"
            )
            raise SumoError(
                f"extra_options set --step-length {value} s, but a run's step length is the "
                f"controller's ts {ts_s:g} s (config.ts_s): drop it or pass IWBConfig(ts_s=...)"
            )


def _drive(
    sim: Simulation, plugin: IWBPlugin, t_end_s: float, end_after_contact_s: float | None
) -> int:
    """Step SUMO until the run ends (the plug-in finished, ``t_end_s``, ``end_after_contact_s``
    after the first contact, or nothing left to simulate); the number of steps."""
    steps = 0
    while not plugin.finished:
        if sim.time_s >= t_end_s - TIME_EPS_S:
            plugin.outcome.end_reason = plugin.outcome.end_reason or "end time"
            break
        t_contact = plugin.outcome.t_contact_s
        if end_after_contact_s is not None and sim.time_s >= t_contact + end_after_contact_s:
            plugin.outcome.end_reason = "after contact"
            break
        sim.step()
        steps += 1
        if sim.api.simulation.getMinExpectedNumber() == 0 and not plugin.finished:
            plugin.outcome.end_reason = "simulation empty"
            break
    return steps


def run_closed_loop(
    net: Path,
    ego: EgoSpec,
    scripted: Sequence[PedestrianScript] = (),
    *,
    controller: Controller | str = "iwb",
    profile: VehicleProfile | None = None,
    config: IWBConfig | None = None,
    t_end_s: float = 30.0,
    backend: BackendName = "libsumo",
    routes: Sequence[Path] = (),
    additional: Sequence[Path] = (),
    extra_options: Sequence[str] = (),
    log_pedestrians: bool = True,
    seed: int = 1,
    end_after_contact_s: float | None = 1.0,
    fixed_duration: bool = False,
    perception: Perception | None = None,
    gui: bool = False,
    sensing: SensingSpec | None = None,
) -> RunResult:
    """Run one scenario to its end (see the module docstring); with ``end_after_contact_s`` the
    run also ends that long after the first contact. Raises SumoError with a one-line message
    on bad input or a SUMO failure (also for a ``--step-length`` in ``extra_options``: the
    step length is ``config.ts_s``); SUMO is always closed afterwards. ``fixed_duration``: run
    to ``t_end_s`` whatever happens (for timing comparisons). ``gui``: sumo-gui via traci (use
    backend="traci"), the ego coloured by IWB state. ``sensing``: imperfect knowledge
    (:class:`iwb.core.sensing.SensingSpec`; None: the truth)."""
    profile = profile if profile is not None else load_profile(DEFAULT_PROFILE)
    config = config if config is not None else IWBConfig()
    _check_no_step_length(extra_options, config.ts_s)
    with tempfile.TemporaryDirectory(prefix="iwb-run-") as tmp:
        ego_routes = write_ego_routes(Path(tmp) / "ego.rou.xml", ego, profile)
        run = SumoRun(
            net=Path(net),
            routes=(ego_routes, *routes),
            additional=tuple(additional),
            step_length_s=config.ts_s,
            seed=seed,
            extra_options=tuple(extra_options),
            gui=gui,
        )
        wall0 = time.perf_counter()
        with Simulation(run, backend) as sim:
            plugin = IWBPlugin(
                sim.api,
                EGO_ID,
                controller=controller,
                profile=profile,
                config=config,
                cruise_mps=ego.speed_mps,
                scripted=scripted,
                log_pedestrians=log_pedestrians,
                colour=gui,
                wait_s=0.0,
                hold_s=math.inf if fixed_duration else 0.5,
                perception=perception,
                sensing=sensing,
            )
            if fixed_duration:
                end_after_contact_s = None
            plugin.begin()
            sim.add_step_listener(plugin)
            steps = _drive(sim, plugin, t_end_s, end_after_contact_s)
            sim_s = sim.time_s
        wall = time.perf_counter() - wall0
    if not plugin.log.steps:
        raise SumoError(f"ego '{EGO_ID}' never appeared (route {' '.join(ego.route)})")
    return RunResult(
        log=plugin.log,
        outcome=plugin.outcome,
        placement_error_m=dict(plugin.scripted.max_error_m),
        steps=steps,
        wall_s=wall,
        sim_s=sim_s,
    )
