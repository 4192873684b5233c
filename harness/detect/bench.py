"""Benchmark: vectorised all-pairs CPA against a plain per-pair Python loop.

Run ``python -m harness.detect.bench``; prints the time per call of each and their ratio for
10, 100 and 1000 aircraft. Timings are measured here, never asserted in tests.
"""

import argparse
import math
import time
from collections.abc import Callable, Sequence
from functools import partial

import numpy as np

from harness.detect.cpa import REL_SPEED_EPS_M2PS2, closest_approach_all_pairs

DEFAULT_SIZES = (10, 100, 1000)
LOOP_BUDGET_S = 3.0  # [s] repeat budget of the slow loop (at least one timed call)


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
    reps = max(1, min(200, int(budget_s / max(first, 1e-9))))
    best = math.inf
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main(argv: Sequence[str] | None = None) -> None:
    """Time both implementations for each size and print times and speed-up ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="*", type=int, default=list(DEFAULT_SIZES))
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    print(f"{'N':>6} {'pairs':>9} {'numpy [ms]':>12} {'loop [ms]':>12} {'ratio':>8}")
    for n in args.sizes:
        pos = rng.uniform(-50_000.0, 50_000.0, (n, 3))
        vel = rng.normal(0.0, 100.0, (n, 3))
        t_vec = _time_per_call(partial(closest_approach_all_pairs, pos, vel), 1.0)
        t_loop = _time_per_call(partial(cpa_loop, pos, vel), LOOP_BUDGET_S)
        if n <= 100:  # same answers, or the comparison means nothing
            tau_loop, miss_loop = cpa_loop(pos, vel)
            ref = closest_approach_all_pairs(pos, vel)
            np.testing.assert_allclose(ref.tau_s, tau_loop, rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(ref.miss_distance_m, miss_loop, rtol=1e-9, atol=1e-6)
        print(
            f"{n:>6} {n * n:>9} {t_vec * 1e3:>12.3f} {t_loop * 1e3:>12.3f} {t_loop / t_vec:>8.1f}"
        )


if __name__ == "__main__":
    main()
