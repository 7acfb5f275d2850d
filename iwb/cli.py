"""Command line: ``iwb experiment`` (thesis chapter 4 in SUMO), ``iwb calibrate``, ``iwb ncap``
(Euro NCAP suite), ``iwb batch`` (any scenario file), ``iwb run`` (one case, per-step log or
sumo-gui), ``iwb nets`` (build / generate nets),
``iwb demo`` (SUMO-free closed-loop grid), ``iwb soundness`` (Information escape counts),
``iwb cost`` (predictor cost per step), ``iwb verdicts`` (the studies' targets as JUnit XML /
JSON for CI). Errors in input files exit 2 with one line."""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from pathlib import Path

import numpy as np

from iwb.core.controller import IWBController
from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.pointmass import demo_grid
from iwb.core.state import EgoState
from iwb.core.units import kmh_to_mps, mps_to_kmh
from iwb.experiments.other import POINTMASS_TABLE
from iwb.soundness import run as run_soundness


def _output(path: str, *, folder: bool = False) -> Path:
    """An ``--out`` (``--log``) path, checked before the command does any work: BatchError
    (one line) when it cannot be written (see :func:`iwb.batch.check_output`)."""
    from iwb.batch import check_output

    out = Path(path)
    check_output(out, folder=folder)
    return out


def _demo(args: argparse.Namespace) -> int:
    out = _output(args.out)
    profile = load_profile(args.profile)
    config = IWBConfig(information_mode=args.information)
    rows = demo_grid(profile, config)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(list(POINTMASS_TABLE.columns))
        for v_kmh, v_ped, iwb_res, none_res in rows:
            for name, r in (("iwb", iwb_res), ("none", none_res)):
                braked = math.isfinite(r.t_brake_s)
                w.writerow(
                    [
                        f"{v_kmh:g}",
                        f"{v_ped:g}",
                        name,
                        int(braked),
                        f"{r.t_brake_s:.2f}" if braked else "",
                        f"{mps_to_kmh(r.v_brake_mps):.2f}" if braked else "",
                        f"{r.min_distance_m:.4f}",
                        int(r.contact),
                        f"{mps_to_kmh(r.impact_speed_mps):.2f}",
                    ]
                )
    print(f"point-mass closed loop, profile {profile.name}, Information {config.information_mode}")
    print(
        f"{'car km/h':>8} {'ped m/s':>7} | {'IWB: brake s':>12} {'min dist m':>10} "
        f"{'cont':>4} | {'none: cont':>10} {'impact km/h':>11}"
    )
    for v_kmh, v_ped, a, b in rows:
        print(
            f"{v_kmh:8.0f} {v_ped:7.1f} | {a.t_brake_s:12.2f} {a.min_distance_m:10.3f} "
            f"{int(a.contact):4d} | {int(b.contact):10d} {mps_to_kmh(b.impact_speed_mps):11.1f}"
        )
    n_iwb = sum(a.contact for *_, a, _ in rows)
    n_none = sum(b.contact for *_, b in rows)
    print(f"{len(rows)} cases: contacts with IWB {n_iwb}, without {n_none}; wrote {out}")
    return 0


def _soundness(args: argparse.Namespace) -> int:
    profile = load_profile(args.profile)
    config = IWBConfig()
    failed = False
    for mode in args.modes.split(","):
        t0 = time.perf_counter()
        n = args.pairs if mode == "sound" else args.thesis_pairs or args.pairs
        rep = run_soundness(n, args.seed, mode, profile, config)
        dt = time.perf_counter() - t0
        print(
            f"{mode:>6}: {rep.pairs} colliding pairs, escapes (Information OFF) {rep.escapes}, "
            f"k*-slice escapes {rep.slice_escapes}  [{dt:.1f} s]"
        )
        for ex in rep.examples[:3]:
            print("        e.g. " + ", ".join(f"{k}={v:.3g}" for k, v in ex.items()))
        failed |= mode == "sound" and rep.escapes > 0
    return 1 if failed else 0


def _cost(args: argparse.Namespace) -> int:
    """Median and p95 wall time of one controller step for 1 and 100 pedestrians."""
    profile = load_profile(args.profile)
    ctrl = IWBController(profile, IWBConfig())
    rng = np.random.default_rng(0)
    v = kmh_to_mps(50)
    cases = []
    for n in (1, 100):
        # One pedestrian on a collision course 30 m ahead; the rest spread over 200 m x 200 m.
        peds = np.column_stack(
            [
                rng.uniform(-100, 100, n),
                rng.uniform(-100, 100, n),
                rng.uniform(-np.pi, np.pi, n),
                rng.uniform(0, 2, n),
            ]
        )
        peds[0] = [30.0, -3.0, np.pi / 2, 1.4]
        cases.append((f"{n:4d} pedestrians", peds))
    cases.append(("   1 far away (culled)", np.array([[300.0, 200.0, 0.0, 1.4]])))
    ego = EgoState(0.0, 0.0, 0.0, v)
    for label, peds in cases:
        for _ in range(50):
            ctrl.step(ego, peds)
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            dec = ctrl.step(ego, peds)
            times.append(time.perf_counter() - t0)
            ctrl.reset()
        us = np.array(times) * 1e6
        print(
            f"{label}: median {np.median(us):8.1f} us, p95 "
            f"{np.percentile(us, 95):8.1f} us per step (info on: {int(dec.info.sum())}, "
            f"warning {dec.warning})"
        )
    return 0


def _nets(args: argparse.Namespace) -> int:
    from iwb.sumo import generated, nets

    if args.action == "curve":
        if args.radius is None:
            raise nets.NetError("iwb nets curve needs --radius R (metres)")
        path = nets.generate_curve(args.radius)
        print(f"wrote {nets.curve_name(args.radius)} sources and built {path}")
    elif args.action == "regenerate":
        nets.generate_defaults()
        for name in generated.GENERATED_NETS:
            generated.build(name, force=True)
        print(f"rewrote and built {', '.join(nets.DEFAULT_NETS + generated.GENERATED_NETS)}")
    else:
        names = args.names or [*nets.DEFAULT_NETS, *generated.GENERATED_NETS]
        recipes = [n for n in names if generated.recipe_path(n).exists()]
        built = nets.build_all([n for n in names if n not in recipes])
        built += generated.build_all(recipes)
        print(f"built {', '.join(built)}" if built else f"nets up to date: {', '.join(names)}")
    return 0


def _batch(args: argparse.Namespace) -> int:
    from iwb.batch import ScenarioRuns, run_batch, size_check
    from iwb.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    out = _output(args.out or str(Path("results") / f"{scenario.name}.csv"))
    runs = ScenarioRuns(scenario)
    print(f"{scenario.name}: {size_check(len(runs), args.workers, args.force)}", flush=True)
    rep = run_batch(
        runs,
        out,
        workers=args.workers,
        scheduler=args.scheduler,
        progress=not args.quiet,
    )
    if rep.bad_journal_lines:
        print(
            f"iwb: warning: {rep.bad_journal_lines} unreadable line(s) in {rep.journal} "
            "ignored (their runs were redone)",
            file=sys.stderr,
        )
    print(
        f"{scenario.name}: {rep.total} runs, {rep.skipped} already done, {rep.done} run now, "
        f"{rep.failed} failed; wrote {rep.table}"
    )
    return 1 if rep.failed else 0


def _experiment(args: argparse.Namespace) -> int:
    from iwb.experiments.validation import RESULTS_DIR, run_validation

    out = _output(args.out, folder=True) if args.out else RESULTS_DIR
    only = tuple(args.only.split(",")) if args.only else ()
    reports = run_validation(
        out, workers=args.workers, scheduler=args.scheduler, only=only, progress=not args.quiet
    )
    for name, rep in reports.items():
        print(
            f"{name}: {rep.total} runs ({rep.skipped} resumed), {rep.failed} failed -> {rep.table}"
        )
    print((out / "SUMMARY.md").read_text())
    return 1 if any(r.failed for r in reports.values()) else 0


def _ncap(args: argparse.Namespace) -> int:
    from iwb.experiments.ncap import run_ncap
    from iwb.experiments.validation import RESULTS_DIR

    out = _output(args.out, folder=True) if args.out else RESULTS_DIR / "ncap"
    reports = run_ncap(out, workers=args.workers, scheduler=args.scheduler, progress=not args.quiet)
    failed = sum(r.failed for r in reports.values())
    print((out / "SUMMARY.md").read_text())
    print(f"{sum(r.total for r in reports.values())} runs, {failed} failed -> {out}")
    return 1 if failed else 0


def _calibrate(args: argparse.Namespace) -> int:
    from iwb.experiments.calibration import run_calibration

    out = _output(args.out, folder=True)
    text = run_calibration(out, install=args.install)
    print(text)
    return 0


def _run(args: argparse.Namespace) -> int:
    from iwb.cases import outcome_row, run_case
    from iwb.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    if args.log:
        _output(args.log, folder=True)
    cases = scenario.cases()
    if args.list:
        for i, case in enumerate(cases):
            print(f"{i:4d}  {scenario.case_id(case)}")
        return 0
    if not 0 <= args.case < len(cases):
        raise ConfigError(f"--case must be 0..{len(cases) - 1} for {scenario.name}")
    case = cases[args.case]
    sensing = None
    if args.sensing:
        from iwb.core.sensing import load_sensing

        sensing = load_sensing(args.sensing)
    res = run_case(
        scenario,
        case,
        args.controller,
        scenario.seed,
        log_pedestrians=True,
        backend="traci" if args.gui else "libsumo",
        gui=args.gui,
        sensing=sensing,
    )
    row = outcome_row(res)
    how = f" | sensing {sensing.name}" if sensing is not None else ""
    print(f"{scenario.name} | {scenario.case_id(case)} | {args.controller}{how}")
    for key, value in row.items():
        print(f"  {key:22s} {'' if value is None else value}")
    print(f"  {'real_time_factor':22s} {res.real_time_factor:.1f}")
    if args.log:
        steps, peds = res.log.write_csv(args.log)
        print(f"per-step log: {steps}, {peds}")
    return 0


def _verdicts(args: argparse.Namespace) -> int:
    """The targets of the studies (docs/usage.md "Verdicts for CI"): a short table, the
    reports; exit 1 with ``--fail-on-miss`` when a target is missed."""
    from iwb import verdicts
    from iwb.study import write_atomic

    junit = _output(args.junit) if args.junit else None
    report = _output(args.json) if args.json else None
    by_study = verdicts.collect(Path(args.results), args.studies)
    print("\n".join(verdicts.summary_lines(by_study)))
    for out, data in ((junit, verdicts.junit_xml), (report, verdicts.to_json)):
        if out is not None:
            out.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(out, data(by_study))
            print(f"wrote {out}")
    missed = sum(t.missed for ts in by_study.values() for t in ts)
    return 1 if args.fail_on_miss and missed else 0


def _verdicts_parser(p: argparse.ArgumentParser) -> None:
    """Options of ``iwb verdicts`` (docs/usage.md "Verdicts for CI")."""
    p.add_argument("studies", nargs="*", metavar="STUDY", help="default: every study with targets")
    p.add_argument(
        "--results", metavar="DIR", default="results", help="results folder (default results/)"
    )
    p.add_argument("--junit", metavar="FILE", help="write a JUnit XML report to this file")
    p.add_argument("--json", metavar="FILE", help="write a JSON report to this file")
    p.add_argument("--fail-on-miss", action="store_true", help="exit 1 if a target is missed")
    p.set_defaults(func=_verdicts)


def _runner_options(p: argparse.ArgumentParser) -> None:
    """Options of every command that goes through the batch runner."""
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--scheduler", help="Dask scheduler address (default: local processes)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _ctrl_c_stops() -> None:
    """Ctrl-C (SIGINT) stops a command cleanly (batches resume), also when the parent
    process left SIGINT blocked or ignored (both are inherited across exec; a test harness or
    a shell's background job can leave them so)."""
    import signal

    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def main(argv: list[str] | None = None) -> int:
    _ctrl_c_stops()
    parser = argparse.ArgumentParser(prog="iwb", description=__doc__)
    parser.add_argument(
        "--profile", default="carmaker_demo", help="vehicle profile: built-in name or TOML path"
    )
    sub = parser.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("demo", help="SUMO-free closed-loop grid: car 10..60 km/h x ped 0.5..4 m/s")
    p.add_argument("--information", choices=["sound", "thesis"], default="sound")
    p.add_argument("--out", default="results/pointmass/scenario1_pointmass.csv")
    p.set_defaults(func=_demo)
    p = sub.add_parser("soundness", help="count Information escapes on sampled colliding pairs")
    p.add_argument("--pairs", type=int, default=100_000)
    p.add_argument("--thesis-pairs", type=int, default=0, help="default: same as --pairs")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--modes", default="sound,thesis")
    p.set_defaults(func=_soundness)
    p = sub.add_parser("cost", help="controller cost per step, 1 and 100 pedestrians")
    p.add_argument("--repeat", type=int, default=2000)
    p.set_defaults(func=_cost)
    p = sub.add_parser("nets", help="build SUMO nets (only stale ones) or generate a curve")
    p.add_argument("action", choices=["build", "curve", "regenerate"], nargs="?", default="build")
    p.add_argument("names", nargs="*", help="nets to build (default: all shipped nets)")
    p.add_argument("--radius", type=float, help="curve radius [m] for 'iwb nets curve'")
    p.set_defaults(func=_nets)
    p = sub.add_parser("batch", help="run every case of a scenario TOML (resumable)")
    p.add_argument("scenario", help="scenario name in scenarios/ or a path to a TOML file")
    p.add_argument("--out", help="table path (default results/NAME.csv)")
    p.add_argument("--force", action="store_true", help="start a batch of any size")
    _runner_options(p)
    p.set_defaults(func=_batch)
    p = sub.add_parser("run", help="one case of a scenario, with its per-step log (or sumo-gui)")
    p.add_argument("scenario", help="scenario name in scenarios/ or a path to a TOML file")
    p.add_argument("--case", type=int, default=0, help="case index (see --list)")
    p.add_argument("--list", action="store_true", help="list the scenario's cases")
    p.add_argument("--controller", default="iwb", help="iwb, none, oracle, rss, ttc1.5, ...")
    p.add_argument("--log", help="folder for steps.csv and pedestrians.csv")
    p.add_argument("--gui", action="store_true", help="show the run in sumo-gui (traci)")
    p.add_argument("--sensing", help="a sensing spec (TOML; docs/sensing.md): imperfect knowledge")
    p.set_defaults(func=_run)
    p = sub.add_parser("experiment", help="thesis chapter 4 in SUMO: tables, plots, summary")
    p.add_argument("--out", help="results folder (default results/)")
    p.add_argument("--only", help="comma-separated scenario names")
    _runner_options(p)
    p.set_defaults(func=_experiment)
    p = sub.add_parser("ncap", help="Euro NCAP pedestrian suite + near misses, all controllers")
    p.add_argument("--out", help="results folder (default results/ncap)")
    _runner_options(p)
    p.set_defaults(func=_ncap)
    p = sub.add_parser("calibrate", help="thesis 3.1.4-3.1.5 and 4.1 in SUMO -> sumo_ego profile")
    p.add_argument("--out", default="results/calibration")
    p.add_argument(
        "--install",
        action="store_true",
        help="also install the fitted profile as the package's sumo_ego (iwb/profiles/)",
    )
    p.set_defaults(func=_calibrate)
    _verdicts_parser(sub.add_parser("verdicts", help="the studies' targets for CI gates"))
    args = parser.parse_args(argv)
    from iwb.batch import BatchError, InterruptedBatchError
    from iwb.sumo.backend import SumoError
    from iwb.sumo.nets import NetError
    from iwb.verdicts import VerdictError

    try:
        return int(args.func(args))
    except InterruptedBatchError as exc:
        print(f"iwb: {exc}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print("iwb: interrupted", file=sys.stderr)
        return 130
    except (ConfigError, NetError, SumoError, BatchError, VerdictError) as exc:
        print(f"iwb: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
