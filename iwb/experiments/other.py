"""Other measurements (``make soundness``, ``make demo``): the README block of the soundness
check's escape counts (tables declared and written by :mod:`iwb.soundness`) and the SUMO-free
point-mass demo (written by ``iwb demo``, :mod:`iwb.cli`, which imports this schema)."""

from __future__ import annotations

from pathlib import Path

from iwb.experiments import markdown as md
from iwb.soundness import ROBUST_SOUNDNESS_TABLE, SOUNDNESS_TABLE
from iwb.study import Study
from iwb.tables import Table, schema

POINTMASS_TABLE = Table(
    "scenario1_pointmass.csv",
    schema(
        "v_car_kmh:float v_ped_mps:float controller:str braked:int t_brake_s:float "
        "speed_at_brake_kmh:float min_distance_m:float contact:int impact_speed_kmh:float"
    ),
)
"""The SUMO-free point-mass demo (its writer, ``iwb demo``, takes the columns from here)."""


def readme_block(results_dir: Path) -> str:
    """Soundness escape counts and the SUMO-free point-mass demo."""
    b = "other"
    snd = md.read_results(results_dir, "soundness/summary.csv", b, SOUNDNESS_TABLE).set_index(
        "mode"
    )
    pm = md.read_results(results_dir, "pointmass/scenario1_pointmass.csv", b, POINTMASS_TABLE)
    rows = []
    for mode, label, what in (
        ("sound", "sound region", "colliding pairs"),
        ("thesis", "thesis polygons", "pairs"),
    ):
        if mode not in snd.index:
            raise md.ReadmeError(f"generated:{b}: mode {mode} missing from soundness/summary.csv")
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
        rob = ROBUST_SOUNDNESS_TABLE.read(rob_path).set_index("mode")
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
            f"without; min distance {lo.min_distance_m:.2f} m ({md.num(lo.v_car_kmh)} km/h) to "
            f"{hi.min_distance_m:.2f} m ({md.num(hi.v_car_kmh)} km/h, {md.num(hi.v_ped_mps)} m/s "
            "pedestrian)",
        ]
    )
    return md.md_table(["what", "figure"], rows)


def headline_rows(results_dir: Path) -> list[list[str]]:
    """README.md's headline row: the colliding pairs the sound region misses."""
    b = "headline"
    snd = md.read_results(results_dir, "soundness/summary.csv", b, SOUNDNESS_TABLE).set_index(
        "mode"
    )
    if "sound" not in snd.index:
        raise md.ReadmeError(f"generated:{b}: mode sound missing from soundness/summary.csv")
    s = snd.loc["sound"]
    what = "sound Information region: colliding pairs it misses"
    return md.headline(what, f"{int(s.escapes):,} of {int(s.pairs):,}", "Other measurements")


STUDY = Study(
    "other",
    tables=(SOUNDNESS_TABLE, ROBUST_SOUNDNESS_TABLE, POINTMASS_TABLE),
    blocks={"other": readme_block},
    headline=headline_rows,
    make="soundness",
    folder="soundness",
)
"""Soundness escape counts and the point-mass demo."""
