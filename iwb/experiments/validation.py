"""Validation experiments of thesis chapter 4 in SUMO.

``run_validation`` runs the three scenario files through the batch runner, writes the tables
``results/scenario1_min_distance.csv``, ``results/sudden_changes.csv`` (+ a per-case
comparison), ``results/scenario2_min_distance.csv``, their plots, manifests and
``results/SUMMARY.md``. Plots and summaries read only the CSVs.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from iwb.batch import RUN_TABLE, BatchReport, model_version, run_batch, specs_for, sumo_version
from iwb.experiments import THESIS_BRAKING_M, calibration
from iwb.experiments import markdown as md
from iwb.paths import project_dir
from iwb.scenario import SCENARIOS_DIR, load_scenario
from iwb.study import Study
from iwb.tables import Table, schema

RESULTS_DIR = project_dir("results")


@dataclass(frozen=True)
class Experiment:
    scenario: str
    table: str


EXPERIMENTS = (
    Experiment("scenario1", "scenario1_min_distance.csv"),
    Experiment("sudden_changes", "sudden_changes.csv"),
    Experiment("scenario2", "scenario2_min_distance.csv"),
)


def write_manifest(table: Path, scenario_path: Path, report: BatchReport) -> Path:
    """``<table>.manifest.json``: what the table's rows are: the scenario file's hash, the
    model's source hash and SUMO's version they were run with, the hash of the rows' run keys
    (:mod:`iwb.batch`), and the row counts. Content-based, so a re-run that changes nothing
    writes the same bytes."""
    sc = load_scenario(scenario_path)
    df = RUN_TABLE.read(table)
    manifest = {
        "table": table.name,
        "scenario": sc.name,
        "scenario_file": scenario_path.name,
        "scenario_sha256": hashlib.sha256(scenario_path.read_bytes()).hexdigest(),
        "profile": sc.profile,
        "seed": sc.seed,
        "model_sha256": model_version(),
        "sumo_version": sumo_version(),
        "runs": report.total,
        "rows": len(df),
        "rows_sha256": report.rows_sha256,
        "failed": int(df["status"].ne("ok").sum()),
    }
    path = table.with_name(table.stem + ".manifest.json")
    path.write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return path


def run_validation(
    out_dir: Path = RESULTS_DIR,
    *,
    workers: int = 2,
    scheduler: str | None = None,
    only: tuple[str, ...] = (),
    progress: bool = True,
    scenarios_dir: Path = SCENARIOS_DIR,
) -> dict[str, BatchReport]:
    """Run the validation scenarios (all, or those named in ``only``; files NAME.toml in
    ``scenarios_dir``) and write their tables, plots and the summary."""
    out_dir.mkdir(parents=True, exist_ok=True)
    reports: dict[str, BatchReport] = {}
    for exp in EXPERIMENTS:
        if only and exp.scenario not in only:
            continue
        path = scenarios_dir / f"{exp.scenario}.toml"
        specs = specs_for(load_scenario(path))
        table = out_dir / exp.table
        reports[exp.scenario] = run_batch(
            specs, table, workers=workers, scheduler=scheduler, progress=progress
        )
        write_manifest(table, path, reports[exp.scenario])
    if (out_dir / "sudden_changes.csv").exists():
        sudden_comparison(out_dir / "sudden_changes.csv").to_csv(
            out_dir / "sudden_changes_comparison.csv", index=False, lineterminator="\n"
        )
    from iwb.experiments import plots

    plots.validation_plots(out_dir)
    (out_dir / "SUMMARY.md").write_text(summary_markdown(out_dir))
    return reports


# ----------------------------------------------------------------------------- analysis


COMPARISON_TABLE = Table(
    "sudden_changes_comparison.csv",
    schema(
        "car_speed_kmh:float ped_speed_mps:float change_ttc_s:float change_speed_mps:float "
        "change_angle_deg:float collision_iwb:int collision_none:int collision_oracle:int "
        "impact_speed_kmh_iwb:float impact_speed_kmh_none:float impact_speed_kmh_oracle:float "
        "unavoidable:int mitigation_kmh:float"
    ),
)
"""Sudden changes: IWB, the unassisted car and the oracle per case."""


def sudden_comparison(table: Path) -> pd.DataFrame:
    """One row per sudden-change case: collision and impact speed without a system, with IWB
    and with the oracle; ``unavoidable`` = the oracle (full braking at the instant of the
    change) still collides; ``mitigation_kmh`` = impact speed none - IWB."""
    df = RUN_TABLE.read(table)
    df = df[df["status"] == "ok"]
    keys = [
        "car_speed_kmh",
        "ped_speed_mps",
        "change_ttc_s",
        "change_speed_mps",
        "change_angle_deg",
    ]
    wide = df.pivot_table(
        index=keys, columns="controller", values=["collision", "impact_speed_kmh"]
    )
    wide.columns = [f"{a}_{b}" for a, b in wide.columns]
    wide = wide.reset_index()
    for c in ("collision_none", "collision_iwb", "collision_oracle"):
        wide[c] = wide[c].astype(int)
    wide["unavoidable"] = wide["collision_oracle"]
    wide["mitigation_kmh"] = (wide["impact_speed_kmh_none"] - wide["impact_speed_kmh_iwb"]).round(3)
    return wide


def _collisions(df: pd.DataFrame, controller: str) -> tuple[int, int]:
    sub = df[(df["controller"] == controller) & (df["status"] == "ok")]
    return int(sub["collision"].sum()), len(sub)


def _two_decimals(x: float) -> str:
    return "" if not math.isfinite(x) else f"{x:.2f}"


def summary_markdown(out_dir: Path) -> str:
    """Markdown summary of the validation tables (also rendered into results/README.md)."""
    lines = ["# Validation in SUMO (thesis chapter 4)", ""]
    s1 = out_dir / "scenario1_min_distance.csv"
    if s1.exists():
        df = RUN_TABLE.read(s1)
        c_iwb, n_iwb = _collisions(df, "iwb")
        c_none, n_none = _collisions(df, "none")
        failed = int(df["status"].ne("ok").sum())
        lines += [
            "## Scenario 1: straight road, perpendicular crossing",
            "",
            f"{len(df)} runs ({failed} failed): collisions (contact while the car moves) with "
            f"IWB **{c_iwb}/{n_iwb}**, without **{c_none}/{n_none}**.",
            "",
            "| car km/h | min | median | max min-distance [m] (IWB) | thesis bound (10 % of "
            "Table 3.1 d_b) |",
            "|---|---|---|---|---|",
        ]
        iwb = df[(df["controller"] == "iwb") & (df["status"] == "ok")]
        for v, g in iwb.groupby("car_speed_kmh"):
            d = g["min_distance_m"]
            bound = THESIS_BRAKING_M.get(round(float(v)), math.nan) * 0.1
            row = f"| {v:g} | {d.min():.3f} | {d.median():.3f} | {d.max():.3f} |"
            lines.append(f"{row} {_two_decimals(bound)} |")
        lines.append("")
    sc = out_dir / "sudden_changes_comparison.csv"
    if sc.exists():
        cmp_ = COMPARISON_TABLE.read(sc)
        n = len(cmp_)
        none_c = int(cmp_["collision_none"].sum())
        iwb_c = int(cmp_["collision_iwb"].sum())
        unav = int(cmp_["unavoidable"].sum())
        iwb_unav = int((cmp_["collision_iwb"] & cmp_["unavoidable"]).sum())
        coll = cmp_[cmp_["collision_iwb"] == 1]
        mit = coll["mitigation_kmh"]
        lines += [
            "## Sudden changes of pedestrian speed and direction",
            "",
            f"{n} cases. Collisions without a system: **{none_c}**; with IWB: **{iwb_c}**, of "
            f"which {iwb_unav} physically unavoidable (full braking at the instant of the "
            f"change still collides; {unav} cases are unavoidable in all).",
        ]
        if len(coll):
            lines.append(
                f"Where IWB still collided, the impact speed dropped by {mit.min():.1f} to "
                f"{mit.max():.1f} km/h (median {mit.median():.1f}) against no system."
            )
        lines.append("")
    s2 = out_dir / "scenario2_min_distance.csv"
    if s2.exists():
        df = RUN_TABLE.read(s2)
        c_iwb, n_iwb = _collisions(df, "iwb")
        c_none, n_none = _collisions(df, "none")
        lines += [
            "## Scenario 2: curved road, pedestrian 1 m/s",
            "",
            f"{len(df)} runs: collisions with IWB **{c_iwb}/{n_iwb}**, without "
            f"**{c_none}/{n_none}**.",
            "",
            "| radius m | car speeds km/h | min | median | max min-distance [m] (IWB) |",
            "|---|---|---|---|---|",
        ]
        iwb = df[(df["controller"] == "iwb") & (df["status"] == "ok")]
        for r, g in iwb.groupby("radius_m"):
            d = g["min_distance_m"]
            speeds = ", ".join(f"{v:g}" for v in sorted(g["car_speed_kmh"].unique()))
            lines.append(f"| {r:g} | {speeds} | {d.min():.3f} | {d.median():.3f} | {d.max():.3f} |")
        lines.append("")
    lines += [
        "Thesis (CarMaker): scenario 1 always positive, < 0.64 m at 40 km/h and < 1.41 m at "
        "60 km/h; scenario 2 all positive after the 0.2 m cornering margin, larger than on the "
        "straight road, independent of the radius.",
        "",
    ]
    return "\n".join(lines)


def readme_block(results_dir: Path) -> str:
    """Validation table (scenario 1, sudden changes, scenario 2) and the scenario-1 notes."""
    b = "validation"
    s1 = md.read_results(results_dir, "scenario1_min_distance.csv", b, RUN_TABLE)
    sc = md.read_results(results_dir, "sudden_changes.csv", b, RUN_TABLE)
    cmp_ = md.read_results(results_dir, "sudden_changes_comparison.csv", b, COMPARISON_TABLE)
    s2 = md.read_results(results_dir, "scenario2_min_distance.csv", b, RUN_TABLE)
    straight = md.read_results(
        results_dir, "calibration/braking_straight.csv", b, calibration.STRAIGHT_TABLE
    )
    prof = md.read_toml(results_dir, "calibration/sumo_ego.toml", b)
    man = md.read_json(results_dir, "scenario1_min_distance.manifest.json", b)
    cases = sum(len(d[d.controller == "iwb"]) for d in (s1, sc, s2))
    head = [
        "experiment",
        "runs",
        "collisions without IWB",
        "collisions with IWB",
        "IWB minimum distance while braking",
    ]
    intro = (
        f"Validation, SUMO ego profile `{man['profile']}` (from `make calibrate`), IWB against "
        f"the distracted driver (`none`) on the same {cases} cases:"
    )
    rows = _validation_rows(s1, sc, cmp_, s2)
    return md.paragraphs(intro, md.md_table(head, rows), _validation_notes(s1, s2, straight, prof))


def _sudden_cell(sc: pd.DataFrame, cmp_: pd.DataFrame) -> str:
    """IWB's collisions in the sudden-change cases, with how many were unavoidable."""
    n_iwb, n_sc = md.collisions_of(sc, "iwb")
    hit = cmp_[cmp_.collision_iwb == 1]
    unavoidable = int(hit.unavoidable.sum())
    if n_iwb == 0:
        return f"**0/{n_sc}**"
    which = "both" if n_iwb == unavoidable == 2 else f"{unavoidable} of them"
    if n_iwb == unavoidable and n_iwb > 2:
        which = "all"
    imp = sorted({f"{v:.0f}" for v in hit.impact_speed_kmh_iwb})
    none = sorted({f"{v:.0f}" for v in hit.impact_speed_kmh_none})
    return (
        f"**{n_iwb}/{n_sc}**, {which} physically unavoidable "
        f"(impact {'/'.join(imp)} instead of {'/'.join(none)} km/h)"
    )


def _counts(df: pd.DataFrame) -> list[str]:
    """Runs, collisions without IWB and (bold) with IWB of a validation grid."""
    return [
        str(len(df)),
        "{}/{}".format(*md.collisions_of(df, "none")),
        "**{}/{}**".format(*md.collisions_of(df, "iwb")),
    ]


def _validation_rows(
    s1: pd.DataFrame, sc: pd.DataFrame, cmp_: pd.DataFrame, s2: pd.DataFrame
) -> list[list[str]]:
    i1 = s1[s1.controller == "iwb"]
    lo1, hi1 = i1.loc[i1.min_distance_m.idxmin()], i1.loc[i1.min_distance_m.idxmax()]
    i2 = s2[s2.controller == "iwb"]
    lo2, hi2 = i2.loc[i2.min_distance_m.idxmin()], i2.loc[i2.min_distance_m.idxmax()]
    return [
        [
            f"scenario 1, straight road (car {md.span(i1.car_speed_kmh)} km/h x pedestrian "
            f"{md.span(i1.ped_speed_mps)} m/s x near/far side)",
            *_counts(s1),
            f"{lo1.min_distance_m:.2f} m ({md.num(lo1.car_speed_kmh)} km/h) ... "
            f"{hi1.min_distance_m:.2f} m ({md.num(hi1.car_speed_kmh)} km/h)",
        ],
        [
            f"sudden changes (speed {'/'.join(md.num(v) for v in md.uniq(cmp_.change_speed_mps))} "
            f"m/s, turn {'/'.join(md.num(v) for v in md.uniq(cmp_.change_angle_deg))} deg, "
            f"{' or '.join(f'{v:.1f}' for v in md.uniq(cmp_.change_ttc_s))} s before the conflict)",
            str(len(sc)),
            "{}/{}".format(*md.collisions_of(sc, "none")),
            _sudden_cell(sc, cmp_),
            "",
        ],
        [
            f"scenario 2, ring curves R = {md.span(i2.radius_m)} m, pedestrian "
            f"{'/'.join(md.num(v) for v in md.uniq(i2.ped_speed_mps))} m/s",
            *_counts(s2),
            f"{lo2.min_distance_m:.2f} m (R = {md.num(lo2.radius_m)}, "
            f"{md.num(lo2.car_speed_kmh)} km/h)"
            f" ... {hi2.min_distance_m:.2f} m (R = {md.num(hi2.radius_m)}, "
            f"{md.num(hi2.car_speed_kmh)} km/h)",
        ],
    ]


def _validation_notes(
    s1: pd.DataFrame, s2: pd.DataFrame, straight: pd.DataFrame, prof: dict[str, Any]
) -> str:
    """Scenario 1 per car speed against the thesis's bound (gamma_s - 1) * Table 3.1 d_b."""
    i1, i2 = s1[s1.controller == "iwb"], s2[s2.controller == "iwb"]
    gamma_s = float(prof["braking"]["gamma_s"])
    by_v = i1.groupby("car_speed_kmh").min_distance_m
    stats = pd.DataFrame({"min": by_v.min(), "median": by_v.median(), "max": by_v.max()})
    parts = [
        f"{md.num(v)}{' km/h' if k == 0 else ':'} "
        f"{r['min']:.3f} / {r['median']:.3f} / {r['max']:.3f}"
        for k, (v, r) in enumerate(stats.iterrows())
    ]
    bound = straight.set_index("speed_kmh").thesis_distance_m * (gamma_s - 1.0)
    over = i1[i1.min_distance_m > i1.car_speed_kmh.map(bound)]
    over_v = over.groupby("car_speed_kmh").ped_speed_mps.max()
    v_top = float(i1.car_speed_kmh.max())
    top = i1[i1.car_speed_kmh == v_top]
    slow, fast = (
        top[top.ped_speed_mps == top.ped_speed_mps.min()],
        top[top.ped_speed_mps == top.ped_speed_mps.max()],
    )
    d_fast, d_slow = float(fast.min_distance_m.min()), float(slow.min_distance_m.max())
    t_fast, t_slow = float(fast.t_brake_s.max()), float(slow.t_brake_s.min())
    v_slow, v_fast = md.num(slow.ped_speed_mps.iloc[0]), md.num(fast.ped_speed_mps.iloc[0])
    reserve = f"{(gamma_s - 1.0) * 100:.0f} %"
    thesis_at = [v for v in (40.0, 60.0) if v in bound.index]
    thesis_txt = " and ".join(f"< {bound[v]:.2f} m at {md.num(v)} km/h" for v in thesis_at)
    if over_v.empty:
        exceed = "ours stay within that bound at every car speed"
    else:
        exceed = (
            "ours exceed that bound for pedestrians up to "
            f"{' / '.join(md.num(x) for x in over_v)} m/s at "
            f"{' / '.join(md.num(v) for v in over_v.index)} km/h"
        )
    later = "later" if t_fast > t_slow else "no later"
    i2_pos = "all positive" if float(i2.min_distance_m.min()) > 0 else "not all positive"
    notes = (
        f"Scenario 1 per car speed (min / median / max of the minimum distance, m): "
        f"{'; '.join(parts)}. The thesis found {thesis_txt} ({reserve} of the braking distance, "
        f"from gamma_s = {md.num(gamma_s)}); {exceed}, and unlike the thesis's they depend on the "
        f"pedestrian's speed (fast pedestrians leave {d_fast:.2f} m, slow ones up to "
        f"{d_slow:.2f} m at {md.num(v_top)} km/h). The reason, from the per-step logs at "
        f"{md.num(v_top)} km/h: a {v_slow} m/s pedestrian is still in the lane when the car stops, "
        f"so the gap is the {reserve} braking reserve of gamma_s ({d_slow:.2f} m at standstill); "
        f"a {v_fast} m/s pedestrian crosses in front of the car while it is still braking, IWB "
        f"triggers {later} ({t_fast:.2f} s instead of {t_slow:.2f} s) because its Braking "
        f"prediction already misses the passing pedestrian, and the closest approach "
        f"({d_fast:.2f} m) happens then, before the car stops. Scenario 2's distances grow with "
        f"speed and, for the pedestrian from outside the curve, with the radius; {i2_pos} with "
        f"the {md.num(prof['m_curve_m'])} m cornering margin."
    )
    return notes


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline rows: collisions without and with IWB per validation grid."""
    rows = []
    val = md.section_link("Validation")
    for rel, what in (
        ("scenario1_min_distance.csv", "scenario 1, straight road"),
        ("sudden_changes.csv", "sudden changes (thesis 4.2)"),
        ("scenario2_min_distance.csv", "scenario 2, curves"),
    ):
        df = md.read_results(results_dir, rel, "headline", RUN_TABLE)
        rows.append(
            [
                f"collisions without -> with IWB, {what}",
                "{}/{}".format(*md.collisions_of(df, "none"))
                + " -> **{}/{}**".format(*md.collisions_of(df, "iwb")),
                val,
            ]
        )
    return rows


STUDY = Study(
    "validation",
    tables=(RUN_TABLE, COMPARISON_TABLE),
    blocks={"validation": readme_block},
    headline=headline_rows,
    make="experiment",
    folder=".",
)
"""The validation grids of thesis chapter 4 (scenarios 1 and 2, sudden changes)."""
