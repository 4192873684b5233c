"""``harness regress``: run every scenario that has an ``expect:`` block, in parallel.

Prints a pass/fail table with the measured values beside the bounds, optionally writes JUnit
XML, and exits 1 when any check fails (2 when a scenario file is invalid).
"""

import os
import tempfile
import xml.etree.ElementTree as ET
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from harness.errors import HarnessError
from harness.metrics.expect import Check, check_expectations


@dataclass(frozen=True)
class ScenarioOutcome:
    """The result of one scenario in a regression.

    Attributes
    ----------
    path : str
        Scenario file.
    name : str
        Scenario name.
    checks : list[Check]
        Its checks (empty when it could not run).
    error : str | None
        Why it could not run, if it could not.
    wall_s : float
        Wall-clock time of the run [s].
    """

    path: str
    name: str
    checks: list[Check]
    error: str | None
    wall_s: float

    @property
    def passed(self) -> bool:
        """True when it ran and every check passed."""
        return self.error is None and all(c.passed for c in self.checks)


def discover(paths: list[Path]) -> list[Path]:
    """Scenario files under ``paths`` (files as given, folders searched for ``*.yaml``)."""
    found: list[Path] = []
    for p in paths:
        if p.is_dir():
            found.extend(sorted(p.rglob("*.yaml")))
        elif p.is_file():
            found.append(p)
        else:
            raise HarnessError(f"{p}: no such scenario file or folder")
    return found


def _run_one(path: str, out_dir: str) -> ScenarioOutcome:
    import time

    from harness.run.runner import run_scenario
    from harness.scenario import load_scenario

    start = time.perf_counter()
    try:
        scenario = load_scenario(path)
        assert scenario.expect is not None
        text = Path(path).read_text(encoding="utf-8")
        log = Path(out_dir) / f"{scenario.name}.mcap"
        result = run_scenario(scenario, text, log)
        checks = check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
        error = None
        if result.error is not None:
            error = result.summary.stop_detail
        return ScenarioOutcome(path, scenario.name, checks, error, time.perf_counter() - start)
    except HarnessError as exc:
        return ScenarioOutcome(path, Path(path).stem, [], str(exc), time.perf_counter() - start)


def regress(
    paths: list[Path], junit: Path | None, jobs: int | None, out: Path | None, console: Console
) -> int:
    """Run the regression; returns the exit code."""
    from harness.scenario import load_scenario

    files = discover(paths)
    selected: list[str] = []
    invalid: list[ScenarioOutcome] = []
    for f in files:
        try:
            s = load_scenario(f)
        except HarnessError as exc:
            invalid.append(ScenarioOutcome(str(f), f.stem, [], str(exc), 0.0))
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
    with ProcessPoolExecutor(max_workers=workers) as pool:
        outcomes = list(pool.map(_run_one, selected, [str(out_dir)] * len(selected)))
    outcomes = invalid + outcomes
    console.print(_table(outcomes))
    n_pass = sum(o.passed for o in outcomes)
    console.print(f"{n_pass} passed, {len(outcomes) - n_pass} failed")
    if junit is not None:
        write_junit(outcomes, junit)
    if invalid:
        return 2
    return 0 if n_pass == len(outcomes) else 1


def _table(outcomes: list[ScenarioOutcome]) -> Table:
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


def write_junit(outcomes: list[ScenarioOutcome], path: Path) -> None:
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
            file=o.path,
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
