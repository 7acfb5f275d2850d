"""iwb.verdicts and ``iwb verdicts`` (docs/usage.md "Verdicts for CI") on the committed results
(read only) and on a copy of one table altered so that a target flips from met to missed."""

from __future__ import annotations

import json
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from iwb import verdicts
from iwb.cli import main
from iwb.experiments import traffic_report

RESULTS = Path(__file__).resolve().parents[1] / "results"


@pytest.fixture(scope="module")
def committed() -> dict[str, list[verdicts.Target]]:
    return verdicts.collect(RESULTS)


def test_every_registered_study_has_targets(committed: dict[str, list[verdicts.Target]]) -> None:
    assert list(committed) == list(verdicts.REGISTRY)
    for study, targets in committed.items():
        assert targets, study
        assert all(t.study == study and t.name and t.goal for t in targets)
        assert all(t.passed == (t.detail == "met") for t in targets)


def test_junit_counts_and_structure(committed: dict[str, list[verdicts.Target]]) -> None:
    raw = verdicts.junit_xml(committed)
    assert raw == verdicts.junit_xml(committed)  # same inputs, same bytes
    assert b"timestamp" not in raw and b"hostname" not in raw
    root = ET.fromstring(raw)
    assert root.tag == "testsuites"
    every = [t for ts in committed.values() for t in ts]
    assert int(root.get("tests", "")) == len(every)
    assert int(root.get("failures", "")) == sum(t.missed for t in every)
    assert [s.get("name") for s in root] == list(committed)
    for suite in root:
        assert suite.tag == "testsuite"
        targets = committed[str(suite.get("name"))]
        cases = list(suite)
        assert all(c.tag == "testcase" for c in cases)
        assert int(suite.get("tests", "")) == len(cases) == len(targets)
        assert int(suite.get("failures", "")) == sum(t.missed for t in targets)
        assert int(suite.get("skipped", "")) == sum(t.outcome == "not judged" for t in targets)
        assert suite.get("errors") == "0"
        for case, t in zip(cases, targets, strict=True):
            assert case.get("classname") == f"iwb.{t.study}"
            assert case.get("name") == t.name
            fail = case.find("failure")
            assert (fail is not None) == t.missed
            if fail is not None:
                assert fail.get("message") == f"goal {t.goal}, measured {t.measured}"
                assert fail.text == t.detail


def test_a_missed_target_is_a_failure(committed: dict[str, list[verdicts.Target]]) -> None:
    missed = next(t for t in committed["traffic"] if t.missed)
    root = ET.fromstring(verdicts.junit_xml({"traffic": [missed]}))
    (case,) = root.iter("testcase")
    fail = case.find("failure")
    assert fail is not None and fail.text is not None and fail.text.startswith("missed")


def test_a_target_not_judged_is_skipped() -> None:
    verdict = "no contacts at any level in this window (nothing to fall)"
    (t,) = verdicts.targets_of_rows("fleet", [["fall", "monotonic", "0 -> 0", verdict]])
    assert not t.passed and not t.missed
    root = ET.fromstring(verdicts.junit_xml({"fleet": [t]}))
    assert root.get("skipped") == "1" and root.get("failures") == "0"
    (case,) = root.iter("testcase")
    assert case.find("skipped") is not None and case.find("failure") is None


def test_json_round_trips(committed: dict[str, list[verdicts.Target]]) -> None:
    text = verdicts.to_json(committed)
    assert verdicts.from_json(text) == committed
    doc = json.loads(text)
    every = [t for ts in committed.values() for t in ts]
    assert doc["total"]["targets"] == len(every)
    assert doc["total"]["met"] + doc["total"]["missed"] + doc["total"]["not_judged"] == len(every)
    assert all(r["passed"] == (r["outcome"] == "met") for rs in doc["studies"].values() for r in rs)


@pytest.mark.parametrize(
    ("verdict", "outcome"),
    [
        ("met", "met"),
        ("missed", "missed"),
        ("missed by 7.2", "missed"),
        ("missed: 0.091 off", "missed"),
        ("not met", "missed"),
        ("no contacts at any level in this window (nothing to fall)", "not judged"),
    ],
)
def test_known_verdicts(verdict: str, outcome: str) -> None:
    assert verdicts.outcome_of("s", "t", verdict)[0] == outcome


@pytest.mark.parametrize("verdict", ["yes", "3", "", "MET", "metx"])
def test_an_unknown_verdict_is_an_error(verdict: str) -> None:
    with pytest.raises(verdicts.VerdictError, match="fleet: target 'row 1'"):
        verdicts.targets_of_rows("fleet", [["row 1", "0", "0", verdict]])


def test_rows_without_goal_and_verdict_are_figures() -> None:
    rows = [["a", "0", "0", "met"], ["figure", "", "3 ms", ""]]
    assert [t.name for t in verdicts.targets_of_rows("robustness", rows)] == ["a"]


def _flip(tmp_path: Path) -> Path:
    """A results folder whose traffic summary has one vehicle collision of the targets'
    controller on the grid (the committed one has none)."""
    out = tmp_path / "results"
    (out / "traffic").mkdir(parents=True)
    src = RESULTS / "traffic" / traffic_report.SUMMARY_TABLE.name
    shutil.copy(src, out / "traffic" / src.name)
    df = traffic_report.SUMMARY_TABLE.read(out / "traffic" / src.name)
    sel = (
        (df.network == "grid")
        & (df.controller == traffic_report.DEFAULT_CONTROLLER)
        & (df.driver == "attentive")
        & (df.knowledge == "truth")
    )
    assert sel.sum() == 1 and int(df.loc[sel, "vehicle_collisions"].iloc[0]) == 0
    df.loc[sel, "vehicle_collisions"] = 1
    df.to_csv(out / "traffic" / src.name, index=False)
    return out


def test_an_altered_table_flips_a_target(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    name = f"collisions with vehicles, {traffic_report.DEFAULT_CONTROLLER}, grid / striping"
    before = {t.name: t for t in verdicts.traffic_targets(RESULTS)}
    assert before[name].passed
    results = _flip(tmp_path)
    after = {t.name: t for t in verdicts.traffic_targets(results)}
    assert after[name].missed and after[name].detail == "missed by 1"
    assert [n for n in before if before[n].outcome != after[n].outcome] == [name]
    junit = tmp_path / "report.xml"
    assert main(["verdicts", "traffic", "--results", str(results), "--junit", str(junit)]) == 0
    case = next(c for c in ET.parse(junit).getroot().iter("testcase") if c.get("name") == name)
    assert case.find("failure") is not None
    assert main(["verdicts", "traffic", "--results", str(results), "--fail-on-miss"]) == 1
    assert f"MISSED {name} (goal 0, measured 1)" in capsys.readouterr().out


def test_cli_reports_and_exit_codes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    junit, report = tmp_path / "a" / "v.xml", tmp_path / "v.json"
    argv = ["verdicts", "falsify", "--results", str(RESULTS)]
    assert main([*argv, "--junit", str(junit), "--json", str(report), "--fail-on-miss"]) == 0
    assert ET.parse(junit).getroot().get("tests") == "1"
    assert list(json.loads(report.read_text())["studies"]) == ["falsify"]
    capsys.readouterr()
    assert main(["verdicts", "nope", "--results", str(RESULTS)]) == 2
    err = capsys.readouterr().err.strip()
    assert "'nope'" in err and "traffic, robustness, fleet, falsify" in err
    assert len(err.splitlines()) == 1
    assert main(["verdicts", "traffic", "--results", str(tmp_path / "none")]) == 2
    assert str(tmp_path / "none") in capsys.readouterr().err
    assert main(["verdicts", "fleet", "--results", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"iwb: error: fleet: results folder {tmp_path / 'fleet'} is missing"
