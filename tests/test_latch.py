"""The brake latch of every latching controller (thesis 3.3, docs/model.md section 8): set
at a brake onset, held while the car moves (also when the threat has gone and when a new one
appears), released at standstill, and set again by a new threat once the car moves off.
Pure core, hand-built ego states and pedestrians (no SUMO)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iwb.core.decision import Decision, Latch
from iwb.core.params import IWBConfig, load_profile
from iwb.core.registry import CONTROLLERS, make_controller
from iwb.core.state import EgoState, FloatArray

PROFILE = load_profile()
CONFIG = IWBConfig()
V = 40 / 3.6  # [m/s]
NOT_LATCHING = {"none": "never brakes", "oracle": "brakes by the clock from a set time on"}
"""Registered controllers without a latch, and why."""
LATCHING = [*sorted(set(CONTROLLERS) - set(NOT_LATCHING)), "ttc1.5"]
"""Every other registered controller (a new one joins this test) and a TTC baseline."""
NONE: FloatArray = np.empty((0, 4))


def _ahead(x_car_m: float) -> FloatArray:
    """A pedestrian standing in the lane 6 m ahead of the CoM (4.1 m before the front bumper:
    inside any controller's stopping distance at 40 km/h)."""
    return np.array([[x_car_m + 6.0, 0.0, math.pi / 2, 0.0]])


def test_every_registered_controller_is_classified() -> None:
    assert set(NOT_LATCHING) <= set(CONTROLLERS)


@pytest.mark.parametrize("name", LATCHING)
def test_latch_holds_while_moving_clears_at_standstill_and_retriggers(name: str) -> None:
    ctrl = make_controller(name, PROFILE, CONFIG)
    # a threat: brake onset, for it
    d = ctrl.step(EgoState(0.0, 0.0, 0.0, V), _ahead(0.0), ["a"])
    assert d.braking and d.brake_onset and d.trigger_id == "a"
    # the threat has gone, the car still moves: the brake stays on
    for x, v in ((2.0, 8.0), (3.0, 4.0), (3.5, 1.0)):
        d = ctrl.step(EgoState(x, 0.0, 0.0, v, -8.0), NONE, [])
        assert d.braking and not d.brake_onset, (x, v)
    # a second threat while latched: no second onset (one activation per latch)
    d = ctrl.step(EgoState(3.6, 0.0, 0.0, 0.8, -8.0), _ahead(3.6), ["b"])
    assert d.braking and not d.brake_onset
    # standstill: released
    d = ctrl.step(EgoState(3.7, 0.0, 0.0, 0.0), NONE, [])
    assert not d.braking and not d.brake_onset
    # moving off again without a threat: stays released
    for x, v in ((3.8, 2.0), (10.0, V)):
        d = ctrl.step(EgoState(x, 0.0, 0.0, v), NONE, [])
        assert not d.braking, (x, v)
    # a new threat: brake onset again, for it
    d = ctrl.step(EgoState(10.0, 0.0, 0.0, V), _ahead(10.0), ["c"])
    assert d.braking and d.brake_onset and d.trigger_id == "c"


def test_latch_onset_hold_and_clear_in_step_order() -> None:
    latch = Latch(standstill_mps=0.1)
    assert not latch.on and not latch.onset(True, 0.1)  # no onset at standstill
    assert latch.onset(True, 5.0) and latch.on
    assert not latch.onset(True, 5.0) and latch.on  # one activation per latch
    latch.clear_if_standing(0.2)
    assert latch.on  # still moving: held
    latch.clear_if_standing(0.1)
    assert not latch.on and latch.onset(True, 0.2)
    latch.reset()
    assert not latch.on


@pytest.mark.parametrize("name", LATCHING)
def test_latched_reads_the_latch_and_is_read_only(name: str) -> None:
    ctrl = make_controller(name, PROFILE, CONFIG)
    assert not ctrl.latched
    ctrl.step(EgoState(0.0, 0.0, 0.0, V), _ahead(0.0), ["a"])
    assert ctrl.latched
    with pytest.raises(AttributeError):
        ctrl.latched = False
    ctrl.reset()
    assert not ctrl.latched


def test_decision_keeps_the_trigger_only_at_an_onset() -> None:
    on = np.array([False, True])
    d = Decision.build(on, on, on, braking=True, brake_onset=True, trigger=1, ped_ids=["a", "b"])
    assert (d.trigger, d.trigger_id, d.information, d.warning) == (1, "b", True, True)
    assert math.isnan(d.t_f_s) and d.min_distance_m == math.inf
    held = Decision.build(on, on, on, braking=True, brake_onset=False, trigger=1)
    assert held.trigger is None and held.trigger_id is None
    assert Decision.flags(2, brake_onset=True, trigger=0).trigger_id == 0  # no ids: the index
