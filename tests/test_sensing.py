"""Perception models (onboard sensor, V2X, ego noise) and the tracker: their statistics, without
SUMO (the SUMO-facing parts are in test_sensing_sumo.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iwb.core.params import ConfigError
from iwb.core.perception import Observation
from iwb.core.sensing import (
    EgoNoise,
    EgoNoiseSpec,
    Measurement,
    OnboardSensor,
    OnboardSpec,
    SensedPerceive,
    SensingSpec,
    TrackBank,
    TrackerSpec,
    V2XChannel,
    V2XSpec,
    _combine,
    cv_transition,
    load_sensing,
    sensing_from_mapping,
)
from iwb.core.state import EgoState

TS = 0.01
EGO = EgoState(0.0, 0.0, 0.0, 10.0)
POSE = (0.0, 0.0, 0.0)


def _frames(
    sensor: OnboardSensor,
    xy: np.ndarray,
    vel: np.ndarray,
    steps: int,
    blocked: np.ndarray | None = None,
) -> list[tuple[int, list[Measurement]]]:
    ids = [f"p{i}" for i in range(xy.shape[0])]
    return [(k, sensor.frame(k, k * TS, POSE, ids, xy, vel, blocked)) for k in range(steps)]


# ------------------------------------------------------------------------------------ specs
def test_spec_from_toml_and_errors(tmp_path) -> None:
    f = tmp_path / "radar.toml"
    f.write_text("[onboard]\nrate_hz = 20\nlatency_s = 0.1\n[v2x]\nloss = 0.2\n")
    spec = load_sensing(f)
    assert spec.name == "radar" and spec.onboard is not None and spec.v2x is not None
    assert spec.onboard.rate_hz == 20 and spec.v2x.loss == 0.2 and not spec.perfect
    assert SensingSpec().perfect and not SensingSpec().tracked
    with pytest.raises(ConfigError, match=r"unknown key 'onboard\.rate'"):
        sensing_from_mapping({"onboard": {"rate": 20}})
    with pytest.raises(ConfigError, match=r"key 'onboard\.p_detect' must be in"):
        sensing_from_mapping({"onboard": {"p_detect": 1.5}})
    with pytest.raises(ConfigError, match=r"key 'v2x\.loss'"):
        sensing_from_mapping({"v2x": {"loss": 1.0}})
    with pytest.raises(ConfigError, match="whole number"):
        OnboardSensor(OnboardSpec(rate_hz=30), TS, 0)
    assert SensingSpec(v2x=V2XSpec(latency_s=0.2)).timeout_s == pytest.approx(5.7)
    assert SensingSpec(onboard=OnboardSpec()).timeout_s == 1.0


# ---------------------------------------------------------------------------------- onboard
def test_onboard_rate_latency_and_noise() -> None:
    spec = OnboardSpec(
        rate_hz=20,
        latency_s=0.05,
        jitter_s=0.02,
        pos_sigma_m=0.3,
        speed_sigma_mps=0.2,
        heading_sigma_deg=5.0,
    )
    sensor = OnboardSensor(spec, TS, seed=3)
    xy = np.array([[20.0 + 0.5 * i, 2.0] for i in range(40)])
    vel = np.tile([1.5, 0.0], (40, 1))
    frames = _frames(sensor, xy, vel, 1000)  # 10 s
    with_meas = [k for k, ms in frames if ms]
    assert len(with_meas) == 200 and all(k % 5 == 0 for k in with_meas)  # 20 Hz
    ms = [m for _, f in frames for m in f]
    delay = np.array([m.t_avail_s - m.t_meas_s for m in ms])
    assert delay.min() >= 0.05 and delay.max() <= 0.07
    assert delay.mean() == pytest.approx(0.06, abs=0.001)
    z = np.array([m.z for m in ms])
    truth = np.array([xy[int(m.pid[1:])] for m in ms])
    err = z[:, :2] - truth
    assert err.std(axis=0) == pytest.approx([0.3, 0.3], rel=0.05)
    assert abs(err.mean()) < 0.02
    speed = np.hypot(z[:, 2], z[:, 3])
    assert (speed - 1.5).std() == pytest.approx(0.2, rel=0.05)
    head = np.degrees(np.arctan2(z[:, 3], z[:, 2]))
    assert head.std() == pytest.approx(5.0, rel=0.05)


def test_onboard_detection_probability_and_dropout_streaks() -> None:
    spec = OnboardSpec(rate_hz=100, p_detect=0.7, dropout_frames=4.0)
    sensor = OnboardSensor(spec, TS, seed=11)
    xy = np.array([[10.0, float(i)] for i in range(20)])
    frames = _frames(sensor, xy, np.zeros((20, 2)), 5000)
    hits = np.zeros((5000, 20), dtype=bool)
    for k, ms in frames:
        for m in ms:
            hits[k, int(m.pid[1:])] = True
    assert hits.mean() == pytest.approx(0.7, abs=0.02)
    streaks = []
    for col in hits.T:
        run = 0
        for h in col:
            if not h:
                run += 1
            elif run:
                streaks.append(run)
                run = 0
    assert np.mean(streaks) == pytest.approx(4.0, rel=0.08)


def test_onboard_range_field_of_view_and_line_of_sight() -> None:
    spec = OnboardSpec(range_m=50.0, fov_deg=120.0)
    sensor = OnboardSensor(spec, TS, seed=0)

    def polar(r: float, deg: float) -> tuple[float, float]:
        return r * math.cos(math.radians(deg)), r * math.sin(math.radians(deg))

    at = [(49.0, 0.0), (51.0, 0.0), polar(20, 55), polar(20, 65), (-5.0, 0.0), (30.0, 1.0)]
    xy = np.array(at)
    blocked = np.array([False, False, False, False, False, True])
    ms = sensor.frame(0, 0.0, POSE, [f"p{i}" for i in range(6)], xy, np.zeros((6, 2)), blocked)
    assert sorted(m.pid for m in ms) == ["p0", "p2"]  # in range and FOV, not blocked
    # the boresight follows the mount yaw: a rear sensor sees only p4
    rear = OnboardSensor(OnboardSpec(range_m=50.0, fov_deg=120.0, mount_yaw_deg=180.0), TS, 0)
    pose = rear.mount(EGO, (0.0, 0.0))
    ms = rear.frame(0, 0.0, pose, [f"p{i}" for i in range(6)], xy, np.zeros((6, 2)), None)
    assert [m.pid for m in ms] == ["p4"]


def test_same_seed_same_draws_whatever_else_is_seen() -> None:
    """A pedestrian's noise and misses depend on (seed, id, frame), not on the others."""
    spec = OnboardSpec(pos_sigma_m=0.5, p_detect=0.8)

    def of_y(seed: int, others: bool) -> list[tuple[int, tuple[float, ...]]]:
        ids = ["x", "y"] if others else ["y"]
        xy = np.array([[5.0, 0.0], [6.0, 0.0]] if others else [[6.0, 0.0]])
        sensor = OnboardSensor(spec, TS, seed)
        vel = np.zeros((len(ids), 2))
        frames = [(k, sensor.frame(k, k * TS, POSE, ids, xy, vel, None)) for k in range(100)]
        return [(k, tuple(m.z[:2])) for k, ms in frames for m in ms if m.pid == "y"]

    alone, crowd = of_y(5, False), of_y(5, True)
    assert 60 <= len(alone) < 100 and alone == crowd
    assert of_y(6, False) != alone


# -------------------------------------------------------------------------------------- V2X
def _v2x_run(spec: V2XSpec, traj, steps: int, seed: int = 1) -> list[Measurement]:
    ch = V2XChannel(spec, TS, seed)
    out = []
    for k in range(steps):
        xy, vel = traj(k * TS)
        out += ch.messages(k, k * TS, (0.0, 0.0), ["p"], np.array([xy]), np.array([vel]))
    return out


def test_v2x_generation_rules() -> None:
    spec = V2XSpec()
    standing = _v2x_run(spec, lambda t: ((10.0, 0.0), (0.0, 0.0)), 2001)
    assert [round(m.t_meas_s, 2) for m in standing] == [0.0, 5.0, 10.0, 15.0, 20.0]
    walking = _v2x_run(spec, lambda t: ((10.0 + 1.4 * t, 0.0), (1.4, 0.0)), 1001)
    gaps = np.diff([m.t_meas_s for m in walking])
    assert gaps == pytest.approx(np.full(len(gaps), 2.9))  # first check with > 4 m: 4.06 m

    # a turn at 7 deg/s -> a message every 0.6 s (4.2 deg > 4 deg; 3.5 deg after 0.5 s)
    def turning(t: float):
        h = math.radians(7.0 * t)
        return (10.0, 0.0), (1.0 * math.cos(h), 1.0 * math.sin(h))

    turns = _v2x_run(spec, turning, 301)
    assert np.diff([m.t_meas_s for m in turns]) == pytest.approx(np.full(len(turns) - 1, 0.6))
    # speed change > 0.5 m/s within one check
    starts = _v2x_run(spec, lambda t: ((10.0, 0.0), (0.0 if t < 1.0 else 1.0, 0.0)), 150)
    assert [round(m.t_meas_s, 2) for m in starts] == [0.0, 1.0]


def test_v2x_loss_latency_and_positioning_error() -> None:
    spec = V2XSpec(loss=0.3, latency_s=0.1, jitter_s=0.05, pos_sigma_m=0.8, t_gen_max_s=0.1)
    ms = _v2x_run(spec, lambda t: ((20.0, 5.0), (0.0, 0.0)), 20_000, seed=2)
    assert len(ms) / 2000 == pytest.approx(0.7, abs=0.03)
    delay = np.array([m.t_avail_s - m.t_meas_s for m in ms])
    assert delay.min() >= 0.1 and delay.max() <= 0.15
    err = np.array([m.z[:2] for m in ms]) - [20.0, 5.0]
    assert err.std(axis=0) == pytest.approx([0.8, 0.8], rel=0.06)
    far = _v2x_run(V2XSpec(range_m=10.0), lambda t: ((20.0, 5.0), (0.0, 0.0)), 100)
    assert far == []


# ---------------------------------------------------------------------------------- tracker
def test_tracker_matches_filterpy() -> None:
    """The ``cv`` tracker is the textbook CV Kalman filter: filterpy's KalmanFilter on the
    same measurements gives the same means and covariances."""
    filterpy = pytest.importorskip("filterpy.kalman")
    rng = np.random.default_rng(0)
    spec = TrackerSpec(accel_sigma_mps2=0.7, model="cv")
    bank = TrackBank(spec, vp_max_mps=4.0)
    ref = filterpy.KalmanFilter(dim_x=4, dim_z=2)
    t = t_prev = 0.0
    for k in range(60):
        z = np.array([1.2 * t + rng.normal(0, 0.3), 0.5 * t + rng.normal(0, 0.3)])
        m = Measurement("p", t, t, np.array([z[0], z[1], math.nan, math.nan]), 0.3, 0.0, 0.0, 1)
        if k == 0:
            ref.x = np.array([z[0], z[1], 0.0, 0.0])
            ref.P = np.diag([0.09, 0.09, 16.0, 16.0])
        else:
            f, q = cv_transition(t - t_prev)
            ref.predict(F=f, Q=0.49 * q)
            ref.update(z, R=np.eye(2) * 0.09, H=np.eye(4)[:2])
        bank.update([m])
        assert bank.x["p"] == pytest.approx(ref.x, abs=1e-9)
        assert bank.p["p"] == pytest.approx(ref.P, abs=1e-9)
        t_prev = t
        t += 0.05 if k % 3 else 0.1  # uneven frame times
    sd = np.sqrt(np.diag(bank.p["p"]))[2:]
    assert np.all(np.abs(bank.x["p"][2:] - [1.2, 0.5]) < 3 * sd)  # consistent with its P
    # TrackBank.predict (latency compensation) is filterpy's predict too, process noise included
    for dt in (0.01, 0.37):
        _, xs, ps, _ = bank.predict(t_prev + dt)
        f, q = cv_transition(dt)
        x_ref, p_ref = filterpy.predict(bank.x["p"], bank.p["p"], f, 0.49 * q)
        assert xs[0] == pytest.approx(x_ref, abs=1e-9) and ps[0] == pytest.approx(p_ref, abs=1e-9)


def test_prediction_adds_the_white_noise_acceleration() -> None:
    """predict(t) = F P F' + sigma_a^2 Q(dt) (cv_transition's docstring, written out here):
    the velocity variance grows by sigma_a^2 dt^2, which F P F' alone leaves unchanged."""
    sigma_a, dt = 0.7, 0.4
    bank = TrackBank(TrackerSpec(accel_sigma_mps2=sigma_a, model="cv"), vp_max_mps=4.0)
    z = np.array([3.0, -1.0, 1.2, 0.5])
    bank.update([Measurement("p", 0.0, 0.0, z, 0.3, 0.2, 0.1, 1)])
    p0 = bank.p["p"]
    _, xs, ps, ages = bank.predict(dt)
    f = np.eye(4)
    f[0, 2] = f[1, 3] = dt
    a, b, c = dt**4 / 4, dt**3 / 2, dt**2
    q = np.array([[a, 0, b, 0], [0, a, 0, b], [b, 0, c, 0], [0, b, 0, c]])
    assert ages[0] == dt and xs[0] == pytest.approx(f @ z, rel=1e-12)
    # another summation order than TrackBank's: 1e-12 relative (entries ~0.01-1)
    assert ps[0] == pytest.approx(f @ p0 @ f.T + sigma_a**2 * q, rel=1e-12, abs=1e-15)
    vel_growth = np.diag(ps[0])[2:] - np.diag(p0)[2:]
    assert vel_growth == pytest.approx([(sigma_a * dt) ** 2] * 2, rel=1e-9)


def _walk_then_stop(bank: TrackBank, seed: int) -> list[float]:
    """Noisy 20 Hz measurements of a walker at 1.4 m/s who stops at t = 2 s; the track's
    speed error [m/s] at every frame from the stop on."""
    rng = np.random.default_rng(seed)
    errors = []
    for k in range(60):
        t = 0.05 * k
        v = 1.4 if t < 2.0 else 0.0
        x = 1.4 * min(t, 2.0)
        n = rng.normal(0.0, 0.1, 4)
        z = np.array([x + n[0], n[1], v + n[2], n[3]])
        bank.update([Measurement("p", t, t, z, 0.1, 0.1, 0.1, 1)])
        if t >= 2.0:
            errors.append(float(np.hypot(bank.x["p"][2] - v, bank.x["p"][3])))
    return errors


def test_an_imm_of_two_equal_models_is_the_cv_filter() -> None:
    """The IMM's mixing, per-model updates and combination are exact: with both models'
    process noise equal it gives the single CV filter's means and covariances (1e-9)."""
    imm = TrackBank(TrackerSpec(imm_accel_sigma_mps2=(0.7, 0.7)), vp_max_mps=4.0)
    cv = TrackBank(TrackerSpec(accel_sigma_mps2=0.7, model="cv"), vp_max_mps=4.0)
    _walk_then_stop(imm, 3)
    _walk_then_stop(cv, 3)
    assert imm.x["p"] == pytest.approx(cv.x["p"], abs=1e-9)
    assert imm.p["p"] == pytest.approx(cv.p["p"], abs=1e-9)
    for t in (3.0, 3.4):
        a, b = imm.predict(t), cv.predict(t)
        assert a[1] == pytest.approx(b[1], abs=1e-9) and a[2] == pytest.approx(b[2], abs=1e-9)


def test_the_imm_combines_its_models_by_moment_matching() -> None:
    """The combined track of two models is the mixture's mean and covariance: the weighted
    covariances plus the spread of the means (two models 2 m apart at 0.5 / 0.5 add 1 m^2)."""
    xs = np.array([[0.0, 0.0, 1.0, 0.0], [2.0, 0.0, 1.0, 0.0]])
    ps = np.stack([np.eye(4) * 0.1, np.eye(4) * 0.3])
    x, p = _combine(xs, ps, np.array([0.5, 0.5]))
    assert x == pytest.approx([1.0, 0.0, 1.0, 0.0])
    want = np.eye(4) * 0.2
    want[0, 0] += 1.0
    assert p == pytest.approx(want, abs=1e-12)


def test_the_imm_follows_a_stop_sooner_than_the_cv_filter() -> None:
    """A walker stopping at once: the default IMM (0.5 / 4 m/s^2) switches to its manoeuvre
    model and its speed error falls below 0.3 m/s within fewer frames than the CV filter's
    (1 m/s^2) on every seed."""
    for seed in range(5):
        imm = TrackBank(TrackerSpec(), vp_max_mps=4.0)
        cv = TrackBank(TrackerSpec(model="cv"), vp_max_mps=4.0)
        e_imm, e_cv = _walk_then_stop(imm, seed), _walk_then_stop(cv, seed)
        settle = [next(i for i, e in enumerate(err) if max(err[i:]) < 0.3) for err in (e_imm, e_cv)]
        assert settle[0] < settle[1], (seed, settle)
    with pytest.raises(ConfigError, match=r"tracker\.model"):
        TrackerSpec(model="kf")


def test_tracker_compensates_latency_and_drops_stale_and_old_tracks() -> None:
    bank = TrackBank(TrackerSpec(), vp_max_mps=4.0, timeout_s=0.5)
    lat = 0.2
    for k in range(0, 200, 5):  # exact measurements of x = 1.5 t, 20 Hz, 200 ms late
        t = k * TS
        bank.update(
            [Measurement("p", t, t + lat, np.array([1.5 * t, 0.0, 1.5, 0.0]), 0.0, 0.0, 0.0, 1)]
        )
    ids, x, p, age = bank.predict(1.95 + lat)  # now = last measurement + latency
    assert ids == ["p"] and age[0] == pytest.approx(lat)
    assert x[0, 0] == pytest.approx(1.5 * (1.95 + lat), abs=1e-3)  # not 1.5 * 1.95
    assert p[0, 0, 0] > bank.p["p"][0, 0]  # uncertainty grows with the prediction
    old = Measurement("p", 1.0, 2.5, np.array([0.0, 0.0, 0.0, 0.0]), 0.0, 0.0, 0.0, 2)
    bank.update([old])
    assert bank.stale == 1 and bank.x["p"][0] == pytest.approx(1.5 * 1.95, abs=1e-3)
    bank.drop_older_than(1.95 + 0.6)
    assert bank.predict(3.0)[0] == []


def test_sensed_perceive_fuses_sources_and_never_exceeds_vp_max() -> None:
    spec = SensingSpec(
        onboard=OnboardSpec(rate_hz=10, pos_sigma_m=0.5, speed_sigma_mps=3.0),
        v2x=V2XSpec(latency_s=0.3),
    )
    per = SensedPerceive(spec, TS, vp_max_mps=4.0, seed=1)
    top = 0.0
    for k in range(300):
        t = k * TS
        obs = Observation(
            t,
            EGO,
            (1.0, 0.0),
            ("p",),
            np.array([[10.0, 1.5 * t]]),
            np.array([0.3]),
            lambda pid, t=t: (math.pi / 2, 1.5),
            np.array([math.nan]),
            np.array([math.nan]),
        )
        pc = per(obs)
        if pc.ped_ids:
            assert pc.cov is not None and pc.cov.shape == (1, 4, 4)
            top = max(top, float(pc.peds[0, 3]))
    assert top <= 4.0
    assert per.delivered > 30 and per.v2x is not None and per.v2x.generated >= 2
    assert pc.cov is not None
    assert abs(pc.peds[0, 1] - 1.5 * 2.99) < 3 * math.sqrt(pc.cov[0, 1, 1])  # consistent


# ---------------------------------------------------------------------------------- the ego
def test_ego_noise_is_gauss_markov() -> None:
    noise = EgoNoise(
        EgoNoiseSpec(pos_sigma_m=0.4, heading_sigma_deg=2.0, correlation_s=0.5), TS, seed=4
    )
    e = np.array([[s.x, s.psi] for s in (noise(EGO) for _ in range(200_000))])
    assert e[:, 0].std() == pytest.approx(0.4, rel=0.06)
    assert np.degrees(e[:, 1]).std() == pytest.approx(2.0, rel=0.06)
    x = e[:, 0] - e[:, 0].mean()
    lag = 50  # 0.5 s: correlation e^-1
    r = float(np.dot(x[:-lag], x[lag:]) / np.dot(x, x))
    assert r == pytest.approx(math.exp(-1.0), abs=0.06)
    assert all(noise(EgoState(0, 0, 0, 0.0)).v >= 0.0 for _ in range(100))


def test_shipped_sensing_specs_load() -> None:
    from iwb.scenario import SCENARIOS_DIR

    files = sorted((SCENARIOS_DIR / "sensing").glob("*.toml"))
    assert len(files) >= 2
    for f in files:
        spec = load_sensing(f)
        assert spec.name == f.stem and not spec.perfect


@pytest.mark.parametrize("model", ["imm", "cv"])
def test_a_v2x_message_replaces_the_track_velocity(model: str) -> None:
    """A walker's VRU awareness messages while it walks at 1.4 m/s towards the road, then the
    message its stop triggers (speed 0, 1.5 m further than the track predicts): with
    ``v2x_velocity = "message"`` (the default) the track stands with the message's velocity
    and noise, its position still fused; fused (``"fuse"``), the position innovation drives
    the track's velocity up and it walks on towards the road (the kerb near miss traced in
    docs/recommended.md)."""
    src = 2  # SRC_V2X
    got = {}
    for mode in ("message", "fuse"):
        bank = TrackBank(TrackerSpec(model=model, v2x_velocity=mode), vp_max_mps=2.5)
        for t, y, vy in ((0.0, -7.0, 1.4), (0.6, -6.2, 0.6)):
            bank.update([Measurement("p", t, t, np.array([0.0, y, 0.0, vy]), 0.3, 0.3, 0.1, src)])
        stop = np.array([0.1, -3.6, 0.25, 0.0])
        bank.update([Measurement("p", 2.2, 2.2, stop, 0.3, 0.3, 0.1, src)])
        got[mode] = bank.x["p"].copy(), bank.p["p"].copy()
    x, p = got["message"]
    assert x[2:] == pytest.approx(stop[2:], abs=1e-12)
    assert p[2:, 2:] == pytest.approx(np.eye(2) * 0.09, abs=1e-12)  # the message's R (0.3 m/s)
    assert (p[:2, 2:] == 0).all()
    assert -5.3 < x[1] < -3.6  # the position between the prediction and the message
    assert got["fuse"][0][3] > 0.4  # fused: still walking towards the road
    with pytest.raises(ConfigError, match=r"tracker\.v2x_velocity"):
        TrackerSpec(v2x_velocity="latest")


def test_a_walker_at_the_edge_of_the_field_of_view_keeps_one_track() -> None:
    """A walker standing on the edge of the radar's field of view (60 deg off its axis),
    measured with noise and 100 ms late: while it is measured its track lives on, even when
    its noisy mean falls outside the view (before, every few frames a new track started from
    one raw measurement); once it truly leaves the view it is dropped."""
    spec = SensingSpec(
        onboard=OnboardSpec(fov_deg=120.0, latency_s=0.1, pos_sigma_m=0.3, speed_sigma_mps=0.3)
    )
    per = SensedPerceive(spec, TS, vp_max_mps=2.5, seed=3)
    edge = math.radians(59.5)
    xy = np.array([[10.0 * math.cos(edge), 10.0 * math.sin(edge)]])
    seen = 0
    for k in range(400):
        t = k * TS
        inside = t < 3.0
        # then it walks off sideways at 2 m/s, out of the view within about 0.1 s
        where = xy if inside else xy + np.array([[0.0, 2.0 * (t - 3.0)]])
        motion = (0.0, 0.0) if inside else (math.pi / 2, 2.0)
        obs = Observation(
            t,
            EgoState(0.0, 0.0, 0.0, 0.0),
            (0.0, 0.0),
            ("p",),
            where,
            np.array([0.3]),
            lambda pid, motion=motion: motion,
            np.array([math.nan]),
            np.array([math.nan]),
        )
        pc = per(obs)
        seen += int(inside and bool(pc.ped_ids))
    assert per.tracks.started == 1
    assert seen > 280  # tracked from its first frame (after the latency) to 3 s
    assert pc.ped_ids == []  # gone once out of view (the track timeout is 1 s)
