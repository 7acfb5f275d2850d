"""Euro NCAP suite: baselines, line-of-sight perception, pedestrian scripts with acceleration
and kerb stops, CPTA turning arcs, near-miss validity, the suite end to end (cut down)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumolib

from iwb.cases import build_case, outcome_row, perception_model, run_case
from iwb.core.baselines import RSSController, TTCController
from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.perception import Occlusion
from iwb.core.state import EgoState
from iwb.experiments.ncap import NCAP_DIR, run_ncap
from iwb.scenario import load_scenario
from iwb.sumo import nets
from iwb.sumo.route import RoutePath
from iwb.sumo.run import run_closed_loop

PROFILE = load_profile("sumo_ego")
CONFIG = IWBConfig()


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


# ----------------------------------------------------------------------------- baselines


def test_ttc_baseline_brakes_below_threshold_only() -> None:
    ttc = TTCController(PROFILE, CONFIG, threshold_s=1.5)
    ego = EgoState(0.0, 0.0, 0.0, 10.0)
    # Pedestrian standing in the lane: contact when the front (1.858 m) + r_p reaches it.
    far = np.array([[30.0, 0.0, 0.0, 0.0]])  # TTC about (30 - 2.36) / 10 = 2.8 s
    near = np.array([[15.0, 0.0, 0.0, 0.0]])  # about 1.3 s
    assert not ttc.step(ego, far).braking
    d = ttc.step(ego, near)
    assert d.braking and d.brake_onset and d.trigger_id == 0
    # Latched until standstill, even once the pedestrian is gone.
    assert ttc.step(ego, np.zeros((0, 4))).braking
    assert not ttc.step(dataclasses.replace(ego, v=0.0), np.zeros((0, 4))).braking
    with pytest.raises(ValueError, match="threshold"):
        TTCController(PROFILE, CONFIG, threshold_s=0.0)


def test_rss_baseline_gap_rule_and_corridor() -> None:
    rss = RSSController(PROFILE, CONFIG)
    v = 10.0
    need = v * 1.0 + v * v / 6.0 + 2.0  # Autoware defaults: 1.0 s, 3 m/s^2, 2 m
    ego = EgoState(0.0, 0.0, 0.0, v)
    front = PROFILE.geometry.front_m
    at = front + CONFIG.r_p_m + need
    assert not rss.step(ego, np.array([[at + 0.5, 0.0, 0.0, 0.0]])).braking
    assert rss.step(ego, np.array([[at - 0.5, 0.0, 0.0, 0.0]])).braking
    rss.reset()
    beside = PROFILE.geometry.half_width_m + CONFIG.r_p_m + 0.3  # outside the corridor
    assert not rss.step(ego, np.array([[at - 5.0, beside, 0.0, 0.0]])).braking


# ----------------------------------------------------------------------------- perception


def test_occlusion_line_of_sight() -> None:
    occ = Occlusion([[(0.0, -4.0), (4.0, -4.0), (4.0, -2.0), (0.0, -2.0)]])
    peds = np.array([[6.0, -3.0], [6.0, 0.0], [-1.0, -3.0]])
    vis = occ.visible((-20.0, -1.0), peds)
    assert vis.tolist() == [False, True, True]
    assert occ.visible((0.0, 0.0), np.zeros((0, 2))).shape == (0,)


def test_child_hidden_by_parked_cars_until_it_clears_them() -> None:
    sc = load_scenario(NCAP_DIR / "cpnco_onboard.toml")
    case = dataclasses.replace(sc.case, car_speed_kmh=40.0, impact_pct=50.0)
    net, ego, peds = build_case(sc, case)
    perception = perception_model(sc, case)
    assert perception is not None and len(perception.obstacles) == 2
    res = run_closed_loop(net, ego, peds, controller="none", t_end_s=5.0, perception=perception)
    t, seen = res.log.column("t_s"), res.log.column("n_peds")
    script = peds[0]
    # Lateral position of the child relative to the ego path (y = -1.6 on the straight road).
    lateral = np.array([script.state(float(x))[1] + 1.6 for x in t])
    assert seen[0] == 0 and seen.max() == 1
    first_seen = float(t[np.flatnonzero(seen)[0]])
    # Not seen while behind the parked cars' inner edge (2.2 m right of the path) ...
    assert (seen[lateral < -2.3] == 0).all()
    # ... and the contact check still sees the hidden child: the unassisted car hits it.
    assert res.outcome.contact
    v2x = run_closed_loop(net, ego, peds, controller="none", t_end_s=5.0)
    assert v2x.log.column("n_peds")[0] == 1
    assert first_seen > 1.0


# ----------------------------------------------------------------------------- scripts, geometry


def test_pedestrian_acceleration_leg_and_kerb_stop() -> None:
    v, d_a = 1.3889, 1.0
    a = v * v / (2 * d_a)
    script = PedestrianScript(
        "p", 0.0, 0.0, (Leg(1.0, 0.0, 0.0, a), Leg(1.0 + 2 * d_a / v, v, 0.0), Leg(5.0, 0.0, 0.0))
    )
    x, _, _, speed = script.state(1.0 + 2 * d_a / v)
    assert x == pytest.approx(d_a) and speed == pytest.approx(v)
    assert script.state(0.5)[0] == 0.0
    x_stop = script.state(5.0)[0]
    assert script.state(9.0)[0] == pytest.approx(x_stop)
    sc = load_scenario(NCAP_DIR / "nearmiss_kerb.toml")
    row = outcome_row(run_case(sc, sc.cases()[0], "none", seed=1))
    # Stops 2.0 m from the car's path: 2.0 - 0.75 (half width) - 0.5 (r_p) = 0.75 m clear.
    assert row["min_distance_run_m"] == pytest.approx(0.75, abs=1e-6)
    assert row["collision"] == 0


@pytest.mark.parametrize("radius", nets.CPTA_LEFT_RADII_M)
def test_cpta_turning_paths_have_the_protocol_radii(radius: float) -> None:
    net_file = nets.net_path(nets.cpta_name(radius))
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    for route, lane, r, left in ((["WC", "CN"], 2, radius, True), (["WC", "CS"], 1, 8.0, False)):
        path = RoutePath(net_file, route, lane)
        shape = [pt for p in path._pieces if p.edge_index is None for pt in p.shape]
        start = net.getEdge(route[0]).getLanes()[lane].getShape()[-1]
        end = net.getEdge(route[1]).getLanes()[lane].getShape()[0]
        cx = end[0] - r
        cy = start[1] + r if left else start[1] - r
        on_arc = [
            math.hypot(x - cx, y - cy)
            for x, y in shape
            if (x >= cx - 1e-6)
            and ((y <= end[1]) if left else (y >= end[1]))
            and abs(x - start[0]) > 1e-6
            and abs(y - start[1]) > 1e-6
            and abs(x - end[0]) > 1e-6
        ]
        assert on_arc and max(abs(d - r) for d in on_arc) < 0.02


def test_grid_zip_pairs_and_junction_start_error(tmp_path: Path) -> None:
    sc = load_scenario(NCAP_DIR / "cpta_far.toml")
    pairs = [(c.car_speed_kmh, c.radius_m) for c in sc.cases()]
    assert pairs == [(10.0, 9.0), (15.0, 11.75), (20.0, 14.75), (25.0, 14.75)]
    text = (NCAP_DIR / "cpta_far.toml").read_text().replace("ttc_s = 16.0", "ttc_s = 4.0")
    bad = tmp_path / "cpta.toml"
    bad.write_text(text)
    short = load_scenario(bad)
    with pytest.raises(ConfigError, match="inside junction lane"):
        build_case(short, short.cases()[0])
    bad.write_text(text.replace('grid_zip = ["car_speed_kmh", "radius_m"]', 'grid_zip = ["v"]'))
    with pytest.raises(ConfigError, match="grid_zip"):
        load_scenario(bad)


# ----------------------------------------------------------------------------- the suite


def test_ncap_suite_cut_down_end_to_end(tmp_path: Path) -> None:
    sc_dir = tmp_path / "ncap"
    sc_dir.mkdir()
    for name, old, new in (
        ("cpna", "car_speed_kmh = [10, 20, 30, 40, 50, 60]", "car_speed_kmh = [40]"),
        ("nearmiss_kerb", "car_speed_kmh = [20, 30, 40, 50, 60]", "car_speed_kmh = [40]"),
    ):
        text = (NCAP_DIR / f"{name}.toml").read_text()
        assert old in text
        (sc_dir / f"{name}.toml").write_text(text.replace(old, new))
    out = tmp_path / "results"
    reports = run_ncap(
        out, workers=2, progress=False, scenarios_dir=sc_dir, names=("cpna", "nearmiss_kerb")
    )
    assert all(r.failed == 0 for r in reports.values())
    summary = pd.read_csv(out / "summary.csv")
    cpna = summary[summary.scenario == "cpna"].set_index("controller")
    assert cpna.loc["none", "avoided_pct"] == 0.0 and cpna.loc["iwb", "avoided_pct"] == 100.0
    assert cpna.loc["iwb", "tests"] == 5
    kerb = summary[summary.scenario == "nearmiss_kerb"].set_index("controller")
    assert kerb.loc["iwb", "activations"] == 0 and kerb.loc["iwb", "near_miss_valid"] == 1
    assert kerb.loc["ttc2.0", "activations"] == 1  # the TTC rule brakes for a kerb-stopper
    assert (out / "ncap.png").exists() and "Phantom braking" in (out / "SUMMARY.md").read_text()
