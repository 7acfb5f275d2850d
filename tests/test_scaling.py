"""The scaling bench (iwb.scaling, ``make bench``): a pair runs both sides at once on the same
scene, and the table's knee and targets are read from the rows, not typed in."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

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


def _base() -> dict[str, object]:
    return {
        "scene": "one_car", "n": 1, "in_range": 3.0, "equipped": 1.0, "bare_ms": 0.2,
        "iwb_ms": 0.28, "steps": 500, "load_1min": 0.5, "cpu": "x", "cores": 2,
    }  # fmt: skip
