"""``harness regress``: run every scenario that has an ``expect:`` block, in parallel.

Prints a pass/fail table with the measured values beside the bounds, optionally writes JUnit
XML, and exits 1 when any check fails (2 when a scenario file is invalid).
"""

import os
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from harness.catalog import scenario_files
from harness.errors import HarnessError
from harness.run.batch import Job, JobResult, progress_runner, run_jobs


def discover(paths: list[Path]) -> list[Path]:
    """Scenario files under ``paths`` (files as given, folders searched for ``*.yaml``)."""
    found: list[Path] = []
    for p in paths:
        if p.is_dir():
            found.extend(scenario_files(p))
        elif p.is_file():
            found.append(p)
        else:
            raise HarnessError(f"{p}: no such scenario file or folder")
    return found


def regress(
    paths: list[Path], junit: Path | None, jobs: int | None, out: Path | None, console: Console
) -> int:
    """Run the regression; returns the exit code."""
    from harness.scenario import load_scenario

    files = discover(paths)
    selected: list[str] = []
    invalid: list[JobResult] = []
    for f in files:
        try:
            s = load_scenario(f)
        except HarnessError as exc:
            invalid.append(JobResult(Job(str(f)), f.stem, None, [], str(exc), 0.0))
            continue
        if s.expect is not None:
            selected.append(str(f))
    out_dir = out if out is not None else Path(tempfile.mkdtemp(prefix="harness-regress-"))
    out_dir.mkdir(parents=True, exist_ok=True)
    workers = max(1, jobs or os.cpu_count() or 1)
    console.print(
        f"regress: {len(selected)} scenarios with expect: blocks, {workers} at a time; "
        f"logs in {out_dir}"
    )
    todo = [Job(path, log_dir=str(out_dir)) for path in selected]
    bar, done = progress_runner(console, len(todo), "regress")
    with bar:
        outcomes = invalid + run_jobs(todo, workers, done)
    console.print(_table(outcomes))
    n_pass = sum(o.passed for o in outcomes)
    console.print(f"{n_pass} passed, {len(outcomes) - n_pass} failed")
    if junit is not None:
        write_junit(outcomes, junit)
    if invalid:
        return 2
    return 0 if n_pass == len(outcomes) else 1


def _table(outcomes: list[JobResult]) -> Table:
    table = Table(title="regression", title_justify="left")
    for col in ("scenario", "check", "measured", "bound", "result"):
        table.add_column(col)
    for o in outcomes:
        if o.error is not None:
            table.add_row(
                escape(o.name), "runs", escape(o.error.splitlines()[0]), "", "[bold red]ERROR[/]"
            )
        for c in o.checks:
            table.add_row(
                escape(o.name),
                escape(c.name),
                escape(c.measured),
                escape(c.bound),
                "PASS" if c.passed else "[bold red]FAIL[/]",
            )
    return table


def write_junit(outcomes: list[JobResult], path: Path) -> None:
    """Write JUnit XML: one test suite, one test case per scenario."""
    failures = sum(1 for o in outcomes if o.error is None and not o.passed)
    errors = sum(1 for o in outcomes if o.error is not None)
    suite = ET.Element(
        "testsuite",
        name="harness.regress",
        tests=str(len(outcomes)),
        failures=str(failures),
        errors=str(errors),
        time=f"{sum(o.wall_s for o in outcomes):.3f}",
    )
    for o in outcomes:
        case = ET.SubElement(
            suite,
            "testcase",
            classname="scenarios",
            name=o.name,
            file=o.job.path,
            time=f"{o.wall_s:.3f}",
        )
        if o.error is not None:
            ET.SubElement(case, "error", message=o.error.splitlines()[0]).text = o.error
        for c in o.checks:
            if not c.passed:
                ET.SubElement(
                    case, "failure", message=f"{c.name}: {c.measured}, expected {c.bound}"
                )
        out = "\n".join(
            f"{c.name}: {c.measured} ({c.bound}) {'PASS' if c.passed else 'FAIL'}" for c in o.checks
        )
        ET.SubElement(case, "system-out").text = out
    root = ET.Element("testsuites")
    root.append(suite)
    tree = ET.ElementTree(root)
    path.parent.mkdir(parents=True, exist_ok=True)
    tree.write(path, encoding="utf-8", xml_declaration=True)
