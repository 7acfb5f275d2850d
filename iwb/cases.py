"""A scenario case as a SUMO run: its collision course on the net, its controller, its row.

:func:`build_case` puts the case's geometry (see :mod:`iwb.scenario`) on the scenario's net
and route; :func:`run_case` runs it with one controller of the registry; :func:`outcome_row`
turns the result into the table's columns (:data:`RESULT_COLUMNS`). The batch runner and the
experiments build on these three.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from iwb.core.params import STANDSTILL_MPS, ConfigError
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.perception import Occlusion
from iwb.core.registry import RunContext, make_controller
from iwb.core.sensing import SensingSpec
from iwb.core.units import mps_to_kmh
from iwb.scenario import Case, Scenario
from iwb.sumo.backend import BackendName
from iwb.sumo.route import RoutePath
from iwb.sumo.run import EgoSpec, RunResult, run_closed_loop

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
ego was moving (impact speed > standstill; a pedestrian walking into the stopped car is a
contact, not a collision, as in Euro NCAP where impact speed 0 counts as avoided). Times are
simulation seconds from the start, empty when it never happened."""


@dataclass(frozen=True, slots=True)
class Conflict:
    """The case's conflict point on the route: the net, the route's arc-length axis and the
    arc length [m] of the point."""

    net: Path
    path: RoutePath
    s_m: float


def conflict(scenario: Scenario, case: Case) -> Conflict:
    """Where on the route the case's collision course meets the ego. ConfigError (one line
    naming the scenario file and key) when the net cannot be read, the route or lane does not
    fit it, or the car is faster than a route lane's speed limit (SUMO would not depart)."""
    from iwb.sumo.route import DEPART_SPEED_TOL_MPS, RouteError

    net = scenario.net_path(case)
    if not net.exists():
        raise ConfigError(f"{scenario.source}: net '{net}' not found (run `make nets`?)")
    try:
        path = RoutePath(net, scenario.route * scenario.laps, scenario.lane)
    except RouteError as exc:
        key, where = exc.key, ""
        if exc.index is not None:  # a position in the route repeated `laps` times
            lap, i = divmod(exc.index, len(scenario.route))
            key, where = f"{exc.key}[{i}]", f" (lap {lap + 1} of {scenario.laps})" if lap else ""
        raise ConfigError(f"{scenario.source}: key '{key}'{where}: {exc}") from None
    limit_mps, lane_id = path.speed_limit()
    if case.car_speed_mps > limit_mps + DEPART_SPEED_TOL_MPS:
        cid = scenario.case_id(case)
        raise ConfigError(
            f"{scenario.source}: key 'car_speed_kmh' = {case.car_speed_kmh:g} km/h"
            f"{'' if cid == 'default' else f' (case {cid})'} exceeds the "
            f"{mps_to_kmh(limit_mps):.1f} km/h speed limit of lane {lane_id} in net {net} "
            "(SUMO cannot depart faster)"
        )
    s_conflict = case.conflict_s_m
    if scenario.conflict_xy is not None:
        s_conflict = path.project(*scenario.conflict_xy)
    elif case.conflict_angle_deg > 0:
        if case.radius_m <= 0:
            raise ConfigError(f"{scenario.source}: conflict_angle_deg needs radius_m > 0")
        start_of_last = path.lap_start_m(scenario.laps - 1, len(scenario.route))
        s_conflict = start_of_last + math.radians(case.conflict_angle_deg) * case.radius_m
    return Conflict(net, path, s_conflict)


def _pedestrian(
    scenario: Scenario, case: Case, pose: tuple[float, float, float], half_width_m: float
) -> tuple[PedestrianScript, float]:
    """The case's pedestrian walking to the conflict point (``pose``: x m, y m, heading rad of
    the lane there) and the time [s] at which the car must reach it."""
    x, y, psi = pose
    nx, ny = -math.sin(psi), math.cos(psi)  # the ego's left
    offset = case.impact_offset_m + (case.impact_pct / 100.0 - 0.5) * 2.0 * half_width_m
    px, py = x + offset * nx, y + offset * ny
    vp = case.ped_speed_mps
    turn = math.radians(case.ped_heading_deg)
    if case.ped_walk == "along":
        heading = psi
        along_path = 1.0
    elif case.ped_side == "right":
        heading = psi + (math.pi / 2 - turn)
        along_path = 1.0 / math.cos(turn)  # path length per metre of lateral distance
    else:
        heading = psi + (turn - math.pi / 2)
        along_path = 1.0 / math.cos(turn)
    side_offset = offset if case.ped_side == "right" else -offset
    lateral = case.ped_lateral_start_m > 0 and case.ped_walk == "cross"
    dist = (case.ped_lateral_start_m + side_offset) * along_path if lateral else vp * case.ttc_s
    d_acc = min(case.ped_accel_m, dist)
    t_acc = 2.0 * d_acc / vp if vp > 0 and d_acc > 0 else 0.0
    t_ped = t_acc + (dist - d_acc) / vp if vp > 0 else 0.0
    t_car = max(case.ttc_s, t_ped) if lateral else case.ttc_s
    t0 = t_car - t_ped + case.ped_delay_s
    legs: list[Leg] = []
    if t_acc > 0:
        legs.append(Leg(t0, 0.0, heading, vp * vp / (2.0 * d_acc)))
    legs.append(Leg(t0 + t_acc, vp, heading))
    if case.ped_stop_lateral_m > 0 and case.ped_walk == "cross" and vp > 0:
        stop_at = dist - (case.ped_stop_lateral_m + side_offset) * along_path
        if stop_at < d_acc:
            raise ConfigError(f"{scenario.source}: ped_stop_lateral_m inside the acceleration")
        legs.append(Leg(t0 + t_acc + (stop_at - d_acc) / vp, 0.0, heading))
    if case.change_ttc_s > 0:
        turned = heading + math.radians(case.change_angle_deg)
        legs.append(Leg(t_car - case.change_ttc_s, case.change_speed_mps, turned))
    legs.sort(key=lambda leg: leg.t_start_s)
    x0, y0 = px - dist * math.cos(heading), py - dist * math.sin(heading)
    return PedestrianScript("ped", x0, y0, tuple(legs)), t_car


def build_case(scenario: Scenario, case: Case) -> tuple[Path, EgoSpec, list[PedestrianScript]]:
    """Net file, ego and scripted pedestrian of ``case`` (the collision course); ConfigError
    if the car cannot start on the route or ``t_end_s`` ends the run before the conflict."""
    c = conflict(scenario, case)
    g = scenario.vehicle_profile().geometry
    ped, t_car = _pedestrian(scenario, case, c.path.pose(c.s_m), g.half_width_m)
    # The ego is inserted at t = 0 and first moves in the step ending at 2 ts.
    v = case.car_speed_mps
    s0 = c.s_m - v * (t_car - scenario.config.ts_s)
    if s0 < 0:
        raise ConfigError(
            f"{scenario.source}: case {scenario.case_id(case)}: the ego would start "
            f"{-s0:.1f} m before its route begins (increase conflict_s_m or laps)"
        )
    edge_index, pos = c.path.locate(s0)
    # The run must outlast the conflict: the pedestrian's arrival (ped_delay_s after t_car) and
    # the car's rear clearing the pedestrian's disc (relative to a pedestrian walking along).
    v_rel = abs(v - case.ped_speed_mps) if case.ped_walk == "along" else v
    t_pass = (g.front_m + g.rear_m + scenario.config.r_p_m) / v_rel if v_rel > 0 else 0.0
    t_need = t_car + max(case.ped_delay_s, t_pass)
    if scenario.t_end_s <= t_need:
        raise ConfigError(
            f"key 't_end_s' = {scenario.t_end_s:g} s must exceed {t_need:.2f} s, when the car "
            f"of case {scenario.case_id(case)} has passed the conflict point (its runs would "
            f"end before, without a collision) in {scenario.source}"
        )
    route = scenario.route * scenario.laps
    return c.net, EgoSpec(route[edge_index:], pos, v, scenario.lane), [ped]


def perception_model(scenario: Scenario, case: Case) -> Occlusion | None:
    """The controller's sensor model: None (perfect information) or the occluders' line of
    sight (``perception = "onboard"``)."""
    if scenario.perception == "v2x":
        return None
    c = conflict(scenario, case)
    x, y, psi = c.path.pose(c.s_m)
    hx, hy = math.cos(psi), math.sin(psi)
    polys = []
    for s0, l0, s1, l1 in scenario.occluders:
        corners = [(s0, l0), (s1, l0), (s1, l1), (s0, l1)]
        polys.append([(x + a * hx - b * hy, y + a * hy + b * hx) for a, b in corners])
    return Occlusion(polys)


def run_case(
    scenario: Scenario,
    case: Case,
    controller: str,
    seed: int,
    *,
    log_pedestrians: bool = False,
    backend: BackendName = "libsumo",
    gui: bool = False,
    sensing: SensingSpec | None = None,
) -> RunResult:
    """Run one case with the registry's ``controller``; ``outcome_row(result)`` gives its
    table columns. ``sensing``: imperfect knowledge (None: the truth)."""
    profile = scenario.vehicle_profile()
    net, ego, peds = build_case(scenario, case)
    ctrl = make_controller(controller, profile, scenario.config, RunContext(case.t_change_s))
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
        perception=perception_model(scenario, case),
        backend=backend,
        gui=gui,
        sensing=sensing,
    )


def _t(v: float) -> float | None:
    return round(v, 2) if math.isfinite(v) else None


def outcome_row(res: RunResult, standstill_mps: float = STANDSTILL_MPS) -> dict[str, Any]:
    """The :data:`RESULT_COLUMNS` of a finished run; a contact at or below ``standstill_mps``
    is no collision."""
    o = res.outcome
    braked = math.isfinite(o.t_brake_s)
    return {
        "braked": int(braked),
        "t_brake_s": _t(o.t_brake_s),
        "speed_at_brake_kmh": round(mps_to_kmh(o.speed_at_brake_mps), 3) if braked else None,
        "min_distance_m": round(o.min_distance_braking_m if braked else o.min_distance_run_m, 4),
        "min_distance_run_m": round(o.min_distance_run_m, 4),
        "contact": int(o.contact),
        "collision": int(o.contact and o.impact_speed_mps > standstill_mps),
        "impact_speed_kmh": round(mps_to_kmh(o.impact_speed_mps), 3),
        "min_speed_kmh": round(mps_to_kmh(float(res.log.column("v_mps").min())), 3),
        "t_information_s": _t(o.t_information_s),
        "t_warning_s": _t(o.t_warning_s),
        "t_contact_s": _t(o.t_contact_s),
        "t_stop_s": _t(o.t_stop_s),
        "end_reason": o.end_reason,
        "placement_error_m": round(max(res.placement_error_m.values(), default=0.0), 6),
    }
