"""States in the predictor's frame (docs/model.md section 1): SI units, world frame x east, y north,
angles counter-clockwise from +x in radians, car state at its centre of mass."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from iwb.core import kernels

FloatArray = npt.NDArray[np.floating[Any]]

#: Column order of a pedestrian state array of shape (N, 4) (defined once, in the kernels).
PED_X, PED_Y, PED_PHI, PED_V = kernels.PED_X, kernels.PED_Y, kernels.PED_PHI, kernels.PED_V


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
        for name in ("x", "y", "psi", "v", "ax", "ay"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise StateError(f"ego state {name} is not finite: {value!r}")
        if self.v < 0:
            raise StateError(f"ego speed must be >= 0 (no reversing), got {self.v!r}")


def pedestrians_array(
    x: npt.ArrayLike, y: npt.ArrayLike, phi: npt.ArrayLike, v: npt.ArrayLike
) -> FloatArray:
    """Stack pedestrian states into the (N, 4) array [x m, y m, phi rad, vp m/s] the API takes."""
    arr = np.column_stack([np.atleast_1d(np.asarray(c, dtype=np.float64)) for c in (x, y, phi, v)])
    return check_pedestrians(arr)


def check_pedestrians(peds: npt.ArrayLike) -> FloatArray:
    """Validate a pedestrian array of shape (N, 4); N may be 0. Raises :class:`StateError`."""
    arr = np.asarray(peds, dtype=np.float64)
    if arr.size == 0:
        return np.empty((0, 4), dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 4:
        raise StateError(f"pedestrian states must have shape (N, 4), got {arr.shape}")
    if kernels.HAVE_NUMBA and kernels.first_bad_pedestrian(arr) < 0:
        return arr  # the common case, in one compiled pass
    if not np.isfinite(arr).all():
        bad = int(np.flatnonzero(~np.isfinite(arr).all(axis=1))[0])
        raise StateError(f"pedestrian {bad} has a non-finite state: {arr[bad].tolist()}")
    if (arr[:, PED_V] < 0).any():
        bad = int(np.flatnonzero(arr[:, PED_V] < 0)[0])
        raise StateError(f"pedestrian {bad} has a negative speed {float(arr[bad, PED_V])!r}")
    return arr
