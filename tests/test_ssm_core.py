"""Pedestrian surrogate safety measures (iwb.core.ssm), hand-computed cases."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from iwb.core.params import ConfigError
from iwb.core.ssm import Encounter, PedestrianSSM, PersonSample, SSMSpec, VehicleSample

DT = 0.1


def car(x: float, y: float = 0.0, psi: float = 0.0, v: float = 10.0) -> VehicleSample:
    """One car, 4 m long and 2 m wide, front bumper centre at (x, y)."""
    return VehicleSample(
        ids=("veh0",),
        front_xy=np.array([[x, y]]),
        heading_rad=np.array([psi]),
        speed_mps=np.array([v]),
        length_m=np.array([4.0]),
        width_m=np.array([2.0]),
    )


def ped(x: float, y: float, phi: float = 0.0, vp: float = 0.0, pid: str = "ped0") -> PersonSample:
    """One person of radius 0.25 m at (x, y)."""
    return PersonSample(
        ids=(pid,),
        xy=np.array([[x, y]]),
        heading_rad=np.array([phi]),
        speed_mps=np.array([vp]),
        radius_m=np.array([0.25]),
    )


ONE = np.array([0], dtype=np.int64)
NONE = np.array([], dtype=np.int64)


def only(ssm: PedestrianSSM) -> Encounter:
    (enc,) = ssm.encounters
    return enc


def approach(n_samples: int) -> PedestrianSSM:
    """Car at 10 m/s from front x = 0 towards a standing person at (20, 0)."""
    ssm = PedestrianSSM()
    for k in range(n_samples):
        t = k * DT
        ssm.sample(t, car(10.0 * t), ped(20.0, 0.0), ONE, ONE, equipped={"veh0"})
    ssm.close()
    return ssm


def test_hand_computed_approach(tmp_path: Path) -> None:
    first = only(approach(1))
    assert first.min_distance_m == pytest.approx(19.75, abs=1e-9)
    assert first.min_ttc_s == pytest.approx(1.975, abs=1e-9)
    assert first.max_drac_mps2 == pytest.approx(10.0 / (2 * 1.975), abs=1e-9)
    assert first.min_ttc_speed_mps == 10.0
    assert first.min_ttc_xy == (20.0, 0.0)

    ssm = approach(11)  # t = 0 ... 1.0, car front from 0 to 10
    enc = only(ssm)
    assert (enc.begin_s, enc.end_s) == pytest.approx((0.0, 1.0))
    assert enc.min_distance_m == pytest.approx(9.75, abs=1e-9)
    assert enc.t_min_distance_s == pytest.approx(1.0, abs=1e-9)
    assert enc.min_distance_xy == (20.0, 0.0)
    assert enc.min_ttc_s == pytest.approx(0.975, abs=1e-9)
    assert enc.t_min_ttc_s == pytest.approx(1.0, abs=1e-9)
    assert enc.max_drac_mps2 == pytest.approx(10.0 / (2 * 0.975), abs=1e-9)
    assert math.isinf(enc.pet_s)
    assert not enc.contact and enc.equipped
    assert enc.conflict(ssm.spec)

    root = ET.parse(ssm.write_xml(tmp_path / "ssm.xml")).getroot()
    assert root.tag == "SSMLog"
    (conflict,) = root.findall("conflict")
    assert conflict.get("ego") == "veh0" and conflict.get("foe") == "ped0"
    assert conflict.get("equipped") == "1"
    min_ttc = conflict.find("minTTC")
    assert min_ttc is not None
    assert float(min_ttc.get("value", "nan")) == pytest.approx(0.975, abs=0.0051)
    assert float(min_ttc.get("time", "nan")) == pytest.approx(1.0)
    assert float(min_ttc.get("value", "nan")) < SSMSpec().ttc_threshold_s
    pet = conflict.find("PET")
    assert pet is not None and pet.get("value") == "NA"
    assert conflict.find("contact") is None


def test_no_conflict_not_in_xml(tmp_path: Path) -> None:
    ssm = PedestrianSSM()
    ssm.sample(0.0, car(0.0, v=1.0), ped(25.0, 10.0), ONE, ONE)  # never in the path
    ssm.close()
    enc = only(ssm)
    assert math.isinf(enc.min_ttc_s) and math.isnan(enc.max_drac_mps2)
    assert not enc.conflict(ssm.spec)
    root = ET.parse(ssm.write_xml(tmp_path / "ssm.xml")).getroot()
    assert root.findall("conflict") == []
    assert list(ssm.table()["conflict"]) == [False]


def test_pet_person_crossed_before_car() -> None:
    # person walks +y along x = 15 at 1.5 m/s from y = 0.4; its disc leaves the car's lateral
    # extent (|y| <= 1 + 0.25) at t = 0.85 / 1.5 = 0.567 s; the car's footprint grown by the
    # radius first covers x = 15 at t = (15 - 0.25) / 10 = 1.475 s: continuous PET 0.908 s.
    # On the 0.1 s grid: the last person sample inside is t = 0.5 (y = 1.15), the car covers it
    # first at t = 1.5, so PET = 1.0 s, found at t = 1.5.
    ssm = PedestrianSSM()
    for k in range(26):
        t = k * DT
        ssm.sample(t, car(10.0 * t), ped(15.0, 0.4 + 1.5 * t, math.pi / 2, 1.5), ONE, ONE)
    ssm.close()
    enc = only(ssm)
    continuous = 1.475 - 0.85 / 1.5
    assert abs(enc.pet_s - continuous) <= DT
    assert enc.pet_s == pytest.approx(1.0, abs=1e-9)
    assert enc.t_pet_s == pytest.approx(1.5, abs=1e-9)
    assert enc.pet_xy == pytest.approx((15.0, 1.15))
    assert enc.min_distance_m > 0.0
    assert not enc.contact and math.isnan(enc.t_contact_s)
    assert enc.conflict(ssm.spec)  # PET 1.0 < 2.0


def test_pet_car_passed_before_person() -> None:
    # car (rear at x = 1 at t = 0, front passes at 10 m/s) has left x = 15 +- 0.25 before a
    # person steps onto y = 0 there: the person now inside the car's earlier footprint.
    ssm = PedestrianSSM()
    for k in range(21):
        t = k * DT
        # person at y = 3 - 2 t: inside |y| <= 1.25 from t = 0.875 (grid 0.9, y = 1.2)
        ssm.sample(t, car(5.0 + 10.0 * t), ped(6.0, 3.0 - 2.0 * t, -math.pi / 2, 2.0), ONE, ONE)
    ssm.close()
    enc = only(ssm)
    # rear passes x = 6 + 0.25 at t = (6.25 - 1) / 10 = 0.525 -> last footprint covering
    # (6, y) at t = 0.5 (rear at 6.0); person inside at t = 0.9 -> PET = 0.4
    assert enc.pet_s == pytest.approx(0.4, abs=1e-9)
    assert enc.t_pet_s == pytest.approx(0.9, abs=1e-9)
    assert enc.pet_xy == pytest.approx((6.0, 1.2))
    assert not enc.contact


def test_segment_crossing_contact() -> None:
    # parked car, rectangle x in [-2, 2], y in [-1, 1]; the person jumps from (0, 3) to (0, -3)
    ssm = PedestrianSSM()
    veh = car(2.0, v=0.0)
    ssm.sample(0.0, veh, ped(0.0, 3.0), ONE, ONE)
    ssm.sample(0.1, veh, ped(0.0, -3.0), ONE, ONE)
    ssm.close()
    enc = only(ssm)
    assert enc.contact
    assert enc.min_distance_m == pytest.approx(-0.25, abs=1e-9)
    # disc touches y = 1 when the centre reaches y = 1.25: s = 1.75 / 6
    assert enc.t_contact_s == pytest.approx(0.1 * 1.75 / 6.0, abs=1e-9)
    assert enc.impact_speed_mps == 0.0
    assert math.isinf(enc.pet_s)  # sampled: neither sample overlaps
    assert enc.conflict(ssm.spec)


def test_segment_corner_closest() -> None:
    # the person jumps from (4, 0) to (0, 4): corner (2, 1) is closest, foot (2.5, 1.5)
    ssm = PedestrianSSM()
    veh = car(2.0, v=0.0)
    ssm.sample(0.0, veh, ped(4.0, 0.0), ONE, ONE)
    ssm.sample(0.1, veh, ped(0.0, 4.0), ONE, ONE)
    ssm.close()
    enc = only(ssm)
    assert enc.min_distance_m == pytest.approx(1.0 / math.sqrt(2.0) - 0.25, abs=1e-9)
    assert enc.min_distance_m < 2.0 - 0.25  # both end points are farther
    assert enc.t_min_distance_s == pytest.approx(0.0375, abs=1e-9)
    assert enc.min_distance_xy == pytest.approx((2.5, 1.5))
    assert not enc.contact


def test_segment_contact_interpolates_speed() -> None:
    # car at 10 then 0 m/s, person standing on the path: touched between the two samples
    ssm = PedestrianSSM()
    p = ped(10.0, 0.0)
    ssm.sample(0.0, car(0.0, v=10.0), p, ONE, ONE)
    ssm.sample(0.1, car(20.0, v=0.0), p, ONE, ONE)  # front jumps past the person
    ssm.close()
    enc = only(ssm)
    assert enc.contact
    # car-frame x of the person: 12 -> -8; touches at 2 + 0.25: s = 9.75 / 20
    s = 9.75 / 20.0
    assert enc.t_contact_s == pytest.approx(0.1 * s, abs=1e-9)
    assert enc.impact_speed_mps == pytest.approx(10.0 * (1.0 - s), abs=1e-9)


def test_side_entry_no_drac() -> None:
    # car at 2 m/s, person at (4, 5) walking -y at 1.5 m/s: x slab [1.875, 4.125] s, y slab
    # [2.5, 4.17] s -> enters through the side at 2.5 s
    ssm = PedestrianSSM()
    ssm.sample(0.0, car(0.0, v=2.0), ped(4.0, 5.0, -math.pi / 2, 1.5), ONE, ONE)
    ssm.close()
    enc = only(ssm)
    assert enc.min_ttc_s == pytest.approx(2.5, abs=1e-9)
    assert math.isnan(enc.max_drac_mps2)
    # the same person 1 m further: front entry -> DRAC defined
    ssm = PedestrianSSM()
    ssm.sample(0.0, car(0.0, v=2.0), ped(7.0, 5.0, -math.pi / 2, 1.5), ONE, ONE)
    ssm.close()
    enc = only(ssm)
    # x slab [(9 - 2.25) / 2, ...] = [3.375, ...], y slab [2.5, 4.17]
    assert enc.min_ttc_s == pytest.approx(3.375, abs=1e-9)
    assert enc.max_drac_mps2 == pytest.approx(2.0 / (2 * 3.375), abs=1e-9)


def test_heading_and_already_inside() -> None:
    # car heading +y; person 6 m ahead of the front bumper
    ssm = PedestrianSSM()
    ssm.sample(0.0, car(3.0, 1.0, math.pi / 2, 5.0), ped(3.0, 7.0), ONE, ONE)
    ssm.sample(0.1, car(3.0, 1.0, math.pi / 2, 5.0), ped(3.0, 0.0), ONE, ONE)  # inside
    ssm.close()
    enc = only(ssm)
    assert enc.min_ttc_s == 0.0 and enc.contact
    assert enc.t_min_ttc_s == pytest.approx(0.1)
    first = PedestrianSSM()
    first.sample(0.0, car(3.0, 1.0, math.pi / 2, 5.0), ped(3.0, 7.0), ONE, ONE)
    first.close()
    assert only(first).min_ttc_s == pytest.approx((6.0 - 0.25) / 5.0, abs=1e-9)
    assert only(first).min_distance_m == pytest.approx(5.75, abs=1e-9)


def test_encounter_splitting_and_events() -> None:
    ssm = PedestrianSSM()
    p = ped(20.0, 0.0)
    ssm.sample(0.0, car(0.0), p, ONE, ONE)
    ssm.activation(0.05, "veh0", "ped0")
    ssm.sample(0.1, car(1.0), p, ONE, ONE, equipped=["veh0"])
    ssm.sample(0.2, car(2.0), p, NONE, NONE)  # missing: the first encounter ends at 0.1
    assert len(ssm.encounters) == 1
    ssm.sample(0.3, car(3.0), p, ONE, ONE)
    ssm.contact_reported(0.35, "veh0", "ped0", 3.2)
    ssm.sample(0.4, car(4.0), p, ONE, ONE)
    ssm.contact_reported(0.4, "veh0", "other", 1.0)  # no open encounter: opens one
    assert len(ssm.encounters) == 1
    ssm.close(0.5)
    first, second, third = ssm.encounters
    assert (first.begin_s, first.end_s) == (0.0, 0.1)
    assert first.activations == 1 and first.t_activations_s == [0.05]
    assert first.equipped and not first.sumo_contact
    assert (second.begin_s, second.end_s) == (0.3, 0.4)
    assert second.sumo_contact and second.t_sumo_contact_s == 0.35
    assert second.sumo_impact_speed_mps == 3.2
    assert second.activations == 0 and not second.equipped
    assert (third.foe, third.begin_s, third.end_s, third.sumo_contact) == ("other", 0.4, 0.4, True)
    assert third.conflict(ssm.spec)  # a SUMO-reported collision is a conflict
    table = ssm.table()
    assert list(table["begin_s"]) == [0.0, 0.3, 0.4]
    assert list(table["t_activations_s"]) == ["0.0500", "", ""]
    assert "min_ttc_x_m" in table.columns and "min_ttc_y_m" in table.columns
    with pytest.raises(ValueError):
        ssm.sample(0.4, car(4.0), p, ONE, ONE)  # time must increase


def _crossing_run() -> PedestrianSSM:
    ssm = PedestrianSSM()
    for k in range(30):
        t = k * DT
        veh = VehicleSample(
            ids=("a", "b"),
            front_xy=np.array([[10.0 * t, 0.0], [40.0 - 8.0 * t, 3.5]]),
            heading_rad=np.array([0.0, math.pi]),
            speed_mps=np.array([10.0, 8.0]),
            length_m=np.array([4.0, 4.5]),
            width_m=np.array([2.0, 1.8]),
        )
        per = PersonSample(
            ids=("p", "q"),
            xy=np.array([[15.0, -2.0 + 1.4 * t], [22.0, 6.0 - 1.2 * t]]),
            heading_rad=np.array([math.pi / 2, -math.pi / 2]),
            speed_mps=np.array([1.4, 1.2]),
            radius_m=np.array([0.25, 0.3]),
        )
        pv = np.array([0, 0, 1, 1], dtype=np.int64)
        pp = np.array([0, 1, 0, 1], dtype=np.int64)
        if k == 12:  # pair (a, q) leaves range once
            pv, pp = pv[[0, 2, 3]], pp[[0, 2, 3]]
        ssm.sample(t, veh, per, pv, pp, equipped={"a"})
        if k == 7:
            ssm.activation(t, "a", "p")
    ssm.close()
    return ssm


def test_deterministic_output(tmp_path: Path) -> None:
    one, two = _crossing_run(), _crossing_run()
    assert len(one.encounters) == 5
    csv1 = one.write_csv(tmp_path / "a" / "ssm.csv").read_bytes()
    csv2 = two.write_csv(tmp_path / "b" / "ssm.csv").read_bytes()
    xml1 = one.write_xml(tmp_path / "a" / "ssm.xml").read_bytes()
    xml2 = two.write_xml(tmp_path / "b" / "ssm.xml").read_bytes()
    assert csv1 == csv2 and xml1 == xml2
    assert b"\r" not in csv1 and csv1.count(b"\n") == 6
    assert xml1.startswith(b"<?xml") and xml1.count(b"<conflict ") >= 1


@pytest.mark.parametrize(
    "kwargs",
    [
        {"range_m": 0.0},
        {"period_s": -0.1},
        {"ttc_threshold_s": math.nan},
        {"pet_threshold_s": math.nan},
        {"drac_threshold_mps2": math.inf},
        {"pet_window_s": 0.0},
        {"horizon_s": math.nan},
    ],
)
def test_spec_validation(kwargs: dict[str, float]) -> None:
    with pytest.raises(ConfigError):
        SSMSpec(**kwargs)


def test_bad_sample_rejected() -> None:
    ssm = PedestrianSSM()
    with pytest.raises(ValueError):
        ssm.sample(0.0, car(0.0), ped(1.0, 1.0), np.array([1]), ONE)  # index out of range
    with pytest.raises(ValueError):
        ssm.sample(0.0, car(0.0), ped(math.nan, 1.0), ONE, ONE)


def _grid_pet(dt: float, n: int, x_cross: float) -> float:
    """Brute-force PET oracle on the sampling grid for the crossing of test_pet_*: the car's
    front at 10 t, the person at (x_cross, 0.4 + 1.5 t), radius 0.25, window 5 s."""
    best = math.inf
    for i in range(n):
        centre = 10.0 * i * dt - 2.0
        for k in range(i):
            if i * dt - k * dt > 5.0:
                continue
            ex = abs(x_cross - centre) - 2.0
            ey = abs(0.4 + 1.5 * k * dt) - 1.0
            d = math.hypot(max(ex, 0.0), max(ey, 0.0)) + min(max(ex, ey), 0.0) - 0.25
            if d <= 0.0:
                best = min(best, i * dt - k * dt)
    return best


def test_pet_history_grows_beyond_spec_period() -> None:
    # sampled every 0.05 s (spec says 0.1 s: 52 frames = 2.6 s) with a PET of about 3.4 s;
    # 69 far-away vehicles grow the per-id history slots too
    dt, n, x_cross = 0.05, 90, 40.0
    ssm = PedestrianSSM()
    ids = ("veh0", *(f"far{i}" for i in range(69)))
    for k in range(n):
        t = k * dt
        veh = VehicleSample(
            ids=ids,
            front_xy=np.array([[10.0 * t, 0.0]] + [[-500.0 - 10.0 * i, 0.0] for i in range(69)]),
            heading_rad=np.zeros(70),
            speed_mps=np.full(70, 10.0),
            length_m=np.full(70, 4.0),
            width_m=np.full(70, 2.0),
        )
        p = ped(x_cross, 0.4 + 1.5 * t, math.pi / 2, 1.5)
        ssm.sample(t, veh, p, np.arange(70, dtype=np.int64), np.zeros(70, dtype=np.int64))
    ssm.close()
    encs = ssm.encounters
    assert len(encs) == 70
    (enc,) = [e for e in encs if e.ego == "veh0"]
    continuous = (x_cross - 0.25) / 10.0 - 0.85 / 1.5
    oracle = _grid_pet(dt, n, x_cross)
    assert abs(oracle - continuous) <= dt
    assert enc.pet_s == pytest.approx(oracle, abs=1e-9)
    assert all(math.isinf(e.pet_s) for e in encs if e.ego != "veh0")


def test_pet_history_slot_reuse_is_clean() -> None:
    # vehicle A covers (0, 0) at t = 0 and leaves; 6 s later (beyond the 5 s window) a new
    # vehicle B, far away, takes over A's history slot while a person stands at (0, 0)
    ssm = PedestrianSSM()
    veh_a = car(2.0, v=0.0)
    ssm.sample(0.0, veh_a, ped(0.0, 20.0, pid="p1"), ONE, ONE)
    veh_b = VehicleSample(("B",), np.array([[50.0, 0.0]]), *(np.array([x]) for x in (0, 0, 4, 2)))
    ssm.sample(6.0, veh_b, ped(0.0, 0.0, pid="p2"), ONE, ONE)
    ssm.sample(6.1, veh_b, ped(0.0, 0.0, pid="p2"), ONE, ONE)
    ssm.close()
    enc_a, enc_b = ssm.encounters
    assert (enc_a.ego, enc_b.ego) == ("veh0", "B")
    assert math.isinf(enc_b.pet_s)
