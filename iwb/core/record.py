"""The record stage: outcome, per-step log and contact of one equipped vehicle (no SUMO).

Contact is the car rectangle (the vehicle's footprint around its centre of mass: the
profile's, or the SUMO vType's, docs/sumo.md section 1.4) against each pedestrian's disc,
computed for every pedestrian in range whether the system sees it or not (SUMO reports
car-person collisions only on crossings; docs/sumo.md section 3).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from iwb.core import kernels
from iwb.core.contacts import ContactTracks
from iwb.core.decision import Decision
from iwb.core.geometry import distcarped
from iwb.core.params import Geometry
from iwb.core.perception import Observation, Percept
from iwb.core.state import FloatArray

STEP_COLUMNS = (
    "t_s",
    "x_m",
    "y_m",
    "psi_rad",
    "v_mps",
    "ax_mps2",
    "ay_mps2",
    "information",
    "warning",
    "braking",
    "brake_onset",
    "decel_cmd_mps2",
    "decel_mps2",
    "n_peds",
    "min_distcarped_m",
    "contact",
    "sumo_collision",
)
PED_COLUMNS = (
    "t_s",
    "ped_id",
    "x_m",
    "y_m",
    "phi_rad",
    "vp_mps",
    "distcarped_m",
    "info",
    "warn",
    "brake",
)


RISK_COLUMNS = ("t_s", "ped_id", "p_collision", "risk_level", "inflation_m", "warning_level")
"""Columns of ``risk.csv`` (the robust IWB's per-pedestrian risk, docs/sensing.md)."""

_EMPTY: FloatArray = np.zeros(0)
_NEAREST_FROM = 8
"""From this many observed pedestrians on, the recorder finds the nearest with the compiled
kernel (:meth:`Recorder._distances`; fewer: numpy, the thesis experiments' one pedestrian)."""
NEAREST_ULP = 4
"""The compiled nearest distance and numpy's distcarped: equal to within this many ulps (two
code paths, libm's and numpy's hypot)."""
PER_PED_NEAR_M = 10.0
"""Per-pedestrian minimum distances are kept for pedestrians nearer than this [m] (the others
cost a dictionary update per pedestrian and step and matter for no result)."""


@dataclass(frozen=True, slots=True)
class Collision:
    """A collision the simulator reported for the vehicle: the other party's id and type, and
    the collider's speed [m/s]."""

    other_id: str
    kind: str
    collider_speed_mps: float


def _cell(v: object) -> str:
    if isinstance(v, bool):
        return str(int(v))
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("inf" if v > 0 else "-inf" if v < 0 else "nan")
    return str(v)


@dataclass
class RunLog:
    """Per-step log of a run. ``steps``: one row per step (STEP_COLUMNS; ``decel_cmd_mps2`` is
    what was commanded for the step ending at ``t_s``, ``decel_mps2`` what the simulator did in
    it); ``pedestrians``: one row per perceived pedestrian per step (PED_COLUMNS)."""

    steps: list[tuple[object, ...]] = field(default_factory=list)
    pedestrians: list[tuple[object, ...]] = field(default_factory=list)
    collisions: list[tuple[float, str, str, float]] = field(default_factory=list)
    """Simulator collision records of the vehicle: (t s, other id, type, collider speed m/s)."""
    risk: list[tuple[object, ...]] = field(default_factory=list)
    """With the robust IWB: one row per pedestrian and step whose Information is on
    (RISK_COLUMNS: collision probability, risk level 0-3, disc inflation, graded warning)."""

    def column(self, name: str) -> FloatArray:
        i = STEP_COLUMNS.index(name)
        return np.array([row[i] for row in self.steps], dtype=np.float64)

    def write_csv(self, directory: str | Path) -> tuple[Path, Path]:
        """Write ``steps.csv`` and ``pedestrians.csv`` into ``directory`` (and ``risk.csv``
        when the controller logged risk rows)."""
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        paths = (out / "steps.csv", out / "pedestrians.csv")
        tables: list[tuple[Path, Sequence[str], list[tuple[object, ...]]]] = [
            (paths[0], STEP_COLUMNS, self.steps),
            (paths[1], PED_COLUMNS, self.pedestrians),
        ]
        if self.risk:
            tables.append((out / "risk.csv", RISK_COLUMNS, self.risk))
        for path, cols, rows in tables:
            with path.open("w", newline="") as fh:
                w = csv.writer(fh, lineterminator="\n")
                w.writerow(cols)
                w.writerows([_cell(v) for v in row] for row in rows)
        return paths


@dataclass
class Activation:
    """One activation of the automatic brake (times in simulation seconds, inf when it never
    happened): onset, speed at onset, trigger, standstill, hand-back to the driver."""

    t_onset_s: float
    speed_at_onset_mps: float
    trigger_id: str | None
    t_stop_s: float = math.inf
    t_restart_s: float = math.inf


@dataclass
class Outcome:
    """Run summary (times in simulation seconds, inf when it never happened). The brake and
    stop fields are those of the first activation; ``activations`` lists every one (a driver
    that moves off again after a hold can have several; docs/sumo.md section 1.2)."""

    t_information_s: float = math.inf
    t_warning_s: float = math.inf
    t_brake_s: float = math.inf
    speed_at_brake_mps: float = math.nan
    a_exp_at_brake_mps2: float = math.nan
    """The controller's expected deceleration a_exp (< 0) at the braking instant."""
    trigger_id: str | None = None
    t_contact_s: float = math.inf
    impact_speed_mps: float = 0.0
    contact_ped: str | None = None
    min_distance_run_m: float = math.inf
    """Smallest distcarped to any pedestrian over the whole run."""
    min_distance_by_ped_m: dict[str, float] = field(default_factory=dict)
    """Smallest distcarped to each pedestrian that came within :data:`PER_PED_NEAR_M` of the
    car over the run (only with ``per_pedestrian``)."""
    contacts: list[tuple[float, str, float, float]] = field(default_factory=list)
    """Every pedestrian's first contact: (t s, pedestrian id, ego speed m/s, the pedestrian
    centre's distance ahead of the CoM along the car's heading m) (only with
    ``per_pedestrian``)."""
    min_distance_braking_m: float = math.inf
    """Smallest distcarped while the automatic brake was engaged (inf if it never was)."""
    t_sumo_collision_s: float = math.inf
    t_stop_s: float = math.inf
    end_reason: str = ""
    activations: list[Activation] = field(default_factory=list)

    @property
    def contact(self) -> bool:
        """Car rectangle and pedestrian disc touched (at any ego speed)."""
        return math.isfinite(self.t_contact_s)


class Recorder:
    """The record stage: keeps the :class:`Outcome` and the :class:`RunLog` of one vehicle
    with footprint ``geometry``; ``log_pedestrians`` adds one log row per perceived
    pedestrian and step; ``per_pedestrian`` keeps each pedestrian's minimum distance and first
    contact in the outcome (for comparisons between runs, e.g. the traffic suite's twins);
    without ``log_steps`` the log keeps only the last step's row (``log.steps`` holds at most
    one), so the memory of a vehicle that drives for an hour does not grow with it."""

    def __init__(
        self,
        geometry: Geometry,
        log_pedestrians: bool = True,
        per_pedestrian: bool = False,
        log_steps: bool = True,
    ) -> None:
        self.geometry = geometry
        self.log_pedestrians = log_pedestrians
        self.per_pedestrian = per_pedestrian
        self.log_steps = log_steps
        self.log = RunLog()
        self.outcome = Outcome()
        self.tracks: ContactTracks | None = ContactTracks() if per_pedestrian else None
        """With ``per_pedestrian``: each contact pedestrian's track from first sight, for the
        contact verdicts (:func:`iwb.core.contacts.contact_verdict`)."""

    def record(
        self,
        obs: Observation,
        percept: Percept,
        dec: Decision,
        decel_cmd_mps2: float,
        collisions: Sequence[Collision],
        stopped_at_s: float | None,
        restarted_at_s: float | None = None,
    ) -> None:
        """Record one step: the truth ``obs``, what the controller saw and decided, the
        deceleration commanded for the step just ended, the simulator's collisions, the time
        the vehicle came to a stop in this step's command (None: it did not) and the time this
        step's command handed it back to its driver (None: it did not)."""
        out, ego, t = self.outcome, obs.ego, obs.t_s
        d_all, d_min, i_min = self._distances(obs)
        contact = d_min <= 0.0
        if contact and not out.contact:
            out.t_contact_s, out.impact_speed_mps = t, ego.v
            out.contact_ped = obs.ped_ids[i_min]
        for c in collisions:
            self.log.collisions.append((t, c.other_id, c.kind, c.collider_speed_mps))
        if collisions and not math.isfinite(out.t_sumo_collision_s):
            out.t_sumo_collision_s = t
        out.min_distance_run_m = min(out.min_distance_run_m, d_min)
        if self.tracks is not None:
            self.tracks.update(t, obs.ped_ids, obs.ped_xy)
        if self.per_pedestrian and d_all.size:
            self._per_pedestrian(obs, d_all)
        if dec.information and not math.isfinite(out.t_information_s):
            out.t_information_s = t
        if dec.warning and not math.isfinite(out.t_warning_s):
            out.t_warning_s = t
        if dec.brake_onset:
            trigger = None if dec.trigger_id is None else str(dec.trigger_id)
            out.activations.append(Activation(t, ego.v, trigger))
            if not math.isfinite(out.t_brake_s):
                out.t_brake_s, out.speed_at_brake_mps = t, ego.v
                out.a_exp_at_brake_mps2 = dec.a_exp_mps2
                out.trigger_id = trigger
        if math.isfinite(out.t_brake_s):
            out.min_distance_braking_m = min(out.min_distance_braking_m, d_min)
        if stopped_at_s is not None:
            if not math.isfinite(out.t_stop_s):
                out.t_stop_s = stopped_at_s
            if out.activations and not math.isfinite(out.activations[-1].t_stop_s):
                out.activations[-1].t_stop_s = stopped_at_s
        if restarted_at_s is not None and out.activations:
            out.activations[-1].t_restart_s = restarted_at_s
        n = len(percept.ped_ids)
        steps = self.log.steps
        if steps and not self.log_steps:
            del steps[0]
        steps.append(
            (
                t,
                ego.x,
                ego.y,
                ego.psi,
                ego.v,
                ego.ax,
                ego.ay,
                bool(dec.information),
                bool(dec.warning),
                bool(dec.braking),
                bool(dec.brake_onset),
                decel_cmd_mps2,
                0.0 - ego.ax,  # no "-0.0" in the log
                n,
                d_min,
                contact,
                bool(collisions),
            )
        )
        if self.log_pedestrians and n:
            self._log_pedestrians(obs, percept, dec, d_all)

    def _distances(self, obs: Observation) -> tuple[FloatArray, float, int]:
        """Each observed pedestrian's distance to the car [m] (``d_all``: all of them with the
        pedestrian or per-pedestrian log, else none), the smallest and the first row with it.
        Without those logs and from :data:`_NEAREST_FROM` pedestrians on, the compiled
        ``kernels.nearest`` finds the smallest without measuring the pedestrians whose bound
        is beyond it (tests/test_stages.py: the same minimum and row as distcarped's, to
        within :data:`NEAREST_ULP`)."""
        xy, ego, g = obs.ped_xy, obs.ego, self.geometry
        n = xy.shape[0]
        if not n:  # nobody in range: no array work
            return _EMPTY, math.inf, -1
        if self.log_pedestrians or self.per_pedestrian or n < _NEAREST_FROM:
            d_all = distcarped(ego.x, ego.y, ego.psi, xy[:, 0], xy[:, 1], g, 0.0)
            d_all -= obs.ped_radius_m
            i = int(np.argmin(d_all))
            return d_all, float(d_all[i]), i
        c, s = float(np.cos(ego.psi)), float(np.sin(ego.psi))  # as distcarped
        d_min, i = kernels.nearest(
            ego.x, ego.y, c, s, xy, obs.ped_radius_m, g.front_m, g.rear_m, g.half_width_m
        )
        return _EMPTY, float(d_min), int(i)

    def _per_pedestrian(self, obs: Observation, d_all: FloatArray) -> None:
        out, mins = self.outcome, self.outcome.min_distance_by_ped_m
        near = np.flatnonzero(d_all < PER_PED_NEAR_M).tolist()
        ids = obs.ped_ids
        for pid, d in zip([ids[i] for i in near], d_all[near].tolist(), strict=True):
            if d < mins.get(pid, math.inf):
                if d <= 0.0 and mins.get(pid, math.inf) > 0.0:
                    e = obs.ego
                    px, py = obs.ped_xy[ids.index(pid)]
                    ahead = (px - e.x) * math.cos(e.psi) + (py - e.y) * math.sin(e.psi)
                    out.contacts.append((obs.t_s, pid, e.v, float(ahead)))
                    if self.tracks is not None:
                        self.tracks.contact(obs.t_s, pid)
                mins[pid] = d

    def _log_pedestrians(
        self, obs: Observation, percept: Percept, dec: Decision, d_all: FloatArray
    ) -> None:
        ego, peds = obs.ego, percept.peds
        if percept.complete:
            dist = d_all  # the same pedestrians in the same order
        else:
            dist = (
                distcarped(ego.x, ego.y, ego.psi, peds[:, 0], peds[:, 1], self.geometry, 0.0)
                - percept.ped_radius_m
            )
        for i, pid in enumerate(percept.ped_ids):
            self.log.pedestrians.append(
                (
                    obs.t_s,
                    pid,
                    float(peds[i, 0]),
                    float(peds[i, 1]),
                    float(peds[i, 2]),
                    float(peds[i, 3]),
                    float(dist[i]),
                    bool(dec.info[i]),
                    bool(dec.warn[i]),
                    bool(dec.brake[i]),
                )
            )
