"""Markdown for the generated blocks of README.md and results/README.md (docs/README.md
"Layout"): reading a study's committed files under ``results/`` (a missing one is a
:class:`ReadmeError` naming the block) and the few formats every block shares. Each study renders
its own blocks with these (its ``readme_block``); :mod:`iwb.experiments.readme` only loops over
the studies."""

from __future__ import annotations

import json
import re
import textwrap
import tomllib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from iwb.tables import Table, TableError

RESULTS_TEMPLATE = Path(__file__).with_name("results_template.md")
"""The prose of results/README.md, with an empty marked block for every study's block."""
RESULTS_README = "results/README.md"
"""Where the README's headline links point (relative to the repository root)."""


class ReadmeError(Exception):
    """A missing marker or results file; the message is one line naming the block."""


def results_file(results_dir: Path, rel: str, block: str) -> Path:
    """``results_dir / rel``; a missing file is a :class:`ReadmeError` naming ``block``."""
    path = results_dir / rel
    if not path.is_file():
        raise ReadmeError(f"generated:{block}: results file {path} is missing")
    return path


def read_results(results_dir: Path, rel: str, block: str, table: Table) -> pd.DataFrame:
    """The committed table ``rel`` under ``results_dir``, read as ``table`` (one that does not
    match its schema is a :class:`ReadmeError` too)."""
    try:
        return table.read(results_file(results_dir, rel, block))
    except TableError as exc:
        raise ReadmeError(f"generated:{block}: {exc}") from None


def read_tables(results_dir: Path, folder: str, block: str, *tables: Table) -> list[pd.DataFrame]:
    """The committed ``tables`` of the study folder ``folder`` under ``results_dir``."""
    return [read_results(results_dir, f"{folder}/{t.name}", block, t) for t in tables]


def read_json(results_dir: Path, rel: str, block: str) -> dict[str, Any]:
    """The committed JSON file ``rel`` (a manifest)."""
    data: dict[str, Any] = json.loads(results_file(results_dir, rel, block).read_text())
    return data


def read_toml(results_dir: Path, rel: str, block: str) -> dict[str, Any]:
    """The committed TOML file ``rel`` (a calibrated profile)."""
    with results_file(results_dir, rel, block).open("rb") as fh:
        return tomllib.load(fh)


def num(x: float) -> str:
    """Shortest plain form of a parameter value (10.0 -> '10', 2.5 -> '2.5')."""
    return f"{float(x):g}"


def span(values: pd.Series) -> str:
    """``min..max`` of ``values`` in :func:`num` form."""
    return f"{num(values.min())}..{num(values.max())}"


def uniq(values: pd.Series) -> list[float]:
    """The distinct values, sorted, as floats."""
    return sorted(float(v) for v in values.unique())


def md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A markdown table (an empty cell is a single space)."""

    def line(cells: Sequence[str]) -> str:
        return "|" + "|".join(f" {c} " if c else " " for c in cells) + "|"

    return "\n".join([line(header), "|" + "---|" * len(header), *(line(r) for r in rows)])


def collisions_of(df: pd.DataFrame, controller: str) -> tuple[int, int]:
    """(collisions, runs) of ``controller`` in a run table."""
    sub = df[df.controller == controller]
    return int(sub.collision.sum()), len(sub)


def wrap(text: str, width: int = 95) -> str:
    """Fill a prose paragraph to ``width`` columns without starting a line with markdown syntax
    (a lone sign, ``>`` or ``12.`` would turn the line into a list or a quote)."""
    tokens: list[str] = []
    for w in text.split(" "):
        if tokens and (tokens[-1].rsplit("\0", 1)[-1] in GLUE or re.fullmatch(r"\d+[.)]", w)):
            tokens[-1] += "\0" + w
        else:
            tokens.append(w)
    lines = textwrap.wrap(" ".join(tokens), width, break_long_words=False, break_on_hyphens=False)
    return "\n".join(lines).replace("\0", " ")


GLUE = {"+", "-", "*", ">", "<", "<=", ">=", "=", "/", "->"}


def paragraphs(*parts: str) -> str:
    """Join paragraphs and tables with blank lines, prose filled by :func:`wrap`."""
    return "\n\n".join(p if p.startswith("|") else wrap(p) for p in parts)


def us(x: float) -> str:
    """Microseconds: one decimal below 100 us, whole (with thousands separators) above."""
    return f"{x:.1f}" if x < 100 else f"{round(x):,}"


def captioned(caption: str, table: str) -> list[str]:
    """Lines of a block part: a blank line, the caption, a blank line, the table."""
    return ["", caption, "", table]


def headline(result: str, figure: str, section: str) -> list[list[str]]:
    """README.md's headline row (result, figure, link to results/README.md's ``section``)."""
    return [[result, figure, section_link(section)]]


def slug(heading: str) -> str:
    """GitHub's anchor of a markdown heading (lower case, punctuation dropped, spaces -> -)."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lstrip("#").strip().lower())
    return text.replace(" ", "-")


def section_link(title: str) -> str:
    """A link to the results/README.md section whose heading starts with ``title``."""
    for line in RESULTS_TEMPLATE.read_text(encoding="utf-8").splitlines():
        if line.startswith("#") and line.lstrip("#").strip().startswith(title):
            return f"[{title}]({RESULTS_README}#{slug(line)})"
    raise ReadmeError(f"generated:headline: no section {title!r} in {RESULTS_TEMPLATE}")
