"""Euro NCAP 2026 robustness layers of the pedestrian AEB tests (part of ``make ncap``).

The protocol (Crash Avoidance - Frontal Collisions, as implemented in Euro NCAP's rating
calculator ``euroncap-rating-2026`` 5.4.9, ``crash_avoidance/robustness_layer.py``) re-tests
standard-range cells with one perturbation per matrix, drawn at random from the layers the
manufacturer claims. The layers a simulation can run, with the calculator's pass criteria:

| layer | variant | CPNA, CPFA | CPNCO |
|---|---|---|---|
| Speed | pedestrian +3 km/h | not red | not red |
| Speed | pedestrian -2 km/h | same or better than the standard cell | same |
| Initial position offset | start 25 % closer to the impact point | not red | not red |
| Trajectory/Heading | -10 deg (rotation about the impact point) | same or better | - |
| Trajectory/Heading | +20 deg | same or better | same or better |

"Same or better" compares with the cell's predicted colour (here: its simulated standard
colour) with the calculator's 2 km/h tolerance on the relative impact speed. The calculator's
text gives no sign convention for the heading; here + turns the walking direction towards the
car's direction of travel (:attr:`iwb.scenario.Case.ped_heading_deg`), and the mirrored
variants (+10, -20 deg) are run and reported as well (``mirror``), outside the points.

Unlike the calculator (3 drawn cells, 1 drawn variant), every standard cell is run with every
variant, and a layer passes only if all its cells pass in all its variants (the worst of the
random draws). Points (calculator ``TOTAL_SCORES``, ``compute_robustness_layer_score``): a
matrix's robustness points are shared equally by its 10 applicable layers; each passed layer
earns its share; nothing unless the standard points are at least 50 % of the matrix's maximum.
The other 7 layers (driver input, target type and appearance, weather, glare, clutter or
obscuration) cannot be simulated here and earn nothing, so 3/10 of the robustness points is
the most this suite can show. Tables: ``results/ncap/layers/<scenario>_<variant>.csv``;
``results/ncap/layers.csv`` (per matrix, controller, variant); robustness points join
``points.csv``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from iwb.batch import RUN_TABLE, BatchReport, run_batch, specs_for
from iwb.core.units import kmh_to_mps
from iwb.experiments import markdown as md
from iwb.experiments.ncap_protocol import COLOURS, MATRICES, PED_WALK_KMH, ROBUSTNESS_MAX, colour
from iwb.scenario import Case, Scenario, load_scenario
from iwb.study import batches_line
from iwb.tables import Table, schema

SAME_OR_BETTER_TOL_KMH = 2.0
"""The calculator's tolerance on the relative impact speed for "same or better"."""
ROBUSTNESS_POINTS = {
    s: ROBUSTNESS_MAX[MATRICES[s].protocol] for s in ("cpna", "cpfa", "cpnco_onboard")
}
"""Available robustness points of the layered day matrices (calculator ``TOTAL_SCORES``)."""
APPLICABLE_LAYERS = 10
"""Layers applicable to CPNA, CPFA and CPNCO in the calculator's template."""
MIN_STANDARD_SHARE = 0.5
"""Robustness counts only with standard points >= this share of the matrix's maximum."""


@dataclass(frozen=True, slots=True)
class Variant:
    """One perturbation of a standard cell: its layer, name, criterion (``not_red`` or
    ``same_or_better``), whether it counts for points (the mirrored headings do not), and
    what it changes: the pedestrian's speed [km/h], its heading [deg], the share of its
    distance to the impact point it starts at."""

    layer: str
    name: str
    criterion: str
    counts: bool = True
    d_speed_kmh: float = 0.0
    heading_deg: float = 0.0
    start_share: float = 1.0


SPEED_UP = Variant("speed", "ped+3kmh", "not_red", d_speed_kmh=3.0)
SPEED_DOWN = Variant("speed", "ped-2kmh", "same_or_better", d_speed_kmh=-2.0)
START = Variant("initial_position", "start-25pct", "not_red", start_share=0.75)
HEAD_M10 = Variant("heading", "heading-10deg", "same_or_better", heading_deg=-10.0)
HEAD_P20 = Variant("heading", "heading+20deg", "same_or_better", heading_deg=20.0)
HEAD_P10 = Variant("heading", "heading+10deg", "same_or_better", False, heading_deg=10.0)
HEAD_M20 = Variant("heading", "heading-20deg", "same_or_better", False, heading_deg=-20.0)
LAYERS: dict[str, tuple[Variant, ...]] = {
    "cpna": (SPEED_UP, SPEED_DOWN, START, HEAD_M10, HEAD_P20, HEAD_P10, HEAD_M20),
    "cpfa": (SPEED_UP, SPEED_DOWN, START, HEAD_M10, HEAD_P20, HEAD_P10, HEAD_M20),
    "cpnco_onboard": (SPEED_UP, SPEED_DOWN, START, HEAD_P20, HEAD_M20),
}
"""Variants per scenario (CPNCO: heading +20 deg only, as in the calculator)."""


def perturb(case: Case, variant: Variant, half_width_m: float) -> Case:
    """The case with one variant applied; the pedestrian still reaches the conflict point
    when the car does (:mod:`iwb.cases`)."""
    out = case
    if variant.d_speed_kmh:
        speed = round(case.ped_speed_mps + kmh_to_mps(variant.d_speed_kmh), 4)
        out = dataclasses.replace(out, ped_speed_mps=speed)
    if variant.heading_deg:
        out = dataclasses.replace(out, ped_heading_deg=variant.heading_deg)
    if variant.start_share != 1.0:
        # The distance to the impact point (lateral start + the impact point's offset towards
        # the pedestrian's side, as iwb.cases places it) scaled by start_share.
        off = case.impact_offset_m + (case.impact_pct / 100.0 - 0.5) * 2.0 * half_width_m
        side = off if case.ped_side == "right" else -off
        d = case.ped_lateral_start_m + side
        out = dataclasses.replace(out, ped_lateral_start_m=round(variant.start_share * d - side, 4))
    return out


def layer_scenario(base: Scenario, scen: str, variant: Variant) -> Scenario:
    """The scenario's standard-range cells with ``variant`` applied (one zipped grid)."""
    std = sorted(MATRICES[scen].standard)
    half = base.vehicle_profile().geometry.half_width_m
    cases = [
        perturb(dataclasses.replace(base.case, car_speed_kmh=v, impact_pct=p), variant, half)
        for v, p in std
    ]
    keys = ["car_speed_kmh", "impact_pct"]
    keys += [
        k
        for k in ("ped_speed_mps", "ped_lateral_start_m", "ped_heading_deg")
        if any(getattr(c, k) != getattr(base.case, k) for c in cases)
    ]
    grid = tuple((k, tuple(getattr(c, k) for c in cases)) for k in keys)
    return dataclasses.replace(
        base,
        name=f"{scen}_{variant.name}",
        description=f"{base.description}: robustness layer {variant.layer}, {variant.name}",
        grid=grid,
        grid_zip=tuple(keys),
    )


def run_layers(
    scenarios_dir: Path,
    out_dir: Path,
    *,
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool = True,
) -> dict[str, BatchReport]:
    """Run every variant of :data:`LAYERS` -> ``out_dir/layers/<scenario>_<variant>.csv``."""
    (out_dir / "layers").mkdir(parents=True, exist_ok=True)
    reports = {}
    for scen, variants in LAYERS.items():
        base = load_scenario(scenarios_dir / f"{scen}.toml")
        for var in variants:
            sc = layer_scenario(base, scen, var)
            reports[sc.name] = run_batch(
                specs_for(sc),
                out_dir / "layers" / f"{sc.name}.csv",
                workers=workers,
                scheduler=scheduler,
                progress=progress,
            )
    print(batches_line("ncap layers", list(reports.values())), flush=True)
    return reports


def _rel_kmh(row: Any, longitudinal: bool) -> float:
    if int(row["collision"]) != 1:
        return 0.0
    rel = float(row["impact_speed_kmh"]) - (PED_WALK_KMH if longitudinal else 0.0)
    return max(rel, 1e-9)


def judge(standard: pd.DataFrame, layer: pd.DataFrame, scen: str, variant: Variant) -> pd.DataFrame:
    """Per controller and cell: the standard and the perturbed colour and whether the cell
    passes ``variant``'s criterion (``standard``: the scenario's table)."""
    m = MATRICES[scen]
    std = standard[standard["status"] == "ok"]
    ref = {
        (str(r["controller"]), float(r["car_speed_kmh"]), float(r["impact_pct"])): r
        for _, r in std.iterrows()
    }
    rank = {c: i for i, c in enumerate(COLOURS)}
    rows = []
    for _, r in layer.iterrows():
        key = (str(r["controller"]), float(r["car_speed_kmh"]), float(r["impact_pct"]))
        s = ref.get(key)
        ok = r["status"] == "ok" and s is not None
        std_rel = _rel_kmh(s, m.longitudinal) if s is not None else float("nan")
        rel = _rel_kmh(r, m.longitudinal) if r["status"] == "ok" else float("nan")
        c_std = colour(key[1], std_rel, m.turning) if s is not None else ""
        c = colour(key[1], rel, m.turning) if r["status"] == "ok" else ""
        if not ok:
            passed = False
        elif variant.criterion == "not_red":
            passed = c != "red"
        else:
            passed = rank[c] <= rank[c_std] or rel <= std_rel + SAME_OR_BETTER_TOL_KMH
        rows.append(
            {
                "scenario": scen,
                "layer": variant.layer,
                "variant": variant.name,
                "criterion": variant.criterion,
                "counts": variant.counts,
                "controller": key[0],
                "car_speed_kmh": key[1],
                "impact_pct": key[2],
                "standard_colour": c_std,
                "colour": c,
                "impact_rel_kmh": round(rel, 3),
                "passed": bool(passed),
            }
        )
    return pd.DataFrame(rows)


LAYERS_TABLE = Table(
    "layers.csv",
    schema(
        "scenario:str layer:str variant:str criterion:str counts:bool controller:str "
        "car_speed_kmh:float impact_pct:float standard_colour:str colour:str impact_rel_kmh:float "
        "passed:bool"
    ),
)
"""Every judged robustness-layer cell."""


def layer_table(out_dir: Path) -> pd.DataFrame:
    """Every judged layer cell of the committed tables in ``out_dir`` (``layers.csv``)."""
    frames = []
    for scen, variants in LAYERS.items():
        std = RUN_TABLE.read(out_dir / f"{scen}.csv")
        for var in variants:
            path = out_dir / "layers" / f"{scen}_{var.name}.csv"
            if path.exists():
                frames.append(judge(std, RUN_TABLE.read(path), scen, var))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def robustness_points(layers: pd.DataFrame, points: pd.DataFrame) -> pd.DataFrame:
    """Per matrix and controller: the simulated layers passed and the robustness points (each
    passed layer 1/10 of the matrix's robustness points; 0 when the standard points are below
    half the maximum). ``points``: :func:`iwb.experiments.ncap_points.points`."""
    rows = []
    for (scen, ctrl), g in layers[layers["counts"]].groupby(["scenario", "controller"]):
        proto = MATRICES[str(scen)].protocol
        pts = points[(points["matrix"] == proto) & (points["controller"] == ctrl)]
        std = float(pts["standard_points"].iloc[0]) if len(pts) else 0.0
        std_max = float(pts["standard_max"].iloc[0]) if len(pts) else 0.0
        passed = [str(lay) for lay, h in g.groupby("layer", sort=True) if bool(h["passed"].all())]
        gate = std_max > 0 and std >= MIN_STANDARD_SHARE * std_max - 1e-9
        avail = ROBUSTNESS_POINTS[str(scen)]
        rows.append(
            {
                "matrix": proto,
                "controller": ctrl,
                "layers_run": g["layer"].nunique(),
                "layers_passed": len(passed),
                "passed": " ".join(passed),
                "gate_met": gate,
                "robustness_points": round(avail * len(passed) / APPLICABLE_LAYERS, 6)
                if gate
                else 0.0,
                "robustness_simulable_max": round(
                    avail * g["layer"].nunique() / APPLICABLE_LAYERS, 6
                ),
                "robustness_max": avail,
            }
        )
    return pd.DataFrame(rows)


def summary(layers: pd.DataFrame) -> pd.DataFrame:
    """Per scenario, variant and controller: cells passed of cells run, and the colours."""
    rows = []
    for (scen, var, ctrl), g in layers.groupby(["scenario", "variant", "controller"], sort=False):
        rows.append(
            {
                "scenario": scen,
                "layer": g["layer"].iloc[0],
                "variant": var,
                "counts": bool(g["counts"].iloc[0]),
                "controller": ctrl,
                "cells": len(g),
                "passed": int(g["passed"].sum()),
                **{c: int((g["colour"] == c).sum()) for c in COLOURS},
            }
        )
    return pd.DataFrame(rows)


def readme_part(path: Path, ctrls: list[str]) -> list[str]:
    """results/README.md's robustness-layer table (cells passed per scenario, variant and
    controller, from ``layers.csv`` at ``path``), controllers in the order of ``ctrls``."""
    ls = summary(LAYERS_TABLE.read(path))
    lc = [c for c in ctrls if c in set(ls.controller)]
    lrows = []
    for (scen, var), g in ls.groupby(["scenario", "variant"], sort=False):
        r = g.set_index("controller")
        tag = "" if bool(g["counts"].iloc[0]) else " (mirror)"
        lrows.append(
            [f"{scen}: {var}{tag}", str(int(r.cells.iloc[0]))]
            + [f"{int(r.passed[c])}" if c in r.index else "" for c in lc]
        )
    return md.captioned(
        "Robustness layers (`results/ncap/layers.csv`; every standard-range cell with each "
        "perturbation; cells passing the calculator's criterion: +3 km/h and start -25 % not "
        "red, -2 km/h and heading same or better than the standard cell within 2 km/h; a "
        "layer earns 1/10 of the matrix's robustness points when all its cells pass, only "
        "with >= 50 % of the standard points; mirrored headings outside the points):",
        md.md_table(["scenario: variant", "cells", *lc], lrows),
    )
