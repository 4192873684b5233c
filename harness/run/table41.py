"""``harness table41``: the thesis's Table 4.1 beside what this harness measures.

Runs the four chapter 4 scenarios (``scenarios/thesis/ch4_s*.yaml``) with and without
avoidance, in parallel, and prints the closest approach of each with the value the thesis
published. The thesis's numbers are printed for comparison only; nothing is checked
against them.
"""

from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from harness.run.batch import Job, progress_runner, run_jobs

# Table 4.1 of the thesis, "Minimum relative distance" [m], as published.
THESIS_TABLE_4_1_M = {"ch4_s1": 2043.0, "ch4_s2": 2032.0, "ch4_s3": 2146.0, "ch4_s4": 1998.0}
CASES = {
    "ch4_s1": "both 150 m/s",
    "ch4_s2": "A speeds up when B avoids",
    "ch4_s3": "A at 180 m/s",
    "ch4_s4": "A slows down when B avoids",
}


def table41(folder: Path, jobs: int | None, console: Console) -> int:
    """Print the table; returns 1 if a run with avoidance came closer than 1852 m."""
    names = sorted(THESIS_TABLE_4_1_M)
    todo = [
        Job(str(folder / f"{n}.yaml"), None, (), avoid) for n in names for avoid in (True, False)
    ]
    bar, done = progress_runner(console, len(todo), "table 4.1")
    with bar:
        results = {(Path(r.job.path).stem, r.job.avoid): r for r in run_jobs(todo, jobs, done)}
    table = Table(title="Table 4.1 — minimum relative distance [m]", title_justify="left")
    for col in ("scenario", "case", "thesis", "with S&A", "without S&A", "ρ", "ψ* [°]"):
        table.add_column(col, justify="left" if col in ("scenario", "case") else "right")
    worst = float("inf")
    for n in names:
        with_sa, without = results[(n, True)], results[(n, False)]
        if with_sa.summary is None or without.summary is None:
            console.print(f"[red]{n}: {with_sa.error or without.error}[/]")
            return 2
        d_with = with_sa.summary["pairs"][0]["min_3d_m"]
        d_without = without.summary["pairs"][0]["min_3d_m"]
        worst = min(worst, d_with)
        rho, psi = _turn(with_sa.summary)
        table.add_row(
            n,
            CASES[n],
            f"{THESIS_TABLE_4_1_M[n]:.0f}",
            f"{d_with:.0f}",
            f"{d_without:.0f}",
            rho,
            psi,
        )
    console.print(table)
    return 0 if worst >= 1852.0 else 1


def _turn(summary: dict[str, Any]) -> tuple[str, str]:
    """ρ and the turn ψ* (first plan, and the largest if it was widened)."""
    avoid = summary.get("avoidance") or []
    if not avoid or avoid[0]["first_turn_deg"] is None:
        return "—", "—"
    a = avoid[0]
    details = a.get("details") or {}
    first, largest = a["first_turn_deg"], details.get("psi_star_deg")
    if largest is None or details.get("rho") is None:
        return "—", f"{first:.1f}"
    psi = f"{first:.1f}" if largest - first < 0.1 else f"{first:.1f} → {largest:.1f}"
    return f"{details['rho']:.3f}", psi
