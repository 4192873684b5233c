"""The compiled all-pairs CPA against the plain numpy reference, bit for bit."""

import numpy as np
import pytest

from harness.detect import closest_approach_all_pairs
from harness.detect.cpa import (
    closest_approach_all_pairs_reference,
    conflicting_pairs,
)


def _traffic(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    pos = rng.uniform(-30_000.0, 30_000.0, (n, 3))
    pos[:, 2] = rng.uniform(300.0, 3000.0, n)
    vel = rng.normal(0.0, 60.0, (n, 3))
    vel[:, 2] *= 0.05
    if n > 6:
        vel[5] = vel[2]  # a co-moving pair: τ = 0, miss = range
        pos[6] = pos[1]  # two aircraft at one point
    return pos, vel


@pytest.mark.parametrize("n", [0, 1, 2, 3, 17, 300])
def test_kernel_equals_the_numpy_reference_bit_for_bit(n: int) -> None:
    pos, vel = _traffic(n, seed=n)
    fast = closest_approach_all_pairs(pos, vel)
    ref = closest_approach_all_pairs_reference(pos, vel)
    assert fast.tau_pairs_s.shape == (n * (n - 1) // 2,)
    assert np.array_equal(fast.tau_s, ref.tau_s)
    assert np.array_equal(fast.miss_distance_m, ref.miss_distance_m)
    i, j = fast.pair_index()
    assert np.array_equal(fast.tau_pairs_s, ref.tau_s[i, j])
    assert np.array_equal(fast.miss_pairs_m, ref.miss_distance_m[i, j])
    # The other N × N fields are still there, with the reference's values.
    for name in ("rel_pos_m", "rel_vel_mps", "range_m", "miss_vector_m", "horizontal_miss_m"):
        assert np.array_equal(getattr(fast, name), getattr(ref, name)), name
    assert np.array_equal(fast.vertical_miss_m, ref.vertical_miss_m)


def test_co_moving_and_coincident_pairs_follow_the_zero_velocity_rule() -> None:
    pos, vel = _traffic(12, seed=3)
    fast = closest_approach_all_pairs(pos, vel)
    assert fast.tau_s[2, 5] == 0.0 and fast.tau_s[5, 2] == 0.0
    assert fast.miss_distance_m[2, 5] == pytest.approx(np.linalg.norm(pos[5] - pos[2]))
    assert fast.miss_distance_m[1, 6] == 0.0 and fast.tau_s[1, 6] == 0.0  # D = 0


@pytest.mark.parametrize(("d_safe_m", "horizon_s"), [(1852.0, 60.0), (5000.0, 300.0)])
def test_compact_form_lists_exactly_the_pairs_in_conflict(
    d_safe_m: float, horizon_s: float
) -> None:
    pos, vel = _traffic(400, seed=11)
    ref = closest_approach_all_pairs_reference(pos, vel)
    iu = np.triu_indices(400, 1)
    tau, miss = ref.tau_s[iu], ref.miss_distance_m[iu]
    hit = (tau > 0.0) & (tau <= horizon_s) & (miss < d_safe_m)
    assert hit.sum() > 10  # the traffic is dense enough to say something
    for got in (
        conflicting_pairs(pos, vel, d_safe_m, horizon_s),
        closest_approach_all_pairs(pos, vel).conflicts(d_safe_m, horizon_s),
    ):
        assert len(got) == int(hit.sum())
        assert np.array_equal(got.i, iu[0][hit]) and np.array_equal(got.j, iu[1][hit])
        assert np.array_equal(got.tau_s, tau[hit])
        assert np.array_equal(got.miss_distance_m, miss[hit])


def test_compact_form_grows_past_its_first_buffer() -> None:
    # Thirty aircraft converging on one point: all 435 pairs conflict, past the first 60.
    rng = np.random.default_rng(2)
    n = 30
    bearing = rng.uniform(0.0, 2.0 * np.pi, n)
    speed = rng.uniform(40.0, 80.0, n)
    unit = np.stack([np.cos(bearing), np.sin(bearing), np.zeros(n)], axis=1)
    pos = unit * (speed * 100.0)[:, None]
    vel = -pos / 100.0
    got = conflicting_pairs(pos, vel, 500.0, 200.0)
    assert len(got) == n * (n - 1) // 2
    assert np.all(got.miss_distance_m < 1e-6)


def test_bad_input_is_refused() -> None:
    with pytest.raises(ValueError, match="shape"):
        closest_approach_all_pairs(np.zeros((4, 3)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="d_safe_m"):
        conflicting_pairs(np.zeros((4, 3)), np.zeros((4, 3)), 0.0, 10.0)
