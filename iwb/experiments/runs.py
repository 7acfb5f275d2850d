"""One scenario case, one controller -> one tidy result row (issue 4 "Validation")."""

from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace
from typing import Any

import numpy as np
import numpy.typing as npt

from iwb.core.baselines import RSSController, TTCController
from iwb.core.controller import IWBController
from iwb.core.params import VehicleProfile, load_profile
from iwb.core.state import EgoState
from iwb.scenario import Case, Scenario
from iwb.sumo.backend import BackendName
from iwb.sumo.plugin import Decides
from iwb.sumo.run import RunResult, run_closed_loop

RESULT_COLUMNS = (
    "braked",
    "t_brake_s",
    "speed_at_brake_kmh",
    "min_distance_m",
    "min_distance_run_m",
    "contact",
    "collision",
    "impact_speed_kmh",
    "min_speed_kmh",
    "t_information_s",
    "t_warning_s",
    "t_contact_s",
    "t_stop_s",
    "end_reason",
    "placement_error_m",
)
"""Per-run outcome columns. ``min_distance_m``: smallest distcarped while braking (over the
whole run when the ego never braked); ``min_distance_run_m``: over the whole run. ``contact``:
car rectangle and pedestrian disc touched at some point; ``collision``: they touched while the
ego was moving (impact speed > 0; a pedestrian walking into the stopped car is a contact, not
a collision, as in Euro NCAP where impact speed 0 counts as avoided). Times are simulation
seconds from the start, empty when it never happened."""


THESIS_BRAKING_M = {10: 0.482, 20: 1.692, 30: 3.577, 40: 6.379, 50: 9.856, 60: 14.101}
"""Thesis Table 3.1 braking distances [m] by speed [km/h]; the thesis bounds the scenario-1
minimum distance by 10 % of them (section 4.2.1)."""
STANDSTILL_MPS = 0.01
"""Below this ego speed a contact is the pedestrian's doing (IWBConfig.standstill_mps)."""


class BrakeFromTime:
    """Full automatic braking from simulation time ``t_s`` on (the 'oracle')."""

    def __init__(self, t_s: float, ts_s: float) -> None:
        self.t_s, self.ts_s, self.n = t_s, ts_s, 0

    def reset(self) -> None:
        self.n = 0

    def step(self, ego: EgoState, peds: npt.ArrayLike, ped_ids: Any = None) -> SimpleNamespace:
        self.n += 1
        on = self.n * self.ts_s >= self.t_s - 1e-9
        z = np.zeros(len(np.asarray(peds)), dtype=bool)
        return SimpleNamespace(
            information=on,
            warning=on,
            braking=on,
            brake_onset=on and (self.n - 1) * self.ts_s < self.t_s - 1e-9,
            trigger_id=None,
            a_exp_mps2=math.nan,
            info=z,
            warn=z,
            brake=z,
        )


def make_controller(
    name: str, case: Case, scenario: Scenario, profile: VehicleProfile
) -> Decides | None:
    """The controller ``name`` (see iwb.scenario.CONTROLLERS) for one case."""
    if name == "none":
        return None
    if name == "iwb":
        return IWBController(profile, scenario.config)
    if name == "iwb_thesis":
        cfg = dataclasses.replace(scenario.config, information_mode="thesis")
        return IWBController(profile, cfg)
    if name == "rss":
        return RSSController(profile, scenario.config)
    if name.startswith("ttc"):
        return TTCController(profile, scenario.config, float(name[3:]))
    if name == "oracle":
        t = case.t_change_s if math.isfinite(case.t_change_s) else scenario.config.ts_s
        return BrakeFromTime(t, scenario.config.ts_s)
    raise ValueError(f"unknown controller {name!r}")


def run_case(
    scenario: Scenario,
    case: Case,
    controller: str,
    seed: int,
    *,
    log_pedestrians: bool = False,
    backend: BackendName = "libsumo",
    gui: bool = False,
) -> RunResult:
    """Run one case with one controller; ``outcome_row(result)`` gives its table columns."""
    profile = load_profile(scenario.profile)
    net, ego, peds = scenario.build(case)
    ctrl = make_controller(controller, case, scenario, profile)
    return run_closed_loop(
        net,
        ego,
        peds,
        controller=ctrl,
        profile=profile,
        config=scenario.config,
        t_end_s=scenario.t_end_s,
        log_pedestrians=log_pedestrians,
        seed=seed,
        perception=scenario.perception_model(case),
        backend=backend,
        gui=gui,
    )


def _t(v: float) -> float | None:
    return round(v, 2) if math.isfinite(v) else None


def outcome_row(res: RunResult) -> dict[str, Any]:
    o = res.outcome
    braked = math.isfinite(o.t_brake_s)
    return {
        "braked": int(braked),
        "t_brake_s": _t(o.t_brake_s),
        "speed_at_brake_kmh": round(o.speed_at_brake_mps * 3.6, 3) if braked else None,
        "min_distance_m": round(o.min_distance_braking_m if braked else o.min_distance_m, 4),
        "min_distance_run_m": round(o.min_distance_m, 4),
        "contact": int(o.contact),
        "collision": int(o.contact and o.impact_speed_mps > STANDSTILL_MPS),
        "impact_speed_kmh": round(o.impact_speed_mps * 3.6, 3),
        "min_speed_kmh": round(float(res.log.column("v_mps").min()) * 3.6, 3),
        "t_information_s": _t(o.t_information_s),
        "t_warning_s": _t(o.t_warning_s),
        "t_contact_s": _t(o.t_contact_s),
        "t_stop_s": _t(o.t_stop_s),
        "end_reason": o.end_reason,
        "placement_error_m": round(max(res.placement_error_m.values(), default=0.0), 6),
    }
