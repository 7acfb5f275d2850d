"""The column schema of every CSV table a study writes, and the one loader that reads them back.

A :class:`Table` is declared next to the code that writes it (docs/README.md "Layout"): its
file name, its columns in the writer's order with their kind (:data:`Kind`, written
``schema("name:kind ...")``), which columns a writer adds only sometimes, and how missing values
are spelled. :func:`read_table` reads a file with the table's options and checks the columns
against the schema; it never converts a column (an integer column with a missing value stays
pandas' float, as ``pd.read_csv`` makes it), so what is read is what the writer meant and the
text generated from it does not depend on the loader.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, cast

if TYPE_CHECKING:
    import pandas as pd

Kind = Literal["str", "text", "int", "float", "bool"]
"""A column's kind: ``str`` (text; pandas infers numbers where every value is one, as in any
``pd.read_csv``), ``text`` (always read as text: names that may look like numbers), ``int``
(integers; pandas' float where a value is missing), ``float`` (numbers), ``bool``."""
Missing = Literal["pandas", "empty", "none"]
"""How a table spells a missing value: ``pandas`` (pandas' defaults: empty, ``NA``, ``nan``,
...), ``empty`` (only an empty cell; ``None`` or ``NA`` stay text) or ``none`` (nothing is
missing: an empty cell is the empty text)."""


KINDS: frozenset[str] = frozenset({"str", "text", "int", "float", "bool"})


def schema(spec: str) -> dict[str, Kind]:
    """Columns from ``"name:kind name:kind ..."`` (whitespace-separated, in the writer's
    order; :data:`Kind`)."""
    cols: dict[str, Kind] = {}
    for item in spec.split():
        name, _, kind = item.partition(":")
        if kind not in KINDS or name in cols:
            raise ValueError(f"bad column {item!r} in a table schema")
        cols[name] = cast(Kind, kind)
    return cols


class TableError(ValueError):
    """A table file that does not match its schema; the message names the file and column."""


@dataclass(frozen=True, eq=False)
class Table:
    """A CSV table's schema: ``name`` (its file name in its study's folder), ``columns`` (name
    -> kind, in the writer's order), ``optional`` (columns written only sometimes), ``more``
    (further columns allowed, e.g. per-slot columns) and how it spells a missing value."""

    name: str
    columns: Mapping[str, Kind]
    optional: frozenset[str] = field(default_factory=frozenset)
    more: bool = False
    missing: Missing = "pandas"

    def read(self, path: Path) -> pd.DataFrame:
        """The table at ``path`` (:func:`read_table`)."""
        return read_table(path, self)


def _options(table: Table) -> dict[str, Any]:
    opts: dict[str, Any] = {}
    if table.missing == "empty":
        opts = {"keep_default_na": False, "na_values": [""]}
    elif table.missing == "none":
        opts = {"keep_default_na": False}
    text = {c: str for c, kind in table.columns.items() if kind == "text"}
    if text:
        opts["dtype"] = text
    return opts


def _matches(col: pd.Series, kind: Kind) -> bool:
    """Whether a column read by pandas holds values of ``kind`` (missing values aside; an empty
    text counts as missing)."""
    import pandas as pd

    values = col.dropna()
    if col.dtype.kind not in "iufb":
        values = values[values.astype(str) != ""]
    if kind in ("str", "text") or values.empty:
        return True
    if kind == "bool":
        return col.dtype.kind == "b" or set(values.astype(str)) <= {"True", "False"}
    nums = pd.to_numeric(values, errors="coerce") if values.dtype.kind not in "iuf" else values
    if nums.dtype.kind == "b" or bool(nums.isna().any()):
        return False
    return kind == "float" or bool((nums == nums.round()).all())


def read_table(path: Path, table: Table) -> pd.DataFrame:
    """Read the CSV at ``path`` as ``table``: ``pd.read_csv`` with the table's missing-value
    spelling and its ``text`` columns as text, then every required column present, no unknown
    one (unless ``table.more``) and each column's values of its kind (:class:`TableError`
    otherwise). Nothing is converted: the values and dtypes are ``pd.read_csv``'s."""
    import pandas as pd

    df = pd.read_csv(path, **_options(table))
    missing = [c for c in table.columns if c not in df.columns and c not in table.optional]
    if missing:
        raise TableError(f"{path}: columns {missing} of table {table.name} missing")
    if not table.more:
        unknown = [c for c in df.columns if c not in table.columns]
        if unknown:
            raise TableError(f"{path}: columns {unknown} not in table {table.name}")
    for c, kind in table.columns.items():
        if c in df.columns and not _matches(df[c], kind):
            raise TableError(f"{path}: column {c} of table {table.name} is not {kind}")
    return df
