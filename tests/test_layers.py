"""The package's layering: every import points down (docs/README.md "Layering")."""

from __future__ import annotations

import ast
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "iwb"
LAYERS: tuple[tuple[str, ...], ...] = (
    ("iwb.core", "iwb.paths", "iwb.tables"),
    ("iwb.sumo",),
    ("iwb.scenario",),
    ("iwb.cases",),
    ("iwb.batch",),
    ("iwb.study",),
    ("iwb.experiments", "iwb.soundness", "iwb.bench", "iwb.scaling", "iwb.verdicts"),
    ("iwb.cli", "iwb.native"),
)
"""Lowest first: a module may import from its own layer and the ones above it in this list."""
SUMO_PACKAGES = {"libsumo", "traci", "sumolib", "sumo"}


def _module(src: Path) -> str:
    parts = src.relative_to(PKG.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(src: Path) -> list[str]:
    names: list[str] = []
    for node in ast.walk(ast.parse(src.read_text())):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.append(node.module)
    return names


def _layer(module: str) -> int | None:
    for i, prefixes in enumerate(LAYERS):
        if any(module == p or module.startswith(p + ".") for p in prefixes):
            return i
    return None


def test_every_module_has_a_layer() -> None:
    modules = [_module(src) for src in PKG.rglob("*.py")]
    assert [m for m in modules if m != "iwb" and _layer(m) is None] == []


def test_dependencies_point_one_way() -> None:
    """core <- sumo <- scenario <- cases <- batch <- experiments <- cli, nothing upwards."""
    for src in PKG.rglob("*.py"):
        here = _layer(_module(src))
        for name in _imports(src):
            there = _layer(name)
            if here is None or there is None:
                continue
            assert there <= here, f"{_module(src)} imports {name}"


def test_core_and_scenarios_never_import_sumo() -> None:
    """The pure model and the scenario data need no SUMO (neither iwb.sumo nor SUMO's own
    packages)."""
    sources = [*(PKG / "core").glob("*.py"), PKG / "scenario.py", PKG / "paths.py"]
    for src in sources:
        for name in _imports(src):
            assert name.split(".")[0] not in SUMO_PACKAGES, f"{src.name} imports {name}"
            assert not name.startswith("iwb.sumo"), f"{src.name} imports {name}"


def test_the_check_can_fail(tmp_path: Path) -> None:
    """An upward import is caught (the rule is not vacuous)."""
    bad = tmp_path / "bad.py"
    bad.write_text("from iwb.batch import run_batch\nimport iwb.cli\n")
    sumo = _layer("iwb.sumo.plugin")
    assert sumo == 1
    ups = [n for n in _imports(bad) if (_layer(n) or 0) > sumo]
    assert ups == ["iwb.batch", "iwb.cli"]
