"""The batch runner never gives a silently wrong table: runs keyed by their inputs, one batch per
table, unreadable journals, full or unwritable output, Ctrl-C, huge grids, Dask workers that
resolve nothing themselves or vanish; manifests that describe the rows and do not change when
nothing changed."""

from __future__ import annotations

import errno
import fcntl
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from helpers import cli
from tiny_scenario import TINY_ONE_SIDE as TINY
from tiny_scenario import write

from iwb import batch
from iwb.batch import BatchError, journal_path, read_journal, run_batch, specs_for
from iwb.experiments.validation import write_manifest
from iwb.scenario import load_scenario
from iwb.sumo import nets

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def test_finished_runs_are_reused_only_when_their_inputs_match(tmp_path: Path) -> None:
    """Editing t_end_s, the profile or the net file redoes the runs; the table then holds the
    new rows only, and the manifest's row hash follows the table."""
    path = write(tmp_path / "tiny.toml", TINY)
    table = tmp_path / "t.csv"
    first = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert (first.done, first.skipped, first.rows) == (4, 0, 4)
    same = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert (same.done, same.skipped) == (0, 4) and same.rows_sha256 == first.rows_sha256
    # 1. A scenario-level setting: a t_end_s that ends the runs before the conflict.
    write(path, TINY.replace("t_end_s = 7.0", "t_end_s = 6.0"))
    edited = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert (edited.done, edited.skipped, edited.rows) == (4, 0, 4)
    assert edited.rows_sha256 != first.rows_sha256
    # 2. The profile's contents (same name of file, another value).
    profile = (ROOT / "iwb" / "profiles" / "sumo_ego.toml").read_text()
    prof_path = write(tmp_path / "ego.toml", profile)
    text = TINY.replace('profile = "sumo_ego"', f'profile = "{prof_path}"')
    write(path, text)
    run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    write(prof_path, profile.replace("m_curve_m = 0.2", "m_curve_m = 0.25"))
    again = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert again.done == 4
    # 3. The net file's bytes.
    net = tmp_path / "straight.net.xml"
    net.write_bytes(nets.net_path("straight").read_bytes())
    write(path, text.replace('net = "straight"', f'net = "{net}"'))
    run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    net.write_bytes(net.read_bytes().replace(b'speed="36.11112"', b'speed="36.11111"', 1))
    rerun = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert (rerun.done, rerun.rows) == (4, 4)
    df = pd.read_csv(table)
    assert len(df) == 4 and df["run_id"].is_unique
    manifest = json.loads(write_manifest(table, path, rerun).read_text())
    assert manifest["rows"] == 4 and manifest["rows_sha256"] == rerun.rows_sha256
    assert manifest["model_sha256"] == batch.model_version()
    assert "code_version" not in manifest


def test_manifest_is_the_same_bytes_when_nothing_changed(tmp_path: Path) -> None:
    """No git describe (it changes with every commit and marks later manifests -dirty)."""
    path = write(tmp_path / "tiny.toml", TINY)
    table = tmp_path / "t.csv"
    rep = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    a = write_manifest(table, path, rep).read_bytes()
    (tmp_path / "dirt.txt").write_text("uncommitted change")
    rep2 = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert write_manifest(table, path, rep2).read_bytes() == a


def test_a_second_batch_on_the_same_table_is_refused(tmp_path: Path) -> None:
    table = tmp_path / "t.csv"
    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))
    with (tmp_path / "t.journal.lock").open("a") as held:
        fcntl.flock(held.fileno(), fcntl.LOCK_EX)
        with pytest.raises(BatchError, match=r"another batch is writing .*t\.csv's journal"):
            run_batch(specs, table, workers=1, progress=False)
    assert not journal_path(table).exists()  # nothing was run or written


def test_table_temp_files_are_unique(tmp_path: Path) -> None:
    """A stale or foreign ``<table>.tmp`` (here a directory) does not break the batch."""
    (tmp_path / "t.csv.tmp").mkdir()
    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))[:2]
    rep = run_batch(specs, tmp_path / "t.csv", workers=1, progress=False)
    assert rep.rows == 2 and not list(tmp_path.glob(".t.csv.*.tmp"))


def test_unreadable_journal_lines_are_skipped_and_counted(tmp_path: Path) -> None:
    table = tmp_path / "t.csv"
    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))[:2]
    journal_path(table).write_bytes(b'\xff\xfe not utf-8\n[1, 2]\n42\n{"no": "run id"}\n')
    rep = run_batch(specs, table, workers=1, progress=False)
    assert rep.bad_journal_lines == 4 and rep.rows == 2
    assert len(read_journal(journal_path(table))) == 2


def test_unwritable_and_full_output_are_one_line_errors(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    specs = specs_for(load_scenario(write(tmp_path / "tiny.toml", TINY)))[:1]
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    with pytest.raises(
        BatchError, match=r"^cannot write to .*a_file/t\.csv: .*a_file is not a directory$"
    ):
        run_batch(specs, blocker / "t.csv", workers=1, progress=False)

    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(batch.os, "fsync", full)
    with pytest.raises(BatchError, match=r"cannot write .*journal\.jsonl: No space left"):
        run_batch(specs, tmp_path / "t.csv", workers=1, progress=False)


def test_cli_reports_bad_journal_lines_and_refuses_huge_grids(tmp_path: Path) -> None:
    path = write(tmp_path / "tiny.toml", TINY.replace("[20, 50]", "[20]"))
    table = tmp_path / "t.csv"
    journal_path(table).write_bytes(b"\xff\n")
    proc = cli("batch", str(path), "--out", str(table), "--quiet", "--workers", "1")
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip().splitlines() == [
        f"iwb: warning: 1 unreadable line(s) in {journal_path(table)} ignored (their runs were "
        "redone)"
    ]
    assert "2 runs, roughly" in proc.stdout
    # 100 x 100 x 100 cases x 2 controllers: refused in one line, before anything is built.
    grid = ", ".join(str(x) for x in range(10, 110))
    speeds = ", ".join(f"{0.5 + i * 0.01:.2f}" for i in range(100))
    ttcs = ", ".join(f"{2.0 + i * 0.02:.2f}" for i in range(100))
    huge = TINY.replace("car_speed_kmh = [20, 50]", f"car_speed_kmh = [{grid}]")
    huge += f"ped_speed_mps = [{speeds}]\nttc_s = [{ttcs}]\n"
    big = write(tmp_path / "huge.toml", huge.replace("t_end_s = 7.0", "t_end_s = 12.0"))
    t0 = time.perf_counter()
    proc = cli("batch", str(big), "--out", str(tmp_path / "h.csv"), "--quiet")
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        "iwb: error: 2,000,000 runs, roughly 27.8 h on 2 worker(s): more than 20,000 runs; "
        "add --force to start it"
    )
    assert time.perf_counter() - t0 < 60
    assert not (tmp_path / "h.journal.jsonl").exists()


def test_runs_are_generated_lazily(tmp_path: Path) -> None:
    """The first runs of a 10^6-case grid are there at once, without building the rest."""
    import tracemalloc

    grid = ", ".join(str(x) for x in range(10, 110))
    speeds = ", ".join(f"{0.5 + i * 0.01:.2f}" for i in range(100))
    ttcs = ", ".join(f"{2.0 + i * 0.02:.2f}" for i in range(100))
    huge = TINY.replace("car_speed_kmh = [20, 50]", f"car_speed_kmh = [{grid}]")
    huge += f"ped_speed_mps = [{speeds}]\nttc_s = [{ttcs}]\n"
    sc = load_scenario(
        write(tmp_path / "huge.toml", huge.replace("t_end_s = 7.0", "t_end_s = 12.0"))
    )
    assert batch.count_runs(sc) == 2_000_000
    tracemalloc.start()
    t0 = time.perf_counter()
    specs = batch.iter_specs(sc)
    first = [next(specs) for _ in range(100)]
    elapsed = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert len({s.run_id for s in first}) == 100
    assert peak < 20 * 2**20, f"{peak / 2**20:.0f} MiB for 100 runs"
    assert elapsed < 10


def _batch_proc(path: Path, table: Path) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "iwb.cli", "batch", str(path), "--out", str(table), "--quiet"],
        cwd=ROOT,
        start_new_session=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_ctrl_c_stops_in_one_line_and_resumes(tmp_path: Path) -> None:
    text = TINY.replace("car_speed_kmh = [20, 50]", "car_speed_kmh = [10, 20, 30, 40, 50, 60]")
    path = write(tmp_path / "tiny.toml", text.replace("t_end_s = 7.0", "t_end_s = 9.0"))
    table = tmp_path / "t.csv"
    proc = _batch_proc(path, table)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(read_journal(journal_path(table))) < 2:
        time.sleep(0.05)
    status = Path(f"/proc/{proc.pid}/status")
    masks = [ln for ln in status.read_text().splitlines() if ln.startswith("Sig")]
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole foreground group
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, masks
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("iwb: interrupted: "), err
    assert "Traceback" not in err
    kept = {r["run_id"] for r in read_journal(journal_path(table)) if r["status"] == "ok"}
    rep = run_batch(specs_for(load_scenario(path)), table, workers=2, progress=False)
    assert rep.skipped == len(kept) >= 2 and rep.rows == 12


def test_dask_workers_need_no_client_paths_and_lost_workers_end_the_batch(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from dask.distributed import LocalCluster

    (tmp_path / "sc").mkdir()
    net = tmp_path / "sc" / "road.net.xml"
    net.write_bytes(nets.net_path("straight").read_bytes())
    write(tmp_path / "sc" / "tiny.toml", TINY.replace('"straight"', '"road.net.xml"'))
    with LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        monkeypatch.chdir(tmp_path)  # the workers' working directory stays where it was
        specs = specs_for(load_scenario("sc/tiny.toml"))
        rep = run_batch(
            specs, tmp_path / "d.csv", scheduler=cluster.scheduler_address, progress=False
        )
        assert rep.failed == 0 and rep.rows == 4
        # Lose every worker mid-batch: a clear error after the timeout, not a hang.
        more = TINY.replace("[20, 50]", "[10, 20, 30, 40, 50, 60]").replace(
            '"straight"', '"road.net.xml"'
        )
        write(tmp_path / "sc" / "more.toml", more.replace('"tiny"', '"more"'))
        journal = journal_path(tmp_path / "m.csv")

        def kill_workers() -> None:
            deadline = time.monotonic() + 120
            while time.monotonic() < deadline and not read_journal(journal):
                time.sleep(0.05)
            cluster.scale(0)

        killer = threading.Thread(target=kill_workers)
        killer.start()
        t0 = time.perf_counter()
        with pytest.raises(BatchError, match=r"no Dask worker for 3 s .*runs not done"):
            run_batch(
                specs_for(load_scenario("sc/more.toml")),
                tmp_path / "m.csv",
                scheduler=cluster.scheduler_address,
                progress=False,
                worker_timeout_s=3.0,
            )
        killer.join()
        assert time.perf_counter() - t0 < 90
        assert read_journal(journal)  # what finished is kept


def test_net_hash_ignores_the_netconvert_header(tmp_path: Path) -> None:
    """Nets built on another machine differ only in netconvert's header comment (date, paths):
    same run keys, so a fresh clone's manifests match the committed ones."""
    src = nets.net_path("straight").read_bytes()
    a, b, c = tmp_path / "a.net.xml", tmp_path / "b.net.xml", tmp_path / "c.net.xml"
    a.write_bytes(src)
    b.write_bytes(src.replace(b"generated on ", b"generated elsewhere on ", 1))
    c.write_bytes(src.replace(b'speed="36.11112"', b'speed="36.11111"', 1))
    assert a.read_bytes() != b.read_bytes()
    assert batch.file_sha256(a) == batch.file_sha256(b) != batch.file_sha256(c)
