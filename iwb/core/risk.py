"""Probability of collision per pedestrian and step under the current uncertainty (the thesis's
outlook: "estimating at any time the probability of collision"; docs/sensing.md section 4).

The pedestrian's state [x, y, vx, vy] is Gaussian (the track's mean and covariance, the ego's
position variance added to its position); the car follows the Warning prediction (no driver
reaction, thesis 3.2.2) and the pedestrian walks straight at constant velocity. ``p`` is the
probability that the car's footprint and the pedestrian's disc touch within t_f.

Computed by sampling: a fixed set of antithetic standard-normal draws (the same at every step,
so ``p`` moves smoothly), each tested exactly against the car's swept footprint segment by
segment: over a segment the car's CoM moves linearly (within 2 cm) at the segment's mid yaw
(:func:`segment_ends`; a straight constant-speed prediction is one segment), so the
pedestrian's motion relative to the car is a line segment, and the test "segment within r_p
of the rectangle" is exact (closest points of a segment and a convex box: an endpoint of one
or a corner of the other, or they cross). The result is checked
against a 10^4-sample Monte Carlo on the 0.01 s grid (tests and ``make bench``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from iwb.core import kernels
from iwb.core.kernels import _jit
from iwb.core.state import FloatArray

SAMPLES = 512
"""Draws per pedestrian (256 antithetic pairs)."""
TOL_M = 0.02
"""Largest deviation [m] of the car's CoM from linear motion within a segment (and of a
footprint corner through the yaw change)."""
MAX_SEGMENT_STEPS = 1000
"""Longest segment [grid steps]."""
CHUNK = 8
"""Segments per broad-phase chunk."""
_Z = np.random.default_rng(20151).standard_normal((SAMPLES // 2, 4))
Z_FIXED = np.concatenate([_Z, -_Z])
"""The fixed standard-normal draws (SAMPLES, 4)."""


@_jit
def _point_box2(px: float, py: float, x0: float, x1: float, hw: float) -> float:
    """Squared distance [m^2] from (px, py) to the box [x0, x1] x [-hw, hw] (0 inside)."""
    dx = max(x0 - px, 0.0, px - x1)
    dy = max(-hw - py, 0.0, py - hw)
    return dx * dx + dy * dy


@_jit
def _point_segment2(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Squared distance [m^2] from (px, py) to the segment a-b."""
    ux, uy = bx - ax, by - ay
    uu = ux * ux + uy * uy
    t = 0.0 if uu <= 0.0 else min(max(((px - ax) * ux + (py - ay) * uy) / uu, 0.0), 1.0)
    ex, ey = px - ax - t * ux, py - ay - t * uy
    return ex * ex + ey * ey


@_jit
def _crosses(ax: float, ay: float, bx: float, by: float, x0: float, x1: float, hw: float) -> bool:
    """Whether the segment a-b meets the box (Liang-Barsky clipping)."""
    t0, t1 = 0.0, 1.0
    dx, dy = bx - ax, by - ay
    for p, q in ((-dx, ax - x0), (dx, x1 - ax), (-dy, ay + hw), (dy, hw - ay)):
        if p == 0.0:
            if q < 0.0:
                return False
        else:
            r = q / p
            if p < 0.0:
                t0 = max(t0, r)
            else:
                t1 = min(t1, r)
            if t0 > t1:
                return False
    return True


@_jit
def segment_ends(poses: Any, n: int, tol_m: float, reach_m: float, max_len: int) -> Any:
    """Grid indices 0 = e_0 < e_1 < ... = n - 1 splitting the predicted poses into segments
    over which the car's CoM moves linearly within ``tol_m`` and its yaw stays within
    ``tol_m / reach_m`` of the segment's mid yaw (so every footprint point is within about
    ``2 tol_m`` of its linear motion). A straight prediction at constant speed is one
    segment; at most ``max_len`` steps each."""
    ends = np.empty(n + 1, dtype=np.int64)
    ends[0] = 0
    m = 1
    a = 0
    while a < n - 1:
        b = min(a + 1, n - 1)
        while b + 1 <= n - 1 and b + 1 - a <= max_len:
            c = b + 1
            ka, kc = poses[a, 0], poses[c, 0]
            mid = 0.5 * (poses[a, 3] + poses[c, 3])
            ok = abs(poses[a, 3] - mid) * reach_m <= tol_m
            for i in ((a + c) // 2, (3 * a + c) // 4, (a + 3 * c) // 4):  # smooth: the middle
                u = (poses[i, 0] - ka) / (kc - ka)
                ex = poses[a, 1] + u * (poses[c, 1] - poses[a, 1]) - poses[i, 1]
                ey = poses[a, 2] + u * (poses[c, 2] - poses[a, 2]) - poses[i, 2]
                ok = ok and ex * ex + ey * ey <= tol_m * tol_m
            if not ok:
                break
            b = c
        ends[m] = b
        m += 1
        a = b
    if n == 1:
        ends[1] = 0
        m = 2
    return ends[:m]


@_jit
def swept_hits(
    poses: Any,
    ends: Any,
    samples: Any,
    front: float,
    rear: float,
    half_w: float,
    r: float,
) -> Any:
    """(S,) bool: sample [x, y, vx, vy] (at time 0) comes within ``r`` of the car's footprint
    along the predicted poses ``poses`` ([k, x, y, psi, cos, sin] rows), segment by segment
    between the grid indices ``ends`` (:func:`segment_ends`)."""
    s_n = samples.shape[0]
    out = np.zeros(s_n, dtype=np.bool_)
    reach = math.hypot(max(front, rear), half_w) + r
    reach2, r2 = reach * reach, r * r
    n_seg = ends.shape[0] - 1
    # Chunks of CHUNK segments: a circle (centre, radius) around the CoM positions they span.
    n_ch = (n_seg + CHUNK - 1) // CHUNK
    ch = np.empty((n_ch, 3))
    for q in range(n_ch):
        lo, hi = ends[q * CHUNK], ends[min((q + 1) * CHUNK, n_seg)]
        cx, cy = 0.5 * (poses[lo, 1] + poses[hi, 1]), 0.5 * (poses[lo, 2] + poses[hi, 2])
        rr = 0.0
        for i in range(lo, hi + 1):
            rr = max(rr, (poses[i, 1] - cx) ** 2 + (poses[i, 2] - cy) ** 2)
        ch[q, 0], ch[q, 1], ch[q, 2] = cx, cy, (math.sqrt(rr) + reach) ** 2
    for j in range(s_n):
        x0, y0, vx, vy = samples[j, 0], samples[j, 1], samples[j, 2], samples[j, 3]
        for e in range(n_seg):
            if e % CHUNK == 0:  # the pedestrian's path over the chunk's time window
                q = e // CHUNK
                lo, hi = ends[e], ends[min(e + CHUNK, n_seg)]
                ka, kb = poses[lo, 0], poses[hi, 0]
                if (
                    _point_segment2(
                        ch[q, 0], ch[q, 1], x0 + vx * ka, y0 + vy * ka, x0 + vx * kb, y0 + vy * kb
                    )
                    > ch[q, 2]
                ):
                    skip_to = min(e + CHUNK, n_seg)
                else:
                    skip_to = e
            if e < skip_to:
                continue
            a, b = ends[e], ends[e + 1]
            ka, kb = poses[a, 0], poses[b, 0]
            psi = 0.5 * (poses[a, 3] + poses[b, 3])
            c, s = math.cos(psi), math.sin(psi)
            pax, pay = x0 + vx * ka - poses[a, 1], y0 + vy * ka - poses[a, 2]
            pbx, pby = x0 + vx * kb - poses[b, 1], y0 + vy * kb - poses[b, 2]
            # broad phase: the segment's closest approach to the CoM
            if _point_segment2(0.0, 0.0, pax, pay, pbx, pby) <= reach2:
                ax_, ay_ = pax * c + pay * s, pay * c - pax * s
                bx_, by_ = pbx * c + pby * s, pby * c - pbx * s
                hit = _crosses(ax_, ay_, bx_, by_, -rear, front, half_w)
                if not hit:
                    d = min(
                        _point_box2(ax_, ay_, -rear, front, half_w),
                        _point_box2(bx_, by_, -rear, front, half_w),
                        _point_segment2(-rear, -half_w, ax_, ay_, bx_, by_),
                        _point_segment2(-rear, half_w, ax_, ay_, bx_, by_),
                        _point_segment2(front, -half_w, ax_, ay_, bx_, by_),
                        _point_segment2(front, half_w, ax_, ay_, bx_, by_),
                    )
                    hit = d <= r2
                if hit:
                    out[j] = True
                    break
    return out


@_jit
def _draws(mean: Any, cov: Any, z: Any) -> Any:
    """Samples (S, 4) of N(mean, cov) from standard normals ``z`` (S, 4): Cholesky of the 4x4
    covariance (pivots floored at 1e-12: semi-definite is fine), then mean + L z."""
    low = np.zeros((4, 4))
    for i in range(4):
        for j in range(i + 1):
            acc = cov[i, j]
            for k in range(j):
                acc -= low[i, k] * low[j, k]
            if i == j:
                low[i, i] = math.sqrt(max(acc, 1e-12))
            else:
                low[i, j] = acc / low[j, j]
    out = np.empty((z.shape[0], 4))
    for s in range(z.shape[0]):
        for i in range(4):
            acc = mean[i]
            for k in range(i + 1):
                acc += low[i, k] * z[s, k]
            out[s, i] = acc
    return out


def draws(mean: FloatArray, cov: FloatArray, z: FloatArray = Z_FIXED) -> FloatArray:
    """Samples (S, 4) of N(mean, cov) from standard normals ``z`` (S, 4)."""
    return np.asarray(_draws(np.ascontiguousarray(mean), np.ascontiguousarray(cov), z))


def collision_probability(
    poses: FloatArray,
    n: int,
    means: FloatArray,
    covs: FloatArray,
    front: float,
    rear: float,
    half_w: float,
    r_p: float,
    ego_pos_var_m2: float = 0.0,
    z: FloatArray = Z_FIXED,
    tol_m: float = TOL_M,
) -> FloatArray:
    """(N,) probability that each pedestrian (Gaussian ``means`` (N, 4) [x, y, vx, vy],
    ``covs`` (N, 4, 4)) touches the car along the ``n`` predicted poses."""
    if not means.shape[0]:
        return np.zeros(0)
    reach = math.hypot(max(front, rear), half_w)
    ends = segment_ends(poses, n, tol_m, reach, MAX_SEGMENT_STEPS)
    return np.asarray(
        _probabilities(
            poses,
            ends,
            np.ascontiguousarray(means),
            np.ascontiguousarray(covs),
            z,
            front,
            rear,
            half_w,
            r_p,
            ego_pos_var_m2,
        )
    )


@_jit
def _probabilities(
    poses: Any,
    ends: Any,
    means: Any,
    covs: Any,
    z: Any,
    front: float,
    rear: float,
    half_w: float,
    r_p: float,
    ego_var: float,
) -> Any:
    out = np.zeros(means.shape[0])
    for i in range(means.shape[0]):
        cov = covs[i].copy()
        cov[0, 0] += ego_var
        cov[1, 1] += ego_var
        hits = swept_hits(poses, ends, _draws(means[i], cov, z), front, rear, half_w, r_p)
        out[i] = hits.sum() / hits.shape[0]
    return out


def monte_carlo_probability(
    poses: FloatArray,
    n: int,
    mean: FloatArray,
    cov: FloatArray,
    front: float,
    rear: float,
    half_w: float,
    r_p: float,
    samples: int = 10_000,
    seed: int = 0,
) -> float:
    """The reference: ``samples`` fresh draws, each checked at every grid pose (as the
    Warning module's distance check, thesis 3.2.2)."""
    z = np.random.default_rng(seed).standard_normal((samples, 4))
    x = draws(mean, cov, z)
    states = np.column_stack(
        [x[:, 0], x[:, 1], np.arctan2(x[:, 3], x[:, 2]), np.hypot(x[:, 2], x[:, 3])]
    )
    cand = np.arange(samples, dtype=np.int64)
    hit = np.empty(samples, dtype=np.bool_)
    t_hit, dmin, tmin = np.empty(samples), np.empty(samples), np.empty(samples)
    kernels.check_candidates(
        poses, n, states, cand, front, rear, half_w, r_p, 0.0, hit, t_hit, dmin, tmin
    )
    return float((dmin <= 0.0).mean())
