"""States in the predictor's frame (docs/model.md section 1): SI units, world frame x east, y north,
angles counter-clockwise from +x in radians, car state at its centre of mass."""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from iwb.core import kernels

FloatArray = npt.NDArray[np.floating[Any]]

#: Column order of a pedestrian state array of shape (N, 4) (defined once, in the kernels).
PED_X, PED_Y, PED_PHI, PED_V = kernels.PED_X, kernels.PED_Y, kernels.PED_PHI, kernels.PED_V

PED_SPEED_FACTOR = 10.0
"""A pedestrian faster than this many times ``IWBConfig.vp_max_mps`` is not physical."""
PED_SPEED_FLOOR_MPS = 12.5
"""...and the bound is never below the fastest human sprint (about 12.4 m/s)."""


def ped_speed_limit(vp_max_mps: float) -> float:
    """Largest pedestrian speed [m/s] a controller accepts: ``max(10 vp_max, 12.5 m/s)`` (40 m/s
    by default). Speeds between vp_max (the Information module's assumption) and this bound are
    accepted as before; above it a state is a unit error or a position jump, not a walker."""
    return max(PED_SPEED_FACTOR * vp_max_mps, PED_SPEED_FLOOR_MPS)


class StateError(ValueError):
    """A state handed to the predictor is not finite or not physical."""


@dataclass(frozen=True, slots=True)
class EgoState:
    """Ego car at its centre of mass: position [m], yaw psi [rad, CCW from +x], speed v [m/s],
    longitudinal acceleration ax and lateral acceleration ay [m/s^2] (ay > 0: turning left)."""

    x: float
    y: float
    psi: float
    v: float
    ax: float = 0.0
    ay: float = 0.0

    def __post_init__(self) -> None:
        fin = math.isfinite
        if not (
            fin(self.x) and fin(self.y) and fin(self.psi) and fin(self.v) and fin(self.ax)
            and fin(self.ay) and self.v >= 0
        ):  # fmt: skip
            self._reject()

    def _reject(self) -> None:
        """The StateError naming the first bad field."""
        for name in ("x", "y", "psi", "v", "ax", "ay"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise StateError(f"ego state {name} is not finite: {value!r}")
        raise StateError(f"ego speed must be >= 0 (no reversing), got {self.v!r}")


def pedestrians_array(
    x: npt.ArrayLike, y: npt.ArrayLike, phi: npt.ArrayLike, v: npt.ArrayLike
) -> FloatArray:
    """Stack pedestrian states into the (N, 4) array [x m, y m, phi rad, vp m/s] the API takes."""
    arr = np.column_stack([np.atleast_1d(np.asarray(c, dtype=np.float64)) for c in (x, y, phi, v)])
    return check_pedestrians(arr)


def check_pedestrians(peds: npt.ArrayLike, vp_limit_mps: float = math.inf) -> FloatArray:
    """Validate a pedestrian array of shape (N, 4); N may be 0; speeds at most
    ``vp_limit_mps``. Raises :class:`StateError`."""
    arr = np.asarray(peds, dtype=np.float64)
    if arr.size == 0:
        return np.empty((0, 4), dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 4:
        raise StateError(f"pedestrian states must have shape (N, 4), got {arr.shape}")
    if kernels.HAVE_NUMBA and kernels.first_bad_pedestrian(arr, vp_limit_mps) < 0:
        return arr  # the common case, in one compiled pass
    if not np.isfinite(arr).all():
        bad = int(np.flatnonzero(~np.isfinite(arr).all(axis=1))[0])
        raise StateError(f"pedestrian {bad} has a non-finite state: {arr[bad].tolist()}")
    if (arr[:, PED_V] < 0).any():
        bad = int(np.flatnonzero(arr[:, PED_V] < 0)[0])
        raise StateError(f"pedestrian {bad} has a negative speed {float(arr[bad, PED_V])!r}")
    if (arr[:, PED_V] > vp_limit_mps).any():
        _raise_too_fast(arr, vp_limit_mps)
    return arr


def _raise_too_fast(arr: FloatArray, vp_limit_mps: float) -> None:
    bad = int(np.flatnonzero(arr[:, PED_V] > vp_limit_mps)[0])
    raise StateError(
        f"pedestrian {bad} speed {float(arr[bad, PED_V])!r} m/s is above the bound "
        f"{vp_limit_mps:g} m/s (ped_speed_limit: max(10 vp_max_mps, 12.5 m/s))"
    )


def check_step_inputs(
    ego: EgoState,
    peds: npt.ArrayLike,
    ped_ids: Sequence[Hashable] | None,
    v_max_mps: float,
    vp_limit_mps: float,
) -> FloatArray:
    """The inputs of one controller step, checked before anything is allocated: ego speed at
    most the profile's ``limits.v_max_mps`` (the prediction grid grows with it), pedestrians as
    :func:`check_pedestrians` with speeds at most ``vp_limit_mps``, one unique id per
    pedestrian (held Information results are keyed by id). Returns the (N, 4) array."""
    if ego.v > v_max_mps:
        raise StateError(
            f"ego speed {ego.v!r} m/s is above the profile's top speed "
            f"limits.v_max_mps = {v_max_mps:g} m/s"
        )
    arr = check_pedestrians(peds, vp_limit_mps)
    if ped_ids is not None:
        n = arr.shape[0]
        if len(ped_ids) != n:
            raise StateError(f"{len(ped_ids)} pedestrian ids for {n} pedestrian states")
        unique = getattr(ped_ids, "unique", False) is True  # perception.RowIds
        if n > 1 and not unique and len(set(ped_ids)) != n:
            _raise_duplicate(ped_ids)
    return arr


def _raise_duplicate(ped_ids: Sequence[Hashable]) -> None:
    seen: set[Hashable] = set()
    for i, pid in enumerate(ped_ids):
        if pid in seen:
            raise StateError(f"duplicate pedestrian id {pid!r} (row {i}): ids must be unique")
        seen.add(pid)
