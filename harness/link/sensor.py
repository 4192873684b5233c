"""Sensor model: what an ADS-B receiver would hear of an intruder's true state.

The sensor is the only S&A-side part that reads intruder truth. At a fixed publish rate it
copies each truth state, adds independent zero-mean Gaussian noise to position, velocity and
attitude, drops the sample with a fixed probability, and holds it in a queue for the report
latency before delivering it. Everything is driven by simulation time and one
``numpy.random.Generator``, so the same seed gives the same reports.

Interface
---------
``AdsbSensor(config, rng).step(t_s, truths) -> list[SensedState]``: call once per simulation
step with the truth of every intruder (keyed by ICAO); it returns the samples due for
delivery at ``t_s``, oldest first. Encode each with ``harness.link.adsb.AdsbEncoder``.
A publish instant ``k / rate_hz`` is sampled at the first step at or after it, with the truth
of that step; steps longer than the publish period sample once.
"""

import heapq
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from harness.geometry import wrap_2pi
from harness.link.frames import offset_geodetic
from harness.world.state import AircraftState

_TIME_EPS_S = 1e-9  # [s] slack so publish instants on a step boundary are not missed


@dataclass(frozen=True, slots=True)
class SensorConfig:
    """Noise, latency, loss and rate of the ADS-B sensor model.

    Attributes
    ----------
    pos_sigma_m : float
        Standard deviation of the position noise on each ENU axis [m]. Default 10 m: the
        thesis's 0.01 rad angular noise at a 1 km range, and inside ADS-B NACp 8 (95 % < 93 m).
    vel_sigma_mps : float
        Standard deviation of the velocity noise on each ENU axis [m/s]; default 1.5 (thesis).
    att_sigma_rad : float
        Standard deviation of roll, pitch and heading noise [rad]; default 0.01 (thesis).
        ``ADSB_VEHICLE`` carries no attitude, so it only affects other consumers.
    latency_s : float
        Delay from sampling to delivery [s]; default 0.
    drop_prob : float
        Probability that a sample is lost, 0 … 1; default 0.
    rate_hz : float
        Publish rate [Hz]; default 5.
    """

    pos_sigma_m: float = 10.0
    vel_sigma_mps: float = 1.5
    att_sigma_rad: float = 0.01
    latency_s: float = 0.0
    drop_prob: float = 0.0
    rate_hz: float = 5.0

    def __post_init__(self) -> None:
        for name in ("pos_sigma_m", "vel_sigma_mps", "att_sigma_rad", "latency_s"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"{name} must be >= 0; got {getattr(self, name)!r}")
        if not 0.0 <= self.drop_prob <= 1.0:
            raise ValueError(f"drop_prob must be in [0, 1]; got {self.drop_prob!r}")
        if not self.rate_hz > 0.0:
            raise ValueError(f"rate_hz must be > 0; got {self.rate_hz!r}")

    @property
    def period_s(self) -> float:
        """Publish period [s]."""
        return 1.0 / self.rate_hz


@dataclass(frozen=True, slots=True)
class SensedState:
    """One noisy sample of an intruder, ready to encode.

    Attributes
    ----------
    icao : int
        The intruder's ICAO address (the key it was given under).
    t_sampled_s : float
        Simulation time the truth was sampled [s].
    t_delivered_s : float
        Simulation time the sample is delivered [s] (sampled + latency).
    state : AircraftState
        The noisy state; ``pos_enu_m`` and lat/lon/alt are moved by the same noise (the
        geodetic offset is applied in the intruder's tangent frame; see
        ``harness.link.frames.offset_geodetic`` for the sub-centimetre difference).
    """

    icao: int
    t_sampled_s: float
    t_delivered_s: float
    state: AircraftState


@dataclass(order=True)
class _Queued:
    t_delivered_s: float
    seq: int
    sample: SensedState = field(compare=False)


class AdsbSensor:
    """Samples, corrupts, drops and delays intruder truth states.

    Parameters
    ----------
    config : SensorConfig
        Noise, latency, loss and rate.
    rng : numpy.random.Generator
        The run's random generator (drawn from in ICAO order, so results are reproducible).
    """

    def __init__(self, config: SensorConfig, rng: np.random.Generator) -> None:
        self.config = config
        self._rng = rng
        self._next_publish_s: float | None = None
        self._queue: list[_Queued] = []
        self._seq = 0

    def corrupt(self, truth: AircraftState) -> AircraftState:
        """Return a copy of a truth state with the configured Gaussian noise added (the
        truth itself when every noise is zero: nothing to add, nothing to convert)."""
        c = self.config
        if c.pos_sigma_m == 0.0 and c.vel_sigma_mps == 0.0 and c.att_sigma_rad == 0.0:
            return truth
        d_pos = self._rng.normal(0.0, c.pos_sigma_m, 3) if c.pos_sigma_m > 0 else np.zeros(3)
        d_vel = self._rng.normal(0.0, c.vel_sigma_mps, 3) if c.vel_sigma_mps > 0 else np.zeros(3)
        d_att = self._rng.normal(0.0, c.att_sigma_rad, 3) if c.att_sigma_rad > 0 else np.zeros(3)
        lat, lon, alt = offset_geodetic(truth.lat_deg, truth.lon_deg, truth.alt_msl_m, d_pos)
        roll, pitch, heading = d_att.tolist()
        return replace(
            truth,
            pos_enu_m=np.asarray(truth.pos_enu_m, dtype=np.float64) + d_pos,
            vel_enu_mps=np.asarray(truth.vel_enu_mps, dtype=np.float64) + d_vel,
            lat_deg=lat,
            lon_deg=lon,
            alt_msl_m=alt,
            roll_rad=truth.roll_rad + roll,
            pitch_rad=truth.pitch_rad + pitch,
            heading_rad=wrap_2pi(truth.heading_rad + heading),
        )

    def step(self, t_s: float, truths: Mapping[int, AircraftState]) -> list[SensedState]:
        """Advance the sensor to ``t_s`` and return the samples delivered by then.

        Parameters
        ----------
        t_s : float
            Present simulation time [s].
        truths : Mapping[int, AircraftState]
            True state of each intruder at ``t_s``, keyed by ICAO address.

        Returns
        -------
        list[SensedState]
            Samples with ``t_delivered_s <= t_s``, in delivery order.
        """
        c = self.config
        if self._next_publish_s is None:
            self._next_publish_s = t_s
        if t_s + _TIME_EPS_S >= self._next_publish_s:
            for icao in sorted(truths):
                dropped = c.drop_prob > 0.0 and self._rng.random() < c.drop_prob
                if dropped:
                    continue
                sample = SensedState(
                    icao=icao,
                    t_sampled_s=t_s,
                    t_delivered_s=t_s + c.latency_s,
                    state=self.corrupt(truths[icao]),
                )
                heapq.heappush(self._queue, _Queued(sample.t_delivered_s, self._seq, sample))
                self._seq += 1
            # Next publish instant strictly after t_s on the k / rate grid.
            k = math.floor((t_s + _TIME_EPS_S - self._next_publish_s) / c.period_s) + 1
            self._next_publish_s += k * c.period_s
        out: list[SensedState] = []
        while self._queue and self._queue[0].t_delivered_s <= t_s + _TIME_EPS_S:
            out.append(heapq.heappop(self._queue).sample)
        return out
