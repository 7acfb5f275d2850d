"""Pedestrian surrogate safety measures: every vehicle-person encounter (SUMO-free, numpy only).

SUMO's SSM device (TTC, DRAC, PET) sees vehicle-vehicle conflicts only. :class:`PedestrianSSM`
is fed by the caller every ``SSMSpec.period_s`` seconds of simulation with all vehicles, the
persons near them and the (vehicle, person) pairs within ``SSMSpec.range_m``; it keeps one
running record per encounter and writes them as a CSV table and a SUMO-SSM-like XML log.

Definitions (world frame: x east, y north, angles counter-clockwise from +x, SI units):

- **Footprints.** A car is the rectangle reaching ``length`` back from its front bumper centre
  (SUMO's vehicle position) along its heading, ``width`` wide. A person is a disc of ``radius``
  around its centre. The **distance** between them is the Euclidean distance from the person's
  centre to the rectangle minus the radius, negative when the centre is inside the rectangle
  (:func:`iwb.core.geometry.rect_signed_distance`, as :func:`iwb.core.geometry.distcarped`
  with the centre of mass at the rectangle centre).
- **Car frame.** Coordinates with the origin at the rectangle centre, x forward along the
  heading, y to the left.
- **Encounter.** A (vehicle, person) pair from the first sample where the caller lists it to the
  last consecutive sample where it is listed. A pair missing at a sample is closed at its last
  sample time; listed again later, it opens a new encounter. ``begin_s`` and ``end_s`` are sample
  times (``end_s`` also covers a SUMO contact or brake activation reported after the last
  sample). A reported contact or activation for a pair without an open encounter opens one.
- **Minimum distance.** The smallest distance over the encounter, exact for relative motion that
  is linear in the car frame between two consecutive samples: the person's centre at the previous
  and at the current sample, each in the car frame of its own sample, span a segment; the
  segment's distance to the rectangle is 0 where they intersect, else the smallest of its two
  end points' distances to the rectangle and the rectangle's four corners' distances to the
  segment; minus the radius. Depth inside the rectangle is only resolved at the samples (a
  segment through the rectangle counts as ``-radius`` unless an end point lies deeper). At the
  first sample of an encounter it is the point distance. Its time is interpolated along the
  segment and its position is the person's world position interpolated the same way.
- **Contact.** The first time the distance is <= 0: the segment's first entry into the
  rectangle grown by the radius with rounded corners (exact). ``impact_speed_mps`` is the car
  speed interpolated linearly to that time. A collision SUMO itself reports is kept apart
  (``sumo_contact``, its time and the speed SUMO gives).
- **TTC** (time to collision) at a sample: both keep their velocity (the car along its heading
  at its speed, the person along its walking direction at its speed); in the car frame the
  person moves on a straight line, and TTC is the first time in [0, ``horizon_s``] its centre is
  inside the car's rectangle grown by the radius on every side (an axis-aligned box, slab
  method): 0 when already inside, infinite when never. The box has square corners where the
  true footprint distance has rounded ones, so near a corner the TTC is early by at most
  ``radius * (sqrt(2) - 1)`` of travelled distance. The encounter keeps the minimum, its sample
  time, the person's position and the car's speed there.
- **DRAC** (deceleration rate to avoid the crash) at a sample: only when the TTC is finite and
  > 0 and the person enters the box through its front face (the car can avoid the contact by
  stopping short of it): ``v_car / (2 TTC)``, the deceleration that stops the car within the
  distance ``v_car * TTC`` it would cover before the contact; else undefined (NaN). The
  encounter keeps the maximum.
- **PET** (post-encroachment time): over the last ``pet_window_s`` the footprints of every
  vehicle and the positions of every person that appear in some pair are kept at each sample.
  At a sample, for each listed pair, (a) the person's centre now inside one of the vehicle's
  earlier footprints grown by the radius (distance <= 0) gives ``t_now - t_footprint`` (the car
  passed, the person came after); (b) the vehicle's footprint now over one of the person's
  earlier positions gives ``t_now - t_position`` (the person crossed, the car came after); an
  overlap now gives 0. The encounter's PET is the smallest such value (infinite if none), found
  at sample time ``t_pet_s`` with the person position involved ``pet_xy``. PET resolves to the
  sampling period.
- **Brake activations.** Count and times of the equipped vehicle's automatic-brake triggers for
  that person; ``equipped`` is true if the vehicle was equipped at any sample of the encounter.
- **Conflict.** An encounter with a contact (computed or SUMO-reported), a minimum TTC below
  ``ttc_threshold_s``, a PET below ``pet_threshold_s`` or a maximum DRAC above
  ``drac_threshold_mps2`` (all strict).

Output. The CSV has one row per closed encounter (sorted by begin, ego, foe) and a ``conflict``
column; positions are split into ``..._x_m`` and ``..._y_m`` columns, brake activation times are
one space-separated string; floats are written with 4 decimals (``%.4f``), infinite as ``inf``,
undefined as ``NA``. The XML (``<SSMLog>`` of ``<conflict>`` elements, SUMO's element and
attribute names where they exist) has the conflicts only, with 2 decimals (SUMO's default
output precision) and ``NA`` for infinite or undefined values. The same inputs give the same
bytes.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd

from iwb.core.geometry import rect_signed_distance
from iwb.core.params import ConfigError
from iwb.core.state import FloatArray

IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

CSV_FLOAT_FORMAT = "%.4f"
"""Float format of the CSV table."""
XML_DECIMALS = 2
"""Decimals of times, positions and values in the XML log (SUMO's default precision)."""

_INF = math.inf
_NAN = math.nan


@dataclass(frozen=True, slots=True)
class SSMSpec:
    """Settings of the pedestrian SSM: encounter range, sampling period, conflict thresholds
    (SUMO device.ssm defaults), PET history window and TTC horizon."""

    range_m: float = 30.0
    """Persons within this radius of a vehicle form an encounter (the caller filters)."""
    period_s: float = 0.1
    """Sampling period the caller uses (sizes the PET history)."""
    ttc_threshold_s: float = 3.0
    pet_threshold_s: float = 2.0
    drac_threshold_mps2: float = 3.0
    pet_window_s: float = 5.0
    """Footprint and position history kept for PET."""
    horizon_s: float = 10.0
    """TTC is looked for at most this far ahead (infinite beyond)."""

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
                raise ConfigError(f"ssm.{f.name} must be a finite number > 0, got {value!r}")


@dataclass(frozen=True, slots=True)
class VehicleSample:
    """All vehicles at one sample time (V rows)."""

    ids: tuple[str, ...]
    front_xy: FloatArray
    """(V, 2) front bumper centre [m] (SUMO's vehicle position)."""
    heading_rad: FloatArray
    """(V,) yaw, counter-clockwise from +x."""
    speed_mps: FloatArray
    length_m: FloatArray
    width_m: FloatArray


@dataclass(frozen=True, slots=True)
class PersonSample:
    """Persons at one sample time (P rows)."""

    ids: tuple[str, ...]
    xy: FloatArray
    """(P, 2) centre [m]."""
    heading_rad: FloatArray
    """(P,) yaw of the walking direction, counter-clockwise from +x."""
    speed_mps: FloatArray
    radius_m: FloatArray


@dataclass(slots=True)
class Encounter:
    """One closed vehicle-person encounter (see the module docstring for the definitions)."""

    ego: str
    foe: str
    begin_s: float
    end_s: float
    min_distance_m: float
    t_min_distance_s: float
    min_distance_xy: tuple[float, float]
    min_ttc_s: float
    t_min_ttc_s: float
    min_ttc_xy: tuple[float, float]
    min_ttc_speed_mps: float
    max_drac_mps2: float
    t_max_drac_s: float
    max_drac_xy: tuple[float, float]
    max_drac_speed_mps: float
    pet_s: float
    t_pet_s: float
    pet_xy: tuple[float, float]
    contact: bool
    t_contact_s: float
    impact_speed_mps: float
    sumo_contact: bool
    t_sumo_contact_s: float
    sumo_impact_speed_mps: float
    activations: int
    t_activations_s: list[float]
    equipped: bool

    def conflict(self, spec: SSMSpec) -> bool:
        """Contact (computed or SUMO-reported), or a measure beyond its threshold (strict)."""
        return (
            self.contact
            or self.sumo_contact
            or self.min_ttc_s < spec.ttc_threshold_s
            or self.pet_s < spec.pet_threshold_s
            or self.max_drac_mps2 > spec.drac_threshold_mps2
        )


# Per-encounter running values: name -> initial value (one growing float array each).
_FLOAT_COLUMNS: dict[str, float] = {
    "begin": _NAN,
    "end": _NAN,
    "min_d": _INF,
    "t_min_d": _NAN,
    "min_d_x": _NAN,
    "min_d_y": _NAN,
    "min_ttc": _INF,
    "t_min_ttc": _NAN,
    "ttc_x": _NAN,
    "ttc_y": _NAN,
    "ttc_v": _NAN,
    "max_drac": _NAN,
    "t_drac": _NAN,
    "drac_x": _NAN,
    "drac_y": _NAN,
    "drac_v": _NAN,
    "pet": _INF,
    "t_pet": _NAN,
    "pet_x": _NAN,
    "pet_y": _NAN,
    "t_contact": _NAN,
    "impact_v": _NAN,
    "t_sumo": _NAN,
    "sumo_v": _NAN,
    # the previous sample of the pair: person in the car frame, time, car speed, person world xy
    "prev_rx": _NAN,
    "prev_ry": _NAN,
    "prev_t": _NAN,
    "prev_v": _NAN,
    "prev_px": _NAN,
    "prev_py": _NAN,
}
_BOOL_COLUMNS = ("contact", "sumo_contact", "equipped")


def _axis_slab(p: FloatArray, d: FloatArray, h: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Parameter interval [lo, hi] where ``p + t d`` lies in [-h, h] (empty: lo > hi)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-h - p) / d
        t2 = (h - p) / d
    lo = np.minimum(t1, t2)
    hi = np.maximum(t1, t2)
    still = d == 0.0
    if still.any():
        inside = np.abs(p) <= h
        lo = np.where(still, np.where(inside, -_INF, _INF), lo)
        hi = np.where(still, np.where(inside, _INF, -_INF), hi)
    return lo, hi


def _box_entry(
    px: FloatArray,
    py: FloatArray,
    dx: FloatArray,
    dy: FloatArray,
    hx: FloatArray,
    hy: FloatArray,
    t_max: float,
) -> tuple[FloatArray, BoolArray]:
    """First t in [0, t_max] with ``p + t d`` in the box |x| <= hx, |y| <= hy (inf if none),
    and whether the entry (t > 0) is through the face x = +hx."""
    lox, hix = _axis_slab(px, dx, hx)
    loy, hiy = _axis_slab(py, dy, hy)
    t_in = np.maximum(lox, loy)
    t_out = np.minimum(hix, hiy)
    hit = (t_in <= t_out) & (t_out >= 0.0) & (t_in <= t_max)
    t_hit = np.where(hit, np.maximum(t_in, 0.0), _INF)
    front = hit & (t_in > 0.0) & (lox >= loy) & (dx < 0.0)
    return t_hit, front


def _disc_entry(
    ax: FloatArray,
    ay: FloatArray,
    dx: FloatArray,
    dy: FloatArray,
    qx: FloatArray,
    qy: FloatArray,
    r: FloatArray,
) -> FloatArray:
    """First s in [0, 1] with ``|a + s d - q| <= r`` (inf if none)."""
    ex, ey = ax - qx, ay - qy
    A = dx * dx + dy * dy
    B = 2.0 * (ex * dx + ey * dy)
    C = ex * ex + ey * ey - r * r
    disc = B * B - 4.0 * A * C
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (-B - np.sqrt(np.maximum(disc, 0.0))) / (2.0 * A)
    ok = (A > 0.0) & (disc >= 0.0) & (s >= 0.0) & (s <= 1.0)
    return np.where(C <= 0.0, 0.0, np.where(ok, s, _INF))


def _segment_min(
    ax: FloatArray,
    ay: FloatArray,
    bx: FloatArray,
    by: FloatArray,
    hx: FloatArray,
    hy: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """Smallest (signed at the end points) distance from segments a-b to the rectangles
    |x| <= hx, |y| <= hy in the car frame, and the segment parameter s in [0, 1] where it is."""
    n = ax.shape[0]
    dx, dy = bx - ax, by - ay
    cand = np.empty((n, 7))
    par = np.empty((n, 7))
    cand[:, 0] = rect_signed_distance(ax, ay, hx, hy)
    par[:, 0] = 0.0
    cand[:, 1] = rect_signed_distance(bx, by, hx, hy)
    par[:, 1] = 1.0
    # the four corners against the segment
    sq = dx * dx + dy * dy
    for k, (sx, sy) in enumerate(((1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0))):
        qx, qy = sx * hx, sy * hy
        with np.errstate(divide="ignore", invalid="ignore"):
            s = np.clip(((qx - ax) * dx + (qy - ay) * dy) / sq, 0.0, 1.0)
        s = np.where(sq > 0.0, s, 0.0)
        cand[:, 2 + k] = np.hypot(ax + s * dx - qx, ay + s * dy - qy)
        par[:, 2 + k] = s
    # crossing the rectangle: 0 at the entry
    s_in, _ = _box_entry(ax, ay, dx, dy, hx, hy, 1.0)
    cand[:, 6] = np.where(np.isfinite(s_in), 0.0, _INF)
    par[:, 6] = np.where(np.isfinite(s_in), s_in, 0.0)
    k_min = np.argmin(cand, axis=1)
    rows = np.arange(n)
    return cand[rows, k_min], par[rows, k_min]


def _rounded_entry(
    ax: FloatArray,
    ay: FloatArray,
    bx: FloatArray,
    by: FloatArray,
    hx: FloatArray,
    hy: FloatArray,
    r: FloatArray,
) -> FloatArray:
    """First s in [0, 1] where segment a-b is within r of the rectangle (inf if never)."""
    dx, dy = bx - ax, by - ay
    s, _ = _box_entry(ax, ay, dx, dy, hx + r, hy, 1.0)
    s = np.minimum(s, _box_entry(ax, ay, dx, dy, hx, hy + r, 1.0)[0])
    for sx, sy in ((1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)):
        s = np.minimum(s, _disc_entry(ax, ay, dx, dy, sx * hx, sy * hy, r))
    return s


_HitTest = Callable[[FloatArray, IntArray, IntArray, IntArray], BoolArray]
"""Exact PET test on sparse (history field rows, slot, frame, pair) candidates."""


def _pet_candidates(
    hist: FloatArray,
    slots: IntArray,
    age_s: FloatArray,
    qx: FloatArray,
    qy: FloatArray,
    reach_m: FloatArray,
    exact: _HitTest,
) -> tuple[FloatArray, IntArray]:
    """Smallest age [s] per pair of a history entry of ``slots`` passing ``exact`` (inf if
    none) and its frame index. Entries farther than their bounding radius plus ``reach_m`` from
    the query point are skipped before the exact test."""
    n = slots.shape[0]
    best = np.full(n, _INF)
    best_k = np.zeros(n, dtype=np.int64)
    hx = hist[0][slots]  # (n, frames): x and y are fields 0 and 1, the bounding radius last
    hy = hist[1][slots]
    reach = hist[-1][slots] + reach_m[:, None]
    with np.errstate(invalid="ignore"):
        near = ((hx - qx[:, None]) ** 2 + (hy - qy[:, None]) ** 2 <= reach * reach) & np.isfinite(
            age_s
        )
    i, k = np.nonzero(near)
    if i.size == 0:
        return best, best_k
    hit = exact(hist, slots[i], k, i)
    i, k = i[hit], k[hit]
    if i.size == 0:
        return best, best_k
    a = age_s[k]
    order = np.lexsort((a, i))  # per pair, youngest first
    i, k, a = i[order], k[order], a[order]
    first = np.ones(i.size, dtype=np.bool_)
    first[1:] = i[1:] != i[:-1]
    best[i[first]] = a[first]
    best_k[i[first]] = k[first]
    return best, best_k


def _pet_hit_footprint(px: FloatArray, py: FloatArray, r: FloatArray) -> _HitTest:
    """(a): the person centre now within its radius of an earlier vehicle footprint."""

    def test(hist: FloatArray, slot: IntArray, k: IntArray, i: IntArray) -> BoolArray:
        ex = px[i] - hist[_VCX, slot, k]
        ey = py[i] - hist[_VCY, slot, k]
        c, s = hist[_VC, slot, k], hist[_VS, slot, k]
        d = rect_signed_distance(
            ex * c + ey * s, ey * c - ex * s, hist[_VHX, slot, k], hist[_VHY, slot, k]
        )
        return np.asarray(d <= r[i])

    return test


def _pet_hit_position(
    cx: FloatArray, cy: FloatArray, c: FloatArray, s: FloatArray, hx: FloatArray, hy: FloatArray
) -> _HitTest:
    """(b): an earlier person centre within its radius of the current vehicle footprint."""

    def test(hist: FloatArray, slot: IntArray, k: IntArray, i: IntArray) -> BoolArray:
        ex = hist[_PX, slot, k] - cx[i]
        ey = hist[_PY, slot, k] - cy[i]
        ci, si = c[i], s[i]
        d = rect_signed_distance(ex * ci + ey * si, ey * ci - ex * si, hx[i], hy[i])
        return np.asarray(d <= hist[_PR, slot, k])

    return test


_ID_BITS = 32
"""A pair key is ``(vehicle_int << _ID_BITS) | person_int``: one int64 per pair, ordered by
vehicle, then person (interned integers are below ``2**31``)."""
_ID_MASK = (1 << _ID_BITS) - 1


class _Interner:
    """Stable integers for ids: 0, 1, 2, ... in order of first sight (a sample refused
    afterwards included), never reused."""

    def __init__(self) -> None:
        self.index: dict[str, int] = {}
        self.names: list[str] = []
        """int -> id."""

    def add(self, key: str) -> int:
        """The integer of ``key`` (a new one on first sight)."""
        got = self.index.get(key)
        if got is None:
            if len(self.names) >= 1 << (_ID_BITS - 1):
                raise OverflowError(f"more than 2**{_ID_BITS - 1} ids")
            got = self.index[key] = len(self.names)
            self.names.append(key)
        return got

    def ints(self, ids: tuple[str, ...]) -> IntArray:
        """The integers of ``ids`` (new ones assigned in order)."""
        get, add = self.index.get, self.add
        return np.fromiter(
            (i if (i := get(k)) is not None else add(k) for k in ids),
            dtype=np.int64,
            count=len(ids),
        )


class _Slots:
    """Slots, per interned id, into the PET history arrays (shape (fields, slots, frames)); a
    slot is reused once its id has not been seen for longer than the PET window."""

    def __init__(self, n_fields: int, n_frames: int, n_slots: int = 64) -> None:
        self.slot_of: IntArray = np.full(n_slots, -1, dtype=np.int64)
        """Interned id -> slot (-1: none)."""
        self.owner: IntArray = np.full(n_slots, -1, dtype=np.int64)
        """Slot -> interned id (-1: free)."""
        self.free: list[int] = list(range(n_slots - 1, -1, -1))
        self.last_s: FloatArray = np.full(n_slots, _INF)  # +inf: free (never stale)
        self.hist: FloatArray = np.full((n_fields, n_slots, n_frames), _NAN)

    def release_stale(self, t_s: float, window_s: float) -> None:
        """Free the slots of the ids last seen more than ``window_s`` before ``t_s``."""
        stale = np.flatnonzero((t_s - self.last_s) > window_s)
        if stale.size:
            stale = stale[self.owner[stale] >= 0]
            self.slot_of[self.owner[stale]] = -1
            self.owner[stale] = -1
            self.free.extend(stale.tolist())
            self.last_s[stale] = _INF

    def lookup(self, ids: IntArray) -> IntArray:
        """The slots of the distinct interned ``ids`` (free slots taken for new ones)."""
        if ids.size and int(ids.max()) >= self.slot_of.shape[0]:
            size = max(2 * self.slot_of.shape[0], int(ids.max()) + 1)
            pad = np.full(size - self.slot_of.shape[0], -1, dtype=np.int64)
            self.slot_of = np.concatenate([self.slot_of, pad])
        out = self.slot_of[ids]
        for k in np.flatnonzero(out < 0).tolist():
            if not self.free:
                self._grow()
            slot = self.free.pop()
            out[k] = slot
            self.slot_of[ids[k]] = slot
            self.owner[slot] = ids[k]
        return out

    def _grow(self) -> None:
        n = self.owner.shape[0]
        self.owner = np.concatenate([self.owner, np.full(n, -1, dtype=np.int64)])
        self.free.extend(range(2 * n - 1, n - 1, -1))
        self.last_s = np.concatenate([self.last_s, np.full(n, _INF)])
        pad = np.full((self.hist.shape[0], n, self.hist.shape[2]), _NAN)
        self.hist = np.concatenate([self.hist, pad], axis=1)

    def grow_frames(self, order: IntArray) -> None:
        old = self.hist[:, :, order]
        self.hist = np.concatenate([old, np.full_like(old, _NAN)], axis=2)


# Vehicle history fields: centre x, y, cos, sin of heading, half length, half width, bounding
# radius (x and y first and the bounding radius last, as _pet_candidates needs).
_VCX, _VCY, _VC, _VS, _VHX, _VHY, _VRB = range(7)
# Person history fields: x, y, radius (= bounding radius).
_PX, _PY, _PR = range(3)


@dataclass(frozen=True, slots=True)
class _PairGeometry:
    """One sample's geometry: per vehicle (``_v``: centre, heading cos/sin, half length) and
    per listed pair (the pair's vehicle: heading, cos/sin, centre, half length/width, speed;
    its person: centre, radius, heading, speed; the person centre in the car frame rx, ry)."""

    c_v: FloatArray
    s_v: FloatArray
    half_len: FloatArray
    cx_v: FloatArray
    cy_v: FloatArray
    psi: FloatArray
    c: FloatArray
    s: FloatArray
    cx: FloatArray
    cy: FloatArray
    hx: FloatArray
    hy: FloatArray
    v: FloatArray
    px: FloatArray
    py: FloatArray
    r: FloatArray
    phi: FloatArray
    vp: FloatArray
    rx: FloatArray
    ry: FloatArray


def _pair_geometry(
    veh: VehicleSample, per: PersonSample, pv: IntArray, pp: IntArray
) -> _PairGeometry:
    """The current geometry of the vehicles and of the pairs (``pv``, ``pp``)."""
    psi = np.asarray(veh.heading_rad, dtype=np.float64)
    c_v, s_v = np.cos(psi), np.sin(psi)
    half_len = 0.5 * np.asarray(veh.length_m, dtype=np.float64)
    front = np.asarray(veh.front_xy, dtype=np.float64)
    cx_v = front[:, 0] - half_len * c_v
    cy_v = front[:, 1] - half_len * s_v
    c, s = c_v[pv], s_v[pv]
    cx, cy = cx_v[pv], cy_v[pv]
    pxy = np.asarray(per.xy, dtype=np.float64)
    px, py = pxy[pp, 0], pxy[pp, 1]
    dx, dy = px - cx, py - cy
    return _PairGeometry(
        c_v=c_v,
        s_v=s_v,
        half_len=half_len,
        cx_v=cx_v,
        cy_v=cy_v,
        psi=psi[pv],
        c=c,
        s=s,
        cx=cx,
        cy=cy,
        hx=half_len[pv],
        hy=0.5 * np.asarray(veh.width_m, dtype=np.float64)[pv],
        v=np.asarray(veh.speed_mps, dtype=np.float64)[pv],
        px=px,
        py=py,
        r=np.asarray(per.radius_m, dtype=np.float64)[pp],
        phi=np.asarray(per.heading_rad, dtype=np.float64)[pp],
        vp=np.asarray(per.speed_mps, dtype=np.float64)[pp],
        rx=dx * c + dy * s,
        ry=dy * c - dx * s,
    )


class PedestrianSSM:
    """Running surrogate safety measures of every vehicle-person encounter. Ids are interned
    (one integer per vehicle id and per person id, in order of first sight, never reused);
    open encounters are matched by one int64 key per pair, the names kept for the output."""

    def __init__(self, spec: SSMSpec | None = None) -> None:
        self.spec = spec if spec is not None else SSMSpec()
        self._cap = 0
        self._n = 0
        self._f: dict[str, FloatArray] = {}
        self._b: dict[str, BoolArray] = {}
        self._n_act: IntArray = np.zeros(0, dtype=np.int64)
        self._t_act: dict[int, list[float]] = {}
        self._row_key: IntArray = np.zeros(0, dtype=np.int64)
        """Row -> pair key (:data:`_ID_BITS`)."""
        self._vid = _Interner()
        self._pid = _Interner()
        self._open_keys: IntArray = np.zeros(0, dtype=np.int64)
        """The open encounters' pair keys, sorted."""
        self._open_rows: IntArray = np.zeros(0, dtype=np.int64)
        """Their rows, aligned with ``_open_keys``."""
        self._sample_rows: IntArray = np.zeros(0, dtype=np.int64)
        """The last sample's encounter rows, in the order of its pairs."""
        self._closed: list[int] = []
        self._cache: list[Encounter] | None = None
        self._t_last = -_INF
        n_frames = max(4, math.ceil(self.spec.pet_window_s / self.spec.period_s) + 2)
        self._frame_t: FloatArray = np.full(n_frames, _NAN)
        self._head = -1
        self._veh = _Slots(7, n_frames)
        self._per = _Slots(3, n_frames)
        self._grow_rows(256)

    # ---------------------------------------------------------------- bookkeeping
    def _grow_rows(self, cap: int) -> None:
        extra = cap - self._cap
        for name, init in _FLOAT_COLUMNS.items():
            old = self._f.get(name, np.zeros(0))
            self._f[name] = np.concatenate([old, np.full(extra, init)])
        for name in _BOOL_COLUMNS:
            oldb = self._b.get(name, np.zeros(0, dtype=np.bool_))
            self._b[name] = np.concatenate([oldb, np.zeros(extra, dtype=np.bool_)])
        self._n_act = np.concatenate([self._n_act, np.zeros(extra, dtype=np.int64)])
        self._row_key = np.concatenate([self._row_key, np.full(extra, -1, dtype=np.int64)])
        self._cap = cap

    def _new_rows(self, keys: IntArray, t_s: float) -> IntArray:
        """New encounter rows for the pair ``keys`` (in that order), beginning at ``t_s``."""
        cap = self._cap
        while self._n + keys.shape[0] > cap:
            cap *= 2
        if cap > self._cap:
            self._grow_rows(cap)
        rows = np.arange(self._n, self._n + keys.shape[0], dtype=np.int64)
        self._n += keys.shape[0]
        self._row_key[rows] = keys
        self._f["begin"][rows] = t_s
        self._f["end"][rows] = t_s
        return rows

    def _names(self, row: int) -> tuple[str, str]:
        """The (vehicle id, person id) of ``row``."""
        key = int(self._row_key[row])
        return self._vid.names[key >> _ID_BITS], self._pid.names[key & _ID_MASK]

    def _event_row(self, t_s: float, vehicle_id: str, person_id: str) -> int:
        if not math.isfinite(t_s):
            raise ValueError(f"event time must be finite, got {t_s!r}")
        key = (self._vid.add(vehicle_id) << _ID_BITS) | self._pid.add(person_id)
        i = int(np.searchsorted(self._open_keys, key))
        if i < self._open_keys.shape[0] and int(self._open_keys[i]) == key:
            row = int(self._open_rows[i])
        else:
            row = int(self._new_rows(np.array([key], dtype=np.int64), t_s)[0])
            self._open_keys = np.insert(self._open_keys, i, key)
            self._open_rows = np.insert(self._open_rows, i, row)
        self._f["end"][row] = max(self._f["end"][row], t_s)
        return row

    def _close_rows(self, rows: IntArray) -> None:
        if rows.size:
            self._closed.extend(rows.tolist())
            self._cache = None

    # ---------------------------------------------------------------- public API
    def contact_reported(
        self, t_s: float, vehicle_id: str, person_id: str, speed_mps: float
    ) -> None:
        """A collision SUMO reported: marks the open encounter of the pair (opens one if none);
        the first report of an encounter is kept."""
        row = self._event_row(t_s, vehicle_id, person_id)
        if not self._b["sumo_contact"][row]:
            self._b["sumo_contact"][row] = True
            self._f["t_sumo"][row] = t_s
            self._f["sumo_v"][row] = speed_mps

    def activation(self, t_s: float, vehicle_id: str, person_id: str) -> None:
        """The vehicle's automatic brake triggered for the person (opens an encounter if none)."""
        row = self._event_row(t_s, vehicle_id, person_id)
        self._n_act[row] += 1
        self._t_act.setdefault(row, []).append(float(t_s))

    def close(self, t_s: float | None = None) -> None:
        """End every open encounter at its last sample (or event) time; ``t_s``, the end of the
        run, must not be before the last sample."""
        if t_s is not None and not t_s >= self._t_last:
            raise ValueError(f"close time {t_s!r} is before the last sample {self._t_last!r}")
        self._close_rows(np.sort(self._open_rows))
        self._open_rows = np.zeros(0, dtype=np.int64)

    def sample(
        self,
        t_s: float,
        veh: VehicleSample,
        per: PersonSample,
        pair_veh: npt.NDArray[np.int64],
        pair_per: npt.NDArray[np.int64],
        equipped: Collection[str] = (),
    ) -> None:
        """Add one sample: the (vehicle index, person index) pairs within range at ``t_s``."""
        if not math.isfinite(t_s) or t_s <= self._t_last:
            raise ValueError(f"sample time {t_s!r} must be finite and after {self._t_last!r}")
        pv = np.asarray(pair_veh, dtype=np.int64).reshape(-1)
        pp = np.asarray(pair_per, dtype=np.int64).reshape(-1)
        _check_sample(veh, per, pv, pp)
        vint, pint = self._vid.ints(veh.ids), self._pid.ints(per.ids)
        keys = (vint[pv] << _ID_BITS) | pint[pp]
        order = np.argsort(keys, kind="stable")
        if keys.size and bool((np.diff(keys[order]) == 0).any()):
            raise ValueError("a (vehicle, person) pair is listed twice")
        self._t_last = t_s
        rows = self._pair_rows(t_s, keys, order)
        if equipped:
            eq = equipped if isinstance(equipped, set | frozenset | dict) else set(equipped)
            eq_v = np.fromiter((v in eq for v in veh.ids), dtype=np.bool_, count=len(veh.ids))
            self._b["equipped"][rows] |= eq_v[pv]
        g = _pair_geometry(veh, per, pv, pp)
        d_now = rect_signed_distance(g.rx, g.ry, g.hx, g.hy) - g.r
        self._update_min_distance(t_s, rows, g)
        self._update_ttc_drac(t_s, rows, g)
        slots = self._update_pet(t_s, rows, g, vint, pint, pv, pp, d_now)
        self._write_frame(t_s, g, veh, per, *slots)

    def _pair_rows(self, t_s: float, keys: IntArray, order: IntArray) -> IntArray:
        """The encounter rows of the pair ``keys`` (``order`` sorts them): the open ones
        matched by binary search, new ones opened (in the listed order), open ones not listed
        closed; their end time set to ``t_s``."""
        open_keys, open_rows = self._open_keys, self._open_rows
        rows = np.empty(keys.shape[0], dtype=np.int64)
        found = np.zeros(keys.shape[0], dtype=np.bool_)
        matched = np.zeros(open_keys.shape[0], dtype=np.bool_)
        if open_keys.size and keys.size:
            pos = np.minimum(np.searchsorted(open_keys, keys), open_keys.shape[0] - 1)
            found = open_keys[pos] == keys
            rows[found] = open_rows[pos[found]]
            matched[pos[found]] = True
        new = ~found
        if new.any():
            rows[new] = self._new_rows(keys[new], t_s)
        self._close_rows(np.sort(open_rows[~matched]))
        self._open_keys, self._open_rows = keys[order], rows[order]
        self._sample_rows = rows
        end = self._f["end"]
        end[rows] = np.maximum(end[rows], t_s)
        return rows

    def _set_where(
        self,
        rows: IntArray,
        upd: BoolArray,
        t_s: float,
        t_column: str,
        values: Mapping[str, FloatArray],
    ) -> None:
        """For the pairs ``rows[upd]``: a new extreme found at ``t_s``, the time into column
        ``t_column`` and the pairs' ``values`` (one per pair) into their columns."""
        if upd.any():
            u = rows[upd]
            self._f[t_column][u] = t_s
            for name, value in values.items():
                self._f[name][u] = value[upd]

    def _update_min_distance(self, t_s: float, rows: IntArray, g: _PairGeometry) -> None:
        """Minimum distance along the segment from the previous sample, and contact; then the
        current sample becomes the pairs' previous one."""
        f, b = self._f, self._b
        rx, ry, hx, hy, r, v, px, py = g.rx, g.ry, g.hx, g.hy, g.r, g.v, g.px, g.py
        has_prev = np.isfinite(f["prev_rx"][rows])
        ax = np.where(has_prev, f["prev_rx"][rows], rx)
        ay = np.where(has_prev, f["prev_ry"][rows], ry)
        t0 = np.where(has_prev, f["prev_t"][rows], t_s)
        v0 = np.where(has_prev, f["prev_v"][rows], v)
        px0 = np.where(has_prev, f["prev_px"][rows], px)
        py0 = np.where(has_prev, f["prev_py"][rows], py)
        seg_d, seg_s = _segment_min(ax, ay, rx, ry, hx, hy)
        seg_d = seg_d - r
        upd = seg_d < f["min_d"][rows]
        if upd.any():
            u, su = rows[upd], seg_s[upd]
            f["min_d"][u] = seg_d[upd]
            f["t_min_d"][u] = t0[upd] + su * (t_s - t0[upd])
            f["min_d_x"][u] = px0[upd] + su * (px[upd] - px0[upd])
            f["min_d_y"][u] = py0[upd] + su * (py[upd] - py0[upd])
        new_contact = (seg_d <= 0.0) & ~b["contact"][rows]
        if new_contact.any():
            k = np.flatnonzero(new_contact)
            s_c = _rounded_entry(ax[k], ay[k], rx[k], ry[k], hx[k], hy[k], r[k])
            s_c = np.where(np.isfinite(s_c), s_c, seg_s[k])
            u = rows[k]
            b["contact"][u] = True
            f["t_contact"][u] = t0[k] + s_c * (t_s - t0[k])
            f["impact_v"][u] = v0[k] + s_c * (v[k] - v0[k])
        f["prev_rx"][rows], f["prev_ry"][rows] = rx, ry
        f["prev_t"][rows], f["prev_v"][rows] = t_s, v
        f["prev_px"][rows], f["prev_py"][rows] = px, py

    def _update_ttc_drac(self, t_s: float, rows: IntArray, g: _PairGeometry) -> None:
        """TTC and DRAC at constant velocities, in the car frame."""
        f = self._f
        v, px, py, r = g.v, g.px, g.py, g.r
        rel = g.phi - g.psi
        vx = g.vp * np.cos(rel) - v
        vy = g.vp * np.sin(rel)
        ttc, front_entry = _box_entry(g.rx, g.ry, vx, vy, g.hx + r, g.hy + r, self.spec.horizon_s)
        upd = ttc < f["min_ttc"][rows]
        values = {"min_ttc": ttc, "ttc_x": px, "ttc_y": py, "ttc_v": v}
        self._set_where(rows, upd, t_s, "t_min_ttc", values)
        with np.errstate(divide="ignore", invalid="ignore"):
            drac = np.where(front_entry & (ttc > 0.0), v / (2.0 * ttc), _NAN)
        old = f["max_drac"][rows]
        upd = np.isfinite(drac) & (np.isnan(old) | (drac > old))
        values = {"max_drac": drac, "drac_x": px, "drac_y": py, "drac_v": v}
        self._set_where(rows, upd, t_s, "t_drac", values)

    def _update_pet(
        self,
        t_s: float,
        rows: IntArray,
        g: _PairGeometry,
        vint: IntArray,
        pint: IntArray,
        pv: IntArray,
        pp: IntArray,
        d_now: FloatArray,
    ) -> tuple[IntArray, IntArray, IntArray, IntArray]:
        """PET against the history (the current frame is written afterwards); ``vint`` and
        ``pint`` are the sample's interned vehicle and person ids. Returns the sample's
        vehicle slots and indices, then its person slots and indices."""
        f = self._f
        px, py, r = g.px, g.py, g.r
        window = self.spec.pet_window_s
        self._veh.release_stale(t_s, window)
        self._per.release_stale(t_s, window)
        uv, inv_v = np.unique(pv, return_inverse=True)
        up, inv_p = np.unique(pp, return_inverse=True)
        slot_uv = self._veh.lookup(vint[uv])
        slot_up = self._per.lookup(pint[up])
        sv, sp = slot_uv[inv_v], slot_up[inv_p]
        pet = np.where(d_now <= 0.0, 0.0, _INF)
        pet_x, pet_y = px.copy(), py.copy()
        with np.errstate(invalid="ignore"):
            age = t_s - self._frame_t
            age = np.where((age <= window) & (age > 0.0), age, _INF)
        if rows.size and np.isfinite(age).any():
            # (a) the person now inside the vehicle's earlier footprints
            cand, k = _pet_candidates(
                self._veh.hist, sv, age, px, py, r, _pet_hit_footprint(px, py, r)
            )
            better = cand < pet
            pet = np.where(better, cand, pet)
            # (b) the vehicle now over the person's earlier positions
            cand, k = _pet_candidates(
                self._per.hist,
                sp,
                age,
                g.cx,
                g.cy,
                np.hypot(g.hx, g.hy),
                _pet_hit_position(g.cx, g.cy, g.c, g.s, g.hx, g.hy),
            )
            better = cand < pet
            if better.any():
                i = np.flatnonzero(better)
                pet[i] = cand[i]
                pet_x[i] = self._per.hist[_PX, sp[i], k[i]]
                pet_y[i] = self._per.hist[_PY, sp[i], k[i]]
        upd = pet < f["pet"][rows]
        self._set_where(rows, upd, t_s, "t_pet", {"pet": pet, "pet_x": pet_x, "pet_y": pet_y})
        return slot_uv, uv, slot_up, up

    def _write_frame(
        self,
        t_s: float,
        g: _PairGeometry,
        veh: VehicleSample,
        per: PersonSample,
        slot_v: IntArray,
        iv: IntArray,
        slot_p: IntArray,
        ip: IntArray,
    ) -> None:
        """The sample's footprints (vehicles ``iv`` into ``slot_v``) and person positions
        (``ip`` into ``slot_p``) as the newest PET history frame."""
        cx_v, cy_v, c_v, s_v, half_len = g.cx_v, g.cy_v, g.c_v, g.s_v, g.half_len
        n_frames = self._frame_t.shape[0]
        nxt = (self._head + 1) % n_frames
        if t_s - self._frame_t[nxt] <= self.spec.pet_window_s:  # still needed: more frames
            order = (np.arange(n_frames, dtype=np.int64) + nxt) % n_frames
            self._frame_t = np.concatenate([self._frame_t[order], np.full(n_frames, _NAN)])
            self._veh.grow_frames(order)
            self._per.grow_frames(order)
            nxt = n_frames
        hv = self._veh.hist
        hv[:, :, nxt] = _NAN
        half_w = 0.5 * np.asarray(veh.width_m, dtype=np.float64)[iv]
        hv[_VCX, slot_v, nxt] = cx_v[iv]
        hv[_VCY, slot_v, nxt] = cy_v[iv]
        hv[_VC, slot_v, nxt] = c_v[iv]
        hv[_VS, slot_v, nxt] = s_v[iv]
        hv[_VHX, slot_v, nxt] = half_len[iv]
        hv[_VHY, slot_v, nxt] = half_w
        hv[_VRB, slot_v, nxt] = np.hypot(half_len[iv], half_w)
        hp = self._per.hist
        hp[:, :, nxt] = _NAN
        pxy = np.asarray(per.xy, dtype=np.float64)
        hp[_PX, slot_p, nxt] = pxy[ip, 0]
        hp[_PY, slot_p, nxt] = pxy[ip, 1]
        hp[_PR, slot_p, nxt] = np.asarray(per.radius_m, dtype=np.float64)[ip]
        self._veh.last_s[slot_v] = t_s
        self._per.last_s[slot_p] = t_s
        self._frame_t[nxt] = t_s
        self._head = nxt

    # ---------------------------------------------------------------- output
    @property
    def encounters(self) -> list[Encounter]:
        """The closed encounters, sorted by (begin_s, ego, foe)."""
        if self._cache is None:
            rows = sorted(
                self._closed,
                key=lambda row: (float(self._f["begin"][row]), *self._names(row), row),
            )
            self._cache = [self._encounter(row) for row in rows]
        return list(self._cache)

    def _encounter(self, row: int) -> Encounter:
        f, b = self._f, self._b

        def g(name: str) -> float:
            return float(f[name][row])

        ego, foe = self._names(row)
        return Encounter(
            ego=ego,
            foe=foe,
            begin_s=g("begin"),
            end_s=g("end"),
            min_distance_m=g("min_d"),
            t_min_distance_s=g("t_min_d"),
            min_distance_xy=(g("min_d_x"), g("min_d_y")),
            min_ttc_s=g("min_ttc"),
            t_min_ttc_s=g("t_min_ttc"),
            min_ttc_xy=(g("ttc_x"), g("ttc_y")),
            min_ttc_speed_mps=g("ttc_v"),
            max_drac_mps2=g("max_drac"),
            t_max_drac_s=g("t_drac"),
            max_drac_xy=(g("drac_x"), g("drac_y")),
            max_drac_speed_mps=g("drac_v"),
            pet_s=g("pet"),
            t_pet_s=g("t_pet"),
            pet_xy=(g("pet_x"), g("pet_y")),
            contact=bool(b["contact"][row]),
            t_contact_s=g("t_contact"),
            impact_speed_mps=g("impact_v"),
            sumo_contact=bool(b["sumo_contact"][row]),
            t_sumo_contact_s=g("t_sumo"),
            sumo_impact_speed_mps=g("sumo_v"),
            activations=int(self._n_act[row]),
            t_activations_s=list(self._t_act.get(row, [])),
            equipped=bool(b["equipped"][row]),
        )

    def table(self) -> pd.DataFrame:
        """One row per closed encounter plus a ``conflict`` column; positions as ``_x_m`` and
        ``_y_m`` columns, brake activation times as one space-separated string."""
        columns: dict[str, list[object]] = {}
        for enc in self.encounters:
            for f in fields(Encounter):
                value = getattr(enc, f.name)
                if f.name.endswith("_xy"):
                    stem = f.name[:-3]
                    columns.setdefault(f"{stem}_x_m", []).append(value[0])
                    columns.setdefault(f"{stem}_y_m", []).append(value[1])
                elif f.name == "t_activations_s":
                    text = " ".join(CSV_FLOAT_FORMAT % t for t in value)
                    columns.setdefault(f.name, []).append(text)
                else:
                    columns.setdefault(f.name, []).append(value)
            columns.setdefault("conflict", []).append(enc.conflict(self.spec))
        if not columns:
            names: list[str] = []
            for f in fields(Encounter):
                if f.name.endswith("_xy"):
                    names += [f"{f.name[:-3]}_x_m", f"{f.name[:-3]}_y_m"]
                else:
                    names.append(f.name)
            return pd.DataFrame(columns=[*names, "conflict"])
        return pd.DataFrame(columns)

    def write_csv(self, path: Path) -> Path:
        """Write :meth:`table` as CSV (4 decimals, ``inf``, ``NA``) and return the path."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        self.table().to_csv(
            path, index=False, lineterminator="\n", float_format=CSV_FLOAT_FORMAT, na_rep="NA"
        )
        return path

    def write_xml(self, path: Path) -> Path:
        """Write the conflicts as a SUMO-SSM-like ``<SSMLog>`` and return the path."""
        root = ET.Element("SSMLog")
        for enc in self.encounters:
            if enc.conflict(self.spec):
                root.append(_conflict_element(enc))
        ET.indent(root, space="    ")
        text = ET.tostring(root, encoding="unicode")
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", encoding="utf-8", newline="\n") as out:
            out.write('<?xml version="1.0" encoding="UTF-8"?>\n')
            out.write(text + "\n")
        return path


def _fmt(value: float) -> str:
    return f"{value:.{XML_DECIMALS}f}" if math.isfinite(value) else "NA"


def _fmt_xy(xy: tuple[float, float]) -> str:
    return f"{_fmt(xy[0])},{_fmt(xy[1])}" if all(map(math.isfinite, xy)) else "NA"


def _conflict_element(enc: Encounter) -> ET.Element:
    el = ET.Element(
        "conflict",
        begin=_fmt(enc.begin_s),
        end=_fmt(enc.end_s),
        ego=enc.ego,
        foe=enc.foe,
        equipped="1" if enc.equipped else "0",
    )
    ttc_ok = math.isfinite(enc.min_ttc_s)
    ET.SubElement(
        el,
        "minTTC",
        time=_fmt(enc.t_min_ttc_s if ttc_ok else _NAN),
        position=_fmt_xy(enc.min_ttc_xy) if ttc_ok else "NA",
        value=_fmt(enc.min_ttc_s),
        speed=_fmt(enc.min_ttc_speed_mps if ttc_ok else _NAN),
    )
    ET.SubElement(
        el,
        "maxDRAC",
        time=_fmt(enc.t_max_drac_s),
        position=_fmt_xy(enc.max_drac_xy),
        value=_fmt(enc.max_drac_mps2),
        speed=_fmt(enc.max_drac_speed_mps),
    )
    ET.SubElement(
        el, "PET", time=_fmt(enc.t_pet_s), position=_fmt_xy(enc.pet_xy), value=_fmt(enc.pet_s)
    )
    ET.SubElement(
        el,
        "minDistance",
        time=_fmt(enc.t_min_distance_s),
        position=_fmt_xy(enc.min_distance_xy),
        value=_fmt(enc.min_distance_m),
    )
    if enc.contact or enc.sumo_contact:
        ET.SubElement(
            el,
            "contact",
            time=_fmt(enc.t_contact_s),
            speed=_fmt(enc.impact_speed_mps),
            sumoTime=_fmt(enc.t_sumo_contact_s),
            sumoSpeed=_fmt(enc.sumo_impact_speed_mps),
        )
    ET.SubElement(
        el,
        "brakeActivations",
        value=str(enc.activations),
        times=" ".join(_fmt(t) for t in enc.t_activations_s),
    )
    return el


def _check_sample(veh: VehicleSample, per: PersonSample, pv: IntArray, pp: IntArray) -> None:
    """Shapes, finiteness, unique ids and pair indices in range of one sample (ValueError;
    pairs listed twice are found by :meth:`PedestrianSSM.sample`)."""
    n_v, n_p = len(veh.ids), len(per.ids)
    # every array field, in declaration order: (N, 2) for positions, (N,) for the rest
    columns = [
        (f"{kind} {f.name}", getattr(sample, f.name), (n, 2) if f.name.endswith("xy") else (n,))
        for kind, sample, n in (("vehicle", veh, n_v), ("person", per, n_p))
        for f in fields(sample)
        if f.name != "ids"
    ]
    for name, arr, want in columns:
        got = np.shape(arr)
        if got != want:
            raise ValueError(f"{name} has shape {got}, expected {want}")
    for name, arr, _ in columns:
        if not np.isfinite(arr).all():
            raise ValueError(f"{name} is not finite")
    if len(set(veh.ids)) != n_v or len(set(per.ids)) != n_p:
        raise ValueError("vehicle and person ids must be unique")
    if pv.shape != pp.shape:
        raise ValueError(f"pair_veh {pv.shape} and pair_per {pp.shape} differ in shape")
    if pv.size and (pv.min() < 0 or pv.max() >= n_v or pp.min() < 0 or pp.max() >= n_p):
        raise ValueError("pair index out of range")
