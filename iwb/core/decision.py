"""One decision type for every controller: IWB, the baselines, scripted braking and none.

A controller is anything with ``step(ego, peds, ped_ids) -> Decision`` and ``reset()``
(:class:`Controller`); the plug-in, the batch runs and the tests depend on that alone. See
docs/model.md section 8 for what IWB fills in.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

from iwb.core.perception import Percept
from iwb.core.state import EgoState

if TYPE_CHECKING:
    from iwb.core.sensing import SensingSpec

BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True, slots=True)
class Decision:
    """What a controller decided this step.

    Flags: ``information``, ``warning`` (any pedestrian), ``braking`` (the automatic brake is
    commanded; latched until standstill) and ``brake_onset`` (it was triggered this step).
    ``trigger`` is the index (into this step's pedestrian array) of the pedestrian that
    triggered braking this step and ``trigger_id`` its id; None otherwise.
    ``t_f_s`` [s], ``a_exp_mps2`` [m/s^2, < 0]: this step's foresight time and the deceleration
    the controller expects of the brake (NaN when the controller has none).
    ``min_distance_m``/``t_min_s``: smallest predicted distcarped (Warning prediction) over the
    pedestrians whose Information is on, and when it occurs; inf when none is evaluated.
    ``brake_min_distance_m``: the same under the Braking prediction.
    Per-pedestrian flags ``info``, ``warn``, ``brake`` have shape (N,).
    """

    information: bool
    warning: bool
    braking: bool
    brake_onset: bool
    trigger: int | None
    trigger_id: Hashable | None
    t_f_s: float
    a_exp_mps2: float
    min_distance_m: float
    t_min_s: float
    brake_min_distance_m: float
    info: BoolArray
    warn: BoolArray
    brake: BoolArray

    @classmethod
    def flags(
        cls,
        n: int,
        *,
        braking: bool = False,
        brake_onset: bool = False,
        active: bool | None = None,
        on: BoolArray | None = None,
        trigger: int | None = None,
        trigger_id: Hashable | None = None,
        a_exp_mps2: float = math.nan,
    ) -> Decision:
        """A decision without predictions (baselines, scripted braking, no system): the same
        per-pedestrian flags ``on`` (default all False) for information, warning and brake;
        the overall information and warning flags are ``active`` (default ``on.any()``)."""
        flags = np.zeros(n, dtype=np.bool_) if on is None else on
        any_on = bool(flags.any()) if active is None else active
        return cls(
            information=any_on,
            warning=any_on,
            braking=braking,
            brake_onset=brake_onset,
            trigger=trigger,
            trigger_id=trigger_id,
            t_f_s=math.nan,
            a_exp_mps2=a_exp_mps2,
            min_distance_m=math.inf,
            t_min_s=math.inf,
            brake_min_distance_m=math.inf,
            info=flags,
            warn=flags,
            brake=flags,
        )


class Controller(Protocol):
    """What the plug-in and the runs need from a controller."""

    def step(
        self, ego: EgoState, peds: npt.ArrayLike, ped_ids: Sequence[Hashable] | None = None
    ) -> Decision:
        """Decide for this step; ``peds`` is (N, 4) [x m, y m, phi rad, vp m/s]."""
        ...

    def reset(self) -> None:
        """Forget all state (start of a new run)."""
        ...


@runtime_checkable
class RangeLimited(Protocol):
    """A controller that can say how far pedestrians can matter to it this step."""

    def observe_range_m(self, ego: EgoState) -> float:
        """Distance [m] from the CoM beyond which no pedestrian can change its decision."""
        ...


@runtime_checkable
class PerceptAware(Protocol):
    """A controller that takes the whole percept (tracks with covariances and ages) and the
    sensing spec's bounds (the robust IWB, or a probability observer around any controller)."""

    def step_percept(self, ego: EgoState, percept: Percept) -> Decision:
        """Decide for this step on what the perceive stage knows."""
        ...

    def assume(self, spec: SensingSpec) -> None:
        """Take the bounds of the sensing spec the plug-in runs with."""
        ...


class NullController:
    """No system: never brakes (the unassisted driver, controller name ``none``)."""

    def step(
        self, ego: EgoState, peds: npt.ArrayLike, ped_ids: Sequence[Hashable] | None = None
    ) -> Decision:
        return Decision.flags(len(np.asarray(peds)))

    def observe_range_m(self, ego: EgoState) -> float:
        """No pedestrian matters to a controller that never brakes [m]."""
        return 0.0

    def reset(self) -> None:
        """Nothing to forget."""
