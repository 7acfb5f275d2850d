"""Plots of the results tables (they read only the CSVs). Matplotlib, Agg backend, PNG."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure

from iwb.batch import RUN_TABLE
from iwb.experiments import (
    THESIS_BRAKING_M,
    calibration,
    doe,
    falsify,
    fleet,
    ncap,
    ncap_points,
    traffic_report,
    validation,
)


def _save(fig: Figure, path: Path) -> None:
    fig.tight_layout()
    # No timestamps in the file: same data, same bytes.
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def scenario1_plot(table: Path, out: Path) -> None:
    """Like thesis Fig. 4.3: IWB's minimum distance during braking vs car speed, one series
    per pedestrian speed, near and far side; the thesis's 10 %-of-d_b bound."""
    df = RUN_TABLE.read(table)
    df = df[(df["controller"] == "iwb") & (df["status"] == "ok")]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    speeds = sorted(df["ped_speed_mps"].unique())
    cmap = plt.get_cmap("viridis")
    for (vp, side), g in df.groupby(["ped_speed_mps", "ped_side"]):
        ax.plot(
            g["car_speed_kmh"],
            g["min_distance_m"],
            marker="o" if side == "right" else "s",
            linestyle="-" if side == "right" else ":",
            color=cmap(speeds.index(vp) / max(len(speeds) - 1, 1)),
            label=f"{vp:g} m/s, {'near' if side == 'right' else 'far'}",
            markersize=4,
        )
    vs = sorted(THESIS_BRAKING_M)
    ax.plot(vs, [0.1 * THESIS_BRAKING_M[v] for v in vs], "k--", label="thesis bound 0.1 d_b")
    ax.axhline(0.0, color="red", linewidth=0.8)
    ax.set_xlabel("car speed [km/h]")
    ax.set_ylabel("minimum distance during braking [m]")
    ax.set_title("Scenario 1 (SUMO): pedestrian crossing a straight road")
    ax.legend(fontsize=6, ncol=3)
    ax.grid(alpha=0.3)
    _save(fig, out)


def scenario2_plot(table: Path, out: Path) -> None:
    """Like thesis Fig. 4.5: minimum distance vs radius, one series per car speed."""
    df = RUN_TABLE.read(table)
    df = df[(df["controller"] == "iwb") & (df["status"] == "ok")]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    speeds = sorted(df["car_speed_kmh"].unique())
    cmap = plt.get_cmap("plasma")
    for (v, side), g in df.groupby(["car_speed_kmh", "ped_side"]):
        ax.plot(
            g["radius_m"],
            g["min_distance_m"],
            marker="o" if side == "right" else "s",
            linestyle="-" if side == "right" else ":",
            color=cmap(0.85 * speeds.index(v) / max(len(speeds) - 1, 1)),
            label=f"{v:g} km/h, {'inside' if side == 'right' else 'outside'}",
            markersize=4,
        )
    ax.axhline(0.0, color="red", linewidth=0.8)
    ax.set_xlabel("curve radius [m]")
    ax.set_ylabel("minimum distance during braking [m]")
    ax.set_title("Scenario 2 (SUMO): pedestrian 1 m/s crossing a curve")
    ax.legend(fontsize=6, ncol=2)
    ax.grid(alpha=0.3)
    _save(fig, out)


def sudden_plot(table: Path, out: Path) -> None:
    """Impact speed without a system vs with IWB, per case; unavoidable cases marked."""
    df = validation.COMPARISON_TABLE.read(table)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for unav, g in df.groupby("unavoidable"):
        ax.scatter(
            g["impact_speed_kmh_none"],
            g["impact_speed_kmh_iwb"],
            marker="x" if unav else "o",
            label="physically unavoidable" if unav else "avoidable",
            alpha=0.7,
        )
    top = max(float(df["impact_speed_kmh_none"].max()), 1.0)
    ax.plot([0, top], [0, top], "k:", linewidth=0.8)
    ax.set_xlabel("impact speed without a system [km/h]")
    ax.set_ylabel("impact speed with IWB [km/h]")
    ax.set_title("Sudden changes of pedestrian speed/direction")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    _save(fig, out)


def validation_plots(out_dir: Path) -> None:
    pairs = (
        ("scenario1_min_distance.csv", "scenario1_min_distance.png", scenario1_plot),
        ("scenario2_min_distance.csv", "scenario2_min_distance.png", scenario2_plot),
        ("sudden_changes_comparison.csv", "sudden_changes.png", sudden_plot),
    )
    for table, png, fn in pairs:
        if (out_dir / table).exists():
            fn(out_dir / table, out_dir / png)


def calibration_plot(out_dir: Path) -> None:
    """Left: braking deceleration vs speed, SUMO vs thesis Table 3.1 and the cubic fit. Right:
    gamma_c vs steering angle per speed with the per-speed lines."""
    straight = calibration.STRAIGHT_TABLE.read(out_dir / "braking_straight.csv")
    curves = calibration.CURVE_TABLE.read(out_dir / "braking_curve.csv")
    slopes = calibration.SLOPES_TABLE.read(out_dir / "curve_slopes.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(straight["speed_kmh"], straight["decel_mps2"], "o-", label="SUMO ego")
    a.plot(straight["speed_kmh"], straight["thesis_decel_mps2"], "s--", label="thesis Table 3.1")
    a.plot(straight["speed_kmh"], straight["fit_decel_mps2"], ":", label="cubic fit")
    a.set_xlabel("speed [km/h]")
    a.set_ylabel("|a_b| = v^2 / (2 d_b) [m/s^2]")
    a.set_title("Straight braking")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    for v, g in curves.groupby("speed_kmh"):
        line = b.plot(g["delta_rad"], g["gamma_c"], "o", label=f"{v:g} km/h")[0]
        slope = float(slopes.loc[slopes["speed_kmh"] == v, "slope_per_rad"].iloc[0])
        xs = [0.0, float(g["delta_rad"].max())]
        b.plot(xs, [1.0 + slope * x for x in xs], "-", color=line.get_color(), linewidth=0.8)
    b.set_xlabel("steering angle delta(R) [rad]")
    b.set_ylabel("gamma_c = d_b,curve / d_b,straight")
    b.set_title("Curve braking")
    b.legend(fontsize=8)
    b.grid(alpha=0.3)
    _save(fig, out_dir / "calibration.png")


def ncap_plot(summary_csv: Path, out: Path) -> None:
    """Left: avoided % per Euro NCAP scenario and controller; right: near-miss activations."""
    df = ncap.SUMMARY_TABLE.read(summary_csv)
    near = df["near_miss_valid"].notna() & (df["near_miss_valid"].astype(str) != "")
    tests, misses = df[~near], df[near]
    ctrls = list(dict.fromkeys(df["controller"]))
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [3, 1]})
    scen = list(dict.fromkeys(tests["scenario"]))
    width = 0.8 / max(len(ctrls), 1)
    for i, c in enumerate(ctrls):
        g = tests[tests["controller"] == c].set_index("scenario")
        a.bar(
            [j + i * width for j in range(len(scen))],
            [float(g.loc[s, "avoided_pct"]) if s in g.index else 0.0 for s in scen],
            width,
            label=c,
        )
    a.set_xticks([j + 0.4 - width / 2 for j in range(len(scen))], scen, rotation=20)
    a.set_ylabel("tests avoided [%]")
    a.set_title("Euro NCAP pedestrian scenarios (SUMO)")
    a.legend(fontsize=7, ncol=3)
    a.grid(alpha=0.3, axis="y")
    acts = misses.groupby("controller")["activations"].sum()
    b.bar(range(len(ctrls)), [float(acts.get(c, 0)) for c in ctrls], color="tab:red")
    b.set_xticks(range(len(ctrls)), ctrls, rotation=30)
    b.set_ylabel("brake activations")
    b.set_title("Near misses (phantom braking)")
    b.grid(alpha=0.3, axis="y")
    _save(fig, out)


def traffic_plot(summary_csv: Path, out: Path) -> None:
    """Per network / walkers and controller (``make traffic``): unwarranted activations per
    hour of driving and contacts while moving with the default attentive driver knowing the
    truth (hatched: with onboard sensing), and contacts with the stress test's
    pedestrian-blind driver (the unassisted twin is ``none``)."""
    df = traffic_report.SUMMARY_TABLE.read(summary_csv)
    df["where"] = df["network"] + " / " + df["ped_model"]
    ctrls = list(dict.fromkeys(df["controller"]))
    places = list(dict.fromkeys(df["where"]))
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.5))
    width = 0.8 / max(len(ctrls), 1)
    panels = (
        (axes[0], "unwarranted_per_h", "attentive", "unwarranted activations per hour"),
        (axes[1], "contacts_moving", "attentive", "contacts while moving"),
        (axes[2], "contacts_moving", "pedestrian_blind", "contacts while moving"),
    )
    for ax, col, driver, label in panels:
        for knowledge, hatch in (("truth", ""), ("onboard", "//")):
            sel = df[(df["driver"] == driver) & (df["knowledge"] == knowledge)]
            for i, c in enumerate(ctrls):
                g = sel[sel["controller"] == c].set_index("where")
                if g.empty:
                    continue
                shift = 0.5 * width if knowledge == "onboard" else 0.0
                ax.bar(
                    [j + i * width + shift for j in range(len(places))],
                    [float(g.loc[p, col]) if p in g.index else 0.0 for p in places],
                    width * (0.5 if knowledge == "onboard" else 1.0),
                    label=c if knowledge == "truth" else None,
                    color=f"C{i}",
                    hatch=hatch,
                    edgecolor="black" if hatch else None,
                    linewidth=0.3,
                )
        ax.set_xticks([j + 0.4 - width / 2 for j in range(len(places))], places, rotation=10)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, axis="y")
    axes[0].legend(fontsize=8)
    axes[0].set_title("Phantom braking, attentive driver (hatched: onboard sensing)")
    axes[1].set_title("Contacts, attentive driver")
    axes[2].set_title("Contacts, pedestrian-blind driver (stress test)")
    _save(fig, out)


def robustness_plot(summary: pd.DataFrame, out: Path) -> None:
    """Collisions in the accident runs and activations on valid near misses, per controller,
    against latency (sigma 0) and against position sigma (latency 0) (``make robustness``)."""
    lat = summary[summary["cell"].str.startswith("latency_")]
    sig = summary[summary["cell"].str.startswith("sigma_") | (summary["cell"] == "latency_0ms")]
    ctrls = [c for c in dict.fromkeys(summary["controller"]) if c != "none"]
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharey="row")
    for col, (df, x, xlabel) in enumerate(
        (
            (lat, "latency_ms", "latency [ms] (sigma 0)"),
            (sig, "sigma_m", "position sigma [m] (latency 0)"),
        )
    ):
        for c in ctrls:
            g = df[df["controller"] == c].sort_values(x)
            axes[0, col].plot(g[x], g["avoided_pct"], marker="o", label=c)
            axes[1, col].plot(g[x], g["phantom_activations"], marker="o", label=c)
        axes[0, col].set_ylabel("accident runs avoided [%]")
        axes[1, col].set_ylabel("activations on valid near misses")
        axes[1, col].set_xlabel(xlabel)
        for r in (0, 1):
            axes[r, col].grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    axes[0, 0].set_title("Late knowledge")
    axes[0, 1].set_title("Noisy knowledge")
    _save(fig, out)


def reliability_plot(rel: pd.DataFrame, out: Path) -> None:
    """Reliability diagram of the predicted collision probability, per population
    (``make robustness``)."""
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.plot([0, 1], [0, 1], color="grey", lw=1, label="perfectly calibrated")
    ax.fill_between([0, 1], [-0.05, 0.95], [0.05, 1.05], color="grey", alpha=0.15, label="+-0.05")
    labels = {
        "calibration": "constant-velocity pedestrians, shifted timing",
        "suite": "suite (pedestrians start, accelerate, stop)",
    }
    for pop, g in rel.dropna(subset=["mean_p"]).groupby("population", sort=False):
        ax.plot(g["mean_p"], g["contact_fraction"], marker="o", label=labels.get(str(pop), pop))
        for _, r in g.iterrows():
            ax.annotate(
                str(int(r["steps"])),
                (r["mean_p"], r["contact_fraction"]),
                fontsize=6,
                textcoords="offset points",
                xytext=(3, -8),
            )
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_xlabel("predicted collision probability (bin mean)")
    ax.set_ylabel("fraction of steps followed by a contact within t_f")
    ax.set_title("Reliability of the collision probability")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    _save(fig, out)


def fleet_plot(sims_csv: Path, out: Path) -> None:
    """Each measure of the penetration study against the share of equipped cars: one line per
    network (mean over seeds), each seed as a dot (``make fleet``)."""
    df = fleet.SIMS_TABLE.read(sims_csv)
    panels = (
        ("contacts_per_1000vkm", "contacts while moving / 1000 vehicle-km"),
        ("conflicts_per_1000vkm", "conflicts / 1000 vehicle-km"),
        ("activations_per_eq_h", "activations / equipped vehicle-h"),
        ("unwarranted_per_eq_h", "unwarranted activations / equipped vehicle-h"),
        ("mean_time_loss_s", "time loss per vehicle [s]"),
    )
    fig, axes = plt.subplots(1, len(panels), figsize=(18, 4))
    for ax, (col, label) in zip(axes, panels, strict=True):
        for i, (net, g) in enumerate(df.groupby("network", sort=True)):
            x = 100.0 * g["penetration"]
            ax.scatter(x, g[col], s=12, alpha=0.5, color=f"C{i}")
            mean = g.groupby("penetration")[col].mean()
            ax.plot(100.0 * mean.index, mean.values, marker="o", color=f"C{i}", label=net)
        ax.set_xlabel("equipped cars [%]")
        ax.set_title(label, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    _save(fig, out)


_NCAP_RGB = {
    "green": "#2e9d43",
    "yellow": "#f2d024",
    "orange": "#f08a24",
    "brown": "#8b5a2b",
    "red": "#d0312d",
}


def ncap_colour_plot(cells_csv: Path, out: Path) -> None:
    """The Euro NCAP colour matrix: one panel per scenario (car speed x impact location) and
    controller, each cell in its protocol colour, standard-range cells framed (``make ncap``)."""
    from matplotlib.patches import Rectangle

    df = ncap_points.CELLS_TABLE.read(cells_csv)
    scens = list(dict.fromkeys(df["scenario"]))
    ctrls = list(dict.fromkeys(df["controller"]))
    fig, axes = plt.subplots(
        len(ctrls), len(scens), figsize=(2.0 * len(scens), 1.7 * len(ctrls)), squeeze=False
    )
    for j, scen in enumerate(scens):
        for i, ctrl in enumerate(ctrls):
            ax = axes[i, j]
            g = df[(df["scenario"] == scen) & (df["controller"] == ctrl)]
            speeds = sorted(df[df["scenario"] == scen]["car_speed_kmh"].unique())
            pcts = sorted(df[df["scenario"] == scen]["impact_pct"].unique())
            for _, r in g.iterrows():
                x, y = pcts.index(r["impact_pct"]), speeds.index(r["car_speed_kmh"])
                std = r["range"] == "standard"
                ax.add_patch(
                    Rectangle(
                        (x, y), 1, 1, facecolor=_NCAP_RGB[r["colour"]],
                        edgecolor="black" if std else "white", linewidth=1.2 if std else 0.5,
                    )
                )  # fmt: skip
            ax.set_xlim(0, len(pcts))
            ax.set_ylim(0, len(speeds))
            ax.set_xticks([k + 0.5 for k in range(len(pcts))], [f"{p:g}" for p in pcts], fontsize=6)
            ax.set_yticks(
                [k + 0.5 for k in range(len(speeds))], [f"{s:g}" for s in speeds], fontsize=6
            )
            if i == 0:
                ax.set_title(scen, fontsize=8)
            if j == 0:
                ax.set_ylabel(f"{ctrl}\nkm/h", fontsize=8)
    fig.suptitle(
        "Euro NCAP 2026 colours (x: impact location %, framed: standard range)", fontsize=9
    )
    _save(fig, out)


def doe_plot(lhs_csv: Path, indices_csv: Path, out: Path) -> None:
    """Design of experiments (``make doe``): min distance and impact speed of every LHS run
    against each factor, and the sensitivity indices per output (RBD-FAST S1, delta, Sobol S1
    and ST)."""
    df = doe.LHS_TABLE.read(lhs_csv)
    df = df[df["status"] == "ok"]
    idx = doe.INDICES_TABLE.read(indices_csv)
    factors = list(dict.fromkeys(idx["factor"]))
    fig, axes = plt.subplots(3, len(factors), figsize=(3.0 * len(factors), 9))
    hit = df["collision"] == 1
    for j, f in enumerate(factors):
        x = (df[f] == "left").astype(float) if f == "ped_side" else df[f]
        jitter = 0.0
        if f == "ped_side":
            jitter = 0.3 * ((df.index.to_series() * 0.618) % 1.0 - 0.5)
        ax = axes[0, j]
        ax.scatter(x + jitter, df["min_distance_run_m"], s=2, alpha=0.3, color="C0")
        ax.set_xlabel(f + (" (0 right, 1 left)" if f == "ped_side" else ""), fontsize=8)
        if j == 0:
            ax.set_ylabel("min distance [m]")
        ax = axes[1, j]
        ax.scatter((x + jitter)[hit], df.loc[hit, "impact_speed_kmh"], s=2, alpha=0.3, color="C3")
        ax.set_xlabel(f, fontsize=8)
        if j == 0:
            ax.set_ylabel("impact speed [km/h] (collisions)")
    for k, out_name in enumerate(dict.fromkeys(idx["output"])):
        ax = axes[2, k] if k < len(factors) else None
        if ax is None:
            break
        a = idx[idx["output"] == out_name]
        fast = a[a["method"] == "rbd_fast"].set_index("factor").reindex(factors)
        sob = a[a["method"] == "sobol"].set_index("factor").reindex(factors)
        pos = range(len(factors))
        w = 0.2
        ax.bar([p - 1.5 * w for p in pos], fast["S1"], w, label="RBD-FAST S1")
        ax.bar([p - 0.5 * w for p in pos], fast["delta"], w, label="delta")
        ax.bar([p + 0.5 * w for p in pos], sob["S1"], w, label="Sobol S1")
        ax.bar([p + 1.5 * w for p in pos], sob["ST"], w, label="Sobol ST")
        ax.set_xticks(list(pos), [f.replace("_", " ") for f in factors], rotation=60, fontsize=6)
        ax.set_title(f"indices: {out_name}", fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    axes[2, 0].legend(fontsize=6)
    for ax in axes[2, 2:]:
        ax.axis("off")
    _save(fig, out)


def falsify_plot(tpe_csv: Path, random_csv: Path, out: Path) -> None:
    """Falsification (``make falsify``): the worst badness found so far against the runs spent,
    optuna TPE vs random sampling, and each run's badness (impact speed km/h if it collided,
    else minus the min distance m)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    runs = (
        ("optuna TPE", tpe_csv, falsify.TPE_TABLE),
        ("random", random_csv, falsify.RANDOM_TABLE),
    )
    for i, (name, path, table) in enumerate(runs):
        df = table.read(path)
        y = df["badness"].fillna(-1e9).cummax()
        a.plot(range(1, len(y) + 1), y, color=f"C{i}", label=name)
        b.scatter(range(1, len(df) + 1), df["badness"], s=3, alpha=0.4, color=f"C{i}", label=name)
    a.set_xlabel("runs")
    a.set_ylabel("worst badness so far")
    a.set_title("impact km/h if hit, else -min distance m", fontsize=9)
    b.set_xlabel("run")
    b.set_ylabel("badness")
    b.set_ylim(bottom=-3.0)
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    _save(fig, out)
