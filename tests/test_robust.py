"""The robust IWB (docs/sensing.md section 3): sound Information under bounded uncertainty
(the robust soundness sampler), IWB's decisions under perfect knowledge, and the collision
probability against a 10^4-sample Monte Carlo."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iwb.core import kernels
from iwb.core.controller import IWBController
from iwb.core.params import IWBConfig, load_profile
from iwb.core.perception import Percept
from iwb.core.risk import collision_probability, monte_carlo_probability
from iwb.core.robust import RobustIWBController, UncertaintyBounds
from iwb.core.sensing import EgoNoiseSpec, OnboardSpec, SensingSpec, V2XSpec
from iwb.core.state import EgoState
from iwb.soundness import run_robust

PROFILE = load_profile("sumo_ego")
CONFIG = IWBConfig()


def test_robust_information_has_no_escapes_on_late_noisy_observations() -> None:
    rob, plain = run_robust(3000, seed=5, profile=load_profile(), config=CONFIG)
    assert rob.pairs == 3000 and rob.escapes == 0 and rob.slice_escapes == 0, rob.examples
    assert plain.slice_escapes > 0  # the same observations do fool the plain region


def test_robust_sampler_catches_a_too_small_allowance() -> None:
    rob, _ = run_robust(3000, seed=5, profile=load_profile(), config=CONFIG, allowance=0.5)
    assert rob.slice_escapes > 0


def _random_steps(rng: np.random.Generator, n: int):
    for _ in range(n):
        v = float(rng.uniform(0, 17))
        ego = EgoState(0.0, 0.0, float(rng.uniform(-3, 3)), v, 0.0, float(rng.choice([0, 2.0])))
        k = int(rng.integers(1, 4))
        peds = np.column_stack(
            [
                rng.uniform(-5, 40, k),
                rng.uniform(-8, 8, k),
                rng.uniform(-math.pi, math.pi, k),
                rng.uniform(0, 3, k),
            ]
        )
        yield ego, peds


def test_perfect_knowledge_gives_iwbs_decisions() -> None:
    rng = np.random.default_rng(2)
    iwb, rob = IWBController(PROFILE, CONFIG), RobustIWBController(PROFILE, CONFIG)
    same = 0
    for ego, peds in _random_steps(rng, 400):
        iwb.reset()
        rob.reset()
        ids = [f"p{i}" for i in range(peds.shape[0])]
        a, b = iwb.step(ego, peds, ids), rob.step(ego, peds, ids)
        assert (a.info == b.info).all() and (a.warn == b.warn).all() and (a.brake == b.brake).all()
        assert a.trigger_id == b.trigger_id
        # the same Warning kernel with numba; the numpy modules against the plain-Python kernel
        # without it (two code paths): 1e-9 m
        assert a.min_distance_m == pytest.approx(b.min_distance_m, abs=1e-9)
        same += int(a.brake.any())
    assert same > 20  # the comparison covers braking decisions


def test_fast_need_equals_numpy_need_up_to_its_cap() -> None:
    rob = RobustIWBController(PROFILE, CONFIG)
    rng = np.random.default_rng(4)
    for _ in range(200):
        xy = np.column_stack([rng.uniform(-10, 50, 5), rng.uniform(-15, 15, 5)])
        v = float(rng.uniform(0, 17))
        cap = rng.uniform(0, 3, 5)
        slow, d1 = rob.info.need_m(0.0, 0.0, 0.3, v, v + 0.3, xy, 2.0)
        fast, d2 = rob.info.need_fast(0.0, 0.0, 0.3, v, v + 0.3, xy, 2.0, cap)
        low = slow <= cap
        assert np.allclose(fast[low], slow[low], atol=1e-12) and (fast[~low] > cap[~low]).all()
        assert np.allclose(d1, d2)


def test_bounds_from_sensing_and_actuation_delay() -> None:
    spec = SensingSpec(
        onboard=OnboardSpec(pos_sigma_m=0.2),
        v2x=V2XSpec(pos_sigma_m=0.4),
        ego=EgoNoiseSpec(pos_sigma_m=0.1, actuation_delay_s=0.15),
    )
    b = UncertaintyBounds.from_sensing(spec, n_sigma=3.0)
    assert b.ped_pos_m == pytest.approx(1.2) and b.ego_pos_m == pytest.approx(0.3)
    rob = RobustIWBController(PROFILE, CONFIG)
    rob.assume(spec)
    assert rob._t_d == pytest.approx((CONFIG.reaction_steps + 15) * CONFIG.ts_s)


def test_uncertainty_makes_the_robust_iwb_brake_earlier() -> None:
    """A pedestrian on a collision course seen 0.2 s late with 0.3 m noise: the robust IWB
    brakes at a larger distance than IWB on the same percept."""
    spec = SensingSpec(onboard=OnboardSpec(latency_s=0.2, pos_sigma_m=0.3))
    rob = RobustIWBController(PROFILE, CONFIG)
    rob.assume(spec)
    iwb = IWBController(PROFILE, CONFIG)
    v = 11.1
    first = {}
    for k in range(400):
        t = k * 0.01
        ego = EgoState(v * t, 0.0, 0.0, v)
        ped = np.array([[40.0, -6.0 + 1.5 * t, math.pi / 2, 1.5]])
        cov = np.zeros((1, 4, 4))
        cov[0, 0, 0] = cov[0, 1, 1] = 0.09
        cov[0, 2, 2] = cov[0, 3, 3] = 0.04
        pc = Percept(
            ["p"],
            ped,
            np.array([0.5]),
            True,
            cov=cov,
            age_s=np.array([0.2]),
            meas_xy=ped[:, :2] - [0.0, 0.3],
        )
        for name, dec in (("iwb", iwb.step(ego, ped, ["p"])), ("rob", rob.decide(ego, pc))):
            if dec.brake_onset and name not in first:
                first[name] = t
    assert first["rob"] <= first["iwb"] - 0.02  # about 0.3 m earlier at 11 m/s
    assert rob.p_collision.shape == (1,) and 0.0 <= rob.p_collision[0] <= 1.0


def test_collision_probability_agrees_with_monte_carlo() -> None:
    g = PROFILE.geometry
    rng = np.random.default_rng(7)
    poses = np.empty((400, 6))
    errs, ps = [], []
    for _ in range(30):
        v = float(rng.uniform(3, 17))
        ay = float(rng.choice([0.0, rng.uniform(-4, 4)]))
        radius = math.inf if ay == 0 else v * v / abs(ay)
        n = kernels.predict_poses(
            0.0,
            0.0,
            0.0,
            v,
            0.0,
            False,
            -8.0,
            0.0,
            radius,
            math.copysign(1.0, ay) if ay else 0.0,
            0.01,
            300,
            poses,
        )
        tc, vp, side = rng.uniform(0.8, 2.5), rng.uniform(0.8, 2.5), rng.choice([-1.0, 1.0])
        mean = np.array(
            [v * tc + rng.uniform(-2, 2), side * vp * tc + rng.uniform(-1.5, 1.5), 0.0, -side * vp]
        )
        sp, sv = rng.uniform(0.05, 0.6), rng.uniform(0.05, 0.6)
        cov = np.diag([sp**2, sp**2, sv**2, sv**2])
        p = collision_probability(
            poses, n, mean[None], cov[None], g.front_m, g.rear_m, g.half_width_m, 0.5
        )[0]
        ref = monte_carlo_probability(poses, n, mean, cov, g.front_m, g.rear_m, g.half_width_m, 0.5)
        errs.append(p - ref)
        ps.append(p)
    errs_a = np.abs(errs)
    assert errs_a.max() <= 0.05 and np.mean(errs) == pytest.approx(0.0, abs=0.015)
    assert sum(abs(e) + 0.5 > 0.05 for e in errs) == 30  # p spans the range (not all 0 or 1)


def test_pruned_segments_give_every_sample_the_same_hit() -> None:
    """The probability kernel tests only the segments some draw can reach, nearest first
    (iwb.core.risk.reachable_segments): every draw's hit equals the full chunked sweep's, on
    straight and turning predictions, tight and wide (V2X-like) covariances, correlated ones
    and pedestrians far from the path."""
    from iwb.core import risk

    g = PROFILE.geometry
    rng = np.random.default_rng(11)
    poses = np.empty((400, 6))
    pruned_away = hits = 0
    for _ in range(60):
        v = float(rng.uniform(2, 17))
        ay = float(rng.choice([0.0, rng.uniform(-5, 5)]))
        radius = math.inf if ay == 0 else v * v / abs(ay)
        sign = math.copysign(1.0, ay) if ay else 0.0
        n = kernels.predict_poses(
            0.0, 0.0, 0.0, v, 0.0, False, -8.0, 0.0, radius, sign, 0.01, 300, poses
        )  # fmt: skip
        tc = rng.uniform(0.3, 3.0)
        k = min(int(tc / 0.01), n - 1)
        mean = np.array(
            [poses[k, 1] + rng.uniform(-4, 4), poses[k, 2] + rng.uniform(-8, 8), 0.0, 0.0]
        )
        mean[2:] = rng.uniform(-2, 2, 2)
        a = rng.normal(size=(4, 4)) * rng.uniform(0.05, 1.5)
        cov = a @ a.T
        reach = math.hypot(max(g.front_m, g.rear_m), g.half_width_m)
        ends = risk.segment_ends(poses, n, risk.TOL_M, reach, risk.MAX_SEGMENT_STEPS)
        samples = risk.draws(mean, cov)
        zmax = np.abs(risk.Z_FIXED).max(axis=0)
        active = risk.reachable_segments(poses, ends, mean, risk._cholesky4(cov), zmax, reach + 0.5)
        full = risk.swept_hits(poses, ends, samples, g.front_m, g.rear_m, g.half_width_m, 0.5)
        got = risk.pruned_hits(
            poses, ends, samples, active, g.front_m, g.rear_m, g.half_width_m, 0.5
        )
        assert (got == full).all()
        pruned_away += ends.shape[0] - 1 - active.shape[0]
        hits += int(full.sum())
    assert pruned_away > 100 and hits > 1000  # the cases prune segments and include hits


def test_robust_terms_with_early_exit_match_the_numpy_need() -> None:
    """robust_terms stops a pedestrian's search once it is inside even the tightest risk zone;
    its Information flag and risk level equal those from the exact numpy need (need_m) and
    the zones base + w (delta - base), w = 1, 2, 3 (module docstring)."""
    rob = RobustIWBController(PROFILE, CONFIG, probability=False)
    rob.assume(SensingSpec(onboard=OnboardSpec(latency_s=0.1, pos_sigma_m=0.3)))
    b, vp = rob.bounds, CONFIG.vp_max_mps
    rng = np.random.default_rng(8)
    levels = np.zeros(4, dtype=int)
    for _ in range(150):
        v = float(rng.uniform(0.5, 17))
        ego = EgoState(0.0, 0.0, float(rng.uniform(-1, 1)), v)
        m = 6
        peds = np.column_stack(
            [
                rng.uniform(-10, 60, m),
                rng.uniform(-12, 12, m),
                rng.uniform(-math.pi, math.pi, m),
                rng.uniform(0, 2.5, m),
            ]
        )
        age = rng.uniform(0, 0.6, m)
        z = peds[:, :2] + rng.normal(0, 0.3, (m, 2))
        pc = Percept([f"p{i}" for i in range(m)], peds, np.full(m, 0.5), True, age_s=age, meas_xy=z)
        from iwb.core.derived import derive

        d = derive(PROFILE, CONFIG, v, 0.0)
        terms = rob._terms(ego, d, peds, pc)
        need, dist = rob.info.need_m(ego.x, ego.y, ego.psi, v, v, z, d.t_f_s)
        eps = b.ego_heading_rad
        base = vp * age * (1 + eps)
        delta = (b.ped_pos_m + vp * age + b.ego_pos_m) * (1 + eps) + eps * dist
        spread = np.maximum(delta - base, 0.0)
        risk = sum((need <= base + w * spread).astype(int) for w in (1.0, 2.0, 3.0))
        assert ((terms[:, 0] > 0.5) == (need <= delta)).all()
        assert (terms[:, 1].astype(int) == risk).all()
        levels += np.bincount(risk, minlength=4)
    assert (levels >= 5).all()  # every risk level occurs
