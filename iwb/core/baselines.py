"""Simpler AEB logic to compare IWB against on the same cases, and scripted braking.

The two baselines brake fully (the plug-in's brake model) once triggered and hold it until
standstill, like IWB; both see the same pedestrian states and refuse the same inputs
(:func:`iwb.core.state.check_step_inputs`: ego above ``limits.v_max_mps``, pedestrian speeds
above the bound, duplicate ids).

- :class:`TTCController`: classic time-to-collision AEB. Car and pedestrians are extrapolated
  at constant velocity (the car along its current arc at constant speed, ax = 0); the time of
  the first predicted contact (distcarped < 0) is the TTC; brake when TTC < ``threshold_s``.
- :class:`RSSController`: an Autoware-style stop rule. A pedestrian is an obstacle on the path
  when it is ahead of the front bumper inside the car's corridor (|lateral| <= half width +
  r_p); brake when the gap to the nearest such obstacle falls below
  ``v t_response + v^2 / (2 |a_min|) + offset`` (Autoware defaults 1.0 s, 3 m/s^2, 2 m).
- :class:`BrakeFromTime`: full braking from a given simulation time on (the ``oracle`` of
  the sudden-change experiments, and the calibration's braking tests).
"""

from __future__ import annotations

import dataclasses
import math
from abc import abstractmethod
from collections.abc import Hashable, Sequence

import numpy as np

from iwb.core.controller import check_compiled
from iwb.core.decision import BoolArray, Controller, Decision, Latch
from iwb.core.derived import derive
from iwb.core.kinematics import grid_points
from iwb.core.modules import check, predict_warning
from iwb.core.params import STEP_S, TIME_EPS_S, Geometry, IWBConfig, VehicleProfile
from iwb.core.path import PathAhead
from iwb.core.perception import Percept
from iwb.core.state import (
    PED_V,
    PED_X,
    PED_Y,
    EgoState,
    FloatArray,
    check_step_inputs,
    ped_speed_limit,
)


class _Latched(Controller):
    """A baseline that brakes fully from its trigger on until standstill (:class:`Latch`)."""

    def __init__(self, profile: VehicleProfile, config: IWBConfig) -> None:
        self.profile, self.config = profile, config
        self._vp_limit_mps = ped_speed_limit(config.vp_max_mps)
        self.latch = Latch(config.standstill_mps)

    @property
    def latched(self) -> bool:
        """The automatic brake is latched on."""
        return self.latch.on

    def _check(self, ego: EgoState, percept: Percept) -> FloatArray:
        """The inputs, checked as IWBController checks them (StateError)."""
        v_max = self.profile.limits.v_max_mps
        return check_step_inputs(ego, percept.peds, percept.ped_ids, v_max, self._vp_limit_mps)

    def reset(self) -> None:
        self.latch.reset()

    def fit_footprint(self, geometry: Geometry) -> None:
        """Predict with the vehicle's real footprint (:meth:`Controller.fit_footprint`)."""
        self.profile = dataclasses.replace(self.profile, geometry=geometry)

    def brake_needed(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> bool:
        """Whether a pedestrian triggers at the moving ``ego`` (no latch update)."""
        trig = self._triggers(ego, percept)
        return ego.v > self.config.standstill_mps and bool(trig.any())

    @abstractmethod
    def _triggers(self, ego: EgoState, percept: Percept) -> BoolArray:
        """Per pedestrian: whether it triggers the baseline at ``ego`` (inputs checked)."""

    def decide(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> Decision:
        return self._decide(ego, self._triggers(ego, percept), percept.ped_ids)

    def _decide(self, ego: EgoState, trig: BoolArray, ids: Sequence[Hashable] | None) -> Decision:
        """The decision for this step's per-pedestrian triggers ``trig``; the first one
        triggering is the trigger."""
        self.latch.clear_if_standing(ego.v)
        onset = self.latch.onset(bool(trig.any()), ego.v)
        return Decision.flags(
            trig.shape[0],
            braking=self.latch.on,
            brake_onset=onset,
            on=trig,
            trigger=int(np.flatnonzero(trig)[0]) if onset else None,
            ped_ids=ids,
            a_exp_mps2=-self.profile.brake_model.peak_decel_mps2,
        )


class TTCController(_Latched):
    """Full braking when the time to the first predicted contact drops below ``threshold_s``."""

    def __init__(
        self, profile: VehicleProfile, config: IWBConfig, threshold_s: float = 1.5
    ) -> None:
        if not (math.isfinite(threshold_s) and threshold_s > 0):
            raise ValueError(f"TTC threshold must be > 0 s, got {threshold_s!r}")
        self.threshold_s = threshold_s
        super().__init__(profile, config)

    def _triggers(self, ego: EgoState, percept: Percept) -> BoolArray:
        """Pedestrians whose predicted contact (steady speed, current arc) comes within the
        threshold."""
        arr = self._check(ego, percept)
        trig = np.zeros(arr.shape[0], dtype=np.bool_)
        if arr.shape[0]:
            cfg = self.config
            d = derive(self.profile, cfg, ego.v, ego.ay)
            k = np.arange(grid_points(self.threshold_s, cfg.ts_s)) * cfg.ts_s
            steady = dataclasses.replace(ego, ax=0.0)
            pred, g = predict_warning(steady, d, k), self.profile.geometry
            # Only pedestrians that can reach the car within the threshold, each at its own
            # constant speed (the prediction's own model, so no decision changes).
            t = self.threshold_s
            reach = ego.v * t + math.hypot(max(g.front_m, g.rear_m), g.half_width_m) + cfg.r_p_m
            dist = np.hypot(arr[:, PED_X] - ego.x, arr[:, PED_Y] - ego.y)
            cand = np.flatnonzero(dist <= reach + arr[:, PED_V] * t + 1e-6)
            if cfg.kernel_enabled:
                res = check_compiled(pred, arr, cand, g, cfg.r_p_m, 0.0)
            else:
                res = check(pred, arr[cand], g, cfg.r_p_m, 0.0)
            trig[cand] = res.t_hit_s < t
        return trig


class RSSController(_Latched):
    """Autoware-style: brake when the gap to a pedestrian in the path is below the stopping
    gap ``v t_response + v^2 / (2 a_min) + offset``."""

    def __init__(
        self,
        profile: VehicleProfile,
        config: IWBConfig,
        t_response_s: float = 1.0,
        a_min_mps2: float = 3.0,
        offset_m: float = 2.0,
    ) -> None:
        self.t_response_s, self.a_min_mps2, self.offset_m = t_response_s, a_min_mps2, offset_m
        super().__init__(profile, config)

    def _triggers(self, ego: EgoState, percept: Percept) -> BoolArray:
        """Pedestrians in the path band nearer than the stopping gap."""
        arr = self._check(ego, percept)
        g, r_p = self.profile.geometry, self.config.r_p_m
        c, s = math.cos(ego.psi), math.sin(ego.psi)
        dx, dy = arr[:, PED_X] - ego.x, arr[:, PED_Y] - ego.y
        ahead = dx * c + dy * s - g.front_m
        lateral = dy * c - dx * s
        in_path = (ahead > -r_p) & (np.abs(lateral) <= g.half_width_m + r_p)
        gap = ahead - r_p
        need = ego.v * self.t_response_s + ego.v * ego.v / (2.0 * self.a_min_mps2) + self.offset_m
        return np.asarray(in_path & (gap < need), dtype=np.bool_)

    def observe_range_m(self, ego: EgoState) -> float:
        """Distance [m] from the CoM beyond which no pedestrian can trigger: the far corner of
        the in-path band up to the stopping gap (a pedestrian's speed plays no part)."""
        g, r_p = self.profile.geometry, self.config.r_p_m
        need = ego.v * self.t_response_s + ego.v * ego.v / (2.0 * self.a_min_mps2) + self.offset_m
        return math.hypot(g.front_m + need + 2.0 * r_p, g.half_width_m + r_p)


class BrakeFromTime(Controller):
    """Full automatic braking from simulation time ``t_s`` on (the 'oracle'); one step is
    ``ts_s`` (the first call is the step ending at ``ts_s``)."""

    def __init__(self, t_s: float, ts_s: float = STEP_S) -> None:
        self.t_s, self.ts_s, self.n = t_s, ts_s, 0

    def reset(self) -> None:
        self.n = 0

    def decide(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> Decision:
        self.n += 1
        on = self.n * self.ts_s >= self.t_s - TIME_EPS_S
        onset = on and (self.n - 1) * self.ts_s < self.t_s - TIME_EPS_S
        return Decision.flags(len(percept.peds), braking=on, brake_onset=onset, active=on)

    def brake_needed(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> bool:
        """Never for a state: its onset is a time (a car it stopped is not handed back)."""
        return False
