"""The search of one in-flight BBO plan: restarts on two encodings under a slope limit.

:func:`search_path` minimises :func:`harness.plan.bbo.path.path_cost_function` (eqs.
20–22) plus — beyond the thesis — the same J_t weight on a segment steeper than
``max_path_angle_deg``, which keeps the planned climb within what the pitch and elevator
limits fly. :func:`harness.plan.bbo.optimiser.minimize` runs ``restarts`` times from the
planner's own random stream, alternately on the segments' climbs (each within that angle, see
:class:`ClimbVariables`: flyable paths, but a detour that must begin far from the straight
line is rarely found) and on the altitudes themselves (the thesis's SIVs: the detours are
found, on jagged paths). The result is the best run clear of every zone, by the
slope-limited cost; a path through a zone only when no run found another.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from harness.plan.bbo.optimiser import BboResult, minimize
from harness.plan.bbo.path import PathProblem, full_altitudes_m, path_cost_function
from harness.plan.bbo.spec import LandingSpec

FloatArray = NDArray[np.float64]

__all__ = ["ClimbVariables", "PathSearch", "search_path"]


@dataclass(frozen=True)
class PathSearch:
    """The outcome of :func:`search_path`.

    Attributes
    ----------
    altitudes_m : numpy.ndarray
        The k altitudes of the best path, start and goal included [m], shape (k,).
    cost : float
        Its slope-limited cost [m, weighted].
    history : numpy.ndarray
        Best cost per generation of the run chosen, in that run's own cost [m, weighted],
        shape (generations,).
    restart_costs : tuple[float, ...]
        The slope-limited cost of each restart's best path [m, weighted].
    crosses : bool
        The best path still crosses a zone (no run found a way round).
    """

    altitudes_m: FloatArray
    cost: float
    history: FloatArray
    restart_costs: tuple[float, ...]
    crosses: bool


def search_path(problem: PathProblem, spec: LandingSpec, rng: np.random.Generator) -> PathSearch:
    """The best of ``spec.restarts`` BBO runs on ``problem`` (module docstring).

    Parameters
    ----------
    problem : PathProblem
        The path problem.
    spec : LandingSpec
        The planner's settings (population, generations, restarts, m_max, slope limit,
        ``moving``).
    rng : numpy.random.Generator
        The planner's stream; every run draws from it in turn.

    Returns
    -------
    PathSearch
        The path chosen, its cost and the runs' costs.
    """
    zone_cost = path_cost_function(problem, moving=spec.moving)
    cost = with_slope_limit(problem, zone_cost, spec.max_path_angle_deg)
    climbs = ClimbVariables(problem, spec.max_path_angle_deg)

    def climb_cost(c: FloatArray) -> FloatArray:
        return cost(climbs.inner_altitudes_m(c))

    def run_on(
        f: Callable[[FloatArray], FloatArray], lower: FloatArray, upper: FloatArray
    ) -> BboResult:
        return minimize(
            f,
            lower,
            upper,
            population=spec.population,
            generations=spec.generations,
            mutation_max=spec.mutation_max,
            seed=rng,
        )

    runs: list[tuple[bool, float, FloatArray, BboResult]] = []
    for i in range(spec.restarts):
        if i % 2 == 0:  # on the climbs: flyable paths
            run = run_on(climb_cost, -climbs.bound_m, climbs.bound_m)
            x = climbs.inner_altitudes_m(run.x[None, :])
        else:  # on the altitudes, the thesis's SIVs: reaches detours the climbs miss
            run = run_on(zone_cost, problem.lower_m, problem.upper_m)
            x = run.x[None, :]
        crosses = bool(zone_cost(x)[0] > path_length_m(problem, x)[0] + 1e-6)
        runs.append((crosses, float(cost(x)[0]), x, run))
    # Safety first: a path clear of every zone, then the lowest slope-limited cost.
    crosses, best_cost, inner, result = min(runs, key=lambda r: (r[0], r[1]))
    return PathSearch(
        full_altitudes_m(problem, inner)[0],
        best_cost,
        result.history,
        tuple(r[1] for r in runs),
        crosses,
    )


def with_slope_limit(
    problem: PathProblem, cost: Callable[[FloatArray], FloatArray], max_path_angle_deg: float
) -> Callable[[FloatArray], FloatArray]:
    """``cost`` plus (J_t − 1) × the length of every segment steeper than the angle [deg]."""
    dx = float(problem.stations_m[1] - problem.stations_m[0])
    max_dz = dx * math.tan(math.radians(max_path_angle_deg))
    extra = problem.threat_weight - 1.0

    def limited(x: FloatArray) -> FloatArray:
        z = full_altitudes_m(problem, x)
        dz = np.diff(z, axis=1)
        steep = np.abs(dz) > max_dz
        length = np.sqrt(dx * dx + dz * dz)
        return np.asarray(cost(x)) + extra * np.sum(np.where(steep, length, 0.0), axis=1)

    return limited


def path_length_m(problem: PathProblem, x: FloatArray) -> FloatArray:
    """Lengths of the paths with inner altitudes ``x`` (P, k − 2) [m], shape (P,)."""
    z = full_altitudes_m(problem, x)
    dx = np.diff(problem.stations_m)[None, :]
    return np.asarray(np.sqrt(dx * dx + np.diff(z, axis=1) ** 2).sum(axis=1))


class ClimbVariables:
    """The decision variables of a plan: the climbs of the first k − 2 segments.

    A habitat's SIVs are the altitude changes [m] of the segments from the start, each
    within ± the largest climb ``max_path_angle_deg`` allows on a segment; the altitudes
    are their running sum, clipped to the range. Every segment but the last (onto the fixed
    goal) is flyable by construction.
    """

    def __init__(self, problem: PathProblem, max_path_angle_deg: float) -> None:
        dx = float(problem.stations_m[1] - problem.stations_m[0])
        self.problem = problem
        self.bound_m = np.full(problem.dimension, dx * math.tan(math.radians(max_path_angle_deg)))

    def inner_altitudes_m(self, climbs_m: FloatArray) -> FloatArray:
        """Inner altitudes [m], shape (P, k − 2), of climbs [m] of the same shape."""
        p = self.problem
        z = p.start_alt_m + np.cumsum(np.atleast_2d(climbs_m), axis=1)
        return np.asarray(np.clip(z, p.floor_m, p.ceiling_m))
