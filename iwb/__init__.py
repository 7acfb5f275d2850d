"""IWB: Information-Warning-Braking pedestrian collision avoidance (thesis, RWTH Aachen 2015).

The pure predictor lives in :mod:`iwb.core` and never imports SUMO.
"""

from iwb.core.controller import IWBController
from iwb.core.decision import Controller, Decision, NullController
from iwb.core.params import IWBConfig, VehicleProfile, load_config, load_profile
from iwb.core.state import EgoState, pedestrians_array

__all__ = [
    "Controller",
    "Decision",
    "EgoState",
    "IWBConfig",
    "IWBController",
    "NullController",
    "VehicleProfile",
    "load_config",
    "load_profile",
    "pedestrians_array",
]
__version__ = "0.1.0"
