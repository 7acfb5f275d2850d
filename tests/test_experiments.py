"""Scenario files, the batch runner (resume, failures, crashes, Dask) and the experiment
pipeline end to end on small grids, against real SUMO."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pandas as pd
import pytest
from helpers import cli
from tiny_scenario import TINY, write

from iwb.batch import (
    COLUMNS,
    RunSpec,
    execute,
    journal_path,
    read_journal,
    run_batch,
    specs_for,
)
from iwb.cases import build_case, outcome_row, run_case
from iwb.core.params import ConfigError, load_profile
from iwb.experiments import calibration
from iwb.experiments.validation import run_validation
from iwb.scenario import SCENARIOS_DIR, load_scenario
from iwb.sumo import nets

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


# ----------------------------------------------------------------------------- scenario files


def test_shipped_scenarios_load_and_build() -> None:
    for path in sorted(SCENARIOS_DIR.glob("*.toml")):
        sc = load_scenario(path)
        cases = sc.cases()
        assert cases, path
        net, ego, peds = build_case(sc, cases[0])
        assert net.exists() and ego.speed_mps > 0 and len(peds) == 1
    s2 = load_scenario("scenario2")
    for case in s2.cases():  # the lateral-acceleration filter
        assert case.car_speed_mps**2 / case.radius_m <= 6.0 + 1e-9


CASE_BLOCK = "[case]\nconflict_s_m = 260.0\nttc_s = 4.0\nped_speed_mps = 1.5"


@pytest.mark.parametrize(
    ("old", "new", "pattern"),
    [
        ('name = "tiny"', 'name = "tiny"\nbogus = 1', r"unknown key 'bogus'"),
        (CASE_BLOCK, CASE_BLOCK + "\nwings = 2", r"unknown key 'case\.wings'"),
        ("[20, 50]", "[20, 500]", r"key 'grid\.car_speed_kmh\[1\]' must be in \(0, 130\]"),
        ('["right", "left"]', '["right", "up"]', r"key 'grid\.ped_side\[1\]' must be one of"),
        ("t_end_s = 7.0", 't_end_s = "soon"', r"key 't_end_s' must be a number"),
        ('["WM", "ME"]', '["WM", 3]', r"key 'route\[1\]' must be a string"),
        ('["WM", "ME"]', "[]", r"key 'route' must be a non-empty list"),
        (
            "t_end_s = 7.0",
            "t_end_s = 7.0\nconflict_xy = [1.0]",
            r"key 'conflict_xy' must be a list of 2",
        ),
        (
            "t_end_s = 7.0",
            "t_end_s = 7.0\noccluders = [[0, 1, 2]]",
            r"key 'occluders\[0\]' must be",
        ),
        ("t_end_s = 7.0", 't_end_s = 7.0\nperception = "onboard"', r"needs key 'occluders'"),
        ("t_end_s = 7.0", 't_end_s = 7.0\nsource = "x.toml"', r"unknown key 'source'"),
        ('["iwb", "none"]', '["iwb", "magic"]', r"unknown controller 'magic'"),
        ("[grid]", "[grid]\nspeed = [1]", r"unknown key 'grid\.speed'"),
        ("ped_speed_mps = 1.5", "ped_speed_mps = -1.0", r"'case\.ped_speed_mps' must be in"),
        ('net = "straight"\n', "", r"missing key 'net'"),
    ],
)
def test_scenario_errors_name_key_and_file(
    tmp_path: Path, old: str, new: str, pattern: str
) -> None:
    assert old in TINY
    path = write(tmp_path / "tiny.toml", TINY.replace(old, new))
    with pytest.raises(ConfigError, match=pattern) as err:
        load_scenario(path)
    assert "\n" not in str(err.value)
    assert str(path) in str(err.value)


def test_scenario_missing_net_malformed_toml_and_short_route(tmp_path: Path) -> None:
    sc = load_scenario(write(tmp_path / "a.toml", TINY.replace('"straight"', '"nowhere"')))
    with pytest.raises(ConfigError, match=r"net '.*nowhere\.net\.xml' not found"):
        build_case(sc, sc.cases()[0])
    with pytest.raises(ConfigError, match="malformed TOML"):
        load_scenario(write(tmp_path / "b.toml", "name = [unclosed"))
    with pytest.raises(ConfigError, match="file not found"):
        load_scenario(tmp_path / "missing.toml")
    short = load_scenario(write(tmp_path / "c.toml", TINY.replace("260.0", "20.0")))
    with pytest.raises(ConfigError, match="before its route begins"):
        build_case(short, short.cases()[1])


def test_case_geometry_is_a_collision_course(tmp_path: Path) -> None:
    """Without a system every case collides, at about ttc_s, at the cruise speed."""
    sc = load_scenario(write(tmp_path / "tiny.toml", TINY))
    for case in sc.cases():
        row = outcome_row(run_case(sc, case, "none", seed=1))
        assert row["collision"] == 1
        assert row["impact_speed_kmh"] == pytest.approx(case.car_speed_kmh)
        assert abs(row["t_contact_s"] - case.ttc_s) < 0.3


# ----------------------------------------------------------------------------- batch runner


def test_small_grid_end_to_end_and_deterministic(tmp_path: Path) -> None:
    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))
    a = run_batch(specs, tmp_path / "a.csv", workers=2, progress=False)
    run_batch(specs, tmp_path / "b.csv", workers=1, progress=False)
    assert (a.total, a.done, a.failed) == (8, 8, 0)
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    df = pd.read_csv(tmp_path / "a.csv")
    assert tuple(df.columns) == COLUMNS
    assert list(df["run_id"]) == [s.run_id for s in specs]
    assert (df["status"] == "ok").all()
    iwb, none = df[df.controller == "iwb"], df[df.controller == "none"]
    assert iwb["collision"].sum() == 0 and iwb["braked"].all()
    assert none["collision"].all() and (none["impact_speed_kmh"] > 0).all()
    assert (iwb["min_distance_m"] > 0).all()
    # Re-running skips everything and leaves the table byte-identical.
    again = run_batch(specs, tmp_path / "a.csv", workers=2, progress=False)
    assert (again.skipped, again.done) == (8, 0)
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()


def test_failed_run_is_recorded_and_batch_goes_on(tmp_path: Path) -> None:
    # At 50 km/h the ego would have to start before the route begins: that case fails.
    text = TINY.replace("260.0", "40.0")
    path = write(tmp_path / "tiny.toml", text)
    specs = specs_for(load_scenario(path))
    rep = run_batch(specs, tmp_path / "t.csv", workers=2, progress=False)
    df = pd.read_csv(tmp_path / "t.csv")
    bad = df[df.status == "error"]
    assert rep.failed == len(bad) == 4  # the two 50 km/h cases x two controllers
    assert (bad["car_speed_kmh"] == 50).all()
    assert bad["error"].str.contains("before its route begins").all()
    assert (df[df.status == "ok"]["car_speed_kmh"] == 20).all()
    # The CLI's exit code says some failed.
    proc = cli("batch", str(path), "--out", str(tmp_path / "u.csv"), "--quiet")
    assert proc.returncode == 1, proc.stderr
    assert "4 failed" in proc.stdout


def _segfault_on_left(spec: RunSpec) -> dict[str, Any]:
    """A runner that kills its worker (as libsumo does on some inputs) for one case."""
    if "ped_side=left" in spec.run_id and "car_speed_kmh=20" in spec.run_id:
        os.kill(os.getpid(), signal.SIGSEGV)
    return execute(spec)


def test_worker_crash_is_isolated_and_recorded(tmp_path: Path) -> None:
    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))
    rep = run_batch(specs, tmp_path / "t.csv", workers=2, progress=False, runner=_segfault_on_left)
    df = pd.read_csv(tmp_path / "t.csv")
    crashed = df[df.status == "error"]
    assert rep.failed == 2 and len(crashed) == 2
    assert crashed["error"].str.contains("worker crashed").all()
    assert crashed["run_id"].str.contains("car_speed_kmh=20,ped_side=left").all()
    assert (df[df.status == "ok"].shape[0]) == 6


def test_resume_after_sigkill_loses_nothing_finished(tmp_path: Path) -> None:
    text = TINY.replace("car_speed_kmh = [20, 50]", "car_speed_kmh = [10, 20, 30, 40, 50, 60]")
    path = write(tmp_path / "tiny.toml", text)
    table = tmp_path / "t.csv"
    journal = journal_path(table)
    cmd = [
        sys.executable,
        "-m",
        "iwb.cli",
        "batch",
        str(path),
        "--out",
        str(table),
        "--workers",
        "1",
        "--quiet",
    ]
    proc = subprocess.Popen(
        cmd, cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if len(read_journal(journal)) >= 3:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the CLI and its worker, mid-batch
    proc.wait()
    before = journal.read_text()
    finished = [r["run_id"] for r in read_journal(journal) if r["status"] == "ok"]
    assert 3 <= len(finished) < 24
    specs = specs_for(load_scenario(path))
    rep = run_batch(specs, table, workers=2, progress=False)
    assert rep.skipped == len(finished) and rep.done == 24 - len(finished)
    assert journal.read_text().startswith(before.rstrip("\n"))  # never rewritten
    df = pd.read_csv(table)
    assert list(df["run_id"]) == [s.run_id for s in specs]
    assert (df["status"] == "ok").all()
    # Same bytes as an uninterrupted batch.
    run_batch(specs, tmp_path / "fresh.csv", workers=2, progress=False)
    assert table.read_bytes() == (tmp_path / "fresh.csv").read_bytes()


def test_dask_local_cluster_gives_the_same_table(tmp_path: Path) -> None:
    from dask.distributed import LocalCluster

    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))[:4]
    run_batch(specs, tmp_path / "local.csv", workers=2, progress=False)
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        rep = run_batch(
            specs, tmp_path / "dask.csv", scheduler=cluster.scheduler_address, progress=False
        )
    assert rep.failed == 0 and rep.done == 4
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "local.csv").read_bytes()


# ----------------------------------------------------------------------------- experiments


def test_validation_pipeline_on_small_grids(tmp_path: Path) -> None:
    """The three validation scenarios, cut down, through tables, comparison, plots, summary."""
    sc_dir = tmp_path / "scenarios"
    sc_dir.mkdir()
    cuts = {
        "scenario1": ("car_speed_kmh = [10, 20, 30, 40, 50, 60]", "car_speed_kmh = [30]"),
        "sudden_changes": ("car_speed_kmh = [20, 40, 60]", "car_speed_kmh = [40]"),
        "scenario2": ("radius_m = [5.0, 10.0, 15.0, 20.0]", "radius_m = [10.0]"),
    }
    for name, (old, new) in cuts.items():
        text = (SCENARIOS_DIR / f"{name}.toml").read_text()
        assert old in text
        text = text.replace(old, new)
        text = text.replace(
            "ped_speed_mps = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]", "ped_speed_mps = [1.0]"
        )
        text = text.replace("change_angle_deg = [0.0, 60.0, 120.0]", "change_angle_deg = [60.0]")
        text = text.replace("car_speed_kmh = [10, 15, 20, 25, 30, 35, 40]", "car_speed_kmh = [20]")
        write(sc_dir / f"{name}.toml", text)
    out = tmp_path / "results"
    reports = run_validation(out, workers=2, progress=False, scenarios_dir=sc_dir)
    assert all(r.failed == 0 for r in reports.values())
    for f in (
        "scenario1_min_distance.csv",
        "scenario1_min_distance.png",
        "scenario2_min_distance.csv",
        "scenario2_min_distance.png",
        "sudden_changes.csv",
        "sudden_changes_comparison.csv",
        "sudden_changes.png",
        "SUMMARY.md",
        "scenario1_min_distance.manifest.json",
    ):
        assert (out / f).exists(), f
    cmp_ = pd.read_csv(out / "sudden_changes_comparison.csv")
    assert len(cmp_) == 2 * 2 * 3  # ped speeds x change times x new speeds
    assert set(cmp_.columns) >= {"collision_none", "collision_iwb", "unavoidable"}
    # IWB never collides where the unassisted driver does not, and never hits harder.
    assert (cmp_["collision_iwb"] <= cmp_["collision_none"]).all()
    assert (cmp_["mitigation_kmh"] >= 0).all()
    summary = (out / "SUMMARY.md").read_text()
    assert "Scenario 1" in summary and "collisions" in summary
    s1 = pd.read_csv(out / "scenario1_min_distance.csv")
    assert s1[s1.controller == "iwb"]["collision"].sum() == 0


def test_calibration_reproduces_the_shipped_profile(tmp_path: Path) -> None:
    text = calibration.run_calibration(tmp_path)
    straight = pd.read_csv(tmp_path / "braking_straight.csv")
    # The brake model reproduces thesis Table 3.1 within about 5 % (10 km/h is the worst).
    assert (straight["rel_diff_distance"].abs() < 0.06).all()
    assert (straight["rel_diff_distance"].abs()[straight.speed_kmh >= 20] < 0.02).all()
    curves = pd.read_csv(tmp_path / "braking_curve.csv")
    assert (curves["gamma_c"] >= 1.0 - 1e-6).all()
    fos = pd.read_csv(tmp_path / "factor_of_safety.csv")
    assert fos["ratio_acc_areq"].max() < 1.1
    assert "gamma_s = 1.1" in text
    # make calibrate is deterministic and the shipped sumo_ego profile is its output.
    shipped = ROOT / "iwb" / "profiles" / "sumo_ego.toml"
    assert (tmp_path / "sumo_ego.toml").read_text() == shipped.read_text()
    assert load_profile("sumo_ego").braking.gamma_s == 1.1
    slopes = pd.read_csv(tmp_path / "curve_slopes.csv")
    assert len(slopes) == 4 and slopes["slope_per_rad"].is_monotonic_increasing


def test_cli_bad_input_is_one_line_and_exit_2(tmp_path: Path) -> None:
    bad = write(tmp_path / "bad.toml", TINY.replace('"straight"', "42"))
    for argv in (["batch", str(tmp_path / "missing.toml")], ["batch", str(bad)]):
        proc = cli(*argv)
        assert proc.returncode == 2
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("iwb: error:"), proc.stderr


def test_unreachable_dask_scheduler_is_a_clear_error(tmp_path: Path) -> None:
    path = write(tmp_path / "tiny.toml", TINY)
    proc = cli(
        "batch",
        str(path),
        "--out",
        str(tmp_path / "t.csv"),
        "--scheduler",
        "tcp://127.0.0.1:9",
        "--quiet",
        timeout_s=120,
    )
    assert proc.returncode == 2
    assert (
        proc.stderr.strip()
        .splitlines()[-1]
        .startswith("iwb: error: cannot reach the Dask scheduler at tcp://127.0.0.1:9")
    ), proc.stderr[-500:]


def test_cli_run_one_case_writes_its_per_step_log(tmp_path: Path) -> None:
    proc = cli("run", "scenario1", "--case", "40", "--log", str(tmp_path / "log"))
    assert proc.returncode == 0, proc.stderr
    assert "car_speed_kmh=30,ped_speed_mps=2.5,ped_side=right | iwb" in proc.stdout
    steps = pd.read_csv(tmp_path / "log" / "steps.csv")
    peds = pd.read_csv(tmp_path / "log" / "pedestrians.csv")
    assert steps["braking"].any() and not steps["contact"].any()
    assert (steps["decel_mps2"] - steps["decel_cmd_mps2"]).abs().max() < 1e-9
    assert set(peds["ped_id"]) == {"ped"} and len(peds) == len(steps)
