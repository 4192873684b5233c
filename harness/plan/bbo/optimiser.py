"""Biogeography-based optimisation (BBO) of chapter 5, eqs. (38)–(43), its step compiled by numba.

The algorithm is Simon (2008)'s BBO as chapter 5 describes it, minimising a cost (a lower cost
is a higher habitat suitability index, HSI). One generation:

1. **Rank.** Sort the habitats by cost, best first (stable sort). The habitat of rank
   ``r = 0 … P−1`` holds ``k_r = S_max − r`` species with ``S_max = P − 1``, so the best habitat
   has ``k = S_max`` and the worst ``k = 0``. The thesis leaves S_max and the species counts
   open (its k is also the waypoint count, reference §5 item 5); this rank-based count is
   Simon's, shifted by one so that the chain of eq. (42) has exactly one state per habitat.
2. **Rates**, eqs. (38)–(40) with ``I = E = 1``: ``μ_k = k/S_max``, ``λ_k = 1 − k/S_max``.
   The best habitat has λ = 0, μ = 1; the worst λ = 1, μ = 0.
3. **Elitism.** The best ``D = elites`` habitats are copied aside and get λ = 0 (L865), so
   migration never changes them.
4. **Migration**, eq. (41) and Fig. 5.2, SIV by SIV: every decision variable ``s`` of habitat
   ``i`` immigrates with probability λ_i; its new value is variable ``s`` of an emigrating
   habitat ``j`` drawn with probability ``μ_j / Σμ`` (roulette wheel). Fig. 5.2 prints
   "∝ μ_i" at step 7; it must be μ_j, the emigrant's own rate (reference §5 item 7). The
   emigrants are drawn from the population as it was before this generation's migration
   (synchronous, as in Simon's code). The variable keeps its index ("the selected SIV" of
   Fig. 5.2 is read as the same variable, as in Simon 2008: a waypoint altitude only means
   anything at its own station).
5. **Mutation**, eqs. (42)–(43) and Fig. 5.3: ``m_i = m_max (1 − P_i/P_max)`` where ``P_i`` is
   the species-count probability of habitat ``i``'s count and ``P_max = max_k P_k``. Only the
   worst half (ranks ``r ≥ P // 2``, Step 5, L1015) mutates; each of its variables is replaced,
   with probability m_i, by a uniform draw between its bounds.
5b. **Clear duplicates** (Simon 2008's ``ClearDups``; the thesis does not mention it): in
   rank order, every non-elite candidate equal to a better-ranked one gets one variable,
   drawn uniformly, replaced by a uniform draw between its bounds. Done before the
   evaluation, so the one call per generation stays (Simon clears after the elites' return
   and evaluates again). It is what makes the thesis's m_max = 0.005 enough: elitism leaves
   two copies of each elite (λ = 0 keeps the originals, step 7 adds copies) and the μ
   roulette copies the best habitats' values into most others, so without it the population
   collapses (chapter 5 path, seed 0: a median 2 distinct paths among the 30 evaluated per
   generation after generation 50, against 29 with clearing), the only new values being the
   ≈ 1 mutation per generation. ``clear_duplicates=False`` turns it off.
6. **Evaluate** the whole new population in one call of ``cost`` (P rows).
7. **Replace** the ``D`` worst habitats by the elites of step 3 (Step 6, L1019).

Species-count probabilities. Eq. (42) is the birth–death (Kolmogorov forward) equation
``dP/dt = A P`` of the species count, tridiagonal with ``A[k, k] = −(λ_k + μ_k)``,
``A[k+1, k] = λ_k`` and ``A[k−1, k] = μ_k``; its columns sum to zero, so Σ P_k = 1 holds. The
thesis says only "initialize the solution probability P_i" and "compute the new
probabilities" each generation (Step 4). As in Simon (2008), P starts uniform (``1/P``) and
advances by one unit of time per generation; here it advances *exactly*,
``P(g) = expm(A) P(g−1)`` (Simon takes one Euler step of unit length, which for λ + μ = 1 is
the period-2 discrete chain; the exact flow has no such oscillation). P(g) depends only on the
ranks, never on the costs, so the whole table is computed once per run
(:func:`species_probabilities`). It tends to the binomial ``C(S_max, k) / 2^S_max`` (the
stationary law of eq. (42) with linear rates), so the median ranks mutate least and the
extreme ranks at nearly m_max.

Choices the thesis leaves open, besides the above: the initial population is uniform in the
bounds; variables are continuous (no snapping to a grid); no legality repair (the bounds are
the only constraint and every operator keeps to them). Evaluations: ``P`` for the initial
population plus ``P`` per generation, i.e. ``P (1 + generations)`` (30 habitats, 500
generations: 15 030), the unchanged elites included so that every call has the same shape.

Implementation: the random draws of a generation are one ``Generator.random`` into a reused
buffer (the immigration test, the roulette, the mutation test and value, per variable, and the
duplicate clearing's variable and value, per habitat); steps 1–5b are one compiled call
(``_breed``) and step 7 another (``_restore_elites``), over preallocated arrays. The cost
stays any Python callable; only its call is outside the compiled code.
"""

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import scipy.linalg
from numba import njit
from numpy.typing import ArrayLike, NDArray

__all__ = ["BboResult", "immigration_emigration", "minimize", "species_probabilities"]

FloatArray = NDArray[np.float64]
CostFunction = Callable[[FloatArray], ArrayLike]

IMMIGRATION_MAX = 1.0  # I of eq. (39), as the thesis sets it (L844)
EMIGRATION_MAX = 1.0  # E of eq. (38)


@dataclass(frozen=True, slots=True)
class BboResult:
    """The outcome of one BBO run.

    Attributes
    ----------
    x : numpy.ndarray
        Best habitat found, shape (d,) [units of the decision variables].
    cost : float
        Its cost [units of the cost].
    history : numpy.ndarray
        Best cost after each generation, shape (generations,); non-increasing.
    evaluations : int
        Number of candidate evaluations (rows passed to ``cost``), ``P (1 + generations)``.
    """

    x: FloatArray
    cost: float
    history: FloatArray
    evaluations: int


def immigration_emigration(population: int) -> tuple[FloatArray, FloatArray]:
    """Immigration and emigration rates by rank, eqs. (38)–(39) with I = E = 1.

    Parameters
    ----------
    population : int
        Number of habitats P (≥ 2); ``S_max = P − 1``.

    Returns
    -------
    lam, mu : numpy.ndarray
        λ and μ of the habitats of rank 0 (best) … P−1 (worst), each shape (P,).
    """
    s_max = population - 1
    k = s_max - np.arange(population, dtype=np.float64)  # species count by rank
    mu = EMIGRATION_MAX * k / s_max  # eq. (38)
    lam = IMMIGRATION_MAX * (1.0 - k / s_max)  # eq. (39)
    return lam, mu


@lru_cache(maxsize=8)
def _probability_table(population: int, generations: int) -> FloatArray:
    s_max = population - 1
    k = np.arange(population, dtype=np.float64)  # indexed by species count here
    mu = EMIGRATION_MAX * k / s_max
    lam = IMMIGRATION_MAX * (1.0 - k / s_max)
    a = np.diag(-(lam + mu)) + np.diag(lam[:-1], -1) + np.diag(mu[1:], 1)  # eq. (42)
    step = scipy.linalg.expm(a)
    table = np.empty((generations, population))
    p = np.full(population, 1.0 / population)
    for g in range(generations):
        p = step @ p
        p /= p.sum()  # guards round-off only; A conserves Σ P exactly
        table[g] = p[::-1]  # by rank: rank r has k = S_max − r
    table.setflags(write=False)
    return table


def species_probabilities(population: int, generations: int) -> FloatArray:
    """Species-count probabilities P_i of eq. (42) at each generation, by rank.

    Parameters
    ----------
    population : int
        Number of habitats P (≥ 2).
    generations : int
        Number of generations.

    Returns
    -------
    numpy.ndarray
        ``P[g, r]``, the probability of the species count of rank ``r`` after ``g + 1`` unit
        time steps of eq. (42) from the uniform law, shape (generations, P); rows sum to 1.
        Read-only (cached).
    """
    if population < 2 or generations < 1:
        raise ValueError(
            f"population must be ≥ 2 and generations ≥ 1; got {population}, {generations}"
        )
    return _probability_table(population, generations)


def minimize(
    cost: CostFunction,
    lower: ArrayLike,
    upper: ArrayLike,
    *,
    population: int = 30,
    generations: int = 500,
    elites: int = 2,
    mutation_max: float = 0.005,
    clear_duplicates: bool = True,
    seed: int | np.random.Generator | None = None,
    initial: ArrayLike | None = None,
) -> BboResult:
    """Minimise ``cost`` within box bounds by chapter 5's BBO (see the module docstring).

    Parameters
    ----------
    cost : callable
        Maps candidates of shape (P, d) to costs of shape (P,); called once per generation
        with the whole population (and once for the initial one). Lower is better.
    lower, upper : array_like
        Bounds of the decision variables, shape (d,) [units of the variables]; lower < upper.
    population : int
        Number of habitats P, the thesis's n = 30.
    generations : int
        Number of generations, the thesis's T_max = 500.
    elites : int
        Habitats kept from one generation to the next, the thesis's D = 2 (0 ≤ D < P).
    mutation_max : float
        m_max of eq. (43), the thesis's 0.005 [probability per variable and generation].
    clear_duplicates : bool
        Redraw one variable of every non-elite candidate that repeats a better-ranked one
        (Simon 2008's duplicate clearing; step 5b of the module docstring).
    seed : int, numpy.random.Generator or None
        Seed of the one random generator of the run (same seed, same result).
    initial : array_like, optional
        Habitats that replace the first rows of the uniform initial population, shape
        (m, d) with m ≤ P, clipped to the bounds (the draws are made all the same, so the
        stream is the same with or without).

    Returns
    -------
    BboResult
        The best habitat, its cost, the best cost per generation and the evaluation count.
    """
    lo = np.atleast_1d(np.asarray(lower, dtype=np.float64))
    hi = np.atleast_1d(np.asarray(upper, dtype=np.float64))
    if lo.ndim != 1 or lo.shape != hi.shape or not np.all(lo < hi):
        raise ValueError(f"bounds must be two (d,) arrays with lower < upper; got {lo}, {hi}")
    if not 0 <= elites < population:
        raise ValueError(f"elites must be in [0, population); got {elites} of {population}")
    if not 0.0 <= mutation_max <= 1.0:
        raise ValueError(f"mutation_max must be a probability; got {mutation_max}")
    rng = np.random.default_rng(seed)
    n_var = lo.size
    span = hi - lo
    probs = species_probabilities(population, generations)
    lam, mu = immigration_emigration(population)
    lam = lam.copy()
    lam[:elites] = 0.0  # elites never immigrate (L865)
    cum_mu = np.cumsum(mu)
    worst = population // 2  # first rank of the worst half (Step 5)
    mut_rate = mutation_max * (1.0 - probs[:, worst:] / probs.max(axis=1, keepdims=True))

    # Buffers reused by every generation; `draws` is refilled in place, `u` and `dup` view it.
    draws = np.empty(4 * population * n_var + 2 * population)
    u = draws[: 4 * population * n_var].reshape(4, population, n_var)
    dup = draws[4 * population * n_var :].reshape(2, population)
    ranked = np.empty((population, n_var))
    new = np.empty((population, n_var))
    elite_x = np.empty((elites, n_var))
    elite_c = np.empty(elites)
    costs = np.empty(population)
    clear = bool(clear_duplicates)

    def evaluate(x: FloatArray) -> None:
        c = np.asarray(cost(x), dtype=np.float64)
        if c.shape != (x.shape[0],):
            raise ValueError(f"cost must return shape ({x.shape[0]},); got {c.shape}")
        costs[:] = c

    pop = lo + span * rng.random((population, n_var))
    if initial is not None:
        seeds = np.atleast_2d(np.asarray(initial, dtype=np.float64))[:population]
        if seeds.shape[1] != n_var:
            raise ValueError(f"initial habitats must have {n_var} variables; got {seeds.shape}")
        pop[: seeds.shape[0]] = np.clip(seeds, lo, hi)
    evaluate(pop)
    history = np.empty(generations)
    for g in range(generations):
        rng.random(out=draws)
        rates = mut_rate[g]
        _breed(
            pop, costs, u, dup, lam, cum_mu, rates, lo, span, clear, ranked, new, elite_x, elite_c
        )
        evaluate(new)
        history[g] = _restore_elites(new, costs, elite_x, elite_c)
        pop, new = new, pop
    best = int(np.argmin(costs))
    return BboResult(
        x=pop[best].copy(),
        cost=float(costs[best]),
        history=history,
        evaluations=population * (1 + generations),
    )


@njit(cache=True, nogil=True)
def _breed(
    pop: FloatArray,
    costs: FloatArray,
    u: FloatArray,
    dup: FloatArray,
    lam: FloatArray,
    cum_mu: FloatArray,
    mut_rate: FloatArray,
    lo: FloatArray,
    span: FloatArray,
    clear: bool,
    ranked: FloatArray,
    new: FloatArray,
    elite_x: FloatArray,
    elite_c: FloatArray,
) -> None:  # pragma: no cover - compiled; covered through minimize
    """Steps 1–5b of one generation: rank, set the elites aside, migrate, mutate, clear duplicates.

    Writes the ranked population into ``ranked``, the elites into ``elite_x``/``elite_c`` and
    the next candidates into ``new``; ``u`` (4, P, d) and ``dup`` (2, P) are uniform draws.
    """
    n_pop, n_var = pop.shape
    n_elite = elite_c.shape[0]
    order = np.argsort(costs, kind="mergesort")  # stable
    for r in range(n_pop):
        ranked[r] = pop[order[r]]
    for r in range(n_elite):
        elite_x[r] = ranked[r]
        elite_c[r] = costs[order[r]]
    total_mu = cum_mu[-1]
    worst = n_pop - mut_rate.shape[0]
    for i in range(n_pop):
        for s in range(n_var):
            value = ranked[i, s]
            if u[0, i, s] < lam[i]:  # eq. (41): immigrate this SIV
                # Roulette wheel on μ: the first j with cum_mu[j] > u·Σμ (u < 1, so j < P).
                target = u[1, i, s] * total_mu
                j = 0
                while cum_mu[j] <= target:
                    j += 1
                value = ranked[j, s]
            if i >= worst and u[2, i, s] < mut_rate[i - worst]:  # eq. (43), worst half
                value = lo[s] + span[s] * u[3, i, s]
            new[i, s] = value
    # Clear duplicates (Simon 2008): a copy of a better-ranked candidate gets one SIV redrawn.
    for i in range(n_elite, n_pop if clear else 0):
        for r in range(i):
            same = True
            for s in range(n_var):
                if new[i, s] != new[r, s]:
                    same = False
                    break
            if same:
                s = min(int(dup[0, i] * n_var), n_var - 1)
                new[i, s] = lo[s] + span[s] * dup[1, i]
                break


@njit(cache=True, nogil=True)
def _restore_elites(
    new: FloatArray, costs: FloatArray, elite_x: FloatArray, elite_c: FloatArray
) -> float:  # pragma: no cover - compiled; covered through minimize
    """Step 7: the D worst candidates (stable order) become the elites; returns the best cost."""
    n_pop = costs.shape[0]
    n_elite = elite_c.shape[0]
    order = np.argsort(costs, kind="mergesort")
    for r in range(n_elite):
        slot = order[n_pop - n_elite + r]
        new[slot] = elite_x[r]
        costs[slot] = elite_c[r]
    best = costs[0]
    for i in range(1, n_pop):
        best = min(best, costs[i])
    return best
