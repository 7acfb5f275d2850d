"""IWB's outputs in SUMO's own formats (docs/native.md "Outputs").

- :class:`RecordingSSM`: the pedestrian SSM (:mod:`iwb.core.ssm`) that also keeps per-encounter
  trajectories (optional) and reports each computed contact once, at the sample that finds it.
- :func:`write_ssmlog`: the encounters as SUMO's ``SSMLog`` (its ssm device's output).
- :func:`write_collisions`: contacts as SUMO's ``--collision-output``.
- :func:`write_iwbinfo`: one ``iwbinfo`` per equipped vehicle, in the spirit of ``tripinfo``.

Each writer picks the format from the file name: ``.xml``, ``.csv`` or ``.parquet``
(:mod:`iwb.native.tables`; any other ending is a ConfigError).

**Encounter types** (SUMO's ``EncounterType`` codes; SUMO defines them for two vehicles on
lanes, none for a person). A person whose straight-line path enters the car's path is the
crossing situation: each sample is ``9`` (CROSSING) when its TTC is finite, ``111``
(COLLISION) when the footprints touch at the sample (distance <= 0) and ``0``
(NOCONFLICT_AHEAD) otherwise. The undifferentiated ``9`` is used rather than 10/11
(CROSSING_LEADER/FOLLOWER): in the TTC model both reach the contact point at the same instant,
so neither leads. ``minTTC`` has type ``111`` when its value is 0 (already touching; SUMO also
writes 111 with TTC 0), else ``9``; ``maxDRAC`` has ``9`` (DRAC needs a finite TTC > 0);
``PET`` has ``111`` when it is 0 (footprints overlap) and else ``16``
(BOTH_ENTERED_CONFLICT_AREA: at the sample that finds it the second road user is in the area
the first one occupied and has left).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple, Protocol

import numpy as np
import numpy.typing as npt

# The per-sample TTC and DRAC use iwb.core.ssm's own helpers so that they are its very
# definitions (docs/fleet.md section 2), not a second implementation that could drift.
from iwb.core.geometry import rect_signed_distance
from iwb.core.params import ConfigError
from iwb.core.ssm import (
    Encounter,
    PedestrianSSM,
    PersonSample,
    SSMSpec,
    VehicleSample,
    _box_entry,
    _pair_geometry,
)
from iwb.core.state import FloatArray
from iwb.native.tables import (
    SUMO_XSI,
    Column,
    Document,
    Element,
    flat_columns,
    flat_element,
    fmt,
    fmt_xy,
    number,
    text,
    write_document,
)

if TYPE_CHECKING:
    from iwb.sumo.pipeline import EquippedVehicle

TYPE_NOCONFLICT_AHEAD = 0
TYPE_CROSSING = 9
TYPE_BOTH_ENTERED_CONFLICT_AREA = 16
TYPE_COLLISION = 111
SSM_MEASURES = ("TTC", "DRAC", "PET", "BR")
"""The measures :func:`write_ssmlog` writes (SUMO's SGAP, TGAP, MDRAC and PPET concern a
leader vehicle or a lane and are not defined for a person)."""

EncounterKey = tuple[str, str, float]
"""(ego vehicle id, foe person id, begin_s) of an encounter."""
XY = tuple[float, float]


class Contact(NamedTuple):
    """A computed contact, reported at the sample that found it (times s, speeds m/s). ``t_s``
    and ``vehicle_speed_mps`` are the encounter's contact time and impact speed (interpolated
    between the samples, :class:`iwb.core.ssm.Encounter`), ``person_speed_mps`` the person's
    speed at the sample."""

    t_s: float
    vehicle_id: str
    person_id: str
    vehicle_speed_mps: float
    person_speed_mps: float


@dataclass(frozen=True, slots=True)
class Trajectory:
    """One encounter's samples: time [s], encounter type (module docstring), the car's front
    bumper centre and velocity vector, the person's centre and velocity vector [m, m/s], TTC [s]
    (inf: none) and DRAC [m/s^2] (NaN: undefined), as :mod:`iwb.core.ssm` defines them."""

    time_s: tuple[float, ...] = ()
    type_code: tuple[int, ...] = ()
    ego_xy: tuple[XY, ...] = ()
    ego_v: tuple[XY, ...] = ()
    foe_xy: tuple[XY, ...] = ()
    foe_v: tuple[XY, ...] = ()
    ttc_s: tuple[float, ...] = ()
    drac_mps2: tuple[float, ...] = ()


@dataclass(slots=True)
class _Track:
    time_s: list[float] = field(default_factory=list)
    type_code: list[int] = field(default_factory=list)
    ego_xy: list[XY] = field(default_factory=list)
    ego_v: list[XY] = field(default_factory=list)
    foe_xy: list[XY] = field(default_factory=list)
    foe_v: list[XY] = field(default_factory=list)
    ttc_s: list[float] = field(default_factory=list)
    drac_mps2: list[float] = field(default_factory=list)

    def frozen(self) -> Trajectory:
        return Trajectory(
            tuple(self.time_s),
            tuple(self.type_code),
            tuple(self.ego_xy),
            tuple(self.ego_v),
            tuple(self.foe_xy),
            tuple(self.foe_v),
            tuple(self.ttc_s),
            tuple(self.drac_mps2),
        )


def sample_measures(
    spec: SSMSpec,
    veh: VehicleSample,
    per: PersonSample,
    pv: npt.NDArray[np.int64],
    pp: npt.NDArray[np.int64],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per listed pair at one sample: TTC [s] (inf: none), DRAC [m/s^2] (NaN: undefined) and
    distance [m] (<= 0: touching), with the definitions of :mod:`iwb.core.ssm`."""
    g = _pair_geometry(veh, per, pv, pp)
    rel = g.phi - g.psi
    vx = g.vp * np.cos(rel) - g.v
    vy = g.vp * np.sin(rel)
    ttc, front_entry = _box_entry(g.rx, g.ry, vx, vy, g.hx + g.r, g.hy + g.r, spec.horizon_s)
    with np.errstate(divide="ignore", invalid="ignore"):
        drac = np.where(front_entry & (ttc > 0.0), g.v / (2.0 * ttc), math.nan)
    d_now = rect_signed_distance(g.rx, g.ry, g.hx, g.hy) - g.r
    return ttc, drac, d_now


class RecordingSSM(PedestrianSSM):
    """:class:`iwb.core.ssm.PedestrianSSM` that reports new contacts after each sample
    (:meth:`new_contacts`), keeps the car's speed where each PET was found
    (:attr:`pet_speeds`) and, with ``trajectories``, every sample of every encounter
    (:attr:`trajectories`). Without trajectories the extra memory is one number per encounter
    with a PET and one per contact."""

    def __init__(
        self, spec: SSMSpec | None = None, *, trajectories: bool = False, series: bool = False
    ) -> None:
        super().__init__(spec)
        self.record_trajectories = trajectories
        self.record_series = series
        self._series: dict[str, tuple[list[float], list[float], list[XY]]] = {}
        self._tracks: dict[int, _Track] = {}
        self._pet_v: dict[int, float] = {}
        self._reported: set[int] = set()
        self._new: list[Contact] = []

    def sample(
        self,
        t_s: float,
        veh: VehicleSample,
        per: PersonSample,
        pair_veh: npt.NDArray[np.int64],
        pair_per: npt.NDArray[np.int64],
        equipped: Collection[str] = (),
    ) -> None:
        """:meth:`PedestrianSSM.sample`, then the recordings of this sample."""
        self._new = []
        super().sample(t_s, veh, per, pair_veh, pair_per, equipped)
        if self.record_series:
            self._record_series(t_s, veh)
        pv = np.asarray(pair_veh, dtype=np.int64).reshape(-1)
        pp = np.asarray(pair_per, dtype=np.int64).reshape(-1)
        # the parent keeps the listed pairs' encounter rows, in pair order
        rows = self._sample_rows.tolist()
        if not rows:
            return
        f, b = self._f, self._b
        v = np.asarray(veh.speed_mps, dtype=np.float64)
        vp = np.asarray(per.speed_mps, dtype=np.float64)
        for k, row in enumerate(rows):
            if f["t_pet"][row] == t_s:
                self._pet_v[row] = float(v[pv[k]])
            if b["contact"][row] and row not in self._reported:
                self._reported.add(row)
                self._new.append(
                    Contact(
                        float(f["t_contact"][row]),
                        veh.ids[pv[k]],
                        per.ids[pp[k]],
                        float(f["impact_v"][row]),
                        float(vp[pp[k]]),
                    )
                )
        if self.record_trajectories:
            self._record_tracks(t_s, rows, veh, per, pv, pp)

    def _record_tracks(
        self,
        t_s: float,
        rows: list[int],
        veh: VehicleSample,
        per: PersonSample,
        pv: npt.NDArray[np.int64],
        pp: npt.NDArray[np.int64],
    ) -> None:
        ttc, drac, d_now = sample_measures(self.spec, veh, per, pv, pp)
        front = np.asarray(veh.front_xy, dtype=np.float64)
        psi = np.asarray(veh.heading_rad, dtype=np.float64)
        v = np.asarray(veh.speed_mps, dtype=np.float64)
        pxy = np.asarray(per.xy, dtype=np.float64)
        phi = np.asarray(per.heading_rad, dtype=np.float64)
        vp = np.asarray(per.speed_mps, dtype=np.float64)
        for k, row in enumerate(rows):
            i, j = int(pv[k]), int(pp[k])
            tr = self._tracks.setdefault(row, _Track())
            tr.time_s.append(float(t_s))
            if d_now[k] <= 0.0:
                tr.type_code.append(TYPE_COLLISION)
            elif math.isfinite(ttc[k]):
                tr.type_code.append(TYPE_CROSSING)
            else:
                tr.type_code.append(TYPE_NOCONFLICT_AHEAD)
            tr.ego_xy.append((float(front[i, 0]), float(front[i, 1])))
            tr.ego_v.append((float(v[i] * math.cos(psi[i])), float(v[i] * math.sin(psi[i]))))
            tr.foe_xy.append((float(pxy[j, 0]), float(pxy[j, 1])))
            tr.foe_v.append((float(vp[j] * math.cos(phi[j])), float(vp[j] * math.sin(phi[j]))))
            tr.ttc_s.append(float(ttc[k]))
            tr.drac_mps2.append(float(drac[k]))

    def _record_series(self, t_s: float, veh: VehicleSample) -> None:
        front = np.asarray(veh.front_xy, dtype=np.float64).tolist()
        for vid, v, xy in zip(veh.ids, veh.speed_mps.tolist(), front, strict=True):
            times, speeds, where = self._series.setdefault(vid, ([], [], []))
            times.append(float(t_s))
            speeds.append(float(v))
            where.append((float(xy[0]), float(xy[1])))

    @property
    def series(self) -> dict[str, EgoSeries]:
        """With ``series``: every sampled vehicle's times, speeds and positions (SUMO's global
        measures, :func:`write_ssmlog`)."""
        return {vid: EgoSeries(t, v, xy) for vid, (t, v, xy) in self._series.items()}

    def new_contacts(self) -> list[Contact]:
        """The contacts first found by the last :meth:`sample` (each contact is reported once)."""
        return list(self._new)

    def _key(self, row: int) -> EncounterKey:
        ego, foe = self._names(row)
        return ego, foe, float(self._f["begin"][row])

    @property
    def trajectories(self) -> dict[EncounterKey, Trajectory]:
        """The closed encounters' trajectories (empty ones without trajectories or samples)."""
        return {
            self._key(row): (self._tracks[row].frozen() if row in self._tracks else Trajectory())
            for row in self._closed
        }

    @property
    def pet_speeds(self) -> dict[EncounterKey, float]:
        """The car's speed [m/s] at the sample where each closed encounter's PET was found."""
        return {self._key(row): self._pet_v[row] for row in self._closed if row in self._pet_v}


# ---------------------------------------------------------------- SSMLog
@dataclass(frozen=True, slots=True)
class EgoSeries:
    """One SSM-equipped vehicle's samples for SUMO's global measures: times [s], speeds [m/s]
    and front bumper positions [m]."""

    time_s: Sequence[float]
    speed_mps: Sequence[float]
    xy: Sequence[XY]


def brake_rates(time_s: Sequence[float], speed_mps: Sequence[float]) -> list[float]:
    """SUMO's braking rate BR [m/s^2] per sample: ``max(-a, 0)`` with ``a`` the speed change
    since the previous sample over its time step (SUMO's acceleration of the last step); 0 at
    the first sample."""
    out = [0.0] * len(speed_mps)
    for k in range(1, len(speed_mps)):
        dt = time_s[k] - time_s[k - 1]
        if dt > 0.0:
            br = -(speed_mps[k] - speed_mps[k - 1]) / dt
            out[k] = br if br > 0.0 else 0.0  # as SUMO's MAX2: never -0.0
    return out


_EXTREME_ATTRS = ("time", "position", "type", "value", "speed")
_TRAJECTORY_TAGS = (
    "timeSpan",
    "typeSpan",
    "egoPosition",
    "egoVelocity",
    "foePosition",
    "foeVelocity",
    "conflictPoint",
)


def ssm_columns(measures: Sequence[str], trajectories: bool) -> tuple[Column, ...]:
    """The SSMLog table schema, in SUMO's element order (conflict, then globalMeasures)."""
    cols = [Column(("conflict",), "begin", "float"), Column(("conflict",), "end", "float")]
    cols += [Column(("conflict",), "ego"), Column(("conflict",), "foe")]
    if trajectories:
        cols += [Column(("conflict", tag), "values") for tag in _TRAJECTORY_TAGS]
    for measure, tag in (("TTC", "minTTC"), ("DRAC", "maxDRAC"), ("PET", "PET")):
        if measure in measures:
            if trajectories and measure != "PET":
                cols.append(Column(("conflict", f"{measure}Span"), "values"))
            cols += [Column(("conflict", tag), a) for a in _EXTREME_ATTRS]
    if "BR" in measures:
        cols.append(Column(("globalMeasures",), "ego"))
        cols += [Column(("globalMeasures", t), "values") for t in ("timeSpan", "BRSpan")]
        cols.append(Column(("globalMeasures", "maxBR"), "time", "float"))
        cols.append(Column(("globalMeasures", "maxBR"), "position"))
        cols.append(Column(("globalMeasures", "maxBR"), "value", "float"))
    return tuple(cols)


def _values(tag: str, items: Iterable[str]) -> Element:
    return Element(tag, (text("values", " ".join(items)),))


def _extreme(tag: str, t_s: float, xy: XY, code: int, value: float, speed: float) -> Element:
    """minTTC / maxDRAC / PET as SUMO writes them (every attribute NA when undefined)."""
    if not math.isfinite(value):
        return Element(tag, tuple(text(a, "NA") for a in _EXTREME_ATTRS))
    vals = (fmt(t_s), fmt_xy(xy), str(code), fmt(value), fmt(speed))
    return Element(tag, tuple(text(a, s) for a, s in zip(_EXTREME_ATTRS, vals, strict=True)))


def _trajectory_elements(tr: Trajectory) -> list[Element]:
    # the conflict point is the person's position where a TTC exists (minTTC's position)
    cps = (
        fmt_xy(xy) if math.isfinite(t) else "NA" for xy, t in zip(tr.foe_xy, tr.ttc_s, strict=True)
    )
    return [
        _values("timeSpan", map(fmt, tr.time_s)),
        _values("typeSpan", map(str, tr.type_code)),
        _values("egoPosition", map(fmt_xy, tr.ego_xy)),
        _values("egoVelocity", map(fmt_xy, tr.ego_v)),
        _values("foePosition", map(fmt_xy, tr.foe_xy)),
        _values("foeVelocity", map(fmt_xy, tr.foe_v)),
        _values("conflictPoint", cps),
    ]


def _conflict(
    enc: Encounter, measures: Sequence[str], tr: Trajectory | None, pet_speed: float
) -> Element:
    children = _trajectory_elements(tr) if tr is not None else []
    if "TTC" in measures:
        if tr is not None:
            children.append(_values("TTCSpan", map(fmt, tr.ttc_s)))
        code = TYPE_COLLISION if enc.min_ttc_s == 0.0 else TYPE_CROSSING
        children.append(
            _extreme(
                "minTTC",
                enc.t_min_ttc_s,
                enc.min_ttc_xy,
                code,
                enc.min_ttc_s,
                enc.min_ttc_speed_mps,
            )
        )
    if "DRAC" in measures:
        if tr is not None:
            # SUMO writes NA for a DRAC of exactly 0 in the span
            children.append(
                _values("DRACSpan", (fmt(d) if d != 0.0 else "NA" for d in tr.drac_mps2))
            )
        children.append(
            _extreme(
                "maxDRAC",
                enc.t_max_drac_s,
                enc.max_drac_xy,
                TYPE_CROSSING,
                enc.max_drac_mps2,
                enc.max_drac_speed_mps,
            )
        )
    if "PET" in measures:
        code = TYPE_COLLISION if enc.pet_s == 0.0 else TYPE_BOTH_ENTERED_CONFLICT_AREA
        children.append(_extreme("PET", enc.t_pet_s, enc.pet_xy, code, enc.pet_s, pet_speed))
    attrs = (number("begin", enc.begin_s), number("end", enc.end_s))
    return Element(
        "conflict", (*attrs, text("ego", enc.ego), text("foe", enc.foe)), tuple(children)
    )


def _global_measures(ego: str, series: EgoSeries) -> Element:
    br = brake_rates(series.time_s, series.speed_mps)
    children = [_values("timeSpan", map(fmt, series.time_s)), _values("BRSpan", map(fmt, br))]
    best = 0
    for k, value in enumerate(br):
        if value > br[best]:
            best = k
    if br and br[best] > 0.0:  # SUMO omits maxBR when the vehicle never braked
        t, xy = series.time_s[best], series.xy[best]
        attrs = (number("time", t), text("position", fmt_xy(xy)), number("value", br[best]))
        children.append(Element("maxBR", attrs))
    return Element("globalMeasures", (text("ego", ego),), tuple(children))


def _is_conflict(enc: Encounter, spec: SSMSpec, measures: Sequence[str]) -> bool:
    """A contact, or a requested measure beyond its threshold (strict, as SUMO)."""
    return (
        enc.contact
        or enc.sumo_contact
        or ("TTC" in measures and enc.min_ttc_s < spec.ttc_threshold_s)
        or ("DRAC" in measures and enc.max_drac_mps2 > spec.drac_threshold_mps2)
        or ("PET" in measures and enc.pet_s < spec.pet_threshold_s)
    )


def write_ssmlog(
    path: Path | str,
    encounters: Sequence[Encounter],
    spec: SSMSpec,
    measures: Sequence[str] = ("TTC", "DRAC", "PET"),
    egos: Collection[str] | None = None,
    trajectories: Mapping[EncounterKey, Trajectory] | None = None,
    global_measures: Mapping[str, EgoSeries] | None = None,
    pet_speeds: Mapping[EncounterKey, float] | None = None,
) -> Path:
    """Write SUMO's ``SSMLog``: one ``conflict`` per conflicting encounter (a contact, or a
    requested measure beyond its ``spec`` threshold), in the given order, with ``minTTC``,
    ``maxDRAC``, ``PET`` (attributes ``time position type value speed``; ``speed`` is the
    car's; the PET's from ``pet_speeds``, NA without), for the requested ``measures`` only;
    with ``trajectories`` (every encounter's, by :data:`EncounterKey`) SUMO's span elements;
    with ``BR`` a ``globalMeasures`` per vehicle of ``global_measures`` (``timeSpan``,
    ``BRSpan``, and ``maxBR`` when it ever braked; SUMO writes these spans with or without
    trajectories) after the conflicts. ``egos``: only these vehicles' conflicts and global
    measures (None: all). Format by suffix (:mod:`iwb.native.tables`)."""
    unknown = [m for m in measures if m not in SSM_MEASURES]
    if unknown:
        raise ConfigError(
            f"ssm measures {' '.join(unknown)} are not available for persons "
            f"(use some of {' '.join(SSM_MEASURES)})"
        )
    if "BR" in measures and global_measures is None:
        raise ValueError("measure BR needs global_measures (each ego's speed series)")
    elements: list[Element] = []
    for enc in encounters:
        if (egos is not None and enc.ego not in egos) or not _is_conflict(enc, spec, measures):
            continue
        key = (enc.ego, enc.foe, enc.begin_s)
        tr = None
        if trajectories is not None:
            if key not in trajectories:
                raise ValueError(f"no trajectory for the encounter {key!r}")
            tr = trajectories[key]
        pet_v = pet_speeds.get(key, math.nan) if pet_speeds is not None else math.nan
        elements.append(_conflict(enc, measures, tr, pet_v))
    if "BR" in measures and global_measures is not None:
        for ego, series in global_measures.items():
            if egos is None or ego in egos:
                elements.append(_global_measures(ego, series))
    columns = ssm_columns(measures, trajectories is not None)
    return write_document(path, Document("SSMLog", elements, columns))


# ---------------------------------------------------------------- collisions
@dataclass(frozen=True, slots=True)
class CollisionRecord:
    """One contact as SUMO's collision output has it (time s, lane position m, speeds m/s,
    positions m). ``type`` is SUMO's collision type; for a person SUMO writes ``crossing``
    (on a crossing), ``walkingarea`` or ``sharedLane`` (on a lane both use). The person is the
    victim; its front and back are its position."""

    time_s: float
    type: str
    lane: str
    pos_m: float
    collider: str
    victim: str
    collider_type: str
    victim_type: str
    collider_speed_mps: float
    victim_speed_mps: float
    collider_front: XY
    collider_back: XY
    victim_front: XY
    victim_back: XY


COLLISION_COLUMNS = flat_columns(
    "collision",
    "time type lane pos:float collider victim colliderType victimType colliderSpeed:float "
    "victimSpeed:float colliderFront colliderBack victimFront victimBack",
)
"""SUMO 1.28's collision attributes in its order (times as texts, as SUMO's Parquet has them)."""


def _collision(r: CollisionRecord) -> Element:
    xys = map(fmt_xy, (r.collider_front, r.collider_back, r.victim_front, r.victim_back))
    head = (fmt(r.time_s), r.type, r.lane, r.pos_m, r.collider, r.victim, r.collider_type)
    speeds = (r.collider_speed_mps, r.victim_speed_mps)
    return flat_element(COLLISION_COLUMNS, (*head, r.victim_type, *speeds, *xys))


def write_collisions(path: Path | str, records: Iterable[CollisionRecord]) -> Path:
    """Write contacts as SUMO's ``collisions`` output (SUMO's attribute names and order, 2
    decimals), in the given order. Format by suffix (:mod:`iwb.native.tables`)."""
    root_attrs = tuple((k, v.format("collision_file.xsd")) for k, v in SUMO_XSI)
    doc = Document("collisions", [_collision(r) for r in records], COLLISION_COLUMNS, root_attrs)
    return write_document(path, doc)


# ---------------------------------------------------------------- iwbinfo
@dataclass(frozen=True, slots=True)
class IWBInfo:
    """One equipped vehicle's IWB summary (times s, speeds m/s, distances m).
    ``first_brake_s`` and ``speed_at_brake_mps`` are -1 when the brake never triggered;
    ``min_distance_m`` is inf (written NA) when no person was ever near; ``triggers`` are the
    activations' person ids, space-separated (``?`` when unknown)."""

    id: str
    vtype: str
    depart_s: float
    controller: str
    driver: str
    activations: int
    first_brake_s: float
    speed_at_brake_mps: float
    triggers: str
    contacts: int
    min_distance_m: float
    end_reason: str


class _Departure(Protocol):
    @property
    def vtype(self) -> str: ...
    @property
    def t_depart_s(self) -> float: ...


def iwbinfo_from(
    vehicle: EquippedVehicle, departure: _Departure, controller_name: str, driver_name: str
) -> IWBInfo:
    """The :class:`IWBInfo` of an equipped vehicle from its outcome (contacts: the per-person
    contact list, or 1 for a contact without it)."""
    o = vehicle.outcome
    braked = math.isfinite(o.t_brake_s)
    return IWBInfo(
        id=vehicle.vehicle_id,
        vtype=departure.vtype,
        depart_s=departure.t_depart_s,
        controller=controller_name,
        driver=driver_name,
        activations=len(o.activations),
        first_brake_s=o.t_brake_s if braked else -1.0,
        speed_at_brake_mps=o.speed_at_brake_mps if braked else -1.0,
        triggers=" ".join(a.trigger_id or "?" for a in o.activations),
        contacts=len(o.contacts) if o.contacts else int(o.contact),
        min_distance_m=o.min_distance_run_m,
        end_reason=o.end_reason or "end time",
    )


IWBINFO_COLUMNS = flat_columns(
    "iwbinfo",
    "id vType depart controller driver activations:int firstBrake speedAtBrake:float triggers "
    "contacts:int minDistance:float endReason",
)


def _iwbinfo(r: IWBInfo) -> Element:
    who = (r.id, r.vtype, fmt(r.depart_s), r.controller, r.driver, r.activations)
    brake = (fmt(r.first_brake_s), r.speed_at_brake_mps, r.triggers)
    return flat_element(IWBINFO_COLUMNS, (*who, *brake, r.contacts, r.min_distance_m, r.end_reason))


def write_iwbinfo(path: Path | str, rows: Iterable[IWBInfo]) -> Path:
    """Write one ``iwbinfo`` per equipped vehicle under ``iwbinfos`` (2 decimals; times as
    texts like SUMO's tripinfo; -1 and NA as :class:`IWBInfo` says). Format by suffix."""
    return write_document(path, Document("iwbinfos", [_iwbinfo(r) for r in rows], IWBINFO_COLUMNS))
