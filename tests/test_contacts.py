"""The traffic study's contact verdicts (docs/sumo.md section 3.1): the full-braking oracle on
synthetic crossings (brake model of docs/model.md section 9.1, defaults 10.2 m/s^2, 150 m/s^3)
and the track buffer."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from iwb.core.brake import BrakeActuator, speed_after
from iwb.core.contacts import (
    ContactTracks,
    EgoTrajectory,
    PedTrack,
    Verdict,
    _path_of,
    _poses,
    _stop_profiles,
    contact_verdict,
)
from iwb.core.geometry import distcarped
from iwb.core.params import AY_MAX_MPS2, TIME_EPS_S, BrakeModel, Geometry
from iwb.core.state import FloatArray

GEOM = Geometry()  # front 1.858, rear 2.17, half width 0.75
BRAKE = BrakeModel()  # 150 m/s^3 to 10.2 m/s^2: from 10 m/s, about 5.6 m and 1.05 s to stand
TS = 0.01
R_P = 0.25
X_PED = 100.0
"""The pedestrians' crossing line [m]: the car (along +x from 0) reaches it after ~10 s."""

PedPath = Callable[[FloatArray], tuple[FloatArray, FloatArray]]


def _scenario(
    ped_xy: PedPath, first_seen_s: float, v_mps: float = 10.0, end_s: float = 20.0
) -> tuple[EgoTrajectory, PedTrack]:
    """A car at constant speed along +x (CoM at x = v t) and a pedestrian on ``ped_xy(t)``;
    the contact is the first step with distcarped <= 0; the track runs from first sight to
    3 s after it."""
    t = np.round(np.arange(0.0, end_s, TS), 10)
    ego = EgoTrajectory(t, v_mps * t, 0.0 * t, 0.0 * t, np.full(t.size, v_mps))
    px, py = ped_xy(t)
    d = distcarped(ego.x_m, ego.y_m, ego.psi_rad, px, py, GEOM, R_P)
    assert (d <= 0.0).any(), "the scenario has no contact"
    t_contact = float(t[np.argmax(d <= 0.0)])
    seen = (t >= first_seen_s - 1e-9) & (t <= t_contact + 3.0 + 1e-9)
    return ego, PedTrack(first_seen_s, t_contact, t[seen], px[seen], py[seen])


def _verdict(ego: EgoTrajectory, ped: PedTrack, **kw: float) -> Verdict:
    return contact_verdict(ego, ped, GEOM, R_P, BRAKE, TS, **kw)


def _crossing(v_ped_mps: float, y_at_front_m: float, v_car_mps: float = 10.0) -> PedPath:
    """A pedestrian crossing x = X_PED towards +y at constant speed, at lateral offset
    ``y_at_front_m`` when the front bumper (minus r_p) reaches its line: a front contact when
    that offset is within the car's half width."""
    t_front = (X_PED - GEOM.front_m - R_P) / v_car_mps

    def xy(t: FloatArray) -> tuple[FloatArray, FloatArray]:
        return np.full(t.size, X_PED), y_at_front_m + v_ped_mps * (t - t_front)

    return xy


def _kerb_step(t_step_s: float, gap_m: float = 0.42, v_ped_mps: float = 1.5) -> PedPath:
    """A pedestrian standing at the kerb ``gap_m`` beside the car's path (x = X_PED + 2 m), who
    steps out towards +y at ``t_step_s``."""
    y0 = -(GEOM.half_width_m + R_P + gap_m)

    def xy(t: FloatArray) -> tuple[FloatArray, FloatArray]:
        return np.full(t.size, X_PED + 2.0), np.where(
            t < t_step_s, y0, y0 + v_ped_mps * (t - t_step_s)
        )

    return xy


def _standing(x_m: float, y_m: float) -> PedPath:
    def xy(t: FloatArray) -> tuple[FloatArray, FloatArray]:
        return np.full(t.size, x_m), np.full(t.size, y_m)

    return xy


def test_constant_crossing_seen_4_s_before_is_avoidable() -> None:
    ego, ped = _scenario(_crossing(1.4, -0.3), first_seen_s=0.0)
    ped = PedTrack(ped.t_contact_s - 4.0, ped.t_contact_s, *_trim(ped, ped.t_contact_s - 4.0))
    v = _verdict(ego, ped)
    assert v.kind == "avoidable"
    assert not v.side
    # the first sight has no velocity yet (one sample): foreseen from the next grid point
    assert v.t_foreseen_s - v.t_first_seen_s <= 0.1
    assert v.t_last_avoiding_s >= v.t_foreseen_s
    assert v.speed_at_contact_mps == pytest.approx(10.0)


def _trim(ped: PedTrack, from_s: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    keep = ped.t >= from_s - 1e-9
    return ped.t[keep], ped.x[keep], ped.y[keep]


def test_kerb_step_out_is_avoidable_only_before_the_change() -> None:
    t_front = (X_PED + 2.0 - GEOM.front_m - R_P) / 10.0
    t_step = t_front - 0.3
    ego, ped = _scenario(_kerb_step(t_step), first_seen_s=1.0)
    assert ped.t_contact_s - t_step == pytest.approx(0.3, abs=0.02)
    v = _verdict(ego, ped)
    assert v.kind == "avoidable_before_change", v.timeline()
    assert not v.side
    # braking while it stood avoids; the prediction foresees nothing before the step
    assert v.t_last_avoiding_s < t_step < v.t_foreseen_s <= v.t_contact_s


def test_seen_0_2_s_before_contact_in_front_is_unavoidable_front() -> None:
    t_contact = (X_PED - GEOM.front_m - R_P) / 10.0
    ego, ped = _scenario(_standing(X_PED, 0.0), first_seen_s=t_contact - 0.2)
    v = _verdict(ego, ped)
    assert (v.kind, v.side, v.t_last_avoiding_s) == ("unavoidable_front", False, -math.inf)
    assert v.t_foreseen_s == pytest.approx(v.t_first_seen_s, abs=TS)


def test_walking_into_the_side_is_unavoidable_side() -> None:
    t_mid = X_PED / 10.0  # the CoM passes the pedestrian's line

    def xy(t: FloatArray) -> tuple[FloatArray, FloatArray]:
        return np.full(t.size, X_PED), -(GEOM.half_width_m + R_P) + 1.5 * (t - t_mid)

    ego, ped = _scenario(xy, first_seen_s=t_mid - 0.5)
    v = _verdict(ego, ped)
    assert (v.kind, v.side) == ("unavoidable_side", True), v.timeline()


def test_a_pedestrian_walking_into_the_stopped_car_does_not_count() -> None:
    """Head-on walker: every braking car stands before the walker reaches it, and the walker
    then walks into it; only contacts while moving count, so late onsets still avoid."""

    def xy(t: FloatArray) -> tuple[FloatArray, FloatArray]:
        return X_PED - 1.5 * t, np.zeros(t.size)

    ego, ped = _scenario(xy, first_seen_s=3.0)
    v = _verdict(ego, ped)
    assert v.kind == "avoidable"
    assert v.t_contact_s - v.t_last_avoiding_s < 1.0
    # that onset's car stands short of where the walker is at the end of its track: the
    # walker walked into the standing car
    k = int(np.searchsorted(ego.t_s, v.t_last_avoiding_s - 1e-9))
    path = _path_of(ego)
    s, speed = _stop_profiles(path, path.s_step[[k]], ego.v_mps[[k]], BRAKE, TS, np.array([1000]))
    assert speed[0, -1] == 0.0
    assert ped.x[-1] < s[0, -1] + GEOM.front_m


def test_timeline_text() -> None:
    v = Verdict("avoidable", 12.3, 13.1, 13.4, 14.2, 21.3 / 3.6, False)
    assert v.timeline() == (
        "seen 12.30 s, foreseen 13.10 s, last avoiding onset 13.40 s, contact 14.20 s at "
        "21.3 km/h (front)"
    )
    never = Verdict("unavoidable_side", 1.0, math.inf, -math.inf, 1.2, 5.0, True)
    assert never.timeline() == (
        "seen 1.00 s, foreseen never, no avoiding onset, contact 1.20 s at 18.0 km/h (side)"
    )


@settings(max_examples=25, deadline=None)
@given(
    v_car=st.floats(5.0, 15.0),
    v_ped=st.floats(0.5, 3.0),
    y_at_front=st.floats(-0.7, 0.7),
    lead_s=st.floats(0.1, 8.0),
)
def test_verdict_fields_are_ordered_and_match_the_kind(
    v_car: float, v_ped: float, y_at_front: float, lead_s: float
) -> None:
    ego, ped = _scenario(_crossing(v_ped, y_at_front, v_car), 0.0, v_car, end_s=25.0)
    assume(ped.t_contact_s - lead_s >= 0.5)
    first = ped.t_contact_s - lead_s
    v = _verdict(ego, PedTrack(first, ped.t_contact_s, *_trim(ped, first)))
    # Times come from two clocks (the track's first sample and the ego's logged steps): ordered
    # to within TIME_EPS_S, not bit for bit (10.780000000000001 s vs 10.78 s was seen).
    eps = TIME_EPS_S
    if math.isfinite(v.t_foreseen_s):
        assert v.t_first_seen_s - eps <= v.t_foreseen_s <= v.t_contact_s + eps
    if math.isfinite(v.t_last_avoiding_s):
        assert v.t_first_seen_s - eps <= v.t_last_avoiding_s < v.t_contact_s
    if v.kind.startswith("unavoidable"):
        assert v.t_last_avoiding_s == -math.inf
        assert v.kind == ("unavoidable_side" if v.side else "unavoidable_front")
    elif v.kind == "avoidable":
        assert v.t_foreseen_s <= v.t_last_avoiding_s
    else:
        assert v.kind == "avoidable_before_change"
        assert -math.inf < v.t_last_avoiding_s < v.t_foreseen_s


def test_braking_profiles_are_the_brake_actuators_on_a_curve() -> None:
    """Vectorised braking == BrakeActuator.step + speed_after step by step, exactly, on a
    20 m radius curve (friction circle active)."""
    radius, v0 = 20.0, 12.0
    t = np.arange(0.0, 8.0, TS)
    a = v0 * t / radius
    ego = EgoTrajectory(t, radius * np.sin(a), radius * (1 - np.cos(a)), a, np.full(t.size, v0))
    path = _path_of(ego)
    ks = np.array([0, 150, 300])
    steps = np.array([400, 400, 60])
    s, v = _stop_profiles(path, path.s_step[ks], ego.v_mps[ks], BRAKE, TS, steps)
    for row, k in enumerate(ks):
        act, s_ref, v_ref = BrakeActuator(BRAKE, TS), [float(path.s_step[k])], [v0]
        while v_ref[-1] > 0.0 and len(s_ref) <= steps[row]:
            i = max(int(np.searchsorted(path.s, s_ref[-1], side="right")) - 1, 0)
            ay = min(v_ref[-1] ** 2 * abs(float(path.kappa[i])), AY_MAX_MPS2)
            vn, ds = speed_after(v_ref[-1], act.step(True, ay), TS)
            s_ref.append(s_ref[-1] + ds)
            v_ref.append(vn)
        n = len(s_ref)
        assert s[row, :n].tolist() == s_ref and v[row, :n].tolist() == v_ref
        assert (s[row, n:] == s_ref[-1]).all()
    assert v[0, -1] == 0.0 and v[2, -1] > 0.0  # the last ran out of steps
    # the curve's grip limit: the first full-braking decel is below the peak, and poses stay
    # on the circle
    x, y, _ = _poses(path, s[0])
    assert np.allclose(np.hypot(x, y - radius), radius, atol=1e-3)


# --- the track buffer ----------------------------------------------------------------------


def _feed(tracks: ContactTracks, t0: float, t1: float, peds: dict[str, float]) -> None:
    """Update every 0.01 s from t0 to t1 inclusive with pedestrians at (x, 0)."""
    for i in range(round((t1 - t0) / TS) + 1):
        t = round(t0 + i * TS, 10)
        tracks.update(t, list(peds), np.array([[x + t, 0.0] for x in peds.values()]))


def test_tracks_window_first_seen_and_freezing() -> None:
    tracks = ContactTracks(window_s=10.0, after_s=3.0, ts_s=TS)
    _feed(tracks, 0.0, 15.0, {"a": 0.0, "b": 50.0})
    tracks.contact(15.0, "a")
    tracks.contact(15.5, "a")  # a later contact of the same pedestrian is ignored
    _feed(tracks, 15.01, 20.0, {"a": 0.0, "b": 50.0})
    ((pid, tr),) = tracks.tracks().items()
    assert pid == "a" and tr.t_first_seen_s == 0.0 and tr.t_contact_s == 15.0
    assert tr.t[0] == pytest.approx(5.0) and tr.t[-1] == pytest.approx(18.0)
    assert np.all(np.diff(tr.t) > 0) and tr.t.size == 1301
    assert np.allclose(tr.x, tr.t) and np.all(tr.y == 0.0)


def test_tracks_keep_a_recent_first_sight_and_the_current_track_at_the_end() -> None:
    tracks = ContactTracks(window_s=10.0, after_s=3.0, ts_s=TS)
    _feed(tracks, 0.0, 2.0, {"a": 0.0})
    _feed(tracks, 2.01, 4.0, {"a": 0.0, "b": 0.0})
    tracks.contact(4.0, "a")
    _feed(tracks, 4.01, 5.0, {"a": 0.0, "b": 0.0})
    tracks.contact(5.0, "b")
    got = tracks.tracks()
    assert list(got) == ["a", "b"]  # by contact time
    assert got["a"].t[0] == 0.0 and got["a"].t[-1] == pytest.approx(5.0)  # still open
    assert got["b"].t_first_seen_s == pytest.approx(2.01) and got["b"].t.size == 300


def test_tracks_contact_before_the_steps_update_keeps_one_sample() -> None:
    tracks = ContactTracks(after_s=0.05)
    _feed(tracks, 0.0, 1.0, {"a": 0.0})
    tracks.contact(1.01, "a")
    _feed(tracks, 1.01, 2.0, {"a": 0.0})
    tr = tracks.tracks()["a"]
    assert tr.t[-1] == pytest.approx(1.06) and np.all(np.diff(tr.t) > 0)


def test_tracks_sweep_unseen_pedestrians() -> None:
    tracks = ContactTracks(window_s=10.0, after_s=0.0, ts_s=TS)
    _feed(tracks, 0.0, 2.0, {"gone": 0.0, "back": 0.0})
    _feed(tracks, 2.01, 11.0, {"other": 0.0})
    _feed(tracks, 11.01, 11.5, {"back": 0.0})  # unseen 9 s: the same sight
    _feed(tracks, 11.51, 13.0, {"other": 0.0})  # "gone" unseen for more than 10 s: swept
    assert "gone" not in tracks._recent and "back" in tracks._recent
    _feed(tracks, 13.01, 13.5, {"gone": 0.0})
    tracks.contact(13.5, "gone")
    tracks.contact(13.5, "back")
    got = tracks.tracks()
    assert got["gone"].t_first_seen_s == pytest.approx(13.01)  # a new sight
    assert got["back"].t_first_seen_s == 0.0
    assert got["back"].t[0] == pytest.approx(11.01) and got["back"].t[-1] == pytest.approx(11.5)


def test_tracks_input_checks() -> None:
    with pytest.raises(ValueError, match="window_s"):
        ContactTracks(window_s=0.0)
    with pytest.raises(ValueError, match="2 ids but 1 positions"):
        ContactTracks().update(0.0, ["a", "b"], np.zeros((1, 2)))
    tracks = ContactTracks()
    tracks.contact(1.0, "never_seen")
    tracks.update(1.01, ["never_seen"], np.array([[1.0, 2.0]]))
    tr = tracks.tracks()["never_seen"]
    assert tr.t_first_seen_s == 1.0 and tr.t.tolist() == [1.01]


def test_the_oracle_brakes_after_the_brake_dead_time() -> None:
    """Full braking from an onset with a 0.1 s dead time: the car keeps its speed for those
    10 steps, then brakes exactly as without one (a stop v0 * 0.1 s further, as the plug-in's
    act stage holds the command; sumo_ego_aeb's brake chain)."""
    import dataclasses

    ego, _ = _scenario(_crossing(1.5, 0.0), first_seen_s=0.0)
    path = _path_of(ego)
    k = np.array([100])
    slow = dataclasses.replace(BRAKE, dead_time_s=0.1)
    s0, v0 = _stop_profiles(path, path.s_step[k], ego.v_mps[k], BRAKE, TS, np.array([1000]))
    s1, v1 = _stop_profiles(path, path.s_step[k], ego.v_mps[k], slow, TS, np.array([1000]))
    assert (v1[0, :11] == ego.v_mps[100]).all() and v1[0, 11] < ego.v_mps[100]
    assert v1[0, 10:] == pytest.approx(v0[0, : v1.shape[1] - 10], abs=1e-12)
    assert s1[0, -1] - s0[0, -1] == pytest.approx(0.1 * ego.v_mps[100], abs=1e-9)
