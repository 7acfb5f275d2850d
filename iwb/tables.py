"""The column schema of every CSV table a study writes, and the one loader that reads them back.

A :class:`Table` is declared next to the code that writes it (docs/README.md "Results"): its
file name, its columns in the writer's order with their kind (``"str"``, ``"int"``,
``"float"``, ``"bool"``), which columns a writer adds only sometimes, and how missing values
are spelled. :func:`read_table` reads a file with the table's options and checks the columns
against the schema; it never converts a column (an integer column with a missing value stays
pandas' float, as ``pd.read_csv`` makes it), so what is read is what the writer meant and the
text generated from it does not depend on the loader.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

if TYPE_CHECKING:
    import pandas as pd

Kind = Literal["str", "int", "float", "bool"]
"""A column's kind: ``str`` (any text; pandas infers numbers where every value is one),
``int`` (integers, float only where a value is missing), ``float`` (numbers), ``bool``."""


class TableError(ValueError):
    """A table file that does not match its schema; the message names the file and column."""


@dataclass(frozen=True, eq=False)
class Table:
    """A CSV table's schema: ``name`` (file name in its study's folder), ``columns`` (name ->
    kind, in the writer's order), ``optional`` (columns written only sometimes), ``more``
    (other columns allowed, e.g. a per-run table's per-slot columns), ``missing``: ``"pandas"``
    (pandas' default spellings of a missing value) or ``"empty"`` (only an empty cell), and
    ``text`` (every column read as text, nothing missing: a unit's row file)."""

    name: str
    columns: Mapping[str, Kind]
    optional: frozenset[str] = field(default_factory=frozenset)
    more: bool = False
    missing: Literal["pandas", "empty"] = "pandas"
    text: bool = False

    def read(self, path: Path) -> pd.DataFrame:
        """The table at ``path`` (:func:`read_table`)."""
        return read_table(path, self)

    def with_columns(self, name: str, first: Mapping[str, Kind], last: Mapping[str, Kind]) -> Table:
        """A table named ``name`` with ``first`` before and ``last`` after these columns."""
        cols: dict[str, Kind] = {**first, **self.columns, **last}
        return Table(name, cols, self.optional, self.more, self.missing, self.text)


def _options(table: Table) -> dict[str, Any]:
    if table.text:
        return {"dtype": str, "keep_default_na": False}
    if table.missing == "empty":
        return {"keep_default_na": False, "na_values": [""]}
    return {}


def _matches(col: pd.Series, kind: Kind) -> bool:
    """Whether pandas' inferred column fits ``kind`` (an all-missing column fits any)."""
    k = col.dtype.kind
    values = col.dropna()
    if kind == "str" or values.empty:
        return True
    if kind == "float":
        return k in "iuf"
    if kind == "int":
        return k in "iu" or (k == "f" and bool((values == values.round()).all()))
    return k == "b" or set(values.astype(str)) <= {"True", "False"}


def read_table(path: Path, table: Table) -> pd.DataFrame:
    """Read the CSV at ``path`` as ``table``: pandas' inference with the table's missing-value
    options, then every required column present, no unknown one (unless ``table.more``) and
    each column of its kind (:class:`TableError` otherwise). The values and dtypes are those of
    ``pd.read_csv`` with the same options."""
    import pandas as pd

    df = pd.read_csv(path, **_options(table))
    missing = [c for c in table.columns if c not in df.columns and c not in table.optional]
    if missing:
        raise TableError(f"{path}: columns {missing} of table {table.name} missing")
    if not table.more:
        unknown = [c for c in df.columns if c not in table.columns]
        if unknown:
            raise TableError(f"{path}: columns {unknown} not in table {table.name}")
    if not table.text:
        for c, kind in table.columns.items():
            if c in df.columns and not _matches(df[c], kind):
                raise TableError(f"{path}: column {c} of table {table.name} is not {kind}")
    return df
