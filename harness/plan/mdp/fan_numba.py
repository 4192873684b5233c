"""Compiled pass of a forward-fan grid MDP (every move one cell along y): §6.2's 3-D grid.

When every move advances one cell north (the 9-move fan of Fig 6.8), a state's successors
other than itself all lie in the next row ``iy + 1``; visiting rows from the north edge down
(Gauss-Seidel, in place) finds them final, so one pass with self-loop elimination (see
:mod:`harness.plan.mdp.solve_numba`) is the exact solution, and a Jacobi pass (the Bellman
operator, self-loops as transitions) measures its residual. The work of a column
``(ix, iy, ·)`` is laid out along z so that the compiler vectorises it: the outcome values
``w[b, z]`` of the 9 moves, then ``q[a, z] = Σ_b K[a, b] w[b, z]`` and the probability of
staying in place ``p_a(z)`` (off-grid outcomes), then the greedy choice with the lowest-index
tie rule.
"""

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["fan_pass"]

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.floating]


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
) -> float:  # pragma: no cover - compiled; covered through harness.plan.mdp.solve
    """One pass over the grid, rows from the north edge down; returns ``max |V_out − V_in|``.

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
    """
    nx, ny, nz = dims[0], dims[1], dims[2]
    n_act = K.shape[0]
    w = np.empty((n_act, nz))
    q = np.empty((n_act, nz))
    best_q = np.empty(nz)
    col_ok = np.empty(n_act, dtype=np.bool_)
    res = 0.0
    for iy in range(ny - 1, -1, -1):
        for ix in range(nx):
            base = (ix * ny + iy) * nz
            interior = True
            for b in range(n_act):
                jx = ix + off[b, 0]
                jy = iy + off[b, 1]
                dz = off[b, 2]
                col_ok[b] = 0 <= jx < nx and 0 <= jy < ny
                if col_ok[b]:
                    tb = (jx * ny + jy) * nz + dz
                    lo = max(0, -dz)
                    hi = min(nz, nz - dz)
                    for iz in range(lo, hi):
                        w[b, iz] = r[tb + iz] + gamma * V_in[tb + iz]
                    for iz in range(0, lo):
                        w[b, iz] = 0.0
                    for iz in range(hi, nz):
                        w[b, iz] = 0.0
                else:
                    interior = False
                    for iz in range(nz):
                        w[b, iz] = 0.0
            for a in range(n_act):  # the bulk, vectorised along z: Σ_b K[a, b] w[b, z]
                for iz in range(nz):
                    q[a, iz] = 0.0
                for b in range(n_act):
                    k = K[a, b]
                    if k != 0.0:
                        for iz in range(nz):
                            q[a, iz] += k * w[b, iz]
            # outcomes off the grid stay in place: only the bottom and top cells of an
            # interior column, every cell of a column at the grid's edge
            n_fix = 2 if interior else nz
            for j in range(n_fix):
                iz = (0 if j == 0 else nz - 1) if interior else j
                if interior and j == 1 and nz == 1:
                    break
                rs = r[base + iz]
                for a in range(n_act):
                    p_stay = 0.0
                    for b in range(n_act):
                        jz = iz + off[b, 2]
                        if not col_ok[b] or jz < 0 or jz >= nz:
                            p_stay += K[a, b]
                    if p_stay > 0.0:
                        if eliminate:
                            q[a, iz] = (q[a, iz] + p_stay * rs) / (1.0 - gamma * p_stay)
                        else:
                            q[a, iz] += p_stay * (rs + gamma * V_in[base + iz])
            for iz in range(nz):
                best_q[iz] = q[0, iz]
            for a in range(1, n_act):
                for iz in range(nz):
                    best_q[iz] = max(best_q[iz], q[a, iz])
            for iz in range(nz):
                s = base + iz
                bq = best_q[iz]
                tol = tie * max(1.0, abs(bq))
                best = 0
                for a in range(n_act):
                    if q[a, iz] >= bq - tol:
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
