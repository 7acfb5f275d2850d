"""Generate README.md's headline block and all of results/README.md from ``results/``.

``results/README.md`` is written in full: :data:`RESULTS_HEADER`, then
``iwb/experiments/results_template.md`` (the prose) with every ``<!-- BEGIN generated:NAME -->``
... ``<!-- END generated:NAME -->`` block filled from the committed files under ``results/``.
README.md keeps only the compact ``headline`` block, rewritten in place. A regenerated table
therefore cannot leave either file stale (``tests/test_readme.py`` holds them equal). Pure
functions of the files; the same results give the same bytes.
``python -m iwb.experiments.readme [--check]``.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import textwrap
import tomllib
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

# Requirements of the performance figures (the project's targets, not measurements).
BENCH_TARGETS = {
    "predictor_1ped": "<= 25 us",
    "predictor_100ped": "<= 1 ms",
    "closed_loop": "<= 3x",
    "batch": "< 30 s with 2",
    "intersection": "> 1x",
    "robust_1ped": "<= 30 us",
    "probability": "<= 100 us",
}
FLEET_OVERHEAD_PCT = 50.0
"""Target: IWB on the fleet adds at most this much [%] to SUMO's own step time."""


class ReadmeError(Exception):
    """A missing marker or results file; the message is one line naming the block."""


# --------------------------------------------------------------------------- reading


def _path(results_dir: Path, rel: str, block: str) -> Path:
    path = results_dir / rel
    if not path.is_file():
        raise ReadmeError(f"generated:{block}: results file {path} is missing")
    return path


def _csv(results_dir: Path, rel: str, block: str) -> pd.DataFrame:
    return pd.read_csv(_path(results_dir, rel, block))


def _json(results_dir: Path, rel: str, block: str) -> dict[str, Any]:
    data: dict[str, Any] = json.loads(_path(results_dir, rel, block).read_text())
    return data


def _toml(results_dir: Path, rel: str, block: str) -> dict[str, Any]:
    with _path(results_dir, rel, block).open("rb") as fh:
        return tomllib.load(fh)


# --------------------------------------------------------------------------- formatting


def _g(x: float) -> str:
    """Shortest plain form of a parameter value (10.0 -> '10', 2.5 -> '2.5')."""
    return f"{float(x):g}"


def _range(values: pd.Series) -> str:
    return f"{_g(values.min())}..{_g(values.max())}"


def _uniq(values: pd.Series) -> list[float]:
    return sorted(float(v) for v in values.unique())


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    def line(cells: Sequence[str]) -> str:
        return "|" + "|".join(f" {c} " if c else " " for c in cells) + "|"

    return "\n".join([line(header), "|" + "---|" * len(header), *(line(r) for r in rows)])


def _collisions(df: pd.DataFrame, controller: str) -> tuple[int, int]:
    sub = df[df.controller == controller]
    return int(sub.collision.sum()), len(sub)


def _wrap(text: str, width: int = 95) -> str:
    """Fill a prose paragraph to ``width`` columns without starting a line with markdown syntax
    (a lone sign, ``>`` or ``12.`` would turn the line into a list or a quote)."""
    tokens: list[str] = []
    for w in text.split(" "):
        if tokens and (tokens[-1].rsplit("\0", 1)[-1] in _GLUE or re.fullmatch(r"\d+[.)]", w)):
            tokens[-1] += "\0" + w
        else:
            tokens.append(w)
    lines = textwrap.wrap(" ".join(tokens), width, break_long_words=False, break_on_hyphens=False)
    return "\n".join(lines).replace("\0", " ")


_GLUE = {"+", "-", "*", ">", "<", "<=", ">=", "=", "/", "->"}


def _blocks(*parts: str) -> str:
    """Join paragraphs and tables with blank lines, prose filled by :func:`_wrap`."""
    return "\n\n".join(p if p.startswith("|") else _wrap(p) for p in parts)


def _us(x: float) -> str:
    """Microseconds: one decimal below 100 us, whole (with thousands separators) above."""
    return f"{x:.1f}" if x < 100 else f"{round(x):,}"


# --------------------------------------------------------------------------- blocks


def _validation(results_dir: Path) -> str:
    """Validation table (scenario 1, sudden changes, scenario 2) and the scenario-1 notes."""
    b = "validation"
    s1 = _csv(results_dir, "scenario1_min_distance.csv", b)
    sc = _csv(results_dir, "sudden_changes.csv", b)
    cmp_ = _csv(results_dir, "sudden_changes_comparison.csv", b)
    s2 = _csv(results_dir, "scenario2_min_distance.csv", b)
    straight = _csv(results_dir, "calibration/braking_straight.csv", b)
    prof = _toml(results_dir, "calibration/sumo_ego.toml", b)
    man = _json(results_dir, "scenario1_min_distance.manifest.json", b)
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
    return _blocks(intro, _table(head, rows), _validation_notes(s1, s2, straight, prof))


def _sudden_cell(sc: pd.DataFrame, cmp_: pd.DataFrame) -> str:
    """IWB's collisions in the sudden-change cases, with how many were unavoidable."""
    n_iwb, n_sc = _collisions(sc, "iwb")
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


def _validation_rows(
    s1: pd.DataFrame, sc: pd.DataFrame, cmp_: pd.DataFrame, s2: pd.DataFrame
) -> list[list[str]]:
    i1 = s1[s1.controller == "iwb"]
    lo1, hi1 = i1.loc[i1.min_distance_m.idxmin()], i1.loc[i1.min_distance_m.idxmax()]
    i2 = s2[s2.controller == "iwb"]
    lo2, hi2 = i2.loc[i2.min_distance_m.idxmin()], i2.loc[i2.min_distance_m.idxmax()]
    return [
        [
            f"scenario 1, straight road (car {_range(i1.car_speed_kmh)} km/h x pedestrian "
            f"{_range(i1.ped_speed_mps)} m/s x near/far side)",
            str(len(s1)),
            "{}/{}".format(*_collisions(s1, "none")),
            "**{}/{}**".format(*_collisions(s1, "iwb")),
            f"{lo1.min_distance_m:.2f} m ({_g(lo1.car_speed_kmh)} km/h) ... "
            f"{hi1.min_distance_m:.2f} m ({_g(hi1.car_speed_kmh)} km/h)",
        ],
        [
            f"sudden changes (speed {'/'.join(_g(v) for v in _uniq(cmp_.change_speed_mps))} "
            f"m/s, turn {'/'.join(_g(v) for v in _uniq(cmp_.change_angle_deg))} deg, "
            f"{' or '.join(f'{v:.1f}' for v in _uniq(cmp_.change_ttc_s))} s before the conflict)",
            str(len(sc)),
            "{}/{}".format(*_collisions(sc, "none")),
            _sudden_cell(sc, cmp_),
            "",
        ],
        [
            f"scenario 2, ring curves R = {_range(i2.radius_m)} m, pedestrian "
            f"{'/'.join(_g(v) for v in _uniq(i2.ped_speed_mps))} m/s",
            str(len(s2)),
            "{}/{}".format(*_collisions(s2, "none")),
            "**{}/{}**".format(*_collisions(s2, "iwb")),
            f"{lo2.min_distance_m:.2f} m (R = {_g(lo2.radius_m)}, {_g(lo2.car_speed_kmh)} km/h)"
            f" ... {hi2.min_distance_m:.2f} m (R = {_g(hi2.radius_m)}, "
            f"{_g(hi2.car_speed_kmh)} km/h)",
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
        f"{_g(v)}{' km/h' if k == 0 else ':'} {r['min']:.3f} / {r['median']:.3f} / {r['max']:.3f}"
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
    v_slow, v_fast = _g(slow.ped_speed_mps.iloc[0]), _g(fast.ped_speed_mps.iloc[0])
    reserve = f"{(gamma_s - 1.0) * 100:.0f} %"
    thesis_at = [v for v in (40.0, 60.0) if v in bound.index]
    thesis_txt = " and ".join(f"< {bound[v]:.2f} m at {_g(v)} km/h" for v in thesis_at)
    if over_v.empty:
        exceed = "ours stay within that bound at every car speed"
    else:
        exceed = (
            "ours exceed that bound for pedestrians up to "
            f"{' / '.join(_g(x) for x in over_v)} m/s at "
            f"{' / '.join(_g(v) for v in over_v.index)} km/h"
        )
    later = "later" if t_fast > t_slow else "no later"
    i2_pos = "all positive" if float(i2.min_distance_m.min()) > 0 else "not all positive"
    notes = (
        f"Scenario 1 per car speed (min / median / max of the minimum distance, m): "
        f"{'; '.join(parts)}. The thesis found {thesis_txt} ({reserve} of the braking distance, "
        f"from gamma_s = {_g(gamma_s)}); {exceed}, and unlike the thesis's they depend on the "
        f"pedestrian's speed (fast pedestrians leave {d_fast:.2f} m, slow ones up to "
        f"{d_slow:.2f} m at {_g(v_top)} km/h). The reason, from the per-step logs at "
        f"{_g(v_top)} km/h: a {v_slow} m/s pedestrian is still in the lane when the car stops, "
        f"so the gap is the {reserve} braking reserve of gamma_s ({d_slow:.2f} m at standstill); "
        f"a {v_fast} m/s pedestrian crosses in front of the car while it is still braking, IWB "
        f"triggers {later} ({t_fast:.2f} s instead of {t_slow:.2f} s) because its Braking "
        f"prediction already misses the passing pedestrian, and the closest approach "
        f"({d_fast:.2f} m) happens then, before the car stops. Scenario 2's distances grow with "
        f"speed and, for the pedestrian from outside the curve, with the radius; {i2_pos} with "
        f"the {_g(prof['m_curve_m'])} m cornering margin."
    )
    return notes


def _calibration(results_dir: Path) -> str:
    """Straight-braking table, cubic fit, curve slopes and factor of safety."""
    b = "calibration"
    st = _csv(results_dir, "calibration/braking_straight.csv", b)
    curve = _csv(results_dir, "calibration/braking_curve.csv", b)
    slopes = _csv(results_dir, "calibration/curve_slopes.csv", b)
    fos = _csv(results_dir, "calibration/factor_of_safety.csv", b)
    prof = _toml(results_dir, "calibration/sumo_ego.toml", b)
    summary = _path(results_dir, "calibration/SUMMARY.md", b).read_text()
    m = re.search(r"Cubic fit .*\(thesis: ([^)]*)\)", summary)
    if m is None:
        raise ReadmeError(f"generated:{b}: no thesis cubic in {results_dir}/calibration/SUMMARY.md")
    thesis_cubic = m.group(1)
    bm = prof["brake_model"]
    c3, c2, c1, c0 = (float(c) for c in prof["braking"]["cubic"])

    def term(c: float, suffix: str) -> str:
        return f"{'-' if c < 0 else '+'} {abs(c):.6g}{suffix}"

    fit = f"{c3:.6g} v^3 {term(c2, ' v^2')} {term(c1, ' v')} {term(c0, '')}"
    head = ["km/h", *(_g(v) for v in st.speed_kmh)]
    rows = [
        ["SUMO braking distance [m]", *(f"{d:.3f}" for d in st.braking_distance_m)],
        ["thesis Table 3.1 [m]", *(f"{d:.3f}" for d in st.thesis_distance_m)],
        ["difference", *(f"{r * 100:+.1f} %" for r in st.rel_diff_distance)],
    ]
    ratio = slopes.slope_per_rad / slopes.thesis_slope_per_rad
    text = (
        f"Cubic fit a_b(v) = {fit} (thesis {thesis_cubic}). Curve braking (ring roads "
        f"R = {_range(curve.radius_m)} m, v^2/R <= {_g(prof['limits']['ay_max_mps2'])} m/s^2): "
        f"slopes of gamma_c over the steering angle "
        f"{' / '.join(f'{s:.3f}' for s in slopes.slope_per_rad)} per rad at "
        f"{' / '.join(_g(v) for v in slopes.speed_kmh)} km/h, "
        f"{ratio.min() * 100:.1f} % to {ratio.max() * 100:.1f} % of the thesis's "
        f"{' / '.join(f'{s:.3f}' for s in slopes.thesis_slope_per_rad)}: in SUMO the only curve "
        f"effect is the friction circle, and gamma_c - 1 then grows with (v^2/R)^2, not linearly "
        f"in delta. Factor of safety: {len(fos)} runs with a stationary pedestrian, worst "
        f"a_cc / a_req = {fos.ratio_acc_areq.max():.4f} -> gamma_s = "
        f"{_g(prof['braking']['gamma_s'])}, as in the thesis."
    )
    intro = (
        f"Calibration of the SUMO ego (brake model: {_g(bm['jerk_mps3'])} m/s^3 ramp to "
        f"{_g(bm['peak_decel_mps2'])} m/s^2, friction circle):"
    )
    return _blocks(intro, _table(head, rows), text)


def _ncap_summary(results_dir: Path, block: str) -> tuple[pd.DataFrame, list[str]]:
    df = _csv(results_dir, "ncap/summary.csv", block)
    return df, list(dict.fromkeys(df.controller))


def _ncap(results_dir: Path) -> str:
    """Run count and the avoided / speed reduction / minimum distance table per test."""
    b = "ncap"
    df, ctrls = _ncap_summary(results_dir, b)
    man = _json(results_dir, "ncap/summary.manifest.json", b)
    tests = df[df.near_miss_valid.isna()]
    rows = []
    for scen, g in tests.groupby("scenario", sort=False):
        r = g.set_index("controller")
        cells = [
            f"{r.avoided_pct[c]:.0f} % / {r.mean_speed_reduction_kmh[c]:.1f} / "
            f"{r.mean_min_distance_m[c]:.2f}"
            for c in ctrls
        ]
        rows.append([f"{scen} ({int(g.tests.iloc[0])})", *cells])
    runs = (
        f"{man['runs']} runs, {man['failed']} failed; `results/ncap/<scenario>.csv`, "
        "`summary.csv`, `SUMMARY.md`, `ncap.png`; Euro NCAP 2026 colours and points below. "
        "CPTA counts only full avoidance."
    )
    caption = (
        "Avoided % / mean impact-speed reduction [km/h] / mean minimum distance [m] "
        "(negative: hit):"
    )
    return _blocks(runs, caption, _table(["scenario", *ctrls], rows))


def _ncap_points(results_dir: Path) -> str:
    """Euro NCAP 2026 points per protocol matrix and controller (ncap/points.csv) and the
    sensing-noise layer (ncap/noise_layer.csv)."""
    b = "ncap-points"
    pts = _csv(results_dir, "ncap/points.csv", b)
    ctrls = list(dict.fromkeys(pts.controller))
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
        avail = f"{_g(r0.standard_max)} + {_g(r0.extended_max)}"
        if rob:
            avail += f" + {r0.robustness_simulable_max:.3g} (of {r0.robustness_max:.3g})"
        rows.append(
            [
                f"{bold}{mat}{bold}" + ("" if r0.in_total else " (not counted)"),
                avail,
                *cells,
            ]
        )
    out = [
        _table(["matrix", "available", *ctrls], rows),
        "",
        "Standard + extended range points (colour bands, cell scores and available points of "
        "Euro NCAP's rating calculator 2026; the simulated colour is the prediction and every "
        "verification passes; `results/ncap/points.csv`, each cell in `cells.csv`). What the "
        "suite does not cover of the protocol's matrices: `iwb/experiments/ncap_points.py`.",
    ]
    judged_path = results_dir / "ncap" / "layers.csv"
    if judged_path.exists():
        from iwb.experiments.ncap_layers import summary as layer_summary

        ls = layer_summary(pd.read_csv(judged_path))
        lc = [c for c in ctrls if c in set(ls.controller)]
        lrows = []
        for (scen, var), g in ls.groupby(["scenario", "variant"], sort=False):
            r = g.set_index("controller")
            tag = "" if bool(g["counts"].iloc[0]) else " (mirror)"
            lrows.append(
                [f"{scen}: {var}{tag}", str(int(r.cells.iloc[0]))]
                + [f"{int(r.passed[c])}" if c in r.index else "" for c in lc]
            )
        out += [
            "",
            "Robustness layers (`results/ncap/layers.csv`; every standard-range cell with each "
            "perturbation; cells passing the calculator's criterion: +3 km/h and start -25 % not "
            "red, -2 km/h and heading same or better than the standard cell within 2 km/h; a "
            "layer earns 1/10 of the matrix's robustness points when all its cells pass, only "
            "with >= 50 % of the standard points; mirrored headings outside the points):",
            "",
            _table(["scenario: variant", "cells", *lc], lrows),
        ]
    layer_path = results_dir / "ncap" / "noise_layer.csv"
    if layer_path.exists():
        layer = pd.read_csv(layer_path)
        lc = [c for c in dict.fromkeys(layer.controller) if c != "none"]
        lrows = []
        for cell, g in layer.groupby("cell", sort=False):
            r = g.set_index("controller")
            lrows.append(
                [str(cell), str(int(r.runs.iloc[0]))]
                + [f"{100 * r.score_share[c]:.0f} %" if c in r.index else "" for c in lc]
            )
        out += [
            "",
            "Sensing-noise layer: the standard-range cells the robustness suite runs (CPNA 20 / "
            "60 km/h, CPFA 60, CPNCO 20 / 40, all at 50 %) under each perception cell of `make "
            "robustness`, mean cell score over cells and noise seeds (100 %: all green):",
            "",
            _table(["perception cell", "runs", *lc], lrows),
        ]
    fcw_path = results_dir / "ncap" / "fcw.csv"
    if fcw_path.exists():
        fc = pd.read_csv(fcw_path)
        frows = [
            [
                f"{_g(r.car_speed_kmh)} km/h, {_g(r.impact_pct)} %",
                f"{r.ttc_at_warning_s:.2f} s",
                str(r.fcw_colour),
                "avoids" if r.driver_avoids else f"hits at {_g(r.driver_impact_rel_kmh)} km/h",
            ]
            for r in fc.itertuples()
        ]
        out += [
            "",
            "FCW (IWB's Warning module, CPLA 50-80 km/h, `results/ncap/fcw.csv`; green when "
            "the warning comes at TTC >= 1.7 s; the protocol's driver reacts 1.2 s after it and "
            "brakes at 4 m/s^2):",
            "",
            _table(["cell", "TTC at the warning", "FCW", "warned driver"], frows),
        ]
    return "\n".join(out)


def _phantom(results_dir: Path) -> str:
    """Near-miss activations per controller and the TTC thresholds that brake at the kerb."""
    b = "phantom"
    df, ctrls = _ncap_summary(results_dir, b)
    nm = df[df.near_miss_valid.notna()]
    rows = []
    for scen, g in nm.groupby("scenario", sort=False):
        r = g.set_index("controller")
        cells = [
            f"{int(r.activations[c])} / {int(r.near_miss_valid[c])} "
            f"({r.mean_speed_loss_kmh[c]:.1f})"
            for c in ctrls
        ]
        rows.append([str(scen), *cells])
    kerb = nm[(nm.scenario == "nearmiss_kerb") & (nm.activations > 0)]
    ttc = [c[3:] for c in kerb.controller if c.startswith("ttc")]
    thr = f" ({' s and '.join(ttc)} s thresholds)" if ttc else ""
    text = (
        "IWB avoids every test with the smallest margins (it brakes as late as its prediction "
        "allows) and never brakes in a near miss; the TTC rules avoid every test but brake for a "
        f"pedestrian stopping at the kerb{thr}; the Autoware-style rule reacts only to "
        "pedestrians already in the corridor, so it misses fast far-side crossers and brakes for "
        "pedestrians that have just crossed ahead."
    )
    return _blocks(_table(["near miss", *ctrls], rows), text)


TRAFFIC_UNWARRANTED_PER_H = 2.0
"""Target: unwarranted activations per hour of driving with the route-aware prediction."""


def _traffic(results_dir: Path) -> str:
    """The real-traffic targets (measured, met or missed by how much) and the per-controller
    table of ``make traffic FULL=1`` (results/traffic/summary.csv)."""
    b = "traffic"
    df = _csv(results_dir, "traffic/summary.csv", b)
    md = _path(results_dir, "traffic/SUMMARY.md", b).read_text()
    suite = next((ln for ln in md.splitlines() if ln.startswith("Suite:")), "")
    df["where"] = df.network + " / " + df.ped_model

    def verdict(value: float, target: float) -> str:
        return "met" if value <= target else f"missed by {_g(value - target)}"

    rows = []
    for where, g in df.groupby("where", sort=True):
        r = g.set_index("controller")
        if "iwb_route" in r.index:
            u = float(r.unwarranted_per_h["iwb_route"])
            rows.append(
                [
                    f"unwarranted activations per hour, iwb_route, {where}",
                    f"<= {_g(TRAFFIC_UNWARRANTED_PER_H)}",
                    f"{_g(u)} ({int(r.unwarranted['iwb_route'])} in {r.hours['iwb_route']:.2f} h)",
                    verdict(u, TRAFFIC_UNWARRANTED_PER_H),
                ]
            )
        for c in ("iwb", "iwb_route"):
            if c in r.index:
                f = int(r.frontal_contacts[c])
                rows.append(
                    [
                        f"frontal contacts while moving, {c}, {where}",
                        "0",
                        f"{f} (all contacts while moving: {int(r.contacts_moving[c])}; "
                        f"unassisted: {int(r.contacts_moving['none'])})",
                        verdict(f, 0),
                    ]
                )
        if "none" in r.index:
            v = int(r.vehicle_collisions["none"])
            rows.append(
                [f"unassisted ego collisions with vehicles, {where}", "0", str(v), verdict(v, 0)]
            )
    clamped = int(df.clamped_steps.sum())
    rows.append(
        [
            "steps with a pedestrian estimate above the controller's bound (all runs)",
            "0",
            str(clamped),
            verdict(clamped, 0),
        ]
    )
    head = ["target", "goal", "measured", ""]
    per = []
    for where, g in df.groupby("where", sort=True):
        for _, r in g.iterrows():
            per.append(
                [
                    str(where),
                    str(r.controller),
                    f"{int(r.egos)} ({int(r.not_left)})",
                    f"{r.hours:.2f}",
                    str(int(r.activations)),
                    f"{int(r.unwarranted)} ({_g(float(r.unwarranted_per_h))}/h)",
                    f"{int(r.contacts_moving)} / {int(r.frontal_contacts)}",
                    _g(float(r.max_impact_kmh)),
                    str(int(r.vehicle_collisions)),
                    _g(float(r.time_lost_s_per_h)),
                ]
            )
    per_head = [
        "network / walkers",
        "controller",
        "egos (not left)",
        "hours",
        "activations",
        "unwarranted",
        "contacts / frontal",
        "max impact km/h",
        "vehicle collisions",
        "time lost s/h",
    ]
    return _blocks(
        f"{suite} Targets:",
        _table(head, rows),
        "Per controller (`results/traffic/summary.csv`, one row per ego in `egos.csv`):",
        _table(per_head, per),
    )


def _unit_number(unit: str, pattern: str, block: str) -> str:
    m = re.search(pattern, unit)
    if m is None:
        raise ReadmeError(f"generated:{block}: unit {unit!r} does not match {pattern!r}")
    return m.group(1)


def _bench(results_dir: Path) -> str:
    """Performance table from ``bench/bench.csv`` (targets: :data:`BENCH_TARGETS`)."""
    b = "bench"
    df = _csv(results_dir, "bench/bench.csv", b).set_index("metric")

    def v(name: str) -> float:
        if name not in df.index:
            raise ReadmeError(f"generated:{b}: metric {name} missing from bench/bench.csv")
        return float(df.value[name])

    def unit(name: str) -> str:
        v(name)
        return str(df.unit[name])

    def on(n: int) -> int:
        return round(v(f"predictor_numba_{n}ped_information_on"))

    run_s = _unit_number(unit("closed_loop_iwb_wall"), r"per (\S+) s run", b)
    grid = _unit_number(unit("batch_scenario1_1w_wall"), r"for (\d+) runs", b)
    rng = _unit_number(unit("intersection_iwb_in_range_median"), r"within (\S+) m", b)
    t = BENCH_TARGETS
    rows = [
        [
            "predictor, 1 pedestrian on a collision course (all 3 modules)",
            f"**{_us(v('predictor_numba_1ped_median'))} us** median "
            f"(p95 {round(v('predictor_numba_1ped_p95')):,})",
            f"{_us(v('predictor_numpy_1ped_median'))} us",
            t["predictor_1ped"],
        ],
        [
            f"predictor, 10 pedestrians ({on(10)} pass Information)",
            f"{_us(v('predictor_numba_10ped_median'))} us",
            f"{_us(v('predictor_numpy_10ped_median'))} us",
            "",
        ],
        [
            f"predictor, 100 pedestrians ({on(100)} pass Information, the rest culled)",
            f"**{_us(v('predictor_numba_100ped_median'))} us** "
            f"(p95 {round(v('predictor_numba_100ped_p95')):,})",
            f"{_us(v('predictor_numpy_100ped_median'))} us",
            t["predictor_100ped"],
        ],
        [
            f"closed loop, scenario-1 run of {run_s} s, IWB attached / detached",
            f"**{v('closed_loop_ratio'):.2f}x** (IWB run "
            f"{v('closed_loop_iwb_real_time_factor'):.0f}x faster than real time)",
            "",
            t["closed_loop"],
        ],
        [
            f"scenario-1 grid, {grid} runs",
            f"{v('batch_scenario1_1w_wall'):.1f} s with 1 worker, "
            f"**{v('batch_scenario1_2w_wall'):.1f} s with 2** "
            f"(speed-up {v('batch_speedup_2w'):.2f})",
            "",
            t["batch"],
        ],
        [
            "peak memory of a batch worker",
            f"{v('batch_worker_peak_rss'):.0f} MiB max RSS",
            "",
            "",
        ],
        [
            f"busy intersection: {round(v('intersection_iwb_walkers'))} SUMO walkers at the start "
            f"(median {round(v('intersection_iwb_in_range_median'))} within {rng} m), ego "
            "turning left, IWB every SUMO step",
            f"**{v('intersection_iwb_real_time_factor'):.1f}x faster than real time** "
            f"({v('intersection_none_real_time_factor'):.1f}x without IWB)",
            "",
            t["intersection"],
        ],
    ]
    if "iwb_robust_1ped_median" in df.index:
        rows.append(
            [
                "iwb_robust, 1 tracked pedestrian (bounds of a 100 ms / 0.3 m sensor), beside "
                "IWB on the same state",
                f"**{_us(v('iwb_robust_1ped_median'))} us** (IWB "
                f"{_us(v('iwb_1ped_median'))} us, "
                f"{v('iwb_robust_1ped_median') / v('iwb_1ped_median'):.2f}x)",
                "",
                t["robust_1ped"],
            ]
        )
        for label in ("straight", "turn"):
            rows.append(
                [
                    f"collision probability, 512 draws, {label} prediction",
                    f"**{_us(v(f'collision_probability_{label}_median'))} us** per "
                    f"pedestrian-step (p {v(f'collision_probability_{label}_value'):.3f}, "
                    f"{v(f'collision_probability_{label}_mc_diff'):.3f} from 10^4-sample MC)",
                    "",
                    t["probability"],
                ]
            )
    head = ["figure", "compiled kernels (default)", 'pure numpy (`kernel = "numpy"`)', "target"]
    return _table(head, rows)


def _other(results_dir: Path) -> str:
    """Soundness escape counts and the SUMO-free point-mass demo."""
    b = "other"
    snd = _csv(results_dir, "soundness/summary.csv", b).set_index("mode")
    pm = _csv(results_dir, "pointmass/scenario1_pointmass.csv", b)
    rows = []
    for mode, label, what in (
        ("sound", "sound region", "colliding pairs"),
        ("thesis", "thesis polygons", "pairs"),
    ):
        if mode not in snd.index:
            raise ReadmeError(f"generated:{b}: mode {mode} missing from soundness/summary.csv")
        r = snd.loc[mode]
        esc = int(r.escapes)
        share = f" ({esc / int(r.pairs) * 100:.2f} %)" if esc else ""
        rows.append(
            [
                f"`make soundness`, {label}",
                f"{int(r.pairs):,} {what}: **{esc:,}** escapes{share}, "
                f"{int(r.slice_escapes):,} k*-slice escapes",
            ]
        )
    rob_path = results_dir / "soundness" / "robust.csv"
    if rob_path.is_file():
        rob = pd.read_csv(rob_path).set_index("mode")
        for mode, label in (
            ("robust", "robust region on late, noisy observations"),
            ("sound_on_observations", "plain sound region, same observations"),
        ):
            r = rob.loc[mode]
            rows.append(
                [
                    f"`make soundness`, {label}",
                    f"{int(r.pairs):,} colliding pairs: **{int(r.escapes):,}** escapes, "
                    f"{int(r.slice_escapes):,} k*-slice escapes",
                ]
            )
    rows.append(
        [
            "power of the soundness check",
            "sampled contacts come within millimetres of the sound k*-slice boundary, and the "
            "region shrunk slightly is caught (a test)",
        ]
    )
    iwb, none = pm[pm.controller == "iwb"], pm[pm.controller == "none"]
    lo, hi = iwb.loc[iwb.min_distance_m.idxmin()], iwb.loc[iwb.min_distance_m.idxmax()]
    rows.append(
        [
            f"`make demo` (point mass, {len(iwb)} cases)",
            f"contacts: {int(iwb.contact.sum())} with IWB, {int(none.contact.sum())} "
            f"without; min distance {lo.min_distance_m:.2f} m ({_g(lo.v_car_kmh)} km/h) to "
            f"{hi.min_distance_m:.2f} m ({_g(hi.v_car_kmh)} km/h, {_g(hi.v_ped_mps)} m/s "
            "pedestrian)",
        ]
    )
    return _table(["what", "figure"], rows)


ROBUST_CALIBRATION_TOL = 0.05
"""The collision probability's calibration target: |contact fraction - p| per bin."""
ROBUST_MIN_BIN_STEPS = 200
"""Reliability bins with fewer steps are shown but not judged."""


def _robustness(results_dir: Path) -> str:
    """``make robustness``: the targets (iwb_robust inside the envelope, the breakdown of
    every controller, the calibration of the collision probability) and the headline table
    (avoided % and phantom activations per perception cell and controller)."""
    b = "robustness"
    sm = _csv(results_dir, "robustness/summary.csv", b)
    brk = _csv(results_dir, "robustness/breakdown.csv", b)
    rel = _csv(results_dir, "robustness/reliability.csv", b)
    runs = _csv(results_dir, "robustness/runs.csv", b)
    from iwb.experiments.robustness import TARGET_CELLS

    tgt = sm[sm.cell.isin(TARGET_CELLS) & (sm.controller == "iwb_robust")]
    col, acc = int(tgt.collisions.sum()), int(tgt.accident_runs.sum())
    ph, nm = int(tgt.phantom_activations.sum()), int(tgt.near_miss_runs.sum())

    def verdict(ok: bool, miss: str) -> str:
        return "met" if ok else f"missed: {miss}"

    rows = [
        [
            "iwb_robust collisions, latency <= 100 ms, sigma <= 0.3 m, 20 Hz",
            "0",
            f"{col} of {acc} accident runs",
            verdict(col == 0, f"{col} collisions"),
        ],
        [
            "iwb_robust activations on valid near misses, same cells",
            "0",
            f"{ph} of {nm} runs",
            verdict(ph == 0, f"{ph} activations"),
        ],
    ]
    cal = rel[rel.population == "calibration"]
    judged = cal[cal.steps >= ROBUST_MIN_BIN_STEPS].dropna(subset=["mean_p"])
    gap = (judged.contact_fraction - judged.mean_p).abs()
    worst = judged.loc[gap.idxmax()] if len(judged) else None
    if worst is not None:
        g = float(gap.max())
        rows.append(
            [
                "collision probability calibrated (constant-velocity pedestrians, bins with "
                f">= {ROBUST_MIN_BIN_STEPS} steps)",
                f"+-{_g(ROBUST_CALIBRATION_TOL)}",
                f"worst bin {worst.bin}: p {worst.mean_p:.3f}, contact fraction "
                f"{worst.contact_fraction:.3f} ({int(worst.steps):,} steps)",
                verdict(g <= ROBUST_CALIBRATION_TOL, f"{g:.3f} off"),
            ]
        )
    for _, r in brk.iterrows():
        lat = r.first_latency_with_collision_ms
        sig = r.first_sigma_with_collision_m
        rows.append(
            [
                f"{r.controller}: smallest latency / sigma with a collision",
                "",
                f"latency: {'none up to 300 ms' if pd.isna(lat) else f'{_g(lat)} ms'}; "
                f"sigma: {'none up to 0.5 m' if pd.isna(sig) else f'{_g(sig)} m'}",
                "",
            ]
        )
    out = [_table(["target", "goal", "measured", ""], rows), ""]
    ctrls = [c for c in dict.fromkeys(sm.controller) if c != "none"]
    head = ["cell", "source", "latency", "sigma", "rate", "p_det", *ctrls]
    table = []
    for cell, g in sm.groupby("cell", sort=False):
        r0 = g.iloc[0]
        by = g.set_index("controller")
        cells = [
            f"{by.avoided_pct[c]:g} % ({int(by.phantom_activations[c])})" if c in by.index else ""
            for c in ctrls
        ]
        table.append(
            [
                str(cell),
                str(r0.source),
                f"{_g(r0.latency_ms)} ms",
                f"{_g(r0.sigma_m)} m",
                f"{_g(r0.rate_hz)} Hz",
                _g(r0.p_detect),
                *cells,
            ]
        )
    seeds = int(runs.noise_seed.max())
    n_acc = int(sm.accident_runs.max())
    n_nm = int(sm.near_miss_runs.max())
    out.append(
        f"Accident runs avoided (activations on valid near misses), {len(runs):,} SUMO runs, "
        f"up to {n_acc} accident and {n_nm} valid near-miss runs per cell and controller "
        f"({seeds} noise seeds per noisy cell):"
    )
    out += ["", _table(head, table)]
    return "\n".join(out)


def _fleet(results_dir: Path) -> str:
    """The penetration study (``make fleet``, results/fleet/levels.csv and sims.csv): the
    contact targets and the per-level table; the scale figures from bench/bench.csv when
    ``make bench`` measured them."""
    from iwb.experiments import fleet as study

    b = "fleet"
    lv = _csv(results_dir, "fleet/levels.csv", b)
    sims = _csv(results_dir, "fleet/sims.csv", b)
    md = _path(results_dir, "fleet/SUMMARY.md", b).read_text()
    head_line = next((ln for ln in md.splitlines() if ln.startswith("Study:")), "")
    rows = []
    for net, g in lv.groupby("network", sort=True):
        g = g.sort_values("penetration")
        m = g.contacts_per_1000vkm_mean.to_numpy()
        hi = g.contacts_per_1000vkm_max.to_numpy()
        rises = [
            f"{100 * a:g} -> {100 * c:g} %"
            for a, c, x, y, top in zip(
                g.penetration[:-1], g.penetration[1:], m[:-1], m[1:], hi[:-1], strict=True
            )
            if y > x and y > top
        ]
        zero = g[g.penetration == 0.0].iloc[0]
        full = g.iloc[-1]
        rows.append(
            [
                f"contacts while moving fall with penetration, {net}",
                "monotonic within the seed spread",
                f"{_g(zero.contacts_per_1000vkm_mean)} -> {_g(full.contacts_per_1000vkm_mean)} "
                f"per 1000 vkm ({int(zero.contacts_moving)} -> {int(full.contacts_moving)} "
                f"contacts, 0 -> {100 * full.penetration:g} %)",
                "no contacts at any level in this window (nothing to fall)"
                if not g.contacts_moving.any()
                else "met"
                if not rises
                else "missed: rises " + ", ".join(rises),
            ]
        )
    bench = results_dir / "bench" / "bench.csv"
    if bench.exists():
        bf = pd.read_csv(bench).set_index("metric")
        for net, pct in (("intersection", "100pct"), ("braunschweig", "25pct")):
            key = f"fleet_{net}_{pct}_overhead"
            if key in bf.index:
                over = float(bf.value[key])
                bare = float(bf.value[f"fleet_{net}_bare_step"])
                iwb = float(bf.value[f"fleet_{net}_{pct}_iwb_step"])
                ssm = float(bf.value[f"fleet_{net}_{pct}_ssm_step"])
                n_eq = float(bf.value[f"fleet_{net}_{pct}_equipped"])
                n_p = float(bf.value[f"fleet_{net}_persons"])
                rows.append(
                    [
                        f"IWB's cost over bare SUMO, {net}, {pct[:-3]} % equipped "
                        f"({n_eq:.0f} equipped cars, {n_p:.0f} persons on average; make bench)",
                        f"<= +{_g(FLEET_OVERHEAD_PCT)} %",
                        f"+{over:.0f} % ({bare:.2f} -> {iwb:.2f} ms per step; with the SSM "
                        f"{ssm:.2f} ms)",
                        "met" if over <= FLEET_OVERHEAD_PCT else "missed",
                    ]
                )
    n_fail = md.count("\n- ")
    return _blocks(
        f"{head_line} {len(sims)} simulations ({n_fail} failed). Targets:",
        _table(["target", "goal", "measured", ""], rows),
        "Per level (`results/fleet/levels.csv`; per simulation in `sims.csv`):",
        "\n".join(study.level_table_markdown(lv)),
    )


def _doe(results_dir: Path) -> str:
    """The design-of-experiments study (doe/): sizes, outcome and sensitivity indices."""
    b = "doe"
    man = _json(results_dir, "doe/manifest.json", b)
    lhs = _csv(results_dir, "doe/lhs.csv", b)
    idx = _csv(results_dir, "doe/indices.csv", b)
    ok = lhs[lhs.status == "ok"]
    hit = ok[ok.collision == 1]
    head = (
        f"Latin hypercube of {man['lhs_runs']:,} runs and a Saltelli design of N = "
        f"{man['sobol_n']} ({man['sobol_runs']:,} distinct runs), seed {man['seed']} "
        f"(`results/doe/`). LHS: {len(ok):,} runs ok, {len(lhs) - len(ok)} failed; IWB "
        f"collides in {len(hit):,} ({len(hit) / max(len(ok), 1):.1%}; impact speed median "
        f"{hit.impact_speed_kmh.median():.1f}, max {hit.impact_speed_kmh.max():.1f} km/h; "
        f"{int((hit.min_distance_run_m > -0.01).sum()):,} of them grazes, overlap < 1 cm), "
        f"contacts {int(ok.contact.sum()):,}. Indices (RBD-FAST S1 and delta from the LHS, "
        "Sobol S1 / ST +- 95 % from the Saltelli design):"
    )
    rows = []
    for (out, f), g in idx.groupby(["output", "factor"], sort=False):
        fast = g[g.method == "rbd_fast"].iloc[0]
        sob = g[g.method == "sobol"].iloc[0]
        rows.append(
            [
                str(out),
                str(f),
                f"{fast.S1:.3f}",
                "" if pd.isna(fast.delta) else f"{fast.delta:.3f}",
                f"{sob.S1:.3f} +- {sob.S1_conf:.3f}",
                f"{sob.ST:.3f} +- {sob.ST_conf:.3f}",
            ]
        )
    sob = idx[idx.method == "sobol"]
    loose = sob[(sob.ST_conf > sob.ST.abs()) | (sob.S1_conf > sob.S1.abs())]
    loose_outputs = sorted(set(loose.output))
    tail = (
        "Sobol estimates whose 95 % interval is wider than the estimate itself are not resolved "
        f"at N = {man['sobol_n']}: {len(loose)} of {len(sob)}"
        + (f" (outputs: {', '.join(loose_outputs)})" if loose_outputs else "")
        + ". An output that is 0 in most runs (the impact speed) needs the moment-independent "
        "delta, or a much larger N."
    )
    return _blocks(
        head,
        _table(["output", "factor", "RBD-FAST S1", "delta", "Sobol S1", "Sobol ST"], rows),
        tail,
    )


def _falsify(results_dir: Path) -> str:
    """The falsification study (falsify/): both methods' worst and the explained cases."""
    b = "falsify"
    man = _json(results_dir, "falsify/manifest.json", b)
    worst = _csv(results_dir, "falsify/worst.csv", b)
    rows = []
    best = {}
    for method in ("tpe", "random"):
        t = _csv(results_dir, f"falsify/{method}.csv", b)
        ok = t[t.status == "ok"]
        top = float(ok.badness.max())
        best[method] = top
        at = int((ok.badness.cummax() >= top).to_numpy().argmax()) + 1
        w = worst[(worst.method == method) & (worst["rank"] == 1)].iloc[0]
        rows.append(
            [
                "optuna TPE" if method == "tpe" else "random",
                f"{len(ok):,}",
                f"{int(ok.collision.sum()):,}",
                f"{top:.2f}",
                f"{at:,}",
                str(w.verdict),
            ]
        )
    met = best["tpe"] >= best["random"]
    verdicts = worst[worst.collision == 1].verdict.map(
        lambda v: str(v).split(":")[0].split(" (")[0]
    )
    counts = ", ".join(f"{n} {v}" for v, n in verdicts.value_counts().sort_index().items())
    wrows = [
        [
            f"[{r.case}](falsify/cases/{r.case}.toml)",
            f"{_g(r.car_speed_kmh)} km/h, {_g(r.ped_speed_mps)} m/s {r.ped_side}",
            f"{_g(r.change_ttc_s)} s before: {_g(r.change_speed_mps)} m/s, "
            f"{_g(r.change_angle_deg)} deg",
            f"{r.impact_speed_kmh:.1f}" if r.collision else f"miss {r.min_distance_run_m:.2f} m",
            f"{r.best_onset_impact_kmh:.1f}" if pd.notna(r.best_onset_impact_kmh) else "",
            str(r.verdict),
        ]
        for r in worst[worst["rank"] <= 3].itertuples()
    ]
    return _blocks(
        f"Budget {man['budget']:,} runs per method, seed {man['seed']} (`results/falsify/`). "
        f"Target (the search finds a case at least as bad as the worst of the random runs): "
        f"**{'met' if met else 'missed'}** ({best['tpe']:.2f} vs {best['random']:.2f}; badness = "
        "impact speed km/h if hit, else minus the min distance m):",
        _table(
            ["method", "runs ok", "collisions", "worst badness", "found at run", "verdict"], rows
        ),
        f"The three worst per method (all {len(worst)} in `worst.csv`; of its collisions: "
        f"{counts}). Best onset: the lowest impact speed of full braking from any onset on a "
        "0.2 s grid (0: some onset avoids it):",
        _table(
            [
                "case",
                "car, pedestrian",
                "sudden change",
                "IWB impact km/h",
                "best onset km/h",
                "verdict",
            ],
            wrows,
        ),
    )


def _margin(results_dir: Path) -> str:
    """The straight-road margin study (falsify/margin.csv)."""
    m = _csv(results_dir, "falsify/margin.csv", "margin")
    groups = list(dict.fromkeys(m.group))
    margins = sorted(set(m.margin_m))
    rows = []
    for g in groups:
        by = m[m.group == g].set_index("margin_m")
        n = int(by.runs.iloc[0])
        if g == "near misses":
            cells = [f"{int(by.activations[x])} activations" for x in margins]
        else:
            cells = [
                f"{int(by.collisions[x])} hit ({by.mean_impact_kmh[x]:.1f} km/h)" for x in margins
            ]
        rows.append([f"{g} ({n})", *cells])
    return _blocks(
        _table(["runs", *[f"m_straight_m = {_g(x)} m" for x in margins]], rows),
        "`make margin`, `results/falsify/margin.csv`: the same cases with IWB and the profile's "
        "straight-road margin (0: the thesis's model, the committed results); collisions and "
        "their mean impact speed, and brake activations on all Euro NCAP near-miss cases "
        "(valid or not: the phantom-braking table counts only those the unassisted car passes "
        "at >= 0.5 m).",
    )


BLOCKS: dict[str, Callable[[Path], str]] = {
    "validation": _validation,
    "calibration": _calibration,
    "ncap": _ncap,
    "ncap-points": _ncap_points,
    "phantom": _phantom,
    "traffic": _traffic,
    "robustness": _robustness,
    "fleet": _fleet,
    "doe": _doe,
    "falsify": _falsify,
    "margin": _margin,
    "bench": _bench,
    "other": _other,
}
"""The blocks of results/README.md, in the template's order."""


# --------------------------------------------------------------------------- headline

RESULTS_README = "results/README.md"
"""Where the README's headline links point (relative to the repository root)."""


def slug(heading: str) -> str:
    """GitHub's anchor of a markdown heading (lower case, punctuation dropped, spaces -> -)."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lstrip("#").strip().lower())
    return text.replace(" ", "-")


def _section(title: str) -> str:
    """A link to the results/README.md section whose heading starts with ``title``."""
    for line in RESULTS_TEMPLATE.read_text(encoding="utf-8").splitlines():
        if line.startswith("#") and line.lstrip("#").strip().startswith(title):
            return f"[{title}]({RESULTS_README}#{slug(line)})"
    raise ReadmeError(f"generated:headline: no section {title!r} in {RESULTS_TEMPLATE}")


def _headline(results_dir: Path) -> str:
    """A few figures per study, each linked to its full section of results/README.md."""
    b = "headline"
    rows: list[list[str]] = []
    val = _section("Validation")
    for rel, what in (
        ("scenario1_min_distance.csv", "scenario 1, straight road"),
        ("sudden_changes.csv", "sudden changes (thesis 4.2)"),
        ("scenario2_min_distance.csv", "scenario 2, curves"),
    ):
        df = _csv(results_dir, rel, b)
        rows.append(
            [
                f"collisions without -> with IWB, {what}",
                "{}/{}".format(*_collisions(df, "none"))
                + " -> **{}/{}**".format(*_collisions(df, "iwb")),
                val,
            ]
        )
    pts = _csv(results_dir, "ncap/points.csv", b)
    tot = pts[pts.matrix == "total"]
    rob = "robustness_points" in tot.columns

    def points(r: Any) -> float:
        return float(r.standard_points + r.extended_points + (r.robustness_points if rob else 0))

    r0 = tot.iloc[0]
    avail = float(r0.standard_max + r0.extended_max)
    sim = avail + float(r0.robustness_simulable_max if rob else 0)
    full = avail + float(r0.robustness_max if rob else 0)
    rows.append(
        [
            "Euro NCAP 2026 points (standard + extended + robustness), of "
            f"{sim:.3g} simulable ({full:.3g} in the protocol)",
            ", ".join(f"{r.controller} {points(r):.3g}" for r in tot.itertuples()),
            _section("Euro NCAP 2026 points"),
        ]
    )
    summ = _csv(results_dir, "ncap/summary.csv", b)
    nm = summ[summ.near_miss_valid.notna()]
    by = nm.groupby("controller", sort=False)[["activations", "near_miss_valid"]].sum()
    rows.append(
        [
            "brake activations on valid near misses (phantom braking)",
            ", ".join(
                f"{c} {int(r.activations)}/{int(r.near_miss_valid)}"
                for c, r in by.iterrows()
                if c != "none"
            ),
            _section("Phantom braking"),
        ]
    )
    tr = _csv(results_dir, "traffic/summary.csv", b)
    tr["where"] = tr.network + " / " + tr.ped_model
    cells = []
    for where, g in tr.groupby("where", sort=True):
        r = g.set_index("controller").frontal_contacts
        cells.append(
            f"{where} {' / '.join(str(int(r[c])) for c in ('iwb', 'iwb_route', 'none') if c in r)}"
        )
    rows.append(
        [
            "real SUMO traffic: frontal contacts while moving, iwb / iwb_route / unassisted",
            "; ".join(cells),
            _section("Real SUMO traffic"),
        ]
    )
    lv = _csv(results_dir, "fleet/levels.csv", b)
    fl = []
    for net, g in lv.groupby("network", sort=True):
        g = g.sort_values("penetration")
        lo, hi = g.iloc[0], g.iloc[-1]
        fl.append(f"{net} {int(lo.contacts_moving)} -> {int(hi.contacts_moving)}")
    rows.append(
        [
            "fleet: contacts while moving, no car -> every car equipped (sum over seeds)",
            "; ".join(fl),
            _section("Fleets"),
        ]
    )
    sm = _csv(results_dir, "robustness/summary.csv", b)
    from iwb.experiments.robustness import TARGET_CELLS

    tgt = sm[sm.cell.isin(TARGET_CELLS) & (sm.controller == "iwb_robust")]
    rows.append(
        [
            "iwb_robust collisions, sensor latency <= 100 ms, sigma <= 0.3 m",
            f"{int(tgt.collisions.sum())} of {int(tgt.accident_runs.sum())} accident runs",
            _section("Imperfect knowledge"),
        ]
    )
    snd = _csv(results_dir, "soundness/summary.csv", b).set_index("mode")
    if "sound" not in snd.index:
        raise ReadmeError(f"generated:{b}: mode sound missing from soundness/summary.csv")
    s = snd.loc["sound"]
    rows.append(
        [
            "sound Information region: colliding pairs it misses",
            f"{int(s.escapes):,} of {int(s.pairs):,}",
            _section("Other measurements"),
        ]
    )
    bench = _csv(results_dir, "bench/bench.csv", b).set_index("metric")
    if "predictor_numba_100ped_median" in bench.index:
        rows.append(
            [
                "predictor, 100 pedestrians, median per step",
                f"{_us(float(bench.value['predictor_numba_100ped_median']))} us "
                f"(target {BENCH_TARGETS['predictor_100ped']})",
                _section("Performance"),
            ]
        )
    return _table(["result", "figure", "details"], rows)


README_BLOCKS: dict[str, Callable[[Path], str]] = {"headline": _headline}
"""The blocks of the top-level README.md."""


# --------------------------------------------------------------------------- files

RESULTS_TEMPLATE = Path(__file__).with_name("results_template.md")
"""The prose of results/README.md, with an empty marked block for every entry of BLOCKS."""

RESULTS_HEADER = """\
# Results

<!-- Generated by `python -m iwb.experiments.readme` (`make readme`) from the files in this
folder and iwb/experiments/results_template.md: edit those, not this file. -->

This file is generated in full: every figure below is read from the committed tables in this
folder, and `tests/test_readme.py` fails when it and the tables disagree. The top-level
[README](../README.md) shows the headline figures; how to run things is in
[docs/usage.md](../docs/usage.md).
"""


def render_blocks(results_dir: Path) -> dict[str, str]:
    """Markdown of every generated block of both files (name -> text without markers).

    Raises :class:`ReadmeError` naming the block if a results file is missing."""
    fns = {**BLOCKS, **README_BLOCKS}
    return {name: fn(Path(results_dir)) for name, fn in fns.items()}


def _marker(kind: str, name: str) -> str:
    return f"<!-- {kind} generated:{name} -->"


def apply_blocks(text: str, blocks: dict[str, str], where: str = "README.md") -> str:
    """``text`` with each marked block's body replaced by ``blocks[name]``."""
    found = set(re.findall(r"<!-- (?:BEGIN|END) generated:([\w-]+) -->", text))
    unknown = sorted(found - set(blocks))
    if unknown:
        raise ReadmeError(f"{where}: unknown generated block {unknown[0]!r}")
    for name, body in blocks.items():
        begin, end = _marker("BEGIN", name), _marker("END", name)
        for m in (begin, end):
            if text.count(m) != 1:
                what = "missing" if m not in text else "repeated"
                raise ReadmeError(f"{where}: block {name!r}: marker {m!r} {what}")
        i, j = text.index(begin) + len(begin), text.index(end)
        if j < i:
            raise ReadmeError(f"{where}: block {name!r}: END marker before BEGIN")
        text = text[:i] + "\n" + body.rstrip("\n") + "\n" + text[j:]
    return text


def render_results_readme(results_dir: Path, template: Path = RESULTS_TEMPLATE) -> str:
    """The whole of results/README.md: the header, then the template with its blocks filled."""
    if not template.is_file():
        raise ReadmeError(f"{template}: no such file")
    fns = {name: BLOCKS[name] for name in BLOCKS}
    body = apply_blocks(
        template.read_text(encoding="utf-8"),
        {name: fn(Path(results_dir)) for name, fn in fns.items()},
        where=str(template),
    )
    return RESULTS_HEADER + "\n" + body.rstrip("\n") + "\n"


def _write_if_changed(path: Path, new: str, check: bool) -> bool:
    old = path.read_text(encoding="utf-8") if path.is_file() else None
    if new == old:
        return False
    if not check:
        with path.open("w", encoding="utf-8", newline="\n") as fh:
            fh.write(new)
    return True


def update_readme(readme: Path, results_dir: Path, check: bool = False) -> bool:
    """Rewrite the generated (headline) blocks of ``readme`` from ``results_dir``; with
    ``check`` only compare. Returns whether the file changed (or would change)."""
    readme = Path(readme)
    if not readme.is_file():
        raise ReadmeError(f"{readme}: no such file")
    old = readme.read_text(encoding="utf-8")
    blocks = {name: fn(Path(results_dir)) for name, fn in README_BLOCKS.items()}
    return _write_if_changed(readme, apply_blocks(old, blocks, where=str(readme)), check)


def update_results_readme(
    path: Path, results_dir: Path, check: bool = False, template: Path = RESULTS_TEMPLATE
) -> bool:
    """Write ``path`` (results/README.md) in full from ``results_dir``; with ``check`` only
    compare. Returns whether the file changed (or would change)."""
    return _write_if_changed(Path(path), render_results_readme(results_dir, template), check)


def main(argv: Sequence[str] | None = None) -> int:
    """CLI: rewrite README.md's headline block and results/README.md; ``--check`` exits 1 if
    either is stale."""
    ap = argparse.ArgumentParser(prog="python -m iwb.experiments.readme", description=main.__doc__)
    ap.add_argument("--check", action="store_true", help="only check, exit 1 if stale")
    ap.add_argument("--readme", type=Path, default=Path("README.md"))
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument("--results-readme", type=Path, default=None, help="default: RESULTS/README.md")
    args = ap.parse_args(argv)
    res_readme = args.results_readme or args.results / "README.md"
    try:
        stale = {
            args.readme: update_readme(args.readme, args.results, check=args.check),
            res_readme: update_results_readme(res_readme, args.results, check=args.check),
        }
    except ReadmeError as e:
        print(f"error: {e}", file=sys.stderr)
        raise SystemExit(2) from None
    for path, changed in stale.items():
        if args.check and changed:
            print(f"{path} is stale: run `make readme`", file=sys.stderr)
        else:
            print(f"{path}: {'updated' if changed else 'up to date'}")
    return 1 if args.check and any(stale.values()) else 0


if __name__ == "__main__":
    raise SystemExit(main())
