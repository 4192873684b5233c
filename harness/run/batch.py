"""Many runs at once: scenario × seed × overrides, in parallel over the machine's cores.

Used by ``harness regress``, ``harness sweep`` and ``harness table41``. Each job runs in a
worker process (JSBSim and the sockets are per process, the ports kernel-chosen), so runs
side by side never share state.
"""

import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.errors import HarnessError
from harness.metrics.check import Check
from harness.metrics.expect import check_expectations


@dataclass(frozen=True)
class Job:
    """One run to make.

    Attributes
    ----------
    path : str
        Scenario file.
    seed : int | None
        Seed override (None: the file's).
    overrides : tuple[str, ...]
        ``dotted.path=value`` settings.
    avoid : bool
        False runs the no-avoidance baseline.
    log_dir : str | None
        Folder for the MCAP log (None: no log).
    """

    path: str
    seed: int | None = None
    overrides: tuple[str, ...] = ()
    avoid: bool = True
    log_dir: str | None = None


@dataclass(frozen=True)
class JobResult:
    """What one run gave.

    Attributes
    ----------
    job : Job
        The job.
    name : str
        Scenario name.
    summary : dict[str, Any] | None
        The run's ``/summary`` (JSON form); None when it could not run.
    checks : list[Check]
        Its ``expect:`` checks (empty without an expect block).
    error : str | None
        Why it could not run, or the internal error that stopped it.
    wall_s : float
        Wall-clock time [s].
    """

    job: Job
    name: str
    summary: dict[str, Any] | None
    checks: list[Check]
    error: str | None
    wall_s: float

    @property
    def passed(self) -> bool:
        """True when it ran and every check passed."""
        return self.error is None and all(c.passed for c in self.checks)


def run_job(job: Job) -> JobResult:
    """Run one job (in whatever process calls it)."""
    from harness.run.runner import run_scenario
    from harness.scenario import load_scenario
    from harness.scenario.model import without_avoidance

    start = time.perf_counter()
    try:
        scenario = load_scenario(job.path, job.overrides)
        if job.seed is not None:
            scenario = scenario.model_copy(update={"seed": job.seed})
        if not job.avoid:
            scenario = without_avoidance(scenario)
        text = Path(job.path).read_text(encoding="utf-8")
        log = None
        if job.log_dir is not None:
            suffix = "" if job.seed is None else f"-seed{job.seed}"
            suffix += "" if job.avoid else "-no-avoid"
            log = Path(job.log_dir) / f"{scenario.name}{suffix}.mcap"
        result = run_scenario(scenario, text, log)
        checks = (
            check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
            if scenario.expect is not None
            else []
        )
        error = result.summary.stop_detail if result.error is not None else None
        return JobResult(
            job, scenario.name, result.summary.to_json(), checks, error, time.perf_counter() - start
        )
    except HarnessError as exc:
        return JobResult(job, Path(job.path).stem, None, [], str(exc), time.perf_counter() - start)


def run_jobs(
    jobs: Sequence[Job],
    workers: int | None = None,
    on_done: Callable[[JobResult], None] | None = None,
) -> list[JobResult]:
    """Run jobs in parallel; results in the order of ``jobs``.

    Parameters
    ----------
    jobs : sequence of Job
        What to run.
    workers : int | None
        Parallel processes (default: the machine's cores).
    on_done : callable, optional
        Called with each result as it completes (progress).
    """
    n = max(1, workers or os.cpu_count() or 1)
    results: list[JobResult | None] = [None] * len(jobs)
    with ProcessPoolExecutor(max_workers=n) as pool:
        futures = {pool.submit(run_job, job): i for i, job in enumerate(jobs)}
        for future in as_completed(futures):
            result = future.result()
            results[futures[future]] = result
            if on_done is not None:
                on_done(result)
    return [r for r in results if r is not None]


def progress_runner(
    console: Any, total: int, label: str
) -> tuple[Any, Callable[[JobResult], None]]:
    """A rich progress bar on a terminal (a no-op elsewhere) and its per-result callback."""
    from contextlib import nullcontext

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    if not console.is_terminal:
        return nullcontext(), lambda _r: None
    bar = Progress(
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    )
    task = bar.add_task(label, total=total)
    return bar, lambda _r: bar.advance(task)
