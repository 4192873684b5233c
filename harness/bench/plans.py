"""``harness bench plans``: each method's compute per plan, on chapter 4's encounters.

A sample of ``scenarios/campaigns/ch4_geometry.yaml``'s encounters (evenly spaced over the
campaign's 1002, so head-on to crossing, both sides, every intruder speed change) is flown
by each method exactly as the campaign flies it (``harness.campaign.task``), in this process,
one run at a time. Each planner update that made a plan is timed on the wall clock
(``PlannerTiming.plan_wall_s``: the whole ``update`` call, its bookkeeping included); the
table gives the median, the 90th percentile and the largest per method, the plans per run,
and the targets the methods are held to. The first run of each method also compiles or loads
its numba kernels: it is flown once first, untimed.
"""

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from harness.campaign.encounters import Encounter, build_encounters
from harness.campaign.spec import load_campaign
from harness.campaign.task import RunTask, flown_scenario, planner_section

CAMPAIGN = Path(__file__).resolve().parents[2] / "scenarios" / "campaigns" / "ch4_geometry.yaml"
METHODS = ("dgg", "bbo", "mdp", "mdp3d", "bands")
TARGETS_S = {"bbo": 0.050, "mdp": 0.020, "mdp3d": 0.150}
"""Median wall time per plan each method is held to [s] (methods not named: none)."""


@dataclass(frozen=True)
class PlanTimes:
    """One method's plans over the sample.

    Attributes
    ----------
    method : str
        The method.
    runs : int
        Runs flown.
    plan_s : numpy.ndarray
        Wall time of each update that made a plan [s].
    wall_s : float
        Wall time of the runs [s].
    errors : list[str]
        Runs that failed, with why.
    """

    method: str
    runs: int
    plan_s: np.ndarray
    wall_s: float
    errors: list[str]


def sample(n: int, campaign: Path = CAMPAIGN) -> tuple[list[Encounter], dict[str, object]]:
    """``n`` encounters evenly spaced over the campaign's, and its ``planners:`` sections."""
    spec = load_campaign(campaign)
    encounters = build_encounters(spec, campaign.parent)
    idx = np.unique(np.linspace(0, len(encounters) - 1, max(1, n)).round().astype(int))
    return [encounters[i] for i in idx], dict(spec.planners)


def time_plans(method: str, encounters: list[Encounter], planners: dict[str, object]) -> PlanTimes:
    """Fly ``encounters`` with ``method`` and collect its plans' wall times."""
    from harness.run.runner import run_scenario

    section = planner_section(method, planners)  # type: ignore[arg-type]
    times: list[float] = []
    errors: list[str] = []
    start = time.perf_counter()
    for i, enc in enumerate([encounters[0], *encounters]):
        task = RunTask("bench", enc, method, section, seed=1)
        try:
            result = run_scenario(flown_scenario(task), enc.text, None)
        except Exception as exc:  # a failing run is counted, the bench goes on
            errors.append(f"{enc.id}: {type(exc).__name__}: {exc}")
            continue
        if result.error is not None:
            errors.append(f"{enc.id}: {result.summary.stop_detail}")
        if i == 0:  # the warm-up: kernels compiled or loaded
            start = time.perf_counter()
            continue
        for timing in result.planner_timing.values():
            times.extend(timing.plan_wall_s)
    return PlanTimes(
        method, len(encounters), np.asarray(times), time.perf_counter() - start, errors
    )


def bench_plans(console: Console, encounters: int = 6, methods: tuple[str, ...] = METHODS) -> int:
    """Run ``harness bench plans`` and print its table; exit 1 when a method misses its
    target or a run fails."""
    sample_, planners = sample(encounters)
    console.print(
        f"{len(sample_)} encounters of {CAMPAIGN.name}, one run at a time, each method "
        "warmed up by one untimed run",
        highlight=False,
    )
    table = Table(title="compute per plan (wall time of the update that made it)")
    for col in ("method", "runs", "plans/run", "median [ms]", "p90 [ms]", "max [ms]"):
        table.add_column(col, justify="left" if col == "method" else "right", no_wrap=True)
    table.add_column("target")
    table.add_column("runs [s]", justify="right")
    ok = True
    for method in methods:
        console.print(f"flying {method} …", highlight=False)
        r = time_plans(method, sample_, planners)
        target = TARGETS_S.get(method)
        if r.plan_s.size:
            med, p90, mx = (float(np.percentile(r.plan_s, q)) * 1e3 for q in (50, 90, 100))
            cells = [f"{med:.1f}", f"{p90:.1f}", f"{mx:.1f}"]
        else:
            med, cells = float("nan"), ["–", "–", "–"]
        met = target is None or (r.plan_s.size > 0 and med <= target * 1e3)
        verdict = "–" if target is None else f"≤ {target * 1e3:.0f} ms " + ("✓" if met else "✗")
        ok = ok and met and not r.errors
        table.add_row(
            method,
            str(r.runs),
            f"{r.plan_s.size / max(r.runs, 1):.1f}",
            *cells,
            verdict,
            f"{r.wall_s:.1f}",
        )
        for err in r.errors:
            console.print(f"  {method}: run failed: {err}", highlight=False, markup=False)
    console.print(table)
    return 0 if ok else 1
