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
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from iwb.core.params import ConfigError, IWBConfig, from_mapping, load_profile, read_toml
from iwb.sumo.adapter import Leg, Occlusion, PedestrianScript
from iwb.sumo.route import RoutePath
from iwb.sumo.run import EgoSpec

SCENARIOS_DIR = Path(__file__).resolve().parents[1] / "scenarios"
CONTROLLERS = ("iwb", "none", "oracle", "iwb_thesis", "rss")
"""``iwb``: ours; ``none``: the distracted driver alone; ``oracle``: full braking the instant
the pedestrian changes (the best any system could do; decides "physically unavoidable");
``iwb_thesis``: IWB with the thesis's Information polygons; ``rss``: the Autoware-style stop
rule; ``ttc<T>`` (e.g. ``ttc1.5``): classic TTC AEB with threshold T seconds."""
_TTC = re.compile(r"ttc(\d+(\.\d+)?)")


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
    conflict_xy: tuple[float, float] | None = None
    """World point whose nearest route point is the conflict point (overrides conflict_s_m)."""
    occluders: tuple[tuple[float, float, float, float], ...] = ()
    """Rectangles [s0, l0, s1, l1] in metres along / left of the lane at the conflict point
    (parked cars): they hide pedestrians from an ``onboard`` perception."""
    perception: Literal["v2x", "onboard"] = "v2x"
    grid_zip: tuple[str, ...] = ()
    """Grid keys swept together (paired element by element) instead of crossed."""

    def cases(self) -> list[Case]:
        """Every case of the grid (Cartesian product, keys in file order) that the lateral
        acceleration limit allows (v^2 / R on curves)."""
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
        out = []
        for combo in itertools.product(*axes):
            values: dict[str, Any] = {}
            for part in combo:
                values.update(part)
            case = dataclasses.replace(self.defaults, **values)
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
        net, path, s_conflict = self._conflict(case)
        route = self.route * self.laps
        v = case.car_speed_mps
        ts = self.config.ts_s
        g = load_profile(self.profile).geometry
        x, y, psi = path.pose(s_conflict)
        hx, hy = math.cos(psi), math.sin(psi)
        nx, ny = -hy, hx  # the ego's left
        offset = case.impact_offset_m + (case.impact_pct / 100.0 - 0.5) * 2.0 * g.half_width_m
        px, py = x + offset * nx, y + offset * ny
        vp = case.ped_speed_mps
        if case.ped_walk == "along":
            heading = psi
        else:
            heading = psi + (math.pi / 2 if case.ped_side == "right" else -math.pi / 2)
        lateral = case.ped_lateral_start_m > 0 and case.ped_walk == "cross"
        if lateral:
            dist = case.ped_lateral_start_m + (offset if case.ped_side == "right" else -offset)
        else:
            dist = vp * case.ttc_s
        d_acc = min(case.ped_accel_m, dist)
        t_acc = 2.0 * d_acc / vp if vp > 0 and d_acc > 0 else 0.0
        t_ped = t_acc + (dist - d_acc) / vp if vp > 0 else 0.0
        t_car = max(case.ttc_s, t_ped) if lateral else case.ttc_s
        t0 = t_car - t_ped + case.ped_delay_s
        x0, y0 = px - dist * math.cos(heading), py - dist * math.sin(heading)
        legs: list[Leg] = []
        if t_acc > 0:
            legs.append(Leg(t0, 0.0, heading, vp * vp / (2.0 * d_acc)))
        legs.append(Leg(t0 + t_acc, vp, heading))
        if case.ped_stop_lateral_m > 0 and case.ped_walk == "cross" and vp > 0:
            stop_at = (
                dist - case.ped_stop_lateral_m - (offset if case.ped_side == "right" else -offset)
            )
            if stop_at < d_acc:
                raise ConfigError(f"{self.source}: ped_stop_lateral_m inside the acceleration")
            legs.append(Leg(t0 + t_acc + (stop_at - d_acc) / vp, 0.0, heading))
        if case.change_ttc_s > 0:
            turned = heading + math.radians(case.change_angle_deg)
            legs.append(Leg(t_car - case.change_ttc_s, case.change_speed_mps, turned))
        legs.sort(key=lambda leg: leg.t_start_s)
        # The ego is inserted at t = 0 and first moves in the step ending at 2 ts.
        s0 = s_conflict - v * (t_car - ts)
        if s0 < 0:
            raise ConfigError(
                f"{self.source}: case {self.case_id(case)}: the ego would start "
                f"{-s0:.1f} m before its route begins (increase conflict_s_m or laps)"
            )
        edge_index, pos = path.locate(s0)
        ego = EgoSpec(route[edge_index:], pos, v, self.lane)
        return net, ego, [PedestrianScript("ped", x0, y0, tuple(legs))]

    def _conflict(self, case: Case) -> tuple[Path, RoutePath, float]:
        net = self.net_path(case)
        if not net.exists():
            raise ConfigError(f"{self.source}: net '{net}' not found (run `make nets`?)")
        path = RoutePath(net, self.route * self.laps, self.lane)
        s_conflict = case.conflict_s_m
        if self.conflict_xy is not None:
            s_conflict = path.project(*self.conflict_xy)
        elif case.conflict_angle_deg > 0:
            if case.radius_m <= 0:
                raise ConfigError(f"{self.source}: conflict_angle_deg needs radius_m > 0")
            start_of_last = path.lap_start_m(self.laps - 1, len(self.route))
            s_conflict = start_of_last + math.radians(case.conflict_angle_deg) * case.radius_m
        return net, path, s_conflict

    def perception_model(self, case: Case) -> Occlusion | None:
        """The controller's sensor model: None (perfect information) or the occluders' line of
        sight (``perception = "onboard"``)."""
        if self.perception == "v2x":
            return None
        _, path, s_conflict = self._conflict(case)
        x, y, psi = path.pose(s_conflict)
        hx, hy = math.cos(psi), math.sin(psi)
        polys = []
        for s0, l0, s1, l1 in self.occluders:
            corners = [(s0, l0), (s1, l0), (s1, l1), (s0, l1)]
            polys.append([(x + a * hx - b * hy, y + a * hy + b * hx) for a, b in corners])
        return Occlusion(polys)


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
    "conflict_xy": list,
    "occluders": list,
    "perception": str,
    "grid_zip": list,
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
        if c not in CONTROLLERS and not _TTC.fullmatch(str(c)):
            raise ConfigError(
                f"key 'controllers' has unknown controller {c!r}{where} "
                f"(known: {', '.join(CONTROLLERS)}, ttc<seconds>)"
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
    conflict_xy = data.get("conflict_xy")
    if conflict_xy is not None:
        if len(conflict_xy) != 2 or not all(_is_num(v) for v in conflict_xy):
            raise ConfigError(f"key 'conflict_xy' must be [x, y] in metres{where}")
        conflict_xy = (float(conflict_xy[0]), float(conflict_xy[1]))
    occluders = []
    for i, box in enumerate(data.get("occluders", [])):
        if not isinstance(box, list) or len(box) != 4 or not all(_is_num(v) for v in box):
            raise ConfigError(f"key 'occluders[{i}]' must be [s0, l0, s1, l1] in metres{where}")
        occluders.append(tuple(float(v) for v in box))
    grid_zip = tuple(data.get("grid_zip", []))
    keys = [k for k, _ in grid]
    for key in grid_zip:
        if key not in keys:
            raise ConfigError(f"key 'grid_zip' names '{key}', which is not in [grid]{where}")
    lengths = {len(dict(grid)[k]) for k in grid_zip}
    if len(lengths) > 1:
        raise ConfigError(f"keys in 'grid_zip' need lists of equal length{where}")
    perception = data.get("perception", "v2x")
    if perception not in ("v2x", "onboard"):
        raise ConfigError(f"key 'perception' must be 'v2x' or 'onboard'{where}, got {perception!r}")
    if perception == "onboard" and not occluders:
        raise ConfigError(f"perception 'onboard' needs key 'occluders'{where}")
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
        conflict_xy=conflict_xy,
        occluders=tuple(occluders),  # type: ignore[arg-type]
        perception=perception,
        grid_zip=grid_zip,
    )
    if scenario.laps < 1 or scenario.lane < 0 or scenario.t_end_s <= 0:
        raise ConfigError(f"keys 'laps' >= 1, 'lane' >= 0 and 't_end_s' > 0 required{where}")
    swept = any(k == "radius_m" for k, _ in grid)
    if "{radius_m}" in scenario.net and not swept and defaults.radius_m <= 0:
        raise ConfigError(f"net '{scenario.net}' needs case.radius_m or grid.radius_m{where}")
    return scenario


def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _prefix(exc: ConfigError, table: str) -> str:
    return str(exc).replace("key '", f"key '{table}.", 1)
