"""Car-pedestrian geometry (docs/model.md section 4; thesis 3.1.3, Fig. 3.2 "Distcarped").

:func:`rect_signed_distance` is the one signed distance to the car's rectangle: the numpy path
(:func:`distcarped`, and through it modules.py and record.py), the pedestrian SSM (ssm.py) and,
compiled by numba, the Warning/Braking kernel (kernels.check_candidates) all call it. It uses
numpy ufuncs only, so that one source serves arrays (numpy) and scalars (numba, whose
``np.hypot`` is its ``math.hypot``, and whose ``np.maximum``/``np.minimum`` agree with the
builtins on every non-NaN input). This module imports nothing from iwb at run time: kernels.py
imports it, and state.py imports kernels.py.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, TypeVar

import numpy as np
import numpy.typing as npt

if TYPE_CHECKING:
    from iwb.core.params import Geometry
    from iwb.core.state import FloatArray

_Num = TypeVar("_Num", float, "FloatArray")


def rect_signed_distance(qx: _Num, qy: _Num, half_x_m: _Num, half_y_m: _Num) -> _Num:
    """Signed distance [m] from the point(s) (qx, qy), in the rectangle's own frame (origin at
    its centre, axes along its sides), to the rectangle |x| <= half_x_m, |y| <= half_y_m: the
    Euclidean distance to it outside (corner or side region), minus the depth inside.

    Floats (also compiled by numba, for the kernels) or arrays that broadcast together. The
    operations and their order are every caller's: ``ex = |qx| - hx``, ``ey = |qy| - hy``,
    ``hypot(max(ex, 0), max(ey, 0)) + min(max(ex, ey), 0)``.
    """
    ex = np.abs(qx) - half_x_m
    ey = np.abs(qy) - half_y_m
    outside = np.hypot(np.maximum(ex, 0.0), np.maximum(ey, 0.0))
    inside = np.minimum(np.maximum(ex, ey), 0.0)
    return outside + inside  # type: ignore[no-any-return]


def distcarped(
    car_x: npt.ArrayLike,
    car_y: npt.ArrayLike,
    car_psi: npt.ArrayLike,
    ped_x: npt.ArrayLike,
    ped_y: npt.ArrayLike,
    geometry: Geometry,
    r_p_m: float,
) -> FloatArray:
    """Signed distance [m] between the car rectangle and the pedestrian disc.

    The car spans ``rear_m`` behind to ``front_m`` ahead of its CoM and ``half_width_m`` to each
    side, at yaw ``car_psi`` [rad]; the pedestrian is a disc of radius ``r_p_m``. The result is
    the Euclidean distance from the disc centre to the rectangle (corner or side region) minus
    ``r_p_m``, negative inside (:func:`rect_signed_distance` in the car frame, whose origin is
    the rectangle centre). All array arguments broadcast together; so does the result.
    """
    c, s = np.cos(car_psi), np.sin(car_psi)
    dx = np.subtract(ped_x, car_x)
    dy = np.subtract(ped_y, car_y)
    half_len = 0.5 * (geometry.front_m + geometry.rear_m)
    centre = 0.5 * (geometry.front_m - geometry.rear_m)
    d = rect_signed_distance(
        dx * c + dy * s - centre, dy * c - dx * s, half_len, geometry.half_width_m
    )
    return np.asarray(d - r_p_m, dtype=np.float64)


def car_corners(x: float, y: float, psi: float, geometry: Geometry) -> FloatArray:
    """The car rectangle's corners, shape (4, 2), counter-clockwise from the front-right."""
    h = np.array([np.cos(psi), np.sin(psi)])
    n = np.array([-h[1], h[0]])
    f, r, w = geometry.front_m, geometry.rear_m, geometry.half_width_m
    p = np.array([x, y])
    return np.array([p + f * h - w * n, p + f * h + w * n, p - r * h + w * n, p - r * h - w * n])
