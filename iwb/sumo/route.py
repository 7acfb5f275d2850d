"""The ego's path through a net as one arc-length axis (sumolib; no libsumo).

A route (edge ids, car lane index) becomes the sequence of lanes the ego drives, internal
junction lanes included, with SUMO's lane lengths (equal to the geometric ones on our nets,
thanks to the lane-length fix). ``locate(s)`` turns a distance along the route into the
(edge, position) SUMO's ``departPos`` needs; ``pose(s)`` into a point and heading, so scenarios
can put a conflict point anywhere on the route.
"""

from __future__ import annotations

import bisect
import difflib
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from iwb.core.params import ConfigError
from iwb.sumo.backend import net_file_problem

DEPART_SPEED_TOL_MPS = 0.01
"""SUMO 1.28 inserts a vehicle with a ``departSpeed`` up to its lane's speed limit plus this
[m/s] (measured: +0.01 departs, +0.011 is "too high for the departure edge")."""
PASSENGER = "passenger"
"""The ego's vClass (``write_ego_routes``)."""


class RouteError(ConfigError):
    """A net, route or lane that cannot carry the ego; ``key`` is the scenario key at fault
    (``net``, ``route`` or ``lane``) and ``index`` the route position for ``route``."""

    def __init__(self, message: str, key: str, index: int | None = None) -> None:
        super().__init__(message)
        self.key = key
        self.index = index


@lru_cache(maxsize=16)
def _read_net(path: str, mtime_ns: int) -> Any:
    import sumolib

    problem = net_file_problem(Path(path))
    if problem is not None:
        raise RouteError(f"net file {path} {problem}", "net")
    try:
        return sumolib.net.readNet(path, withInternal=True)
    except Exception as exc:  # sumolib raises whatever its reader meets first
        text = " ".join(str(exc).split())[:300]
        raise RouteError(
            f"net file {path} cannot be read by sumolib: {type(exc).__name__}: {text}", "net"
        ) from None


def read_net(path: Path) -> Any:
    """sumolib net with internal lanes (cached per file version); RouteError (key ``net``)
    with one line naming the file if it is missing or not a readable SUMO net."""
    if not path.is_file():
        what = "is a directory" if path.is_dir() else "not found"
        raise RouteError(f"net file {what}: {path}", "net")
    return _read_net(str(path), path.stat().st_mtime_ns)


_MAX_INTERNAL_HOPS = 16
"""More internal lanes than this between two edges means the net's via lanes loop."""


@dataclass(frozen=True)
class _Piece:
    lane_id: str
    edge_index: int | None  # index into the route for normal edges, None for internal lanes
    s0_m: float
    length_m: float
    shape: tuple[tuple[float, float], ...]
    speed_mps: float  # the lane's speed limit

    @staticmethod
    def of(lane: Any, edge_index: int | None, s0_m: float) -> _Piece:
        """The piece of sumolib ``lane`` starting at route distance ``s0_m`` [m]."""
        shape = tuple((float(x), float(y)) for x, y in lane.getShape())
        return _Piece(
            lane.getID(), edge_index, s0_m, float(lane.getLength()), shape, float(lane.getSpeed())
        )


class RoutePath:
    """Arc-length view of ``edges`` on ``net_file`` along car lane ``lane`` (sidewalks are 0)."""

    def __init__(self, net_file: Path, edges: Sequence[str], lane: int = 1) -> None:
        """RouteError (one line, with its ``key``) for a net sumolib cannot read, an edge that
        is not in the net, an edge that does not follow the previous one, or a ``lane`` that
        some edge lacks, that no car may use, or that leaves the route's lane index."""
        net = read_net(net_file)
        self.edges = tuple(edges)
        if not self.edges:
            raise RouteError("the route has no edges", "route")
        if lane < 0:
            raise RouteError(f"lane index {lane} is negative", "lane")
        lanes = [_route_lane(net, net_file, e, i, lane) for i, e in enumerate(self.edges)]
        pieces: list[_Piece] = []
        s = 0.0
        for i, (edge_id, lane_obj) in enumerate(zip(self.edges, lanes, strict=True)):
            pieces.append(_Piece.of(lane_obj, i, s))
            s += lane_obj.getLength()
            if i + 1 == len(self.edges):
                break
            via = _connection(net_file, lane_obj, self.edges[i + 1], i + 1, lane)
            hops = 0
            while via:  # the junction's internal lane(s)
                internal = net.getLane(via)
                pieces.append(_Piece.of(internal, None, s))
                s += internal.getLength()
                outs = [c for c in internal.getOutgoing() if c.getTo().getID() == self.edges[i + 1]]
                via = outs[0].getViaLaneID() if outs else ""
                hops += 1
                if hops > _MAX_INTERNAL_HOPS:
                    raise RouteError(
                        f"junction lanes after edge '{edge_id}' loop in {net_file}", "net"
                    )
        self._pieces = pieces
        self._starts = [p.s0_m for p in pieces]
        self.length_m = s

    def speed_limit(self) -> tuple[float, str]:
        """The lowest speed limit [m/s] of the route's lanes and that lane's id. Junction
        (internal) lanes do not count: SUMO checks the departure lane, and the ego, whose speed
        is set every step (speed mode 0), ignores limits afterwards."""
        piece = min((p for p in self._pieces if p.edge_index is not None), key=_speed)
        return piece.speed_mps, piece.lane_id

    def lap_start_m(self, lap: int, edges_per_lap: int) -> float:
        """Route distance where repetition ``lap`` (0-based) of a repeated route begins."""
        index = lap * edges_per_lap
        return next(p.s0_m for p in self._pieces if p.edge_index == index)

    def project(self, x_m: float, y_m: float) -> float:
        """Route distance [m] of the lane-centre point nearest to (x_m, y_m)."""
        best, best_s = math.inf, 0.0
        for piece in self._pieces:
            geo = 0.0
            scale_base = piece.length_m
            segs = list(zip(piece.shape[:-1], piece.shape[1:], strict=True))
            total = sum(math.dist(a, b) for a, b in segs)
            scale = scale_base / total if total > 0 else 0.0
            for a, b in segs:
                seg = math.dist(a, b)
                if seg == 0:
                    continue
                f = ((x_m - a[0]) * (b[0] - a[0]) + (y_m - a[1]) * (b[1] - a[1])) / (seg * seg)
                f = min(max(f, 0.0), 1.0)
                px, py = a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])
                dist = math.hypot(x_m - px, y_m - py)
                if dist < best:
                    best, best_s = dist, piece.s0_m + (geo + f * seg) * scale
                geo += seg
        return best_s

    def locate(self, s_m: float) -> tuple[int, float]:
        """(route index of the normal edge, position on it [m]) for route distance ``s_m``.
        A distance inside a junction is an error (SUMO cannot insert a vehicle there)."""
        if not 0.0 <= s_m <= self.length_m:
            raise ConfigError(
                f"route position {s_m:.2f} m is outside the route (0..{self.length_m:.2f} m)"
            )
        k = max(bisect.bisect_right(self._starts, s_m) - 1, 0)
        piece = self._pieces[k]
        if piece.edge_index is None:
            raise ConfigError(
                f"route position {s_m:.2f} m is inside junction lane {piece.lane_id}; "
                "a vehicle cannot depart there (start earlier: larger ttc_s)"
            )
        return piece.edge_index, min(s_m - piece.s0_m, piece.length_m)

    def pose(self, s_m: float) -> tuple[float, float, float]:
        """(x m, y m, heading rad) of the lane centre at route distance ``s_m``."""
        if not 0.0 <= s_m <= self.length_m:
            raise ConfigError(
                f"route position {s_m:.2f} m is outside the route (0..{self.length_m:.2f} m)"
            )
        k = max(bisect.bisect_right(self._starts, s_m) - 1, 0)
        piece = self._pieces[k]
        # SUMO positions scale along the shape by geometric/lane length.
        geo = sum(math.dist(a, b) for a, b in zip(piece.shape[:-1], piece.shape[1:], strict=True))
        target = (s_m - piece.s0_m) * (geo / piece.length_m if piece.length_m > 0 else 0.0)
        for a, b in zip(piece.shape[:-1], piece.shape[1:], strict=True):
            seg = math.dist(a, b)
            if target <= seg or b == piece.shape[-1]:
                f = min(target / seg, 1.0) if seg > 0 else 0.0
                x = a[0] + f * (b[0] - a[0])
                y = a[1] + f * (b[1] - a[1])
                return x, y, math.atan2(b[1] - a[1], b[0] - a[0])
            target -= seg
        raise AssertionError("unreachable")  # pragma: no cover


def _speed(piece: _Piece) -> float:
    return piece.speed_mps


def _lanes_text(edge: Any) -> str:
    n = len(edge.getLanes())
    car = [ln.getIndex() for ln in edge.getLanes() if ln.allows(PASSENGER)]
    cars = ", ".join(map(str, car)) if car else "none"
    return f"lanes 0..{n - 1}, car lanes: {cars}" if n else "no lanes"


def _route_lane(net: Any, net_file: Path, edge_id: str, index: int, lane: int) -> Any:
    """Lane ``lane`` of route edge ``edge_id`` (position ``index``), or a RouteError."""
    if not net.hasEdge(edge_id):
        normal = sorted(e.getID() for e in net.getEdges(withInternal=False))
        close = difflib.get_close_matches(edge_id, normal, n=3, cutoff=0.5)
        hint = f" (did you mean {', '.join(map(repr, close))}?)" if close else ""
        if not close and len(normal) <= 12:
            hint = f" (its edges: {', '.join(normal)})"
        raise RouteError(f"edge '{edge_id}' is not in {net_file}{hint}", "route", index)
    edge = net.getEdge(edge_id)
    if edge.getFunction() != "":
        raise RouteError(
            f"edge '{edge_id}' is a junction edge (function {edge.getFunction()}) in "
            f"{net_file}; a route lists normal edges only",
            "route",
            index,
        )
    lanes = edge.getLanes()
    if lane >= len(lanes):
        raise RouteError(
            f"edge '{edge_id}' has no lane {lane} ({_lanes_text(edge)}) in {net_file}", "lane"
        )
    if not lanes[lane].allows(PASSENGER):
        raise RouteError(
            f"lane {lane} of edge '{edge_id}' is closed to cars ({_lanes_text(edge)}; "
            f"sidewalks are lane 0) in {net_file}",
            "lane",
        )
    return lanes[lane]


def _connection(net_file: Path, lane_obj: Any, nxt: str, index: int, lane: int) -> str:
    """The via (internal) lane id of the connection from ``lane_obj`` to lane ``lane`` of
    route edge ``nxt`` (position ``index``; '' when there is no junction lane), or a
    RouteError naming the key at fault."""
    here = lane_obj.getEdge().getID()
    conns = [c for c in lane_obj.getOutgoing() if c.getTo().getID() == nxt]
    same = [c for c in conns if c.getToLane().getIndex() == lane]
    if same:
        return str(same[0].getViaLaneID() or "")
    if conns:
        to = conns[0].getToLane().getIndex()
        raise RouteError(
            f"lane {lane} of edge '{here}' leads to lane {to} of edge '{nxt}', not lane {lane}, "
            f"in {net_file} (the ego keeps one lane index along its route)",
            "lane",
        )
    others = sorted(
        {
            ln.getIndex()
            for ln in lane_obj.getEdge().getLanes()
            if any(c.getTo().getID() == nxt for c in ln.getOutgoing())
        }
    )
    if others:
        raise RouteError(
            f"lane {lane} of edge '{here}' has no connection to edge '{nxt}' in {net_file} "
            f"(lane {' or '.join(map(str, others))} has)",
            "lane",
        )
    succ = sorted(e.getID() for e in lane_obj.getEdge().getOutgoing() if e.getFunction() == "")
    leads = ", ".join(f"'{e}'" for e in succ) or "nothing"
    raise RouteError(
        f"edge '{nxt}' does not follow edge '{here}' in {net_file} ('{here}' leads to {leads})",
        "route",
        index,
    )
