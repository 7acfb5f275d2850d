"""A SUMO-free closed loop: a point-mass car driving straight with the brake actuator, one
pedestrian walking a straight line, and optionally the IWB controller in the loop. Used by the
tests and by ``iwb demo``; the SUMO runner replaces it for real experiments."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from iwb.core.brake import BrakeActuator, speed_after
from iwb.core.controller import IWBController
from iwb.core.decision import Controller, NullController
from iwb.core.geometry import distcarped
from iwb.core.params import IWBConfig, VehicleProfile
from iwb.core.state import EgoState, pedestrians_array
from iwb.core.units import kmh_to_mps


@dataclass(frozen=True, slots=True)
class Crossing:
    """Straight road along +x, car CoM starting at the origin at ``v_car_mps``; a pedestrian
    crossing perpendicularly (+y) at ``v_ped_mps``, aimed so that without braking the car's
    front centre plus ``impact_offset_m`` (along the front, + = left) meets the pedestrian's
    centre after ``ttc_s`` seconds."""

    v_car_mps: float
    v_ped_mps: float
    ttc_s: float = 4.0
    impact_offset_m: float = 0.0
    duration_s: float = 12.0


@dataclass(frozen=True, slots=True)
class LoopResult:
    """Outcome of one closed-loop run: contact flag, impact speed [m/s] (inf-free: 0 if none),
    minimum distcarped [m] over the run, braking onset time [s] (inf if never), car speed at the
    onset [m/s], final car position [m]."""

    contact: bool
    impact_speed_mps: float
    min_distance_m: float
    t_brake_s: float
    v_brake_mps: float
    x_final_m: float


def run_crossing(
    case: Crossing,
    profile: VehicleProfile,
    config: IWBConfig,
    with_iwb: bool = True,
) -> LoopResult:
    """Run ``case`` at ``config.ts_s``: read state, decide, apply brake, integrate."""
    ts = config.ts_s
    g = profile.geometry
    front_x = case.v_car_mps * case.ttc_s + g.front_m  # car front at contact time, world x
    ped_x = front_x
    ped_y = case.impact_offset_m - case.v_ped_mps * case.ttc_s
    ctrl: Controller = IWBController(profile, config) if with_iwb else NullController()
    brake = BrakeActuator(profile.brake_model, ts)
    x, v, ax = 0.0, case.v_car_mps, 0.0
    braking = False
    t_brake, v_brake = math.inf, 0.0
    min_d = math.inf
    for n in range(round(case.duration_s / ts) + 1):
        t = n * ts
        py = ped_y + case.v_ped_mps * t
        d = float(distcarped(x, 0.0, 0.0, ped_x, py, g, config.r_p_m))
        min_d = min(min_d, d)
        if d <= 0.0:
            return LoopResult(True, v, d, t_brake, v_brake, x)
        if not braking:
            ego = EgoState(x, 0.0, 0.0, v, ax, 0.0)
            dec = ctrl.step(ego, pedestrians_array(ped_x, py, math.pi / 2, case.v_ped_mps))
            if dec.braking:
                braking, t_brake, v_brake = True, t, v
        a = brake.step(braking)
        v_next, ds = speed_after(v, a, ts)
        ax = (v_next - v) / ts
        x, v = x + ds, v_next
        if braking and v <= 0.0 and py > g.half_width_m + config.r_p_m:
            break
    return LoopResult(False, 0.0, min_d, t_brake, v_brake, x)


def demo_grid(
    profile: VehicleProfile, config: IWBConfig
) -> list[tuple[float, float, LoopResult, LoopResult]]:
    """Scenario-1-like grid without SUMO: car 10..60 km/h x pedestrian 0.5..4 m/s, with and
    without IWB. Returns (v_car km/h, v_ped m/s, with-IWB result, without result) rows."""
    rows = []
    for v_kmh in np.arange(10.0, 61.0, 10.0):
        for v_ped in (0.5, 1.0, 2.0, 3.0, 4.0):
            case = Crossing(kmh_to_mps(float(v_kmh)), v_ped)
            rows.append(
                (
                    float(v_kmh),
                    v_ped,
                    run_crossing(case, profile, config, True),
                    run_crossing(case, profile, config, False),
                )
            )
    return rows
