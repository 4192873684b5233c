"""``harness reproduce [--quick] [--out DIR] [--only NAME,…] [--jobs N]``: fly every thesis
experiment, write ``DIR/results.json``, its figures and ``DIR/README.md``; with the default
``--out`` (the project's ``docs/results``) also the project README's generated tables.

Nothing is written unless every run flew: a failed run is reported and the command exits 1,
leaving the files as they were. ``--only`` flies some experiments and replaces just their
entries of an existing ``results.json``.
"""

import argparse
import json
import os
import platform
import subprocess
import tempfile
import time
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from rich.console import Console

from harness.errors import HarnessError
from harness.reproduce.experiments import NAMES, experiments
from harness.run.batch import Job, JobResult, progress_runner, run_jobs


def _commit(folder: Path) -> str | None:
    """The git commit of the checkout holding ``folder`` (None outside one)."""
    try:
        out = subprocess.run(
            ["git", "-C", str(folder), "rev-parse", "HEAD"],
            capture_output=True, text=True, check=True, timeout=10,
        )  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def _default_out() -> Path:
    from harness.catalog import docs_dir

    docs = docs_dir()
    return (docs if docs is not None else Path("docs")) / "results"


def _only(text: str | None) -> list[str]:
    if text is None:
        return list(NAMES)
    names = [n.strip() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in NAMES]
    if unknown or not names:
        raise HarnessError(
            f"--only: got {text!r}; expected a comma-separated subset of {', '.join(NAMES)}"
        )
    return names


def _write(path: Path, text: str) -> None:
    """Write ``text`` whole or not at all (a temporary file renamed over ``path``)."""
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _lines(console: Console, total: int, start: float) -> Callable[[JobResult], None]:
    """A progress line every 5 % of ``total`` runs, for output that is not a terminal."""
    step = max(1, total // 20)
    count = [0]

    def done(_result: JobResult) -> None:
        count[0] += 1
        if count[0] % step == 0 or count[0] == total:
            wall = time.perf_counter() - start
            console.print(f"reproduce: {count[0]}/{total} runs, {wall:.0f} s")

    return done


def reproduce(
    quick: bool, out: Path, only: list[str], workers: int | None, console: Console
) -> int:
    """Fly the experiments and write the results; returns the exit code."""
    from harness.campaign.code import code_version

    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    # What flies, taken before the runs (the checkout may change while they fly).
    made_by = {"commit": _commit(Path(__file__).parent), "code": code_version()}
    with tempfile.TemporaryDirectory() as tmp:
        chosen = [e for e in experiments(quick, Path(tmp)) if e.name in only]
        jobs: list[Job] = list(dict.fromkeys(j for e in chosen for j in e.jobs))
        n_workers = max(1, workers or os.cpu_count() or 1)
        console.print(
            f"reproduce: {', '.join(e.name for e in chosen)}"
            f" ({'quick, one seed each' if quick else 'full'}): {len(jobs)} runs on"
            f" {n_workers} worker{'s' if n_workers > 1 else ''}"
        )
        bar, done = progress_runner(console, len(jobs), "reproduce")
        if not console.is_terminal:  # a log file: a line every 5 % of the runs
            done = _lines(console, len(jobs), time.perf_counter())
        with bar:
            flown = run_jobs(jobs, n_workers, done)
        failed = [r for r in flown if r.error is not None or r.summary is None]
        for r in failed:
            console.print(f"[red]{r.name} (seed {r.job.seed}): {r.error}[/]")
        if failed:
            console.print(f"[red]{len(failed)} of {len(jobs)} runs failed; nothing written[/]")
            return 1
        results = {r.job: r for r in flown}
        figures = {e.name: e.collect(results) for e in chosen}
    wall = time.perf_counter() - start
    return _publish(out, figures, made_by, quick, len(jobs), n_workers, wall, console)


def _publish(
    out: Path,
    figures: dict[str, Any],
    made_by: dict[str, str | None],
    quick: bool,
    runs: int,
    workers: int,
    wall_s: float,
    console: Console,
) -> int:
    import jsbsim
    import numpy as np

    path = out / "results.json"
    results: dict[str, Any] = {}
    if path.is_file() and set(figures) != set(NAMES):
        results = json.loads(path.read_text(encoding="utf-8"))
    results.update(figures)
    made = {
        "quick": quick,
        "finished_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        **made_by,
    }
    previous = results.get("made_by") or _made_by_of(results.get("run"))
    results["made_by"] = {n: made if n in figures else previous.get(n) for n in NAMES}
    results["made_by"] = {n: m for n, m in results["made_by"].items() if m is not None}
    results["run"] = {
        "command": "harness reproduce" + (" --quick" if quick else ""),
        "experiments": sorted(figures),
        "quick": quick,
        "runs": runs,
        "workers": workers,
        "wall_s": wall_s,
        "finished_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        **made_by,
        "versions": {
            "python": platform.python_version(),
            "jsbsim": jsbsim.__version__,
            "numpy": np.__version__,
            "machine": platform.machine(),
        },
    }
    ordered = {k: results[k] for k in ("run", "made_by", *NAMES) if k in results}
    write_pages(out, ordered, console)
    console.print(f"{runs} runs, {wall_s:.0f} s")
    return 0


def _made_by_of(run: dict[str, Any] | None) -> dict[str, Any]:
    """Each experiment's provenance from a results file's ``run`` record (files written
    before ``made_by`` was kept per experiment)."""
    if not run:
        return {}
    keys = ("quick", "finished_utc", "commit", "code")
    return {n: {k: run.get(k) for k in keys} for n in run.get("experiments", [])}


def write_pages(out: Path, results: dict[str, Any], console: Console) -> None:
    """Draw the figures and write ``results.json``, ``README.md`` and, when ``out`` is the
    project's ``docs/results``, the generated blocks of the project's pages."""
    from harness.reproduce.page import page
    from harness.reproduce.plots import draw

    path = out / "results.json"
    results["run"]["figures"] = draw(results, out)
    _write(path, json.dumps(results, indent=1, allow_nan=False) + "\n")
    _write(out / "README.md", page(results))
    console.print(f"wrote {path}, {out / 'README.md'} and {len(results['run']['figures'])} figures")
    root = out.parent.parent
    if out.resolve() == _default_out().resolve():
        from harness.campaign.results_doc import fill
        from harness.reproduce.document import DOC_BLOCKS, blocks

        rendered = blocks(results)
        for name, keys in DOC_BLOCKS.items():
            doc = root / name
            shown = {k: rendered[k] for k in keys if k in rendered}
            if doc.is_file() and shown:
                _write(doc, fill(doc.read_text(encoding="utf-8"), shown))
                console.print(f"rewrote the generated tables of {doc}")


def cmd_reproduce(args: argparse.Namespace, console: Console) -> int:
    """``harness reproduce``."""
    out = args.out if args.out is not None else _default_out()
    if args.render:
        path = out / "results.json"
        if not path.is_file():
            raise HarnessError(f"--render: {path} does not exist; fly the experiments first")
        try:
            results = json.loads(path.read_text(encoding="utf-8"))
        except ValueError as exc:
            raise HarnessError(f"--render: {path} is not JSON ({exc})") from None
        write_pages(out, results, console)
        return 0
    return reproduce(args.quick, out, _only(args.only), args.jobs, console)
