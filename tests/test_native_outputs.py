"""IWB's outputs in SUMO's formats (iwb.native.outputs, docs/native.md "Outputs"): the same
element and attribute names (and order), CSV and Parquet columns as SUMO 1.28's own ssm device
and collision output on the same scenario, readable by SUMO's tools; RecordingSSM by hand."""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pyarrow.parquet as pq
import pytest

from iwb.core.params import ConfigError
from iwb.core.record import Activation, Outcome
from iwb.core.ssm import PedestrianSSM, PersonSample, SSMSpec, VehicleSample
from iwb.native.outputs import (
    CollisionRecord,
    EgoSeries,
    IWBInfo,
    RecordingSSM,
    brake_rates,
    iwbinfo_from,
    write_collisions,
    write_iwbinfo,
    write_ssmlog,
)

ROOT = Path(__file__).resolve().parents[1]
GRID = ROOT / "sumo_nets" / "grid"
MEASURES = ("TTC", "DRAC", "PET", "BR")
SUMO_BIN = shutil.which("sumo", path=os.path.dirname(sys.executable)) or shutil.which("sumo")
STEP_S = 0.5
END_S = 200.0
pytestmark = pytest.mark.skipif(SUMO_BIN is None, reason="needs SUMO")


def sumo_home() -> Path:
    import sumo

    return Path(sumo.__file__).parent


def reckless_routes(tmp: Path) -> Path:
    """The grid's cars ignoring foes at junctions (they run into walkers on crossings)."""
    src = (GRID / "grid.car.rou.xml").read_text()
    plain = '<vType id="car_passenger" vClass="passenger"/>'
    assert plain in src
    reckless = (
        '<vType id="car_passenger" vClass="passenger" jmIgnoreFoeProb="1" '
        'jmIgnoreFoeSpeed="100" jmIgnoreJunctionFoeProb="1"/>'
    )
    out = tmp / "reckless.rou.xml"
    out.write_text(src.replace(plain, reckless))
    return out


def sumo_args(routes: Path) -> list[str]:
    return [
        *("-n", str(GRID / "grid.net.xml"), "-r", f"{routes},{GRID / 'grid.ped.rou.xml'}"),
        *("--end", str(END_S), "--step-length", str(STEP_S), "--no-step-log", "--no-warnings"),
        *("--collision.check-junctions", "true", "--collision.action", "warn"),
        *("--device.ssm.probability", "1", "--device.ssm.measures", " ".join(MEASURES)),
    ]


@dataclass
class Run:
    """SUMO's own outputs and IWB's of one scenario."""

    sumo: dict[str, Path] = field(default_factory=dict)
    iwb: dict[str, Path] = field(default_factory=dict)
    ssm: RecordingSSM | None = None
    collisions: list[CollisionRecord] = field(default_factory=list)
    series: dict[str, EgoSeries] = field(default_factory=dict)


def _collision_record(api: Any, t_s: float, c: Any) -> CollisionRecord:
    vid, pid = c.vehicle_id, c.person_id
    x, y = api.vehicle.getPosition(vid)
    yaw = math.radians(90.0 - api.vehicle.getAngle(vid))
    length = api.vehicle.getLength(vid)
    pxy = api.person.getPosition(pid)
    return CollisionRecord(
        time_s=t_s,
        type="crossing" if api.person.getRoadID(pid).startswith(":") else "sharedLane",
        lane=api.vehicle.getLaneID(vid),
        pos_m=api.vehicle.getLanePosition(vid),
        collider=vid,
        victim=pid,
        collider_type=api.vehicle.getTypeID(vid),
        victim_type=api.person.getTypeID(pid),
        collider_speed_mps=c.vehicle_speed_mps,
        victim_speed_mps=c.person_speed_mps,
        collider_front=(x, y),
        collider_back=(x - length * math.cos(yaw), y - length * math.sin(yaw)),
        victim_front=pxy,
        victim_back=pxy,
    )


def _sample(api: Any, t_s: float, run: Run, dims: dict[str, tuple[float, float]]) -> None:
    """One libsumo step's vehicles and persons into the RecordingSSM and the ego series."""
    assert run.ssm is not None
    vids = api.vehicle.getIDList()
    pids = api.person.getIDList()
    for v in vids:
        if v not in dims:
            dims[v] = (api.vehicle.getLength(v), api.vehicle.getWidth(v))
    front = np.array([api.vehicle.getPosition(v) for v in vids], dtype=float).reshape(-1, 2)
    speed = np.array([api.vehicle.getSpeed(v) for v in vids], dtype=float)
    for k, v in enumerate(vids):
        s = run.series.setdefault(v, EgoSeries([], [], []))
        # SUMO's ssm device labels a step's state with the time at the step's start
        s.time_s.append(t_s - STEP_S)  # type: ignore[attr-defined]
        s.speed_mps.append(float(speed[k]))  # type: ignore[attr-defined]
        s.xy.append((float(front[k, 0]), float(front[k, 1])))  # type: ignore[attr-defined]
    pxy = np.array([api.person.getPosition(p) for p in pids], dtype=float).reshape(-1, 2)
    d2 = ((pxy[None, :, :] - front[:, None, :]) ** 2).sum(axis=2)
    pv, pp = np.nonzero(d2 <= run.ssm.spec.range_m**2)

    def yaw(angles: list[float]) -> np.ndarray:
        return np.radians(90.0 - np.array(angles, dtype=float))

    vs = VehicleSample(
        tuple(vids),
        front,
        yaw([api.vehicle.getAngle(v) for v in vids]),
        speed,
        np.array([dims[v][0] for v in vids], dtype=float),
        np.array([dims[v][1] for v in vids], dtype=float),
    )
    ps = PersonSample(
        tuple(pids),
        pxy,
        yaw([api.person.getAngle(p) for p in pids]),
        np.array([api.person.getSpeed(p) for p in pids], dtype=float),
        np.array([0.5 * api.person.getWidth(p) for p in pids], dtype=float),
    )
    run.ssm.sample(t_s, vs, ps, pv.astype(np.int64), pp.astype(np.int64), set(vids))
    for c in run.ssm.new_contacts():
        run.collisions.append(_collision_record(api, t_s, c))


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Run:
    """The grid with reckless cars: libsumo with SUMO's ssm device (trajectories) and collision
    output, IWB's RecordingSSM fed from the same run; SUMO's CSV and Parquet outputs of the same
    scenario by the sumo binary; IWB's files in every format."""
    libsumo = pytest.importorskip("libsumo")
    tmp = tmp_path_factory.mktemp("native_outputs")
    routes = reckless_routes(tmp)
    out = Run(ssm=RecordingSSM(SSMSpec(period_s=STEP_S), trajectories=True))
    out.sumo["ssm_traj.xml"] = tmp / "sumo_ssm_traj.xml"
    out.sumo["col.xml"] = tmp / "sumo_col.xml"
    libsumo.start(
        [
            *("sumo", *sumo_args(routes), "--device.ssm.trajectories", "true"),
            *("--device.ssm.file", str(out.sumo["ssm_traj.xml"])),
            *("--collision-output", str(out.sumo["col.xml"])),
        ]
    )
    dims: dict[str, tuple[float, float]] = {}
    try:
        while (t := libsumo.simulation.getTime()) < END_S:
            libsumo.simulationStep()
            t = libsumo.simulation.getTime()
            _sample(libsumo, t, out, dims)
    finally:
        libsumo.close()
    out.ssm.close(t)
    for name, traj in (("ssm.xml", False), ("ssm_traj.csv", True)):
        out.sumo[name] = tmp / f"sumo_{name}"
        args = [SUMO_BIN, *sumo_args(routes), "--device.ssm.file", str(out.sumo[name])]
        args += ["--device.ssm.trajectories", str(traj).lower()]
        subprocess.run(args, check=True, timeout=60)
    for suffix in ("csv", "parquet"):
        out.sumo[f"ssm.{suffix}"] = tmp / f"sumo_ssm.{suffix}"
        out.sumo[f"col.{suffix}"] = tmp / f"sumo_col.{suffix}"
        args = [SUMO_BIN, *sumo_args(routes), "--device.ssm.file", str(out.sumo[f"ssm.{suffix}"])]
        args += ["--collision-output", str(out.sumo[f"col.{suffix}"])]
        subprocess.run(args, check=True, timeout=60)
    ssm = out.ssm
    for suffix in ("xml", "csv", "parquet"):
        for traj in (False, True):
            name = f"ssm{'_traj' if traj else ''}.{suffix}"
            out.iwb[name] = write_ssmlog(
                tmp / f"iwb_{name}",
                ssm.encounters,
                ssm.spec,
                MEASURES,
                trajectories=ssm.trajectories if traj else None,
                global_measures=out.series,
                pet_speeds=ssm.pet_speeds,
            )
        out.iwb[f"col.{suffix}"] = write_collisions(tmp / f"iwb_col.{suffix}", out.collisions)
    return out


def attr_orders(path: Path, tag: str) -> set[tuple[str, ...]]:
    """Every ordered attribute-name tuple of the elements ``tag`` (ElementTree keeps order)."""
    return {tuple(el.attrib) for el in ET.parse(path).iter(tag)}


def child_orders(path: Path, tag: str) -> set[tuple[str, ...]]:
    return {tuple(ch.tag for ch in el) for el in ET.parse(path).iter(tag)}


SSM_TAGS = ("conflict", "minTTC", "maxDRAC", "PET", "globalMeasures", "maxBR", "timeSpan")
TRAJ_TAGS = ("typeSpan", "egoPosition", "egoVelocity", "foePosition", "foeVelocity")
TRAJ_TAGS += ("conflictPoint", "TTCSpan", "DRACSpan", "BRSpan")


def test_scenario_has_conflicts_and_contacts(run: Run) -> None:
    assert run.ssm is not None
    encs = run.ssm.encounters
    assert sum(e.conflict(run.ssm.spec) for e in encs) >= 5
    assert run.collisions, "the reckless cars touch no walker in IWB's geometry"
    assert len(list(ET.parse(run.sumo["col.xml"]).iter("collision"))) > 0


@pytest.mark.parametrize("traj", [False, True])
def test_ssmlog_names_match_sumo(run: Run, traj: bool) -> None:
    name = "ssm_traj.xml" if traj else "ssm.xml"
    sumo, iwb = run.sumo[name], run.iwb[name]
    assert ET.parse(iwb).getroot().tag == ET.parse(sumo).getroot().tag == "SSMLog"
    for tag in SSM_TAGS + (TRAJ_TAGS if traj else ()):
        ours = attr_orders(iwb, tag)
        assert ours, tag
        assert ours == attr_orders(sumo, tag), tag
    # element order inside conflict and globalMeasures: ours is one of SUMO's
    for tag in ("conflict", "globalMeasures"):
        assert child_orders(iwb, tag) <= child_orders(sumo, tag), tag
    top = {ch.tag for ch in ET.parse(iwb).getroot()}
    assert top == {ch.tag for ch in ET.parse(sumo).getroot()} == {"conflict", "globalMeasures"}


def test_ssmlog_values(run: Run) -> None:
    assert run.ssm is not None
    root = ET.parse(run.iwb["ssm_traj.xml"]).getroot()
    codes = {el.get("type") for tag in ("minTTC", "maxDRAC", "PET") for el in root.iter(tag)}
    assert codes <= {"NA", "9", "16", "111"}
    for conflict in root.iter("conflict"):
        n = len(conflict.find("timeSpan").get("values").split())  # type: ignore[union-attr]
        for child in conflict:
            if "values" in child.attrib:
                assert len(child.get("values", "").split()) == n, child.tag
        assert float(conflict.get("begin", "nan")) <= float(conflict.get("end", "nan"))
    for gm in root.iter("globalMeasures"):
        br = gm.find("BRSpan").get("values").split()  # type: ignore[union-attr]
        assert len(br) == len(gm.find("timeSpan").get("values").split())  # type: ignore[union-attr]
        m = gm.find("maxBR")
        assert (m is not None) == any(float(b) > 0 for b in br)


def test_brake_rates_as_sumo(run: Run) -> None:
    """The global measures from the speeds sampled in the same run equal SUMO's own."""

    def spans(path: Path) -> dict[str, tuple[str | None, ...]]:
        root = ET.parse(path).getroot()
        return {
            str(g.get("ego")): tuple(g.find(t).get("values") for t in ("timeSpan", "BRSpan"))  # type: ignore[union-attr]
            for g in root.iter("globalMeasures")
        }

    sumo, iwb = spans(run.sumo["ssm_traj.xml"]), spans(run.iwb["ssm.xml"])
    common = sorted(set(sumo) & set(iwb))
    assert len(common) >= 0.9 * len(sumo)
    assert [iwb[e] for e in common] == [sumo[e] for e in common]


def test_collisions_names_match_sumo(run: Run) -> None:
    sumo_root = ET.parse(run.sumo["col.xml"]).getroot()
    iwb_root = ET.parse(run.iwb["col.xml"]).getroot()
    assert iwb_root.tag == sumo_root.tag == "collisions"
    assert iwb_root.attrib == sumo_root.attrib
    persons = [el for el in sumo_root.iter("collision") if el.get("victim", "").startswith("ped")]
    assert persons
    assert attr_orders(run.iwb["col.xml"], "collision") == {tuple(persons[0].attrib)}
    assert {tuple(el.attrib) for el in persons} == {tuple(persons[0].attrib)}


def csv_header(path: Path) -> list[str]:
    return path.read_text().splitlines()[0].split(";")


def test_csv_columns_match_sumo(run: Run) -> None:
    assert csv_header(run.iwb["ssm.csv"]) == csv_header(run.sumo["ssm.csv"])
    assert csv_header(run.iwb["ssm_traj.csv"]) == csv_header(run.sumo["ssm_traj.csv"])
    assert csv_header(run.iwb["col.csv"]) == csv_header(run.sumo["col.csv"])
    # one row per leaf element, the conflict's attributes repeated on each
    lines = run.iwb["ssm.csv"].read_text().splitlines()
    first = [line.split(";") for line in lines[1:4]]
    assert all(row[:4] == first[0][:4] and row[0] for row in first)
    assert [sum(bool(c) for c in row[4:]) for row in first] == [5, 5, 5]


def test_parquet_columns_match_sumo(run: Run) -> None:
    for name in ("ssm.parquet", "col.parquet"):
        ours, theirs = pq.read_schema(run.iwb[name]), pq.read_schema(run.sumo[name])
        assert ours.names == theirs.names, name
        assert [str(t) for t in ours.types] == [str(t) for t in theirs.types], name
    table = pq.read_table(run.iwb["ssm.parquet"])
    assert table.num_rows == len(run.iwb["ssm.csv"].read_text().splitlines()) - 1


def test_sumo_tools_read_iwb_ssmlog(run: Run, tmp_path: Path) -> None:
    tools = sumo_home() / "tools"
    out = tmp_path / "ssm.csv"
    done = subprocess.run(
        [
            sys.executable,
            str(tools / "xml" / "xml2csv.py"),
            str(run.iwb["ssm.xml"]),
            "-o",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=20,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    header = out.read_text().splitlines()[0]
    assert "conflict_ego" in header and "minTTC_value" in header
    png = tmp_path / "ttc.png"
    done = subprocess.run(
        [
            *(sys.executable, str(tools / "visualization" / "plotXMLAttributes.py")),
            *("-x", "time", "-y", "value", "--xelem", "minTTC", "--yelem", "minTTC"),
            *("--scatterplot", "--blind", "-o", str(png), str(run.iwb["ssm.xml"])),
        ],
        capture_output=True,
        text=True,
        timeout=20,
        check=False,
        env={**os.environ, "MPLBACKEND": "Agg"},
    )
    assert done.returncode == 0, done.stderr
    assert png.stat().st_size > 1000


# ---------------------------------------------------------------- unit tests
DT = 0.1


def car(x: float, y: float = 0.0, v: float = 10.0) -> VehicleSample:
    """One car heading east, 4 m x 2 m, front bumper centre at (x, y)."""
    return VehicleSample(
        ("veh0",),
        np.array([[x, y]]),
        np.array([0.0]),
        np.array([v]),
        np.array([4.0]),
        np.array([2.0]),
    )


def ped(x: float, y: float, phi: float = 0.0, vp: float = 0.0) -> PersonSample:
    return PersonSample(
        ("ped0",), np.array([[x, y]]), np.array([phi]), np.array([vp]), np.array([0.25])
    )


ONE = np.array([0], dtype=np.int64)


def approach(ssm: PedestrianSSM, n: int) -> list[list[Any]]:
    """Car at 10 m/s from front x = 0 towards a standing person at (20, 0); the contacts each
    sample reports (RecordingSSM)."""
    reported = []
    for k in range(n):
        ssm.sample(k * DT, car(10.0 * k * DT), ped(20.0, 0.0), ONE, ONE, {"veh0"})
        if isinstance(ssm, RecordingSSM):
            reported.append(ssm.new_contacts())
    ssm.close()
    return reported


def test_recording_ssm_same_encounters_and_contact_once() -> None:
    plain, rec = PedestrianSSM(), RecordingSSM(trajectories=True)
    approach(plain, 25)
    reported = approach(rec, 25)
    assert repr(rec.encounters) == repr(plain.encounters)  # NaN fields: compare texts
    (enc,) = rec.encounters
    found = [(k, c) for k, cs in enumerate(reported) for c in cs]
    assert len(found) == 1
    k, c = found[0]
    assert k == 20  # the front reaches 19.75 m at t = 1.975 s, found at the sample t = 2.0 s
    assert c.t_s == pytest.approx(1.975) == enc.t_contact_s
    assert (c.vehicle_id, c.person_id) == ("veh0", "ped0")
    assert c.vehicle_speed_mps == pytest.approx(10.0) and c.person_speed_mps == 0.0


def test_recording_ssm_trajectory() -> None:
    rec = RecordingSSM(trajectories=True)
    approach(rec, 25)
    (enc,) = rec.encounters
    (key, tr) = next(iter(rec.trajectories.items()))
    assert key == (enc.ego, enc.foe, enc.begin_s)
    assert len(tr.time_s) == 25 and tr.time_s[3] == pytest.approx(0.3)
    assert tr.ego_xy[10] == pytest.approx((10.0, 0.0)) and tr.ego_v[10] == pytest.approx((10, 0))
    assert tr.foe_xy[0] == (20.0, 0.0) and tr.foe_v[0] == (0.0, 0.0)
    assert tr.ttc_s[0] == pytest.approx(1.975) and min(tr.ttc_s) == enc.min_ttc_s
    assert np.nanmax(tr.drac_mps2) == pytest.approx(enc.max_drac_mps2)
    assert tr.type_code[0] == 9 and tr.type_code[-1] == 111


def test_recording_ssm_bounded_without_trajectories() -> None:
    rec = RecordingSSM()
    approach(rec, 25)
    assert not rec._tracks
    assert next(iter(rec.trajectories.values())).time_s == ()


def test_pet_speed_and_type(tmp_path: Path) -> None:
    """A person crossing 1 s behind the car: PET found, the car's speed there kept."""
    rec = RecordingSSM(SSMSpec(period_s=DT))
    for k in range(40):
        t = k * DT
        # car front passes x = 10 at t = 1.0 (rear at t = 1.4); person walks north across x = 10
        rec.sample(
            t, car(10.0 * t - 0.0, 0.0, 10.0), ped(10.0, -4.0 + 2.0 * t, math.pi / 2, 2.0), ONE, ONE
        )
    rec.close()
    (enc,) = rec.encounters
    assert math.isfinite(enc.pet_s)
    (speed,) = rec.pet_speeds.values()
    assert speed == 10.0
    path = write_ssmlog(
        tmp_path / "pet.xml", rec.encounters, rec.spec, ("PET",), pet_speeds=rec.pet_speeds
    )
    (pet,) = ET.parse(path).getroot().iter("PET")
    assert pet.get("speed") == "10.00" and pet.get("type") in ("16", "111")


def test_brake_rates() -> None:
    assert brake_rates([0.0, 0.5, 1.0, 1.5], [10.0, 8.0, 9.0, 9.0]) == [0.0, 4.0, 0.0, 0.0]


def test_bad_suffix_and_measures(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match=r"out\.txt.*\.xml, \.csv, \.parquet"):
        write_collisions(tmp_path / "out.txt", [])
    with pytest.raises(ConfigError, match="SGAP"):
        write_ssmlog(tmp_path / "s.xml", [], SSMSpec(), ("TTC", "SGAP"))


def test_same_inputs_same_bytes(tmp_path: Path) -> None:
    rec = RecordingSSM(trajectories=True)
    approach(rec, 25)
    for suffix in ("xml", "csv", "parquet"):
        a, b = (
            write_ssmlog(
                tmp_path / f"{n}.{suffix}", rec.encounters, rec.spec, trajectories=rec.trajectories
            )
            for n in ("a", "b")
        )
        assert a.read_bytes() == b.read_bytes(), suffix


def test_iwbinfo(tmp_path: Path) -> None:
    outcome = Outcome(t_brake_s=12.5, speed_at_brake_mps=8.25, min_distance_run_m=0.75)
    outcome.activations = [Activation(12.5, 8.25, "ped3"), Activation(30.0, 2.0, None)]
    outcome.end_reason = "arrived"
    vehicle = SimpleNamespace(vehicle_id="car7", outcome=outcome)
    dep = SimpleNamespace(vtype="car_passenger", t_depart_s=3.0)
    braked = iwbinfo_from(vehicle, dep, "ttc", "attentive")  # type: ignore[arg-type]
    never = iwbinfo_from(
        SimpleNamespace(vehicle_id="car8", outcome=Outcome()),
        dep,
        "ttc",
        "blind",  # type: ignore[arg-type]
    )
    assert (braked.activations, braked.triggers, braked.contacts) == (2, "ped3 ?", 0)
    assert (never.first_brake_s, never.speed_at_brake_mps, never.end_reason) == (-1, -1, "end time")
    path = write_iwbinfo(tmp_path / "iwb.xml", [braked, never])
    root = ET.parse(path).getroot()
    assert root.tag == "iwbinfos"
    a, b = root.iter("iwbinfo")
    assert list(a.attrib) == [
        "id", "vType", "depart", "controller", "driver", "activations", "firstBrake",
        "speedAtBrake", "triggers", "contacts", "minDistance", "endReason",
    ]  # fmt: skip
    assert (a.get("firstBrake"), a.get("speedAtBrake"), a.get("minDistance")) == (
        "12.50", "8.25", "0.75"
    )  # fmt: skip
    assert (b.get("firstBrake"), b.get("minDistance"), b.get("activations")) == ("-1.00", "NA", "0")
    header = csv_header(write_iwbinfo(tmp_path / "iwb.csv", [braked, never]))
    assert header[:3] == ["iwbinfo_id", "iwbinfo_vType", "iwbinfo_depart"]
    table = pq.read_table(write_iwbinfo(tmp_path / "iwb.parquet", [braked, never]))
    assert table.column("iwbinfo_minDistance").to_pylist() == [0.75, None]
    assert str(table.schema.field("iwbinfo_activations").type) == "int32"
    assert isinstance(IWBInfo, type)
