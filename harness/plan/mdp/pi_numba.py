"""Compiled policy iteration (§6.1.2) on the grid's stencil, with an outcome table.

``T[s, b]`` is the state reached from ``s`` by move b (``s`` itself off the grid); it is
filled once per solve by :func:`fill_targets`. One round of :func:`policy_iteration_kernel`:

1. the policy's transitions as a compact table — for each state its ``m`` outcome states and
   probabilities (the nonzeros of row s of P_π, never a matrix) and its expected reward;
2. policy evaluation, eq. (69), by in-place Gauss-Seidel sweeps with self-loop elimination,
   visiting the states in decreasing order of the previous round's values (first round:
   increasing distance to the goal) — along a policy's flow the value grows towards the goal,
   so this order meets a state's successors before the state and a sweep is nearly exact —
   alternately forwards and backwards, until a sweep changes no value by more than ``tol``;
3. greedy improvement, eq. (71), with the lowest-index tie rule of
   :mod:`harness.plan.mdp.solve_numba`; it stops when the policy repeats.
"""

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["fill_targets", "greedy_table", "policy_iteration_kernel"]

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]


@njit(cache=True, nogil=True)
def fill_targets(dims: IntArray, off: IntArray, T: IntArray) -> None:  # pragma: no cover
    """Write the outcome table ``T`` (S, B) of a grid (nx, ny, nz) and moves ``off`` (B, 3)."""
    nx, ny, nz = dims[0], dims[1], dims[2]
    for ix in range(nx):
        for iy in range(ny):
            for iz in range(nz):
                s = (ix * ny + iy) * nz + iz
                for b in range(off.shape[0]):
                    jx, jy, jz = ix + off[b, 0], iy + off[b, 1], iz + off[b, 2]
                    if 0 <= jx < nx and 0 <= jy < ny and 0 <= jz < nz:
                        T[s, b] = (jx * ny + jy) * nz + jz
                    else:
                        T[s, b] = s


@njit(cache=True, nogil=True)
def greedy_table(
    V: FloatArray,
    r: FloatArray,
    T: IntArray,
    goal: int,
    nzb: IntArray,
    nzp: FloatArray,
    gamma: float,
    tie: float,
    policy: IntArray,
    V_new: FloatArray,
) -> float:  # pragma: no cover - compiled; covered through harness.plan.mdp.solve
    """Bellman step and greedy policy from the outcome table; returns the residual.

    Same as :func:`harness.plan.mdp.solve_numba.bellman_greedy`, with ``T`` for the stencil.
    """
    n_s, n_out = T.shape
    n_act, m = nzb.shape
    w = np.empty(n_out)
    q = np.empty(n_act)
    res = 0.0
    for s in range(n_s):
        if s == goal:
            policy[s] = 0
            V_new[s] = 0.0
            res = max(res, abs(V[s]))
            continue
        for b in range(n_out):
            t = T[s, b]
            w[b] = r[t] + gamma * V[t]
        best_q = -np.inf
        for a in range(n_act):
            c = 0.0
            for k in range(m):
                c += nzp[a, k] * w[nzb[a, k]]
            q[a] = c
            if c > best_q:
                best_q = c
        tol = tie * max(1.0, abs(best_q))
        best = 0
        for a in range(n_act):
            if q[a] >= best_q - tol:
                best = a
                break
        policy[s] = best
        V_new[s] = q[best]
        res = max(res, abs(q[best] - V[s]))
    return res


@njit(cache=True, nogil=True)
def _evaluate(
    V: FloatArray,
    order: IntArray,
    tgt: IntArray,
    pr: FloatArray,
    rew: FloatArray,
    goal: int,
    gamma: float,
    tol: float,
    max_sweeps: int,
) -> int:  # pragma: no cover - compiled
    """Gauss-Seidel evaluation of one policy's table in ``order``; returns the sweeps made."""
    n_s, m = tgt.shape
    for sweep in range(max_sweeps):
        change = 0.0
        for i in range(n_s):
            s = order[i] if sweep % 2 == 0 else order[n_s - 1 - i]
            if s == goal:
                continue
            c = rew[s]
            ps = 0.0
            for k in range(m):
                t = tgt[s, k]
                if t == s:
                    ps += pr[s, k]
                else:
                    c += gamma * pr[s, k] * V[t]
            v = c / (1.0 - gamma * ps)
            d = abs(v - V[s])
            if d > change:
                change = d
            V[s] = v
        if change <= tol:
            return sweep + 1
    return max_sweeps


@njit(cache=True, nogil=True)
def policy_iteration_kernel(
    r: FloatArray,
    T: IntArray,
    goal: int,
    nzb: IntArray,
    nzp: FloatArray,
    gamma: float,
    tie: float,
    policy: IntArray,
    first_order: IntArray,
    V: FloatArray,
    tol: float,
    max_iter: int,
    max_sweeps: int,
) -> tuple[int, int, float]:  # pragma: no cover - compiled
    """Policy iteration from ``policy`` (π_0, updated in place) into ``V`` (S,).

    Returns the improvement rounds, the evaluation sweeps in all and the final residual.
    """
    n_s = T.shape[0]
    m = nzb.shape[1]
    tgt = np.empty((n_s, m), dtype=np.int64)
    pr = np.empty((n_s, m))
    rew = np.empty(n_s)
    new = np.empty(n_s, dtype=np.int64)
    V_new = np.empty(n_s)
    order = first_order.copy()
    sweeps = 0
    res = np.inf
    rounds = 0
    for rounds in range(1, max_iter + 1):  # noqa: B007
        for s in range(n_s):
            a = policy[s]
            acc = 0.0
            for k in range(m):
                t = T[s, nzb[a, k]]
                tgt[s, k] = t
                pr[s, k] = nzp[a, k]
                acc += nzp[a, k] * r[t]
            rew[s] = acc
        rew[goal] = 0.0
        sweeps += _evaluate(V, order, tgt, pr, rew, goal, gamma, tol, max_sweeps)
        res = greedy_table(V, r, T, goal, nzb, nzp, gamma, tie, new, V_new)
        same = True
        for s in range(n_s):
            if new[s] != policy[s]:
                same = False
                policy[s] = new[s]
        if same:
            break
        order = np.argsort(-V)
    return rounds, sweeps, res
