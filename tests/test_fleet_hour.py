"""The Braunschweig hour's block (iwb.experiments.fleet_hour): which activations the 0 % run
can judge."""

from __future__ import annotations

import shutil
from pathlib import Path

import pandas as pd
import pytest

from iwb.experiments import fleet_hour
from iwb.paths import project_dir

RESULTS = project_dir("results")


def _run(base: Path, name: str, share: float, trips: list[tuple[str, float]]) -> Path:
    """A run folder with the committed hour's row (its share replaced) and ``trips``."""
    src = next((RESULTS / fleet_hour.FOLDER / "runs").glob("*/row.csv"))
    folder = base / fleet_hour.FOLDER / "runs" / name
    folder.mkdir(parents=True)
    row = pd.read_csv(src).assign(penetration=share)
    row.to_csv(folder / "row.csv", index=False)
    cols = "vehicle vtype vclass equipped blind depart_s arrived route_m duration_s time_loss_s"
    pd.DataFrame(
        [[v, "car", "passenger", False, False, t, True, 100.0, 10.0, 1.0] for v, t in trips],
        columns=cols.split(),
    ).to_csv(folder / "trips.csv", index=False)
    return folder


def test_activations_split_by_what_the_unassisted_run_can_judge(tmp_path: Path) -> None:
    _run(tmp_path, "zero", 0.0, [("A", 10.0), ("B", 20.0)])
    f = _run(tmp_path, "quarter", 0.25, [("A", 10.0), ("B", 25.0), ("C", 30.0)])
    cols = (
        "vehicle vtype blind t_depart_s equipped_s end_reason activations activation_times_s "
        "triggers contacts contact_speeds_kmh clamped_steps notices"
    )
    rows = [
        ["A", "car", False, 10.0, 50.0, "left", 2, "12.00 14.00", "p1.0 p1.1", 0, "", 0, 0],
        ["B", "car", False, 25.0, 50.0, "left", 1, "27.00", "p2.3", 0, "", 0, 0],
        ["C", "car", False, 30.0, 50.0, "left", 1, "31.00", "p1.4", 0, "", 0, 0],
        ["D", "car", False, 30.0, 50.0, "left", 0, "", "", 0, "", 0, 0],
    ]
    pd.DataFrame(rows, columns=cols.split()).to_csv(f / "equipped.csv", index=False)
    net, seed = str(pd.read_csv(f / "row.csv").network[0]), int(pd.read_csv(f / "row.csv").seed[0])
    got = fleet_hour.comparable(tmp_path, net, seed, 0.25)
    assert got == {"absent": 1, "other_departure": 1, "same_departure": 2, "flows": 2}
    shutil.rmtree(tmp_path / fleet_hour.FOLDER / "runs" / "zero")
    with pytest.raises(KeyError):  # no 0 % run: nothing to judge against
        fleet_hour.comparable(tmp_path, net, seed, 0.25)


def test_the_committed_hour_block_adds_up() -> None:
    """The committed hour: every activation counted once in the split."""
    lv = pd.read_csv(RESULTS / fleet_hour.FOLDER / "levels.csv")
    top = lv.sort_values("penetration").iloc[-1]
    got = fleet_hour.comparable(RESULTS, str(top.network), 1, float(top.penetration))
    assert got["absent"] + got["other_departure"] + got["same_departure"] == top.activations
    assert "person flows" in fleet_hour.readme_block(RESULTS)
