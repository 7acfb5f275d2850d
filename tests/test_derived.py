"""Derived quantities (docs/model.md section 3): braking fit, steering angle, gamma_c, derive()."""

from __future__ import annotations

import math

import pytest

from iwb.core.derived import braking_decel, curve_coefficient, derive, steering_angle
from iwb.core.params import IWBConfig, VehicleProfile
from iwb.core.units import MPS_PER_KMH as KMH

PROFILE = VehicleProfile()
CONFIG = IWBConfig()

# Thesis Table 3.1: measured straight-road braking decelerations [m/s^2] at 10..60 km/h.
TABLE_3_1 = {10: 8.003, 20: 9.120, 30: 9.707, 40: 9.716, 50: 9.786, 60: 9.914}


def _cubic(v: float) -> float:
    """The thesis's fit (thesis 3.1.4, Fig. 3.3) written out independently of the profile's
    stored coefficients."""
    return -0.0021 * v**3 + 0.0775 * v**2 - 0.9484 * v - 5.9141


def test_braking_decel_matches_spec_formula() -> None:
    for kmh in (10, 17.5, 33, 50, 60):
        assert braking_decel(PROFILE, kmh * KMH) == pytest.approx(_cubic(kmh * KMH), abs=1e-12)


def test_braking_decel_spec_check_values() -> None:
    # thesis Table 3.1 (docs/model.md section 3): a_b(10 km/h) = -8.00, a_b(50 km/h) = -9.76.
    assert braking_decel(PROFILE, 10 * KMH) == pytest.approx(-8.00, abs=0.01)
    assert braking_decel(PROFILE, 50 * KMH) == pytest.approx(-9.76, abs=0.01)


def test_braking_decel_against_table_3_1() -> None:
    # The cubic is a least-squares fit through the six measurements, so it does not
    # interpolate them; its largest residual is about 0.6 % (at 30 km/h). 1 % bounds that with
    # room for the coefficients' four-digit rounding while still catching a wrong coefficient.
    for kmh, measured in TABLE_3_1.items():
        a = braking_decel(PROFILE, kmh * KMH)
        assert a < 0
        assert abs(-a - measured) / measured < 0.01, kmh


def test_braking_decel_clamps_to_fit_range() -> None:
    assert braking_decel(PROFILE, 0.0) == braking_decel(PROFILE, 10 * KMH)
    assert braking_decel(PROFILE, 1.0) == braking_decel(PROFILE, 10 * KMH)
    assert braking_decel(PROFILE, 100 * KMH) == braking_decel(PROFILE, 60 * KMH)
    # Unclamped the cubic would give c0 = -5.9141 at v = 0, far from the 10 km/h value.
    assert braking_decel(PROFILE, 0.0) != pytest.approx(-5.9141, abs=0.5)


@pytest.mark.parametrize(
    ("v", "delta"),
    [(0.0, 0.3), (10.0, 0.1), (5.0, math.radians(37.3)), (20.0, 0.0)],
)
def test_curve_coefficient_hand_computed(v: float, delta: float) -> None:
    expected = (0.0464 * v * v - 0.2237 * v + 0.6122) * delta + 1.0
    assert curve_coefficient(PROFILE, v, delta) == pytest.approx(expected, rel=1e-12)


def test_curve_coefficient_numbers() -> None:
    # v = 10, delta = 0.1: (4.64 - 2.237 + 0.6122) * 0.1 + 1 = 1.30152
    assert curve_coefficient(PROFILE, 10.0, 0.1) == pytest.approx(1.30152, abs=1e-12)
    # v = 0, delta = 0.5: 0.6122 * 0.5 + 1 = 1.3061
    assert curve_coefficient(PROFILE, 0.0, 0.5) == pytest.approx(1.3061, abs=1e-12)


def test_steering_angle_at_r_min_is_delta_max() -> None:
    assert PROFILE.geometry.wheelbase_m == 2.57
    assert PROFILE.geometry.com_to_rear_axle_m == 1.3
    delta = steering_angle(PROFILE, 3.616)
    assert math.degrees(delta) == pytest.approx(37.3, abs=0.1)


def test_steering_angle_straight_and_large_radius() -> None:
    assert steering_angle(PROFILE, math.inf) == 0.0
    r = 50.0
    expected = math.atan(2.57 / math.sqrt(r * r - 1.3**2))
    assert steering_angle(PROFILE, r) == pytest.approx(expected, rel=1e-12)
    # Smaller radius -> larger steering angle.
    assert steering_angle(PROFILE, 10.0) > steering_angle(PROFILE, 20.0) > 0.0


def test_derive_straight_below_threshold() -> None:
    thr = CONFIG.ay_straight_mps2
    for ay in (0.0, 0.5 * thr, -0.99 * thr):
        d = derive(PROFILE, CONFIG, 10.0, ay)
        assert math.isinf(d.radius_m)
        assert d.straight
        assert d.turn_sign == 0.0
        assert d.delta_rad == 0.0
        assert d.margin_m == 0.0


def test_derive_cornering_radius_margin_turn_sign() -> None:
    d = derive(PROFILE, CONFIG, 20.0, 4.0)
    assert d.radius_m == pytest.approx(400.0 / 4.0)
    assert not d.straight
    assert d.turn_sign == 1.0
    assert d.margin_m == pytest.approx(0.2)
    assert d.delta_rad == pytest.approx(math.atan(2.57 / math.sqrt(100.0**2 - 1.3**2)))

    right = derive(PROFILE, CONFIG, 20.0, -4.0)
    assert right.turn_sign == -1.0
    assert right.radius_m == pytest.approx(100.0)
    assert right.margin_m == pytest.approx(0.2)

    # v^2 / |ay| = 25 / 9 < R_min = 3.616: floored.
    tight = derive(PROFILE, CONFIG, 5.0, -9.0)
    assert tight.radius_m == pytest.approx(3.616)
    assert tight.turn_sign == -1.0


def test_derive_cornering_braking_chain() -> None:
    v, ay = 10.0, 2.0
    d = derive(PROFILE, CONFIG, v, ay)
    r = v * v / ay
    delta = math.atan(2.57 / math.sqrt(r * r - 1.3**2))
    gamma_c = (0.0464 * v * v - 0.2237 * v + 0.6122) * delta + 1.0
    a_cc = _cubic(v) / gamma_c
    a_exp = a_cc / 1.1
    assert d.a_cc_mps2 == pytest.approx(a_cc, rel=1e-12)
    assert d.a_exp_mps2 == pytest.approx(a_exp, rel=1e-12)
    assert d.t_b_s == pytest.approx(-v / a_exp, rel=1e-12)
    assert d.t_f_s == pytest.approx(-v / a_exp + 2.0, rel=1e-12)


def test_derive_straight_50kmh_braking_time() -> None:
    v = 50 * KMH  # 13.888... m/s
    a_b = _cubic(v)  # about -9.7628 m/s^2
    a_exp = a_b / 1.1  # straight: gamma_c = 1
    t_b = -v / a_exp  # about 1.565 s
    d = derive(PROFILE, CONFIG, v, 0.0)
    assert d.a_b_mps2 == pytest.approx(a_b, rel=1e-12)
    assert d.a_cc_mps2 == pytest.approx(a_b, rel=1e-12)
    assert d.a_exp_mps2 == pytest.approx(a_exp, rel=1e-12)
    assert d.t_b_s == pytest.approx(t_b, rel=1e-12)
    assert d.t_b_s == pytest.approx(1.565, abs=1e-3)
    assert d.t_f_s == pytest.approx(t_b + 2.0, rel=1e-12)
