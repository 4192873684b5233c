"""The ``harness`` command: run, validate, replay, regress, bench and schema.

Every user error (a bad file, an unknown model, an unwritable log) is one line on stderr and
exit code 2; a failed ``--check`` or regression exits 1.
"""

import argparse
import datetime as dt
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from rich.console import Console

from harness.errors import HarnessError

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="harness", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario headless and write its MCAP log")
    run.add_argument("scenario", type=Path)
    run.add_argument(
        "--out",
        type=Path,
        default=None,
        help="folder (or .mcap file name) for the log; default logs/",
    )
    run.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    run.add_argument(
        "--check",
        action="store_true",
        help="apply the scenario's expect: block; exit 1 when it fails",
    )
    run.add_argument("--no-log", action="store_true", help="write no log")
    run.add_argument(
        "--no-avoid",
        action="store_true",
        help="baseline: sense and detect, but fly the original plan",
    )
    run.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override a scenario field (repeatable)",
    )

    val = sub.add_parser("validate", help="check scenario files; exit 2 on any error")
    val.add_argument("files", type=Path, nargs="+")

    rep = sub.add_parser("replay", help="summarise and plot a log without re-simulating")
    rep.add_argument("log", type=Path)
    rep.add_argument("--plots", type=Path, default=None, help="folder for PNG plots")
    rep.add_argument("--json", action="store_true", help="print the summary as JSON")

    reg = sub.add_parser("regress", help="run every scenario with an expect: block, in parallel")
    reg.add_argument("paths", type=Path, nargs="*", default=[Path("scenarios")])
    reg.add_argument("--junit", type=Path, default=None, help="write JUnit XML here")
    reg.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")
    reg.add_argument("--out", type=Path, default=None, help="folder for the runs' logs")

    swp = sub.add_parser("sweep", help="run scenarios over many seeds; distribution of results")
    swp.add_argument("paths", type=Path, nargs="+")
    swp.add_argument("--seeds", type=int, default=20, help="runs per scenario (default 20)")
    swp.add_argument("--first-seed", type=int, default=1)
    swp.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override a scenario field, e.g. link.sensor.pos_sigma_m=10 (repeatable)",
    )
    swp.add_argument(
        "--set-file",
        type=Path,
        default=None,
        metavar="FILE",
        help="a file of PATH=VALUE overrides, one a line (# starts a comment)",
    )
    swp.add_argument("--no-avoid", action="store_true", help="baseline without avoidance")
    swp.add_argument("--plot", type=Path, default=None, help="PNG of the distributions")
    swp.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")

    t41 = sub.add_parser("table41", help="the thesis's Table 4.1 beside the measured values")
    t41.add_argument("--folder", type=Path, default=Path("scenarios/thesis"))
    t41.add_argument("--jobs", type=int, default=None)

    bench = sub.add_parser(
        "bench",
        help="time bare JSBSim stepping against the full harness (or: bench bbo|mdp2d|mdp3d)",
        description="bench SCENARIO.yaml: bare JSBSim against the full harness; "
        "bench bbo: chapter 5's BBO plan against DE and the DP optimum; "
        "bench mdp2d / mdp3d: chapter 6's grid MDPs against quantecon, pymdptoolbox, numpy VI",
    )
    bench.add_argument("scenario", type=Path, help="a scenario file, or bbo, mdp2d, mdp3d")
    bench.add_argument("--seeds", type=int, default=20, help="bench bbo: seeds (default 20)")
    bench.add_argument(
        "--repeats", type=int, default=None, help="bench mdp2d/mdp3d: solves (default 20/10)"
    )

    sch = sub.add_parser("schema", help="print the scenario JSON Schema (for editors)")
    sch.add_argument("--out", type=Path, default=None)
    return p


def _log_path(out: Path | None, name: str) -> Path:
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    if out is not None and out.suffix == ".mcap":
        return out
    folder = out if out is not None else Path("logs")
    path = folder / f"{name}-{stamp}.mcap"
    n = 1
    while path.exists():
        path = folder / f"{name}-{stamp}-{n}.mcap"
        n += 1
    return path


def _check_writable(path: Path) -> list[Path]:
    """Fail early, before simulating, when the log cannot be written; returns the folders it
    made (deepest first), for removal when the run fails before writing anything."""
    folder = path.parent
    made = [p for p in (folder, *folder.parents) if not p.exists()]
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".{path.name}.probe"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise HarnessError(
            f"cannot write the log into {folder}: {exc.strerror or exc}; expected a writable folder"
        ) from None
    return made


def _remove_empty(folders: list[Path]) -> None:
    """Remove the folders made for a log that was never written, deepest first."""
    for folder in folders:
        try:
            folder.rmdir()
        except OSError:  # not empty, or already gone: leave it and its parents
            return


def cmd_run(args: argparse.Namespace, console: Console) -> int:
    """``harness run``."""
    from harness.metrics.expect import check_expectations
    from harness.metrics.summary import StopReason
    from harness.run.report import checks_table, print_summary
    from harness.scenario import load_scenario
    from harness.scenario.model import without_avoidance

    scenario = load_scenario(args.scenario, args.overrides)
    if args.seed is not None:
        if args.seed < 0:
            raise HarnessError(f"--seed: got {args.seed}, expected a non-negative integer")
        scenario = scenario.model_copy(update={"seed": args.seed})
    if args.no_avoid:
        scenario = without_avoidance(scenario)
    text = args.scenario.read_text(encoding="utf-8")
    log_path = None if args.no_log else _log_path(args.out, scenario.name)
    made = _check_writable(log_path) if log_path is not None else []
    try:
        result = _run_with_progress(scenario, text, log_path, console)
    except BaseException:
        _remove_empty(made)  # it failed before the loop: no log, no folder left behind
        raise
    print_summary(console, result.summary)
    if result.log_path is not None:
        console.print(f"log: {result.log_path}")
    status = EXIT_OK
    if result.summary.stop_reason == StopReason.INTERRUPTED:
        status = EXIT_INTERRUPTED
    elif result.summary.stop_reason == StopReason.ERROR:
        print(
            f"harness: the run stopped on an internal error: {result.summary.stop_detail}",
            file=sys.stderr,
        )
        status = EXIT_FAIL
    if args.check:
        if scenario.expect is None:
            raise HarnessError(
                f"{args.scenario}: --check given but the scenario has no expect: block"
            )
        checks = check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
        console.print(checks_table(checks))
        if not all(c.passed for c in checks) and status == EXIT_OK:
            status = EXIT_FAIL
    return status


def _run_with_progress(scenario, text, log_path, console):  # type: ignore[no-untyped-def]
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from harness.run.runner import run_scenario

    if not console.is_terminal:
        return run_scenario(scenario, text, log_path)
    with Progress(
        TextColumn(f"[bold]{scenario.name}"),
        BarColumn(),
        TextColumn("{task.completed:.0f}/{task.total:.0f} s simulated"),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as bar:
        task = bar.add_task("run", total=scenario.duration_s)
        return run_scenario(scenario, text, log_path, lambda t: bar.update(task, completed=t))


def cmd_validate(args: argparse.Namespace, console: Console) -> int:
    """``harness validate``."""
    from harness.scenario import load_scenario
    from harness.world.models import resolve_model

    failed = 0
    for f in args.files:
        try:
            s = load_scenario(f)
            for a in s.aircraft:
                resolve_model(a.model)
        except HarnessError as exc:
            failed += 1
            print(str(exc) if str(exc).startswith(str(f)) else f"{f}: {exc}", file=sys.stderr)
        else:
            console.print(f"{f}: ok")
    return EXIT_USAGE if failed else EXIT_OK


def cmd_schema(args: argparse.Namespace, console: Console) -> int:
    """``harness schema``."""
    from harness.scenario.model import Scenario

    text = json.dumps(Scenario.model_json_schema(), indent=2) + "\n"
    if args.out is None:
        sys.stdout.write(text)
    else:
        args.out.write_text(text, encoding="utf-8")
    return EXIT_OK


def cmd_replay(args: argparse.Namespace, console: Console) -> int:
    """``harness replay``."""
    from harness.replay.command import replay

    return replay(args.log, args.plots, args.json, console)


def cmd_regress(args: argparse.Namespace, console: Console) -> int:
    """``harness regress``."""
    from harness.run.regress import regress

    return regress(args.paths, args.junit, args.jobs, args.out, console)


def cmd_sweep(args: argparse.Namespace, console: Console) -> int:
    """``harness sweep``."""
    from harness.run.sweep import sweep

    if args.seeds < 1:
        raise HarnessError(f"--seeds: got {args.seeds}, expected at least 1")
    for p in args.paths:
        if not p.is_file():
            raise HarnessError(f"{p}: no such scenario file")
    overrides = list(args.overrides)
    if args.set_file is not None:
        try:
            lines = args.set_file.read_text(encoding="utf-8").splitlines()
        except OSError as exc:
            raise HarnessError(f"{args.set_file}: cannot be read: {exc.strerror or exc}") from None
        overrides = [ln.split("#", 1)[0].strip() for ln in lines if ln.split("#", 1)[0].strip()]
        overrides += list(args.overrides)
    return sweep(
        args.paths,
        args.seeds,
        args.first_seed,
        overrides,
        not args.no_avoid,
        args.plot,
        args.jobs,
        console,
    )


def cmd_table41(args: argparse.Namespace, console: Console) -> int:
    """``harness table41``."""
    from harness.run.table41 import table41

    return table41(args.folder, args.jobs, console)


def cmd_bench(args: argparse.Namespace, console: Console) -> int:
    """``harness bench``."""
    if str(args.scenario) == "bbo" and not args.scenario.exists():
        from harness.run.bench_bbo import bench_bbo

        return bench_bbo(console, seeds=args.seeds)
    if str(args.scenario) in ("mdp2d", "mdp3d") and not args.scenario.exists():
        from harness.run.bench_mdp import bench_mdp2d, bench_mdp3d

        if str(args.scenario) == "mdp2d":
            return bench_mdp2d(console, repeats=args.repeats or 20)
        return bench_mdp3d(console, repeats=args.repeats or 10)
    from harness.run.bench import bench

    return bench(args.scenario, console)


_COMMANDS = {
    "run": cmd_run,
    "validate": cmd_validate,
    "schema": cmd_schema,
    "replay": cmd_replay,
    "regress": cmd_regress,
    "bench": cmd_bench,
    "sweep": cmd_sweep,
    "table41": cmd_table41,
}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``harness`` console command."""
    args = _parser().parse_args(argv)
    console = Console() if sys.stdout.isatty() else Console(width=120)
    try:
        return _COMMANDS[args.command](args, console)
    except HarnessError as exc:
        print(f"harness: {exc}" if "\n" not in str(exc) else str(exc), file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("harness: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
