"""Fly the first conflicting encounters of scenarios/campaigns/ch4_geometry.yaml without
avoidance and with ``planner: {type: bbo}`` alone, and print the separations and the BBO
time per plan.

Usage: ``.venv/bin/python scripts/bench_bbo_encounters.py [COUNT]`` (default 10: the first
ten whose straight-line miss is below D_safe). The numba kernels are loaded from their
cache (or compiled) before the first flight, outside the timings
(:func:`harness.bench.bbo_encounters.fly_ch4_encounters`).
"""

import sys

from rich.console import Console

from harness.bench.bbo_encounters import bench_bbo_encounters

if __name__ == "__main__":
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    sys.exit(bench_bbo_encounters(Console(width=200), count))
