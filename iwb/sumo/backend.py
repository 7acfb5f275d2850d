"""Starting and stopping SUMO through libsumo or traci (docs/sumo.md sections 4-5).

Together with the rest of ``iwb.sumo`` this is the only code that touches libsumo/traci; the
predictor in ``iwb.core`` never does. Both modules expose the same API (``vehicle``, ``person``,
``simulation``, ``addStepListener``); the plug-in receives whichever the user runs.

SUMO failure modes handled here, each turned into a one-line :class:`SumoError`:
- missing input file, or one that is not well-formed XML (libsumo *segfaults* on a net that is
  not well-formed XML, so every input is parsed before SUMO sees it);
- a SUMO start-up error (unknown node, bad route...): SUMO's own first ``Error:`` line, read
  back from ``--error-log``;
- a second libsumo simulation in one process (libsumo would silently replace the first).
"""

from __future__ import annotations

import contextlib
import importlib
import os
import shutil
import subprocess
import tempfile
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any, Literal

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


def sumo_home() -> str:
    """SUMO_HOME of the pip-installed ``eclipse-sumo`` (or the environment's, if set)."""
    env = os.environ.get("SUMO_HOME")
    if env:
        return env
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:  # pragma: no cover - depends on the installation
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


def check_xml_file(path: Path, kind: str) -> None:
    """Raise SumoError unless ``path`` exists and is well-formed XML."""
    if not path.exists():
        raise SumoError(f"{kind} file not found: {path}")
    try:
        ET.parse(path)
    except ET.ParseError as exc:
        raise SumoError(f"{kind} file {path} is not well-formed XML: {exc}") from exc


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
            self.api.start(cmd)
        except self.errors as exc:
            msg = self.sumo_error_line() or _replay_error(cmd) or str(exc)
            self._tmp.cleanup()
            # libsumo stays "loaded" after a failed start; close whatever half-started.
            with contextlib.suppress(Exception):
                self.api.close()
            raise SumoError(f"SUMO failed to start: {msg}") from exc
        self.closed = False
        self._listeners: list[int] = []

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
