"""Scenarios as data: TOML files in ``scenarios/`` (issue 4; thesis chapter 4).

A scenario names a net, the ego's route, the vehicle profile, the controllers to compare and a
crossing pedestrian put on a collision course; ``[case]`` gives the default of every case
parameter and ``[grid]`` lists the values to sweep (the cases are their Cartesian product, in
the order the keys are written). Loading validates everything and names the offending key and
file. See ``scenarios/README.md`` for the keys.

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
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from iwb.core.params import ConfigError, IWBConfig, from_mapping, read_toml
from iwb.sumo.adapter import Leg, PedestrianScript
from iwb.sumo.route import RoutePath
from iwb.sumo.run import EgoSpec

SCENARIOS_DIR = Path(__file__).resolve().parents[1] / "scenarios"
CONTROLLERS = ("iwb", "none", "oracle", "iwb_thesis")
"""``iwb``: ours; ``none``: the distracted driver alone; ``oracle``: full braking the instant
the pedestrian changes (the best any system could do; decides "physically unavoidable");
``iwb_thesis``: IWB with the thesis's Information polygons."""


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
            ("change_ttc_s", 0.0 <= self.change_ttc_s < self.ttc_s, "in [0, ttc_s) s"),
            ("change_speed_mps", 0.0 <= self.change_speed_mps <= 10.0, "in [0, 10] m/s"),
        )
        for key, ok, rule in checks:
            if not ok:
                raise ConfigError(f"key '{key}' must be {rule}, got {getattr(self, key)!r}")

    @property
    def car_speed_mps(self) -> float:
        return self.car_speed_kmh / 3.6

    @property
    def t_change_s(self) -> float:
        """Simulation time of the sudden change [s] (inf without one)."""
        return self.ttc_s - self.change_ttc_s if self.change_ttc_s > 0 else math.inf


CASE_FIELDS = tuple(f.name for f in dataclasses.fields(Case))


@dataclass(frozen=True)
class Scenario:
    """A validated scenario file."""

    name: str
    description: str
    net: str
    route: tuple[str, ...]
    lane: int
    laps: int
    profile: str
    controllers: tuple[str, ...]
    t_end_s: float
    seed: int
    max_lateral_accel_mps2: float
    defaults: Case
    grid: tuple[tuple[str, tuple[Any, ...]], ...]
    source: Path
    config: IWBConfig = field(default_factory=IWBConfig)

    def cases(self) -> list[Case]:
        """Every case of the grid (Cartesian product, keys in file order) that the lateral
        acceleration limit allows (v^2 / R on curves)."""
        keys = [k for k, _ in self.grid]
        out = []
        for values in itertools.product(*(v for _, v in self.grid)):
            case = dataclasses.replace(self.defaults, **dict(zip(keys, values, strict=True)))
            if case.radius_m > 0 and case.car_speed_mps**2 / case.radius_m > (
                self.max_lateral_accel_mps2 + 1e-9
            ):
                continue
            out.append(case)
        return out

    def case_id(self, case: Case) -> str:
        """Stable id from the swept values, e.g. ``car_speed_kmh=50,ped_side=right``."""
        return ",".join(f"{k}={_fmt(getattr(case, k))}" for k, _ in self.grid) or "default"

    def net_path(self, case: Case) -> Path:
        name = self.net.replace("{radius_m}", _fmt(case.radius_m))
        path = Path(name)
        if path.suffix != ".xml":
            from iwb.sumo.nets import NETS_DIR

            path = NETS_DIR / f"{name}.net.xml"
        elif not path.is_absolute():
            path = self.source.parent / path
        return path

    def build(self, case: Case) -> tuple[Path, EgoSpec, list[PedestrianScript]]:
        """Net file, ego and scripted pedestrian of ``case`` (the collision course)."""
        net = self.net_path(case)
        if not net.exists():
            raise ConfigError(f"{self.source}: net '{net}' not found (run `make nets`?)")
        route = self.route * self.laps
        path = RoutePath(net, route, self.lane)
        s_conflict = case.conflict_s_m
        if case.conflict_angle_deg > 0:
            if case.radius_m <= 0:
                raise ConfigError(f"{self.source}: conflict_angle_deg needs radius_m > 0")
            start_of_last = path.lap_start_m(self.laps - 1, len(self.route))
            s_conflict = start_of_last + math.radians(case.conflict_angle_deg) * case.radius_m
        v = case.car_speed_mps
        ts = self.config.ts_s
        # The ego is inserted at t = 0 and first moves in the step ending at 2 ts.
        s0 = s_conflict - v * (case.ttc_s - ts)
        if s0 < 0:
            raise ConfigError(
                f"{self.source}: case {self.case_id(case)}: the ego would start "
                f"{-s0:.1f} m before its route begins (increase conflict_s_m or laps)"
            )
        edge_index, pos = path.locate(s0)
        ego = EgoSpec(route[edge_index:], pos, v, self.lane)
        x, y, psi = path.pose(s_conflict)
        nx, ny = -math.sin(psi), math.cos(psi)  # the ego's left
        px, py = x + case.impact_offset_m * nx, y + case.impact_offset_m * ny
        heading = psi + (math.pi / 2 if case.ped_side == "right" else -math.pi / 2)
        d = case.ped_speed_mps * case.ttc_s
        x0, y0 = px - d * math.cos(heading), py - d * math.sin(heading)
        legs = [Leg(0.0, case.ped_speed_mps, heading)]
        if case.change_ttc_s > 0:
            turned = heading + math.radians(case.change_angle_deg)
            legs.append(Leg(case.t_change_s, case.change_speed_mps, turned))
        return net, ego, [PedestrianScript("ped", x0, y0, tuple(legs))]


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


_TOP_KEYS = {
    "name": str,
    "description": str,
    "net": str,
    "route": list,
    "lane": int,
    "laps": int,
    "profile": str,
    "controllers": list,
    "t_end_s": float,
    "seed": int,
    "max_lateral_accel_mps2": float,
    "case": dict,
    "grid": dict,
    "config": dict,
}


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario TOML (a path, or a name in ``scenarios/``)."""
    p = Path(path)
    if not p.suffix and not p.exists():
        p = SCENARIOS_DIR / f"{p}.toml"
    data = read_toml(p)
    where = f" in {p}"
    for key, value in data.items():
        want = _TOP_KEYS.get(key)
        if want is None:
            raise ConfigError(f"unknown key '{key}'{where}")
        ok = isinstance(value, want) and not isinstance(value, bool)
        if want is float:
            ok = isinstance(value, int | float) and not isinstance(value, bool)
            ok = ok and math.isfinite(value)
        if not ok:
            raise ConfigError(f"key '{key}' must be a {want.__name__}{where}, got {value!r}")
    for key in ("name", "net", "route"):
        if key not in data:
            raise ConfigError(f"missing key '{key}'{where}")
    route = tuple(data["route"])
    if not route or not all(isinstance(e, str) for e in route):
        raise ConfigError(f"key 'route' must be a non-empty list of edge ids{where}")
    controllers = tuple(data.get("controllers", ["iwb", "none"]))
    for c in controllers:
        if c not in CONTROLLERS:
            raise ConfigError(
                f"key 'controllers' has unknown controller {c!r}{where} "
                f"(known: {', '.join(CONTROLLERS)})"
            )
    try:
        defaults = from_mapping(Case, data.get("case", {}), where="")
    except ConfigError as exc:
        raise ConfigError(f"{_prefix(exc, 'case')}{where}") from None
    grid: list[tuple[str, tuple[Any, ...]]] = []
    for key, values in data.get("grid", {}).items():
        if key not in CASE_FIELDS:
            raise ConfigError(f"unknown key 'grid.{key}'{where}")
        if not isinstance(values, list) or not values:
            raise ConfigError(f"key 'grid.{key}' must be a non-empty list{where}")
        checked = []
        for i, v in enumerate(values):
            try:
                case = from_mapping(Case, {**data.get("case", {}), key: v}, where="")
            except ConfigError as exc:
                msg = str(exc).replace(f"'{key}'", f"'grid.{key}[{i}]'")
                raise ConfigError(f"{msg}{where}") from None
            checked.append(getattr(case, key))
        grid.append((key, tuple(checked)))
    try:
        config = from_mapping(IWBConfig, data.get("config", {}), where="")
    except ConfigError as exc:
        raise ConfigError(f"{_prefix(exc, 'config')}{where}") from None
    scenario = Scenario(
        name=data["name"],
        description=data.get("description", ""),
        net=data["net"],
        route=route,
        lane=data.get("lane", 1),
        laps=data.get("laps", 1),
        profile=data.get("profile", "sumo_ego"),
        controllers=controllers,
        t_end_s=float(data.get("t_end_s", 20.0)),
        seed=data.get("seed", 1),
        max_lateral_accel_mps2=float(data.get("max_lateral_accel_mps2", math.inf)),
        defaults=defaults,
        grid=tuple(grid),
        source=p,
        config=config,
    )
    if scenario.laps < 1 or scenario.lane < 0 or scenario.t_end_s <= 0:
        raise ConfigError(f"keys 'laps' >= 1, 'lane' >= 0 and 't_end_s' > 0 required{where}")
    swept = any(k == "radius_m" for k, _ in grid)
    if "{radius_m}" in scenario.net and not swept and defaults.radius_m <= 0:
        raise ConfigError(f"net '{scenario.net}' needs case.radius_m or grid.radius_m{where}")
    return scenario


def _prefix(exc: ConfigError, table: str) -> str:
    return str(exc).replace("key '", f"key '{table}.", 1)


def scenario_summary(s: Scenario) -> Mapping[str, Any]:
    """Small dict for manifests."""
    return {"name": s.name, "source": str(s.source), "cases": len(s.cases())}
