"""The compiled kernels give the same decisions as the pure-numpy path (issue 5)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from iwb.core import kernels
from iwb.core.controller import IWBController
from iwb.core.derived import derive
from iwb.core.modules import predict_braking, predict_warning
from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.pointmass import demo_grid
from iwb.core.state import EgoState

pytestmark = pytest.mark.skipif(not kernels.HAVE_NUMBA, reason="numba not installed")

PROFILE = load_profile()
FAST = IWBConfig(kernel="numba")
SLOW = IWBConfig(kernel="numpy")


def _random_case(rng: np.random.Generator) -> tuple[EgoState, np.ndarray]:
    v = float(rng.uniform(0.0, 20.0))
    ay = float(rng.choice([0.0, rng.uniform(-6.0, 6.0)]))
    ax = float(rng.choice([0.0, rng.uniform(-8.0, 2.0)]))
    ego = EgoState(
        float(rng.uniform(-50, 50)),
        float(rng.uniform(-50, 50)),
        float(rng.uniform(-4, 4)),
        v,
        ax,
        ay,
    )
    n = int(rng.integers(1, 30))
    # Around the car's path (many on or near a collision course) and far away.
    ahead = rng.uniform(0.0, 40.0, n)
    lateral = rng.normal(0.0, 4.0, n)
    c, s = math.cos(ego.psi), math.sin(ego.psi)
    x = ego.x + ahead * c - lateral * s
    y = ego.y + ahead * s + lateral * c
    far = rng.random(n) < 0.2
    x[far] += 200.0
    peds = np.column_stack([x, y, rng.uniform(-np.pi, np.pi, n), rng.uniform(0.0, 3.0, n)])
    return ego, peds


def _same(a: object, b: object) -> None:
    for f in ("information", "warning", "braking", "brake_onset", "trigger", "trigger_id"):
        assert getattr(a, f) == getattr(b, f), f
    for f in ("info", "warn", "brake"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    for f in ("min_distance_m", "t_min_s", "brake_min_distance_m", "t_f_s", "a_exp_mps2"):
        assert getattr(a, f) == pytest.approx(getattr(b, f), abs=1e-9), f


def test_random_states_same_decisions() -> None:
    rng = np.random.default_rng(5)
    fast, slow = IWBController(PROFILE, FAST), IWBController(PROFILE, SLOW)
    flags = np.zeros(3)
    for _ in range(1500):
        ego, peds = _random_case(rng)
        a, b = fast.step(ego, peds), slow.step(ego, peds)
        _same(a, b)
        flags += [a.information, a.warning, a.brake_onset]
        fast.reset()
        slow.reset()
    # The sample exercises every module (not only the broad phase).
    assert flags[0] > 500 and flags[1] > 200 and flags[2] > 50


def test_closed_loop_grid_identical() -> None:
    a = demo_grid(PROFILE, FAST)
    b = demo_grid(PROFILE, SLOW)
    assert a == b


def test_pose_kernel_matches_numpy_prediction() -> None:
    rng = np.random.default_rng(2)
    poses = np.empty((2000, 6))
    for _ in range(300):
        ego, _ = _random_case(rng)
        d = derive(PROFILE, SLOW, ego.v, ego.ay)
        n_k = int(d.t_f_s / 0.01 + 1e-9) + 1
        k = np.arange(n_k) * 0.01
        for braking in (False, True):
            pred = predict_braking(ego, d, k, 0.02) if braking else predict_warning(ego, d, k)
            n = kernels.predict_poses(
                ego.x,
                ego.y,
                ego.psi,
                ego.v,
                ego.ax,
                braking,
                d.a_exp_mps2,
                0.02,
                d.radius_m,
                d.sigma,
                0.01,
                n_k,
                poses,
            )
            assert n == pred.k_s.shape[0]
            assert np.array_equal(poses[:n, 0], pred.k_s)
            assert np.allclose(poses[:n, 1], pred.x, rtol=0, atol=1e-12)
            assert np.allclose(poses[:n, 2], pred.y, rtol=0, atol=1e-12)
            assert np.allclose(poses[:n, 3], pred.psi, rtol=0, atol=1e-12)


def test_information_period_and_thesis_mode_with_kernels() -> None:
    rng = np.random.default_rng(9)
    for cfg in (dataclasses.replace(FAST, information_period_steps=10),):
        fast = IWBController(PROFILE, cfg)
        slow = IWBController(PROFILE, dataclasses.replace(cfg, kernel="numpy"))
        ego, peds = _random_case(rng)
        ids = [f"p{i}" for i in range(len(peds))]
        for step in range(30):
            moved = peds.copy()
            moved[:, 0] += 0.01 * step
            _same(fast.step(ego, moved, ids), slow.step(ego, moved, ids))


def test_kernel_setting_is_validated() -> None:
    with pytest.raises(ConfigError, match="kernel must be"):
        IWBConfig(kernel="gpu")  # type: ignore[arg-type]
    assert IWBConfig(kernel="numpy").kernel_enabled is False
    assert IWBConfig().kernel_enabled is True


def test_bench_predictor_section_runs() -> None:
    """The benchmark's predictor section produces its figures (no timing asserted)."""
    from iwb.bench import predictor, realistic_pedestrians

    rows = {m: v for m, v, _ in predictor(repeat=20)}
    for kernel in ("numba", "numpy"):
        for n in (1, 10, 100):
            assert rows[f"predictor_{kernel}_{n}ped_median"] > 0
            # Both paths agree on how many pedestrians pass Information.
            assert (
                rows[f"predictor_numba_{n}ped_information_on"]
                == rows[f"predictor_numpy_{n}ped_information_on"]
            )
    peds = realistic_pedestrians(100, np.random.default_rng(0))
    assert peds.shape == (100, 4) and np.isfinite(peds).all()
