"""One decide contract and one decision type for every controller: IWB, robust IWB, the
baselines, scripted braking and none.

A controller is anything with ``decide(ego, percept, path=None) -> Decision``, the ranges it
needs (``observe_range_m``, ``reach_m``) and ``reset()`` (:class:`Controller`); the plug-in,
the batch runs and the tests depend on that alone; it gives the defaults and ``step(ego, peds,
ped_ids)``, the same decision on bare pedestrian states. See
docs/model.md section 8 for what IWB fills in.
"""

from __future__ import annotations

import copy
import math
from abc import ABC, abstractmethod
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from iwb.core.perception import Percept
from iwb.core.state import EgoState

if TYPE_CHECKING:
    from iwb.core.params import Geometry
    from iwb.core.path import PathAhead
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
    def build(
        cls,
        info: BoolArray,
        warn: BoolArray,
        brake: BoolArray,
        *,
        braking: bool,
        brake_onset: bool,
        trigger: int | None = None,
        ped_ids: Sequence[Hashable] | None = None,
        active: bool | None = None,
        t_f_s: float = math.nan,
        a_exp_mps2: float = math.nan,
        min_distance_m: float = math.inf,
        t_min_s: float = math.inf,
        brake_min_distance_m: float = math.inf,
    ) -> Decision:
        """The one way every controller assembles its decision. ``trigger``: index of the
        pedestrian that calls for braking this step; kept, with its id (``ped_ids[trigger]``,
        the index itself without ids), only when ``brake_onset``. The overall information and
        warning flags are ``active`` (default ``info.any()`` and ``warn.any()``)."""
        kept = trigger if brake_onset else None
        return cls(
            information=bool(info.any()) if active is None else active,
            warning=bool(warn.any()) if active is None else active,
            braking=braking,
            brake_onset=brake_onset,
            trigger=kept,
            trigger_id=None if kept is None else (kept if ped_ids is None else ped_ids[kept]),
            t_f_s=t_f_s,
            a_exp_mps2=a_exp_mps2,
            min_distance_m=min_distance_m,
            t_min_s=t_min_s,
            brake_min_distance_m=brake_min_distance_m,
            info=info,
            warn=warn,
            brake=brake,
        )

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
        ped_ids: Sequence[Hashable] | None = None,
        a_exp_mps2: float = math.nan,
    ) -> Decision:
        """A decision without predictions (baselines, scripted braking, no system): the same
        per-pedestrian flags ``on`` (default all False) for information, warning and brake;
        the rest as :meth:`build`."""
        flags = np.zeros(n, dtype=np.bool_) if on is None else on
        return cls.build(
            flags,
            flags,
            flags,
            braking=braking,
            brake_onset=brake_onset,
            trigger=trigger,
            ped_ids=ped_ids,
            active=active,
            a_exp_mps2=a_exp_mps2,
        )


class Latch:
    """The automatic brake's latch (thesis 3.3; docs/model.md section 8): braking is latched
    from the brake onset until the car stands still, i.e. at most ``standstill_mps`` [m/s].

    Each step calls :meth:`clear_if_standing` first (before anything is decided) and
    :meth:`onset` last; an onset needs a trigger, a moving car and no latch already on (one
    activation per latch)."""

    __slots__ = ("_on", "standstill_mps")

    def __init__(self, standstill_mps: float) -> None:
        self.standstill_mps = standstill_mps
        """Speed [m/s] at or below which the car stands still."""
        self._on = False

    @property
    def on(self) -> bool:
        """The automatic brake is commanded."""
        return self._on

    def reset(self) -> None:
        """Release (start of a new run)."""
        self._on = False

    def clear_if_standing(self, v_mps: float) -> None:
        """Release the latch if the car, at speed ``v_mps`` [m/s], stands still."""
        if self._on and v_mps <= self.standstill_mps:
            self._on = False

    def onset(self, triggered: bool, v_mps: float) -> bool:
        """Set the latch if ``triggered`` while not latched and moving (``v_mps`` [m/s] above
        standstill); True if it was set by this call (the brake onset)."""
        onset = triggered and not self._on and v_mps > self.standstill_mps
        if onset:
            self._on = True
        return onset


RiskRow = tuple[float, str, float, int, float, int]
"""One per-pedestrian risk row: (t s, pedestrian id, collision probability, risk level 0-3,
disc inflation m, graded warning level 0-3) (:attr:`iwb.core.record.RunLog.risk`)."""


class Controller(ABC):
    """The decide contract: what the plug-in and the runs need from a controller, with its
    defaults (no path, run every step, never latched, every pedestrian in range may matter,
    no sensing bounds, no risk rows). A controller implements :meth:`decide` and
    :meth:`reset`; :meth:`step` is the same decision on bare pedestrian states."""

    needs_path = False
    """Whether :meth:`decide` predicts along the path ahead (the plug-in then builds it from
    SUMO's route, :meth:`reach_m` long)."""
    idle_below_mps = -math.inf
    """Unlatched at or below this speed [m/s] the controller cannot trigger and keeps no state
    a skipped step would change (thesis 3.3: no onset at standstill), so a plug-in may skip it
    (``skip_standstill``); -inf: it must run every step."""

    @property
    def latched(self) -> bool:
        """The automatic brake is latched on (:class:`Latch`)."""
        return False

    @abstractmethod
    def decide(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> Decision:
        """Decide for this step on what the perceive stage knows: the ego state and
        ``percept`` (pedestrian states (N, 4) [x m, y m, phi rad, vp m/s], ids, and with
        imperfect knowledge the tracks' covariances and ages); ``path``: the CoM path ahead
        when :attr:`needs_path`."""

    def decide_along(self, ego: EgoState, percept: Percept, path: PathAhead | None) -> Decision:
        """:meth:`decide` with the car predicted along ``path`` this step, whatever the
        controller's own prediction (the plug-in's fallback while the simulator moves the car
        in a way no arc of its state describes; docs/sumo.md section 1.5). Default: a
        controller that cannot predict along a path decides as always."""
        return self.decide(ego, percept, path if self.needs_path else None)

    @abstractmethod
    def reset(self) -> None:
        """Forget all state (start of a new run)."""

    def step(
        self,
        ego: EgoState,
        peds: npt.ArrayLike,
        ped_ids: Sequence[Hashable] | None = None,
        path: PathAhead | None = None,
    ) -> Decision:
        """:meth:`decide` on bare states ``peds`` (N, 4), the truth (no covariance, no age);
        without ``ped_ids`` the rows' indices are the ids (a trigger's id is then its
        index)."""
        arr = np.asarray(peds, dtype=np.float64)
        n = arr.shape[0] if arr.ndim == 2 else 0
        ids: Sequence[Hashable] = range(n) if ped_ids is None else ped_ids
        return self.decide(ego, Percept(ids, arr, np.full(n, math.nan), True), path)

    def observe_range_m(self, ego: EgoState) -> float:
        """Distance [m] from the CoM beyond which no pedestrian can change the decision."""
        return math.inf

    def reach_m(self, ego: EgoState) -> float:
        """Arc length [m] of the path ahead :meth:`decide` can use this step."""
        return 0.0

    def assume(self, spec: SensingSpec) -> None:
        """Take the bounds of the sensing spec the plug-in runs with (default: none)."""
        return None

    def fit_footprint(self, geometry: Geometry) -> None:
        """Predict with the equipped vehicle's real footprint ``geometry`` (its vType's length
        and width, the CoM where the plug-in's sensor puts it; docs/sumo.md section 1.4) from
        now on; the profile keeps the dynamics. Default: a controller without a footprint
        ignores it."""
        return None

    def brake_needed(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> bool:
        """Whether the controller, unlatched, would start braking at the moving ``ego`` (v
        above standstill) with ``percept``, changing none of its state: the question the
        restart rule of a stopped car asks along its moving-off trajectory (docs/sumo.md
        section 1.2). The registered controllers answer from their own prediction; this
        default asks :meth:`decide` of a fresh copy for its brake onset."""
        probe = copy.deepcopy(self)
        probe.reset()
        return probe.decide(ego, percept, path).brake_onset

    def risk_rows(self, t_s: float, ped_ids: Sequence[Hashable]) -> list[RiskRow]:
        """The last step's per-pedestrian risk rows (those whose Information is on)."""
        return []


class NullController(Controller):
    """No system: never brakes (the unassisted driver, controller name ``none``)."""

    def decide(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> Decision:
        return Decision.flags(len(percept.peds))

    def observe_range_m(self, ego: EgoState) -> float:
        """No pedestrian matters to a controller that never brakes [m]."""
        return 0.0

    def brake_needed(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> bool:
        """Never."""
        return False

    def reset(self) -> None:
        """Nothing to forget."""
