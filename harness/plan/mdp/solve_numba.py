"""Compiled stencil kernels of the grid MDP: Gauss-Seidel sweeps and the greedy Bellman step.

Every kernel works on the grid's stencil, never on a matrix: a cell (ix, iy, iz) of a grid of
shape (nx, ny, nz) (2-D grids pass nz = 1) is the state ``s = (ix · ny + iy) · nz + iz`` (C
order) and its outcome b lands in the cell ``+ off[b]``, with the boundary rule of
:func:`step_target`. The slip kernel is given sparse: ``nzb[a, k]`` the outcome and
``nzp[a, k]`` its probability (0 pads). The goal is absorbing with value 0; ``r`` is the
reward of arriving in a cell (:mod:`harness.plan.mdp.reward`).

Self-loop elimination: when outcomes of action a stay in place with total probability p_a,
the Bellman equation of that state under a is ``Q = c_a + γ p_a V(s)`` (c_a the part through
the other cells and the reward of staying, ``p_a r(s)``), and the fixed point over all actions
is exactly ``V(s) = max_a c_a / (1 − γ p_a)`` (each line's fixed point; the largest
dominates). A sweep therefore never iterates on a state's own value.

Ties: an action is taken as the best when its value is within ``tie · max(1, |best|)`` of the
largest, and among those the lowest index wins — in every kernel, so that solvers agree; the
value is the largest.
"""

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["bellman_greedy", "gauss_seidel_sweep", "step_many", "step_target"]

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.floating]


@njit(cache=True, nogil=True, inline="always")
def _pick(q: FloatArray, n: int, tie: float) -> int:  # pragma: no cover - compiled
    """Lowest index whose value is within the tie tolerance of the largest."""
    best = q[0]
    for a in range(1, n):
        if q[a] > best:
            best = q[a]
    tol = tie * max(1.0, abs(best))
    for a in range(n):
        if q[a] >= best - tol:
            return a
    return 0


@njit(cache=True, nogil=True, inline="always")
def step_target(
    ix: int, iy: int, iz: int, b: int, dims: IntArray, off: IntArray, flow: IntArray
) -> int:  # pragma: no cover - compiled
    """State reached from cell (ix, iy, iz) by move b, with the grid's boundary rule.

    A coordinate that would leave the grid is clipped to it (the UAV slides along the
    boundary), except on a flow axis (``flow[k] = 1``: every move advances along it, the 3-D
    fan's y): beyond its end the UAV has left the planning window, and the move stays in place.
    """
    nx, ny, nz = dims[0], dims[1], dims[2]
    jx, jy, jz = ix + off[b, 0], iy + off[b, 1], iz + off[b, 2]
    if jx < 0 or jx >= nx:
        if flow[0]:
            return (ix * ny + iy) * nz + iz
        jx = 0 if jx < 0 else nx - 1
    if jy < 0 or jy >= ny:
        if flow[1]:
            return (ix * ny + iy) * nz + iz
        jy = 0 if jy < 0 else ny - 1
    if jz < 0 or jz >= nz:
        if flow[2]:
            return (ix * ny + iy) * nz + iz
        jz = 0 if jz < 0 else nz - 1
    return (jx * ny + jy) * nz + jz


@njit(cache=True, nogil=True)
def step_many(
    states: IntArray, moves: IntArray, dims: IntArray, off: IntArray, flow: IntArray
) -> IntArray:  # pragma: no cover - compiled
    """States reached from ``states`` (M,) by ``moves`` (M,), with :func:`step_target`."""
    ny, nz = dims[1], dims[2]
    out = np.empty_like(states)
    for i in range(states.size):
        s = states[i]
        ix, rest = s // (ny * nz), s % (ny * nz)
        out[i] = step_target(ix, rest // nz, rest % nz, moves[i], dims, off, flow)
    return out


@njit(cache=True, nogil=True)
def gauss_seidel_sweep(
    V: FloatArray,
    r: FloatArray,
    policy: IntArray,
    fixed: bool,
    goal: int,
    dims: IntArray,
    off: IntArray,
    flow: IntArray,
    nzb: IntArray,
    nzp: FloatArray,
    gamma: float,
    axes: IntArray,
    reverse: IntArray,
    tie: float,
) -> float:  # pragma: no cover - compiled; covered through harness.plan.mdp.solve
    """One in-place Gauss-Seidel sweep; returns the largest change of a value.

    Parameters
    ----------
    V : numpy.ndarray
        Values, shape (S,), updated in place (float32 or float64).
    r : numpy.ndarray
        Reward of arriving in each cell, shape (S,), same dtype as ``V``.
    policy : numpy.ndarray
        Actions, shape (S,), int64: read when ``fixed`` (policy evaluation), else written.
    fixed : bool
        Evaluate ``policy`` instead of maximising over the actions.
    goal : int
        Goal state (absorbing, value 0, skipped).
    dims : numpy.ndarray
        (nx, ny, nz), int64.
    off : numpy.ndarray
        Outcome offsets in cells, shape (B, 3), int64.
    nzb, nzp : numpy.ndarray
        Sparse slip kernel: outcome indices (int64) and probabilities, shapes (A, m).
    gamma : float
        Discount factor.
    axes : numpy.ndarray
        Loop nesting, outermost first: a permutation of (0, 1, 2), int64.
    reverse : numpy.ndarray
        Per grid axis, 1 to sweep it downwards, shape (3,), int64.
    tie : float
        Relative tie tolerance of the greedy choice.
    """
    ny, nz = dims[1], dims[2]
    n_out = off.shape[0]
    n_act, m = nzb.shape
    w = np.empty(n_out, dtype=np.float64)
    stay = np.empty(n_out, dtype=np.bool_)
    q = np.empty(n_act, dtype=np.float64)
    idx = np.empty(3, dtype=np.int64)
    n0, n1, n2 = dims[axes[0]], dims[axes[1]], dims[axes[2]]
    change = 0.0
    for k0 in range(n0):
        idx[axes[0]] = n0 - 1 - k0 if reverse[axes[0]] else k0
        for k1 in range(n1):
            idx[axes[1]] = n1 - 1 - k1 if reverse[axes[1]] else k1
            for k2 in range(n2):
                idx[axes[2]] = n2 - 1 - k2 if reverse[axes[2]] else k2
                ix, iy, iz = idx[0], idx[1], idx[2]
                s = (ix * ny + iy) * nz + iz
                if s == goal:
                    continue
                for b in range(n_out):
                    t = step_target(ix, iy, iz, b, dims, off, flow)
                    stay[b] = t == s
                    w[b] = 0.0 if t == s else r[t] + gamma * V[t]
                a0 = policy[s] if fixed else 0
                a1 = a0 + 1 if fixed else n_act
                for a in range(a0, a1):
                    c = 0.0
                    ps = 0.0
                    for k in range(m):
                        p = nzp[a, k]
                        if p == 0.0:
                            continue
                        b = nzb[a, k]
                        if stay[b]:
                            ps += p
                        else:
                            c += p * w[b]
                    q[a - a0] = (c + ps * r[s]) / (1.0 - gamma * ps)
                if fixed:
                    v = q[0]
                else:
                    best = _pick(q, n_act, tie)
                    v = q[0]
                    for a in range(1, n_act):
                        v = max(v, q[a])
                    policy[s] = best
                d = abs(v - V[s])
                if d > change:
                    change = d
                V[s] = v
    return change


@njit(cache=True, nogil=True)
def bellman_greedy(
    V: FloatArray,
    r: FloatArray,
    goal: int,
    dims: IntArray,
    off: IntArray,
    flow: IntArray,
    nzb: IntArray,
    nzp: FloatArray,
    gamma: float,
    tie: float,
    policy: IntArray,
    V_new: FloatArray,
) -> float:  # pragma: no cover - compiled; covered through harness.plan.mdp.solve
    """The Bellman operator and its greedy policy (Jacobi, self-loops kept as transitions).

    ``Q(s, a) = Σ_b K[a, b] (r(t_b) + γ V(t_b))`` with ``t_b`` the outcome cell (``s`` itself
    off the grid); writes the greedy policy (eqs. (71), (73)) and ``V_new = max_a Q`` and
    returns ``max |V_new − V|``, the Bellman residual. Arguments as in
    :func:`gauss_seidel_sweep`; ``policy`` and ``V_new`` have shape (S,) and are written.
    """
    nx, ny, nz = dims[0], dims[1], dims[2]
    n_out = off.shape[0]
    n_act, m = nzb.shape
    w = np.empty(n_out, dtype=np.float64)
    q = np.empty(n_act, dtype=np.float64)
    res = 0.0
    for ix in range(nx):
        for iy in range(ny):
            for iz in range(nz):
                s = (ix * ny + iy) * nz + iz
                if s == goal:
                    policy[s] = 0
                    V_new[s] = 0.0
                    res = max(res, abs(V[s]))
                    continue
                for b in range(n_out):
                    t = step_target(ix, iy, iz, b, dims, off, flow)
                    w[b] = r[t] + gamma * V[t]
                for a in range(n_act):
                    c = 0.0
                    for k in range(m):
                        c += nzp[a, k] * w[nzb[a, k]]
                    q[a] = c
                best = _pick(q, n_act, tie)
                v = q[0]
                for a in range(1, n_act):
                    v = max(v, q[a])
                policy[s] = best
                V_new[s] = v
                res = max(res, abs(v - V[s]))
    return res
