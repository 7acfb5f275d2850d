"""Euro NCAP robustness layers: the heading and start perturbations' geometry, the pass
criteria and the points on hand-made tables."""

from __future__ import annotations

import dataclasses
import math

import pandas as pd
import pytest
from test_ncap_points import _row

from iwb.cases import build_case, conflict
from iwb.core.params import ConfigError
from iwb.experiments import ncap_layers as nl
from iwb.experiments import ncap_points as npts
from iwb.scenario import SCENARIOS_DIR, Case, load_scenario


@pytest.mark.parametrize("heading", [-20.0, -10.0, 0.0, 10.0, 20.0])
@pytest.mark.parametrize("side", ["right", "left"])
def test_heading_turns_the_path_about_the_conflict_point(heading: float, side: str) -> None:
    sc = load_scenario(SCENARIOS_DIR / "scenario1.toml")
    case = dataclasses.replace(
        sc.case, car_speed_kmh=40.0, ped_speed_mps=1.5, ped_side=side, ped_heading_deg=heading
    )
    sc = dataclasses.replace(sc, grid=())
    _, _, peds = build_case(sc, case)
    x, y, psi = conflict(sc, case).path.pose(conflict(sc, case).s_m)
    ped = peds[0]
    # It reaches the conflict point (the lane centre, impact 50 %) at ttc_s, as without heading.
    px, py, h, v = ped.state(case.ttc_s)
    assert math.hypot(px - x, py - y) < 1e-9
    assert v == pytest.approx(1.5)
    # + turns the walking direction towards the car's travel direction.
    along = math.cos(h - psi)
    assert along == pytest.approx(math.sin(math.radians(heading)), abs=1e-12)
    across = math.sin(h - psi) * (1 if side == "right" else -1)
    assert across == pytest.approx(math.cos(math.radians(heading)), abs=1e-12)


def test_lateral_start_stays_lateral_with_heading_and_start_minus_25_percent() -> None:
    base = load_scenario(SCENARIOS_DIR / "ncap" / "cpna.toml")
    half = base.vehicle_profile().geometry.half_width_m
    for pct in (25.0, 50.0, 75.0):
        case = dataclasses.replace(base.case, car_speed_kmh=40.0, impact_pct=pct)
        sc = dataclasses.replace(base, grid=())
        for var in (nl.HEAD_P20, nl.HEAD_M10, nl.START):
            pert = nl.perturb(case, var, half)
            _, _, peds = build_case(sc, pert)
            x, y, psi = conflict(sc, pert).path.pose(conflict(sc, pert).s_m)
            x0, y0, _, _ = peds[0].state(0.0)
            lateral = -(x0 - x) * math.sin(psi) + (y0 - y) * math.cos(psi)  # left of P's lane
            off = (pct / 100.0 - 0.5) * 2.0 * half  # impact point left of the lane centre
            d = -lateral + off  # distance to the impact point across the lane (ped on the right)
            if var is nl.START:
                assert d == pytest.approx(0.75 * (4.0 + off), abs=1e-3)
            else:
                assert -lateral == pytest.approx(4.0, abs=1e-9)  # 4 m from the path's centre


def test_heading_out_of_range_is_refused() -> None:
    with pytest.raises(ConfigError, match="ped_heading_deg"):
        Case(ped_heading_deg=75.0)


def test_criteria_not_red_and_same_or_better_with_the_tolerance() -> None:
    std = pd.DataFrame([_row("a", 60, 50, 0.0), _row("a", 50, 50, 15.0), _row("a", 40, 50, 12.0)])
    layer = pd.DataFrame(
        [_row("a", 60, 50, 25.0), _row("a", 50, 50, 16.5), _row("a", 40, 50, 21.0)]
    )
    up = nl.judge(std, layer, "cpfa", nl.SPEED_UP)  # not red
    assert up["colour"].tolist() == ["brown", "orange", "red"]
    assert up["passed"].tolist() == [True, True, False]
    same = nl.judge(std, layer, "cpfa", nl.HEAD_M10)  # same or better, 2 km/h tolerance
    # 60: green -> brown, 25 km/h worse: fails; 50: orange -> orange: passes; 40: 12 -> 21 km/h,
    # brown -> red, 9 km/h worse: fails.
    assert same["passed"].tolist() == [False, True, False]
    # 40 km/h: 9 km/h (orange) -> 10.5 km/h (brown): a worse colour within the 2 km/h tolerance
    std9 = pd.DataFrame([_row("a", 40, 50, 9.0)])
    tol = nl.judge(std9, pd.DataFrame([_row("a", 40, 50, 10.5)]), "cpfa", nl.HEAD_M10)
    assert tol["colour"].tolist() == ["brown"]
    assert tol["passed"].tolist() == [True]
    far = nl.judge(std9, pd.DataFrame([_row("a", 40, 50, 11.5)]), "cpfa", nl.HEAD_M10)
    assert far["passed"].tolist() == [False]


def test_robustness_points_share_per_layer_and_the_half_standard_gate() -> None:
    rows = []
    for ctrl, fail_heading in (("good", False), ("weak", True), ("gated", False)):
        for var in nl.LAYERS["cpfa"]:
            passed = not (fail_heading and var is nl.HEAD_P20)
            rows.append(
                {
                    "scenario": "cpfa",
                    "layer": var.layer,
                    "variant": var.name,
                    "counts": var.counts,
                    "controller": ctrl,
                    "passed": passed,
                }
            )
    layers = pd.DataFrame(rows)
    pts = pd.DataFrame(
        [
            {
                "matrix": "CPFA day",
                "controller": "good",
                "standard_points": 0.5,
                "standard_max": 0.5,
            },
            {
                "matrix": "CPFA day",
                "controller": "weak",
                "standard_points": 0.25,
                "standard_max": 0.5,
            },
            {
                "matrix": "CPFA day",
                "controller": "gated",
                "standard_points": 0.24,
                "standard_max": 0.5,
            },
        ]
    )
    rob = nl.robustness_points(layers, pts).set_index("controller")
    assert rob.loc["good", "layers_passed"] == 3
    assert rob.loc["good", "robustness_points"] == pytest.approx(0.125 * 3 / 10)
    assert rob.loc["weak", "passed"] == "initial_position speed"  # heading +20 failed
    assert rob.loc["weak", "robustness_points"] == pytest.approx(0.125 * 2 / 10)
    assert not rob.loc["gated", "gate_met"]
    assert rob.loc["gated", "robustness_points"] == 0.0
    assert rob["robustness_simulable_max"].tolist() == pytest.approx([0.0375] * 3)


def test_mirrored_headings_do_not_count() -> None:
    rows = [
        {
            "scenario": "cpnco_onboard",
            "layer": v.layer,
            "variant": v.name,
            "counts": v.counts,
            "controller": "x",
            "passed": v is not nl.HEAD_M20,
        }
        for v in nl.LAYERS["cpnco_onboard"]
    ]
    pts = pd.DataFrame(
        [{"matrix": "CPNCO day", "controller": "x", "standard_points": 1.0, "standard_max": 1.0}]
    )
    rob = nl.robustness_points(pd.DataFrame(rows), pts)
    assert rob["layers_passed"].tolist() == [3]
    assert rob["robustness_points"].tolist() == [pytest.approx(0.075)]


def test_points_table_gets_the_robustness_columns_and_totals() -> None:
    pts = pd.DataFrame(
        [
            {
                "matrix": "CPFA day",
                "controller": "x",
                "standard_points": 0.5,
                "standard_max": 0.5,
                "extended_points": 0.0625,
                "extended_max": 0.0625,
                "in_total": True,
            },
            {
                "matrix": "CPLA day",
                "controller": "x",
                "standard_points": 1.0,
                "standard_max": 1.0,
                "extended_points": 0.125,
                "extended_max": 0.125,
                "in_total": True,
            },
            {
                "matrix": "total",
                "controller": "x",
                "standard_points": 1.5,
                "standard_max": 1.5,
                "extended_points": 0.1875,
                "extended_max": 0.1875,
                "in_total": True,
            },
        ]
    )
    rob = pd.DataFrame(
        [
            {
                "matrix": "CPFA day",
                "controller": "x",
                "robustness_points": 0.025,
                "robustness_simulable_max": 0.0375,
                "robustness_max": 0.125,
            }
        ]
    )
    out = npts.with_robustness(pts, rob).set_index("matrix")
    assert out.loc["CPLA day", "robustness_points"] == 0.0
    assert out.loc["total", "robustness_points"] == pytest.approx(0.025)
    assert out.loc["CPLA day", "robustness_max"] == pytest.approx(0.25)  # not simulated
    assert out.loc["total", "robustness_max"] == pytest.approx(0.375)
    assert "robustness" in npts.points_markdown(out.reset_index())


def test_layer_scenario_holds_the_standard_cells_perturbed_and_runs_in_sumo() -> None:
    from iwb.cases import outcome_row, run_case

    base = load_scenario(SCENARIOS_DIR / "ncap" / "cpna.toml")
    half = base.vehicle_profile().geometry.half_width_m
    sc = nl.layer_scenario(base, "cpna", nl.SPEED_UP)
    cases = sc.cases()
    assert {(c.car_speed_kmh, c.impact_pct) for c in cases} == set(npts.MATRICES["cpna"].standard)
    assert {c.ped_speed_mps for c in cases} == {round(base.case.ped_speed_mps + 3 / 3.6, 4)}
    start = nl.layer_scenario(base, "cpna", nl.START)
    by = {(c.car_speed_kmh, c.impact_pct): c for c in start.cases()}
    c75 = by[(60.0, 75.0)]
    assert c75 == nl.perturb(
        dataclasses.replace(base.case, car_speed_kmh=60.0, impact_pct=75.0), nl.START, half
    )
    # One perturbed cell in SUMO: IWB avoids the faster pedestrian at 60 km/h, the unassisted
    # car hits it (the committed layer table says the same).
    fast = next(c for c in cases if (c.car_speed_kmh, c.impact_pct) == (60.0, 50.0))
    iwb = outcome_row(run_case(sc, fast, "iwb", sc.seed))
    none = outcome_row(run_case(sc, fast, "none", sc.seed))
    assert iwb["collision"] == 0 and none["collision"] == 1
