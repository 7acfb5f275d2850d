"""The ego's planned CoM path ahead from a running SUMO simulation (docs/model.md section 8.3).

SUMO drives a vehicle along the centre lines of its lanes: the normal lanes of its route's
edges and, between them, the internal junction lanes of the connections it takes (a left
turn has two: the turn up to the internal junction, then the rest). :class:`PathAheadBuilder`
chains those lane shapes once (``lane.getLinks`` with their ``via`` lanes, shapes cached per
lane) and, every step, only re-slices the chain at the vehicle's lane position: its front
bumper sits at ``vehicle.getLanePosition`` on ``vehicle.getLaneID``, the CoM ``front_m``
behind it along the lane, and the path runs from there for the requested length. The chain
is rebuilt when the vehicle is on a lane it does not hold (first call, lane change) or its
route id changes (rerouting), and extended lazily as the vehicle advances.

Approximation: the CoM is put on the lane centre line; SUMO puts it on the chord between the
bumpers, up to about front_m * rear_m / (2 R) (0.4 m at R = 5 m) inside a curve of radius R.
With ``heading_window_m`` = the car's length the path's heading is that chord's direction, as
SUMO's vehicle angle. Takes the ``api`` module (libsumo or traci) as an argument.
"""

from __future__ import annotations

import bisect
import math
from types import ModuleType

import numpy as np

from iwb.core.path import PathAhead
from iwb.core.state import FloatArray

_Links = tuple[tuple[str, str], ...]


def _edge_of(lane_id: str) -> str:
    """Edge id of a lane id (SUMO names lanes ``<edge>_<index>``)."""
    return lane_id.rpartition("_")[0]


class PathAheadBuilder:
    """Builds the :class:`PathAhead` of one vehicle, ``front_m`` [m] from its front bumper
    back to its CoM; ``heading_window_m`` as :class:`PathAhead` (pass the car length
    ``front_m + rear_m`` for SUMO's angle). ``__call__(api, length_m)`` returns the path of
    ``length_m`` [m] ahead of the CoM (shorter where the route ends: the prediction then
    continues straight), or None when the vehicle is not on a lane (teleporting) or the
    geometry is degenerate."""

    def __init__(self, vehicle_id: str, front_m: float, heading_window_m: float = 0.0) -> None:
        if not (math.isfinite(front_m) and front_m >= 0.0):
            raise ValueError(f"front_m must be finite and >= 0, got {front_m!r}")
        if not (math.isfinite(heading_window_m) and heading_window_m >= 0.0):
            raise ValueError(f"heading_window_m must be finite and >= 0, got {heading_window_m!r}")
        self.vehicle_id = vehicle_id
        self.front_m = front_m
        self.heading_window_m = heading_window_m
        self._shapes: dict[str, tuple[FloatArray, float]] = {}  # lane -> (shape, geom/length)
        self._links: dict[str, _Links] = {}  # lane -> ((to lane, via lane), ...)
        self.rebuilds = 0
        """How often the chain was (re)built from scratch."""
        self._reset("", ())

    def _reset(self, route_id: str, edges: tuple[str, ...]) -> None:
        self._route_id = route_id
        self._edges = edges  # route edges still to append, in order
        self._next = 0  # index into _edges of the next edge to append
        self._tail = ""  # last lane of the chain
        self._start: dict[str, float] = {}  # lane -> chain arc length at its start
        self._pts: list[FloatArray] = []
        self._chain: PathAhead | None = None
        self._chain_s: list[float] = []  # the chain's vertex arc lengths and coordinates
        self._chain_x: list[float] = []
        self._chain_y: list[float] = []
        self._complete = False

    # -- cached net geometry ----------------------------------------------------------------
    def _shape(self, api: ModuleType, lane: str) -> tuple[FloatArray, float]:
        got = self._shapes.get(lane)
        if got is None:
            xy = np.array(api.lane.getShape(lane), dtype=np.float64).reshape(-1, 2)
            geom = float(np.hypot(*np.diff(xy, axis=0).T).sum()) if xy.shape[0] > 1 else 0.0
            length = float(api.lane.getLength(lane))
            got = (xy, geom / length if length > 0.0 else 1.0)
            self._shapes[lane] = got
        return got

    def _links_of(self, api: ModuleType, lane: str) -> _Links:
        got = self._links.get(lane)
        if got is None:
            got = tuple((str(link[0]), str(link[4])) for link in api.lane.getLinks(lane))
            self._links[lane] = got
        return got

    # -- the chain of lanes -----------------------------------------------------------------
    def _append(self, api: ModuleType, lane: str) -> None:
        xy, _ = self._shape(api, lane)
        end = self._chain.length_m if self._chain is not None else 0.0
        if self._pts:
            gap = float(np.hypot(*(xy[0] - self._pts[-1][-1])))
            end += gap  # consecutive lane shapes meet (gap 0) in a consistent net
        self._start[lane] = end
        self._pts.append(xy)
        self._tail = lane
        try:
            self._chain = PathAhead.from_points(np.concatenate(self._pts), self.heading_window_m)
        except ValueError:  # a single point so far
            self._chain = None
        if self._chain is not None:
            self._chain_s = self._chain.s.tolist()
            self._chain_x = self._chain.xy[:, 0].tolist()
            self._chain_y = self._chain.xy[:, 1].tolist()

    def _connection(self, api: ModuleType, lane: str, edge: str) -> tuple[str, str] | None:
        """(to lane, via lane) of ``lane``'s link into ``edge``, preferring a target lane
        that links on to the route's edge after ``edge``."""
        cands = [lk for lk in self._links_of(api, lane) if _edge_of(lk[0]) == edge]
        if len(cands) > 1 and self._next + 1 < len(self._edges):
            after = self._edges[self._next + 1]
            onward = [
                lk
                for lk in cands
                if any(_edge_of(t) == after for t, _ in self._links_of(api, lk[0]))
            ]
            cands = onward or cands
        return cands[0] if cands else None

    def _extend(self, api: ModuleType) -> None:
        """Append the next route edge's lane and the internal lanes leading to it."""
        if self._next >= len(self._edges):
            self._complete = True
            return
        link = self._connection(api, self._tail, self._edges[self._next])
        self._next += 1
        if link is None:  # the route cannot be followed from this lane
            self._complete = True
            return
        target, via = link
        while via and via not in self._start:
            self._append(api, via)
            via = next((v for t, v in self._links_of(api, via) if t == target), "")
        self._append(api, target)

    def _rebuild(self, api: ModuleType, lane: str, route_id: str) -> None:
        veh = api.vehicle
        route = tuple(str(e) for e in veh.getRoute(self.vehicle_id))
        index = int(veh.getRouteIndex(self.vehicle_id))
        # On an internal lane the route index is that of the edge before the junction, so
        # the edges still to append are the ones after the index either way.
        self._reset(route_id, route[index + 1 :])
        self._append(api, lane)
        self.rebuilds += 1

    # -- per step ---------------------------------------------------------------------------
    def __call__(self, api: ModuleType, length_m: float) -> PathAhead | None:
        veh, vid = api.vehicle, self.vehicle_id
        lane = str(veh.getLaneID(vid))
        if not lane:
            return None
        route_id = str(veh.getRouteID(vid))
        if lane not in self._start or route_id != self._route_id:
            self._rebuild(api, lane, route_id)
        pos = float(veh.getLanePosition(vid))
        s0 = self._start[lane] + pos * self._shape(api, lane)[1] - self.front_m
        s1 = s0 + max(length_m, 0.0) + 0.5 * self.heading_window_m
        while not self._complete and (self._chain is None or self._chain.length_m < s1):
            self._extend(api)
        chain = self._chain
        if chain is None:
            return None
        return self._slice(chain, s0, s1)

    def _slice(self, chain: PathAhead, s0: float, s1: float) -> PathAhead | None:
        """The part of ``chain`` from arc length s0 to s1 (straight before its start; cut at
        its end), as a PathAhead from s = 0 (the vertices' arc lengths are the chain's
        shifted by s0, so the slice is the same polyline). Plain Python on the few vertices
        it takes: cheaper than numpy calls here."""
        cs, cx, cy = self._chain_s, self._chain_x, self._chain_y
        i0 = bisect.bisect_right(cs, s0)
        i1 = bisect.bisect_left(cs, s1)
        j = min(max(i0 - 1, 0), len(cs) - 2)
        f = (s0 - cs[j]) / (cs[j + 1] - cs[j])
        px = [cx[j] + f * (cx[j + 1] - cx[j]), *cx[i0:i1]]
        py = [cy[j] + f * (cy[j + 1] - cy[j]), *cy[i0:i1]]
        ps = [0.0, *(v - s0 for v in cs[i0:i1])]
        if s1 < cs[-1]:
            j = i1 - 1
            f = (s1 - cs[j]) / (cs[j + 1] - cs[j])
            px.append(cx[j] + f * (cx[j + 1] - cx[j]))
            py.append(cy[j] + f * (cy[j + 1] - cy[j]))
            ps.append(s1 - s0)
        if len(ps) < 2 or not ps[-1] > ps[-2]:
            return None
        xy = np.empty((len(ps), 2))
        xy[:, 0] = px
        xy[:, 1] = py
        return PathAhead(xy, np.array(ps), self.heading_window_m)
