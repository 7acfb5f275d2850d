"""The pedestrian-blind driver and the vType footprint in real libsumo (docs/sumo.md 1.2, 1.4).

Layouts: on ``straight`` the ego drives WM -> ME (lane 1, centre y = -1.6 m) at 10 m/s and a
SUMO walker crosses the zebra crossing at x = 0 (WM -> MW, in the ego lane at t ~ 4.5-7 s);
on ``intersection`` the ego turns right WC -> CS, red until t = 45 s.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from iwb.core.controller import IWBController
from iwb.core.decision import Controller
from iwb.core.params import ConfigError, Geometry, IWBConfig, load_profile
from iwb.core.pedestrians import Leg, PedestrianScript
from iwb.core.record import STEP_COLUMNS
from iwb.sumo import nets
from iwb.sumo.adapter import PedestrianBlind, PedestrianBlindDriver
from iwb.sumo.backend import Simulation, SumoRun
from iwb.sumo.plugin import DriverOption, IWBPlugin, attach, make_driver

PROFILE = load_profile("sumo_ego")
G = PROFILE.geometry
CONFIG_RP = IWBConfig().r_p_m
LENGTH, WIDTH = G.front_m + G.rear_m, 2.0 * G.half_width_m
WALKER = """  <person id="w" type="walker" depart="0" departPos="294">
    <walk from="WM" to="MW" arrivalPos="5"/>
  </person>
"""


@pytest.fixture(scope="module", autouse=True)
def built() -> None:
    nets.build_all()


def _routes(
    path: Path,
    ego: str,
    *,
    length: float = LENGTH,
    width: float = WIDTH,
    extra: str = "",
) -> Path:
    """Ego vType (exact speeds, 10 m/s top, minGap 2.5 m, decel at the brake model's peak),
    a pedestrian vType, ``extra`` (persons, a leader: sorted by departure) and the ego."""
    peak = PROFILE.brake_model.peak_decel_mps2
    path.write_text(
        f"""<routes>
  <vType id="car" length="{length!r}" width="{width!r}" minGap="2.5" speedFactor="1"
         speedDev="0" maxSpeed="10" decel="{peak!r}" emergencyDecel="{peak!r}"/>
  <vType id="walker" vClass="pedestrian" speedFactor="1" speedDev="0"/>
{extra}{ego}</routes>
"""
    )
    return path


def _ego(route: str, pos: float, depart: float = 0.0) -> str:
    return (
        f'  <vehicle id="ego" type="car" depart="{depart}" departPos="{pos}" departSpeed="10" '
        f'departLane="1"><route edges="{route}"/></vehicle>\n'
    )


def _drive(
    routes: Path,
    net: str,
    t_end_s: float,
    controller: str | Controller = "none",
    driver: DriverOption = "pedestrian_blind",
    scripted: tuple[PedestrianScript, ...] = (),
) -> tuple[IWBPlugin, list[tuple[float, str, float, float, float]]]:
    """Run until ``t_end_s``; returns the plug-in and a trace (t, lane, lane pos, x, v)."""
    trace: list[tuple[float, str, float, float, float]] = []
    with Simulation(SumoRun(net=nets.net_path(net), routes=[routes])) as sim:
        plugin = attach(
            sim, "ego", controller=controller, profile=PROFILE, driver=driver, scripted=scripted
        )
        api = sim.api
        while sim.time_s < t_end_s - 1e-9 and not plugin.finished:
            sim.step()
            if "ego" in api.vehicle.getIDList():
                trace.append(
                    (
                        sim.time_s,
                        str(api.vehicle.getLaneID("ego")),
                        float(api.vehicle.getLanePosition("ego")),
                        float(api.vehicle.getPosition("ego")[0]),
                        float(api.vehicle.getSpeed("ego")),
                    )
                )
    return plugin, trace


def test_blind_driver_follows_a_stopped_leader(tmp_path: Path) -> None:
    lead = (
        '  <vehicle id="lead" type="car" depart="0" departPos="150" departSpeed="10" '
        'departLane="1"><route edges="WM ME"/><stop lane="WM_1" endPos="200" duration="30"/>'
        "</vehicle>\n"
    )
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 100.0), extra=lead)
    plugin, trace = _drive(routes, "straight", 14.0)
    stopped = [r for r in trace if r[4] < 1e-3]
    assert stopped, "the ego never stopped behind the leader"
    # Stopped behind the leader's back (200 m - 4.028 m) with SUMO's minGap of 2.5 m.
    assert stopped[-1][1] == "WM_1"
    assert stopped[-1][2] == pytest.approx(200.0 - LENGTH - 2.5, abs=0.05)
    assert not plugin.log.collisions and not plugin.outcome.contact
    assert plugin.outcome.end_reason == ""  # still running: a stop does not end the run


def test_blind_driver_stops_at_red_and_a_distracted_one_runs_it(tmp_path: Path) -> None:
    routes = _routes(tmp_path / "r.rou.xml", _ego("WC CS", 80.0))
    _, trace = _drive(routes, "intersection", 12.0)
    assert all(r[1].startswith("WC_") for r in trace)  # never entered the junction (red)
    assert trace[-1][4] < 1e-3 and trace[-1][2] > 130.0  # stopped at the stop line
    _, trace = _drive(routes, "intersection", 12.0, driver="distracted")
    assert any(r[1].startswith(":C") or r[1].startswith("CS") for r in trace)


def test_blind_driver_drives_through_a_walker_on_the_crossing(tmp_path: Path) -> None:
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 245.0), extra=WALKER)
    plugin, _ = _drive(routes, "straight", 7.0)
    out = plugin.outcome
    assert out.contact and out.contact_ped == "w" and out.impact_speed_mps > 5.0
    assert not out.activations
    # SUMO's normal driver (never blind) yields to the walker on the same crossing.
    plugin, trace = _drive(routes, "straight", 7.0, driver=PedestrianBlind(windows=()))
    assert not plugin.outcome.contact and min(r[4] for r in trace) < 0.5


def test_iwb_brakes_for_the_walker_and_the_car_moves_off_again(tmp_path: Path) -> None:
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 245.0), extra=WALKER)
    plugin, trace = _drive(routes, "straight", 14.0, controller="iwb")
    out = plugin.outcome
    assert not out.contact and not plugin.log.collisions
    acts = out.activations
    assert acts and acts[0].trigger_id == "w" and acts[0].speed_at_onset_mps > 5.0
    assert out.t_brake_s == acts[0].t_onset_s and out.t_stop_s == acts[0].t_stop_s
    for a in acts:  # every activation stopped the car and handed it back
        assert a.t_onset_s < a.t_stop_s < a.t_restart_s
    # Handed back at least 0.5 s after the stop, once the way is clear; then it drives on.
    last = acts[-1]
    assert last.t_restart_s >= last.t_stop_s + 0.5 - 1e-9
    assert trace[-1][3] > 10.0 and trace[-1][4] > 5.0
    assert plugin.outcome.end_reason == ""
    col = STEP_COLUMNS.index("brake_onset")
    assert sum(bool(r[col]) for r in plugin.log.steps) == len(acts)


def test_stopped_car_waits_until_a_slow_walker_has_left_its_path(tmp_path: Path) -> None:
    """A walker crossing the ego lane at 0.4 m/s: handed back after 0.5 s, the car moved off,
    braked again within centimetres, 8 times, and touched the walker at the last restart.
    With the drive-off check the car waits: one activation, no contact, and at the restart the
    walker's centre has left the band the car sweeps (lane centre y = -1.6 m, half width; the
    rest of its disc leaves it before the moving-off car gets there)."""
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 245.0))
    vp, y0 = 0.4, -5.0
    ped = PedestrianScript("slow", 0.0, y0, (Leg(0.0, vp, math.pi / 2),))
    plugin, trace = _drive(routes, "straight", 25.0, controller="iwb", scripted=(ped,))
    out = plugin.outcome
    assert not out.contact
    assert len(out.activations) == 1
    act = out.activations[0]
    assert act.trigger_id == "slow" and act.speed_at_onset_mps > 5.0
    y_restart = y0 + vp * act.t_restart_s
    assert y_restart > -1.6 + G.half_width_m  # its centre has passed the car's left side
    assert act.t_restart_s > act.t_stop_s + 2.0  # it did wait, well beyond hold_s
    assert trace[-1][4] > 5.0  # and drove on


def test_distraction_window(tmp_path: Path) -> None:
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 245.0), extra=WALKER)
    # Blind from 4 s to 8 s: the walker is on the crossing then, contact.
    plugin, _ = _drive(routes, "straight", 7.0, driver=PedestrianBlind(windows=((4.0, 8.0),)))
    assert plugin.outcome.contact
    # Blind only until 2 s: SUMO's driver sees the walker and yields.
    plugin, _ = _drive(routes, "straight", 7.0, driver=PedestrianBlind(windows=((0.0, 2.0),)))
    assert not plugin.outcome.contact
    driver = plugin.ego.act.driver
    assert isinstance(driver, PedestrianBlindDriver) and not driver.blind
    with pytest.raises(ConfigError, match="distraction window"):
        PedestrianBlind(windows=((3.0, 1.0),))
    with pytest.raises(ConfigError, match="unknown driver"):
        make_driver("sleepy", "ego", PROFILE, 0.01, None, 0.5)  # type: ignore[arg-type]


def _standing(y: float) -> PedestrianScript:
    return PedestrianScript("p", 20.0, y, (Leg(0.0, 0.0, 0.0),), radius_m=0.25)


@pytest.mark.parametrize(("length", "width", "contact"), [(5.0, 1.8, True), (LENGTH, WIDTH, False)])
def test_vtype_footprint_used_for_contact(
    tmp_path: Path, length: float, width: float, contact: bool
) -> None:
    # A pedestrian standing 0.08 m beside the profile's 1.5 m wide car, 0.07 m inside a 1.8 m one.
    ped = _standing(-1.6 + 0.75 + 0.25 + 0.08)
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 250.0), length=length, width=width)
    plugin, _ = _drive(routes, "straight", 8.0, driver="distracted", scripted=(ped,))
    assert plugin.outcome.contact is contact
    geometry = plugin.ego.recorder.geometry
    assert geometry.front_m == G.front_m and geometry.half_width_m == pytest.approx(width / 2)
    assert geometry.front_m + geometry.rear_m == pytest.approx(length)
    mismatch = [n for n in plugin.notices if "vType footprint" in n]
    if contact:
        assert mismatch == [
            "vehicle 'ego': vType footprint 5 x 1.8 m differs from the profile's 4.028 x 1.5 m: "
            "prediction and contact use the vType's (CoM 1.858 m behind the front bumper), the "
            "dynamics stay the profile's"
        ]
    else:
        assert not mismatch and geometry is G
    assert math.isfinite(plugin.outcome.min_distance_run_m)


class _ProfileFootprintIWB(IWBController):
    """IWB that keeps predicting with the profile's footprint (the plug-in's former way)."""

    def fit_footprint(self, geometry: Geometry) -> None:
        return None


@pytest.mark.parametrize("fitted", [True, False])
def test_prediction_uses_the_vtype_footprint(tmp_path: Path, fitted: bool) -> None:
    """A pedestrian (IWB's disc) standing 0.08 m beside the profile's 1.5 m wide car and 0.07 m
    inside a 1.8 m wide vType: IWB predicting with the vType's footprint brakes and stops
    short; predicting with the profile's, it drives on and touches the pedestrian."""
    ped = PedestrianScript("p", 20.0, -1.6 + 0.75 + CONFIG_RP + 0.08, (Leg(0.0, 0.0, 0.0),))
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 250.0), length=4.5, width=1.8)
    ctrl = "iwb" if fitted else _ProfileFootprintIWB(PROFILE)
    plugin, _ = _drive(
        routes, "straight", 8.0, driver="distracted", scripted=(ped,), controller=ctrl
    )
    out = plugin.outcome
    if fitted:
        assert out.activations and not out.contact
        assert plugin.ego.controller.profile.geometry == plugin.ego.recorder.geometry
    else:
        assert not out.activations and out.contact and out.impact_speed_mps > 5.0


def test_alert_after_an_activation_until_past_the_crossing(tmp_path: Path) -> None:
    """A driver blind the whole time (one long window) but alert after an activation: IWB
    brakes for the walker on the crossing, and from the onset SUMO's driver sees pedestrians
    (``ignoreTypes`` cleared) until it has left the edge it braked on, then is blind again."""
    routes = _routes(tmp_path / "r.rou.xml", _ego("WM ME", 245.0), extra=WALKER)
    alert = PedestrianBlind(windows=((0.0, 1000.0),), alert_after_activation=True)
    seen: list[tuple[float, str, bool, str]] = []
    with Simulation(SumoRun(net=nets.net_path("straight"), routes=[routes])) as sim:
        plugin = attach(sim, "ego", controller="iwb", profile=PROFILE, driver=alert)
        driver = plugin.ego.act.driver
        assert isinstance(driver, PedestrianBlindDriver)
        while sim.time_s < 30.0 and not plugin.finished:
            sim.step()
            if "ego" in sim.api.vehicle.getIDList():
                ignored = str(sim.api.vehicle.getParameter("ego", "junctionModel.ignoreTypes"))
                seen.append(
                    (sim.time_s, str(sim.api.vehicle.getRoadID("ego")), driver.blind, ignored)
                )
    out = plugin.outcome
    assert out.activations and not out.contact
    onset = out.activations[0].t_onset_s
    before = [r for r in seen if r[0] < onset]
    after_on_wm = [r for r in seen if r[0] > onset + 0.02 and r[1] == "WM"]
    past = [r for r in seen if r[1] == "ME"]
    assert before and all(r[2] and r[3] for r in before)  # blind: persons ignored
    assert after_on_wm and not any(r[2] or r[3] for r in after_on_wm)  # alert: sees them
    assert past and past[-1][2] and past[-1][3]  # past the crossing: blind again
