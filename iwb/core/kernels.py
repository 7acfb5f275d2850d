"""Compiled kernels for the per-step hot path, with the same arithmetic as the numpy
path in ``information.py``, ``kinematics.py``, ``geometry.py`` and ``modules.py``.

Each kernel does one module's whole work for all pedestrians in one call, with early exits
that numpy cannot express: the Information kernel stops at the first grid time whose polygon
holds the pedestrian; the Warning/Braking kernel builds the car's poses once (on the arc, or
along the planned path: route_warn_brake) and checks only the Information candidates. The
operations are the numpy path's, in the same order and without fast-math, so the decisions
are identical (tests compare both paths on random and closed-loop states). Compiled with
numba when it is installed (``cache=True``: once per machine); without numba the same
functions run as plain Python (slow, but correct).

The tolerances and constants both paths use are defined here, once, and the numpy modules
import them: numba freezes module-level globals into the compiled code as constants, and its
on-disk cache is keyed on this file, so a constant defined in another module could change
without the cached kernels noticing. The one function they compile from another module,
:func:`iwb.core.geometry.rect_signed_distance` (the signed distance to the car's rectangle, the
numpy path's own), is pinned by :data:`RECT_SIGNED_DISTANCE_SHA256`, the hash of its source: a
test fails until the hash here is updated, and that edit of this file renews the cache.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np
import numpy.typing as npt

from iwb.core import geometry

FloatArray = npt.NDArray[np.floating[Any]]

# -- constants shared with the numpy path -------------------------------------------------------
STOP_EPS_S = 1e-12
"""Tolerance [s] on the predicted stop time: the first grid time k >= t_stop - STOP_EPS_S is
the last one checked (modules._checked_length, predict_poses)."""
TURN_BACK_RAD = math.pi
"""Largest arc angle theta = s / R kept: poses beyond it would turn back and are discarded
(kinematics.poses_on_arc, predict_poses; the thesis polygon's samples, information.py)."""
PED_X, PED_Y, PED_PHI, PED_V = 0, 1, 2, 3
"""Columns of a pedestrian state array (N, 4), as iwb.core.state's PED_* (state imports this
module, so the kernels cannot import them from there; tests/test_kernels.py checks they agree)."""

F = TypeVar("F", bound=Callable[..., Any])

try:
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - numba is a dependency; this keeps iwb importable
    HAVE_NUMBA = False


def _jit(fn: F) -> F:
    if HAVE_NUMBA:
        return numba.njit(cache=True, nogil=True)(fn)  # type: ignore[return-value]
    return fn  # pragma: no cover


_rect_signed_distance = _jit(geometry.rect_signed_distance)
"""geometry.rect_signed_distance compiled for the kernels (the numpy path's function)."""
RECT_SIGNED_DISTANCE_SHA256 = "842451a9058a07f5ca88848e5e40de1dbb36d9962e4c3612d303c3937979ac2e"
"""sha256 of ``inspect.getsource(geometry.rect_signed_distance)`` (tests/test_kernels.py checks
it): a change there must edit this file, or the cached kernels would keep the old one."""


INFO_BLOCK = 16
"""Grid times per block of the Information kernel's exact block skip (info_first_hit)."""


@_jit
def _contained(proj: FloatArray, bound: FloatArray, k: int) -> bool:
    """Whether the projections ``proj`` (M,) are within ``bound[k]`` in every direction."""
    for j in range(proj.shape[0]):  # noqa: SIM110 - a loop numba compiles, NaN as the scan
        if proj[j] - bound[k, j] > 0.0:
            return False
    return True


@_jit
def info_first_hit(
    x: float,
    y: float,
    c: float,
    s: float,
    peds: FloatArray,
    dirs: FloatArray,
    union: FloatArray,
    bound: FloatArray,
    block_max: FloatArray,
    n_k: int,
    ts: float,
    out_on: Any,
    out_t: Any,
) -> None:
    """Sound Information for pedestrians ``peds`` (N, >= 2) [x, y, ...] around the car at
    (x, y) with heading cos/sin (c, s): ``out_on[i]`` is whether some grid time k < n_k has
    proj_j <= bound[k, j] for every direction j, ``out_t[i]`` the first such time k ts [s]
    (inf if none). Broad phase first: proj <= union. As information.to_ego_frame +
    evaluate. The times are scanned in blocks of :data:`INFO_BLOCK`: a block whose
    ``block_max`` (the largest bound of each direction over the block) is exceeded in some
    direction holds no time where the pedestrian is inside (rounding is monotone, so
    proj - bound[k] >= proj - block_max > 0 there), and is skipped whole: the same first k
    as the scan of every time."""
    m = dirs.shape[0]
    proj = np.empty(m)
    for i in range(peds.shape[0]):
        out_on[i] = False
        out_t[i] = math.inf
        rel_x = peds[i, PED_X] - x
        rel_y = peds[i, PED_Y] - y
        qx = rel_x * c + rel_y * s
        qy = rel_y * c - rel_x * s
        inside = True
        for j in range(m):
            p = qx * dirs[j, 0] + qy * dirs[j, 1]
            proj[j] = p
            if not p <= union[j]:
                inside = False
                break
        if not inside:
            continue
        for b in range(0, (n_k + INFO_BLOCK - 1) // INFO_BLOCK):
            if not _contained(proj, block_max, b):
                continue
            found = False
            for k in range(b * INFO_BLOCK, min(n_k, (b + 1) * INFO_BLOCK)):
                if _contained(proj, bound, k):
                    out_on[i] = True
                    out_t[i] = k * ts
                    found = True
                    break
            if found:
                break


@_jit
def _arc(v: float, a: float, k: float) -> float:
    t_stop = -v / a if a < 0 else math.inf
    kk = min(k, t_stop)
    return v * kk + 0.5 * a * kk * kk


@_jit
def _travel(
    v: float,
    ax: float,
    braking: bool,
    a_brake: float,
    t_d: float,
    ts: float,
    n_k: int,
    out: Any,
) -> int:
    """The grid times k_i = i ts into ``out[i, 0]`` and the car's arc length s(k_i) [m] into
    ``out[i, 1]`` (Warning: keep v, ax; Braking: keep ax for t_d, then a_brake until the stop);
    returns how many are checked: up to and including the first grid time at or after the
    stop (i < n_k). As kinematics.arc_length(_braking) and modules._checked_length
    (docs/model.md sections 5, 8.1)."""
    # Stop of the current-ax motion; with braking, the state at the end of the delay t_d.
    t_stop_d = -v / ax if ax < 0 else math.inf
    kd = min(t_d, t_stop_d)
    s_d = v * kd + 0.5 * ax * kd * kd
    v_d = v + ax * t_d
    stopped_in_delay = t_stop_d <= t_d
    if not braking or stopped_in_delay:
        t_stop = t_stop_d
    else:
        t_stop = t_d + (-v_d / a_brake if a_brake < 0 else math.inf)
    n = n_k
    if math.isfinite(t_stop):
        thr = t_stop - STOP_EPS_S
        first = n_k
        for i in range(n_k):
            if i * ts >= thr:
                first = i
                break
        n = min(n_k, first + 1)
    for i in range(n):
        k = i * ts
        if not braking or stopped_in_delay:
            kk = min(k, t_stop_d)
            s = v * kk + 0.5 * ax * kk * kk
        elif k <= t_d:
            kk = min(min(k, t_d), t_stop_d)
            s = v * kk + 0.5 * ax * kk * kk
        else:
            s = s_d + _arc(v_d, a_brake, max(k - t_d, 0.0))
        out[i, 0] = k
        out[i, 1] = s
    return n


@_jit
def predict_poses(
    x: float,
    y: float,
    psi: float,
    v: float,
    ax: float,
    braking: bool,
    a_brake: float,
    t_d: float,
    radius: float,
    turn_sign: float,
    ts: float,
    n_k: int,
    out: Any,
) -> int:
    """Car CoM poses on the grid k_i = i ts (i < n_k) into ``out`` (n_k, 6) =
    [k, x, y, psi, cos psi, sin psi]
    (Warning: keep v, ax; Braking: keep ax for t_d, then a_brake until the stop) and return how
    many are checked: up to and including the first grid time at or after the stop, and before
    the first pose that turns back (theta > pi). As kinematics.arc_length(_braking),
    poses_on_arc and modules._checked_length."""
    n = _travel(v, ax, braking, a_brake, t_d, ts, n_k, out)
    c = math.cos(psi)
    sn = math.sin(psi)
    for i in range(n):
        s = out[i, 1]
        if math.isinf(radius):
            out[i, 1] = x + s * c
            out[i, 2] = y + s * sn
            out[i, 3] = psi
            out[i, 4] = c
            out[i, 5] = sn
        else:
            theta = s / radius
            if not theta <= TURN_BACK_RAD:
                return i
            fwd = radius * math.sin(theta)
            half = math.sin(0.5 * theta)
            lat = turn_sign * radius * 2.0 * (half * half)
            out[i, 1] = x + fwd * c - lat * sn
            out[i, 2] = y + fwd * sn + lat * c
            out[i, 3] = psi + turn_sign * theta
            out[i, 4] = math.cos(out[i, 3])
            out[i, 5] = math.sin(out[i, 3])
    return n


@_jit
def _segment(path_s: FloatArray, s: float, i: int) -> int:
    """``np.searchsorted(path_s[1:-1], s, side="right")`` (path.py's segment of s: the last
    vertex at or before s, clamped to the first / last segment), walked from segment ``i``
    (the grid's arc lengths are nearly monotone, so a step or two)."""
    last: int = path_s.shape[0] - 2
    if s != s:  # NaN sorts last, as numpy's searchsorted
        return last
    while i < last and path_s[i + 1] <= s:
        i += 1
    while i > 0 and not path_s[i] <= s:
        i -= 1
    return i


@_jit
def _point(xy: FloatArray, path_s: FloatArray, s: float, i: int) -> tuple[float, float]:
    """The point at arc length s on segment i, linear (path._points' arithmetic)."""
    s_a, x_a, y_a = path_s[i], xy[i, 0], xy[i, 1]
    f = (s - s_a) / (path_s[i + 1] - s_a)
    return x_a + f * (xy[i + 1, 0] - x_a), y_a + f * (xy[i + 1, 1] - y_a)


@_jit
def place_on_path(xy: FloatArray, path_s: FloatArray, window: float, n: int, out: Any) -> None:
    """The poses at the arc lengths ``out[i, 1]`` (i < n) along the polyline ``xy`` (M, 2) with
    cumulative lengths ``path_s`` (M,) into ``out[i, 1:6]`` = [x, y, psi, cos psi, sin psi],
    as path.poses_along (docs/model.md section 8.3): linear between vertices, straight beyond
    both ends; psi = atan2 of the segment holding s, or with ``window`` w > 0 of the chord from
    s - w/2 to s + w/2. With w = 0 the heading of a segment is computed once (the same
    values: a function of the segment alone)."""
    i = ia = ib = 0
    seg = -1
    psi = c = sn = 0.0
    for r in range(n):
        s = out[r, 1]
        i = _segment(path_s, s, i)
        x, y = _point(xy, path_s, s, i)
        if window > 0.0:
            s_a = s - 0.5 * window
            s_b = s + 0.5 * window
            ia = _segment(path_s, s_a, ia)
            ib = _segment(path_s, s_b, ib)
            xa, ya = _point(xy, path_s, s_a, ia)
            xb, yb = _point(xy, path_s, s_b, ib)
            psi = math.atan2(yb - ya, xb - xa)
            c = math.cos(psi)
            sn = math.sin(psi)
        elif i != seg:
            seg = i
            psi = math.atan2(xy[i + 1, 1] - xy[i, 1], xy[i + 1, 0] - xy[i, 0])
            c = math.cos(psi)
            sn = math.sin(psi)
        out[r, 1] = x
        out[r, 2] = y
        out[r, 3] = psi
        out[r, 4] = c
        out[r, 5] = sn


@_jit
def predict_path_poses(
    v: float,
    ax: float,
    braking: bool,
    a_brake: float,
    t_d: float,
    ts: float,
    n_k: int,
    path: tuple[FloatArray, FloatArray, float],
    out: Any,
) -> int:
    """predict_poses along a planned path (``path`` = vertices (M, 2), their cumulative arc
    lengths (M,), heading window [m]; a PathAhead's xy, s, heading_window_m) instead of the
    arc: the same arc lengths s(k), the poses of :func:`place_on_path`, and no turn-back cut
    (a path may turn further than pi). As modules.predict_warning / predict_braking with a
    path (docs/model.md section 8.3)."""
    n = _travel(v, ax, braking, a_brake, t_d, ts, n_k, out)
    place_on_path(path[0], path[1], path[2], n, out)
    return n


@_jit
def check_candidates(
    poses: FloatArray,
    n: int,
    peds: FloatArray,
    cand: Any,
    front: float,
    rear: float,
    half_w: float,
    r_p: float,
    margin: float,
    out_hit: Any,
    out_t_hit: Any,
    out_min: Any,
    out_t_min: Any,
) -> None:
    """For pedestrians ``peds[cand]`` walking straight at constant speed: whether distcarped
    drops below ``margin`` at a checked grid time, the first such time, and the minimum
    distance with its time (as modules.check and geometry.distcarped). A fifth column of
    ``peds``, when present, is each pedestrian's extra disc radius [m] (the robust IWB's
    uncertainty inflation), added to ``r_p``."""
    half_len = 0.5 * (front + rear)
    centre = 0.5 * (front - rear)
    extra = peds.shape[1] > 4
    for ci in range(cand.shape[0]):
        p = cand[ci]
        r_extra = peds[p, 4] if extra else 0.0
        vx = peds[p, PED_V] * math.cos(peds[p, PED_PHI])
        vy = peds[p, PED_V] * math.sin(peds[p, PED_PHI])
        best = math.inf
        t_best = 0.0
        t_hit = math.inf
        hit = False
        for i in range(n):
            k = poses[i, 0]
            px = peds[p, PED_X] + vx * k
            py = peds[p, PED_Y] + vy * k
            c = poses[i, 4]
            s = poses[i, 5]
            dx = px - poses[i, 1]
            dy = py - poses[i, 2]
            d = _rect_signed_distance(dx * c + dy * s - centre, dy * c - dx * s, half_len, half_w)
            d -= r_p
            if extra:
                d -= r_extra  # as modules.check: (distcarped - r_p) - extra
            if d < best:
                best = d
                t_best = k
            if not hit and d < margin:
                hit = True
                t_hit = k
        out_hit[ci] = hit
        out_t_hit[ci] = t_hit
        out_min[ci] = best
        out_t_min[ci] = t_best


SKIP_SLACK_M = 1e-6
"""Slack [m] of the exact bound-and-skip (:func:`check_bounded`): a pose is skipped only when
its lower bound exceeds what the check needs by more than this, far above the rounding of
coordinates of some 10^4 m (~1e-12 m), so a skipped pose's computed distance can never be
one the check would have used."""


@_jit
def _centres(poses: FloatArray, n: int, centre: float, out: Any) -> float:
    """Rectangle centres (n, 2) of the car at ``poses`` (the CoM ``centre`` [m] ahead along the
    heading) into ``out``; returns the largest displacement [m] of the centre between two
    consecutive poses (0 for fewer than two)."""
    step = 0.0
    for i in range(n):
        out[i, 0] = poses[i, 1] + centre * poses[i, 4]
        out[i, 1] = poses[i, 2] + centre * poses[i, 5]
        if i > 0:
            d = math.hypot(out[i, 0] - out[i - 1, 0], out[i, 1] - out[i - 1, 1])
            if d > step:
                step = d
    return step


BOUND_BLOCK = 16
"""Poses per block of the candidates' first, coarse lower bound (:func:`check_bounded`)."""


@_jit
def _coarse_bounds(
    poses: FloatArray,
    n: int,
    peds: FloatArray,
    cand: Any,
    centres: FloatArray,
    reach: tuple[float, float, float],
) -> Any:
    """Per candidate, a lower bound of its distance over all ``n`` poses: at every
    :data:`BOUND_BLOCK`-th pose the distance to the rectangle's centre minus ``reach`` =
    (circumradius + r_p, the centre's largest step between poses, ts), less what the
    candidate and the car can close in the rest of the block, less the extra radius."""
    circ_rp, centre_step, ts = reach
    extra = peds.shape[1] > 4
    out = np.empty(cand.shape[0])
    for ci in range(cand.shape[0]):
        p = cand[ci]
        vp = peds[p, PED_V]
        vx = vp * math.cos(peds[p, PED_PHI])
        vy = vp * math.sin(peds[p, PED_PHI])
        drift = (BOUND_BLOCK - 1) * (centre_step + abs(vp) * ts)
        low = math.inf
        for i in range(0, n, BOUND_BLOCK):
            k = poses[i, 0]
            px = peds[p, PED_X] + vx * k
            py = peds[p, PED_Y] + vy * k
            low = min(low, math.hypot(px - centres[i, 0], py - centres[i, 1]) - circ_rp - drift)
        out[ci] = low - (peds[p, 4] if extra else 0.0)
    return out


@_jit
def _scan(
    poses: FloatArray,
    n: int,
    ped: FloatArray,
    body: tuple[float, float, float, float, float],
    centres: FloatArray,
    skip_to: tuple[float, float, bool],
) -> tuple[bool, float, float, int]:
    """One candidate ``ped`` (x, y, phi, vp[, extra]) against the poses: (hit, minimum
    distance, its time, distances evaluated), skipping the poses the bound covers while
    ``skip_to`` = (smallest minimum of the others so far, centre step, skip) allows it
    (check_bounded)."""
    front, rear, half_w, r_p, margin = body
    g_best, centre_step, skip = skip_to
    half_len = 0.5 * (front + rear)
    centre = 0.5 * (front - rear)
    circ = math.hypot(half_len, half_w)
    extra = ped.shape[0] > 4
    r_extra = ped[4] if extra else 0.0
    vx = ped[PED_V] * math.cos(ped[PED_PHI])
    vy = ped[PED_V] * math.sin(ped[PED_PHI])
    ts = poses[1, 0] - poses[0, 0] if n > 1 else 0.0
    rate = centre_step + abs(ped[PED_V]) * ts
    best, t_best, hit, evaluated, i = math.inf, 0.0, False, 0, 0
    while i < n:
        k = poses[i, 0]
        px = ped[PED_X] + vx * k
        py = ped[PED_Y] + vy * k
        if skip:
            need = max(margin, min(best, g_best))
            lower = math.hypot(px - centres[i, 0], py - centres[i, 1]) - circ - r_p
            gap = lower - r_extra - need - SKIP_SLACK_M
            if gap > 0.0:
                if rate <= 0.0:
                    break
                i += int(gap / rate) + 1
                continue
        c = poses[i, 4]
        s = poses[i, 5]
        dx = px - poses[i, 1]
        dy = py - poses[i, 2]
        d = _rect_signed_distance(dx * c + dy * s - centre, dy * c - dx * s, half_len, half_w)
        d -= r_p
        if extra:
            d -= r_extra  # as modules.check: (distcarped - r_p) - extra
        if d < best:
            best = d
            t_best = k
        if not hit and d < margin:
            hit = True
        evaluated += 1
        i += 1
    return hit, best, t_best, evaluated


@_jit
def check_bounded(
    poses: FloatArray,
    n: int,
    peds: FloatArray,
    cand: Any,
    body: tuple[float, float, float, float, float],
    centres: FloatArray,
    centre_step: float,
    skip: bool,
    out_hit: Any,
    out_min: Any,
    out_t_min: Any,
) -> tuple[float, int, int]:
    """check_candidates' distances for ``peds[cand]`` (``body`` = front, rear, half_w, r_p,
    margin), with an exact bound-and-skip when ``skip``.

    The bound: at a pose, the pedestrian's distance to the rectangle's centre minus the
    rectangle's circumradius, r_p and the extra radius is below the distance the check
    computes, and from one pose to the next it falls by at most ``centre_step`` + vp ts. So a
    pose whose bound exceeds what the check still needs, T = max(margin, min(the candidate's
    minimum so far, the smallest minimum found so far)), is skipped with every next pose the
    bound still covers; a candidate whose coarse bound over all poses (:func:`_coarse_bounds`)
    exceeds T is skipped whole; and candidates are taken in the order of that coarse bound (a
    ranking only: ties in the minimum go to the earlier candidate, as in the full scan). Sets,
    per candidate, ``out_hit`` (exact) and ``out_min`` / ``out_t_min`` (exact for the
    candidate that holds the smallest minimum; for the others a value not below it); returns
    the smallest minimum and the first candidate with it, exactly as the full scan (``skip``
    False, every pose of every candidate in order) finds them, and how many distances were
    evaluated."""
    m = cand.shape[0]
    coarse = np.full(m, -math.inf)
    order = np.arange(m)
    if skip and n > 0:
        front, rear, half_w, r_p, _ = body
        circ_rp = math.hypot(0.5 * (front + rear), half_w) + r_p
        ts = poses[1, 0] - poses[0, 0] if n > 1 else 0.0
        coarse = _coarse_bounds(poses, n, peds, cand, centres, (circ_rp, centre_step, ts))
        order = np.argsort(coarse, kind="mergesort")
    g_best, j_best, evaluated = math.inf, -1, 0
    for oi in range(m):
        ci = order[oi]
        out_hit[ci] = False
        out_min[ci] = math.inf
        out_t_min[ci] = 0.0
        if skip and coarse[ci] - SKIP_SLACK_M > max(body[4], g_best):
            continue
        hit, best, t_best, count = _scan(
            poses, n, peds[cand[ci]], body, centres, (g_best, centre_step, skip)
        )
        evaluated += count
        out_hit[ci], out_min[ci], out_t_min[ci] = hit, best, t_best
        if best < g_best or (best == g_best and j_best >= 0 and ci < j_best):
            g_best = best
            j_best = ci
    return g_best, j_best, evaluated


@_jit
def _predict_and_check(
    car: tuple[float, float, float, float, float],
    braking: bool,
    a_brake: float,
    t_d: float,
    grid: tuple[float, float, float, int],
    path: tuple[FloatArray, FloatArray, float],
    peds: FloatArray,
    cand: Any,
    body: tuple[float, float, float, float, float],
    poses: Any,
    skip: bool,
) -> tuple[Any, Any, Any, int]:
    """One module's prediction and check (Warning: ``braking`` False; Braking: True) of the
    candidates ``cand``: predict_poses of ``car`` (x, y, psi, v, ax) on ``grid`` (radius,
    turn_sign, ts, n_k) into ``poses`` (or, when ``path`` has vertices, predict_path_poses
    along it), then check_bounded against ``body`` (front, rear, half_w, r_p, margin).
    Returns per candidate: hit, minimum distance and its time (see check_bounded), and the
    first candidate with the smallest minimum (-1 for none)."""
    c = cand.shape[0]
    hit = np.empty(c, dtype=np.bool_)
    dmin = np.empty(c)
    tmin = np.empty(c)
    x, y, psi, v, ax = car
    radius, turn_sign, ts, n_k = grid
    if path[0].shape[0] >= 2:
        n = predict_path_poses(v, ax, braking, a_brake, t_d, ts, n_k, path, poses)
    else:
        n = predict_poses(
            x, y, psi, v, ax, braking, a_brake, t_d, radius, turn_sign, ts, n_k, poses
        )
    centres = np.empty((max(n, 1), 2))
    step = _centres(poses, n, 0.5 * (body[0] - body[1]), centres)
    _, j, _ = check_bounded(poses, n, peds, cand, body, centres, step, skip, hit, dmin, tmin)
    return hit, dmin, tmin, j


@_jit
def _warn_then_brake(
    car: tuple[float, float, float, float, float],
    a_exp: float,
    t_d: float,
    grid: tuple[float, float, float, int],
    path: tuple[FloatArray, FloatArray, float],
    peds: FloatArray,
    cand: Any,
    body: tuple[float, float, float, float, float],
    poses: Any,
    flags: tuple[Any, Any],
    skip: bool,
) -> tuple[float, float, float, int]:
    """warn_brake's work on the arc, or along ``path`` when it has vertices (route_warn_brake);
    ``flags`` = (warn_on, brake_on)."""
    warn_on, brake_on = flags
    c = cand.shape[0]
    hit, dmin, tmin, j = _predict_and_check(
        car, False, a_exp, 0.0, grid, path, peds, cand, body, poses, skip
    )
    if j < 0:  # no pose checked (or every minimum NaN): as the full scan's first candidate
        j = 0
    min_d = dmin[j]
    t_min = tmin[j]
    n_warn = 0
    for i in range(c):
        warn_on[cand[i]] = hit[i]
        if hit[i]:
            n_warn += 1
    if n_warn == 0:
        return min_d, t_min, math.inf, -1
    cand2 = np.empty(n_warn, dtype=np.int64)
    w = 0
    for i in range(c):
        if hit[i]:
            cand2[w] = cand[i]
            w += 1
    hit2, dmin2, _, j2 = _predict_and_check(
        car, True, a_exp, t_d, grid, path, peds, cand2, body, poses, skip
    )
    for i in range(n_warn):
        brake_on[cand2[i]] = hit2[i]
    brake_min = dmin2[j2] if j2 >= 0 else math.inf
    # The smallest Braking minimum is a hit's whenever one hits (hits are below the margin,
    # the others never): the trigger is the first candidate with it.
    trigger = cand2[j2] if j2 >= 0 and hit2[j2] else -1
    return min_d, t_min, brake_min, trigger


@_jit
def warn_brake(
    x: float,
    y: float,
    psi: float,
    v: float,
    ax: float,
    a_exp: float,
    t_d: float,
    radius: float,
    turn_sign: float,
    ts: float,
    n_k: int,
    peds: FloatArray,
    cand: Any,
    front: float,
    rear: float,
    half_w: float,
    r_p: float,
    margin: float,
    poses: Any,
    warn_on: Any,
    brake_on: Any,
    skip: bool,
) -> tuple[float, float, float, int]:
    """Warning on the Information candidates ``cand``, then Braking on those that warn
    (IWBController.step's module sequence). Sets ``warn_on``/``brake_on`` and returns the
    smallest Warning distance with its time, the smallest Braking distance (inf if none was
    checked) and the triggering pedestrian's index (-1 if none). ``skip``: the exact
    bound-and-skip of check_bounded (the same results, tests/test_kernels.py)."""
    no_path = (np.empty((0, 2)), np.empty(0), 0.0)
    return _warn_then_brake(
        (x, y, psi, v, ax), a_exp, t_d, (radius, turn_sign, ts, n_k), no_path, peds, cand,
        (front, rear, half_w, r_p, margin), poses, (warn_on, brake_on), skip,
    )  # fmt: skip


@_jit
def route_warn_brake(
    v: float,
    ax: float,
    a_exp: float,
    t_d: float,
    path_xy: FloatArray,
    path_s: FloatArray,
    heading_window: float,
    ts: float,
    n_k: int,
    peds: FloatArray,
    cand: Any,
    body: tuple[float, float, float, float, float],
    poses: Any,
    warn_on: Any,
    brake_on: Any,
    skip: bool,
) -> tuple[float, float, float, int]:
    """warn_brake with the route-aware prediction (``prediction = "route"``, docs/model.md
    section 8.3): the car's poses along the planned CoM path (a PathAhead's ``xy`` (M >= 2, 2),
    ``s`` (M,), ``heading_window_m``; :func:`predict_path_poses`) at the arc lengths of the
    Warning and Braking predictions (thesis 3.2.2-3.2.3), ``body`` = (front, rear, half_w,
    r_p, margin); the same candidate check and returns. The reference is the numpy path
    (modules.predict_warning / predict_braking with a path, modules.check): the same
    arithmetic, atan2 / cos / sin from libm instead of numpy (tests/test_route_kernel.py)."""
    if path_xy.shape[0] < 2 or path_s.shape[0] != path_xy.shape[0]:
        raise ValueError("route_warn_brake needs a path of at least two vertices")
    return _warn_then_brake(
        (0.0, 0.0, 0.0, v, ax), a_exp, t_d, (math.inf, 0.0, ts, n_k),
        (path_xy, path_s, heading_window), peds, cand, body, poses, (warn_on, brake_on), skip,
    )  # fmt: skip


@_jit
def nearest(
    x: float,
    y: float,
    c: float,
    s: float,
    xy: FloatArray,
    radius: FloatArray,
    front: float,
    rear: float,
    half_w: float,
) -> tuple[float, int]:
    """The smallest signed distance [m] between the car (CoM at (x, y), heading cos/sin
    (c, s), geometry front/rear/half_w) and the discs ``xy`` (N, 2) of ``radius`` (N,), and
    the first row with it (-1 for none), as geometry.distcarped(..., 0) - radius then argmin.
    A disc whose lower bound (distance to the rectangle's centre minus its circumradius and
    the radius) exceeds the smallest distance so far by :data:`SKIP_SLACK_M` is not measured."""
    half_len = 0.5 * (front + rear)
    centre = 0.5 * (front - rear)
    circ = math.hypot(half_len, half_w)
    cx = x + centre * c
    cy = y + centre * s
    best = math.inf
    j = -1
    for i in range(xy.shape[0]):
        r = radius[i]
        if math.hypot(xy[i, 0] - cx, xy[i, 1] - cy) - circ - r - SKIP_SLACK_M > best:
            continue
        dx = xy[i, 0] - x
        dy = xy[i, 1] - y
        d = _rect_signed_distance(dx * c + dy * s - centre, dy * c - dx * s, half_len, half_w)
        d = (d - 0.0) - r
        if d < best or j < 0:
            best = d
            j = i
    return best, j


@_jit
def track_walkers(
    t_s: float,
    xy: FloatArray,
    heading: FloatArray,
    speed: FloatArray,
    prev: Any,
    last: FloatArray,
    bound_args: tuple[float, float, float, float, float],
    out_phi: Any,
    out_vp: Any,
    out_known: Any,
) -> int:
    """The walker tracker's update of the pedestrians seen before (``prev[i]`` >= 0: their row
    in ``last`` (M, 5) = [t, x, y, phi, vp] of the previous update, seen earlier than
    ``t_s``), as perception.WalkerTracker.track's numpy path: the displacement speed since
    the last sighting; the heading of the displacement (kept below ``moved_eps`` m), or for a
    walker with a simulator speed (not NaN) the simulator's ``heading`` when the displacement
    speed is within the walker bound min(hypot(factor v, stripe) + tol, vp_max), else a
    position jump that keeps the last heading with the last speed capped to the bound.
    ``bound_args`` = (vp_max, moved_eps, factor, stripe, tol). Writes ``out_phi`` /
    ``out_vp`` for those rows (the others are left alone), ``out_known`` (whether a row is
    one of them) for every row, and returns the jumps."""
    vp_max, moved_eps, factor, stripe, tol = bound_args
    jumps = 0
    for i in range(xy.shape[0]):
        j = prev[i]
        if j < 0 or not t_s > last[j, 0]:
            out_known[i] = False
            continue
        out_known[i] = True
        dx = xy[i, 0] - last[j, 1]
        dy = xy[i, 1] - last[j, 2]
        dist = math.hypot(dx, dy)
        d_speed = dist / (t_s - last[j, 0])
        phi = math.atan2(dy, dx) if dist > moved_eps else last[j, 3]
        vp = d_speed
        v = speed[i]
        if v == v:  # a simulator-driven walker
            bound = min(math.hypot(factor * v, stripe) + tol, vp_max)
            if d_speed <= bound:
                phi = heading[i]
            else:
                phi = last[j, 3]
                vp = min(last[j, 4], bound)
                jumps += 1
        out_phi[i] = phi
        out_vp[i] = vp
    return jumps


@_jit
def first_bad_pedestrian(peds: FloatArray, vp_limit_mps: float) -> int:
    """Index of the first row with a non-finite value or a speed (column PED_V) outside
    [0, vp_limit_mps], or -1 (the fast path of state.check_pedestrians, whose slow path words
    the error)."""
    for i in range(peds.shape[0]):
        for j in range(peds.shape[1]):
            if not math.isfinite(peds[i, j]):
                return i
        v = peds[i, PED_V]
        if v < 0 or v > vp_limit_mps:
            return i
    return -1
