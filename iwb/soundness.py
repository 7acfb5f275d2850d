"""Soundness check of the Information region (docs/model.md section 6.6).

Samples admissible car trajectories (piecewise-constant controls, bang-bang or random:
ax in [ax_min, ax_max], no reversing, curvature a fraction in [-1, 1] of
min(1/R_min, ay_max / v^2)) and, for each, a pedestrian path that *touches* the car's
footprint at a random grid time k* <= t_f, walked backwards at a speed <= vp_max in random
directions. Every such pair collides, so Information must be ON for the pedestrian's start
position: an OFF is an *escape*. Pure numpy; no SUMO.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt
import shapely

from iwb.core.derived import derive
from iwb.core.geometry import distcarped
from iwb.core.information import SoundInformation, ThesisInformation
from iwb.core.kinematics import GRID_EPS
from iwb.core.params import Geometry, IWBConfig, VehicleProfile, load_profile
from iwb.core.state import FloatArray
from iwb.core.units import kmh_to_mps
from iwb.tables import Table, schema


@dataclass(frozen=True, slots=True)
class Pairs:
    """A batch of colliding trajectory pairs: start speed v0 [m/s], foresight t_f [s],
    contact grid time k* [s], the car's CoM pose at k* (x, y, psi), the pedestrian's centre at
    k* and at time 0, all in the car's start frame (CoM at the origin, heading +x)."""

    v0: FloatArray
    t_f: FloatArray
    k_star: FloatArray
    car_pose: FloatArray  # (n, 3)
    ped_star: FloatArray  # (n, 2)
    ped_start: FloatArray  # (n, 2)


@dataclass(slots=True)
class Report:
    """Escapes of one construction over ``pairs`` colliding pairs: ``escapes`` = Information OFF
    (the claim of docs/model.md section 6.1); ``slice_escapes`` = the region of the contact time k*
    alone misses the pedestrian (a stronger, per-time claim that the sound construction also
    makes, and a more sensitive test: its slack is centimetres, not metres)."""

    mode: str
    pairs: int = 0
    escapes: int = 0
    slice_escapes: int = 0
    examples: list[dict[str, float]] = field(default_factory=list)


def sample_pairs(
    rng: np.random.Generator,
    n: int,
    profile: VehicleProfile,
    config: IWBConfig,
    v_grid_mps: float | None = None,
    substeps: int = 5,
) -> Pairs:
    """Sample ``n`` colliding pairs (see module doc). ``v_grid_mps`` rounds v0 to a grid."""
    lim = profile.limits
    ts = config.ts_s
    v0 = rng.uniform(0.0, kmh_to_mps(60.0), n)
    v0[rng.random(n) < 0.05] = 0.0
    if v_grid_mps:
        v0 = np.round(v0 / v_grid_mps) * v_grid_mps
    ay0 = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(-lim.ay_max_mps2, lim.ay_max_mps2, n))
    t_f = np.array(
        [derive(profile, config, float(v), float(a)).t_f_s for v, a in zip(v0, ay0, strict=True)]
    )
    n_k = np.floor(t_f / ts + GRID_EPS).astype(np.int64) + 1
    i_star = (rng.random(n) * n_k).astype(np.int64)
    controls = _sample_controls(rng, n, profile, t_f)
    pose = _car_poses(v0, i_star, n_k, controls, profile, ts, substeps)
    g = profile.geometry
    ped_star = _touching_centres(rng, pose, g, config.r_p_m)
    keep = (
        distcarped(
            pose[:, 0], pose[:, 1], pose[:, 2], ped_star[:, 0], ped_star[:, 1], g, config.r_p_m
        )
        <= 0.0
    )
    k_star = i_star * ts
    ped_start = ped_star - _walk_back(rng, ped_star, k_star, config.vp_max_mps)
    return Pairs(v0[keep], t_f[keep], k_star[keep], pose[keep], ped_star[keep], ped_start[keep])


_N_SEG = 5
"""Piecewise-constant control segments per sampled car trajectory."""


def _sample_controls(
    rng: np.random.Generator, n: int, profile: VehicleProfile, t_f: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Piecewise-constant controls on up to :data:`_N_SEG` segments, switching at random times
    in [0, t_f]: the switch times (n, _N_SEG - 1) [s], each segment's ax [m/s^2] (bang-bang at
    60 %, else uniform in [ax_min, ax_max]) and curvature fraction in [-1, 1]."""
    lim = profile.limits
    n_seg = _N_SEG
    switch = np.sort(rng.uniform(0.0, 1.0, (n, n_seg - 1)) * t_f[:, None], axis=1)
    bang = rng.random((n, n_seg)) < 0.6
    ax_choice = rng.choice([lim.ax_min_mps2, 0.0, lim.ax_max_mps2], (n, n_seg))
    ax_seg = np.where(bang, ax_choice, rng.uniform(lim.ax_min_mps2, lim.ax_max_mps2, (n, n_seg)))
    kap_seg = np.where(
        bang, rng.choice([-1.0, 0.0, 1.0], (n, n_seg)), rng.uniform(-1, 1, (n, n_seg))
    )
    return switch, ax_seg, kap_seg


def _car_poses(
    v0: FloatArray,
    i_star: npt.NDArray[np.int64],
    n_k: npt.NDArray[np.int64],
    controls: tuple[FloatArray, FloatArray, FloatArray],
    profile: VehicleProfile,
    ts: float,
    substeps: int,
) -> FloatArray:
    """Each car's CoM pose (x, y, psi) at its contact grid index ``i_star``, integrating the
    ``controls`` from the start frame with ``substeps`` midpoint steps per grid step ``ts``
    (no reversing; curvature a fraction of min(1/R_min, ay_max / v^2))."""
    lim = profile.limits
    switch, ax_seg, kap_seg = controls
    n = len(v0)
    x = np.zeros(n)
    y = np.zeros(n)
    psi = np.zeros(n)
    v = v0.copy()
    pose = np.zeros((n, 3))
    dt = ts / substeps
    rows = np.arange(n)
    for i in range(int(n_k.max())):
        done = i_star == i
        pose[done] = np.column_stack([x[done], y[done], psi[done]])
        if i == int(i_star.max()):
            break
        for j in range(substeps):
            t = i * ts + j * dt
            seg = (switch <= t).sum(axis=1)
            a = ax_seg[rows, seg]
            kap_max = np.minimum(1.0 / lim.r_min_m, lim.ay_max_mps2 / np.maximum(v * v, 1e-12))
            kap = kap_seg[rows, seg] * kap_max
            t_move = np.where(a < 0, np.minimum(dt, v / np.maximum(-a, 1e-12)), dt)
            ds = v * t_move + 0.5 * a * t_move * t_move
            v = np.maximum(v + a * dt, 0.0)
            mid = psi + 0.5 * kap * ds
            x += ds * np.cos(mid)
            y += ds * np.sin(mid)
            psi += kap * ds
    return pose


def _touching_centres(
    rng: np.random.Generator, pose: FloatArray, g: Geometry, r_p_m: float
) -> FloatArray:
    """A touching pedestrian centre (n, 2) at each car ``pose``: a random boundary point of the
    footprint pushed out by u * r_p in a random direction (exactly r_p for half of them)."""
    n = len(pose)
    side = rng.integers(0, 4, n)
    u = rng.random(n)
    length = g.front_m + g.rear_m
    bx = np.select(
        [side == 0, side == 1, side == 2],
        [np.full(n, g.front_m), np.full(n, -g.rear_m), -g.rear_m + u * length],
        -g.rear_m + u * length,
    )
    by = np.select(
        [side == 0, side == 1, side == 2],
        [(2 * u - 1) * g.half_width_m, (2 * u - 1) * g.half_width_m, np.full(n, g.half_width_m)],
        np.full(n, -g.half_width_m),
    )
    out = rng.uniform(-math.pi, math.pi, n)  # push direction (corner regions included)
    push = np.where(rng.random(n) < 0.5, 1.0, rng.random(n)) * r_p_m  # half exactly touch
    lx = bx + push * np.cos(out)
    ly = by + push * np.sin(out)
    c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    return np.column_stack([pose[:, 0] + lx * c - ly * s, pose[:, 1] + lx * s + ly * c])


def _walk_back(
    rng: np.random.Generator, ped_star: FloatArray, k_star: FloatArray, vp_max_mps: float
) -> FloatArray:
    """The displacement (n, 2) [m] each pedestrian walks from its start to ``ped_star`` by
    ``k_star``: straight at top speed (60 %) or two legs at random speeds, a third of them in
    from straight outside (the start = contact - displacement)."""
    n = len(ped_star)
    straight = rng.random(n) < 0.6
    d1 = rng.uniform(-math.pi, math.pi, n)
    outward = rng.random(n) < 0.35
    d1 = np.where(outward, np.arctan2(-ped_star[:, 1], -ped_star[:, 0]), d1)
    d2 = rng.uniform(-math.pi, math.pi, n)
    sp1 = np.where(straight, vp_max_mps, rng.random(n) * vp_max_mps)
    sp2 = rng.random(n) * vp_max_mps
    split = np.where(straight, 1.0, rng.random(n))
    t1, t2 = k_star * split, k_star * (1.0 - split)
    return np.column_stack(
        [
            sp1 * t1 * np.cos(d1) + sp2 * t2 * np.cos(d2),
            sp1 * t1 * np.sin(d1) + sp2 * t2 * np.sin(d2),
        ]
    )


def count_escapes(
    pairs: Pairs, info: SoundInformation | ThesisInformation, report: Report
) -> Report:
    """Evaluate Information for each pair's pedestrian start; count the OFFs (escapes) and the
    misses of the k* slice (slice escapes)."""
    ts = info.config.ts_s
    for i in range(pairs.v0.shape[0]):
        v0, t_f = float(pairs.v0[i]), float(pairs.t_f[i])
        q = pairs.ped_start[i : i + 1]
        res = info.evaluate(0.0, 0.0, 0.0, v0, q, t_f)
        report.pairs += 1
        if not slice_contains(info, v0, q[0], round(float(pairs.k_star[i]) / ts)):
            report.slice_escapes += 1
        if not bool(res.on[0]):
            report.escapes += 1
            if len(report.examples) < 5:
                report.examples.append(
                    {
                        "v0_mps": v0,
                        "t_f_s": t_f,
                        "k_star_s": float(pairs.k_star[i]),
                        "car_x_m": float(pairs.car_pose[i, 0]),
                        "car_y_m": float(pairs.car_pose[i, 1]),
                        "car_psi_rad": float(pairs.car_pose[i, 2]),
                        "ped_x0_m": float(q[0, 0]),
                        "ped_y0_m": float(q[0, 1]),
                    }
                )
    return report


def slice_contains(
    info: SoundInformation | ThesisInformation, v0_mps: float, q: FloatArray, i_k: int
) -> bool:
    """Whether the region of grid time i_k alone (car region and pedestrian disc of that time)
    overlaps for a pedestrian starting at ``q`` (start frame)."""
    cfg = info.config
    if isinstance(info, SoundInformation):
        reg = info.region(v0_mps, i_k + 1)
        return bool((info.dirs @ q - reg.bound[i_k]).max() <= 0.0)
    poly = info.polygons(v0_mps, i_k + 1)[i_k]
    rad = cfg.vp_max_mps * i_k * cfg.ts_s + cfg.r_p_m
    return bool(shapely.dwithin(poly, shapely.Point(q[0], q[1]), rad))


def run(
    n_pairs: int,
    seed: int,
    mode: str,
    profile: VehicleProfile,
    config: IWBConfig,
    chunk: int = 5000,
) -> Report:
    """Sample ``n_pairs`` colliding pairs (seeded) and count escapes of ``mode``
    ('sound' or 'thesis'). Thesis polygons are cached per speed, so v0 is put on a 0.1 m/s grid
    there, and its pedestrian is the exact disc (a little larger than the thesis's 20-gon, so
    escapes counted are the car region's own)."""
    rng = np.random.default_rng(seed)
    info: SoundInformation | ThesisInformation
    if mode == "sound":
        info, grid = SoundInformation(profile, config), None
    elif mode == "thesis":
        info, grid = ThesisInformation(profile, config, exact_disc=True), 0.1
    else:
        raise ValueError(f"unknown Information mode {mode!r}")
    report = Report(mode)
    while report.pairs < n_pairs:
        m = min(chunk, n_pairs - report.pairs)
        pairs = sample_pairs(rng, m + m // 20 + 10, profile, config, v_grid_mps=grid)
        take = min(m, pairs.v0.shape[0])
        sub = Pairs(
            *(
                a[:take]
                for a in (
                    pairs.v0,
                    pairs.t_f,
                    pairs.k_star,
                    pairs.car_pose,
                    pairs.ped_star,
                    pairs.ped_start,
                )
            )
        )
        count_escapes(sub, info, report)
    return report


@dataclass(frozen=True, slots=True)
class ObservationBounds:
    """What the robust sampler's observations may get wrong (docs/sensing.md section 3.1):
    latency/age of the pedestrian measurement [s], its position error [m], the ego's position
    error [m], yaw error [deg] and speed error [m/s]."""

    latency_s: float = 0.3
    ped_pos_m: float = 0.5
    ego_pos_m: float = 0.3
    ego_heading_deg: float = 2.0
    ego_speed_mps: float = 0.3


def _in_disc(rng: np.random.Generator, n: int, radius: FloatArray | float) -> FloatArray:
    """n points in discs of ``radius`` (half of them on the boundary: the worst case)."""
    ang = rng.uniform(-math.pi, math.pi, n)
    rr = np.where(rng.random(n) < 0.5, 1.0, np.sqrt(rng.random(n))) * radius
    return np.column_stack([rr * np.cos(ang), rr * np.sin(ang)])


def run_robust(
    n_pairs: int,
    seed: int,
    profile: VehicleProfile,
    config: IWBConfig,
    bounds: ObservationBounds = ObservationBounds(),
    allowance: float = 1.0,
) -> tuple[Report, Report]:
    """The robust Information (``iwb_robust``) on delayed, noisy observations of colliding
    pairs: each pair's pedestrian is observed ``age`` <= latency ago (it walked at most
    vp_max * age since: its position then is sampled that far from where it starts), with a
    position error <= ped_pos_m, and the ego with position, yaw and speed errors inside the
    bounds. Returns (robust, plain): the robust test's escapes and k*-slice escapes (must be
    0) and those of the plain sound region on the same observations (it has no allowance, so
    its k* slices miss). ``allowance`` scales the robust test's inflation (< 1: a test that
    must fail)."""
    from iwb.core.robust import RobustInformation, UncertaintyBounds

    rng = np.random.default_rng(seed)
    sound = SoundInformation(profile, config)
    robust = RobustInformation(sound)
    eps = math.radians(bounds.ego_heading_deg)
    ub = UncertaintyBounds(bounds.ped_pos_m, bounds.ego_pos_m, eps, bounds.ego_speed_mps)
    rep_r, rep_p = Report("robust"), Report("sound_on_observations")
    while rep_r.pairs < n_pairs:
        m = min(5000, n_pairs - rep_r.pairs)
        pairs = sample_pairs(rng, m + m // 20 + 10, profile, config)
        take = min(m, pairs.v0.shape[0])
        age = rng.uniform(0.0, bounds.latency_s, take)
        age[rng.random(take) < 0.3] = bounds.latency_s
        then = pairs.ped_start[:take] - _in_disc(rng, take, config.vp_max_mps * age)
        z = then + _in_disc(rng, take, bounds.ped_pos_m)
        ego_xy = _in_disc(rng, take, bounds.ego_pos_m)
        ego_psi = rng.uniform(-eps, eps, take)
        v_obs = np.maximum(pairs.v0[:take] + rng.uniform(-1, 1, take) * bounds.ego_speed_mps, 0)
        for i in range(take):
            x, y, psi, v = (
                float(ego_xy[i, 0]),
                float(ego_xy[i, 1]),
                float(ego_psi[i]),
                float(v_obs[i]),
            )
            v_lo, v_hi = max(v - ub.ego_speed_mps, 0.0), v + ub.ego_speed_mps
            t_f = float(pairs.t_f[i])
            need, dist = robust.need_m(x, y, psi, v_lo, v_hi, z[i : i + 1], t_f)
            e_p = ub.ped_pos_m + config.vp_max_mps * age[i]
            delta = allowance * ((e_p + ub.ego_pos_m) * (1.0 + eps) + eps * dist)
            rep_r.pairs += 1
            rep_p.pairs += 1
            if not bool(need[0] <= delta[0]):
                rep_r.escapes += 1
                if len(rep_r.examples) < 5:
                    rep_r.examples.append(
                        {
                            "v0_mps": float(pairs.v0[i]),
                            "age_s": float(age[i]),
                            "need_m": float(need[0]),
                            "delta_m": float(delta[0]),
                        }
                    )
            plain = sound.evaluate(x, y, psi, v, z[i : i + 1], t_f)
            if not bool(plain.on[0]):
                rep_p.escapes += 1
            # The k* slice alone (the sensitive test, see Report): robust and plain.
            i_k = round(float(pairs.k_star[i]) / config.ts_s)
            c, sn = math.cos(psi), math.sin(psi)
            rx, ry = float(z[i, 0]) - x, float(z[i, 1]) - y
            q = np.array([rx * c + ry * sn, ry * c - rx * sn])
            slice_r = robust.region(v_lo, v_hi, i_k + 1).bound[i_k]
            if (sound.dirs @ q - slice_r).max() > delta[0]:
                rep_r.slice_escapes += 1
            if (sound.dirs @ q - sound.region(v, i_k + 1).bound[i_k]).max() > 0.0:
                rep_p.slice_escapes += 1
    return rep_r, rep_p


REPORT_COLUMNS = schema("mode:str pairs:int escapes:int slice_escapes:int seed:int profile:str")
"""The columns of a report table (:func:`write_reports`)."""
SOUNDNESS_TABLE = Table("summary.csv", REPORT_COLUMNS)
"""Escape counts per construction (``--out``, results/soundness/summary.csv)."""
ROBUST_SOUNDNESS_TABLE = Table("robust.csv", REPORT_COLUMNS)
"""Escape counts on late, noisy observations (``--robust-out``)."""


def write_reports(reports: Sequence[Report], path: Path, seed: int, profile: str) -> None:
    """Write one CSV row per construction (:data:`REPORT_COLUMNS`; counts, no timings, so the
    same seed gives the same bytes)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(list(REPORT_COLUMNS))
        for rep in reports:
            w.writerow([rep.mode, rep.pairs, rep.escapes, rep.slice_escapes, seed, profile])


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwb.soundness``: the counts of ``iwb soundness``, also written to ``--out``
    (CSV, see :func:`write_reports`). Exit 1 if the sound region has an escape."""
    ap = argparse.ArgumentParser(prog="python -m iwb.soundness", description=main.__doc__)
    ap.add_argument("--pairs", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--modes", default="sound,thesis")
    ap.add_argument("--profile", default="carmaker_demo")
    ap.add_argument("--out", type=Path, default=Path("results/soundness/summary.csv"))
    ap.add_argument(
        "--robust-out",
        type=Path,
        default=None,
        help="also run the robust Information on delayed, noisy observations "
        "(ObservationBounds defaults) and write its counts here",
    )
    args = ap.parse_args(argv)
    profile, config = load_profile(args.profile), IWBConfig()
    if args.robust_out is not None:
        t0 = time.perf_counter()
        r_rob, r_plain = run_robust(args.pairs, args.seed, profile, config)
        for rep in (r_rob, r_plain):
            print(
                f"{rep.mode:>21}: {rep.pairs} colliding pairs seen late and noisily "
                f"({ObservationBounds()}), escapes {rep.escapes}, k*-slice escapes "
                f"{rep.slice_escapes}  "
                f"[{time.perf_counter() - t0:.1f} s]"
            )
        write_reports([r_rob, r_plain], args.robust_out, args.seed, args.profile)
        if r_rob.escapes or r_rob.slice_escapes:
            return 1
    reports = []
    for mode in args.modes.split(","):
        t0 = time.perf_counter()
        rep = run(args.pairs, args.seed, mode, profile, config)
        print(
            f"{mode:>6}: {rep.pairs} colliding pairs, escapes (Information OFF) {rep.escapes}, "
            f"k*-slice escapes {rep.slice_escapes}  [{time.perf_counter() - t0:.1f} s]"
        )
        reports.append(rep)
    write_reports(reports, args.out, args.seed, args.profile)
    print(f"wrote {args.out}", file=sys.stderr)
    return 1 if any(r.mode == "sound" and r.escapes > 0 for r in reports) else 0


if __name__ == "__main__":
    raise SystemExit(main())
