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
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from harness.geometry import REL_SPEED_EPS_M2PS2, tau_from_products_s

__all__ = [
    "REL_SPEED_EPS_M2PS2",
    "AllPairsApproach",
    "ClosestApproach",
    "PairConflicts",
    "closest_approach",
    "closest_approach_all_pairs",
    "closest_approach_all_pairs_reference",
    "conflicting_pairs",
    "cpa_from_relative",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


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


def closest_approach_all_pairs_reference(pos: ArrayLike, vel: ArrayLike) -> ClosestApproach:
    """Closest approach of every ordered pair of N aircraft in plain numpy (the reference).

    Every field for every ordered pair, eight N × N arrays (about 45 ms at N = 1000); the
    compiled :func:`closest_approach_all_pairs` is checked against it.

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
    p, v = _pos_vel(pos, vel)
    pt, vt = np.ascontiguousarray(p.T), np.ascontiguousarray(v.T)
    # [k, i, j] = component k of aircraft j minus aircraft i.
    return _cpa_components(pt[:, None, :] - pt[:, :, None], vt[:, None, :] - vt[:, :, None])


def _pos_vel(pos: ArrayLike, vel: ArrayLike) -> tuple[FloatArray, FloatArray]:
    p = np.asarray(pos, dtype=np.float64)
    v = np.asarray(vel, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape != v.shape:
        raise ValueError(f"pos and vel must both have shape (N, 3); got {p.shape}, {v.shape}")
    return p, v


def _components(a: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    t = np.ascontiguousarray(a.T)
    return t[0], t[1], t[2]


@dataclass(frozen=True, slots=True)
class PairConflicts:
    """The pairs in conflict among N aircraft: the compact all-pairs result.

    A pair ``(i, j)``, ``i < j``, is in conflict when its CPA lies ahead within the horizon,
    ``0 < τ ≤ horizon_s``, and closer than the safety distance, ``|D_m| < d_safe_m``
    (eqs. 14, 16). Pairs are in condensed order (``i`` ascending, then ``j``).

    Attributes
    ----------
    i, j : numpy.ndarray
        Aircraft indices, ``i < j``, int64, shape (M,).
    tau_s : numpy.ndarray
        Time to CPA [s], shape (M,).
    miss_distance_m : numpy.ndarray
        |D_m| [m], shape (M,).
    """

    i: IntArray
    j: IntArray
    tau_s: FloatArray
    miss_distance_m: FloatArray

    def __len__(self) -> int:
        return int(self.i.shape[0])


class AllPairsApproach:
    """τ and miss distance of every pair of N aircraft, with every other field on request.

    The compiled kernel fills τ and |D_m| once per unordered pair (``tau_pairs_s``,
    ``miss_pairs_m``, condensed upper-triangle order: pair ``k`` is
    ``numpy.triu_indices(n, 1)[:, k]``). The N × N fields of :class:`ClosestApproach` are
    attributes of the same names, built on first access: ``tau_s`` and ``miss_distance_m``
    mirrored from the pairs (the diagonal 0), the vector fields and the other distances from
    :func:`closest_approach_all_pairs_reference` (:meth:`full`). All values are identical
    to the reference's.

    Attributes
    ----------
    n : int
        Number of aircraft.
    tau_pairs_s : numpy.ndarray
        τ of pair ``(i, j)``, ``i < j`` [s], shape (N (N − 1) / 2,).
    miss_pairs_m : numpy.ndarray
        |D_m| of pair ``(i, j)`` [m], shape (N (N − 1) / 2,).
    """

    def __init__(
        self, pos: FloatArray, vel: FloatArray, tau_pairs_s: FloatArray, miss_pairs_m: FloatArray
    ) -> None:
        self._pos, self._vel = pos, vel
        self.n = int(pos.shape[0])
        self.tau_pairs_s = tau_pairs_s
        self.miss_pairs_m = miss_pairs_m

    def pair_index(self) -> tuple[IntArray, IntArray]:
        """``(i, j)`` of each condensed pair, int64 arrays of shape (N (N − 1) / 2,)."""
        i, j = np.triu_indices(self.n, 1)
        return i.astype(np.int64, copy=False), j.astype(np.int64, copy=False)

    def conflicts(self, d_safe_m: float, horizon_s: float) -> PairConflicts:
        """The pairs in conflict (see :class:`PairConflicts`) among these results.

        Parameters
        ----------
        d_safe_m : float
            Safety distance [m].
        horizon_s : float
            Look-ahead horizon [s].
        """
        t, m = self.tau_pairs_s, self.miss_pairs_m
        (k,) = np.nonzero((t > 0.0) & (t <= horizon_s) & (m < d_safe_m))
        i, j = self.pair_index()
        return PairConflicts(i[k], j[k], t[k], m[k])

    def _square(self, condensed: FloatArray) -> FloatArray:
        out = np.zeros((self.n, self.n))
        iu = np.triu_indices(self.n, 1)
        out[iu] = condensed
        out.T[iu] = condensed
        return out

    @cached_property
    def tau_s(self) -> FloatArray:
        """τ [s], shape (N, N), symmetric, 0 on the diagonal."""
        return self._square(self.tau_pairs_s)

    @cached_property
    def miss_distance_m(self) -> FloatArray:
        """|D_m| [m], shape (N, N), symmetric, 0 on the diagonal."""
        return self._square(self.miss_pairs_m)

    @cached_property
    def _full(self) -> ClosestApproach:
        return closest_approach_all_pairs_reference(self._pos, self._vel)

    def full(self) -> ClosestApproach:
        """Every field for every ordered pair, from the numpy reference (cached)."""
        return self._full

    @property
    def rel_pos_m(self) -> FloatArray:
        """D = pos[j] − pos[i] [m], shape (N, N, 3)."""
        return self._full.rel_pos_m

    @property
    def rel_vel_mps(self) -> FloatArray:
        """V_r = vel[j] − vel[i] [m/s], shape (N, N, 3)."""
        return self._full.rel_vel_mps

    @property
    def range_m(self) -> FloatArray:
        """|D| [m], shape (N, N)."""
        return self._full.range_m

    @property
    def miss_vector_m(self) -> FloatArray:
        """D_m, eq. (14) [m], shape (N, N, 3)."""
        return self._full.miss_vector_m

    @property
    def horizontal_miss_m(self) -> FloatArray:
        """East–north norm of D_m [m], shape (N, N)."""
        return self._full.horizontal_miss_m

    @property
    def vertical_miss_m(self) -> FloatArray:
        """|up component of D_m| [m], shape (N, N)."""
        return self._full.vertical_miss_m


def closest_approach_all_pairs(pos: ArrayLike, vel: ArrayLike) -> AllPairsApproach:
    """Closest approach of every pair of N aircraft, compiled over the upper triangle.

    τ (eq. 16) and the miss distance |D_m| (eq. 14) of each unordered pair are computed
    here, once; the N × N fields of :class:`ClosestApproach` (``tau_s``, ``rel_pos_m``,
    ``miss_vector_m``, ...) are attributes of the result built when first read, with the
    reference's conventions: element ``[i, j]`` treats aircraft ``i`` as the ownship and
    ``j`` as the intruder, the vectors are antisymmetric, τ and the distances symmetric, the
    diagonal 0. For large N, :func:`conflicting_pairs` returns only the pairs in conflict.

    Parameters
    ----------
    pos : array_like
        ENU positions [m], shape (N, 3).
    vel : array_like
        ENU velocities [m/s], shape (N, 3).

    Returns
    -------
    AllPairsApproach
        Condensed τ and miss distance of shape (N (N − 1) / 2,), N × N fields on request.
    """
    p, v = _pos_vel(pos, vel)
    n = p.shape[0]
    m = n * (n - 1) // 2
    tau, miss = np.empty(m), np.empty(m)
    from harness.detect.cpa_kernel import upper_triangle_kernel  # numba: only when used

    upper_triangle_kernel(*_components(p), *_components(v), tau, miss)
    return AllPairsApproach(p, v, tau, miss)


def conflicting_pairs(
    pos: ArrayLike, vel: ArrayLike, d_safe_m: float, horizon_s: float
) -> PairConflicts:
    """The pairs of N aircraft in conflict, without any N × N array (for large N).

    Parameters
    ----------
    pos : array_like
        ENU positions [m], shape (N, 3).
    vel : array_like
        ENU velocities [m/s], shape (N, 3).
    d_safe_m : float
        Safety distance [m], > 0.
    horizon_s : float
        Look-ahead horizon [s], > 0.

    Returns
    -------
    PairConflicts
        The pairs with ``0 < τ ≤ horizon_s`` and ``|D_m| < d_safe_m``, the same as
        ``closest_approach_all_pairs(pos, vel).conflicts(d_safe_m, horizon_s)``.
    """
    if not (d_safe_m > 0.0 and horizon_s > 0.0):
        raise ValueError(f"need d_safe_m > 0 and horizon_s > 0; got {d_safe_m!r}, {horizon_s!r}")
    p, v = _pos_vel(pos, vel)
    from harness.detect.cpa_kernel import conflict_pairs_kernel  # numba: only when used

    i, j, t, m = conflict_pairs_kernel(
        *_components(p), *_components(v), float(d_safe_m), float(horizon_s)
    )
    return PairConflicts(i, j, t, m)
