"""Chapter 5 BBO: determinism, test functions, the path cost by hand, BBO against DP."""

import math

import numpy as np
import pytest

from harness.plan.bbo.optimiser import immigration_emigration, minimize, species_probabilities
from harness.plan.bbo.path import (
    PathProblem,
    chapter5_problem,
    dp_optimum,
    path_cost,
    path_cost_function,
)


def sphere(x: np.ndarray) -> np.ndarray:
    return (x * x).sum(axis=1)


def rosenbrock(x: np.ndarray) -> np.ndarray:
    return (100.0 * (x[:, 1:] - x[:, :-1] ** 2) ** 2 + (1.0 - x[:, :-1]) ** 2).sum(axis=1)


def test_same_seed_same_result_different_seeds_differ() -> None:
    problem = chapter5_problem()
    cost = path_cost_function(problem)
    a = minimize(cost, problem.lower_m, problem.upper_m, generations=60, seed=7)
    b = minimize(cost, problem.lower_m, problem.upper_m, generations=60, seed=7)
    c = minimize(cost, problem.lower_m, problem.upper_m, generations=60, seed=8)
    np.testing.assert_array_equal(a.x, b.x)
    np.testing.assert_array_equal(a.history, b.history)
    assert a.cost == b.cost
    assert not np.array_equal(a.x, c.x)


def test_whole_population_in_one_call_per_generation() -> None:
    calls: list[tuple[int, ...]] = []

    def cost(x: np.ndarray) -> np.ndarray:
        calls.append(x.shape)
        return sphere(x)

    result = minimize(cost, -np.ones(4), np.ones(4), population=30, generations=500, seed=1)
    assert len(calls) == 501  # the initial population, then one call per generation
    assert set(calls) == {(30, 4)}
    assert result.evaluations == 15030 == sum(s[0] for s in calls)
    assert result.history.shape == (500,)
    assert np.all(np.diff(result.history) <= 0.0)  # elitism: the best never gets worse
    assert result.cost == result.history[-1] == pytest.approx(float(sphere(result.x[None])[0]))


def test_sphere_minimum_found() -> None:
    # Tolerance: |x_i| ≤ 0.5 (5 % of the [−5.12, 5.12] range) on every seed. With m_max = 0.005
    # BBO recombines the values it has drawn and refines only through rare uniform mutations.
    for seed in range(5):
        r = minimize(sphere, np.full(2, -5.12), np.full(2, 5.12), seed=seed)
        assert np.abs(r.x).max() <= 0.5
        assert r.cost <= 0.25


def test_rosenbrock_valley_found() -> None:
    # From a median of ~10² for random points; tolerance: f ≤ 1 on every seed, median ≤ 0.5.
    costs = [
        minimize(rosenbrock, np.full(2, -2.048), np.full(2, 2.048), seed=seed).cost
        for seed in range(5)
    ]
    assert max(costs) <= 1.0
    assert float(np.median(costs)) <= 0.5


def test_rates_and_species_probabilities() -> None:
    lam, mu = immigration_emigration(30)
    np.testing.assert_allclose(lam + mu, 1.0)  # eq. (40) with E = 1
    assert (lam[0], mu[0], lam[-1], mu[-1]) == (0.0, 1.0, 1.0, 0.0)
    p = species_probabilities(30, 500)
    np.testing.assert_allclose(p.sum(axis=1), 1.0)
    # Eq. (42) tends to its stationary law, the binomial C(29, k) / 2^29.
    binomial = np.array([math.comb(29, k) for k in range(30)]) / 2.0**29
    np.testing.assert_allclose(p[-1], binomial[::-1], atol=1e-6)


def test_straight_path_through_a_zone_by_hand() -> None:
    # k = 3: (0, 0) → (500, z) → (1000, 0); zone of radius 100 m at (250, 0).
    problem = PathProblem(
        start_alt_m=0.0,
        goal_alt_m=0.0,
        conflicts_m=[[250.0, 0.0]],
        waypoints=3,
        range_m=1000.0,
        threat_weight=10.0,
        zone_radius_m=100.0,
    )
    # z = 0: segment 1 runs through the centre (10 × 500 m), segment 2 stays 250 m away.
    # z = 300: segment 1's distance to (250, 0) is 250·300/√(500² + 300²) = 128.6 m > 100 m.
    # z = 150: 250·150/√(500² + 150²) = 71.8 m < 100 m, so segment 1 is weighted.
    seg300, seg150 = math.hypot(500.0, 300.0), math.hypot(500.0, 150.0)
    expected = [10.0 * 500.0 + 500.0, 2.0 * seg300, 10.0 * seg150 + seg150]
    np.testing.assert_allclose(path_cost(problem, [[0.0], [300.0], [150.0]]), expected)


def test_moving_intruder_crosses_the_second_segment_only() -> None:
    # Level path at z = 0 over 1000 m at 100 m/s; intruder from (750, 300) descending at 50 m/s.
    # Segment 2 (t = 5 … 10 s): at t = 7.5 s the UAV is at (750, 0), the intruder at (750, −75).
    problem = PathProblem(
        start_alt_m=0.0,
        goal_alt_m=0.0,
        conflicts_m=[[750.0, 300.0]],
        intruder_vel_mps=[[0.0, -50.0]],
        waypoints=3,
        range_m=1000.0,
        threat_weight=10.0,
        zone_radius_m=100.0,
        ground_speed_mps=100.0,
    )
    x = np.array([[0.0]])
    assert path_cost(problem, x)[0] == pytest.approx(1000.0)  # the zone at rest is 300 m away
    assert path_cost(problem, x, moving=True)[0] == pytest.approx(500.0 + 10.0 * 500.0)
    # Independent check by dense sampling of the relative distance on each segment.
    t = np.linspace(0.0, 10.0, 100001)
    gap = np.hypot(100.0 * t - 750.0, 0.0 - (300.0 - 50.0 * t))
    assert gap[t <= 5.0].min() > 100.0 > gap[t >= 5.0].min()


def test_moving_cost_equals_static_for_intruders_at_rest() -> None:
    problem = chapter5_problem()
    x = np.random.default_rng(3).uniform(0.0, 1000.0, (50, problem.dimension))
    np.testing.assert_allclose(path_cost(problem, x, moving=True), path_cost(problem, x))


def test_dp_optimum_is_a_lower_bound_for_grid_paths() -> None:
    problem = PathProblem(
        start_alt_m=300.0, goal_alt_m=500.0, conflicts_m=[[5000.0, 400.0]], waypoints=5
    )
    dp = dp_optimum(problem, 50.0)
    # Exhaustive search over the same 21³ grid paths.
    grid = np.arange(0.0, 1001.0, 50.0)
    paths = np.stack(np.meshgrid(grid, grid, grid, indexing="ij"), axis=-1).reshape(-1, 3)
    assert dp.cost == pytest.approx(path_cost(problem, paths).min())
    assert dp.cost < path_cost(problem, [[350.0, 400.0, 450.0]])[0]  # the straight line crosses


def test_bbo_within_one_percent_of_dp_on_a_small_path() -> None:
    problem = PathProblem(
        start_alt_m=300.0, goal_alt_m=500.0, conflicts_m=[[5000.0, 400.0]], waypoints=8
    )
    dp = dp_optimum(problem, 1.0)
    cost = path_cost_function(problem)
    for seed in range(4):
        result = minimize(cost, problem.lower_m, problem.upper_m, seed=seed)
        assert result.cost <= 1.01 * dp.cost


def test_compiled_path_cost_equals_the_dp_stage_cost() -> None:
    # The BBO's compiled kernel and the DP's numpy stage costs must price a path alike.
    from harness.plan.bbo.path import _segment_costs

    problem = chapter5_problem()
    x = np.random.default_rng(5).uniform(0.0, 1000.0, (200, problem.dimension))
    z = np.column_stack([np.full(200, 300.0), x, np.full(200, 900.0)])
    xs = problem.stations_m
    by_numpy = _segment_costs(problem, xs[:-1], z[:, :-1], xs[1:], z[:, 1:]).sum(axis=1)
    np.testing.assert_allclose(path_cost(problem, x), by_numpy, rtol=1e-12)
    assert (by_numpy > 2.0 * 10100.0).any()  # some random paths do cross zones


def test_bbo_within_half_a_percent_of_dp_on_the_chapter5_problem() -> None:
    # Thesis parameters (30 × 500, m_max = 0.005, D = 2) on the 18-altitude, 3-conflict path.
    problem = chapter5_problem()
    dp = dp_optimum(problem, 10.0)  # a 10 m grid: within 0.01 % of the 1 m optimum
    cost = path_cost_function(problem)

    def gaps(clear: bool) -> np.ndarray:
        runs = [
            minimize(cost, problem.lower_m, problem.upper_m, clear_duplicates=clear, seed=s)
            for s in range(8)
        ]
        return np.array([r.cost / dp.cost - 1.0 for r in runs])

    cleared, kept = gaps(True), gaps(False)
    assert float(np.median(cleared)) <= 0.005
    assert cleared.max() <= 0.01
    # Without Simon's duplicate clearing the same budget ends further from the optimum.
    assert float(np.median(kept)) > float(np.median(cleared)) + 0.002
