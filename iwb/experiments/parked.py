"""Parked cars as real, stopped SUMO vehicles (the Euro NCAP CPNCO obstruction), so that an
onboard sensor's line of sight is blocked by SUMO's own vehicles (docs/sensing.md section 1).

Each obstruction rectangle (four corners in world metres, as the scenario's ``occluders``
give them) becomes one SUMO parking area with a single space at exactly that place, size and
angle, and one vehicle of that size that departs at its stop (``departPos="stop"``) and is
parked, off the lane, from the second step on (the ego drives past). The observe stage reads
their footprints like any other vehicle's.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

PARKED_TYPE = "iwb_parked"


def _rect(corners: Sequence[tuple[float, float]]) -> tuple[float, float, float, float, float]:
    """(centre x, centre y, length, width, heading rad) of a rectangle given by its corners
    in order; the length is the side of the first edge."""
    (x0, y0), (x1, y1), (x2, y2) = corners[0], corners[1], corners[2]
    cx = sum(p[0] for p in corners) / len(corners)
    cy = sum(p[1] for p in corners) / len(corners)
    a = math.hypot(x1 - x0, y1 - y0)
    b = math.hypot(x2 - x1, y2 - y1)
    return cx, cy, a, b, math.atan2(y1 - y0, x1 - x0)


def write_parked_cars(
    directory: Path,
    obstacles: Sequence[Sequence[tuple[float, float]]],
    lane_id: str,
    lane_pos_m: Sequence[float],
) -> tuple[Path, Path]:
    """Write ``parked.add.xml`` (one parking area per obstacle on ``lane_id``, around lane
    position ``lane_pos_m[i]``) and ``parked.rou.xml`` (the vehicles) into ``directory``;
    returns (additional, routes)."""
    adds, vehs = [], []
    edge = lane_id.rsplit("_", 1)[0]
    for i, (corners, s) in enumerate(zip(obstacles, lane_pos_m, strict=True)):
        cx, cy, length, width, psi = _rect(corners)
        nav = (90.0 - math.degrees(psi)) % 360.0
        # SUMO puts a parked vehicle's reference point (its front) at the space's x, y
        fx, fy = cx + 0.5 * length * math.cos(psi), cy + 0.5 * length * math.sin(psi)
        adds.append(
            f'  <parkingArea id="iwb_parked_{i}" lane="{lane_id}" startPos="{s - 3.0:.3f}" '
            f'endPos="{s + 3.0:.3f}" roadsideCapacity="0">\n'
            f'    <space x="{fx:.4f}" y="{fy:.4f}" width="{width:.4f}" length="{length:.4f}" '
            f'angle="{nav:.4f}"/>\n  </parkingArea>'
        )
        vehs.append(
            f'  <vehicle id="parked_{i}" type="{PARKED_TYPE}_{i}" depart="0" '
            f'departPos="stop" departSpeed="0" departLane="{lane_id.rsplit("_", 1)[1]}">'
            f'\n    <route edges="{edge}"/>\n'
            f'    <stop parkingArea="iwb_parked_{i}" duration="100000"/>\n  </vehicle>'
        )
        vehs.insert(
            i,
            f'  <vType id="{PARKED_TYPE}_{i}" length="{length:.4f}" width="{width:.4f}" '
            'speedFactor="1" speedDev="0"/>',
        )
    directory.mkdir(parents=True, exist_ok=True)
    add = directory / "parked.add.xml"
    rou = directory / "parked.rou.xml"
    add.write_text("<additional>\n" + "\n".join(adds) + "\n</additional>\n")
    rou.write_text("<routes>\n" + "\n".join(vehs) + "\n</routes>\n")
    return add, rou
