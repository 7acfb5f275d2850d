"""Pure IWB core: geometry, kinematics, the three modules and the controller (no SUMO here)."""
