"""Instantaneous DAA guidance bands (DO-365B, DAIDALUS): the directions and vertical speeds
that would lose well clear with an intruder within the lookahead.

A candidate manoeuvre is flown *at once* from the present position (instantaneous bands,
DAIDALUS with zero turn rate, bank angle and vertical acceleration) and kept straight; it is in
conflict when, with any intruder flying on at its present velocity, the time interval of loss
of well clear (:mod:`harness.plan.bands.volume`) has positive length within [0, lookahead]:

- **direction bands**: ground-track directions θ, clockwise from north, at the present ground
  speed g and vertical speed, the candidate velocity (g sin θ, g cos θ, v_z). They are found
  by a scan at ``direction_step_rad`` (0.25°) and the bisection of every edge to
  ``direction_tolerance_rad`` (10⁻⁵ rad, 0.0006°) (:mod:`harness.plan.bands.edges`), vectorised over
  intruders and directions. A band across north is split in two, ``(lo, 2π)`` and ``(0, hi)``.
- **vertical-speed bands**: vertical speeds within ±``max_vertical_speed_mps`` (6000 ft/min) at
  the present horizontal velocity, in closed form. The horizontal velocity being fixed, each
  intruder's horizontal interval of violation cut to the lookahead, (a, b), is fixed too, and
  the vertical speeds w = v_z,i − v_z,o for which some t ∈ (a, b) has |s_z + t w| < ZTHR form
  the union over t of ((−ZTHR − s_z)/t, (ZTHR − s_z)/t): one open interval whose ends are at
  t → a or t = b (both ends are monotonic in t). The own vertical speeds in conflict are
  (v_z,i − w_hi, v_z,i − w_lo), merged over intruders and cut to the range.

Choices where the sources leave room (compared against DAIDALUS v2.0.4 in
``tests/plan/bands/test_bands_daidalus.py``):

- DAIDALUS steps its candidates by ``step_hdir`` and ``step_vs`` from the present value and
  reports the last green step as an edge, so its red bands are wider by up to one step; here
  the edges are those of the continuous definition.
- DAIDALUS flies the direction candidates at max(ground speed, ``min_airspeed``); here the
  present ground speed is kept (a hovering ownship has no direction bands but all or none).
- In wind, DAIDALUS works in the air mass (its direction is the heading at the airspeed);
  these bands are ground tracks at the ground speed. Given air-relative velocities (wind
  subtracted from every aircraft), :func:`compute` returns DAIDALUS's heading bands.
- A loss that only grazes the volume, or starts exactly at the lookahead, is no conflict
  (positive length, as DAIDALUS's ``LossData.conflict``).
- No hysteresis, persistence or M-of-N is applied: each call is one instant.
"""

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from harness.geometry import TWO_PI, wrap_2pi
from harness.plan.bands.edges import Interval, Predicate, contains, merge, predicate_bands
from harness.plan.bands.volume import (
    DMOD_M,
    HMD_M,
    LOOKAHEAD_S,
    TTHR_S,
    ZTHR_M,
    WellClearVolume,
    horizontal_interval,
    loss_interval,
    vertical_interval,
)
from harness.units import FT_TO_M

FloatArray = NDArray[np.float64]

FT_PER_MIN_TO_MPS = FT_TO_M / 60.0  # [m/s per ft/min] (harness.units has no ft/min)
MAX_VERTICAL_SPEED_MPS = 6000.0 * FT_PER_MIN_TO_MPS  # [m/s] DO-365 vertical-speed band range
DIRECTION_STEP_RAD = math.radians(0.25)  # [rad] scan spacing of the direction bands
DIRECTION_TOLERANCE_RAD = 1e-5  # [rad] width to which each direction edge is narrowed


@dataclass(frozen=True)
class Bands:
    """Instantaneous conflict bands at one instant (see the module docstring).

    Attributes
    ----------
    direction_rad : list[tuple[float, float]]
        Ground-track directions in conflict, clockwise from north, sorted disjoint
        intervals within [0, 2π] [rad]; a band across north is two, ``(lo, 2π)`` and ``(0, hi)``.
    vertical_speed_mps : list[tuple[float, float]]
        Vertical speeds in conflict, sorted disjoint intervals within ±the range [m/s].
    loss_s : list[tuple[float, float] | None]
        For each intruder, in input order, the time interval of loss of well clear along the
        present velocities within the lookahead [s], None when there is none.
    """

    direction_rad: list[Interval]
    vertical_speed_mps: list[Interval]
    loss_s: list[Interval | None]

    def direction_in_conflict(self, direction_rad: float) -> bool:
        """Whether a ground-track direction [rad] (any angle) is in a band."""
        return contains(self.direction_rad, wrap_2pi(float(direction_rad)))

    def vertical_speed_in_conflict(self, vertical_speed_mps: float) -> bool:
        """Whether a vertical speed [m/s] is in a band."""
        return contains(self.vertical_speed_mps, vertical_speed_mps)

    @property
    def every_direction(self) -> bool:
        """Every direction is in conflict."""
        return self.direction_rad == [(0.0, TWO_PI)]

    @property
    def in_loss(self) -> bool:
        """Already in loss of well clear with some intruder (its loss interval starts now)."""
        return any(loss is not None and loss[0] <= 0.0 for loss in self.loss_s)


def as_states(
    own_pos_m: ArrayLike,
    own_vel_mps: ArrayLike,
    intruder_pos_m: ArrayLike,
    intruder_vel_mps: ArrayLike,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The four state arrays checked and shaped (3,), (3,), (N, 3), (N, 3).

    Raises
    ------
    ValueError
        Arrays of other shapes (an empty intruder array of any shape is N = 0).
    """
    po = np.asarray(own_pos_m, dtype=float)
    vo = np.asarray(own_vel_mps, dtype=float)
    pi = np.asarray(intruder_pos_m, dtype=float)
    vi = np.asarray(intruder_vel_mps, dtype=float)
    pi = pi.reshape(0, 3) if pi.size == 0 else pi
    vi = vi.reshape(0, 3) if vi.size == 0 else vi
    if po.shape != (3,) or vo.shape != (3,):
        raise ValueError(
            f"the ownship's position and velocity must have shape (3,); got {po.shape} and "
            f"{vo.shape}"
        )
    if pi.ndim != 2 or pi.shape[1] != 3 or vi.shape != pi.shape:
        raise ValueError(
            f"the intruders' positions and velocities must both have shape (N, 3); got "
            f"{pi.shape} and {vi.shape}"
        )
    return po, vo, pi, vi


def conflicts(
    own_pos_m: FloatArray,
    candidate_vel_mps: FloatArray,
    intruder_pos_m: FloatArray,
    intruder_vel_mps: FloatArray,
    lookahead_s: float,
    volume: WellClearVolume,
) -> NDArray[np.bool_]:
    """Which candidate ownship velocities lose well clear with any intruder within the
    lookahead: the definition the bands are the edges of.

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

    Returns
    -------
    numpy.ndarray of bool
        Shape (K,).
    """
    rel_p = (intruder_pos_m - own_pos_m)[:, None, :]
    rel_v = intruder_vel_mps[:, None, :] - candidate_vel_mps[None, :, :]
    t_in, t_out = loss_interval(rel_p, rel_v, lookahead_s, volume)
    return np.asarray(np.any(t_in < t_out, axis=0))


def direction_velocities(own_vel_mps: FloatArray, direction_rad: FloatArray) -> FloatArray:
    """Ownship velocities flying ground-track directions [rad] at the present ground speed
    and vertical speed, ENU [m/s], shape (K, 3)."""
    g = math.hypot(float(own_vel_mps[0]), float(own_vel_mps[1]))
    d = np.asarray(direction_rad, dtype=float)
    return np.stack([g * np.sin(d), g * np.cos(d), np.full_like(d, own_vel_mps[2])], axis=-1)


def vertical_velocities(own_vel_mps: FloatArray, vertical_speed_mps: FloatArray) -> FloatArray:
    """Ownship velocities at the present horizontal velocity and vertical speeds [m/s], ENU
    [m/s], shape (K, 3)."""
    vz = np.asarray(vertical_speed_mps, dtype=float)
    return np.stack([np.full_like(vz, own_vel_mps[0]), np.full_like(vz, own_vel_mps[1]), vz], -1)


def _direction_predicate(
    po: FloatArray,
    vo: FloatArray,
    pi: FloatArray,
    vi: FloatArray,
    lookahead_s: float,
    volume: WellClearVolume,
) -> Predicate:
    """:func:`conflicts` of the direction candidates, with the vertical intervals (the same
    for every direction) computed once."""
    rel = pi - po
    z_in, z_out = vertical_interval(rel[:, 2], vi[:, 2] - vo[2], volume.zthr_m)
    lo = np.maximum(z_in, 0.0)
    hi = np.minimum(z_out, lookahead_s)
    keep = lo < hi
    s = rel[keep, None, :2]
    v_i = vi[keep, None, :2]
    lo, hi = lo[keep, None], hi[keep, None]
    g = math.hypot(float(vo[0]), float(vo[1]))

    def in_conflict(direction: FloatArray) -> NDArray[np.bool_]:
        v_o = g * np.stack([np.sin(direction), np.cos(direction)], axis=-1)
        h_in, h_out = horizontal_interval(s, v_i - v_o[None, :, :], volume)
        return np.asarray(np.any(np.maximum(h_in, lo) < np.minimum(h_out, hi), axis=0))

    return in_conflict


def _vertical_bands(
    po: FloatArray,
    vo: FloatArray,
    pi: FloatArray,
    vi: FloatArray,
    lookahead_s: float,
    volume: WellClearVolume,
    max_vs_mps: float,
) -> list[Interval]:
    """The vertical-speed bands in closed form (module docstring)."""
    rel = pi - po
    h_in, h_out = horizontal_interval(rel[:, :2], vi[:, :2] - vo[None, :2], volume)
    a = np.maximum(h_in, 0.0)
    b = np.minimum(h_out, lookahead_s)
    keep = a < b
    a, b, sz, vzi = a[keep], b[keep], rel[keep, 2], vi[keep, 2]
    z = volume.zthr_m
    w_lo = np.minimum(_over(-z - sz, a), _over(-z - sz, b))
    w_hi = np.maximum(_over(z - sz, a), _over(z - sz, b))
    out = []
    for lo, hi in zip((vzi - w_hi).tolist(), (vzi - w_lo).tolist(), strict=True):
        lo, hi = max(lo, -max_vs_mps), min(hi, max_vs_mps)
        if lo < hi:
            out.append((lo, hi))
    return merge(out)


def _over(c: FloatArray, t: FloatArray) -> FloatArray:
    """c / t for t ≥ 0, with its limit as t → 0⁺ (±∞, or 0 for c = 0)."""
    limit = np.where(c > 0.0, np.inf, np.where(c < 0.0, -np.inf, 0.0))
    return np.where(t > 0.0, c / np.where(t > 0.0, t, 1.0), limit)


def compute(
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
    max_vertical_speed_mps: float = MAX_VERTICAL_SPEED_MPS,
    direction_step_rad: float = DIRECTION_STEP_RAD,
    direction_tolerance_rad: float = DIRECTION_TOLERANCE_RAD,
) -> Bands:
    """The instantaneous direction and vertical-speed conflict bands.

    Parameters
    ----------
    own_pos_m, own_vel_mps : array_like
        Ownship position [m] and velocity [m/s], ENU (x east, y north, z up), shape (3,).
    intruder_pos_m, intruder_vel_mps : array_like
        Intruders' positions [m] and velocities [m/s], ENU, shape (N, 3); N may be 0.
    lookahead_s : float
        The lookahead T [s] (> 0).
    dmod_m, hmd_m, zthr_m, tthr_s : float
        The ``WCV_TAUMOD`` thresholds DMOD [m], HMD* [m], ZTHR [m] and TTHR [s]; the defaults
        are DO-365B's (0.66 NM, 0.66 NM, 450 ft, 35 s). A small-UAS well clear is 2000 ft,
        2000 ft, 250 ft, 0 s.
    max_vertical_speed_mps : float
        The vertical-speed bands span ± this [m/s] (6000 ft/min).
    direction_step_rad, direction_tolerance_rad : float
        The direction scan's spacing and the width each edge is bisected to [rad].

    Returns
    -------
    Bands
        The bands and each intruder's loss interval along the present velocities.

    Raises
    ------
    ValueError
        Arrays of other shapes, or thresholds out of range.
    """
    po, vo, pi, vi = as_states(own_pos_m, own_vel_mps, intruder_pos_m, intruder_vel_mps)
    if not lookahead_s > 0.0 or not max_vertical_speed_mps > 0.0:
        raise ValueError(
            f"lookahead_s and max_vertical_speed_mps must be > 0; got {lookahead_s!r} and "
            f"{max_vertical_speed_mps!r}"
        )
    volume = WellClearVolume(dmod_m, hmd_m, zthr_m, tthr_s)
    t_in, t_out = loss_interval(pi - po, vi - vo, lookahead_s, volume)
    loss = [(a, b) if a < b else None for a, b in zip(t_in.tolist(), t_out.tolist(), strict=True)]
    near = _may_conflict(po, vo, pi, vi, lookahead_s, volume, max_vertical_speed_mps)
    if not near.any():
        return Bands([], [], loss)
    pi, vi = pi[near], vi[near]

    direction = predicate_bands(
        _direction_predicate(po, vo, pi, vi, lookahead_s, volume),
        0.0,
        TWO_PI,
        direction_step_rad,
        direction_tolerance_rad,
        circular=True,
    )
    vertical = _vertical_bands(po, vo, pi, vi, lookahead_s, volume, max_vertical_speed_mps)
    return Bands(direction, vertical, loss)


def _may_conflict(
    po: FloatArray,
    vo: FloatArray,
    pi: FloatArray,
    vi: FloatArray,
    lookahead_s: float,
    volume: WellClearVolume,
    max_vs_mps: float,
) -> NDArray[np.bool_]:
    """Intruders that some candidate could meet within the lookahead (a cheap bound that
    skips the scan for distant traffic): closing at c, the sum of the two speeds, the range
    r(t) ≥ |s| − c t, and a violation needs r ≤ DMOD + TTHR c (from τ_mod ≤ TTHR with
    r ṙ ≥ −r c); vertically |s_z(t)| ≥ |s_z| − c_z t ≤ ZTHR."""
    rel = pi - po
    horizontal = np.hypot(rel[:, 0], rel[:, 1])
    closing_h = np.hypot(vi[:, 0], vi[:, 1]) + math.hypot(float(vo[0]), float(vo[1]))
    closing_z = np.abs(vi[:, 2]) + max(abs(float(vo[2])), max_vs_mps)
    reach_h = horizontal - closing_h * (lookahead_s + volume.tthr_s) <= volume.dmod_m
    reach_z = np.abs(rel[:, 2]) - closing_z * lookahead_s <= volume.zthr_m
    return np.asarray(reach_h & reach_z)


__all__ = [
    "DIRECTION_STEP_RAD",
    "DIRECTION_TOLERANCE_RAD",
    "FT_PER_MIN_TO_MPS",
    "MAX_VERTICAL_SPEED_MPS",
    "Bands",
    "as_states",
    "compute",
    "conflicts",
    "direction_velocities",
    "vertical_velocities",
]
