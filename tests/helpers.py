"""Helpers shared by the test modules (imported as ``helpers``: pytest puts tests/ on the path;
the tiny scenario and ``write`` are in ``tiny_scenario``)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from iwb import study as iwb_study

ROOT = Path(__file__).resolve().parents[1]
"""The checkout's root."""


def cli(
    *args: str, cwd: Path = ROOT, timeout_s: float | None = None
) -> subprocess.CompletedProcess[str]:
    """``python -m iwb.cli *args`` in ``cwd``, output captured, never raising (but after
    ``timeout_s``)."""
    return subprocess.run(
        [sys.executable, "-m", "iwb.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        check=False,
        timeout=timeout_s,
    )


def edit_profile(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The ego profile as edited by hand (gamma_s 1.1 -> 3.0), as the studies' keys see it."""
    edited = tmp_path / "sumo_ego_edited.toml"
    edited.write_text('base = "sumo_ego"\n[braking]\ngamma_s = 3.0\n')
    real = iwb_study.profile_file
    monkeypatch.setattr(
        iwb_study,
        "profile_file",
        lambda ref, rel=None: edited if ref == "sumo_ego" else real(ref, rel),
    )
