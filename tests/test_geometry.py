"""Car-pedestrian distance (docs/model.md section 4) checked against shapely and by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from iwb.core.geometry import car_corners, distcarped
from iwb.core.params import Geometry

GEOM = Geometry()  # front 1.858, rear 2.17, half width 0.75
R_P = 0.5


def _corners(x: float, y: float, psi: float, g: Geometry) -> np.ndarray:
    """Rectangle corners built independently of iwb (front-right, front-left, rear-left,
    rear-right)."""
    h = np.array([math.cos(psi), math.sin(psi)])
    n = np.array([-math.sin(psi), math.cos(psi)])
    p = np.array([x, y])
    f, r, w = g.front_m, g.rear_m, g.half_width_m
    return np.array([p + f * h - w * n, p + f * h + w * n, p - r * h + w * n, p - r * h - w * n])


def test_distcarped_against_shapely_random() -> None:
    rng = np.random.default_rng(20240611)
    n_cases = 1500
    n_inside = 0
    for _ in range(n_cases):
        g = Geometry(
            front_m=rng.uniform(0.3, 4.0),
            rear_m=rng.uniform(0.3, 4.0),
            half_width_m=rng.uniform(0.2, 1.5),
        )
        x, y = rng.uniform(-100.0, 100.0, 2)
        psi = rng.uniform(-2 * math.pi, 2 * math.pi)
        r_p = rng.uniform(0.0, 1.0)
        px, py = np.array([x, y]) + rng.uniform(-7.0, 7.0, 2)

        poly = shapely.Polygon(_corners(x, y, psi, g))
        pt = shapely.Point(px, py)
        if poly.contains(pt):
            n_inside += 1
            expected = -poly.exterior.distance(pt) - r_p
        else:
            expected = poly.distance(pt) - r_p
        got = float(distcarped(x, y, psi, px, py, g, r_p))
        assert got == pytest.approx(expected, abs=1e-9)
    # Both branches (inside and outside) were exercised substantially.
    assert 50 < n_inside < n_cases - 50


def test_distcarped_vectorised_against_shapely() -> None:
    rng = np.random.default_rng(3)
    n = 2000
    x, y = rng.uniform(-20.0, 20.0, (2, n))
    psi = rng.uniform(-math.pi, math.pi, n)
    px, py = x + rng.uniform(-5.0, 5.0, n), y + rng.uniform(-5.0, 5.0, n)
    corners = [_corners(a, b, c, GEOM) for a, b, c in zip(x, y, psi, strict=True)]
    polys = shapely.polygons(np.stack(corners))
    pts = shapely.points(np.column_stack([px, py]))
    inside = shapely.contains(polys, pts)
    expected = (
        np.where(
            inside,
            -shapely.distance(shapely.get_exterior_ring(polys), pts),
            shapely.distance(polys, pts),
        )
        - R_P
    )
    got = distcarped(x, y, psi, px, py, GEOM, R_P)
    assert got.shape == (n,)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)


def test_distcarped_broadcasting_shapes() -> None:
    rng = np.random.default_rng(11)
    k, n = 7, 5
    cx, cy, cpsi = rng.uniform(-3, 3, (3, k))
    px, py = rng.uniform(-6, 6, (2, n, k))
    d = distcarped(cx, cy, cpsi, px, py, GEOM, R_P)
    assert d.shape == (n, k)
    for i in range(n):
        for j in range(k):
            one = distcarped(cx[j], cy[j], cpsi[j], px[i, j], py[i, j], GEOM, R_P)
            assert d[i, j] == pytest.approx(float(one), abs=1e-12)
    # (N, 1) pedestrians against (K,) car poses -> (N, K) all pairs.
    d2 = distcarped(cx, cy, cpsi, px[:, :1], py[:, :1], GEOM, R_P)
    assert d2.shape == (n, k)
    assert d2[2, 4] == pytest.approx(
        float(distcarped(cx[4], cy[4], cpsi[4], px[2, 0], py[2, 0], GEOM, R_P)), abs=1e-12
    )


@pytest.mark.parametrize("psi", [0.0, 0.9, -2.5])
def test_distcarped_hand_cases(psi: float) -> None:
    x0, y0 = 4.0, -3.0
    h = np.array([math.cos(psi), math.sin(psi)])
    n = np.array([-math.sin(psi), math.cos(psi)])
    p0 = np.array([x0, y0])

    ahead = p0 + 3.0 * h
    d = distcarped(x0, y0, psi, ahead[0], ahead[1], GEOM, R_P)
    assert float(d) == pytest.approx(3.0 - 1.858 - 0.5, abs=1e-12)

    # Beyond the front-left corner, 3 m further forward and 4 m further left: corner distance 5.
    corner = p0 + 1.858 * h + 0.75 * n
    diag = corner + 3.0 * h + 4.0 * n
    d = distcarped(x0, y0, psi, diag[0], diag[1], GEOM, R_P)
    assert float(d) == pytest.approx(5.0 - 0.5, abs=1e-12)

    # On the 45-degree diagonal out of the corner.
    diag45 = corner + 2.0 * (h + n) / math.sqrt(2.0)
    d = distcarped(x0, y0, psi, diag45[0], diag45[1], GEOM, R_P)
    assert float(d) == pytest.approx(2.0 - 0.5, abs=1e-12)

    # Behind the car and to the right side.
    behind = p0 - 3.0 * h
    assert float(distcarped(x0, y0, psi, behind[0], behind[1], GEOM, R_P)) == pytest.approx(
        3.0 - 2.17 - 0.5, abs=1e-12
    )
    right = p0 - 2.0 * n
    assert float(distcarped(x0, y0, psi, right[0], right[1], GEOM, R_P)) == pytest.approx(
        2.0 - 0.75 - 0.5, abs=1e-12
    )

    # At the CoM: nearest side is the half width away.
    assert float(distcarped(x0, y0, psi, x0, y0, GEOM, R_P)) == pytest.approx(
        -0.75 - 0.5, abs=1e-12
    )


def test_car_corners_match_and_ccw() -> None:
    for psi in (0.0, 1.0, -2.2):
        c = car_corners(1.0, 2.0, psi, GEOM)
        assert c.shape == (4, 2)
        np.testing.assert_allclose(c, _corners(1.0, 2.0, psi, GEOM), atol=1e-12)
        ring = shapely.LinearRing(c)
        assert ring.is_ccw
        assert shapely.Polygon(c).area == pytest.approx((1.858 + 2.17) * 1.5)


_coord = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
_angle = st.floats(-2 * math.pi, 2 * math.pi, allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None, database=None)
@given(cx=_coord, cy=_coord, cpsi=_angle, px=_coord, py=_coord, tx=_coord, ty=_coord, phi=_angle)
def test_distcarped_rigid_motion_invariance(
    cx: float, cy: float, cpsi: float, px: float, py: float, tx: float, ty: float, phi: float
) -> None:
    # Angles are kept within two turns: rounding of psi + phi at |angle| ~ 1e3 would itself
    # move a point 3e3 m away by ~3e-10 m, too close to the 1e-9 tolerance.
    c, s = math.cos(phi), math.sin(phi)

    def move(x: float, y: float) -> tuple[float, float]:
        return c * x - s * y + tx, s * x + c * y + ty

    d0 = float(distcarped(cx, cy, cpsi, px, py, GEOM, R_P))
    mcx, mcy = move(cx, cy)
    mpx, mpy = move(px, py)
    d1 = float(distcarped(mcx, mcy, cpsi + phi, mpx, mpy, GEOM, R_P))
    assert d1 == pytest.approx(d0, abs=1e-9)
