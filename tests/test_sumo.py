"""The SUMO layer against a running libsumo (and traci): conversions, brake model, scripted
pedestrians, contact vs SUMO's collisions, the plug-in on a user's .sumocfg, bad input."""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from iwb.core.baselines import BrakeFromTime
from iwb.core.brake import BrakeActuator
from iwb.core.params import load_profile
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.record import PED_COLUMNS, STEP_COLUMNS
from iwb.core.units import kmh_to_mps
from iwb.sumo import nets
from iwb.sumo.adapter import com_from_front, sumo_from_yaw, yaw_from_sumo
from iwb.sumo.backend import Simulation, SumoError, SumoRun
from iwb.sumo.demand import write_intersection_walkers
from iwb.sumo.plugin import COLOURS, IWBPlugin, attach
from iwb.sumo.run import EgoSpec, RunResult, run_closed_loop, write_ego_routes

STRAIGHT = nets.net_path("straight")
PROFILE = load_profile()
FRONT = PROFILE.geometry.front_m
LENGTH = PROFILE.geometry.front_m + PROFILE.geometry.rear_m
RING = ("C1", "C2") * 4


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def _col(res: RunResult, name: str) -> np.ndarray:
    return res.log.column(name)


# ----------------------------------------------------------------------------- conversions


def test_angle_and_position_conversions_by_hand() -> None:
    assert yaw_from_sumo(90.0) == pytest.approx(0.0)
    assert yaw_from_sumo(0.0) == pytest.approx(math.pi / 2)
    assert yaw_from_sumo(180.0) == pytest.approx(-math.pi / 2)
    assert yaw_from_sumo(270.0) == pytest.approx(-math.pi)
    for deg in np.linspace(0.0, 359.0, 37):
        assert sumo_from_yaw(yaw_from_sumo(deg)) == pytest.approx(deg)
    assert com_from_front(10.0, 5.0, 0.0, FRONT) == pytest.approx((10.0 - FRONT, 5.0))
    assert com_from_front(0.0, 0.0, math.pi / 2, 2.0) == pytest.approx((0.0, -2.0))


def test_ego_com_and_yaw_on_straight_road() -> None:
    v = 10.0
    res = run_closed_loop(STRAIGHT, EgoSpec(("WM", "ME"), 50.0, v), controller="none", t_end_s=1.0)
    x, y, psi = _col(res, "x_m"), _col(res, "y_m"), _col(res, "psi_rad")
    # Front bumper departs at 50 m on WM (which starts at x = -300); CoM is FRONT behind it.
    t = _col(res, "t_s")
    assert x[0] == pytest.approx(-300.0 + 50.0 - FRONT, abs=1e-9)
    assert np.allclose(x, -250.0 - FRONT + v * (t - t[0]), atol=1e-9)
    assert np.allclose(y, -1.6) and np.allclose(psi, 0.0)
    assert np.allclose(_col(res, "v_mps"), v) and np.allclose(_col(res, "ay_mps2"), 0.0)


@pytest.mark.parametrize("radius", [5.0, 10.0, 15.0, 20.0])
def test_lateral_acceleration_and_com_on_curves(radius: float) -> None:
    """Steady cornering: ay = v * yaw rate within 5 % of v^2 / R , yaw
    clockwise; the CoM lies on the rear-to-front chord, FRONT behind the front bumper."""
    v = math.sqrt(4.0 * radius)  # 4 m/s^2 nominal
    t_end = 1.2 * 2 * math.pi * radius / v  # more than a lap of the ring, junctions included
    res = run_closed_loop(
        nets.net_path(nets.curve_name(radius)),
        EgoSpec(RING, LENGTH + 0.5, v),
        controller="none",
        t_end_s=t_end,
    )
    t, ay = _col(res, "t_s"), _col(res, "ay_mps2")
    steady = t > t[0] + 0.05
    rel = np.abs(-ay[steady] - v * v / radius) / (v * v / radius)
    print(f"R={radius}: ay max rel error {rel.max():.4%}, mean {rel.mean():.4%}")
    assert rel.max() < 0.05
    # SUMO puts both bumpers on the lane centre, LENGTH apart *along the lane*; the body axis
    # is their chord (half-length c), and the CoM sits FRONT behind the front bumper on it.
    x, y = _col(res, "x_m"), _col(res, "y_m")
    r_com = np.hypot(x[steady], y[steady] + radius)
    alpha = LENGTH / (2 * radius)
    c = radius * math.sin(alpha)
    expected = math.hypot(radius * math.cos(alpha), c - FRONT)
    assert np.abs(r_com - expected).max() < 0.01


# ----------------------------------------------------------------------------- brake model


def test_brake_model_profile_is_exact_in_sumo() -> None:
    v0 = kmh_to_mps(50)
    res = run_closed_loop(
        STRAIGHT, EgoSpec(("WM", "ME"), 20.0, v0), controller=BrakeFromTime(0.5, 0.01), t_end_s=5.0
    )
    cmd, actual = _col(res, "decel_cmd_mps2"), _col(res, "decel_mps2")
    v, x = _col(res, "v_mps"), _col(res, "x_m")
    # What SUMO did in each step is exactly what was commanded for it.
    assert np.abs(cmd - actual).max() < 1e-9
    # The commanded profile is the brake model's: jerk-limited ramp to the peak, then held.
    act = BrakeActuator(PROFILE.brake_model, 0.01)
    onset = int(np.flatnonzero(cmd > 0)[0])
    expected_v = [v0]
    for _ in range(onset, len(cmd)):
        d = act.step(True, 0.0)
        expected_v.append(max(expected_v[-1] - d * 0.01, 0.0))
    n = len(cmd) - onset
    assert np.allclose(v[onset:], expected_v[1 : n + 1], atol=1e-9)
    ramp = cmd[onset : onset + 5]
    assert np.allclose(ramp, [1.5, 3.0, 4.5, 6.0, 7.5])
    assert cmd.max() == pytest.approx(PROFILE.brake_model.peak_decel_mps2)
    # Never backwards; stopped and held at standstill until the run ends.
    assert np.all(np.diff(x) >= -1e-12) and v.min() >= 0.0
    assert res.outcome.end_reason == "ego stopped"
    stopped = np.flatnonzero(v == 0.0)
    assert stopped.size >= 40 and np.all(np.diff(stopped) == 1)
    # Stopping distance from the onset: ballistic, matches the kinematics of the profile.
    d_sumo = x[-1] - x[onset - 1]
    d_model = sum((a + b) / 2 * 0.01 for a, b in itertools.pairwise(expected_v))
    assert d_sumo == pytest.approx(d_model, abs=1e-6)


def test_friction_circle_limits_braking_in_a_curve() -> None:
    radius = 20.0
    v = math.sqrt(7.0 * radius)
    res = run_closed_loop(
        nets.net_path(nets.curve_name(radius)),
        EgoSpec(RING, LENGTH + 0.5, v),
        controller=BrakeFromTime(0.3, 0.01),
        t_end_s=4.0,
    )
    cmd, ay = _col(res, "decel_cmd_mps2"), _col(res, "ay_mps2")
    peak = PROFILE.brake_model.peak_decel_mps2
    # Row k's command was computed from row k-1's lateral acceleration.
    grip = np.sqrt(np.maximum(peak**2 - ay[:-1] ** 2, 0.0))
    assert np.all(cmd[1:] <= grip + 1e-9)
    binding = np.abs(cmd[1:] - grip) < 1e-9
    assert binding.any(), "the friction circle never limited the brake"
    assert cmd.max() < peak  # never the straight-line peak while cornering at 7 m/s^2
    assert np.abs(cmd - _col(res, "decel_mps2")).max() < 1e-9


# ----------------------------------------------------------------------------- pedestrians


def test_scripted_pedestrian_follows_script_and_velocity_estimate_after_changes() -> None:
    legs = (
        Leg(0.0, 1.0, math.pi / 2),
        Leg(1.005, 2.0, 2 * math.pi / 3),  # mid-step change
        Leg(2.0, 0.0, 2 * math.pi / 3),  # stop on a step boundary
        Leg(2.5, 1.5, -math.pi / 3),
    )
    script = PedestrianScript("p", -50.0, -7.0, legs)
    res = run_closed_loop(
        STRAIGHT, EgoSpec(("WM", "ME"), 200.0, 0.0), [script], controller="none", t_end_s=3.5
    )
    assert res.placement_error_m["p"] < 1e-3
    rows = {round(float(r[0]), 2): r for r in res.log.pedestrians if r[1] == "p"}
    for t in (0.5, 1.02, 1.5, 2.01, 2.3, 2.51, 3.4):
        _, _, x, y, phi, vp, *_ = rows[t]
        sx, sy, sphi, sv = script.state(t)
        assert math.hypot(float(x) - sx, float(y) - sy) < 1e-3  # type: ignore[arg-type]
        assert float(vp) == pytest.approx(sv, abs=1e-6), t  # type: ignore[arg-type]
        if sv > 0:
            assert math.cos(float(phi) - sphi) == pytest.approx(1.0, abs=1e-9), t  # type: ignore[arg-type]
    # Standing still keeps the last walking direction.
    assert float(rows[2.3][4]) == pytest.approx(2 * math.pi / 3)  # type: ignore[arg-type]


def _collision_course(
    v_kmh: float,
    vp: float,
    x_cross: float,
    y0: float,
    ttc: float = 4.0,
    radius: float | None = None,
) -> tuple[EgoSpec, PedestrianScript]:
    """Ego on WM/ME and a pedestrian crossing northwards at x_cross so that the pedestrian
    reaches the ego lane centre when the front bumper reaches x_cross - 1 m."""
    v = kmh_to_mps(v_kmh)
    t_meet = (-1.6 - y0) / vp
    front_x0 = x_cross - 1.0 - v * t_meet
    ego = EgoSpec(("WM", "ME"), 300.0 + front_x0, v)
    return ego, PedestrianScript("p0", x_cross, y0, (Leg(0.0, vp, math.pi / 2),), radius)


def test_distracted_driver_collides_and_iwb_stops_short_mid_block() -> None:
    ego, ped = _collision_course(50.0, 1.5, -40.0, -7.6)
    none = run_closed_loop(STRAIGHT, ego, [ped], controller="none", t_end_s=6.0)
    iwb = run_closed_loop(STRAIGHT, ego, [ped], controller="iwb", t_end_s=6.0)
    assert none.outcome.contact and none.outcome.impact_speed_mps == pytest.approx(kmh_to_mps(50))
    assert not math.isfinite(none.outcome.t_sumo_collision_s)  # SUMO sees nothing mid-block
    assert not iwb.outcome.contact
    assert iwb.outcome.end_reason == "ego stopped"
    assert 0.0 < iwb.outcome.min_distance_braking_m < 2.0
    assert iwb.outcome.t_warning_s <= iwb.outcome.t_brake_s < none.outcome.t_contact_s
    assert iwb.outcome.trigger_id == "p0"
    print(
        f"IWB: brake at {iwb.outcome.t_brake_s:.2f} s, min distance "
        f"{iwb.outcome.min_distance_braking_m:.3f} m, real-time factor "
        f"{iwb.real_time_factor:.1f}"
    )


def test_contact_on_crossing_agrees_with_sumo_collision() -> None:
    """On a crossing SUMO records car-person collisions; our rectangle-disc contact (disc of
    SUMO's person half-width) must fire within a step or two of it, and IWB must avoid both."""
    ego, ped = _collision_course(30.0, 1.0, 0.0, -3.0, radius=0.239)
    none = run_closed_loop(STRAIGHT, ego, [ped], controller="none", t_end_s=4.0)
    assert none.outcome.contact and math.isfinite(none.outcome.t_sumo_collision_s)
    lag = abs(none.outcome.t_sumo_collision_s - none.outcome.t_contact_s)
    print(f"contact {none.outcome.t_contact_s:.2f} s, SUMO {none.outcome.t_sumo_collision_s:.2f} s")
    assert lag <= 0.02 + 1e-9
    assert {c[1] for c in none.log.collisions} == {"p0"}
    contact_steps = _col(none, "contact").astype(bool)
    sumo_steps = _col(none, "sumo_collision").astype(bool)
    # SUMO checks only while the car's front is in the junction, so its overlap ends early;
    # every step it reports (after its first, which may lead ours by one step: SUMO's person
    # is a box, ours a disc) is one where our contact check also sees overlap.
    sumo_idx = np.flatnonzero(sumo_steps)
    assert sumo_idx.size > 0 and np.all(contact_steps[sumo_idx[1:]])
    v = kmh_to_mps(30)
    assert int(contact_steps.sum()) == pytest.approx((LENGTH + 2 * 0.239) / v / 0.01, abs=3)
    iwb = run_closed_loop(STRAIGHT, ego, [ped], controller="iwb", t_end_s=4.0)
    assert not iwb.outcome.contact and not iwb.log.collisions


def test_traci_and_libsumo_give_identical_logs() -> None:
    ego, ped = _collision_course(40.0, 2.0, -20.0, -8.0)
    a = run_closed_loop(STRAIGHT, ego, [ped], backend="libsumo", t_end_s=6.0)
    b = run_closed_loop(STRAIGHT, ego, [ped], backend="traci", t_end_s=6.0)
    assert a.log.steps == b.log.steps and a.log.pedestrians == b.log.pedestrians
    assert not a.outcome.contact


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


USER_ROUTES = """<routes>
  <vType id="car" length="4.028" width="1.5" minGap="0" speedFactor="1" speedDev="0"/>
  <personFlow id="walkers" begin="0" end="20" period="2">
    <walk from="ME" to="WM"/>
  </personFlow>
  <person id="shortwalk" depart="0" departPos="60">
    <walk edges="WM" arrivalPos="64"/>
  </person>
  <vehicle id="ego" type="car" depart="1" departPos="150" departSpeed="11" departLane="1">
    <route edges="WM ME"/>
  </vehicle>
</routes>
"""


def test_plugin_attaches_to_a_users_sumocfg_with_walkers(tmp_path: Path) -> None:
    routes = _write(tmp_path / "user.rou.xml", USER_ROUTES)
    cfg = _write(
        tmp_path / "user.sumocfg",
        f"""<configuration><input>
  <net-file value="{STRAIGHT}"/><route-files value="{routes.name}"/>
</input></configuration>""",
    )
    # The ego's front reaches x = -61 m at 1 + 89 / 11 s; the pedestrian needs 4 s to its lane.
    t_walk = 1.0 + 89.0 / 11.0 - 4.0
    ped = PedestrianScript("p0", -60.0, -7.6, (Leg(t_walk, 1.5, math.pi / 2),))
    with Simulation(SumoRun(sumocfg=cfg)) as sim:
        plugin = attach(sim, "ego", scripted=[ped])
        while not plugin.finished and sim.time_s < 25.0:
            sim.step()
        walkers_seen = {r[1] for r in plugin.log.pedestrians}
    assert plugin.outcome.t_brake_s < math.inf and not plugin.outcome.contact
    assert "shortwalk" in walkers_seen  # arrived and vanished mid-run: no error
    assert any(str(w).startswith("walkers") for w in walkers_seen)
    # SUMO walkers (not moved by moveToXY): the motion estimate matches their real speed.
    speeds = [float(r[5]) for r in plugin.log.pedestrians if str(r[1]).startswith("walkers")]  # type: ignore[arg-type]
    assert np.median(speeds) == pytest.approx(1.39, abs=0.2)
    paths = plugin.log.write_csv(tmp_path / "log")
    header = paths[0].read_text().splitlines()[0].split(",")
    assert tuple(header) == STEP_COLUMNS


# ----------------------------------------------------------------------------- bad input


def test_unknown_ego_id_is_a_clear_error(tmp_path: Path) -> None:
    routes = _write(tmp_path / "r.rou.xml", USER_ROUTES)
    with Simulation(SumoRun(net=STRAIGHT, routes=[routes])) as sim:
        plugin = attach(sim, "nosuch", wait_s=0.5)
        with pytest.raises(SumoError, match="unknown ego vehicle 'nosuch'"):
            for _ in range(100):
                sim.step()
        assert not plugin.log.steps


def test_missing_and_broken_inputs_are_one_line_errors(tmp_path: Path) -> None:
    ego = EgoSpec(("WM", "ME"), 10.0, 5.0)
    with pytest.raises(SumoError, match="net file not found"):
        run_closed_loop(tmp_path / "missing.net.xml", ego)
    bad = _write(tmp_path / "bad.net.xml", "<net><edge")
    with pytest.raises(SumoError, match="not well-formed XML"):
        run_closed_loop(bad, ego)  # libsumo itself would segfault on this file
    bad2 = _write(
        tmp_path / "bad2.net.xml",
        '<net version="1.20"><edge id="a" from="x" to="y"><lane id="a_0" index="0" speed="1" '
        'length="10" shape="0,0 10,0"/></edge></net>',
    )
    with pytest.raises(SumoError, match=r"SUMO failed to start: Error: Unknown from-node 'x'"):
        run_closed_loop(bad2, ego)
    with pytest.raises(SumoError, match=r"SUMO failed to start: .*nowhere"):
        run_closed_loop(STRAIGHT, EgoSpec(("nowhere",), 10.0, 5.0))
    # The process is still fine: a normal run works after all of these.
    ok = run_closed_loop(STRAIGHT, ego, controller="none", t_end_s=0.2)
    assert len(ok.log.steps) == 20


def test_vehicle_leaving_and_person_disappearing_end_cleanly(tmp_path: Path) -> None:
    # The ego drives off the end of its route: the run ends, no error.
    res = run_closed_loop(STRAIGHT, EgoSpec(("ME",), 180.0, 15.0), controller="iwb", t_end_s=10.0)
    assert res.outcome.end_reason == "ego left the simulation"
    # A scripted pedestrian removed from SUMO mid-run: tracked no more, the run goes on.
    ped = PedestrianScript("p0", -20.0, -8.0, (Leg(0.0, 1.0, math.pi / 2),))
    routes = write_ego_routes(tmp_path / "ego.rou.xml", EgoSpec(("WM", "ME"), 100.0, 5.0), PROFILE)
    with Simulation(SumoRun(net=STRAIGHT, routes=[routes], step_length_s=0.01)) as sim:
        plugin = attach(sim, "ego", scripted=[ped])
        for k in range(200):
            if k == 100:
                sim.api.person.remove("p0")
            sim.step()
        assert "p0" in plugin.scripted.gone
        last = plugin.log.steps[-1]
        assert last[STEP_COLUMNS.index("n_peds")] == 0
        assert len(plugin.log.steps) == 200


# The W-arm zebra crossing (:C_c3 in intersection.net.xml) and the ego's left-turn lane WC_2
# (centre y = -1.6 m, 3.2 m wide): a walker inside both is in the ego's path at the junction.
W_CROSSING_X = (-10.4, -6.4)
EGO_LANE_Y = (-3.2, 0.0)


def _busy_intersection(tmp_path: Path, controller: str) -> tuple[IWBPlugin, set[tuple[int, ...]]]:
    """Ordinary SUMO walkers (12 flows over every arm pair, SUMO seed 1) and, from t = 10 s, an
    ego at 8 m/s in the left-turn lane of WC; stop at 25 s, when the plug-in finishes, or at
    the first contact (the unassisted run needs nothing after it). Returns the plug-in and the
    colours the ego was painted."""
    walkers = write_intersection_walkers(tmp_path / "walkers.rou.xml", period_s=2.0, end_s=30)
    run = SumoRun(net=nets.net_path("intersection"), routes=[walkers], seed=1)
    with Simulation(run) as sim:
        api = sim.api
        while sim.time_s < 10.0:
            sim.step()
        api.route.add("ego_route", ["WC", "CN"])
        api.vehicle.add("ego", "ego_route", departPos="120", departSpeed="8", departLane="2")
        plugin = attach(sim, "ego", controller=controller)
        colours: set[tuple[int, ...]] = set()
        while not plugin.finished and not plugin.outcome.contact and sim.time_s < 25.0:
            sim.step()
            if "ego" in api.vehicle.getIDList():
                colours.add(tuple(api.vehicle.getColor("ego")))
    return plugin, colours


def _ped_row(plugin: IWBPlugin, pid: str | None, t: float) -> dict[str, Any]:
    """The logged state of pedestrian ``pid`` at time ``t`` (PED_COLUMNS as keys)."""
    rows = [r for r in plugin.log.pedestrians if r[1] == pid and r[0] == pytest.approx(t)]
    assert len(rows) == 1, (pid, t)
    return dict(zip(PED_COLUMNS, rows[0], strict=True))


def test_ego_turns_through_busy_intersection_with_sumo_walkers(tmp_path: Path) -> None:
    """Same SUMO seed with and without IWB. With seed 1 the walker walk_WN.1 (W arm -> N arm)
    steps onto the W-arm crossing northwards just as the ego (a distracted driver holding 8 m/s,
    SUMO's own yielding off) reaches it: unassisted, the ego hits that walker on the crossing,
    in its own lane. IWB must brake for exactly that walker, while it is inside the conflict
    zone and shortly (< 1 s) before the unassisted impact, and stop without contact; not
    earlier for one of the ~80 other walkers around (a phantom brake), not later."""
    none, _ = _busy_intersection(tmp_path, "none")
    iwb, colours = _busy_intersection(tmp_path, "iwb")
    hit = none.outcome
    # Unassisted: contact at cruise speed with a walker on the W crossing, in the ego's lane.
    assert hit.contact and hit.contact_ped is not None and hit.contact_ped.startswith("walk_")
    assert hit.impact_speed_mps == pytest.approx(8.0, abs=0.1)
    victim = _ped_row(none, hit.contact_ped, hit.t_contact_s)
    assert W_CROSSING_X[0] <= victim["x_m"] <= W_CROSSING_X[1]
    assert EGO_LANE_Y[0] - 0.5 <= victim["y_m"] <= EGO_LANE_Y[1] + 0.5
    # With IWB: one brake onset, for the same walker, before the impact and not long before.
    out = iwb.outcome
    assert iwb.log.column("n_peds").max() >= 50  # a busy junction: many walkers in range
    assert out.end_reason == "ego stopped"
    assert not out.contact and iwb.log.column("min_distcarped_m").min() > 0.0
    assert out.trigger_id == hit.contact_ped
    assert 0.0 < hit.t_contact_s - out.t_brake_s < 1.0
    assert iwb.log.column("brake_onset").sum() == 1
    # Until the onset both egos drove the same (IWB only observes), so the comparison is fair.
    n_on = int(np.flatnonzero(iwb.log.column("brake_onset"))[0])
    assert np.array_equal(iwb.log.column("x_m")[:n_on], none.log.column("x_m")[:n_on])
    # At the onset the trigger walker is inside the conflict zone and flagged by every module.
    trig = _ped_row(iwb, out.trigger_id, out.t_brake_s)
    assert trig["info"] and trig["warn"] and trig["brake"]
    assert W_CROSSING_X[0] <= trig["x_m"] <= W_CROSSING_X[1]
    assert EGO_LANE_Y[0] - 0.5 <= trig["y_m"] <= EGO_LANE_Y[1] + 0.5
    assert abs(trig["phi_rad"]) == pytest.approx(math.pi / 2, abs=0.2)  # crossing the road
    assert COLOURS["braking"] in colours and COLOURS["stopped"] in colours
    assert COLOURS["information"] in colours or COLOURS["warning"] in colours


def test_none_controller_turns_left_through_the_intersection(tmp_path: Path) -> None:
    res = run_closed_loop(
        nets.net_path("intersection"),
        EgoSpec(("WC", "CN"), 100.0, 8.0, lane=2),
        controller="none",
        t_end_s=40.0,
    )
    psi = _col(res, "psi_rad")
    assert psi[0] == pytest.approx(0.0, abs=1e-6)
    assert psi[-1] == pytest.approx(math.pi / 2, abs=1e-3)
    assert res.outcome.end_reason == "ego left the simulation"
    assert np.abs(_col(res, "ay_mps2")).max() > 2.0  # it really cornered


def test_readme_snippet_with_traci_module(tmp_path: Path) -> None:
    """The README's attach lines, verbatim apart from sumo instead of sumo-gui."""
    import traci

    from iwb.sumo.backend import load_api

    load_api("traci")  # sets SUMO_HOME
    # Walkers on the far (north) sidewalk; SUMO walkers on the ego's own sidewalk drift
    # sideways between stripes and can make IWB brake (a phantom-braking case, docs/sumo.md
    # section 4).
    north = USER_ROUTES.replace('from="ME" to="WM"', 'from="EM" to="MW"')
    routes = _write(tmp_path / "user.rou.xml", north)
    cfg = _write(
        tmp_path / "my.sumocfg",
        f"""<configuration><input>
  <net-file value="{STRAIGHT}"/><route-files value="{routes.name}"/>
</input></configuration>""",
    )
    traci.start([nets.sumo_binary("sumo"), "-c", str(cfg), "--step-length", "0.01"])
    try:
        plugin = attach(traci, "ego")
        while traci.simulation.getMinExpectedNumber() > 0 and not plugin.finished:
            traci.simulationStep()
    finally:
        traci.close()
    steps, _ = plugin.log.write_csv(tmp_path / "out")
    assert plugin.outcome.end_reason == "ego left the simulation"
    assert len(steps.read_text().splitlines()) == len(plugin.log.steps) + 1 > 100
