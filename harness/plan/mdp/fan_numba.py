"""Compiled pass of a forward-fan grid MDP (every move one cell along y): §6.2's 3-D grid.

When every move advances one cell north (the 9-move fan of Fig 6.8), the successors of a
state all lie in the next row ``iy + 1`` (x and z clipped to the grid), except in the last
row, where every move stays in place (the boundary rule of
:func:`harness.plan.mdp.solve_numba.step_target`). Visiting rows from the north edge down
(Gauss-Seidel, in place) therefore finds every successor final: one pass, with the last row's
self-loops eliminated (``V = r / (1 − γ)``), is the exact solution, and a Jacobi pass (the
Bellman operator) measures its residual. The work of a column ``(ix, iy, ·)`` is laid out
along z so that the compiler vectorises it: the outcome values ``w[b, z]`` of the 9 moves, then
``q[a, z] = Σ_b K[a, b] w[b, z]``, then the greedy choice with the lowest-index tie rule.

The columns of a row are independent, but spreading them over the threads (``prange``, one
parallel region a row) was measured 9× slower on this 2-core machine under load (612 ms
against 70 ms a pass), so the pass is serial.

A pass may be limited to a **region**: per row, a box of columns ``x_lo ≤ ix < x_hi`` and
heights ``z_lo ≤ iz < z_hi`` (:func:`forward_cone`). The cells a path from a start cell can
reach form its forward cone — row ``iy0 + k`` within ``k`` cells of the start across and up
for the fan's one-cell moves, clipped to the grid — and the successors of a cone cell are cone
cells of the next row, so a pass over the cone alone computes the exact values and policy of
every cell of it: all a path from that start uses. Rows behind the start are never entered.
"""

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["fan_pass", "forward_cone", "full_region"]

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.floating]


@njit(cache=True, nogil=True, fastmath=True, inline="always")
def _column(
    ix: int,
    iy: int,
    V_in: FloatArray,
    V_out: FloatArray,
    r: FloatArray,
    policy: IntArray,
    goal: int,
    dims: IntArray,
    off: IntArray,
    K: FloatArray,
    gamma: float,
    tie: float,
    eliminate: bool,
    w: FloatArray,
    q: FloatArray,
    best_q: FloatArray,
    z_lo: int,
    z_hi: int,
) -> float:  # pragma: no cover - compiled
    """One column (ix, iy, z_lo…z_hi − 1) of :func:`fan_pass`, with scratch ``w``, ``q``
    (A, nz) and ``best_q`` (nz,); returns its largest change."""
    nx, ny, nz = dims[0], dims[1], dims[2]
    n_act = K.shape[0]
    res = 0.0
    base = (ix * ny + iy) * nz
    if iy == ny - 1:  # the last row: every move leaves the window and stays in place
        for iz in range(z_lo, z_hi):
            s = base + iz
            rs = r[s]
            v = rs / (1.0 - gamma) if eliminate else rs + gamma * V_in[s]
            if s == goal:
                v = 0.0
            res = max(res, abs(v - V_in[s]))
            V_out[s] = v
            policy[s] = 0
        return res
    m = z_hi - z_lo
    for b in range(n_act):  # outcome values, x and z clipped to the grid
        jx = min(max(ix + off[b, 0], 0), nx - 1)
        dz = off[b, 2]
        tb = (jx * ny + iy + 1) * nz
        for j in range(m):
            jz = min(max(z_lo + j + dz, 0), nz - 1)
            w[b, j] = r[tb + jz] + gamma * V_in[tb + jz]
    for a in range(n_act):  # Σ_b K[a, b] w[b, z], vectorised along z
        for j in range(m):
            q[a, j] = 0.0
        for b in range(n_act):
            k = K[a, b]
            if k != 0.0:
                for j in range(m):
                    q[a, j] += k * w[b, j]
    for j in range(m):
        best_q[j] = q[0, j]
    for a in range(1, n_act):
        for j in range(m):
            best_q[j] = max(best_q[j], q[a, j])
    for j in range(m):
        s = base + z_lo + j
        bq = best_q[j]
        tol = tie * max(1.0, abs(bq))
        best = 0
        for a in range(n_act):
            if q[a, j] >= bq - tol:
                best = a
                break
        if s == goal:
            best = 0
            bq = 0.0
        d = abs(bq - V_in[s])
        if d > res:
            res = d
        V_out[s] = bq
        policy[s] = best
    return res


@njit(cache=True, nogil=True, fastmath=True)
def fan_pass(
    V_in: FloatArray,
    V_out: FloatArray,
    r: FloatArray,
    policy: IntArray,
    goal: int,
    dims: IntArray,
    off: IntArray,
    K: FloatArray,
    gamma: float,
    tie: float,
    eliminate: bool,
    region: IntArray,
) -> float:  # pragma: no cover - compiled; covered through harness.plan.mdp.solve
    """One pass over a region of the grid, rows from the north edge down; returns
    ``max |V_out − V_in|`` over it.

    Parameters
    ----------
    V_in, V_out : numpy.ndarray
        Values read and written, shape (S,); the same array for an in-place (Gauss-Seidel)
        pass, which with ``eliminate`` solves the problem exactly.
    r : numpy.ndarray
        Reward of arriving in each cell, shape (S,).
    policy : numpy.ndarray
        Greedy actions, shape (S,), int64, written.
    goal : int
        Goal state (absorbing, value 0).
    dims : numpy.ndarray
        (nx, ny, nz), int64.
    off : numpy.ndarray
        Moves, shape (A, 3), int64, every ``off[a, 1] == 1``.
    K : numpy.ndarray
        Dense slip kernel, shape (A, A).
    gamma : float
        Discount factor.
    tie : float
        Relative tie tolerance.
    eliminate : bool
        Self-loop elimination (Gauss-Seidel) instead of the plain Bellman operator.
    region : numpy.ndarray
        Per row, ``(x_lo, x_hi, z_lo, z_hi)``: the columns and heights passed over, shape
        (ny, 4), int64 (:func:`full_region`, :func:`forward_cone`); cells outside are
        neither read nor written (a region closed under the moves reads only its own cells).
    """
    ny, nz = dims[1], dims[2]
    n_act = K.shape[0]
    w = np.empty((n_act, nz))
    q = np.empty((n_act, nz))
    best_q = np.empty(nz)
    res = 0.0
    for iy in range(ny - 1, -1, -1):
        for ix in range(region[iy, 0], region[iy, 1]):
            d = _column(
                ix,
                iy,
                V_in,
                V_out,
                r,
                policy,
                goal,
                dims,
                off,
                K,
                gamma,
                tie,
                eliminate,
                w,
                q,
                best_q,
                region[iy, 2],
                region[iy, 3],
            )
            res = max(res, d)
    return res


def full_region(dims: IntArray) -> IntArray:
    """Every cell: ``(0, nx, 0, nz)`` in each row, shape (ny, 4), int64."""
    nx, ny, nz = (int(d) for d in dims)
    return np.tile(np.array([0, nx, 0, nz], dtype=np.int64), (ny, 1))


def forward_cone(dims: IntArray, off: IntArray, start: tuple[int, ...]) -> IntArray:
    """The cells a path from ``start`` can reach, as a region (see :func:`fan_pass`).

    Row ``iy0 + k`` holds the columns within ``k · max|off_x|`` and the heights within
    ``k · max|off_z|`` of the start's, clipped to the grid; rows behind the start are empty.

    Parameters
    ----------
    dims : numpy.ndarray
        (nx, ny, nz), int64.
    off : numpy.ndarray
        Moves, shape (A, 3), int64, every ``off[a, 1] == 1``.
    start : tuple of int
        Start cell (ix, iy, iz).

    Returns
    -------
    numpy.ndarray
        ``(x_lo, x_hi, z_lo, z_hi)`` per row, shape (ny, 4), int64 (``x_lo == x_hi`` for an
        empty row).
    """
    nx, ny, nz = (int(d) for d in dims)
    ix, iy, iz = (int(c) for c in start)
    k = np.arange(ny, dtype=np.int64) - iy
    sx = int(np.abs(off[:, 0]).max())
    sz = int(np.abs(off[:, 2]).max())
    out = np.empty((ny, 4), dtype=np.int64)
    out[:, 0] = np.maximum(ix - k * sx, 0)
    out[:, 1] = np.minimum(ix + k * sx + 1, nx)
    out[:, 2] = np.maximum(iz - k * sz, 0)
    out[:, 3] = np.minimum(iz + k * sz + 1, nz)
    out[k < 0] = (0, 0, 0, 0)
    return out
