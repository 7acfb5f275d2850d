"""IWB: Information-Warning-Braking pedestrian collision avoidance (thesis, RWTH Aachen 2015).

The pure predictor lives in :mod:`iwb.core` and never imports SUMO.
"""

from iwb.core.controller import IWBController
from iwb.core.decision import Controller, Decision, NullController
from iwb.core.params import IWBConfig, VehicleProfile, load_config, load_profile
from iwb.core.robust import RobustIWBController, UncertaintyBounds
from iwb.core.sensing import SensingSpec, load_sensing
from iwb.core.state import EgoState, pedestrians_array

__all__ = [
    "Controller",
    "Decision",
    "EgoState",
    "IWBConfig",
    "IWBController",
    "NullController",
    "RobustIWBController",
    "SensingSpec",
    "UncertaintyBounds",
    "VehicleProfile",
    "load_config",
    "load_profile",
    "load_sensing",
    "pedestrians_array",
]
__version__ = "0.1.0"
