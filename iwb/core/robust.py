"""The robust IWB (``iwb_robust``): IWB that stays safe when its knowledge is late, noisy and
incomplete (docs/sensing.md section 3; the thesis's outlook, chapter 5).

- **Information, sound under bounded uncertainty.** With the pedestrian's last measured
  position ``z`` (error at most ``e_p``) taken ``age`` seconds ago, its true position now lies
  within ``e_p + vp_max * age`` of ``z``; with the ego's position error at most ``e_x`` and yaw
  error at most ``eps``, a pedestrian at ``q`` in the perceived ego frame is at most
  ``delta = (e_p + vp_max age + e_x)(1 + eps) + eps |q|`` from where it truly is in the true
  ego frame. The sound region is an intersection of half-planes, so testing
  ``max_j (u_j . q - bound_kj) <= delta`` contains every admissible contact (proof in the
  docs). The speed bin is widened by the speed error and t_f is the largest over the speed
  interval. ``iwb.soundness`` checks it on delayed, noisy observations inside the bounds.
- **Warning and Braking** on the latency-compensated track (its CV prediction to now), the
  pedestrian disc inflated by ``warn_sigma`` standard deviations of the track's position
  covariance propagated to the time the car reaches it, plus the ego's position bound; the
  Braking prediction starts braking after the reaction time plus the actuation delay.
- **Graded risk zones** (thesis outlook): the Information regions built from intervals of
  1, 2 and 3 times the bounds around the current states; ``risk`` = how many of them hold the
  pedestrian (3: even the tightest interval can collide).

With perfect knowledge (no sensing, zero bounds) its decisions are IWB's.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from iwb.core import kernels
from iwb.core.controller import IWBController, latched_decision
from iwb.core.decision import Controller, Decision, Latch, RiskRow
from iwb.core.derived import Derived, derive
from iwb.core.information import SoundInformation, _SoundRegion
from iwb.core.kernels import _jit
from iwb.core.kinematics import grid_points
from iwb.core.params import Geometry, IWBConfig, VehicleProfile
from iwb.core.path import PathAhead
from iwb.core.perception import Percept
from iwb.core.risk import collision_probability
from iwb.core.sensing import SensingSpec
from iwb.core.state import EgoState, FloatArray, StateError, check_step_inputs

INFO_SIGMA = 3.5
"""Bounds from Gaussian errors: this many standard deviations (a 2-D error exceeds 3.5 sigma
per axis with probability exp(-3.5^2 / 2) = 0.2 %)."""
WARN_SIGMA = 0.5
"""Warning/Braking inflate the pedestrian disc by this many standard deviations of the track's
current position covariance (chosen on the robustness suite, docs/sensing.md section 2.2)."""
WARNING_LEVELS = (0.1, 0.3, 0.6)
"""Collision probabilities from which the graded warning is 1, 2 and 3."""
RISK_LEVELS = (1.0, 2.0, 3.0)
"""Interval widths (multiples of the bounds) of the graded risk zones."""


@dataclass(frozen=True, slots=True)
class UncertaintyBounds:
    """Bounds on what the system does not know exactly (all >= 0)."""

    ped_pos_m: float = 0.0
    """A pedestrian measurement's position error [m] at most."""
    ego_pos_m: float = 0.0
    """The ego's localisation error [m] at most."""
    ego_heading_rad: float = 0.0
    """Its yaw error [rad] at most."""
    ego_speed_mps: float = 0.0
    """Its speed error [m/s] at most."""
    actuation_delay_s: float = 0.0
    """Delay [s] from the brake decision to the start of the brake's ramp."""
    warn_sigma: float = WARN_SIGMA
    """Warning/Braking inflation in standard deviations of the track."""
    warn_horizon_s: float = 0.0
    """The track's covariance is propagated at most this long [s] for the inflation (0: the
    current covariance; propagating the velocity's over the time to reach the pedestrian made
    the disc metres wide at V2X's message gaps and braked for every kerb stop)."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(
                    f"UncertaintyBounds.{f.name} must be finite and >= 0, got {value!r}"
                )

    @classmethod
    def from_sensing(cls, spec: SensingSpec, n_sigma: float = INFO_SIGMA) -> UncertaintyBounds:
        """Bounds of ``n_sigma`` standard deviations of a sensing spec's Gaussian errors."""
        sig = [s.pos_sigma_m for s in (spec.onboard, spec.v2x) if s is not None]
        e = spec.ego
        return cls(
            ped_pos_m=n_sigma * max(sig, default=0.0),
            ego_pos_m=n_sigma * e.pos_sigma_m,
            ego_heading_rad=n_sigma * math.radians(e.heading_sigma_deg),
            ego_speed_mps=n_sigma * e.speed_sigma_mps,
            actuation_delay_s=e.actuation_delay_s,
        )


@_jit
def _need(
    qx: float,
    qy: float,
    dirs: Any,
    union: Any,
    bound: Any,
    n_k: int,
    cap: float,
    floor: float,
    proj: Any,
) -> float:
    """min over grid times k < n_k of max over directions j of (u_j . q - bound[k, j]) for
    the ego-frame point (qx, qy): exact where it lies in (``floor``, ``cap``], otherwise some
    value on the same side of that interval (the broad phase max_j (u_j . q - union_j) is a
    lower bound; early exits). ``proj``: scratch of len(dirs). The grid times run from the
    last: its region is the widest (the pedestrian has longest to walk), so a point inside
    is usually found at once (a min does not depend on the order)."""
    m = dirs.shape[0]
    lower = -math.inf
    for j in range(m):
        p = qx * dirs[j, 0] + qy * dirs[j, 1]
        proj[j] = p
        lower = max(lower, p - union[j])
    if lower > cap:
        return lower
    best = math.inf
    for k in range(n_k - 1, -1, -1):
        worst = -math.inf
        for j in range(m):
            e = proj[j] - bound[k, j]
            if e > worst:
                worst = e
                if worst >= best:
                    break
        if worst < best:
            best = worst
            if best <= floor:
                return best
    return best


@_jit
def info_need(
    x: float,
    y: float,
    c: float,
    s: float,
    xy: Any,
    dirs: Any,
    union: Any,
    bound: Any,
    n_k: int,
    cap: Any,
    out_need: Any,
    out_dist: Any,
) -> None:
    """For pedestrians at ``xy`` (N, 2) around the car at (x, y) with heading cos/sin (c, s):
    ``out_need[i]`` = min over grid times k < n_k of max over directions j of
    (u_j . q - bound[k, j]), exact where it is at most ``cap[i]`` and otherwise some value
    above ``cap[i]`` (early exits); ``out_dist[i]`` = |q|. As RobustInformation.need_m."""
    proj = np.empty(dirs.shape[0])
    for i in range(xy.shape[0]):
        rel_x = xy[i, 0] - x
        rel_y = xy[i, 1] - y
        qx = rel_x * c + rel_y * s
        qy = rel_y * c - rel_x * s
        out_dist[i] = math.hypot(qx, qy)
        out_need[i] = _need(qx, qy, dirs, union, bound, n_k, cap[i], -math.inf, proj)


@_jit
def robust_terms(
    x: float,
    y: float,
    c: float,
    s: float,
    z: Any,
    age: Any,
    peds: Any,
    cov: Any,
    has_cov: bool,
    v: float,
    t_f: float,
    vp_max: float,
    ped_pos: float,
    ego_pos: float,
    eps: float,
    warn_sigma: float,
    horizon: float,
    dirs: Any,
    union: Any,
    bound: Any,
    n_k: int,
    out: Any,
) -> int:
    """Per pedestrian, one pass (as RobustIWBController's numpy description in its docs):
    the Information test with the inflation delta = (e_p + vp_max age + e_x)(1 + eps) +
    eps |q| (``out[i, 0]`` = 1 if ON), the risk level 0-3 (``out[i, 1]``: how many of the
    zones base + w (delta - base), w = 1, 2, 3, hold the pedestrian; base = vp_max age
    (1 + eps) is the part that is not uncertainty) and the Warning/Braking disc inflation
    (``out[i, 2]``: e_x + eps |q| + warn_sigma sqrt(largest eigenvalue of the track's position
    covariance propagated to t = min(|q| / max(v, 1), t_f, horizon))). Returns the index of
    the first pedestrian with a non-finite measured position, age, covariance (if
    ``has_cov``) or inflation, -1 if none (the caller names it, :func:`check_tracks`)."""
    proj = np.empty(dirs.shape[0])
    bad = -1
    for i in range(z.shape[0]):
        if bad < 0:
            ok = math.isfinite(z[i, 0]) and math.isfinite(z[i, 1]) and math.isfinite(age[i])
            if has_cov:
                for a_ in range(4):
                    for b_ in range(4):
                        ok = ok and math.isfinite(cov[i, a_, b_])
            if not ok:
                bad = i
        rel_x = z[i, 0] - x
        rel_y = z[i, 1] - y
        qx = rel_x * c + rel_y * s
        qy = rel_y * c - rel_x * s
        dist = math.hypot(qx, qy)
        base = vp_max * age[i] * (1.0 + eps)
        delta = (ped_pos + vp_max * age[i] + ego_pos) * (1.0 + eps) + eps * dist
        spread = max(delta - base, 0.0)
        cap = base + RISK_LEVELS[-1] * spread + 1e-9
        need = _need(qx, qy, dirs, union, bound, n_k, cap, base + spread, proj)
        out[i, 0] = 1.0 if need <= delta else 0.0
        risk = 0.0
        for w in RISK_LEVELS:
            if need <= base + w * spread:
                risk += 1.0
        out[i, 1] = risk
        # Warning/Braking inflation at the track mean (peds[i, 0:2])
        px, py = peds[i, 0] - x, peds[i, 1] - y
        dm = math.hypot(px, py)
        infl = ego_pos + eps * dm
        if has_cov:
            t = min(dm / max(v, 1.0), t_f, horizon)
            a = cov[i, 0, 0] + 2.0 * t * cov[i, 0, 2] + t * t * cov[i, 2, 2]
            d = cov[i, 1, 1] + 2.0 * t * cov[i, 1, 3] + t * t * cov[i, 3, 3]
            b = cov[i, 0, 1] + t * (cov[i, 0, 3] + cov[i, 2, 1]) + t * t * cov[i, 2, 3]
            tr = a + d
            det = a * d - b * b
            lam = 0.5 * tr + math.sqrt(max(0.25 * tr * tr - det, 0.0))
            infl += warn_sigma * math.sqrt(max(lam, 0.0))
        out[i, 2] = infl
        if bad < 0 and not math.isfinite(infl):
            bad = i
    return bad


def check_tracks(percept: Percept, n: int) -> None:
    """Every track's covariance, age and last measured position finite. A NaN there would make
    the Information and Warning/Braking tests compare NaN, which is always false: the
    pedestrian would silently never be braked for. StateError naming it instead."""
    parts = (("covariance", percept.cov), ("age", percept.age_s), ("position", percept.meas_xy))
    for what, values in parts:
        if values is None:
            continue
        rows = np.asarray(values, dtype=np.float64).reshape(n, -1)
        bad = ~np.isfinite(rows).all(axis=1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            pid = percept.ped_ids[i] if i < len(percept.ped_ids) else i
            raise StateError(
                f"iwb_robust: pedestrian {pid!r} has a non-finite track {what} "
                f"{rows[i].tolist()} (refusing to decide without it)"
            )


class RobustInformation:
    """The sound Information region tested with a per-pedestrian inflation (module doc)."""

    def __init__(self, sound: SoundInformation) -> None:
        self.sound = sound
        self._cache: dict[tuple[int, int], _SoundRegion] = {}

    def region(self, v_lo: float, v_hi: float, n_k: int) -> _SoundRegion:
        """A region valid for every start speed in [v_lo, v_hi] (the bins it spans)."""
        w = self.sound.config.sound_speed_bin_mps
        a, b = int(max(v_lo, 0.0) // w), int(v_hi // w) + 1
        if b - a == 1:
            return self.sound.region(v_lo, n_k)
        reg = self._cache.get((a, b))
        if reg is None or reg.n_k < n_k:
            reg = self.sound._build(a * w, b * w, int(n_k * 1.25) + 1)
            if len(self._cache) > 256:
                self._cache.pop(next(iter(self._cache)))
            self._cache[(a, b)] = reg
        return reg

    def need_fast(
        self,
        x: float,
        y: float,
        psi: float,
        v_lo: float,
        v_hi: float,
        xy: FloatArray,
        t_f_s: float,
        cap: FloatArray,
    ) -> tuple[FloatArray, FloatArray]:
        """:meth:`need_m` with the compiled kernel, exact up to ``cap`` (N,) [m]."""
        n_k = grid_points(t_f_s, self.sound.config.ts_s)
        reg = self.region(v_lo, v_hi, n_k)
        n = xy.shape[0]
        need, dist = np.empty(n), np.empty(n)
        info_need(
            x,
            y,
            math.cos(psi),
            math.sin(psi),
            np.ascontiguousarray(xy),
            self.sound.dirs,
            reg.union,
            reg.bound,
            n_k,
            cap,
            need,
            dist,
        )
        return need, dist

    def need_m(
        self,
        x: float,
        y: float,
        psi: float,
        v_lo: float,
        v_hi: float,
        xy: FloatArray,
        t_f_s: float,
    ) -> tuple[FloatArray, FloatArray]:
        """Per pedestrian at ``xy`` (N, 2): the smallest inflation [m] at which Information
        turns ON (min over grid times of max over directions of u_j . q - bound_kj; <= 0: ON
        without inflation), the grid time [s] where that minimum is reached, and ``|q|``."""
        n_k = grid_points(t_f_s, self.sound.config.ts_s)
        reg = self.region(v_lo, v_hi, n_k)
        c, s = math.cos(psi), math.sin(psi)
        rx, ry = xy[:, 0] - x, xy[:, 1] - y
        qx, qy = rx * c + ry * s, ry * c - rx * s
        dirs = self.sound.dirs
        proj = qx[:, None] * dirs[:, 0] + qy[:, None] * dirs[:, 1]  # (N, M)
        excess = (proj[:, None, :] - reg.bound[None, :n_k, :]).max(axis=2)  # (N, K)
        return np.asarray(excess.min(axis=1)), np.asarray(np.hypot(qx, qy))


class RobustIWBController(Controller):
    """``iwb_robust``: IWB under bounded uncertainty (module docstring).

    ``decide(ego, percept)`` with the tracker's covariances, ages and last measured positions
    (``step(ego, peds, ped_ids)``: the truth, no age, no covariance). ``assume(spec)`` sets
    the bounds from a sensing spec (the plug-in does it at attach). After each step ``risk``
    (N,) holds each pedestrian's risk level 0-3 and ``inflation_m`` (N,) its Warning/Braking
    disc inflation (:meth:`risk_rows`)."""

    def __init__(
        self,
        profile: VehicleProfile | None = None,
        config: IWBConfig | None = None,
        bounds: UncertaintyBounds | None = None,
        *,
        probability: bool = True,
        brakes: bool = True,
    ) -> None:
        self.base = IWBController(profile, config)
        self.probability = probability
        """Compute each pedestrian's collision probability every step (:mod:`iwb.core.risk`)."""
        self.brakes = brakes
        """False: decide and compute everything but never brake (an observer, e.g. for the
        reliability diagram of the collision probability)."""
        self.p_collision: FloatArray = np.zeros(0)
        """Each pedestrian's collision probability at the last step (0 where Information is
        off: no admissible motion within the bounds reaches the car)."""
        self.warning_level = 0
        """The last step's graded warning: 0 none, 1 p >= 0.1, 2 p >= 0.3, 3 p >= 0.6."""
        self.p_history: list[float] = []
        """The largest collision probability of every step so far."""
        self._ppose: FloatArray = np.zeros((0, 6))
        self._no_cov: FloatArray = np.zeros((1, 4, 4))
        self.profile, self.config = self.base.profile, self.base.config
        sound = self.base.info_module
        if not isinstance(sound, SoundInformation):
            raise ValueError("iwb_robust needs the sound Information (information_mode 'sound')")
        self.info = RobustInformation(sound)
        self.bounds = UncertaintyBounds()
        self._age_max_s = 0.0
        self.assume_bounds(bounds if bounds is not None else UncertaintyBounds())
        self.risk: npt.NDArray[np.int64] = np.zeros(0, dtype=np.int64)
        self.inflation_m: FloatArray = np.zeros(0)
        self.latch = Latch(self.config.standstill_mps)
        self.reset()

    @property
    def latched(self) -> bool:
        """The automatic brake is latched on (:class:`iwb.core.decision.Latch`)."""
        return self.latch.on

    def risk_rows(self, t_s: float, ped_ids: Sequence[Hashable]) -> list[RiskRow]:
        """One row per pedestrian whose Information is on at the last step (time, id, collision
        probability, risk level, disc inflation m, graded warning level)."""
        p, risk, infl = self.p_collision, self.risk, self.inflation_m
        if p.shape[0] != len(ped_ids):
            return []
        return [
            (t_s, str(ped_ids[i]), float(p[i]), int(risk[i]), float(infl[i]), self.warning_level)
            for i in np.flatnonzero(risk > 0).tolist()
        ]

    def assume(self, spec: SensingSpec) -> None:
        """Take the bounds of a sensing spec (:meth:`UncertaintyBounds.from_sensing`); its
        tracker timeout plus the largest latency bound a track's age."""
        self.assume_bounds(UncertaintyBounds.from_sensing(spec))
        lat = max([s.latency_s + s.jitter_s for s in (spec.onboard, spec.v2x) if s], default=0.0)
        self._age_max_s = spec.timeout_s + lat

    def assume_bounds(self, bounds: UncertaintyBounds) -> None:
        """Take ``bounds``; the Braking prediction brakes after the reaction time, the brake
        chain's dead time (``config.brake_dead_time_s``) and the bounds' actuation delay on top
        of it, as the plug-in's act stage adds them (whole steps)."""
        self.bounds = bounds
        cfg = self.config
        extra = round(bounds.actuation_delay_s / cfg.ts_s) + cfg.dead_time_steps
        self._t_d = (cfg.reaction_steps + extra) * cfg.ts_s

    def reset(self) -> None:
        self.latch.reset()
        self.steps = 0
        self.p_history = []

    def fit_footprint(self, geometry: Geometry) -> None:
        """Robust Information, Warning and Braking with the vehicle's real footprint
        (:meth:`iwb.core.decision.Controller.fit_footprint`)."""
        if geometry == self.profile.geometry:
            return
        self.base.fit_footprint(geometry)
        self.profile = self.base.profile
        sound = self.base.info_module
        assert isinstance(sound, SoundInformation)  # the base was built with it
        self.info = RobustInformation(sound)

    def brake_needed(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> bool:
        """Whether a pedestrian triggers the robust Braking at ``ego``, changing no state (no
        risk, probability or latch update; :meth:`iwb.core.decision.Controller.brake_needed`)."""
        arr = check_step_inputs(
            ego, percept.peds, percept.ped_ids, self.profile.limits.v_max_mps,
            self.base._vp_limit_mps,
        )  # fmt: skip
        n = arr.shape[0]
        if not n or not self.brakes or ego.v <= self.config.standstill_mps:
            return False
        d = derive(self.profile, self.config, ego.v, ego.ay)
        terms = self._terms(ego, d, arr, percept)
        cand = np.flatnonzero(terms[:, 0] > 0.5)
        if not cand.size:
            return False
        flags = np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.bool_)
        found = self.base._warn_brake_kernel(
            ego, d, _with_inflation(arr, terms), cand, *flags, self._t_d
        )
        return found[3] is not None

    def observe_range_m(self, ego: EgoState) -> float:
        """Distance [m] beyond which Information is OFF whatever the track's age: a point at
        distance r is ON only if r - delta <= extent, with delta at most
        (e_p + vp_max age_max + e_x)(1 + eps) + eps r (``adaptive_range``)."""
        b, eps = self.bounds, min(self.bounds.ego_heading_rad, 0.5)
        extent = self.info.sound.extent_m(ego.v + b.ego_speed_mps, self._t_f(ego))
        e = b.ped_pos_m + self.config.vp_max_mps * self._age_max_s + b.ego_pos_m
        return (extent + e * (1.0 + eps)) / (1.0 - eps)

    def _t_f(self, ego: EgoState) -> float:
        e = self.bounds.ego_speed_mps
        speeds = (ego.v,) if e == 0 else np.linspace(max(ego.v - e, 0.0), ego.v + e, 5)
        return max(derive(self.profile, self.config, float(v), ego.ay).t_f_s for v in speeds)

    def reach_m(self, ego: EgoState) -> float:
        """Arc length [m] the Warning and Braking predictions can reach this step (the path
        :meth:`decide_along` needs; :meth:`IWBController.reach_m`)."""
        t_f = self._t_f(ego)
        return (ego.v + self.bounds.ego_speed_mps) * t_f + 0.5 * max(ego.ax, 0.0) * t_f * t_f

    def decide(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> Decision:
        """One robust IWB step on what the perceive stage knows (module docstring); the car
        on the arc of its current ay (thesis 3.2.2-3.2.3)."""
        return self._decide(ego, percept, None)

    def decide_along(self, ego: EgoState, percept: Percept, path: PathAhead | None) -> Decision:
        """:meth:`decide` with Warning and Braking along ``path`` this step (the route
        prediction, docs/model.md section 8.3; None: the arc): the plug-in's lane fallback
        (docs/sumo.md section 1.5). Information stays the sound region's."""
        return self._decide(ego, percept, path)

    def _decide(self, ego: EgoState, percept: Percept, route: PathAhead | None) -> Decision:
        cfg, prof = self.config, self.profile
        ids = percept.ped_ids
        arr = check_step_inputs(
            ego, percept.peds, ids, prof.limits.v_max_mps, self.base._vp_limit_mps
        )
        n = arr.shape[0]
        d = derive(prof, cfg, ego.v, ego.ay)
        self.latch.clear_if_standing(ego.v)
        info_on = np.zeros(n, dtype=np.bool_)
        warn_on = np.zeros(n, dtype=np.bool_)
        brake_on = np.zeros(n, dtype=np.bool_)
        self.risk = np.zeros(n, dtype=np.int64)
        self.inflation_m = np.zeros(n)
        self.p_collision = np.zeros(n)
        min_d = t_min = brake_min = math.inf
        trigger: int | None = None
        if n:
            terms = self._terms(ego, d, arr, percept)
            info_on = terms[:, 0] > 0.5
            self.risk = terms[:, 1].astype(np.int64)
            cand = np.flatnonzero(info_on)
            if cand.size:
                peds5 = _with_inflation(arr, terms)
                self.inflation_m = terms[:, 2]
                if self.probability:
                    self._probability(ego, d, arr, percept, cand)
                # the Braking prediction brakes after the reaction time plus the actuation delay
                if route is None:
                    found = self.base._warn_brake_kernel(
                        ego, d, peds5, cand, warn_on, brake_on, self._t_d
                    )
                else:
                    flags = (warn_on, brake_on)
                    found = self.base._warn_brake_route(
                        ego, d, route, peds5, cand, flags, self._t_d
                    )
                min_d, t_min, brake_min, trigger = found
        p_max = float(self.p_collision.max()) if self.p_collision.size else 0.0
        self.p_history.append(p_max)
        self.warning_level = sum(p_max >= lvl for lvl in WARNING_LEVELS)
        if not self.brakes:
            trigger = None
        self.steps += 1
        found = (min_d, t_min, brake_min, trigger)
        return latched_decision(self.latch, ego.v, d, (info_on, warn_on, brake_on), found, ids)

    def _terms(self, ego: EgoState, d: Derived, arr: FloatArray, percept: Percept) -> FloatArray:
        """(N, 3) per pedestrian: robust Information on (> 0.5), risk level, disc inflation [m]
        (:func:`robust_terms` on the tracks; StateError for a non-finite inflation)."""
        cfg, b, n = self.config, self.bounds, arr.shape[0]
        age = percept.age_s if percept.age_s is not None else np.zeros(n)
        z = percept.meas_xy if percept.meas_xy is not None else arr[:, :2]
        t_f = d.t_f_s if b.ego_speed_mps == 0 else self._t_f(ego)
        v_lo, v_hi = max(ego.v - b.ego_speed_mps, 0.0), ego.v + b.ego_speed_mps
        n_k = grid_points(t_f, cfg.ts_s)
        reg = self.info.region(v_lo, v_hi, n_k)
        cov = percept.cov
        terms = np.empty((n, 3))
        bad = robust_terms(
            ego.x,
            ego.y,
            math.cos(ego.psi),
            math.sin(ego.psi),
            np.ascontiguousarray(z),
            np.ascontiguousarray(age, dtype=np.float64),
            arr,
            cov if cov is not None else self._no_cov,
            cov is not None,
            ego.v,
            d.t_f_s,
            cfg.vp_max_mps,
            b.ped_pos_m,
            b.ego_pos_m,
            b.ego_heading_rad,
            b.warn_sigma,
            b.warn_horizon_s,
            self.info.sound.dirs,
            reg.union,
            reg.bound,
            n_k,
            terms,
        )
        if bad >= 0:
            check_tracks(percept, n)  # names the first non-finite track quantity
            i = bad
            pid = percept.ped_ids[i] if i < len(percept.ped_ids) else i
            raise StateError(
                f"iwb_robust: pedestrian {pid!r} has a non-finite disc inflation "
                f"{float(terms[i, 2])!r} m (its track covariance overflows)"
            )
        return terms

    def _probability(
        self,
        ego: EgoState,
        d: Derived,
        arr: FloatArray,
        percept: Percept,
        cand: npt.NDArray[np.int64],
    ) -> None:
        """Collision probability of the Information candidates under the Warning prediction
        (thesis 3.2.2: nobody changes), their track covariances and the ego's position error
        (:func:`iwb.core.risk.collision_probability`)."""
        cfg, g = self.config, self.profile.geometry
        n_k = grid_points(d.t_f_s, cfg.ts_s)
        if self._ppose.shape[0] < n_k:
            self._ppose = np.empty((int(n_k * 1.5) + 1, 6))
        n = kernels.predict_poses(
            ego.x,
            ego.y,
            ego.psi,
            ego.v,
            ego.ax,
            False,
            d.a_exp_mps2,
            0.0,
            d.radius_m,
            d.turn_sign,
            cfg.ts_s,
            n_k,
            self._ppose,
        )
        sub = arr[cand]
        vx, vy = sub[:, 3] * np.cos(sub[:, 2]), sub[:, 3] * np.sin(sub[:, 2])
        means = np.column_stack([sub[:, 0], sub[:, 1], vx, vy])
        covs = percept.cov[cand] if percept.cov is not None else np.zeros((cand.size, 4, 4))
        ego_var = (self.bounds.ego_pos_m / INFO_SIGMA) ** 2
        self.p_collision[cand] = collision_probability(
            self._ppose, n, means, covs, g.front_m, g.rear_m, g.half_width_m, cfg.r_p_m, ego_var
        )


def _with_inflation(arr: FloatArray, terms: FloatArray) -> FloatArray:
    """(N, 5) pedestrian states with each one's disc inflation [m] last (the kernels' input)."""
    peds5 = np.empty((arr.shape[0], 5))
    peds5[:, :4] = arr
    peds5[:, 4] = terms[:, 2]
    return peds5
