"""Benchmark: the compiled all-pairs CPA against the numpy reference and a per-pair loop.

Run ``python -m harness.bench.cpa``; prints the time per call of the compiled kernel
(:func:`closest_approach_all_pairs`, τ and miss distance of every pair), its compact form
(:func:`conflicting_pairs`), the numpy reference (every field of every ordered pair) and the
plain Python loop, for 10, 100, 1000 and 10 000 aircraft (the reference and the loop only
up to 1000). Timings are measured here, never asserted in tests; ``harness bench`` reports
the N = 1000 and N = 10 000 figures beside their targets.
"""

import argparse
import math
import time
from collections.abc import Callable, Sequence
from functools import partial

import numpy as np

from harness.detect.cpa import (
    REL_SPEED_EPS_M2PS2,
    closest_approach_all_pairs,
    closest_approach_all_pairs_reference,
    conflicting_pairs,
)

DEFAULT_SIZES = (10, 100, 1000, 10_000)
LOOP_BUDGET_S = 3.0  # [s] repeat budget of the slow loop (at least one timed call)
REFERENCE_MAX_N = 1000  # the reference's eight N × N arrays: 1.7 GB at N = 3000
BOX_M = 50_000.0  # [m] half-width of the cube the aircraft are drawn in
SPEED_SIGMA_MPS = 100.0  # [m/s] per velocity component
D_SAFE_M = 1852.0  # [m] the chapter 4 scenarios' safety distance, for the compact form
HORIZON_S = 120.0  # [s] and their look-ahead


def cpa_loop(pos: np.ndarray, vel: np.ndarray) -> tuple[list[list[float]], list[list[float]]]:
    """Reference per-pair loop: τ and miss distance for every ordered pair, in pure Python.

    Parameters
    ----------
    pos, vel : numpy.ndarray
        ENU positions [m] and velocities [m/s], shape (N, 3).

    Returns
    -------
    tuple of list
        τ [s] and |D_m| [m] as N × N nested lists.
    """
    p, v = pos.tolist(), vel.tolist()
    n = len(p)
    tau = [[0.0] * n for _ in range(n)]
    miss = [[0.0] * n for _ in range(n)]
    for i in range(n):
        pi, vi = p[i], v[i]
        for j in range(n):
            dx, dy, dz = p[j][0] - pi[0], p[j][1] - pi[1], p[j][2] - pi[2]
            ux, uy, uz = v[j][0] - vi[0], v[j][1] - vi[1], v[j][2] - vi[2]
            vv = ux * ux + uy * uy + uz * uz
            # eq. (16) written out on purpose: the benchmark checks the vectorised code against
            # this independent loop (harness.geometry holds the one used in the harness).
            t = -(dx * ux + dy * uy + dz * uz) / vv if vv >= REL_SPEED_EPS_M2PS2 else 0.0
            tau[i][j] = t
            miss[i][j] = math.sqrt((dx + ux * t) ** 2 + (dy + uy * t) ** 2 + (dz + uz * t) ** 2)
    return tau, miss


def _time_per_call(fn: Callable[[], object], budget_s: float) -> float:
    """Best-of-repeats time of one call [s] after one warm-up call.

    The warm-up lets the allocator settle: the first call that touches a fresh 24 MB array
    pays its page faults, later ones reuse the memory.
    """
    t0 = time.perf_counter()
    fn()
    first = time.perf_counter() - t0
    reps = max(1, min(2000, int(budget_s / max(first, 1e-9))))
    best = math.inf
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def traffic(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """N aircraft uniform in a 100 km cube with normal velocities: positions [m], velocities
    [m/s], each shape (N, 3)."""
    rng = np.random.default_rng(seed)
    return rng.uniform(-BOX_M, BOX_M, (n, 3)), rng.normal(0.0, SPEED_SIGMA_MPS, (n, 3))


def time_all_pairs_s(n: int, seed: int = 0, budget_s: float = 1.0) -> dict[str, float]:
    """Best time per call [s] of the kernel, its compact form and (N ≤ 1000) the reference.

    Returns
    -------
    dict
        ``kernel_s``, ``compact_s``, ``conflicts`` (pairs in conflict) and, for
        ``n <= REFERENCE_MAX_N``, ``reference_s``.
    """
    pos, vel = traffic(n, seed)
    out = {
        "kernel_s": _time_per_call(partial(closest_approach_all_pairs, pos, vel), budget_s),
        "compact_s": _time_per_call(
            partial(conflicting_pairs, pos, vel, D_SAFE_M, HORIZON_S), budget_s
        ),
        "conflicts": float(len(conflicting_pairs(pos, vel, D_SAFE_M, HORIZON_S))),
    }
    if n <= REFERENCE_MAX_N:
        out["reference_s"] = _time_per_call(
            partial(closest_approach_all_pairs_reference, pos, vel), budget_s
        )
    return out


def main(argv: Sequence[str] | None = None) -> None:
    """Time both implementations for each size and print times and speed-up ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="*", type=int, default=list(DEFAULT_SIZES))
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    print(
        f"{'N':>6} {'pairs':>11} {'kernel [ms]':>12} {'compact [ms]':>13} {'numpy [ms]':>11} "
        f"{'loop [ms]':>11} {'numpy/kernel':>13}"
    )
    for n in args.sizes:
        pos, vel = traffic(n, args.seed)
        t = time_all_pairs_s(n, args.seed)
        if n <= 100:  # same answers, or the comparison means nothing
            tau_loop, miss_loop = cpa_loop(pos, vel)
            ref = closest_approach_all_pairs(pos, vel)
            np.testing.assert_allclose(ref.tau_s, tau_loop, rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(ref.miss_distance_m, miss_loop, rtol=1e-9, atol=1e-6)
        loop = (
            f"{_time_per_call(partial(cpa_loop, pos, vel), LOOP_BUDGET_S) * 1e3:>11.3f}"
            if n <= REFERENCE_MAX_N
            else f"{'—':>11}"
        )
        numpy = f"{t['reference_s'] * 1e3:>11.3f}" if "reference_s" in t else f"{'—':>11}"
        ratio = f"{t['reference_s'] / t['kernel_s']:>13.1f}" if "reference_s" in t else f"{'—':>13}"
        print(
            f"{n:>6} {n * (n - 1) // 2:>11} {t['kernel_s'] * 1e3:>12.3f} "
            f"{t['compact_s'] * 1e3:>13.3f} {numpy} {loop} {ratio}"
        )


if __name__ == "__main__":
    main()
