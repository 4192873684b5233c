"""``harness bench campaign``: what limits a campaign besides the runs themselves — the
Dask scheduler's overhead per task and the cost of writing and reading the rows — measured
here, to scale a campaign's cost from its measured per-run time."""

import tempfile
import time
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


def dataset_costs_s(rows: int) -> tuple[float, float]:
    """Writing ``rows`` rows in parts of 50 and reading them all back: seconds per row."""
    row: dict[str, Any] = {f.name: None for f in SCHEMA}
    row.update(campaign="b", method="dgg", seed=1, status="ok", min_3d_m=1.0, nmac=False)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        w = ResultWriter(out)
        start = time.perf_counter()
        for i in range(rows):
            w.add({**row, "encounter_id": f"{i:012x}"})
        w.flush()
        write = (time.perf_counter() - start) / rows
        start = time.perf_counter()
        n = read_rows(out).num_rows
        read = (time.perf_counter() - start) / max(n, 1)
    return write, read


def bench_campaign(console: Any, tasks: int = 2000, rows: int = 20000) -> int:
    """Print the per-task scheduler overhead and the dataset's per-row costs."""
    per_task = scheduler_overhead_s(tasks, 2)
    write, read = dataset_costs_s(rows)
    console.print(
        f"scheduler: {1e3 * per_task:.2f} ms per task ({tasks} trivial tasks, 2 workers)\n"
        f"dataset: {1e6 * write:.1f} µs per row written (parts of 50), {1e6 * read:.2f} µs "
        f"per row read ({rows} rows)\n"
        f"for 100 000 runs: {100_000 * per_task:.0f} s of scheduling, "
        f"{100_000 * write:.0f} s of writing, {100_000 * read:.1f} s to read them back"
    )
    return 0
