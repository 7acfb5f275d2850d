"""Batch runner: many scenario runs, one libsumo per worker process.

- Deterministic: the run list, each run's SUMO seed and the final table's row order depend only
  on the scenario, never on the number of workers or the completion order.
- Resumable: every finished run is appended (and fsync'ed) to ``<table>.journal.jsonl`` as it
  finishes; the journal is never rewritten. Re-running skips runs the journal has as finished;
  runs recorded as failed are tried again (their failure records stay in the journal). A
  SIGKILL loses at most the runs in flight.
- A run that fails (bad input, SUMO error) is recorded with a one-line error and the batch goes
  on; a run that kills its worker (libsumo segfaults on some inputs) is isolated by re-running
  the in-flight runs one by one and recorded as ``worker crashed``. The report counts failures
  so the CLI can exit non-zero.
- The table ``<table>.csv`` is regenerated from the journal at the end, sorted in run order.
- Local process pool by default; ``scheduler=ADDRESS`` runs the same tasks on a Dask cluster
  (workers must have one thread each: libsumo allows one simulation per process).
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
import json
import multiprocessing
import os
import zlib
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from iwb.cases import RESULT_COLUMNS, outcome_row, run_case
from iwb.scenario import CASE_FIELDS, Case, Scenario, load_scenario

DASK_CONNECT_TIMEOUT_S = 10


class BatchError(RuntimeError):
    """The batch cannot run at all (bad scheduler, missing Dask); one line."""


RUN_ID_SEP = "|"


def make_run_id(scenario: str, case_id: str, controller: str) -> str:
    """A run's id: ``scenario|case id|controller`` (parsed back by :func:`split_run_id`)."""
    return RUN_ID_SEP.join((scenario, case_id, controller))


def split_run_id(run_id: str) -> tuple[str, str, str]:
    """(scenario, case id, controller) of a run id (case ids may not hold the separator)."""
    scenario, case_id, controller = run_id.split(RUN_ID_SEP)
    return scenario, case_id, controller


KEY_COLUMNS = ("run_id", "scenario", "controller", *CASE_FIELDS, "seed", "status", "error")
COLUMNS = (*KEY_COLUMNS, *RESULT_COLUMNS)


@dataclass(frozen=True, slots=True)
class RunSpec:
    """One run: a case of a scenario file with one controller and its SUMO seed."""

    run_id: str
    scenario: str
    scenario_path: str
    case: tuple[tuple[str, Any], ...]
    controller: str
    seed: int


def specs_for(scenario: Scenario) -> list[RunSpec]:
    """Every run of ``scenario``: cases in grid order x controllers in file order."""
    out = []
    for case in scenario.cases():
        cid = scenario.case_id(case)
        seed = zlib.crc32(f"{scenario.seed}|{cid}".encode()) % 2_000_000_000
        for ctrl in scenario.controllers:
            out.append(
                RunSpec(
                    run_id=make_run_id(scenario.name, cid, ctrl),
                    scenario=scenario.name,
                    scenario_path=str(scenario.source),
                    case=tuple(asdict(case).items()),
                    controller=ctrl,
                    seed=seed,
                )
            )
    return out


@lru_cache(maxsize=8)
def _scenario(path: str) -> Scenario:
    return load_scenario(path)


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}"[:500]


def _base_row(spec: RunSpec) -> dict[str, Any]:
    return {
        "run_id": spec.run_id,
        "scenario": spec.scenario,
        "controller": spec.controller,
        **dict(spec.case),
        "seed": spec.seed,
    }


def execute(spec: RunSpec) -> dict[str, Any]:
    """Run one spec (in a worker process); never raises for a failing run."""
    row = _base_row(spec)
    try:
        scenario = _scenario(spec.scenario_path)
        res = run_case(scenario, Case(**dict(spec.case)), spec.controller, spec.seed)
        row.update(outcome_row(res, scenario.config.standstill_mps))
        row.update(status="ok", error="")
    except Exception as exc:  # every failure becomes a recorded row
        row.update(status="error", error=_one_line(exc))
    return row


def crashed_row(spec: RunSpec, why: str) -> dict[str, Any]:
    return {**_base_row(spec), "status": "error", "error": why}


@dataclass
class BatchReport:
    total: int
    skipped: int
    done: int
    failed: int
    table: Path
    journal: Path


def journal_path(table: Path) -> Path:
    return table.with_name(table.stem + ".journal.jsonl")


def read_journal(path: Path) -> list[dict[str, Any]]:
    """Records of a journal; a torn last line (SIGKILL mid-write) is ignored."""
    rows: list[dict[str, Any]] = []
    if not path.exists():
        return rows
    with path.open() as fh:
        for line in fh:
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return rows


class _Journal:
    def __init__(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        # A torn last line from a killed run must not glue onto the next record.
        if path.exists() and path.stat().st_size:
            with path.open("rb") as fh:
                fh.seek(-1, os.SEEK_END)
                torn = fh.read(1) != b"\n"
            if torn:
                with path.open("a") as fh:
                    fh.write("\n")
        self.fh = path.open("a")

    def write(self, row: dict[str, Any]) -> None:
        self.fh.write(json.dumps(row, sort_keys=True) + "\n")
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def close(self) -> None:
        self.fh.close()


def write_table(table: Path, specs: Sequence[RunSpec], records: Iterable[dict[str, Any]]) -> None:
    """The tidy CSV: the latest record of each run, in ``specs`` order (then any other runs
    the journal holds, by id). Written to a temporary file and renamed."""
    latest: dict[str, dict[str, Any]] = {}
    for rec in records:
        latest[rec["run_id"]] = rec
    order = [s.run_id for s in specs if s.run_id in latest]
    order += sorted(set(latest) - set(order))
    tmp = table.with_name(table.name + ".tmp")
    with tmp.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(COLUMNS)
        for rid in order:
            rec = latest[rid]
            w.writerow(["" if rec.get(c) is None else rec.get(c) for c in COLUMNS])
    os.replace(tmp, table)


def run_batch(
    specs: Sequence[RunSpec],
    table: Path,
    *,
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool = True,
    runner: Callable[[RunSpec], dict[str, Any]] = execute,
) -> BatchReport:
    """Run every spec not yet finished in ``table``'s journal; regenerate ``table``."""
    journal = journal_path(table)
    done_ok = {r["run_id"] for r in read_journal(journal) if r.get("status") == "ok"}
    todo = [s for s in specs if s.run_id not in done_ok]
    log = _Journal(journal)
    failed = 0
    bar = _progress(len(todo), progress, table.stem)
    try:
        results = _dask(todo, scheduler, runner) if scheduler else _pool(todo, workers, runner)
        for row in results:
            log.write(row)
            failed += row.get("status") != "ok"
            bar.update(1)
    finally:
        log.close()
        bar.close()
    write_table(table, specs, read_journal(journal))
    return BatchReport(len(specs), len(specs) - len(todo), len(todo), failed, table, journal)


class _NoBar:
    def update(self, n: int) -> None: ...

    def close(self) -> None: ...


def _progress(total: int, enabled: bool, label: str) -> Any:
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc=label, unit="run", dynamic_ncols=True)


def _context() -> multiprocessing.context.BaseContext:
    # forkserver: workers start from a clean process, never from a parent that may have a
    # libsumo simulation loaded (libsumo state would be copied by a plain fork).
    return multiprocessing.get_context("forkserver")


def _pool(
    todo: Sequence[RunSpec], workers: int, runner: Callable[[RunSpec], dict[str, Any]]
) -> Iterable[dict[str, Any]]:
    """Yield rows as runs finish, at most ``workers`` in flight; isolate worker crashes."""
    queue = list(todo)
    queue.reverse()
    while queue:
        crashed: list[RunSpec] = []
        with cf.ProcessPoolExecutor(max_workers=max(1, workers), mp_context=_context()) as ex:
            inflight: dict[cf.Future[dict[str, Any]], RunSpec] = {}
            broken = False
            while (queue or inflight) and not broken:
                while queue and len(inflight) < max(1, workers):
                    try:
                        fut = ex.submit(runner, queue[-1])
                    except BrokenProcessPool:
                        broken = True
                        break
                    inflight[fut] = queue.pop()
                if broken:
                    crashed += list(inflight.values())
                    break
                finished, _ = cf.wait(inflight, return_when=cf.FIRST_COMPLETED)
                for fut in finished:
                    spec = inflight.pop(fut)
                    try:
                        yield fut.result()
                    except BrokenProcessPool:
                        crashed.append(spec)
                        broken = True
                if broken:
                    crashed += list(inflight.values())
                    break
        for spec in crashed:  # one at a time, to find the run that kills its worker
            yield _isolated(spec, runner)


def _isolated(spec: RunSpec, runner: Callable[[RunSpec], dict[str, Any]]) -> dict[str, Any]:
    with cf.ProcessPoolExecutor(max_workers=1, mp_context=_context()) as ex:
        try:
            return ex.submit(runner, spec).result()
        except BrokenProcessPool:
            return crashed_row(spec, "worker crashed (SUMO killed the process)")


def _dask(
    todo: Sequence[RunSpec], address: str, runner: Callable[[RunSpec], dict[str, Any]]
) -> Iterable[dict[str, Any]]:
    try:
        from dask.distributed import Client, as_completed
    except ImportError as exc:
        raise BatchError("--scheduler needs Dask: pip install 'iwb[dask]'") from exc
    try:
        client = Client(address, timeout=DASK_CONNECT_TIMEOUT_S)  # type: ignore[no-untyped-call]
    except (OSError, TimeoutError) as exc:
        raise BatchError(f"cannot reach the Dask scheduler at {address}: {exc}") from exc
    with client:
        threads = client.nthreads()  # type: ignore[no-untyped-call]
        if any(n != 1 for n in threads.values()):
            raise BatchError(
                "every Dask worker must run one thread (libsumo: one simulation per process); "
                "start workers with --nthreads 1"
            )
        futures = {
            client.submit(runner, spec, key=f"iwb-run-{i}-{spec.seed}", pure=False): spec
            for i, spec in enumerate(todo)
        }
        for fut in as_completed(futures):  # type: ignore[no-untyped-call]
            spec = futures[fut]
            try:
                yield fut.result()
            except Exception as exc:  # KilledWorker and friends
                yield crashed_row(spec, f"dask: {_one_line(exc)}")
