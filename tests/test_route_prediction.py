"""Route-aware Warning and Braking (docs/model.md section 8.3): poses along a polyline, the
default arc prediction unchanged, and at a junction turn (real libsumo) the route warns for
a pedestrian on the exit arm's crossing before the car turns, the arc only later."""

from __future__ import annotations

import math
import tempfile
import time
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import pytest
from helpers import assert_same_route_decision, route_scale_m, warning_curve

from iwb.core import kernels
from iwb.core.controller import IWBController
from iwb.core.decision import Decision
from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.path import PathAhead, points_along, poses_along
from iwb.core.state import EgoState
from iwb.sumo import nets
from iwb.sumo.adapter import EgoSensor
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.path_ahead import PathAheadBuilder
from iwb.sumo.run import EgoSpec, write_ego_routes

PROFILE = load_profile()
KERNELS = ["numpy", "numba"] if kernels.HAVE_NUMBA else ["numpy"]


# ----------------------------------------------------------------------------- poses_along


def test_poses_along_straight_and_beyond_both_ends() -> None:
    path = PathAhead.from_points([(1.0, 2.0), (1.0, 2.0), (4.0, 6.0)])  # repeat dropped
    assert path.xy.shape == (2, 2) and path.length_m == pytest.approx(5.0)
    s = np.array([-5.0, 0.0, 2.5, 5.0, 15.0])
    x, y, psi = poses_along(path, s)
    assert np.allclose(x, 1.0 + 0.6 * s) and np.allclose(y, 2.0 + 0.8 * s)
    assert np.allclose(psi, math.atan2(4.0, 3.0))
    x2, _, psi2 = poses_along(path, s.reshape(5, 1))  # any shape
    assert x2.shape == (5, 1) and np.array_equal(x2[:, 0], x) and np.array_equal(psi2[:, 0], psi)


def test_poses_along_right_angle_turn() -> None:
    path = PathAhead.from_points([(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)])
    x, y, psi = poses_along(path, [0.0, 5.0, 10.0, 15.0, 20.0, 25.0])
    assert np.allclose(x, [0, 5, 10, 10, 10, 10]) and np.allclose(y, [0, 0, 0, 5, 10, 15])
    assert np.allclose(psi, [0, 0, math.pi / 2, math.pi / 2, math.pi / 2, math.pi / 2])
    smooth = PathAhead.from_points(path.xy, heading_window_m=2.0)
    xs, _, psis = poses_along(smooth, [5.0, 9.0, 10.0, 11.0, 15.0, 30.0])
    assert np.array_equal(xs, poses_along(path, [5.0, 9.0, 10.0, 11.0, 15.0, 30.0])[0])
    # Chord from s - 1 to s + 1: exact on the legs, 45 degrees at the corner, continuous.
    assert np.allclose(psis, [0, 0, math.pi / 4, math.pi / 2, math.pi / 2, math.pi / 2])
    assert np.all(np.diff(poses_along(smooth, np.linspace(8, 12, 41))[2]) >= 0)


def test_path_ahead_rejects_bad_input() -> None:
    for bad in ([(0.0, 0.0)], [(1.0, 1.0), (1.0, 1.0)], [(0.0, 0.0), (math.nan, 1.0)]):
        with pytest.raises(ValueError):
            PathAhead.from_points(bad)
    with pytest.raises(ValueError):
        PathAhead.from_points([(0.0, 0.0), (1.0, 0.0)], heading_window_m=-1.0)
    with pytest.raises(ConfigError):
        IWBConfig(prediction="spline")  # type: ignore[arg-type]


def test_points_along_matches_vertices() -> None:
    rng = np.random.default_rng(3)
    pts = np.cumsum(rng.normal(size=(12, 2)), axis=0)
    path = PathAhead.from_points(pts)
    x, y = points_along(path, path.s)
    assert np.allclose(np.column_stack([x, y]), path.xy, atol=1e-12)


# ----------------------------------------------------------------------------- the controller


def _random_state(rng: np.random.Generator) -> tuple[EgoState, np.ndarray]:
    v = float(rng.uniform(0.0, 20.0))
    ego = EgoState(
        float(rng.uniform(-50, 50)),
        float(rng.uniform(-50, 50)),
        float(rng.uniform(-4, 4)),
        v,
        float(rng.choice([0.0, rng.uniform(-8.0, 2.0)])),
        float(rng.choice([0.0, rng.uniform(-6.0, 6.0)])),
    )
    n = int(rng.integers(1, 25))
    ahead, lateral = rng.uniform(0.0, 40.0, n), rng.normal(0.0, 4.0, n)
    c, s = math.cos(ego.psi), math.sin(ego.psi)
    x, y = ego.x + ahead * c - lateral * s, ego.y + ahead * s + lateral * c
    peds = np.column_stack([x, y, rng.uniform(-np.pi, np.pi, n), rng.uniform(0.0, 3.0, n)])
    return ego, peds


def _turning_path(ego: EgoState, rng: np.random.Generator) -> PathAhead:
    """Straight for a while, then a left or right turn of random radius, then straight."""
    straight, radius = float(rng.uniform(0.0, 25.0)), float(rng.uniform(5.0, 30.0))
    sign = float(rng.choice([-1.0, 1.0]))
    th = np.linspace(0.0, math.pi / 2, 16)
    local = np.concatenate(
        [
            [[0.0, 0.0]],
            np.column_stack([straight + radius * np.sin(th), sign * radius * (1 - np.cos(th))]),
            [[straight + radius, sign * (radius + 60.0)]],
        ]
    )
    c, s = math.cos(ego.psi), math.sin(ego.psi)
    world = np.column_stack(
        [ego.x + local[:, 0] * c - local[:, 1] * s, ego.y + local[:, 0] * s + local[:, 1] * c]
    )
    return PathAhead.from_points(world, heading_window_m=float(rng.choice([0.0, 4.0])))


def _same(a: Decision, b: Decision, abs_tol: float = 0.0) -> None:
    """Every field equal; floats to within ``abs_tol`` (0: bit-identical, for the same code
    path run twice)."""
    for f in fields(Decision):
        va, vb = getattr(a, f.name), getattr(b, f.name)
        if isinstance(va, np.ndarray):
            assert np.array_equal(va, vb), f.name
        elif isinstance(va, float) and abs_tol > 0.0:
            assert va == pytest.approx(vb, abs=abs_tol, nan_ok=True), f.name
        else:
            assert va == vb or (va != va and vb != vb), f.name


@pytest.mark.parametrize("kernel", KERNELS)
def test_arc_default_is_unchanged(kernel: str) -> None:
    """prediction = "arc" (default, explicit, with a path given) and "route" without a path
    all decide exactly as the controller without the option."""
    rng = np.random.default_rng(11)
    ctrls = [
        IWBController(PROFILE, IWBConfig(kernel=kernel)),  # type: ignore[arg-type]
        IWBController(PROFILE, IWBConfig(kernel=kernel, prediction="arc")),  # type: ignore[arg-type]
        IWBController(PROFILE, IWBConfig(kernel=kernel, prediction="route")),  # type: ignore[arg-type]
    ]
    warned = 0
    for _ in range(300):
        ego, peds = _random_state(rng)
        path = _turning_path(ego, rng)
        ref = ctrls[0].step(ego, peds)
        _same(ref, ctrls[1].step(ego, peds, path=path))
        _same(ref, ctrls[2].step(ego, peds))
        warned += ref.warning
    assert warned > 30


def test_route_numba_equals_numpy() -> None:
    if not kernels.HAVE_NUMBA:
        pytest.skip("numba not installed")
    rng = np.random.default_rng(5)
    fast = IWBController(PROFILE, IWBConfig(kernel="numba", prediction="route"))
    slow = IWBController(PROFILE, IWBConfig(kernel="numpy", prediction="route"))
    braked = 0
    for _ in range(300):
        ego, peds = _random_state(rng)
        path = _turning_path(ego, rng)
        a, b = fast.step(ego, peds, path=path), slow.step(ego, peds, path=path)
        _same(a, b, abs_tol=1e-9)  # two code paths: distances [m] and times [s] to 1e-9
        braked += bool(a.brake.any())
    assert braked > 10


def test_straight_path_matches_straight_arc() -> None:
    """Driving straight (ay = 0) along a straight path: route and arc decide alike."""
    rng = np.random.default_rng(8)
    arc = IWBController(PROFILE, IWBConfig(kernel="numpy"))
    route = IWBController(PROFILE, IWBConfig(kernel="numpy", prediction="route"))
    for _ in range(200):
        ego, peds = _random_state(rng)
        ego = EgoState(ego.x, ego.y, ego.psi, ego.v, ego.ax, 0.0)
        far = (ego.x + 200.0 * math.cos(ego.psi), ego.y + 200.0 * math.sin(ego.psi))
        path = PathAhead.from_points([(ego.x, ego.y), far])
        a, b = arc.step(ego, peds), route.step(ego, peds, path=path)
        assert np.array_equal(a.warn, b.warn) and np.array_equal(a.brake, b.brake)
        assert a.min_distance_m == pytest.approx(b.min_distance_m, abs=1e-9)


def test_reach_covers_the_predictions() -> None:
    ctrl = IWBController(PROFILE)
    ego = EgoState(0.0, 0.0, 0.0, 12.0, 1.5, 0.0)
    t_f = ctrl.step(ego, np.zeros((0, 4))).t_f_s
    assert ctrl.reach_m(ego) == pytest.approx(12.0 * t_f + 0.75 * t_f * t_f)


# ----------------------------------------------------------------------------- SUMO turns


@dataclass
class TurnRun:
    t_turn_s: float  # first step with |ay| >= ay_straight (the car has started turning)
    warn_s: dict[str, float]  # first warning, per prediction
    brake_s: dict[str, float]  # first step whose Braking prediction hits, per prediction
    com_error_m: float  # largest |path start - sensed CoM| on the straight lanes
    us_per_step: float  # PathAheadBuilder, median
    compared: int  # steps whose route decision (default kernel) matched the numpy route path's


def _turn_run(route: tuple[str, str], lane: int, ped_xy: tuple[float, float]) -> TurnRun:
    nets.build_all()
    profile = load_profile("sumo_ego")
    g = profile.geometry
    speed = 8.0
    ctrls = {
        p: IWBController(profile, IWBConfig(prediction=p))  # type: ignore[arg-type]
        for p in ("arc", "route")
    }
    # The numpy route path, the compiled one's reference: the same decision every step.
    ref = IWBController(profile, IWBConfig(prediction="route", kernel="numpy"))
    peds = np.array([[ped_xy[0], ped_xy[1], 0.0, 0.0]])  # standing on the crossing
    compared = 0
    warn = {p: math.inf for p in ctrls}
    brake = {p: math.inf for p in ctrls}
    t_turn, com_err, cost = math.inf, 0.0, []
    with tempfile.TemporaryDirectory() as tmp:
        rou = write_ego_routes(
            Path(tmp) / "ego.rou.xml", EgoSpec(route, 90.0, speed, lane), profile
        )
        with Simulation(SumoRun(net=nets.net_path("intersection"), routes=(rou,))) as sim:
            api = sim.api
            sim.step()
            api.vehicle.setSpeedMode("ego", 0)
            sensor = EgoSensor("ego", g.front_m)
            builder = PathAheadBuilder("ego", g.front_m, heading_window_m=g.front_m + g.rear_m)
            for _ in range(900):
                api.vehicle.setSpeed("ego", speed)
                sim.step()
                t = sim.time_s
                ego = sensor.read(api, t)
                t0 = time.perf_counter()
                path = builder(api, ctrls["route"].reach_m(ego))
                cost.append(time.perf_counter() - t0)
                assert path is not None
                if abs(ego.ay) >= ctrls["arc"].config.ay_straight_mps2:
                    t_turn = min(t_turn, t)
                if not str(api.vehicle.getLaneID("ego")).startswith(":"):  # on a straight lane
                    com_err = max(com_err, math.hypot(*(path.xy[0] - (ego.x, ego.y))))
                decs = {p: ctrl.step(ego, peds, path=path) for p, ctrl in ctrls.items()}
                for p, dec in decs.items():
                    if dec.warning:
                        warn[p] = min(warn[p], t)
                    if dec.brake.any():
                        brake[p] = min(brake[p], t)
                want = ref.step(ego, peds, path=path)
                scale = route_scale_m(path.xy, peds[:, :2], [ego.x, ego.y])
                curve = lambda: warning_curve(ref, ego, peds, path, want)  # noqa: B023, E731
                assert_same_route_decision(decs["route"], want, scale, curve)
                compared += 1
                if all(math.isfinite(b) for b in brake.values()):
                    break
            assert builder.rebuilds == 1
    return TurnRun(t_turn, warn, brake, com_err, 1e6 * float(np.median(cost)), compared)


@pytest.mark.parametrize(
    ("route", "lane", "ped_xy"),
    [
        (("WC", "CN"), 2, (1.6, 8.4)),  # left turn, pedestrian on the north arm's crossing
        (("WC", "CS"), 1, (-4.8, -8.4)),  # right turn, pedestrian on the south arm's crossing
    ],
    ids=["left", "right"],
)
def test_route_warns_before_the_turn(
    route: tuple[str, str], lane: int, ped_xy: tuple[float, float]
) -> None:
    run = _turn_run(route, lane, ped_xy)
    print(run)
    assert run.com_error_m < 1e-9  # on a straight lane the path starts at the CoM
    assert run.compared > 100  # every step's route decision matched the numpy route path's
    assert run.warn_s["route"] < run.t_turn_s <= run.warn_s["arc"]
    assert run.warn_s["route"] < run.warn_s["arc"]
    # Braking hits only a few metres before the pedestrian, well into the turn, for both.
    assert run.t_turn_s < run.brake_s["route"] < math.inf
    assert run.t_turn_s < run.brake_s["arc"] < math.inf
