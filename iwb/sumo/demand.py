"""Ordinary SUMO walkers for the 4-arm intersection (docs/sumo.md section 2).

SUMO's striping model walks them along sidewalks and over the crossings with the signals; they
dodge each other and wait for cars, as at a real intersection. Unlike scripted pedestrians the
plug-in only observes them.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

ARMS = ("N", "E", "S", "W")


def write_intersection_walkers(
    path: Path, period_s: float = 1.0, begin_s: float = 0.0, end_s: float = 3600.0
) -> Path:
    """A route file with one personFlow for each ordered pair of different arms (12 flows),
    each releasing a walker every ``period_s`` at a random place on its first sidewalk; walkers
    cross the junction (straight or turning) and leave at the far end of the target arm.
    About 12 / period_s walkers enter per second."""
    root = ET.Element("routes")
    ET.SubElement(
        root,
        "vType",
        id="iwb_walker",
        vClass="pedestrian",
        speedFactor="1",
        speedDev="0",
        desiredMaxSpeed="1.39",
    )
    for src in ARMS:
        for dst in ARMS:
            if src == dst:
                continue
            flow = ET.SubElement(
                root,
                "personFlow",
                id=f"walk_{src}{dst}",
                type="iwb_walker",
                begin=repr(begin_s),
                end=repr(end_s),
                period=repr(period_s),
                departPos="random",
            )
            ET.SubElement(flow, "walk", {"from": f"{src}C", "to": f"C{dst}", "arrivalPos": "-1"})
    ET.indent(root)
    path.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return path


def write_intersection_vehicles(
    path: Path,
    period_s: float,
    begin_s: float = 0.0,
    end_s: float = 3600.0,
    length_m: float = 4.5,
    width_m: float = 1.8,
) -> Path:
    """A route file with one vehicle flow for each ordered pair of different arms (12 flows:
    straight, left and right turns), each inserting a passenger car (``length_m`` x
    ``width_m``, SUMO's car-following and junction model) every ``period_s`` on the best
    lane at the best speed. About 12 / period_s vehicles enter per second."""
    root = ET.Element("routes")
    ET.SubElement(
        root,
        "vType",
        id="iwb_car",
        vClass="passenger",
        length=repr(length_m),
        width=repr(width_m),
    )
    for src in ARMS:
        for dst in ARMS:
            if src == dst:
                continue
            ET.SubElement(
                root,
                "flow",
                {
                    "id": f"car_{src}{dst}",
                    "type": "iwb_car",
                    "begin": repr(begin_s),
                    "end": repr(end_s),
                    "period": repr(period_s),
                    "from": f"{src}C",
                    "to": f"C{dst}",
                    "departLane": "best",
                    "departSpeed": "max",
                },
            )
    ET.indent(root)
    path.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return path
