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
- The table ``<table>.csv`` is regenerated from the journal at the end, and also when the
  batch stops early (Ctrl-C, no Dask worker left): exactly the runs of the current specs that
  have a record, in run order (runs of an older version of the scenario stay in the journal).
- The output path is checked before anything runs; one batch per journal at a time (a lock
  file; ``t.csv`` and ``t.tsv`` share ``t.journal.jsonl``). Runs are generated lazily and
  their keys hashed once per batch, so a huge grid costs no memory and little time before it
  runs (the CLI refuses more than :data:`MAX_RUNS` without ``--force``).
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
import errno
import fcntl
import hashlib
import itertools
import json
import math
import multiprocessing
import os
import re
import signal
import time
import uuid
import zlib
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from importlib import resources
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any, TypeVar

from iwb.cases import RESULT_COLUMNS, outcome_row, run_case
from iwb.scenario import CASE_FIELDS, Case, Scenario
from iwb.tables import Kind, Table, schema

T = TypeVar("T")
DASK_CONNECT_TIMEOUT_S = 10
DASK_WORKER_TIMEOUT_S = 60.0
"""How long [s] a Dask batch waits without any worker before it gives up."""
MAX_RUNS = 20_000
"""Largest batch the CLI starts without ``--force``."""
SECONDS_PER_RUN = 0.1
"""Rough wall time [s] of one run on one worker (scenario 1: 0.076 s measured in make bench),
for the estimate printed before a batch."""
SETUP_SECONDS_PER_RUN = 1e-4
"""Rough wall time [s] per run of the batch's own work in the client process (generating
each run up to three times, hashing its key, journal and table lines), for the estimate."""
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
RUN_KINDS: dict[str, Kind] = schema(
    "run_id:str scenario:str controller:str car_speed_kmh:float ped_speed_mps:float ped_side:str "
    "ttc_s:float conflict_s_m:float conflict_angle_deg:float impact_offset_m:float "
    "impact_pct:float ped_walk:str ped_heading_deg:float ped_lateral_start_m:float "
    "ped_accel_m:float ped_delay_s:float ped_stop_lateral_m:float radius_m:float "
    "change_ttc_s:float change_speed_mps:float change_angle_deg:float seed:int status:str "
    "error:str braked:int t_brake_s:float speed_at_brake_kmh:float min_distance_m:float "
    "min_distance_run_m:float contact:int collision:int impact_speed_kmh:float min_speed_kmh:float "
    "t_information_s:float t_warning_s:float t_contact_s:float t_stop_s:float end_reason:str "
    "placement_error_m:float"
)
"""The kind of every column of a run table (a new column needs one here)."""
RUN_TABLE = Table("<scenario>.csv", {c: RUN_KINDS[c] for c in COLUMNS})
"""A tidy run table (:func:`write_table`): one row per run, :data:`COLUMNS`; a study's copy
under another name: ``dataclasses.replace(RUN_TABLE, name=...)``."""


@dataclass(frozen=True, slots=True, init=False)
class RunSpec:
    """One run: a case of a (resolved) scenario with one controller, its SUMO seed and its
    input key (:func:`run_key`; computed on first use when not given, so that generating a
    huge grid's runs hashes nothing)."""

    run_id: str
    scenario: Scenario
    case: Case
    controller: str
    seed: int
    _key: str | None = field(default=None, init=False, repr=False, compare=False)
    _settings: str | None = field(default=None, init=False, repr=False, compare=False)
    """The scenario's settings digest, when the generator computed it once for all runs."""
    _net: str | None = field(default=None, init=False, repr=False, compare=False)
    """The net file's hash, when the generator computed it once for all runs on that net."""

    def __init__(
        self,
        run_id: str,
        scenario: Scenario,
        case: Case,
        controller: str,
        seed: int,
        key: str | None = None,
        *,
        settings: str | None = None,
        net: str | None = None,
    ) -> None:
        for name, value in (
            ("run_id", run_id),
            ("scenario", scenario),
            ("case", case),
            ("controller", controller),
            ("seed", seed),
            ("_key", key),
            ("_settings", settings),
            ("_net", net),
        ):
            object.__setattr__(self, name, value)

    @property
    def key(self) -> str:
        """The run's key (hashed once per spec)."""
        if self._key is None:
            sc, case, ctrl, seed = self.scenario, self.case, self.controller, self.seed
            key = run_key(sc, case, ctrl, seed, self._settings, self._net)
            object.__setattr__(self, "_key", key)
            return key
        return self._key

    def _know_key(self, key: str) -> None:
        """Take a key computed for an equal spec earlier in the batch."""
        if self._key is None:
            object.__setattr__(self, "_key", key)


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


def run_key(
    scenario: Scenario,
    case: Case,
    controller: str,
    seed: int,
    settings: str | None = None,
    net: str | None = None,
) -> str:
    """The hash of everything that determines one run (see the module docstring);
    ``settings`` and ``net``: ``scenario``'s settings digest and the case's net hash, when
    already computed (the same key)."""
    payload = {
        "case": {name: getattr(case, name) for name in CASE_FIELDS},  # asdict, 10x faster
        "controller": controller,
        "seed": seed,
        "settings": _settings_digest(scenario) if settings is None else settings,
        "net": file_sha256(scenario.net_path(case)) if net is None else net,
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
    """Every run of ``scenario``, lazily: cases in grid order x controllers in file order.
    Keys are hashed on first use (the settings digest once per call, each net once)."""
    sc = _resolved(scenario)
    settings: str | None = None
    nets: dict[float, str] = {}  # the net depends on the case's radius only
    for case in sc.iter_cases():
        if settings is None:
            settings = _settings_digest(sc)
        if (net := nets.get(case.radius_m)) is None:
            net = nets[case.radius_m] = file_sha256(sc.net_path(case))
        cid = sc.case_id(case)
        seed = zlib.crc32(f"{sc.seed}|{cid}".encode()) % 2_000_000_000
        for ctrl in sc.controllers:
            run_id = make_run_id(sc.name, cid, ctrl)
            yield RunSpec(run_id, sc, case, ctrl, seed, settings=settings, net=net)


def specs_for(scenario: Scenario) -> list[RunSpec]:
    """Every run of ``scenario`` as a list (small scenarios; see :func:`iter_specs`)."""
    return list(iter_specs(scenario))


@dataclass(frozen=True)
class ScenarioRuns:
    """Every run of a scenario as a collection that costs no memory: each iteration
    generates the runs anew (:func:`iter_specs`), ``len`` counts them without building them
    (:func:`count_runs`)."""

    scenario: Scenario

    def __iter__(self) -> Iterator[RunSpec]:
        return iter_specs(self.scenario)

    def __len__(self) -> int:
        return count_runs(self.scenario)


LIMITED_KEYS = ("car_speed_kmh", "radius_m")
"""The case keys the lateral-acceleration limit depends on (v^2 / R)."""


def count_runs(scenario: Scenario) -> int:
    """How many runs ``scenario`` has (cases x controllers), without building the cases: the
    grid's product; with a lateral-acceleration limit, the allowed combinations of only the
    axes that hold a speed or a radius (crossed lists, or the zipped one) times the size of
    the other axes."""
    crossed = [(k, v) for k, v in scenario.grid if k not in scenario.grid_zip]
    zipped = [(k, v) for k, v in scenario.grid if k in scenario.grid_zip]
    n_zip = len(zipped[0][1]) if zipped else 1
    if not math.isfinite(scenario.max_lateral_accel_mps2):
        return math.prod(len(v) for _, v in crossed) * n_zip * len(scenario.controllers)
    axes: list[list[dict[str, Any]]] = []
    free = 1
    for key, values in crossed:
        if key in LIMITED_KEYS:
            axes.append([{key: x} for x in values])
        else:
            free *= len(values)
    limited_zip = [(k, v) for k, v in zipped if k in LIMITED_KEYS]
    if limited_zip:
        names = [k for k, _ in limited_zip]
        axes.append(
            [
                dict(zip(names, xs, strict=True))
                for xs in zip(*(v for _, v in limited_zip), strict=True)
            ]
        )
    else:
        free *= n_zip
    allowed = 0
    for combo in itertools.product(*axes):
        case = {k: getattr(scenario.case, k) for k in LIMITED_KEYS}
        for part in combo:
            case.update(part)
        allowed += scenario._allows(case["car_speed_kmh"], case["radius_m"])
    return allowed * free * len(scenario.controllers)


def size_check(n_runs: int, workers: int, force: bool) -> str:
    """A one-line estimate of the batch (its set-up in this process included); BatchError
    above :data:`MAX_RUNS` without force."""
    seconds = n_runs * (SECONDS_PER_RUN / max(1, workers) + SETUP_SECONDS_PER_RUN)
    hours = seconds / 3600.0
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


def lock_path(table: Path) -> Path:
    """The lock of ``table``'s journal, ``<stem>.journal.lock``: tables that share a journal
    (``t.csv`` and ``t.tsv``) share the lock."""
    return table.with_name(table.stem + ".journal.lock")


def check_output(path: Path, *, folder: bool = False) -> None:
    """BatchError (one line naming the path) when ``path`` cannot be written as a file (or,
    with ``folder``, as a folder): a folder where a file is wanted or the reverse, a parent
    that is a regular file, a parent without write permission. Checked before any run."""
    try:
        existing = next(p for p in (path, *path.parents) if p.exists())
    except OSError as exc:
        raise BatchError(f"cannot write to {path}: {exc.strerror}") from None
    if existing == path:
        if folder and not path.is_dir():
            raise BatchError(f"cannot write to {path}: it is not a directory")
        if not folder and path.is_dir():
            raise BatchError(
                f"cannot write {path}: it is a directory (give a file path, e.g. "
                f"{path / 'NAME.csv'})"
            )
        folder_of = path if folder else path.parent
    elif not existing.is_dir():
        raise BatchError(f"cannot write to {path}: {existing} is not a directory")
    else:
        folder_of = existing
    if not os.access(folder_of, os.W_OK | os.X_OK):
        raise BatchError(f"cannot write to {path}: {folder_of} is not writable")


@contextlib.contextmanager
def exclusive_lock(path: Path, busy: str) -> Iterator[None]:
    """An exclusive, non-blocking flock on ``path`` for the duration (released on exit, also
    when the process dies); BatchError ``busy`` when another process holds it, one line when
    ``path`` cannot be written."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fh = path.open("a")
    except OSError as exc:
        raise BatchError(f"cannot write to {path.parent}: {exc.strerror}") from None
    try:
        try:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise BatchError(busy) from None
        yield
    finally:
        fh.close()


def _lock(table: Path) -> contextlib.AbstractContextManager[None]:
    """One batch per journal: :func:`exclusive_lock` on :func:`lock_path`."""
    path = lock_path(table)
    return exclusive_lock(
        path,
        f"another batch is writing {table}'s journal {journal_path(table)} (lock {path}); "
        "wait for it or use another --out",
    )


def _new_temp(table: Path) -> tuple[int, Path]:
    """A new, unique temporary file next to ``table``, opened for writing with mode 0o666
    less the umask (as ``open`` creates the journal; ``mkstemp`` would give 0o600)."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC
    for _ in range(100):
        tmp = table.with_name(f".{table.name}.{uuid.uuid4().hex[:8]}.tmp")
        try:
            return os.open(tmp, flags, 0o666), tmp
        except FileExistsError:
            continue
    raise FileExistsError(errno.EEXIST, "no unique temporary name", str(tmp))


def write_table(
    table: Path, specs: Iterable[RunSpec], records: Iterable[dict[str, Any]]
) -> tuple[int, str]:
    """The tidy CSV: for each spec (in order) its latest journal record with the spec's key;
    specs without one (not run yet) are left out. Written to a unique temporary file and
    renamed (mode as the umask gives). Returns (rows written, sha256 of their keys)."""
    latest: dict[tuple[str, str], dict[str, Any]] = {}
    for rec in records:
        latest[(rec["run_id"], str(rec.get("key", "")))] = rec
    recorded = {run_id for run_id, _ in latest}
    digest = hashlib.sha256()
    n = 0
    try:
        fd, tmp = _new_temp(table)
    except OSError as exc:
        raise BatchError(f"cannot write {table}: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "w", newline="") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(COLUMNS)
            for spec in specs:
                if spec.run_id not in recorded:  # never run: no key needed
                    continue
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
    except BaseException:  # Ctrl-C while writing: no stray temporary file
        tmp.unlink(missing_ok=True)
        raise
    return n, digest.hexdigest()


# ----------------------------------------------------------------------------- the batch

Specs = Sequence[RunSpec] | ScenarioRuns | Callable[[], Iterable[RunSpec]]
"""A list of runs, a scenario's runs, or a function that generates them (called more than
once, the same runs in the same order every time)."""


def _iterate(specs: Specs) -> Iterable[RunSpec]:
    return specs() if callable(specs) else specs


def _keyed(specs: Specs, keys: dict[int, str]) -> Iterator[RunSpec]:
    """The runs with the keys already hashed in this batch (by position): regenerated runs
    are hashed once per batch, not once per pass."""
    for i, spec in enumerate(_iterate(specs)):
        if (key := keys.get(i)) is not None:
            spec._know_key(key)
        yield spec


def _count_todo(
    specs: Specs,
    known: int | None,
    recorded: set[str],
    done_ok: set[tuple[str, Any]],
    keys: dict[int, str] | None,
    progress: bool,
    label: str,
) -> int:
    """How many runs of ``specs`` (``known`` of them, if known) are not finished with their
    key in the journal: all of them for a fresh journal, else each looked up (its key, hashed
    for the look-up, kept in ``keys`` by position when the runs are generated anew)."""
    if known is not None and not recorded:  # a fresh journal: nothing to look up
        return known
    todo_n = 0
    looked_up = _shown(_iterate(specs), known, progress, f"{label}: journal look-up")
    for i, s in enumerate(looked_up):
        if s.run_id in recorded:  # only runs with a record can be done
            if keys is not None:
                keys[i] = s.key
            todo_n += (s.run_id, s.key) not in done_ok
        else:
            todo_n += 1
    return todo_n


def _stopped_error(
    exc: BaseException, table: Path, rows: Iterable[RunSpec], finished: str
) -> BatchError:
    """The one-line error of a batch stopped by ``exc`` (Ctrl-C or a BatchError) after
    ``finished`` runs ("n of m"); what finished is written to ``table`` too when possible (the
    journal has it either way)."""
    journal = journal_path(table)
    try:
        n_rows, _ = write_table(table, rows, _read_journal(journal)[0])
        written = f"; {n_rows} finished rows in {table}"
    except BatchError:  # e.g. a full disk: the journal has the runs
        written = ""
    if isinstance(exc, BatchError):
        return BatchError(f"{exc}{written}")
    return InterruptedBatchError(
        f"interrupted: {finished} runs finished now, kept in {journal} "
        f"with the earlier ones{written}; run the same command again to resume"
    )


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
    the journal either way, and in the table too once a run has started (Ctrl-C, lost Dask
    workers). The output path (and the scheduler) are checked before anything runs."""
    check_output(table)
    journal = journal_path(table)
    label = table.stem
    with contextlib.ExitStack() as stack:
        client = _dask_client(scheduler) if scheduler else None
        if client is not None:
            stack.callback(client.close)
        stack.enter_context(_lock(table))
        records, bad = _read_journal(journal)
        recorded = {r["run_id"] for r in records}
        done_ok = {(r["run_id"], r.get("key")) for r in records if r.get("status") == "ok"}
        del records
        # Keys hashed in this batch, by position, when the runs are generated anew each pass.
        keys: dict[int, str] = {}
        remember = not isinstance(specs, Sequence)
        known = None if callable(specs) else len(specs)
        todo_keys = keys if remember else None
        todo_n = _count_todo(specs, known, recorded, done_ok, todo_keys, progress, label)
        counts = {"total": 0, "skipped": 0}

        def rows_of() -> Iterable[RunSpec]:  # the runs, for the table
            if not remember:
                return _iterate(specs)
            return _shown(_keyed(specs, keys), known, progress, f"{label}: table", delay_s=1.0)

        def todo() -> Iterator[RunSpec]:
            for i, s in enumerate(_keyed(specs, keys)):
                counts["total"] += 1
                if s.run_id in recorded and (s.run_id, s.key) in done_ok:
                    counts["skipped"] += 1
                    continue
                if remember:
                    keys[i] = s.key  # hashed here, once, for the table at the end
                yield s

        log = _Journal(journal)
        failed = finished = 0
        bar = _progress(todo_n, progress, label)
        results = (
            _dask(todo(), scheduler, runner, worker_timeout_s, client=client, total=todo_n)
            if scheduler
            else _pool(todo(), workers, runner)
        )
        try:
            for row in results:
                log.write(row)
                failed += row.get("status") != "ok"
                finished += 1
                bar.update(1)
        except (KeyboardInterrupt, BatchError) as exc:
            _stop(results, log, bar)
            raise _stopped_error(exc, table, rows_of(), f"{finished} of {todo_n}") from None
        finally:
            _stop(results, log, bar)
        n_rows, digest = write_table(table, rows_of(), _read_journal(journal)[0])
    total, skipped = counts["total"], counts["skipped"]
    return BatchReport(total, skipped, total - skipped, failed, table, journal, n_rows, digest, bad)


def _stop(results: Iterator[dict[str, Any]], log: _Journal, bar: Any) -> None:
    """Stop the runs still going (a generator's close), close the journal and the bar."""
    close = getattr(results, "close", None)
    if close is not None:
        close()
    log.close()
    bar.close()


class _NoBar:
    def update(self, n: int) -> None: ...

    def close(self) -> None: ...


def _progress(total: int | None, enabled: bool, label: str, delay_s: float = 0.0) -> Any:
    """A tqdm bar on stderr (shown at once, or after ``delay_s``), or nothing."""
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc=label, unit="run", dynamic_ncols=True, delay=delay_s)


def _shown(
    items: Iterable[T], total: int | None, enabled: bool, label: str, delay_s: float = 0.0
) -> Iterator[T]:
    """``items`` with a progress bar of their own (closed at the end)."""
    bar = _progress(total, enabled, label, delay_s)
    try:
        for item in items:
            yield item
            bar.update(1)
    finally:
        bar.close()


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
        except BaseException:  # Ctrl-C, or the consumer stopped: stop now
            _abandon(ex)
            raise
        ex.shutdown(wait=True)
        for spec in crashed:  # one at a time, to find the run that kills its worker
            yield _isolated(spec, runner, crashed_of)


def _abandon(ex: cf.ProcessPoolExecutor) -> None:
    """Stop a pool at once: queued runs are cancelled and the running ones killed (their
    results are lost, as on SIGKILL; a simulation may take minutes, and the interpreter would
    wait for it at exit)."""
    processes = list((getattr(ex, "_processes", None) or {}).values())
    ex.shutdown(wait=False, cancel_futures=True)
    for proc in processes:
        with contextlib.suppress(Exception):
            proc.terminate()
    for proc in processes:
        with contextlib.suppress(Exception):
            proc.join(5.0)


def _isolated(
    spec: T,
    runner: Callable[[T], dict[str, Any]],
    crashed_of: Callable[[T, str], dict[str, Any]],
) -> dict[str, Any]:
    ex = _executor(1)
    try:
        return ex.submit(runner, spec).result()
    except BrokenProcessPool:
        return crashed_of(spec, "worker crashed (SUMO killed the process)")
    except BaseException:
        _abandon(ex)
        raise
    finally:
        ex.shutdown(wait=True)


def _dask_client(address: str) -> Any:
    """A connected Dask client whose workers all run one thread; BatchError (one line) when
    Dask is missing, the address is invalid or unreachable, or a worker has more threads."""
    try:
        from dask.distributed import Client
    except ImportError:
        raise BatchError("--scheduler needs Dask: pip install 'iwb[dask]'") from None
    try:
        client = Client(address, timeout=DASK_CONNECT_TIMEOUT_S)  # type: ignore[no-untyped-call]
    except Exception as exc:  # ValueError (not an address), OSError (timeout), ...
        raise BatchError(
            f"cannot reach the Dask scheduler at {address}: {_one_line(exc)}"
        ) from None
    threads = client.nthreads()  # type: ignore[no-untyped-call]
    if any(n != 1 for n in threads.values()):
        client.close()  # type: ignore[no-untyped-call]
        raise BatchError(
            "every Dask worker must run one thread (libsumo: one simulation per process); "
            "start workers with --nthreads 1"
        )
    return client


def _dask(
    todo: Iterable[T],
    address: str,
    runner: Callable[[T], dict[str, Any]],
    worker_timeout_s: float,
    crashed_of: Callable[[T, str], dict[str, Any]] = crashed_row,  # type: ignore[assignment]
    *,
    client: Any = None,
    total: int | None = None,
) -> Iterator[dict[str, Any]]:
    """Yield rows as runs finish on the Dask cluster at ``address`` (or on ``client``, which
    stays open). ``total``: how many runs ``todo`` holds, for the count of those not done
    when every worker is gone (else the rest of ``todo`` is counted)."""
    from dask.distributed import wait

    own = client is None
    if own:
        client = _dask_client(address)
    try:
        threads = client.nthreads()
        # A window of runs in flight (a few per worker thread): the client's bookkeeping stays
        # small however long the batch (10^4 futures at once cost the client a core).
        window = max(4, 4 * sum(threads.values()))
        it = enumerate(todo)
        futures: dict[Any, T] = {}
        pending: set[Any] = set()
        yielded = 0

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
                    row = fut.result()
                except Exception as exc:  # KilledWorker and friends
                    row = crashed_of(spec, f"dask: {_one_line(exc)}")
                fut.release()
                yielded += 1
                yield row
            refill()
            if done or client.nthreads():
                no_worker_since = None
            elif no_worker_since is None:
                no_worker_since = time.monotonic()
            elif time.monotonic() - no_worker_since > worker_timeout_s:
                left = total - yielded if total is not None else len(pending) + sum(1 for _ in it)
                raise BatchError(
                    f"no Dask worker for {worker_timeout_s:g} s at {address}; {left} runs not "
                    "done (finished ones are kept: run again to resume)"
                )
    finally:
        if own:
            client.close()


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
