"""The thesis's experiments in SUMO: calibration, validation grids, Euro NCAP, tables, plots."""

THESIS_BRAKING_M = {10: 0.482, 20: 1.692, 30: 3.577, 40: 6.379, 50: 9.856, 60: 14.101}
"""Thesis Table 3.1 braking distances [m] by speed [km/h]; the thesis bounds the scenario-1
minimum distance by 10 % of them (section 4.2.1)."""
