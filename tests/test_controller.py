"""The stateful controller: gating, latch, decisions for kerb / clear / colliding pedestrians,
and the SUMO-free closed loop."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

from iwb import Decision, EgoState, IWBConfig, IWBController, load_profile, pedestrians_array
from iwb.core.pointmass import Crossing, run_crossing
from iwb.core.state import StateError
from iwb.core.units import MPS_PER_KMH

PROFILE = load_profile()
CONFIG = IWBConfig()
KMH = MPS_PER_KMH


@pytest.mark.parametrize("v_kmh", [10, 20, 30, 40, 50, 60])
@pytest.mark.parametrize("v_ped", [0.5, 1.0, 2.0, 3.0, 4.0])
def test_closed_loop_avoids_and_none_collides(v_kmh: float, v_ped: float) -> None:
    case = Crossing(v_kmh * KMH, v_ped, ttc_s=4.0)
    with_iwb = run_crossing(case, PROFILE, CONFIG, with_iwb=True)
    without = run_crossing(case, PROFILE, CONFIG, with_iwb=False)
    assert without.contact
    assert without.impact_speed_mps == pytest.approx(v_kmh * KMH)
    assert not with_iwb.contact
    assert with_iwb.min_distance_m > 0.0
    assert math.isfinite(with_iwb.t_brake_s)


@pytest.mark.parametrize("offset", [-0.6, 0.6])
def test_closed_loop_off_centre_impacts(offset: float) -> None:
    case = Crossing(40 * KMH, 1.5, impact_offset_m=offset)
    assert run_crossing(case, PROFILE, CONFIG, with_iwb=False).contact
    assert not run_crossing(case, PROFILE, CONFIG, with_iwb=True).contact


def _decisions(peds_fn: Callable[[float], np.ndarray], v: float, seconds: float) -> list[Decision]:
    """Drive straight along y = 0 at constant speed (no brake applied); every step's Decision."""
    ctrl = IWBController(PROFILE, CONFIG)
    out = []
    for n in range(int(seconds / CONFIG.ts_s)):
        t = n * CONFIG.ts_s
        out.append(ctrl.step(EgoState(v * t, 0.0, 0.0, v, 0.0, 0.0), peds_fn(t)))
    return out


def _drive(
    peds_fn: Callable[[float], np.ndarray], v: float = 50 * KMH, seconds: float = 5.0
) -> list[bool]:
    """Drive straight at constant speed (no brake applied) and collect warning|braking."""
    return [d.warning or d.braking for d in _decisions(peds_fn, v, seconds)]


KERB_Y = 3.5  # kerb line, 3.5 m from the lane centre (distcarped 2.25 m to a passing car)


def _towards_kerb(stops: bool) -> Callable[[float], np.ndarray]:
    """Pedestrian 0 walks at 1.5 m/s straight towards the road (heading -y) from 2.25 m behind
    the kerb at x = 45 m, which the 50 km/h car reaches at 3.24 s; with ``stops`` it halts at
    the kerb at t = 1.5 s (car still 24 m away) and stands there, otherwise it walks on across
    the lane. Pedestrian 1 walks along the far kerb towards the car throughout."""

    def peds(t: float) -> np.ndarray:
        y, v = KERB_Y + 2.25 - 1.5 * t, 1.5
        if stops and y <= KERB_Y:
            y, v = KERB_Y, 0.0
        x = [45.0, 60.0 - 1.5 * t]
        return pedestrians_array(x, [y, -KERB_Y], [-math.pi / 2, math.pi], [v, 1.5])

    return peds


def test_pedestrian_stopping_at_kerb_never_brakes() -> None:
    """Walking towards the road, the pedestrian is on a collision course under the constant-
    velocity prediction, so Warning may come on; once it stands at the kerb nothing is predicted
    to touch it, so IWB never brakes. The same approach without stopping makes it brake."""
    stopper = _decisions(_towards_kerb(stops=True), 50 * KMH, 5.0)
    walker = _decisions(_towards_kerb(stops=False), 50 * KMH, 5.0)
    n_stop = round(1.5 / CONFIG.ts_s)  # first step standing at the kerb
    assert all(d.info[0] for d in stopper[:n_stop])  # seen and considered while approaching
    assert not any(d.braking or d.brake.any() for d in stopper)
    assert not any(d.warning for d in stopper[n_stop:])  # standing at the kerb: no conflict
    onset = [n for n, d in enumerate(walker) if d.brake_onset]
    assert len(onset) == 1 and walker[onset[0]].trigger == 0
    # It brakes only after the walker has passed the kerb (t = 1.5 s), not before.
    assert onset[0] > n_stop
    # Identical inputs until the stop: the outcomes differ only because one walker stopped.
    assert [d.warning for d in stopper[:n_stop]] == [d.warning for d in walker[:n_stop]]


def test_pedestrian_crossing_well_ahead_never_warns() -> None:
    """Crosses 2 m/s over a point the car reaches 5 s later: already gone (t_f ~ 3.6 s)."""

    def crossing(t: float) -> np.ndarray:
        return pedestrians_array(69.4, -1.0 + 2.0 * t, math.pi / 2, 2.0)

    assert not any(_drive(crossing, seconds=4.0))


def test_gating_and_latch() -> None:
    ctrl = IWBController(PROFILE, CONFIG)
    v = 40 * KMH
    ped = pedestrians_array(6.0, 0.0, math.pi / 2, 0.0)  # front gap 4.1 m < stopping ~7 m
    dec = ctrl.step(EgoState(0.0, 0.0, 0.0, v), ped)
    assert dec.information and dec.warning and dec.braking and dec.brake_onset
    assert dec.trigger == 0 and dec.trigger_id == 0
    assert dec.brake_min_distance_m < 0.0
    # Latched although the pedestrian vanishes, until the car stands still.
    dec = ctrl.step(EgoState(5.0, 0.0, 0.0, 2.0, -9.0), np.empty((0, 4)))
    assert dec.braking and not dec.brake_onset and not dec.warning
    dec = ctrl.step(EgoState(6.0, 0.0, 0.0, 0.0, 0.0), np.empty((0, 4)))
    assert not dec.braking


def test_warning_without_braking_far_away() -> None:
    """A standing pedestrian 3 s ahead at 50 km/h: Warning on, braking not yet needed."""
    v = 50 * KMH
    ctrl = IWBController(PROFILE, CONFIG)
    dec = ctrl.step(EgoState(0.0, 0.0, 0.0, v), pedestrians_array(3 * v, 0.2, 0.0, 0.0))
    assert dec.information and dec.warning and not dec.braking
    assert 0.0 < dec.t_min_s <= dec.t_f_s
    assert dec.min_distance_m < 0.0 < dec.brake_min_distance_m


def test_many_pedestrians_any_one_triggers() -> None:
    v = 40 * KMH
    rng = np.random.default_rng(0)
    far = np.column_stack(
        [
            rng.uniform(-200, 200, 99),
            rng.uniform(100, 300, 99),
            rng.uniform(-3, 3, 99),
            rng.uniform(0, 2, 99),
        ]
    )
    close = np.array([[6.0, 0.0, 0.0, 0.0]])
    peds = np.vstack([far[:50], close, far[50:]])
    dec = IWBController(PROFILE, CONFIG).step(EgoState(0, 0, 0, v), peds)
    assert dec.braking and dec.trigger == 50
    assert dec.info.shape == (100,) and dec.info[50]
    assert dec.info.sum() < 10  # the far ones are culled


def test_information_period_holds_results() -> None:
    cfg = IWBConfig(information_period_steps=10)
    ctrl = IWBController(PROFILE, cfg)
    v = 30 * KMH
    near = pedestrians_array(15.0, 0.0, 0.0, 0.0)
    far = pedestrians_array(500.0, 0.0, 0.0, 0.0)
    assert ctrl.step(EgoState(0, 0, 0, v), far, ["a"]).info[0] == np.False_
    # Same id, now near: the held OFF result stands until the next Information step...
    assert not ctrl.step(EgoState(0, 0, 0, v), near, ["a"]).information
    # ...while a new id is evaluated at once.
    assert ctrl.step(EgoState(0, 0, 0, v), near, ["b"]).information


def test_thesis_mode_runs_closed_loop() -> None:
    cfg = IWBConfig(information_mode="thesis")
    res = run_crossing(Crossing(30 * KMH, 1.0), PROFILE, cfg, with_iwb=True)
    assert not res.contact


def test_bad_states_are_rejected() -> None:
    ctrl = IWBController(PROFILE, CONFIG)
    with pytest.raises(StateError, match="not finite"):
        EgoState(0.0, float("nan"), 0.0, 1.0)
    with pytest.raises(StateError, match="no reversing"):
        EgoState(0.0, 0.0, 0.0, -1.0)
    with pytest.raises(StateError, match="pedestrian 1"):
        ctrl.step(EgoState(0, 0, 0, 1.0), [[1, 1, 0, 1], [2, float("inf"), 0, 1]])
    with pytest.raises(StateError, match=r"shape \(N, 4\)"):
        ctrl.step(EgoState(0, 0, 0, 1.0), [[1, 1, 0]])
    with pytest.raises(ValueError, match="ids"):
        ctrl.step(EgoState(0, 0, 0, 1.0), [[1, 1, 0, 1]], ["a", "b"])
