"""Bad nets, routes and speeds: one-line errors naming the file and the scenario key, on the
paths a user meets (build_case, Simulation, `iwb run`, `iwb batch`), and nets that carry
every car speed the scenario format accepts."""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path

import pytest

from iwb.cases import build_case, run_case
from iwb.cli import main
from iwb.core.params import AY_MAX_MPS2, ConfigError
from iwb.scenario import Case, Scenario, load_scenario
from iwb.sumo import nets
from iwb.sumo import route as route_mod
from iwb.sumo.backend import Simulation, SumoError, SumoRun
from iwb.sumo.route import RoutePath, read_net

STRAIGHT = nets.net_path("straight")


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def _good() -> str:
    return STRAIGHT.read_text()


def _lane_shape(text: str, lane_id: str) -> str:
    start = text.index(f'<lane id="{lane_id}"')
    shape = text.index('shape="', start) + len('shape="')
    return text[shape : text.index('"', shape)]


BAD_NETS: dict[str, tuple[bytes | str, str]] = {
    # name: (file content, what the one-line message must say)
    "empty": ("", "is empty"),
    "blank": ("  \n", "not well-formed XML: no element found"),
    "truncated": ("HALF", "not well-formed XML"),
    "defect_then_truncated": ("EDGE_HALF", "not well-formed XML"),  # XML errors come first
    "random_bytes": (bytes(range(7, 250, 3)) * 8, "not well-formed XML"),
    "not_a_net": ('<routes><vehicle id="v" depart="0"/></routes>', "root element is <routes>"),
    "edge_without_id": ("EDGE", "<edge> has no 'id'"),
    "lane_without_id": ("LANE", "<lane> (in edge 'WM') has no 'id'"),
    "shape_not_numeric": ("SHAPE_X", "shape has point 'x'"),
    "shape_one_point": ("SHAPE_1", "shape has 1 point(s), needs at least 2"),
    "shape_nan": ("SHAPE_NAN", "non-finite point"),
    "speed_not_numeric": ("SPEED", "speed='fast' is not a number >= 0"),
    "connection_to_missing_lane": ("CONN", "toLane=7: edge 'ME' has 2 lane(s)"),
    # Well-formed, and yet SUMO 1.28 segfaults on these three (libsumo and the sumo binary):
    "no_version": ("VERSION", "<net> has no valid 'version'"),
    "connection_without_via": ("VIA", "has no 'via' although junction 'M' has internal lanes"),
    "junction_edge_without_function": ("FUNC", "<edge id=':M_0'>: junction edges"),
}


def _bad_net(tmp_path: Path, name: str) -> tuple[Path, str]:
    content, expect = BAD_NETS[name]
    good = _good()
    shape = _lane_shape(good, "WM_1")
    edits = {
        "HALF": good[: len(good) // 2],
        "EDGE_HALF": good.replace('<edge id="WM"', "<edge", 1)[: len(good) - 200],
        "VERSION": good.replace('<net version="', '<net xversion="', 1),
        "EDGE": good.replace('<edge id="WM"', "<edge", 1),
        "LANE": good.replace('<lane id="WM_1"', "<lane", 1),
        "SHAPE_X": good.replace(shape, "1,2 x", 1),
        "SHAPE_1": good.replace(shape, "1,2", 1),
        "SHAPE_NAN": good.replace(shape, "0,0 nan,1", 1),
        "SPEED": good.replace('speed="', 'speed="fast" x="', 1),
        "VIA": good.replace(' via=":M_1_0"', "", 1),
        "FUNC": good.replace('<edge id=":M_0" function="internal"', '<edge id=":M_0"', 1),
        "CONN": good.replace(
            'from="WM" to="ME" fromLane="1" toLane="1"',
            'from="WM" to="ME" fromLane="1" toLane="7"',
            1,
        ),
    }
    if isinstance(content, str):
        content = edits.get(content, content)
    path = tmp_path / f"{name}.net.xml"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    return path, expect


def _scenario(
    tmp_path: Path,
    net: str | Path,
    route: str = '["WM", "ME"]',
    *,
    lane: int = 1,
    case: str = "conflict_s_m = 260.0",
    extra: str = "",
    speed_kmh: float = 50.0,
) -> Path:
    path = tmp_path / "scen.toml"
    path.write_text(
        f'name = "bad"\nnet = "{net}"\nroute = {route}\nlane = {lane}\n'
        f'controllers = ["none"]\nt_end_s = 8.0\n{extra}\n'
        f"[case]\n{case}\nttc_s = 4.0\ncar_speed_kmh = {speed_kmh}\n"
    )
    return path


def _one_line_error(exc: BaseException, *parts: str) -> str:
    msg = str(exc)
    assert "\n" not in msg, msg
    for part in parts:
        assert part in msg, f"{part!r} not in {msg!r}"
    return msg


def _build(toml: Path) -> tuple[Scenario, Case]:
    scenario = load_scenario(toml)
    return scenario, scenario.cases()[0]


# ----------------------------------------------------------------------------- task 1: bad nets


@pytest.mark.parametrize("name", sorted(BAD_NETS))
def test_bad_net_is_a_config_error_naming_the_file_and_key(tmp_path: Path, name: str) -> None:
    bad, expect = _bad_net(tmp_path, name)
    toml = _scenario(tmp_path, bad)
    with pytest.raises(ConfigError) as info:
        build_case(*_build(toml))
    _one_line_error(info.value, str(toml), "key 'net'", str(bad), expect)


@pytest.mark.parametrize("name", sorted(BAD_NETS))
def test_bad_net_is_a_sumo_error_before_sumo_starts(tmp_path: Path, name: str) -> None:
    bad, expect = _bad_net(tmp_path, name)
    with pytest.raises(SumoError) as info:
        Simulation(SumoRun(net=bad))
    _one_line_error(info.value, f"net file {bad}", expect)
    # The same net named by a user's .sumocfg.
    cfg = tmp_path / "user.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{bad.name}"/></input></configuration>')
    with pytest.raises(SumoError) as info:
        Simulation(SumoRun(sumocfg=cfg))
    _one_line_error(info.value, str(bad), expect)


def test_read_net_refuses_directories_and_missing_files(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="net file is a directory"):
        read_net(tmp_path)
    with pytest.raises(ConfigError, match="net file not found"):
        read_net(tmp_path / "none.net.xml")


def test_good_nets_pass_the_check() -> None:
    for name in nets.DEFAULT_NETS:
        read_net(nets.net_path(name))  # no error
    with Simulation(SumoRun(net=STRAIGHT)) as sim:
        sim.step()


def test_cli_run_bad_net_exits_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad, expect = _bad_net(tmp_path, "truncated")
    toml = _scenario(tmp_path, bad)
    assert main(["run", str(toml), "--case", "0"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("iwb: error: ")
    _one_line_error(RuntimeError(err), str(toml), "key 'net'", str(bad), expect)


def test_cli_batch_bad_net_records_one_line_per_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad, expect = _bad_net(tmp_path, "lane_without_id")
    toml = _scenario(tmp_path, bad)
    table = tmp_path / "out.csv"
    rc = main(["batch", str(toml), "--out", str(table), "--workers", "1", "--quiet"])
    assert rc != 0
    with table.open() as f:
        rows = list(csv.DictReader(f))
    assert [r["status"] for r in rows] == ["error"]
    _one_line_error(RuntimeError(rows[0]["error"]), "key 'net'", str(bad), expect)


# ----------------------------------------------------------------------------- task 2: routes


@pytest.mark.parametrize(
    ("route", "lane", "key", "expect"),
    [
        ('["WM", "XX"]', 1, "route[1]", "edge 'XX' is not in"),
        ('["WN", "ME"]', 1, "route[0]", "did you mean 'WM'"),
        ('["WM", "EM"]', 1, "route[1]", "edge 'EM' does not follow edge 'WM'"),
        ('["WM", ":M_1"]', 1, "route[1]", "a route lists normal edges only"),
        ('["WM", "ME"]', 5, "lane", "edge 'WM' has no lane 5 (lanes 0..1, car lanes: 1)"),
        ('["WM", "ME"]', 0, "lane", "lane 0 of edge 'WM' is closed to cars"),
    ],
)
def test_route_errors_name_the_key_and_the_file(
    tmp_path: Path, route: str, lane: int, key: str, expect: str
) -> None:
    toml = _scenario(tmp_path, "straight", route, lane=lane)
    with pytest.raises(ConfigError) as info:
        build_case(*_build(toml))
    _one_line_error(info.value, str(toml), f"key '{key}'", str(STRAIGHT), expect)


def test_route_error_keys_on_repeated_routes_and_turn_lanes(tmp_path: Path) -> None:
    # A ring route repeated 3 times that does not close: C1 (A -> X) cannot follow itself.
    toml = _scenario(
        tmp_path,
        "curve_r{radius_m}",
        '["C1"]',
        case="radius_m = 10.0\nconflict_angle_deg = 120.0",
        extra="laps = 3",
        speed_kmh=20.0,
    )
    with pytest.raises(ConfigError) as info:
        build_case(*_build(toml))
    _one_line_error(
        info.value, "key 'route[0]' (lap 2 of 3)", "edge 'C1' does not follow edge 'C1'"
    )
    # The left turn W -> N leaves from the turn lane 2 only: the key at fault is the lane.
    toml = _scenario(tmp_path, "intersection", '["WC", "CN"]', case="conflict_s_m = 100.0")
    with pytest.raises(ConfigError) as info:
        build_case(*_build(toml))
    _one_line_error(
        info.value, "key 'lane'", "lane 1 of edge 'WC' has no connection to edge 'CN'", "(lane 2"
    )


def test_route_path_raises_route_error_with_key_and_index() -> None:
    with pytest.raises(route_mod.RouteError) as info:
        RoutePath(STRAIGHT, ["WM", "ME", "nowhere"])
    assert (info.value.key, info.value.index) == ("route", 2)
    with pytest.raises(route_mod.RouteError) as info:
        RoutePath(STRAIGHT, ["WM"], lane=3)
    assert (info.value.key, info.value.index) == ("lane", None)


# ----------------------------------------------------------------------------- task 3: speeds


def test_nets_carry_every_speed_the_format_accepts() -> None:
    top = nets.ROAD_SPEED_LIMIT_KMH
    Case(car_speed_kmh=top)  # the format's top speed ...
    with pytest.raises(ConfigError, match="car_speed_kmh"):
        Case(car_speed_kmh=top + 0.01)  # ... is exactly the nets' limit
    for name in nets.DEFAULT_NETS:
        net = read_net(nets.net_path(name))
        cars = [
            lane
            for edge in net.getEdges(withInternal=False)
            for lane in edge.getLanes()
            if lane.allows("passenger")
        ]
        assert cars, name
        if name.startswith("curve_r"):
            radius = float(name.removeprefix("curve_r"))
            expected = round(math.sqrt(AY_MAX_MPS2 * radius), 2)  # physical limit, unchanged
            assert {lane.getSpeed() for lane in cars} == {expected}, name
        else:
            assert min(lane.getSpeed() for lane in cars) * 3.6 >= top, name
    # The signal plan stays that of the 50 km/h design (3 s yellow, no extra left phases).
    for name in [n for n in nets.DEFAULT_NETS if n.startswith("intersection")]:
        phases = re.findall(
            r'<phase duration="(\d+)"\s+state="(\w+)"', nets.net_path(name).read_text()
        )
        assert "g" in phases[0][1], name  # permissive (minor) left turns in the main green
        assert {int(d) for d, state in phases if "y" in state} == {3}, name


@pytest.mark.parametrize("speed_kmh", [70.0, 130.0])
def test_fast_cases_on_the_straight_net_run(tmp_path: Path, speed_kmh: float) -> None:
    toml = _scenario(tmp_path, "straight", speed_kmh=speed_kmh)
    scenario, case = _build(toml)
    res = run_case(scenario, case, "none", seed=1)
    v = res.log.column("v_mps")
    assert v[0] == pytest.approx(speed_kmh / 3.6)  # departed at the case's speed
    assert res.outcome.contact  # no assistance on a collision course
    assert res.outcome.impact_speed_mps == pytest.approx(speed_kmh / 3.6, rel=1e-6)


def test_case_faster_than_a_curve_allows_is_refused(tmp_path: Path) -> None:
    toml = _scenario(
        tmp_path,
        "curve_r{radius_m}",
        '["C1", "C2"]',
        case="radius_m = 10.0\nconflict_angle_deg = 120.0",
        extra="laps = 3",
        speed_kmh=60.0,
    )
    with pytest.raises(ConfigError) as info:
        build_case(*_build(toml))
    limit = math.sqrt(AY_MAX_MPS2 * 10.0) * 3.6  # 34.2 km/h
    _one_line_error(
        info.value,
        str(toml),
        "key 'car_speed_kmh' = 60 km/h",
        f"{limit:.1f} km/h speed limit of lane C1_1",
        str(nets.net_path("curve_r10")),
    )
    # At the limit it builds (SUMO departs up to 0.01 m/s above it).
    toml = _scenario(
        tmp_path,
        "curve_r{radius_m}",
        '["C1", "C2"]',
        case="radius_m = 10.0\nconflict_angle_deg = 120.0",
        extra="laps = 3",
        speed_kmh=34.0,
    )
    build_case(*_build(toml))
