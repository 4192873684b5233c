"""DAIDALUS's ``WCV_TAUMOD`` well-clear volume and its time interval of violation along straight
relative trajectories, vectorised over any number of pairs and candidate velocities.

Sources: C. Muñoz, A. Narkawicz, G. Hagen, J. Upchurch, A. Dutle, M. Consiglio, J. Chamberlain,
"DAIDALUS: Detect and Avoid Alerting Logic for Unmanned Systems", 34th DASC (2015), §III; RTCA
DO-365B (2021), Appendix C (the DAA well clear) and its corrective alerting thresholds; NASA's
reference implementation (github.com/nasa/daidalus, v2.0.4, ``WCV_tvar``, ``WCV_TAUMOD``,
``WCV_TCOA``), which this module was read against, not copied from.

With ``s`` and ``v`` the horizontal relative position and velocity of a pair (the sign convention
is immaterial: every test below is invariant under s, v → −s, −v) and ``s_z``, ``v_z`` the
vertical ones, the pair is in **violation at time t** of its straight-line trajectory when

- horizontally (``WCV_tvar.horizontal_WCV``): |s(t)| ≤ DMOD, or HMD ≤ HMD* and
  0 ≤ τ_mod(t) ≤ TTHR, with τ_mod(t) = (DMOD² − |s(t)|²) / (s(t)·v) while closing
  (s(t)·v < 0; undefined otherwise) and HMD the miss distance of the line s + t v;
- vertically, with TCOA = 0 (``WCV_TCOA``): |s_z(t)| ≤ ZTHR.

Because the motion is straight, each of the two is an *interval* of time (DAIDALUS's
``horizontal_WCV_interval`` and ``vertical_WCV_interval``), computed in closed form here:

- the disc part is where |s + t v|² ≤ DMOD², a quadratic;
- τ_mod ≤ TTHR while closing is q(t) = |s(t)|² + TTHR s(t)·v − DMOD² ≤ 0, a quadratic whose
  smaller root is the entry time; it holds only before the closest approach t_cpa = −s·v/|v|².
  When HMD ≤ DMOD, q(t_cpa) = HMD² − DMOD² ≤ 0, so the τ_mod part runs from the entry into the
  disc, and the horizontal interval is [entry, exit of the disc], DAIDALUS's result. When
  DMOD < HMD ≤ HMD* (only possible with HMD* > DMOD) the τ_mod part is [r₁, r₂], both roots
  before t_cpa. Either way the union is one interval;
- the vertical interval is where |s_z + t v_z| ≤ ZTHR.

The **time interval of loss** is their intersection, cut to [0, T] for a lookahead T; the pair
is **in conflict** within the lookahead when that interval has positive length (DAIDALUS's
``LossData.conflict``: time in < time out), so a trajectory that only grazes the volume, or
meets it exactly at T, is not in conflict. Empty intervals are (+∞, −∞).

DO-365B's corrective (DWC) thresholds are DMOD = HMD* = 0.66 NM, ZTHR = 450 ft, TTHR = 35 s,
TCOA = 0 (the defaults below; ``harness.metrics.wellclear`` holds the DO-365 *metric* table of
4000 ft instead). A small-UAS well clear (2000 ft, 250 ft, no τ) is :data:`SMALL_UAS`.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from harness.geometry import REL_SPEED_EPS_M2PS2
from harness.units import FT_TO_M, NMI_TO_M

FloatArray = NDArray[np.float64]

DMOD_M = 0.66 * NMI_TO_M  # [m] DO-365B DWC DMOD, 0.66 NM
HMD_M = 0.66 * NMI_TO_M  # [m] DO-365B DWC HMD*, 0.66 NM
ZTHR_M = 450.0 * FT_TO_M  # [m] DO-365B DWC ZTHR, 450 ft
TTHR_S = 35.0  # [s] DO-365B DWC τ_mod threshold TTHR
LOOKAHEAD_S = 60.0  # [s] the bands' default lookahead
VERTICAL_RATE_EPS_MPS = 1e-9  # [m/s] below this |v_z| the altitudes are treated as parallel


@dataclass(frozen=True)
class WellClearVolume:
    """The thresholds of a ``WCV_TAUMOD`` well-clear volume with TCOA = 0.

    Attributes
    ----------
    dmod_m : float
        DMOD, the distance modification of τ_mod and the radius of the disc [m].
    hmd_m : float
        HMD*, the largest horizontal miss distance of the τ_mod test [m].
    zthr_m : float
        ZTHR, the vertical threshold [m].
    tthr_s : float
        TTHR, the τ_mod threshold [s] (0: the disc alone).
    """

    dmod_m: float = DMOD_M
    hmd_m: float = HMD_M
    zthr_m: float = ZTHR_M
    tthr_s: float = TTHR_S

    def __post_init__(self) -> None:
        if not (self.dmod_m > 0.0 and self.hmd_m > 0.0 and self.zthr_m > 0.0):
            raise ValueError(
                f"DMOD, HMD* and ZTHR must be > 0 m; got {self.dmod_m!r}, {self.hmd_m!r}, "
                f"{self.zthr_m!r}"
            )
        if not self.tthr_s >= 0.0:
            raise ValueError(f"TTHR must be >= 0 s; got {self.tthr_s!r}")


DO_365B = WellClearVolume()
"""DO-365B's corrective well clear: 0.66 NM, 0.66 NM, 450 ft, 35 s."""

SMALL_UAS = WellClearVolume(2000.0 * FT_TO_M, 2000.0 * FT_TO_M, 250.0 * FT_TO_M, 0.0)
"""A small-UAS well clear: 2000 ft horizontally, 250 ft vertically, no τ_mod."""


def horizontal_interval(
    s_m: FloatArray, v_mps: FloatArray, volume: WellClearVolume = DO_365B
) -> tuple[FloatArray, FloatArray]:
    """The time interval of horizontal violation of straight relative trajectories.

    Parameters
    ----------
    s_m : numpy.ndarray
        Horizontal relative position (east, north) [m], shape (..., 2).
    v_mps : numpy.ndarray
        Horizontal relative velocity [m/s], shape (..., 2) (broadcast against ``s_m``).
    volume : WellClearVolume
        The thresholds.

    Returns
    -------
    tuple of numpy.ndarray
        Time in and time out [s], unbounded (±∞ for a pair that stays inside the disc; (+∞, −∞)
        for none), of the broadcast shape without its last axis.
    """
    sx, sy = s_m[..., 0], s_m[..., 1]
    vx, vy = v_mps[..., 0], v_mps[..., 1]
    a = vx * vx + vy * vy
    b = sx * vx + sy * vy
    cross = sx * vy - sy * vx  # |s × v| = HMD |v|: no cancellation between |s|²|v|² and (s·v)²
    d2 = volume.dmod_m**2
    moving = a > REL_SPEED_EPS_M2PS2
    a_safe = np.where(moving, a, 1.0)
    disc = a * d2 - cross * cross  # (s·v)² − |v|²(|s|² − DMOD²)
    root = np.sqrt(np.maximum(disc, 0.0))
    in_disc = moving & (disc >= 0.0)
    t_in = np.where(in_disc, (-b - root) / a_safe, np.inf)
    t_out = np.where(in_disc, (-b + root) / a_safe, -np.inf)
    # Co-moving: inside the disc for ever, or never.
    still = ~moving & (sx * sx + sy * sy <= d2)
    t_in = np.where(still, -np.inf, t_in)
    t_out = np.where(still, np.inf, t_out)
    if volume.tthr_s > 0.0:
        # q(t) = a t² + (2b + TTHR a) t + (|s|² + TTHR b − DMOD²) ≤ 0, before t_cpa.
        tt = volume.tthr_s
        t_cpa = -b / a_safe
        qb = 2.0 * b + tt * a
        qdisc = tt * tt * a * a + 4.0 * disc
        qroot = np.sqrt(np.maximum(qdisc, 0.0))
        r1 = (-qb - qroot) / (2.0 * a_safe)
        r2 = np.minimum((-qb + qroot) / (2.0 * a_safe), t_cpa)
        within_hmd = cross * cross <= volume.hmd_m**2 * a  # HMD ≤ HMD*
        tau = moving & (qdisc >= 0.0) & within_hmd & (r1 < t_cpa)
        t_in = np.where(tau, np.minimum(t_in, r1), t_in)
        t_out = np.where(tau, np.maximum(t_out, r2), t_out)
    return t_in, t_out


def vertical_interval(
    sz_m: FloatArray, vz_mps: FloatArray, zthr_m: float = ZTHR_M
) -> tuple[FloatArray, FloatArray]:
    """The time interval on which straight relative trajectories are within ZTHR vertically
    (``WCV_TCOA`` with TCOA = 0).

    Parameters
    ----------
    sz_m : numpy.ndarray
        Relative height [m], any shape.
    vz_mps : numpy.ndarray
        Relative vertical speed [m/s], broadcast against ``sz_m``.
    zthr_m : float
        ZTHR [m].

    Returns
    -------
    tuple of numpy.ndarray
        Time in and time out [s], unbounded, of the broadcast shape ((+∞, −∞) for none).
    """
    sz, vz = np.broadcast_arrays(np.asarray(sz_m, float), np.asarray(vz_mps, float))
    moving = np.abs(vz) > VERTICAL_RATE_EPS_MPS
    vz_safe = np.where(moving, vz, 1.0)
    t1 = (-zthr_m - sz) / vz_safe
    t2 = (zthr_m - sz) / vz_safe
    inside = np.abs(sz) <= zthr_m
    t_in = np.where(moving, np.minimum(t1, t2), np.where(inside, -np.inf, np.inf))
    t_out = np.where(moving, np.maximum(t1, t2), np.where(inside, np.inf, -np.inf))
    return t_in, t_out


def loss_interval(
    rel_pos_m: FloatArray,
    rel_vel_mps: FloatArray,
    lookahead_s: float = LOOKAHEAD_S,
    volume: WellClearVolume = DO_365B,
) -> tuple[FloatArray, FloatArray]:
    """The time interval of loss of well clear within [0, lookahead] of straight relative
    trajectories (the intersection of :func:`horizontal_interval` and
    :func:`vertical_interval` with [0, T]).

    Parameters
    ----------
    rel_pos_m : numpy.ndarray
        Relative position, ENU [m], shape (..., 3).
    rel_vel_mps : numpy.ndarray
        Relative velocity, ENU [m/s], shape (..., 3), broadcast against ``rel_pos_m``.
    lookahead_s : float
        T [s].
    volume : WellClearVolume
        The thresholds.

    Returns
    -------
    tuple of numpy.ndarray
        Time in and time out [s] within [0, T]; the pair is in conflict where in < out.
    """
    p = np.asarray(rel_pos_m, dtype=float)
    v = np.asarray(rel_vel_mps, dtype=float)
    h_in, h_out = horizontal_interval(p[..., :2], v[..., :2], volume)
    z_in, z_out = vertical_interval(p[..., 2], v[..., 2], volume.zthr_m)
    t_in = np.maximum(np.maximum(h_in, z_in), 0.0)
    t_out = np.minimum(np.minimum(h_out, z_out), lookahead_s)
    return t_in, t_out


__all__ = [
    "DMOD_M",
    "DO_365B",
    "HMD_M",
    "LOOKAHEAD_S",
    "SMALL_UAS",
    "TTHR_S",
    "ZTHR_M",
    "WellClearVolume",
    "horizontal_interval",
    "loss_interval",
    "vertical_interval",
]
