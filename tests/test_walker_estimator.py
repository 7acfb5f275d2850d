"""The walker estimator (:class:`iwb.core.perception.WalkerTracker`, docs/sumo.md 2.2): no
pedestrian state above vp_max reaches the controller at a busy SUMO intersection (where the
backward difference does), jumps and bounds without SUMO, scripted pedestrians exact."""

from __future__ import annotations

import contextlib
import dataclasses
import math
import tempfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from iwb.core.decision import Controller, Decision
from iwb.core.params import IWBConfig, load_profile
from iwb.core.path import PathAhead
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.perception import (
    Observation,
    Occlusion,
    Perceive,
    Percept,
    WalkerTracker,
    walker_speed_bound,
)
from iwb.core.record import PED_COLUMNS
from iwb.core.registry import make_controller
from iwb.core.state import EgoState
from iwb.experiments.estimator_error import PedestrianTracker
from iwb.sumo import nets
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.plugin import attach

CONFIG = IWBConfig()
VP_MAX = CONFIG.vp_max_mps
DT = CONFIG.ts_s
MAX_ULP = 4
"""numpy's hypot/arctan2 (WalkerTracker) against math's (PedestrianTracker): two libm builds,
which may differ in the last bit depending on the CPU (e.g. 1 ulp in a heading on AVX-512)."""


class Recording(Controller):
    """A controller that records the largest pedestrian speed it is given."""

    def __init__(self, inner: Controller, config: IWBConfig) -> None:
        self.inner = inner
        self.config = config
        self.max_vp = 0.0
        self.steps = 0
        self.peds = 0

    def decide(self, ego: EgoState, percept: Percept, path: PathAhead | None = None) -> Decision:
        arr = percept.peds
        if arr.shape[0]:
            self.max_vp = max(self.max_vp, float(arr[:, 3].max()))
        self.steps += 1
        self.peds += arr.shape[0]
        return self.inner.decide(ego, percept, path)

    def reset(self) -> None:
        self.inner.reset()


def _obs(
    t: float,
    xy: list[tuple[float, float]],
    sumo: list[tuple[float, float]] | None = None,
    motion: tuple[float, float] = (0.0, 1.2),
) -> Observation:
    ids = tuple(f"p{i}" for i in range(len(xy)))
    kin = np.array(sumo, dtype=np.float64).reshape(-1, 2) if sumo is not None else None
    return Observation(
        t_s=t,
        ego=EgoState(0.0, 0.0, 0.0, 10.0),
        sensor_xy=(1.858, 0.0),
        ped_ids=ids,
        ped_xy=np.array(xy, dtype=np.float64).reshape(-1, 2),
        ped_radius_m=np.full(len(xy), 0.3),
        ped_motion=lambda pid: motion,
        ped_sumo_speed_mps=kin[:, 1] if kin is not None else None,
        ped_sumo_heading_rad=kin[:, 0] if kin is not None else None,
    )


# ----------------------------------------------------------------- real SUMO walkers


@contextlib.contextmanager
def _busy_intersection() -> Iterator[Simulation]:
    """The busy intersection (walkers every 2 s per flow) after 20 s, with an ego "ego"
    added to turn left (WC -> CN) at 8 m/s."""
    with tempfile.TemporaryDirectory() as tmp:
        walkers = write_intersection_walkers(Path(tmp) / "w.rou.xml", period_s=2.0)
        run = SumoRun(net=nets.net_path("intersection"), routes=[walkers])
        with Simulation(run) as sim:
            while sim.time_s < 20.0:
                sim.step()
            sim.api.route.add("ego_route", ["WC", "CN"])
            sim.api.vehicle.add("ego", "ego_route", departPos="60", departSpeed="8", departLane="2")
            yield sim


@pytest.fixture(scope="module")
def busy_run() -> tuple[Recording, float, int, int]:
    """20 s of the busy intersection (walkers every 2 s per flow, ~100-200 in range) with IWB;
    the old tracker runs on the same observations beside the plug-in's perceive stage."""
    nets.build_all()
    with _busy_intersection() as sim:
        ctrl = Recording(make_controller("iwb", load_profile("sumo_ego"), CONFIG), CONFIG)
        plugin = attach(sim, "ego", controller=ctrl, log_pedestrians=False, hold_s=math.inf)
        vehicle = plugin.ego
        new, old = vehicle.perceive, Perceive()
        old_max = [0.0]

        def both(obs: Observation) -> Percept:
            assert obs.ped_sumo_speed_mps is not None
            bare = dataclasses.replace(obs, ped_sumo_speed_mps=None, ped_sumo_heading_rad=None)
            peds = old(bare).peds
            if peds.shape[0]:
                old_max[0] = max(old_max[0], float(peds[:, 3].max()))
            return new(obs)

        vehicle.perceive = both  # type: ignore[assignment]
        while sim.time_s < 40.0 and not plugin.finished:
            sim.step()
        return ctrl, old_max[0], vehicle.clamped, new.walkers.jumps


def test_no_walker_state_above_vp_max_reaches_the_controller(
    busy_run: tuple[Recording, float, int, int],
) -> None:
    ctrl, old_max, clamped, jumps = busy_run
    assert ctrl.steps >= 1500 and ctrl.peds / ctrl.steps >= 100  # busy: >= 100 in range
    assert 0.5 < ctrl.max_vp <= VP_MAX
    assert clamped == 0  # the plug-in's clamp-and-retry never fired
    # the reason: the backward difference of SUMO's positions exceeds it (jumps)
    assert old_max > VP_MAX and jumps > 0


# ----------------------------------------------------------------- without SUMO


def test_walker_jump_keeps_the_previous_velocity() -> None:
    tr = WalkerTracker(VP_MAX)
    heading = math.pi / 2
    kin = {"w": (heading, 1.3)}
    _, s0 = tr.update(0.01, {"w": (0.0, 0.0)}, {"w": (heading, 1.3)}, kin)
    assert s0[0].tolist() == [0.0, 0.0, heading, 1.3]
    _, s1 = tr.update(0.02, {"w": (0.0, 0.013)}, {}, kin)  # walking at 1.3 m/s
    assert s1[0, 2] == heading and s1[0, 3] == pytest.approx(1.3)
    _, s2 = tr.update(0.03, {"w": (3.5, 0.013)}, {}, {"w": (0.0, 1.3)})  # 3.5 m jump east
    assert s2[0, :2].tolist() == [3.5, 0.013]  # the position is the truth
    assert s2[0, 2] == heading and s2[0, 3] == pytest.approx(1.3)  # velocity kept
    assert tr.jumps == 1
    _, s3 = tr.update(0.04, {"w": (3.5, 0.026)}, {}, kin)  # walks on from there
    assert s3[0, 2] == heading and s3[0, 3] == pytest.approx(1.3)
    # the jump threshold is vp_max * dt (+ tolerance): 5 cm in 0.01 s is a jump
    _, s4 = tr.update(0.05, {"w": (3.55, 0.026)}, {}, {"w": (0.0, 4.0)})
    assert s4[0, 3] == pytest.approx(1.3) and tr.jumps == 2


def test_walker_states_are_bounded_and_follow_sumo_heading() -> None:
    tr = WalkerTracker(VP_MAX)
    # first sighting: SUMO's speed, but never above vp_max
    _, s0 = tr.update(0.01, {"w": (0.0, 0.0)}, {"w": (0.0, 9.0)}, {"w": (0.0, 9.0)})
    assert s0[0, 3] == VP_MAX
    # SUMO says 0 (standing) but the walker changes stripe sideways at 0.6 m/s: shown
    _, s1 = tr.update(0.02, {"w": (0.0, -0.006)}, {}, {"w": (-math.pi / 2, 0.0)})
    assert s1[0, 3] == pytest.approx(0.6) and s1[0, 2] == -math.pi / 2
    # faster than SUMO's speed allows (hypot(1.1 * 0, 0.7) + 0.1 = 0.8 m/s): a jump
    assert walker_speed_bound(0.0, VP_MAX) == pytest.approx(0.8)
    _, s2 = tr.update(0.03, {"w": (0.0, -0.016)}, {}, {"w": (-math.pi / 2, 0.0)})
    assert s2[0, 3] == pytest.approx(0.6) and tr.jumps == 1
    # the bound never exceeds vp_max, also for a fast SUMO speed
    assert walker_speed_bound(10.0, VP_MAX) == VP_MAX
    small = WalkerTracker(0.5)
    _, s3 = small.update(0.01, {"w": (0.0, 0.0)}, {"w": (0.0, 1.3)}, {"w": (0.0, 1.3)})
    _, s4 = small.update(0.02, {"w": (0.013, 0.0)}, {}, {"w": (0.0, 1.3)})
    assert s3[0, 3] == 0.5 and s4[0, 3] == 0.5
    # after a gap (not seen for 1 s) the displacement counts over the whole time
    tr2 = WalkerTracker(VP_MAX)
    tr2.update(1.0, {"w": (0.0, 0.0)}, {"w": (0.0, 1.3)}, {"w": (0.0, 1.3)})
    _, s5 = tr2.update(2.0, {"w": (1.3, 0.0)}, {}, {"w": (0.0, 1.3)})
    assert s5[0, 3] == pytest.approx(1.3) and tr2.jumps == 0


def test_walker_tracker_uses_the_walking_area_excess_of_the_bound() -> None:
    """The tracker's bound is walker_speed_bound with its 1.1 walking-area factor: at SUMO's
    1.3 m/s a walker moving 1.63 m/s is motion (hypot(1.1 * 1.3, 0.7) + 0.1 = 1.69 m/s; it
    would be a jump at hypot(1.3, 0.7) + 0.1 = 1.58 m/s), at 1.72 m/s it is a jump."""
    kin = {"w": (0.0, 1.3)}
    for speed, jumps in ((1.63, 0), (1.72, 1)):
        tr = WalkerTracker(VP_MAX)
        tr.update(0.01, {"w": (0.0, 0.0)}, kin, kin)
        _, s1 = tr.update(0.02, {"w": (speed * DT, 0.0)}, {}, kin)
        assert tr.jumps == jumps
        assert s1[0, 3] == pytest.approx(1.3 if jumps else speed)
    # the array form (the tracker's) is the scalar one elementwise (numpy both: MAX_ULP for
    # numpy's scalar and vector loops)
    v = np.array([0.0, 1.3, 2.0, 10.0, math.nan])
    bounds = walker_speed_bound(v, VP_MAX)
    assert bounds.shape == v.shape and math.isnan(bounds[-1])
    scalars = np.array([walker_speed_bound(float(s), VP_MAX) for s in v])
    np.testing.assert_array_max_ulp(bounds, scalars, maxulp=MAX_ULP)
    assert walker_speed_bound(1.3, VP_MAX) == pytest.approx(math.hypot(1.43, 0.7) + 0.1)


def test_perceive_uses_the_walker_tracker_only_with_sumo_kinematics() -> None:
    far = 0.5  # 0.5 m in 0.01 s: a jump for a walker
    with_sumo = Perceive()
    with_sumo(_obs(0.01, [(10.0, 0.0)], sumo=[(0.0, 1.2)]))
    p = with_sumo(_obs(0.02, [(10.0 + far, 0.0)], sumo=[(0.0, 1.2)]))
    assert p.peds[0, 3] == pytest.approx(1.2)
    positions_only = Perceive()
    positions_only(_obs(0.01, [(10.0, 0.0)]))
    q = positions_only(_obs(0.02, [(10.0 + far, 0.0)]))
    assert q.peds[0, 3] == pytest.approx(far / DT)  # backward difference, as before
    # a position-only sensor: no velocity at first sight, tracked from the second on
    wall = [(5.0, 5.0), (6.0, 5.0), (6.0, 6.0)]
    occl = Perceive(Occlusion([wall]))
    r0 = occl(_obs(0.01, [(10.0, 0.0)], sumo=[(0.0, 1.2)]))
    r1 = occl(_obs(0.02, [(10.012, 0.0)], sumo=[(0.0, 1.2)]))
    assert r0.peds[0, 3] == 0.0 and r1.peds[0, 3] == pytest.approx(1.2)


# ----------------------------------------------------------------- scripted: exact


def test_scripted_pedestrians_keep_the_exact_backward_difference() -> None:
    """NaN SUMO kinematics (scripted): PedestrianTracker's backward difference to within
    MAX_ULP ulps, also for jumps and speeds above vp_max (their positions are exact)."""
    script = PedestrianScript(
        "s", 0.0, -5.0, (Leg(0.0, 1.4, math.pi / 2), Leg(1.0, 6.0, 0.3), Leg(2.0, 0.0, 0.0))
    )
    old, new = PedestrianTracker(), WalkerTracker(VP_MAX)
    nan = {"s": (math.nan, math.nan)}
    top = 0.0
    for k in range(1, 300):
        t = k * DT
        x, y, phi, vp = script.state(t)
        first = {"s": (phi, vp)}
        pos = {"s": (x, y)} if k != 150 else {"s": (x + 3.0, y)}  # a jump: kept as is
        _, a = old.update(t, pos, first)
        _, b = new.update(t, pos, first, nan)
        np.testing.assert_array_max_ulp(a, b, maxulp=MAX_ULP)
        top = max(top, float(b[0, 3]))
    assert new.jumps == 0 and top > 50 * VP_MAX  # the 3 m jump in 0.01 s passed through


def _busy_info(adaptive: bool) -> tuple[set[tuple[float, str]], int, list[tuple[float, str]]]:
    """12 s of the busy intersection with an IWB ego turning left at 8 m/s: the (t, id) of
    every pedestrian Information switched on, the pedestrian-steps observed, the onsets."""
    with _busy_intersection() as sim:
        plugin = attach(sim, "ego", adaptive_range=adaptive, driver="pedestrian_blind")
        while sim.time_s < 32.0 and not plugin.finished:
            sim.step()
    log = plugin.log
    t_col, id_col = PED_COLUMNS.index("t_s"), PED_COLUMNS.index("ped_id")
    info_col = PED_COLUMNS.index("info")
    on = {(r[t_col], r[id_col]) for r in log.pedestrians if r[info_col]}
    onsets = [(a.t_onset_s, a.trigger_id or "") for a in plugin.outcome.activations]
    return on, len(log.pedestrians), onsets


def test_adaptive_range_sees_fewer_walkers_and_decides_the_same() -> None:
    """adaptive_range observes only the sound Information region's extent: Information is on
    for exactly the same walkers at the same steps, the same brake onsets, far fewer walkers."""
    nets.build_all()
    on_full, n_full, onsets_full = _busy_info(False)
    on_adapt, n_adapt, onsets_adapt = _busy_info(True)
    assert len(on_full) > 100
    assert on_adapt == on_full
    assert onsets_adapt == onsets_full
    assert n_adapt < 0.7 * n_full


def test_compiled_tracker_matches_the_numpy_tracker() -> None:
    """The walker tracker's compiled update (kernels.track_walkers) and its numpy path on the
    same sightings: 300 steps of 40 pedestrians appearing, leaving and coming back, walking,
    standing, jumping (up to 3.5 m in a step, as SUMO's walkers at walking areas) and
    scripted ones (NaN simulator speed): the same jumps, the same states to within 4 ulps
    (two code paths: libm's and numpy's hypot and arctan2)."""
    rng = np.random.default_rng(26)
    fast, slow = WalkerTracker(4.0, compiled=True), WalkerTracker(4.0, compiled=False)
    assert fast.compiled and not slow.compiled
    n = 40
    xy = rng.uniform(-50, 50, (n, 2))
    heading = rng.uniform(-np.pi, np.pi, n)
    speed = rng.uniform(0.0, 2.0, n)
    speed[::7] = np.nan  # scripted: exact positions
    speed[::5] = 0.0  # standing
    checked = 0
    for k in range(1, 301):
        t = 0.01 * k
        step = (
            0.01
            * np.nan_to_num(speed)[:, None]
            * np.column_stack([np.cos(heading), np.sin(heading)])
        )
        xy = xy + step + (rng.random((n, 1)) < 0.01) * rng.uniform(-3.5, 3.5, (n, 2))
        seen = np.flatnonzero(rng.random(n) < 0.9)
        ids = [f"p{i:02d}" for i in seen]
        first = {p: (0.5, 1.2) for p in ids}
        a = fast.track(t, ids, xy[seen], heading[seen], speed[seen], first.get)
        b = slow.track(t, ids, xy[seen], heading[seen], speed[seen], first.get)
        np.testing.assert_array_max_ulp(a, b, 4)
        checked += len(ids)
    assert fast.jumps == slow.jumps > 0 and checked > 10_000
