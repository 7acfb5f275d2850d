"""``iwb-sumo``: SUMO with IWB as a device (docs/native.md).

    iwb-sumo -c my.sumocfg --device.iwb.probability 0.25 --device.iwb.file iwb.xml
    iwb-sumo -c my.sumocfg --gui --device.iwb.explicit ego --device.iwb.draw
    python $SUMO_HOME/tools/runSeeds.py -a iwb-sumo -k my.sumocfg --seeds 1:4

Every option ``iwb-sumo`` does not own (:mod:`iwb.native.options`) goes to SUMO unchanged, in
its order. The step length: IWB's controller runs every 0.01 s, so ``--step-length`` must be
0.01 or absent (then it is set, with one line saying so when the configuration had another).
libsumo runs past ``--end`` if asked to step; ``iwb-sumo`` stops there. Outputs honour
``--output-prefix`` as SUMO's do (the prefix goes before the file's name). Every error is one
line on stderr and exit status 2 (a crash of SUMO mid-run: 3, after writing what was
gathered).
"""

from __future__ import annotations

import contextlib
import logging
import math
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

from iwb.core.params import TIME_EPS_S, ConfigError
from iwb.core.state import StateError
from iwb.native import outputs
from iwb.native.device import IWBDevice
from iwb.native.options import CommandLine, OptionError, help_text, split
from iwb.native.params import loaded_files, read_params
from iwb.native.tables import output_format
from iwb.sumo.backend import SumoError, check_display, load_api, sumo_binary, traci_exceptions

STEP_S = 0.01
"""IWB's controller step [s] (:attr:`iwb.core.params.IWBConfig.ts_s`)."""
CONFIG_FLAGS = ("-c", "--configuration-file")
NOTICES_PER_KIND = 3
"""Notices of one kind printed before the rest are only counted."""


def _option(args: Sequence[str], *names: str) -> str | None:
    """The last value of a SUMO option in ``args`` (``--name value`` or ``--name=value``)."""
    found = None
    for i, arg in enumerate(args):
        for name in names:
            if arg == name and i + 1 < len(args):
                found = args[i + 1]
            elif arg.startswith(name + "="):
                found = arg.split("=", 1)[1]
    return found


def config_file(args: Sequence[str]) -> Path | None:
    """The .sumocfg of a SUMO command line (``-c FILE`` or a lone ``*.sumocfg``)."""
    given = _option(args, *CONFIG_FLAGS)
    if given is None:
        lone = [a for a in args if a.endswith(".sumocfg") and not a.startswith("-")]
        given = lone[-1] if lone else None
    return Path(given) if given else None


def _config_step(cfg: Path | None) -> str | None:
    """The step length written in ``cfg`` (None: none or unreadable; SUMO reports the
    latter itself)."""
    if cfg is None or not cfg.is_file():
        return None
    try:
        el = ET.parse(cfg).getroot().find("./time/step-length")
    except ET.ParseError:
        return None
    return el.get("value") if el is not None else None


def step_length_args(args: Sequence[str]) -> tuple[list[str], str | None]:
    """``args`` with IWB's step length; a notice line if the configuration's was replaced.
    OptionError for a ``--step-length`` other than 0.01 s."""
    given = _option(args, "--step-length")
    if given is not None:
        try:
            ok = abs(float(given) - STEP_S) <= TIME_EPS_S
        except ValueError:
            ok = False
        if not ok:
            raise OptionError(
                f"--step-length {given}: IWB's controller runs every {STEP_S:g} s; give "
                f"--step-length {STEP_S:g} or leave it out"
            )
        return list(args), None
    out = [*args, "--step-length", f"{STEP_S:g}"]
    cfg_step = _config_step(config_file(args))
    if cfg_step is not None and abs(float(cfg_step) - STEP_S) > TIME_EPS_S:
        return out, (
            f"iwb-sumo: step length {STEP_S:g} s (the configuration's {cfg_step} s replaced: "
            "IWB's controller runs every 0.01 s)"
        )
    return out, None


def _sumo_error(argv: Sequence[str]) -> str:
    """SUMO's own first error line for a command that libsumo failed to start (libsumo only
    says "Process Error"): the same command with the ``sumo`` binary, stopped at its first
    error or after 60 s."""
    try:
        proc = subprocess.run(
            [sumo_binary("sumo"), *argv[1:]],
            capture_output=True,
            text=True,
            timeout=60,
            check=False,
        )
    except (OSError, subprocess.TimeoutExpired):
        return ""
    for line in (proc.stderr + proc.stdout).splitlines():
        if line.startswith("Error"):
            return line.strip()
    return ""


def start(cmd: CommandLine, args: Sequence[str]) -> ModuleType:
    """Start sumo (libsumo) or sumo-gui (traci) with ``args``; SumoError with SUMO's line."""
    if cmd.gui:
        check_display()
        import traci

        api: ModuleType = traci
        argv = [sumo_binary("sumo-gui"), *args]
    else:
        api = load_api("libsumo")
        argv = [sumo_binary("sumo"), *args]
    try:
        if cmd.gui:
            api.start(argv, port=int(api.getFreeSocketPort()))
        else:
            api.start(argv)
    except traci_exceptions(api) as exc:
        line = "" if cmd.gui else _sumo_error(argv)
        raise SumoError(line or f"SUMO did not start: {exc}") from None
    return api


def prefixed(path: str, prefix: str) -> Path:
    """``path`` with SUMO's ``--output-prefix`` before its file name."""
    p = Path(path)
    return p.with_name(prefix + p.name) if prefix else p


class Notices(logging.Handler):
    """The plug-in's notices as SUMO prints its warnings (``Warning: ...`` on stderr), at
    most :data:`NOTICES_PER_KIND` of each kind (the text with its vehicle id taken out),
    the number left out at the end; none with SUMO's ``--no-warnings``."""

    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.kinds: dict[str, int] = {}

    def emit(self, record: logging.LogRecord) -> None:
        text = record.getMessage()
        kind = re.sub(r"'[^']*'", "'*'", text)
        seen = self.kinds[kind] = self.kinds.get(kind, 0) + 1
        if seen <= NOTICES_PER_KIND:
            print(f"Warning: iwb: {text}", file=sys.stderr)

    def left_out(self) -> int:
        return sum(max(0, n - NOTICES_PER_KIND) for n in self.kinds.values())


def _notices(args: Sequence[str]) -> Notices:
    log = logging.getLogger("iwb")
    log.propagate = False
    handler = Notices()
    quiet = "--no-warnings" in args or "-W" in args
    log.addHandler(logging.NullHandler() if quiet else handler)
    return handler


def run(cmd: CommandLine) -> int:
    """One simulation with the devices; the outputs written even if SUMO fails mid-run."""
    notices = _notices(cmd.sumo)
    for name, path in output_files(cmd).items():
        try:
            output_format(path)
        except ConfigError as exc:
            raise OptionError(f"--{name}: {exc}") from None
    args, notice = step_length_args(cmd.sumo)
    if notice:
        print(notice, file=sys.stderr)
    api = start(cmd, args)
    errors = traci_exceptions(api)
    status = 0
    try:
        opt = api.simulation.getOption
        files = loaded_files(opt("route-files")) + loaded_files(opt("additional-files"))
        params = read_params(files)
        ssm_wanted = cmd.ssm.selects or params.mentions("has.iwb-ssm.device")
        device = IWBDevice(
            api,
            cmd.device,
            cmd.ssm if ssm_wanted else None,
            int(opt("seed")),
            params,
            gui=cmd.gui,
        )
        prefix = str(opt("output-prefix"))
        end_s = float(api.simulation.getEndTime())
        api.addStepListener(device)
        try:
            _loop(api, end_s)
        except errors as exc:
            print(f"iwb-sumo: SUMO failed at t = {api_time(api):.2f} s: {exc}", file=sys.stderr)
            status = 3
        device.close()
        written = write_outputs(device, cmd, prefix)
        if notices.left_out():
            print(f"Warning: iwb: {notices.left_out()} more notices like these", file=sys.stderr)
        print(summary_line(device, written))
    finally:
        with contextlib.suppress(*errors):
            api.close()
    return status


def api_time(api: ModuleType) -> float:
    try:
        return float(api.simulation.getTime())
    except Exception:
        return math.nan


def _loop(api: ModuleType, end_s: float) -> None:
    """Step until nothing is left or ``end_s`` (SUMO's --end; < 0: none) is reached."""
    sim = api.simulation
    while sim.getMinExpectedNumber() > 0:
        if end_s >= 0 and float(sim.getTime()) >= end_s - TIME_EPS_S:
            break
        api.simulationStep()


def output_files(cmd: CommandLine) -> dict[str, str]:
    """The output files the options name (checked before SUMO starts)."""
    files = {
        "device.iwb.file": cmd.device.file,
        "device.iwb.contact-output": cmd.device.contact_output,
        "device.iwb-ssm.file": cmd.ssm.file,
    }
    return {k: v for k, v in files.items() if v}


def write_outputs(device: IWBDevice, cmd: CommandLine, prefix: str) -> list[Path]:
    """Every output the options ask for (:mod:`iwb.native.outputs`), with SUMO's prefix: the
    iwbinfo of each equipped vehicle, their contacts, the pedestrian SSM."""
    written: list[Path] = []
    d = cmd.device
    if d.file:
        rows = [
            outputs.iwbinfo_from(
                v, device.departures[v.vehicle_id], *device.equipped_names[v.vehicle_id]
            )
            for v in device.ended
        ]
        written.append(outputs.write_iwbinfo(prefixed(d.file, prefix), rows))
    if d.contact_output:
        written.append(
            outputs.write_collisions(prefixed(d.contact_output, prefix), device.contacts)
        )
    if device.observer is not None:
        ssm = device.observer.ssm
        assert isinstance(ssm, outputs.RecordingSSM)
        tracked = set(device.observer.dims)
        written.append(
            outputs.write_ssmlog(
                prefixed(cmd.ssm.file, prefix),
                ssm.encounters,
                ssm.spec,
                cmd.ssm.measures,
                egos=tracked,
                trajectories=ssm.trajectories if cmd.ssm.trajectories else None,
                global_measures=ssm.series if "BR" in cmd.ssm.measures else None,
                pet_speeds=ssm.pet_speeds,
            )
        )
    return written


def summary_line(device: IWBDevice, written: Sequence[Path]) -> str:
    """One line: vehicles equipped, activations, contacts, files written."""
    n = len(device.ended)
    acts = sum(len(v.outcome.activations) for v in device.ended)
    files = ", ".join(str(p) for p in written) or "no iwb outputs"
    return (
        f"iwb-sumo: {n} vehicle{'s' if n != 1 else ''} equipped, {acts} activation"
        f"{'s' if acts != 1 else ''}, {len(device.contacts)} contact"
        f"{'s' if len(device.contacts) != 1 else ''}; wrote {files}"
    )


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``iwb-sumo``."""
    try:
        cmd = split(sys.argv[1:] if argv is None else argv)
        if cmd.help:
            print(help_text())
            return 0
        return run(cmd)
    except (OptionError, ConfigError, SumoError, StateError, FileNotFoundError) as exc:
        text = " ".join(str(exc).split())
        print(f"iwb-sumo: {text}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
