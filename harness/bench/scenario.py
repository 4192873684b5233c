"""``harness bench``: the speed targets in one table, or one scenario's harness against JSBSim.

``harness bench`` (no scenario) measures every target of :mod:`harness.bench.table` and
prints one table (``--json``: the same rows as JSON). ``harness bench SCENARIO`` times one
scenario: bare JSBSim stepping with the harness's property traffic
(:func:`harness.bench.loop.bare_stepping`) against the harness's loop with and without
its MCAP log, start-up excluded, and prints the wall times and their ratio.
"""

import json
import sys
from pathlib import Path

from rich.console import Console
from rich.table import Table

from harness.bench.loop import bare_stepping, harness_loop
from harness.bench.table import (
    BLUESKY_CPP_MS,
    BLUESKY_PYTHON_MS,
    CPA_LARGE_N,
    CPA_N,
    machine,
    measure,
    table_rows,
    to_json,
)
from harness.scenario import load_scenario


def bench(path: Path, console: Console) -> int:
    """Time one scenario: bare JSBSim against the harness's loop; returns the exit code."""
    scenario = load_scenario(path)
    text = path.read_text(encoding="utf-8")
    bare = bare_stepping(scenario)
    logged = harness_loop(scenario, text, with_log=True)
    unlogged = harness_loop(scenario, text, with_log=False)
    n_steps = round(scenario.duration_s * scenario.rates.fdm_hz)
    sim = scenario.duration_s
    console.print(
        f"scenario {scenario.name}: {len(scenario.aircraft)} aircraft, {sim:g} s simulated at "
        f"{scenario.rates.fdm_hz:g} Hz ({n_steps} steps)"
    )
    console.print(
        f"bare JSBSim stepping : {bare.wall_s:8.3f} s wall  ({bare.real_time_factor:7.1f}× real "
        f"time, {bare.us_per_aircraft_step:.2f} µs per aircraft-step, with the harness's "
        "property reads and control writes)"
    )
    for label, t in (("full harness + log   ", logged), ("harness without log  ", unlogged)):
        console.print(f"{label}: {t.wall_s:8.3f} s wall  ({t.real_time_factor:7.1f}× real time)")
    console.print(
        f"ratio harness / bare : {logged.wall_s / bare.wall_s:8.2f} with the log, "
        f"{unlogged.wall_s / bare.wall_s:.2f} without (start-up excluded; "
        "targets: ≤ 4 for chapter 4, ≤ 1.5 for the head-on pair)"
    )
    return 0


def bench_targets(
    console: Console,
    ch4_path: Path,
    head_on_path: Path,
    cpa_n: int = CPA_N,
    cpa_large_n: int = CPA_LARGE_N,
    as_json: bool = False,
    campaign: bool = True,
) -> int:
    """Measure every target and print the table (or its JSON); returns the exit code.
    ``campaign`` False leaves out the campaign row (``--no-campaign``).

    The exit code is 0 whether or not the targets are met: this is a report, not a test.
    """

    def progress(what: str) -> None:
        if not as_json:
            print(f"measuring {what} …", file=sys.stderr, flush=True)

    rows = measure(ch4_path, head_on_path, cpa_n, cpa_large_n, progress, campaign)
    if as_json:
        print(json.dumps(to_json(rows), indent=1, ensure_ascii=False))
        return 0
    m = machine()
    table = Table(
        title=f"harness bench — {m['date_utc']} UTC, {m['cpus']} cores, load "
        f"{' '.join(f'{x:g}' for x in m['load_average_1_5_15'])}",
        title_justify="left",
    )
    for column in ("target", "aim", "baseline", "measured", "measured / aim", ""):
        table.add_column(column, justify="left" if column == "target" else "right")
    for cells in table_rows(rows):
        table.add_row(*cells)
    console.print(table)
    steps = m["compiled_steps"]
    console.print(
        "compiled per-tick steps: "
        + ", ".join(
            f"{name.rsplit('.', 1)[-1].lstrip('_')} {state}" for name, state in steps.items()
        )
    )
    console.print(
        "baseline: the figures recorded before the speed work (not measured now). "
        f"BlueSky's all-pairs detection at N = {CPA_N}: {BLUESKY_PYTHON_MS:g} ms (Python), "
        f"{BLUESKY_CPP_MS:g} ms (C++), published figures on this machine, not measured here."
    )
    return 0
