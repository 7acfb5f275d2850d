"""The scaling bench (iwb.scaling, ``make bench``): a pair runs both sides at once on the same
scene, and the table's knee and targets are read from the rows, not typed in."""

from __future__ import annotations

from pathlib import Path
from tempfile import TemporaryDirectory

import pandas as pd
import pytest

from iwb import scaling


def test_a_pair_times_the_same_scene_bare_and_with_iwb() -> None:
    """One pair (one equipped car among 10 walkers): both sides timed over the same window,
    the IWB side's car observing the walkers, the machine recorded."""
    row = scaling.pair(scaling.Scene("pedestrians", 10))
    assert row["steps"] == round(scaling.WINDOW_S / 0.01)
    assert 5 <= row["in_range"] <= 10 and row["equipped"] == 1.0
    assert row["bare_ms"] > 0 and row["iwb_ms"] > 0
    assert row["ratio"] == row["iwb_ms"] / row["bare_ms"]
    assert row["cores"] >= 1 and row["cpu"] and row["load_1min"] >= 0


def _rows(per_walker_ms: list[float]) -> pd.DataFrame:
    sizes = scaling.PEDESTRIANS[: len(per_walker_ms)]
    return pd.DataFrame(
        {
            "scene": "pedestrians",
            "n": sizes,
            "in_range": sizes,
            "bare_ms": 0.1,
            "iwb_ms": [0.1 + c * n for c, n in zip(per_walker_ms, sizes, strict=True)],
        }
    )


def test_the_knee_is_found_from_the_rows() -> None:
    """A cost per walker that doubles from one row to the next below 400 walkers is a knee;
    a flat or slowly rising one is not; one at 800 is beyond the target's 400."""
    assert scaling.knee_below(_rows([0.01] * 7)) is None
    assert scaling.knee_below(_rows([0.01, 0.012, 0.014, 0.015, 0.016, 0.017, 0.05])) is None
    assert scaling.knee_below(_rows([0.01, 0.01, 0.01, 0.03, 0.03, 0.03, 0.03])) == 100


def test_the_table_judges_each_target_from_its_row(tmp_path: Path) -> None:
    """The README block marks a network row met or not from its own ratio or overhead."""
    rows = [
        {**_base(), "label": "one car, Braunschweig", "ratio": 1.4, "overhead_pct": 40.0},
        {**_base(), "label": "fleet 100 %, intersection", "ratio": 4.0, "overhead_pct": 300.0},
    ]
    (tmp_path / "bench").mkdir()
    cols = list(scaling.SCALING_TABLE.columns)
    pd.DataFrame(rows, columns=cols).to_csv(tmp_path / "bench" / "scaling.csv", index=False)
    block = scaling.readme_block(tmp_path)
    lines = {ln.split("|")[1].strip(): ln for ln in block.splitlines() if ln.startswith("| ")}
    assert lines["one car, Braunschweig"].rstrip().endswith("| yes |")
    assert lines["fleet 100 %, intersection"].rstrip().endswith("| **no** |")


def test_a_floor_row_is_shown_beside_its_scene_not_as_a_row(tmp_path: Path) -> None:
    """The floor of a scene goes into that scene's row (its own ratio and spread); the floor
    rows are not rows of the table."""
    floor = {**_base(), "scene": "floor", "label": "floor: one car, Braunschweig"}
    rows = [
        {**_base(), "label": "one car, Braunschweig", "ratio": 1.4, "overhead_pct": 40.0},
        {**floor, "ratio": 1.17, "ratio_min": 1.15, "ratio_max": 1.2, "overhead_pct": 17.0},
    ]
    (tmp_path / "bench").mkdir()
    cols = list(scaling.SCALING_TABLE.columns)
    pd.DataFrame(rows, columns=cols).to_csv(tmp_path / "bench" / "scaling.csv", index=False)
    table = [ln for ln in scaling.readme_block(tmp_path).splitlines() if ln.startswith("| ")]
    assert len(table) == 2  # the head and the one scene
    assert "| 1.17x [1.15-1.20] |" in table[1]


def test_the_floor_reads_every_person_and_equips_nothing() -> None:
    """A floor pair (the busy intersection's one-car scene): the IWB side reads every person
    of the network each step (more than the car's 150 m range holds at the median), equips
    nothing; both sides timed over the same window."""
    scene = next(s for s in scaling.scenes() if s.label == "floor: one car, busy intersection")
    row = scaling.pair(scene)
    assert row["equipped"] == 0.0 and row["in_range"] > 100
    assert row["steps"] == 1000 and row["bare_ms"] > 0 and row["iwb_ms"] > 0


def test_a_fleet_floor_has_the_fleet_studys_blind_drivers() -> None:
    """A fleet scene's floor makes exactly the policy's pedestrian-blind drivers blind to every
    person vType as they depart (as the fleet does), and no other car."""
    from iwb.experiments import fleet as study
    from iwb.sumo import nets
    from iwb.sumo.adapter import person_types
    from iwb.sumo.backend import Simulation, SumoRun
    from iwb.sumo.demand import write_intersection_vehicles, write_intersection_walkers
    from iwb.sumo.fleet import EquipPolicy

    policy = EquipPolicy(share=1.0, seed=1, blind_share=study.BLIND_SHARE)
    with TemporaryDirectory() as tmp:
        cars = write_intersection_vehicles(Path(tmp) / "v.rou.xml", period_s=1.0)
        walkers = write_intersection_walkers(Path(tmp) / "w.rou.xml", period_s=4.0)
        run = SumoRun(net=nets.net_path("intersection"), routes=[cars, walkers])
        with Simulation(run) as sim:
            sim.add_step_listener(scaling._BlindDrivers(sim.api, policy))
            while sim.time_s < 30.0:
                sim.step()
            api = sim.api
            want = " ".join(person_types(api))
            ids = list(api.vehicle.getIDList())
            got = {v: api.vehicle.getParameter(v, "junctionModel.ignoreTypes") for v in ids}
    blind = {v for v in ids if policy.blind(v, "passenger")}
    assert blind and len(blind) < len(ids)
    assert {v for v, p in got.items() if p == want} == blind
    assert all(p == "" for v, p in got.items() if v not in blind)


def _base() -> dict[str, object]:
    return {
        "scene": "one_car", "n": 1, "in_range": 3.0, "equipped": 1.0, "bare_ms": 0.2,
        "iwb_ms": 0.28, "steps": 500, "load_1min": 0.5, "cpu": "x", "cores": 2,
    }  # fmt: skip


def test_repeats_take_each_sides_fastest_run(monkeypatch: pytest.MonkeyPatch) -> None:
    """A disturbed side only runs slower: the row is each side's fastest over the repeats
    (here from different pairs), the spread the pairs' own ratios."""
    pairs = iter([(0.30, 0.60), (0.20, 0.50), (0.25, 0.40)])

    def fake(scene: scaling.Scene) -> dict[str, object]:
        bare, iwb = next(pairs)
        return {**_base(), "bare_ms": bare, "iwb_ms": iwb, "ratio": iwb / bare}

    monkeypatch.setattr(scaling, "pair", fake)
    row = scaling.repeated(scaling.Scene("one_car", 1), 3)
    assert (row["bare_ms"], row["iwb_ms"], row["repeats"]) == (0.20, 0.40, 3)
    assert row["ratio"] == 2.0 and row["overhead_pct"] == 100.0
    assert (row["ratio_min"], row["ratio_max"]) == (1.6, 2.5)
