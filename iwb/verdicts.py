"""Machine-readable verdicts of the studies' targets (docs/usage.md "Verdicts for CI"): every
row of a study's target table in results/README.md (``target | goal | measured | verdict``)
as a :class:`Target`, read from the study's committed tables, and written as a JUnit XML
report (:func:`junit_xml`: one ``<testsuite>`` per study, one ``<testcase>`` per target) or a
JSON report (:func:`to_json`), so that a CI job can gate on a study (``iwb verdicts``).

The targets come from the studies' own code, never a copy of it: traffic and robustness have a
target-row function (their private ``_target_rows``, called here on the tables read with the
study's schema); fleet and falsify build their targets inside ``readme_block``, so their rows
are read back from the markdown that block renders (the very table of results/README.md).
Why here and not in :class:`iwb.study.Study`: the study modules' sources are part of the keys
of their committed results (:func:`iwb.study.sources`), so editing one to expose its targets
would re-run the study. The next time those studies are re-run, :data:`REGISTRY` should move
into ``Study`` as a ``targets`` field (and fleet and falsify get a target-row function).
"""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Literal, cast, get_args

from iwb.experiments import falsify, fleet, robustness, traffic_report
from iwb.experiments import markdown as md
from iwb.study import Study
from iwb.tables import Table, TableError

if TYPE_CHECKING:
    import pandas as pd

Outcome = Literal["met", "missed", "not judged"]
"""A target's outcome: its goal ``met``, ``missed``, or ``not judged`` (a goal the results
cannot decide, e.g. fleet's fall with penetration in a window without contacts; a JUnit
``<skipped>``)."""
OUTCOMES: tuple[Outcome, ...] = get_args(Outcome)


class VerdictError(Exception):
    """A missing results file or folder, an unknown study or an unknown verdict; the message
    is one line naming the study (and the row or file)."""


@dataclass(frozen=True)
class Target:
    """One target of a study: its ``name`` (the table's first cell, unique in the study), its
    ``goal`` and ``measured`` value as the study renders them, its :data:`Outcome` and the
    ``detail`` of the verdict (the study's verdict cell, e.g. ``missed by 7.2``)."""

    study: str
    name: str
    goal: str
    measured: str
    outcome: Outcome
    detail: str

    @property
    def passed(self) -> bool:
        """Whether the goal is met."""
        return self.outcome == "met"

    @property
    def missed(self) -> bool:
        """Whether the goal is missed (what ``--fail-on-miss`` fails on)."""
        return self.outcome == "missed"


NOT_JUDGED: Mapping[str, str] = {
    "no contacts at any level in this window (nothing to fall)": (
        "no contacts at any penetration level in this window: nothing to fall"
    ),
}
"""Verdict cells that judge nothing (fleet: a window without contacts), with the reason."""
MISSED_PREFIXES = ("missed by ", "missed: ")
"""How the studies say by how much a target is missed (traffic: ``missed by X``;
robustness and fleet: ``missed: X``); a bare ``missed`` (fleet, falsify) or ``not met`` too."""


def outcome_of(study: str, name: str, verdict: str) -> tuple[Outcome, str]:
    """The outcome and detail of a target row's ``verdict`` cell: ``met``; ``missed`` /
    ``missed by X`` / ``missed: X`` / ``not met``; a cell of :data:`NOT_JUDGED`. Anything else
    (``yes``, a number, an empty verdict) is a :class:`VerdictError`: an unknown verdict never
    passes."""
    if verdict == "met":
        return "met", verdict
    if verdict in ("missed", "not met") or verdict.startswith(MISSED_PREFIXES):
        return "missed", verdict
    if verdict in NOT_JUDGED:
        return "not judged", NOT_JUDGED[verdict]
    raise VerdictError(f"{study}: target {name!r}: unknown verdict {verdict!r}")


def targets_of_rows(study: str, rows: Sequence[Sequence[str]]) -> list[Target]:
    """:class:`Target` s of a study's target rows ``[target, goal, measured, verdict]`` (the
    rows of ``md.md_table(["target", "goal", "measured", ""], rows)``). A row with neither a
    goal nor a verdict is a figure reported beside the targets, not a target (robustness: each
    controller's breakdown), and is left out."""
    out: list[Target] = []
    for row in rows:
        if len(row) != 4:
            raise VerdictError(f"{study}: target row {list(row)!r} has {len(row)} cells, not 4")
        name, goal, measured, verdict = (str(c).strip() for c in row)
        if not goal and not verdict:
            continue
        outcome, detail = outcome_of(study, name, verdict)
        out.append(Target(study, name, goal, measured, outcome, detail))
    names = [t.name for t in out]
    dup = next((n for n in names if names.count(n) > 1), None)
    if dup is not None:
        raise VerdictError(f"{study}: target {dup!r} appears twice")
    if not out:
        raise VerdictError(f"{study}: no targets in the results")
    return out


# ----------------------------------------------------------------------------- reading


def _folder(results: Path, study: Study) -> Path:
    """The study's folder under the results folder ``results`` (VerdictError if missing)."""
    path = results / study.folder
    if not path.is_dir():
        raise VerdictError(f"{study.name}: results folder {path} is missing")
    return path


def _read(results: Path, study: Study, table: Table) -> pd.DataFrame:
    """The study's committed ``table`` under ``results``, read with its schema."""
    path = _folder(results, study) / table.name
    if not path.is_file():
        raise VerdictError(f"{study.name}: results file {path} is missing")
    try:
        return table.read(path)
    except TableError as exc:
        raise VerdictError(f"{study.name}: {exc}") from None


def _block(results: Path, study: Study, name: str) -> str:
    """The study's README block ``name`` rendered from ``results`` (its tables read there)."""
    _folder(results, study)
    try:
        return study.blocks[name](results)
    except md.ReadmeError as exc:
        why = str(exc).removeprefix(f"generated:{name}: ")
        raise VerdictError(f"{study.name}: {why}") from None


TARGET_HEAD = ("target", "goal", "measured", "")
"""The header of every study's target table."""


def table_rows(study: str, text: str, head: Sequence[str] = TARGET_HEAD) -> list[list[str]]:
    """The rows of the markdown table with header ``head`` in ``text`` (as
    :func:`iwb.experiments.markdown.md_table` renders it; VerdictError if there is none)."""
    lines = text.splitlines()
    want = md.md_table(head, []).splitlines()
    at = next((i for i in range(len(lines) - 1) if lines[i : i + 2] == want), None)
    if at is None:
        raise VerdictError(f"{study}: no table {' | '.join(head)} in its README block")
    rows = []
    for line in lines[at + 2 :]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.removeprefix("|").removesuffix("|").split("|")])
    return rows


def traffic_targets(results: Path) -> list[Target]:
    """Real SUMO traffic (``traffic/summary.csv``): the targets per network and walkers of
    the default controller and driver (:func:`iwb.experiments.traffic_report._target_rows`)."""
    df = _read(results, traffic_report.STUDY, traffic_report.SUMMARY_TABLE)
    df["where"] = df.network + " / " + df.ped_model  # as traffic_report.readme_block does
    return targets_of_rows("traffic", traffic_report._target_rows(df))


def robustness_targets(results: Path) -> list[Target]:
    """Imperfect knowledge (``robustness/summary.csv``, ``reliability.csv``,
    ``breakdown.csv``; :func:`iwb.experiments.robustness._target_rows`)."""
    tables = (robustness.SUMMARY_TABLE, robustness.RELIABILITY_TABLE, robustness.BREAKDOWN_TABLE)
    sm, rel, brk = (_read(results, robustness.STUDY, t) for t in tables)
    return targets_of_rows("robustness", robustness._target_rows(sm, rel, brk))


def fleet_targets(results: Path) -> list[Target]:
    """Fleets (``fleet/levels.csv``, ``sims.csv``; the cost over bare SUMO from
    ``bench/bench.csv`` when it is there): the target table of fleet's README block."""
    text = _block(results, fleet.STUDY, "fleet")
    return targets_of_rows("fleet", table_rows("fleet", text))


FALSIFY_TARGET = re.compile(
    r"Target \((?P<name>[^)]+)\): \*\*(?P<verdict>[a-z ]+)\*\* "
    r"\((?P<tpe>[-\d.]+) vs (?P<rnd>[-\d.]+);"
)
"""The sentence of falsify's README block that states its one target."""


def falsify_targets(results: Path) -> list[Target]:
    """Falsification (``falsify/tpe.csv``, ``random.csv``, ``worst.csv``, ``manifest.json``):
    the search's worst case at least as bad as random sampling's, as falsify's README block
    states it."""
    text = " ".join(_block(results, falsify.STUDY, "falsify").split())
    m = FALSIFY_TARGET.search(text)
    if m is None:
        raise VerdictError("falsify: no 'Target (...): **verdict**' sentence in its README block")
    row = [
        m["name"],
        "worst badness of optuna TPE >= worst of random sampling",
        f"{m['tpe']} vs {m['rnd']}",
        m["verdict"],
    ]
    return targets_of_rows("falsify", [row])


# Not a field of Study: the study modules are hashed into the keys of their committed results,
# so the registry lives here until those studies are re-run (then: Study(targets=...)).
TargetsFn = Callable[[Path], list[Target]]
"""A study's targets from a results folder (the repository's ``results/`` or a copy)."""
REGISTRY: Mapping[str, TargetsFn] = {
    "traffic": traffic_targets,
    "robustness": robustness_targets,
    "fleet": fleet_targets,
    "falsify": falsify_targets,
}
"""Every study with targets, in results/README.md's order. The others (validation,
calibration, ncap, ncap_points, doe, margin, bench, other) render no verdicts (bench lists
goals beside its figures but judges none)."""


def collect(results: Path, studies: Sequence[str] = ()) -> dict[str, list[Target]]:
    """The targets of ``studies`` (default: all of :data:`REGISTRY`) from the results folder
    ``results``; an unknown study or a missing folder is a one-line VerdictError."""
    names = list(studies) or list(REGISTRY)
    unknown = [n for n in names if n not in REGISTRY]
    if unknown:
        raise VerdictError(
            f"unknown study {unknown[0]!r} (studies with targets: {', '.join(REGISTRY)})"
        )
    if not results.is_dir():
        raise VerdictError(f"results folder {results} does not exist")
    return {n: REGISTRY[n](results) for n in dict.fromkeys(names)}


# ----------------------------------------------------------------------------- reports


def totals(targets: Sequence[Target]) -> dict[str, int]:
    """Counts: ``targets``, and per outcome (``met``, ``missed``, ``not_judged``)."""
    out = {"targets": len(targets)}
    for o in OUTCOMES:
        out[o.replace(" ", "_")] = sum(t.outcome == o for t in targets)
    return out


def _counts(targets: Sequence[Target]) -> dict[str, str]:
    """The JUnit count attributes of a suite of ``targets``."""
    n = totals(targets)
    return {
        "tests": str(n["targets"]),
        "failures": str(n["missed"]),
        "errors": "0",
        "skipped": str(n["not_judged"]),
    }


def junit_xml(by_study: Mapping[str, Sequence[Target]]) -> bytes:
    """A JUnit XML report: ``<testsuites>`` with one ``<testsuite name=study>`` per study and
    one ``<testcase classname="iwb.<study>" name=target>`` per target; a missed target has a
    ``<failure message="goal ..., measured ...">``, a target not judged a ``<skipped>``. No
    timestamps, times or host names: the same targets give the same bytes."""
    every = [t for ts in by_study.values() for t in ts]
    root = ET.Element("testsuites", {"name": "iwb verdicts", **_counts(every)})
    for study, targets in by_study.items():
        suite = ET.SubElement(root, "testsuite", {"name": study, **_counts(targets)})
        for t in targets:
            case = ET.SubElement(suite, "testcase", classname=f"iwb.{study}", name=t.name)
            if t.missed:
                msg = f"goal {t.goal}, measured {t.measured}"
                ET.SubElement(case, "failure", message=msg, type="missed").text = t.detail
            elif not t.passed:
                ET.SubElement(case, "skipped", message=t.detail)
    ET.indent(root)
    xml: bytes = ET.tostring(root, encoding="utf-8", xml_declaration=True)
    return xml + b"\n"


def to_json(by_study: Mapping[str, Sequence[Target]]) -> str:
    """A JSON report: ``studies`` (study -> its targets, each with ``passed``), ``totals``
    (study -> counts of :func:`totals`) and ``total`` (all studies)."""
    doc = {
        "studies": {
            s: [{**asdict(t), "passed": t.passed} for t in ts] for s, ts in by_study.items()
        },
        "totals": {s: totals(ts) for s, ts in by_study.items()},
        "total": totals([t for ts in by_study.values() for t in ts]),
    }
    return json.dumps(doc, indent=2, ensure_ascii=False) + "\n"


def from_json(text: str) -> dict[str, list[Target]]:
    """The targets of a :func:`to_json` report (``passed`` is derived, not read)."""
    doc = json.loads(text)
    out: dict[str, list[Target]] = {}
    for study, rows in doc["studies"].items():
        out[study] = []
        for r in rows:
            if r["outcome"] not in OUTCOMES:
                raise VerdictError(f"{study}: target {r['name']!r}: bad outcome {r['outcome']!r}")
            outcome = cast(Outcome, r["outcome"])
            out[study].append(
                Target(study, r["name"], r["goal"], r["measured"], outcome, r["detail"])
            )
    return out


def summary_lines(by_study: Mapping[str, Sequence[Target]]) -> list[str]:
    """A short table for a terminal: per study its counts, then one line per target (``met``,
    ``MISSED`` with goal and measured value, ``--`` not judged)."""
    mark = {"met": "met", "missed": "MISSED", "not judged": "--"}
    lines = []
    for study, targets in by_study.items():
        n = totals(targets)
        lines.append(
            f"{study}: {n['targets']} target{'s' * (n['targets'] != 1)}, {n['met']} met, "
            f"{n['missed']} missed, "
            f"{n['not_judged']} not judged"
        )
        for t in targets:
            more = f" (goal {t.goal}, measured {t.measured})" if t.missed else ""
            lines.append(f"  {mark[t.outcome]:<6} {t.name}{more}")
    return lines
