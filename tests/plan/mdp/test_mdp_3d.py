"""§6.2's 3-D grid: the compiled Gauss-Seidel solution against checks built from the sparse
transition matrices and the reward matrix, and the fan pass against the generic sweeps."""

import numpy as np
from mdp_layouts import random_layout_3d

from harness.plan.mdp import GridMdp, thesis_3d_problem
from harness.plan.mdp.solve import gauss_seidel, policy_iteration


def sparse_q(mdp: GridMdp, V: np.ndarray) -> np.ndarray:
    """Q(s, a) = R(s, a) + γ (P^a V)(s), shape (S, A), from the public sparse matrices only."""
    R = mdp.reward_matrix()
    for a, P in enumerate(mdp.transition_matrices()):
        R[:, a] += mdp.gamma * (P @ V)
    return R


def test_thesis_3d_gauss_seidel_satisfies_the_sparse_bellman_equation() -> None:
    mdp = thesis_3d_problem()
    assert mdp.n_states == 2_250_000 and mdp.actions.n_actions == 9
    sol = mdp.solve("gauss_seidel")
    V = np.asarray(sol.values, dtype=np.float64)
    q = sparse_q(mdp, V)
    span = float(V.max() - V.min())
    residual = float(np.abs(q.max(axis=1) - V).max())
    # ‖V − V*‖ ≤ residual / (1 − γ): a contraction's fixed point is unique
    bound = residual / (1.0 - mdp.gamma)
    print(
        f"\n§6.2 grid: sparse Bellman residual {residual:.2e} (value range {span:.1f}); "
        f"‖V − V*‖ ≤ {bound:.2e}; solver's own residual {sol.residual:.2e}"
    )
    assert bound <= 1e-4 * span
    assert abs(sol.residual - residual) <= 1e-6 * span
    best = q[np.arange(q.shape[0]), sol.policy]
    assert np.all(best >= q.max(axis=1) - 1e-9 * np.maximum(1.0, np.abs(q.max(axis=1))))


def test_fan_pass_matches_generic_sweeps_and_policy_iteration() -> None:
    for seed in range(3):
        mdp = random_layout_3d(seed)
        st, r = mdp.stencil(), mdp.state_reward()
        fan = gauss_seidel(st, r, 1e-12, 10_000)
        sweeps = gauss_seidel(st, r, 1e-12, 10_000, fan=False)
        pi = policy_iteration(st, r, 1e-10, 1000)
        assert fan.iterations == 1
        np.testing.assert_allclose(fan.values, sweeps.values, atol=1e-8)
        np.testing.assert_allclose(fan.values, pi.values, atol=1e-8)
        np.testing.assert_array_equal(fan.policy, sweeps.policy)
        np.testing.assert_array_equal(fan.policy, pi.policy)
