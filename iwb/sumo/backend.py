"""Starting and stopping SUMO through libsumo or traci (docs/sumo.md sections 4-5).

Together with the rest of ``iwb.sumo`` this is the only code that touches libsumo/traci; the
predictor in ``iwb.core`` never does. Both modules expose the same API (``vehicle``, ``person``,
``simulation``, ``addStepListener``); the plug-in receives whichever the user runs.

SUMO failure modes handled here, each turned into a one-line :class:`SumoError`:
- missing input file, or one that is not well-formed XML (libsumo *segfaults* on a net that is
  not well-formed XML, so every input is parsed before SUMO sees it);
- a SUMO start-up error (unknown node, bad route...): SUMO's own first ``Error:`` line, read
  back from ``--error-log``;
- a second libsumo simulation in one process (libsumo would silently replace the first);
- sumo-gui without a display (Linux: neither DISPLAY nor WAYLAND_DISPLAY set), refused before
  anything is launched, and a SUMO process that exits at start-up under traci, reported at
  once (traci's own start retries 60 times on fresh ports, one sumo-gui launch a second).
"""

from __future__ import annotations

import contextlib
import gzip
import importlib
import math
import os
import shutil
import subprocess
import sys
import tempfile
import warnings
import weakref
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import ModuleType
from typing import IO, Any, Literal, NoReturn, cast
from xml.parsers import expat

from iwb.core.params import STEP_S

BackendName = Literal["libsumo", "traci"]
BASE_OPTIONS: tuple[str, ...] = (
    "--step-method.ballistic",
    "true",
    "--collision.check-junctions",
    "true",
    "--collision.action",
    "warn",
    "--time-to-teleport",
    "-1",
    "--no-step-log",
    "true",
    "--pedestrian.striping.dawdling",
    "0",
)
"""Options every run gets (docs/sumo.md section 5): ballistic update (exact v^2/2a
stopping), car-person collisions reported on crossings, never teleport, no per-step console
log, exact walking speeds. The step length is added separately (default 0.01 s)."""


class SumoError(RuntimeError):
    """SUMO could not run the scenario; the message is one line naming the problem."""


DRIVERS: weakref.WeakKeyDictionary[object, dict[str, weakref.ref[Any]]] = (
    weakref.WeakKeyDictionary()
)
"""Which plug-in drives which vehicle, per simulation (:func:`simulation_key`; one plug-in
per vehicle, :meth:`iwb.sumo.plugin.IWBPlugin.drives`); a :class:`Simulation` drops its
simulation's entries when it closes."""


def simulation_key(api: ModuleType) -> object:
    """What identifies the simulation ``api`` talks to: traci's current connection, else the
    module itself (libsumo runs one simulation per process)."""
    get_label = getattr(api, "getLabel", None)
    get_connection = getattr(api, "getConnection", None)
    if callable(get_label) and callable(get_connection):
        with contextlib.suppress(Exception):  # not connected (yet): the module
            return get_connection(get_label())
    return api


def sumo_home() -> str:
    """SUMO_HOME of the pip-installed ``eclipse-sumo`` (or the environment's, if set)."""
    env = os.environ.get("SUMO_HOME")
    if env and (Path(env) / "bin").is_dir():
        return env
    # Unset, or the data-only folder that ``import libsumo`` sets when SUMO_HOME is unset
    # (site-packages/sumo_data: no bin/, no tools/): the eclipse-sumo wheel's, if installed.
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:  # pragma: no cover - depends on the installation
        if env:
            return env
        raise SumoError(
            "SUMO is not installed: pip install eclipse-sumo (or set SUMO_HOME)"
        ) from exc
    return str(sumo.SUMO_HOME)


def sumo_binary(name: str) -> str:
    """Path of a SUMO executable (``netconvert``, ``sumo``, ``sumo-gui``)."""
    path = Path(sumo_home()) / "bin" / name
    if path.exists():
        return str(path)
    found = shutil.which(name)
    if found is None:
        raise SumoError(f"SUMO executable '{name}' not found (looked in {path.parent} and PATH)")
    return found


def load_api(backend: BackendName = "libsumo") -> ModuleType:
    """Import libsumo or traci with SUMO_HOME set (from the eclipse-sumo wheel if unset)."""
    if backend not in ("libsumo", "traci"):
        raise SumoError(f"unknown SUMO backend '{backend}' (use 'libsumo' or 'traci')")
    os.environ.setdefault("SUMO_HOME", sumo_home())
    try:
        return importlib.import_module(backend)
    except ImportError as exc:
        raise SumoError(f"cannot import {backend}: {exc}") from exc


def traci_exceptions(api: ModuleType) -> tuple[type[BaseException], ...]:
    """The exception types ``api`` raises for SUMO-side errors."""
    types: list[type[BaseException]] = []
    for name in ("TraCIException", "FatalTraCIError"):
        exc = getattr(api, name, None)
        if exc is None:
            exc = getattr(getattr(api, "exceptions", None), name, None)
        if isinstance(exc, type) and issubclass(exc, BaseException):
            types.append(exc)
    return tuple(types)


def _open_xml(path: Path) -> IO[bytes]:
    """An XML file for reading, gzip-compressed (``.gz``, as SUMO accepts) or plain."""
    if path.suffix == ".gz":
        return cast(IO[bytes], gzip.open(path, "rb"))
    return path.open("rb")


def check_xml_file(path: Path, kind: str) -> None:
    """Raise SumoError unless ``path`` exists and is well-formed XML; a ``net`` file must
    also pass :func:`net_file_problem` (libsumo segfaults on XML that is not well-formed)."""
    if not path.exists():
        raise SumoError(f"{kind} file not found: {path}")
    if kind == "net":
        problem = net_file_problem(path)
        if problem is not None:
            raise SumoError(f"{kind} file {path} {problem}")
        return
    try:
        with _open_xml(path) as f:
            ET.parse(f)
    except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
        raise SumoError(f"{kind} file {path} is not well-formed XML: {exc}") from exc
    except OSError as exc:
        raise SumoError(f"{kind} file {path} cannot be read: {exc.strerror or exc}") from exc


class _NetDefectError(Exception):
    """A defect :class:`_NetChecker` found in a net file (the message completes "net file
    PATH ...")."""


def _shape_defect(text: str, min_points: int) -> str | None:
    """What is wrong with a SUMO shape (``"x,y[,z] x,y[,z] ..."`` in m), or None."""
    points = text.split()
    if len(points) < min_points:
        return f"has {len(points)} point(s), needs at least {min_points}"
    for point in points:
        coords = point.split(",")
        try:
            values = [float(c) for c in coords]
        except ValueError:
            values = []
        if len(coords) not in (2, 3) or len(values) != len(coords):
            return f"has point {point!r} (expected x,y or x,y,z numbers)"
        if not all(math.isfinite(v) for v in values):
            return f"has a non-finite point {point!r}"
    return None


class _NetChecker:
    """Streaming (expat) check of a .net.xml: the elements and attributes that sumolib and
    SUMO need to read a net, with the line of the first defect."""

    # (element, attribute) that must be numbers; (element, attribute) that must be indices.
    FLOATS = (
        ("lane", "speed"),
        ("lane", "length"),
        ("lane", "width"),
        ("junction", "x"),
        ("junction", "y"),
    )
    INDICES = (
        ("lane", "index"),
        ("connection", "fromLane"),
        ("connection", "toLane"),
        ("connection", "linkIndex"),
        ("request", "index"),
    )
    MAY_BE_EMPTY = ("incLanes", "intLanes")
    JUNCTION_EDGES = ("internal", "crossing", "walkingarea")

    def __init__(self) -> None:
        self.parser = expat.ParserCreate()
        self.parser.StartElementHandler = self.start
        self.parser.EndElementHandler = self.end
        self.depth = 0
        self.edge: str | None = None  # the <edge> being read
        self.lanes: dict[str, int] = {}  # lanes per edge id
        self.lane_ids: set[str] = set()
        self.edge_lines: dict[str, int] = {}
        self.connections: list[tuple[int, dict[str, str]]] = []
        self.edge_to: dict[str, str] = {}  # normal edge id -> its end junction
        self.with_internal: set[str] = set()  # junctions that have internal lanes
        self.problem: str | None = None  # the first defect found

    def fail(self, what: str, line: int | None = None) -> NoReturn:
        line = self.parser.CurrentLineNumber if line is None else line
        raise _NetDefectError(f"is not a valid SUMO net: line {line}: {what}")

    def start(self, name: str, attrs: dict[str, str]) -> None:
        """Check one element; the first defect is kept and the rest only parsed, so that a
        file that is not well-formed is reported as such whatever comes before the error."""
        self.depth += 1
        if self.problem is None:
            try:
                self.check(name, attrs)
            except _NetDefectError as exc:
                self.problem = str(exc)

    def check(self, name: str, attrs: dict[str, str]) -> None:
        if self.depth == 1:
            self.root(name, attrs)
            return
        ident = attrs.get("id", "")
        label = f"<{name} id={ident!r}>" if ident else f"<{name}>"
        required = {
            "edge": ("id",),
            "lane": ("id", "speed", "length", "shape"),
            "junction": ("id",),
            "connection": ("from", "to", "fromLane", "toLane", "dir", "state"),
            "location": ("netOffset", "convBoundary", "origBoundary", "projParameter"),
            "request": ("index", "foes", "response"),
        }.get(name, ())
        if name == "junction" and not ident.startswith(":"):
            required = ("id", "type", "x", "y", "incLanes", "intLanes")
        if name == "edge" and attrs.get("function") == "crossing":
            required = ("id", "crossingEdges")
        where = f" (in edge {self.edge!r})" if name == "lane" and self.edge else ""
        for key in required:  # lane lists may be empty, nothing else
            if key not in attrs or (key not in self.MAY_BE_EMPTY and not attrs[key].strip()):
                self.fail(f"{label}{where} has no {key!r}")
        for el, key in self.FLOATS:
            if el == name and key in attrs:
                try:
                    value = float(attrs[key])
                except ValueError:
                    value = math.nan
                if not math.isfinite(value) or (el == "lane" and value < 0):
                    need = "a number >= 0" if el == "lane" else "a number"
                    self.fail(f"{label}{where}: {key}={attrs[key]!r} is not {need}")
        for el, key in self.INDICES:
            if el == name and key in attrs and not attrs[key].strip().isdigit():
                self.fail(f"{label}{where}: {key}={attrs[key]!r} is not an index (0, 1, ...)")
        if name == "edge" and "priority" in attrs:
            try:
                int(attrs["priority"])
            except ValueError:
                self.fail(f"{label}: priority={attrs['priority']!r} is not an integer")
        if "shape" in attrs:
            defect = _shape_defect(attrs["shape"], 2 if name == "lane" else 0)
            if defect is not None:
                self.fail(f"{label}{where}: shape {defect}")
        if name == "edge":
            junction_edge = attrs.get("function", "normal") in self.JUNCTION_EDGES
            if junction_edge != ident.startswith(":"):  # SUMO segfaults on some of these
                self.fail(
                    f"{label}: junction edges (function internal, crossing or walkingarea) "
                    "and only they have ids starting with ':'"
                )
            if ident in self.edge_lines:
                self.fail(f"edge {ident!r} is defined twice (also line {self.edge_lines[ident]})")
            self.edge, self.lanes[ident] = ident, 0
            self.edge_lines[ident] = self.parser.CurrentLineNumber
            if attrs.get("function", "normal") == "normal":
                self.edge_to[ident] = attrs.get("to", "")
        elif name == "junction" and attrs.get("intLanes", "").strip():
            self.with_internal.add(ident)
        elif name == "lane" and self.edge is not None:
            self.lanes[self.edge] += 1
            self.lane_ids.add(ident)
        elif name == "connection":
            self.connections.append((self.parser.CurrentLineNumber, attrs))

    def root(self, name: str, attrs: dict[str, str]) -> None:
        if name != "net":
            raise _NetDefectError(f"is not a SUMO net: its root element is <{name}>, not <net>")
        parts = attrs.get("version", "").split(".")
        if len(parts) < 2 or not all(p.isdigit() for p in parts):
            self.fail(f"<net> has no valid 'version' (got {attrs.get('version', '')!r})")

    def end(self, name: str) -> None:
        self.depth -= 1
        if name == "edge":
            self.edge = None

    def finish(self) -> None:
        """Connections name existing edges, lane indices and via lanes."""
        for line, attrs in self.connections:
            for end, lane_key in (("from", "fromLane"), ("to", "toLane")):
                edge = attrs[end]
                if edge not in self.lanes:
                    self.fail(f"<connection> {end}={edge!r}: no such edge", line)
                if int(attrs[lane_key]) >= self.lanes[edge]:
                    self.fail(
                        f"<connection> {lane_key}={attrs[lane_key]}: edge {edge!r} has "
                        f"{self.lanes[edge]} lane(s)",
                        line,
                    )
            via = attrs.get("via", "")
            if via and via not in self.lane_ids:
                self.fail(f"<connection> via={via!r}: no such lane", line)
            src, dst = attrs["from"], attrs["to"]
            node = self.edge_to.get(src)
            if not via and dst in self.edge_to and node in self.with_internal:
                # SUMO 1.28 (libsumo and the sumo binary) segfaults on such a connection.
                self.fail(
                    f"<connection> from {src!r} to {dst!r} has no 'via' although junction "
                    f"{node!r} has internal lanes",
                    line,
                )


def net_file_problem(path: Path) -> str | None:
    """What makes ``path`` unusable as a SUMO net, worded to follow "net file PATH " (e.g. "is
    not well-formed XML: ..."), or None. Checks well-formedness (libsumo segfaults otherwise)
    and what sumolib and SUMO need: a <net> root with a version, ids on edges, lanes and
    junctions, numeric lane speeds [m/s] and lengths [m], lane shapes of >= 2 finite points,
    and connections between existing lanes, through a junction lane where the junction has
    them (SUMO segfaults on a net without a version or on such a connection without one).
    SUMO still reports other semantic errors itself."""
    checker = _NetChecker()
    try:
        if path.stat().st_size == 0:
            return "is empty"
        with _open_xml(path) as f:
            checker.parser.ParseFile(f)
        if checker.problem is not None:
            return checker.problem
        checker.finish()
    except _NetDefectError as exc:
        return str(exc)
    except expat.ExpatError as exc:
        return f"is not well-formed XML: {exc}"
    except (OSError, EOFError) as exc:
        return f"cannot be read: {getattr(exc, 'strerror', None) or exc}"
    return None


def _sumocfg_inputs(cfg: Path) -> list[tuple[Path, str]]:
    """Net, route and additional files named in a .sumocfg (relative to its folder)."""
    root = ET.parse(cfg).getroot()
    found: list[tuple[Path, str]] = []
    for key, kind in (("net-file", "net"), ("route-files", "route"), ("additional-files", "add")):
        for el in root.iter(key):
            for name in (el.get("value") or "").split(","):
                if name.strip():
                    found.append((cfg.parent / name.strip(), kind))
    return found


@dataclass(frozen=True)
class SumoRun:
    """What to start: either ``net`` (+ ``routes``, ``additional``) or a user's ``sumocfg``."""

    net: Path | None = None
    routes: Sequence[Path] = ()
    additional: Sequence[Path] = ()
    sumocfg: Path | None = None
    step_length_s: float = STEP_S
    seed: int = 1
    gui: bool = False
    extra_options: Sequence[str] = field(default_factory=tuple)

    def inputs(self) -> list[tuple[Path, str]]:
        if self.sumocfg is not None:
            check_xml_file(self.sumocfg, "sumocfg")
            files = _sumocfg_inputs(self.sumocfg)
        else:
            if self.net is None:
                raise SumoError("no net given (need a net file or a .sumocfg)")
            files = [(self.net, "net")]
        files += [(Path(r), "route") for r in self.routes]
        files += [(Path(a), "additional") for a in self.additional]
        return files

    def command(self, error_log: Path) -> list[str]:
        binary = sumo_binary("sumo-gui" if self.gui else "sumo")
        cmd = [binary]
        if self.sumocfg is not None:
            cmd += ["-c", str(self.sumocfg)]
        else:
            assert self.net is not None
            cmd += ["-n", str(self.net)]
        if self.routes:
            cmd += ["-r", ",".join(str(r) for r in self.routes)]
        if self.additional:
            cmd += ["-a", ",".join(str(a) for a in self.additional)]
        cmd += ["--step-length", repr(self.step_length_s), "--seed", str(self.seed)]
        cmd += [*BASE_OPTIONS, "--error-log", str(error_log), *self.extra_options]
        if self.gui:
            cmd += ["--start", "true", "--quit-on-end", "true", "--delay", "10"]
        return cmd


def check_display() -> None:
    """SumoError if sumo-gui has no display to open: on Linux, neither ``DISPLAY`` nor
    ``WAYLAND_DISPLAY`` is set (sumo-gui would exit at once with "unable to open display")."""
    if not sys.platform.startswith("linux"):
        return
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"):
        return
    raise SumoError(
        "no display for sumo-gui (DISPLAY is not set); run without --gui or under xvfb-run"
    )


def _start(api: ModuleType, backend: BackendName, cmd: list[str]) -> None:
    """Start SUMO with ``cmd``. traci gets a free port of its own, so that a SUMO that exits
    at start-up fails once (traci retries on 60 more ports otherwise, a launch a second)."""
    if backend == "traci":
        api.start(cmd, port=int(api.getFreeSocketPort()))
    else:
        api.start(cmd)


def _replay_error(cmd: Sequence[str]) -> str:
    """libsumo only prints start-up errors to stderr (its --error-log stays empty): re-run the
    same command with the ``sumo`` binary, which fails the same way, and return its first
    ``Error:`` line."""
    argv = [sumo_binary("sumo"), *cmd[1:], "--end", "0"]
    try:
        proc = subprocess.run(argv, capture_output=True, text=True, timeout=60, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return ""
    for line in (proc.stderr + proc.stdout).splitlines():
        if line.startswith("Error"):
            return line.strip()
    return ""


class Simulation:
    """A running SUMO simulation (context manager). ``api`` is the libsumo or traci module."""

    def __init__(self, run: SumoRun, backend: BackendName = "libsumo") -> None:
        if run.gui:
            check_display()
        for path, kind in run.inputs():
            check_xml_file(path, kind)
        self.api = load_api(backend)
        self.backend = backend
        self.errors = traci_exceptions(self.api)
        if backend == "libsumo" and self.api.simulation.isLoaded():
            raise SumoError(
                "a libsumo simulation is already running in this process (one per process)"
            )
        self._tmp = tempfile.TemporaryDirectory(prefix="iwb-sumo-")
        self.error_log = Path(self._tmp.name) / "errors.txt"
        cmd = run.command(self.error_log)
        try:
            _start(self.api, backend, cmd)
        except self.errors as exc:
            replay = replace(run, gui=False).command(self.error_log)  # sumo's options
            msg = self.sumo_error_line() or _replay_error(replay)
            if not msg and run.gui:
                msg = "sumo-gui exited before traci could connect (its own message is above)"
            msg = msg or str(exc)
            self._tmp.cleanup()
            # libsumo stays "loaded" after a failed start; close whatever half-started.
            with contextlib.suppress(Exception):
                self.api.close()
            raise SumoError(f"SUMO failed to start: {msg}") from exc
        self.closed = False
        self._listeners: list[int] = []
        self._key = simulation_key(self.api)

    def sumo_error_line(self) -> str:
        """SUMO's first ``Error:`` line of this run, or ''."""
        if not self.error_log.exists():
            return ""
        for line in self.error_log.read_text(errors="replace").splitlines():
            if line.startswith("Error"):
                return line.strip()
        return ""

    def add_step_listener(self, listener: Any) -> int:
        """Register a StepListener; it is removed again when the simulation closes (libsumo
        and traci keep listeners in a module-global manager across start/close)."""
        listener_id = int(self.api.addStepListener(listener))
        self._listeners.append(listener_id)
        return listener_id

    def step(self) -> None:
        try:
            self.api.simulationStep()
        except self.errors as exc:
            raise SumoError(f"SUMO step failed: {self.sumo_error_line() or exc}") from exc

    @property
    def time_s(self) -> float:
        return float(self.api.simulation.getTime())

    def close(self) -> None:
        if not self.closed:
            self.closed = True
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # listeners that finished are already gone
                for listener_id in self._listeners:
                    self.api.removeStepListener(listener_id)
            DRIVERS.pop(self._key, None)  # its vehicles are driven by no one any more
            try:
                self.api.close()
            except self.errors:
                pass
            finally:
                self._tmp.cleanup()

    def __enter__(self) -> Simulation:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
