"""The thesis's experiments in SUMO (issue 4): calibration, validation grids, tables, plots."""
