"""Where the project's data folders live: ``sumo_nets/``, ``scenarios/`` and ``results/``.

Package data (the vehicle profiles) is read through :mod:`importlib.resources` and works in any
installation. The data folders belong to a project checkout, found in this order: the folder
named by the environment variable ``IWB_HOME``; the source checkout this package was imported
from (an editable install, as ``make`` sets up); the current working directory.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Literal

ProjectDir = Literal["sumo_nets", "scenarios", "results"]
HOME_ENV = "IWB_HOME"


def project_root() -> Path:
    """The project checkout holding ``sumo_nets/``, ``scenarios/`` and ``results/``."""
    env = os.environ.get(HOME_ENV)
    if env:
        return Path(env).resolve()
    checkout = Path(__file__).resolve().parent.parent
    if (checkout / "sumo_nets").is_dir() and (checkout / "scenarios").is_dir():
        return checkout
    return Path.cwd()


def project_dir(name: ProjectDir) -> Path:
    """``project_root() / name`` (may not exist yet, e.g. ``results``)."""
    return project_root() / name
