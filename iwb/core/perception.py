"""The perceive stage: from the truth around a vehicle to what the system knows (no SUMO).

The plug-in's observe stage (:class:`iwb.sumo.plugin.Observe`) turns SUMO's state into an
:class:`Observation` (the truth); :class:`Perceive` applies a :class:`Perception` model (which
pedestrians the system sees) and a tracker (their speed and direction) and hands a
:class:`Percept` to the controller. Today's models: :class:`PerfectPerception` (every pedestrian
in range, e.g. V2X) and :class:`Occlusion` (an onboard line of sight blocked by obstacles).
The tracker is :class:`WalkerTracker`: bounded by the simulator's own walker kinematics when
the observation carries them (the SUMO plug-in's), else the backward difference of positions.
See docs/sumo.md sections 2 and 2.2.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol, overload

import numpy as np
import numpy.typing as npt

from iwb.core import kernels
from iwb.core.params import IWBConfig
from iwb.core.state import EgoState, FloatArray

BoolArray = npt.NDArray[np.bool_]
MOVED_EPS_M = 1e-9
"""A pedestrian that moved less than this [m] in a step keeps its last direction."""
PATH_SPEED_FACTOR = 1.1
"""A SUMO walker's xy speed over its along-path speed that is still motion (measured: 7.7 %
faster on walking areas and crossings, docs/sumo.md section 2.2)."""
STRIPE_SPEED_MPS = 0.7
"""Sideways speed [m/s] of a SUMO stripe change that is still motion (measured 0.55-0.64 m/s,
also while SUMO's speed is 0)."""
SPEED_TOL_MPS = 0.1
"""Tolerance [m/s] on a SUMO walker's plausible speed (:func:`walker_speed_bound`)."""
DEFAULT_VP_MAX_MPS = IWBConfig().vp_max_mps
"""The default pedestrian top speed [m/s] (IWBConfig.vp_max_mps, 4 m/s)."""


class RowIds(Sequence[str]):
    """The ids of some rows of a sorted, unique id tuple, without building them: ``names``
    (sorted, unique) and ``rows`` (increasing row indices into it), so the ids are sorted and
    unique by construction. A name is made only when asked for (a trigger, a contact, a log
    row): a fleet's vehicles see hundreds of walkers each step and use a few names."""

    __slots__ = ("_rows", "names", "rows")
    unique = True
    """The ids are unique by construction (:func:`iwb.core.state.check_step_inputs` skips
    its duplicate check)."""

    def __init__(self, names: tuple[str, ...], rows: npt.NDArray[np.int64]) -> None:
        self.names = names
        self.rows = rows
        self._rows: list[int] | None = None

    def _list(self) -> list[int]:
        if self._rows is None:
            self._rows = self.rows.tolist()
        return self._rows

    def __len__(self) -> int:
        return int(self.rows.shape[0])

    def take(self, rows: npt.NDArray[np.int64]) -> RowIds:
        """The ids of the positions ``rows`` (increasing) of this view."""
        return RowIds(self.names, self.rows[rows])

    @overload
    def __getitem__(self, i: int) -> str: ...

    @overload
    def __getitem__(self, i: slice) -> tuple[str, ...]: ...

    def __getitem__(self, i: int | slice) -> str | tuple[str, ...]:
        if isinstance(i, slice):
            return tuple(self.names[r] for r in self._list()[i])
        return self.names[self._list()[i]]

    def __iter__(self) -> Iterator[str]:
        names = self.names
        return (names[r] for r in self._list())

    def __eq__(self, other: object) -> bool:
        if isinstance(other, (RowIds, tuple, list)):
            return len(self) == len(other) and all(a == b for a, b in zip(self, other, strict=True))
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"RowIds({tuple(self)!r})"


@dataclass(frozen=True, slots=True)
class Observation:
    """The truth around one equipped vehicle after a simulation step.

    ``ego``: the vehicle at its centre of mass; ``sensor_xy``: its front-bumper centre [m];
    ``ped_ids`` (sorted), ``ped_xy`` (N, 2) [m] and ``ped_radius_m`` (N,): every pedestrian in
    range with its true centre and contact disc; ``ped_motion(id)``: its true
    (heading rad, speed m/s), asked only when a pedestrian is first seen (a simulator query).
    ``ped_sumo_speed_mps`` and ``ped_sumo_heading_rad`` (N,), optional: the simulator's own
    along-path speed [m/s] and heading [rad, CCW from east] of each pedestrian, NaN where the
    positions are exact (scripted pedestrians); None when the simulator gives none.
    ``vehicles`` (M, 4, 2), optional: the corners [m] of the other vehicles' footprints in
    range, for a sensor whose line of sight they block (asked only by such a sensor)."""

    t_s: float
    ego: EgoState
    sensor_xy: tuple[float, float]
    ped_ids: Sequence[str]
    ped_xy: FloatArray
    ped_radius_m: FloatArray
    ped_motion: Callable[[str], tuple[float, float]]
    ped_sumo_speed_mps: FloatArray | None = None
    ped_sumo_heading_rad: FloatArray | None = None
    vehicles: FloatArray | None = None


@dataclass(frozen=True, slots=True)
class Percept:
    """What the controller gets: ``ped_ids`` (sorted), ``peds`` (N, 4) [x m, y m, phi rad,
    vp m/s] and the contact discs ``ped_radius_m`` (N,). ``complete``: every observed
    pedestrian, in the observation's order (distances to the truth can be reused).
    With imperfect knowledge (:mod:`iwb.core.sensing`): ``cov`` (N, 4, 4), each track's
    covariance of [x m, y m, vx m/s, vy m/s]; ``age_s`` (N,), the time since its last
    measurement; ``meas_xy`` (N, 2), its last measured position [m] (unfiltered, at
    ``t - age_s``); ``ego``, the ego state as the system knows it (None: the truth)."""

    ped_ids: Sequence[Hashable]
    peds: FloatArray
    ped_radius_m: FloatArray
    complete: bool
    cov: FloatArray | None = None
    age_s: FloatArray | None = None
    ego: EgoState | None = None
    meas_xy: FloatArray | None = None


class Perception(Protocol):
    """Which pedestrians the system sees (its sensor model)."""

    @property
    def velocity_at_first_sight(self) -> bool:
        """Whether a pedestrian's first sighting carries its velocity (V2X) or a position."""
        ...

    @property
    def obstacles(self) -> Sequence[Sequence[tuple[float, float]]]:
        """Polygons [m] that block the view (drawn in sumo-gui); empty when nothing does."""
        ...

    def visible(self, sensor_xy: tuple[float, float], peds_xy: FloatArray) -> BoolArray:
        """Bool (N,) for pedestrian centres ``peds_xy`` (N, 2) seen from ``sensor_xy``."""
        ...


class PerfectPerception:
    """Every pedestrian in range, with its true velocity from the first sighting (V2X)."""

    velocity_at_first_sight = True
    obstacles: Sequence[Sequence[tuple[float, float]]] = ()

    def visible(self, sensor_xy: tuple[float, float], peds_xy: FloatArray) -> BoolArray:
        return np.ones(peds_xy.shape[0], dtype=np.bool_)


class Occlusion:
    """Onboard line of sight: a pedestrian is visible when the segment from the sensor (the
    ego's front-bumper centre) to its centre crosses none of the ``obstacles`` (polygons given
    by their corners in world metres, e.g. parked cars). A first sighting carries no velocity
    (the tracker estimates it from the next step on)."""

    velocity_at_first_sight = False

    def __init__(self, obstacles: Sequence[Sequence[tuple[float, float]]]) -> None:
        import shapely

        self.obstacles = [[(float(x), float(y)) for x, y in o] for o in obstacles]
        self._union = shapely.union_all([shapely.Polygon(o) for o in self.obstacles])
        shapely.prepare(self._union)

    def visible(self, sensor_xy: tuple[float, float], peds_xy: FloatArray) -> BoolArray:
        import shapely

        if peds_xy.shape[0] == 0:
            return np.zeros(0, dtype=np.bool_)
        coords = np.empty((peds_xy.shape[0], 2, 2))
        coords[:, 0, :] = sensor_xy
        coords[:, 1, :] = peds_xy
        lines = shapely.linestrings(coords)
        return np.asarray(~shapely.intersects(lines, self._union), dtype=np.bool_)


@overload
def walker_speed_bound(sumo_speed_mps: float, vp_max_mps: float) -> float: ...
@overload
def walker_speed_bound(sumo_speed_mps: FloatArray, vp_max_mps: float) -> FloatArray: ...
def walker_speed_bound(sumo_speed_mps: float | FloatArray, vp_max_mps: float) -> float | FloatArray:
    """Fastest plausible xy speed [m/s] of a SUMO walker whose along-path speed is
    ``sumo_speed_mps`` (a float, or an array: elementwise): ``min(vp_max, hypot(1.1 v_sumo,
    0.7 m/s) + 0.1 m/s)`` (walking-area excess and one stripe change sideways,
    :data:`PATH_SPEED_FACTOR`, :data:`STRIPE_SPEED_MPS`, :data:`SPEED_TOL_MPS`), never above
    ``vp_max_mps``; NaN for a NaN speed. :meth:`WalkerTracker.track` calls it on arrays."""
    v = np.asarray(sumo_speed_mps, dtype=np.float64)
    bound = np.minimum(
        np.hypot(PATH_SPEED_FACTOR * v, STRIPE_SPEED_MPS) + SPEED_TOL_MPS, vp_max_mps
    )
    return float(bound) if bound.ndim == 0 else bound


class WalkerTracker:
    """Pedestrian states [x m, y m, phi rad, vp m/s] from positions and, for simulator-driven
    walkers, the simulator's own speed and heading; a pedestrian's state never exceeds what
    the model allows.

    ``update(t, positions, first_sight, sumo)`` takes this step's positions by id, ``first_sight``
    (phi, vp) for pedestrians not seen before (the truth, or nothing for a sensor that sees only
    positions) and ``sumo`` (heading rad, along-path speed m/s) by id for simulator-driven
    walkers; it returns the ids (sorted) and the (N, 4) state array.

    - Pedestrians not in ``sumo`` (or with a NaN speed: scripted, exact positions) get the
      backward difference over the time since the pedestrian was last seen, a standing one
      keeping its last direction (with numpy's hypot and arctan2: within a few ulps of the
      scalar math version, iwb.experiments.estimator_error.PedestrianTracker).
    - Walkers: the displacement speed ``d = |dxy| / dt`` since the last sighting counts as
      motion only when ``d <= walker_speed_bound(v_sumo, vp_max)`` (SUMO's along-path speed,
      10 % more on walking areas, a stripe change sideways; at most ``vp_max_mps``); then the
      state is (SUMO's heading, ``d``). SUMO's heading is exact (it matches the one-step
      displacement); ``d`` includes the sideways motion SUMO's speed leaves out (0 while a
      standing walker changes stripe). A faster displacement is a position jump (SUMO moves
      walkers up to 3.5 m in 0.01 s at walking areas): the previous (phi, vp) are kept, vp
      capped to the bound. A first sighting takes ``first_sight`` with vp capped to
      ``vp_max_mps``. So no walker state is ever above ``vp_max_mps``.
    """

    def __init__(self, vp_max_mps: float = DEFAULT_VP_MAX_MPS, compiled: bool = True) -> None:
        self.vp_max_mps = vp_max_mps
        self.compiled = compiled and kernels.HAVE_NUMBA
        """Update with the compiled kernel (kernels.track_walkers; numpy's path otherwise:
        the same operations, within a few ulps, tests/test_walker_estimator.py)."""
        self._row_of: dict[Hashable, int] | None = {}
        """Row of each pedestrian seen at the last update in the state arrays below (built
        when first needed: :meth:`_rows`)."""
        self._last_ids: Sequence[Hashable] = ()
        """The ids of the last update."""
        self._ids: tuple[str, ...] | None = None
        """The ids of the last update when given as a tuple (the same ones again: the rows
        are the same, no lookup)."""
        self._names: tuple[str, ...] | None = None
        """The ``names`` of the last update's :class:`RowIds` (None: not a RowIds) and, by
        row of it, that pedestrian's row in the state arrays (-1: not seen)."""
        self._name_row: npt.NDArray[np.int64] = np.zeros(0, dtype=np.int64)
        self._last: FloatArray = np.zeros((0, 5))
        """The last update's [t s, x m, y m, phi rad, vp m/s] by row."""
        self.jumps = 0
        """Walker displacements rejected as position jumps so far."""

    def _rows(self) -> dict[Hashable, int]:
        """The row of each pedestrian of the last update (built once per update, if asked)."""
        if self._row_of is None:
            self._row_of = {p: i for i, p in enumerate(self._last_ids)}
        return self._row_of

    def knows(self, pid: Hashable) -> bool:
        return pid in self._rows()

    def _previous(self, ids: Sequence[str]) -> tuple[npt.NDArray[np.int64], bool]:
        """Each pedestrian's row at the last update (-1: not seen then) and whether ``ids``
        are the last update's (same rows). Ids that are rows of the same names as last time
        (a :class:`RowIds` of one field read) map without a lookup by name."""
        n = len(ids)
        if isinstance(ids, tuple) and ids == self._ids:
            return np.arange(n, dtype=np.int64), True
        if isinstance(ids, RowIds) and ids.names is self._names:
            prev = self._name_row[ids.rows]
            return prev, bool(n == self._last.shape[0] and (prev == np.arange(n)).all())
        row = self._rows()
        return np.fromiter((row.get(p, -1) for p in ids), dtype=np.int64, count=n), False

    def _remember(self, ids: Sequence[str], same: bool) -> None:
        """Keep ``ids`` as the last update's (their rows by name built only when needed)."""
        if isinstance(ids, RowIds):
            if ids.names is not self._names:
                self._names = ids.names
                self._name_row = np.full(len(ids.names), -1, dtype=np.int64)
            else:
                self._name_row[:] = -1
            self._name_row[ids.rows] = np.arange(len(ids), dtype=np.int64)
        else:
            self._names = None
        if not same:
            self._last_ids, self._row_of = ids, None
            self._ids = ids if isinstance(ids, tuple) else None

    def update(
        self,
        t_s: float,
        positions: Mapping[str, tuple[float, float]],
        first_sight: Mapping[str, tuple[float, float]],
        sumo: Mapping[str, tuple[float, float]],
    ) -> tuple[list[str], FloatArray]:
        """The mapping form of :meth:`track`."""
        ids = sorted(positions)
        xy = np.array([positions[p] for p in ids], dtype=np.float64).reshape(-1, 2)
        nan = (math.nan, math.nan)
        kin = np.array([sumo.get(p, nan) for p in ids], dtype=np.float64).reshape(-1, 2)
        return ids, self.track(t_s, ids, xy, kin[:, 0], kin[:, 1], first_sight.get)

    def track(
        self,
        t_s: float,
        ids: Sequence[str],
        xy: FloatArray,
        sumo_heading_rad: FloatArray,
        sumo_speed_mps: FloatArray,
        first_sight: Callable[[str], tuple[float, float] | None],
    ) -> FloatArray:
        """The (N, 4) states of pedestrians ``ids`` (unique) at ``xy`` (N, 2), with the
        simulator's heading and speed (N,) (NaN speed: none, exact positions) and
        ``first_sight(id)`` -> (phi, vp) or None ((0, 0)) for those not seen before;
        vectorised (numpy's hypot and arctan2: within a few ulps of math's, not always
        bit-identical)."""
        n = len(ids)
        prev, same = self._previous(ids)
        last = self._last
        state = np.empty((n, 5))  # this update's [t, x, y, phi, vp]
        state[:, 0] = t_s
        state[:, 1:3] = xy
        phi, vp = state[:, 3], state[:, 4]
        kin = sumo_speed_mps == sumo_speed_mps  # not NaN: a simulator-driven walker
        if self.compiled:
            known = np.empty(n, dtype=np.bool_)
            args = (
                self.vp_max_mps,
                MOVED_EPS_M,
                PATH_SPEED_FACTOR,
                STRIPE_SPEED_MPS,
                SPEED_TOL_MPS,
            )
            self.jumps += kernels.track_walkers(
                t_s, xy, sumo_heading_rad, sumo_speed_mps, prev, last, args, phi, vp, known
            )
        else:
            known = self._numpy_step(t_s, xy, sumo_heading_rad, sumo_speed_mps, prev, phi, vp)
        for i in np.flatnonzero(~known).tolist():
            first = first_sight(ids[i]) if prev[i] < 0 else None  # never seen before
            f_phi, f_vp = first if first is not None else (0.0, 0.0)
            if kin[i] and f_vp > self.vp_max_mps:
                f_vp = self.vp_max_mps
            phi[i], vp[i] = f_phi, f_vp
        self._remember(ids, same)
        self._last = state
        return state[:, 1:].copy()

    def _numpy_step(
        self,
        t_s: float,
        xy: FloatArray,
        sumo_heading_rad: FloatArray,
        sumo_speed_mps: FloatArray,
        prev: npt.NDArray[np.int64],
        phi: FloatArray,
        vp: FloatArray,
    ) -> BoolArray:
        """numpy's path of :meth:`track` for the pedestrians seen before (written into
        ``phi`` / ``vp``); returns which those are."""
        last = self._last
        known = prev >= 0
        j = np.where(known, prev, 0)
        if last.shape[0] == 0:
            known[:] = False
            return known
        known &= t_s > last[j, 0]
        if not known.any():
            return known
        kin = sumo_speed_mps == sumo_speed_mps
        pt, px, py, pphi, pvp = last[j, 0], last[j, 1], last[j, 2], last[j, 3], last[j, 4]
        with np.errstate(divide="ignore", invalid="ignore"):
            dx, dy = xy[:, 0] - px, xy[:, 1] - py
            dist = np.hypot(dx, dy)
            d_speed = dist / (t_s - pt)
            new_phi = np.where(dist > MOVED_EPS_M, np.arctan2(dy, dx), pphi)  # exact positions
            bound = walker_speed_bound(sumo_speed_mps, self.vp_max_mps)
            ok = d_speed <= bound
            self.jumps += int((known & kin & ~ok).sum())
            phi[:] = np.where(kin, np.where(ok, sumo_heading_rad, pphi), new_phi)
            vp[:] = np.where(kin & ~ok, np.minimum(pvp, bound), d_speed)
        return known


class Perceive:
    """The perceive stage of one equipped vehicle: perception model + tracker.

    The perception model decides which pedestrians are seen and whether a first sighting
    carries their velocity; the tracker recovers the motion of those seen. An observation with
    the simulator's walker kinematics (``ped_sumo_speed_mps``, the SUMO plug-in's) goes to the
    :class:`WalkerTracker` (bounded by ``vp_max_mps``, the controller's IWBConfig value),
    whatever the perception model (with :class:`Occlusion` too: from its second sighting a walker
    is tracked, as a scripted pedestrian is by its exact positions); one with positions only
    gets the tracker's plain backward difference."""

    def __init__(
        self, perception: Perception | None = None, vp_max_mps: float = DEFAULT_VP_MAX_MPS
    ) -> None:
        self.perception: Perception = perception if perception is not None else PerfectPerception()
        self.walkers = WalkerTracker(vp_max_mps)
        """The tracker: without simulator kinematics it is the plain backward difference."""

    def __call__(self, obs: Observation) -> Percept:
        vis = self.perception.visible(obs.sensor_xy, obs.ped_xy)
        complete = bool(vis.all())
        ids: Sequence[str] = obs.ped_ids
        xy = obs.ped_xy
        n = xy.shape[0]
        speed, heading = obs.ped_sumo_speed_mps, obs.ped_sumo_heading_rad
        if speed is None or heading is None:
            speed, heading = np.full(n, math.nan), np.full(n, math.nan)
        radius = obs.ped_radius_m
        if not complete:
            keep = np.flatnonzero(vis)
            ids = ids.take(keep) if isinstance(ids, RowIds) else [ids[i] for i in keep.tolist()]
            xy, speed, heading, radius = xy[keep], speed[keep], heading[keep], radius[keep]
        known = self.perception.velocity_at_first_sight
        motion = obs.ped_motion if known else _no_motion
        peds = self.walkers.track(obs.t_s, ids, xy, heading, speed, motion)
        return Percept(ids if isinstance(ids, RowIds) else list(ids), peds, radius, complete)


def _no_motion(pid: str) -> None:
    """A first sighting without velocity (the tracker starts from (0, 0))."""
    return None
