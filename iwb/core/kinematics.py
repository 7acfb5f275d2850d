"""Prediction kinematics shared by the three modules (docs/model.md section 5; thesis eqs.
3.9-3.18).

All functions are vectorised over the prediction grid ``k`` (seconds from now, shape (K,)).
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from iwb.core.kernels import TURN_BACK_RAD
from iwb.core.state import FloatArray

GRID_EPS = 1e-9
"""Tolerance (in steps) when counting grid points: t_f / ts = 3.0000000001 counts 4 points."""


def grid_points(t_f_s: float, ts_s: float) -> int:
    """Number of prediction grid points k = 0, ts, ..., <= t_f (docs/model.md section 5)."""
    return math.floor(t_f_s / ts_s + GRID_EPS) + 1


def arc_length(v_mps: float, a_mps2: float, k_s: npt.ArrayLike) -> tuple[FloatArray, float]:
    """Stop-aware arc length s(k) = v k + a k^2 / 2 frozen at t_stop = -v / a when a < 0.

    Returns ``(s, t_stop)`` with s in m (shape of ``k_s``) and t_stop in s (inf if never)."""
    k = np.asarray(k_s, dtype=np.float64)
    t_stop = -v_mps / a_mps2 if a_mps2 < 0 else math.inf
    kk = np.minimum(k, t_stop)
    return v_mps * kk + 0.5 * a_mps2 * kk * kk, t_stop


def arc_length_braking(
    v_mps: float, ax_mps2: float, a_brake_mps2: float, t_d_s: float, k_s: npt.ArrayLike
) -> tuple[FloatArray, float]:
    """Arc length when the car keeps ``ax`` for the reaction delay ``t_d`` and then brakes at
    ``a_brake`` (< 0) until it stops: piecewise, not the thesis's eq. 3.18 (docs/model.md
    section 8.1, flaw 3).

    Returns ``(s, t_stop)``: s [m] on the grid and the predicted stop time [s]."""
    k = np.asarray(k_s, dtype=np.float64)
    s_d_arr, t_stop_d = arc_length(v_mps, ax_mps2, np.array([t_d_s]))
    s_d = float(s_d_arr[0])
    if t_stop_d <= t_d_s:  # already stopped during the reaction delay
        s, _ = arc_length(v_mps, ax_mps2, k)
        return s, t_stop_d
    v_d = v_mps + ax_mps2 * t_d_s
    s_before, _ = arc_length(v_mps, ax_mps2, np.minimum(k, t_d_s))
    s_after, t_stop_b = arc_length(v_d, a_brake_mps2, np.maximum(k - t_d_s, 0.0))
    s = np.where(k <= t_d_s, s_before, s_d + s_after)
    return s, t_d_s + t_stop_b


def poses_on_arc(
    x: float,
    y: float,
    psi: float,
    s_m: npt.ArrayLike,
    radius_m: float,
    turn_sign: float,
) -> tuple[FloatArray, FloatArray, FloatArray, npt.NDArray[np.bool_]]:
    """CoM poses after arc length ``s`` on a circle of radius R turning ``turn_sign`` (+1 left,
    -1 right), or on a straight line when R is infinite (docs/model.md section 5, thesis 3.14-3.17
    in the world frame): p = p0 + R sin(theta) h + turn_sign R (1 - cos theta) n, theta = s / R.

    Returns ``(x, y, psi, valid)``; ``valid`` is False where theta > TURN_BACK_RAD (= pi: the
    car would turn back; such poses are discarded, thesis 3.2.1)."""
    s = np.asarray(s_m, dtype=np.float64)
    c, sn = math.cos(psi), math.sin(psi)
    if math.isinf(radius_m):
        return x + s * c, y + s * sn, np.full_like(s, psi), np.ones(s.shape, dtype=np.bool_)
    theta = s / radius_m
    fwd = radius_m * np.sin(theta)
    lat = turn_sign * radius_m * 2.0 * np.sin(0.5 * theta) ** 2  # = turn_sign R (1 - cos theta)
    return (
        x + fwd * c - lat * sn,
        y + fwd * sn + lat * c,
        psi + turn_sign * theta,
        theta <= TURN_BACK_RAD,
    )
