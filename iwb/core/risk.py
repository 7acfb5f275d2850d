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
_ZMAX_FIXED = np.abs(Z_FIXED).max(axis=0)
"""max |z_k| over the fixed draws (the cloud's bound, :func:`reachable_segments`)."""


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
    """Whether the segment a-b meets the box [x0, x1] x [-hw, hw] (separating axes: the box's
    two and the segment's normal; no division). Only a touching segment can come out either
    way under rounding, and the distance test that follows counts it (distance 0 <= r)."""
    hx, hy = 0.5 * (bx - ax), 0.5 * (by - ay)
    ex = 0.5 * (x1 - x0)
    cx, cy = 0.5 * (ax + bx) - 0.5 * (x0 + x1), 0.5 * (ay + by)
    ahx, ahy = abs(hx), abs(hy)
    if abs(cx) > ex + ahx or abs(cy) > hw + ahy:
        return False
    return abs(cx * hy - cy * hx) <= ex * ahy + hw * ahx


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
    seg = _segments(poses, ends, np.arange(n_seg))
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
            if _segment_hit(seg, e, x0, y0, vx, vy, front, rear, half_w, reach2, r2):
                out[j] = True
                break
    return out


@_jit
def _segments(poses: Any, ends: Any, which: Any) -> Any:
    """(len(which), 8) per segment ``which[q]`` (between grid indices ends[e], ends[e + 1]):
    its start and end times [s], CoM positions [m] and cos / sin of its mid yaw."""
    out = np.empty((which.shape[0], 8))
    for q in range(which.shape[0]):
        a, b = ends[which[q]], ends[which[q] + 1]
        psi = 0.5 * (poses[a, 3] + poses[b, 3])
        out[q, 0], out[q, 1] = poses[a, 0], poses[b, 0]
        out[q, 2], out[q, 3], out[q, 4], out[q, 5] = (
            poses[a, 1],
            poses[a, 2],
            poses[b, 1],
            poses[b, 2],
        )
        out[q, 6], out[q, 7] = math.cos(psi), math.sin(psi)
    return out


@_jit
def _segment_hit(
    seg: Any,
    q: int,
    x0: float,
    y0: float,
    vx: float,
    vy: float,
    front: float,
    rear: float,
    half_w: float,
    reach2: float,
    r2: float,
) -> bool:
    """Whether the sample (x0, y0, vx, vy) comes within sqrt(r2) of the footprint over the
    segment ``seg[q]`` (:func:`_segments`; as :func:`swept_hits`, one segment)."""
    ka, kb, c, s = seg[q, 0], seg[q, 1], seg[q, 6], seg[q, 7]
    pax, pay = x0 + vx * ka - seg[q, 2], y0 + vy * ka - seg[q, 3]
    pbx, pby = x0 + vx * kb - seg[q, 4], y0 + vy * kb - seg[q, 5]
    if _point_segment2(0.0, 0.0, pax, pay, pbx, pby) > reach2:  # broad phase: the CoM
        return False
    ax_, ay_ = pax * c + pay * s, pay * c - pax * s
    bx_, by_ = pbx * c + pby * s, pby * c - pbx * s
    if _crosses(ax_, ay_, bx_, by_, -rear, front, half_w):
        return True
    d = min(
        _point_box2(ax_, ay_, -rear, front, half_w),
        _point_box2(bx_, by_, -rear, front, half_w),
        _point_segment2(-rear, -half_w, ax_, ay_, bx_, by_),
        _point_segment2(-rear, half_w, ax_, ay_, bx_, by_),
        _point_segment2(front, -half_w, ax_, ay_, bx_, by_),
        _point_segment2(front, half_w, ax_, ay_, bx_, by_),
    )
    return d <= r2


@_jit
def reachable_segments(poses: Any, ends: Any, mean: Any, low: Any, zmax: Any, reach: float) -> Any:
    """Indices of the segments some sample mean + low z (|z_k| <= zmax_k) can reach, nearest
    to the mean's path first. Exact: over a segment a sample's position relative to the CoM
    moves on a line inside the box spanned by the sample cloud's boxes at its two ends (the
    half-width sum_k |low[i, k] + t low[i + 2, k]| zmax_k at time t), so a segment whose box
    is farther than ``reach`` (+ 1 um for rounding) from the CoM fails every sample's broad
    phase in :func:`swept_hits`."""
    n_seg = ends.shape[0] - 1
    lim = (reach + 1e-6) ** 2
    keep = np.empty(n_seg, dtype=np.int64)
    key = np.empty(n_seg)
    m = 0
    for e in range(n_seg):
        lo_x = lo_y = math.inf
        hi_x = hi_y = -math.inf
        ax = ay = bx = by = 0.0  # the mean's position relative to the CoM at the two ends
        for end in range(2):
            g = ends[e + end]
            t = poses[g, 0]
            cx = mean[0] + mean[2] * t - poses[g, 1]
            cy = mean[1] + mean[3] * t - poses[g, 2]
            hx = hy = 0.0
            for k in range(4):
                hx += abs(low[0, k] + t * low[2, k]) * zmax[k]
                hy += abs(low[1, k] + t * low[3, k]) * zmax[k]
            lo_x, hi_x = min(lo_x, cx - hx), max(hi_x, cx + hx)
            lo_y, hi_y = min(lo_y, cy - hy), max(hi_y, cy + hy)
            if end == 0:
                ax, ay = cx, cy
            else:
                bx, by = cx, cy
        dx = max(lo_x, 0.0, -hi_x)
        dy = max(lo_y, 0.0, -hi_y)
        if dx * dx + dy * dy <= lim:
            keep[m] = e
            key[m] = _point_segment2(0.0, 0.0, ax, ay, bx, by)
            m += 1
    order = np.argsort(key[:m], kind="mergesort")
    return keep[:m][order]


@_jit
def _cholesky4(cov: Any) -> Any:
    """Lower Cholesky factor of a 4x4 covariance (pivots floored at 1e-12)."""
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
    return low


@_jit
def pruned_hits(
    poses: Any,
    ends: Any,
    samples: Any,
    active: Any,
    front: float,
    rear: float,
    half_w: float,
    r: float,
) -> Any:
    """:func:`swept_hits` over the ``active`` segments only (:func:`reachable_segments`),
    in their order: the same hits when the others are unreachable (a hit is a hit in any
    order)."""
    s_n = samples.shape[0]
    out = np.zeros(s_n, dtype=np.bool_)
    reach = math.hypot(max(front, rear), half_w) + r
    reach2, r2 = reach * reach, r * r
    seg = _segments(poses, ends, active)
    for j in range(s_n):
        x0, y0, vx, vy = samples[j, 0], samples[j, 1], samples[j, 2], samples[j, 3]
        for q in range(active.shape[0]):
            if _segment_hit(seg, q, x0, y0, vx, vy, front, rear, half_w, reach2, r2):
                out[j] = True
                break
    return out


@_jit
def _draws(mean: Any, cov: Any, z: Any) -> Any:
    """Samples (S, 4) of N(mean, cov) from standard normals ``z`` (S, 4): Cholesky of the 4x4
    covariance (pivots floored at 1e-12: semi-definite is fine), then mean + L z."""
    return _draws_from(mean, _cholesky4(cov), z)


@_jit
def _draws_from(mean: Any, low: Any, z: Any) -> Any:
    """Samples (S, 4) mean + ``low`` z of standard normals ``z`` (S, 4), ``low`` a lower
    Cholesky factor (:func:`_cholesky4`)."""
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
    zmax = _ZMAX_FIXED if z is Z_FIXED else np.abs(z).max(axis=0)
    return np.asarray(
        _probabilities(
            poses,
            ends,
            np.ascontiguousarray(means),
            np.ascontiguousarray(covs),
            z,
            zmax,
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
    zmax: Any,
    front: float,
    rear: float,
    half_w: float,
    r_p: float,
    ego_var: float,
) -> Any:
    out = np.zeros(means.shape[0])
    reach = math.hypot(max(front, rear), half_w) + r_p
    for i in range(means.shape[0]):
        cov = covs[i].copy()
        cov[0, 0] += ego_var
        cov[1, 1] += ego_var
        low = _cholesky4(cov)  # once: the cloud's bound and its draws
        active = reachable_segments(poses, ends, means[i], low, zmax, reach)
        if active.shape[0] == 0:
            continue
        samples = _draws_from(means[i], low, z)
        hits = pruned_hits(poses, ends, samples, active, front, rear, half_w, r_p)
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
