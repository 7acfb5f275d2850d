"""IWB's Warning module as a forward-collision warning (FCW) in Euro NCAP's longitudinal
pedestrian test (CPLA, 50-80 km/h; ``make ncap``).

Each CPLA case is a collision course at constant speeds: without braking the car's front
bumper meets the pedestrian (walking 5 km/h ahead in the car's direction) ``ttc_s`` after the
start. Until IWB's first Warning (thesis 3.2.2) the car drives at its test speed, so the time
to collision at the warning is ``ttc_s - t_warning_s``. Euro NCAP 2026 grades an FCW cell green
when the warning comes at TTC >= :data:`FCW_TTC_S`. The driver of the protocol's FCW tests
reacts :data:`REACTION_S` after the warning and brakes at :data:`DRIVER_DECEL_MPS2`; with the
relative speed ``dv`` (car - pedestrian) and the gap ``g = dv (TTC - reaction)`` left when the
driver brakes, the car avoids the pedestrian when ``g >= dv^2 / (2 a)`` and otherwise hits at
the relative speed ``sqrt(dv^2 - 2 a g)`` (``dv`` when the gap is gone before the driver
brakes). The automatic brake of the same run is not used for this evaluation (its
trajectory starts after the warning).
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from iwb.batch import RUN_TABLE
from iwb.core.units import kmh_to_mps, mps_to_kmh
from iwb.experiments import markdown as md
from iwb.tables import Table, schema

FCW_TTC_S = 1.7
REACTION_S = 1.2
DRIVER_DECEL_MPS2 = 4.0


def driver_outcome(dv_mps: float, ttc_s: float) -> float:
    """Relative impact speed [m/s] (0: avoided) of a driver braking at
    :data:`DRIVER_DECEL_MPS2` :data:`REACTION_S` after a warning at ``ttc_s`` (inf: no
    warning), with the relative speed ``dv_mps`` constant until then."""
    if not math.isfinite(ttc_s):
        return dv_mps
    gap = dv_mps * (ttc_s - REACTION_S)
    if gap <= 0.0:
        return dv_mps
    need = dv_mps * dv_mps / (2.0 * DRIVER_DECEL_MPS2)
    if gap >= need:
        return 0.0
    return math.sqrt(dv_mps * dv_mps - 2.0 * DRIVER_DECEL_MPS2 * gap)


def evaluate(table: pd.DataFrame) -> pd.DataFrame:
    """One row per IWB case of the FCW table: TTC at the first warning, the FCW colour, and the
    warned driver's relative impact speed."""
    rows = []
    iwb = table[(table["controller"] == "iwb") & (table["status"] == "ok")]
    for _, r in iwb.iterrows():
        t_w = float(r["t_warning_s"]) if pd.notna(r["t_warning_s"]) else math.inf
        t_b = float(r["t_brake_s"]) if pd.notna(r["t_brake_s"]) else math.inf
        ttc = float(r["ttc_s"]) - t_w if math.isfinite(t_w) else math.inf
        dv = kmh_to_mps(float(r["car_speed_kmh"])) - float(r["ped_speed_mps"])
        impact = driver_outcome(dv, ttc) if t_w <= t_b else math.nan
        rows.append(
            {
                "car_speed_kmh": float(r["car_speed_kmh"]),
                "impact_pct": float(r["impact_pct"]),
                "t_warning_s": t_w,
                "ttc_at_warning_s": round(ttc, 3),
                "fcw_colour": "green" if ttc >= FCW_TTC_S - 1e-9 else "red",
                "driver_avoids": bool(impact == 0.0),
                "driver_impact_rel_kmh": round(mps_to_kmh(impact), 2),
                "aeb_avoided": int(r["collision"]) == 0,
            }
        )
    return pd.DataFrame(rows).sort_values(["car_speed_kmh", "impact_pct"], kind="stable")


FCW_TABLE = Table(
    "fcw.csv",
    schema(
        "car_speed_kmh:float impact_pct:float t_warning_s:float ttc_at_warning_s:float "
        "fcw_colour:str driver_avoids:bool driver_impact_rel_kmh:float aeb_avoided:bool"
    ),
)
"""The FCW cells of CPLA 50-80 km/h."""


def write(out_dir: Path) -> pd.DataFrame | None:
    """``fcw.csv`` from ``cpla_fcw.csv`` in ``out_dir`` (None when that table is missing)."""
    path = out_dir / "cpla_fcw.csv"
    if not path.exists():
        return None
    df = evaluate(RUN_TABLE.read(path))
    df.to_csv(out_dir / "fcw.csv", index=False, lineterminator="\n")
    return df


def readme_part(path: Path) -> list[str]:
    """results/README.md's FCW table (TTC at the warning, colour, the warned driver per cell)
    from ``fcw.csv`` at ``path``."""
    fc = FCW_TABLE.read(path)
    frows = [
        [
            f"{md.num(r.car_speed_kmh)} km/h, {md.num(r.impact_pct)} %",
            f"{r.ttc_at_warning_s:.2f} s",
            str(r.fcw_colour),
            "avoids" if r.driver_avoids else f"hits at {md.num(r.driver_impact_rel_kmh)} km/h",
        ]
        for r in fc.itertuples()
    ]
    return md.captioned(
        "FCW (IWB's Warning module, CPLA 50-80 km/h, `results/ncap/fcw.csv`; green when "
        "the warning comes at TTC >= 1.7 s; the protocol's driver reacts 1.2 s after it and "
        "brakes at 4 m/s^2):",
        md.md_table(["cell", "TTC at the warning", "FCW", "warned driver"], frows),
    )
