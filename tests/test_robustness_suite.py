"""``make robustness`` on a small version: real SUMO runs through the suite runner, the
summary, breakdown and reliability tables, and the same bytes twice."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from iwb.experiments import robustness as rb
from iwb.sumo import nets


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def test_small_suite_end_to_end_and_reproducible(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["--cells", "l100_s0.3", "--seeds", "1", "--max-cases", "1", "--workers", "2"]
    assert rb.main([*argv, "--out", str(tmp_path / "a")]) == 0
    n = len(rb.suite(1, [c for c in rb.CELLS if c.name == "l100_s0.3"], 1))
    assert f"robustness: reused 0 of {n} runs (inputs unchanged), running {n}" in (
        capsys.readouterr().err.splitlines()
    )
    runs = pd.read_csv(tmp_path / "a" / "runs.csv")
    assert len(runs) == len(rb.CASES) * len(rb.CONTROLLERS) + 1  # + 1 calibration run
    assert (runs["status"] == "ok").all()
    # the unassisted car hits in every accident case, in every cell (same trajectory)
    acc = runs[~runs["scenario"].str.startswith("nearmiss") & (runs["population"] == "suite")]
    assert (acc[acc["controller"] == "none"]["contact"] == 1).all()
    summary = pd.read_csv(tmp_path / "a" / "summary.csv")
    robust = summary[summary["controller"] == "iwb_robust"]
    assert int(robust["collisions"].iloc[0]) == 0  # inside the target envelope
    assert int(robust["accident_runs"].iloc[0]) == 4
    rel = pd.read_csv(tmp_path / "a" / "reliability.csv")
    assert rel["steps"].sum() > 0 and len(rel) == 2 * rb.P_BINS
    for f in ("SUMMARY.md", "robustness.png", "reliability.png", "breakdown.csv"):
        assert (tmp_path / "a" / f).exists()
    assert rb.main([*argv, "--out", str(tmp_path / "b")]) == 0
    for f in ("runs.csv", "summary.csv", "reliability.csv", "breakdown.csv"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f
    # the same suite again on the same folder: every run reused, the same bytes
    capsys.readouterr()
    first = {f: (tmp_path / "a" / f).read_bytes() for f in ("runs.csv", "SUMMARY.md")}
    assert rb.main([*argv, "--out", str(tmp_path / "a")]) == 0
    err = capsys.readouterr().err.splitlines()
    assert f"robustness: reused {n} of {n} runs (inputs unchanged), running 0" in err
    assert {f: (tmp_path / "a" / f).read_bytes() for f in first} == first


def test_unknown_cell_is_one_line_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert rb.main(["--cells", "latency_7ms"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [err[0]] and "unknown cell 'latency_7ms'" in err[0]
