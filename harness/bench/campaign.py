"""``harness bench campaign``: what limits a campaign besides the runs themselves — the
Dask scheduler's overhead per task, a run task's own start-up on a worker (its first task,
which imports the harness, and the later ones, which do not) and the cost of writing and
reading the rows — measured here, to scale a campaign's cost from its measured per-run time."""

import statistics
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from harness.campaign.dataset import SCHEMA, ResultWriter, read_rows


def _noop(i: int) -> int:
    return i


def scheduler_overhead_s(tasks: int, workers: int) -> float:
    """Wall time per trivial task [s] through a LocalCluster of ``workers`` processes."""
    from dask.distributed import Client, LocalCluster, wait

    cluster = LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        dashboard_address=":0",
        silence_logs=40,
    )
    with cluster, Client(cluster) as c:
        c.submit(_noop, -1).result()  # warm
        start = time.perf_counter()
        futures = [c.submit(_noop, i, pure=False) for i in range(tasks)]
        wait(futures)
        return (time.perf_counter() - start) / tasks


@dataclass(frozen=True)
class TaskOverhead:
    """Round trips of one-step run tasks through one worker process [s].

    Attributes
    ----------
    first_s : float
        The worker's first task: it imports the harness (once per worker).
    later_s : float
        Median of the later tasks of the same encounter: scheduling, the run's set-up (the
        world's model load and trim, pilots) and its row.
    in_task_s : float
        Median of the later tasks' own ``wall_s`` (the row's run time, set-up included).
    """

    first_s: float
    later_s: float
    in_task_s: float


def task_overhead_s(tasks: int = 8) -> TaskOverhead:
    """Run the shipped head-on encounter for one FDM step, ``tasks`` times, one worker."""
    from dask.distributed import Client, LocalCluster

    from harness.campaign.encounters import Encounter
    from harness.campaign.task import RunTask, run_task
    from harness.catalog import find_scenario

    path = find_scenario("encounters/head_on")
    text = path.read_text(encoding="utf-8")
    enc = Encounter("bench", "scenario", text, path.name, ("duration_s=0.008",))
    cluster = LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0",
        silence_logs=40,
    )  # fmt: skip
    trips, walls = [], []
    with cluster, Client(cluster) as c:
        c.submit(_noop, -1).result()  # the worker is up before the clock starts
        for seed in range(max(2, tasks)):
            start = time.perf_counter()
            row = c.submit(run_task, RunTask("bench", enc, "none", None, seed), pure=False)
            got = row.result()
            trips.append(time.perf_counter() - start)
            walls.append(float(got["wall_s"]))
            if got["status"] != "ok":
                raise RuntimeError(f"the bench's run task failed: {got['error']}")
    return TaskOverhead(trips[0], statistics.median(trips[1:]), statistics.median(walls[1:]))


def dataset_costs_s(rows: int) -> tuple[float, float]:
    """Writing ``rows`` rows (each journalled and synced, in parts of 50) and reading them all
    back: seconds per row."""
    row: dict[str, Any] = {f.name: None for f in SCHEMA}
    row.update(campaign="b", method="dgg", seed=1, status="ok", min_3d_m=1.0, nmac=False)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        w = ResultWriter(out)
        start = time.perf_counter()
        for i in range(rows):
            w.add({**row, "encounter_id": f"{i:012x}"})
        w.close()
        write = (time.perf_counter() - start) / rows
        start = time.perf_counter()
        n = read_rows(out).num_rows
        read = (time.perf_counter() - start) / max(n, 1)
    return write, read


def bench_campaign(console: Any, tasks: int = 2000, rows: int = 20000) -> int:
    """Print the per-task scheduler overhead, a run task's start-up and the dataset's costs."""
    per_task = scheduler_overhead_s(tasks, 2)
    run = task_overhead_s()
    write, read = dataset_costs_s(rows)
    console.print(
        f"scheduler: {1e3 * per_task:.2f} ms per task ({tasks} trivial tasks, 2 workers)\n"
        f"run task (one FDM step of the head-on pair, one worker): first {run.first_s:.3f} s "
        f"(imports the harness, once per worker), later {1e3 * run.later_s:.0f} ms round "
        f"trip, {1e3 * run.in_task_s:.0f} ms of it in the task (set-up: model load, trim, "
        "pilots; the scenario is validated once per worker and encounter)\n"
        f"dataset: {1e6 * write:.1f} µs per row written (parts of 50), {1e6 * read:.2f} µs "
        f"per row read ({rows} rows)\n"
        f"for 100 000 runs: {100_000 * per_task:.0f} s of scheduling, "
        f"{100_000 * write:.0f} s of writing, {100_000 * read:.1f} s to read them back"
    )
    return 0
