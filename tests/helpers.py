"""Helpers shared by the test modules (imported as ``helpers``: pytest puts tests/ on the path;
the tiny scenario and ``write`` are in ``tiny_scenario``)."""

from __future__ import annotations

import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pytest

from iwb import study as iwb_study
from iwb.core.controller import IWBController
from iwb.core.decision import Decision
from iwb.core.derived import derive
from iwb.core.geometry import distcarped
from iwb.core.kinematics import grid_points
from iwb.core.modules import CarPrediction, predict_warning
from iwb.core.params import Geometry
from iwb.core.path import PathAhead
from iwb.core.state import EgoState, FloatArray

ROOT = Path(__file__).resolve().parents[1]
"""The checkout's root."""


def cli(
    *args: str, cwd: Path = ROOT, timeout_s: float | None = None
) -> subprocess.CompletedProcess[str]:
    """``python -m iwb.cli *args`` in ``cwd``, output captured, never raising (but after
    ``timeout_s``)."""
    return subprocess.run(
        [sys.executable, "-m", "iwb.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        check=False,
        timeout=timeout_s,
    )


def edit_profile(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, ref: str = "sumo_ego") -> None:
    """The ego profile ``ref`` as edited by hand (gamma_s 1.1 -> 3.0), as the studies' keys
    see it."""
    edited = tmp_path / f"{ref}_edited.toml"
    edited.write_text(f'base = "{ref}"\n[braking]\ngamma_s = 3.0\n')
    real = iwb_study.profile_file
    monkeypatch.setattr(
        iwb_study,
        "profile_file",
        lambda r, rel=None: edited if r == ref else real(r, rel),
    )


ROUTE_ULPS = 64
"""Tolerance of the compiled route prediction (kernels.route_warn_brake) against the numpy
route path, in ulps of the scene's coordinate scale (:func:`route_scale_m`). Both do the same
arithmetic in the same order except atan2 / cos / sin (numba calls libm, numpy its own loops:
they differ by an ulp or two). A heading off by a few ulps of pi moves the car-frame
coordinates of a point r away by r times that angle, some 10 ulps of r for r up to twice the
scale; a distance near 0 is a difference of terms of the scale's size, so the ulps of the
distance itself say nothing. Flags and the trigger are compared exactly."""
TIME_ULPS = 2
"""Times [s] (grid values i ts, the same product in both paths): ulps of the time itself."""


def route_scale_m(*coords: npt.ArrayLike) -> float:
    """The coordinate scale [m] of a scene: the largest finite |value| of the arrays given (ego,
    pedestrians, path vertices, predicted poses), at least 1 m."""
    vals = [np.abs(np.asarray(c, dtype=np.float64)).ravel() for c in coords]
    return max([1.0, *(float(v[np.isfinite(v)].max()) for v in vals if np.isfinite(v).any())])


def distances_over_time(
    pred: CarPrediction, peds: FloatArray, geometry: Geometry, r_p_m: float
) -> FloatArray:
    """The numpy path's distance matrix (N, K) of modules.check (pedestrians straight at
    constant speed, distcarped - r_p, minus a fifth column's extra radius)."""
    k = pred.k_s
    px = peds[:, 0, None] + (peds[:, 3] * np.cos(peds[:, 2]))[:, None] * k[None, :]
    py = peds[:, 1, None] + (peds[:, 3] * np.sin(peds[:, 2]))[:, None] * k[None, :]
    dist = distcarped(pred.x, pred.y, pred.psi, px, py, geometry, r_p_m)
    return dist - peds[:, 4:5] if peds.shape[1] > 4 else dist


def assert_time_of_minimum(
    t_a: float, t_b: float, k_s: FloatArray, curve: FloatArray, tol: float
) -> bool:
    """That ``t_a`` is a time of the minimum of the reference ``curve`` (on the grid ``k_s``)
    whose first minimum is at ``t_b``: equal to :data:`TIME_ULPS` (returns True), or on a
    plateau, distances tied to within rounding (a standing pedestrian alongside the car's
    flank on a straight, or inside the car), where the curve at t_a is within ``tol`` of its
    minimum (returns False, so callers can count them)."""
    if t_a == t_b or abs(t_a - t_b) <= TIME_ULPS * float(np.spacing(max(abs(t_b), 1e-300))):
        return True
    i = int(np.searchsorted(k_s, t_a - 1e-9))
    assert i < k_s.shape[0] and abs(k_s[i] - t_a) <= 1e-9, (t_a, "not a grid time")
    assert curve[i] - curve.min() <= tol, (t_a, t_b, curve[i] - curve.min(), "not a minimum")
    return False


def assert_same_route_decision(
    a: Decision,
    b: Decision,
    scale_m: float,
    curve: Callable[[], tuple[FloatArray, FloatArray]] | None = None,
) -> bool:
    """Two Decisions of the route prediction (compiled ``a``, numpy ``b``): flags, trigger and
    ids exactly; the minimum distances to :data:`ROUTE_ULPS` ulps of ``scale_m`` (or both inf);
    t_f and a_exp exactly (shared code); the time of the Warning minimum by
    :func:`assert_time_of_minimum` against ``curve()`` = (grid times, the reference's smallest
    Warning distance over the candidates at each; :func:`warning_curve`), called only when the
    times differ. Returns False for a plateau."""
    for f in ("information", "warning", "braking", "brake_onset", "trigger", "trigger_id"):
        assert getattr(a, f) == getattr(b, f), f
    for f in ("info", "warn", "brake"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    assert (a.t_f_s, a.a_exp_mps2) == (b.t_f_s, b.a_exp_mps2)
    ulp = float(np.spacing(scale_m))
    for f in ("min_distance_m", "brake_min_distance_m"):
        va, vb = float(getattr(a, f)), float(getattr(b, f))
        if math.isinf(va) and va == vb:
            continue
        assert abs(va - vb) <= ROUTE_ULPS * ulp, (f, va, vb, f"{(va - vb) / ulp:.1f} ulps")
    if a.t_min_s == b.t_min_s:
        return True
    assert curve is not None, ("times of the minimum differ", a.t_min_s, b.t_min_s)
    return assert_time_of_minimum(a.t_min_s, b.t_min_s, *curve(), ROUTE_ULPS * ulp)


def warning_curve(
    ctrl: IWBController, ego: EgoState, peds: FloatArray, path: PathAhead, dec: Decision
) -> tuple[FloatArray, FloatArray]:
    """The numpy route path's Warning distances of the pedestrians ``dec.info`` switched on,
    smallest over them at each grid time: (grid times, distances)."""
    cfg = ctrl.config
    d = derive(ctrl.profile, cfg, ego.v, ego.ay)
    k = np.arange(grid_points(d.t_f_s, cfg.ts_s)) * cfg.ts_s
    pred = predict_warning(ego, d, k, path)
    dist = distances_over_time(pred, peds[dec.info], ctrl.profile.geometry, cfg.r_p_m)
    return pred.k_s, dist.min(axis=0)
