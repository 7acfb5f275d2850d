"""Information soundness (docs/model.md section 6): no admissible colliding pair escapes the sound
region; the thesis construction does escape (flaws 1-2)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from iwb.core.information import SoundInformation, _SoundRegion
from iwb.core.params import IWBConfig, load_profile
from iwb.core.units import kmh_to_mps
from iwb.soundness import Report, count_escapes, run, sample_pairs

PROFILE = load_profile()
CONFIG = IWBConfig()


def test_sound_region_has_no_escapes_on_10k_pairs() -> None:
    report = run(10_000, seed=7, mode="sound", profile=PROFILE, config=CONFIG)
    assert report.pairs == 10_000
    assert report.escapes == 0, report.examples
    assert report.slice_escapes == 0


def test_sampled_pairs_really_touch_and_are_admissible() -> None:
    rng = np.random.default_rng(3)
    pairs = sample_pairs(rng, 500, PROFILE, CONFIG)
    assert pairs.v0.shape[0] > 450  # only numerically grazing contacts are dropped
    walked = np.hypot(*(pairs.ped_star - pairs.ped_start).T)
    assert (walked <= CONFIG.vp_max_mps * pairs.k_star + 1e-9).all()
    assert (pairs.k_star <= pairs.t_f + 1e-9).all()
    # The car cannot have moved further than full acceleration allows, nor backwards past 0.
    lim = PROFILE.limits
    reach = pairs.v0 * pairs.k_star + 0.5 * lim.ax_max_mps2 * pairs.k_star**2
    assert (np.hypot(pairs.car_pose[:, 0], pairs.car_pose[:, 1]) <= reach + 1e-6).all()


def test_shrunken_region_is_caught() -> None:
    """The check has power: the region shrunk by 10 cm lets sampled contacts escape."""
    info = SoundInformation(PROFILE, CONFIG, shared=False)
    original = info._build

    def shrunk(v_a: float, v_b: float, n_k: int) -> _SoundRegion:
        reg = original(v_a, v_b, n_k)
        return dataclasses.replace(reg, bound=reg.bound - 0.1, union=reg.union - 0.1)

    info._build = shrunk  # type: ignore[method-assign]
    pairs = sample_pairs(np.random.default_rng(11), 4000, PROFILE, CONFIG)
    report = count_escapes(pairs, info, Report("shrunk"))
    assert report.slice_escapes > 0


def test_thesis_construction_escapes() -> None:
    """docs/model.md section 6.7, flaws 1-2: constant-control arcs and ax_last = -v/k miss
    reachable footprints."""
    report = run(1500, seed=5, mode="thesis", profile=PROFILE, config=CONFIG)
    assert report.escapes > 0
    assert report.slice_escapes >= report.escapes


@pytest.mark.parametrize("v_kmh", [0.0, 10.0, 30.0, 50.0])
def test_region_starts_as_footprint(v_kmh: float) -> None:
    """At k = 0 the region is the car rectangle grown by r_p (support values exact)."""
    info = SoundInformation(PROFILE, CONFIG)
    reg = info.region(kmh_to_mps(v_kmh), 10)
    g = PROFILE.geometry
    beta = info.beta
    expect = (
        np.maximum(g.front_m * np.cos(beta), -g.rear_m * np.cos(beta))
        + g.half_width_m * np.abs(np.sin(beta))
        + CONFIG.r_p_m
    )
    assert np.allclose(reg.bound[0], expect, atol=1e-9)


@pytest.mark.parametrize("v_kmh", [0.0, 10.0, 40.0, 70.0])
def test_extent_contains_every_information_on_pedestrian(v_kmh: float) -> None:
    """The observed range of an adaptive plug-in (SoundInformation.extent_m): no pedestrian
    beyond it is ever ON, and it is not loose by more than the polygon factor 1/cos(pi/M)."""
    prof, cfg = load_profile("sumo_ego"), IWBConfig()
    info = SoundInformation(prof, cfg, shared=False)
    v, t_f = kmh_to_mps(v_kmh), 3.0
    r = info.extent_m(v, t_f)
    rng = np.random.default_rng(7)
    ang = rng.uniform(-np.pi, np.pi, 20000)
    rad = r * np.sqrt(rng.uniform(0.0, 1.6, 20000))  # up to 1.26 r
    peds = np.column_stack([rad * np.cos(ang) + 3.0, rad * np.sin(ang) - 2.0])
    on = info.evaluate(3.0, -2.0, 0.7, v, peds, t_f).on
    assert on.any() and (~on).any()
    assert rad[on].max() <= r
    assert rad[on].max() >= r * np.cos(np.pi / cfg.sound_directions) * 0.9
