"""Scenarios as data: TOML files in ``scenarios/`` (thesis chapter 4; no SUMO here).

A scenario names a net, the ego's route, the vehicle profile, the controllers to compare and a
crossing pedestrian put on a collision course; ``[case]`` gives the default of every case
parameter and ``[grid]`` lists the values to sweep (the cases are their Cartesian product, in
the order the keys are written). Loading goes through the same typed loader as profiles and
configs (:func:`iwb.core.params.from_mapping`) and names the offending key and file. See
``scenarios/README.md`` for the keys; :mod:`iwb.cases` turns a case into a SUMO run.

Geometry of a case (both frames SI, x east, y north): the *conflict point* P is the ego lane
centre at route distance ``conflict_s_m``, shifted ``impact_offset_m`` to the ego's left. The
pedestrian walks perpendicular to the lane towards P from the ego's ``ped_side`` at
``ped_speed_mps`` and would reach it after ``ttc_s``, exactly when the ego's front bumper does
at its cruise speed: every case is a collision course without a system. A sudden change
(``change_ttc_s`` > 0) switches the pedestrian, ``change_ttc_s`` before it would reach P, to
``change_speed_mps`` and turns its direction by ``change_angle_deg`` counter-clockwise.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import re
import typing
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from iwb.core.params import (
    AY_EPS_MPS2,
    ConfigError,
    IWBConfig,
    VehicleProfile,
    coerce,
    from_mapping,
    load_profile,
    profile_file,
    read_toml,
)
from iwb.core.registry import check_name
from iwb.core.units import kmh_to_mps
from iwb.paths import project_dir

SCENARIOS_DIR = project_dir("scenarios")


@dataclass(frozen=True, slots=True)
class Case:
    """One case of a scenario (see the module docstring for the geometry)."""

    car_speed_kmh: float = 50.0
    ped_speed_mps: float = 1.5
    ped_side: Literal["right", "left"] = "right"
    ttc_s: float = 4.0
    conflict_s_m: float = 250.0
    conflict_angle_deg: float = 0.0
    """Ring curves: > 0 puts the conflict point at this arc angle of the *last* lap (the ring
    starts at 0 deg; the crossing node is at 240 deg) and overrides conflict_s_m."""
    impact_offset_m: float = 0.0
    impact_pct: float = 50.0
    """Where on the car's front the pedestrian's path meets it: 0 right edge, 100 left edge
    (Euro NCAP impact location); adds to impact_offset_m."""
    ped_walk: Literal["cross", "along"] = "cross"
    """``cross``: perpendicular to the lane; ``along``: in the ego's direction (Euro NCAP
    CPLA), caught up from behind."""
    ped_heading_deg: float = 0.0
    """Crossing only: the walking direction turned this far [deg] from perpendicular, > 0
    towards the car's direction of travel (a component along the lane, walking with the car),
    < 0 towards the oncoming car; the path still passes the conflict point at the same time,
    and lateral distances (``ped_lateral_start_m``, ``ped_stop_lateral_m``) stay lateral
    (Euro NCAP's heading robustness layer)."""
    ped_lateral_start_m: float = 0.0
    """> 0 (crossing only): the pedestrian starts this far from the ego path's centre line and
    waits, so that it still arrives with the car; the car then starts at a TTC of at least
    ttc_s (Euro NCAP). 0: it walks from vp * ttc_s away from the start."""
    ped_accel_m: float = 0.0
    """> 0: the pedestrian accelerates from standstill to ped_speed_mps over this distance."""
    ped_delay_s: float = 0.0
    """Shift of the pedestrian's timing [s]: > 0 it arrives late (passes behind the car),
    < 0 early (crosses ahead); near-miss cases."""
    ped_stop_lateral_m: float = 0.0
    """> 0 (crossing only): the pedestrian stops when it is this far from the ego path's centre
    line (e.g. at the kerb)."""
    radius_m: float = 0.0
    """Curve radius [m]: fills ``{radius_m}`` in the net name; 0 on straight roads."""
    change_ttc_s: float = 0.0
    """> 0: a sudden change this long before the pedestrian would reach P; 0: none."""
    change_speed_mps: float = 0.0
    change_angle_deg: float = 0.0

    def __post_init__(self) -> None:
        checks = (
            ("car_speed_kmh", 0.0 < self.car_speed_kmh <= 130.0, "in (0, 130] km/h"),
            ("ped_speed_mps", 0.0 <= self.ped_speed_mps <= 10.0, "in [0, 10] m/s"),
            ("ttc_s", 0.0 < self.ttc_s <= 60.0, "in (0, 60] s"),
            ("conflict_s_m", self.conflict_s_m >= 0.0, ">= 0 m"),
            ("radius_m", self.radius_m >= 0.0, ">= 0 m"),
            ("conflict_angle_deg", 0.0 <= self.conflict_angle_deg < 360.0, "in [0, 360) deg"),
            ("impact_pct", 0.0 <= self.impact_pct <= 100.0, "in [0, 100] %"),
            ("ped_heading_deg", -60.0 <= self.ped_heading_deg <= 60.0, "in [-60, 60] deg"),
            ("ped_lateral_start_m", self.ped_lateral_start_m >= 0.0, ">= 0 m"),
            ("ped_accel_m", self.ped_accel_m >= 0.0, ">= 0 m"),
            ("ped_stop_lateral_m", self.ped_stop_lateral_m >= 0.0, ">= 0 m"),
            ("change_ttc_s", 0.0 <= self.change_ttc_s < self.ttc_s, "in [0, ttc_s) s"),
            ("change_speed_mps", 0.0 <= self.change_speed_mps <= 10.0, "in [0, 10] m/s"),
        )
        for key, ok, rule in checks:
            if not ok:
                raise ConfigError(f"key '{key}' must be {rule}, got {getattr(self, key)!r}")

    @property
    def car_speed_mps(self) -> float:
        return kmh_to_mps(self.car_speed_kmh)

    @property
    def t_change_s(self) -> float:
        """Simulation time of the sudden change [s] (inf without one)."""
        return self.ttc_s - self.change_ttc_s if self.change_ttc_s > 0 else math.inf


CASE_FIELDS = tuple(f.name for f in dataclasses.fields(Case))
_TWICE = "(its runs would be counted twice)"
_STEM = re.compile(r"(?!.*\.\.)[A-Za-z0-9][A-Za-z0-9_.+-]*")
"""A scenario ``name``: a plain file stem (it names the default table, results/NAME.csv)."""
Grid = tuple[tuple[str, tuple[Any, ...]], ...]


def id_value(v: Any) -> str:
    """A case parameter as written in run ids and net names (``50``, ``12.5``, ``right``)."""
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def _parse_grid(value: Any, key: str, where: str) -> Grid:
    """``[grid]``: case keys -> non-empty lists, each element checked against Case's type."""
    src = f" in {where}" if where else ""
    if not isinstance(value, dict):
        raise ConfigError(f"key '{key}' must be a table{src}")
    hints = typing.get_type_hints(Case)
    grid = []
    for name, values in value.items():
        if name not in CASE_FIELDS:
            raise ConfigError(f"unknown key '{key}.{name}'{src}")
        if not isinstance(values, list) or not values:
            raise ConfigError(f"key '{key}.{name}' must be a non-empty list{src}")
        checked = tuple(
            coerce(hints[name], v, f"{key}.{name}[{i}]", where) for i, v in enumerate(values)
        )
        grid.append((name, checked))
    return tuple(grid)


@dataclass(frozen=True)
class Scenario:
    """A validated scenario file (the TOML keys are the field names)."""

    name: str
    """A plain file stem (letters, digits, ``_``, ``-``, ``+``, ``.``; no ``..``): run ids and the
    default table ``results/NAME.csv`` are made from it."""
    net: str
    """A shipped net's name (``{radius_m}`` is filled per case) or a ``.net.xml`` path,
    relative to the scenario file."""
    route: tuple[str, ...]
    description: str = ""
    lane: int = 1
    laps: int = 1
    profile: str = "sumo_ego"
    """A built-in profile name or a ``.toml`` path, relative to the scenario file."""
    controllers: tuple[str, ...] = ("iwb", "none")
    """Controller names of :mod:`iwb.core.registry`."""
    t_end_s: float = 20.0
    seed: int = 1
    max_lateral_accel_mps2: float = math.inf
    case: Case = field(default_factory=Case)
    """The default case: every case parameter not swept in ``grid``."""
    grid: Grid = field(default=(), metadata={"parse": _parse_grid})
    """Swept case parameters in file order: (key, values)."""
    config: IWBConfig = field(default_factory=IWBConfig)
    conflict_xy: tuple[float, float] | None = None
    """World point whose nearest route point is the conflict point (overrides conflict_s_m)."""
    occluders: tuple[tuple[float, float, float, float], ...] = ()
    """Rectangles [s0, l0, s1, l1] in metres along / left of the lane at the conflict point
    (parked cars): they hide pedestrians from an ``onboard`` perception."""
    perception: Literal["v2x", "onboard"] = "v2x"
    grid_zip: tuple[str, ...] = ()
    """Grid keys swept together (paired element by element) instead of crossed."""
    source: Path = field(default=Path(), metadata={"from_file": False})
    """The file it was loaded from."""

    def __post_init__(self) -> None:
        if not (isinstance(self.name, str) and _STEM.fullmatch(self.name)):
            raise ConfigError(
                f"key 'name' must be a plain file stem (letters, digits, '_', '-', '+', '.'; no "
                f"path, no '..'), got {self.name!r}"
            )
        if not self.route:
            raise ConfigError("key 'route' must be a non-empty list of edge ids")
        if not self.controllers:
            raise ConfigError("key 'controllers' must be a non-empty list (0 runs)")
        canonical: list[str] = []
        for i, name in enumerate(self.controllers):
            try:
                canon = check_name(name)
            except ConfigError as exc:
                raise ConfigError(f"key 'controllers[{i}]': {exc}") from None
            if canon in canonical:
                j = canonical.index(canon)
                same = "" if name == self.controllers[j] else f" ({name!r} is {canon!r})"
                raise ConfigError(f"key 'controllers[{i}]' repeats controllers[{j}]{same} {_TWICE}")
            canonical.append(canon)
        for key, values in self.grid:
            for i, v in enumerate(values):
                try:
                    dataclasses.replace(self.case, **{key: v})
                except ConfigError as exc:
                    raise ConfigError(str(exc).replace(f"'{key}'", f"'grid.{key}[{i}]'")) from None
        keys = [k for k, _ in self.grid]
        for key in self.grid_zip:
            if key not in keys:
                raise ConfigError(f"key 'grid_zip' names '{key}', which is not in [grid]")
        if len({len(dict(self.grid)[k]) for k in self.grid_zip}) > 1:
            raise ConfigError("keys in 'grid_zip' need lists of equal length")
        self._check_repeats()
        if self.perception == "onboard" and not self.occluders:
            raise ConfigError("perception 'onboard' needs key 'occluders'")
        if self.laps < 1 or self.lane < 0 or self.t_end_s <= 0:
            raise ConfigError("keys 'laps' >= 1, 'lane' >= 0 and 't_end_s' > 0 required")
        swept = "radius_m" in keys
        if "{radius_m}" in self.net and not swept and self.case.radius_m <= 0:
            raise ConfigError(f"net '{self.net}' needs case.radius_m or grid.radius_m")
        self._check_runs_reach_the_conflict()

    def _check_repeats(self) -> None:
        """No run id twice: no repeated value in a crossed grid list, no repeated grid_zip
        tuple (values compared as written in run ids)."""
        zipped = [(k, v) for k, v in self.grid if k in self.grid_zip]
        for key, values in self.grid:
            if key in self.grid_zip:
                continue
            seen: dict[str, int] = {}
            for i, v in enumerate(map(id_value, values)):
                if v in seen:
                    first = f"grid.{key}[{seen[v]}]"
                    raise ConfigError(f"key 'grid.{key}[{i}]' = {v} repeats {first} {_TWICE}")
                seen[v] = i
        tuples: dict[tuple[str, ...], int] = {}
        for i, xs in enumerate(zip(*(v for _, v in zipped), strict=True)):
            ids = tuple(map(id_value, xs))
            if ids in tuples:
                names = ", ".join(f"'grid.{k}[{i}]'" for k, _ in zipped)
                written = ", ".join(f"{k}={x}" for (k, _), x in zip(zipped, ids, strict=True))
                raise ConfigError(
                    f"keys {names} ({written}) repeat element [{tuples[ids]}] of the "
                    f"grid_zip keys {_TWICE}"
                )
            tuples[ids] = i

    def _check_runs_reach_the_conflict(self) -> None:
        """At least one case passes max_lateral_accel_mps2, and t_end_s exceeds every allowed
        case's ttc_s + max(ped_delay_s, 0) (the exact check, with the net and the profile, is
        :func:`iwb.cases.build_case`'s). Works on the swept values, not the grid's product."""
        limit, timing = ("car_speed_kmh", "radius_m"), ("ttc_s", "ped_delay_s")
        if not any(self._allows(c["car_speed_kmh"], c["radius_m"]) for c in self._combos(limit)):
            raise ConfigError(
                f"key 'max_lateral_accel_mps2' = {self.max_lateral_accel_mps2:g} m/s^2 drops "
                "every case of the grid (0 runs)"
            )
        zipped = set(self.grid_zip)
        if zipped & set(limit) and zipped & set(timing):  # paired: only allowed pairs count
            combos = [
                c
                for c in self._combos((*limit, *timing))
                if self._allows(c["car_speed_kmh"], c["radius_m"])
            ]
        else:
            combos = list(self._combos(timing))

        def need(c: dict[str, Any]) -> float:
            return float(c["ttc_s"]) + max(float(c["ped_delay_s"]), 0.0)

        worst = max(combos, key=need)
        if self.t_end_s <= need(worst):
            swept = [k for k in timing if k in dict(self.grid)]
            which = ", ".join(f"{k}={id_value(worst[k])}" for k in swept)
            raise ConfigError(
                f"key 't_end_s' = {self.t_end_s:g} s must exceed the time to the conflict point, "
                f"ttc_s + max(ped_delay_s, 0) = {need(worst):g} s"
                + (f", of the cases with {which}" if which else "")
                + " (its runs would end before it, without a collision)"
            )

    def _combos(self, keys: tuple[str, ...]) -> Iterator[dict[str, Any]]:
        """The distinct value combinations that ``keys`` take over the grid (the default case's
        value for an unswept key): the product of only these keys' axes."""
        axes: list[list[dict[str, Any]]] = []
        for key, values in self.grid:
            if key in keys and key not in self.grid_zip:
                axes.append([{key: v} for v in values])
        zipped = [(k, v) for k, v in self.grid if k in keys and k in self.grid_zip]
        if zipped:
            names = [k for k, _ in zipped]
            tuples = dict.fromkeys(zip(*(v for _, v in zipped), strict=True))
            axes.append([dict(zip(names, xs, strict=True)) for xs in tuples])
        for combo in itertools.product(*axes):
            out = {k: getattr(self.case, k) for k in keys}
            for part in combo:
                out.update(part)
            yield out

    def _allows(self, car_speed_kmh: float, radius_m: float) -> bool:
        """Whether max_lateral_accel_mps2 lets a case of this speed and radius run."""
        ay = kmh_to_mps(car_speed_kmh) ** 2 / radius_m if radius_m > 0 else 0.0
        return ay <= self.max_lateral_accel_mps2 + AY_EPS_MPS2

    def cases(self) -> list[Case]:
        """Every case of the grid (Cartesian product, keys in file order) that the lateral
        acceleration limit allows (v^2 / R on curves)."""
        return list(self.iter_cases())

    def iter_cases(self) -> Iterator[Case]:
        """:meth:`cases`, lazily (a large grid's cases are made one at a time)."""
        crossed = [(k, v) for k, v in self.grid if k not in self.grid_zip]
        zipped = [(k, v) for k, v in self.grid if k in self.grid_zip]
        axes: list[list[dict[str, Any]]] = [[{k: x} for x in v] for k, v in crossed]
        if zipped:
            axes.append(
                [
                    dict(zip([k for k, _ in zipped], xs, strict=True))
                    for xs in zip(*(v for _, v in zipped), strict=True)
                ]
            )
        for combo in itertools.product(*axes):
            values: dict[str, Any] = {}
            for part in combo:
                values.update(part)
            case = dataclasses.replace(self.case, **values)
            if self._allows(case.car_speed_kmh, case.radius_m):
                yield case

    def profile_path(self) -> Path:
        """The ``profile``'s TOML file (a relative path is taken from the scenario's folder)."""
        return profile_file(self.profile, relative_to=self.source.parent)

    def vehicle_profile(self) -> VehicleProfile:
        """The loaded ``profile`` (see :meth:`profile_path`)."""
        return load_profile(self.profile_path())

    def case_id(self, case: Case) -> str:
        """Stable id from the swept values, e.g. ``car_speed_kmh=50,ped_side=right``."""
        return ",".join(f"{k}={id_value(getattr(case, k))}" for k, _ in self.grid) or "default"

    def net_path(self, case: Case) -> Path:
        """The case's net file: ``sumo_nets/NAME.net.xml`` for a name, else the path."""
        name = self.net.replace("{radius_m}", id_value(case.radius_m))
        path = Path(name)
        if path.suffix != ".xml":
            path = project_dir("sumo_nets") / f"{name}.net.xml"
        elif not path.is_absolute():
            path = self.source.parent / path
        return path


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario TOML (a path, or a name in ``scenarios/``), its vehicle
    profile included."""
    p = Path(path)
    if not p.suffix and not p.exists():
        p = SCENARIOS_DIR / f"{p}.toml"
    scenario = from_mapping(Scenario, read_toml(p), where=str(p), fixed={"source": p})
    try:
        scenario.vehicle_profile()
    except ConfigError as exc:
        raise ConfigError(f"key 'profile' in {p}: {exc}") from None
    return scenario
