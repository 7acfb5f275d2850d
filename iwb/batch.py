"""Batch runner: many scenario runs, one libsumo per worker process.

- Deterministic: the run list, each run's SUMO seed and the final table's row order depend only
  on the scenario, never on the number of workers or the completion order.
- Keyed by inputs: every run carries a key, the hash of everything that determines it (the
  resolved case, the controller and seed, the scenario-level settings, the vehicle profile, the
  net file's bytes, the model's source code and the SUMO version). A finished run is reused
  only when its key matches; edit a scenario, a profile, a net or the model and the affected
  runs are redone.
- Resumable: every finished run is appended (and fsync'ed) to ``<table>.journal.jsonl`` as it
  finishes; the journal is never rewritten. Re-running skips runs the journal has as finished
  with the same key; failed runs are tried again (their records stay in the journal). A
  SIGKILL loses at most the runs in flight; Ctrl-C stops cleanly with the same guarantee.
- A run that fails (bad input, SUMO error) is recorded with a one-line error and the batch goes
  on; a run that kills its worker (libsumo segfaults on some inputs) is isolated by re-running
  the in-flight runs one by one and recorded as ``worker crashed``. The report counts failures
  so the CLI can exit non-zero.
- The table ``<table>.csv`` is regenerated from the journal at the end: exactly the runs of the
  current specs, in run order (runs of an older version of the scenario stay in the journal).
- One batch per table at a time (a lock file); runs are generated lazily, so a huge grid costs
  no memory before it runs (the CLI refuses more than :data:`MAX_RUNS` without ``--force``).
- Local process pool by default; ``scheduler=ADDRESS`` runs the same tasks on a Dask cluster
  (workers must have one thread each: libsumo allows one simulation per process). Runs carry
  their resolved scenario, so workers need no path that only the client can resolve; a batch
  whose workers are all gone fails after ``worker_timeout_s``.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import csv
import dataclasses
import fcntl
import hashlib
import json
import math
import multiprocessing
import os
import re
import signal
import tempfile
import time
import uuid
import zlib
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass
from functools import lru_cache
from importlib import resources
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any, TypeVar

from iwb.cases import RESULT_COLUMNS, outcome_row, run_case
from iwb.scenario import CASE_FIELDS, Case, Scenario

T = TypeVar("T")
DASK_CONNECT_TIMEOUT_S = 10
DASK_WORKER_TIMEOUT_S = 60.0
"""How long [s] a Dask batch waits without any worker before it gives up."""
MAX_RUNS = 20_000
"""Largest batch the CLI starts without ``--force``."""
SECONDS_PER_RUN = 0.1
"""Rough wall time [s] of one run on one worker (scenario 1: 0.076 s measured in make bench),
for the estimate printed before a batch."""
MODEL_PACKAGES = ("core", "sumo")
MODEL_MODULES = ("cases.py", "scenario.py")
"""The source files whose bytes make the model's version in every run key."""


class BatchError(RuntimeError):
    """The batch cannot run at all (bad scheduler, missing Dask, locked or unwritable output,
    interrupted); one line."""


class InterruptedBatchError(BatchError):
    """Ctrl-C: the batch stopped; what finished is in the journal."""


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
    """One run: a case of a (resolved) scenario with one controller, its SUMO seed and its
    input key."""

    run_id: str
    scenario: Scenario
    case: Case
    controller: str
    seed: int
    key: str


# ----------------------------------------------------------------------------- run keys


@lru_cache(maxsize=1)
def model_version() -> str:
    """sha256 of the model's source files (:data:`MODEL_PACKAGES`, :data:`MODEL_MODULES`)."""
    root = resources.files("iwb")
    h = hashlib.sha256()
    files: list[tuple[str, bytes]] = []
    for pkg in MODEL_PACKAGES:
        for f in root.joinpath(pkg).iterdir():
            if f.name.endswith(".py"):
                files.append((f"{pkg}/{f.name}", f.read_bytes()))
    files += [(name, root.joinpath(name).read_bytes()) for name in MODEL_MODULES]
    for name, data in sorted(files):
        h.update(name.encode() + b"\0" + hashlib.sha256(data).digest())
    return h.hexdigest()


def sumo_version() -> str:
    """The installed eclipse-sumo version."""
    try:
        return version("eclipse-sumo")
    except PackageNotFoundError:  # pragma: no cover - depends on the installation
        return "unknown"


_XML_COMMENT = re.compile(rb"<!--.*?-->", re.DOTALL)


@lru_cache(maxsize=64)
def _file_sha256(path: str, mtime_ns: int) -> str:
    data = Path(path).read_bytes()
    if path.endswith(".xml"):
        data = _XML_COMMENT.sub(b"", data)
    return hashlib.sha256(data).hexdigest()


def file_sha256(path: Path) -> str:
    """sha256 of a file's bytes, XML comments left out (netconvert's header comment holds the
    build's date and absolute paths); "missing" when it does not exist (the run then fails)."""
    try:
        return _file_sha256(str(path), path.stat().st_mtime_ns)
    except OSError:
        return "missing"


SETTINGS_EXCLUDED = ("name", "description", "controllers", "case", "grid", "grid_zip", "source")
"""Scenario fields that do not determine a single run (the run's case and controller do)."""


def _settings_digest(scenario: Scenario) -> str:
    fields = {
        f.name: getattr(scenario, f.name)
        for f in dataclasses.fields(scenario)
        if f.name not in SETTINGS_EXCLUDED
    }
    try:
        profile: Any = asdict(scenario.vehicle_profile())
    except Exception as exc:  # an unloadable profile fails the run; key it by the message
        profile = f"error: {exc}"
    payload = {"settings": fields, "profile": profile, "model": model_version()}
    payload["sumo"] = sumo_version()
    text = json.dumps(payload, sort_keys=True, default=_jsonable)
    return hashlib.sha256(text.encode()).hexdigest()


def _jsonable(value: object) -> object:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return asdict(value)
    return str(value)


def run_key(scenario: Scenario, case: Case, controller: str, seed: int) -> str:
    """The hash of everything that determines one run (see the module docstring)."""
    payload = {
        "case": asdict(case),
        "controller": controller,
        "seed": seed,
        "settings": _settings_digest(scenario),
        "net": file_sha256(scenario.net_path(case)),
    }
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


# ----------------------------------------------------------------------------- specs


def _resolved(scenario: Scenario) -> Scenario:
    """The scenario with an absolute source path, so that relative nets and profiles resolve
    the same on every worker."""
    if scenario.source.is_absolute():
        return scenario
    return dataclasses.replace(scenario, source=scenario.source.resolve())


def iter_specs(scenario: Scenario) -> Iterator[RunSpec]:
    """Every run of ``scenario``, lazily: cases in grid order x controllers in file order."""
    sc = _resolved(scenario)
    for case in sc.iter_cases():
        cid = sc.case_id(case)
        seed = zlib.crc32(f"{sc.seed}|{cid}".encode()) % 2_000_000_000
        for ctrl in sc.controllers:
            yield RunSpec(
                run_id=make_run_id(sc.name, cid, ctrl),
                scenario=sc,
                case=case,
                controller=ctrl,
                seed=seed,
                key=run_key(sc, case, ctrl, seed),
            )


def specs_for(scenario: Scenario) -> list[RunSpec]:
    """Every run of ``scenario`` as a list (small scenarios; see :func:`iter_specs`)."""
    return list(iter_specs(scenario))


def count_runs(scenario: Scenario) -> int:
    """How many runs ``scenario`` has (cases x controllers), without building the runs: the
    grid's product, or a count of the cases the lateral-acceleration limit lets through."""
    if math.isfinite(scenario.max_lateral_accel_mps2):
        n_cases = sum(1 for _ in scenario.iter_cases())
    else:
        n_cases = 1
        zipped = 0
        for key, values in scenario.grid:
            if key in scenario.grid_zip:
                zipped = len(values)
            else:
                n_cases *= len(values)
        n_cases *= max(zipped, 1)
    return n_cases * len(scenario.controllers)


def size_check(n_runs: int, workers: int, force: bool) -> str:
    """A one-line estimate of the batch; BatchError above :data:`MAX_RUNS` without force."""
    hours = n_runs * SECONDS_PER_RUN / max(1, workers) / 3600.0
    text = f"{n_runs:,} runs, roughly {hours:.1f} h on {max(1, workers)} worker(s)"
    if n_runs > MAX_RUNS and not force:
        raise BatchError(f"{text}: more than {MAX_RUNS:,} runs; add --force to start it")
    return text


# ----------------------------------------------------------------------------- one run


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}"[:500]


def _base_row(spec: RunSpec) -> dict[str, Any]:
    return {
        "run_id": spec.run_id,
        "scenario": spec.scenario.name,
        "controller": spec.controller,
        **asdict(spec.case),
        "seed": spec.seed,
        "key": spec.key,
    }


def execute(spec: RunSpec) -> dict[str, Any]:
    """Run one spec (in a worker process); never raises for a failing run."""
    row = _base_row(spec)
    try:
        res = run_case(spec.scenario, spec.case, spec.controller, spec.seed)
        row.update(outcome_row(res, spec.scenario.config.standstill_mps))
        row.update(status="ok", error="")
    except Exception as exc:  # every failure becomes a recorded row
        row.update(status="error", error=_one_line(exc))
    return row


def crashed_row(spec: RunSpec, why: str) -> dict[str, Any]:
    return {**_base_row(spec), "status": "error", "error": why}


# ----------------------------------------------------------------------------- journal


@dataclass
class BatchReport:
    total: int
    skipped: int
    done: int
    failed: int
    table: Path
    journal: Path
    rows: int = 0
    """Rows in the table (runs of the specs with a record of their key)."""
    rows_sha256: str = ""
    """sha256 of the run keys of the table's rows, in order: what the table describes."""
    bad_journal_lines: int = 0
    """Journal lines that could not be read (not UTF-8, not a JSON object); their runs redo."""


def journal_path(table: Path) -> Path:
    return table.with_name(table.stem + ".journal.jsonl")


def read_journal(path: Path) -> list[dict[str, Any]]:
    """Records of a journal; a torn last line (SIGKILL mid-write) is ignored."""
    return _read_journal(path)[0]


def _read_journal(path: Path) -> tuple[list[dict[str, Any]], int]:
    """(records, unreadable lines): lines that are not UTF-8, not JSON or not a run record are
    skipped and counted (a torn last line counts too)."""
    rows: list[dict[str, Any]] = []
    bad = 0
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return rows, 0
    except OSError as exc:
        raise BatchError(f"cannot read {path}: {exc.strerror}") from None
    for line in data.splitlines():
        if not line.strip():
            continue
        try:
            rec = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            bad += 1
            continue
        if not isinstance(rec, dict) or not isinstance(rec.get("run_id"), str):
            bad += 1
            continue
        rows.append(rec)
    return rows, bad


class _Journal:
    def __init__(self, path: Path) -> None:
        self.path = path
        try:
            # A torn last line from a killed run must not glue onto the next record.
            if path.exists() and path.stat().st_size:
                with path.open("rb") as fh:
                    fh.seek(-1, os.SEEK_END)
                    torn = fh.read(1) != b"\n"
                if torn:
                    with path.open("ab") as fh:
                        fh.write(b"\n")
            self.fh = path.open("a", encoding="utf-8")
        except OSError as exc:
            raise BatchError(f"cannot write {path}: {exc.strerror}") from None

    def write(self, row: dict[str, Any]) -> None:
        try:
            self.fh.write(json.dumps(row, sort_keys=True) + "\n")
            self.fh.flush()
            os.fsync(self.fh.fileno())
        except OSError as exc:
            raise BatchError(f"cannot write {self.path}: {exc.strerror}") from None

    def close(self) -> None:
        with contextlib.suppress(OSError):
            self.fh.close()


@contextlib.contextmanager
def _lock(table: Path) -> Iterator[None]:
    """One batch per table: an exclusive lock on ``<table>.lock`` (released on exit, also
    when the process dies)."""
    path = table.with_name(table.name + ".lock")
    try:
        table.parent.mkdir(parents=True, exist_ok=True)
        fh = path.open("a")
    except OSError as exc:
        raise BatchError(f"cannot write to {table.parent}: {exc.strerror}") from None
    try:
        try:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise BatchError(
                f"another batch is writing {table} (lock {path}); wait for it or use another --out"
            ) from None
        yield
    finally:
        fh.close()


def write_table(
    table: Path, specs: Iterable[RunSpec], records: Iterable[dict[str, Any]]
) -> tuple[int, str]:
    """The tidy CSV: for each spec (in order) its latest journal record with the spec's key;
    specs without one (not run yet) are left out. Written to a unique temporary file and
    renamed. Returns (rows written, sha256 of their keys)."""
    latest: dict[tuple[str, str], dict[str, Any]] = {}
    for rec in records:
        latest[(rec["run_id"], str(rec.get("key", "")))] = rec
    digest = hashlib.sha256()
    n = 0
    fd, tmp_name = tempfile.mkstemp(dir=table.parent, prefix=f".{table.name}.", suffix=".tmp")
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "w", newline="") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(COLUMNS)
            for spec in specs:
                row = latest.get((spec.run_id, spec.key))
                if row is None:
                    continue
                w.writerow(["" if row.get(c) is None else row.get(c) for c in COLUMNS])
                digest.update(spec.key.encode() + b"\n")
                n += 1
        os.replace(tmp, table)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise BatchError(f"cannot write {table}: {exc.strerror}") from None
    return n, digest.hexdigest()


# ----------------------------------------------------------------------------- the batch

Specs = Sequence[RunSpec] | Callable[[], Iterable[RunSpec]]
"""A list of runs, or a function that generates them (called more than once)."""


def _iterate(specs: Specs) -> Iterable[RunSpec]:
    return specs() if callable(specs) else specs


def run_batch(
    specs: Specs,
    table: Path,
    *,
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool = True,
    runner: Callable[[RunSpec], dict[str, Any]] = execute,
    worker_timeout_s: float = DASK_WORKER_TIMEOUT_S,
) -> BatchReport:
    """Run every spec not yet finished (with its key) in ``table``'s journal; regenerate
    ``table``. Raises BatchError (one line) when the batch cannot go on; finished runs are in
    the journal either way."""
    journal = journal_path(table)
    with _lock(table):
        records, bad = _read_journal(journal)
        done_ok = {(r["run_id"], r.get("key")) for r in records if r.get("status") == "ok"}
        total = todo_n = 0
        for s in _iterate(specs):
            total += 1
            todo_n += (s.run_id, s.key) not in done_ok
        todo = (s for s in _iterate(specs) if (s.run_id, s.key) not in done_ok)
        log = _Journal(journal)
        failed = finished = 0
        bar = _progress(todo_n, progress, table.stem)
        try:
            results = (
                _dask(todo, scheduler, runner, worker_timeout_s)
                if scheduler
                else _pool(todo, workers, runner)
            )
            for row in results:
                log.write(row)
                failed += row.get("status") != "ok"
                finished += 1
                bar.update(1)
        except KeyboardInterrupt:
            raise InterruptedBatchError(
                f"interrupted: {finished} of {todo_n} runs finished now, kept in {journal} "
                "with the earlier ones; run the same command again to resume"
            ) from None
        finally:
            log.close()
            bar.close()
        n_rows, digest = write_table(table, _iterate(specs), _read_journal(journal)[0])
    return BatchReport(total, total - todo_n, todo_n, failed, table, journal, n_rows, digest, bad)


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


def _ignore_sigint() -> None:
    """Worker initializer: Ctrl-C is the parent's to handle (it stops the batch cleanly); a
    worker finishes its run quietly instead of printing a traceback."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _executor(n: int) -> cf.ProcessPoolExecutor:
    return cf.ProcessPoolExecutor(max_workers=n, mp_context=_context(), initializer=_ignore_sigint)


def _pool(
    todo: Iterable[T],
    workers: int,
    runner: Callable[[T], dict[str, Any]],
    crashed_of: Callable[[T, str], dict[str, Any]] = crashed_row,  # type: ignore[assignment]
) -> Iterator[dict[str, Any]]:
    """Yield rows as runs finish, at most ``workers`` in flight (runs are taken from ``todo``
    only when a slot is free); isolate worker crashes."""
    pending = iter(todo)
    n = max(1, workers)
    broken = True
    while broken:
        broken = False
        crashed: list[T] = []
        ex = _executor(n)
        try:
            inflight: dict[cf.Future[dict[str, Any]], T] = {}
            while not broken:
                while len(inflight) < n and (spec := next(pending, None)) is not None:
                    try:
                        inflight[ex.submit(runner, spec)] = spec
                    except BrokenProcessPool:
                        crashed.append(spec)
                        broken = True
                        break
                if not inflight:
                    break
                finished, _ = cf.wait(inflight, return_when=cf.FIRST_COMPLETED)
                for fut in finished:
                    spec = inflight.pop(fut)
                    try:
                        yield fut.result()
                    except BrokenProcessPool:
                        crashed.append(spec)
                        broken = True
            crashed += list(inflight.values())
        except BaseException:
            ex.shutdown(wait=False, cancel_futures=True)
            raise
        ex.shutdown(wait=True)
        for spec in crashed:  # one at a time, to find the run that kills its worker
            yield _isolated(spec, runner, crashed_of)


def _isolated(
    spec: T,
    runner: Callable[[T], dict[str, Any]],
    crashed_of: Callable[[T, str], dict[str, Any]],
) -> dict[str, Any]:
    with _executor(1) as ex:
        try:
            return ex.submit(runner, spec).result()
        except BrokenProcessPool:
            return crashed_of(spec, "worker crashed (SUMO killed the process)")


def _dask(
    todo: Iterable[T],
    address: str,
    runner: Callable[[T], dict[str, Any]],
    worker_timeout_s: float,
    crashed_of: Callable[[T, str], dict[str, Any]] = crashed_row,  # type: ignore[assignment]
) -> Iterator[dict[str, Any]]:
    try:
        from dask.distributed import Client, wait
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
        # A window of runs in flight (a few per worker thread): the client's bookkeeping stays
        # small however long the batch (10^4 futures at once cost the client a core).
        window = max(4, 4 * sum(threads.values()))
        it = enumerate(todo)
        futures: dict[Any, T] = {}
        pending: set[Any] = set()

        def refill() -> None:
            while len(pending) < window and (nxt := next(it, None)) is not None:
                i, spec = nxt
                key = f"iwb-run-{i}-{uuid.uuid4().hex[:8]}"
                fut = client.submit(runner, spec, key=key, pure=False)
                futures[fut] = spec
                pending.add(fut)

        refill()
        no_worker_since: float | None = None
        while pending:
            try:
                done, pending = wait(  # type: ignore[no-untyped-call]
                    pending, timeout=1.0, return_when="FIRST_COMPLETED"
                )
            except TimeoutError:
                done = set()
            for fut in done:
                spec = futures.pop(fut)
                try:
                    yield fut.result()
                except Exception as exc:  # KilledWorker and friends
                    yield crashed_of(spec, f"dask: {_one_line(exc)}")
                fut.release()
            refill()
            if done or client.nthreads():  # type: ignore[no-untyped-call]
                no_worker_since = None
            elif no_worker_since is None:
                no_worker_since = time.monotonic()
            elif time.monotonic() - no_worker_since > worker_timeout_s:
                raise BatchError(
                    f"no Dask worker for {worker_timeout_s:g} s at {address}; {len(pending)} "
                    "runs not done (finished ones are kept: run again to resume)"
                )


def run_tasks(
    tasks: Iterable[T],
    runner: Callable[[T], dict[str, Any]],
    crashed_of: Callable[[T, str], dict[str, Any]],
    *,
    workers: int = 2,
    scheduler: str | None = None,
    worker_timeout_s: float = DASK_WORKER_TIMEOUT_S,
) -> Iterator[dict[str, Any]]:
    """Run any picklable ``tasks`` with ``runner`` (which should record its own failures as
    a row) on the local pool or, with ``scheduler``, on a Dask cluster; yields rows as runs
    finish. A task that kills its worker (or is lost by Dask) yields ``crashed_of(task,
    why)``. The same machinery as :func:`run_batch`, for experiments whose runs are not
    scenario cases (e.g. whole traffic simulations)."""
    if scheduler:
        return _dask(tasks, scheduler, runner, worker_timeout_s, crashed_of)
    return _pool(tasks, workers, runner, crashed_of)
