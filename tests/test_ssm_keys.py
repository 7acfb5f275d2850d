"""The SSM's encounter bookkeeping against a plain-Python reference: random sequences of samples
(vehicles and persons present in any order, any subset of their pairs listed in any order) and
of SUMO contacts and brake activations, so that encounters open, close and reopen, with ids
seen again after the PET window (history slots released and reused) and more ids than the
first slot allocation. Vehicles and persons stand still at a place of their own, so every
measure of a pair is known in closed form and a row matched to the wrong pair shows."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from iwb.core.ssm import Encounter, PedestrianSSM, PersonSample, SSMSpec, VehicleSample

SPEC = SSMSpec(pet_window_s=0.25)
"""A short PET window: slots are released and reused within a few samples."""
DT = 0.1
LENGTH_M, WIDTH_M, RADIUS_M = 4.0, 2.0, 0.25
N_VEH, N_PER = 120, 120
"""Id universes, beyond the 64 history slots allocated at first."""
VIDS = tuple(f"veh {i}" if i % 3 else str(i) for i in range(N_VEH))
"""Names that sort differently from their numbers ("10" before "2")."""
PIDS = tuple(f"p{i}" if i % 2 else f"{i:x}" for i in range(N_PER))


def _place(n: int, seed: int) -> np.ndarray:
    """Fixed positions in a 12 m square: cars and persons overlap now and then."""
    return np.random.default_rng(seed).uniform(-6.0, 6.0, size=(n, 2))


FRONT = _place(N_VEH, 1)
PXY = _place(N_PER, 2)


def _distance(i: int, j: int) -> float:
    """Signed distance [m] of person ``j`` to car ``i`` (heading +x), minus the radius."""
    ex = abs(PXY[j, 0] - (FRONT[i, 0] - 0.5 * LENGTH_M)) - 0.5 * LENGTH_M
    ey = abs(PXY[j, 1] - FRONT[i, 1]) - 0.5 * WIDTH_M
    return math.hypot(max(ex, 0.0), max(ey, 0.0)) + min(max(ex, ey), 0.0) - RADIUS_M


def _ttc(i: int, j: int) -> float:
    """Standing still: 0 inside the car's box grown by the radius, else never."""
    ex = abs(PXY[j, 0] - (FRONT[i, 0] - 0.5 * LENGTH_M)) - 0.5 * LENGTH_M - RADIUS_M
    ey = abs(PXY[j, 1] - FRONT[i, 1]) - 0.5 * WIDTH_M - RADIUS_M
    return 0.0 if max(ex, ey) <= 0.0 else math.inf


@dataclass
class _Ref:
    """One reference encounter."""

    ego: str
    foe: str
    begin_s: float
    end_s: float
    sampled: bool = False
    equipped: bool = False
    t_sumo_s: float = math.nan
    t_acts: list[float] = field(default_factory=list)


class _Reference:
    """The module docstring's encounter rules with a dict keyed by (vehicle, person) names."""

    def __init__(self) -> None:
        self.open: dict[tuple[str, str], _Ref] = {}
        self.closed: list[_Ref] = []

    def _row(self, t_s: float, key: tuple[str, str]) -> _Ref:
        if key not in self.open:
            self.open[key] = _Ref(key[0], key[1], t_s, t_s)
        enc = self.open[key]
        enc.end_s = max(enc.end_s, t_s)
        return enc

    def sample(self, t_s: float, pairs: list[tuple[str, str]], equipped: set[str]) -> None:
        for key in set(self.open) - set(pairs):
            self.closed.append(self.open.pop(key))
        for key in pairs:
            enc = self._row(t_s, key)
            enc.sampled = True
            enc.equipped |= key[0] in equipped

    def event(self, t_s: float, key: tuple[str, str], contact: bool) -> None:
        enc = self._row(t_s, key)
        if not contact:
            enc.t_acts.append(t_s)
        elif math.isnan(enc.t_sumo_s):
            enc.t_sumo_s = t_s

    def close(self) -> list[_Ref]:
        self.closed += self.open.values()
        self.open = {}
        return sorted(self.closed, key=lambda e: (e.begin_s, e.ego, e.foe))


@dataclass(frozen=True)
class _Step:
    """One sample: present vehicles and persons (indices into the universes, in any order),
    listed pairs (indices into the present ones, in any order), the equipped vehicles; then
    events (vehicle, person, SUMO contact or else brake activation) before the next one."""

    vehicles: list[int]
    persons: list[int]
    listed: list[tuple[int, int]]
    equipped: set[int]
    events: list[tuple[int, int, bool]]


def _steps(seed: int, n: int, pool: int, p_pair: float, churn: float) -> list[_Step]:
    """``n`` samples over pools of ``pool`` vehicles and persons: each present with
    probability 0.7, each present pair listed with ``p_pair`` (so pairs close and reopen),
    each pool member replaced by an unseen id with ``churn`` per sample."""
    rng = np.random.default_rng(seed)
    vehs, pers = list(range(pool)), list(range(pool))
    fresh = [pool, pool]
    out = []
    for _ in range(n):
        for ids, u, n_ids in ((vehs, 0, N_VEH), (pers, 1, N_PER)):
            for k in range(pool):
                if rng.random() < churn and fresh[u] < n_ids:
                    ids[k], fresh[u] = fresh[u], fresh[u] + 1
        v = [i for i in rng.permutation(vehs).tolist() if rng.random() < 0.7]
        p = [j for j in rng.permutation(pers).tolist() if rng.random() < 0.7]
        every = [(a, b) for a in range(len(v)) for b in range(len(p))]
        listed = [every[k] for k in rng.permutation(len(every)) if rng.random() < p_pair]
        equipped = {i for i in v if rng.random() < 0.5}
        events = [
            (int(rng.choice(vehs)), int(rng.choice(pers)), bool(rng.random() < 0.5))
            for _ in range(int(rng.poisson(0.3)))
        ]
        out.append(_Step(v, p, listed, equipped, events))
    return out


def _check(got: Encounter, want: _Ref) -> None:
    assert (got.ego, got.foe, got.begin_s, got.end_s) == (
        want.ego,
        want.foe,
        want.begin_s,
        want.end_s,
    )
    assert (got.equipped, got.t_activations_s, got.activations) == (
        want.equipped,
        want.t_acts,
        len(want.t_acts),
    )
    assert got.sumo_contact == (not math.isnan(want.t_sumo_s))
    assert got.t_sumo_contact_s == want.t_sumo_s or math.isnan(want.t_sumo_s)
    i, j = VIDS.index(got.ego), PIDS.index(got.foe)
    if not want.sampled:  # opened by an event only
        assert math.isinf(got.min_distance_m) and math.isinf(got.pet_s) and not got.contact
        return
    d = _distance(i, j)
    assert got.min_distance_m == pytest.approx(d, abs=1e-9)
    assert got.contact == (d <= 0.0)
    assert got.min_ttc_s == _ttc(i, j) and math.isnan(got.max_drac_mps2)
    assert got.pet_s == (0.0 if d <= 0.0 else math.inf)  # nobody moves: no earlier footprint


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(5, 60),
    pool=st.integers(2, 10),
    p_pair=st.floats(0.0, 1.0),
    churn=st.sampled_from([0.0, 0.05, 0.3]),
    gap=st.integers(0, 4),
)
@example(seed=1, n=60, pool=10, p_pair=0.5, churn=0.3, gap=2)  # ids beyond the 64 slots
@example(seed=2, n=60, pool=4, p_pair=0.6, churn=0.0, gap=0)  # the same pairs reopening
def test_encounters_match_a_dict_reference(
    seed: int, n: int, pool: int, p_pair: float, churn: float, gap: int
) -> None:
    ssm, ref = PedestrianSSM(SPEC), _Reference()
    t = 0.0
    for k, step in enumerate(_steps(seed, n, pool, p_pair, churn)):
        vehicles, persons, listed = step.vehicles, step.persons, step.listed
        veh = VehicleSample(
            tuple(VIDS[i] for i in vehicles),
            FRONT[vehicles].reshape(-1, 2),
            np.zeros(len(vehicles)),
            np.zeros(len(vehicles)),
            np.full(len(vehicles), LENGTH_M),
            np.full(len(vehicles), WIDTH_M),
        )
        per = PersonSample(
            tuple(PIDS[j] for j in persons),
            PXY[persons].reshape(-1, 2),
            np.zeros(len(persons)),
            np.zeros(len(persons)),
            np.full(len(persons), RADIUS_M),
        )
        pv = np.array([a for a, _ in listed], dtype=np.int64)
        pp = np.array([b for _, b in listed], dtype=np.int64)
        eq = {VIDS[i] for i in step.equipped}
        ssm.sample(t, veh, per, pv, pp, equipped=eq)
        ref.sample(t, [(veh.ids[a], per.ids[b]) for a, b in listed], eq)
        for m, (i, j, contact) in enumerate(step.events):
            t_event = t + 0.01 * (m + 1)
            if contact:
                ssm.contact_reported(t_event, VIDS[i], PIDS[j], 1.0)
            else:
                ssm.activation(t_event, VIDS[i], PIDS[j])
            ref.event(t_event, (VIDS[i], PIDS[j]), contact)
        # every few samples a pause beyond the PET window
        t = round(t + (DT if gap == 0 or k % (gap + 1) else 1.0), 9)
    ssm.close()
    want = ref.close()
    got = ssm.encounters
    assert len(got) == len(want)
    for g, w in zip(got, want, strict=True):
        _check(g, w)


def test_a_pair_listed_twice_is_refused_and_changes_nothing() -> None:
    ssm = PedestrianSSM(SPEC)
    veh = VehicleSample(("a",), FRONT[:1], *(np.array([x]) for x in (0.0, 0.0, 4.0, 2.0)))
    per = PersonSample(("p", "q"), PXY[:2], np.zeros(2), np.zeros(2), np.full(2, 0.25))
    with pytest.raises(ValueError, match="listed twice"):
        ssm.sample(0.0, veh, per, np.array([0, 0, 0]), np.array([1, 0, 1]))
    ssm.sample(0.0, veh, per, np.array([0]), np.array([1]))  # the refused sample left no trace
    ssm.close()
    (enc,) = ssm.encounters
    assert (enc.ego, enc.foe, enc.begin_s) == ("a", "q", 0.0)
