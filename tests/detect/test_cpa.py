"""Closest point of approach against hand-worked encounters, and all-pairs against one-vs-N."""

import numpy as np
import pytest

from harness.detect.cpa import closest_approach, closest_approach_all_pairs


def _one(own_p, own_v, intr_p, intr_v):
    cpa = closest_approach(own_p, own_v, np.array([intr_p]), np.array([intr_v]))
    return cpa, float(cpa.tau_s[0]), cpa.miss_vector_m[0]


def test_head_on_with_offsets():
    # Closing at 100 m/s over 10 km: τ = 100 s; the offsets survive to the CPA.
    cpa, tau, miss = _one([0, 0, 1000], [0, 50, 0], [500, 10000, 1100], [0, -50, 0])
    assert tau == pytest.approx(100.0)
    np.testing.assert_allclose(miss, [500.0, 0.0, 100.0], atol=1e-9)
    assert cpa.horizontal_miss_m[0] == pytest.approx(500.0)
    assert cpa.vertical_miss_m[0] == pytest.approx(100.0)
    assert cpa.miss_distance_m[0] == pytest.approx(np.hypot(500.0, 100.0))
    assert cpa.range_m[0] == pytest.approx(np.linalg.norm([500, 10000, 100]))


def test_crossing_from_the_right():
    # D = (6000, 6600), V_r = (-60, -60): τ = 756000 / 7200 = 105 s, D_m = (-300, 300).
    _, tau, miss = _one([0, 0, 0], [0, 60, 0], [6000, 6600, 0], [-60, 0, 0])
    assert tau == pytest.approx(105.0)
    np.testing.assert_allclose(miss, [-300.0, 300.0, 0.0], atol=1e-9)
    # Eq. (15): the miss vector is orthogonal to the relative velocity.
    assert np.dot(miss, [-60.0, -60.0, 0.0]) == pytest.approx(0.0, abs=1e-9)


def test_crossing_collision_course():
    _, tau, miss = _one([0, 0, 0], [0, 60, 0], [6000, 6000, 0], [-60, 0, 0])
    assert tau == pytest.approx(100.0)
    np.testing.assert_allclose(miss, 0.0, atol=1e-9)


def test_overtaking_from_behind():
    # Intruder 3 km behind, 30 m/s faster, 100 m to the right: passes in 100 s.
    _, tau, miss = _one([0, 0, 0], [0, 50, 0], [100, -3000, 0], [0, 80, 0])
    assert tau == pytest.approx(100.0)
    np.testing.assert_allclose(miss, [100.0, 0.0, 0.0], atol=1e-9)


def test_diverging_has_negative_tau():
    # Intruder ahead and faster: the CPA was 33.3 s ago.
    _, tau, miss = _one([0, 0, 0], [0, 50, 0], [200, 1000, 0], [0, 80, 0])
    assert tau == pytest.approx(-1000.0 / 30.0)
    np.testing.assert_allclose(miss, [200.0, 0.0, 0.0], atol=1e-9)


def test_parallel_same_velocity_defines_tau_zero():
    cpa, tau, miss = _one([0, 0, 0], [30, 40, 0], [400, -300, 50], [30, 40, 0])
    assert tau == 0.0
    np.testing.assert_allclose(miss, [400.0, -300.0, 50.0])
    assert cpa.miss_distance_m[0] == pytest.approx(cpa.range_m[0])


def test_miss_vector_is_separation_at_cpa():
    # D_m equals (intruder − ownship) positions propagated to τ, and no other time is closer.
    rng = np.random.default_rng(3)
    own_p, own_v = rng.normal(0, 1000, 3), rng.normal(0, 60, 3)
    ip, iv = rng.normal(0, 5000, (50, 3)), rng.normal(0, 60, (50, 3))
    cpa = closest_approach(own_p, own_v, ip, iv)
    tau = cpa.tau_s[:, None]
    np.testing.assert_allclose(cpa.miss_vector_m, (ip + iv * tau) - (own_p + own_v * tau))
    for dt in (-1.0, 1.0):
        t = tau + dt
        sep = np.linalg.norm((ip + iv * t) - (own_p + own_v * t), axis=1)
        assert np.all(sep >= cpa.miss_distance_m - 1e-6)


def test_all_pairs_matches_one_vs_n():
    rng = np.random.default_rng(7)
    n = 25
    pos = rng.normal(0, 8000, (n, 3))
    vel = rng.normal(0, 80, (n, 3))
    vel[3] = vel[4]  # one co-moving pair
    allp = closest_approach_all_pairs(pos, vel)
    assert allp.tau_s.shape == (n, n) and allp.miss_vector_m.shape == (n, n, 3)
    for i in range(n):
        row = closest_approach(pos[i], vel[i], pos, vel)
        for name in (
            "tau_s",
            "miss_vector_m",
            "miss_distance_m",
            "horizontal_miss_m",
            "vertical_miss_m",
            "range_m",
            "rel_pos_m",
            "rel_vel_mps",
        ):
            np.testing.assert_allclose(getattr(allp, name)[i], getattr(row, name))
    np.testing.assert_allclose(allp.tau_s, allp.tau_s.T)
    np.testing.assert_allclose(allp.miss_vector_m, -np.swapaxes(allp.miss_vector_m, 0, 1))
    np.testing.assert_array_equal(np.diag(allp.tau_s), 0.0)
    assert allp.tau_s[3, 4] == 0.0


def test_bad_shapes_are_rejected():
    with pytest.raises(ValueError, match="shape"):
        closest_approach([0, 0], [0, 0, 0], [[1, 2, 3]], [[1, 2, 3]])
    with pytest.raises(ValueError, match="shape"):
        closest_approach_all_pairs(np.zeros((4, 3)), np.zeros((5, 3)))
