"""Fleets on real SUMO: equipping by id / type / share (reproducible, nested), vehicles that
depart and arrive mid-run, the batched observe against the per-vehicle stages, the pedestrian
SSM against a hand-computed encounter and against SUMO's own person collisions, and the
penetration study's tables."""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest
from helpers import edit_profile

from iwb import study as iwb_study
from iwb.core.params import ConfigError, load_profile
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.recommended import RECOMMENDED_PROFILE
from iwb.experiments import fleet as study
from iwb.study import FolderStore
from iwb.sumo import nets
from iwb.sumo.adapter import EyesOffRoad
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.demand import write_intersection_vehicles, write_intersection_walkers
from iwb.sumo.fleet import EquipPolicy, FleetPlugin, draw

MIXED = """<routes>
  <vType id="A" vClass="passenger" length="4.028" width="1.5" maxSpeed="20" speedDev="0"
         sigma="0"/>
  <vType id="B" vClass="passenger" length="4.028" width="1.5" maxSpeed="20" speedDev="0"
         sigma="0"/>
  <vType id="bike" vClass="bicycle" maxSpeed="5" speedDev="0"/>
  <vehicle id="a0" type="A" depart="0" departPos="0" departSpeed="20" departLane="1">
    <route edges="WM ME"/></vehicle>
  <vehicle id="b0" type="B" depart="2" departPos="0" departSpeed="20" departLane="1">
    <route edges="WM ME"/></vehicle>
  <vehicle id="a1" type="A" depart="4" departPos="0" departSpeed="20" departLane="1">
    <route edges="WM ME"/></vehicle>
  <vehicle id="bk" type="bike" depart="5" departPos="0" departLane="1">
    <route edges="EM MW"/></vehicle>
  <vehicle id="b1" type="B" depart="6" departPos="0" departSpeed="20" departLane="1">
    <route edges="WM ME"/></vehicle>
  <vehicle id="a2" type="A" depart="30" departPos="0" departSpeed="20" departLane="1">
    <route edges="WM ME"/></vehicle>
</routes>
"""


def _run_mixed(tmp_path: Path, policy: EquipPolicy, t_end_s: float = 36.0) -> FleetPlugin:
    routes = tmp_path / "mixed.rou.xml"
    routes.write_text(MIXED)
    run = SumoRun(net=nets.net_path("straight"), routes=[routes], seed=1)
    with Simulation(run) as sim:
        fleet = FleetPlugin(sim.api, policy)
        fleet.begin()
        sim.add_step_listener(fleet)
        while sim.time_s < t_end_s:
            sim.step()
        assert not fleet.finished  # a fleet never ends by itself (vehicles may still depart)
        fleet.close()
    return fleet


def test_draws_are_reproducible_nested_and_near_the_share() -> None:
    ids = [f"veh{i}" for i in range(4000)]
    sets = {p: {v for v in ids if draw(7, "equip", v) < p} for p in (0.1, 0.25, 0.5)}
    assert sets[0.1] <= sets[0.25] <= sets[0.5]  # nested fleets
    for p, s in sets.items():
        sigma = math.sqrt(p * (1 - p) / len(ids))
        assert abs(len(s) / len(ids) - p) < 4 * sigma
    assert {v for v in ids if draw(7, "equip", v) < 0.25} == sets[0.25]  # same seed, same set
    assert {v for v in ids if draw(8, "equip", v) < 0.25} != sets[0.25]
    blind = {v for v in ids if draw(7, "blind", v) < 0.25}
    assert 0.1 < len(blind & sets[0.25]) / len(sets[0.25]) < 0.4  # independent streams


def test_bad_policies_are_one_line_errors() -> None:
    with pytest.raises(ConfigError, match=r"EquipPolicy.share must be a share in \[0, 1\]"):
        EquipPolicy(share=1.5)
    with pytest.raises(ConfigError, match="blind_share"):
        EquipPolicy(blind_share=math.nan)
    with pytest.raises(ConfigError, match="tuples of ids"):
        EquipPolicy(ids="a0")  # type: ignore[arg-type]


def test_equip_by_id_type_and_share_with_departures_and_arrivals(tmp_path: Path) -> None:
    by_id = _run_mixed(tmp_path, EquipPolicy(ids=("a1",)))
    assert by_id.equipped_ids() == ["a1"]
    by_type = _run_mixed(tmp_path, EquipPolicy(vtypes=("B",)))
    assert by_type.equipped_ids() == ["b0", "b1"]
    rows = {r["vehicle"]: r for r in by_type.retired}
    # b0 and b1 departed mid-run (2 s, 6 s), drove 500 m at 20 m/s and left: summarised,
    # their stages dropped
    assert rows["b0"]["t_depart_s"] == pytest.approx(2.0, abs=0.02)
    assert rows["b1"]["t_depart_s"] == pytest.approx(6.0, abs=0.02)
    for vid in ("b0", "b1"):
        assert rows[vid]["end_reason"] == "ego left the simulation"
        assert 24.0 < rows[vid]["equipped_s"] < 30.0  # 500 m at up to 20 m/s
    everyone = _run_mixed(tmp_path, EquipPolicy(share=1.0))
    # the bicycle is not a passenger car; a2 departed at 30 s and was still driving at the end
    assert everyone.equipped_ids() == ["a0", "a1", "a2", "b0", "b1"]
    ends = {r["vehicle"]: r["end_reason"] for r in everyone.retired}
    assert ends["a2"] == "end time" and ends["a0"] == "ego left the simulation"
    share = [_run_mixed(tmp_path, EquipPolicy(share=0.5, seed=s)).equipped_ids() for s in (3, 3)]
    assert share[0] == share[1]
    expected = sorted(v for v in ("a0", "a1", "a2", "b0", "b1") if draw(3, "equip", v) < 0.5)
    assert share[0] == expected
    det = _run_mixed(tmp_path, EquipPolicy(share=0.5, deterministic=True))
    assert det.equipped_ids() == ["b0", "b1"]  # the 2nd and 4th eligible car to depart


TWO = """<routes>
  <vType id="car" length="4.028" width="1.5" minGap="0" speedFactor="1" speedDev="0"
         sigma="0" maxSpeed="13.8889"/>
  <vehicle id="east" type="car" depart="0" departPos="203.4" departSpeed="13.8889"
           departLane="1"><route edges="WM ME"/></vehicle>
  <vehicle id="west" type="car" depart="0" departPos="100" departSpeed="8.3333"
           departLane="1"><route edges="EM MW"/></vehicle>
</routes>
"""


@pytest.mark.parametrize("blind", [0.0, 1.0])
def test_batched_observe_gives_the_per_vehicle_stages_decisions(
    tmp_path: Path, blind: float
) -> None:
    """Two equipped cars meeting scripted pedestrians: the shared person field and the
    vehicles' own context subscriptions and trackers give the same activations."""
    routes = tmp_path / "two.rou.xml"
    routes.write_text(TWO)
    p0 = PedestrianScript("p0", -40.0, -7.6, (Leg(0.0, 1.5, math.pi / 2),))
    p1 = PedestrianScript("p1", -40.0, 1.6 + 1.5 * 16.7, (Leg(0.0, 1.5, -math.pi / 2),))
    out = []
    for batched in (True, False):
        run = SumoRun(net=nets.net_path("straight"), routes=[routes], seed=1)
        with Simulation(run) as sim:
            fleet = FleetPlugin(
                sim.api,
                EquipPolicy(share=1.0, vclasses=None, blind_share=blind),
                scripted=[p0, p1],
                batched=batched,
            )
            fleet.begin()
            sim.add_step_listener(fleet)
            while sim.time_s < 22.0:
                sim.step()
            fleet.close()
        out.append(
            sorted((r["vehicle"], r["activation_times_s"], r["triggers"]) for r in fleet.retired)
        )
    assert out[0] == out[1]
    assert any(v == "east" and g.split()[:1] == ["p0"] and t for v, t, g in out[0])


STANDING = """<routes>
  <vType id="car" length="4.028" width="1.5" maxSpeed="10" speedFactor="1" speedDev="0"
         sigma="0"/>
  <vehicle id="east" type="car" depart="0" departPos="100" departSpeed="10" departLane="1">
    <route edges="WM ME"/></vehicle>
</routes>
"""


def test_ssm_of_a_blind_car_hitting_a_standing_person_matches_the_hand_computation(
    tmp_path: Path,
) -> None:
    """A pedestrian-blind car at a constant 10 m/s on the lane y = -1.6 m and a person
    standing 0.3 m left of the lane centre at x = -150 m (SUMO's pedestrian type: 0.478 m
    wide). Front bumper x_f(t) = -200 + 10 (t - 0.01) (read from SUMO below); contact when
    x_f = -150 - 0.239; the encounter opens at the first 0.1 s sample with the person
    within 30 m; the largest DRAC is at the last sample before contact, v / (2 TTC)."""
    routes = tmp_path / "r.rou.xml"
    routes.write_text(STANDING)
    person = PedestrianScript("p", -150.0, -1.3, (Leg(100.0, 1.0, math.pi / 2),))
    run = SumoRun(net=nets.net_path("straight"), routes=[routes], seed=1)
    front: dict[float, float] = {}
    with Simulation(run) as sim:
        fleet = FleetPlugin(sim.api, EquipPolicy(blind_share=1.0, vclasses=None), scripted=[person])
        fleet.begin()
        sim.add_step_listener(fleet)
        while sim.time_s < 8.0:
            sim.step()
            if "east" in sim.api.vehicle.getIDList():
                front[round(sim.time_s, 2)] = sim.api.vehicle.getPosition("east")[0]
        width = sim.api.person.getWidth("p")
        fleet.close()
    v, r = 10.0, 0.5 * width
    assert front[1.0] == pytest.approx(-200.0 + v * 0.99, abs=1e-6)  # constant speed
    t_contact = 0.01 + (-150.0 - r + 200.0) / v
    t_open = min(t for t in front if round(t * 10) == t * 10 and -150.0 - front[t] <= 30.0)
    t_last = max(t for t in front if round(t * 10) == t * 10 and t < t_contact)
    ttc_last = (-150.0 - r - front[t_last]) / v
    enc = fleet.ssm.table()
    assert len(enc) == 1
    e = enc.iloc[0]
    assert (e.ego, e.foe, bool(e.contact), bool(e.equipped)) == ("east", "p", True, False)
    assert e.begin_s == pytest.approx(t_open, abs=1e-9)
    assert e.t_contact_s == pytest.approx(t_contact, abs=1e-6)
    assert e.impact_speed_mps == pytest.approx(v, abs=1e-9)
    assert e.max_drac_mps2 == pytest.approx(v / (2.0 * ttc_last), rel=1e-6)
    assert e.min_ttc_s == 0.0 and e.pet_s == 0.0
    xml = fleet.ssm.write_xml(tmp_path / "ssm.xml")
    conflict = ET.parse(xml).getroot().find("conflict")
    assert conflict is not None and conflict.get("ego") == "east" and conflict.get("foe") == "p"
    contact = conflict.find("contact")
    assert contact is not None and float(contact.get("time", "nan")) == pytest.approx(
        t_contact, abs=0.005
    )
    drac = conflict.find("maxDRAC")
    assert drac is not None and float(drac.get("value", "nan")) == pytest.approx(
        v / (2.0 * ttc_last), abs=0.005
    )


def test_ssm_contacts_agree_with_sumos_person_collisions(tmp_path: Path) -> None:
    """SUMO's walkers at the intersection and pedestrian-blind cars (none equipped): every
    vehicle-person collision SUMO reports (on crossings and junctions) is a contact of the
    SSM's footprints, or within 0.1 m of one, and SUMO's collision time is at most 0.5 s
    after the SSM's contact."""
    walkers = write_intersection_walkers(tmp_path / "w.rou.xml", 15.0, 0.0, 100.0)
    cars = write_intersection_vehicles(tmp_path / "c.rou.xml", 40.0, 0.0, 100.0, 4.028, 1.5)
    run = SumoRun(net=nets.net_path("intersection"), routes=(walkers, cars), seed=1)
    with Simulation(run) as sim:
        fleet = FleetPlugin(sim.api, EquipPolicy(blind_share=1.0, seed=1))
        fleet.begin()
        sim.add_step_listener(fleet)
        while sim.time_s < 105.0:
            sim.step()
        fleet.close()
    enc = fleet.ssm.table()
    sumo = enc[enc.sumo_contact]
    assert len(sumo) >= 3, "SUMO reported too few person collisions to compare"
    assert (sumo.min_distance_m <= 0.1).all(), sumo[["ego", "foe", "min_distance_m"]]
    both = sumo[sumo.contact]
    lag = both.t_sumo_contact_s - both.t_contact_s
    assert ((lag > -0.02) & (lag <= 0.5)).all(), both[["ego", "foe", "t_contact_s"]]
    assert len(both) >= 0.8 * len(sumo)
    assert int(enc.contact.sum()) >= len(both)  # SUMO misses contacts off crossings


def test_penetration_study_writes_tables_and_failed_runs_are_recorded(tmp_path: Path) -> None:
    size = study.StudySize(int_seeds=1, int_end_s=40.0, bs_seeds=0, levels=(0.0, 1.0))
    lv = study.run_study(tmp_path, size=size, workers=2)
    assert list(lv.penetration) == [0.0, 1.0]
    sims = pd.read_csv(tmp_path / "sims.csv")
    assert set(sims.columns) >= {"contacts_per_1000vkm", "unwarranted_per_eq_h", "vehicle_km"}
    assert sims.loc[sims.penetration == 0.0, "equipped"].item() == 0
    assert sims.loc[sims.penetration == 1.0, "equipped"].item() > 0
    assert (tmp_path / "fleet.png").exists() and (tmp_path / "SUMMARY.md").exists()
    store = FolderStore(tmp_path / "runs")
    for unit in study.units(size):
        assert ET.parse(store.folder(unit) / "ssm.xml").getroot().tag == "SSMLog"
    row = study._run_one((study.FleetRun("nowhere", 1, 0.0, 0.0, 10.0), tmp_path / "x"))
    assert row["status"] == "error" and "unknown fleet network 'nowhere'" in row["error"]


OUTPUTS = ("sims.csv", "levels.csv", "SUMMARY.md")


def test_penetration_study_reruns_exactly_the_simulations_whose_inputs_changed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    size = study.StudySize(int_seeds=1, int_end_s=5.0, bs_seeds=0, levels=(0.0,))
    _, rep = study.run_study_report(tmp_path, size=size, workers=1)
    assert (rep.total, rep.reused, rep.ran, rep.failed) == (1, 0, 1, [])
    first = {f: (tmp_path / f).read_bytes() for f in OUTPUTS}
    # the same inputs again: nothing runs, the same bytes
    capsys.readouterr()
    _, rep = study.run_study_report(tmp_path, size=size, workers=1)
    assert (rep.reused, rep.ran) == (1, 0)
    assert capsys.readouterr().out.splitlines() == [
        "fleet: reused 1 of 1 simulations (inputs unchanged), running 0"
    ]
    assert rep.line() == (
        f"fleet: reused 1 of 1 simulations (inputs unchanged), ran 0; kept in {tmp_path / 'runs'}"
    )
    assert {f: (tmp_path / f).read_bytes() for f in OUTPUTS} == first
    # 0.4 s longer: a new simulation (not the 5 s one's rows, which stay on disk)
    longer = dataclasses.replace(size, int_end_s=5.4)
    _, rep = study.run_study_report(tmp_path, size=longer, workers=1)
    assert (rep.reused, rep.ran) == (0, 1)
    assert pd.read_csv(tmp_path / "sims.csv").t_end_s.tolist() == [5.4]
    # the profile edited: run again
    edit_profile(tmp_path, monkeypatch, RECOMMENDED_PROFILE)  # every equipped car's
    _, rep = study.run_study_report(tmp_path, size=size, workers=1)
    assert (rep.reused, rep.ran) == (0, 1)
    keys = [json.loads((p / "key.json").read_text()) for p in (tmp_path / "runs").iterdir()]
    # every finished simulation is kept: 5 s, 5.4 s, 5 s with the edited profile
    assert sorted(k["inputs"]["profile"]["braking"]["gamma_s"] for k in keys) == [1.1, 1.1, 3.0]


def test_penetration_study_output_errors_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "file").write_text("not a folder\n")
    argv = ["--int-seeds", "1", "--int-end", "5", "--bs-seeds", "0", "--out"]
    assert study.main([*argv, str(tmp_path / "file" / "sub")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"fleet: error: cannot write to {tmp_path / 'file' / 'sub'}: Not a directory"]
    # a second run on a folder another run holds: one line, nothing run
    with iwb_study.study_lock(tmp_path / "busy", "fleet"):
        proc = subprocess.run(
            [sys.executable, "-m", "iwb.experiments.fleet", *argv, str(tmp_path / "busy")],
            capture_output=True,
            text=True,
            timeout=120,
        )
    assert proc.returncode == 1, proc.stderr
    assert proc.stderr.strip().splitlines() == [
        f"fleet: error: another run is writing {tmp_path / 'busy'} (lock "
        f"{tmp_path / 'busy' / 'fleet.lock'}); wait for it or use another --out"
    ]
    assert not (tmp_path / "busy" / "runs").exists()


def test_unequipped_attentive_drivers_lapse_as_their_episodes_say(tmp_path: Path) -> None:
    """Cars no plug-in drives get their eyes-off-road episodes from the fleet's lapse clock:
    ``junctionModel.ignoreTypes`` holds the person types exactly during each episode (one
    change at each start and end), the bicycle (not eligible) never lapses."""
    routes = tmp_path / "mixed.rou.xml"
    routes.write_text(MIXED)
    lapses = EyesOffRoad(median_s=0.6, mean_gap_s=1.0, seed=4)
    policy = EquipPolicy(share=0.0, lapses=lapses)
    run = SumoRun(net=nets.net_path("straight"), routes=[routes], seed=1)
    states: dict[str, list[tuple[float, bool]]] = {}
    with Simulation(run) as sim:
        fleet = FleetPlugin(sim.api, policy, ssm=None)
        sim.add_step_listener(fleet)
        while sim.time_s < 12.0:
            sim.step()
            for vid in sim.api.vehicle.getIDList():
                ignored = sim.api.vehicle.getParameter(vid, "junctionModel.ignoreTypes")
                states.setdefault(vid, []).append((sim.time_s, bool(ignored)))
        fleet.close()
    assert not any(b for _, b in states["bk"])
    for vid in ("a0", "b0", "a1"):
        t0 = fleet.departures[vid].t_depart_s
        episodes = lapses.windows(vid, t0, 12.0)
        assert len(episodes) >= 3
        for t, blind in states[vid][1:]:
            inside = any(a < t - 0.011 and t < b - 0.011 for a, b in episodes)
            outside = not any(a - 0.011 <= t <= b + 0.011 for a, b in episodes)
            assert (blind if inside else not blind) if inside or outside else True, (vid, t)


def test_quiet_standing_steps_change_no_decision(tmp_path: Path) -> None:
    """A fleet on the busy intersection (every car equipped, some pedestrian-blind drivers, the
    fleet study's demand) with and without ``skip_standing``: the same activations at the same
    times for the same pedestrians, the same vehicles equipped for the same time, while most
    steps of the cars queuing at the signals are skipped."""
    from iwb.experiments import fleet as study

    fr = study.FleetRun("intersection", 1, 1.0, 0.0, 70.0)
    out, quiet = [], []
    for skip in (True, False):
        run = study._sumo_run(fr, tmp_path, tmp_path / f"trips{skip}.xml")
        with Simulation(run) as sim:
            policy = EquipPolicy(share=1.0, seed=1, blind_share=study.BLIND_SHARE, controller="iwb")
            thesis = load_profile("sumo_ego")
            fleet = FleetPlugin(sim.api, policy, ssm=None, skip_standing=skip, profile=thesis)
            fleet.begin()
            sim.add_step_listener(fleet)
            steps = {"quiet": 0}
            while sim.time_s < fr.t_end_s - 1e-9:
                sim.step()
                steps["quiet"] += sum(v.quiet_steps for v in fleet.vehicles.values())
            fleet.close()
        quiet.append(steps["quiet"])
        keys = ("vehicle", "activation_times_s", "triggers", "equipped_s", "end_reason")
        out.append(sorted(tuple(r[k] for k in keys) for r in fleet.retired))
    assert out[0] == out[1]
    assert sum(bool(r[1]) for r in out[0]) >= 2  # activations to compare
    assert quiet[0] > 1000 and quiet[1] == 0


def test_fleet_study_runs_each_simulation_as_a_task_on_a_local_dask_cluster(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``python -m iwb.experiments.fleet --dask``: the simulations run on a local Dask
    cluster and give the same tables as the local process pool (the same bytes)."""
    args = ["--int-seeds", "1", "--int-end", "3", "--bs-seeds", "0", "--workers", "1"]
    assert study.main([*args, "--out", str(tmp_path / "pool")]) == 0
    assert study.main([*args, "--dask", "--out", str(tmp_path / "dask")]) == 0
    out = capsys.readouterr().out
    assert "reused 0 of 5 simulations" in out and out.count("ran 5") == 2
    for name in ("sims.csv", "levels.csv"):
        assert (tmp_path / "dask" / name).read_bytes() == (tmp_path / "pool" / name).read_bytes()


def test_a_fleets_vehicles_keep_only_their_last_step_row(tmp_path: Path) -> None:
    """A fleet's vehicles (``log_steps`` off, the fleet's default) keep one step row each, so
    memory does not grow with the time a car drives; the equipped cars' summaries and the SSM's
    encounters are those of the same fleet keeping every row."""
    fr = study.FleetRun("intersection", 1, 1.0, 0.0, 45.0)
    summaries, encounters, longest = [], [], []
    for keep in (False, True):
        run = study._sumo_run(fr, tmp_path, tmp_path / f"trips{keep}.xml")
        with Simulation(run) as sim:
            policy = EquipPolicy(share=1.0, seed=1, blind_share=study.BLIND_SHARE)
            fleet = FleetPlugin(sim.api, policy, **({"log_steps": True} if keep else {}))
            fleet.begin()
            sim.add_step_listener(fleet)
            rows = 0
            while sim.time_s < fr.t_end_s - 1e-9:
                sim.step()
                rows = max([rows, *(len(v.log.steps) for v in fleet.vehicles.values())])
            fleet.close()
        longest.append(rows)
        summaries.append(sorted(map(str, fleet.retired)))
        encounters.append(fleet.ssm.table())
    assert longest[0] == 1 and longest[1] > 1000
    assert summaries[0] == summaries[1] and len(summaries[0]) > 10
    pd.testing.assert_frame_equal(encounters[0], encounters[1])
