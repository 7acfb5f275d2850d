"""The batch runner's output and set-up: output paths checked before the first run, one lock
per journal, tables with the umask's mode, run keys hashed once per batch, the size refusal
without building the cases, progress from the start, one-line Dask errors, and the table of
what finished when every Dask worker is gone. Runs use a runner without SUMO (these tests are
about the runner's bookkeeping; the SUMO runs are in test_batch_robust and test_experiments)."""

from __future__ import annotations

import os
import re
import threading
import time
from collections import Counter
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

import pandas as pd
import pytest
from helpers import cli as run_cli
from tiny_scenario import TINY, write

from iwb import batch, cli
from iwb.batch import BatchError, RunSpec, journal_path, read_journal, run_batch, specs_for
from iwb.scenario import Case, Scenario, load_scenario

ROOT = Path(__file__).resolve().parents[1]


def _fake(spec: RunSpec) -> dict[str, Any]:
    """A finished run without SUMO (picklable: runs in the pool's workers)."""
    return {**batch.crashed_row(spec, ""), "status": "ok", "min_distance_m": 1.0}


def _slow_fake(spec: RunSpec) -> dict[str, Any]:
    time.sleep(0.1)
    return _fake(spec)


@pytest.fixture
def serial(monkeypatch: pytest.MonkeyPatch) -> None:
    """Runs in this process, one after the other (no pool to start; a key hashed by a
    "worker" is counted too)."""

    def in_process(
        todo: Iterable[RunSpec], workers: int, runner: Callable[[RunSpec], dict[str, Any]]
    ) -> Iterator[dict[str, Any]]:
        for spec in todo:
            yield runner(spec)

    monkeypatch.setattr(batch, "_pool", in_process)


def _tiny(tmp_path: Path, text: str = TINY) -> Scenario:
    return load_scenario(write(tmp_path / "tiny.toml", text))


# ----------------------------------------------------------------------------- output paths


@pytest.mark.usefixtures("serial")
def test_an_existing_directory_as_table_is_refused_before_any_run(tmp_path: Path) -> None:
    (tmp_path / "adir").mkdir()
    with pytest.raises(BatchError) as err:
        run_batch(specs_for(_tiny(tmp_path)), tmp_path / "adir", runner=_fake, progress=False)
    assert str(err.value) == (
        f"cannot write {tmp_path / 'adir'}: it is a directory (give a file path, e.g. "
        f"{tmp_path / 'adir' / 'NAME.csv'})"
    )
    assert not journal_path(tmp_path / "adir").exists()  # no run, nothing written
    assert sorted(p.name for p in tmp_path.iterdir()) == ["adir", "tiny.toml"]


def test_out_under_a_regular_file_is_not_a_directory_for_every_command(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Every command taking --out (and run's --log) refuses in one line before any work."""
    scenario = str(write(tmp_path / "tiny.toml", TINY))
    afile = tmp_path / "afile"
    afile.write_text("")
    under = str(afile / "x")
    for args in (
        ["demo", "--out", under],
        ["batch", scenario, "--out", under, "--quiet"],
        ["experiment", "--out", under, "--quiet"],
        ["ncap", "--out", under, "--quiet"],
        ["calibrate", "--out", under],
        ["run", scenario, "--log", under],
    ):
        assert cli.main(args) == 2, args
        err = capsys.readouterr().err
        assert err == f"iwb: error: cannot write to {under}: {afile} is not a directory\n", args
    assert cli.main(["experiment", "--out", str(afile), "--quiet"]) == 2
    assert (
        capsys.readouterr().err == f"iwb: error: cannot write to {afile}: it is not a directory\n"
    )
    assert afile.read_text() == "" and sorted(p.name for p in tmp_path.iterdir()) == [
        "afile",
        "tiny.toml",
    ]


@pytest.mark.usefixtures("serial")
def test_tables_sharing_a_journal_share_the_lock(tmp_path: Path) -> None:
    """t.csv and t.tsv both journal to t.journal.jsonl: one batch at a time."""
    specs = specs_for(_tiny(tmp_path))
    with (
        batch._lock(tmp_path / "t.csv"),
        pytest.raises(BatchError, match=r"another batch is writing .*t\.tsv's journal .*"),
    ):
        run_batch(specs, tmp_path / "t.tsv", runner=_fake, workers=1, progress=False)
    assert not (tmp_path / "t.tsv").exists() and not journal_path(tmp_path / "t.csv").exists()


@pytest.mark.usefixtures("serial")
def test_the_table_mode_follows_the_umask(tmp_path: Path) -> None:
    specs = specs_for(_tiny(tmp_path))
    table = tmp_path / "t.csv"
    for umask in (0o022, 0o002):
        old = os.umask(umask)
        try:
            rep = run_batch(specs, table, runner=_fake, workers=1, progress=False)
        finally:
            os.umask(old)
        assert rep.rows == 8
        assert table.stat().st_mode & 0o777 == 0o666 & ~umask
    assert journal_path(table).stat().st_mode & 0o777 == 0o644  # made under umask 022


# ----------------------------------------------------------------------------- set-up


@pytest.mark.usefixtures("serial")
def test_each_run_key_is_hashed_once_per_batch(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Runs generated anew for each pass (the CLI's way) are hashed once per batch: the
    journal look-up, the runs and the table share the keys."""
    sc = _tiny(tmp_path)
    listed = specs_for(sc)
    run_batch(listed[:3], tmp_path / "t.csv", runner=_fake, workers=1, progress=False)
    hashed: Counter[tuple[Case, str]] = Counter()
    real_key = batch.run_key

    def counting(scenario: Scenario, case: Case, controller: str, *args: Any) -> str:
        hashed[(case, controller)] += 1
        return real_key(scenario, case, controller, *args)

    monkeypatch.setattr(batch, "run_key", counting)
    rep = run_batch(
        lambda: batch.iter_specs(sc), tmp_path / "t.csv", runner=_fake, workers=1, progress=False
    )
    assert (rep.total, rep.skipped, rep.done, rep.rows) == (8, 3, 5, 8)
    assert len(hashed) == 8 and max(hashed.values()) == 1, hashed
    hashed.clear()
    again = run_batch(
        batch.ScenarioRuns(sc), tmp_path / "u.csv", runner=_fake, workers=1, progress=False
    )
    assert (again.total, again.rows) == (8, 8) and max(hashed.values()) == 1, hashed
    # The same table as from the listed runs (whose keys are hashed the same way).
    monkeypatch.undo()
    listed_rep = run_batch(listed, tmp_path / "v.csv", runner=_fake, workers=1, progress=False)
    assert listed_rep.rows_sha256 == rep.rows_sha256 == again.rows_sha256
    tables = {(tmp_path / name).read_bytes() for name in ("t.csv", "u.csv", "v.csv")}
    assert len(tables) == 1


def _limited(tmp_path: Path, grid: str, top: str = "") -> Path:
    """TINY on the curve nets with a lateral-acceleration limit and this [grid]."""
    text = TINY.replace('net = "straight"', 'net = "curve_r{radius_m}"').replace(
        "t_end_s = 7.0", f"t_end_s = 12.0\nmax_lateral_accel_mps2 = 6.0\n{top}"
    )
    return write(tmp_path / "lim.toml", text[: text.index("[grid]")] + "[grid]\n" + grid)


def test_the_size_refusal_with_a_lateral_limit_builds_no_case(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """count_runs counts the allowed speed x radius combinations, not the cases: the same
    count as building them, and a 10^5-case grid is refused without building one."""
    speeds, radii, ttcs = (
        "car_speed_kmh = [20, 30, 40]\n",
        "radius_m = [20, 10, 5]\n",
        "ttc_s = [2, 3, 4]\n",
    )
    sides = 'ped_side = ["right", "left", "right"]\n'
    for grid, top in (
        (speeds + radii + ttcs, ""),
        (speeds + radii + ttcs, 'grid_zip = ["car_speed_kmh", "ttc_s"]'),
        (ttcs + speeds + radii, 'grid_zip = ["radius_m", "car_speed_kmh"]'),
        (speeds + ttcs + sides, 'grid_zip = ["ttc_s", "ped_side"]'),
    ):
        text = _limited(tmp_path, grid, top).read_text()
        if "radius_m = [" not in grid:
            text = text.replace("[case]", "[case]\nradius_m = 20.0")
        sc = load_scenario(write(tmp_path / "lim.toml", text))
        built = sum(1 for _ in sc.iter_cases()) * len(sc.controllers)
        assert 0 < batch.count_runs(sc) == built < 27 * 2, (grid, top)
    many_speeds = [10.0 + i for i in range(100)]
    many_ttcs = [round(2.0 + i * 0.02, 2) for i in range(100)]
    big = _limited(
        tmp_path,
        f"car_speed_kmh = {many_speeds}\nradius_m = [5.0, 10.0, 15.0, 20.0]\n"
        f"ttc_s = {many_ttcs}\nped_speed_mps = [0.5, 1.0, 1.5, 2.0, 2.5]\n",
    )
    cases = Counter[str]()
    post_init = Case.__post_init__

    def counting(self: Case) -> None:
        cases["built"] += 1
        post_init(self)

    sc = load_scenario(big)
    monkeypatch.setattr(Case, "__post_init__", counting)
    n = batch.count_runs(sc)
    assert n > batch.MAX_RUNS and cases["built"] == 0
    assert n == 2 * 100 * 5 * sum(sc._allows(v, r) for v in many_speeds for r in (5, 10, 15, 20))
    assert cli.main(["batch", str(big), "--out", str(tmp_path / "big.csv"), "--quiet"]) == 2
    assert cases["built"] < 1000  # loading checks each grid value; no case of the product
    err = capsys.readouterr().err
    assert err.startswith(f"iwb: error: {n:,} runs, roughly ") and err.endswith(
        f"more than {batch.MAX_RUNS:,} runs; add --force to start it\n"
    )
    assert not journal_path(tmp_path / "big.csv").exists()


@pytest.mark.usefixtures("serial")
def test_progress_shows_before_the_set_up_hashes_a_key(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """Resuming a batch looks its runs up in the journal (hashing their keys) with a progress
    bar from the start, not silently before it."""
    sc = _tiny(tmp_path)
    table = tmp_path / "t.csv"
    run_batch(specs_for(sc)[:4], table, runner=_fake, workers=1, progress=False)
    capsys.readouterr()
    before_first_key: list[str] = []
    real_key = batch.run_key

    def noting(*args: Any) -> str:
        if not before_first_key:
            before_first_key.append(capsys.readouterr().err)
        return real_key(*args)

    monkeypatch.setattr(batch, "run_key", noting)
    rep = run_batch(lambda: batch.iter_specs(sc), table, runner=_fake, workers=1)
    assert rep.skipped == 4
    assert re.search(r"t: journal look-up: .*0.*run", before_first_key[0]), before_first_key
    # The estimate counts the client's own work per run too, whatever the workers.
    assert "roughly 0.0 h" not in batch.size_check(10**8, 10**8, force=True)


# ----------------------------------------------------------------------------- Dask


def test_an_invalid_scheduler_address_is_one_line(tmp_path: Path) -> None:
    scenario = write(tmp_path / "tiny.toml", TINY)
    proc = run_cli(
        "batch",
        str(scenario),
        "--out",
        str(tmp_path / "t.csv"),
        "--quiet",
        "--scheduler",
        "notanaddress",
    )
    assert proc.returncode == 2
    assert proc.stderr.splitlines() == [
        "iwb: error: cannot reach the Dask scheduler at notanaddress: ValueError: missing port "
        "number in address 'notanaddress'"
    ]
    assert not journal_path(tmp_path / "t.csv").exists()


def test_lost_dask_workers_give_the_real_count_and_the_table_of_what_finished(
    tmp_path: Path,
) -> None:
    from dask.distributed import LocalCluster

    sc = _tiny(tmp_path, TINY.replace("[20, 50]", "[10, 20, 30, 40, 50, 60]"))
    specs = specs_for(sc)
    table = tmp_path / "t.csv"
    with LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster:

        def kill_workers() -> None:
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline and len(read_journal(journal_path(table))) < 2:
                time.sleep(0.02)
            cluster.scale(0)

        killer = threading.Thread(target=kill_workers)
        killer.start()
        with pytest.raises(BatchError) as err:
            run_batch(
                specs,
                table,
                scheduler=cluster.scheduler_address,
                runner=_slow_fake,
                progress=False,
                worker_timeout_s=1.0,
            )
        killer.join()
    finished = len(read_journal(journal_path(table)))
    assert 2 <= finished < len(specs) == 24
    assert str(err.value) == (
        f"no Dask worker for 1 s at {cluster.scheduler_address}; {len(specs) - finished} runs "
        f"not done (finished ones are kept: run again to resume); {finished} finished rows in "
        f"{table}"
    )
    assert len(pd.read_csv(table)) == finished
