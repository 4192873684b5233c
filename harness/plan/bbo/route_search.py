"""The search of one route-mode plan: BBO restarts on two encodings, sized to the problem.

:func:`search_route` minimises the :class:`~harness.plan.bbo.placement.RouteProblem`'s cost
(eqs. 20–22 against the moving zones, unflyable segments weighted like crossings) with
:func:`harness.plan.bbo.optimiser.minimize`, alternately

- on the offsets themselves (the thesis's SIVs: a waypoint's offset at its station), which
  reaches any detour but is often jagged — so ``SEEDED`` of its initial habitats are smooth
  detours (:func:`detour_seeds`: a sin² bump either side peaking at the farthest
  conflict point, amplitudes spread over the bounds) instead of uniform draws, and
- on the turns (each SIV the change of the segment's angle at a waypoint, within the
  largest flyable turn; the offsets follow by summing), flyable by construction up to the
  goal, where the last turn onto the route may not be.

The result is the run whose path is clean (its cost is its length: no zone crossed, every
segment flyable) with the lowest cost; a path that is not clean only when no run found a
clean one. The budget is sized to the problem: ``restarts`` (default 3: offsets, turns,
offsets) runs of ``population`` (30, the thesis's) habitats and ``generations`` (default
``GENERATIONS_PER_VARIABLE`` per variable within ``MIN_GENERATIONS``–``MAX_GENERATIONS``),
so a plan of the chapter 4 encounters costs about 20 ms, not chapter 5's 15 030 evaluations
× 8.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from harness.plan.bbo.kernel import turn_offsets_kernel
from harness.plan.bbo.optimiser import minimize
from harness.plan.bbo.placement import RouteProblem
from harness.plan.bbo.spec import BboSpec

FloatArray = NDArray[np.float64]

POPULATION = 30  # the thesis's n
RESTARTS = 3  # offsets, turns, offsets
GENERATIONS_PER_VARIABLE = 12
MIN_GENERATIONS, MAX_GENERATIONS = 60, 160
SEEDED = 14  # initial habitats of the offsets run that are smooth detours
MUTATION_MAX = 0.02  # m_max of eq. (43): above the thesis's 0.005 for the short runs
CLEAN_TOLERANCE_M = 1e-6  # [m] a clean path's cost equals its length within this

__all__ = ["RouteSearch", "TurnVariables", "detour_seeds", "heading_change_rad", "search_route"]


@dataclass(frozen=True)
class RouteSearch:
    """The outcome of :func:`search_route`.

    Attributes
    ----------
    offsets_m : numpy.ndarray
        Inner offsets of the path chosen [m], shape (k − 2,).
    cost : float
        Its cost [m, weighted].
    length_m : float
        Its length, start to tail point [m].
    history : numpy.ndarray
        Best cost per generation of the run chosen [m, weighted], shape (generations,).
    restart_costs : tuple[float, ...]
        Cost of each restart's best path [m, weighted].
    clean : bool
        The path crosses no zone and every segment is flyable.
    generations : int
        Generations of each run.
    """

    offsets_m: FloatArray
    cost: float
    length_m: float
    history: FloatArray
    restart_costs: tuple[float, ...]
    clean: bool
    generations: int


class TurnVariables:
    """The turn encoding: SIV j is the change of the segment angle at waypoint j [rad],
    within ± the largest flyable turn; the angles are clipped to the flyable ones and the
    offsets, their running sum of Δs tan(angle), to the bounds."""

    def __init__(self, problem: RouteProblem) -> None:
        p = problem
        span = p.angle_max_rad - p.angle_min_rad
        self.problem = p
        self.bound_rad = min(p.max_turn_rad, span)
        self._ds = np.ascontiguousarray(np.diff(p.stations_m)[: p.dimension])

    def offsets_m(self, turns_rad: FloatArray) -> FloatArray:
        """Inner offsets [m], shape (P, k − 2), of turns [rad] of that shape."""
        p = self.problem
        c = np.ascontiguousarray(np.atleast_2d(turns_rad), dtype=np.float64)
        out = np.empty_like(c)
        turn_offsets_kernel(c, self._ds, p.start_offset_m, p.start_angle_rad, p.angle_min_rad,
                            p.angle_max_rad, p.lower_m, p.upper_m, out)  # fmt: skip
        return out


def detour_seeds(problem: RouteProblem, count: int) -> FloatArray:
    """Smooth detours [m], shape (count, k − 2): the start offset fading linearly to the
    goal plus a sin² bump that rises to its amplitude at the farthest conflict point and
    falls back to 0 at the goal, amplitudes alternately right and left, spread up to the
    bounds."""
    p = problem
    s = p.stations_m[1:-2]
    length = p.range_m
    peak = min(max(p.conflict_along_m, 0.1 * length), 0.9 * length)
    rise = np.sin(0.5 * np.pi * np.minimum(s / peak, 1.0)) ** 2
    fall = np.cos(0.5 * np.pi * np.clip((s - peak) / (length - peak), 0.0, 1.0)) ** 2
    bump = np.where(s <= peak, rise, fall)
    base = p.start_offset_m * (1.0 - s / length)
    half = max(count // 2, 1)
    levels = np.arange(1, half + 1) / half
    amps = np.concatenate([levels * p.upper_m, levels * p.lower_m])[:count]
    return np.asarray(base[None, :] + amps[:, None] * bump[None, :])


def generations_for(problem: RouteProblem, spec: BboSpec) -> int:
    """Generations of one run: the spec's, else sized to the variables."""
    if spec.generations is not None:
        return spec.generations
    n = GENERATIONS_PER_VARIABLE * problem.dimension
    return int(min(max(n, MIN_GENERATIONS), MAX_GENERATIONS))


def search_route(problem: RouteProblem, spec: BboSpec, rng: np.random.Generator) -> RouteSearch:
    """The best of the BBO runs on ``problem`` (module docstring).

    Parameters
    ----------
    problem : RouteProblem
        The problem.
    spec : BboSpec
        ``population``, ``generations``, ``restarts`` and ``mutation_max`` when given.
    rng : numpy.random.Generator
        The planner's stream; every run draws from it in turn.

    Returns
    -------
    RouteSearch
        The path chosen, its cost and the runs' costs.
    """
    cost = problem.cost_function()
    length = problem.cost_function(threat_weight=1.0, zones=False)
    turns = TurnVariables(problem)
    generations = generations_for(problem, spec)
    restarts = spec.restarts if spec.restarts is not None else RESTARTS
    n = problem.dimension
    lo, hi = np.full(n, problem.lower_m), np.full(n, problem.upper_m)
    tb = np.full(n, turns.bound_rad)
    population = spec.population if spec.population is not None else POPULATION

    def turn_cost(c: FloatArray) -> FloatArray:
        return cost(turns.offsets_m(c))

    runs = []
    for i in range(restarts):
        on_turns = i % 2 == 1
        run = minimize(
            turn_cost if on_turns else cost,
            -tb if on_turns else lo,
            tb if on_turns else hi,
            population=population,
            generations=generations,
            mutation_max=spec.mutation_max if spec.mutation_max is not None else MUTATION_MAX,
            seed=rng,
            initial=None if on_turns else detour_seeds(problem, min(SEEDED, population // 2)),
        )
        x = turns.offsets_m(run.x[None, :]) if on_turns else run.x[None, :]
        c, ell = float(cost(x)[0]), float(length(x)[0])
        runs.append((c > ell + CLEAN_TOLERANCE_M, c, ell, x[0], run.history))
    dirty, best, ell, x, history = min(runs, key=lambda r: (r[0], r[1]))
    return RouteSearch(
        offsets_m=np.asarray(x, dtype=float),
        cost=best,
        length_m=ell,
        history=np.asarray(history, dtype=float),
        restart_costs=tuple(r[1] for r in runs),
        clean=not dirty,
        generations=generations,
    )


def heading_change_rad(problem: RouteProblem, inner_m: FloatArray) -> FloatArray:
    """The turns at the waypoints of a path, from the start's angle to the route's [rad],
    shape (k,)."""
    q = problem.offsets_m(inner_m)
    angles = np.arctan2(np.diff(q), np.diff(problem.stations_m))
    return np.diff(np.concatenate([[problem.start_angle_rad], angles]))


def warm_up() -> None:
    """Run the compiled kernels once on a tiny problem, so that numba loads them from its
    cache (or compiles them, the first time on a machine) before the first plan."""
    from harness.plan.bbo.placement import RouteProblem
    from harness.plan.route import Route

    route = Route(0.0, np.zeros(2), 0.0)
    problem = RouteProblem(
        "horizontal", route, 0.0, np.linspace(0.0, 500.0, 6), 0.0, 0.0, 0.0,
        np.array([[200.0, 0.0, 0.0]]), np.zeros((1, 3)), (0,), 10.0, 10.0, 10.0, 50.0,
        -1.0, 1.0, 1.0, -50.0, 50.0, 200.0,
    )  # fmt: skip
    minimize(problem.cost_function(), np.full(3, -50.0), np.full(3, 50.0), population=4,
             generations=1, seed=0)  # fmt: skip
    TurnVariables(problem).offsets_m(np.zeros((1, 3)))
