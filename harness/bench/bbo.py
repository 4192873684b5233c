"""``harness bench bbo``: chapter 5's BBO plan timed and costed against DE and the DP optimum.

One plan of chapter 5's size (30 habitats, 500 generations, 15 030 evaluations, the thesis's
m_max = 0.005) on the three-conflict path problem
(:func:`harness.plan.bbo.path.chapter5_problem`), once per seed, with and without Simon's
duplicate clearing. Beside it: scipy's ``differential_evolution`` on the same cost and budget
(30 individuals, 500 generations, vectorised, no polishing, no early stop), mealpy's
``OriginalBBO`` when mealpy is importable (the ``bench`` extra), and the DP optimum on a 1 m
altitude grid.
"""

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.optimize
from rich.console import Console

from harness.plan.bbo.optimiser import minimize
from harness.plan.bbo.path import chapter5_problem, dp_optimum, path_cost_function

POPULATION = 30  # the thesis's n
GENERATIONS = 500  # the thesis's T_max
DP_STEP_M = 1.0  # [m] altitude grid of the DP optimum


@dataclass(frozen=True)
class Runs:
    """Costs, wall times [s] and evaluation counts of one method over the seeds."""

    name: str
    costs: np.ndarray
    wall_s: np.ndarray
    evaluations: int


def _timed(name: str, plan: Callable[[int], tuple[float, int]], seeds: int) -> Runs:
    costs, walls, evals = [], [], 0
    for seed in range(seeds):
        t0 = time.perf_counter()
        cost, evals = plan(seed)
        walls.append(time.perf_counter() - t0)
        costs.append(cost)
    return Runs(name, np.array(costs), np.array(walls), evals)


def bench_bbo(console: Console, seeds: int = 20) -> int:
    """Run the benchmark and print its table; returns the exit code."""
    problem = chapter5_problem()
    cost = path_cost_function(problem)
    lo, hi = problem.lower_m, problem.upper_m
    t0 = time.perf_counter()
    dp = dp_optimum(problem, DP_STEP_M)
    dp_s = time.perf_counter() - t0

    def bbo(seed: int, clear_duplicates: bool = True) -> tuple[float, int]:
        r = minimize(
            cost,
            lo,
            hi,
            population=POPULATION,
            generations=GENERATIONS,
            clear_duplicates=clear_duplicates,
            seed=seed,
        )
        return r.cost, r.evaluations

    def bbo_dups(seed: int) -> tuple[float, int]:
        return bbo(seed, clear_duplicates=False)

    bbo(0)  # compiles (or loads) the numba kernels outside the timings

    def de(seed: int) -> tuple[float, int]:
        count = [0]

        def batch(x_t: np.ndarray) -> np.ndarray:  # scipy passes (d, S)
            count[0] += x_t.shape[1]
            return cost(x_t.T)

        rng = np.random.default_rng(seed)
        init = lo + (hi - lo) * rng.random((POPULATION, lo.size))
        r = scipy.optimize.differential_evolution(
            batch,
            list(zip(lo, hi, strict=True)),
            maxiter=GENERATIONS,
            init=init,
            tol=0.0,
            atol=0.0,
            polish=False,
            vectorized=True,
            updating="deferred",
            rng=rng,
        )
        return float(r.fun), count[0]

    runs = [
        _timed("BBO (chapter 5)", bbo, seeds),
        _timed("BBO, no dup. clearing", bbo_dups, seeds),
        _timed("scipy DE", de, seeds),
    ]
    try:
        from mealpy import BBO, FloatVar  # optional: pip install 'harness[bench]'
    except ImportError:
        mealpy_note = "mealpy OriginalBBO: not measured (mealpy is not importable)"
    else:

        def mealpy_bbo(seed: int) -> tuple[float, int]:
            model = BBO.OriginalBBO(epoch=GENERATIONS, pop_size=POPULATION, n_elites=2)
            spec = {
                "obj_func": lambda s: float(cost(np.asarray(s)[None])[0]),
                "bounds": FloatVar(lb=lo.tolist(), ub=hi.tolist()),
                "minmax": "min",
                "log_to": None,
            }
            best = model.solve(spec, seed=seed)
            return float(best.target.fitness), POPULATION * (1 + GENERATIONS)

        runs.append(_timed("mealpy OriginalBBO", mealpy_bbo, seeds))
        mealpy_note = ""

    console.print(
        f"chapter 5 path problem: k = {problem.waypoints} waypoints ({problem.dimension} "
        f"altitudes), {len(problem.conflicts_m)} conflicts, J_t = {problem.threat_weight:g}, "
        f"R_zone = {problem.zone_radius_m:g} m; {seeds} seeds"
    )
    console.print(
        f"DP optimum ({DP_STEP_M:g} m altitude grid): cost {dp.cost:.1f} m in {dp_s:.2f} s"
    )
    base = float(np.median(runs[0].wall_s))
    for r in runs:
        med = float(np.median(r.costs))
        q1, q3 = np.percentile(r.costs, [25, 75])
        wall = float(np.median(r.wall_s))
        console.print(
            f"{r.name:21s}: {r.evaluations} evaluations, median wall {wall * 1e3:7.1f} ms "
            f"({wall / base:5.2f}× BBO); cost median {med:.1f} m (IQR {q1:.1f}–{q3:.1f}, "
            f"range {r.costs.min():.1f}–{r.costs.max():.1f}); median gap to DP "
            f"{100.0 * (med / dp.cost - 1.0):+.2f} %"
        )
    if mealpy_note:
        console.print(mealpy_note)
    console.print("aims: BBO median wall ≤ 30 ms, median gap to DP ≤ 0.5 %")
    return 0
