"""``iwb-sumo``: SUMO with IWB as a device (docs/native.md)."""

from __future__ import annotations

import sys


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``iwb-sumo`` (being built)."""
    sys.stderr.write("iwb-sumo: not built yet\n")
    return 2
