"""Keyed units of work for the studies (traffic, fleet, robustness, margin, falsify): what
:mod:`iwb.batch` does for scenario runs, for any simulation a study runs.

- A unit's **key** is the sha256 of a canonical JSON of everything that determines it
  (:func:`unit_key`): the unit's own fields with exact floats, the model's version, the
  sources of the study that runs it, the vehicle profile's content, the sha256 of every
  net / route / SUMO configuration file it reads, the SUMO version. A finished unit is reused
  only when its recorded key equals the current one; a name never decides.
- A unit's result is written atomically with its key record: a **folder** per unit
  (:class:`FolderStore`: the runner's files and ``key.json``, written last, in a temporary
  folder renamed into place), or a record in a **journal** (:class:`JournalStore`: one JSON
  line per finished unit, fsync'ed). Units of other inputs stay where they are; a study
  builds its tables from the current units only.
- One run of a study per folder at a time (:func:`study_lock`); every study says how many
  units it reused (:meth:`UnitReport.start_line`, :meth:`UnitReport.line`).
- Ctrl-C stops at once (queued units cancelled, running ones killed) with one line
  (:class:`iwb.batch.InterruptedBatchError`: what finished is kept); :func:`study_main` gives
  every study's ``main`` the same exit codes (130 interrupted, 1 error) and makes SIGINT work
  even when the parent process left it ignored.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import importlib.util
import json
import os
import shutil
import signal
import sys
import tempfile
import threading
import time
import uuid
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from types import FrameType
from typing import IO, Any, Generic, ParamSpec, TypeVar

from iwb.batch import (
    SETTINGS_EXCLUDED,
    BatchError,
    BatchReport,
    InterruptedBatchError,
    exclusive_lock,
    file_sha256,
    model_version,
    run_tasks,
    sumo_version,
)
from iwb.core.params import ConfigError, load_profile, profile_file
from iwb.scenario import Case, Scenario
from iwb.tables import Table

T = TypeVar("T")
P = ParamSpec("P")
KEY_FILE = "key.json"
"""A unit folder's key record (written last: a folder without it is unfinished)."""
TMP_PREFIX = ".tmp-"
"""Unit folders being written (left over only by a killed run; removed by the next one)."""


# ----------------------------------------------------------------------------- keys


def _jsonable(value: object) -> object:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return asdict(value)
    if isinstance(value, Path):
        return str(value)
    item = getattr(value, "item", None)  # numpy scalars
    if callable(item):
        return item()
    if isinstance(value, set | frozenset):
        return sorted(value, key=str)
    raise TypeError(f"not JSON data: {type(value).__name__} {value!r}")


def canonical_json(value: object) -> str:
    """``value`` as JSON with sorted keys and exact floats (``repr``: 30.4 is not 30.0, and
    NaN is written ``NaN``); dataclasses as mappings, tuples as lists."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=_jsonable)


def unit_key(inputs: Mapping[str, Any]) -> str:
    """sha256 of :func:`canonical_json` of a unit's inputs."""
    return hashlib.sha256(canonical_json(inputs).encode()).hexdigest()


def plain(row: Mapping[str, Any]) -> dict[str, Any]:
    """``row`` as JSON reads it back (Python scalars, lists), keys in their order: a table
    is then the same whether its rows were just run or read from the record."""
    out: dict[str, Any] = json.loads(json.dumps(row, default=_jsonable))
    return out


@lru_cache(maxsize=64)
def _module_sha256(module: str) -> str:
    spec = importlib.util.find_spec(module)
    if spec is None or spec.origin is None:
        raise ConfigError(f"no source for module {module!r}")
    return hashlib.sha256(Path(spec.origin).read_bytes()).hexdigest()


def sources(*modules: str) -> dict[str, str]:
    """sha256 of each module's source file (a study's own code, and code it runs beyond the
    model of :func:`iwb.batch.model_version`)."""
    return {m: _module_sha256(m) for m in modules}


@lru_cache(maxsize=16)
def _common(modules: tuple[str, ...]) -> str:
    return canonical_json(
        {"model": model_version(), "sumo": sumo_version(), "sources": sources(*modules)}
    )


def common_inputs(*modules: str) -> dict[str, Any]:
    """What every unit of a study depends on: the model's version, the SUMO version and the
    sources of ``modules`` (read once per process)."""
    out: dict[str, Any] = json.loads(_common(modules))
    return out


@lru_cache(maxsize=64)
def _profile_content(path: str, mtime_ns: int) -> str:
    try:
        content = asdict(load_profile(Path(path)))
        content.pop("description", None)  # no effect on a run
        return canonical_json(content)
    except ConfigError as exc:  # an unloadable profile fails the unit; key it by the message
        return canonical_json(f"error: {exc}")


def profile_inputs(ref: str | Path = "sumo_ego", relative_to: Path | None = None) -> Any:
    """The content of a vehicle profile (every key, its bases merged; comments, layout and
    the description do not count), as JSON data."""

    path = profile_file(ref, relative_to)
    try:
        mtime = path.stat().st_mtime_ns
    except OSError:
        mtime = -1
    return json.loads(_profile_content(str(path), mtime))


SUMOCFG_INPUTS = ("net-file", "route-files", "additional-files")
"""The input options of a ``.sumocfg`` whose files are keyed."""


def sumocfg_inputs(cfg: Path) -> dict[str, str]:
    """sha256 of a SUMO configuration and of every file its input options name (relative
    to it), by name relative to the configuration's folder."""
    out = {cfg.name: file_sha256(cfg)}
    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError):
        return out
    for opt in SUMOCFG_INPUTS:
        for el in root.iter(opt):
            for name in (el.get("value") or "").split(","):
                if name.strip():
                    out[name.strip()] = file_sha256(cfg.parent / name.strip())
    return out


def scenario_inputs(sc: Scenario, case: Case, controller: str, seed: int) -> dict[str, Any]:
    """What determines one closed-loop run of a scenario case: the scenario's settings (not
    its file's location, nor the profile's path: the profile's content), the case, the
    controller and seed, the net file's sha256."""
    settings = {
        f.name: getattr(sc, f.name)
        for f in dataclasses.fields(sc)
        if f.name not in SETTINGS_EXCLUDED and f.name != "profile"
    }
    try:
        profile = profile_inputs(sc.profile_path())
    except ConfigError as exc:
        profile = f"error: {exc}"
    return {
        "settings": json.loads(canonical_json(settings)),
        "profile": profile,
        "case": asdict(case),
        "controller": controller,
        "seed": seed,
        "net": file_sha256(sc.net_path(case)),
    }


# ----------------------------------------------------------------------------- units


@dataclass(frozen=True)
class Unit(Generic[T]):
    """One unit of a study: a label for humans (file names, messages), the task its runner
    gets, and the inputs that determine it (JSON data; the key is their hash)."""

    label: str
    task: T
    inputs: Mapping[str, Any]
    key: str = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "key", unit_key(self.inputs))


def _fsync_path(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomic(path: Path, data: str | bytes) -> None:
    """Write ``path`` through a temporary file in its folder (fsync'ed, then renamed): a
    reader sees the old or the new content, never a part."""
    raw = data.encode() if isinstance(data, str) else data
    try:
        fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as exc:
        raise BatchError(f"cannot write {path}: {exc.strerror}") from None
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(raw)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise BatchError(f"cannot write {path}: {exc.strerror}") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def to_csv_atomic(df: Any, path: Path, **kwargs: Any) -> None:
    """``df.to_csv(path, index=False, lineterminator="\\n", **kwargs)``, written atomically."""
    write_atomic(path, df.to_csv(None, index=False, lineterminator="\n", **kwargs))


@dataclass(frozen=True, eq=False)
class Study:
    """The one shape of a study of :mod:`iwb.experiments` (docs/README.md "Layout"): its
    ``name``, the ``tables`` it writes (schemas declared next to their writers), the ``blocks``
    of results/README.md it renders (marker name -> markdown of a results folder), its
    ``headline`` rows of README.md's table (result, figure, link), the ``make`` target that
    runs it and the ``folder`` of its files under ``results/`` (both default to the name;
    ``"."``: ``results/`` itself)."""

    name: str
    tables: tuple[Table, ...] = ()
    blocks: Mapping[str, Callable[[Path], str]] = field(default_factory=dict)
    headline: Callable[[Path], list[list[str]]] | None = None
    make: str = ""
    folder: str = ""

    def __post_init__(self) -> None:
        for attr in ("make", "folder"):  # both default to the name
            if not getattr(self, attr):
                object.__setattr__(self, attr, self.name)

    def table(self, name: str) -> Table:
        """The schema of the table file ``name``."""
        for t in self.tables:
            if t.name == name:
                return t
        raise KeyError(f"study {self.name} writes no table {name}")


class FolderStore:
    """Units as folders ``<root>/<label>-<key[:12]>/``: the runner writes its files into a
    temporary folder, then ``key.json`` (key, label, inputs, row) is written last and the
    folder renamed into place. A folder is a unit's result only when its ``key.json`` holds
    the unit's key."""

    files = True

    def __init__(self, root: Path) -> None:
        self.root = root

    @property
    def where(self) -> Path:
        return self.root

    def folder(self, unit: Unit[Any]) -> Path:
        """Where ``unit``'s result lives (or will)."""
        return self.root / f"{unit.label}-{unit.key[:12]}"

    def open(self) -> None:
        """Create the root; remove temporary folders a killed run left (the caller holds the
        study's lock, so no other run is writing them)."""
        try:
            self.root.mkdir(parents=True, exist_ok=True)
            self._sweep()
        except OSError as exc:
            raise BatchError(f"cannot write to {self.root}: {exc.strerror}") from None

    def _sweep(self) -> None:
        """Remove every temporary folder under the root (the study's lock is held)."""
        for p in self.root.iterdir():
            if p.name.startswith(TMP_PREFIX) and p.is_dir():
                _remove_tree(p)

    @staticmethod
    def record(folder: Path) -> dict[str, Any] | None:
        """A folder's key record (None: missing or unreadable)."""
        try:
            rec = json.loads((folder / KEY_FILE).read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError):
            return None
        return rec if isinstance(rec, dict) else None

    def recorded(self, unit: Unit[Any]) -> dict[str, Any] | None:
        rec = self.record(self.folder(unit))
        if rec is None or rec.get("key") != unit.key or not isinstance(rec.get("row"), dict):
            return None
        row: dict[str, Any] = rec["row"]
        return row

    def workdir(self, unit: Unit[Any]) -> Path:
        try:
            return Path(tempfile.mkdtemp(dir=self.root, prefix=f"{TMP_PREFIX}{unit.label}-"))
        except OSError as exc:
            raise BatchError(f"cannot write to {self.root}: {exc.strerror}") from None

    def commit(self, unit: Unit[Any], row: dict[str, Any], workdir: Path | None) -> None:
        assert workdir is not None
        final = self.folder(unit)
        rec = {"key": unit.key, "label": unit.label, "inputs": unit.inputs, "row": row}
        try:
            for p in workdir.iterdir():
                if p.is_file():
                    _fsync_path(p)
            with (workdir / KEY_FILE).open("w") as fh:
                fh.write(json.dumps(rec, indent=1, default=_jsonable) + "\n")
                fh.flush()
                os.fsync(fh.fileno())
            if final.exists():  # this name without this key: unfinished or edited, replaced
                old = self.root / f"{TMP_PREFIX}old-{uuid.uuid4().hex[:8]}"
                os.replace(final, old)
                shutil.rmtree(old, ignore_errors=True)
            os.replace(workdir, final)
            _fsync_path(self.root)
        except OSError as exc:
            raise BatchError(f"cannot write {final}: {exc.strerror}") from None

    def discard(self, workdir: Path | None) -> None:
        if workdir is not None:
            _remove_tree(workdir)

    def close(self) -> None:
        """Remove every temporary folder left: one this run made and did not commit, also one
        made just as Ctrl-C arrived (before the runner knew of it) or one a stopping worker was
        still writing into."""
        with contextlib.suppress(OSError):
            self._sweep()

    def others(self, units: Sequence[Unit[Any]]) -> int:
        """Unit folders under the root that are not ``units`` (older inputs: kept)."""
        mine = {self.folder(u).name for u in units}
        try:
            return sum(
                1
                for p in self.root.iterdir()
                if p.is_dir() and not p.name.startswith(TMP_PREFIX) and p.name not in mine
            )
        except OSError:
            return 0


def _remove_tree(path: Path, tries: int = 40, wait_s: float = 0.05) -> None:
    """Remove the folder ``path``; retried for up to ``tries * wait_s`` seconds while it is
    still there (a worker being stopped may still be writing a file into it)."""
    for _ in range(tries):
        shutil.rmtree(path, ignore_errors=True)
        if not path.exists():
            return
        time.sleep(wait_s)


class JournalStore:
    """Units as records of a journal (JSON lines ``{"run_id": label, "key", "row"}``,
    appended and fsync'ed as units finish, never rewritten; a torn last line is ignored):
    for units whose result is a row."""

    files = False

    def __init__(self, path: Path) -> None:
        self.path = path
        self._rows: dict[str, dict[str, Any]] = {}
        self._log: IO[str] | None = None

    @property
    def where(self) -> Path:
        return self.path

    def open(self) -> None:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            data = self.path.read_bytes() if self.path.exists() else b""
        except OSError as exc:
            raise BatchError(f"cannot read {self.path}: {exc.strerror}") from None
        for line in data.splitlines():
            try:
                rec = json.loads(line.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError):
                continue
            if (
                isinstance(rec, dict)
                and isinstance(rec.get("key"), str)
                and isinstance(rec.get("row"), dict)
            ):
                self._rows[rec["key"]] = rec["row"]
        try:
            self._log = self.path.open("a", encoding="utf-8")
            if data and not data.endswith(b"\n"):  # a torn last line must not glue on
                self._log.write("\n")
        except OSError as exc:
            raise BatchError(f"cannot write {self.path}: {exc.strerror}") from None

    def recorded(self, unit: Unit[Any]) -> dict[str, Any] | None:
        return self._rows.get(unit.key)

    def workdir(self, unit: Unit[Any]) -> None:
        return None

    def commit(self, unit: Unit[Any], row: dict[str, Any], workdir: Path | None) -> None:
        assert self._log is not None
        rec = {"run_id": unit.label, "key": unit.key, "row": row}  # the row's columns in order
        try:
            self._log.write(json.dumps(rec, default=_jsonable) + "\n")
            self._log.flush()
            os.fsync(self._log.fileno())
        except OSError as exc:
            raise BatchError(f"cannot write {self.path}: {exc.strerror}") from None
        self._rows[unit.key] = row

    def discard(self, workdir: Path | None) -> None: ...

    def others(self, units: Sequence[Unit[Any]]) -> int:
        return len(set(self._rows) - {u.key for u in units})

    def close(self) -> None:
        if self._log is not None:
            with contextlib.suppress(OSError):
                self._log.close()
            self._log = None


Store = FolderStore | JournalStore


@dataclass
class UnitReport:
    """What a study's units did: ``rows[i]`` is unit i's row (reused or run now; failed
    units have ``status`` other than ``ok`` and are not recorded)."""

    name: str
    noun: str
    total: int
    reused: int
    where: Path
    rows: list[dict[str, Any]]
    ran: int = 0
    failed: list[str] = field(default_factory=list)
    """``label: error`` of every unit that failed now (tried again next time)."""
    others: int = 0
    """Recorded units of other inputs (kept, not in the tables)."""

    def start_line(self) -> str:
        return (
            f"{self.name}: reused {self.reused} of {self.total} {self.noun} (inputs "
            f"unchanged), running {self.total - self.reused}"
        )

    def line(self) -> str:
        text = (
            f"{self.name}: reused {self.reused} of {self.total} {self.noun} (inputs "
            f"unchanged), ran {self.ran}"
        )
        if self.failed:
            text += f", {len(self.failed)} failed"
        text += f"; kept in {self.where}"
        if self.others:
            text += f" (with {self.others} of other inputs)"
        return text


def batch_line(name: str, report: BatchReport) -> str:
    """The reuse line of a batch (:func:`iwb.batch.run_batch`)."""
    text = (
        f"{name}: reused {report.skipped} of {report.total} runs (inputs unchanged), ran "
        f"{report.done}"
    )
    if report.failed:
        text += f", {report.failed} failed"
    return f"{text}; kept in {report.journal}"


def batches_line(name: str, reports: Sequence[BatchReport]) -> str:
    """One reuse line for several batches."""
    total = sum(r.total for r in reports)
    skipped = sum(r.skipped for r in reports)
    done = sum(r.done for r in reports)
    failed = sum(r.failed for r in reports)
    text = (
        f"{name}: reused {skipped} of {total} runs (inputs unchanged), ran {done} in "
        f"{len(reports)} table{'' if len(reports) == 1 else 's'}"
    )
    return text + (f", {failed} failed" if failed else "")


@dataclass(frozen=True)
class _Job:
    index: int
    runner: Callable[[Any], dict[str, Any]]
    arg: Any
    task: Any
    workdir: str


def _run_job(job: _Job) -> dict[str, Any]:
    """Run one unit (in a worker); never raises for a failing unit."""
    try:
        row = job.runner(job.arg)
    except Exception as exc:  # a failed unit is a recorded row
        text = " ".join(str(exc).split())
        row = {"status": "error", "error": f"{type(exc).__name__}: {text}"[:500]}
    return {"index": job.index, "workdir": job.workdir, "row": row}


class _Crashed:
    """``crashed_of`` of :func:`iwb.batch.run_tasks` for jobs (picklable)."""

    def __init__(self, crashed_of: Callable[[Any, str], dict[str, Any]] | None) -> None:
        self.crashed_of = crashed_of

    def __call__(self, job: _Job, why: str) -> dict[str, Any]:
        row = (
            self.crashed_of(job.task, why)
            if self.crashed_of is not None
            else {"status": "error", "error": why}
        )
        return {"index": job.index, "workdir": job.workdir, "row": row}


def close_iterator(it: Iterator[Any]) -> None:
    """Close a generator (a pool's runs: it stops them); nothing for other iterators."""
    close = getattr(it, "close", None)
    if callable(close):
        close()


def run_units(
    units: Sequence[Unit[T]],
    store: Store,
    runner: Callable[[Any], dict[str, Any]],
    *,
    name: str,
    noun: str = "runs",
    workers: int = 2,
    scheduler: str | None = None,
    crashed_of: Callable[[T, str], dict[str, Any]] | None = None,
    verbose: bool = False,
    every: int = 0,
    log: Callable[[str], None] | None = None,
) -> UnitReport:
    """Run every unit whose key ``store`` has no result for; reuse the others. ``runner``
    (picklable) gets the unit's task, or ``(task, folder)`` with a :class:`FolderStore`
    (it writes its files there), and returns a row with ``status`` (``ok`` or why not) and
    ``error``; ``crashed_of(task, why)``: the row of a unit that killed its worker.
    Prints the start line, with ``verbose`` a line per unit, every ``every`` units a count.
    Ctrl-C raises InterruptedBatchError (one line; finished units are kept). The caller
    holds the study's lock."""
    out = log if log is not None else functools.partial(print, flush=True)
    labels = [u.label for u in units]
    if len(set(labels)) != len(labels):
        dup = next(x for x in labels if labels.count(x) > 1)
        raise ValueError(f"two units of {name} have the label {dup!r}")
    store.open()
    try:
        recorded = [store.recorded(u) for u in units]
        rows: list[dict[str, Any]] = [plain(r) if r is not None else {} for r in recorded]
        todo = [i for i, r in enumerate(recorded) if r is None]
        rep = UnitReport(name, noun, len(units), len(units) - len(todo), store.where, rows)
        out(rep.start_line())
        made: dict[int, Path] = {}

        def jobs() -> Iterator[_Job]:
            for i in todo:
                u = units[i]
                wd = store.workdir(u)
                if wd is not None:
                    made[i] = wd
                arg = (u.task, wd) if wd is not None else u.task
                yield _Job(i, runner, arg, u.task, str(wd) if wd is not None else "")

        crashed = _Crashed(crashed_of)
        gen = run_tasks(jobs(), _run_job, crashed, workers=workers, scheduler=scheduler)
        try:
            for res in gen:
                i = int(res["index"])
                u, row = units[i], plain(res["row"])
                wd = made.get(i)
                if row.get("status") == "ok":
                    store.commit(u, row, wd)
                    if verbose:
                        out(f"done {u.label}")
                else:
                    store.discard(wd)
                    rep.failed.append(f"{u.label}: {row.get('error')}")
                    out(f"FAILED {u.label}: {row.get('error')}")
                made.pop(i, None)
                rows[i] = row
                rep.ran += 1
                if every and (rep.ran % every == 0 or rep.ran == len(todo)):
                    out(f"{name}: {rep.ran}/{len(todo)} {noun}")
        except KeyboardInterrupt:
            close_iterator(gen)  # the pool stops: queued units cancelled, running ones killed
            raise InterruptedBatchError(
                f"interrupted: {rep.reused + rep.ran - len(rep.failed)} of {rep.total} {noun} "
                f"finished, kept in {store.where}; run the same command again to resume"
            ) from None
        finally:
            close_iterator(gen)
            for wd in made.values():
                store.discard(wd)
        rep.others = store.others(units)
        return rep
    finally:
        store.close()


# ----------------------------------------------------------------------------- lock, main

_HELD: dict[Path, int] = {}
"""Study locks this process holds (a study may run another under the same lock)."""


@contextlib.contextmanager
def study_lock(folder: Path, name: str) -> Iterator[Path]:
    """One run of study ``name`` per folder: an exclusive lock on ``<folder>/<name>.lock``
    for the duration (released on exit, also when the process dies); BatchError (one line)
    when another run holds it or the folder cannot be written. Re-entrant in a process."""
    if folder.exists() and not folder.is_dir():
        raise BatchError(f"cannot write to {folder}: it is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise BatchError(f"cannot write to {folder}: {exc.strerror}") from None
    path = folder / f"{name}.lock"
    held = path.resolve()
    if held in _HELD:
        _HELD[held] += 1
        try:
            yield path
        finally:
            _HELD[held] -= 1
        return
    busy = f"another run is writing {folder} (lock {path}); wait for it or use another --out"
    with exclusive_lock(path, busy):
        _HELD[held] = 1
        try:
            yield path
        finally:
            del _HELD[held]


def _stop_on_first_sigint(signum: int, frame: FrameType | None) -> None:
    """SIGINT: stop (KeyboardInterrupt); a second Ctrl-C while the study stops is ignored."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    raise KeyboardInterrupt


def study_main(
    prog: str, *, any_error: bool = False
) -> Callable[[Callable[P, int]], Callable[P, int]]:
    """Decorate a study's ``main``: SIGINT works (unblocked, handled even when inherited as
    ignored); Ctrl-C or InterruptedBatchError -> one line on stderr, exit 130 (a second
    Ctrl-C is ignored while the study stops); BatchError, ConfigError, OSError and the SUMO
    errors (with ``any_error`` any Exception) -> one line, exit 1."""
    from iwb.sumo.backend import SumoError
    from iwb.sumo.nets import NetError

    errors = (BatchError, ConfigError, OSError, SumoError, NetError)

    def wrap(fn: Callable[P, int]) -> Callable[P, int]:
        @functools.wraps(fn)
        def main(*args: P.args, **kwargs: P.kwargs) -> int:
            in_main = threading.current_thread() is threading.main_thread()
            previous: Any = None
            if in_main:
                signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
                previous = signal.signal(signal.SIGINT, _stop_on_first_sigint)
            stopped = False
            try:
                return fn(*args, **kwargs)
            except InterruptedBatchError as exc:
                stopped = True
                print(f"{prog}: {exc}", file=sys.stderr)
                return 130
            except KeyboardInterrupt:
                stopped = True
                print(
                    f"{prog}: interrupted; finished work is kept, run the same command again "
                    "to resume",
                    file=sys.stderr,
                )
                return 130
            except errors as exc:
                print(f"{prog}: error: {exc}", file=sys.stderr)
                return 1
            except Exception as exc:
                if not any_error:
                    raise
                print(f"{prog}: {type(exc).__name__}: {exc}", file=sys.stderr)
                return 1
            finally:
                if in_main:
                    if stopped:  # the process is ending: no traceback from a late Ctrl-C
                        signal.signal(signal.SIGINT, signal.SIG_IGN)
                    elif previous is not None:
                        signal.signal(signal.SIGINT, previous)

        return main

    return wrap
