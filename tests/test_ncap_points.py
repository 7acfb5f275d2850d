"""Euro NCAP 2026 colour bands and points on hand-made tables."""

from __future__ import annotations

import pandas as pd
import pytest

from iwb.experiments import ncap_points as npts


@pytest.mark.parametrize(
    ("car", "impact", "expected"),
    [
        (10, 0.0, "green"),
        (10, 0.5, "red"),
        (20, 19.0, "red"),
        (30, 0.0, "green"),
        (30, 9.99, "brown"),
        (30, 10.0, "red"),  # a boundary belongs to the worse band
        (40, 5.0, "orange"),
        (40, 10.0, "brown"),
        (40, 19.99, "brown"),
        (40, 20.0, "red"),
        (50, 0.01, "yellow"),
        (50, 10.0, "orange"),
        (60, 20.0, "brown"),
        (60, 29.99, "brown"),
        (60, 30.0, "red"),
        (80, 35.0, "red"),
    ],
)
def test_colour_bands(car: float, impact: float, expected: str) -> None:
    assert npts.colour(car, impact) == expected


def test_turning_cells_are_avoid_or_fail_and_bad_speeds_are_rejected() -> None:
    assert npts.colour(20, 0.0, turning=True) == "green"
    assert npts.colour(20, 0.1, turning=True) == "red"
    # at 25 km/h (CPTA's extended row) the turning rule decides: brown when not turning
    assert npts.colour(25, 5.0) == "brown" and npts.colour(25, 5.0, turning=True) == "red"
    cpta = npts.cells(pd.DataFrame([_row("x", 25, 50, 5.0, "cpta_far")]), "cpta_far")
    assert cpta.colour.item() == "red" and cpta.range.item() == "extended"
    assert npts.points(cpta).iloc[0].extended_points == 0.0
    with pytest.raises(ValueError, match="finite speeds"):
        npts.colour(float("nan"), 0.0)


def test_standard_and_extended_points_on_a_hand_made_matrix() -> None:
    # standard: 2 green, 1 yellow, 1 orange, 1 brown, 1 red -> (2 + .75 + .5 + .25) / 6 x 0.5
    std = ["green", "green", "yellow", "orange", "brown", "red"]
    assert npts.standard_points(std, 0.5) == pytest.approx(3.5 / 6 * 0.5)
    # extended: 7 of 12 not red = 58 % -> rounded down to 50 %; 9 of 12 = 75 %; 11 of 12 -> 75 %
    assert npts.extended_points(["green"] * 7 + ["red"] * 5, 0.0625) == pytest.approx(0.03125)
    assert npts.extended_points(["brown"] * 9 + ["red"] * 3, 0.0625) == pytest.approx(0.046875)
    assert npts.extended_points(["yellow"] * 11 + ["red"], 0.0625) == pytest.approx(0.046875)
    assert npts.extended_points(["orange"] * 12, 0.0625) == pytest.approx(0.0625)
    assert npts.extended_points(["red"] * 2 + ["green"], 1.0) == 0.0


def _row(ctrl: str, car: float, pct: float, impact: float, scen: str = "cpna") -> dict[str, object]:
    return {
        "scenario": scen,
        "controller": ctrl,
        "car_speed_kmh": car,
        "impact_pct": pct,
        "collision": int(impact > 0),
        "impact_speed_kmh": impact,
        "status": "ok",
    }


def test_scenario_points_from_a_hand_made_result_table() -> None:
    """CPNA, 2 speeds x 5 impact locations: the standard range is 25/50/75 %, extended 10/90 %.
    At 60 km/h the car hits at 15 km/h at 25 % (orange) and 35 km/h at 90 % (red, extended)."""
    rows = [_row("iwb", v, p, 0.0) for v in (40, 60) for p in (10, 25, 50, 75, 90)]
    rows[6] = _row("iwb", 60, 25, 15.0)
    rows[9] = _row("iwb", 60, 90, 35.0)
    cells = npts.cells(pd.DataFrame(rows), "cpna")
    assert list(cells[cells.car_speed_kmh == 60].colour) == [
        "green",
        "orange",
        "green",
        "green",
        "red",
    ]
    assert (cells["range"] == "standard").sum() == 6
    pts = npts.points(cells)
    cpna = pts[pts.matrix == "CPNA day"].iloc[0]
    # standard: 5 green + 1 orange of 6 -> 5.5 / 6 x 0.5; extended: 3 of 4 not red = 75 %
    assert cpna.standard_points == pytest.approx(5.5 / 6 * 0.5, abs=1e-6)
    assert cpna.extended_points == pytest.approx(0.75 * 0.0625)
    total = pts[pts.matrix == "total"].iloc[0]
    assert total.standard_max == 0.5 and total.red == 1 and total.orange == 1


def test_cpla_uses_the_relative_speed_and_cpta_pools_far_and_near_side() -> None:
    cla = npts.cells(pd.DataFrame([_row("x", 50, 50, 14.0, "cpla")]), "cpla")
    assert cla.impact_rel_kmh.item() == pytest.approx(9.0) and cla.colour.item() == "yellow"
    far = [_row("x", v, 50, 0.0, "cpta_far") for v in (10, 15, 20, 25)]
    far[1] = _row("x", 15, 50, 3.0, "cpta_far")
    near = [_row("x", 10, 50, 0.0, "cpta_near")]
    cells = pd.concat(
        [npts.cells(pd.DataFrame(far), "cpta_far"), npts.cells(pd.DataFrame(near), "cpta_near")]
    )
    pts = npts.points(cells)
    cpta = pts[pts.matrix == "CPTA (one direction)"].iloc[0]
    # one matrix of 1 + 0.125 points; 3 of its 4 standard cells green; the 25 km/h row extended
    assert cpta.standard_max == 1.0 and cpta.standard_points == pytest.approx(0.75)
    assert cpta.extended_points == pytest.approx(0.125)


def test_fcw_driver_after_a_warning_hand_computed() -> None:
    """dv = 10 m/s; the driver brakes 1.2 s after the warning at 4 m/s^2 and needs
    10^2 / 8 = 12.5 m of relative distance."""
    from iwb.experiments import fcw

    assert fcw.driver_outcome(10.0, 3.7) == 0.0  # 25 m left when braking
    assert fcw.driver_outcome(10.0, 2.45) == 0.0  # exactly 12.5 m
    assert fcw.driver_outcome(10.0, 1.7) == pytest.approx(60.0**0.5)  # 5 m: sqrt(100 - 40)
    assert fcw.driver_outcome(10.0, 1.0) == 10.0  # hit before the driver reacts
    assert fcw.driver_outcome(10.0, float("inf")) == 10.0  # no warning
    table = pd.DataFrame(
        [
            {
                "controller": "iwb",
                "status": "ok",
                "car_speed_kmh": 50.0,
                "impact_pct": 25.0,
                "ped_speed_mps": 1.3889,
                "ttc_s": 4.0,
                "t_warning_s": 2.5,
                "t_brake_s": 3.0,
                "collision": 0,
            }
        ]
    )
    row = fcw.evaluate(table).iloc[0]
    dv = 50 / 3.6 - 1.3889  # 12.5 m/s; 1.5 s at the warning: 3.75 m left, needs 19.5 m
    assert row.ttc_at_warning_s == pytest.approx(1.5) and row.fcw_colour == "red"
    assert row.driver_impact_rel_kmh == pytest.approx(
        3.6 * (dv * dv - 8.0 * dv * 0.3) ** 0.5, abs=0.01
    )
