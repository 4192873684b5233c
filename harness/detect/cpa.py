"""Closest point of approach (CPA) of aircraft flying straight at constant velocity, eqs. (11)–(16).

Conventions
-----------
All vectors are ENU [m] and [m/s]. For an ownship at ``p_o`` with velocity ``v_o`` and an
intruder at ``p_i`` with velocity ``v_i``:

* ``D = p_i − p_o`` locates the intruder with respect to the ownship (the thesis's D);
* ``V_r = dD/dt = v_i − v_o`` is the rate of change of D, so the separation at time ``t`` from
  now is ``D(t) = D + V_r t``.

With this V_r the printed equations hold as they stand:

* eq. (16) ``τ = −D·V_r / (V_r·V_r)`` minimises ``|D(t)|``;
* eq. (14) ``D_m = D + V_r τ`` is the intruder-minus-ownship separation at the CPA;
* eq. (15) ``D_m · V_r = 0``.

The thesis's text calls V_r "the velocity of the UAV with respect to the intruder"
(``V_B − V_A`` with B the UAV); taken literally with D pointing at the intruder that gives
``D(t) = D − V_r t`` and eq. (16) would return −τ. The equations are consistent only when
``V_B`` is the intruder's velocity and ``V_A`` the UAV's, which is the choice made here.
Eq. (11) as printed, ``V_r × (D × V̂_r)``, has the dimension of m²/s; the miss vector is
``V̂_r × (D × V̂_r) = D − V̂_r (V̂_r·D)``, the part of D perpendicular to V_r, equal to eq. (14).

Zero relative velocity: when ``|V_r|² < REL_SPEED_EPS_M2PS2`` the separation never changes;
τ is defined as 0 and ``D_m = D`` (the miss distance is the present range).

τ is the raw value of eq. (16): negative when the aircraft are diverging (the CPA lies in the
past). ``D_m`` is evaluated at that τ; the detector keeps only ``τ > 0``.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from harness.geometry import REL_SPEED_EPS_M2PS2, tau_from_products_s

__all__ = [
    "REL_SPEED_EPS_M2PS2",
    "ClosestApproach",
    "closest_approach",
    "closest_approach_all_pairs",
    "cpa_from_relative",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class ClosestApproach:
    """The closest point of approach of one or more aircraft pairs.

    Leading shape ``S`` is ``(N,)`` for one ownship against N intruders and ``(N, N)`` for
    all pairs.

    Attributes
    ----------
    rel_pos_m : numpy.ndarray
        D, intruder minus ownship position now [m], shape S + (3,).
    rel_vel_mps : numpy.ndarray
        V_r = dD/dt, intruder minus ownship velocity [m/s], shape S + (3,).
    range_m : numpy.ndarray
        Present range |D| [m], shape S.
    tau_s : numpy.ndarray
        Time to CPA from now, eq. (16) [s], shape S; negative when diverging, 0 when co-moving.
    miss_vector_m : numpy.ndarray
        D_m = D + V_r τ, intruder minus ownship separation at the CPA, eq. (14) [m],
        shape S + (3,).
    miss_distance_m : numpy.ndarray
        |D_m| [m], shape S.
    horizontal_miss_m : numpy.ndarray
        East–north norm of D_m [m], shape S (the horizontal part of the 3-D CPA).
    vertical_miss_m : numpy.ndarray
        |up component of D_m| [m], shape S.
    """

    rel_pos_m: FloatArray
    rel_vel_mps: FloatArray
    range_m: FloatArray
    tau_s: FloatArray
    miss_vector_m: FloatArray
    miss_distance_m: FloatArray
    horizontal_miss_m: FloatArray
    vertical_miss_m: FloatArray


def cpa_from_relative(rel_pos_m: ArrayLike, rel_vel_mps: ArrayLike) -> ClosestApproach:
    """Closest approach from relative positions and velocities of any leading shape.

    Parameters
    ----------
    rel_pos_m : array_like
        D = intruder − ownship position [m], shape S + (3,).
    rel_vel_mps : array_like
        V_r = intruder − ownship velocity [m/s], shape S + (3,).

    Returns
    -------
    ClosestApproach
        Arrays of leading shape S.
    """
    d = np.asarray(rel_pos_m, dtype=np.float64)
    v = np.asarray(rel_vel_mps, dtype=np.float64)
    if d.shape != v.shape or d.shape[-1:] != (3,):
        raise ValueError(
            f"relative position and velocity must have equal shapes (..., 3); "
            f"got {d.shape} and {v.shape}"
        )
    return _cpa_components(np.moveaxis(d, -1, 0), np.moveaxis(v, -1, 0))


def _cpa_components(d: FloatArray, v: FloatArray) -> ClosestApproach:
    """The CPA from component-first arrays D, V_r of shape (3,) + S.

    Component-first layout keeps every elementwise operation on contiguous (N, N) planes in
    the all-pairs case, about twice as fast as working across a length-3 last axis. The
    vector fields of the result are ``moveaxis`` views of shape S + (3,).
    """
    vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    dv = d[0] * v[0] + d[1] * v[1] + d[2] * v[2]
    tau = tau_from_products_s(dv, vv)  # eq. (16)
    miss = np.multiply(v, tau)
    miss += d  # eq. (14)
    # Plain sqrt rather than hypot: aviation distances are far from overflow, and it is faster.
    h2 = miss[0] * miss[0] + miss[1] * miss[1]
    horizontal = np.sqrt(h2)
    return ClosestApproach(
        rel_pos_m=np.moveaxis(d, 0, -1),
        rel_vel_mps=np.moveaxis(v, 0, -1),
        range_m=np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]),
        tau_s=tau,
        miss_vector_m=np.moveaxis(miss, 0, -1),
        miss_distance_m=np.sqrt(h2 + miss[2] * miss[2]),
        horizontal_miss_m=horizontal,
        vertical_miss_m=np.abs(miss[2]),
    )


def closest_approach(
    own_pos: ArrayLike, own_vel: ArrayLike, intr_pos: ArrayLike, intr_vel: ArrayLike
) -> ClosestApproach:
    """Closest approach of one ownship against N intruders, eqs. (14) and (16).

    Parameters
    ----------
    own_pos : array_like
        Ownship ENU position [m], shape (3,).
    own_vel : array_like
        Ownship ENU velocity [m/s], shape (3,).
    intr_pos : array_like
        Intruder ENU positions [m], shape (N, 3) (a single (3,) is taken as N = 1).
    intr_vel : array_like
        Intruder ENU velocities [m/s], shape (N, 3).

    Returns
    -------
    ClosestApproach
        Arrays of shape (N,) and (N, 3); see the module docstring for the sign convention.
    """
    po = np.asarray(own_pos, dtype=np.float64)
    vo = np.asarray(own_vel, dtype=np.float64)
    if po.shape != (3,) or vo.shape != (3,):
        raise ValueError(f"ownship position and velocity must have shape (3,); got {po.shape}")
    pi = np.atleast_2d(np.asarray(intr_pos, dtype=np.float64))
    vi = np.atleast_2d(np.asarray(intr_vel, dtype=np.float64))
    if pi.ndim != 2 or pi.shape[1] != 3 or pi.shape != vi.shape:
        raise ValueError(
            f"intruder positions and velocities must both have shape (N, 3); "
            f"got {pi.shape}, {vi.shape}"
        )
    return _cpa_components((pi - po).T, (vi - vo).T)


def closest_approach_all_pairs(pos: ArrayLike, vel: ArrayLike) -> ClosestApproach:
    """Closest approach of every ordered pair of N aircraft, vectorised.

    Element ``[i, j]`` treats aircraft ``i`` as the ownship and ``j`` as the intruder, so
    ``rel_pos_m[i, j] = pos[j] − pos[i]``; the result is antisymmetric in the vectors and
    symmetric in τ and the distances. The diagonal (an aircraft against itself) has
    τ = 0 and zero miss; callers mask it.

    Parameters
    ----------
    pos : array_like
        ENU positions [m], shape (N, 3).
    vel : array_like
        ENU velocities [m/s], shape (N, 3).

    Returns
    -------
    ClosestApproach
        Arrays of shape (N, N) and (N, N, 3).
    """
    p = np.asarray(pos, dtype=np.float64)
    v = np.asarray(vel, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape != v.shape:
        raise ValueError(f"pos and vel must both have shape (N, 3); got {p.shape}, {v.shape}")
    pt, vt = np.ascontiguousarray(p.T), np.ascontiguousarray(v.T)
    # [k, i, j] = component k of aircraft j minus aircraft i.
    return _cpa_components(pt[:, None, :] - pt[:, :, None], vt[:, None, :] - vt[:, :, None])
