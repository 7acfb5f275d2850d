"""README.md's generated result blocks equal what iwb.experiments.readme makes of results/."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pandas as pd
import pytest

from iwb.experiments.readme import BLOCKS, ReadmeError, main, render_blocks, update_readme

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
RESULTS = ROOT / "results"


@pytest.fixture
def results_copy(tmp_path: Path) -> Path:
    """The committed results/ tables (no plots) in a scratch folder."""
    dst = tmp_path / "results"
    shutil.copytree(RESULTS, dst, ignore=shutil.ignore_patterns("*.png", "*.jsonl"))
    return dst


def test_committed_readme_is_generated_from_committed_results() -> None:
    assert not update_readme(README, RESULTS, check=True), (
        "README.md's generated blocks are stale: run `make readme`"
    )


def test_every_block_is_marked_once_in_the_readme() -> None:
    text = README.read_text()
    for name in BLOCKS:
        assert text.count(f"<!-- BEGIN generated:{name} -->") == 1
        assert text.count(f"<!-- END generated:{name} -->") == 1


def test_rendering_is_deterministic() -> None:
    assert render_blocks(RESULTS) == render_blocks(RESULTS)


def test_edited_results_change_the_block_and_the_readme(results_copy: Path, tmp_path: Path) -> None:
    before = render_blocks(results_copy)
    csv = results_copy / "scenario1_min_distance.csv"
    df = pd.read_csv(csv)
    worst = df[df.controller == "iwb"].min_distance_m.idxmax()
    df.loc[worst, "min_distance_m"] = 2.345
    df.to_csv(csv, index=False)
    after = render_blocks(results_copy)
    assert after["validation"] != before["validation"]
    assert "2.35 m (60 km/h)" in after["validation"]
    assert {k for k in before if before[k] != after[k]} == {"validation"}

    readme = tmp_path / "README.md"
    shutil.copy(README, readme)
    assert update_readme(readme, results_copy, check=True)
    assert readme.read_bytes() == README.read_bytes()  # check only compares
    assert update_readme(readme, results_copy)
    assert "2.35 m (60 km/h)" in readme.read_text()
    assert not update_readme(readme, results_copy, check=True)


def test_missing_marker_names_the_block(tmp_path: Path) -> None:
    readme = tmp_path / "README.md"
    readme.write_text(README.read_text().replace("<!-- END generated:ncap -->\n", ""))
    with pytest.raises(ReadmeError, match=r"block 'ncap': marker '<!-- END generated:ncap -->'"):
        update_readme(readme, RESULTS)


def test_missing_results_file_names_the_block(results_copy: Path) -> None:
    (results_copy / "bench" / "bench.csv").unlink()
    with pytest.raises(ReadmeError, match=r"generated:bench: results file .*bench\.csv"):
        render_blocks(results_copy)


def test_cli_exits_2_with_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    readme = tmp_path / "README.md"
    readme.write_text("no markers here\n")
    with pytest.raises(SystemExit) as exc:
        main(["--readme", str(readme), "--results", str(RESULTS)])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "generated:validation" in err
    assert readme.read_text() == "no markers here\n"


def test_cli_check_reports_stale(results_copy: Path, tmp_path: Path) -> None:
    readme = tmp_path / "README.md"
    shutil.copy(README, readme)
    bench = results_copy / "bench" / "bench.csv"
    text = bench.read_text()
    stale = re.sub(r"^closed_loop_ratio,[^,]+,", "closed_loop_ratio,9.75,", text, flags=re.M)
    assert stale != text
    bench.write_text(stale)
    args = ["--readme", str(readme), "--results", str(results_copy)]
    assert main([*args, "--check"]) == 1
    assert main(args) == 0
    assert "**9.75x**" in readme.read_text()
