"""Imperfect knowledge: onboard sensor, V2X messages, ego localisation noise, tracking (no SUMO).

The thesis assumes the true pedestrian state at every 0.01 s step and names delays, sensor
limits and uncertainty as open questions (thesis chapter 5, outlook). This module models them
between the truth (:class:`iwb.core.perception.Observation`) and the controller, as data
(:class:`SensingSpec`, a TOML table, docs/sensing.md):

- :class:`OnboardSensor`: range, horizontal field of view from a mounting pose, frame rate,
  latency (fixed + uniform jitter), Gaussian position / speed / heading noise, detection
  probability with dropout streaks (a two-state Markov chain), line of sight blocked by
  polygons (the scenario's occluders and the footprints of the SUMO vehicles in range).
- :class:`V2XChannel`: pedestrians' VRU awareness messages after ETSI TS 103 300-3: checked
  every ``t_gen_min_s`` (100 ms), sent when the position changed > 4 m, the speed > 0.5 m/s or
  the heading > 4 deg since the last message, or ``t_gen_max_s`` (5 s) passed; latency, jitter,
  packet loss and the pedestrian's own positioning error.
- :class:`TrackBank`: one constant-velocity Kalman filter per pedestrian over both sources
  (fusion: each track takes the freshest measurement; older ones are dropped), predicted to
  the present every step, so latency is compensated, with its covariance.
- :class:`EgoNoise`: the ego's localisation error (first-order Gauss-Markov) and, in the act
  stage, the brake-actuation delay.

Reproducible: every random draw comes from a generator keyed by (seed, source, pedestrian id)
and a fixed number of draws is taken per pedestrian and frame whatever is visible, so two
controllers on the same seed see the same noise until their trajectories differ.
"""

from __future__ import annotations

import math
import os
import zlib
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from iwb.core.params import ConfigError, from_mapping, read_toml
from iwb.core.perception import BoolArray, Observation, Perceive, Percept
from iwb.core.state import EgoState, FloatArray

TIME_EPS_S = 1e-9
TRACK_TIMEOUT_S = 1.0
"""Default time [s] without a measurement after which a track is dropped (onboard only)."""


def _check(cond: bool, key: str, what: str, value: object) -> None:
    if not cond:
        raise ConfigError(f"key '{key}' must be {what}, got {value!r}")


Bound = tuple[str, float, float, str, str]
"""A numeric key's range: (key, low, high, unit, interval ``"[]"``, ``"(]"`` or ``"[)"``)."""


def _check_bounds(spec: object, bounds: Sequence[Bound]) -> None:
    """Each key of ``spec`` a finite number in its range (docs/sensing.md section 1, the
    table of ranges); ConfigError naming the key, its value and the range."""
    for key, lo, hi, unit, ends in bounds:
        value = getattr(spec, key)
        ok = (
            isinstance(value, int | float)
            and not isinstance(value, bool)
            and math.isfinite(value)
            and (lo < value if ends[0] == "(" else lo <= value)
            and (value < hi if ends[1] == ")" else value <= hi)
        )
        what = f"in {ends[0]}{lo:g}, {hi:g}{ends[1]}{' ' + unit if unit else ''}"
        _check(ok, key, what, value)


SIGMA_POS_MAX_M = 10.0
SIGMA_SPEED_MAX_MPS = 10.0
SIGMA_HEADING_MAX_DEG = 180.0
DELAY_MAX_S = 2.0
"""Upper bounds of position, speed and heading noise and of latencies, jitters and delays."""


@dataclass(frozen=True, slots=True)
class OnboardSpec:
    """An onboard pedestrian sensor (camera/radar/lidar fused to one object list)."""

    range_m: float = 80.0
    """Detection range [m] from the mounting point."""
    fov_deg: float = 360.0
    """Horizontal field of view [deg], centred on the mounting yaw."""
    mount_x_m: float = 0.0
    """Mounting point [m] ahead of the front-bumper centre (negative: behind it)."""
    mount_y_m: float = 0.0
    """Mounting point [m] left of the car's centre line."""
    mount_yaw_deg: float = 0.0
    """Boresight [deg] relative to the car's heading (CCW)."""
    rate_hz: float = 100.0
    """Frame rate [Hz]; its period must be a whole number of simulation steps."""
    latency_s: float = 0.0
    """Fixed delay [s] from a frame to its arrival at the controller."""
    jitter_s: float = 0.0
    """Extra delay [s], uniform in [0, jitter_s], drawn per frame and pedestrian."""
    pos_sigma_m: float = 0.0
    """Position noise [m], per axis."""
    speed_sigma_mps: float = 0.0
    """Speed noise [m/s]."""
    heading_sigma_deg: float = 0.0
    """Heading (direction of walking) noise [deg]."""
    measures_velocity: bool = True
    """False: the sensor reports positions only (the tracker estimates velocity)."""
    p_detect: float = 1.0
    """Probability that a visible pedestrian is detected in a frame (long-run share)."""
    dropout_frames: float = 1.0
    """Mean length [frames] of a streak of missed detections (1: independent misses)."""
    occlusion: bool = True
    """Line of sight blocked by occluders and other vehicles' footprints."""

    def __post_init__(self) -> None:
        _check_bounds(
            self,
            (
                ("range_m", 0.0, 500.0, "m", "(]"),
                ("fov_deg", 0.0, 360.0, "deg", "(]"),
                ("mount_x_m", -20.0, 20.0, "m", "[]"),
                ("mount_y_m", -5.0, 5.0, "m", "[]"),
                ("mount_yaw_deg", -360.0, 360.0, "deg", "[]"),
                ("rate_hz", 0.0, 1000.0, "Hz", "(]"),
                ("latency_s", 0.0, DELAY_MAX_S, "s", "[]"),
                ("jitter_s", 0.0, DELAY_MAX_S, "s", "[]"),
                ("pos_sigma_m", 0.0, SIGMA_POS_MAX_M, "m", "[]"),
                ("speed_sigma_mps", 0.0, SIGMA_SPEED_MAX_MPS, "m/s", "[]"),
                ("heading_sigma_deg", 0.0, SIGMA_HEADING_MAX_DEG, "deg", "[]"),
                ("p_detect", 0.0, 1.0, "", "(]"),
                ("dropout_frames", 1.0, 1000.0, "frames", "[]"),
            ),
        )
        if self.p_detect < 1:  # the hit -> miss probability must be a probability
            p_hm = (1 - self.p_detect) / (self.p_detect * self.dropout_frames)
            _check(p_hm <= 1, "dropout_frames", "large enough for p_detect", self.dropout_frames)


@dataclass(frozen=True, slots=True)
class V2XSpec:
    """Pedestrians' VRU awareness messages (ETSI TS 103 300-3) received by the ego."""

    range_m: float = 300.0
    """Communication range [m] (ego to pedestrian)."""
    latency_s: float = 0.0
    """Fixed transmission delay [s]."""
    jitter_s: float = 0.0
    """Extra delay [s], uniform in [0, jitter_s], per message."""
    loss: float = 0.0
    """Packet-loss probability per message."""
    pos_sigma_m: float = 0.0
    """The pedestrian device's positioning error [m], per axis."""
    speed_sigma_mps: float = 0.0
    """Its speed error [m/s]."""
    heading_sigma_deg: float = 0.0
    """Its heading error [deg]."""
    t_gen_min_s: float = 0.1
    """T_GenVamMin [s]: generation is checked this often, and no faster."""
    t_gen_max_s: float = 5.0
    """T_GenVamMax [s]: a message at least this often."""
    d_pos_m: float = 4.0
    """Position change [m] since the last message that triggers one."""
    d_speed_mps: float = 0.5
    """Speed change [m/s] that triggers one."""
    d_heading_deg: float = 4.0
    """Heading change [deg] that triggers one."""

    def __post_init__(self) -> None:
        _check_bounds(
            self,
            (
                ("range_m", 0.0, 2000.0, "m", "(]"),
                ("latency_s", 0.0, DELAY_MAX_S, "s", "[]"),
                ("jitter_s", 0.0, DELAY_MAX_S, "s", "[]"),
                ("loss", 0.0, 1.0, "", "[)"),
                ("pos_sigma_m", 0.0, SIGMA_POS_MAX_M, "m", "[]"),
                ("speed_sigma_mps", 0.0, SIGMA_SPEED_MAX_MPS, "m/s", "[]"),
                ("heading_sigma_deg", 0.0, SIGMA_HEADING_MAX_DEG, "deg", "[]"),
                ("t_gen_min_s", 0.0, 10.0, "s", "(]"),
                ("t_gen_max_s", 0.0, 60.0, "s", "(]"),
                ("d_pos_m", 0.0, 100.0, "m", "[]"),
                ("d_speed_mps", 0.0, 10.0, "m/s", "[]"),
                ("d_heading_deg", 0.0, 180.0, "deg", "[]"),
            ),
        )
        _check(
            self.t_gen_max_s >= self.t_gen_min_s, "t_gen_max_s", ">= t_gen_min_s", self.t_gen_max_s
        )


@dataclass(frozen=True, slots=True)
class EgoNoiseSpec:
    """The ego's own imperfections: localisation error and brake-actuation delay."""

    pos_sigma_m: float = 0.0
    """Localisation error [m] per axis (stationary standard deviation)."""
    heading_sigma_deg: float = 0.0
    """Yaw error [deg]."""
    speed_sigma_mps: float = 0.0
    """Speed error [m/s]."""
    correlation_s: float = 1.0
    """Correlation time [s] of the errors (first-order Gauss-Markov; 0: white per step)."""
    actuation_delay_s: float = 0.0
    """Delay [s] from the brake decision to the start of the brake's jerk ramp."""

    def __post_init__(self) -> None:
        _check_bounds(
            self,
            (
                ("pos_sigma_m", 0.0, SIGMA_POS_MAX_M, "m", "[]"),
                ("heading_sigma_deg", 0.0, SIGMA_HEADING_MAX_DEG, "deg", "[]"),
                ("speed_sigma_mps", 0.0, SIGMA_SPEED_MAX_MPS, "m/s", "[]"),
                ("correlation_s", 0.0, 100.0, "s", "[]"),
                ("actuation_delay_s", 0.0, DELAY_MAX_S, "s", "[]"),
            ),
        )

    @property
    def noisy(self) -> bool:
        return self.pos_sigma_m > 0 or self.heading_sigma_deg > 0 or self.speed_sigma_mps > 0


@dataclass(frozen=True, slots=True)
class TrackerSpec:
    """The per-pedestrian tracker: an interacting-multiple-model filter of two
    constant-velocity models (``model = "imm"``, the default) or one constant-velocity Kalman
    filter (``"cv"``; docs/sensing.md section 1.4)."""

    accel_sigma_mps2: float = 1.0
    """The ``cv`` filter's process noise: white acceleration [m/s^2] per axis."""
    model: str = "imm"
    """``imm`` or ``cv``."""
    imm_accel_sigma_mps2: tuple[float, float] = (0.5, 4.0)
    """The IMM's two models' process noise [m/s^2]: a walker keeping its pace and one who
    starts, stops or turns (stopping from 1.4 m/s within 0.35 s is 4 m/s^2)."""
    imm_sojourn_s: tuple[float, float] = (3.0, 0.5)
    """The mean time [s] a walker stays in each model (the Markov switching rates)."""
    timeout_s: float | None = None
    """A track without a measurement for this long [s] is dropped. Default: 1 s, and with
    V2X ``t_gen_max_s`` + latency + jitter + 0.5 s (a standing walker sends every 5 s)."""
    min_pos_sigma_m: float = 0.01
    """Floor [m] of the measurement noise the filter assumes (exact measurements are fine)."""
    min_speed_sigma_mps: float = 0.01
    """Floor [m/s] of the velocity measurement noise it assumes."""
    v2x_velocity: str = "message"
    """``message``: a V2X message's velocity replaces the track's (its position is fused as
    any measurement's). A VRU awareness message is sent when the walker's speed or heading
    changed beyond the generation thresholds since its last one (ETSI TS 103 300-3), so the
    track's velocity, a prediction from older messages, is by construction the stale one;
    fused, a walker's stop at the kerb left it walking on. ``fuse``: the Kalman update of
    position and velocity (docs/sensing.md section 1.4)."""

    def __post_init__(self) -> None:
        if self.model not in ("imm", "cv"):
            raise ConfigError(f"key 'tracker.model' must be 'imm' or 'cv', got {self.model!r}")
        if self.v2x_velocity not in ("message", "fuse"):
            raise ConfigError(
                f"key 'tracker.v2x_velocity' must be 'message' or 'fuse', got {self.v2x_velocity!r}"
            )
        for name in ("imm_accel_sigma_mps2", "imm_sojourn_s"):
            for value in getattr(self, name):
                if not (math.isfinite(value) and 0.0 < value <= 60.0):
                    raise ConfigError(
                        f"key 'tracker.{name}' needs values in (0, 60], got {value!r}"
                    )
        bounds: list[Bound] = [
            ("accel_sigma_mps2", 0.0, 20.0, "m/s^2", "(]"),
            ("min_pos_sigma_m", 0.0, SIGMA_POS_MAX_M, "m", "(]"),
            ("min_speed_sigma_mps", 0.0, SIGMA_SPEED_MAX_MPS, "m/s", "(]"),
        ]
        if self.timeout_s is not None:
            bounds.append(("timeout_s", 0.0, 60.0, "s", "(]"))
        _check_bounds(self, bounds)


@dataclass(frozen=True, slots=True)
class SensingSpec:
    """What the system knows and how (docs/sensing.md). Neither ``onboard`` nor ``v2x`` and no
    ego noise: perfect, instant knowledge (the plug-in's :class:`iwb.core.perception.Perceive`,
    bit for bit as without this spec)."""

    name: str = "perfect"
    onboard: OnboardSpec | None = None
    v2x: V2XSpec | None = None
    ego: EgoNoiseSpec = field(default_factory=EgoNoiseSpec)
    tracker: TrackerSpec = field(default_factory=TrackerSpec)
    seed: int = 0
    """Noise seed (mixed with the run's seed by the runners)."""

    @property
    def perfect(self) -> bool:
        """No sensor model, no V2X, no ego noise, no actuation delay."""
        return (
            self.onboard is None
            and self.v2x is None
            and not self.ego.noisy
            and self.ego.actuation_delay_s == 0.0
        )

    @property
    def timeout_s(self) -> float:
        """The tracker's timeout [s] (:attr:`TrackerSpec.timeout_s`, its default resolved)."""
        if self.tracker.timeout_s is not None:
            return self.tracker.timeout_s
        if self.v2x is None:
            return TRACK_TIMEOUT_S
        return max(
            TRACK_TIMEOUT_S, self.v2x.t_gen_max_s + self.v2x.latency_s + self.v2x.jitter_s + 0.5
        )

    @property
    def tracked(self) -> bool:
        """Pedestrians come through sensors and the tracker (not the truth)."""
        return self.onboard is not None or self.v2x is not None


PERFECT = SensingSpec()


def sensing_from_mapping(data: dict[str, Any], where: str = "") -> SensingSpec:
    """A :class:`SensingSpec` from a TOML table (unknown keys and bad values: ConfigError)."""
    return from_mapping(SensingSpec, data, where=where)


def load_sensing(path: str | os.PathLike[str]) -> SensingSpec:
    """Load a sensing spec from a TOML file (``name`` defaults to the file's stem)."""
    p = Path(path)
    data = read_toml(p)
    data.setdefault("name", p.stem)
    return sensing_from_mapping(data, where=str(p))


# ----------------------------------------------------------------------------- random draws
def _rng(seed: int, source: int, key: str) -> np.random.Generator:
    """The generator of one (seed, source, id): independent of which other ids exist."""
    return np.random.default_rng([seed & 0xFFFFFFFF, source, zlib.crc32(key.encode())])


SRC_EGO, SRC_ONBOARD, SRC_V2X = 0, 1, 2


@dataclass(slots=True)
class Measurement:
    """One pedestrian measurement: taken at ``t_meas_s``, available from ``t_avail_s``;
    ``z`` [x m, y m, vx m/s, vy m/s] (velocity NaN when not measured), ``sigma_pos_m``,
    ``sigma_speed_mps``, ``sigma_heading_rad`` its noise (the tracker's R)."""

    pid: str
    t_meas_s: float
    t_avail_s: float
    z: FloatArray
    sigma_pos_m: float
    sigma_speed_mps: float
    sigma_heading_rad: float
    source: int


def _noisy(
    rng_normals: FloatArray,
    x: float,
    y: float,
    vx: float,
    vy: float,
    s_pos: float,
    s_speed: float,
    s_head: float,
    with_vel: bool,
) -> FloatArray:
    """[x, y, vx, vy] with noise from four standard normals (position x/y, speed, heading):
    the speed error lies along the noisy heading, unclipped (no bias near standstill)."""
    n = rng_normals
    z = np.empty(4)
    z[0], z[1] = x + s_pos * n[0], y + s_pos * n[1]
    if not with_vel:
        z[2] = z[3] = math.nan
        return z
    v = math.hypot(vx, vy) + s_speed * n[2]  # may be < 0: the vector then points back
    phi = math.atan2(vy, vx) + s_head * n[3]
    z[2], z[3] = v * math.cos(phi), v * math.sin(phi)
    return z


class OnboardSensor:
    """Frames of an onboard sensor (:class:`OnboardSpec`) from the truth, step by step."""

    def __init__(self, spec: OnboardSpec, ts_s: float, seed: int) -> None:
        self.spec = spec
        period = 1.0 / (spec.rate_hz * ts_s)
        if abs(period - round(period)) > 1e-6 or round(period) < 1:
            raise ConfigError(
                f"key 'onboard.rate_hz' = {spec.rate_hz:g} Hz: its period must be a whole "
                f"number of {ts_s:g} s steps"
            )
        self.period_steps = round(period)
        self.seed = seed
        self._rngs: dict[str, np.random.Generator] = {}
        self._missing: dict[str, bool] = {}
        """Each pedestrian's dropout-chain state (True: in a missed streak)."""
        p, streak = spec.p_detect, spec.dropout_frames
        self._p_end = 1.0 / streak  # miss -> hit
        self._p_start = (1.0 - p) / (p * streak) if p < 1 else 0.0  # hit -> miss
        self.frames = 0

    def mount(self, ego: EgoState, front_xy: tuple[float, float]) -> tuple[float, float, float]:
        """The sensor's world pose (x m, y m, boresight rad)."""
        s, c, sn = self.spec, math.cos(ego.psi), math.sin(ego.psi)
        x = front_xy[0] + s.mount_x_m * c - s.mount_y_m * sn
        y = front_xy[1] + s.mount_x_m * sn + s.mount_y_m * c
        return x, y, ego.psi + math.radians(s.mount_yaw_deg)

    def in_view(self, pose: tuple[float, float, float], xy: FloatArray) -> BoolArray:
        """(N,) bool: points ``xy`` (N, 2) within range and field of view of the sensor at
        ``pose`` (line of sight not considered)."""
        s = self.spec
        dx, dy = xy[:, 0] - pose[0], xy[:, 1] - pose[1]
        seen = np.hypot(dx, dy) <= s.range_m
        if s.fov_deg < 360:
            rel = (np.arctan2(dy, dx) - pose[2] + math.pi) % (2 * math.pi) - math.pi
            seen &= np.abs(rel) <= math.radians(s.fov_deg) / 2
        return np.asarray(seen, dtype=np.bool_)

    def frame(
        self,
        step: int,
        t_s: float,
        pose: tuple[float, float, float],
        ids: Sequence[str],
        xy: FloatArray,
        vel: FloatArray,
        blocked: BoolArray | None,
    ) -> list[Measurement]:
        """This step's measurements (none between frames). ``ids``/``xy`` (N, 2)/``vel``
        (N, 2): the true pedestrians; ``blocked`` (N,) bool: line of sight blocked (None:
        nothing blocks)."""
        if step % self.period_steps:
            return []
        self.frames += 1
        s = self.spec
        out: list[Measurement] = []
        if not ids:
            return out
        seen = self.in_view(pose, xy)
        if blocked is not None and s.occlusion:
            seen &= ~blocked
        s_head = math.radians(s.heading_sigma_deg)
        for i, pid in enumerate(ids):
            rng = self._rngs.get(pid)
            if rng is None:
                rng = self._rngs[pid] = _rng(self.seed, SRC_ONBOARD, pid)
            u = rng.random(2)  # detection chain, jitter
            n = rng.standard_normal(4)  # x, y, speed, heading: drawn whatever is seen
            missing = self._missing.get(pid, False)
            missing = (u[0] >= self._p_end) if missing else (u[0] < self._p_start)
            self._missing[pid] = missing
            if not seen[i] or missing:
                continue
            z = _noisy(
                n,
                float(xy[i, 0]),
                float(xy[i, 1]),
                float(vel[i, 0]),
                float(vel[i, 1]),
                s.pos_sigma_m,
                s.speed_sigma_mps,
                s_head,
                s.measures_velocity,
            )
            delay = s.latency_s + s.jitter_s * float(u[1])
            out.append(
                Measurement(
                    pid, t_s, t_s + delay, z, s.pos_sigma_m, s.speed_sigma_mps, s_head, SRC_ONBOARD
                )
            )
        return out


class V2XChannel:
    """VRU awareness messages (:class:`V2XSpec`) of every pedestrian within range."""

    def __init__(self, spec: V2XSpec, ts_s: float, seed: int) -> None:
        self.spec = spec
        check = spec.t_gen_min_s / ts_s
        if abs(check - round(check)) > 1e-6 or round(check) < 1:
            raise ConfigError(
                f"key 'v2x.t_gen_min_s' = {spec.t_gen_min_s:g} s must be a whole number of "
                f"{ts_s:g} s steps"
            )
        self.check_steps = round(check)
        self.seed = seed
        self._rngs: dict[str, np.random.Generator] = {}
        self._last: dict[str, tuple[float, float, float, float, float]] = {}
        """Each pedestrian's last generated message: (t, x, y, speed, heading) (true values)."""
        self.generated = 0
        self.lost = 0

    def messages(
        self,
        step: int,
        t_s: float,
        ego_xy: tuple[float, float],
        ids: Sequence[str],
        xy: FloatArray,
        vel: FloatArray,
    ) -> list[Measurement]:
        """This step's received messages (generated now, arriving after their latency)."""
        if step % self.check_steps or not ids:
            return []
        s = self.spec
        out: list[Measurement] = []
        s_head = math.radians(s.heading_sigma_deg)
        dist = np.hypot(xy[:, 0] - ego_xy[0], xy[:, 1] - ego_xy[1])
        for i, pid in enumerate(ids):
            rng = self._rngs.get(pid)
            if rng is None:
                rng = self._rngs[pid] = _rng(self.seed, SRC_V2X, pid)
            u = rng.random(2)  # loss, jitter
            n = rng.standard_normal(4)
            x, y = float(xy[i, 0]), float(xy[i, 1])
            vx, vy = float(vel[i, 0]), float(vel[i, 1])
            v, head = math.hypot(vx, vy), math.atan2(vy, vx)
            last = self._last.get(pid)
            if last is not None:
                t0, x0, y0, v0, h0 = last
                d_head = abs((head - h0 + math.pi) % (2 * math.pi) - math.pi)
                due = (
                    t_s - t0 >= s.t_gen_max_s - TIME_EPS_S
                    or math.hypot(x - x0, y - y0) > s.d_pos_m
                    or abs(v - v0) > s.d_speed_mps
                    or (max(v, v0) > 0 and d_head > math.radians(s.d_heading_deg))
                )
                if not due:
                    continue
            self._last[pid] = (t_s, x, y, v, head)
            self.generated += 1
            if dist[i] > s.range_m or u[0] < s.loss:
                self.lost += 1
                continue
            z = _noisy(n, x, y, vx, vy, s.pos_sigma_m, s.speed_sigma_mps, s_head, True)
            delay = s.latency_s + s.jitter_s * float(u[1])
            out.append(
                Measurement(
                    pid, t_s, t_s + delay, z, s.pos_sigma_m, s.speed_sigma_mps, s_head, SRC_V2X
                )
            )
        return out


class GaussMarkov:
    """A first-order Gauss-Markov error (AR(1) per step): stationary standard deviations
    ``sigma`` (k,), correlation time ``tau_s`` (0: white), from its own generator."""

    def __init__(self, sigma: Sequence[float], tau_s: float, ts_s: float, rng: np.random.Generator):
        self.sigma = np.asarray(sigma, dtype=np.float64)
        self.a = math.exp(-ts_s / tau_s) if tau_s > 0 else 0.0
        self.rng = rng
        self.e = self.sigma * rng.standard_normal(self.sigma.shape[0])  # stationary start

    def step(self) -> FloatArray:
        n = self.rng.standard_normal(self.sigma.shape[0])
        self.e = self.a * self.e + math.sqrt(1.0 - self.a * self.a) * self.sigma * n
        return self.e


class EgoNoise:
    """The ego state the controller gets: the truth plus localisation error (x, y, yaw,
    speed; :class:`EgoNoiseSpec`), speed kept >= 0."""

    def __init__(self, spec: EgoNoiseSpec, ts_s: float, seed: int) -> None:
        sig = (
            spec.pos_sigma_m,
            spec.pos_sigma_m,
            math.radians(spec.heading_sigma_deg),
            spec.speed_sigma_mps,
        )
        self.process = GaussMarkov(sig, spec.correlation_s, ts_s, _rng(seed, SRC_EGO, "ego"))

    def __call__(self, ego: EgoState) -> EgoState:
        e = self.process.step()
        return EgoState(
            ego.x + float(e[0]),
            ego.y + float(e[1]),
            ego.psi + float(e[2]),
            max(ego.v + float(e[3]), 0.0),
            ego.ax,
            ego.ay,
        )


# ------------------------------------------------------------------------------ the tracker
def cv_transition(dt_s: float) -> tuple[FloatArray, FloatArray]:
    """F and Q / sigma_a^2 of the constant-velocity model over ``dt_s`` (state [x, y, vx, vy]):
    the discrete white-noise acceleration model (an acceleration of standard deviation
    sigma_a held over the interval): Q = sigma_a^2 [[dt^4/4, dt^3/2], [dt^3/2, dt^2]] per
    axis, so the velocity's standard deviation grows by sigma_a dt."""
    f = np.eye(4)
    f[0, 2] = f[1, 3] = dt_s
    q = np.zeros((4, 4))
    a, b, c = dt_s**4 / 4.0, dt_s**3 / 2.0, dt_s**2
    q[0, 0] = q[1, 1] = a
    q[0, 2] = q[2, 0] = q[1, 3] = q[3, 1] = b
    q[2, 2] = q[3, 3] = c
    return f, q


def measurement_cov(
    z: FloatArray, s_pos: float, s_speed: float, s_head: float, s_floor: float = 0.0
) -> FloatArray:
    """R (4, 4) of a measurement [x, y, vx, vy]: position noise per axis, and the velocity
    noise of speed and heading errors rotated into x/y (first order: along-track s_speed,
    across-track max(v s_head, s_floor), so a slow walker's direction is never taken as
    exact)."""
    r = np.zeros((4, 4))
    r[0, 0] = r[1, 1] = s_pos * s_pos
    v = math.hypot(z[2], z[3])
    phi = math.atan2(z[3], z[2])  # the axis of the measured vector (its sign does not matter)
    c, s = math.cos(phi), math.sin(phi)
    rot = np.array([[c, -s], [s, c]])
    d = np.diag([s_speed * s_speed, max(v * s_head, s_floor) ** 2])
    r[2:, 2:] = rot @ d @ rot.T
    return r


IMM_START = (0.8, 0.2)
"""The IMM's mode probabilities at a track's start (keeping its pace, manoeuvring)."""
IMM_MU_FLOOR = 1e-6
"""The least probability a model keeps (exact measurements can make the other's 0)."""


class TrackBank:
    """Trackers, one per pedestrian id (:class:`TrackerSpec`): an IMM of two
    constant-velocity Kalman filters, or one (``model = "cv"``).

    ``update(measurements)`` takes measurements (any order, any source) and fuses each into
    its pedestrian's track in the order they were taken; one taken before the track's latest
    is dropped (the freshest information wins; counted in ``stale``). ``predict(t)`` gives
    every live track at time ``t`` (mean and covariance), so latency is compensated. The
    state is [x, y, vx, vy]; a track starts at its first measurement's position with its
    velocity (or zero velocity with variance ``vp_max^2`` when the source measures positions
    only)."""

    def __init__(
        self, spec: TrackerSpec, vp_max_mps: float, timeout_s: float = TRACK_TIMEOUT_S
    ) -> None:
        self.spec = spec
        self.timeout_s = timeout_s
        self.vp_max_mps = vp_max_mps
        self.x: dict[str, FloatArray] = {}
        self.p: dict[str, FloatArray] = {}
        self.t: dict[str, float] = {}
        self.z_xy: dict[str, tuple[float, float]] = {}
        """Each track's last measured position [m] (unfiltered)."""
        self.stale = 0
        self.started = 0
        """Tracks started (a pedestrian's first measurement, or its first after a drop)."""
        self._q = spec.accel_sigma_mps2**2
        self.imm = spec.model == "imm"
        self._q_modes = np.array(spec.imm_accel_sigma_mps2) ** 2
        self.modes: dict[str, tuple[FloatArray, FloatArray, FloatArray]] = {}
        """The IMM's per-track model means (2, 4), covariances (2, 4, 4) and probabilities
        (2,); ``x`` and ``p`` hold their combination."""

    def _r(self, m: Measurement) -> FloatArray:
        s = self.spec
        s_v = max(m.sigma_speed_mps, s.min_speed_sigma_mps)
        return measurement_cov(
            m.z, max(m.sigma_pos_m, s.min_pos_sigma_m), s_v, m.sigma_heading_rad, s_v
        )

    def update(self, measurements: Sequence[Measurement]) -> None:
        for m in sorted(measurements, key=lambda m: (m.t_meas_s, m.source, m.pid)):
            self._fuse(m)

    def _fuse(self, m: Measurement) -> None:
        has_vel = not math.isnan(m.z[2])
        t0 = self.t.get(m.pid)
        if t0 is None:
            self.started += 1
            x = np.zeros(4)
            x[:2] = m.z[:2]
            p = np.zeros((4, 4))
            r = self._r(m)
            p[:2, :2] = r[:2, :2]
            if has_vel:
                x[2:] = m.z[2:]
                p[2:, 2:] = r[2:, 2:]
            else:
                p[2, 2] = p[3, 3] = self.vp_max_mps**2
            if self.imm:
                self.modes[m.pid] = (np.stack([x, x]), np.stack([p, p]), np.array(IMM_START))
            self.x[m.pid], self.p[m.pid], self.t[m.pid] = x, p, m.t_meas_s
            self.z_xy[m.pid] = (float(m.z[0]), float(m.z[1]))
            return
        if m.t_meas_s < t0 - TIME_EPS_S:
            self.stale += 1
            return
        if self.imm:
            self._fuse_imm(m, m.t_meas_s - t0, has_vel)
            return
        f, q = cv_transition(m.t_meas_s - t0)
        x = f @ self.x[m.pid]
        p = f @ self.p[m.pid] @ f.T + self._q * q
        r = self._r(m)
        replace = has_vel and self._replaces_velocity(m)
        idx = slice(0, 4) if has_vel and not replace else slice(0, 2)
        h = np.eye(4)[idx]
        s = h @ p @ h.T + r[idx, idx]
        k = np.linalg.solve(s, h @ p).T  # P H' S^-1 (S symmetric)
        x = x + k @ (m.z[idx] - h @ x)
        ikh = np.eye(4) - k @ h
        p = ikh @ p @ ikh.T + k @ r[idx, idx] @ k.T  # Joseph form: stays symmetric PSD
        out_x, out_p = _with_velocity(x, p, m.z, r) if replace else (x, p)
        self.x[m.pid], self.p[m.pid], self.t[m.pid] = out_x, out_p, m.t_meas_s
        self.z_xy[m.pid] = (float(m.z[0]), float(m.z[1]))

    def _fuse_imm(self, m: Measurement, dt: float, has_vel: bool) -> None:
        """One IMM cycle (Blom and Bar-Shalom 1988; Bar-Shalom, Li and Kirubarajan 2001,
        section 11.6): mix the models by the switching probabilities over ``dt``, predict and
        update each with ``m``, reweight by their likelihoods, combine."""
        xs, ps, mu = self.modes[m.pid]
        leave = -np.expm1(-dt / np.array(self.spec.imm_sojourn_s))
        pij = np.array([[1.0 - leave[0], leave[0]], [leave[1], 1.0 - leave[1]]])
        c = pij.T @ mu
        f, q = cv_transition(dt)
        r = self._r(m)
        replace = has_vel and self._replaces_velocity(m)
        idx = slice(0, 4) if has_vel and not replace else slice(0, 2)
        h = np.eye(4)[idx]
        new_x, new_p, like = np.empty((2, 4)), np.empty((2, 4, 4)), np.empty(2)
        for j in range(2):
            w = pij[:, j] * mu / c[j]
            x0, p0 = _combine(xs, ps, w)
            x = f @ x0
            p = f @ p0 @ f.T + self._q_modes[j] * q
            s = h @ p @ h.T + r[idx, idx]
            nu = m.z[idx] - h @ x
            k = np.linalg.solve(s, h @ p).T
            ikh = np.eye(4) - k @ h
            new_x[j] = x + k @ nu
            new_p[j] = ikh @ p @ ikh.T + k @ r[idx, idx] @ k.T
            if replace:
                new_x[j], new_p[j] = _with_velocity(new_x[j], new_p[j], m.z, r)
            d2 = float(nu @ np.linalg.solve(s, nu))
            like[j] = -0.5 * (d2 + np.linalg.slogdet(2 * math.pi * s)[1])  # log-likelihood
        post = np.exp(like - like.max()) * c  # in logs: exact measurements underflow
        # a floor keeps a model alive (two measurements at one time mix with dt = 0)
        mu = np.maximum(post / post.sum(), IMM_MU_FLOOR)
        mu = mu / mu.sum()
        self.modes[m.pid] = (new_x, new_p, mu)
        self.x[m.pid], self.p[m.pid] = _combine(new_x, new_p, mu)
        self.t[m.pid] = m.t_meas_s
        self.z_xy[m.pid] = (float(m.z[0]), float(m.z[1]))

    def _replaces_velocity(self, m: Measurement) -> bool:
        """Whether ``m``'s velocity replaces the track's (:attr:`TrackerSpec.v2x_velocity`)."""
        return m.source == SRC_V2X and self.spec.v2x_velocity == "message"

    def drop(self, pid: str) -> None:
        """Forget one track."""
        del self.x[pid], self.p[pid], self.t[pid], self.z_xy[pid]
        self.modes.pop(pid, None)

    def drop_older_than(self, t_s: float) -> None:
        """Forget tracks whose last measurement is more than ``timeout_s`` before ``t_s``."""
        for pid in [p for p, t in self.t.items() if t_s - t > self.timeout_s + TIME_EPS_S]:
            del self.x[pid], self.p[pid], self.t[pid], self.z_xy[pid]
            self.modes.pop(pid, None)

    def predict(self, t_s: float) -> tuple[list[str], FloatArray, FloatArray, FloatArray]:
        """(ids sorted, means (N, 4) [x, y, vx, vy], covariances (N, 4, 4), ages (N,) [s])
        of every live track at ``t_s``."""
        ids = sorted(self.t)
        n = len(ids)
        xs, ps, ages = np.empty((n, 4)), np.empty((n, 4, 4)), np.empty(n)
        for i, pid in enumerate(ids):
            dt = max(t_s - self.t[pid], 0.0)
            f, q = cv_transition(dt)
            if self.imm:  # each model predicted, combined with the current probabilities
                mx, mp, mu = self.modes[pid]
                px = mx @ f.T
                pp = np.stack([f @ mp[j] @ f.T + self._q_modes[j] * q for j in range(2)])
                xs[i], ps[i] = _combine(px, pp, mu)
            else:
                xs[i] = f @ self.x[pid]
                ps[i] = f @ self.p[pid] @ f.T + self._q * q
            ages[i] = dt
        return ids, xs, ps, ages


def _with_velocity(
    x: FloatArray, p: FloatArray, z: FloatArray, r: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """The state ``x`` (4,) / covariance ``p`` (4, 4) after a position update, with the
    velocity replaced by the measured one ``z[2:]`` and its noise ``r[2:, 2:]`` (independent
    of the position: the cross terms are 0)."""
    x = x.copy()
    x[2:] = z[2:]
    out = np.zeros((4, 4))
    out[:2, :2] = p[:2, :2]
    out[2:, 2:] = r[2:, 2:]
    return x, out


def _combine(xs: FloatArray, ps: FloatArray, w: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The moment-matched mean (4,) and covariance (4, 4) of a mixture of Gaussians (K, 4),
    (K, 4, 4) with weights ``w`` (K,)."""
    x = w @ xs
    d = xs - x
    p = np.einsum("k,kij->ij", w, ps) + np.einsum("k,ki,kj->ij", w, d, d)
    return x, p


def to_model_states(means: FloatArray, vp_max_mps: float) -> FloatArray:
    """Tracker means [x, y, vx, vy] (N, 4) as model states [x, y, phi, vp] (N, 4), the speed
    capped to ``vp_max_mps`` (no state the model calls impossible reaches a controller)."""
    out = np.empty_like(means)
    out[:, 0], out[:, 1] = means[:, 0], means[:, 1]
    out[:, 2] = np.arctan2(means[:, 3], means[:, 2])
    out[:, 3] = np.minimum(np.hypot(means[:, 2], means[:, 3]), vp_max_mps)
    return out


# ------------------------------------------------------------------------ the perceive stage
def true_velocity(obs: Observation) -> FloatArray:
    """(N, 2) true velocity [m/s] of the observed pedestrians: the simulator's heading and
    speed for simulator-driven walkers, the scripted motion (``obs.ped_motion``) otherwise."""
    n = len(obs.ped_ids)
    vel = np.empty((n, 2))
    speed, head = obs.ped_sumo_speed_mps, obs.ped_sumo_heading_rad
    for i, pid in enumerate(obs.ped_ids):
        if speed is not None and head is not None and speed[i] == speed[i]:
            phi, v = float(head[i]), float(speed[i])
        else:
            phi, v = obs.ped_motion(pid)
        vel[i, 0], vel[i, 1] = v * math.cos(phi), v * math.sin(phi)
    return vel


def blocked_lines(
    origin: tuple[float, float], xy: FloatArray, polygons: Sequence[FloatArray]
) -> BoolArray | None:
    """(N,) bool: the segment from ``origin`` to each point of ``xy`` (N, 2) crosses one of
    ``polygons`` (each (k, 2) corners [m]); None when there are none."""
    if not len(polygons) or xy.shape[0] == 0:
        return None
    import shapely

    union = shapely.union_all([shapely.Polygon(p) for p in polygons])
    coords = np.empty((xy.shape[0], 2, 2))
    coords[:, 0, :] = origin
    coords[:, 1, :] = xy
    return np.asarray(shapely.intersects(shapely.linestrings(coords), union), dtype=np.bool_)


class SensedPerceive:
    """The perceive stage with imperfect knowledge (:class:`SensingSpec`): onboard frames and
    V2X messages from the truth, each arriving after its latency, fused by the
    :class:`TrackBank` and predicted to the present; the ego state with localisation error.

    Same interface as :class:`iwb.core.perception.Perceive`: ``__call__(obs) -> Percept``; the
    percept also carries each track's covariance [x, y, vx, vy], its age (time since its last
    measurement) and the perceived ego. ``obstacles``: fixed polygons that block the onboard
    sensor (e.g. parked cars), besides the vehicle footprints in ``obs.vehicles``."""

    def __init__(
        self,
        spec: SensingSpec,
        ts_s: float,
        vp_max_mps: float,
        obstacles: Sequence[Sequence[tuple[float, float]]] = (),
        seed: int | None = None,
    ) -> None:
        self.spec = spec
        self.ts_s = ts_s
        self.vp_max_mps = vp_max_mps
        s = spec.seed if seed is None else seed
        self.onboard = OnboardSensor(spec.onboard, ts_s, s) if spec.onboard else None
        self.v2x = V2XChannel(spec.v2x, ts_s, s) if spec.v2x else None
        self.ego_noise = EgoNoise(spec.ego, ts_s, s) if spec.ego.noisy else None
        self.tracks = TrackBank(spec.tracker, vp_max_mps, spec.timeout_s)
        self._unseen_s = (
            spec.onboard.latency_s + spec.onboard.jitter_s + 1.0 / spec.onboard.rate_hz + ts_s
            if spec.onboard is not None
            else 0.0
        )
        """A track out of view is gone once unmeasured for longer [s] than this: latency,
        jitter, a frame and a step (a pedestrian in view is measured at least that often
        unless hidden or missed)."""
        self.obstacles = [np.asarray(o, dtype=np.float64) for o in obstacles]
        self._pending: list[Measurement] = []
        self._radius: dict[str, float] = {}
        self.delivered = 0
        self.truth = None if spec.tracked else Perceive(vp_max_mps=vp_max_mps)
        """Pedestrians as without sensing when only the ego is imperfect."""

    def frame_due(self, t_s: float) -> bool:
        """Whether the onboard sensor takes a frame at ``t_s`` (the observe stage reads the
        other vehicles' footprints only then)."""
        return self.onboard is not None and round(t_s / self.ts_s) % self.onboard.period_steps == 0

    def __call__(self, obs: Observation) -> Percept:
        if self.truth is not None:
            p = self.truth(obs)
            ego = self.ego_noise(obs.ego) if self.ego_noise is not None else None
            return Percept(p.ped_ids, p.peds, p.ped_radius_m, p.complete, ego=ego)
        step = round(obs.t_s / self.ts_s)
        ids = list(obs.ped_ids)
        for pid, r in zip(ids, obs.ped_radius_m.tolist(), strict=True):
            self._radius[pid] = r
        frame = self.onboard is not None and step % self.onboard.period_steps == 0
        vam = self.v2x is not None and step % self.v2x.check_steps == 0
        new: list[Measurement] = []
        pose = (0.0, 0.0, 0.0)
        if self.onboard is not None:
            pose = self.onboard.mount(obs.ego, obs.sensor_xy)
        if ids and (frame or vam):  # the truth's velocity, only when a source samples it
            vel = true_velocity(obs)
            if frame and self.onboard is not None:
                polys = list(self.obstacles)
                if obs.vehicles is not None:
                    polys.extend(obs.vehicles)
                blocked = blocked_lines((pose[0], pose[1]), obs.ped_xy, polys)
                new += self.onboard.frame(step, obs.t_s, pose, ids, obs.ped_xy, vel, blocked)
            if vam and self.v2x is not None:
                new += self.v2x.messages(step, obs.t_s, obs.sensor_xy, ids, obs.ped_xy, vel)
        self._pending += new
        now = obs.t_s + TIME_EPS_S
        ready = [m for m in self._pending if m.t_avail_s <= now]
        if ready:
            self._pending = [m for m in self._pending if m.t_avail_s > now]
            self.tracks.update(ready)
            self.delivered += len(ready)
        self.tracks.drop_older_than(obs.t_s)
        tids, means, covs, ages = self.tracks.predict(obs.t_s)
        if self.onboard is not None and self.v2x is None and tids:
            # A track whose pedestrian has left the sensor's range or field of view is gone
            # (an unseen pedestrian inside them, e.g. hidden by a parked car, is coasted):
            # its mean out of view and no frame of it for longer than a frame and the
            # latency. Its mean alone is not enough: at the edge of the field of view the
            # measurements still in flight or a noisy mean would start a new track from one
            # measurement every few frames (with its raw noise), which the robust IWB then
            # braked for (a walker standing at the kerb as the car passed).
            out = ~self.onboard.in_view(pose, means[:, :2]) & (ages > self._unseen_s)
            if out.any():
                for i in np.flatnonzero(out).tolist():
                    self.tracks.drop(tids[i])
                tids, means, covs, ages = self.tracks.predict(obs.t_s)
        z_xy = np.array([self.tracks.z_xy[p] for p in tids], dtype=np.float64).reshape(-1, 2)
        radius = np.array([self._radius.get(p, 0.0) for p in tids], dtype=np.float64)
        ego = self.ego_noise(obs.ego) if self.ego_noise is not None else None
        peds = to_model_states(means, self.vp_max_mps)
        return Percept(tids, peds, radius, False, cov=covs, age_s=ages, ego=ego, meas_xy=z_xy)
