"""The real-traffic suite's building blocks on real SUMO walkers: one short simulation per
controller on the intersection, egos with the pedestrian-blind driver, twins compared; the
suite's simulations keyed by their inputs, and Ctrl-C."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import pandas as pd
import pytest
from helpers import edit_profile

from iwb.experiments import traffic, traffic_report
from iwb.experiments.traffic import (
    FULL,
    QUICK,
    SuiteSize,
    TrafficRun,
    _run_one,
    label,
    run_simulation,
    suite,
)
from iwb.experiments.traffic_report import compare, summarise
from iwb.sumo import generated, nets
from iwb.sumo.backend import Simulation


def _frames(tables: list[dict[str, list[dict[str, Any]]]]) -> dict[str, pd.DataFrame]:
    return {
        name: pd.DataFrame(
            [r for t in tables for r in t[name]], columns=list(traffic.TABLES[name].columns)
        )
        for name in traffic.TABLES
    }


def test_short_intersection_simulation_with_its_unassisted_twin() -> None:
    """The stress test's pedestrian-blind driver on the busy intersection: the twin touches
    walkers (each contact with the oracle's verdict and time line), IWB brakes; activations are
    compared with the twin only while the ego still drives where the twin drove."""
    nets.build_all(["intersection"])
    tables = [
        run_simulation(TrafficRun("intersection", 1, c, "striping", 2, 62.0, "pedestrian_blind"))
        for c in ("none", "iwb")
    ]
    f = _frames(tables)
    egos = traffic_report._with_twin(f["egos"])
    none, iwb = egos[egos.controller == "none"], egos[egos.controller == "iwb"]
    assert list(none.ego) == list(iwb.ego) == ["ego_W_straight", "ego_W_left"]
    assert (egos.drive_s > 20.0).all()
    assert (none.activations == 0).all()  # the twin never brakes automatically
    assert set(f["track"].controller) == {"none"} and len(f["track"]) > 50
    acts = compare(f["activations"], f["track"], f["egos"])
    assert len(acts) == int(iwb.activations.sum()) >= 1
    assert set(acts.manoeuvre) <= {"straight", "left", "right", "u-turn", "moving_off"}
    first = acts[acts["index"] == 0]
    assert first.comparable.all()  # nothing made the egos diverge before their first one
    for _, r in acts[acts.comparable].iterrows():
        twin = none[none.ego == r.ego].near_peds.iloc[0]
        want = dict(p.rsplit(":", 1) for p in str(twin).split()).get(r.trigger)
        assert r.twin_min_m == (float(want) if want is not None else math.inf)
        assert r.approach == traffic_report.approach_bin(r.twin_min_m)
    contacts = f["contacts"]
    twin_contacts = contacts[contacts.controller == "none"]
    assert len(twin_contacts) == int(none.contacts_moving.sum()) > 0
    assert len(contacts) == int(egos.contacts_moving.sum())
    assert set(contacts.verdict) <= set(traffic_report.VERDICTS)
    assert contacts.timeline.str.startswith("seen ").all()
    summary = summarise(egos, acts, contacts)
    row = summary[summary.controller == "iwb"].iloc[0]
    assert row.hours > 0 and row.activations == len(acts)
    assert row.unwarranted == int(acts.approach.isin(["0.5-2m", ">2m"]).sum())
    twin_row = summary[summary.controller == "none"].iloc[0]
    assert (
        twin_row.contacts_moving
        == len(twin_contacts)
        == sum(int(twin_row[v]) for v in traffic_report.VERDICTS)
    )


def test_manoeuvres_of_the_intersection_egos() -> None:
    """Straight, left and right from SUMO's link directions (each ego's route ahead, asked
    as it departs)."""
    nets.build_all(["intersection"])
    tr = TrafficRun("intersection", 1, "none", "striping", 3)
    got: dict[str, str] = {}
    with tempfile.TemporaryDirectory() as tmp:
        run, egos, _ = traffic._setup(tr, Path(tmp))
        with Simulation(run) as sim:
            while len(got) < 3 and sim.time_s < 60.0:
                sim.step()
                for v in set(egos) & set(sim.api.vehicle.getIDList()) - set(got):
                    got[v] = traffic.manoeuvre(sim.api, v)
    assert got == {"ego_W_straight": "straight", "ego_W_left": "left", "ego_W_right": "right"}


def test_a_failed_simulation_is_reported_and_writes_no_rows(tmp_path: Path) -> None:
    bad = TrafficRun("nowhere", 1, "iwb", "striping", 2)
    row = _run_one((bad, tmp_path))
    assert row == {
        "status": "error",
        "error": "ValueError: unknown traffic network 'nowhere': one of intersection, "
        "braunschweig, grid",
    }
    row = _run_one((TrafficRun("intersection", 1, "iwb", "sfm", 2), tmp_path))
    assert row["error"].startswith("ValueError: unknown pedestrian model 'sfm'")
    row = _run_one((TrafficRun("intersection", 1, "iwb", "striping", 2, driver="sleepy"), tmp_path))
    assert row["error"].startswith("ValueError: unknown driver 'sleepy'")
    assert list(tmp_path.iterdir()) == []


def test_suite_sizes() -> None:
    quick, full = suite(QUICK), suite(FULL)
    assert {t.controller for t in quick} == set(traffic.CONTROLLERS)
    assert {(t.driver, t.knowledge) for t in quick} == {
        ("attentive", "truth"),
        ("attentive", "onboard"),
        ("pedestrian_blind", "truth"),
    }
    m = len(traffic.matrix())
    # the full suite: the matrix once per network, 3 more intersection and grid seeds of the
    # targets' pair (the default controller and its twin) only
    for net in ("intersection", "grid"):
        runs = [t for t in full if t.network == net]
        assert len(runs) == m + 3 * len(traffic.TARGET_PAIR)
        extra = {(t.driver, t.knowledge, t.controller) for t in runs if t.seed > 1}
        assert extra == set(traffic.TARGET_PAIR)
        assert {t.seed for t in runs} == {1, 2, 3, 4}
    assert sum(t.network == "braunschweig" for t in full) == m
    assert {(t.network, t.ped_model) for t in full} == {
        ("intersection", "striping"),
        ("braunschweig", "striping"),
        ("grid", "striping"),
    }
    assert len({label(t) for t in full}) == len(full)
    assert "--hour-seeds 3" in FULL.label()
    assert {t.network for t in suite(SuiteSize(bs_egos=0, grid_egos=0))} == {"intersection"}
    cfg = SuiteSize(sumocfg="/x/my.sumocfg", cfg_egos=3)
    assert {(t.network, t.sumocfg, t.egos) for t in suite(cfg)} == {("my", "/x/my.sumocfg", 3)}


TINY = SuiteSize(seeds=1, int_egos=1, bs_egos=0, jps_egos=0, int_end_s=25.0, grid_egos=0)
"""Two simulations of 25 s (monkeypatched matrix), one ego each."""
OUTPUTS = ("egos.csv", "activations.csv", "contacts.csv", "summary.csv", "SUMMARY.md")
TWO = [("attentive", "truth", "none"), ("attentive", "truth", "iwb")]


def test_suite_reruns_exactly_the_simulations_whose_inputs_changed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    nets.build_all(["intersection"])
    monkeypatch.setattr(traffic, "matrix", lambda: TWO)
    _, rep = traffic.run_traffic_report(tmp_path, size=TINY, workers=2)
    assert (rep.total, rep.reused, rep.ran, rep.failed) == (2, 0, 2, [])
    first = {f: (tmp_path / f).read_bytes() for f in OUTPUTS}
    assert pd.read_csv(tmp_path / "egos.csv").controller.tolist() == ["iwb", "none"]
    for table in (
        traffic_report.SUITE_EGOS_TABLE,
        traffic_report.SUITE_ACTIVATIONS_TABLE,
        traffic_report.SUMMARY_TABLE,
    ):
        table.read(tmp_path / table.name)
    capsys.readouterr()
    _, rep = traffic.run_traffic_report(tmp_path, size=TINY, workers=2)
    assert (rep.reused, rep.ran) == (2, 0)
    assert capsys.readouterr().out.splitlines() == [
        "traffic: reused 2 of 2 simulations (inputs unchanged), running 0"
    ]
    assert {f: (tmp_path / f).read_bytes() for f in OUTPUTS} == first
    # the ego profile edited (gamma_s 1.1 -> 3.0): every simulation again
    edit_profile(tmp_path, monkeypatch, traffic.PROFILE)  # every equipped car's
    _, rep = traffic.run_traffic_report(tmp_path, size=TINY, workers=2)
    assert (rep.reused, rep.ran, rep.others) == (0, 2, 2)


def test_any_sumocfg_runs_through_the_command_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--sumocfg FILE --egos N`` on the generated grid (built by SUMO's own tools): the first
    passenger cars from its first walker's departure are the egos; a missing file is one
    line and exit 1."""
    generated.build_all()
    monkeypatch.setattr(traffic, "matrix", lambda: TWO)
    monkeypatch.setattr(traffic, "CFG_SLACK_S", 30.0)
    cfg = generated.sumocfg_path("grid")
    out = tmp_path / "grid"
    assert traffic.main(["--sumocfg", str(cfg), "--egos", "1", "--out", str(out)]) == 0
    egos = pd.read_csv(out / "egos.csv")
    assert list(egos.network) == ["grid", "grid"] and list(egos.ego) == ["car0", "car0"]
    assert "--sumocfg" in (out / "SUMMARY.md").read_text()
    assert traffic.main(["--sumocfg", str(tmp_path / "none.sumocfg"), "--egos", "1"]) == 1
    assert "no SUMO configuration" in capsys.readouterr().err


def _finished(out: Path) -> list[Path]:
    """The finished unit folders under ``out/runs`` (not the hidden ones being written)."""
    return [p.parent for p in out.glob("runs/[!.]*/key.json")]


@pytest.mark.parametrize(
    "argv",
    [
        [
            "iwb.experiments.traffic",
            "--seeds",
            "1",
            "--int-egos",
            "1",
            "--bs-egos",
            "0",
            "--grid-egos",
            "0",
        ],
        ["iwb.experiments.fleet", "--int-seeds", "2", "--int-end", "8", "--bs-seeds", "0"],
    ],
    ids=["traffic", "fleet"],
)
def test_ctrl_c_stops_a_study_at_once_in_one_line(tmp_path: Path, argv: list[str]) -> None:
    """Ctrl-C (SIGINT to the whole foreground group, twice) once a simulation has finished,
    with SIGINT ignored by the parent (inherited): exit 130, one line, the finished
    simulations kept, the queued ones not waited for."""
    nets.build_all(["intersection"])
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", *argv, "--workers", "1", "--out", str(out)],
        start_new_session=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN),
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not _finished(out):
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    os.killpg(proc.pid, signal.SIGINT)
    time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        _, err = proc.communicate()
        raise AssertionError(f"still running 30 s after Ctrl-C: {err[-2000:]}") from None
    lines = [ln for ln in err.splitlines() if ln.startswith(argv[0].split(".")[-1] + ":")]
    assert proc.returncode == 130, err[-2000:]
    assert "Traceback" not in err
    assert len(lines) == 1 and lines[0].endswith(
        f"finished, kept in {out / 'runs'}; run the same command again to resume"
    ), err[-2000:]
    assert " interrupted: " in lines[0]
    kept = _finished(out)
    assert 1 <= len(kept) < (5 if argv[0].endswith("traffic") else 10)
    assert not list(out.glob("runs/.tmp-*"))


def _ego_row(controller: str, ego: str, end: str, contacts: int) -> dict[str, Any]:
    row: dict[str, Any] = {c: 0 for c in traffic.TABLES["egos"].columns}
    row.update(
        network="intersection", ped_model="striping", driver="attentive", knowledge="truth",
        seed=1, controller=controller, ego=ego, drive_s=60.0, end_reason=end,
        contacts_moving=contacts, triggers="", impact_speeds_kmh="", contact_peds="",
        near_peds="",
    )  # fmt: skip
    return row


def test_stuck_egos_count_against_twins_that_left_touching_nobody() -> None:
    """A stuck ego whose twin left cleanly counts; one whose twin left only by running into
    walkers, or was stuck too, does not (``stuck_clean_twin``, ``stuck_twin_touched``)."""
    left, end = "ego left the simulation", "end time"
    ctrl = traffic_report.DEFAULT_CONTROLLER  # the targets' controller
    rows = [
        _ego_row("none", "a", left, 0), _ego_row(ctrl, "a", end, 0),  # clean twin left
        _ego_row("none", "b", left, 3), _ego_row(ctrl, "b", end, 0),  # twin touched walkers
        _ego_row("none", "c", end, 0), _ego_row(ctrl, "c", end, 0),  # twin stuck too
        _ego_row("none", "d", left, 0), _ego_row(ctrl, "d", left, 0),  # both left
    ]  # fmt: skip
    egos = traffic_report._with_twin(pd.DataFrame(rows))
    assert list(egos[egos.controller == ctrl].twin_contacts) == [0, 3, 0, 0]
    empty = _frames([{name: [] for name in traffic.TABLES}])
    acts = empty["activations"].assign(comparable=[], twin_gone=[], twin_min_m=[], approach=[])
    summary = summarise(egos, acts, empty["contacts"])
    row = summary[summary.controller == ctrl].iloc[0]
    assert (row.not_left, row.twin_not_left) == (3, 1)
    assert (row.stuck_clean_twin, row.stuck_twin_touched) == (1, 1)
    target = traffic_report._target_rows(summary.assign(where="intersection / striping"))
    stuck = next(r for r in target if r[0].startswith("stuck egos whose twin left"))
    assert stuck[3] == "missed by 1"


def test_the_lane_fallback_removes_a_phantom_stop_on_braunschweig() -> None:
    """SUMO's Braunschweig scenario: at 15:03:20 a car crossing the lane kink of junction J12
    at 35 km/h reads ay -12 m/s^2; its arc runs onto the sidewalk, where a walker walks along
    the road 3.5 m beside the lane, and IWB braked to a standstill for it. With the lane
    fallback (the suite's) it predicts along the lanes and drives on (docs/sumo.md 1.5)."""
    from iwb.sumo import pipeline

    tr = TrafficRun("braunschweig", 1, "iwb", "striping", 24, t_end_s=54203.0)
    on = run_simulation(tr)
    assert on["activations"] == []
    original = pipeline.Decide._implausible
    try:  # the same simulation with the fallback never on
        pipeline.Decide._implausible = lambda self, t_s, ego: False  # type: ignore[method-assign]
        off = run_simulation(tr)
    finally:
        pipeline.Decide._implausible = original  # type: ignore[method-assign]
    assert [(a["t_onset_s"], a["manoeuvre"]) for a in off["activations"]] == [(54200.8, "straight")]
    assert off["activations"][0]["speed_kmh"] > 30.0


def test_an_activation_whose_twin_left_before_the_car_stopped_is_not_compared() -> None:
    """The twin is a yardstick only while it drives: an ego whose route ends just before the
    crossing it braked for is removed by SUMO there, its twin too, so the twin never came near
    the walker (``twin_gone``, not comparable); a twin that came within WARRANTED_M before it
    left, or drove on past the car's stop, is compared."""
    left = "ego left the simulation"
    ctrl = traffic_report.DEFAULT_CONTROLLER
    key = dict(network="grid", ped_model="striping", driver="attentive", seed=1)
    cases = {  # ego: (twin's last sample [s], twin's near_peds, car's stop [s])
        "a": (20.3, "", math.inf),  # twin gone 0.3 s after the onset, never near: not compared
        "b": (20.3, "p:0.200", math.inf),  # twin came within 0.2 m first: compared
        "c": (30.0, "", 22.0),  # twin drove on past the stop, never near: compared, >2m
        "d": (21.4, "", 22.0),  # twin's last sample 0.6 s before the stop: not compared
        "e": (21.7, "", 22.0),  # within a sample period (0.5 s) of it: may still drive
    }
    egos, acts, track = [], [], []
    for ego, (t_last, near, t_stop) in cases.items():
        egos += [{**_ego_row("none", ego, left, 0), **key, "near_peds": near},
                 {**_ego_row(ctrl, ego, left, 0), **key}]  # fmt: skip
        acts.append(
            {**key, "knowledge": "truth", "controller": ctrl, "ego": ego, "index": 0,
             "t_onset_s": 20.0, "trigger": "p", "speed_kmh": 36.0, "manoeuvre": "straight",
             "x_m": 200.0, "y_m": 0.0, "t_stop_s": t_stop, "t_restart_s": math.nan,
             "held_clear_s": math.nan}
        )  # fmt: skip
        for t in (10.0, 20.0, t_last):  # the twin drives where the ego drove, at 10 m/s
            track.append(
                {**key, "knowledge": "truth", "controller": "none", "ego": ego, "t_s": t,
                 "x_m": 200.0 + 10.0 * (t - 20.0), "y_m": 0.0, "v_mps": 10.0}
            )  # fmt: skip
    cols = {n: list(traffic.TABLES[n].columns) for n in ("egos", "activations", "track")}
    got = compare(
        pd.DataFrame(acts, columns=cols["activations"]),
        pd.DataFrame(track, columns=cols["track"]),
        pd.DataFrame(egos, columns=cols["egos"]),
    ).set_index("ego")
    assert list(got.twin_gone) == [True, False, False, True, False]
    assert list(got.comparable) == [False, True, True, False, True]
    assert list(got.approach) == ["", "0-0.5m", ">2m", "", ">2m"]
    assert math.isnan(got.twin_min_m["a"]) and got.twin_min_m["c"] == math.inf
    empty = _frames([{name: [] for name in traffic.TABLES}])
    summary = summarise(traffic_report._with_twin(pd.DataFrame(egos)), got.reset_index(),
                        empty["contacts"])  # fmt: skip
    row = summary[summary.controller == ctrl].iloc[0]
    assert (row.activations, row.comparable, row.twin_gone, row.unwarranted) == (5, 3, 2, 2)
