"""The ego's planned path ahead as a polyline, and poses along it (docs/model.md section 8.3).

SUMO-free: :mod:`iwb.sumo.path_ahead` builds a :class:`PathAhead` from a running simulation;
:class:`iwb.core.controller.IWBController` takes one per step with ``prediction = "route"``.
Units: metres and radians in the predictor's world frame (docs/model.md section 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from iwb.core.state import FloatArray


@dataclass(frozen=True, slots=True)
class PathAhead:
    """Polyline of the CoM's path ahead: vertices ``xy`` (M, 2) [m], ``xy[0]`` the current CoM,
    and their cumulative arc length ``s`` (M,) [m], ``s[0] = 0``, strictly increasing (M >= 2).
    ``heading_window_m``: width [m] of the centred secant that smooths headings in
    :func:`poses_along` (0: the segment direction, exact but piecewise constant). Build it
    with :meth:`from_points`, which checks and derives ``s``."""

    xy: FloatArray
    s: FloatArray
    heading_window_m: float = 0.0

    @classmethod
    def from_points(cls, points: npt.ArrayLike, heading_window_m: float = 0.0) -> PathAhead:
        """From vertices (M, 2), the first the current CoM; repeated consecutive vertices are
        dropped. ValueError unless at least two distinct finite vertices remain and the
        window is finite and >= 0."""
        xy = np.array(points, dtype=np.float64).reshape(-1, 2)
        if not np.isfinite(xy).all():
            raise ValueError("path vertices must be finite")
        if not (math.isfinite(heading_window_m) and heading_window_m >= 0.0):
            raise ValueError(f"heading_window_m must be finite and >= 0, got {heading_window_m!r}")
        if xy.shape[0]:
            seg = np.hypot(*np.diff(xy, axis=0).T)
            keep = np.concatenate(([True], seg > 0.0))
            xy = xy[keep]
        if xy.shape[0] < 2:
            raise ValueError("a path needs at least two distinct vertices")
        s = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))
        return cls(xy, s, float(heading_window_m))

    @property
    def length_m(self) -> float:
        return float(self.s[-1])


def _points(path: PathAhead, s: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Points (x, y), each (n,), at the arc lengths ``s`` (n,): linear on the segment holding
    each s, [s_i, s_i+1) clamped to the first / last segment (so straight beyond both ends).
    One-dimensional gathers: indexing rows of ``xy`` is several times slower."""
    i = np.searchsorted(path.s[1:-1], s, side="right")
    j = i + 1
    xs, ys = path.xy[:, 0], path.xy[:, 1]
    s_a, x_a, y_a = path.s[i], xs[i], ys[i]
    f = (s - s_a) / (path.s[j] - s_a)
    return x_a + f * (xs[j] - x_a), y_a + f * (ys[j] - y_a)


def points_along(path: PathAhead, s_m: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Positions (x, y) [m] at arc lengths ``s_m`` (any shape; results of the same shape),
    linear between vertices; before 0 and beyond the end, straight along the first / last
    segment."""
    s = np.asarray(s_m, dtype=np.float64)
    x, y = _points(path, s.ravel())
    return x.reshape(s.shape), y.reshape(s.shape)


def poses_along(path: PathAhead, s_m: npt.ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """CoM poses (x, y, psi) at arc lengths ``s_m`` [m] along ``path`` (vectorised; results have
    the shape of ``s_m``; psi in [-pi, pi]). Position: :func:`points_along`. Heading: the
    direction of the segment holding s (at a vertex, the segment after it), or with
    ``path.heading_window_m = w > 0`` of the chord from s - w/2 to s + w/2 (continuous; exact on
    straight stretches). Beyond the end the path continues straight."""
    s = np.asarray(s_m, dtype=np.float64)
    flat = s.ravel()
    n, w = flat.shape[0], path.heading_window_m
    if w > 0.0:
        x, y = _points(path, np.concatenate((flat, flat - 0.5 * w, flat + 0.5 * w)))
        dx, dy = x[2 * n :] - x[n : 2 * n], y[2 * n :] - y[n : 2 * n]
    else:
        x, y = _points(path, flat)
        i = np.searchsorted(path.s[1:-1], flat, side="right")
        xs, ys = path.xy[:, 0], path.xy[:, 1]
        dx, dy = xs[i + 1] - xs[i], ys[i + 1] - ys[i]
    return x[:n].reshape(s.shape), y[:n].reshape(s.shape), np.arctan2(dy, dx).reshape(s.shape)
