"""Unit conversions used across the package (SI inside, km/h only at the edges)."""

from __future__ import annotations

KMH_PER_MPS = 3.6
"""km/h in one m/s."""
MPS_PER_KMH = 1.0 / KMH_PER_MPS
"""m/s in one km/h."""


def kmh_to_mps(v_kmh: float) -> float:
    """Speed [km/h] -> [m/s]."""
    return v_kmh / KMH_PER_MPS


def mps_to_kmh(v_mps: float) -> float:
    """Speed [m/s] -> [km/h]."""
    return v_mps * KMH_PER_MPS
