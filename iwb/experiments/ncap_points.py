"""Euro NCAP 2026 points for the pedestrian AEB suite (``make ncap``).

Euro NCAP "Crash Avoidance - Frontal Collisions" (2026 protocol, as implemented in Euro NCAP's
own rating calculator, PyPI ``euroncap-rating-2026`` 5.4.9): each test cell gets a colour from
its impact speed relative to the pedestrian and the car's test speed (a value on a band's
boundary belongs to the worse band):

| car speed | green | yellow | orange | brown | red |
|---|---|---|---|---|---|
| 10, 20 km/h | 0 | | | | > 0 |
| 30 km/h | 0 | | | < 10 | >= 10 |
| 40 km/h | 0 | | < 10 | < 20 | >= 20 |
| >= 50 km/h | 0 | < 10 | < 20 | < 30 | >= 30 |

and turning cells (CPTA) are green only when avoided. Standard-range cells score green 1,
yellow 0.75, orange 0.5, brown 0.25, red 0; a scenario's standard points are the mean cell
score times its available points. Extended-range cells count 1 unless red; the share of them
not red, rounded down to 0, 50, 75 or 100 %, times the available extended points.

The calculator itself scores the manufacturer's *predicted* colour per cell and uses measured
results only to verify a few randomly drawn cells; here every cell is simulated, so the
simulated colour is the prediction and every verification passes (the calculator's result for
such a table). It is not a dependency: it requires pandas < 3 (this project runs pandas 3), and
its input is its xlsx template. Cells, grids and available points below are the calculator's
(``MATRIX_INDICES``, ``EXTENDED_RANGE_CELLS``, ``TOTAL_SCORES``); the scenarios map onto its
matrices as in :data:`MATRICES`, which also says what this suite does not cover (CPLA 75/10 %,
the 50-80 km/h CPLA rows, the second CPTA direction, night tests, robustness layers).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from iwb.batch import RUN_TABLE
from iwb.experiments import fcw, ncap_layers
from iwb.experiments import markdown as md
from iwb.experiments.ncap_protocol import (
    COLOURS,
    EXTENDED_BANDS,
    EXTRA,
    MATRICES,
    PED_WALK_KMH,
    ROBUSTNESS_MAX,
    SPEEDS,
    STANDARD_SCORE,
    Matrix,
    colour,
    extended_points,
    standard_points,
)
from iwb.experiments.robustness import RUNS_TABLE
from iwb.study import Study
from iwb.tables import Table, schema

__all__ = [
    "COLOURS",
    "EXTENDED_BANDS",
    "EXTRA",
    "MATRICES",
    "PED_WALK_KMH",
    "ROBUSTNESS_MAX",
    "SPEEDS",
    "STANDARD_SCORE",
    "Matrix",
    "cells",
    "colour",
    "extended_points",
    "noise_layer",
    "points",
    "points_markdown",
    "score_dir",
    "standard_points",
    "with_robustness",
]


def cells(table: pd.DataFrame, scenario: str) -> pd.DataFrame:
    """One row per (controller, cell) of a scenario's result table: car speed, impact %,
    relative impact speed, colour and range."""
    m = MATRICES[EXTRA.get(scenario, scenario)]
    ok = table[table["status"] == "ok"]
    rows = []
    for _, r in ok.iterrows():
        car = float(r["car_speed_kmh"])
        pct = float(r["impact_pct"]) if pd.notna(r.get("impact_pct")) else 50.0
        hit = int(r["collision"]) == 1
        impact = float(r["impact_speed_kmh"]) if hit else 0.0
        rel = impact - PED_WALK_KMH if (m.longitudinal and hit) else impact
        rel = max(rel, 0.0) if not hit else max(rel, 1e-9)  # a contact is never "avoided"
        key = (car, pct)
        rows.append(
            {
                "scenario": scenario,
                "controller": str(r["controller"]),
                "car_speed_kmh": car,
                "impact_pct": pct,
                "impact_rel_kmh": round(rel, 3) if hit else 0.0,
                "colour": colour(car, rel, m.turning),
                "range": "standard" if key in m.standard else "extended",
            }
        )
    return pd.DataFrame(rows)


def points(all_cells: pd.DataFrame) -> pd.DataFrame:
    """Per protocol matrix and controller (scenarios of one matrix pooled, e.g. CPTA's farside
    and nearside): cells, colours counted, standard and extended points with their maxima;
    plus a ``total`` row per controller (protocol matrices only)."""
    df = all_cells.assign(
        matrix=all_cells["scenario"].map(lambda s: MATRICES[EXTRA.get(str(s), str(s))].protocol)
        + all_cells["scenario"].map(lambda s: " (V2X)" if s in EXTRA else "")
    )
    rows = []
    for (mat, ctrl), g in df.groupby(["matrix", "controller"], sort=True):
        names = [str(s) for s in dict.fromkeys(g["scenario"])]
        ms = [MATRICES[EXTRA.get(s, s)] for s in names]
        avail_std = sum(m.available_standard for m in ms)
        avail_ext = sum(m.available_extended for m in ms)
        std = g[g["range"] == "standard"]["colour"].tolist()
        ext = g[g["range"] == "extended"]["colour"].tolist()
        rows.append(
            {
                "matrix": mat,
                "scenarios": " ".join(names),
                "controller": ctrl,
                "cells": len(g),
                **{c: int((g["colour"] == c).sum()) for c in COLOURS},
                "standard_points": round(standard_points(std, avail_std), 6),
                "standard_max": avail_std,
                "extended_points": round(extended_points(ext, avail_ext), 6),
                "extended_max": avail_ext if ext else 0.0,
                "in_total": not str(mat).endswith("(V2X)"),
            }
        )
    out = pd.DataFrame(rows)
    totals = []
    for ctrl, g in out[out["in_total"]].groupby("controller", sort=True):
        totals.append(
            {
                "matrix": "total",
                "scenarios": "",
                "controller": ctrl,
                "cells": int(g["cells"].sum()),
                **{c: int(g[c].sum()) for c in COLOURS},
                "standard_points": round(float(g["standard_points"].sum()), 6),
                "standard_max": float(g["standard_max"].sum()),
                "extended_points": round(float(g["extended_points"].sum()), 6),
                "extended_max": float(g["extended_max"].sum()),
                "in_total": True,
            }
        )
    return pd.concat([out, pd.DataFrame(totals)], ignore_index=True)


def noise_layer(robust_runs: pd.DataFrame) -> pd.DataFrame:
    """The sensing-noise layer: the Euro NCAP cells the robustness suite runs under every
    perception cell (``results/robustness/runs.csv``, population ``suite``; standard-range
    cells only), coloured as above; per perception cell and controller the mean standard cell
    score over cells and noise seeds (1 = every cell green) and the colours counted."""
    df = robust_runs[
        (robust_runs["population"] == "suite")
        & robust_runs["scenario"].isin(list(MATRICES))
        & (robust_runs["status"] == "ok")
    ]
    rows = []
    for (cell, ctrl), g in df.groupby(["cell", "controller"], sort=False):
        cols = []
        for _, r in g.iterrows():
            m = MATRICES[str(r["scenario"])]
            hit = int(r["collision"]) == 1
            rel = float(r["impact_speed_kmh"]) if hit else 0.0
            if m.longitudinal and hit:
                rel -= PED_WALK_KMH
            cols.append(
                colour(float(r["car_speed_kmh"]), max(rel, 1e-9) if hit else 0.0, m.turning)
            )
        rows.append(
            {
                "cell": cell,
                "controller": ctrl,
                "runs": len(cols),
                **{c: cols.count(c) for c in COLOURS},
                "score_share": round(sum(STANDARD_SCORE[c] for c in cols) / len(cols), 4),
            }
        )
    return pd.DataFrame(rows)


def with_robustness(pts: pd.DataFrame, rob: pd.DataFrame) -> pd.DataFrame:
    """``points`` with the robustness-layer columns (:mod:`iwb.experiments.ncap_layers`):
    points earned, the most the simulated layers can earn, the matrix's maximum; 0 for
    matrices without simulated layers; the totals summed."""
    cols = ("robustness_points", "robustness_simulable_max", "robustness_max")
    out = pts.merge(rob[["matrix", "controller", *cols]], on=["matrix", "controller"], how="left")
    for c in cols:
        out[c] = out[c].fillna(0.0)
    # Matrices without simulated layers still have robustness points in the protocol.
    unsimulated = out["robustness_max"] == 0.0
    out.loc[unsimulated, "robustness_max"] = (
        out.loc[unsimulated, "matrix"].map(ROBUSTNESS_MAX).fillna(0.0).astype(float)
    )
    out.loc[~out["in_total"], "robustness_max"] = 0.0
    for ctrl in out["controller"].unique():
        inside = (out["controller"] == ctrl) & out["in_total"] & (out["matrix"] != "total")
        tot = (out["controller"] == ctrl) & (out["matrix"] == "total")
        for c in cols:
            out.loc[tot, c] = round(float(out.loc[inside, c].sum()), 6)
    return out


def points_markdown(pts: pd.DataFrame) -> str:
    """Points per protocol matrix and controller, standard + extended + robustness (of the
    simulated maxima), and the totals (SUMMARY.md section)."""
    ctrls = list(dict.fromkeys(pts["controller"]))
    rob = "robustness_points" in pts.columns
    lines = [
        "## Euro NCAP 2026 points: standard + extended"
        + (" + robustness layers" if rob else "")
        + " (of the maximum)",
        "",
        "| matrix | " + " | ".join(ctrls) + " |",
        "|---" * (len(ctrls) + 1) + "|",
    ]
    for mat, g in pts.groupby("matrix", sort=False):
        by = g.set_index("controller")
        cells = []
        for c in ctrls:
            if c not in by.index:
                cells.append("")
                continue
            r = by.loc[c]
            parts = [f"{r['standard_points']:.3g}", f"{r['extended_points']:.3g}"]
            maxima = [f"{r['standard_max']:.3g}", f"{r['extended_max']:.3g}"]
            if rob:
                parts.append(f"{r['robustness_points']:.3g}")
                maxima.append(f"{r['robustness_simulable_max']:.3g}")
            cells.append(" + ".join(parts) + f" (of {' + '.join(maxima)})")
        lines.append(f"| {mat} | " + " | ".join(cells) + " |")
    if rob:
        tot = pts[pts["matrix"] == "total"].iloc[0]
        lines += [
            "",
            f"Robustness: the simulated layers (speed, start position, heading of CPNA, CPFA "
            f"and CPNCO) can earn {tot['robustness_simulable_max']:.3g} of the protocol's "
            f"{tot['robustness_max']:.3g} robustness points (`layers.csv`).",
        ]
    return "\n".join(lines) + "\n"


CELLS_TABLE = Table(
    "cells.csv",
    schema(
        "scenario:str controller:str car_speed_kmh:float impact_pct:float impact_rel_kmh:float "
        "colour:str range:str"
    ),
)
"""Every coloured cell of the suite."""

POINTS_TABLE = Table(
    "points.csv",
    schema(
        "matrix:str scenarios:str controller:str cells:int green:int yellow:int orange:int "
        "brown:int red:int standard_points:float standard_max:float extended_points:float "
        "extended_max:float in_total:bool robustness_points:float robustness_simulable_max:float "
        "robustness_max:float"
    ),
    optional=frozenset({"robustness_points", "robustness_simulable_max", "robustness_max"}),
)
"""Points per protocol matrix and controller."""

NOISE_TABLE = Table(
    "noise_layer.csv",
    schema(
        "cell:str controller:str runs:int green:int yellow:int orange:int brown:int red:int "
        "score_share:float"
    ),
)
"""The sensing-noise layer per perception cell and controller."""


def score_dir(out_dir: Path, robust_runs: Path | None = None) -> pd.DataFrame:
    """Colour every cell of the suite's tables in ``out_dir`` -> ``cells.csv``, ``points.csv``
    and ``ncap_colours.png`` (and ``noise_layer.csv`` from ``robust_runs``, the robustness
    suite's runs, when given and present); returns the points table."""
    frames = []
    for scen in (*MATRICES, *EXTRA):
        path = out_dir / f"{scen}.csv"
        if path.exists():
            frames.append(cells(RUN_TABLE.read(path), scen))
    all_cells = pd.concat(frames, ignore_index=True)
    all_cells.to_csv(out_dir / "cells.csv", index=False, lineterminator="\n")
    if robust_runs is not None and robust_runs.exists():
        layer = noise_layer(RUNS_TABLE.read(robust_runs))
        layer.to_csv(out_dir / "noise_layer.csv", index=False, lineterminator="\n")
    pts = points(all_cells)
    if (out_dir / "layers").is_dir():
        judged = ncap_layers.layer_table(out_dir)
        judged.to_csv(out_dir / "layers.csv", index=False, lineterminator="\n")
        rob = ncap_layers.robustness_points(judged, pts)
        pts = with_robustness(pts, rob)
    pts.to_csv(out_dir / "points.csv", index=False, lineterminator="\n")
    from iwb.experiments import plots

    plots.ncap_colour_plot(out_dir / "cells.csv", out_dir / "ncap_colours.png")
    return pts


def main() -> int:
    """``python -m iwb.experiments.ncap_points``: score the committed suite tables."""
    from iwb.experiments.validation import RESULTS_DIR

    pts = score_dir(RESULTS_DIR / "ncap", RESULTS_DIR / "robustness" / "runs.csv")
    print(pts[pts["matrix"] == "total"].to_string(index=False))
    return 0


def _points_table(pts: pd.DataFrame, ctrls: list[str]) -> str:
    """Standard + extended (+ robustness) points per matrix and controller, and what is
    available."""
    rows = []
    for mat, g in pts.groupby("matrix", sort=False):
        r = g.set_index("controller")
        rob = "robustness_points" in g.columns
        cells = [
            f"{r.standard_points[c]:.3g} + {r.extended_points[c]:.3g}"
            + (f" + {r.robustness_points[c]:.3g}" if rob else "")
            if c in r.index
            else ""
            for c in ctrls
        ]
        r0 = g.iloc[0]
        bold = "**" if mat == "total" else ""
        avail = f"{md.num(r0.standard_max)} + {md.num(r0.extended_max)}"
        if rob:
            avail += f" + {r0.robustness_simulable_max:.3g} (of {r0.robustness_max:.3g})"
        rows.append(
            [
                f"{bold}{mat}{bold}" + ("" if r0.in_total else " (not counted)"),
                avail,
                *cells,
            ]
        )
    return md.md_table(["matrix", "available", *ctrls], rows)


def _noise_part(path: Path) -> list[str]:
    """The sensing-noise layer's mean cell score per perception cell (``noise_layer.csv``)."""
    layer = NOISE_TABLE.read(path)
    lc = [c for c in dict.fromkeys(layer.controller) if c != "none"]
    lrows = []
    for cell, g in layer.groupby("cell", sort=False):
        r = g.set_index("controller")
        lrows.append(
            [str(cell), str(int(r.runs.iloc[0]))]
            + [f"{100 * r.score_share[c]:.0f} %" if c in r.index else "" for c in lc]
        )
    return md.captioned(
        "Sensing-noise layer: the standard-range cells the robustness suite runs (CPNA 20 / "
        "60 km/h, CPFA 60, CPNCO 20 / 40, all at 50 %) under each perception cell of `make "
        "robustness`, mean cell score over cells and noise seeds (100 %: all green):",
        md.md_table(["perception cell", "runs", *lc], lrows),
    )


def readme_block(results_dir: Path) -> str:
    """Euro NCAP 2026 points per protocol matrix and controller (ncap/points.csv), the
    robustness layers (ncap/layers.csv), the sensing-noise layer (ncap/noise_layer.csv) and
    the FCW cells (ncap/fcw.csv), each when present."""
    pts = md.read_results(results_dir, "ncap/points.csv", "ncap-points", POINTS_TABLE)
    ctrls = list(dict.fromkeys(pts.controller))
    out = [
        _points_table(pts, ctrls),
        "",
        "Standard + extended range points (colour bands, cell scores and available points of "
        "Euro NCAP's rating calculator 2026; the simulated colour is the prediction and every "
        "verification passes; `results/ncap/points.csv`, each cell in `cells.csv`). What the "
        "suite does not cover of the protocol's matrices: `iwb/experiments/ncap_points.py`.",
    ]
    folder = results_dir / "ncap"
    if (folder / ncap_layers.LAYERS_TABLE.name).exists():
        out += ncap_layers.readme_part(folder / ncap_layers.LAYERS_TABLE.name, ctrls)
    if (folder / NOISE_TABLE.name).exists():
        out += _noise_part(folder / NOISE_TABLE.name)
    if (folder / fcw.FCW_TABLE.name).exists():
        out += fcw.readme_part(folder / fcw.FCW_TABLE.name)
    return "\n".join(out)


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: the Euro NCAP 2026 total per controller."""
    pts = md.read_results(results_dir, "ncap/points.csv", "headline", POINTS_TABLE)
    tot = pts[pts.matrix == "total"]
    rob = "robustness_points" in tot.columns

    def total(r: Any) -> float:
        return float(r.standard_points + r.extended_points + (r.robustness_points if rob else 0))

    r0 = tot.iloc[0]
    avail = float(r0.standard_max + r0.extended_max)
    sim = avail + float(r0.robustness_simulable_max if rob else 0)
    full = avail + float(r0.robustness_max if rob else 0)
    return md.headline(
        "Euro NCAP 2026 points (standard + extended + robustness), of "
        f"{sim:.3g} simulable ({full:.3g} in the protocol)",
        ", ".join(f"{r.controller} {total(r):.3g}" for r in tot.itertuples()),
        "Euro NCAP 2026 points",
    )


STUDY = Study(
    "ncap_points",
    tables=(CELLS_TABLE, POINTS_TABLE, NOISE_TABLE, ncap_layers.LAYERS_TABLE, fcw.FCW_TABLE),
    blocks={"ncap-points": readme_block},
    headline=headline_rows,
    make="ncap",
    folder="ncap",
)
"""Euro NCAP 2026 points of the suite's tables."""


if __name__ == "__main__":
    raise SystemExit(main())
