"""The grid MDP's model: kernels of eq. (63)/Fig 6.2 and L1471, states, boundary, rewards."""

import numpy as np
import pytest

from harness.plan.mdp import (
    LAYOUT_2D,
    LAYOUT_3D,
    CorridorMdp,
    GridMdp,
    MdpError,
    RewardSpec,
    actions_2d,
    actions_3d,
    chapter6_2d,
    layout_3d_problem,
    thesis_2d_problem,
    thesis_3d_problem,
)


def test_2d_kernel_is_fig_6_2_rotated() -> None:
    acts = actions_2d()
    k = dict(zip(acts.names, acts.kernel[acts.names.index("N")], strict=True))
    assert k == pytest.approx(
        {"N": 0.9, "NE": 0.04, "NW": 0.04, "E": 0.01, "W": 0.01, "S": 0, "SE": 0, "SW": 0}
    )
    east = dict(zip(acts.names, acts.kernel[acts.names.index("E")], strict=True))
    assert east["E"] == 0.9 and east["NE"] == east["SE"] == 0.04
    assert east["N"] == east["S"] == 0.01 and east["W"] == 0.0
    np.testing.assert_allclose(acts.kernel.sum(axis=1), 1.0)
    # each move is a unit step of its compass direction, (x east, y north)
    assert acts.offsets[acts.names.index("NW")].tolist() == [-1, 1]


def test_3d_kernel_is_l1471_over_the_fan() -> None:
    acts = actions_3d()
    assert np.all(acts.offsets[:, 1] == 1)  # every move advances one cell north
    n = dict(zip(acts.names, acts.kernel[0], strict=True))
    assert n == pytest.approx(
        {
            "N": 0.9,
            "NE": 0.04,
            "NW": 0.04,
            "Up": 0.01,
            "Down": 0.01,
            "Up-E": 0,
            "Up-W": 0,
            "Down-E": 0,
            "Down-W": 0,
        }
    )
    assert acts.offsets[acts.names.index("Up")].tolist() == [0, 1, 1]
    np.testing.assert_allclose(acts.kernel.sum(axis=1), 1.0)
    np.testing.assert_allclose(np.diag(acts.kernel), 0.9)  # reflection keeps 0.9 everywhere
    ne = dict(zip(acts.names, acts.kernel[acts.names.index("NE")], strict=True))
    assert ne["N"] == pytest.approx(0.08) and ne["Up-E"] == ne["Down-E"] == pytest.approx(0.01)


def test_state_index_is_c_order_and_cells_round_trip() -> None:
    mdp = thesis_2d_problem()
    assert mdp.n_states == 1600
    cell = (7, 31)
    p = mdp.centre_m(cell)
    assert mdp.cell_of(p) == cell
    assert mdp.cell_of(p + np.array([1e5, -1e5])) == (39, 0)  # clipped
    s = np.ravel_multi_index(cell, mdp.shape)
    assert s == 7 * 40 + 31
    np.testing.assert_allclose(mdp.centre_m((0, 0)), LAYOUT_2D.origin_m)


def test_transition_matrices_rows_and_boundary_self_loops() -> None:
    mdp = thesis_2d_problem()
    mats = mdp.transition_matrices()
    assert len(mats) == 8
    for m in mats:
        np.testing.assert_allclose(np.asarray(m.sum(axis=1)).ravel(), 1.0)
    north = mats[0]
    corner = int(np.ravel_multi_index((0, 39), mdp.shape))  # north-west corner
    # clipped to the grid: N, NW and W stay (0.9 + 0.04 + 0.01), NE and E slide east
    assert north[corner, corner] == pytest.approx(0.95)
    east = int(np.ravel_multi_index((1, 39), mdp.shape))
    assert north[corner, east] == pytest.approx(0.05)
    g = mdp.goal_state
    assert all(m[g, g] == pytest.approx(1.0) for m in mats)


def test_3d_boundary_slides_and_the_last_row_absorbs() -> None:
    acts = actions_3d()
    mdp = GridMdp(
        (5, 6, 4),
        (100.0, 100.0, 10.0),
        np.zeros(3),
        acts,
        (2, 4, 0),
        np.zeros((0, 3)),
        RewardSpec(),
        0.99,
    )
    targets = mdp.outcome_targets()
    floor = int(np.ravel_multi_index((2, 1, 0), mdp.shape))
    down = acts.names.index("Down")
    assert targets[down, floor] == np.ravel_multi_index((2, 2, 0), mdp.shape)  # Down → N
    up_w = acts.names.index("Up-W")
    corner = int(np.ravel_multi_index((0, 1, 3), mdp.shape))
    assert targets[up_w, corner] == np.ravel_multi_index((0, 2, 3), mdp.shape)
    last = int(np.ravel_multi_index((3, 5, 2), mdp.shape))
    assert np.all(targets[:, last] == last)  # beyond the window: stays
    south = np.ravel_multi_index(np.indices(mdp.shape)[:, :, :5].reshape(3, -1), mdp.shape)
    assert np.all(targets[:, south] != south)  # no self-loop before the last row


def test_reward_matches_eqs_65_66_by_hand() -> None:
    mdp = thesis_2d_problem()
    spec = mdp.reward_spec
    r = mdp.state_reward()
    rng = np.random.default_rng(3)
    for s in rng.integers(0, mdp.n_states, 50):
        cell = np.unravel_index(s, mdp.shape)
        if s == mdp.goal_state:
            continue
        p = mdp.centre_m(cell)
        d = np.linalg.norm(mdp.intruders_m - p, axis=1)
        r1 = np.sum((np.minimum(d, spec.sensing_range_m) - spec.d_safe_m) * spec.w_intruder)
        r2 = (spec.sensing_range_m - np.linalg.norm(mdp.centre_m(mdp.goal) - p)) * spec.w_goal
        bound = len(d) * spec.w_intruder * (spec.sensing_range_m - spec.d_safe_m)
        bound += spec.w_goal * spec.sensing_range_m
        want = r1 + r2 - bound - spec.step_cost - spec.collision_penalty * np.sum(d < spec.d_safe_m)
        assert r[s] == pytest.approx(want, abs=1e-9)
    assert r[mdp.goal_state] == spec.goal_reward
    assert np.max(np.delete(r, mdp.goal_state)) <= -spec.step_cost  # every step costs


def test_reward_matrix_is_expected_reward_of_arrival() -> None:
    mdp = thesis_2d_problem()
    R = mdp.reward_matrix()
    r = mdp.state_reward()
    for a, m in enumerate(mdp.transition_matrices()):
        want = m @ r
        want[mdp.goal_state] = 0.0
        np.testing.assert_allclose(R[:, a], want, atol=1e-12)


def test_bad_input_names_the_field() -> None:
    with pytest.raises(MdpError, match="goal_m"):
        chapter6_2d(np.zeros(2), np.array([900.0, 0.0]), np.zeros((0, 2)), origin_m=np.zeros(2))
    with pytest.raises(MdpError, match="start_m"):  # start and goal farther apart than 800 m
        chapter6_2d(np.zeros(2), np.array([5000.0, 0.0]), np.zeros((0, 2)))
    centred = chapter6_2d(np.zeros(2), np.array([600.0, 0.0]), np.zeros((0, 2)))
    assert centred.contains(np.zeros(2)) and centred.goal == centred.cell_of([600.0, 0.0])
    with pytest.raises(MdpError, match="gamma"):
        GridMdp(
            (4, 4),
            (1.0, 1.0),
            np.zeros(2),
            actions_2d(),
            (0, 0),
            np.zeros((0, 2)),
            RewardSpec(),
            1.0,
        )
    with pytest.raises(ValueError, match="step_cost"):
        RewardSpec(step_cost=0.0)
    with pytest.raises(MdpError, match="unknown MDP solver"):
        thesis_2d_problem().solve("simplex")


def test_thesis_problems_are_built_from_their_layouts() -> None:
    two = thesis_2d_problem()
    assert two.shape == (40, 40) and two.cell_m == (20.0, 20.0)  # L1258: 800 m in 20 m cells
    assert two.goal == two.cell_of(LAYOUT_2D.goal_m)
    np.testing.assert_array_equal(two.intruders_m, LAYOUT_2D.intruders_m)
    assert two.contains(LAYOUT_2D.start_m)
    three = layout_3d_problem()
    assert three.shape == (150, 150, 100) and three.cell_m == (100.0, 100.0, 10.0)  # L1469
    assert three.goal == three.cell_of(LAYOUT_3D.goal_m)
    np.testing.assert_array_equal(three.intruders_m, LAYOUT_3D.intruders_m)
    np.testing.assert_allclose(three.centre_m(three.cell_of(LAYOUT_3D.start_m)), [0, 0, 920])


def test_thesis_3d_problem_is_the_planners_grid_at_the_first_replan() -> None:
    """The stored first replan of the shipped scenario: §6.2's grid along the course, the
    ownship's cell in the middle of the first row at 920 m, the goal ahead on the line."""
    mdp = thesis_3d_problem()
    assert isinstance(mdp, CorridorMdp)
    assert mdp.shape == (150, 150, 100) and mdp.cell_m == (100.0, 100.0, 10.0)  # L1469
    np.testing.assert_allclose(mdp.centre_m((75, 0, 50)), [0.0, 0.0, 920.0], atol=0.01)
    assert mdp.line_z_m is not None and mdp.line_z_m.shape == (150,)
    assert mdp.goal[1] > 0 and abs(mdp.centre_m(mdp.goal)[2] - mdp.line_z_m[mdp.goal[1]]) <= 5
    assert mdp.intruders_m.shape[1] == 3 and len(mdp.intruders_m) > 0


def test_corridor_mdp_record_rebuilds_the_same_mdp_and_names_missing_fields() -> None:
    base = thesis_3d_problem()
    assert isinstance(base, CorridorMdp)
    again = CorridorMdp.from_record(base.to_record())
    np.testing.assert_array_equal(again.state_reward(), base.state_reward())
    assert again.goal == base.goal and again.reward_spec == base.reward_spec
    record = base.to_record()
    del record["line_z_m"], record["gamma"]
    with pytest.raises(MdpError, match=r"missing field.*gamma.*line_z_m"):
        CorridorMdp.from_record(record)
    with pytest.raises(MdpError, match="goal"):
        CorridorMdp.from_record({**base.to_record(), "goal": [75, 150, 0]})
