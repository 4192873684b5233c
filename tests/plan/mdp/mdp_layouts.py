"""Seeded random layouts of small grid MDPs, shared by the MDP tests (a helper module, not a
conftest: a second ``conftest`` module would shadow the root one's picklable classes)."""

import numpy as np

from harness.plan.mdp import GridMdp, RewardSpec, actions_2d, actions_3d


def random_layout_2d(seed: int) -> GridMdp:
    """A 2-D grid of 8–20 × 8–20 cells of 20 m, a random goal and 0–3 intruders off it."""
    rng = np.random.default_rng(seed)
    shape = (int(rng.integers(8, 21)), int(rng.integers(8, 21)))
    spec = RewardSpec()
    extent = np.asarray(shape) * 20.0
    goal_m = rng.uniform(0.0, extent - 20.0)
    n = int(rng.integers(0, 4))
    intr = []
    while len(intr) < n:
        p = rng.uniform(0.0, extent - 20.0)
        if np.linalg.norm(p - goal_m) > 2.0 * spec.d_safe_m:
            intr.append(p)
    probe = GridMdp(
        shape, (20.0, 20.0), np.zeros(2), actions_2d(), (0, 0), np.zeros((0, 2)), spec, 0.95
    )
    return GridMdp(
        shape,
        (20.0, 20.0),
        np.zeros(2),
        actions_2d(),
        probe.cell_of(goal_m),
        np.array(intr).reshape(-1, 2),
        spec,
        float(rng.choice([0.9, 0.95, 0.99])),
    )


def random_layout_3d(seed: int) -> GridMdp:
    """A 3-D forward-fan grid of 12–24 × 30–40 × 10–20 cells (100 × 100 × 10 m), the goal
    near the north edge and 1–3 intruders between."""
    rng = np.random.default_rng(seed)
    shape = (int(rng.integers(12, 25)), int(rng.integers(30, 41)), int(rng.integers(10, 21)))
    spec = RewardSpec(w_intruder=0.001, w_goal=0.00025, d_safe_m=150.0, sensing_range_m=1500.0)
    goal = (
        int(rng.integers(2, shape[0] - 2)),
        int(rng.integers(shape[1] - 5, shape[1])),
        int(rng.integers(0, shape[2])),
    )
    intr = np.column_stack(
        [
            rng.uniform(0, shape[0] * 100.0, 3),
            rng.uniform(500.0, (shape[1] - 8) * 100.0, 3),
            rng.uniform(0, shape[2] * 10.0, 3),
        ]
    )[: int(rng.integers(1, 4))]
    return GridMdp(shape, (100.0, 100.0, 10.0), np.zeros(3), actions_3d(), goal, intr, spec, 0.99)
