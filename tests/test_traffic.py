"""The real-traffic suite's building blocks on real SUMO walkers: one short simulation per
controller on the intersection, egos with the pedestrian-blind driver, twins compared."""

from __future__ import annotations

import pandas as pd

from iwb.experiments.traffic import TrafficRun, _warranted, run_simulation, summarise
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
