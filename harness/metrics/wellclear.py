"""DO-365 well clear: modified tau, the horizontal miss distance at the horizontal closest
approach, the vertical separation and the loss-of-well-clear test, vectorised over pairs.

Definitions (RTCA DO-365, *Minimum Operational Performance Standards for Detect and Avoid
Systems*, Appendix C, the en-route well-clear volume; as implemented by NASA's DAIDALUS,
``WCV_TAUMOD`` on the DO-365 table ``DTHR = 4000 ft, ZTHR = 450 ft, TTHR = 35 s, TCOA = 0``),
with ``s`` and ``v`` the horizontal relative position and velocity (intruder minus ownship)
and ``s_z`` the vertical relative position:

- modified tau (DMOD = 4000 ft): τ_mod = (DMOD² − |s|²) / (s·v) when closing (s·v < 0);
  +∞ when not closing (DAIDALUS returns −1 there, "undefined"; +∞ keeps the test below a
  plain comparison);
- horizontal closest approach: t_cpa = max(0, −s·v / |v|²) (0 when |v| = 0), and the
  horizontal miss distance HMD = |s + t_cpa v|; a closest approach behind (t_cpa < 0 before
  clamping) is the present distance, which is what DAIDALUS's test sees, since it then
  needs |s| ≤ DMOD anyway;
- horizontal well-clear violation: |s| ≤ DMOD, or HMD ≤ HMD* (4000 ft) and 0 ≤ τ_mod ≤
  τ_mod* (35 s);
- vertical violation: |s_z| ≤ h* (450 ft) (DO-365 sets the time to co-altitude threshold
  TCOA to 0, which leaves the altitude test alone);
- loss of well clear: both at once.

NMAC (500 ft horizontal and 100 ft vertical at once) is in :mod:`harness.metrics.pair_summary`.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from harness.units import FT_TO_M as FT_M

DMOD_M = 4000.0 * FT_M  # [m] DO-365 DMOD, 4000 ft
HMD_M = 4000.0 * FT_M  # [m] DO-365 HMD*, 4000 ft
H_M = 450.0 * FT_M  # [m] DO-365 h*, 450 ft
TAU_MOD_S = 35.0  # [s] DO-365 τ_mod*


@dataclass(frozen=True)
class WellClear:
    """Well-clear quantities of N pairs (see the module docstring).

    Attributes
    ----------
    tau_mod_s : numpy.ndarray, shape (N,)
        Modified tau [s]; +inf where the pair is not closing horizontally.
    hmd_m : numpy.ndarray, shape (N,)
        Horizontal miss distance at the horizontal closest approach [m].
    t_cpa_s : numpy.ndarray, shape (N,)
        Time to the horizontal closest approach, from now, clamped at 0 [s].
    vertical_m : numpy.ndarray, shape (N,)
        Absolute vertical separation [m].
    horizontal_m : numpy.ndarray, shape (N,)
        Present horizontal range [m].
    loss : numpy.ndarray of bool, shape (N,)
        Loss of well clear.
    """

    tau_mod_s: NDArray[np.float64]
    hmd_m: NDArray[np.float64]
    t_cpa_s: NDArray[np.float64]
    vertical_m: NDArray[np.float64]
    horizontal_m: NDArray[np.float64]
    loss: NDArray[np.bool_]


def assess(
    rel_pos_m: ArrayLike,
    rel_vel_mps: ArrayLike,
    dmod_m: float = DMOD_M,
    hmd_m: float = HMD_M,
    h_m: float = H_M,
    tau_mod_s: float = TAU_MOD_S,
) -> WellClear:
    """The DO-365 well-clear quantities of N intruder-minus-ownship pairs.

    Parameters
    ----------
    rel_pos_m : array_like, shape (N, 3) or (3,)
        Relative position, intruder minus ownship, ENU [m].
    rel_vel_mps : array_like, shape (N, 3) or (3,)
        Relative velocity, intruder minus ownship, ENU [m/s].
    dmod_m, hmd_m, h_m : float
        DMOD, HMD* and h* [m] (DO-365 defaults: 4000, 4000 and 450 ft).
    tau_mod_s : float
        τ_mod* [s] (DO-365: 35 s).

    Returns
    -------
    WellClear
        Arrays of shape (N,) (N = 1 for a single pair given as shape (3,)).

    Raises
    ------
    ValueError
        Arrays of other shapes, or of different N.
    """
    p = np.atleast_2d(np.asarray(rel_pos_m, dtype=float))
    v = np.atleast_2d(np.asarray(rel_vel_mps, dtype=float))
    if p.ndim != 2 or p.shape[1] != 3 or v.shape != p.shape:
        raise ValueError(
            f"rel_pos_m and rel_vel_mps must both be of shape (N, 3); got {p.shape} and {v.shape}"
        )
    s, w = p[:, :2], v[:, :2]
    s2 = np.einsum("ij,ij->i", s, s)
    sv = np.einsum("ij,ij->i", s, w)
    vv = np.einsum("ij,ij->i", w, w)
    closing = sv < 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.where(closing, (dmod_m**2 - s2) / np.where(closing, sv, -1.0), np.inf)
        t_cpa = np.where(vv > 0.0, np.maximum(0.0, -sv / np.where(vv > 0.0, vv, 1.0)), 0.0)
    hmd = np.linalg.norm(s + t_cpa[:, None] * w, axis=1)
    horizontal = np.sqrt(s2)
    vertical = np.abs(p[:, 2])
    horizontal_loss = (horizontal <= dmod_m) | ((hmd <= hmd_m) & (tau >= 0.0) & (tau <= tau_mod_s))
    loss = horizontal_loss & (vertical <= h_m)
    return WellClear(tau, hmd, t_cpa, vertical, horizontal, loss)


def loss_of_well_clear(
    rel_pos_m: tuple[float, float, float], rel_vel_mps: tuple[float, float, float]
) -> bool:
    """The loss-of-well-clear test of :func:`assess` for one pair, in plain floats (the run
    loop's monitors call it at every pilot tick, where numpy's overhead would dominate).

    Parameters
    ----------
    rel_pos_m, rel_vel_mps : tuple of float
        Relative position [m] and velocity [m/s], intruder minus ownship, ENU.
    """
    sx, sy, sz = rel_pos_m
    vx, vy, _ = rel_vel_mps
    if abs(sz) > H_M:
        return False
    s2 = sx * sx + sy * sy
    if s2 <= DMOD_M * DMOD_M:
        return True
    sv = sx * vx + sy * vy
    if sv >= 0.0:
        return False  # opening and outside DMOD
    tau = (DMOD_M * DMOD_M - s2) / sv
    if tau > TAU_MOD_S:
        return False
    t = -sv / (vx * vx + vy * vy)
    hx, hy = sx + t * vx, sy + t * vy
    return hx * hx + hy * hy <= HMD_M * HMD_M


__all__ = ["DMOD_M", "HMD_M", "H_M", "TAU_MOD_S", "WellClear", "assess", "loss_of_well_clear"]
