"""Euro NCAP 2026 protocol tables shared by :mod:`iwb.experiments.ncap_points` and
:mod:`iwb.experiments.ncap_layers`: the colour bands, cell scores, the mapping of our scenarios
onto the protocol's matrices and their available points (the rules: the docstring of
:mod:`iwb.experiments.ncap_points`). Its own module so that the points and the layers need not
import each other."""

from __future__ import annotations

import math
from dataclasses import dataclass

COLOURS = ("green", "yellow", "orange", "brown", "red")
STANDARD_SCORE = {"green": 1.0, "yellow": 0.75, "orange": 0.5, "brown": 0.25, "red": 0.0}
EXTENDED_BANDS = (0.0, 0.5, 0.75, 1.0)
"""The extended-range share is rounded down to one of these."""
PED_WALK_KMH = 5.0
"""The adult pedestrian target's speed [km/h]; in CPLA it walks ahead in the car's direction, so
the relative impact speed is the car's minus this."""


def colour(car_kmh: float, impact_rel_kmh: float, turning: bool = False) -> str:
    """The protocol's colour of one cell (module docstring): green only when avoided at 10-20
    km/h and in turning tests; else by the relative impact speed [km/h] at the car's test
    speed [km/h] (the 50 km/h bands from 50 km/h up)."""
    if not (math.isfinite(car_kmh) and math.isfinite(impact_rel_kmh)):
        raise ValueError(f"NCAP cell needs finite speeds, got {car_kmh!r}, {impact_rel_kmh!r}")
    v = max(impact_rel_kmh, 0.0)
    if v == 0.0:
        return "green"
    if turning or car_kmh < 25.0:
        return "red"
    if car_kmh < 35.0:
        return "brown" if v < 10.0 else "red"
    if car_kmh < 45.0:
        return "orange" if v < 10.0 else "brown" if v < 20.0 else "red"
    return "yellow" if v < 10.0 else "orange" if v < 20.0 else "brown" if v < 30.0 else "red"


def standard_points(colours: list[str], available: float) -> float:
    """Mean standard-range cell score times the available points (0 without cells)."""
    if not colours:
        return 0.0
    return available * sum(STANDARD_SCORE[c] for c in colours) / len(colours)


def extended_points(colours: list[str], available: float) -> float:
    """The share of extended-range cells not red, rounded down to 0/50/75/100 %, times the
    available points."""
    if not colours:
        return 0.0
    share = sum(c != "red" for c in colours) / len(colours)
    band = max(b for b in EXTENDED_BANDS if b <= share + 1e-12)
    return available * band


@dataclass(frozen=True, slots=True)
class Matrix:
    """How one of our scenarios maps onto a protocol matrix: its standard-range cells
    ((car km/h, impact %) pairs, or a car speed alone for turning), the available standard and
    extended points, and whether it is a turning test or a longitudinal one (relative impact
    speed = car - pedestrian)."""

    protocol: str
    standard: frozenset[tuple[float, float]]
    available_standard: float
    available_extended: float
    turning: bool = False
    longitudinal: bool = False
    note: str = ""


SPEEDS = (10.0, 20.0, 30.0, 40.0, 50.0, 60.0)
MATRICES: dict[str, Matrix] = {
    "cpna": Matrix(
        "CPNA day",
        frozenset((v, p) for v in SPEEDS for p in (25.0, 50.0, 75.0)),
        0.5,
        0.0625,
        note="10-60 km/h x 10..90 %: the whole day matrix",
    ),
    "cpfa": Matrix(
        "CPFA day",
        frozenset((v, 50.0) for v in SPEEDS),
        0.5,
        0.0625,
        note="10-60 km/h x 10..90 %: the whole day matrix",
    ),
    "cpnco_onboard": Matrix(
        "CPNCO day",
        frozenset((v, 50.0) for v in SPEEDS),
        1.0,
        0.125,
        note="onboard line of sight (the protocol's test)",
    ),
    "cpla": Matrix(
        "CPLA day",
        frozenset((v, 50.0) for v in SPEEDS),
        1.0,
        0.125,
        longitudinal=True,
        note="10-60 km/h x 25/50 % only (no 75/10 % cells, no 50-80 km/h FCW/AEB rows)",
    ),
    "cpta_far": Matrix(
        "CPTA (one direction)",
        frozenset((v, 50.0) for v in (10.0, 15.0, 20.0)),
        0.5,
        0.0625,
        turning=True,
        note="farside 10/15/20 km/h standard, 25 km/h extended, 50 % only",
    ),
    "cpta_near": Matrix(
        "CPTA (one direction)",
        frozenset({(10.0, 50.0)}),
        0.5,
        0.0625,
        turning=True,
        note="nearside 10 km/h (pooled with cpta_far into one matrix: 1 / 0.125 points)",
    ),
}
"""Our scenarios on the protocol's day matrices. CPNCO with V2X is not a protocol test
(``cpnco_v2x`` is scored like ``cpnco_onboard`` for comparison, not counted in the total).
Scenarios of one protocol matrix are pooled: CPTA farside and nearside make the calculator's
matrix of one turning direction (1 / 0.125 points, its standard cells 10/15/20 km/h farside and
10 km/h nearside); the opposite direction is not simulated."""
ROBUSTNESS_MAX = {
    "CPNA day": 0.125,
    "CPFA day": 0.125,
    "CPNCO day": 0.25,
    "CPLA day": 0.25,
    "CPTA (one direction)": 0.125,
}
"""Robustness points per day matrix in the calculator (``TOTAL_SCORES``; CPTA: per turning
direction); the layers simulated here: :mod:`iwb.experiments.ncap_layers`."""
EXTRA = {"cpnco_v2x": "cpnco_onboard"}
"""Scored like another scenario's matrix but left out of the total."""
