"""The ego's path through a net as one arc-length axis (sumolib; no libsumo).

A route (edge ids, car lane index) becomes the sequence of lanes the ego drives, internal
junction lanes included, with SUMO's lane lengths (equal to the geometric ones on our nets,
thanks to the lane-length fix). ``locate(s)`` turns a distance along the route into the
(edge, position) SUMO's ``departPos`` needs; ``pose(s)`` into a point and heading, so scenarios
can put a conflict point anywhere on the route.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from iwb.core.params import ConfigError


@lru_cache(maxsize=16)
def _read_net(path: str, mtime_ns: int) -> Any:
    import sumolib

    return sumolib.net.readNet(path, withInternal=True)


def read_net(path: Path) -> Any:
    """sumolib net with internal lanes (cached per file version)."""
    if not path.exists():
        raise ConfigError(f"net file not found: {path}")
    return _read_net(str(path), path.stat().st_mtime_ns)


@dataclass(frozen=True)
class _Piece:
    lane_id: str
    edge_index: int | None  # index into the route for normal edges, None for internal lanes
    s0_m: float
    length_m: float
    shape: tuple[tuple[float, float], ...]


class RoutePath:
    """Arc-length view of ``edges`` on ``net_file`` along car lane ``lane`` (sidewalks are 0)."""

    def __init__(self, net_file: Path, edges: Sequence[str], lane: int = 1) -> None:
        net = read_net(net_file)
        self.edges = tuple(edges)
        pieces: list[_Piece] = []
        s = 0.0
        for i, edge_id in enumerate(self.edges):
            if not net.hasEdge(edge_id):
                raise ConfigError(f"route edge '{edge_id}' is not in {net_file.name}")
            edge = net.getEdge(edge_id)
            if lane >= len(edge.getLanes()):
                raise ConfigError(f"edge '{edge_id}' has no lane {lane}")
            lane_obj = edge.getLanes()[lane]
            pieces.append(_Piece(lane_obj.getID(), i, s, lane_obj.getLength(), _shape(lane_obj)))
            s += lane_obj.getLength()
            if i + 1 == len(self.edges):
                break
            nxt = self.edges[i + 1]
            conns = [c for c in lane_obj.getOutgoing() if c.getTo().getID() == nxt]
            if not conns:
                raise ConfigError(f"no connection from lane {lane_obj.getID()} to edge '{nxt}'")
            via = conns[0].getViaLaneID()
            while via:  # the junction's internal lane(s)
                internal = net.getLane(via)
                pieces.append(_Piece(via, None, s, internal.getLength(), _shape(internal)))
                s += internal.getLength()
                outs = [c for c in internal.getOutgoing() if c.getTo().getID() == nxt]
                via = outs[0].getViaLaneID() if outs else ""
        self._pieces = pieces
        self._starts = [p.s0_m for p in pieces]
        self.length_m = s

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


def _shape(lane: Any) -> tuple[tuple[float, float], ...]:
    return tuple((float(x), float(y)) for x, y in lane.getShape())
