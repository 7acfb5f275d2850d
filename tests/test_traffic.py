"""The real-traffic suite's building blocks on real SUMO walkers: one short simulation per
controller on the intersection, egos with the pedestrian-blind driver, twins compared; the
suite's simulations keyed by their inputs, and Ctrl-C."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from helpers import edit_profile

from iwb.experiments import traffic
from iwb.experiments.traffic import (
    FULL,
    QUICK,
    SuiteSize,
    TrafficRun,
    _run_one,
    _warranted,
    label,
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
    row = _run_one((bad, tmp_path))
    assert row == {
        "status": "error",
        "error": "ValueError: unknown traffic network 'nowhere': one of intersection, braunschweig",
    }
    row = _run_one((TrafficRun("intersection", 1, "iwb", "sfm", 2), tmp_path))
    assert row["error"].startswith("ValueError: unknown pedestrian model 'sfm'")
    assert list(tmp_path.iterdir()) == []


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
    assert len({label(t) for t in full}) == len(full)
    assert {t.network for t in suite(SuiteSize(bs_egos=0))} == {"intersection"}


TINY = SuiteSize(seeds=1, int_egos=1, bs_egos=0, jps_egos=0, int_end_s=25.0)
"""Two simulations of 25 s (monkeypatched controllers), one ego each."""
OUTPUTS = ("egos.csv", "summary.csv", "SUMMARY.md")


def test_suite_reruns_exactly_the_simulations_whose_inputs_changed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    nets.build_all(["intersection"])
    monkeypatch.setattr(traffic, "CONTROLLERS", ("none", "iwb"))
    _, rep = traffic.run_traffic_report(tmp_path, size=TINY, workers=2)
    assert (rep.total, rep.reused, rep.ran, rep.failed) == (2, 0, 2, [])
    first = {f: (tmp_path / f).read_bytes() for f in OUTPUTS}
    assert pd.read_csv(tmp_path / "egos.csv").controller.tolist() == ["iwb", "none"]
    capsys.readouterr()
    _, rep = traffic.run_traffic_report(tmp_path, size=TINY, workers=2)
    assert (rep.reused, rep.ran) == (2, 0)
    assert capsys.readouterr().out.splitlines() == [
        "traffic: reused 2 of 2 simulations (inputs unchanged), running 0"
    ]
    assert {f: (tmp_path / f).read_bytes() for f in OUTPUTS} == first
    # the ego profile edited (gamma_s 1.1 -> 3.0): every simulation again
    edit_profile(tmp_path, monkeypatch)
    _, rep = traffic.run_traffic_report(tmp_path, size=TINY, workers=2)
    assert (rep.reused, rep.ran, rep.others) == (0, 2, 2)


def _finished(out: Path) -> list[Path]:
    """The finished unit folders under ``out/runs`` (not the hidden ones being written)."""
    return [p.parent for p in out.glob("runs/[!.]*/key.json")]


@pytest.mark.parametrize(
    "argv",
    [
        ["iwb.experiments.traffic", "--seeds", "1", "--int-egos", "1", "--bs-egos", "0"],
        ["iwb.experiments.fleet", "--int-seeds", "2", "--int-end", "8", "--bs-seeds", "0"],
    ],
    ids=["traffic", "fleet"],
)
def test_ctrl_c_stops_a_study_at_once_in_one_line(tmp_path: Path, argv: list[str]) -> None:
    """Ctrl-C (SIGINT to the whole foreground group, twice) once a simulation has finished,
    with SIGINT ignored by the parent (inherited): exit 130, one line, the finished
    simulations kept, the queued ones not waited for."""
    nets.build_all(["intersection"])
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", *argv, "--workers", "1", "--out", str(out)],
        start_new_session=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN),
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not _finished(out):
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    os.killpg(proc.pid, signal.SIGINT)
    time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        _, err = proc.communicate()
        raise AssertionError(f"still running 30 s after Ctrl-C: {err[-2000:]}") from None
    lines = [ln for ln in err.splitlines() if ln.startswith(argv[0].split(".")[-1] + ":")]
    assert proc.returncode == 130, err[-2000:]
    assert "Traceback" not in err
    assert len(lines) == 1 and lines[0].endswith(
        f"finished, kept in {out / 'runs'}; run the same command again to resume"
    ), err[-2000:]
    assert " interrupted: " in lines[0]
    kept = _finished(out)
    assert 1 <= len(kept) < (5 if argv[0].endswith("traffic") else 10)
    assert not list(out.glob("runs/.tmp-*"))
