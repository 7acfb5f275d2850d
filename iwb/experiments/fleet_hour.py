"""The fleet study's long run (``make fleet FULL=1``, :data:`iwb.experiments.fleet.FULL`): SUMO's
Braunschweig hour at 0 % and 25 % equipped -> ``results/fleet/full/``, its block of
results/README.md. The simulations and tables are the fleet study's (:mod:`iwb.experiments.fleet`,
which keys them); this module only reads them, so editing it re-runs nothing."""

from __future__ import annotations

from pathlib import Path

from iwb.experiments import fleet
from iwb.experiments import markdown as md
from iwb.study import Study

FOLDER = "fleet/full"


def _folders(results_dir: Path) -> dict[tuple[str, int, float], Path]:
    """Each simulation's folder under ``results/fleet/full/runs`` by (network, seed, share)."""
    out = {}
    for row_file in sorted((results_dir / FOLDER / "runs").glob("*/row.csv")):
        r = fleet.ROW_TABLE.read(row_file).iloc[0]
        out[(str(r.network), int(r.seed), float(r.penetration))] = row_file.parent
    return out


def comparable(results_dir: Path, network: str, seed: int, share: float) -> dict[str, int]:
    """The activations of the ``share`` run by how far the 0 % run can judge them (its
    ``unwarranted`` column compares each with the same car there): ``absent`` (the car never
    departed in the 0 % run), ``other_departure`` (it departed more than 1 s apart: the
    traffic had diverged), ``same_departure``; and ``flows``: how many person flows (SUMO id
    before its last dot) the triggers belong to."""
    folders = _folders(results_dir)
    eq = fleet.EQUIPPED_TABLE.read(folders[(network, seed, share)] / "equipped.csv")
    trips0 = fleet.TRIPS_TABLE.read(folders[(network, seed, 0.0)] / "trips.csv")
    trips = fleet.TRIPS_TABLE.read(folders[(network, seed, share)] / "trips.csv")
    dep0 = dict(zip(trips0.vehicle.astype(str), trips0.depart_s, strict=True))
    dep = dict(zip(trips.vehicle.astype(str), trips.depart_s, strict=True))
    counts = {"absent": 0, "other_departure": 0, "same_departure": 0}
    flows = set()
    for _, e in eq[eq.activations > 0].iterrows():
        vid = str(e.vehicle)
        for trig in str(e.triggers).split():
            flows.add(trig.rsplit(".", 1)[0])
            if vid not in dep0:
                counts["absent"] += 1
            elif abs(dep0[vid] - dep[vid]) > 1.0:
                counts["other_departure"] += 1
            else:
                counts["same_departure"] += 1
    return {**counts, "flows": len(flows)}


def readme_block(results_dir: Path) -> str:
    """The hour's per-level table and what changed from 0 % to the largest share (from
    ``results/fleet/full/levels.csv`` and ``sims.csv``)."""
    b = "fleet_hour"
    lv = md.read_results(results_dir, f"{FOLDER}/levels.csv", b, fleet.LEVELS_TABLE)
    sims = md.read_results(results_dir, f"{FOLDER}/sims.csv", b, fleet.SIMS_TABLE)
    summary = md.results_file(results_dir, f"{FOLDER}/SUMMARY.md", b).read_text()
    head_line = next((ln for ln in summary.splitlines() if ln.startswith("Study:")), "")
    lines = []
    for net, g in lv.groupby("network", sort=True):
        g = g.sort_values("penetration")
        zero, top = g.iloc[0], g.iloc[-1]
        s_top = sims[(sims.network == net) & (sims.penetration == top.penetration)]
        lines.append(
            f"{net}, 0 -> {100 * top.penetration:g} % equipped: contacts while moving "
            f"{int(zero.contacts_moving)} -> {int(top.contacts_moving)} "
            f"({md.num(zero.contacts_per_1000vkm_mean)} -> "
            f"{md.num(top.contacts_per_1000vkm_mean)} per 1000 vehicle-km), conflicts "
            f"{int(zero.conflicts)} -> {int(top.conflicts)}; {int(s_top.equipped.sum())} "
            f"equipped cars drove {md.num(top.equipped_h)} h with {int(top.activations)} "
            f"activations ({int(top.unwarranted)} unwarranted: "
            f"{md.num(top.unwarranted_per_eq_h_mean)} per equipped hour); mean time loss "
            f"{md.num(zero.mean_time_loss_s_mean)} -> {md.num(top.mean_time_loss_s_mean)} s "
            "per vehicle."
        )
        for seed in sorted(s_top.seed.astype(int)):
            c = comparable(results_dir, str(net), seed, float(top.penetration))
            lines.append(
                f"{net}, seed {seed}: the unwarranted count compares each activation with the "
                f"same car in the 0\0% run, which over an hour is often not the same traffic: "
                f"of the {c['absent'] + c['other_departure'] + c['same_departure']} "
                f"activations, {c['absent']} are of cars that never departed in the 0\0% "
                f"run and {c['other_departure']} of cars that departed there more than 1 s "
                f"apart; {c['same_departure']} left at the same time. Their triggers belong "
                f"to {c['flows']} person flows."
            )
    return md.paragraphs(
        f"{head_line} ({len(sims)} simulations; `make fleet FULL=1`, its wall time in "
        "[docs/fleet.md](../docs/fleet.md)).",
        *lines,
        "Per level (`results/fleet/full/levels.csv`; per simulation in `sims.csv`):",
        "\n".join(fleet.level_table_markdown(lv)),
    )


STUDY = Study(
    "fleet_hour",
    tables=fleet.STUDY.tables,
    blocks={"fleet_hour": readme_block},
    make="fleet FULL=1",
    folder=FOLDER,
)
"""The Braunschweig hour of the fleet study (its long run)."""
