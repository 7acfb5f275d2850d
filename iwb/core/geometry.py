"""Car-pedestrian geometry (docs/model.md section 4; thesis 3.1.3, Fig. 3.2 "Distcarped")."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from iwb.core.params import Geometry
from iwb.core.state import FloatArray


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
    ``r_p_m``, negative inside. All array arguments broadcast together; so does the result.
    """
    c, s = np.cos(car_psi), np.sin(car_psi)
    dx = np.subtract(ped_x, car_x)
    dy = np.subtract(ped_y, car_y)
    half_len = 0.5 * (geometry.front_m + geometry.rear_m)
    centre = 0.5 * (geometry.front_m - geometry.rear_m)
    ex = np.abs(dx * c + dy * s - centre) - half_len
    ey = np.abs(dy * c - dx * s) - geometry.half_width_m
    outside = np.hypot(np.maximum(ex, 0.0), np.maximum(ey, 0.0))
    inside = np.minimum(np.maximum(ex, ey), 0.0)
    return np.asarray(outside + inside - r_p_m, dtype=np.float64)


def car_corners(x: float, y: float, psi: float, geometry: Geometry) -> FloatArray:
    """The car rectangle's corners, shape (4, 2), counter-clockwise from the front-right."""
    h = np.array([np.cos(psi), np.sin(psi)])
    n = np.array([-h[1], h[0]])
    f, r, w = geometry.front_m, geometry.rear_m, geometry.half_width_m
    p = np.array([x, y])
    return np.array([p + f * h - w * n, p + f * h + w * n, p - r * h + w * n, p - r * h - w * n])
