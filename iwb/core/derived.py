"""Quantities derived from the ego state every step (docs/model.md section 3; thesis
3.1.4-3.1.6)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from iwb.core.params import IWBConfig, VehicleProfile
from iwb.core.units import MPS_PER_KMH


def braking_decel(profile: VehicleProfile, v_mps: float) -> float:
    """Straight-road braking deceleration a_b(v) [m/s^2, negative]: the cubic fit of thesis
    Table 3.1 with v clamped to the fit's range (docs/model.md section 3)."""
    b = profile.braking
    v = min(max(v_mps, b.fit_v_min_kmh * MPS_PER_KMH), b.fit_v_max_kmh * MPS_PER_KMH)
    c3, c2, c1, c0 = b.cubic
    return ((c3 * v + c2) * v + c1) * v + c0


def steering_angle(profile: VehicleProfile, radius_m: float) -> float:
    """Bicycle-model steering angle delta [rad] for turning radius R at the CoM
    (R^2 = l^2 + (L / tan delta)^2); 0 when straight (R infinite)."""
    if math.isinf(radius_m):
        return 0.0
    g = profile.geometry
    r = max(radius_m, profile.limits.r_min_m)
    return math.atan(g.wheelbase_m / math.sqrt(r * r - g.com_to_rear_axle_m**2))


def curve_coefficient(profile: VehicleProfile, v_mps: float, delta_rad: float) -> float:
    """gamma_c = (q2 v^2 + q1 v + q0) delta + 1 (thesis 3.1.5, Fig. 3.4 fits)."""
    q2, q1, q0 = profile.braking.curve_slope
    return (q2 * v_mps * v_mps + q1 * v_mps + q0) * delta_rad + 1.0


@dataclass(frozen=True, slots=True)
class Derived:
    """Per-step derived quantities: radius R [m] (inf = straight), ``turn_sign`` (+1 left,
    -1 right, 0 straight), steering delta [rad], a_b, a_cc, a_exp [m/s^2, negative], t_b,
    t_f [s], distance margin [m]."""

    radius_m: float
    turn_sign: float
    delta_rad: float
    a_b_mps2: float
    a_cc_mps2: float
    a_exp_mps2: float
    t_b_s: float
    t_f_s: float
    margin_m: float

    @property
    def straight(self) -> bool:
        return math.isinf(self.radius_m)


def derive(profile: VehicleProfile, config: IWBConfig, v_mps: float, ay_mps2: float) -> Derived:
    """R, turn_sign, delta, the braking decelerations, t_b and t_f from v and ay
    (docs/model.md section 3; thesis eqs. 3.1-3.8)."""
    if abs(ay_mps2) < config.ay_straight_mps2:
        radius, turn_sign = math.inf, 0.0
    else:
        radius = max(v_mps * v_mps / abs(ay_mps2), profile.limits.r_min_m)
        turn_sign = math.copysign(1.0, ay_mps2)
    delta = steering_angle(profile, radius)
    a_b = braking_decel(profile, v_mps)
    # A curve never brakes better than the straight road (friction circle): gamma_c >= 1.
    gamma_c = max(curve_coefficient(profile, v_mps, delta), 1.0)
    a_cc = a_b / gamma_c
    a_exp = a_cc / profile.braking.gamma_s
    t_b = -v_mps / a_exp
    margin = profile.m_straight_m if math.isinf(radius) else profile.m_curve_m
    return Derived(radius, turn_sign, delta, a_b, a_cc, a_exp, t_b, t_b + profile.t_warn_s, margin)
