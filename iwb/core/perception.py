"""The perceive stage: from the truth around a vehicle to what the system knows (no SUMO).

The plug-in's observe stage (:class:`iwb.sumo.plugin.Observe`) turns SUMO's state into an
:class:`Observation` (the truth); :class:`Perceive` applies a :class:`Perception` model (which
pedestrians the system sees) and the :class:`PedestrianTracker` (their speed and direction from
successive positions) and hands a :class:`Percept` to the controller. Today's models:
:class:`PerfectPerception` (every pedestrian in range, e.g. V2X) and :class:`Occlusion` (an
onboard line of sight blocked by obstacles). See docs/sumo.md section 2.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt

from iwb.core.state import EgoState, FloatArray

BoolArray = npt.NDArray[np.bool_]
MOVED_EPS_M = 1e-9
"""A pedestrian that moved less than this [m] in a step keeps its last direction."""


@dataclass(frozen=True, slots=True)
class Observation:
    """The truth around one equipped vehicle after a simulation step.

    ``ego``: the vehicle at its centre of mass; ``sensor_xy``: its front-bumper centre [m];
    ``ped_ids`` (sorted), ``ped_xy`` (N, 2) [m] and ``ped_radius_m`` (N,): every pedestrian in
    range with its true centre and contact disc; ``ped_motion(id)``: its true
    (heading rad, speed m/s), asked only when a pedestrian is first seen (a simulator query)."""

    t_s: float
    ego: EgoState
    sensor_xy: tuple[float, float]
    ped_ids: tuple[str, ...]
    ped_xy: FloatArray
    ped_radius_m: FloatArray
    ped_motion: Callable[[str], tuple[float, float]]


@dataclass(frozen=True, slots=True)
class Percept:
    """What the controller gets: ``ped_ids`` (sorted), ``peds`` (N, 4) [x m, y m, phi rad,
    vp m/s] and the contact discs ``ped_radius_m`` (N,). ``complete``: every observed
    pedestrian, in the observation's order (distances to the truth can be reused)."""

    ped_ids: list[str]
    peds: FloatArray
    ped_radius_m: FloatArray
    complete: bool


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


class PedestrianTracker:
    """Pedestrian states [x m, y m, phi rad, vp m/s] from positions seen at successive steps.

    ``update(t, positions, first_sight)`` takes this step's positions by id and returns the ids
    and the (N, 4) state array. Velocity is the backward difference over the time since the
    pedestrian was last seen; a standing pedestrian keeps its last direction. ``first_sight``
    gives (phi, vp) for pedestrians not seen before (the truth, or nothing for a sensor that
    sees only positions)."""

    def __init__(self) -> None:
        self._seen: dict[Hashable, tuple[float, float, float, float]] = {}  # t, x, y, phi

    def knows(self, pid: Hashable) -> bool:
        return pid in self._seen

    def update(
        self,
        t_s: float,
        positions: Mapping[str, tuple[float, float]],
        first_sight: Mapping[str, tuple[float, float]],
    ) -> tuple[list[str], FloatArray]:
        ids = sorted(positions)
        out = np.empty((len(ids), 4))
        seen = self._seen
        for i, pid in enumerate(ids):
            x, y = positions[pid]
            prev = seen.get(pid)
            if prev is None or t_s <= prev[0]:
                phi, vp = first_sight.get(pid, (0.0, 0.0))
            else:
                dt = t_s - prev[0]
                dx, dy = x - prev[1], y - prev[2]
                dist = math.hypot(dx, dy)
                vp = dist / dt
                phi = math.atan2(dy, dx) if dist > MOVED_EPS_M else prev[3]
            seen[pid] = (t_s, x, y, phi)
            out[i] = (x, y, phi, vp)
        for gone in [p for p in seen if p not in positions]:
            del seen[gone]
        return ids, out


class Perceive:
    """The perceive stage of one equipped vehicle: perception model + tracker."""

    def __init__(self, perception: Perception | None = None) -> None:
        self.perception: Perception = perception if perception is not None else PerfectPerception()
        self.tracker = PedestrianTracker()

    def __call__(self, obs: Observation) -> Percept:
        vis = self.perception.visible(obs.sensor_xy, obs.ped_xy)
        complete = bool(vis.all())
        xy = obs.ped_xy.tolist()
        if complete:
            seen = {p: (x, y) for p, (x, y) in zip(obs.ped_ids, xy, strict=True)}
        else:
            mask = vis.tolist()
            seen = {p: (x, y) for p, (x, y), v in zip(obs.ped_ids, xy, mask, strict=True) if v}
        first: dict[str, tuple[float, float]] = {}
        for pid in seen:
            if not self.tracker.knows(pid):
                known = self.perception.velocity_at_first_sight
                first[pid] = obs.ped_motion(pid) if known else (0.0, 0.0)
        ids, peds = self.tracker.update(obs.t_s, seen, first)
        radius = obs.ped_radius_m if complete else obs.ped_radius_m[vis]
        return Percept(ids, peds, radius, complete)
