"""Contact verdicts of the traffic study (docs/sumo.md section 3.1): for each contact while
moving between an equipped car and a walker, an oracle with the same knowledge as the system
brakes fully and says whether the contact was avoidable.

- :class:`ContactTracks` keeps every observed pedestrian's recent track (called once per step by
  the recorder) and, for a contact pedestrian, its track from first sight (at most ``window_s``
  before the contact) to ``after_s`` after it.
- :func:`contact_verdict` is the oracle: counterfactual full braking with the brake model of
  docs/model.md section 9.1 (:meth:`iwb.core.brake.BrakeActuator.step` and
  :func:`iwb.core.brake.speed_after`, applied elementwise to all onsets at once) along the path
  the car actually drove, against the pedestrian's real track; and what a constant-velocity
  prediction of the pedestrian, with the car's logged future, foresaw.

SUMO-free and pure. Units: seconds, metres, m/s, radians (math convention, CCW from east), in
the plug-in's world frame (docs/model.md section 1).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np
import numpy.typing as npt

from iwb.core.geometry import distcarped
from iwb.core.params import AY_MAX_MPS2, STANDSTILL_MPS, TIME_EPS_S, BrakeModel, Geometry
from iwb.core.state import FloatArray

VELOCITY_WINDOW_S = 0.2
"""Span [s] of track over which a pedestrian's velocity is estimated (finite difference from
``t - VELOCITY_WINDOW_S``, or from its first sample, to ``t``)."""
SWEEP_EVERY_S = 1.0
""":class:`ContactTracks` drops pedestrians unseen for longer than its window at most once per
this many simulated seconds."""
KAPPA_MAX_PER_M = 1.0 / 3.0
"""Bound [1/m] on the logged path's curvature (a car turns no tighter than about 3.6 m): the
curvature from headings over very short arcs (creeping) is noise."""

VerdictKind = Literal[
    "avoidable", "avoidable_before_change", "unavoidable_front", "unavoidable_side"
]
IntArray = npt.NDArray[np.intp]
EGO_COLUMNS = ("t_s", "x_m", "y_m", "psi_rad", "v_mps")
"""The RunLog step columns an :class:`EgoTrajectory` is built from."""


@dataclass(frozen=True, slots=True)
class PedTrack:
    """A contact pedestrian's track: samples ``t`` [s] (increasing), centre ``x``, ``y`` [m];
    the time it was first seen and the time of the contact [s]."""

    t_first_seen_s: float
    t_contact_s: float
    t: FloatArray
    x: FloatArray
    y: FloatArray


@dataclass(slots=True)
class _Open:
    """A contact whose track is still being extended (until ``until_s``)."""

    t_first_seen_s: float
    t_contact_s: float
    until_s: float
    samples: list[tuple[float, float, float]] = field(default_factory=list)

    def track(self) -> PedTrack:
        a = np.array(self.samples, dtype=np.float64).reshape(-1, 3)
        return PedTrack(
            self.t_first_seen_s, self.t_contact_s, a[:, 0].copy(), a[:, 1].copy(), a[:, 2].copy()
        )


class ContactTracks:
    """Track buffer of the traffic study's contacts (docs/sumo.md section 3.1).

    :meth:`update` once per step with every observed pedestrian keeps the last ``window_s`` of
    each one's (t, x, y) and the time it was first seen; a pedestrian unseen for longer than
    ``window_s`` is forgotten (swept at most once per simulated second; seen again, it is a new
    sight). :meth:`contact` keeps that pedestrian's track from max(first seen, t - window_s) and
    extends it until t + ``after_s``; then it is frozen. Only the first contact of a pedestrian
    counts. :meth:`tracks` returns the contact pedestrians' tracks.
    """

    def __init__(self, window_s: float = 10.0, after_s: float = 3.0, ts_s: float = 0.01) -> None:
        for name, value in (("window_s", window_s), ("ts_s", ts_s)):
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name} must be a positive number, got {value!r}")
        if not (math.isfinite(after_s) and after_s >= 0.0):
            raise ValueError(f"after_s must be a finite number >= 0, got {after_s!r}")
        self.window_s = window_s
        self.after_s = after_s
        self._maxlen = math.ceil(window_s / ts_s - 1e-9) + 1
        self._recent: dict[str, deque[tuple[float, float, float]]] = {}
        self._first_seen: dict[str, float] = {}
        self._last_seen: dict[str, float] = {}
        self._open: dict[str, _Open] = {}
        self._frozen: dict[str, PedTrack] = {}
        self._next_sweep_s = -math.inf

    def update(self, t_s: float, ids: Sequence[str], xy: npt.ArrayLike) -> None:
        """Record the pedestrians ``ids`` at centres ``xy`` (N, 2) [m] at time ``t_s``."""
        rows: list[list[float]] = np.asarray(xy, dtype=np.float64).reshape(-1, 2).tolist()
        if len(rows) != len(ids):
            raise ValueError(f"{len(ids)} ids but {len(rows)} positions")
        recent, last_seen = self._recent, self._last_seen
        for pid, (x, y) in zip(ids, rows, strict=True):
            buf = recent.get(pid)
            if buf is None:
                buf = recent[pid] = deque(maxlen=self._maxlen)
                self._first_seen[pid] = t_s
            buf.append((t_s, x, y))
            last_seen[pid] = t_s
        if self._open:
            self._extend(t_s)
        if t_s >= self._next_sweep_s:
            self._sweep(t_s)

    def contact(self, t_s: float, pid: str) -> None:
        """Mark a contact of ``pid`` at ``t_s`` (a later one of the same pedestrian is
        ignored)."""
        if pid in self._open or pid in self._frozen:
            return
        first = self._first_seen.get(pid, t_s)
        start = max(first, t_s - self.window_s) - TIME_EPS_S
        samples = [s for s in self._recent.get(pid, ()) if s[0] >= start]
        self._open[pid] = _Open(first, t_s, t_s + self.after_s, samples)
        self._freeze_due(t_s)

    def tracks(self) -> dict[str, PedTrack]:
        """The contact pedestrians' tracks, by contact time: frozen ones, and those still being
        extended as they are now (at the end of a run)."""
        out = dict(self._frozen)
        out.update((pid, oc.track()) for pid, oc in self._open.items())
        return dict(sorted(out.items(), key=lambda item: item[1].t_contact_s))

    def _extend(self, t_s: float) -> None:
        for pid, oc in self._open.items():
            if self._last_seen.get(pid) == t_s:
                sample = self._recent[pid][-1]
                if not oc.samples or sample[0] > oc.samples[-1][0]:
                    oc.samples.append(sample)
        self._freeze_due(t_s)

    def _freeze_due(self, t_s: float) -> None:
        due = [pid for pid, oc in self._open.items() if t_s >= oc.until_s - TIME_EPS_S]
        for pid in due:
            self._frozen[pid] = self._open.pop(pid).track()

    def _sweep(self, t_s: float) -> None:
        self._next_sweep_s = t_s + SWEEP_EVERY_S
        stale = [pid for pid, t in self._last_seen.items() if t_s - t > self.window_s]
        for pid in stale:
            del self._recent[pid], self._first_seen[pid], self._last_seen[pid]


class _Columns(Protocol):
    def column(self, name: str) -> FloatArray: ...


@dataclass(frozen=True, slots=True)
class EgoTrajectory:
    """The car as it drove, one sample per step: time [s], centre of mass [m], yaw [rad], speed
    [m/s] (the RunLog columns EGO_COLUMNS)."""

    t_s: FloatArray
    x_m: FloatArray
    y_m: FloatArray
    psi_rad: FloatArray
    v_mps: FloatArray

    def __post_init__(self) -> None:
        n = len(self.t_s)
        for name in EGO_COLUMNS:
            a = np.asarray(getattr(self, name), dtype=np.float64)
            if a.shape != (n,) or n == 0:
                raise ValueError(f"ego {name} must be a non-empty 1-D array of the times' length")
            object.__setattr__(self, name, a)

    @classmethod
    def from_log(cls, log: _Columns) -> EgoTrajectory:
        """From a RunLog (anything with ``column(name)``)."""
        return cls(*(log.column(name) for name in EGO_COLUMNS))


@dataclass(frozen=True, slots=True)
class Verdict:
    """The oracle's verdict on one contact (docs/sumo.md section 3.1). Times [s]:
    ``t_foreseen_s`` inf when never foreseen, ``t_last_avoiding_s`` -inf when no onset avoids;
    ``side``: at the contact the pedestrian's centre was behind the front bumper minus r_p."""

    kind: VerdictKind
    t_first_seen_s: float
    t_foreseen_s: float
    t_last_avoiding_s: float
    t_contact_s: float
    speed_at_contact_mps: float
    side: bool

    def timeline(self) -> str:
        """One line: seen, foreseen, last avoiding onset, contact at speed (front or side)."""
        fore = f"{self.t_foreseen_s:.2f} s" if math.isfinite(self.t_foreseen_s) else "never"
        last = self.t_last_avoiding_s
        avoid = f"last avoiding onset {last:.2f} s" if math.isfinite(last) else "no avoiding onset"
        return (
            f"seen {self.t_first_seen_s:.2f} s, foreseen {fore}, {avoid}, contact "
            f"{self.t_contact_s:.2f} s at {self.speed_at_contact_mps * 3.6:.1f} km/h "
            f"({'side' if self.side else 'front'})"
        )


@dataclass(frozen=True, slots=True)
class _Path:
    """The logged CoM path by arc length: distinct vertices ``s`` (increasing), positions,
    unwrapped headings, curvature [1/m] (bounded by KAPPA_MAX_PER_M); and the arc
    length of every logged step."""

    s: FloatArray
    x: FloatArray
    y: FloatArray
    psi: FloatArray
    kappa: FloatArray
    s_step: FloatArray


def _path_of(ego: EgoTrajectory) -> _Path:
    seg = np.hypot(np.diff(ego.x_m), np.diff(ego.y_m))
    s_step = np.concatenate(([0.0], np.cumsum(seg)))
    keep = np.concatenate(([True], seg > 0.0))
    s, psi = s_step[keep], np.unwrap(ego.psi_rad[keep])
    kappa = np.gradient(psi, s) if s.size >= 2 else np.zeros(1)
    kappa = np.clip(kappa, -KAPPA_MAX_PER_M, KAPPA_MAX_PER_M)
    return _Path(s, ego.x_m[keep], ego.y_m[keep], psi, kappa, s_step)


def _poses(path: _Path, s: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """CoM poses at arc lengths ``s``: interpolated position and heading, straight along the last
    heading beyond the path's end."""
    end = path.s[-1]
    extra = np.maximum(s - end, 0.0)
    psi = np.interp(s, path.s, path.psi)
    x = np.interp(s, path.s, path.x) + extra * math.cos(path.psi[-1])
    y = np.interp(s, path.s, path.y) + extra * math.sin(path.psi[-1])
    return x, y, psi


def _ped_velocity(ped: PedTrack, t: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Velocity [m/s] from the track over the last VELOCITY_WINDOW_S before ``t`` (0 from a
    single sample)."""
    t0 = np.maximum(t - VELOCITY_WINDOW_S, ped.t[0])
    dt = t - t0
    safe = np.where(dt > TIME_EPS_S, dt, 1.0)
    vx = (np.interp(t, ped.t, ped.x) - np.interp(t0, ped.t, ped.x)) / safe
    vy = (np.interp(t, ped.t, ped.y) - np.interp(t0, ped.t, ped.y)) / safe
    return np.where(dt > TIME_EPS_S, vx, 0.0), np.where(dt > TIME_EPS_S, vy, 0.0)


def _ped_at(ped: PedTrack, t: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The pedestrian's real centre at ``t``: interpolated on its track, and beyond its last
    sample at the constant velocity of its last VELOCITY_WINDOW_S."""
    t_last = ped.t[-1:]
    vx, vy = _ped_velocity(ped, t_last)
    extra = np.maximum(t - t_last[0], 0.0)
    return np.interp(t, ped.t, ped.x) + vx[0] * extra, np.interp(t, ped.t, ped.y) + vy[0] * extra


def _foreseen(
    ego: EgoTrajectory,
    ped: PedTrack,
    ks: IntArray,
    geometry: Geometry,
    r_p_m: float,
    horizon_steps: int,
    standstill_mps: float,
) -> npt.NDArray[np.bool_]:
    """For each onset step in ``ks``: whether the knowledge at that step foresees a contact (the
    pedestrian at constant velocity, the car along its logged future, moving, within the
    horizon)."""
    t_g = ego.t_s[ks]
    px, py = _ped_at(ped, t_g)
    vx, vy = _ped_velocity(ped, t_g)
    n = ego.t_s.size
    idx = ks[:, None] + np.arange(1, horizon_steps + 1)[None, :]
    valid = idx < n
    idx = np.minimum(idx, n - 1)
    dt = ego.t_s[idx] - t_g[:, None]
    d = distcarped(
        ego.x_m[idx],
        ego.y_m[idx],
        ego.psi_rad[idx],
        px[:, None] + vx[:, None] * dt,
        py[:, None] + vy[:, None] * dt,
        geometry,
        r_p_m,
    )
    hit = (d <= 0.0) & valid & (ego.v_mps[idx] > standstill_mps)
    return np.asarray(hit.any(axis=1), dtype=np.bool_)


def _stop_profiles(
    path: _Path, s0: FloatArray, v0: FloatArray, brake: BrakeModel, ts_s: float, steps: IntArray
) -> tuple[FloatArray, FloatArray]:
    """Arc length and speed, each (G, N + 1), at every step of full braking from each (s0, v0)
    (G,), step 0 included, until all stand or have run their ``steps``: elementwise
    :meth:`BrakeActuator.step` (ramp from 0, friction circle at the path's lateral acceleration
    v^2 kappa, at most AY_MAX_MPS2) and :func:`speed_after`, the same operations in the same
    order (tests/test_contacts.py checks equality). The brake's dead time
    (``brake.dead_time_s``, whole steps) passes before the ramp starts, as the plug-in's act
    stage holds the command. Beyond standstill the rows repeat."""
    jerk_step, peak = brake.jerk_mps3 * ts_s, brake.peak_decel_mps2
    dead = round(brake.dead_time_s / ts_s)
    s, v, decel = s0.copy(), v0.copy(), np.zeros_like(v0)
    ss, vs = [s], [v]
    for n in range(1, int(steps.max(initial=0)) + 1):
        if not np.any(v > 0.0):
            break
        kappa = path.kappa[np.maximum(np.searchsorted(path.s, s, side="right") - 1, 0)]
        ay = np.minimum(v * v * np.abs(kappa), AY_MAX_MPS2)
        grip = np.sqrt(np.maximum(peak * peak - ay * ay, 0.0))
        if n > dead:
            decel = np.minimum(decel + jerk_step, grip)
        braking = decel > 0.0
        t = np.minimum(ts_s, v / np.where(braking, decel, 1.0))
        v_next = np.where(braking, np.maximum(v - decel * ts_s, 0.0), v)
        ds = np.where(braking, v * t - 0.5 * decel * t * t, v * ts_s)
        live = (v > 0.0) & (n <= steps)
        s, v = np.where(live, s + ds, s), np.where(live, v_next, v)
        ss.append(s)
        vs.append(v)
    return np.stack(ss, axis=1), np.stack(vs, axis=1)


def _avoiding(
    ego: EgoTrajectory,
    ped: PedTrack,
    path: _Path,
    ks: IntArray,
    geometry: Geometry,
    r_p_m: float,
    brake: BrakeModel,
    ts_s: float,
    t_end_s: float,
    standstill_mps: float,
) -> npt.NDArray[np.bool_]:
    """For each onset step in ``ks``: whether full braking from it has no contact while the car
    moves faster than ``standstill_mps`` (checked until standstill or ``t_end_s``)."""
    t_b = ego.t_s[ks]
    steps = np.maximum(np.ceil((t_end_s - t_b) / ts_s), 1.0).astype(np.intp)
    s, v = _stop_profiles(path, path.s_step[ks], ego.v_mps[ks], brake, ts_s, steps)
    x, y, psi = _poses(path, s)
    n = np.arange(s.shape[1])
    px, py = _ped_at(ped, t_b[:, None] + ts_s * n[None, :])
    d = distcarped(x, y, psi, px, py, geometry, r_p_m)
    hit = (d <= 0.0) & (v > standstill_mps) & (n[None, :] <= steps[:, None])
    return np.asarray(~hit.any(axis=1), dtype=np.bool_)


def _is_side(ego: EgoTrajectory, ped: PedTrack, k: int, geometry: Geometry, r_p_m: float) -> bool:
    """Whether at step ``k`` the pedestrian's centre is behind the front bumper line minus r_p."""
    px, py = _ped_at(ped, np.array([ped.t_contact_s]))
    c, s = math.cos(ego.psi_rad[k]), math.sin(ego.psi_rad[k])
    lon = (px[0] - ego.x_m[k]) * c + (py[0] - ego.y_m[k]) * s
    return bool(lon < geometry.front_m - r_p_m)


def _onset_steps(ego: EgoTrajectory, ped: PedTrack, ts_s: float, grid_s: float) -> IntArray:
    """Candidate onset steps: every ``grid_s`` from first sight (not before the ego's or the
    track's first sample) to the contact step, both included."""
    n = ego.t_s.size
    k_contact = min(int(np.searchsorted(ego.t_s, ped.t_contact_s - TIME_EPS_S)), n - 1)
    t_start = max(ped.t_first_seen_s, float(ped.t[0]), float(ego.t_s[0]))
    k_start = min(int(np.searchsorted(ego.t_s, t_start - TIME_EPS_S)), k_contact)
    stride = max(1, round(grid_s / ts_s))
    return np.unique(np.append(np.arange(k_start, k_contact, stride), k_contact))


def contact_verdict(
    ego: EgoTrajectory,
    ped: PedTrack,
    geometry: Geometry,
    r_p_m: float,
    brake: BrakeModel,
    ts_s: float,
    *,
    standstill_mps: float = STANDSTILL_MPS,
    horizon_s: float = 5.0,
    grid_s: float = 0.05,
) -> Verdict:
    """The full-braking oracle's verdict on a contact (docs/sumo.md section 3.1).

    Onsets t_b every ``grid_s`` from first sight to the contact. Braking at t_b *avoids* the
    contact when the car, braking fully from its logged state at t_b along the path it drove
    (brake model of docs/model.md section 9.1), has no contact (distcarped <= 0 against the
    pedestrian's real track) while faster than ``standstill_mps``. The contact is *foreseen* at
    t when the pedestrian at constant velocity from its state at t and the car along its logged
    future give a contact, while the car moves, within ``horizon_s``. Kinds: ``avoidable``
    when some onset at or after the first foreseeing one, t_foreseen, avoids;
    ``avoidable_before_change`` when only earlier onsets avoid (or the contact was never
    foreseen); ``unavoidable_front`` / ``unavoidable_side`` when no onset avoids (side: the
    pedestrian's centre behind the front bumper line minus r_p at the contact).
    """
    if ped.t.size == 0:
        raise ValueError("the pedestrian's track is empty")
    ks = _onset_steps(ego, ped, ts_s, grid_s)
    k_contact = int(ks[-1])
    foreseen = _foreseen(ego, ped, ks, geometry, r_p_m, round(horizon_s / ts_s), standstill_mps)
    t_foreseen = float(ego.t_s[ks[foreseen][0]]) if foreseen.any() else math.inf
    avoiding = _avoiding(
        ego,
        ped,
        _path_of(ego),
        ks,
        geometry,
        r_p_m,
        brake,
        ts_s,
        ped.t_contact_s + horizon_s,
        standstill_mps,
    )
    t_last = float(ego.t_s[ks[avoiding][-1]]) if avoiding.any() else -math.inf
    side = _is_side(ego, ped, k_contact, geometry, r_p_m)
    kind: VerdictKind
    if t_last == -math.inf:
        kind = "unavoidable_side" if side else "unavoidable_front"
    else:
        kind = "avoidable" if t_last >= t_foreseen else "avoidable_before_change"
    return Verdict(
        kind,
        ped.t_first_seen_s,
        t_foreseen,
        t_last,
        ped.t_contact_s,
        float(ego.v_mps[k_contact]),
        side,
    )
