"""Constant-velocity Kalman tracker: one track per ICAO, fed by ``AdsbReport``s.

Model (per ENU axis, state ``[p, v]``): white-noise acceleration of spectral density q
[m²/s³], so over a step Δt::

    F = [[1, Δt], [0, 1]],   Q = q [[Δt³/3, Δt²/2], [Δt²/2, Δt]]

with ``q = accel_psd_h_m2ps3`` east and north and ``accel_psd_v_m2ps3`` up. The defaults
(1.0 and 0.1 m²/s³) let a track follow a 3°/s turn at 60 m/s (≈ 3 m/s²) with a lag of a few
metres while still averaging the position noise down.

Measurement: the report's ENU position and velocity, ``z = [p, v]``, with diagonal noise
``R = diag(σ_p², σ_p², σ_p², σ_v², σ_v², σ_v²)`` from the sensor config (or the defaults of
``TrackerConfig``). Components the report flags as invalid (NaN in the report) are left
out of ``H``. The update uses the Joseph form so the covariance stays symmetric positive.

A new ICAO starts a track at its first report (unmeasured components get
``init_pos_sigma_m`` / ``init_vel_sigma_mps``). Reports older than a track's last update
are ignored. A track with no report for ``stale_after_s`` (default 5 s, as ArduPilot
drops ADS-B vehicles) is dropped.

The filter never couples two axes, so :class:`Tracker` runs it as three 2 × 2 filters in
plain floats (``harness.tracks.axis_filter``); :class:`ReferenceTracker` is the same filter
with 6 × 6 numpy matrices, kept as the reference the tests hold it to.

Interface
---------
``Tracker(config).step(t_s, reports) -> list[Track]`` updates with this tick's reports,
drops stale tracks and returns every track predicted to ``t_s`` (sorted by ICAO).
``update``, ``prune`` and ``tracks_at`` are the three parts separately.
"""

import math
from collections.abc import Iterable
from dataclasses import dataclass, replace
from typing import Generic, Protocol, TypeVar

import numpy as np

from harness.link.adsb import AdsbReport
from harness.link.sensor import SensorConfig
from harness.tracks.axis_filter import (
    AXIS_COLS,
    AXIS_ROWS,
    AxisFilter,
    axis_update,
    predict_axes,
)
from harness.tracks.track import Track, frozen_array


@dataclass(frozen=True, slots=True)
class TrackerConfig:
    """Filter tuning and track lifetime.

    Attributes
    ----------
    accel_psd_h_m2ps3 : float
        Horizontal white-acceleration spectral density q [m²/s³].
    accel_psd_v_m2ps3 : float
        Vertical white-acceleration spectral density q [m²/s³].
    pos_sigma_m : float
        Measurement noise of each position component [m].
    vel_sigma_mps : float
        Measurement noise of each velocity component [m/s].
    stale_after_s : float
        A track with no report for longer than this is dropped [s].
    init_pos_sigma_m : float
        Initial σ of a position component the first report did not carry [m].
    init_vel_sigma_mps : float
        Initial σ of a velocity component the first report did not carry [m/s].
    """

    accel_psd_h_m2ps3: float = 1.0
    accel_psd_v_m2ps3: float = 0.1
    pos_sigma_m: float = 10.0
    vel_sigma_mps: float = 1.5
    stale_after_s: float = 5.0
    init_pos_sigma_m: float = 1000.0
    init_vel_sigma_mps: float = 100.0

    def __post_init__(self) -> None:
        for name in (
            "accel_psd_h_m2ps3",
            "accel_psd_v_m2ps3",
            "pos_sigma_m",
            "vel_sigma_mps",
            "stale_after_s",
            "init_pos_sigma_m",
            "init_vel_sigma_mps",
        ):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0; got {getattr(self, name)!r}")

    @classmethod
    def from_sensor(cls, sensor: SensorConfig, **overrides: float) -> "TrackerConfig":
        """Measurement noise taken from a sensor config (a tiny floor keeps R invertible)."""
        base = cls(
            pos_sigma_m=max(sensor.pos_sigma_m, 1e-3),
            vel_sigma_mps=max(sensor.vel_sigma_mps, 1e-3),
        )
        return replace(base, **overrides)


_VEL_INDEX = (np.arange(3), np.arange(3) + 3)  # the position-velocity block of F
# Q's nonzero entries in the order process_noise fills them: per axis (p,p), (p,v), (v,p), (v,v).
_Q_ROWS = np.array([[a, a, a + 3, a + 3] for a in range(3)]).ravel()
_Q_COLS = np.array([[a, a + 3, a, a + 3] for a in range(3)]).ravel()


def transition(dt_s: float) -> np.ndarray:
    """Constant-velocity transition matrix F over Δt [s], shape (6, 6)."""
    f = np.eye(6)
    f[_VEL_INDEX] = dt_s
    return f


def process_noise(dt_s: float, psd_h: float, psd_v: float) -> np.ndarray:
    """White-acceleration process noise Q over Δt [s], shape (6, 6)."""
    values: list[float] = []
    for psd in (psd_h, psd_h, psd_v):
        cross = psd * dt_s**2 / 2.0
        values += (psd * dt_s**3 / 3.0, cross, cross, psd * dt_s)
    q = np.zeros((6, 6))
    q[_Q_ROWS, _Q_COLS] = values
    return q


_EYE6 = np.eye(6)
_EYE6.flags.writeable = False


class _Filter:
    """Mutable filter state of one track."""

    __slots__ = ("callsign", "cov", "icao", "last_update_s", "n_updates", "t_s", "x")

    def __init__(self, icao: int, callsign: str, t_s: float, x: np.ndarray, cov: np.ndarray):
        self.icao = icao
        self.callsign = callsign
        self.t_s = t_s
        self.x = x
        self.cov = cov
        self.last_update_s = t_s
        self.n_updates = 1


class _LiveFilter(Protocol):
    """What the track table asks of a track's filter state."""

    last_update_s: float


FilterT = TypeVar("FilterT", bound=_LiveFilter)


class _TrackTable(Generic[FilterT]):
    """What both trackers keep: their tuning, one filter state per ICAO address, and the
    count of reports older than their track; and what they do alike with them."""

    def __init__(self, config: TrackerConfig | None = None) -> None:
        self.config = config if config is not None else TrackerConfig()
        self._filters: dict[int, FilterT] = {}
        self.n_ignored_old = 0  # reports older than their track, skipped

    def __len__(self) -> int:
        return len(self._filters)

    @property
    def icaos(self) -> list[int]:
        """ICAO addresses with a live track, sorted."""
        return sorted(self._filters)

    def update(self, reports: Iterable[AdsbReport]) -> None:
        """Fold reports into their tracks in time order (new ICAOs start tracks)."""
        raise NotImplementedError

    def tracks_at(self, t_s: float) -> list[Track]:
        """Every track extrapolated (state and covariance) to ``t_s``, sorted by ICAO."""
        raise NotImplementedError

    def prune(self, t_s: float) -> list[int]:
        """Drop tracks with no report for more than ``stale_after_s``; return their ICAOs."""
        stale = [
            icao
            for icao, f in self._filters.items()
            if t_s - f.last_update_s > self.config.stale_after_s
        ]
        for icao in stale:
            del self._filters[icao]
        return sorted(stale)

    def step(self, t_s: float, reports: Iterable[AdsbReport]) -> list[Track]:
        """Update with this tick's reports, drop stale tracks, return tracks at ``t_s``."""
        self.update(reports)
        self.prune(t_s)
        return self.tracks_at(t_s)


class ReferenceTracker(_TrackTable[_Filter]):
    """The constant-velocity Kalman filter written with 6 × 6 numpy matrices: the plain
    reference :class:`Tracker` is tested against (tests/tracks/test_tracker.py).

    Parameters
    ----------
    config : TrackerConfig | None
        Tuning; defaults to ``TrackerConfig()``.
    """

    def __init__(self, config: TrackerConfig | None = None) -> None:
        super().__init__(config)
        c = self.config
        self._r_diag = np.array([c.pos_sigma_m**2] * 3 + [c.vel_sigma_mps**2] * 3)
        self._r_full = np.diag(self._r_diag)

    def _predict(self, f: _Filter, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        dt = t_s - f.t_s
        if dt == 0.0:
            return f.x, f.cov
        big_f = transition(dt)
        q = process_noise(abs(dt), self.config.accel_psd_h_m2ps3, self.config.accel_psd_v_m2ps3)
        return big_f @ f.x, big_f @ f.cov @ big_f.T + q

    def update(self, reports: Iterable[AdsbReport]) -> None:
        """Fold reports into their tracks in time order (new ICAOs start tracks)."""
        for report in sorted(reports, key=lambda r: r.t_s):
            z = np.concatenate([report.pos_enu_m, report.vel_enu_mps]).astype(np.float64)
            rows = np.flatnonzero(np.isfinite(z))
            if rows.size == 0:
                continue
            f = self._filters.get(report.icao)
            if f is None:
                self._start(report, z, rows)
                continue
            if report.t_s < f.t_s:
                self.n_ignored_old += 1
                continue
            x, cov = self._predict(f, report.t_s)
            if rows.size == 6:
                # Every component measured: H = I, and the products with it are dropped (they
                # are exact, so the result is the same to the bit).
                r = self._r_full
                innov = z - x
                gain = np.linalg.solve(cov + r, cov).T  # K = P S⁻¹ (S symmetric)
                i_kh = _EYE6 - gain
            else:
                h = _EYE6[rows]
                r = np.diag(self._r_diag[rows])
                innov = z[rows] - h @ x
                s = h @ cov @ h.T + r
                gain = np.linalg.solve(s, h @ cov).T  # K = P Hᵀ S⁻¹ (S symmetric)
                i_kh = _EYE6 - gain @ h
            f.x = x + gain @ innov
            f.cov = i_kh @ cov @ i_kh.T + gain @ r @ gain.T  # Joseph form
            f.cov = 0.5 * (f.cov + f.cov.T)
            f.t_s = report.t_s
            f.last_update_s = report.t_s
            f.n_updates += 1
            if report.callsign:
                f.callsign = report.callsign

    def _start(self, report: AdsbReport, z: np.ndarray, rows: np.ndarray) -> None:
        c = self.config
        x = np.where(np.isfinite(z), z, 0.0)
        var = np.array([c.init_pos_sigma_m**2] * 3 + [c.init_vel_sigma_mps**2] * 3)
        var[rows] = self._r_diag[rows]
        self._filters[report.icao] = _Filter(
            report.icao, report.callsign, report.t_s, x, np.diag(var)
        )

    def tracks_at(self, t_s: float) -> list[Track]:
        """Every track extrapolated (state and covariance) to ``t_s``, sorted by ICAO."""
        out = []
        for icao in sorted(self._filters):
            f = self._filters[icao]
            x, cov = self._predict(f, t_s)
            out.append(
                Track(
                    icao=icao,
                    callsign=f.callsign,
                    t_s=float(t_s),
                    pos_enu_m=frozen_array(x[:3]),
                    vel_enu_mps=frozen_array(x[3:]),
                    cov=frozen_array(cov),
                    last_update_s=f.last_update_s,
                    n_updates=f.n_updates,
                )
            )
        return out


class Tracker(_TrackTable[AxisFilter]):
    """Keeps one constant-velocity Kalman track per ICAO address.

    The filter of :class:`ReferenceTracker`, run axis by axis in plain floats (the
    per-tick cost of numpy's 6 × 6 products and solve is most of a sense tick's tracking).

    Parameters
    ----------
    config : TrackerConfig | None
        Tuning; defaults to ``TrackerConfig()``.
    """

    def __init__(self, config: TrackerConfig | None = None) -> None:
        super().__init__(config)
        c = self.config
        self._psd = (c.accel_psd_h_m2ps3, c.accel_psd_h_m2ps3, c.accel_psd_v_m2ps3)
        self._r_p, self._r_v = c.pos_sigma_m**2, c.vel_sigma_mps**2

    def update(self, reports: Iterable[AdsbReport]) -> None:
        """Fold reports into their tracks in time order (new ICAOs start tracks)."""
        for report in sorted(reports, key=lambda r: r.t_s):
            z = report.pos_enu_m.tolist() + report.vel_enu_mps.tolist()
            seen = [math.isfinite(v) for v in z]
            if not any(seen):
                continue
            f = self._filters.get(report.icao)
            if f is None:
                self._start_axes(report, z, seen)
                continue
            if report.t_s < f.t_s:
                self.n_ignored_old += 1
                continue
            x, blocks = predict_axes(f, report.t_s, self._psd)
            new_x = list(x)
            new_blocks = []
            for k in range(3):
                p, v, block = x[k], x[k + 3], blocks[k]
                zp = z[k] if seen[k] else None
                zv = z[k + 3] if seen[k + 3] else None
                p, v, block = axis_update(p, v, block, zp, zv, self._r_p, self._r_v)
                new_x[k], new_x[k + 3] = p, v
                new_blocks.append(block)
            f.x, f.blocks = new_x, new_blocks
            f.t_s = report.t_s
            f.last_update_s = report.t_s
            f.n_updates += 1
            if report.callsign:
                f.callsign = report.callsign

    def _start_axes(self, report: AdsbReport, z: list[float], seen: list[bool]) -> None:
        c = self.config
        x = [v if ok else 0.0 for v, ok in zip(z, seen, strict=True)]
        var_p = [self._r_p if seen[k] else c.init_pos_sigma_m**2 for k in range(3)]
        var_v = [self._r_v if seen[k + 3] else c.init_vel_sigma_mps**2 for k in range(3)]
        blocks = [(var_p[k], 0.0, var_v[k]) for k in range(3)]
        self._filters[report.icao] = AxisFilter(report.icao, report.callsign, report.t_s, x, blocks)

    def tracks_at(self, t_s: float) -> list[Track]:
        """Every track extrapolated (state and covariance) to ``t_s``, sorted by ICAO."""
        out = []
        for icao in sorted(self._filters):
            f = self._filters[icao]
            x, blocks = predict_axes(f, t_s, self._psd)
            (a0, b0, c0), (a1, b1, c1), (a2, b2, c2) = blocks
            cov = np.zeros((6, 6))
            cov[AXIS_ROWS, AXIS_COLS] = (a0, a1, a2, b0, b1, b2, b0, b1, b2, c0, c1, c2)
            pos, vel = np.array(x[:3]), np.array(x[3:])
            for arr in (pos, vel, cov):
                arr.flags.writeable = False
            out.append(
                Track(
                    icao=icao,
                    callsign=f.callsign,
                    t_s=float(t_s),
                    pos_enu_m=pos,
                    vel_enu_mps=vel,
                    cov=cov,
                    last_update_s=f.last_update_s,
                    n_updates=f.n_updates,
                )
            )
        return out
