"""Inputs refused with one line before they can do harm: controller names (one spelling per
controller, TTC thresholds in range), sensing values outside physical ranges, a track the
robust IWB cannot decide on, scenario names that are not a file stem, and the NCAP calculator
script's temporary folder."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import stat
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from iwb import cli
from iwb.core.params import ConfigError, IWBConfig, load_profile
from iwb.core.perception import Percept
from iwb.core.registry import check_name, make_controller
from iwb.core.robust import RobustIWBController
from iwb.core.sensing import (
    EgoNoiseSpec,
    OnboardSpec,
    TrackerSpec,
    V2XSpec,
    load_sensing,
    sensing_from_mapping,
)
from iwb.core.state import EgoState, StateError
from iwb.core.units import kmh_to_mps
from iwb.experiments import ncap_layers, robustness, traffic
from iwb.scenario import load_scenario

ROOT = Path(__file__).parents[1]
SCENARIO1 = (ROOT / "scenarios" / "scenario1.toml").read_text()
DEFAULT_CONTROLLERS = 'controllers = ["iwb", "none"]'


def _scenario(tmp_path: Path, old: str, new: str) -> Path:
    assert old in SCENARIO1
    path = tmp_path / "s.toml"
    path.write_text(SCENARIO1.replace(old, new))
    return path


# ----------------------------------------------------------------------------- controller names


def test_one_ttc_controller_has_one_spelling() -> None:
    """Spellings of the same threshold map to one name; the names in committed tables and the
    experiments' controller lists are their own canonical spelling."""
    for spelling in ("ttc1.5", "ttc1.50", "ttc01.5", "ttc001.500"):
        assert check_name(spelling) == "ttc1.5"
    assert check_name("ttc2") == check_name("ttc2.00") == "ttc2.0"
    shipped = {*robustness.CONTROLLERS, *traffic.CONTROLLERS, "ttc1.0", "ttc2.0", "ttc0.5"}
    for name in shipped:
        assert check_name(name) == name


@pytest.mark.parametrize("second", ["ttc1.50", "ttc01.5", "ttc1.5"])
def test_a_controller_listed_under_two_spellings_is_listed_twice(
    tmp_path: Path, second: str
) -> None:
    path = _scenario(tmp_path, DEFAULT_CONTROLLERS, f'controllers = ["iwb", "ttc1.5", "{second}"]')
    with pytest.raises(ConfigError) as err:
        load_scenario(path)
    msg = str(err.value)
    assert msg.startswith("key 'controllers[2]' repeats controllers[1]") and "counted twice" in msg
    assert (f"('{second}' is 'ttc1.5')" in msg) == (second != "ttc1.5")
    assert "\n" not in msg


@pytest.mark.parametrize("name", ["ttc0", "ttc0.0", "ttc000", "ttc61", "ttc" + "9" * 400])
def test_a_ttc_threshold_out_of_range_is_refused(tmp_path: Path, name: str) -> None:
    with pytest.raises(ConfigError, match=rf"controller '{name}': the TTC threshold must be in"):
        check_name(name)
    path = _scenario(tmp_path, DEFAULT_CONTROLLERS, f'controllers = ["iwb", "{name}"]')
    with pytest.raises(ConfigError, match=r"key 'controllers\[1\]': controller 'ttc"):
        load_scenario(path)
    with pytest.raises(ConfigError, match="TTC threshold"):
        make_controller(name, load_profile("sumo_ego"), IWBConfig())


def test_a_fleet_policy_canonicalises_and_checks_its_controller() -> None:
    """EquipPolicy's controller: one spelling, and an unknown name fails when the policy is
    made (not at the first departure)."""
    from iwb.sumo.fleet import EquipPolicy

    assert EquipPolicy(controller="ttc1.50").controller == "ttc1.5"
    with pytest.raises(ConfigError, match="controller 'ttc0': the TTC threshold"):
        EquipPolicy(controller="ttc0")
    with pytest.raises(ConfigError, match="unknown controller 'iwbb'"):
        EquipPolicy(controller="iwbb")


def test_iwb_run_with_controller_ttc0_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    """Before any SUMO start: exit status 2 and one error line, no traceback."""
    assert cli.main(["run", "scenario1", "--controller", "ttc0"]) == 2
    err = capsys.readouterr().err
    assert err == (
        "iwb: error: controller 'ttc0': the TTC threshold must be in (0, 60] s "
        "(ttc<seconds>, e.g. ttc1.5)\n"
    )


# ----------------------------------------------------------------------------- sensing ranges


@pytest.mark.parametrize(
    ("table", "key", "value", "rule"),
    [
        ("onboard", "pos_sigma_m", 1e300, "in [0, 10] m"),
        ("onboard", "speed_sigma_mps", 50.0, "in [0, 10] m/s"),
        ("onboard", "heading_sigma_deg", 720.0, "in [0, 180] deg"),
        ("onboard", "latency_s", 30.0, "in [0, 2] s"),
        ("onboard", "jitter_s", 1e9, "in [0, 2] s"),
        ("onboard", "rate_hz", 1e6, "in (0, 1000] Hz"),
        ("onboard", "range_m", 1e5, "in (0, 500] m"),
        ("onboard", "mount_x_m", 1e6, "in [-20, 20] m"),
        ("onboard", "mount_yaw_deg", 1e9, "in [-360, 360] deg"),
        ("onboard", "dropout_frames", 1e12, "in [1, 1000] frames"),
        ("v2x", "pos_sigma_m", 1e300, "in [0, 10] m"),
        ("v2x", "latency_s", 100.0, "in [0, 2] s"),
        ("v2x", "range_m", 1e7, "in (0, 2000] m"),
        ("v2x", "t_gen_max_s", 1e6, "in (0, 60] s"),
        ("v2x", "d_pos_m", 1e6, "in [0, 100] m"),
        ("ego", "pos_sigma_m", 1e300, "in [0, 10] m"),
        ("ego", "actuation_delay_s", 60.0, "in [0, 2] s"),
        ("ego", "correlation_s", 1e9, "in [0, 100] s"),
        ("tracker", "accel_sigma_mps2", 1e200, "in (0, 20] m/s^2"),
        ("tracker", "timeout_s", 1e9, "in (0, 60] s"),
        ("tracker", "min_pos_sigma_m", 1e300, "in (0, 10] m"),
    ],
)
def test_a_sensing_value_outside_its_physical_range_is_refused(
    tmp_path: Path, table: str, key: str, value: float, rule: str
) -> None:
    path = tmp_path / "spec.toml"
    path.write_text(f"[{table}]\n{key} = {value!r}\n")
    with pytest.raises(ConfigError) as err:
        load_sensing(path)
    assert str(err.value) == f"key '{table}.{key}' must be {rule}, got {value!r} in {path}"


@pytest.mark.parametrize(
    "make",
    [
        lambda: OnboardSpec(pos_sigma_m=math.inf),
        lambda: OnboardSpec(latency_s=math.nan),
        lambda: V2XSpec(jitter_s=math.inf),
        lambda: EgoNoiseSpec(speed_sigma_mps=math.nan),
        lambda: TrackerSpec(timeout_s=math.inf),
    ],
)
def test_a_non_finite_sensing_value_from_python_is_refused(make: object) -> None:
    """TOML floats are checked finite by the loader; specs built in Python are checked too."""
    with pytest.raises(ConfigError, match=r"^key '\w+' must be in .*, got (inf|nan)$"):
        make()  # type: ignore[operator]


def test_every_numeric_sensing_key_has_a_documented_range() -> None:
    doc = (ROOT / "docs" / "sensing.md").read_text()
    table = doc.split("| keys | range |", 1)[1].split("\n\n", 1)[0]
    for cls in (OnboardSpec, V2XSpec, EgoNoiseSpec, TrackerSpec):
        for f in dataclasses.fields(cls):
            if f.type in ("float", "float | None"):
                assert f"{f.name}`" in table, f"{cls.__name__}.{f.name}"


def test_the_documented_true_false_sensing_keys_load(tmp_path: Path) -> None:
    """``measures_velocity`` and ``occlusion`` (docs/sensing.md section 1) from TOML."""
    path = tmp_path / "spec.toml"
    path.write_text("[onboard]\nmeasures_velocity = false\nocclusion = false\n")
    onboard = load_sensing(path).onboard
    assert onboard is not None and not onboard.measures_velocity and not onboard.occlusion
    path.write_text("[onboard]\nmeasures_velocity = 1\n")
    with pytest.raises(ConfigError) as err:
        load_sensing(path)
    assert (
        str(err.value) == f"key 'onboard.measures_velocity' must be true or false in {path}, got 1"
    )


def test_every_shipped_sensing_spec_is_in_range() -> None:
    """The shipped spec files, the robustness suite's cells and the documented example."""
    files = sorted((ROOT / "scenarios" / "sensing").glob("*.toml"))
    assert files
    for f in files:
        load_sensing(f)
    for cell in robustness.CELLS:
        robustness.sensing_for(cell, 1)
    doc = (ROOT / "docs" / "sensing.md").read_text()
    example = doc.split("```toml\n", 1)[1].split("```", 1)[0]
    sensing_from_mapping(tomllib.loads(example))


# ----------------------------------------------------------------------------- the robust IWB

CONFIG = IWBConfig()
PROFILE = load_profile("sumo_ego")


def _robust_brakes(cov: np.ndarray, steps: int = 200) -> bool:
    """iwb_robust at 40 km/h towards a pedestrian standing in the lane 30 m ahead, with the
    given track covariance every step: whether it brakes."""
    ctrl = RobustIWBController(PROFILE, CONFIG)
    v, x = kmh_to_mps(40), 0.0
    for _ in range(steps):
        peds = np.array([[30.0, 0.0, 0.0, 0.0]])
        percept = Percept(
            ["p"], peds, np.full(1, CONFIG.r_p_m), False, cov=cov[None], age_s=np.zeros(1)
        )
        if ctrl.decide(EgoState(x, 0.0, 0.0, v), percept).braking:
            return True
        x += v * CONFIG.ts_s
    return False


def test_robust_iwb_refuses_a_non_finite_track_covariance() -> None:
    """A finite covariance brakes; a NaN or infinite one is a StateError naming the track (not
    a silent non-braking, as the NaN comparisons of the tests would give)."""
    assert _robust_brakes(np.eye(4) * 0.01)
    for bad in (math.nan, math.inf):
        cov = np.eye(4) * 0.01
        cov[0, 0] = bad
        with pytest.raises(StateError, match=r"^iwb_robust: pedestrian 'p' has a non-finite track"):
            _robust_brakes(cov)


def test_robust_iwb_refuses_a_non_finite_track_age() -> None:
    ctrl = RobustIWBController(PROFILE, CONFIG)
    peds = np.array([[30.0, 0.0, 0.0, 0.0]])
    percept = Percept(["p"], peds, np.full(1, CONFIG.r_p_m), False, age_s=np.array([math.nan]))
    with pytest.raises(StateError, match="non-finite track age"):
        ctrl.decide(EgoState(0.0, 0.0, 0.0, 10.0), percept)


# ----------------------------------------------------------------------------- scenario names


@pytest.mark.parametrize(
    "name", ["../../x", "a/b", "/abs", "", ".hidden", "x..y", "..", "a\\b", "x y", "random_01:"]
)
def test_a_scenario_name_must_be_a_plain_file_stem(tmp_path: Path, name: str) -> None:
    path = _scenario(tmp_path, 'name = "scenario1"', f"name = {json.dumps(name)}")
    with pytest.raises(ConfigError) as err:
        load_scenario(path)
    assert str(err.value) == (
        "key 'name' must be a plain file stem (letters, digits, '_', '-', '+', '.'; no path, no "
        f"'..'), got {name!r} in {path}"
    )
    sc = load_scenario(ROOT / "scenarios" / "scenario1.toml")
    with pytest.raises(ConfigError, match="key 'name' must be a plain file stem"):
        dataclasses.replace(sc, name=name)


def test_every_shipped_scenario_name_is_a_file_stem() -> None:
    """Shipped scenarios and the committed falsified cases load; the experiments' generated
    names (falsify, ncap layers) are stems too."""
    files = [
        *(f for f in (ROOT / "scenarios").rglob("*.toml") if "sensing" not in f.parts),
        *(ROOT / "results" / "falsify" / "cases").glob("*.toml"),
    ]
    assert len(files) > 20
    for f in files:
        sc = load_scenario(f)
        assert Path("results", f"{sc.name}.csv").parent == Path("results")
    sc = load_scenario(ROOT / "scenarios" / "scenario1.toml")
    for name in ("falsify_tpe", "falsify_random", "tpe_01", "random_10"):
        dataclasses.replace(sc, name=name)
    for scen, variants in ncap_layers.LAYERS.items():
        for variant in variants:
            dataclasses.replace(sc, name=f"{scen}_{variant.name}")  # e.g. cpna_ped+3kmh


# ----------------------------------------------------------------------------- the NCAP script

FAKE_PYTHON3 = """#!/bin/sh
# python3 -m venv DIR: records DIR and its parent's mode; refuses outside $TMPDIR
[ "$1" = "-m" ] && [ "$2" = "venv" ] || exit 2
echo "$3" >> "$LOG"
stat -c %a "$(dirname "$3")" >> "$LOG"
case "$3" in "$TMPDIR"/*) ;; *) exit 3 ;; esac
mkdir -p "$3/bin"
printf '#!/bin/sh\\nexit 0\\n' > "$3/bin/pip"
printf '#!/bin/sh\\ncat > /dev/null\\necho "CPNA day,40,0.0,0,Green"\\n' > "$3/bin/python"
chmod +x "$3/bin/pip" "$3/bin/python"
"""


def test_ncap_calculator_check_uses_a_private_temporary_folder(tmp_path: Path) -> None:
    """The script (in a copy of the repo layout, with a fake python3 that makes a fake
    calculator venv) builds the venv in a fresh 0700 folder under $TMPDIR, compares, and
    removes the folder; it names no fixed path in the shared temp folder."""
    text = (ROOT / "scripts" / "ncap_calculator_check.sh").read_text()
    assert "/tmp/" not in text.replace("${TMPDIR:-/tmp}/", "") and "mktemp -d" in text
    repo, fake_bin, tmp = tmp_path / "repo", tmp_path / "bin", tmp_path / "tmp"
    (repo / "scripts").mkdir(parents=True)
    (repo / ".venv" / "bin").mkdir(parents=True)
    fake_bin.mkdir()
    tmp.mkdir()
    script = repo / "scripts" / "ncap_calculator_check.sh"
    script.write_text(text)
    venv_python = repo / ".venv" / "bin" / "python"
    venv_python.write_text(f'#!/bin/sh\nexec "{sys.executable}" "$@"\n')
    venv_python.chmod(0o755)
    python3 = fake_bin / "python3"
    python3.write_text(FAKE_PYTHON3)
    python3.chmod(0o755)
    log = tmp_path / "venv.log"
    env = {k: v for k, v in os.environ.items() if k != "ENC_VENV"}
    env.update(PATH=f"{fake_bin}:/usr/bin:/bin", TMPDIR=str(tmp), LOG=str(log))
    out = subprocess.run(
        ["bash", str(script)], env=env, capture_output=True, text=True, timeout=120, check=False
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout == "1 cells compared with euroncap-rating-2026: 0 differ\n"
    venv, mode = log.read_text().split()
    assert Path(venv).parent.parent == tmp and Path(venv).parent.name.startswith("iwb-ncap-check.")
    assert stat.S_IMODE(int(mode, 8)) == 0o700
    assert list(tmp.iterdir()) == []  # removed on exit
