"""The compiled route prediction (kernels.route_warn_brake, docs/model.md section 8.3) against
its reference, the numpy route path (modules.predict_warning / predict_braking with a path,
path.poses_along, modules.check): the same flags, warnings, brakings and triggers, and the
floats to within a stated tolerance (helpers.ROUTE_ULPS: ulps of the scene's coordinate scale;
never bit identity, the two paths call different atan2 / cos / sin)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from helpers import (
    ROUTE_ULPS,
    TIME_ULPS,
    assert_same_route_decision,
    assert_time_of_minimum,
    distances_over_time,
    route_scale_m,
    warning_curve,
)

from iwb.core import kernels
from iwb.core.controller import IWBController
from iwb.core.derived import derive
from iwb.core.kinematics import grid_points
from iwb.core.modules import check, predict_braking, predict_warning
from iwb.core.params import IWBConfig, load_profile
from iwb.core.path import PathAhead, poses_along
from iwb.core.state import EgoState

pytestmark = pytest.mark.skipif(not kernels.HAVE_NUMBA, reason="numba not installed")

PROFILE = load_profile()
G = PROFILE.geometry
FAST = IWBConfig(kernel="numba", prediction="route")
SLOW = IWBConfig(kernel="numpy", prediction="route")
GRAZE_M = 1e-7
"""Offset [m] of a graze from the margin: far above the paths' rounding differences (~1e-13 m
at these scales), so whether it hits is decided by the geometry, in both paths alike."""


# ----------------------------------------------------------------------------- scenes


def _local_path(rng: np.random.Generator) -> np.ndarray:
    """Vertices (M, 2) in the car's frame from the origin heading +x: straight (often shorter
    than the reach), an arc (up to 1.5 pi: no turn-back cut), a turn between two straights
    (possibly short), a U-turn, or a wiggly polyline with vertices closer than the window."""
    kind = int(rng.integers(0, 5))
    if kind == 0:
        return np.array([[0.0, 0.0], [float(rng.uniform(0.5, 120.0)), 0.0]])
    sign = float(rng.choice([-1.0, 1.0]))
    if kind in (1, 2, 3):
        radius = float(rng.uniform(4.0, 60.0))
        sweep = {1: rng.uniform(0.1, 1.5 * math.pi), 2: math.pi / 2, 3: math.pi}[kind]
        lead = 0.0 if kind == 1 else float(rng.uniform(0.0, 30.0))
        th = np.linspace(0.0, float(sweep), int(rng.integers(2, 40)))
        arc = np.column_stack([lead + radius * np.sin(th), sign * radius * (1 - np.cos(th))])
        tail = float(rng.choice([0.0, rng.uniform(0.5, 40.0)]))
        end = arc[-1] + tail * np.array([math.cos(sweep), sign * math.sin(sweep)])
        return np.vstack([[0.0, 0.0], arc, end[None]])
    steps = rng.uniform(0.2, 6.0, int(rng.integers(2, 60)))
    heading = np.cumsum(rng.normal(0.0, 0.3, steps.shape[0]))
    pts = np.cumsum(np.column_stack([steps * np.cos(heading), steps * np.sin(heading)]), axis=0)
    return np.vstack([[0.0, 0.0], pts])


def _random_ego(rng: np.random.Generator, spread: float) -> EgoState:
    v = float(rng.choice([0.0, rng.uniform(0.0, 2.0), rng.uniform(0.0, 20.0)], p=[0.05, 0.1, 0.85]))
    return EgoState(
        float(rng.uniform(-spread, spread)),
        float(rng.uniform(-spread, spread)),
        float(rng.uniform(-math.pi, math.pi)),
        v,
        float(rng.choice([0.0, rng.uniform(-8.0, 2.0)])),
        float(rng.choice([0.0, rng.uniform(-6.0, 6.0)])),
    )


def _to_world(ego: EgoState, local: np.ndarray) -> np.ndarray:
    c, s = math.cos(ego.psi), math.sin(ego.psi)
    return np.column_stack(
        [ego.x + local[:, 0] * c - local[:, 1] * s, ego.y + local[:, 0] * s + local[:, 1] * c]
    )


def _pedestrians(
    rng: np.random.Generator, path: PathAhead, margin_m: float, r_p_m: float
) -> np.ndarray:
    """(N, 4) pedestrians: near the path, on it, crossing it, grazing it (standing
    half_w + r_p + margin +- GRAZE_M beside a point of it) and far away."""
    n = int(rng.integers(1, 25))
    s = rng.uniform(0.0, min(path.length_m, 70.0) + 10.0, n)  # some beyond the path's end
    x, y, psi = poses_along(path, s)
    kind = rng.integers(0, 5, n)
    offset = np.select(
        [kind == 0, kind == 1, kind == 2, kind == 3],
        [
            rng.normal(0.0, 3.0, n),
            np.zeros(n),
            rng.choice([-1.0, 1.0], n) * rng.uniform(1.0, 6.0, n),
            rng.choice([-1.0, 1.0], n)
            * (G.half_width_m + r_p_m + margin_m + rng.choice([-GRAZE_M, GRAZE_M], n)),
        ],
        200.0,
    )
    px, py = x - offset * np.sin(psi), y + offset * np.cos(psi)
    phi = np.where(kind == 2, psi + np.sign(offset) * -np.pi / 2, rng.uniform(-np.pi, np.pi, n))
    vp = np.where(kind == 3, 0.0, rng.uniform(0.0, 3.0, n))
    vp[rng.random(n) < 0.15] = 0.0
    return np.column_stack([px, py, phi, vp])


def _scene(rng: np.random.Generator, spread: float = 60.0) -> tuple[EgoState, PathAhead, Any]:
    ego = _random_ego(rng, spread)
    window = float(rng.choice([0.0, 0.0, rng.uniform(0.5, 6.0), G.front_m + G.rear_m]))
    path = PathAhead.from_points(_to_world(ego, _local_path(rng)), heading_window_m=window)
    d = derive(PROFILE, SLOW, ego.v, ego.ay)
    peds = _pedestrians(rng, path, d.margin_m, SLOW.r_p_m)
    if rng.random() < 0.2:  # ties: the same pedestrians twice, in swapped order
        peds = np.vstack([peds, peds[::-1]])
    return ego, path, peds


def _scale(ego: EgoState, path: PathAhead, peds: np.ndarray, t_f_s: float) -> float:
    """helpers.route_scale_m of the scene: ego, path, pedestrians now and at t_f, and the
    car's predicted poses (up to straight beyond the path's end)."""
    k = np.arange(grid_points(t_f_s, SLOW.ts_s)) * SLOW.ts_s
    pred = predict_warning(ego, derive(PROFILE, SLOW, ego.v, ego.ay), k, path)
    later = peds[:, :2] + t_f_s * peds[:, 3:4] * np.column_stack(
        [np.cos(peds[:, 2]), np.sin(peds[:, 2])]
    )
    return route_scale_m([ego.x, ego.y], path.xy, peds[:, :2], later, pred.x, pred.y)


# ----------------------------------------------------------------------------- the poses


def test_path_poses_match_poses_along() -> None:
    """kernels.place_on_path against path.poses_along at arc lengths before 0, on the
    vertices (the segment after a vertex), between them and beyond the end, in any order (the
    segment walk goes both ways): positions to ROUTE_ULPS ulps of the scale, headings to
    ROUTE_ULPS ulps of pi, cos / sin of them to ROUTE_ULPS ulps of 1."""
    rng = np.random.default_rng(1)
    for case in range(400):
        ego = _random_ego(rng, 500.0 if case % 4 == 0 else 60.0)
        window = float(rng.choice([0.0, rng.uniform(0.3, 8.0)]))
        path = PathAhead.from_points(_to_world(ego, _local_path(rng)), heading_window_m=window)
        s = np.concatenate(
            [
                rng.uniform(-10.0, path.length_m + 40.0, 50),
                path.s,
                np.sort(rng.uniform(0.0, path.length_m, 50)),
            ]
        )
        out = np.zeros((s.shape[0], 6))
        out[:, 1] = s
        kernels.place_on_path(path.xy, path.s, path.heading_window_m, s.shape[0], out)
        x, y, psi = poses_along(path, s)
        ulp = float(np.spacing(route_scale_m(path.xy, x, y)))
        assert np.abs(out[:, 1] - x).max() <= ROUTE_ULPS * ulp
        assert np.abs(out[:, 2] - y).max() <= ROUTE_ULPS * ulp
        assert np.abs(out[:, 3] - psi).max() <= ROUTE_ULPS * np.spacing(math.pi)
        for col, ref in ((4, np.cos(psi)), (5, np.sin(psi))):
            assert np.abs(out[:, col] - ref).max() <= ROUTE_ULPS * np.spacing(1.0)


def test_path_prediction_matches_numpy_prediction() -> None:
    """kernels.predict_path_poses against modules.predict_warning / predict_braking with a
    path: the same number of checked grid points (stop-aware, no turn-back cut), the same grid
    times, and the poses as in test_path_poses_match_poses_along."""
    rng = np.random.default_rng(2)
    poses = np.empty((4000, 6))
    for _ in range(300):
        ego, path, _ = _scene(rng)
        d = derive(PROFILE, SLOW, ego.v, ego.ay)
        n_k = grid_points(d.t_f_s, SLOW.ts_s)
        k = np.arange(n_k) * SLOW.ts_s
        t_d = float(rng.choice([0.0, 0.02, 0.05]))
        for braking in (False, True):
            pred = (
                predict_braking(ego, d, k, t_d, path)
                if braking
                else predict_warning(ego, d, k, path)
            )
            geo = (path.xy, path.s, path.heading_window_m)
            n = kernels.predict_path_poses(
                ego.v, ego.ax, braking, d.a_exp_mps2, t_d, SLOW.ts_s, n_k, geo, poses
            )
            assert n == pred.k_s.shape[0]
            np.testing.assert_array_max_ulp(poses[:n, 0], pred.k_s, maxulp=TIME_ULPS)
            ulp = float(np.spacing(route_scale_m(path.xy, pred.x, pred.y)))
            assert np.abs(poses[:n, 1] - pred.x).max() <= ROUTE_ULPS * ulp
            assert np.abs(poses[:n, 2] - pred.y).max() <= ROUTE_ULPS * ulp
            assert np.abs(poses[:n, 3] - pred.psi).max() <= ROUTE_ULPS * np.spacing(math.pi)


def test_path_check_per_pedestrian_matches_numpy_check() -> None:
    """The compiled poses with the compiled full scan (check_candidates) against modules.check
    on the numpy poses, per pedestrian: hit exactly, the first hit's time to TIME_ULPS, the
    minimum distance to ROUTE_ULPS ulps of the scale and its time by
    helpers.assert_time_of_minimum (plateaus: ties within rounding); with the robust IWB's
    extra disc radius (a fifth column) on some scenes."""
    rng = np.random.default_rng(3)
    poses = np.empty((4000, 6))
    hits = misses = plateaus = 0
    for case in range(300):
        ego, path, peds = _scene(rng)
        if case % 4 == 0:
            peds = np.column_stack([peds, rng.uniform(0.0, 0.5, peds.shape[0])])
        d = derive(PROFILE, SLOW, ego.v, ego.ay)
        n_k = grid_points(d.t_f_s, SLOW.ts_s)
        pred = predict_warning(ego, d, np.arange(n_k) * SLOW.ts_s, path)
        ref = check(pred, peds, G, SLOW.r_p_m, d.margin_m)
        geo = (path.xy, path.s, path.heading_window_m)
        n = kernels.predict_path_poses(ego.v, ego.ax, False, 0.0, 0.0, SLOW.ts_s, n_k, geo, poses)
        m = peds.shape[0]
        hit, t_hit, dmin, tmin = np.empty(m, dtype=np.bool_), np.empty(m), np.empty(m), np.empty(m)
        kernels.check_candidates(
            poses, n, peds, np.arange(m), G.front_m, G.rear_m, G.half_width_m, SLOW.r_p_m,
            d.margin_m, hit, t_hit, dmin, tmin,
        )  # fmt: skip
        assert np.array_equal(hit, ref.hit)
        assert np.array_equal(np.isinf(t_hit), np.isinf(ref.t_hit_s))
        fin = np.isfinite(t_hit)
        np.testing.assert_array_max_ulp(t_hit[fin], ref.t_hit_s[fin], maxulp=TIME_ULPS)
        ulp = float(np.spacing(_scale(ego, path, peds, d.t_f_s)))
        assert np.abs(dmin - ref.min_distance_m).max() <= ROUTE_ULPS * ulp
        dist = distances_over_time(pred, peds, G, SLOW.r_p_m)
        for i in range(m):
            plateaus += not assert_time_of_minimum(
                tmin[i], ref.t_min_s[i], pred.k_s, dist[i], ROUTE_ULPS * ulp
            )
        hits += int(hit.sum())
        misses += int((~hit).sum())
    assert hits > 300 and misses > 300
    assert plateaus < 0.01 * (hits + misses), plateaus


# ----------------------------------------------------------------------------- decisions


def test_route_kernel_decides_as_the_numpy_route_path() -> None:
    """The controller with the compiled route (kernel "numba") against the numpy route path
    (kernel "numpy") on random scenes (helpers.assert_same_route_decision); the sample warns,
    brakes and triggers, grazes both hit and miss, and predictions run past the path's end."""
    rng = np.random.default_rng(4)
    fast, slow = IWBController(PROFILE, FAST), IWBController(PROFILE, SLOW)
    seen = dict.fromkeys(("warn", "brake", "trigger", "past_end", "far", "plateau"), 0)
    for case in range(1500):
        ego, path, peds = _scene(rng, 2000.0 if case % 10 == 0 else 60.0)
        a, b = fast.step(ego, peds, path=path), slow.step(ego, peds, path=path)
        curve = lambda: warning_curve(slow, ego, peds, path, b)  # noqa: B023, E731
        seen["plateau"] += not assert_same_route_decision(
            a, b, _scale(ego, path, peds, a.t_f_s), curve
        )
        fast.reset()
        slow.reset()
        seen["warn"] += a.warning
        seen["brake"] += bool(a.brake.any())
        seen["trigger"] += a.trigger is not None
        seen["past_end"] += a.warning and fast.reach_m(ego) > path.length_m
        seen["far"] += a.warning and case % 10 == 0
    assert seen["warn"] > 600 and seen["brake"] > 200 and seen["trigger"] > 200, seen
    assert seen["past_end"] > 50 and seen["far"] > 50 and seen["plateau"] < 30, seen


def test_grazes_hit_and_miss_alike() -> None:
    """Standing pedestrians GRAZE_M inside / outside the margin beside a straight path ahead
    (the car's side passes them at margin -+ GRAZE_M): both paths warn for the inside ones
    only."""
    rng = np.random.default_rng(5)
    fast, slow = IWBController(PROFILE, FAST), IWBController(PROFILE, SLOW)
    for _ in range(100):
        ego = _random_ego(rng, 60.0)
        ego = EgoState(ego.x, ego.y, ego.psi, float(rng.uniform(3.0, 15.0)), 0.0, 0.0)
        path = PathAhead.from_points(_to_world(ego, np.array([[0.0, 0.0], [200.0, 0.0]])))
        d = derive(PROFILE, SLOW, ego.v, ego.ay)
        inside = np.array([True, False] * 4)
        side = G.half_width_m + SLOW.r_p_m + d.margin_m + np.where(inside, -GRAZE_M, GRAZE_M)
        ahead = rng.uniform(0.0, 0.8 * ego.v * d.t_f_s, 8)  # the car's flank passes them
        local = np.column_stack([ahead, side * rng.choice([-1.0, 1.0], 8)])
        peds = np.column_stack([_to_world(ego, local), np.zeros(8), np.zeros(8)])
        a, b = fast.step(ego, peds, path=path), slow.step(ego, peds, path=path)
        curve = lambda: warning_curve(slow, ego, peds, path, b)  # noqa: B023, E731
        assert_same_route_decision(a, b, _scale(ego, path, peds, a.t_f_s), curve)
        assert np.array_equal(a.warn, inside)
        fast.reset()
        slow.reset()


def test_bound_and_skip_changes_nothing_on_routes() -> None:
    """route_warn_brake with the exact bound-and-skip and with the full scan: the same
    results, bit for bit (one code path), on the random route scenes."""
    rng = np.random.default_rng(6)
    g, triggers = G, 0
    for _ in range(500):
        ego, path, peds = _scene(rng)
        d = derive(PROFILE, FAST, ego.v, ego.ay)
        n_k = grid_points(d.t_f_s, FAST.ts_s)
        body = (g.front_m, g.rear_m, g.half_width_m, FAST.r_p_m, d.margin_m)
        cand = np.arange(peds.shape[0], dtype=np.int64)
        out = []
        for skip in (False, True):
            flags = np.zeros(peds.shape[0], dtype=np.bool_), np.zeros(peds.shape[0], dtype=np.bool_)
            found = kernels.route_warn_brake(
                ego.v, ego.ax, d.a_exp_mps2, 0.02, path.xy, path.s, path.heading_window_m,
                FAST.ts_s, n_k, peds, cand, body, np.empty((n_k, 6)), *flags, skip,
            )  # fmt: skip
            out.append((*found, flags[0].tobytes(), flags[1].tobytes()))
        assert out[0] == out[1]
        triggers += int(out[0][3] >= 0)
    assert triggers > 100


def test_route_kernel_refuses_a_path_without_two_vertices() -> None:
    peds = np.array([[5.0, 0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="two vertices"):
        kernels.route_warn_brake(
            10.0, 0.0, -8.0, 0.02, np.zeros((1, 2)), np.zeros(1), 0.0, 0.01, 100, peds,
            np.zeros(1, dtype=np.int64), (1.858, 2.17, 0.75, 0.5, 0.0), np.empty((100, 6)),
            np.zeros(1, dtype=np.bool_), np.zeros(1, dtype=np.bool_), True,
        )  # fmt: skip


def test_plain_python_route_kernel_decides_alike(monkeypatch: pytest.MonkeyPatch) -> None:
    """Without numba the kernels are plain Python (kernels.py's fallback): route_warn_brake
    run so, driven by the controller, decides as the compiled one (the same functions; floats
    to the same stated tolerance)."""
    from test_kernels import _load_kernels_without_numba

    plain = _load_kernels_without_numba()
    assert not hasattr(plain.route_warn_brake, "py_func")  # not a numba dispatcher
    rng = np.random.default_rng(7)
    scenes = [_scene(rng) for _ in range(25)]
    compiled = IWBController(PROFILE, FAST)
    want = []
    for ego, path, peds in scenes:
        compiled.reset()
        want.append(compiled.step(ego, peds, path=path))
    monkeypatch.setattr(kernels, "route_warn_brake", plain.route_warn_brake)
    by_plain = IWBController(PROFILE, FAST)
    warned = 0
    for (ego, path, peds), dec in zip(scenes, want, strict=True):
        by_plain.reset()
        got = by_plain.step(ego, peds, path=path)
        curve = lambda: warning_curve(by_plain, ego, peds, path, dec)  # noqa: B023, E731
        assert_same_route_decision(got, dec, _scale(ego, path, peds, dec.t_f_s), curve)
        warned += got.warning
    assert warned > 5
