"""``harness bench``: bare JSBSim stepping against the full harness, same aircraft and time.

Both runs happen in one process. The bare run trims the same aircraft and calls
``FGFDMExec.run()`` for each in lock step for the scenario's duration, with fixed controls;
the harness run is :func:`run_scenario` with pilots, metrics and the MCAP log. Prints both
wall times and their ratio.
"""

import tempfile
import time
from pathlib import Path

from rich.console import Console

from harness.run.runner import run_scenario
from harness.scenario import load_scenario
from harness.world.world import World


def bench(path: Path, console: Console) -> int:
    """Run the benchmark; returns the exit code."""
    scenario = load_scenario(path)
    text = path.read_text(encoding="utf-8")
    n_steps = round(scenario.duration_s * scenario.rates.fdm_hz)

    world = World(scenario)
    fdms = [a.fdm for a in world.aircraft.values()]
    t0 = time.perf_counter()
    for _ in range(n_steps):
        for fdm in fdms:
            fdm.run()
    bare_s = time.perf_counter() - t0

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        World(scenario)
        setup_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        run_scenario(scenario, text, Path(tmp) / "bench.mcap")
        harness_s = time.perf_counter() - t0 - setup_s

    sim = scenario.duration_s
    n = len(fdms)
    console.print(
        f"scenario {scenario.name}: {n} aircraft, {sim:g} s simulated at "
        f"{scenario.rates.fdm_hz:g} Hz ({n_steps} steps)"
    )
    console.print(
        f"bare JSBSim stepping : {bare_s:8.3f} s wall  ({sim / bare_s:7.1f}× real time, "
        f"{bare_s / (n_steps * n) * 1e6:.2f} µs per aircraft-step)"
    )
    console.print(
        f"full harness + log   : {harness_s:8.3f} s wall  ({sim / harness_s:7.1f}× real time)"
    )
    console.print(f"ratio harness / bare : {harness_s / bare_s:8.2f}  (aim: ≤ 1.4)")
    return 0
