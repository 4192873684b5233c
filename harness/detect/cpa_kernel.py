"""Compiled all-pairs CPA, eqs. (14) and (16), over the upper triangle of the pair matrix.

Each unordered pair is visited once (τ and the distances are symmetric in the pair; the
vectors only change sign). The arithmetic is the one of
:func:`harness.detect.cpa.closest_approach_all_pairs_reference`, operation for operation and
in the same order, with no fused multiply-add (numba does not contract without
``fastmath``), so the results are bit-identical to the numpy reference; the tests check it.

Pair ``k`` of the condensed (upper-triangle, row-major) order is ``(i, j)`` with ``i < j``,
the order of ``numpy.triu_indices(n, 1)`` and of ``scipy.spatial.distance.pdist``.
"""

import numpy as np
from numba import njit
from numpy.typing import NDArray

from harness.geometry import REL_SPEED_EPS_M2PS2

__all__ = ["conflict_pairs_kernel", "upper_triangle_kernel"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@njit(cache=True, nogil=True)
def _row(
    i: int,
    px: FloatArray,
    py: FloatArray,
    pz: FloatArray,
    vx: FloatArray,
    vy: FloatArray,
    vz: FloatArray,
    tau_out: FloatArray,
    miss_out: FloatArray,
) -> None:  # pragma: no cover - compiled
    """τ and |D_m| of the pairs ``(i, j = i + 1 + c)`` into ``tau_out[c]``, ``miss_out[c]``.

    A branch-free straight loop that the compiler vectorises.
    """
    xi, yi, zi = px[i], py[i], pz[i]
    ui, wi, si = vx[i], vy[i], vz[i]
    for c in range(px.shape[0] - i - 1):
        j = i + 1 + c
        dx = px[j] - xi
        dy = py[j] - yi
        dz = pz[j] - zi
        ux = vx[j] - ui
        uy = vy[j] - wi
        uz = vz[j] - si
        vv = ux * ux + uy * uy + uz * uz
        dv = dx * ux + dy * uy + dz * uz
        tau = -dv / vv if vv >= REL_SPEED_EPS_M2PS2 else 0.0  # eq. (16)
        mx = ux * tau + dx  # eq. (14)
        my = uy * tau + dy
        mz = uz * tau + dz
        tau_out[c] = tau
        miss_out[c] = np.sqrt((mx * mx + my * my) + mz * mz)


@njit(cache=True, nogil=True)
def upper_triangle_kernel(
    px: FloatArray,
    py: FloatArray,
    pz: FloatArray,
    vx: FloatArray,
    vy: FloatArray,
    vz: FloatArray,
    tau_out: FloatArray,
    miss_out: FloatArray,
) -> None:  # pragma: no cover - compiled; covered through harness.detect.cpa
    """τ (eq. 16) and |D_m| (eq. 14) of every pair ``i < j`` into condensed arrays.

    Parameters
    ----------
    px, py, pz : numpy.ndarray
        ENU position components [m], shape (N,), contiguous.
    vx, vy, vz : numpy.ndarray
        ENU velocity components [m/s], shape (N,), contiguous.
    tau_out : numpy.ndarray
        Filled with τ [s], shape (N (N − 1) / 2,).
    miss_out : numpy.ndarray
        Filled with the miss distance [m], shape (N (N − 1) / 2,).
    """
    n = px.shape[0]
    k0 = 0
    for i in range(n - 1):
        k1 = k0 + n - i - 1
        _row(i, px, py, pz, vx, vy, vz, tau_out[k0:k1], miss_out[k0:k1])
        k0 = k1


@njit(cache=True, nogil=True)
def conflict_pairs_kernel(
    px: FloatArray,
    py: FloatArray,
    pz: FloatArray,
    vx: FloatArray,
    vy: FloatArray,
    vz: FloatArray,
    d_safe_m: float,
    horizon_s: float,
) -> tuple[IntArray, IntArray, FloatArray, FloatArray]:  # pragma: no cover - compiled
    """The pairs ``i < j`` whose CPA is ahead within the horizon and closer than D_safe.

    The conflict rule is ``0 < τ ≤ horizon_s`` and ``|D_m| < d_safe_m``. Each row is
    computed by the loop of :func:`upper_triangle_kernel` into a scratch row of length N,
    then scanned: memory grows with N and the number of conflicts, never with N².

    Returns
    -------
    tuple of numpy.ndarray
        ``i``, ``j`` (int64), τ [s] and |D_m| [m] of the conflicting pairs, in condensed order.
    """
    n = px.shape[0]
    cap = 2 * max(16, n)
    out_i = np.empty(cap, dtype=np.int64)
    out_j = np.empty(cap, dtype=np.int64)
    out_t = np.empty(cap, dtype=np.float64)
    out_m = np.empty(cap, dtype=np.float64)
    tau_row = np.empty(max(n, 1), dtype=np.float64)
    miss_row = np.empty(max(n, 1), dtype=np.float64)
    count = 0
    for i in range(n - 1):
        m = n - i - 1
        if count + m > cap:  # room for a whole row, grown here to keep the scan loop tight
            cap = 2 * (count + m)
            out_i = _grow_int(out_i, cap)
            out_j = _grow_int(out_j, cap)
            out_t = _grow_float(out_t, cap)
            out_m = _grow_float(out_m, cap)
        _row(i, px, py, pz, vx, vy, vz, tau_row, miss_row)
        count = _scan(
            i, m, tau_row, miss_row, d_safe_m, horizon_s, out_i, out_j, out_t, out_m, count
        )
    return out_i[:count].copy(), out_j[:count].copy(), out_t[:count].copy(), out_m[:count].copy()


@njit(cache=True, nogil=True)
def _scan(
    i: int,
    m: int,
    tau_row: FloatArray,
    miss_row: FloatArray,
    d_safe_m: float,
    horizon_s: float,
    out_i: IntArray,
    out_j: IntArray,
    out_t: FloatArray,
    out_m: FloatArray,
    count: int,
) -> int:  # pragma: no cover - compiled
    """Append the conflicts of row ``i`` (``m`` pairs) at ``count``; returns the new count."""

    # Branch-free: every pair is written at ``count``, which advances only on a conflict
    # (half the τ are positive, a branch on them would be mispredicted half the time). The
    # caller guarantees room for ``m`` more entries.
    for c in range(m):
        tau = tau_row[c]
        miss = miss_row[c]
        out_i[count] = i
        out_j[count] = i + 1 + c
        out_t[count] = tau
        out_m[count] = miss
        count += (tau > 0.0) & (tau <= horizon_s) & (miss < d_safe_m)
    return count


@njit(cache=True, nogil=True)
def _grow_int(a: IntArray, cap: int) -> IntArray:  # pragma: no cover - compiled
    b = np.empty(cap, dtype=np.int64)
    b[: a.shape[0]] = a
    return b


@njit(cache=True, nogil=True)
def _grow_float(a: FloatArray, cap: int) -> FloatArray:  # pragma: no cover - compiled
    b = np.empty(cap, dtype=np.float64)
    b[: a.shape[0]] = a
    return b
