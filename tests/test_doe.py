"""Design of experiments and falsification: the designs' coverage (no SUMO), and small real
studies: tables, indices, the same bytes through Dask, and a falsified case file that
reproduces its figures with ``iwb run``."""

from __future__ import annotations

import contextlib
import io
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy.stats import qmc

from iwb import cli
from iwb.batch import run_batch
from iwb.experiments import doe, falsify


def test_latin_hypercube_puts_one_point_in_every_stratum_of_every_factor() -> None:
    n = 200
    unit = doe.lhs_unit(n, seed=3)
    for j in range(unit.shape[1]):
        assert sorted(np.floor(unit[:, j] * n).astype(int)) == list(range(n))
    # After scaling and rounding to the case values, still one value per stratum.
    keys = [doe.point_key(p) for p in doe.scale(unit)]
    for j, f in enumerate(doe.FACTORS):
        if f.name == "ped_side":
            assert sum(k[j] == "left" for k in keys) == n // 2
            continue
        strata = [int((k[j] - f.low) / (f.high - f.low) * n) for k in keys]
        assert sorted(strata) == list(range(n)), f.name
    # More even than plain random points (centred L2 discrepancy).
    rnd = np.random.default_rng(3).random((n, len(doe.FACTORS)))
    assert qmc.discrepancy(unit) < qmc.discrepancy(rnd)


def test_saltelli_design_size_bounds_and_distinct_runs() -> None:
    d = len(doe.FACTORS)
    design = doe.saltelli(16, seed=1)
    assert design.shape == (16 * (d + 2), d)
    lo = np.array([f.low for f in doe.FACTORS])
    hi = np.array([f.high for f in doe.FACTORS])
    assert ((design >= lo) & (design <= hi)).all()
    specs = doe.design_specs(design, "t")
    distinct = {doe.point_key(p) for p in design}
    assert len(specs) == len(distinct)
    assert len({s.run_id for s in specs}) == len(specs)
    s = specs[0]
    assert s.scenario.grid == () and s.scenario.controllers == ("iwb",)
    assert doe.point_key(design[0]) == tuple(getattr(s.case, f.name) for f in doe.FACTORS)


def test_too_small_designs_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="LHS needs >= 64"):
        doe.run_doe(tmp_path, doe.Size(lhs_runs=10, sobol_n=4))
    with pytest.raises(ValueError, match="power of 2"):
        doe.run_doe(tmp_path, doe.Size(lhs_runs=64, sobol_n=6))


def test_a_small_doe_writes_tables_indices_and_reproducible_rows(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    size = doe.Size(lhs_runs=64, sobol_n=4, seed=2)
    idx = doe.run_doe(tmp_path, size, workers=2, progress=False)
    assert "doe lhs: reused 0 of 64 runs (inputs unchanged), ran 64; kept in " in (
        capsys.readouterr().out
    )
    first = {f: (tmp_path / f).read_bytes() for f in ("lhs.csv", "sobol.csv", "indices.csv")}
    doe.run_doe(tmp_path, size, workers=2, progress=False)
    assert "doe lhs: reused 64 of 64 runs (inputs unchanged), ran 0; kept in " in (
        capsys.readouterr().out
    )
    assert {f: (tmp_path / f).read_bytes() for f in first} == first
    lhs = pd.read_csv(tmp_path / "lhs.csv")
    sob = pd.read_csv(tmp_path / "sobol.csv")
    assert len(lhs) == 64 and (lhs["status"] == "ok").all()
    assert len(sob) == len({doe.point_key(p) for p in doe.saltelli(4, 2)})
    assert len(idx) == 2 * len(doe.FACTORS) * 2
    md = idx[(idx["output"] == "min_distance_run_m") & (idx["method"] == "sobol")]
    assert np.isfinite(md["S1"]).all() and np.isfinite(md["ST"]).all()
    for name in ("indices.csv", "doe.png", "SUMMARY.md", "manifest.json"):
        assert (tmp_path / name).stat().st_size > 0
    # The design's values are the cases' values: a row re-run from its values gives its row.
    row = lhs.iloc[5]
    values = doe.row_key(row)
    again = tmp_path / "again"
    again.mkdir()
    spec = doe.design_specs(
        np.array([[v if not isinstance(v, str) else float(v == "left") for v in values]]), "doe_lhs"
    )
    run_batch(spec, again / "one.csv", workers=1, progress=False)
    one = pd.read_csv(again / "one.csv").iloc[0]
    for col in ("min_distance_run_m", "collision", "impact_speed_kmh", "t_brake_s"):
        assert str(one[col]) == str(row[col]), col


def test_dask_gives_the_same_bytes_as_local_processes(tmp_path: Path) -> None:
    specs = doe.design_specs(doe.scale(doe.lhs_unit(6, seed=4)), "doe_lhs")
    run_batch(specs, tmp_path / "pool.csv", workers=2, progress=False)
    with doe.dask_cluster(2) as address:
        run_batch(specs, tmp_path / "dask.csv", scheduler=address, progress=False)
    assert (tmp_path / "pool.csv").read_bytes() == (tmp_path / "dask.csv").read_bytes()


def test_falsified_case_files_reproduce_their_figures(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(falsify, "TOP_K", 2)
    worst = falsify.run_falsify(tmp_path, budget=8, seed=5, workers=2)
    tpe = pd.read_csv(tmp_path / "tpe.csv")
    rnd = pd.read_csv(tmp_path / "random.csv")
    assert len(tpe) == 8 and len(rnd) == 8
    assert tpe["trial"].tolist() == list(range(8))
    assert len(worst) == 4 and worst["verdict"].str.len().min() > 0
    # The worst case per method is the highest badness of its table.
    for method, table in (("tpe", tpe), ("random", rnd)):
        w = worst[(worst["method"] == method) & (worst["rank"] == 1)].iloc[0]
        assert w["badness"] == pytest.approx(table["badness"].max())
    # Each case file, run with `iwb run`, gives the row it was found with.
    for _, w in worst.iterrows():
        path = tmp_path / "cases" / f"{w['case']}.toml"
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            assert cli.main(["run", str(path), "--controller", "iwb"]) == 0
        got = dict(
            line.split(None, 1) if len(line.split(None, 1)) == 2 else (line.strip(), "")
            for line in out.getvalue().splitlines()[1:]
        )
        assert int(got["collision"]) == int(w["collision"])
        assert float(got["min_distance_run_m"]) == pytest.approx(float(w["min_distance_run_m"]))
        assert float(got["impact_speed_kmh"]) == pytest.approx(
            float(w["impact_speed_kmh"]) if int(w["collision"]) else float(got["impact_speed_kmh"])
        )
    # The same search again (journalled runs reused, explanations too) writes the same bytes.
    first = {f: (tmp_path / f).read_bytes() for f in ("tpe.csv", "random.csv", "worst.csv")}
    capsys.readouterr()
    falsify.run_falsify(tmp_path, budget=8, seed=5, workers=2)
    out = capsys.readouterr().out
    assert "falsify tpe: reused 8 of 8 runs (inputs unchanged), ran 0" in out
    assert "falsify random: reused 8 of 8 runs (inputs unchanged), ran 0" in out
    n = sum(worst["onsets_tried"]) + 2 * len(worst)
    assert f"falsify explanations: reused {n} of {n} runs (inputs unchanged), ran 0" in out
    assert {f: (tmp_path / f).read_bytes() for f in first} == first


def test_badness_orders_any_collision_above_any_miss() -> None:
    hit = {"status": "ok", "collision": 1, "impact_speed_kmh": 0.5, "min_distance_run_m": 0.0}
    miss = {"status": "ok", "collision": 0, "impact_speed_kmh": 0.0, "min_distance_run_m": 0.01}
    assert falsify.badness(hit) > falsify.badness(miss)
    assert np.isnan(falsify.badness({"status": "error"}))


def test_verdict_from_the_full_brake_onsets() -> None:
    def sweep(*avoiding: float) -> list[dict[str, object]]:
        return [
            {"status": "ok", "onset_s": t, "collision": int(round(t, 2) not in avoiding)}
            for t in (0.01, 0.2, 0.4, 0.6, 0.8, 1.0)
        ]

    assert falsify.verdict(False, 0.5, sweep()) == "no collision"
    assert falsify.verdict(True, 0.5, sweep()).startswith("unavoidable")
    assert falsify.verdict(True, 0.5, sweep(0.2, 0.4)).startswith("avoidable only by braking")
    flaw = falsify.verdict(True, 0.5, sweep(0.2, 0.6))
    assert flaw.startswith("avoidable after the change (onset 0.60 s)")
    assert "flaw" in flaw
    # Without a sudden change any avoiding onset makes it a flaw candidate.
    assert falsify.verdict(True, float("inf"), sweep(0.2)) == (
        "avoidable (onset 0.20 s): a flaw candidate"
    )


def test_straight_margin_is_optional_zero_and_brakes_for_the_graze(tmp_path: Path) -> None:
    import dataclasses

    from iwb.cases import outcome_row, run_case
    from iwb.core.derived import derive
    from iwb.core.params import ConfigError, IWBConfig, load_profile
    from iwb.experiments import margin
    from iwb.scenario import SCENARIOS_DIR, load_scenario

    base = load_profile("sumo_ego")  # its file has no m_straight_m: optional, 0
    assert base.m_straight_m == 0.0
    prof = load_profile(margin._profile_with(0.2, tmp_path))
    assert prof.m_straight_m == 0.2
    assert derive(prof, IWBConfig(), 15.0, 0.0).margin_m == 0.2
    assert derive(prof, IWBConfig(), 10.0, 2.0).margin_m == prof.m_curve_m  # cornering
    with pytest.raises(ConfigError, match="m_straight_m"):
        dataclasses.replace(base, m_straight_m=-0.1)
    # The DOE's worst graze (58 km/h, pedestrian 0.71 s early, heading -15 deg): hit at 51.8
    # km/h by the thesis's IWB; with a 0.2 m straight-road margin IWB brakes in time.
    sc = load_scenario(SCENARIOS_DIR / "scenario1.toml")
    case = dataclasses.replace(
        sc.case,
        car_speed_kmh=58.0901,
        ped_speed_mps=1.39393,
        ped_side="right",
        ttc_s=5.32069,
        ped_delay_s=-0.705323,
        ped_heading_deg=-15.269,
        impact_pct=70.6711,
    )
    sc = dataclasses.replace(sc, grid=(), t_end_s=10.0)
    hit = outcome_row(run_case(sc, case, "iwb", sc.seed))
    assert hit["collision"] == 1 and hit["impact_speed_kmh"] > 50.0
    safe = dataclasses.replace(sc, profile=str(tmp_path / "sumo_ego_m0.2.toml"))
    avoided = outcome_row(run_case(safe, case, "iwb", safe.seed))
    assert avoided["collision"] == 0 and avoided["contact"] == 0
