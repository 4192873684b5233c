"""Compiled policy iteration (§6.1.2) on the grid's stencil, with an outcome table.

``T[s, b]`` is the state reached from ``s`` by move b (boundary rule of
:func:`harness.plan.mdp.solve_numba.step_target`); it is filled once per solve by
:func:`fill_targets`. One round of :func:`policy_iteration_kernel`:

1. the policy's transitions as a compact table — for each state its ``m`` outcome states and
   probabilities (the nonzeros of row s of P_π, never a matrix) and its expected reward;
2. policy evaluation, eq. (69), by in-place Gauss-Seidel sweeps with self-loop elimination,
   visiting the states by increasing distance to the goal — a goal-directed policy's
   successors are mostly nearer the goal, so a sweep meets them first and is nearly exact
   (measured on §6.1's problem at γ = 0.99: 97 sweeps over 8 rounds, against 164 when the
   order is re-sorted by value each round and sweeps alternate direction; 106 at γ = 0.999)
   — until a sweep changes no value by more than ``tol``;
3. greedy improvement, eq. (71), with the lowest-index tie rule of
   :mod:`harness.plan.mdp.solve_numba`; it stops when the policy repeats.
"""

import numpy as np
from numba import njit
from numpy.typing import NDArray

from harness.plan.mdp.solve_numba import step_target

__all__ = [
    "fill_targets",
    "greedy_table",
    "modified_policy_iteration_kernel",
    "policy_iteration_kernel",
    "towards_goal",
]

IntArray = NDArray[np.int64]
FloatArray = NDArray[np.float64]


@njit(cache=True, nogil=True)
def fill_targets(
    dims: IntArray, off: IntArray, flow: IntArray, T: IntArray
) -> None:  # pragma: no cover - compiled
    """Write the outcome table ``T`` (S, B) of a grid (nx, ny, nz) and moves ``off`` (B, 3),
    with the boundary rule of :func:`harness.plan.mdp.solve_numba.step_target`."""
    nx, ny, nz = dims[0], dims[1], dims[2]
    for ix in range(nx):
        for iy in range(ny):
            for iz in range(nz):
                s = (ix * ny + iy) * nz + iz
                for b in range(off.shape[0]):
                    T[s, b] = step_target(ix, iy, iz, b, dims, off, flow)


@njit(cache=True, nogil=True)
def greedy_table(
    V: FloatArray,
    r: FloatArray,
    T: IntArray,
    goal: int,
    K: FloatArray,
    gamma: float,
    tie: float,
    policy: IntArray,
    V_new: FloatArray,
) -> float:  # pragma: no cover - compiled; covered through harness.plan.mdp.solve
    """Bellman step and greedy policy from the outcome table; returns the residual.

    Same as :func:`harness.plan.mdp.solve_numba.bellman_greedy`, with ``T`` for the stencil
    and the dense kernel ``K`` (A, A) (at most 81 products a state, no indirection).
    """
    n_s, n_out = T.shape
    n_act = K.shape[0]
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
            for b in range(n_out):
                c += K[a, b] * w[b]
            q[a] = c
            best_q = max(best_q, c)
        tol = tie * max(1.0, abs(best_q))
        best = 0
        for a in range(n_act):
            if q[a] >= best_q - tol:
                best = a
                break
        policy[s] = best
        V_new[s] = best_q
        res = max(res, abs(best_q - V[s]))
    return res


@njit(cache=True, nogil=True)
def towards_goal(
    dims: IntArray,
    off: IntArray,
    cell_m: FloatArray,
    goal: int,
    policy: IntArray,
    dist_m: FloatArray,
) -> None:  # pragma: no cover - compiled
    """Per state, the move pointing closest to the goal (lowest index on ties) into
    ``policy`` and the distance to the goal [m] into ``dist_m`` (both shape (S,))."""
    nx, ny, nz = dims[0], dims[1], dims[2]
    gx, gy, gz = goal // (ny * nz), (goal // nz) % ny, goal % nz
    n_act = off.shape[0]
    norm = np.empty(n_act)
    for a in range(n_act):
        e = 0.0
        for k in range(3):
            e += (off[a, k] * cell_m[k]) ** 2
        norm[a] = np.sqrt(e)
    for ix in range(nx):
        for iy in range(ny):
            for iz in range(nz):
                s = (ix * ny + iy) * nz + iz
                dx = (gx - ix) * cell_m[0]
                dy = (gy - iy) * cell_m[1]
                dz = (gz - iz) * cell_m[2]
                best = 0
                best_c = -np.inf
                for a in range(n_act):
                    c = (
                        dx * off[a, 0] * cell_m[0]
                        + dy * off[a, 1] * cell_m[1]
                        + dz * off[a, 2] * cell_m[2]
                    ) / norm[a]
                    if c > best_c + 1e-9:
                        best_c = c
                        best = a
                policy[s] = best
                dist_m[s] = np.sqrt(dx * dx + dy * dy + dz * dz)


@njit(cache=True, nogil=True)
def _evaluate(
    V: FloatArray,
    order: IntArray,
    tgt: IntArray,
    coef: FloatArray,
    base: FloatArray,
    tol: float,
    max_sweeps: int,
) -> int:  # pragma: no cover - compiled
    """Gauss-Seidel sweeps ``V[s] ← base[s] + Σ_k coef[s, k] V[tgt[s, k]]`` in ``order``.

    The table has the self-loops eliminated (``coef = γ p / (1 − γ p_self)``, ``base`` the
    expected reward over ``1 − γ p_self``; the goal's row is empty). Returns the sweeps made.
    """
    n_s, m = tgt.shape
    for sweep in range(max_sweeps):
        change = 0.0
        for i in range(n_s):
            s = order[i]
            v = base[s]
            for k in range(m):
                v += coef[s, k] * V[tgt[s, k]]
            d = abs(v - V[s])
            if d > change:
                change = d
            V[s] = v
        if change <= tol:
            return sweep + 1
    return max_sweeps


@njit(cache=True, nogil=True)
def _policy_table(
    policy: IntArray,
    r: FloatArray,
    T: IntArray,
    goal: int,
    nzb: IntArray,
    nzp: FloatArray,
    gamma: float,
    tgt: IntArray,
    coef: FloatArray,
    base: FloatArray,
) -> None:  # pragma: no cover - compiled
    """P_π's rows as a table, self-loops eliminated (eq. (69) per state), into tgt/coef/base."""
    n_s = T.shape[0]
    m = nzb.shape[1]
    for s in range(n_s):
        if s == goal:
            for k in range(m):
                coef[s, k] = 0.0
                tgt[s, k] = 0
            base[s] = 0.0
            continue
        a = policy[s]
        acc = 0.0
        p_self = 0.0
        j = 0
        for k in range(m):
            p = nzp[a, k]
            t = T[s, nzb[a, k]]
            acc += p * r[t]
            if t == s:
                p_self += p
            else:
                tgt[s, j] = t
                coef[s, j] = gamma * p
                j += 1
        inv = 1.0 / (1.0 - gamma * p_self)
        for k in range(m):
            coef[s, k] = coef[s, k] * inv if k < j else 0.0
            if k >= j:
                tgt[s, k] = 0
        base[s] = acc * inv


@njit(cache=True, nogil=True)
def modified_policy_iteration_kernel(
    r: FloatArray,
    T: IntArray,
    goal: int,
    nzb: IntArray,
    nzp: FloatArray,
    K: FloatArray,
    gamma: float,
    tie: float,
    policy: IntArray,
    order: IntArray,
    V: FloatArray,
    tol: float,
    max_iter: int,
    sweeps_per_eval: int,
) -> tuple[int, float]:  # pragma: no cover - compiled
    """Modified policy iteration into ``V`` and ``policy``: a greedy Bellman step, then
    ``sweeps_per_eval`` Gauss-Seidel sweeps of its policy, until the Bellman residual of ``V``
    is at most ``tol``. Returns the rounds and that residual."""
    n_s = T.shape[0]
    m = nzb.shape[1]
    tgt = np.zeros((n_s, m), dtype=np.int64)
    coef = np.zeros((n_s, m))
    base = np.zeros(n_s)
    V_new = np.empty(n_s)
    res = np.inf
    rounds = 0
    for rounds in range(1, max_iter + 1):  # noqa: B007
        res = greedy_table(V, r, T, goal, K, gamma, tie, policy, V_new)
        if res <= tol:
            break
        V[:] = V_new
        _policy_table(policy, r, T, goal, nzb, nzp, gamma, tgt, coef, base)
        _evaluate(V, order, tgt, coef, base, -1.0, sweeps_per_eval)
    return rounds, res


@njit(cache=True, nogil=True)
def policy_iteration_kernel(
    r: FloatArray,
    T: IntArray,
    goal: int,
    nzb: IntArray,
    nzp: FloatArray,
    K: FloatArray,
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
    tgt = np.zeros((n_s, m), dtype=np.int64)
    coef = np.zeros((n_s, m))
    base = np.zeros(n_s)
    new = np.empty(n_s, dtype=np.int64)
    V_new = np.empty(n_s)
    order = first_order
    sweeps = 0
    res = np.inf
    rounds = 0
    for rounds in range(1, max_iter + 1):  # noqa: B007
        _policy_table(policy, r, T, goal, nzb, nzp, gamma, tgt, coef, base)
        sweeps += _evaluate(V, order, tgt, coef, base, tol, max_sweeps)
        res = greedy_table(V, r, T, goal, K, gamma, tie, new, V_new)
        same = True
        for s in range(n_s):
            if new[s] != policy[s]:
                same = False
                policy[s] = new[s]
        if same:
            break
    return rounds, sweeps, res
