"""The stateful IWB controller: Information -> Warning -> Braking every step, brake latched
until standstill (docs/model.md sections 6-8; thesis 3.2-3.3)."""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence

import numpy as np
import numpy.typing as npt

from iwb.core import kernels
from iwb.core.decision import BoolArray, Decision
from iwb.core.derived import Derived, derive
from iwb.core.information import InfoResult, SoundInformation, ThesisInformation
from iwb.core.kinematics import grid_points
from iwb.core.modules import check, predict_braking, predict_warning
from iwb.core.params import IWBConfig, VehicleProfile, load_profile
from iwb.core.state import EgoState, FloatArray, check_pedestrians


class IWBController:
    """IWB for one ego and any number of pedestrians.

    ``step(ego, peds)`` takes the ego state at its centre of mass and a (N, 4) array of
    pedestrian states [x m, y m, phi rad, vp m/s] in the same world frame, and returns a
    :class:`Decision`. Call it once per ``config.ts_s``.
    """

    def __init__(
        self, profile: VehicleProfile | None = None, config: IWBConfig | None = None
    ) -> None:
        self.profile = profile if profile is not None else load_profile()
        self.config = config if config is not None else IWBConfig()
        self.info_module: SoundInformation | ThesisInformation
        if self.config.information_mode == "sound":
            self.info_module = SoundInformation(self.profile, self.config)
        else:
            self.info_module = ThesisInformation(self.profile, self.config)
        self._k: FloatArray = np.zeros(0)
        self._poses: FloatArray = np.zeros((0, 6))
        self._fast = self.config.kernel_enabled
        self.reset()

    def reset(self) -> None:
        """Forget the latch and the held Information results (start of a new run)."""
        self.latched = False
        self.steps = 0
        self._held_info: dict[Hashable, tuple[bool, float]] = {}

    def _grid(self, t_f_s: float) -> FloatArray:
        ts = self.config.ts_s
        n = grid_points(t_f_s, ts)
        if self._k.shape[0] < n:
            self._k = np.arange(int(n * 1.5) + 1) * ts
        return self._k[:n]

    def _information(
        self, ego: EgoState, d: Derived, peds: FloatArray, ped_ids: Sequence[Hashable] | None
    ) -> InfoResult:
        period = self.config.information_period_steps
        if period == 1:
            return self.info_module.evaluate(ego.x, ego.y, ego.psi, ego.v, peds, d.t_f_s)
        ids: Sequence[Hashable] = list(range(peds.shape[0])) if ped_ids is None else ped_ids
        fresh = self.steps % period == 0
        todo = np.arange(peds.shape[0])
        if not fresh:
            todo = np.array(
                [i for i, pid in enumerate(ids) if pid not in self._held_info], dtype=np.int64
            )
        on = np.zeros(peds.shape[0], dtype=np.bool_)
        t_on = np.full(peds.shape[0], math.inf)
        if todo.size:
            res = self.info_module.evaluate(ego.x, ego.y, ego.psi, ego.v, peds[todo, :2], d.t_f_s)
            on[todo], t_on[todo] = res.on, res.t_on_s
        if fresh:
            self._held_info = {}
        evaluated = set(todo.tolist())
        for i, pid in enumerate(ids):
            if i in evaluated:
                self._held_info[pid] = (bool(on[i]), float(t_on[i]))
            else:
                on[i], t_on[i] = self._held_info[pid]
        return InfoResult(on, t_on)

    def _warn_brake_kernel(
        self,
        ego: EgoState,
        d: Derived,
        peds: FloatArray,
        cand: npt.NDArray[np.int64],
        warn_on: BoolArray,
        brake_on: BoolArray,
    ) -> tuple[float, float, float, int | None]:
        """Warning then Braking with the compiled kernel (same results as the numpy path)."""
        cfg, g = self.config, self.profile.geometry
        n_k = grid_points(d.t_f_s, cfg.ts_s)
        if self._poses.shape[0] < n_k:
            self._poses = np.empty((int(n_k * 1.5) + 1, 6))
        min_d, t_min, brake_min, trig = kernels.warn_brake(
            ego.x,
            ego.y,
            ego.psi,
            ego.v,
            ego.ax,
            d.a_exp_mps2,
            cfg.reaction_steps * cfg.ts_s,
            d.radius_m,
            d.turn_sign,
            cfg.ts_s,
            n_k,
            peds,
            cand,
            g.front_m,
            g.rear_m,
            g.half_width_m,
            cfg.r_p_m,
            d.margin_m,
            self._poses,
            warn_on,
            brake_on,
        )
        return min_d, t_min, brake_min, (None if trig < 0 else int(trig))

    def step(
        self,
        ego: EgoState,
        peds: npt.ArrayLike,
        ped_ids: Sequence[Hashable] | None = None,
    ) -> Decision:
        """One IWB step (docs/model.md sections 6-8). Raises StateError on non-finite input."""
        arr = check_pedestrians(peds)
        n = arr.shape[0]
        if ped_ids is not None and len(ped_ids) != n:
            raise ValueError(f"{len(ped_ids)} pedestrian ids for {n} pedestrian states")
        cfg, prof = self.config, self.profile
        d = derive(prof, cfg, ego.v, ego.ay)
        if self.latched and ego.v <= cfg.standstill_mps:
            self.latched = False  # thesis 3.3: the latch holds until the car stands still
        info_on = np.zeros(n, dtype=np.bool_)
        warn_on = np.zeros(n, dtype=np.bool_)
        brake_on = np.zeros(n, dtype=np.bool_)
        min_d = t_min = brake_min = math.inf
        trigger: int | None = None
        if n:
            info_on = self._information(ego, d, arr, ped_ids).on
        cand = np.flatnonzero(info_on)
        if cand.size and self._fast:
            min_d, t_min, brake_min, trigger = self._warn_brake_kernel(
                ego, d, arr, cand, warn_on, brake_on
            )
        elif cand.size:
            k = self._grid(d.t_f_s)
            warn = check(
                predict_warning(ego, d, k), arr[cand], prof.geometry, cfg.r_p_m, d.margin_m
            )
            j = int(np.argmin(warn.min_distance_m))
            min_d, t_min = float(warn.min_distance_m[j]), float(warn.t_min_s[j])
            warn_on[cand] = warn.hit
            cand = cand[warn.hit]
            if cand.size:
                t_d = cfg.reaction_steps * cfg.ts_s
                brk = check(
                    predict_braking(ego, d, k, t_d), arr[cand], prof.geometry, cfg.r_p_m, d.margin_m
                )
                brake_on[cand] = brk.hit
                brake_min = float(brk.min_distance_m.min())
                if brk.hit.any():
                    trig = np.flatnonzero(brk.hit)
                    trigger = int(cand[trig[np.argmin(brk.min_distance_m[trig])]])
        onset = trigger is not None and not self.latched and ego.v > cfg.standstill_mps
        if onset:
            self.latched = True
        self.steps += 1
        return Decision(
            information=bool(info_on.any()),
            warning=bool(warn_on.any()),
            braking=self.latched,
            brake_onset=onset,
            trigger=trigger if onset else None,
            trigger_id=(trigger if ped_ids is None else ped_ids[trigger])
            if onset and trigger is not None
            else None,
            t_f_s=d.t_f_s,
            a_exp_mps2=d.a_exp_mps2,
            min_distance_m=min_d,
            t_min_s=t_min,
            brake_min_distance_m=brake_min,
            info=info_on,
            warn=warn_on,
            brake=brake_on,
        )
