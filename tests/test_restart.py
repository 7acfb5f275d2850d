"""The restart rule of a driver that hands back (RestartRule, docs/sumo.md section 1.2):
clear to go from the controller's own prediction along the moving-off trajectory, creeping,
pedestrians beside the car, and the hysteresis that keeps a go decision for unchanged
pedestrians; the attentive driver's eyes-off-road lapses."""

from __future__ import annotations

import math
from types import ModuleType
from typing import Any

import numpy as np
import pytest

from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.path import PathAhead
from iwb.core.perception import Percept
from iwb.core.registry import make_controller
from iwb.core.state import EgoState
from iwb.sumo.adapter import EyesOffRoad, Lapses, PedestrianBlind
from iwb.sumo.pipeline import GO_HORIZON_S, GoDecision, RestartRule

PROFILE, CONFIG = load_profile("sumo_ego"), IWBConfig()
G = PROFILE.geometry
STANDING = EgoState(0.0, 0.0, 0.0, 0.0)


def _straight(api: ModuleType, length_m: float) -> PathAhead:
    return PathAhead.from_points([(0.0, 0.0), (length_m, 0.0)])


def _rule(name: str = "iwb") -> RestartRule:
    ctrl = make_controller(name, PROFILE, CONFIG)
    return RestartRule(ctrl, _straight, 1.0, CONFIG.ts_s, G.front_m - CONFIG.r_p_m)


def _percept(*peds: tuple[float, float, float, float]) -> Percept:
    arr = np.array(peds, dtype=np.float64).reshape(-1, 4)
    return Percept([f"p{i}" for i in range(len(peds))], arr, np.full(len(peds), 0.5), True)


API: Any = None  # the stub path source never touches SUMO


@pytest.mark.parametrize("name", ["iwb", "iwb_route", "iwb_robust", "ttc1.5", "rss"])
def test_an_empty_road_is_clear_and_a_pedestrian_in_front_is_not(name: str) -> None:
    rule = _rule(name)
    assert rule._clear(API, STANDING, _percept(), None)
    ahead = _percept((G.front_m + 3.0, 0.0, 0.0, 0.0))  # standing 3 m ahead of the bumper
    assert not rule._clear(API, STANDING, ahead, None)
    assert not rule._clear(API, STANDING, ahead, 1.0)  # nor creeping towards it


def test_a_walker_about_to_cross_allows_creeping_but_not_moving_off() -> None:
    """A walker 3.5 m beside the path, 8 m ahead, walking towards it at 1.3 m/s: moving off at
    2.6 m/s^2 the car meets it; creeping at 1 m/s it is past before the car gets there."""
    rule = _rule()
    walker = _percept((8.0, -3.5, math.pi / 2, 1.3))
    assert not rule._clear(API, STANDING, walker, None)
    assert rule._clear(API, STANDING, walker, 1.0)


def test_pedestrians_beside_or_behind_the_front_bumper_do_not_hold_the_car() -> None:
    """SUMO walkers walk through a car standing on their crossing: one overlapping the car's
    side, behind its front bumper line, cannot be run into by the car moving forward."""
    rule = _rule()
    beside = _percept((0.0, 0.6, math.pi / 2, 1.3))
    assert rule._clear(API, STANDING, beside, None)
    front_corner = _percept((G.front_m + 0.2, 0.6, math.pi / 2, 1.3))
    assert not rule._clear(API, STANDING, front_corner, None)


def test_hysteresis_hides_accepted_unchanged_pedestrians_only() -> None:
    rule = _rule()
    a = rule.accel_mps2
    walker = (6.0, -4.0, math.pi / 2, 1.0)  # walking north at 1 m/s
    rule.go = GoDecision(10.0, (0.0, 0.0), 0.0, (0.5 * a, a), None, {"p0": (6.0, -4.0, 0.0, 1.0)})
    dt = 1.0
    moved = EgoState(0.5 * a * dt * dt, 0.0, 0.0, a * dt)  # as checked
    on_track = _percept((6.0, -4.0 + dt, math.pi / 2, 1.0), walker)
    keep = rule.visible(10.0 + dt, moved, on_track)
    assert keep is not None and keep.tolist() == [False, True]  # p1 was never accepted
    stopped = _percept((6.0, -4.0, math.pi / 2, 0.0))  # p0 stopped: its state changed
    assert rule.visible(10.0 + dt, moved, stopped) is None
    assert rule.go is not None
    stalled = EgoState(0.0, 0.0, 0.0, 0.0)  # 3 s on, the car has not moved as checked
    later = _percept((6.0, -1.0, math.pi / 2, 1.0))
    assert rule.visible(13.0, stalled, later) is None and rule.go is None
    rule.go = GoDecision(10.0, (0.0, 0.0), 0.0, (0.5 * a, a), None, {"p0": walker})
    assert rule.visible(10.0 + GO_HORIZON_S + 0.1, moved, on_track) is None
    assert rule.go is None  # beyond the checked horizon


def test_eyes_off_road_episodes_follow_the_stated_distribution() -> None:
    model = EyesOffRoad(seed=3)
    w = model.windows("car", 0.0, 200_000.0)
    lengths = np.array([b - a for a, b in w])
    gaps = np.array([w[i + 1][0] - w[i][1] for i in range(len(w) - 1)])
    assert np.median(lengths) == pytest.approx(0.8, rel=0.05)
    assert np.mean(lengths > 2.0) == pytest.approx(0.02, abs=0.01)
    assert lengths.max() <= model.max_s
    assert gaps.mean() == pytest.approx(5.0, rel=0.05)
    off = lengths.sum() / (w[-1][1] - w[0][0])
    assert 0.12 < off < 0.18
    assert w == EyesOffRoad(seed=3).windows("car", 0.0, 200_000.0)  # the same draws
    assert w != EyesOffRoad(seed=3).windows("other car", 0.0, 200_000.0)
    lapses = Lapses(model, "car", 0.0)
    spec = PedestrianBlind(lapses=model)
    blind = [spec.blind_at(t, lapses.at(t)) for t in np.arange(0.0, 2000.0, 0.01)]
    assert np.mean(blind) == pytest.approx(off, abs=0.03)
    with pytest.raises(ConfigError, match="median_s"):
        EyesOffRoad(median_s=0.0)


def test_a_pedestrian_that_triggered_twice_is_checked_as_if_it_walked_off() -> None:
    """A walker standing 2.5 m beside the path 6 m ahead does not hold the car; after two
    activations for it within 10 s it does (it might step out), for 10 s after the last."""
    rule = _rule()
    kerb = _percept((6.0, -2.5, 0.0, 0.0))
    assert rule._clear(API, STANDING, kerb, None)
    rule.onset(100.0, "p0")
    rule.onset(104.0, "p0")
    assert rule.wary(105.0) == {"p0"} and rule.wary(114.5) == set()
    rule._wary = rule.wary(105.0)
    assert not rule._clear(API, STANDING, kerb, None)


class _Held:
    """A driver held after its stop (the restart rule's view of it)."""

    restart_due = True
    creep_mps: float | None = None
    released: list[float | None]

    def __init__(self) -> None:
        self.released = []

    def release(self, api: ModuleType, cap: float | None) -> None:
        self.released.append(cap)


def test_a_check_with_the_inputs_of_the_last_one_is_skipped_with_the_same_answer() -> None:
    """The rule evaluates only when what its answer depends on changed: a car held by a
    pedestrian standing in front is asked every GO_CHECK_S, evaluated once while nothing
    moves; the pedestrian steps aside and the next check evaluates and releases the car."""
    rule, driver = _rule(), _Held()
    blocked = _percept((G.front_m + 3.0, 0.0, 0.0, 0.0))
    for k in range(5):
        rule(API, 10.0 + 0.1 * k, STANDING, blocked, driver)  # type: ignore[arg-type]
    assert rule.checks == 5 and rule.evaluated == 1 and not driver.released
    aside = _percept((G.front_m + 3.0, 6.0, 0.0, 0.0))  # 6 m to the left: clear
    rule(API, 10.5, STANDING, aside, driver)  # type: ignore[arg-type]
    assert rule.evaluated == 2 and driver.released == [None]
    # the same check without the skip gives the same answers
    fresh = _rule()
    assert not fresh._clear(API, STANDING, blocked, None)
    assert fresh._clear(API, STANDING, aside, None)
