"""Keyed study units (:mod:`iwb.study`): keys from exact inputs, results reused only under
their recorded key (folders and journals), units of other inputs kept, failures retried."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from iwb import study
from iwb.experiments.traffic import braunschweig_config
from iwb.study import FolderStore, JournalStore, Unit, run_units


def _write(args: tuple[dict[str, Any], Path]) -> dict[str, Any]:
    """A unit that writes one file (in a worker); ``fail`` makes it fail."""
    task, folder = args
    if task.get("fail"):
        raise ValueError(f"unit {task['n']} fails")
    (folder / "out.txt").write_text(f"{task['n']} {task['t']!r}\n")
    return {"status": "ok", "error": "", "n": task["n"], "t": task["t"]}


def _row(task: dict[str, Any]) -> dict[str, Any]:
    return {"status": "ok", "n": task["n"], "half": task["n"] / 2}


def _units(ts: list[float], **extra: Any) -> list[Unit[dict[str, Any]]]:
    return [
        Unit(f"u{n}", {"n": n, "t": t, **extra}, {"n": n, "t_end_s": t}) for n, t in enumerate(ts)
    ]


def test_keys_hold_exact_floats_and_the_profile_content(tmp_path: Path) -> None:
    assert study.unit_key({"t_end_s": 30.0}) != study.unit_key({"t_end_s": 30.4})
    assert study.unit_key({"a": 1, "b": (1.5, 2)}) == study.unit_key({"b": [1.5, 2], "a": 1})
    base = tmp_path / "p.toml"
    base.write_text('base = "sumo_ego"\n')
    same = study.profile_inputs(base)
    assert same == study.profile_inputs("sumo_ego")
    base.write_text('base = "sumo_ego"\ndescription = "another text"\n')
    assert study.profile_inputs(base) == same  # the description does not change a run
    edited = tmp_path / "q.toml"
    edited.write_text('base = "sumo_ego"\n[braking]\ngamma_s = 3.0\n')
    assert study.profile_inputs(edited)["braking"]["gamma_s"] == 3.0
    # SUMO's Braunschweig scenario: the configuration and every input file it names
    files = study.sumocfg_inputs(braunschweig_config())
    assert {"fokr_bs_demo.sumocfg", "fokr_bs_demo/fokr_bs.net.xml.gz"} <= set(files)
    assert "fokr_bs_demo/15_16_veh.trips.xml.gz" in files and len(files) == 7
    assert "missing" not in files.values()


def test_folder_units_are_reused_only_under_their_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    store = FolderStore(tmp_path / "runs")
    units = _units([30.0, 30.0, 30.0])
    rep = run_units(units, store, _write, name="t", workers=1)
    assert (rep.reused, rep.ran, rep.failed) == (0, 3, [])
    folders = [store.folder(u) for u in units]
    first = {f: (f / "out.txt").read_bytes() for f in folders}
    keys = {f: json.loads((f / "key.json").read_text())["key"] for f in folders}
    assert [keys[f] for f in folders] == [u.key for u in units]
    assert capsys.readouterr().out.splitlines()[0] == (
        "t: reused 0 of 3 runs (inputs unchanged), running 3"
    )
    rep = run_units(units, store, _write, name="t", workers=1)
    assert (rep.reused, rep.ran) == (3, 0)
    assert rep.line() == f"t: reused 3 of 3 runs (inputs unchanged), ran 0; kept in {store.root}"
    assert {f: (f / "out.txt").read_bytes() for f in folders} == first
    # a folder without its key record, one with a wrong key, a killed run's temporary folder
    (folders[0] / "key.json").unlink()
    rec = json.loads((folders[1] / "key.json").read_text())
    (folders[1] / "key.json").write_text(json.dumps({**rec, "key": "0" * 64}))
    (store.root / ".tmp-u2-killed").mkdir()
    rep = run_units(units, store, _write, name="t", workers=1)
    assert (rep.reused, rep.ran) == (1, 2)
    assert sorted(p.name for p in store.root.iterdir()) == sorted(f.name for f in folders)
    # 30.4 s is not 30 s: a new unit; the 30 s one stays (kept, not in the report's rows);
    # a failing unit is reported, leaves nothing and is not recorded (run again next time)
    later = _units([30.0, 30.4, 30.0])
    bad = Unit("u3", {"n": 3, "t": 1.0, "fail": True}, {"n": 3})
    rep = run_units([*later, bad], store, _write, name="t", workers=1)
    assert (rep.reused, rep.ran, rep.others) == (2, 2, 1)
    assert rep.failed == ["u3: ValueError: unit 3 fails"] and rep.rows[3]["status"] == "error"
    assert rep.rows[1]["t"] == 30.4 and (folders[1] / "out.txt").read_text() == "1 30.0\n"
    assert (store.folder(later[1]) / "out.txt").read_text() == "1 30.4\n"
    assert not store.folder(bad).exists() and store.recorded(bad) is None
    assert len(list(store.root.iterdir())) == 4


def test_journal_units_are_reused_by_key_and_a_torn_line_is_ignored(tmp_path: Path) -> None:
    path = tmp_path / "runs.journal.jsonl"
    units = _units([1.0, 2.0, 3.0])
    rep = run_units(units, JournalStore(path), _row, name="j", workers=1)
    assert rep.ran == 3 and [r["half"] for r in rep.rows] == [0.0, 0.5, 1.0]
    with path.open("a") as fh:
        fh.write('{"run_id": "u9", "key": "ab')  # a SIGKILL mid-write
    rep = run_units(units, JournalStore(path), _row, name="j", workers=1)
    assert (rep.reused, rep.ran) == (3, 0) and [r["n"] for r in rep.rows] == [0, 1, 2]
    assert [list(r) for r in rep.rows] == [["status", "n", "half"]] * 3  # columns in order
    rep = run_units(_units([1.0, 2.5, 3.0]), JournalStore(path), _row, name="j", workers=1)
    assert (rep.reused, rep.ran, rep.others) == (2, 1, 1)
    assert len(path.read_text().splitlines()) == 5  # the journal is only appended to


class _CtrlCAfterMkdir(FolderStore):
    """A folder store whose second temporary folder is made just as Ctrl-C arrives (after
    ``mkdtemp``, before the runner knows the folder): the window the study's Ctrl-C test
    once hit on a loaded machine."""

    made = 0

    def workdir(self, unit: Unit[Any]) -> Path:
        folder = super().workdir(unit)
        self.made += 1
        if self.made == 2:
            raise KeyboardInterrupt
        return folder


def test_ctrl_c_as_a_temporary_folder_is_made_leaves_none_behind(tmp_path: Path) -> None:
    """Ctrl-C between making a unit's temporary folder and running it: the study stops in
    one line (InterruptedBatchError), the finished unit is kept and no ``.tmp-`` folder
    stays (the store sweeps its root when the run ends)."""
    store = _CtrlCAfterMkdir(tmp_path / "runs")
    units = _units([30.0, 30.0, 30.0])
    with pytest.raises(study.InterruptedBatchError, match="interrupted: "):
        run_units(units, store, _write, name="t", workers=1)
    left = sorted(p.name for p in store.root.iterdir())
    assert not [n for n in left if n.startswith(study.TMP_PREFIX)], left
