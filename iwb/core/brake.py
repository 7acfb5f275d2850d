"""The ego's brake actuator (docs/model.md section 9.1): SUMO has no brake dynamics, so the plug-in
models them. A jerk-limited ramp to the peak deceleration, capped by a friction circle
a_long <= sqrt(a_peak^2 - ay^2), held until standstill. Pure; shared by SUMO and the tests."""

from __future__ import annotations

import math

from iwb.core.params import BrakeModel


class BrakeActuator:
    """Deceleration magnitude [m/s^2, >= 0] applied over each step of length ``ts_s``."""

    def __init__(self, model: BrakeModel, ts_s: float) -> None:
        self.model = model
        self.ts_s = ts_s
        self.decel_mps2 = 0.0

    def reset(self) -> None:
        self.decel_mps2 = 0.0

    def grip_limit_mps2(self, ay_mps2: float) -> float:
        """Longitudinal deceleration [m/s^2] the tyres allow at lateral acceleration ay."""
        peak = self.model.peak_decel_mps2
        return math.sqrt(max(peak * peak - ay_mps2 * ay_mps2, 0.0))

    def step(self, engaged: bool, ay_mps2: float = 0.0) -> float:
        """Advance one step: ramp up at the jerk limit while engaged, release at once otherwise.
        Returns the deceleration to apply during this step."""
        if not engaged:
            self.decel_mps2 = 0.0
        else:
            ramp = self.decel_mps2 + self.model.jerk_mps3 * self.ts_s
            self.decel_mps2 = min(ramp, self.grip_limit_mps2(ay_mps2))
        return self.decel_mps2


def speed_after(v_mps: float, decel_mps2: float, ts_s: float) -> tuple[float, float]:
    """Ballistic update of speed and travelled distance over one step at constant deceleration,
    never reversing. Returns (v_next m/s, ds m)."""
    if decel_mps2 <= 0.0:
        return v_mps, v_mps * ts_s
    t = min(ts_s, v_mps / decel_mps2)
    return max(v_mps - decel_mps2 * ts_s, 0.0), v_mps * t - 0.5 * decel_mps2 * t * t
