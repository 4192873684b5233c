"""``harness compare``: two runs' closest approaches side by side (with and without avoidance)."""

from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from harness.errors import LogError
from harness.replay.reader import read_log


def compare(first: Path, second: Path, console: Console) -> int:
    """Print each pair's closest approach and NMAC in both logs; returns the exit code.

    Raises
    ------
    LogError
        When either log cannot be read or has no summary.
    """
    logs = [read_log(first), read_log(second)]
    summaries = []
    for path, log in zip((first, second), logs, strict=True):
        if log.summary is None:
            raise LogError(f"{path}: the log has no /summary message to compare")
        summaries.append(log.summary)
    a, b = summaries
    labels = [
        f"{s.scenario} seed {s.seed} ({p.name})"
        for s, p in zip(summaries, (first, second), strict=True)
    ]
    table = Table(title="closest approach per pair", title_justify="left")
    table.add_column("pair", no_wrap=True)
    for label in labels:
        table.add_column(escape(f"{label} [m]"), justify="right", overflow="fold")
    table.add_column("difference [m]", justify="right")
    pairs_b = {(p.a, p.b): p for p in b.pairs}
    for p in a.pairs:
        q = pairs_b.get((p.a, p.b))
        table.add_row(
            escape(f"{p.a} – {p.b}"),
            f"{p.min_3d_m:.0f}" + (" NMAC" if p.nmac else ""),
            "—" if q is None else f"{q.min_3d_m:.0f}" + (" NMAC" if q.nmac else ""),
            "—" if q is None else f"{p.min_3d_m - q.min_3d_m:+.0f}",
        )
    console.print(table)
    closest_a = min((p.min_3d_m for p in a.pairs), default=float("nan"))
    closest_b = min((p.min_3d_m for p in b.pairs), default=float("nan"))
    console.print(
        escape(
            f"closest approach: {closest_a:.0f} m in {labels[0]}, {closest_b:.0f} m in {labels[1]}"
        )
    )
    return 0
