"""Departures in any SUMO scenario, and egos picked from them (docs/sumo.md section 6.2).

:func:`departures` reads the route files of a ``.sumocfg`` (and the vTypes of its additional
files) with ``iterparse``, so big ``.gz`` route files cost little memory; :func:`pick_egos`
picks the first passenger cars that depart once pedestrians are about. Plain XML only: this
module never starts SUMO.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from iwb.core.params import ConfigError
from iwb.sumo.backend import _open_xml

DEFAULT_PASSENGER_TYPES = frozenset({"DEFAULT_VEHTYPE"})
"""SUMO's built-in vType ids of vClass passenger (a vehicle without ``type`` gets
DEFAULT_VEHTYPE)."""
DEFAULT_NON_PASSENGER_TYPES = frozenset(
    {"DEFAULT_PEDTYPE", "DEFAULT_BIKETYPE", "DEFAULT_TAXITYPE", "DEFAULT_RAILTYPE"}
)
_SPLIT = re.compile(r"[,\s]+")


def _cfg_files(cfg: Path, root: ET.Element, key: str) -> list[Path]:
    """The files of option ``key`` (comma or space separated, relative to the cfg's folder)."""
    names: list[str] = []
    for el in root.iter(key):
        names += [n for n in _SPLIT.split(el.get("value", "")) if n]
    return [cfg.parent / n for n in names]


def _top_level(path: Path) -> Iterator[ET.Element]:
    """Each child of the root element, complete, then freed (``iterparse``)."""
    try:
        with _open_xml(path) as fh:
            depth = 0
            root: ET.Element | None = None
            for event, el in ET.iterparse(fh, events=("start", "end")):
                if event == "start":
                    depth += 1
                    root = el if root is None else root
                    continue
                depth -= 1
                if depth == 1 and root is not None:
                    yield el
                    root.clear()
    except (OSError, ET.ParseError, EOFError) as exc:
        raise ConfigError(f"{path}: cannot be read as XML ({exc})") from exc


def _time_s(text: str | None) -> float | None:
    """A SUMO time [s] (``54150``, ``15:02:30``, ``1:15:02:30``), None if not a time
    (``triggered``, ``now``...)."""
    if text is None:
        return None
    try:
        parts = [float(p) for p in text.split(":")]
    except ValueError:
        return None
    if len(parts) > 4:
        return None
    seconds = 0.0
    for part, unit in zip(reversed(parts), (1.0, 60.0, 3600.0, 86400.0), strict=False):
        seconds += part * unit
    return seconds


@dataclass
class _Scan:
    """What the scan of a scenario's files collected."""

    vclass: dict[str, str] = field(default_factory=dict)
    distributions: dict[str, list[str]] = field(default_factory=dict)
    vehicles: list[tuple[float, str, str]] = field(default_factory=list)
    first_person_s: float | None = None

    def vtype(self, el: ET.Element) -> None:
        # SUMO's default vClass of a vType is passenger.
        self.vclass[el.get("id", "")] = el.get("vClass", "passenger")

    def element(self, el: ET.Element) -> None:
        tag = el.tag
        if tag == "vType":
            self.vtype(el)
        elif tag == "vTypeDistribution":
            members = [m for m in _SPLIT.split(el.get("vTypes", "")) if m]
            for child in el.iter("vType"):
                self.vtype(child)
                members.append(child.get("id", ""))
            self.distributions[el.get("id", "")] = members
        elif tag in ("vehicle", "trip"):
            depart = _time_s(el.get("depart"))
            if depart is not None:
                self.vehicles.append((depart, el.get("id", ""), el.get("type", "DEFAULT_VEHTYPE")))
        elif tag in ("person", "personFlow"):
            begin = _time_s(el.get("depart") if tag == "person" else el.get("begin", "0"))
            if begin is not None and (self.first_person_s is None or begin < self.first_person_s):
                self.first_person_s = begin

    def is_passenger(self, vtype: str) -> bool:
        if vtype in self.distributions:
            members = self.distributions[vtype]
            return bool(members) and all(self.is_passenger(m) for m in members)
        if vtype in self.vclass:
            return self.vclass[vtype] == "passenger"
        return vtype in DEFAULT_PASSENGER_TYPES


def _read_cfg(cfg: Path) -> tuple[list[Path], list[Path]]:
    """(route files, additional files) of ``cfg``; ConfigError if it is missing, not XML or
    names no route files, or a named file is missing."""
    if not cfg.is_file():
        raise ConfigError(f"{cfg}: no such SUMO configuration")
    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError) as exc:
        raise ConfigError(f"{cfg}: cannot be read as XML ({exc})") from exc
    routes = _cfg_files(cfg, root, "route-files")
    if not routes:
        raise ConfigError(f"{cfg}: names no route files (<input><route-files value=.../>)")
    additional = _cfg_files(cfg, root, "additional-files")
    for path in (*routes, *additional):
        if not path.is_file():
            raise ConfigError(f"{cfg}: its file {path} does not exist")
    return routes, additional


def departures(cfg: Path) -> tuple[float | None, list[tuple[float, str]]]:
    """(first person's departure [s] or None, [(depart [s], id), ...] sorted by (depart, id))
    of the scenario ``cfg``. Vehicles are the ``<vehicle>`` and ``<trip>`` elements of its route
    files whose vType has vClass passenger: SUMO's DEFAULT_VEHTYPE (no ``type``) counts, a
    vType without ``vClass`` counts (SUMO's default), a ``<vTypeDistribution>`` counts if all
    its members do; vTypes come from the route and additional files, a type defined nowhere
    there does not count. ``<flow>`` elements are ignored (their vehicles have no ids before
    the run), and so are departures that are not times (``triggered``). Persons are
    ``<person>`` (``depart``) and ``<personFlow>`` (``begin``). ConfigError (one line naming the
    file) for a missing or unreadable file or a cfg without route files."""
    routes, additional = _read_cfg(cfg)
    scan = _Scan()
    for path in (*additional, *routes):
        for el in _top_level(path):
            scan.element(el)
    vehicles = sorted((t, vid) for t, vid, vtype in scan.vehicles if scan.is_passenger(vtype))
    return scan.first_person_s, vehicles


def pick_egos(cfg: Path, n: int, *, from_s: float | None = None) -> list[str]:
    """The ids of the first ``n`` passenger vehicles of ``cfg`` (:func:`departures`) departing
    at or after ``from_s`` [s] (default: the first person's departure). ConfigError (one line
    naming the file) if the scenario has fewer (saying how many it has), or no persons and no
    ``from_s``."""
    first_person_s, vehicles = departures(cfg)
    if from_s is None:
        if first_person_s is None:
            raise ConfigError(f"{cfg}: has no persons; give from_s to pick egos")
        from_s = first_person_s
    found = [vid for t, vid in vehicles if t >= from_s][:n]
    if len(found) < n:
        raise ConfigError(
            f"{cfg}: {len(found)} passenger vehicles depart at or after {from_s:g} s, {n} wanted"
        )
    return found
