"""The restart rule's question (Controller.brake_needed) and the real-footprint prediction
(Controller.fit_footprint), for every registered controller."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from iwb.core.decision import Controller
from iwb.core.params import IWBConfig, load_profile
from iwb.core.perception import Percept
from iwb.core.registry import CONTROLLERS, make_controller
from iwb.core.state import EgoState

NAMES = [*sorted(set(CONTROLLERS) - {"oracle"}), "ttc1.5"]


def _scenes(seed: int, n: int = 60) -> list[tuple[EgoState, Percept]]:
    """Moving egos with pedestrians ahead, beside and crossing (a mix that triggers some)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        v = float(rng.uniform(0.5, 14.0))
        ego = EgoState(0.0, 0.0, 0.0, v, float(rng.uniform(-1.0, 2.0)), 0.0)
        k = int(rng.integers(1, 5))
        peds = np.column_stack(
            [
                rng.uniform(1.0, 25.0, k),
                rng.uniform(-5.0, 5.0, k),
                rng.uniform(-np.pi, np.pi, k),
                rng.uniform(0.0, 2.0, k),
            ]
        )
        out.append((ego, Percept([f"p{i}" for i in range(k)], peds, np.full(k, np.nan), True)))
    return out


@pytest.mark.parametrize("name", NAMES)
def test_brake_needed_is_the_onset_of_a_fresh_controller_and_changes_nothing(name: str) -> None:
    prof, cfg = load_profile("sumo_ego"), IWBConfig()
    ctrl, twin = make_controller(name, prof, cfg), make_controller(name, prof, cfg)
    answers = []
    for ego, percept in _scenes(1):
        want = Controller.brake_needed(ctrl, ego, percept)  # the default: a fresh copy decides
        got = ctrl.brake_needed(ego, percept)
        assert got == want, (name, ego, percept.peds)
        answers.append(got)
        # asking changes nothing: the next decision is the twin's, who was never asked
        a, b = ctrl.decide(ego, percept), twin.decide(ego, percept)
        assert (a.braking, a.brake_onset, a.trigger) == (b.braking, b.brake_onset, b.trigger)
        assert np.array_equal(a.warn, b.warn) and np.array_equal(a.info, b.info)
    if name != "none":
        assert any(answers) and not all(answers), name  # the scenes exercise both answers


@pytest.mark.parametrize("name", NAMES)
def test_standing_car_never_needs_to_brake(name: str) -> None:
    ctrl = make_controller(name, load_profile("sumo_ego"), IWBConfig())
    peds = np.array([[3.0, 0.0, np.pi, 1.0]])
    percept = Percept(["p"], peds, np.full(1, np.nan), True)
    assert not ctrl.brake_needed(EgoState(0.0, 0.0, 0.0, 0.0), percept)


@pytest.mark.parametrize("name", ["iwb", "iwb_route", "iwb_robust", "iwb_thesis", "ttc1.5", "rss"])
def test_fit_footprint_predicts_with_the_wider_car(name: str) -> None:
    """A pedestrian (disc radius 0.5 m) walking towards the car 1.35 m beside its axis misses
    the profile car (half width 0.75 m) by 0.1 m and hits a car 1.8 m wide: only the fitted
    controller brakes; it equals one built with the fitted profile."""
    prof, cfg = load_profile("sumo_ego"), IWBConfig()
    g = dataclasses.replace(prof.geometry, rear_m=4.5 - prof.geometry.front_m, half_width_m=0.9)
    ego = EgoState(0.0, 0.0, 0.0, 8.0)
    peds = np.array([[5.0, 1.35, np.pi, 0.5]])
    percept = Percept(["p"], peds, np.full(1, np.nan), True)
    ctrl = make_controller(name, prof, cfg)
    narrow = ctrl.brake_needed(ego, percept)
    ctrl.fit_footprint(g)
    wide = ctrl.brake_needed(ego, percept)
    built = make_controller(name, dataclasses.replace(prof, geometry=g), cfg)
    assert wide == built.brake_needed(ego, percept)
    assert (narrow, wide) == (False, True), name
    assert ctrl.decide(ego, percept).brake_onset
