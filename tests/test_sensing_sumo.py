"""Imperfect knowledge in real libsumo: a SUMO vehicle blocks the onboard sensor's line of sight,
the brake-actuation delay, and byte-identity under perfect perception (docs/sensing.md)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from iwb.cases import outcome_row, run_case
from iwb.core.params import load_profile
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.sensing import EgoNoiseSpec, OnboardSpec, SensingSpec, TrackerSpec, V2XSpec
from iwb.scenario import load_scenario
from iwb.sumo import nets
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.plugin import attach

PROFILE = load_profile("sumo_ego")
NCAP = Path(__file__).resolve().parent.parent / "scenarios" / "ncap"


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def _routes(path: Path) -> Path:
    """The ego eastbound on WM at 10 m/s; a van (5 x 2 m) stopped on the westbound lane MW_1
    with its front at lane position 150 (x ~ -150 m, y ~ +1.6 m)."""
    path.write_text(
        """<routes>
  <vType id="car" length="4.028" width="1.5" speedFactor="1" speedDev="0" maxSpeed="20"/>
  <vType id="van" length="5" width="2" speedFactor="1" speedDev="0"/>
  <vehicle id="van" type="van" depart="0" departPos="140" departSpeed="0" departLane="1">
    <route edges="MW"/><stop lane="MW_1" endPos="150" duration="1000"/>
  </vehicle>
  <vehicle id="ego" type="car" depart="0" departPos="60" departSpeed="10" departLane="1">
    <route edges="WM ME"/>
  </vehicle>
</routes>
"""
    )
    return path


def _drive_past_the_van(tmp_path: Path, occlusion: bool):
    """Steps at which the pedestrian behind the van was perceived, and those at which the
    segment from the ego's front bumper to it crosses the van's footprint (from SUMO)."""
    spec = SensingSpec(
        onboard=OnboardSpec(range_m=150.0, occlusion=occlusion),
        tracker=TrackerSpec(timeout_s=0.005),  # no coasting: perceived = measured this step
    )
    ped = PedestrianScript("hidden", -143.0, 3.6, (Leg(100.0, 1.0, 0.0),))  # stands until 100 s
    blocked_at, seen_at = [], []
    with Simulation(
        SumoRun(net=nets.net_path("straight"), routes=[_routes(tmp_path / "r.xml")])
    ) as sim:
        plugin = attach(
            sim,
            "ego",
            controller="none",
            profile=PROFILE,
            scripted=[ped],
            sensing=spec,
            cruise_mps=10.0,
        )
        api = sim.api
        while sim.time_s < 12.0 - 1e-9:
            sim.step()
            if "ego" not in api.vehicle.getIDList():
                break
            t = round(sim.time_s, 2)
            fx, fy = api.vehicle.getPosition("ego")
            vx, vy = api.vehicle.getPosition("van")
            psi = math.radians(90.0 - api.vehicle.getAngle("van"))
            c, s = math.cos(psi), math.sin(psi)
            box = [
                (vx + a * c - b * s, vy + a * s + b * c)
                for a, b in ((0, 1), (0, -1), (-5, -1), (-5, 1))
            ]
            line = shapely.LineString([(fx, fy), (-143.0, 3.6)])
            if line.intersects(shapely.Polygon(box)):
                blocked_at.append(t)
        seen_at = sorted(
            {round(float(r[0]), 2) for r in plugin.log.pedestrians if r[1] == "hidden"}
        )
        steps = [round(float(r[0]), 2) for r in plugin.log.steps]
    return seen_at, blocked_at, steps


def test_a_sumo_vehicle_blocks_the_onboard_line_of_sight(tmp_path: Path) -> None:
    seen, blocked, steps = _drive_past_the_van(tmp_path, occlusion=True)
    assert len(blocked) >= 100  # the van hides the walker for at least a second
    assert len(seen) >= 100
    assert set(seen) == set(steps) - set(blocked)
    seen_all, _, steps_all = _drive_past_the_van(tmp_path, occlusion=False)
    assert seen_all == steps_all


def test_brake_actuation_delay_in_sumo() -> None:
    sc = load_scenario(NCAP / "cpna.toml")
    case = next(c for c in sc.cases() if c.car_speed_kmh == 40 and c.impact_pct == 50)
    logs = {}
    for delay in (0.0, 0.2):
        spec = SensingSpec(ego=EgoNoiseSpec(actuation_delay_s=delay))
        res = run_case(sc, case, "iwb", 1, sensing=spec)
        t = res.log.column("t_s")
        onset = float(t[res.log.column("brake_onset") > 0][0])
        first = float(t[res.log.column("decel_cmd_mps2") > 0][0])
        logs[delay] = (onset, first, outcome_row(res))
    (on0, first0, row0), (on2, first2, row2) = logs[0.0], logs[0.2]
    assert on0 == on2  # same decision ...
    assert first2 - first0 == pytest.approx(0.2, abs=1e-6)  # ... the brake 0.2 s later
    assert row0["collision"] == 0 and row2["min_distance_run_m"] < row0["min_distance_run_m"] - 0.5


def test_perfect_sensing_is_byte_identical() -> None:
    sc = load_scenario(NCAP / "cpfa.toml")
    case = next(c for c in sc.cases() if c.car_speed_kmh == 30 and c.impact_pct == 25)
    base = run_case(sc, case, "iwb", 3, log_pedestrians=True)
    for spec in (SensingSpec(), dataclasses.replace(SensingSpec(), seed=9)):
        res = run_case(sc, case, "iwb", 3, log_pedestrians=True, sensing=spec)
        assert outcome_row(res) == outcome_row(base)
        assert res.log.steps == base.log.steps and res.log.pedestrians == base.log.pedestrians


def test_noisy_sensing_is_reproducible_and_seeded() -> None:
    sc = load_scenario(NCAP / "cpna.toml")
    case = next(c for c in sc.cases() if c.car_speed_kmh == 40 and c.impact_pct == 50)
    spec = SensingSpec(
        onboard=OnboardSpec(rate_hz=20, latency_s=0.05, pos_sigma_m=0.3, p_detect=0.9),
        ego=EgoNoiseSpec(pos_sigma_m=0.1),
        seed=4,
    )
    a = run_case(sc, case, "iwb", 1, log_pedestrians=True, sensing=spec)
    b = run_case(sc, case, "iwb", 1, log_pedestrians=True, sensing=spec)
    c = run_case(
        sc, case, "iwb", 1, log_pedestrians=True, sensing=dataclasses.replace(spec, seed=5)
    )
    assert a.log.pedestrians == b.log.pedestrians and a.log.steps == b.log.steps
    xa = np.array([r[2] for r in a.log.pedestrians])
    xc = np.array([r[2] for r in c.log.pedestrians])
    assert xa.shape != xc.shape or not np.array_equal(xa, xc)


def test_robust_iwb_logs_risk_each_step_and_avoids_with_late_noisy_knowledge(
    tmp_path: Path,
) -> None:
    sc = load_scenario(NCAP / "cpna.toml")
    case = next(c for c in sc.cases() if c.car_speed_kmh == 40 and c.impact_pct == 50)
    spec = SensingSpec(
        onboard=OnboardSpec(rate_hz=20, latency_s=0.1, pos_sigma_m=0.3, speed_sigma_mps=0.3),
        ego=EgoNoiseSpec(actuation_delay_s=0.1),
        seed=2,
    )
    res = run_case(sc, case, "iwb_robust", 1, log_pedestrians=True, sensing=spec)
    row = outcome_row(res)
    assert row["braked"] == 1 and row["collision"] == 0
    risk = res.log.risk
    assert len(risk) > 50
    p = np.array([r[2] for r in risk])
    levels = {r[3] for r in risk}
    assert ((p >= 0.0) & (p <= 1.0)).all() and p.max() > 0.5 and levels <= {1, 2, 3}
    res.log.write_csv(tmp_path)
    assert (tmp_path / "risk.csv").read_text().startswith("t_s,ped_id,p_collision,risk_level")
    # the same case with plain IWB and the same knowledge: the delay costs it the margin
    plain = outcome_row(run_case(sc, case, "iwb", 1, sensing=spec))
    assert plain["min_distance_run_m"] < row["min_distance_run_m"]


def test_cpnco_parked_cars_as_sumo_vehicles_hide_the_child(tmp_path: Path) -> None:
    """The CPNCO obstruction as two parked SUMO vehicles (parking areas with one space each)
    hides the child from the onboard sensor as the polygons do: it is first seen (after the
    vehicles have parked, within the first steps) at the same time, give or take a step."""
    from iwb.cases import build_case, perception_model
    from iwb.experiments import robustness as rb
    from iwb.sumo.run import run_closed_loop

    sc = load_scenario(NCAP / "cpnco_onboard.toml")
    case = next(c for c in sc.cases() if c.car_speed_kmh == 40 and c.impact_pct == 50)
    spec = SensingSpec(
        onboard=OnboardSpec(range_m=80, fov_deg=120, rate_hz=100),
        tracker=TrackerSpec(timeout_s=0.005),  # perceived = measured this step
    )
    net, ego, peds = build_case(sc, case)
    perc = perception_model(sc, case)
    assert perc is not None
    seen = {}
    for mode in ("polygons", "sumo"):
        kw: dict[str, object] = {}
        obstacles = perc
        if mode == "sumo":
            add, rou = rb.parked_cars(sc, case, perc.obstacles, tmp_path)
            kw = {"routes": [rou], "additional": [add]}
            obstacles = None
        res = run_closed_loop(
            net,
            ego,
            peds,
            controller="none",
            profile=sc.vehicle_profile(),
            config=sc.config,
            t_end_s=sc.t_end_s,
            log_pedestrians=True,
            seed=sc.seed,
            perception=obstacles,
            sensing=spec,
            **kw,  # type: ignore[arg-type]
        )
        seen[mode] = [round(float(r[0]), 2) for r in res.log.pedestrians]
    late = [t for t in seen["sumo"] if t > 0.05]
    assert seen["polygons"][0] > 2.0  # hidden for the first 2 s
    assert abs(late[0] - seen["polygons"][0]) <= 0.011
    assert abs(len(late) - len(seen["polygons"])) <= 1


def test_sensing_on_sumo_walkers_at_the_busy_intersection() -> None:
    """SUMO's own walkers (the intersection with a walker every 2 s per flow), an onboard
    sensor at 20 Hz with 100 ms latency and no noise, and V2X: the tracker follows the walkers
    (latency compensated from SUMO's speed and heading), never reports one above vp_max, and
    the robust IWB logs their risk."""
    import tempfile

    from iwb.core.perception import Observation, Percept
    from iwb.sumo.demand import write_intersection_walkers

    spec = SensingSpec(
        onboard=OnboardSpec(range_m=60.0, fov_deg=120.0, rate_hz=20.0, latency_s=0.1),
        v2x=V2XSpec(latency_s=0.1),
        seed=3,
    )
    errors: list[float] = []
    top = [0.0]
    with tempfile.TemporaryDirectory() as tmp:
        walkers = write_intersection_walkers(Path(tmp) / "w.rou.xml", period_s=2.0)
        with Simulation(SumoRun(net=nets.net_path("intersection"), routes=[walkers])) as sim:
            while sim.time_s < 20.0:
                sim.step()
            sim.api.route.add("ego_route", ["WC", "CN"])
            sim.api.vehicle.add("ego", "ego_route", departPos="60", departSpeed="8", departLane="2")
            plugin = attach(
                sim,
                "ego",
                controller="iwb_robust",
                profile=PROFILE,
                sensing=spec,
                driver="pedestrian_blind",
            )
            vehicle = plugin.ego
            inner = vehicle.perceive

            def spy(obs: Observation) -> Percept:
                pc = inner(obs)
                truth = dict(zip(obs.ped_ids, obs.ped_xy.tolist(), strict=True))
                for pid, row, age in zip(pc.ped_ids, pc.peds, pc.age_s, strict=True):  # type: ignore[arg-type]
                    if pid in truth and age <= 0.16:  # seen by the sensor within the last frames
                        errors.append(math.dist(truth[pid], row[:2]))
                if pc.peds.shape[0]:
                    top[0] = max(top[0], float(pc.peds[:, 3].max()))
                return pc

            vehicle.perceive = spy  # type: ignore[assignment]
            while sim.time_s < 30.0 and not plugin.finished:
                sim.step()
            risk = list(plugin.log.risk)
    assert len(errors) > 1000
    err = np.array(errors)
    assert float(np.median(err)) < 0.1  # 100 ms late, predicted to now from SUMO's kinematics
    assert top[0] <= 4.0
    assert risk and all(0.0 <= r[2] <= 1.0 for r in risk)
