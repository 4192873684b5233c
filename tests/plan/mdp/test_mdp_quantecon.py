"""Our solvers against quantecon's DiscreteDP policy iteration on the same sparse matrices."""

import numpy as np
import pytest
import scipy.sparse
from mdp_layouts import random_layout_2d, random_layout_3d
from quantecon.markov import DiscreteDP

from harness.plan.mdp import GridMdp, thesis_2d_problem

SEEDS = range(12)


def quantecon_dp(mdp: GridMdp) -> DiscreteDP:
    """DiscreteDP in the state-action-pairs form: R (S·A,), Q sparse (S·A, S)."""
    n_s, n_a = mdp.n_states, mdp.actions.n_actions
    R = mdp.reward_matrix()  # (S, A)
    Q = scipy.sparse.vstack(mdp.transition_matrices(), format="csr")  # row a·S + s
    s_idx = np.tile(np.arange(n_s), n_a)
    a_idx = np.repeat(np.arange(n_a), n_s)
    return DiscreteDP(R.T.ravel(), Q, mdp.gamma, s_idx, a_idx)


def q_values(mdp: GridMdp, V: np.ndarray) -> np.ndarray:
    """Q(s, a) = R(s, a) + γ (P^a V)(s), shape (S, A), from the sparse matrices."""
    R = mdp.reward_matrix()
    return R + mdp.gamma * np.column_stack([m @ V for m in mdp.transition_matrices()])


def assert_same_solution(mdp: GridMdp, method: str) -> None:
    ours = mdp.solve(method)
    ref = quantecon_dp(mdp).solve(method="policy_iteration")
    np.testing.assert_allclose(ours.values, ref.v, rtol=0.0, atol=1e-8)
    differ = np.flatnonzero(ours.policy != ref.sigma)
    if differ.size:  # only where two actions are optimal to within rounding (a tie)
        q = q_values(mdp, ref.v)
        gap = np.abs(q[differ, ours.policy[differ]] - q[differ, ref.sigma[differ]])
        assert gap.max() < 1e-9, f"{differ.size} states with different policies"
    assert ours.residual < 1e-8


@pytest.mark.parametrize(
    "method", ["policy_iteration", "modified_policy_iteration", "gauss_seidel"]
)
def test_thesis_2d_problem_matches_quantecon(method: str) -> None:
    mdp = thesis_2d_problem()
    ours = mdp.solve(method)
    ref = quantecon_dp(mdp).solve(method="policy_iteration")
    np.testing.assert_allclose(ours.values, ref.v, rtol=0.0, atol=1e-8)
    np.testing.assert_array_equal(ours.policy, ref.sigma)


@pytest.mark.parametrize("seed", SEEDS)
def test_random_2d_layouts_match_quantecon(seed: int) -> None:
    assert_same_solution(random_layout_2d(seed), "policy_iteration")


@pytest.mark.parametrize("seed", SEEDS)
def test_policy_iteration_and_modified_policy_iteration_agree(seed: int) -> None:
    mdp = random_layout_2d(seed)
    pi = mdp.solve("policy_iteration")
    mpi = mdp.solve("modified_policy_iteration")
    gs = mdp.solve("gauss_seidel")
    np.testing.assert_array_equal(pi.policy, mpi.policy)
    np.testing.assert_array_equal(pi.policy, gs.policy)
    np.testing.assert_allclose(mpi.values, pi.values, atol=1e-8)


@pytest.mark.parametrize("seed", range(3))
def test_small_3d_fan_matches_quantecon(seed: int) -> None:
    big = random_layout_3d(seed)
    # a 3-D grid small enough for quantecon's sparse policy iteration
    mdp = GridMdp(
        (9, 12, 8),
        big.cell_m,
        big.origin_m,
        big.actions,
        (4, 10, 3),
        big.intruders_m[:, :] * np.array([0.4, 0.3, 0.5]),
        big.reward_spec,
        big.gamma,
    )
    assert_same_solution(mdp, "gauss_seidel")
    assert_same_solution(mdp, "policy_iteration")
