"""Built SUMO nets: the geometry the experiments rely on (sumolib reads of netconvert output)."""

from __future__ import annotations

import itertools
import math
import shutil
from pathlib import Path

import pytest
import sumolib

from iwb.sumo import nets
from iwb.sumo.route import RoutePath


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def _read(name: str, directory: Path = nets.NETS_DIR) -> sumolib.net.Net:
    return sumolib.net.readNet(
        str(nets.net_path(name, directory)), withInternal=True, withPedestrianConnections=True
    )


def _dense(shape: list[tuple[float, float]], n: int = 10) -> list[tuple[float, float]]:
    pts = []
    for (x0, y0), (x1, y1) in itertools.pairwise(shape):
        pts += [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n) for i in range(n)]
    return [*pts, shape[-1]]


def _polyline_length(shape: list[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in itertools.pairwise(shape))


def _check_curve(net: sumolib.net.Net, radius: float, net_file: Path) -> None:
    path = RoutePath(net_file, ["C1", "C2", "C1"])
    lane_ids = [p.lane_id for p in path._pieces]
    assert lane_ids[:2] == ["C1_1", ":X_0_0"] and lane_ids[2] == "C2_1"
    # One lap of the ring is the full circle (lengths are geometric, so about 2 pi R).
    lap = path._pieces[4].s0_m
    assert lap == pytest.approx(2 * math.pi * radius, rel=2e-3)  # R=5: +4.8 cm at the nodes
    for lane_id in lane_ids[:4]:
        lane = net.getLane(lane_id)
        shape = lane.getShape()
        err = max(abs(math.hypot(x, y + radius) - radius) for x, y in _dense(shape))
        assert err < 0.02, f"R={radius}: lane {lane_id} is {err:.4f} m off the radius"
        # The lane-length fix: SUMO's length equals the ego lane's geometric length.
        assert lane.getLength() == pytest.approx(_polyline_length(shape), abs=0.01)
    # The crossing is radial at the nominal arc angle and spans both car lanes.
    (x0, y0), (x1, y1) = net.getLane(":X_c0_0").getShape()
    mid = ((x0 + x1) / 2, (y0 + y1) / 2)
    theta = math.radians(nets.CURVE_CROSSING_DEG)
    nominal = nets.curve_point(radius, theta, radius + nets.LANE_WIDTH_M / 2)
    assert math.dist(mid, nominal) < 0.02
    radial = (math.sin(theta), math.cos(theta))
    along = ((x1 - x0), (y1 - y0))
    cos_ang = abs(radial[0] * along[0] + radial[1] * along[1]) / math.hypot(*along)
    assert cos_ang == pytest.approx(1.0, abs=1e-6)
    r_in, r_out = sorted(math.hypot(x, y + radius) for x, y in ((x0, y0), (x1, y1)))
    assert r_in <= radius - nets.LANE_WIDTH_M / 2 + 1e-3
    assert r_out >= radius + 1.5 * nets.LANE_WIDTH_M - 1e-3


@pytest.mark.parametrize("radius", [5.0, 10.0, 15.0, 20.0])
def test_curve_nets_ego_lane_on_radius_and_crossing_placed(radius: float) -> None:
    name = nets.curve_name(radius)
    _check_curve(_read(name), radius, nets.net_path(name))


def test_straight_net_lanes_and_crossing() -> None:
    net = _read("straight")
    for lane_id, y in (("WM_1", -1.6), ("ME_1", -1.6), ("EM_1", 1.6), ("WM_0", -4.2)):
        shape = net.getLane(lane_id).getShape()
        assert all(p[1] == pytest.approx(y, abs=1e-6) for p in shape), lane_id
    assert net.getLane("WM_0").allows("pedestrian")
    assert not net.getLane("WM_1").allows("pedestrian")
    (x0, y0), (x1, y1) = net.getLane(":M_c0_0").getShape()
    assert x0 == pytest.approx(0.0) and x1 == pytest.approx(0.0)
    assert sorted((y0, y1)) == pytest.approx([-3.2, 3.2])
    assert net.getLane(":M_c0_0").getWidth() == pytest.approx(nets.CROSSING_WIDTH_M)


def test_intersection_has_crossings_turn_lanes_and_sidewalks() -> None:
    net = _read("intersection")
    crossings = [e for e in net.getEdges(withInternal=True) if e.getFunction() == "crossing"]
    assert len(crossings) == 4
    assert any(e.getFunction() == "walkingarea" for e in net.getEdges(withInternal=True))
    assert net.getNode("C").getType() == "traffic_light"
    for arm in "NESW":
        lanes = net.getEdge(f"{arm}C").getLanes()
        assert lanes[0].allows("pedestrian") and not lanes[1].allows("pedestrian")
        dirs_1 = {c.getDirection() for c in lanes[1].getOutgoing()}
        dirs_2 = {c.getDirection() for c in lanes[2].getOutgoing()}
        assert dirs_1 == {"s", "r"} and dirs_2 == {"l"}, arm


def test_custom_radius_curve_and_staleness(tmp_path: Path) -> None:
    path = nets.generate_curve(12.5, tmp_path)
    assert path.name == "curve_r12.5.net.xml"
    _check_curve(_read("curve_r12.5", tmp_path), 12.5, path)
    assert not nets.is_stale("curve_r12.5", tmp_path)
    assert nets.build("curve_r12.5", tmp_path) is False
    src = tmp_path / "curve_r12.5.edg.xml"
    src.write_text(src.read_text())  # touch: newer than the net
    assert nets.is_stale("curve_r12.5", tmp_path)
    assert nets.build("curve_r12.5", tmp_path) is True


def test_broken_source_is_one_line_error(tmp_path: Path) -> None:
    for suffix in nets.SOURCE_SUFFIXES:
        shutil.copy(nets.NETS_DIR / f"straight{suffix}", tmp_path)
    edg = tmp_path / "straight.edg.xml"
    edg.write_text(edg.read_text().replace('from="W"', 'from="nowhere"'))
    with pytest.raises(nets.NetError, match=r"netconvert failed for net 'straight': .*nowhere"):
        nets.build("straight", tmp_path)
    with pytest.raises(nets.NetError, match="no sources"):
        nets.is_stale("no_such_net", tmp_path)
    with pytest.raises(nets.NetError, match="radius"):
        nets.write_curve(float("nan"), tmp_path)
