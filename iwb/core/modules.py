"""Warning and Braking modules (docs/model.md sections 7-8; thesis 3.2.2-3.2.3).

Both predict the car along one constant-radius arc and the pedestrians along straight lines
at constant speed, and flag a pedestrian when distcarped drops below the margin at some grid
time. They differ only in the car's arc length: Warning keeps the current ax; Braking keeps
ax for the reaction delay t_d and then decelerates at a_exp until it stops. Given a
:class:`PathAhead` (``prediction = "route"``, docs/model.md section 8.3) the car's poses at
the same arc lengths come from that path instead of the arc.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from iwb.core.derived import Derived
from iwb.core.geometry import distcarped
from iwb.core.kernels import PED_PHI, PED_V, PED_X, PED_Y, STOP_EPS_S
from iwb.core.kinematics import arc_length, arc_length_braking, poses_on_arc
from iwb.core.params import Geometry
from iwb.core.path import PathAhead, poses_along
from iwb.core.state import EgoState, FloatArray


@dataclass(frozen=True, slots=True)
class CarPrediction:
    """Predicted CoM poses on the grid, shape (K,) each; only the first ``n`` grid points are
    checked (up to t_f, no turning back past theta = pi, and nothing after the stop)."""

    k_s: FloatArray
    x: FloatArray
    y: FloatArray
    psi: FloatArray
    t_stop_s: float


@dataclass(frozen=True, slots=True)
class CheckResult:
    """Per pedestrian (N,): predicted contact ``hit`` (distcarped < margin at some checked grid
    time), the first such time ``t_hit_s`` (inf if none), and the minimum predicted distance
    ``min_distance_m`` with its time ``t_min_s``."""

    hit: npt.NDArray[np.bool_]
    t_hit_s: FloatArray
    min_distance_m: FloatArray
    t_min_s: FloatArray


def _checked_length(k: FloatArray, t_stop: float, valid: npt.NDArray[np.bool_]) -> int:
    """Grid points checked: up to and including the first one at or after the stop (within
    STOP_EPS_S), and before the first pose that turns back (theta > TURN_BACK_RAD)."""
    n = k.shape[0]
    if math.isfinite(t_stop):
        n = min(n, int(np.searchsorted(k, t_stop - STOP_EPS_S)) + 1)
    bad = np.flatnonzero(~valid[:n])
    return int(bad[0]) if bad.size else n


def _predict(
    ego: EgoState,
    d: Derived,
    k: FloatArray,
    s: FloatArray,
    t_stop: float,
    path: PathAhead | None,
) -> CarPrediction:
    if path is None:
        x, y, psi, valid = poses_on_arc(ego.x, ego.y, ego.psi, s, d.radius_m, d.turn_sign)
        n = _checked_length(k, t_stop, valid)
        return CarPrediction(k[:n], x[:n], y[:n], psi[:n], t_stop)
    # A planned path may turn by more than pi (loops, U-turns): no turn-back cut.
    n = _checked_length(k, t_stop, np.ones(k.shape[0], dtype=np.bool_))
    x, y, psi = poses_along(path, s[:n])
    return CarPrediction(k[:n], x, y, psi, t_stop)


def predict_warning(
    ego: EgoState, d: Derived, k_s: FloatArray, path: PathAhead | None = None
) -> CarPrediction:
    """Car keeps its current v, ax and turning radius (thesis eqs. 3.14-3.17), stop-aware;
    with ``path``, at the same arc lengths along it (docs/model.md section 8.3)."""
    s, t_stop = arc_length(ego.v, ego.ax, k_s)
    return _predict(ego, d, k_s, s, t_stop, path)


def predict_braking(
    ego: EgoState, d: Derived, k_s: FloatArray, t_d_s: float, path: PathAhead | None = None
) -> CarPrediction:
    """Car keeps ax for t_d, then brakes at a_exp until it stops (docs/model.md section 8.1);
    with ``path``, at the same arc lengths along it (section 8.3)."""
    s, t_stop = arc_length_braking(ego.v, ego.ax, d.a_exp_mps2, t_d_s, k_s)
    return _predict(ego, d, k_s, s, t_stop, path)


def check(
    pred: CarPrediction,
    peds: FloatArray,
    geometry: Geometry,
    r_p_m: float,
    margin_m: float,
) -> CheckResult:
    """Distance check of every pedestrian (rows of ``peds``, (N, 4)) against the prediction;
    pedestrians walk straight at constant speed and direction (thesis eqs. 3.12-3.13). A fifth
    column, when present, is each pedestrian's extra disc radius [m] (the robust IWB)."""
    k = pred.k_s
    vx = peds[:, PED_V] * np.cos(peds[:, PED_PHI])
    vy = peds[:, PED_V] * np.sin(peds[:, PED_PHI])
    px = peds[:, PED_X, None] + vx[:, None] * k[None, :]
    py = peds[:, PED_Y, None] + vy[:, None] * k[None, :]
    dist = distcarped(pred.x, pred.y, pred.psi, px, py, geometry, r_p_m)  # (N, K)
    if peds.shape[1] > 4:
        dist = dist - peds[:, 4:5]
    below = dist < margin_m
    hit = np.asarray(below.any(axis=1), dtype=np.bool_)
    imin = np.argmin(dist, axis=1)
    rows = np.arange(dist.shape[0])
    t_hit = np.where(hit, k[np.argmax(below, axis=1)], math.inf)
    return CheckResult(hit, t_hit, dist[rows, imin], k[imin])
