"""The compiled kernels give the same decisions as the pure-numpy path."""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.util
import inspect
import math
import sys
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from helpers import assert_time_of_minimum, warning_curve

from iwb.core import geometry, kernels
from iwb.core.baselines import TTCController
from iwb.core.controller import IWBController
from iwb.core.derived import derive
from iwb.core.information import SoundInformation, ThesisInformation
from iwb.core.kinematics import grid_points
from iwb.core.modules import predict_braking, predict_warning
from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.pointmass import demo_grid
from iwb.core.state import EgoState, StateError, check_pedestrians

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


MAX_ULP = 4
"""Floats of the compiled and the numpy path (two code paths, libm's and numpy's sin/cos):
equal to within this many ulps (bit identity depends on the CPU and the builds)."""
ABS_M = 1e-9
"""Predicted distances [m] and times [s] of the two paths: equal to within this (a distance
near 0 is a difference of terms of ~10-100 m, so its ulps say nothing there)."""


def _same(a: Any, b: Any, curve: Callable[[], tuple[Any, Any]] | None = None) -> None:
    """The same decisions (flags exactly) and the same floats to within ABS_M; the time of the
    Warning minimum the same, or (``curve``: the reference's grid times and smallest Warning
    distance, helpers.warning_curve) a time on a plateau of tied distances, where which grid
    time has the minimum depends on rounding (numba's libm vs numpy's own loops)."""
    for f in ("information", "warning", "braking", "brake_onset", "trigger", "trigger_id"):
        assert getattr(a, f) == getattr(b, f), f
    for f in ("info", "warn", "brake"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    for f in ("min_distance_m", "brake_min_distance_m", "t_f_s", "a_exp_mps2"):
        assert getattr(a, f) == pytest.approx(getattr(b, f), abs=ABS_M), f
    if a.t_min_s != pytest.approx(b.t_min_s, abs=ABS_M):
        assert curve is not None, ("times of the minimum differ", a.t_min_s, b.t_min_s)
        assert_time_of_minimum(a.t_min_s, b.t_min_s, *curve(), ABS_M)


def _curve(ctrl: IWBController, ego: EgoState, peds: Any, dec: Any) -> Callable[[], Any]:
    """helpers.warning_curve of the arc prediction (no path) for :func:`_same`."""
    return lambda: warning_curve(ctrl, ego, np.asarray(peds, dtype=np.float64), None, dec)  # type: ignore[arg-type]


def test_random_states_same_decisions() -> None:
    rng = np.random.default_rng(5)
    fast, slow = IWBController(PROFILE, FAST), IWBController(PROFILE, SLOW)
    flags = np.zeros(3)
    for _ in range(1500):
        ego, peds = _random_case(rng)
        a, b = fast.step(ego, peds), slow.step(ego, peds)
        _same(a, b, _curve(slow, ego, peds, b))
        flags += [a.information, a.warning, a.brake_onset]
        fast.reset()
        slow.reset()
    # The sample exercises every module (not only the broad phase).
    assert flags[0] > 500 and flags[1] > 200 and flags[2] > 50


def test_ttc_baseline_same_triggers_with_the_compiled_check() -> None:
    rng = np.random.default_rng(11)
    fast, slow = TTCController(PROFILE, FAST, 1.5), TTCController(PROFILE, SLOW, 1.5)
    onsets = 0
    for _ in range(1500):
        ego, peds = _random_case(rng)
        a, b = fast.step(ego, peds), slow.step(ego, peds)
        assert np.array_equal(a.brake, b.brake) and a.trigger == b.trigger
        onsets += a.brake_onset
        fast.reset()
        slow.reset()
    assert onsets > 50


def test_closed_loop_grid_identical() -> None:
    """The same closed-loop outcomes: contact and the braking step exactly (decisions), the
    rest to within MAX_ULP (computed by the same loop from those decisions)."""
    a = demo_grid(PROFILE, FAST)
    b = demo_grid(PROFILE, SLOW)
    assert len(a) == len(b) == 30
    for (va, pa, fa, na), (vb, pb, fb, nb) in zip(a, b, strict=True):
        assert (va, pa) == (vb, pb)
        for ra, rb in ((fa, fb), (na, nb)):
            assert (ra.contact, ra.t_brake_s) == (rb.contact, rb.t_brake_s), (va, pa)
            floats = ("impact_speed_mps", "min_distance_m", "v_brake_mps", "x_final_m")
            np.testing.assert_array_max_ulp(
                [getattr(ra, f) for f in floats], [getattr(rb, f) for f in floats], MAX_ULP
            )


def test_pose_kernel_matches_numpy_prediction() -> None:
    rng = np.random.default_rng(2)
    poses = np.empty((2000, 6))
    for _ in range(300):
        ego, _ = _random_case(rng)
        d = derive(PROFILE, SLOW, ego.v, ego.ay)
        n_k = grid_points(d.t_f_s, 0.01)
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
                d.turn_sign,
                0.01,
                n_k,
                poses,
            )
            assert n == pred.k_s.shape[0]
            np.testing.assert_array_max_ulp(poses[:n, 0], pred.k_s, MAX_ULP)
            assert np.allclose(poses[:n, 1], pred.x, rtol=0, atol=1e-12)
            assert np.allclose(poses[:n, 2], pred.y, rtol=0, atol=1e-12)
            assert np.allclose(poses[:n, 3], pred.psi, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    "change",
    [
        {"information_period_steps": 10},
        {"information_mode": "thesis"},
        {"information_mode": "thesis", "information_period_steps": 10},
    ],
    ids=["period10", "thesis", "thesis-period10"],
)
def test_information_period_and_thesis_mode_with_kernels(change: dict[str, Any]) -> None:
    """Held Information results (period 10) and the thesis polygons feed the compiled
    Warning/Braking kernel exactly as they feed the numpy modules."""
    cfg = dataclasses.replace(FAST, **change)
    fast = IWBController(PROFILE, cfg)
    slow = IWBController(PROFILE, dataclasses.replace(cfg, kernel="numpy"))
    thesis = cfg.information_mode == "thesis"
    for ctrl in (fast, slow):
        assert isinstance(ctrl.info_module, ThesisInformation if thesis else SoundInformation)
    rng = np.random.default_rng(9)
    flags = np.zeros(3)
    # With a period, run through fresh and held steps; else many states, few steps each (the
    # thesis polygons cost ~15 ms a step).
    n_cases, n_steps = (3, 30) if cfg.information_period_steps > 1 else (12, 2)
    for _ in range(n_cases):
        fast.reset()
        slow.reset()
        ego, peds = _random_case(rng)
        ids = [f"p{i}" for i in range(len(peds))]
        for step in range(n_steps):
            moved = peds.copy()
            moved[:, 0] += 0.01 * step
            a, b = fast.step(ego, moved, ids), slow.step(ego, moved, ids)
            _same(a, b, _curve(slow, ego, moved, b))
            flags += [a.information, a.warning, bool(a.brake.any())]
    # Every module's output was compared, not only empty ones.
    assert flags.min() > 0, flags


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


BAD_PEDESTRIANS = [
    [[1.0, 1.0, 0.0, 1.0], [2.0, math.inf, 0.0, 1.0]],
    [[math.nan, 1.0, 0.0, 1.0]],
    [[1.0, 1.0, 0.0, -0.5], [1.0, 1.0, -math.inf, 1.0]],
    [[1.0, 1.0, 0.0, 1.0], [1.0, 1.0, 0.0, -1e-9]],
    [[1.0, 1.0, 0.0]],
]


def _errors() -> list[str]:
    msgs = []
    for bad in BAD_PEDESTRIANS:
        with pytest.raises(StateError) as exc:
            check_pedestrians(bad)
        msgs.append(str(exc.value))
    return msgs


def _load_kernels_without_numba() -> Any:
    """A fresh copy of iwb/core/kernels.py imported while ``import numba`` fails."""
    spec = importlib.util.spec_from_file_location("_iwb_kernels_no_numba", kernels.__file__)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    with pytest.MonkeyPatch.context() as mp:
        mp.setitem(sys.modules, "numba", None)  # makes ``import numba`` raise ImportError
        spec.loader.exec_module(module)
    return module


def test_without_numba_same_decisions_and_errors(monkeypatch: pytest.MonkeyPatch) -> None:
    """numba is a hard dependency, but iwb keeps working without it (HAVE_NUMBA False): the
    kernels module still imports (plain-Python functions, same results), ``kernel = "auto"``
    falls back to the numpy path (no kernel is called), ``kernel = "numba"`` is refused, and
    decisions and StateError messages are those of the compiled path."""
    plain = _load_kernels_without_numba()
    assert plain.HAVE_NUMBA is False
    assert not hasattr(plain.warn_brake, "py_func")  # not a numba dispatcher
    rng = np.random.default_rng(11)
    cases = [_random_case(rng) for _ in range(150)]
    compiled = IWBController(PROFILE, FAST)
    decisions = []
    for c in cases:
        compiled.reset()
        decisions.append(compiled.step(*c))
    errors = _errors()
    assert errors[0].startswith("pedestrian 1 has a non-finite state")
    assert errors[2].startswith("pedestrian 1 has a non-finite state")  # before speeds
    assert errors[3].startswith("pedestrian 1 has a negative speed")
    assert "shape (N, 4)" in errors[4]
    # The plain-Python kernels, driven by the controller, decide as the compiled ones.
    with monkeypatch.context() as mp:
        mp.setattr(kernels, "info_first_hit", plain.info_first_hit)
        mp.setattr(kernels, "warn_brake", plain.warn_brake)
        by_plain = IWBController(PROFILE, FAST)
        for c, dec in zip(cases[:40], decisions, strict=False):
            by_plain.reset()
            _same(by_plain.step(*c), dec)

    def no_kernel(*args: object) -> None:
        raise AssertionError("a compiled kernel was called without numba")

    monkeypatch.setattr(kernels, "HAVE_NUMBA", False)
    for name in ("info_first_hit", "warn_brake", "first_bad_pedestrian"):
        monkeypatch.setattr(kernels, name, no_kernel)
    assert IWBConfig().kernel_enabled is False
    with pytest.raises(ConfigError, match="numba is not installed"):
        IWBConfig(kernel="numba")
    fallback = IWBController(PROFILE, IWBConfig())
    flags = np.zeros(3)
    for c, dec in zip(cases, decisions, strict=True):
        fallback.reset()
        got = fallback.step(*c)
        _same(dec, got, _curve(fallback, c[0], c[1], got))
        flags += [got.information, got.warning, got.brake_onset]
    assert flags.min() > 0, flags
    assert _errors() == errors


def test_rect_signed_distance_source_is_pinned() -> None:
    """The kernels compile iwb.core.geometry.rect_signed_distance, but numba's cache is keyed
    on kernels.py only: its source hash is recorded there, so that a change to the function
    (which must then update the hash) renews the cache. Compiled and numpy, the same bits."""
    source = inspect.getsource(geometry.rect_signed_distance).encode()
    assert hashlib.sha256(source).hexdigest() == kernels.RECT_SIGNED_DISTANCE_SHA256
    rng = np.random.default_rng(5)
    q = rng.uniform(-4.0, 4.0, (2000, 2))
    q[:10] = [[1.858, 0.0], [0.0, 0.75], [1.858, 0.75], [-1.858, -0.75], [0.0, 0.0]] * 2
    want = geometry.rect_signed_distance(q[:, 0], q[:, 1], 1.858, 0.75)
    got = np.array([kernels._rect_signed_distance(a, b, 1.858, 0.75) for a, b in q.tolist()])
    np.testing.assert_array_max_ulp(got, want, maxulp=MAX_ULP)


def _warn_brake_both(ego: EgoState, peds: np.ndarray, turn: float) -> list[tuple[Any, ...]]:
    """kernels.warn_brake on one scene with and without the bound-and-skip."""
    cfg, g = FAST, PROFILE.geometry
    d = derive(PROFILE, cfg, ego.v, ego.ay)
    n_k = grid_points(d.t_f_s, cfg.ts_s)
    cand = np.arange(peds.shape[0], dtype=np.int64)
    out = []
    for skip in (False, True):
        warn_on = np.zeros(peds.shape[0], dtype=np.bool_)
        brake_on = np.zeros(peds.shape[0], dtype=np.bool_)
        found = kernels.warn_brake(
            ego.x, ego.y, ego.psi, ego.v, ego.ax, d.a_exp_mps2, 0.01 * turn, d.radius_m,
            d.turn_sign, cfg.ts_s, n_k, peds, cand, g.front_m, g.rear_m, g.half_width_m,
            cfg.r_p_m, d.margin_m, np.empty((n_k + 1, 6)), warn_on, brake_on, skip,
        )  # fmt: skip
        out.append((*found, warn_on.tobytes(), brake_on.tobytes()))
    return out


def test_bound_and_skip_is_bit_identical() -> None:
    """The exact bound-and-skip of the Warning/Braking kernel (kernels.check_bounded) changes
    nothing: every result of warn_brake (minimum distances and their time, the trigger, every
    pedestrian's warn/brake flag) has the same bits as the full scan of every pose, on random
    scenes, crowds with repeated pedestrians (ties in the minimum), grazes, pedestrians with an
    inflated disc (the robust IWB's fifth column) and far-away ones; and it does skip (fewer
    distance evaluations are the point, so the scenes must contain skippable poses)."""
    rng = np.random.default_rng(26)
    triggers = skipped_far = 0
    for case in range(1500):
        ego, peds = _random_case(rng)
        if case % 3 == 0:  # ties: the same pedestrian twice, in swapped order
            peds = np.vstack([peds, peds[::-1]])
        if case % 5 == 0:  # the robust IWB's extra disc radius
            peds = np.column_stack([peds, rng.uniform(0.0, 0.5, peds.shape[0])])
        if case % 7 == 0:  # grazes: pedestrians standing a hair off the predicted path
            g = PROFILE.geometry
            off = g.half_width_m + FAST.r_p_m + rng.choice([-1e-7, 0.0, 1e-7], peds.shape[0])
            c, s = math.cos(ego.psi), math.sin(ego.psi)
            ahead = rng.uniform(0.0, 30.0, peds.shape[0])
            peds[:, 0] = ego.x + ahead * c - off * s
            peds[:, 1] = ego.y + ahead * s + off * c
            peds[:, 3] = 0.0
        full, fast = _warn_brake_both(ego, peds, float(rng.integers(0, 3)))
        assert full == fast, (case, full, fast)
        triggers += full[3] >= 0
        skipped_far += bool(np.any(np.hypot(peds[:, 0] - ego.x, peds[:, 1] - ego.y) > 100.0))
    assert triggers > 50 and skipped_far > 100


def test_bound_and_skip_skips() -> None:
    """check_bounded evaluates every pose of every candidate without the skip; with it, the
    crowd 15-40 m beside a straight 10 m/s path costs little once the pedestrian walking
    into the path has set the smallest minimum (the bound covers many poses at a time), and
    the results are the full scan's."""
    g = PROFILE.geometry
    n = 300
    poses = np.zeros((n, 6))
    poses[:, 0] = 0.01 * np.arange(n)
    poses[:, 1] = 10.0 * poses[:, 0]
    poses[:, 4] = 1.0
    body = (g.front_m, g.rear_m, g.half_width_m, FAST.r_p_m, 0.0)
    centres = np.empty((n, 2))
    step = kernels._centres(poses, n, 0.5 * (g.front_m - g.rear_m), centres)
    assert step == pytest.approx(0.1)
    rng = np.random.default_rng(3)
    crowd = [[float(rng.uniform(0, 30)), float(rng.uniform(15, 40)), 0.0, 1.0] for _ in range(10)]
    peds = np.array([*crowd[:5], [20.0, -3.0, math.pi / 2, 1.5], *crowd[5:]])
    cand = np.arange(peds.shape[0], dtype=np.int64)
    got = {}
    for skip in (False, True):
        hit, dmin, tmin = np.empty(11, dtype=np.bool_), np.empty(11), np.empty(11)
        best, j, count = kernels.check_bounded(
            poses, n, peds, cand, body, centres, step, skip, hit, dmin, tmin
        )
        got[skip] = (best, j, float(tmin[j]), hit.tobytes(), count)
    assert got[False][:4] == got[True][:4] and got[True][1] == 5
    assert got[False][4] == 11 * n
    assert got[True][4] < 2 * n, got


def _info_scan(
    ego: EgoState, peds: np.ndarray, dirs: np.ndarray, bound: np.ndarray, n_k: int
) -> tuple[list[bool], list[float]]:
    """Information by the scan of every grid time, in plain Python floats (the kernel's
    arithmetic, no block skip, no broad phase)."""
    c, s = math.cos(ego.psi), math.sin(ego.psi)
    on, t_on = [], []
    for px, py, *_ in peds.tolist():
        rx, ry = px - ego.x, py - ego.y
        qx, qy = rx * c + ry * s, ry * c - rx * s
        proj = [qx * dx + qy * dy for dx, dy in dirs.tolist()]
        inside = [
            k
            for k in range(n_k)
            if not any(p - b > 0.0 for p, b in zip(proj, bound[k].tolist(), strict=True))
        ]
        first = inside[0] if inside else None
        on.append(first is not None)
        t_on.append(math.inf if first is None else first * FAST.ts_s)
    return on, t_on


def test_information_block_skip_is_bit_identical() -> None:
    """The Information kernel's exact block skip finds the same flags and the same first
    times as a scan of every grid time, on pedestrians around and far from the car at speeds
    across the speed bins (the block maxima bound every time of their block)."""
    rng = np.random.default_rng(7)
    info = SoundInformation(PROFILE, FAST)
    ons = 0
    for _ in range(150):
        ego, peds = _random_case(rng)
        d = derive(PROFILE, FAST, ego.v, ego.ay)
        n_k = grid_points(d.t_f_s, FAST.ts_s)
        reg = info.region(ego.v, n_k)
        blocks = np.repeat(reg.block_max, kernels.INFO_BLOCK, axis=0)[: reg.n_k]
        assert (blocks >= reg.bound).all()
        on, t_on = np.empty(peds.shape[0], dtype=np.bool_), np.empty(peds.shape[0])
        c, s = math.cos(ego.psi), math.sin(ego.psi)
        kernels.info_first_hit(
            ego.x, ego.y, c, s, peds, info.dirs, reg.union, reg.bound, reg.block_max, n_k,
            FAST.ts_s, on, t_on,
        )  # fmt: skip
        assert (on.tolist(), t_on.tolist()) == _info_scan(ego, peds, info.dirs, reg.bound, n_k)
        ons += int(on.sum())
    assert ons > 500
