"""Prediction kinematics (docs/model.md section 5): arc lengths and poses on arcs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iwb.core.kinematics import arc_length, arc_length_braking, poses_on_arc

K = np.arange(0.0, 6.0 + 1e-12, 0.01)


def test_arc_length_positive_accel_is_plain_quadratic() -> None:
    for a in (0.0, 1.5):
        s, t_stop = arc_length(10.0, a, K)
        assert math.isinf(t_stop)
        np.testing.assert_allclose(s, 10.0 * K + 0.5 * a * K**2, rtol=0, atol=1e-12)


def test_arc_length_negative_accel_freezes_at_stop() -> None:
    v, a = 10.0, -4.0
    s, t_stop = arc_length(v, a, K)
    assert t_stop == pytest.approx(2.5)
    s_stop = v * v / (2 * abs(a))  # 12.5 m
    k = K
    before = k <= t_stop
    np.testing.assert_allclose(s[before], v * k[before] + 0.5 * a * k[before] ** 2, atol=1e-12)
    np.testing.assert_allclose(s[~before], s_stop, atol=1e-12)
    assert s.max() == pytest.approx(s_stop, abs=1e-12)
    # The unfrozen quadratic would go back down (reverse); the stop-aware one never decreases.
    assert np.all(np.diff(s) >= -1e-12)


def test_arc_length_never_decreases_random() -> None:
    rng = np.random.default_rng(7)
    for _ in range(200):
        v = rng.uniform(0.0, 30.0)
        a = rng.uniform(-12.0, 4.0)
        s, _ = arc_length(v, a, K)
        assert s[0] == 0.0
        assert np.all(np.diff(s) >= -1e-12)


def test_arc_length_shape_follows_k() -> None:
    s, _ = arc_length(5.0, -1.0, np.zeros((3, 4)))
    assert s.shape == (3, 4)


def test_arc_length_braking_piecewise() -> None:
    v, ax, a_brake, t_d = 20.0, 2.0, -8.0, 0.5
    s, t_stop = arc_length_braking(v, ax, a_brake, t_d, K)
    # Before the delay ends: keep ax.
    k = K
    pre = k <= t_d
    np.testing.assert_allclose(s[pre], v * k[pre] + 0.5 * ax * k[pre] ** 2, atol=1e-12)
    # After: s(t_d) + braking from v(t_d) = v + ax t_d at a_brake, frozen at the stop.
    v_d = v + ax * t_d  # 21 m/s
    s_d = v * t_d + 0.5 * ax * t_d**2  # 10.25 m
    tau = np.minimum(k[~pre] - t_d, v_d / -a_brake)
    np.testing.assert_allclose(s[~pre], s_d + v_d * tau + 0.5 * a_brake * tau**2, atol=1e-9)
    # Stop time and final distance: 0.5 + 21/8 = 3.125 s; 10.25 + 21^2/16 = 37.8125 m.
    assert t_stop == pytest.approx(3.125)
    assert s[-1] == pytest.approx(37.8125, abs=1e-12)
    assert np.all(np.diff(s) >= -1e-12)


def test_arc_length_braking_zero_delay_is_plain_braking() -> None:
    s, t_stop = arc_length_braking(15.0, 3.0, -6.0, 0.0, K)
    s_ref, t_ref = arc_length(15.0, -6.0, K)
    np.testing.assert_allclose(s, s_ref, atol=1e-12)
    assert t_stop == pytest.approx(t_ref)


def test_arc_length_braking_stop_during_delay() -> None:
    # ax = -5 from 1 m/s stops at 0.2 s, before the 0.5 s delay ends: distance 1 / 10 = 0.1 m.
    s, t_stop = arc_length_braking(1.0, -5.0, -8.0, 0.5, K)
    assert t_stop == pytest.approx(0.2)
    assert s[-1] == pytest.approx(0.1, abs=1e-12)
    np.testing.assert_allclose(s[K >= 0.2], 0.1, atol=1e-12)
    assert np.all(np.diff(s) >= -1e-12)


@pytest.mark.parametrize("psi", [0.0, 0.7, -2.0, math.pi, 4.0])
def test_poses_straight(psi: float) -> None:
    s = np.array([0.0, 1.0, 3.5, 12.0])
    x, y, p, valid = poses_on_arc(1.0, -2.0, psi, s, math.inf, 0.0)
    np.testing.assert_allclose(x, 1.0 + s * math.cos(psi), atol=1e-12)
    np.testing.assert_allclose(y, -2.0 + s * math.sin(psi), atol=1e-12)
    np.testing.assert_allclose(p, psi)
    assert valid.all()


@pytest.mark.parametrize(("turn_sign", "y_end"), [(1.0, 10.0), (-1.0, -10.0)])
def test_poses_quarter_circle(turn_sign: float, y_end: float) -> None:
    r = 10.0
    x, y, p, valid = poses_on_arc(0.0, 0.0, 0.0, np.array([math.pi * r / 2]), r, turn_sign)
    assert x[0] == pytest.approx(r, abs=1e-12)
    assert y[0] == pytest.approx(y_end, abs=1e-12)
    assert p[0] == pytest.approx(turn_sign * math.pi / 2, abs=1e-12)
    assert valid[0]


def test_poses_stay_on_circle() -> None:
    r, turn_sign = 7.0, -1.0
    x0, y0, psi0 = 3.0, 4.0, 0.9
    s = np.linspace(0.0, math.pi * r, 50)
    x, y, _, _ = poses_on_arc(x0, y0, psi0, s, r, turn_sign)
    # Centre is R to the turning side of the start pose: p0 + turn_sign R n.
    cx, cy = x0 - turn_sign * r * math.sin(psi0), y0 + turn_sign * r * math.cos(psi0)
    np.testing.assert_allclose(np.hypot(x - cx, y - cy), r, atol=1e-12)


def test_poses_large_radius_tends_to_straight() -> None:
    x0, y0, psi0 = 2.0, -1.0, 0.4
    # The lateral deviation of an arc from its tangent is about s^2 / (2 R); with R = 1e7 it
    # stays below 1e-6 m for s <= 4 m.
    s = np.linspace(0.0, 4.0, 41)
    xs, ys, ps, _ = poses_on_arc(x0, y0, psi0, s, math.inf, 0.0)
    for turn_sign in (1.0, -1.0):
        xa, ya, pa, va = poses_on_arc(x0, y0, psi0, s, 1e7, turn_sign)
        np.testing.assert_allclose(xa, xs, atol=1e-6)
        np.testing.assert_allclose(ya, ys, atol=1e-6)
        np.testing.assert_allclose(pa, ps, atol=1e-6)
        assert va.all()


def test_poses_large_radius_lateral_offset_order() -> None:
    r, s = 1e4, np.array([100.0])
    xa, ya, _, _ = poses_on_arc(0.0, 0.0, 0.0, s, r, 1.0)
    # Exact: R sin(s/R) and R (1 - cos(s/R)); leading terms s - s^3/(6R^2) and s^2/(2R).
    assert xa[0] == pytest.approx(r * math.sin(s[0] / r), abs=1e-9)
    assert ya[0] == pytest.approx(s[0] ** 2 / (2 * r), rel=1e-3)


def test_poses_validity_mask_theta_beyond_pi() -> None:
    r = 5.0
    s = np.array([0.0, 0.5, 0.99, 1.01, 1.5, 2.0]) * math.pi * r
    *_, valid = poses_on_arc(0.0, 0.0, 0.0, s, r, 1.0)
    np.testing.assert_array_equal(valid, [True, True, True, False, False, False])


@pytest.mark.parametrize("turn_sign", [1.0, -1.0])
def test_poses_rotation_invariance(turn_sign: float) -> None:
    x0, y0, psi0, phi = 1.5, -0.5, 0.3, 1.1
    s = np.linspace(0.0, 20.0, 30)
    r = 8.0
    x, y, p, v = poses_on_arc(x0, y0, psi0, s, r, turn_sign)
    c, sn = math.cos(phi), math.sin(phi)
    xr, yr, pr, vr = poses_on_arc(c * x0 - sn * y0, sn * x0 + c * y0, psi0 + phi, s, r, turn_sign)
    np.testing.assert_allclose(xr, c * x - sn * y, atol=1e-12)
    np.testing.assert_allclose(yr, sn * x + c * y, atol=1e-12)
    np.testing.assert_allclose(pr, p + phi, atol=1e-12)
    np.testing.assert_array_equal(vr, v)
