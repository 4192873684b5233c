"""Conflicts and the conflict set Col: which tracked intruders threaten the ownship.

A tracked intruder is in conflict when, with τ from eq. (16) and P from eq. (17),

    0 < τ ≤ lookahead_s   and   P(conflict) > P_NA.

The relative state is ownship state against the track (predicted to the ownship's time with
the constant-velocity model if their times differ). σ_r comes from the track covariance
(plus an optional ownship covariance), propagated to τ and projected on the miss direction
(``harness.detect.probability.miss_sigma_m``).

Threat level (values equal MAV_COLLISION_THREAT_LEVEL): a conflict is HIGH when its CPA is
within ``high_threat_tau_s`` (default 35 s, DO-365's τ_mod*), otherwise LOW; intruders that
are not in conflict are NONE and are not put in the set.

Interface
---------
``Detector(DetectorConfig(d_safe_m, p_na, lookahead_s)).detect(own, tracks) -> ConflictSet``,
with ``own`` the ownship's own navigation state and ``tracks`` the perceived intruders
(e.g. ``Tracker.tracks_at(own.t_s)``). Never pass intruder truth here.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from harness.detect.cpa import closest_approach
from harness.detect.probability import (
    conflict_probability,
    conflict_probability_one,
    miss_sigma_m,
    miss_sigma_one,
)
from harness.geometry import tau_from_products_one_s
from harness.tracks.track import Track, frozen_array
from harness.tracks.tracker import transition
from harness.world.state import AircraftState

FEW_TRACKS = 4  # up to this many tracks, assess() works in plain floats, track by track


class ThreatLevel(enum.IntEnum):
    """How serious a conflict is; values equal ``MAV_COLLISION_THREAT_LEVEL``."""

    NONE = 0
    LOW = 1
    HIGH = 2


@dataclass(frozen=True, slots=True)
class Conflict:
    """One predicted conflict with one intruder.

    Attributes
    ----------
    icao : int
        The intruder's ICAO address.
    callsign : str
        The intruder's callsign ("" if unknown).
    t_s : float
        Time the prediction was made [s].
    tau_s : float
        Time to CPA, eq. (16) [s], > 0.
    t_cpa_s : float
        Time of the CPA, ``t_s + tau_s`` [s].
    own_cpa_enu_m : numpy.ndarray
        Predicted ownship position at the CPA [m], shape (3,).
    intruder_cpa_enu_m : numpy.ndarray
        Predicted intruder position at the CPA [m], shape (3,).
    miss_vector_m : numpy.ndarray
        D_m, intruder minus ownship at the CPA, eq. (14) [m], shape (3,).
    miss_distance_m : float
        |D_m| [m].
    horizontal_miss_m : float
        East–north norm of D_m [m].
    vertical_miss_m : float
        |up component of D_m| [m].
    sigma_m : float
        σ_r of the miss distance [m].
    probability : float
        P(conflict), eq. (17).
    threat_level : ThreatLevel
        LOW or HIGH.
    """

    icao: int
    callsign: str
    t_s: float
    tau_s: float
    t_cpa_s: float
    own_cpa_enu_m: np.ndarray
    intruder_cpa_enu_m: np.ndarray
    miss_vector_m: np.ndarray
    miss_distance_m: float
    horizontal_miss_m: float
    vertical_miss_m: float
    sigma_m: float
    probability: float
    threat_level: ThreatLevel


@dataclass(frozen=True, slots=True)
class ConflictSet:
    """The set Col of predicted conflicts at one instant, ordered by time to CPA.

    Attributes
    ----------
    t_s : float
        Time of the prediction [s].
    conflicts : tuple[Conflict, ...]
        The conflicts, soonest CPA first.
    """

    t_s: float
    conflicts: tuple[Conflict, ...]

    def __len__(self) -> int:
        return len(self.conflicts)

    def __iter__(self) -> Iterator[Conflict]:
        return iter(self.conflicts)

    def __bool__(self) -> bool:
        return bool(self.conflicts)

    @property
    def icaos(self) -> tuple[int, ...]:
        """ICAO addresses in conflict, in the set's order."""
        return tuple(c.icao for c in self.conflicts)

    def most_serious(self) -> Conflict | None:
        """Highest threat level, then highest probability, then soonest CPA; None if empty."""
        if not self.conflicts:
            return None
        return max(self.conflicts, key=lambda c: (c.threat_level, c.probability, -c.tau_s))


@dataclass(frozen=True, slots=True)
class DetectorConfig:
    """Conflict-detection thresholds.

    Attributes
    ----------
    d_safe_m : float
        Minimum safe separation D_safe [m]; default 1852 m (1 NM, the thesis's scenarios).
    p_na : float
        Probability of no action P_NA: a conflict needs P > P_NA. The thesis gives no
        number; default 0.1.
    lookahead_s : float
        Longest time to CPA considered [s]; default 120 s.
    high_threat_tau_s : float
        Conflicts with τ ≤ this are HIGH, others LOW [s]; default 35 s.
    """

    d_safe_m: float = 1852.0
    p_na: float = 0.1
    lookahead_s: float = 120.0
    high_threat_tau_s: float = 35.0

    def __post_init__(self) -> None:
        if not self.d_safe_m > 0.0:
            raise ValueError(f"d_safe_m must be > 0; got {self.d_safe_m!r}")
        if not 0.0 <= self.p_na < 1.0:
            raise ValueError(f"p_na must be in [0, 1); got {self.p_na!r}")
        if not self.lookahead_s > 0.0 or not self.high_threat_tau_s >= 0.0:
            raise ValueError(
                f"need lookahead_s > 0 and high_threat_tau_s >= 0; got "
                f"{self.lookahead_s!r}, {self.high_threat_tau_s!r}"
            )


class Detector:
    """Builds the conflict set from the ownship state and the intruder tracks.

    Parameters
    ----------
    config : DetectorConfig | None
        Thresholds; defaults to ``DetectorConfig()``.
    """

    def __init__(self, config: DetectorConfig | None = None) -> None:
        self.config = config if config is not None else DetectorConfig()

    def detect(
        self,
        own: AircraftState,
        tracks: Sequence[Track],
        own_cov: np.ndarray | None = None,
    ) -> ConflictSet:
        """Evaluate every track against the ownship (vectorised) and keep the conflicts.

        Parameters
        ----------
        own : AircraftState
            The ownship's navigation state (its ``t_s``, ``pos_enu_m``, ``vel_enu_mps``).
        tracks : Sequence[Track]
            Perceived intruders. A track at another time is moved to ``own.t_s`` at
            constant velocity (covariance by F only; predict with the tracker to add
            process noise).
        own_cov : numpy.ndarray | None
            Covariance of the ownship's ``[pos, vel]``, shape (6, 6); None for exact.

        Returns
        -------
        ConflictSet
            Conflicts with 0 < τ ≤ lookahead and P > P_NA, soonest first.
        """
        return self.conflict_set(self.assess(own, tracks, own_cov), tracks)

    def conflict_set(self, a: Assessment, tracks: Sequence[Track]) -> ConflictSet:
        """The conflicts of an :meth:`assess` result (``tracks`` in the same order)."""
        c = self.config
        conflicts = []
        for i in (int(k) for k in np.flatnonzero(a.in_conflict)):
            tau = float(a.tau_s[i])
            level = ThreatLevel.HIGH if tau <= c.high_threat_tau_s else ThreatLevel.LOW
            conflicts.append(
                Conflict(
                    icao=tracks[i].icao,
                    callsign=tracks[i].callsign,
                    t_s=a.t_s,
                    tau_s=tau,
                    t_cpa_s=a.t_s + tau,
                    own_cpa_enu_m=frozen_array(a.own_cpa_enu_m[i]),
                    intruder_cpa_enu_m=frozen_array(a.intruder_cpa_enu_m[i]),
                    miss_vector_m=frozen_array(a.miss_vector_m[i]),
                    miss_distance_m=float(a.miss_distance_m[i]),
                    horizontal_miss_m=float(a.horizontal_miss_m[i]),
                    vertical_miss_m=float(a.vertical_miss_m[i]),
                    sigma_m=float(a.sigma_m[i]),
                    probability=float(a.probability[i]),
                    threat_level=level,
                )
            )
        conflicts.sort(key=lambda cf: (cf.tau_s, cf.icao))
        return ConflictSet(t_s=a.t_s, conflicts=tuple(conflicts))

    def assess(
        self,
        own: AircraftState,
        tracks: Sequence[Track],
        own_cov: np.ndarray | None = None,
    ) -> Assessment:
        """Closest approach and probability of conflict for every track (vectorised).

        Same parameters as :meth:`detect`; returns the per-track arrays behind the decision.
        """
        t = float(own.t_s)
        c = self.config
        n = len(tracks)
        if 0 < n <= FEW_TRACKS and own_cov is None:
            return _assess_few(t, own, tracks, c)
        return self.assess_vectorised(own, tracks, own_cov)

    def assess_vectorised(
        self,
        own: AircraftState,
        tracks: Sequence[Track],
        own_cov: np.ndarray | None = None,
    ) -> Assessment:
        """:meth:`assess` over numpy arrays for any number of tracks: the reference the
        few-track path of :meth:`assess` is tested against."""
        t = float(own.t_s)
        c = self.config
        n = len(tracks)
        if n == 0:
            empty = np.zeros(0)
            e3 = np.zeros((0, 3))
            return Assessment(
                t,
                (),
                empty,
                e3,
                empty,
                empty,
                empty,
                empty,
                empty,
                empty,
                np.zeros(0, dtype=bool),
                e3,
                e3,
            )
        dt = np.array([t - tr.t_s for tr in tracks])
        pos = np.stack([tr.pos_enu_m for tr in tracks]) + dt[:, None] * np.stack(
            [tr.vel_enu_mps for tr in tracks]
        )
        vel = np.stack([tr.vel_enu_mps for tr in tracks])
        cov = np.stack([_moved_cov(tr.cov, d) for tr, d in zip(tracks, dt, strict=True)])
        if own_cov is not None:
            cov = cov + np.asarray(own_cov, dtype=np.float64)

        cpa = closest_approach(own.pos_enu_m, own.vel_enu_mps, pos, vel)
        sigma = miss_sigma_m(cov, cpa.tau_s, cpa.miss_vector_m, cpa.rel_vel_mps)
        prob = conflict_probability(cpa.miss_distance_m, sigma, c.d_safe_m)  # eq. (17)
        hit = (cpa.tau_s > 0.0) & (cpa.tau_s <= c.lookahead_s) & (prob > c.p_na)
        own_pos = np.asarray(own.pos_enu_m, dtype=np.float64)
        own_vel = np.asarray(own.vel_enu_mps, dtype=np.float64)
        tau = cpa.tau_s[:, None]
        return Assessment(
            t_s=t,
            icaos=tuple(tr.icao for tr in tracks),
            tau_s=cpa.tau_s,
            miss_vector_m=cpa.miss_vector_m,
            miss_distance_m=cpa.miss_distance_m,
            horizontal_miss_m=cpa.horizontal_miss_m,
            vertical_miss_m=cpa.vertical_miss_m,
            range_m=cpa.range_m,
            sigma_m=sigma,
            probability=prob,
            in_conflict=hit,
            own_cpa_enu_m=own_pos[None, :] + own_vel[None, :] * tau,
            intruder_cpa_enu_m=pos + vel * tau,
        )


@dataclass(frozen=True)
class Assessment:
    """Every track's closest approach and probability of conflict at one instant.

    Attributes
    ----------
    t_s : float
        Time of the assessment [s].
    icaos : tuple[int, ...]
        Track addresses, in the order of the arrays.
    tau_s, miss_distance_m, horizontal_miss_m, vertical_miss_m, range_m, sigma_m, probability
        Shape (N,): eq. (16) τ [s], |D_m| and its parts [m], present range [m], σ_r [m],
        eq. (17) P.
    miss_vector_m : numpy.ndarray
        D_m, shape (N, 3) [m].
    in_conflict : numpy.ndarray
        Shape (N,), bool: 0 < τ ≤ lookahead and P > P_NA.
    own_cpa_enu_m, intruder_cpa_enu_m : numpy.ndarray
        Predicted positions at the CPA, shape (N, 3) [m].
    """

    t_s: float
    icaos: tuple[int, ...]
    tau_s: np.ndarray
    miss_vector_m: np.ndarray
    miss_distance_m: np.ndarray
    horizontal_miss_m: np.ndarray
    vertical_miss_m: np.ndarray
    range_m: np.ndarray
    sigma_m: np.ndarray
    probability: np.ndarray
    in_conflict: np.ndarray
    own_cpa_enu_m: np.ndarray
    intruder_cpa_enu_m: np.ndarray


def _assess_few(
    t: float, own: AircraftState, tracks: Sequence[Track], c: DetectorConfig
) -> Assessment:
    """:meth:`Detector.assess` track by track in plain floats, for a handful of tracks where
    numpy's per-call cost would dominate; the same equations in the same order."""
    ox, oy, oz = own.pos_enu_m.tolist()
    ux, uy, uz = own.vel_enu_mps.tolist()
    rows = []
    for tr in tracks:
        dt = t - tr.t_s
        vx, vy, vz = tr.vel_enu_mps.tolist()
        px, py, pz = tr.pos_enu_m.tolist()
        px, py, pz = px + dt * vx, py + dt * vy, pz + dt * vz
        cov = tr.cov.tolist() if dt == 0.0 else _moved_cov(tr.cov, dt).tolist()
        dx, dy, dz = px - ox, py - oy, pz - oz
        wx, wy, wz = vx - ux, vy - uy, vz - uz
        vv = wx * wx + wy * wy + wz * wz
        dv = dx * wx + dy * wy + dz * wz
        tau = tau_from_products_one_s(dv, vv)  # eq. (16)
        mx, my, mz = wx * tau + dx, wy * tau + dy, wz * tau + dz  # eq. (14)
        h2 = mx * mx + my * my
        miss = math.sqrt(h2 + mz * mz)
        sigma = miss_sigma_one(cov, tau, (mx, my, mz), (wx, wy, wz))
        prob = conflict_probability_one(miss, sigma, c.d_safe_m)  # eq. (17)
        rows.append(
            (
                tau,
                (mx, my, mz),
                miss,
                math.sqrt(h2),
                abs(mz),
                math.sqrt(dx * dx + dy * dy + dz * dz),
                sigma,
                prob,
                0.0 < tau <= c.lookahead_s and prob > c.p_na,
                (ox + ux * tau, oy + uy * tau, oz + uz * tau),
                (px + vx * tau, py + vy * tau, pz + vz * tau),
            )
        )
    cols = list(zip(*rows, strict=True))
    return Assessment(
        t_s=t,
        icaos=tuple(tr.icao for tr in tracks),
        tau_s=np.array(cols[0]),
        miss_vector_m=np.array(cols[1]),
        miss_distance_m=np.array(cols[2]),
        horizontal_miss_m=np.array(cols[3]),
        vertical_miss_m=np.array(cols[4]),
        range_m=np.array(cols[5]),
        sigma_m=np.array(cols[6]),
        probability=np.array(cols[7]),
        in_conflict=np.array(cols[8], dtype=bool),
        own_cpa_enu_m=np.array(cols[9]),
        intruder_cpa_enu_m=np.array(cols[10]),
    )


def _moved_cov(cov: np.ndarray, dt_s: float) -> np.ndarray:
    if dt_s == 0.0:
        return np.asarray(cov, dtype=np.float64)
    f = transition(float(dt_s))
    out: np.ndarray = f @ cov @ f.T
    return out
