"""``harness bench bbo``: chapter 5's BBO plan timed and costed against DE and the DP optimum.

One plan of chapter 5's size (30 habitats, 500 generations, 15 030 evaluations, the thesis's
m_max = 0.005) on the three-conflict path problem
(:func:`harness.plan.bbo.path.chapter5_problem`), once per seed, with and without Simon's
duplicate clearing. Beside it: scipy's ``differential_evolution`` on the same cost and budget
(30 individuals, 500 generations, vectorised, no polishing, no early stop), mealpy's
``OriginalBBO`` when mealpy is importable (the ``bench`` extra), and the DP optimum on a 1 m
altitude grid.

Costs are lengths [m] (a clean path's cost is its length), so each gap to the DP optimum is
given in metres: the **detour** of a path is its cost less the straight line from start to
goal; the **excess** is its cost less the optimum's; and the detour is given as a multiple of
the optimum's own detour — a quarter of a percent of a 10 km path is tens of metres where
the optimum needs ten. ``--out JSON`` writes every figure; :func:`bbo_block` renders it for
``docs/planning-bbo.md``.
"""

import json
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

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


def bench_bbo(console: Console, seeds: int = 20, json_out: Path | None = None) -> int:
    """Run the benchmark and print its table (``json_out``: write its figures, module
    docstring); returns the exit code."""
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

    straight = math.hypot(problem.range_m, problem.goal_alt_m - problem.start_alt_m)
    data = _figures(runs, dp.cost, dp_s, straight, seeds)
    console.print(
        f"chapter 5 path problem: k = {problem.waypoints} waypoints ({problem.dimension} "
        f"altitudes), {len(problem.conflicts_m)} conflicts, J_t = {problem.threat_weight:g}, "
        f"R_zone = {problem.zone_radius_m:g} m; {seeds} seeds"
    )
    console.print(
        f"DP optimum ({DP_STEP_M:g} m altitude grid): cost {dp.cost:.1f} m in {dp_s:.2f} s; "
        f"straight line {straight:.1f} m, so the optimum's detour is {dp.cost - straight:.1f} m"
    )
    for r in data["methods"]:
        console.print(
            f"{r['name']:21s}: {r['evaluations']} evaluations, median wall "
            f"{r['median_wall_s'] * 1e3:7.1f} ms ({r['wall_vs_bbo']:5.2f}× BBO); cost median "
            f"{r['median_cost_m']:.1f} m: detour {r['median_detour_m']:.1f} m "
            f"({r['detour_multiple']:.2f}× the optimum's), {r['median_excess_m']:+.1f} m over DP "
            f"(range {r['min_excess_m']:+.1f} – {r['max_excess_m']:+.1f} m)"
        )
    if mealpy_note:
        console.print(mealpy_note)
    console.print("aims: BBO median wall ≤ 30 ms, median gap to DP ≤ 0.5 %")
    if json_out is not None:
        json_out.parent.mkdir(parents=True, exist_ok=True)
        json_out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
        console.print(f"wrote {json_out}")
    return 0


def _figures(
    runs: list[Runs], dp_cost_m: float, dp_s: float, straight_m: float, seeds: int
) -> dict[str, Any]:
    """Every figure of the benchmark, JSON-able (module docstring)."""
    optimum_detour = dp_cost_m - straight_m
    base = float(np.median(runs[0].wall_s))
    methods = []
    for r in runs:
        med = float(np.median(r.costs))
        q1, q3 = (float(q) for q in np.percentile(r.costs, [25, 75]))
        wall = float(np.median(r.wall_s))
        methods.append({
            "name": r.name,
            "evaluations": r.evaluations,
            "median_wall_s": wall,
            "wall_vs_bbo": wall / base,
            "median_cost_m": med,
            "cost_iqr_m": [q1, q3],
            "median_detour_m": med - straight_m,
            "detour_multiple": (med - straight_m) / optimum_detour,
            "median_excess_m": med - dp_cost_m,
            "min_excess_m": float(r.costs.min()) - dp_cost_m,
            "max_excess_m": float(r.costs.max()) - dp_cost_m,
            "median_gap_percent": 100.0 * (med / dp_cost_m - 1.0),
        })  # fmt: skip
    return {
        "seeds": seeds,
        "load_average": os.getloadavg()[0],
        "cores": os.cpu_count(),
        "dp_step_m": DP_STEP_M,
        "dp_cost_m": dp_cost_m,
        "dp_wall_s": dp_s,
        "straight_m": straight_m,
        "optimum_detour_m": optimum_detour,
        "methods": methods,
    }


def bbo_block(data: dict[str, Any]) -> str:
    """The Markdown table of a ``bench bbo --out`` JSON, for docs/planning-bbo.md."""
    rows = [
        f"{data['seeds']} seeds (`harness bench bbo --out docs/results/bbo_bench.json`). The DP "
        f"optimum ({data['dp_step_m']:g} m altitude grid, {data['dp_wall_s']:.1f} s) costs "
        f"{data['dp_cost_m']:.1f} m, a detour of {data['optimum_detour_m']:.1f} m over the "
        f"{data['straight_m']:.1f} m straight line; each method's detour is the same measure, "
        "and the excess is its cost less the optimum's. Wall times at a load average of "
        f"{data['load_average']:.1f} on {data['cores']} cores.",
        "",
        "| method | evaluations | median wall [ms] | × BBO | median cost [m] | median detour [m] "
        "| × the optimum's detour | median excess [m] | range of excess [m] | median gap [%] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for m in data["methods"]:
        rows.append(
            f"| {m['name']} | {m['evaluations']} | {m['median_wall_s'] * 1e3:.1f} "
            f"| {m['wall_vs_bbo']:.2f} | {m['median_cost_m']:.1f} | {m['median_detour_m']:.1f} "
            f"| {m['detour_multiple']:.2f} | {m['median_excess_m']:+.1f} "
            f"| {m['min_excess_m']:+.1f} – {m['max_excess_m']:+.1f} "
            f"| {m['median_gap_percent']:+.2f} |"
        )
    return "\n".join(rows) + "\n"
