"""Information module: could a collision happen at all within t_f? (docs/model.md section 6;
thesis 3.2.1.)

Two constructions:

- :class:`SoundInformation` (default) over-approximates the reachable footprints of *every*
  admissible car trajectory: ax(t) in [ax_min, ax_max], no reversing, |curvature| <= 1/R_min and
  |v^2 curvature| <= ay_max, all changing freely over time. It works in the arc-length domain.
  At arc length sigma the speed is at least v_lo(sigma) = sqrt(max(0, v0^2 + 2 ax_min sigma)),
  so the curvature is at most K(sigma) = min(1/R_min, ay_max / v_lo^2) and the heading deviation
  at most Theta(sigma) = int_0^sigma K. The CoM position after arc length s therefore has
  support value, in a direction at angle beta from the heading, at most
  F(s, beta) = int_0^s g(sigma, beta) dsigma with g = max_{|d| <= Theta(sigma)} cos(d - beta).
  g is non-decreasing in sigma (the admissible heading set grows), so F is convex in s and its
  maximum over the arc-length interval [s_lo(k), s_hi(k)] reachable at time k is attained at an
  end; right-endpoint sums bound the integral from above. Adding the support of the footprint
  rotated by up to Theta(s_hi(k)) and the pedestrian disc vp_max k + r_p gives, for each grid
  time k, a polygon (intersection of half-planes) that contains every admissible contact.
  The region depends only on v0, so it is cached on speed bins [v_a, v_b] and built to be
  valid for every v0 in the bin (s_hi with v_b, s_lo and K with v_a).
- :class:`ThesisInformation` reproduces the thesis's polygon from constant-control arcs
  (front/right/back/left borders, ax_last = -v/k on the back border, R < R_min and theta > pi
  dropped) with a 20-gon for the pedestrian, tested with shapely. It is *not* sound
  (docs/model.md section 6.7, flaws 1-2) and is kept to compare against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import shapely

from iwb.core import kernels
from iwb.core.kernels import TURN_BACK_RAD
from iwb.core.kinematics import grid_points
from iwb.core.params import IWBConfig, VehicleProfile
from iwb.core.state import FloatArray


def to_ego_frame(x: float, y: float, psi: float, points_xy: FloatArray) -> FloatArray:
    """World points (N, 2) [m] relative to the CoM (x, y), rotated so the heading psi is +x."""
    c, s = math.cos(psi), math.sin(psi)
    rel_x = points_xy[:, 0] - x
    rel_y = points_xy[:, 1] - y
    return np.column_stack([rel_x * c + rel_y * s, rel_y * c - rel_x * s])


@dataclass(frozen=True, slots=True)
class InfoResult:
    """Per-pedestrian Information result: ``on`` (N,) bool and the first grid time where the
    regions overlap, ``t_on_s`` (N,), inf where off."""

    on: npt.NDArray[np.bool_]
    t_on_s: FloatArray


@dataclass(frozen=True, slots=True)
class _SoundRegion:
    """Cached half-plane bounds of one speed bin: ``bound[k, j]`` [m] already includes the
    pedestrian disc radius r_k; ``union[j]`` = max_k bound[k, j] for the broad phase;
    ``block_max[b, j]`` = max of bound[k, j] over the :data:`kernels.INFO_BLOCK` times of block
    b, for the kernel's exact skip of whole blocks (kernels.info_first_hit)."""

    n_k: int
    bound: FloatArray  # (n_k, M)
    union: FloatArray  # (M,)
    block_max: FloatArray  # (ceil(n_k / INFO_BLOCK), M)


_SHARED: dict[tuple[object, ...], _SoundRegion] = {}
"""Process-wide cache of built regions (pure function of its key; bounded)."""
_SHARED_MAX = 1024


class SoundInformation:
    """Sound Information region (docs/model.md sections 6.1-6.5), cached per speed bin."""

    def __init__(
        self, profile: VehicleProfile, config: IWBConfig, ds_m: float = 0.02, shared: bool = True
    ) -> None:
        self.profile = profile
        self.shared = shared
        self.config = config
        self.ds_m = ds_m
        m = config.sound_directions
        self.beta = np.linspace(-math.pi, math.pi, m, endpoint=False)
        self.dirs = np.column_stack([np.cos(self.beta), np.sin(self.beta)])  # (M, 2)
        g = profile.geometry
        corners = np.array(
            [
                [g.front_m, -g.half_width_m],
                [g.front_m, g.half_width_m],
                [-g.rear_m, g.half_width_m],
                [-g.rear_m, -g.half_width_m],
            ]
        )
        self._corner_norm = np.hypot(corners[:, 0], corners[:, 1])  # (4,)
        self._corner_angle = np.arctan2(corners[:, 1], corners[:, 0])  # (4,)
        self._cache: dict[int, _SoundRegion] = {}
        self._extent: dict[tuple[int, int, int], float] = {}
        """:meth:`extent_m` by (speed bin, grid points, the region's grid points)."""
        self.use_kernel = config.kernel_enabled

    # -- construction -----------------------------------------------------------------------
    def heading_bound(self, v_a_mps: float, sigma_m: FloatArray) -> FloatArray:
        """Theta(sigma) [rad]: bound on |heading change| after arc length sigma for any start
        speed >= v_a (closed form of int_0^sigma min(1/R_min, ay_max / v_lo^2))."""
        lim = self.profile.limits
        a = -lim.ax_min_mps2
        r_min = lim.r_min_m
        va2 = v_a_mps * v_a_mps
        vstar2 = lim.ay_max_mps2 * r_min
        sig_star = max(va2 - vstar2, 0.0) / (2.0 * a)
        early = np.minimum(sigma_m, sig_star)
        with np.errstate(divide="ignore"):
            theta_early = (
                lim.ay_max_mps2 / (2.0 * a) * np.log(va2 / (va2 - 2.0 * a * early))
                if sig_star > 0
                else np.zeros_like(sigma_m)
            )
        return np.asarray(theta_early + np.maximum(sigma_m - sig_star, 0.0) / r_min)

    def _build(self, v_a: float, v_b: float, n_k: int) -> _SoundRegion:
        lim = self.profile.limits
        cfg = self.config
        k = np.arange(n_k) * cfg.ts_s
        s_hi = v_b * k + 0.5 * lim.ax_max_mps2 * k * k
        t_stop = v_a / -lim.ax_min_mps2
        kk = np.minimum(k, t_stop)
        s_lo = v_a * kk + 0.5 * lim.ax_min_mps2 * kk * kk
        ds = self.ds_m
        n_sig = math.ceil(float(s_hi[-1]) / ds) + 2
        sigma = np.arange(n_sig + 1) * ds  # (S+1,)
        theta = np.minimum(self.heading_bound(v_a, sigma), math.pi)  # (S+1,)
        dev = np.abs(self.beta)[None, :] - theta[:, None]  # (S+1, M)
        g = np.where(dev <= 0.0, 1.0, np.cos(np.maximum(dev, 0.0)))
        # Right-endpoint sums: F[i] = sum_{m=1..i} g[m] ds >= int_0^{sigma_i} g (g rises).
        f = np.concatenate([np.zeros((1, g.shape[1])), np.cumsum(g[1:] * ds, axis=0)])

        def f_upper(s: FloatArray) -> FloatArray:
            i = np.minimum((s / ds).astype(np.int64), n_sig - 1)
            return np.asarray(f[i] + g[i + 1] * (s - sigma[i])[:, None])

        com = np.maximum(f_upper(s_lo), f_upper(s_hi))  # (K, M)
        theta_k = np.minimum(self.heading_bound(v_a, s_hi), math.pi)  # (K,)
        d = np.abs(
            np.angle(np.exp(1j * (self.beta[:, None] - self._corner_angle[None, :])))
        )  # (M, 4)
        dev_c = d[None, :, :] - theta_k[:, None, None]  # (K, M, 4)
        foot = (
            np.where(dev_c <= 0.0, 1.0, np.cos(np.maximum(dev_c, 0.0)))
            * self._corner_norm[None, None, :]
        ).max(axis=2)  # (K, M)
        r_k = cfg.vp_max_mps * k + cfg.r_p_m
        bound = com + foot + r_k[:, None]
        starts = np.arange(0, n_k, kernels.INFO_BLOCK)
        block_max = np.maximum.reduceat(bound, starts, axis=0)
        return _SoundRegion(n_k, bound, bound.max(axis=0), block_max)

    def region(self, v_mps: float, n_k: int) -> _SoundRegion:
        """The cached region of the speed bin holding ``v_mps``, at least ``n_k`` grid points.
        Regions depend only on (profile, config, bin), so they are shared by every
        SoundInformation of the process (``_SHARED``): a batch worker builds each bin once,
        not once per run (building one costs milliseconds; a braking run crosses ~50 bins)."""
        width = self.config.sound_speed_bin_mps
        b = int(v_mps // width)
        reg = self._cache.get(b)
        if reg is None or reg.n_k < n_k:
            key = (self.profile, self.config, self.ds_m, b)
            reg = _SHARED.get(key) if self.shared else None
            if reg is None or reg.n_k < n_k:
                reg = self._build(b * width, (b + 1) * width, int(n_k * 1.25) + 1)
                if self.shared:
                    if len(_SHARED) >= _SHARED_MAX:
                        _SHARED.pop(next(iter(_SHARED)))
                    _SHARED[key] = reg
            self._cache[b] = reg
        return reg

    def extent_m(self, v_mps: float, t_f_s: float) -> float:
        """A radius [m] around the CoM outside which Information is OFF for every pedestrian
        at speed v and foresight t_f: a point at distance r has some direction u_j within
        pi / M of its own, so it violates that half-plane once r cos(pi / M) > max_kj bound."""
        n_k = grid_points(t_f_s, self.config.ts_s)
        reg = self.region(v_mps, n_k)
        key = (int(v_mps // self.config.sound_speed_bin_mps), n_k, reg.n_k)
        top = self._extent.get(key)
        if top is None:
            if len(self._extent) > 4096:
                self._extent.clear()
            bound = max(float(reg.bound[:n_k].max()), 0.0)
            top = self._extent[key] = bound / math.cos(math.pi / self.config.sound_directions)
        return top

    # -- evaluation -------------------------------------------------------------------------
    def evaluate(
        self, x: float, y: float, psi: float, v_mps: float, peds_xy: FloatArray, t_f_s: float
    ) -> InfoResult:
        """Information for pedestrians at world positions ``peds_xy`` (N, 2) over k <= t_f."""
        n = peds_xy.shape[0]
        n_k = grid_points(t_f_s, self.config.ts_s)
        reg = self.region(v_mps, n_k)
        if self.use_kernel:
            on = np.empty(n, dtype=np.bool_)
            t_on = np.empty(n)
            c, s = math.cos(psi), math.sin(psi)
            args = (reg.union, reg.bound, reg.block_max, n_k, self.config.ts_s, on, t_on)
            kernels.info_first_hit(x, y, c, s, peds_xy, self.dirs, *args)
            return InfoResult(on, t_on)
        q = to_ego_frame(x, y, psi, peds_xy)
        # Elementwise, not q @ dirs.T: BLAS may fuse multiply-adds, the kernel does not.
        proj = q[:, 0:1] * self.dirs[:, 0] + q[:, 1:2] * self.dirs[:, 1]  # (N, M)
        on = np.zeros(n, dtype=np.bool_)
        t_on = np.full(n, math.inf)
        near = np.flatnonzero((proj <= reg.union[None, :]).all(axis=1))  # broad phase
        if near.size:
            excess = (proj[near, None, :] - reg.bound[None, :n_k, :]).max(axis=2)  # (n, K)
            hit = excess <= 0.0
            any_hit = hit.any(axis=1)
            on[near] = any_hit
            first = np.argmax(hit, axis=1)
            t_on[near[any_hit]] = first[any_hit] * self.config.ts_s
        return InfoResult(on, t_on)


class ThesisInformation:
    """The thesis's own Information polygons (thesis 3.2.1, Fig. 3.5); not sound.

    For every grid time k the car region is the polygon through four groups of border points
    (front: ax_max with ay swept +ay_max..-ay_max, offset front_m ahead; right: ay = -ay_max
    with ax swept ax_max..ax_last, offset half_width_m right; back: ax_last, ay swept back,
    offset rear_m behind; left: ay = +ay_max, ax_last..ax_max, offset half_width_m left), with
    corner points between groups. ax_last = max(ax_min, -v/k) is the thesis's "last ax that made
    the car not stop" (docs/model.md section 6.7, flaw 1). Samples with R < R_min or
    theta > pi are dropped. The
    pedestrian region is a 20-gon of radius vp_max k + r_p (``exact_disc=True``: the disc
    itself, tested with shapely.dwithin, which is faster and slightly larger). ``n_samples``
    per sweep is odd so that ay = 0 is one of them. Polygons depend only on v (cached per speed).
    """

    def __init__(
        self,
        profile: VehicleProfile,
        config: IWBConfig,
        n_samples: int = 11,
        exact_disc: bool = False,
    ) -> None:
        self.profile = profile
        self.config = config
        self.n_samples = n_samples | 1
        self.exact_disc = exact_disc
        ang = np.linspace(0.0, 2.0 * math.pi, 20, endpoint=False)
        self._gon = np.column_stack([np.cos(ang), np.sin(ang)])  # unit 20-gon, (20, 2)
        self._cache: dict[float, npt.NDArray[np.object_]] = {}

    def _border(
        self, v: float, k: FloatArray, ax: FloatArray, ay: FloatArray, dx: float, dy: float
    ) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
        """Ego-frame points (K, P, 2) for controls ax, ay of shape (K, P) at times k (K,),
        offset (dx, dy) in the predicted body frame, and the keep mask (K, P)."""
        r_min = self.profile.limits.r_min_m
        kk = k[:, None]
        s = v * kk + 0.5 * ax * kk * kk
        abs_ay = np.abs(ay)
        straight = abs_ay == 0
        radius = np.where(straight, 1.0, v * v / np.where(straight, 1.0, abs_ay))
        keep = straight | (radius >= r_min)
        radius = np.where(keep, radius, r_min)  # dropped samples: any finite value
        theta = np.where(straight, 0.0, s / radius)
        keep &= theta <= TURN_BACK_RAD
        sig = np.sign(ay)
        px = np.where(straight, s, radius * np.sin(theta))
        py = np.where(straight, 0.0, sig * radius * (1.0 - np.cos(theta)))
        yaw = sig * theta
        cy, sy = np.cos(yaw), np.sin(yaw)
        pts = np.stack([px + dx * cy - dy * sy, py + dx * sy + dy * cy], axis=-1)
        return pts, keep

    def polygons(self, v_mps: float, n_k: int) -> npt.NDArray[np.object_]:
        """Shapely car-region polygons in the ego frame for k = 0, ts, ..., (n_k - 1) ts."""
        cached = self._cache.get(v_mps)
        if cached is not None and cached.shape[0] >= n_k:
            return cached[:n_k]
        lim, g = self.profile.limits, self.profile.geometry
        n = self.n_samples
        k = np.arange(n_k) * self.config.ts_s
        with np.errstate(divide="ignore"):
            ax_last = np.where(
                k > 0, np.maximum(lim.ax_min_mps2, -v_mps / np.maximum(k, 1e-300)), lim.ax_min_mps2
            )
        u = np.linspace(0.0, 1.0, n)[None, :]
        ax_sweep = lim.ax_max_mps2 + (ax_last[:, None] - lim.ax_max_mps2) * u  # max -> last
        ay_sweep = np.broadcast_to(lim.ay_max_mps2 * (1.0 - 2.0 * u), (n_k, n))  # +max -> -max
        full = np.ones((n_k, n))
        one = np.ones((n_k, 1))
        f, r, w = g.front_m, g.rear_m, g.half_width_m
        axmx, aymx = lim.ax_max_mps2, lim.ay_max_mps2
        groups = [
            self._border(v_mps, k, axmx * full, ay_sweep, f, 0.0),  # front
            self._border(v_mps, k, axmx * one, -aymx * one, f, -w),
            self._border(v_mps, k, ax_sweep, -aymx * full, 0.0, -w),  # right
            self._border(v_mps, k, ax_last[:, None] * one, -aymx * one, -r, -w),
            self._border(v_mps, k, ax_last[:, None] * full, -ay_sweep, -r, 0.0),  # back
            self._border(v_mps, k, ax_last[:, None] * one, aymx * one, -r, w),
            self._border(v_mps, k, ax_sweep[:, ::-1], aymx * full, 0.0, w),  # left
            self._border(v_mps, k, axmx * one, aymx * one, f, w),
        ]
        pts = np.concatenate([p for p, _ in groups], axis=1)  # (K, P, 2)
        keep = np.concatenate([m for _, m in groups], axis=1)  # (K, P)
        counts = keep.sum(axis=1)
        good = counts >= 3
        polys = np.empty(n_k, dtype=object)
        rows, cols = np.nonzero(keep & good[:, None])
        if rows.size:
            _, ring_index = np.unique(rows, return_inverse=True)
            rings = shapely.linearrings(pts[rows, cols], indices=ring_index)
            polys[good] = shapely.make_valid(shapely.polygons(rings))
        # Fewer than 3 points (v = 0 keeps only the straight samples): their convex hull.
        for i in np.flatnonzero(~good):
            polys[i] = shapely.multipoints(pts[i][keep[i]]).convex_hull
        self._cache[v_mps] = polys
        if len(self._cache) > 256:
            self._cache.pop(next(iter(self._cache)))
        return np.asarray(polys)

    def evaluate(
        self, x: float, y: float, psi: float, v_mps: float, peds_xy: FloatArray, t_f_s: float
    ) -> InfoResult:
        """Thesis Information for pedestrians at ``peds_xy`` (N, 2) over k <= t_f."""
        cfg = self.config
        n_k = grid_points(t_f_s, cfg.ts_s)
        polys = self.polygons(v_mps, n_k)
        q = to_ego_frame(x, y, psi, peds_xy)
        rad = cfg.vp_max_mps * np.arange(n_k) * cfg.ts_s + cfg.r_p_m  # (K,)
        if self.exact_disc:
            hit = shapely.dwithin(polys[None, :], shapely.points(q)[:, None], rad[None, :])
        else:
            gons = q[:, None, None, :] + rad[None, :, None, None] * self._gon[None, None]
            hit = shapely.intersects(polys[None, :], shapely.polygons(gons))  # (N, K)
        on = hit.any(axis=1)
        t_on = np.where(on, np.argmax(hit, axis=1) * cfg.ts_s, math.inf)
        return InfoResult(on, t_on)
