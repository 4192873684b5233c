"""``harness sweep``: one or more scenarios over many seeds, with the distribution of results.

For each scenario it prints the number of runs, the minimum, median and maximum of the
closest approach (per pair) and how many runs met the ``expect:`` block, the spread of the
touchdowns when runs land, and can draw the distributions as a PNG. Exit code 1 when any run
fails its checks.
"""

from pathlib import Path

import numpy as np
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from harness.run.batch import Job, JobResult, progress_runner, run_jobs


def sweep(
    paths: list[Path],
    seeds: int,
    first_seed: int,
    overrides: list[str],
    avoid: bool,
    plot: Path | None,
    jobs: int | None,
    console: Console,
) -> int:
    """Run the sweep; returns the exit code."""
    todo = [
        Job(str(p), seed, tuple(overrides), avoid)
        for p in paths
        for seed in range(first_seed, first_seed + seeds)
    ]
    bar, done = progress_runner(console, len(todo), "sweep")
    with bar:
        results = run_jobs(todo, jobs, done)
    by_path: dict[str, list[JobResult]] = {}
    for r in results:
        by_path.setdefault(r.job.path, []).append(r)
    table = Table(
        title=f"sweep: seeds {first_seed}…{first_seed + seeds - 1}"
        + (f", {' '.join(overrides)}" if overrides else "")
        + ("" if avoid else ", no avoidance"),
        title_justify="left",
    )
    for col in (
        "scenario",
        "pair",
        "runs",
        "min 3-D min [m]",
        "median [m]",
        "max [m]",
        "expect met",
        "errors",
    ):
        table.add_column(col, justify="right" if "[" in col or col in ("runs",) else "left")
    distributions: dict[str, list[float]] = {}
    failed = 0
    for rs in by_path.values():
        ok = [r.summary for r in rs if r.summary is not None]
        errors = [r for r in rs if r.error is not None]
        failed += sum(1 for r in rs if not r.passed)
        name = rs[0].name
        pairs = {(p["a"], p["b"]) for s in ok for p in s["pairs"]}
        for a, b in sorted(pairs):
            values = [p["min_3d_m"] for s in ok for p in s["pairs"] if (p["a"], p["b"]) == (a, b)]
            distributions[f"{name}\n{a}–{b}"] = values
            table.add_row(
                escape(name),
                escape(f"{a} – {b}"),
                str(len(values)),
                f"{min(values):.0f}",
                f"{float(np.median(values)):.0f}",
                f"{max(values):.0f}",
                f"{sum(r.passed for r in rs)}/{len(rs)}",
                str(len(errors)),
            )
        if not pairs:
            table.add_row(
                escape(name), "—", str(len(rs)), "", "", "", f"0/{len(rs)}", str(len(errors))
            )
        for r in errors[:3]:
            console.print(f"[red]{escape(name)} seed {r.job.seed}: {escape(str(r.error))}[/]")
        for r in rs:
            missed = [f"{c.name} {c.measured} ({c.bound})" for c in r.checks if not c.passed]
            if r.error is None and missed:
                console.print(
                    f"[red]{escape(name)} seed {r.job.seed}: {escape('; '.join(missed))}[/]"
                )
    console.print(table)
    landings = _landing_table(by_path)
    if landings is not None:
        console.print(landings)
    if plot is not None and distributions:
        _plot(distributions, plot)
        console.print(f"plot: {plot}")
    return 1 if failed else 0


def _landing_table(by_path: dict[str, list[JobResult]]) -> Table | None:
    """Min, median and max of the touchdown figures per scenario, for runs that touched
    down; None when none did."""
    table = Table(title="touchdowns", title_justify="left")
    for col in ("scenario", "touched down", "sink [m/s]", "from aim point [m]",
                "centreline [m]"):  # fmt: skip
        table.add_column(col, justify="left" if col == "scenario" else "right")
    rows = 0
    for rs in by_path.values():
        records = [r.summary["landing"] for r in rs if r.summary and r.summary.get("landing")]
        if not records:
            continue
        rows += 1

        def spread(key: str, records: list[dict] = records) -> str:
            v = [float(x[key]) for x in records]
            return f"{min(v):.2f} / {float(np.median(v)):.2f} / {max(v):.2f}"

        table.add_row(
            escape(rs[0].name),
            f"{len(records)}/{len(rs)}",
            spread("sink_rate_mps"),
            spread("aim_point_distance_m"),
            spread("centreline_offset_m"),
        )
    if not rows:
        return None
    table.caption = "min / median / max"
    return table


def _plot(distributions: dict[str, list[float]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(max(6, 2 * len(distributions)), 4.5))
    labels = list(distributions)
    ax.boxplot([distributions[k] for k in labels], tick_labels=labels, whis=(0, 100))
    for i, k in enumerate(labels, start=1):
        ax.plot(np.full(len(distributions[k]), i), distributions[k], ".", alpha=0.5)
    ax.axhline(1852.0, color="red", lw=1, label="D_safe 1852 m")
    ax.set_ylabel("closest approach [m]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
