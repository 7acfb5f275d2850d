"""The controller registry: every controller name is parsed here and nowhere else.

Scenario validation (``controllers = [...]``), :func:`iwb.sumo.plugin.attach` (``controller=``)
and the batch runs all go through :func:`check_name` and :func:`make_controller`.

Names: ``iwb`` (IWB with the sound Information region), ``iwb_thesis`` (IWB with the thesis's
Information polygons, thesis 3.2.1), ``iwb_route`` (IWB predicting Warning and Braking along
the route ahead, which the plug-in takes from SUMO; docs/model.md section 8.3), ``iwb_robust``
(IWB safe under bounded perception uncertainty; docs/sensing.md section 3), ``none`` (no
system: the unassisted driver), ``oracle``
(full braking from the pedestrian's sudden change on: the best any system could do, which
decides "physically unavoidable"), ``rss`` (the Autoware-style stop rule), ``ttc<T>`` (e.g.
``ttc1.5``: classic TTC AEB with threshold T seconds).
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable
from dataclasses import dataclass

from iwb.core.baselines import BrakeFromTime, RSSController, TTCController
from iwb.core.controller import IWBController
from iwb.core.decision import Controller, NullController
from iwb.core.params import ConfigError, IWBConfig, VehicleProfile
from iwb.core.robust import RobustIWBController


@dataclass(frozen=True, slots=True)
class RunContext:
    """What a controller may know about the run it is made for: ``t_change_s`` is the
    simulation time [s] of the pedestrian's sudden change (inf without one)."""

    t_change_s: float = math.inf


Factory = Callable[[VehicleProfile, IWBConfig, RunContext], Controller]


def _oracle(profile: VehicleProfile, config: IWBConfig, run: RunContext) -> Controller:
    t = run.t_change_s if math.isfinite(run.t_change_s) else config.ts_s
    return BrakeFromTime(t, config.ts_s)


CONTROLLERS: dict[str, Factory] = {
    "iwb": lambda p, c, r: IWBController(p, c),
    "none": lambda p, c, r: NullController(),
    "oracle": _oracle,
    "iwb_thesis": lambda p, c, r: IWBController(
        p, dataclasses.replace(c, information_mode="thesis")
    ),
    "rss": lambda p, c, r: RSSController(p, c),
    "iwb_route": lambda p, c, r: IWBController(p, dataclasses.replace(c, prediction="route")),
    "iwb_robust": lambda p, c, r: RobustIWBController(p, c),
}
"""Fixed names -> factories (profile, config, run context) -> controller."""
_TTC = re.compile(r"ttc(\d+(\.\d+)?)")
KNOWN = (*CONTROLLERS, "ttc<seconds>")
"""Every accepted name form, for messages."""


def _factory(name: str) -> Factory | None:
    if name in CONTROLLERS:
        return CONTROLLERS[name]
    m = _TTC.fullmatch(name)
    if m is None:
        return None
    threshold_s = float(m.group(1))
    return lambda p, c, r: TTCController(p, c, threshold_s)


def check_name(name: object) -> str:
    """``name`` if it names a controller; ConfigError listing the known names otherwise."""
    if not isinstance(name, str) or _factory(name) is None:
        raise ConfigError(f"unknown controller {name!r} (known: {', '.join(KNOWN)})")
    return name


def make_controller(
    name: str, profile: VehicleProfile, config: IWBConfig, run: RunContext | None = None
) -> Controller:
    """A fresh controller ``name`` for one run."""
    factory = _factory(check_name(name))
    assert factory is not None
    return factory(profile, config, run if run is not None else RunContext())
