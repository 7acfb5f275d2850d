"""Scripted pedestrians as data: piecewise walking legs with exact positions (no SUMO).

The SUMO adapter (:class:`iwb.sumo.adapter.ScriptedPedestrians`) puts them into a simulation;
scenarios (:mod:`iwb.cases`) build them for each case.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from iwb.core.params import ConfigError


@dataclass(frozen=True, slots=True)
class Leg:
    """From ``t_start_s`` on, walk in direction ``heading_rad`` (CCW from +x) at ``speed_mps``,
    changing speed at ``accel_mps2`` (never below 0) until the next leg."""

    t_start_s: float
    speed_mps: float
    heading_rad: float
    accel_mps2: float = 0.0


@dataclass(frozen=True, slots=True)
class PedestrianScript:
    """A scripted pedestrian: stands at (x0_m, y0_m) until the first leg starts, then follows
    piecewise-constant speed and direction (legs sorted by start time). ``radius_m`` is the
    disc used for contact (None: the controller's r_p)."""

    pid: str
    x0_m: float
    y0_m: float
    legs: tuple[Leg, ...]
    radius_m: float | None = None

    def __post_init__(self) -> None:
        vals = [self.x0_m, self.y0_m]
        for leg in self.legs:
            vals += [leg.t_start_s, leg.speed_mps, leg.heading_rad, leg.accel_mps2]
        if not all(math.isfinite(v) for v in vals):
            raise ConfigError(f"pedestrian '{self.pid}': non-finite start or leg value")
        if not self.legs:
            raise ConfigError(f"pedestrian '{self.pid}': needs at least one leg")
        starts = [leg.t_start_s for leg in self.legs]
        if starts != sorted(starts):
            raise ConfigError(f"pedestrian '{self.pid}': legs must be sorted by t_start_s")
        if any(leg.speed_mps < 0 for leg in self.legs):
            raise ConfigError(f"pedestrian '{self.pid}': negative leg speed")

    def state(self, t_s: float) -> tuple[float, float, float, float]:
        """(x m, y m, heading rad, speed m/s) at time t_s, exactly (piecewise, constant
        acceleration within a leg)."""
        x, y = self.x0_m, self.y0_m
        heading, speed = self.legs[0].heading_rad, 0.0
        for i, leg in enumerate(self.legs):
            if t_s <= leg.t_start_s:
                break
            end = self.legs[i + 1].t_start_s if i + 1 < len(self.legs) else math.inf
            dt = min(t_s, end) - leg.t_start_s
            a, v0 = leg.accel_mps2, leg.speed_mps
            dt_move = min(dt, v0 / -a) if a < 0 else dt  # decelerating: stops at v0 / |a|
            dist = v0 * dt_move + 0.5 * a * dt_move * dt_move
            x += dist * math.cos(leg.heading_rad)
            y += dist * math.sin(leg.heading_rad)
            heading, speed = leg.heading_rad, max(v0 + a * dt_move, 0.0)
        return x, y, heading, speed
