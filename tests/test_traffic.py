"""The real-traffic suite's building blocks on real SUMO walkers: one short simulation per
controller on the intersection, egos with the pedestrian-blind driver, twins compared."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from iwb.experiments.traffic import (
    FULL,
    QUICK,
    TrafficRun,
    _run_one,
    _warranted,
    run_key,
    run_simulation,
    suite,
    summarise,
)
from iwb.sumo import nets


def test_short_intersection_simulation_with_its_unassisted_twin() -> None:
    nets.build_all(["intersection"])
    rows = []
    for ctrl in ("none", "iwb"):
        rows += run_simulation(TrafficRun("intersection", 1, ctrl, "striping", 2, 62.0))
    egos = _warranted(pd.DataFrame(rows))
    none, iwb = egos[egos.controller == "none"], egos[egos.controller == "iwb"]
    assert list(none.ego) == list(iwb.ego) == ["ego_W_straight", "ego_W_left"]
    assert (egos.drive_s > 20.0).all()
    assert (none.activations == 0).all()  # the twin never brakes automatically
    # Warranted activations are those whose trigger the twin's same ego came near.
    for _, r in iwb.iterrows():
        twin_near = set(str(none[none.ego == r.ego].near_peds.iloc[0]).split())
        triggers = str(r.triggers).split() if r.activations else []
        assert r.warranted == sum(p in twin_near for p in triggers)
    summary = summarise(egos)
    assert set(summary.controller) == {"none", "iwb"}
    row = summary[summary.controller == "iwb"].iloc[0]
    assert row.hours > 0 and row.unwarranted == row.activations - row.warranted


def test_a_failed_simulation_is_reported_and_writes_no_rows(tmp_path: Path) -> None:
    bad = TrafficRun("nowhere", 1, "iwb", "striping", 2)
    path = tmp_path / run_key(bad)
    tr, err = _run_one((bad, path))
    assert (
        tr == bad
        and err
        == "ValueError: unknown traffic network 'nowhere': one of intersection, braunschweig"
    )
    assert not path.exists()
    tr, err = _run_one((TrafficRun("intersection", 1, "iwb", "sfm", 2), path))
    assert err.startswith("ValueError: unknown pedestrian model 'sfm'") and not path.exists()


def test_suite_sizes() -> None:
    quick, full = suite(QUICK), suite(FULL)
    assert {t.controller for t in quick} == {"none", "iwb", "iwb_route", "ttc1.5", "rss"}
    # the full suite: 6 intersection seeds x 12 egos (about 0.17 h of twin driving each)
    assert sum(t.network == "intersection" and t.controller == "none" for t in full) == 6
    assert {(t.network, t.ped_model) for t in full} == {
        ("intersection", "striping"),
        ("braunschweig", "striping"),
        ("braunschweig", "jupedsim"),
    }
    assert len({run_key(t) for t in full}) == len(full)
