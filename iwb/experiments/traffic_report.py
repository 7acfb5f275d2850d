"""The traffic suite's analysis (:mod:`iwb.experiments.traffic`): each activation compared
with the unassisted twin, the suite's tables, the summary, ``SUMMARY.md``, the targets and the
README block. Kept out of the simulations' module, whose source keys every simulation: the
analysis can change without running the suite again (every table here is computed from the
simulations' rows in ``runs/``)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from iwb.core.params import load_profile
from iwb.core.recommended import RECOMMENDED_CONTROLLER
from iwb.core.sensing import load_sensing
from iwb.core.units import kmh_to_mps
from iwb.experiments import markdown as md
from iwb.experiments.traffic import (
    ACTIVATIONS_SPEC,
    ACTIVATIONS_TABLE,
    CLEAR_AHEAD_M,
    CLEAR_FUTURE_S,
    CLEAR_SIDE_M,
    CONTACTS_TABLE,
    EGOS_SPEC,
    EGOS_TABLE,
    LOOP_MAX,
    LOOP_WINDOW_S,
    ONBOARD_SENSING,
    PROFILE,
    TRACK_EVERY_S,
    TRACK_TABLE,
    SuiteSize,
)
from iwb.study import Study, to_csv_atomic, write_atomic
from iwb.tables import Table, schema

WARRANTED_M = 0.5
"""An activation is warranted when the unassisted twin comes this close [m] to its trigger."""
APPROACH_BINS = ("contact", "0-0.5m", "0.5-2m", ">2m")
"""The twin's closest approach to an activation's trigger (beyond the pedestrian's disc)."""
MATCH_M, MATCH_MPS = 1.0, 1.0
"""An activation is compared with the twin only while the ego's path still matches the
twin's: at the activation the twin's same ego is within MATCH_M [m] of the ego's front
bumper and MATCH_MPS [m/s] of its speed (the same place at the same time: nothing has made
them diverge yet, e.g. an earlier stop or another ego's), and only if the twin still drove
when the car came to a stop from it, or came within WARRANTED_M of the trigger before its
drive ended: a twin that left the network first (an ego whose route ends just before the
crossing its activation was for, where SUMO removes it) cannot tell whether braking was
needed (``twin_gone``)."""

SUITE_EGOS_TABLE = Table(
    "egos.csv",
    schema(EGOS_SPEC + " time_lost_s:float twin_not_left:bool twin_contacts:int"),
    missing="empty",
)
SUITE_ACTIVATIONS_TABLE = Table(
    "activations.csv",
    schema(ACTIVATIONS_SPEC + " comparable:bool twin_gone:bool twin_min_m:float approach:text"),
    missing="empty",
)
SUMMARY_TABLE = Table(
    "summary.csv",
    schema(
        "network:str ped_model:str driver:str knowledge:str controller:str egos:int "
        "not_left:int twin_not_left:int stuck_clean_twin:int stuck_twin_touched:int "
        "hours:float activations:int first:int re:int "
        "comparable:int twin_gone:int warranted:int unwarranted:int unwarranted_per_h:float "
        "approach_contact:int approach_0_0.5m:int approach_0.5_2m:int approach_over_2m:int "
        "unwarranted_straight:int unwarranted_left:int unwarranted_right:int "
        "unwarranted_moving_off:int unwarranted_first:int unwarranted_re:int "
        "loop_egos:int loop_max:int held_clear_max_s:float contacts_moving:int "
        "frontal_contacts:int avoidable:int avoidable_before_change:int unavoidable_front:int "
        "unavoidable_side:int max_impact_kmh:float vehicle_collisions:int clamped_steps:int "
        "time_lost_s_per_h:float"
    ),
)
"""Per network, walkers, driver, knowledge and controller."""


def write_tables(
    out_dir: Path, frames: dict[str, pd.DataFrame], size: SuiteSize, failed: Sequence[str]
) -> pd.DataFrame:
    """``egos.csv``, ``activations.csv``, ``contacts.csv``, ``summary.csv``, ``SUMMARY.md``
    and the plot from the simulations' rows."""
    order = ["network", "ped_model", "driver", "knowledge", "seed", "controller", "ego"]
    egos = _with_twin(frames["egos"].sort_values(order, kind="stable"))
    acts = compare(frames["activations"], frames["track"], frames["egos"])
    acts = acts.sort_values([*order, "index"], kind="stable")
    contacts = frames["contacts"].sort_values([*order, "t_s"], kind="stable")
    to_csv_atomic(egos, out_dir / "egos.csv")
    to_csv_atomic(acts, out_dir / "activations.csv")
    to_csv_atomic(contacts, out_dir / "contacts.csv")
    summary = summarise(egos, acts, contacts)
    to_csv_atomic(summary, out_dir / "summary.csv")
    write_atomic(out_dir / "SUMMARY.md", summary_markdown(summary, contacts, size, failed))
    from iwb.experiments import plots

    plots.traffic_plot(out_dir / "summary.csv", out_dir / "traffic.png")
    return summary


TWIN_KEY = ["network", "ped_model", "driver", "seed", "ego"]
"""An ego's unassisted twin: the same ego of the same simulation with controller ``none``
(knowledge plays no part for it)."""


def _twins(frame: pd.DataFrame) -> pd.DataFrame:
    """The twins' rows (controller ``none``, the truth), indexed by :data:`TWIN_KEY`."""
    t = frame[(frame.controller == "none") & (frame.knowledge == "truth")]
    return t.set_index(TWIN_KEY)


def _with_twin(egos: pd.DataFrame) -> pd.DataFrame:
    """Each ego's time lost against its twin (both left the network), whether the twin was
    stuck too and the twin's contacts while moving (-1: no twin)."""
    twin = _twins(egos)
    lost, twin_stuck, twin_contacts = [], [], []
    for _, r in egos.iterrows():
        k = tuple(r[c] for c in TWIN_KEY)
        t = twin.loc[k] if k in twin.index else None
        left = "ego left the simulation"
        ok = t is not None and r["end_reason"] == t["end_reason"] == left
        lost.append(
            round(float(r["drive_s"] - t["drive_s"]), 2) if t is not None and ok else math.nan
        )
        twin_stuck.append(bool(t is not None and t["end_reason"] == "end time"))
        twin_contacts.append(int(t["contacts_moving"]) if t is not None else -1)
    return egos.assign(time_lost_s=lost, twin_not_left=twin_stuck, twin_contacts=twin_contacts)


def _twin_min(near_peds: str) -> dict[str, float]:
    """``pid:distance`` pairs of an egos row (distances up to 2 m)."""
    out = {}
    for item in str(near_peds).split():
        pid, _, d = item.rpartition(":")
        out[pid] = float(d)
    return out


def approach_bin(d_m: float) -> str:
    """The :data:`APPROACH_BINS` bin of a closest approach [m] beyond the disc."""
    if d_m <= 0.0:
        return "contact"
    if d_m <= WARRANTED_M:
        return "0-0.5m"
    return "0.5-2m" if d_m <= 2.0 else ">2m"


def compare(acts: pd.DataFrame, track: pd.DataFrame, egos: pd.DataFrame) -> pd.DataFrame:
    """Each activation compared with the twin (:data:`MATCH_M`): ``comparable``, the twin's
    closest approach to the trigger over its drive (``twin_min_m``, inf beyond 2 m) and its
    :func:`approach_bin` (empty when not comparable)."""
    twin_egos = _twins(egos)
    tracks = (
        {k: g.sort_values("t_s") for k, g in track.groupby(TWIN_KEY, sort=False)}
        if len(track)
        else {}
    )
    comparable, gone, dmin, bins = [], [], [], []
    for _, r in acts.iterrows():
        k = tuple(r[c] for c in TWIN_KEY)
        g = tracks.get(k)
        ok = False
        if (
            g is not None
            and k in twin_egos.index
            and g.t_s.iloc[0] <= r.t_onset_s <= g.t_s.iloc[-1]
        ):
            x = float(np.interp(r.t_onset_s, g.t_s, g.x_m))
            y = float(np.interp(r.t_onset_s, g.t_s, g.y_m))
            v = float(np.interp(r.t_onset_s, g.t_s, g.v_mps))
            near = math.hypot(x - r.x_m, y - r.y_m) <= MATCH_M
            ok = near and abs(v - kmh_to_mps(float(r.speed_kmh))) <= MATCH_MPS
        d = (
            _twin_min(twin_egos.loc[k, "near_peds"]).get(str(r.trigger), math.inf)
            if ok
            else math.nan
        )
        t_stop = math.inf if math.isnan(r.t_stop_s) else float(r.t_stop_s)
        left_first = ok and g is not None and float(g.t_s.iloc[-1]) + TRACK_EVERY_S < t_stop
        twin_gone = bool(left_first and d > WARRANTED_M)
        ok = ok and not twin_gone
        comparable.append(ok)
        gone.append(twin_gone)
        dmin.append(d if ok else math.nan)
        bins.append(approach_bin(d) if ok else "")
    return acts.assign(comparable=comparable, twin_gone=gone, twin_min_m=dmin, approach=bins)


VERDICTS = ("avoidable", "avoidable_before_change", "unavoidable_front", "unavoidable_side")


def summarise(egos: pd.DataFrame, acts: pd.DataFrame, contacts: pd.DataFrame) -> pd.DataFrame:
    """One row per (network, pedestrian model, driver, knowledge, controller)."""
    group = ["network", "ped_model", "driver", "knowledge", "controller"]
    by_acts = dict(iter(acts.groupby(group, sort=False))) if len(acts) else {}
    by_contacts = dict(iter(contacts.groupby(group, sort=False))) if len(contacts) else {}
    rows = []
    for k, g in egos.groupby(group, sort=True):
        a = by_acts.get(k, acts.iloc[0:0])
        c = by_contacts.get(k, contacts.iloc[0:0])
        hours = float(g.drive_s.sum()) / 3600.0
        comp = a[a.comparable.astype(bool)]
        unw = comp[comp.approach.isin(["0.5-2m", ">2m"])]
        stuck = g.end_reason == "end time"
        speeds = [float(x) for s in g.impact_speeds_kmh for x in str(s).split()]
        row: dict[str, Any] = dict(zip(group, k, strict=True))
        row.update(
            egos=len(g),
            not_left=int((g.end_reason == "end time").sum()),
            twin_not_left=int(g.twin_not_left.sum()),
            stuck_clean_twin=int((stuck & ~g.twin_not_left & (g.twin_contacts == 0)).sum()),
            stuck_twin_touched=int((stuck & ~g.twin_not_left & (g.twin_contacts > 0)).sum()),
            hours=round(hours, 3),
            activations=len(a),
            first=int((a["index"] == 0).sum()),
            re=int((a["index"] > 0).sum()),
            comparable=len(comp),
            twin_gone=int(a.twin_gone.astype(bool).sum()),
            warranted=int(comp.approach.isin(["contact", "0-0.5m"]).sum()),
            unwarranted=len(unw),
            unwarranted_per_h=round(len(unw) / hours, 1) if hours else math.nan,
            **{
                f"approach_{b.replace('-', '_').replace('>', 'over_')}": int(
                    (comp.approach == b).sum()
                )
                for b in APPROACH_BINS
            },
            **{
                f"unwarranted_{m}": int((unw.manoeuvre == m).sum())
                for m in ("straight", "left", "right", "moving_off")
            },
            unwarranted_first=int((unw["index"] == 0).sum()),
            unwarranted_re=int((unw["index"] > 0).sum()),
            loop_egos=int((g.loop_max > LOOP_MAX).sum()),
            loop_max=int(g.loop_max.max()) if len(g) else 0,
            held_clear_max_s=round(float(g.held_clear_max_s.max()), 2) if len(g) else 0.0,
            contacts_moving=int(g.contacts_moving.sum()),
            frontal_contacts=int(g.frontal_contacts.sum()),
            **{v: int((c.verdict == v).sum()) for v in VERDICTS},
            max_impact_kmh=round(max(speeds), 1) if speeds else 0.0,
            vehicle_collisions=int(g.vehicle_collisions.sum()),
            clamped_steps=int(g.clamped_steps.sum()),
            time_lost_s_per_h=round(float(np.nansum(g.time_lost_s)) / hours, 1)
            if hours
            else math.nan,
        )
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUMMARY_TABLE.columns))


SUMMARY_COLS = (
    "network", "ped_model", "driver", "knowledge", "controller", "egos", "not_left",
    "twin_not_left", "hours", "activations", "comparable", "unwarranted", "unwarranted_per_h",
    "approach_over_2m", "loop_egos", "held_clear_max_s", "contacts_moving", "avoidable",
    "max_impact_kmh", "vehicle_collisions", "time_lost_s_per_h",
)  # fmt: skip
"""The columns of SUMMARY.md's table (summary.csv has them all)."""


def summary_markdown(
    summary: pd.DataFrame,
    contacts: pd.DataFrame | None = None,
    size: SuiteSize | None = None,
    failed: Sequence[str] = (),
) -> str:
    cols: Sequence[str] = SUMMARY_COLS
    lines = ["# Real SUMO traffic: activations and contacts per hour of driving", ""]
    if size is not None:
        lines += [f"Suite: `python -m iwb.experiments.traffic {size.label()}`.", ""]
    lines += ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in summary.iterrows():
        lines.append("| " + " | ".join(str(r[c]) for c in cols) + " |")
    lines += ["", NOTES, ""]
    if contacts is not None and len(contacts):
        lines += ["Contacts while moving (every one, with the oracle's verdict):", ""]
        lines += [
            "| network / driver / knowledge | controller | ego | pedestrian | km/h | verdict "
            "| time line |",
            "|---|---|---|---|---|---|---|",
        ]
        for _, r in contacts.iterrows():
            lines.append(
                f"| {r.network} {r.ped_model} / {r.driver} / {r.knowledge} | {r.controller} | "
                f"{r.ego} | {r.ped} | {r.impact_kmh} | {r.verdict} | {r.timeline} |"
            )
        lines.append("")
    if failed:
        lines += ["Failed simulations (left out):", ""] + [f"- {f}" for f in failed] + [""]
    return "\n".join(lines)


NOTES = (
    f"Drivers: `attentive` (the default: SUMO's driver, which yields at crossings, blind to "
    f"pedestrians only during eyes-off-road episodes, alert after an activation until past the "
    f"junction) and `pedestrian_blind` (the stress test: always blind to pedestrians). "
    f"Knowledge: `truth` or `onboard` (the shipped radar spec, its "
    f"{load_sensing(ONBOARD_SENSING).ego.actuation_delay_s:g} s actuation delay on top of the "
    f"car's {load_profile(PROFILE).brake_model.dead_time_s:g} s brake dead time). Every "
    f"equipped car is `{PROFILE}`. "
    f"Comparable: an activation while the ego still drove where its twin "
    f"drove (within {MATCH_M:g} m and {MATCH_MPS:g} m/s at that time) and the twin still "
    f"drove when the car stopped from it or had come within {WARRANTED_M} m of the trigger "
    f"(twin_gone in summary.csv: activations whose twin had left the network by then, an "
    f"ego whose route ends just before the crossing it braked for); warranted: the twin "
    f"came within {WARRANTED_M} m of the trigger; unwarranted: comparable, the twin stayed "
    f"more than {WARRANTED_M} m away (approach_over_2m: more than 2 m). Loop egos: more than "
    f"{LOOP_MAX} activations for one pedestrian within {LOOP_WINDOW_S:g} s. Held clear: the "
    f"longest an ego was held stopped once its way was clear (no person within its half "
    f"width + {CLEAR_SIDE_M:g} m of its path over {CLEAR_AHEAD_M:g} m, now or within "
    f"{CLEAR_FUTURE_S:g} s). Not left: egos still in the network at the end (twin_not_left: "
    f"those whose twin was too; the targets count those whose twin left touching nobody while "
    f"moving: a twin that left only by running into walkers is no yardstick). Contacts while "
    f"moving: ego above standstill; avoidable: a "
    f"full-braking oracle knowing what the truth-knowing system knows (each walker's track "
    f"from its first observation) avoids it (docs/sumo.md section 3.1; with onboard "
    f"knowledge the system knew less, so some of those were not avoidable for it). "
    f"Vehicle collisions: SUMO's collisions of an ego with another vehicle. Time lost: "
    f"against the twin, egos that left in both."
)


UNWARRANTED_PER_H = 2.0
"""Target: unwarranted activations per hour of driving (the default controller and driver)."""
DEFAULT_CONTROLLER = RECOMMENDED_CONTROLLER
"""The traffic targets' controller (the plug-in's default, the recommended AEB)."""
HELD_CLEAR_S = 10.0
TIME_LOST_S_PER_H = 30.0


def _verdict(value: float, target: float) -> str:
    """``met`` or by how much a target is missed."""
    return "met" if value <= target else f"missed by {md.num(value - target)}"


def _target_rows(df: pd.DataFrame) -> list[list[str]]:
    """The real-traffic targets per network and walkers for the default controller, driver
    and the truth (``df``: the summary with ``where``)."""
    rows = []
    main = df[(df.driver == "attentive") & (df.knowledge == "truth")]
    for where, g in main.groupby("where", sort=True):
        r = g.set_index("controller")
        if DEFAULT_CONTROLLER not in r.index:
            continue
        c = r.loc[DEFAULT_CONTROLLER]
        u = float(c.unwarranted_per_h)
        checks = [
            ("unwarranted activations per hour", f"<= {md.num(UNWARRANTED_PER_H)}",
             f"{md.num(u)} ({int(c.unwarranted)} in {c.hours:.2f} h)", u, UNWARRANTED_PER_H),
            ("unwarranted with the twin > 2 m beyond the disc", "0",
             str(int(c.approach_over_2m)), int(c.approach_over_2m), 0),
            ("avoidable contacts", "0", f"{int(c.avoidable)} (contacts while moving: "
             f"{int(c.contacts_moving)}; unassisted: {int(r.contacts_moving.get('none', 0))})",
             int(c.avoidable), 0),
            ("egos in a brake loop", "0", str(int(c.loop_egos)), int(c.loop_egos), 0),
            ("longest hold once the way is clear [s]", f"<= {md.num(HELD_CLEAR_S)}",
             md.num(float(c.held_clear_max_s)), float(c.held_clear_max_s), HELD_CLEAR_S),
            ("stuck egos whose twin left touching nobody", "0",
             f"{int(c.stuck_clean_twin)} (not left: {int(c.not_left)}; of them "
             f"{int(c.stuck_twin_touched)} whose twin left touching pedestrians while moving; "
             f"twins not left: {int(c.twin_not_left)})", int(c.stuck_clean_twin), 0),
            ("time lost against the twin [s/h]", f"<= {md.num(TIME_LOST_S_PER_H)}",
             md.num(float(c.time_lost_s_per_h)), float(c.time_lost_s_per_h), TIME_LOST_S_PER_H),
            ("collisions with vehicles", "0", str(int(c.vehicle_collisions)),
             int(c.vehicle_collisions), 0),
        ]  # fmt: skip
        for name, goal, measured, value, target in checks:
            rows.append(
                [f"{name}, {DEFAULT_CONTROLLER}, {where}", goal, measured, _verdict(value, target)]
            )
    clamped = int(df.clamped_steps.sum())
    rows.append(
        [
            "steps with a pedestrian estimate above the controller's bound (all runs)",
            "0",
            str(clamped),
            _verdict(clamped, 0),
        ]
    )
    return rows


def _per_controller(df: pd.DataFrame) -> list[list[str]]:
    """One row per network / walkers, driver, knowledge and controller of the summary."""
    per = []
    for _, r in df.iterrows():
        per.append(
            [
                str(r["where"]),
                f"{r.driver} / {r.knowledge}",
                str(r.controller),
                f"{int(r.egos)} ({int(r.not_left)}; twin {int(r.twin_not_left)})",
                f"{r.hours:.2f}",
                f"{int(r.activations)} ({int(r.re)} re)",
                f"{int(r.unwarranted)} ({md.num(float(r.unwarranted_per_h))}/h; "
                f"> 2 m: {int(r.approach_over_2m)})",
                str(int(r.loop_egos)),
                md.num(float(r.held_clear_max_s)),
                f"{int(r.contacts_moving)} / {int(r.avoidable)}",
                md.num(float(r.max_impact_kmh)),
                str(int(r.vehicle_collisions)),
                md.num(float(r.time_lost_s_per_h)),
            ]
        )
    return per


def readme_block(results_dir: Path) -> str:
    """The real-traffic targets (measured, met or missed by how much) and the per-controller
    table of ``make traffic FULL=1`` (results/traffic/summary.csv)."""
    b = "traffic"
    df = md.read_results(results_dir, "traffic/summary.csv", b, SUMMARY_TABLE)
    summary = md.results_file(results_dir, "traffic/SUMMARY.md", b).read_text()
    suite_line = next((ln for ln in summary.splitlines() if ln.startswith("Suite:")), "")
    df["where"] = df.network + " / " + df.ped_model
    head = ["target", "goal", "measured", ""]
    per_head = [
        "network / walkers",
        "driver / knowledge",
        "controller",
        "egos (not left)",
        "hours",
        "activations",
        "unwarranted",
        "loop egos",
        "held clear s",
        "contacts / avoidable",
        "max impact km/h",
        "vehicle collisions",
        "time lost s/h",
    ]
    return md.paragraphs(
        f"{suite_line} Targets (driver `attentive`, knowledge `truth`):",
        md.md_table(head, _target_rows(df)),
        "Per controller (`results/traffic/summary.csv`; one row per ego in `egos.csv`, per "
        "activation in `activations.csv`, per contact with its verdict in `contacts.csv`):",
        md.md_table(per_head, _per_controller(df)),
    )


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: avoidable contacts and unwarranted activations per hour of
    the default controller and driver, per network."""
    tr = md.read_results(results_dir, "traffic/summary.csv", "headline", SUMMARY_TABLE)
    tr = tr[
        (tr.driver == "attentive")
        & (tr.knowledge == "truth")
        & (tr.controller == DEFAULT_CONTROLLER)
    ]
    tr["where"] = tr.network + " / " + tr.ped_model
    cells = [
        f"{r['where']} {int(r.avoidable)} / {md.num(float(r.unwarranted_per_h))}"
        for _, r in tr.sort_values("where").iterrows()
    ]
    return md.headline(
        f"real SUMO traffic ({DEFAULT_CONTROLLER}, attentive driver): avoidable contacts / "
        "unwarranted activations per hour",
        "; ".join(cells),
        "Real SUMO traffic",
    )


STUDY = Study(
    "traffic",
    tables=(
        EGOS_TABLE,
        ACTIVATIONS_TABLE,
        CONTACTS_TABLE,
        TRACK_TABLE,
        SUITE_EGOS_TABLE,
        SUITE_ACTIVATIONS_TABLE,
        SUMMARY_TABLE,
    ),
    blocks={"traffic": readme_block},
    headline=headline_rows,
)
"""Egos in real SUMO traffic."""
