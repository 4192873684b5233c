"""The goal guarantee: the most likely path of the optimal policy reaches the goal from every
start outside the safety zones (2-D, 3-D), and how often a stochastic flight reaches it."""

from dataclasses import replace

import numpy as np
import pytest
from mdp_layouts import random_layout_2d, random_layout_3d

from harness.plan.mdp import GridMdp, thesis_2d_problem, thesis_3d_problem
from harness.plan.mdp.problems import GAMMA

ROLLOUTS = 20  # stochastic flights per start cell (2-D)


def outside_zones(mdp: GridMdp) -> np.ndarray:
    """Cells (S,) farther than d_safe from every intruder, bool."""
    cells = np.indices(mdp.shape).reshape(mdp.ndim, -1).T
    centres = mdp.centre_m(cells)
    ok = np.ones(mdp.n_states, dtype=bool)
    for c in np.asarray(mdp.intruders_m).reshape(-1, mdp.ndim):
        ok &= np.linalg.norm(centres - c, axis=1) >= mdp.reward_spec.d_safe_m
    return ok


def zone_entries(mdp: GridMdp, cells: np.ndarray) -> np.ndarray:
    """Per path (cells (K, M, ndim)), whether it enters a safety zone, shape (M,)."""
    ok = outside_zones(mdp)
    flat = np.ravel_multi_index(tuple(np.moveaxis(cells, -1, 0)), mdp.shape)
    return ~np.all(ok[flat], axis=0)


def check_2d(mdp: GridMdp, label: str, seed: int = 0) -> None:
    sol = mdp.solve("policy_iteration")
    starts = np.argwhere(outside_zones(mdp).reshape(mdp.shape))
    cells, steps = mdp.follow(sol.policy, starts, mdp.n_states)
    assert cells is not None
    assert np.all(steps >= 0), f"{np.sum(steps < 0)} of {len(starts)} starts never reach the goal"
    rng = np.random.default_rng(seed)
    many = np.repeat(starts, ROLLOUTS, axis=0)
    rcells, rsteps = mdp.follow(sol.policy, many, 4 * sum(mdp.shape), rng)
    assert rcells is not None
    reached = rsteps >= 0
    clean = reached & ~zone_entries(mdp, rcells)
    print(
        f"\n{label}: most likely path reaches the goal from {len(starts)}/{len(starts)} starts "
        f"(longest {steps.max()} moves, {zone_entries(mdp, cells).sum()} through a zone); "
        f"stochastic: {100 * reached.mean():.2f} % of {many.shape[0]} flights reach it within "
        f"{4 * sum(mdp.shape)} moves, {100 * clean.mean():.2f} % without entering a zone"
    )
    assert reached.mean() > 0.99


def test_thesis_2d_goal_reached_from_every_start() -> None:
    check_2d(thesis_2d_problem(), "§6.1 problem")


@pytest.mark.parametrize("seed", range(16))
def test_random_2d_goal_reached_from_every_start(seed: int) -> None:
    check_2d(replace(random_layout_2d(seed), gamma=GAMMA), f"random 2-D layout {seed}", seed)


def check_3d(mdp: GridMdp, label: str, sample: int | None, seed: int = 0) -> None:
    sol = mdp.solve("gauss_seidel")
    can = mdp.goal_reachable() & outside_zones(mdp)
    idx = np.flatnonzero(can)
    rng = np.random.default_rng(seed)
    if sample is not None and idx.size > sample:
        idx = rng.choice(idx, sample, replace=False)
    starts = np.column_stack(np.unravel_index(idx, mdp.shape))
    _, steps = mdp.follow(sol.policy, starts, mdp.shape[1], keep_cells=False)
    assert np.all(steps >= 0), f"{np.sum(steps < 0)} of {len(starts)} starts miss the goal"
    _, rsteps = mdp.follow(sol.policy, starts, mdp.shape[1], rng, keep_cells=False)
    print(
        f"\n{label}: most likely path reaches the goal from {len(starts)}/{len(starts)} "
        f"starts in the goal's cone outside the zones ({np.count_nonzero(can)} such cells"
        f"{'' if sample is None or can.sum() <= sample else f', {sample} sampled'}); "
        f"stochastic: {100 * (rsteps >= 0).mean():.1f} % of one flight per start reach it"
    )


@pytest.mark.parametrize("seed", range(6))
def test_random_3d_goal_reached_from_every_start(seed: int) -> None:
    check_3d(replace(random_layout_3d(seed), gamma=GAMMA), f"random 3-D layout {seed}", None, seed)


def test_thesis_3d_goal_reached_from_sampled_starts() -> None:
    check_3d(thesis_3d_problem(), "§6.2 problem", 20_000)  # all 1.31 M: 48 s, docs
