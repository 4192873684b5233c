"""Recovery guidance: when the ownship has lost well clear, or every direction is in conflict,
the directions and vertical speeds that regain well clear soonest, or else keep the most
separation.

DAIDALUS (Muñoz et al., DASC 2015, §IV; v2.0.4 ``DaidalusRealBands.compute_recovery_bands``)
computes recovery bands when the corrective bands saturate: it searches, by bisection on a time
B, the earliest B such that some candidate is free of loss of well clear on [B, T] while staying
outside a smaller cylinder (DMOD × ZTHR, shrunk by ``ca_factor`` towards the NMAC cylinder) on
[0, B], adds a stability time and returns the candidates free on [B, T]. For instantaneous
candidates the same idea reads, per candidate x (a direction at the present ground and vertical
speed, or a vertical speed at the present horizontal velocity):

- its **recovery time** e(x): the end of the last loss of well clear within [0, T] along it,
  over every intruder (0 without one; +∞ when a loss lasts to the lookahead);
- the earliest recovery t* = min e(x), sampled on the candidate grid; the **recovery bands**
  are the candidates with e(x) ≤ t* + ``stability_s`` (3 s, DAIDALUS's DO-365B
  ``recovery_stability_time``), found with the edges narrowed as the conflict bands' are;
- when no candidate recovers within the lookahead (t* = +∞), the candidates whose **predicted
  separation** is at least ``separation_fraction`` (0.9, one ``ca_factor`` step of 0.1) of the
  largest: the separation of a candidate is the smallest over intruders and over [0, T] of the
  normalised cylindrical distance max(|s_h(t)|/DMOD, |s_z(t)|/ZTHR) (≥ 1: never inside the
  DMOD × ZTHR cylinder), a convex function of t minimised in closed form (at an end, at either
  part's own minimum, or where the two parts cross).

Unlike DAIDALUS, no cylinder is imposed on [0, B]: the separation is reported instead
(:attr:`Recovery.direction_separation`), and the planner picks within the bands.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from harness.geometry import TWO_PI
from harness.plan.bands.edges import Interval, predicate_bands
from harness.plan.bands.guidance import (
    DIRECTION_STEP_RAD,
    DIRECTION_TOLERANCE_RAD,
    FT_PER_MIN_TO_MPS,
    MAX_VERTICAL_SPEED_MPS,
    as_states,
    direction_velocities,
    vertical_velocities,
)
from harness.plan.bands.volume import (
    DMOD_M,
    HMD_M,
    LOOKAHEAD_S,
    TTHR_S,
    ZTHR_M,
    WellClearVolume,
    loss_interval,
)

FloatArray = NDArray[np.float64]

RECOVERY_STABILITY_S = 3.0  # [s] DAIDALUS DO-365B recovery_stability_time
SEPARATION_FRACTION = 0.9  # of the best separation, when nothing recovers (1 − ca_factor)
VERTICAL_STEP_MPS = 10.0 * FT_PER_MIN_TO_MPS  # [m/s] scan spacing of vertical speeds
VERTICAL_TOLERANCE_MPS = 1e-4  # [m/s] width to which each vertical-speed edge is narrowed


@dataclass(frozen=True)
class Recovery:
    """Recovery bands at one instant (see the module docstring).

    Attributes
    ----------
    direction_rad : list[tuple[float, float]]
        Recovery directions, clockwise from north, sorted disjoint intervals in [0, 2π] [rad].
    direction_recovery_s : float
        When the soonest direction is out of loss for good [s] (+∞: none within the
        lookahead; the directions are then those keeping the most separation).
    direction_separation : float
        The largest predicted normalised separation among the recovery directions [-].
    vertical_speed_mps : list[tuple[float, float]]
        Recovery vertical speeds, sorted disjoint intervals [m/s].
    vertical_recovery_s : float
        As ``direction_recovery_s``, for vertical speeds [s].
    vertical_separation : float
        As ``direction_separation``, for vertical speeds [-].
    """

    direction_rad: list[Interval]
    direction_recovery_s: float
    direction_separation: float
    vertical_speed_mps: list[Interval]
    vertical_recovery_s: float
    vertical_separation: float


def recovery_times_s(
    own_pos_m: FloatArray,
    candidate_vel_mps: FloatArray,
    intruder_pos_m: FloatArray,
    intruder_vel_mps: FloatArray,
    lookahead_s: float,
    volume: WellClearVolume,
) -> FloatArray:
    """e(x): when each candidate velocity is out of every loss of well clear within the
    lookahead [s], shape (K,) (0 without a loss, +∞ when one lasts to the lookahead).

    Parameters
    ----------
    own_pos_m : numpy.ndarray
        Ownship position, ENU [m], shape (3,).
    candidate_vel_mps : numpy.ndarray
        Candidate ownship velocities, ENU [m/s], shape (K, 3).
    intruder_pos_m, intruder_vel_mps : numpy.ndarray
        Intruders' positions [m] and velocities [m/s], ENU, shape (N, 3).
    lookahead_s : float
        T [s].
    volume : WellClearVolume
        The well-clear thresholds.
    """
    rel_p = (intruder_pos_m - own_pos_m)[:, None, :]
    rel_v = intruder_vel_mps[:, None, :] - candidate_vel_mps[None, :, :]
    t_in, t_out = loss_interval(rel_p, rel_v, lookahead_s, volume)
    ends = np.where(t_in < t_out, np.where(t_out >= lookahead_s, np.inf, t_out), 0.0)
    return np.max(ends, axis=0, initial=0.0)


def separations(
    own_pos_m: FloatArray,
    candidate_vel_mps: FloatArray,
    intruder_pos_m: FloatArray,
    intruder_vel_mps: FloatArray,
    lookahead_s: float,
    volume: WellClearVolume,
) -> FloatArray:
    """The smallest normalised cylindrical distance max(|s_h|/DMOD, |s_z|/ZTHR) over [0, T]
    and over intruders of each candidate velocity [-], shape (K,) (+∞ without intruders).

    Parameters are those of :func:`recovery_times_s`.
    """
    rel_v = intruder_vel_mps[:, None, :] - candidate_vel_mps[None, :, :]
    rel_p = np.broadcast_to((intruder_pos_m - own_pos_m)[:, None, :], rel_v.shape)
    d, z = volume.dmod_m, volume.zthr_m
    s, v = rel_p[..., :2] / d, rel_v[..., :2] / d
    sz, vz = rel_p[..., 2] / z, rel_v[..., 2] / z
    ss, sv, vv = (s * s).sum(-1), (s * v).sum(-1), (v * v).sum(-1)
    # max(|s + t v|, |s_z + t v_z|) is convex in t: its minimum over [0, T] is at an end, at
    # the minimum of either part, or where the parts cross (|s + t v|² = (s_z + t v_z)²).
    qa, qb, qc = vv - vz * vz, 2.0 * (sv - sz * vz), ss - sz * sz
    lin = np.abs(qa) <= 1e-12
    disc = np.sqrt(np.maximum(qb * qb - 4.0 * qa * qc, 0.0))
    qa_safe = np.where(lin, 1.0, qa)
    qb_safe = np.where(np.abs(qb) > 0.0, qb, 1.0)
    cross1 = np.where(lin, -qc / qb_safe, (-qb - disc) / (2.0 * qa_safe))
    cross2 = np.where(lin, 0.0, (-qb + disc) / (2.0 * qa_safe))
    times = [
        np.zeros_like(ss),
        np.full_like(ss, lookahead_s),
        np.where(vv > 0.0, -sv / np.where(vv > 0.0, vv, 1.0), 0.0),
        np.where(vz != 0.0, -sz / np.where(vz != 0.0, vz, 1.0), 0.0),
        cross1,
        cross2,
    ]
    best = np.full(ss.shape, np.inf)
    for t in times:
        t = np.clip(np.nan_to_num(t), 0.0, lookahead_s)
        h = np.hypot(s[..., 0] + t * v[..., 0], s[..., 1] + t * v[..., 1])
        best = np.minimum(best, np.maximum(h, np.abs(sz + t * vz)))
    return np.min(best, axis=0, initial=np.inf)


def recovery(
    own_pos_m: ArrayLike,
    own_vel_mps: ArrayLike,
    intruder_pos_m: ArrayLike,
    intruder_vel_mps: ArrayLike,
    *,
    lookahead_s: float = LOOKAHEAD_S,
    dmod_m: float = DMOD_M,
    hmd_m: float = HMD_M,
    zthr_m: float = ZTHR_M,
    tthr_s: float = TTHR_S,
    stability_s: float = RECOVERY_STABILITY_S,
    separation_fraction: float = SEPARATION_FRACTION,
    max_vertical_speed_mps: float = MAX_VERTICAL_SPEED_MPS,
    direction_step_rad: float = DIRECTION_STEP_RAD,
    vertical_step_mps: float = VERTICAL_STEP_MPS,
) -> Recovery:
    """The recovery directions and vertical speeds (module docstring).

    Parameters
    ----------
    own_pos_m, own_vel_mps : array_like
        Ownship position [m] and velocity [m/s], ENU, shape (3,).
    intruder_pos_m, intruder_vel_mps : array_like
        Intruders' positions [m] and velocities [m/s], ENU, shape (N, 3); N may be 0.
    lookahead_s : float
        The lookahead T [s].
    dmod_m, hmd_m, zthr_m, tthr_s : float
        The ``WCV_TAUMOD`` thresholds [m, m, m, s] (DO-365B's by default).
    stability_s : float
        Candidates recovering this much later than the soonest one still count [s].
    separation_fraction : float
        Without a recovery within the lookahead, the fraction of the best separation a
        candidate must keep, in (0, 1].
    max_vertical_speed_mps : float
        The vertical speeds span ± this [m/s].
    direction_step_rad, vertical_step_mps : float
        The scans' spacings [rad, m/s].

    Returns
    -------
    Recovery
        The bands, their recovery times and separations.
    """
    po, vo, pi, vi = as_states(own_pos_m, own_vel_mps, intruder_pos_m, intruder_vel_mps)
    if not (stability_s >= 0.0 and 0.0 < separation_fraction <= 1.0):
        raise ValueError(
            f"need stability_s >= 0 and 0 < separation_fraction <= 1; got {stability_s!r} "
            f"and {separation_fraction!r}"
        )
    volume = WellClearVolume(dmod_m, hmd_m, zthr_m, tthr_s)
    case = _Case(po, pi, vi, lookahead_s, volume, stability_s, separation_fraction)
    directions, d_t, d_sep = case.axis(
        lambda x: direction_velocities(vo, x),
        (0.0, TWO_PI),
        direction_step_rad,
        DIRECTION_TOLERANCE_RAD,
        circular=True,
    )
    vertical, v_t, v_sep = case.axis(
        lambda x: vertical_velocities(vo, x),
        (-max_vertical_speed_mps, max_vertical_speed_mps),
        vertical_step_mps,
        VERTICAL_TOLERANCE_MPS,
        circular=False,
    )
    return Recovery(directions, d_t, d_sep, vertical, v_t, v_sep)


Velocities = Callable[[FloatArray], FloatArray]
"""Candidate values (K,) to candidate ownship velocities, ENU [m/s], shape (K, 3)."""


@dataclass(frozen=True)
class _Case:
    """One instant's recovery problem: the states, lookahead, volume and the two rules."""

    own_pos_m: FloatArray
    intruder_pos_m: FloatArray
    intruder_vel_mps: FloatArray
    lookahead_s: float
    volume: WellClearVolume
    stability_s: float
    separation_fraction: float

    def times(self, velocities: FloatArray) -> FloatArray:
        """e(x) of candidate velocities, shape (K, 3) [s]."""
        p, q = self.intruder_pos_m, self.intruder_vel_mps
        return recovery_times_s(self.own_pos_m, velocities, p, q, self.lookahead_s, self.volume)

    def separation(self, velocities: FloatArray) -> FloatArray:
        """The predicted separations of candidate velocities, shape (K, 3) [-]."""
        p, q = self.intruder_pos_m, self.intruder_vel_mps
        return separations(self.own_pos_m, velocities, p, q, self.lookahead_s, self.volume)

    def axis(
        self,
        velocities: Velocities,
        domain: tuple[float, float],
        step: float,
        tolerance: float,
        circular: bool,
    ) -> tuple[list[Interval], float, float]:
        """The recovery bands of one family of candidates over ``domain``, the recovery time
        [s] and the best separation among them [-]."""
        lo, hi = domain
        n = max(2, math.ceil((hi - lo) / step))
        grid = lo + (hi - lo) * np.arange(n + (0 if circular else 1)) / n
        e = self.times(velocities(grid))
        m = self.separation(velocities(grid))
        t_star = float(np.min(e))
        if math.isfinite(t_star):
            limit = t_star + self.stability_s

            def good(x: FloatArray) -> NDArray[np.bool_]:
                return self.times(velocities(x)) <= limit

            chosen = e <= limit
        else:
            floor = self.separation_fraction * float(np.max(m))

            def good(x: FloatArray) -> NDArray[np.bool_]:
                return self.separation(velocities(x)) >= floor

            chosen = m >= floor
        bands = predicate_bands(good, lo, hi, step, tolerance, circular=circular)
        return bands, t_star, float(np.max(m[chosen]))


__all__ = [
    "RECOVERY_STABILITY_S",
    "SEPARATION_FRACTION",
    "Recovery",
    "recovery",
    "recovery_times_s",
    "separations",
]
