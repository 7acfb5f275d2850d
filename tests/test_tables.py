"""Every study has the one shape (iwb.study.Study) and every committed table matches the schema
declared next to its writer (iwb.tables)."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest

from iwb.batch import RUN_TABLE
from iwb.experiments import traffic, traffic_report
from iwb.experiments.readme import BLOCKS, RESULTS_TEMPLATE, STUDIES
from iwb.tables import Table, TableError, read_table, schema

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"
RUN_TABLES = [
    "scenario1_min_distance.csv",
    "sudden_changes.csv",
    "scenario2_min_distance.csv",
    "ncap/c*.csv",
    "ncap/nearmiss*.csv",
    "ncap/layers/*.csv",
]


def _files(folder: str, table: Table) -> list[Path]:
    if table is RUN_TABLE:
        return [p for g in RUN_TABLES for p in RESULTS.glob(g) if p.name != "cells.csv"]
    base = RESULTS / folder
    units = sorted(base.glob(f"runs/*/{table.name}"))
    if any(
        table is t for t in (traffic.EGOS_TABLE, traffic.ACTIVATIONS_TABLE, traffic.TRACK_TABLE)
    ):
        return units  # a simulation's own tables; the suite's have more columns
    if any(
        table is t
        for t in (traffic_report.SUITE_EGOS_TABLE, traffic_report.SUITE_ACTIVATIONS_TABLE)
    ):
        return [base / table.name]
    return [p for p in [base / table.name, *units] if p.is_file()]


def test_every_block_of_the_template_has_one_study() -> None:
    markers = set(re.findall(r"<!-- BEGIN generated:([\w-]+) -->", RESULTS_TEMPLATE.read_text()))
    names = [name for s in STUDIES for name in s.blocks]
    assert sorted(names) == sorted(set(names)) == sorted(markers) == sorted(BLOCKS)


def test_every_committed_table_matches_its_schema() -> None:
    read = 0
    for study in STUDIES:
        for table in study.tables:
            for path in _files(study.folder, table):
                if path.stat().st_size > 1:  # a simulation without equipped cars: no header
                    df = table.read(path)
                    assert list(df.columns)[: len(table.columns)] == [
                        c for c in table.columns if c in df.columns
                    ]
                    read += 1
    assert read > 100


def test_the_loader_gives_what_pandas_gives(tmp_path: Path) -> None:
    path = tmp_path / "t.csv"
    path.write_text("a,b,c\n1,,x\n2,2.5,None\n")
    t = Table("t.csv", schema("a:int b:float c:str"))
    pd.testing.assert_frame_equal(read_table(path, t), pd.read_csv(path))
    empty = Table("t.csv", schema("a:int b:float c:str"), missing="empty")
    assert read_table(path, empty).c.tolist() == ["x", "None"]


def test_the_loader_checks_columns_and_kinds(tmp_path: Path) -> None:
    path = tmp_path / "t.csv"
    path.write_text("a,b\n1,x\n")
    with pytest.raises(TableError, match=r"column b of table t\.csv is not float"):
        read_table(path, Table("t.csv", schema("a:int b:float")))
    with pytest.raises(TableError, match=r"columns \['c'\] of table t\.csv missing"):
        read_table(path, Table("t.csv", schema("a:int b:str c:str")))
    with pytest.raises(TableError, match=r"columns \['b'\] not in table"):
        read_table(path, Table("t.csv", schema("a:int")))
    assert list(read_table(path, Table("t.csv", schema("a:int"), more=True)).columns) == ["a", "b"]
    with pytest.raises(ValueError, match="bad column"):
        schema("a:integer")
