"""§6.2's 3-D grid: the compiled Gauss-Seidel solution against checks built from the sparse
transition matrices and the reward matrix, the fan pass against the generic sweeps, and the
planner's solve over a forward cone against the whole grid's."""

import numpy as np
from mdp_layouts import random_layout_3d

from harness.plan.mdp import GridMdp, layout_3d_problem, thesis_3d_problem
from harness.plan.mdp.fan_solve import FanWorkspace
from harness.plan.mdp.grid3d import CorridorMdp
from harness.plan.mdp.solve import gauss_seidel, policy_iteration


def sparse_q(mdp: GridMdp, V: np.ndarray) -> np.ndarray:
    """Q(s, a) = R(s, a) + γ (P^a V)(s), shape (S, A), from the public sparse matrices only
    (one P^a at a time: all nine of the 3-D grid hold about a gigabyte)."""
    R = mdp.reward_matrix()
    for a in range(mdp.actions.n_actions):
        R[:, a] += mdp.gamma * (mdp.transition_matrix(a) @ V)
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


def _cone_mask(region: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    mask = np.zeros(shape, dtype=bool)
    for iy, (x0, x1, z0, z1) in enumerate(region):
        mask[x0:x1, iy, z0:z1] = True
    return mask.ravel()


def test_solve_from_a_cell_is_the_whole_solution_on_its_forward_cone() -> None:
    """The planner's solve (reward and pass over the cells a path from the start can reach,
    into reused arrays) gives the whole grid's values, policy and path on those cells."""
    base = layout_3d_problem()
    line_z = np.linspace(base.origin_m[2] + 600.0, base.origin_m[2] + 300.0, base.shape[1])
    corridor = CorridorMdp(
        base.shape, base.cell_m, base.origin_m, base.actions, base.goal,
        np.repeat(base.intruders_m, 3, axis=0), base.reward_spec, base.gamma,
        0.02, 0.01, 0.0, line_z,
    )  # fmt: skip
    work = FanWorkspace.for_states(corridor.n_states)
    for mdp in [random_layout_3d(seed) for seed in range(3)] + [corridor]:
        full = mdp.solve("gauss_seidel")
        nx, ny, nz = mdp.shape
        ws = work if mdp is corridor else FanWorkspace.for_states(mdp.n_states)
        for start in [(nx // 2, 0, nz // 2), (1, ny // 5, nz - 2), (nx - 1, ny // 3, 0)]:
            sol = mdp.solve_from(start, ws)
            assert sol.region is not None
            inside = _cone_mask(sol.region, mdp.shape)
            assert inside[np.ravel_multi_index(start, mdp.shape)]
            assert 0 < inside.sum() < mdp.n_states
            np.testing.assert_allclose(sol.values[inside], full.values[inside], rtol=0, atol=1e-9)
            np.testing.assert_array_equal(sol.policy[inside], full.policy[inside])
            np.testing.assert_array_equal(
                mdp.most_likely_path(sol.policy, start, ny),
                mdp.most_likely_path(full.policy, start, ny),
            )


def test_solve_picks_the_exact_pass_on_a_fan_and_policy_iteration_elsewhere() -> None:
    from harness.plan.mdp import thesis_2d_problem

    fan = layout_3d_problem()
    auto = fan.solve()
    assert auto.method == "gauss_seidel" and auto.iterations == 1
    assert np.array_equal(auto.policy, fan.solve("gauss_seidel").policy)
    compass = thesis_2d_problem()
    assert compass.solve().method == "policy_iteration"
    assert np.array_equal(compass.solve().policy, compass.solve("policy_iteration").policy)
