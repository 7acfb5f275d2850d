"""The small scenario file the batch and scenario tests share (2 speeds x 2 sides)."""

from __future__ import annotations

from pathlib import Path

TINY = """
name = "tiny"
net = "straight"
route = ["WM", "ME"]
profile = "sumo_ego"
controllers = ["iwb", "none"]
t_end_s = 7.0

[case]
conflict_s_m = 260.0
ttc_s = 4.0
ped_speed_mps = 1.5

[grid]
car_speed_kmh = [20, 50]
ped_side = ["right", "left"]
"""
TINY_ONE_SIDE = TINY.replace('ped_side = ["right", "left"]\n', "")
"""The same with the pedestrian from the right only (2 cases)."""


def write(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` (creating its folder); returns the path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path
