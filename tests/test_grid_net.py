"""The generated network 'grid' (netgenerate + randomTrips.py from sumo_nets/grid.recipe.toml)
and picking egos from any .sumocfg (docs/sumo.md sections 6.1-6.2)."""

from __future__ import annotations

import gzip
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

from iwb.core.params import ConfigError
from iwb.sumo import generated
from iwb.sumo.backend import Simulation, SumoRun, sumo_home
from iwb.sumo.nets import NetError
from iwb.sumo.sumocfg import departures, pick_egos

GRID = generated.out_dir("grid")


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    generated.build("grid")


def _net() -> sumolib.net.Net:
    return sumolib.net.readNet(
        str(GRID / "grid.net.xml"), withInternal=True, withPedestrianConnections=True
    )


def test_grid_net_has_signals_sidewalks_and_crossings() -> None:
    net = _net()
    junctions = [n for n in net.getNodes() if n.getType() == "traffic_light"]
    assert len(junctions) == 9 and len(net.getTrafficLights()) == 9
    crossings = [e.getID() for e in net.getEdges() if e.getFunction() == "crossing"]
    for node in junctions:  # one crossing per arm (ids :NODE_cK)
        assert sum(c.startswith(f":{node.getID()}_c") for c in crossings) == 4
    assert len(crossings) == 36
    roads = [e for e in net.getEdges() if e.getFunction() == ""]
    assert len(roads) == 48  # 24 two-way streets: 12 inside the grid, 12 arms to the fringe
    for edge in roads:
        sidewalk, car = edge.getLanes()
        assert sidewalk.allows("pedestrian") and not sidewalk.allows("passenger")
        assert car.allows("passenger") and car.getSpeed() == pytest.approx(13.89)


def test_grid_demand_has_cars_and_persons() -> None:
    first_person_s, cars = departures(generated.sumocfg_path("grid"))
    assert first_person_s == 0.0
    assert len(cars) == 1440 and cars[-1][0] < 3600.0
    assert pick_egos(generated.sumocfg_path("grid"), 2, from_s=600.0) == ["car240", "car241"]
    text = (GRID / "grid.ped.rou.xml").read_text()
    assert text.count("<person ") == 2400 and "<walk " in text
    cfg = (GRID / "grid.sumocfg").read_text()
    assert '<step-length value="0.01"/>' in cfg and '<end value="3600"/>' in cfg
    assert "generated on" not in cfg  # no date: the same bytes on every build


def test_grid_walkers_use_the_crossings_in_sumo() -> None:
    crossings = {e.getID() for e in _net().getEdges() if e.getFunction() == "crossing"}
    run = SumoRun(sumocfg=generated.sumocfg_path("grid"), step_length_s=0.1)
    walking, on_crossing, cars = 0, set(), 0
    with Simulation(run) as sim:
        while sim.time_s < 90.0:
            sim.step()
            persons = sim.api.person.getIDList()
            walking = max(walking, len(persons))
            on_crossing |= {p for p in persons if sim.api.person.getRoadID(p) in crossings}
            cars = max(cars, sim.api.vehicle.getIDCount())
    assert walking > 30 and cars > 10
    assert len(on_crossing) >= 5  # 14 with this recipe


def test_grid_rebuilds_only_when_the_recipe_changes(tmp_path: Path) -> None:
    stamp = GRID / generated.STAMP_NAME
    before = stamp.stat().st_mtime_ns
    assert generated.build("grid") is False and stamp.stat().st_mtime_ns == before
    shutil.copy(generated.recipe_path("grid"), tmp_path)
    assert generated.build("grid", tmp_path) is True
    for name in generated.output_names("grid"):  # same recipe, same bytes
        assert (tmp_path / "grid" / name).read_bytes() == (GRID / name).read_bytes(), name
    assert generated.build("grid", tmp_path) is False
    recipe = tmp_path / "grid.recipe.toml"
    recipe.write_text(recipe.read_text().replace("period = 2.5", "period = 5.0"))
    assert generated.is_stale("grid", tmp_path)
    assert generated.build("grid", tmp_path) is True
    assert len(departures(tmp_path / "grid" / "grid.sumocfg")[1]) == 720
    assert not list(tmp_path.glob(".grid-*"))  # the scratch folder is gone


def test_bad_recipe_is_one_line(tmp_path: Path) -> None:
    recipe = tmp_path / "grid.recipe.toml"
    text = generated.recipe_path("grid").read_text()
    recipe.write_text(text.replace('"no-turnarounds" = true', '"no-such-option" = 3'))
    bad_option = r"^netgenerate failed for net 'grid': .*No option .*no-such-option"
    with pytest.raises(NetError, match=bad_option):
        generated.build("grid", tmp_path)
    assert not (tmp_path / "grid" / generated.STAMP_NAME).exists()
    recipe.write_text(text + "\n[extra]\nx = 1\n")
    with pytest.raises(NetError, match=r"unknown table \[extra\]"):
        generated.build("grid", tmp_path)
    with pytest.raises(NetError, match="cannot be read"):
        generated.build("nosuch", tmp_path)


def test_pick_egos_matches_the_braunschweig_selection() -> None:
    cfg = Path(sumo_home()) / "tools" / "game" / "fokr_bs_demo.sumocfg"
    first_person_s, cars = departures(cfg)
    assert first_person_s == pytest.approx(54139.416)
    # The traffic study's former selection: the veh_car trips from 54150 s, by departure.
    trips = cfg.parent / "fokr_bs_demo" / "15_16_veh.trips.xml.gz"
    with gzip.open(trips) as fh:
        root = ET.parse(fh).getroot()
    former = sorted(
        (float(t.get("depart", "0")), t.get("id", ""))
        for t in root.iter("trip")
        if t.get("type") == "veh_car" and float(t.get("depart", "0")) >= 54150.0
    )
    assert pick_egos(cfg, 6, from_s=54150.0) == [vid for _, vid in former[:6]]
    # The whole selection: veh_car is the scenario's only vType of vClass passenger.
    assert [vid for t, vid in cars if t >= 54150.0] == [vid for _, vid in former]


def _write_cfg(folder: Path, routes: str, additional: str = "", name: str = "s") -> Path:
    cfg = folder / f"{name}.sumocfg"
    add = f'<additional-files value="{additional}"/>' if additional else ""
    cfg.write_text(
        f'<configuration><input><net-file value="x.net.xml"/>'
        f'<route-files value="{routes}"/>{add}</input></configuration>'
    )
    return cfg


def test_departures_vclasses_distributions_flows_and_gz(tmp_path: Path) -> None:
    (tmp_path / "types.add.xml").write_text(
        '<additional><vType id="bus" vClass="bus"/><vType id="plain"/>'
        '<vTypeDistribution id="mix" vTypes="plain bus"/>'
        '<vTypeDistribution id="cars"><vType id="c1" vClass="passenger"/><vType id="c2"/>'
        "</vTypeDistribution></additional>"
    )
    with gzip.open(tmp_path / "a.rou.xml.gz", "wt") as fh:
        fh.write(
            '<routes><vehicle id="v0" depart="5"/><trip id="b" type="bus" depart="1"/>'
            '<trip id="m" type="mix" depart="2"/><trip id="d" type="cars" depart="0:0:3"/>'
            '<trip id="p" type="plain" depart="3"/><trip id="t" depart="triggered"/>'
            '<flow id="f" begin="0" end="9" period="1"/></routes>'
        )
    (tmp_path / "b.rou.xml").write_text(
        '<routes><personFlow id="pf" begin="4" period="9"><walk from="a" to="b"/></personFlow>'
        '<person id="q" depart="2.5"><walk from="a" to="b"/></person></routes>'
    )
    cfg = _write_cfg(tmp_path, "a.rou.xml.gz b.rou.xml", "types.add.xml")
    assert departures(cfg) == (2.5, [(3.0, "d"), (3.0, "p"), (5.0, "v0")])
    assert pick_egos(cfg, 2) == ["d", "p"]
    with pytest.raises(ConfigError, match=r"^\S*s.sumocfg: 1 passenger vehicles .* 2 wanted$"):
        pick_egos(cfg, 2, from_s=4.0)


def test_bad_sumocfg_is_one_line_config_error(tmp_path: Path) -> None:
    for cfg, message in (
        (tmp_path / "missing.sumocfg", "no such SUMO configuration"),
        (_write_cfg(tmp_path, "", name="empty"), "names no route files"),
        (_write_cfg(tmp_path, "gone.rou.xml"), "gone.rou.xml does not exist"),
    ):
        with pytest.raises(ConfigError, match=message) as info:
            departures(cfg)
        assert "\n" not in str(info.value) and str(cfg) in str(info.value)
    (tmp_path / "r.rou.xml").write_text('<routes><trip id="a" depart="1"/>')
    with pytest.raises(ConfigError, match=r"r\.rou\.xml: cannot be read as XML"):
        departures(_write_cfg(tmp_path, "r.rou.xml"))
    (tmp_path / "r.rou.xml").write_text('<routes><trip id="a" depart="1"/></routes>')
    with pytest.raises(ConfigError, match="has no persons"):
        pick_egos(_write_cfg(tmp_path, "r.rou.xml"), 1)


def test_person_field_sees_what_a_vehicle_context_subscription_sees() -> None:
    """The plug-in's one person read per step (a context subscription around a junction that
    covers the network) and :meth:`PersonField.near` give every vehicle the persons a context
    subscription around that vehicle reports (the plug-in's former per-vehicle read), with
    the same positions, speeds and angles, on SUMO's own generated grid with randomTrips
    walkers and cars, every second for two minutes of its busiest time."""
    from iwb.sumo.adapter import CMD_GET_PERSON_VARIABLE, ScriptedPedestrians
    from iwb.sumo.pipeline import PERSON_VARS, VAR_ANGLE, VAR_SPEED, PersonField

    run = SumoRun(sumocfg=generated.sumocfg_path("grid"), step_length_s=0.1)
    radius_m, compared, persons = 50.0, 0, 0
    with Simulation(run) as sim:
        api = sim.api
        field = PersonField(ScriptedPedestrians(()), 0.3, 4.0)
        while sim.time_s < 240.0:
            sim.step()
            field.subscribe_new(api)
            if sim.time_s < 120.0 or round(sim.time_s * 10) % 10:
                continue
            field.read(api, sim.time_s)
            assert set(field.ids) == set(api.person.getIDList())
            for vid in api.vehicle.getIDList()[:15]:
                api.vehicle.subscribeContext(
                    vid, CMD_GET_PERSON_VARIABLE, radius_m, PERSON_VARS, sim.time_s, sim.time_s
                )
                ctx = api.vehicle.getContextSubscriptionResults(vid) or {}
                x, y = api.vehicle.getPosition(vid)
                rows = field.near(x, y, radius_m)
                assert [field.ids[i] for i in rows] == sorted(ctx), vid
                for i in rows.tolist():
                    r = ctx[field.ids[i]]
                    assert tuple(field.xy[i]) == tuple(r[0x42])
                    assert (field.speed[i], field.angle[i]) == (r[VAR_SPEED], r[VAR_ANGLE])
                compared += 1
                persons += len(rows)
    assert compared > 500 and persons > 1000
