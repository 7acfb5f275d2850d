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

import pandas as pd

from iwb.batch import BatchReport, model_version, run_batch, specs_for, sumo_version
from iwb.experiments import THESIS_BRAKING_M
from iwb.paths import project_dir
from iwb.scenario import SCENARIOS_DIR, load_scenario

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
    df = pd.read_csv(table)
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


def sudden_comparison(table: Path) -> pd.DataFrame:
    """One row per sudden-change case: collision and impact speed without a system, with IWB
    and with the oracle; ``unavoidable`` = the oracle (full braking at the instant of the
    change) still collides; ``mitigation_kmh`` = impact speed none - IWB."""
    df = pd.read_csv(table)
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
        df = pd.read_csv(s1)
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
        cmp_ = pd.read_csv(sc)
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
        df = pd.read_csv(s2)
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
