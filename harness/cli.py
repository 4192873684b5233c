"""The harness command line: run, replay, recover, regress, sweep, table41, bench, validate,
scenarios, models and schema.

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

from harness.campaign.command import add_parsers as add_campaign_parsers
from harness.campaign.command import cmd_campaign, cmd_import
from harness.errors import HarnessError, TrimError

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="harness",
        description="JSBSim flight simulation harness for UAV sense and avoid: fly scenario"
        " files headless, replay their MCAP logs, run regressions and sweeps.",
        epilog="A shipped scenario can be named instead of given as a path (harness"
        " scenarios lists them). Errors in the input exit 2, failed checks exit 1.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run a scenario headless and write its MCAP log")
    run.add_argument("scenario", type=Path)
    run.add_argument(
        "--out",
        default=None,
        help="folder (or .mcap file name) for the log; default logs/",
    )
    run.add_argument("--force", action="store_true", help="overwrite an existing --out FILE.mcap")
    run.add_argument(
        "--gcs",
        default=None,
        metavar="HOST:PORT",
        help="where the ground-station telemetry goes (default: the scenario's, usually"
        " 127.0.0.1:14550); 'off' sends none",
    )
    run.add_argument(
        "--system-id", type=int, default=None, help="the ownship's MAVLink system id (1-254)"
    )
    run.add_argument(
        "--realtime",
        nargs="?",
        const=1.0,
        default=None,
        type=float,
        metavar="FACTOR",
        help="pace the run against the wall clock (FACTOR times real time, default 1), so a"
        " ground station or Foxglove watches it live",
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

    lay = sub.add_parser(
        "layout", help="write a Foxglove layout for a log (map, 3-D scene, range, P(conflict))"
    )
    lay.add_argument("log", type=Path)
    lay.add_argument("--out", type=Path, default=None, help="default: LOG.layout.json")

    cmp = sub.add_parser(
        "compare", help="two logs' closest approaches side by side (e.g. with and without S&A)"
    )
    cmp.add_argument("first", type=Path)
    cmp.add_argument("second", type=Path)

    rec = sub.add_parser(
        "recover", help="write a finished log from an unfinished (.part) or damaged one"
    )
    rec.add_argument("log", type=Path)
    rec.add_argument(
        "--out", type=Path, default=None, help="the finished log (default: LOG without .part)"
    )
    rec.add_argument("--force", action="store_true", help="overwrite an existing --out")

    reg = sub.add_parser("regress", help="run every scenario with an expect: block, in parallel")
    reg.add_argument(
        "paths", type=Path, nargs="*", help="files or folders (default: the shipped scenarios)"
    )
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
    t41.add_argument(
        "--folder", type=Path, default=None, help="with ch4_s1..s4.yaml (default: shipped)"
    )
    t41.add_argument("--jobs", type=int, default=None)

    wt = sub.add_parser(
        "weather-table",
        help="chapters 4 and 5 in wind, turbulence and plant mismatch (docs/weather.md)",
    )
    wt.add_argument("--folder", type=Path, default=None, help="the thesis scenarios' folder")
    wt.add_argument("--seeds", type=int, default=10, help="seeds of each turbulence case")
    wt.add_argument("--out", type=Path, default=None, help="markdown file to write it into")
    wt.add_argument("--jobs", type=int, default=None, help="parallel runs (default: cores)")
    wt.add_argument(
        "--scenarios",
        default=None,
        help="comma-separated subset of ch4_s1..s4, ch5_pitch_tracking, ch5_altitude_tracking",
    )
    wt.add_argument(
        "--conditions",
        default=None,
        help="comma-separated subset of calm, crosswind, light, moderate, mismatch+10, mismatch-10",
    )

    bench = sub.add_parser(
        "bench",
        help="the speed targets in one table (or: bench SCENARIO|bbo|mdp2d|mdp3d|campaign)",
        description="bench: every speed target in one table (--json for JSON); "
        "bench SCENARIO.yaml: bare JSBSim against the full harness; "
        "bench bbo: chapter 5's BBO plan against DE and the DP optimum; "
        "bench mdp2d / mdp3d: chapter 6's grid MDPs against quantecon, pymdptoolbox, numpy VI; "
        "bench campaign: Dask's overhead per task and the dataset's cost per row",
    )
    bench.add_argument(
        "scenario",
        type=Path,
        nargs="?",
        default=None,
        help="a scenario file, or bbo, mdp2d, mdp3d, campaign (none: the table of targets)",
    )
    bench.add_argument("--json", action="store_true", help="bench (no scenario): as JSON")
    bench.add_argument(
        "--ch4", default=None, help="bench: the table's chapter 4 scenario (thesis/ch4_s1)"
    )
    bench.add_argument(
        "--head-on", default=None, help="bench: the table's head-on pair (encounters/head_on)"
    )
    bench.add_argument("--cpa-n", type=int, default=None, help="bench: all-pairs size (1000)")
    bench.add_argument(
        "--cpa-large-n", type=int, default=None, help="bench: the large all-pairs size (10000)"
    )
    bench.add_argument("--seeds", type=int, default=20, help="bench bbo: seeds (default 20)")
    bench.add_argument(
        "--repeats", type=int, default=None, help="bench mdp2d/mdp3d: solves (default 20/10)"
    )
    bench.add_argument(
        "--record-problem",
        type=Path,
        nargs="?",
        const=True,
        default=None,
        metavar="JSON",
        help="bench mdp3d: instead of timing, fly the shipped §6.2 scenario to its first replan "
        "and write that MDP's record (default: the package's, which thesis_3d_problem() reads)",
    )

    sub.add_parser("scenarios", help="list the shipped scenarios (run them by name)")
    sub.add_parser("docs", help="where the documentation is, and what each page covers")
    sub.add_parser("models", help="list the aircraft models and the airspeeds flown with them")

    sch = sub.add_parser("schema", help="print the scenario JSON Schema (for editors)")
    sch.add_argument("--out", type=Path, default=None)
    add_campaign_parsers(sub)
    return p


def _log_path(raw: str | None, name: str, force: bool = False) -> Path:
    """Where the run's log goes: ``--out FILE.mcap``, or a new time-stamped file in ``--out
    DIR`` (default ``logs/``).

    Raises
    ------
    HarnessError
        For an empty ``--out``, a ``.mcap`` path that is a folder, or an existing log without
        ``--force`` — before anything is simulated.
    """
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    if raw is not None and not raw.strip():
        raise HarnessError("--out: got an empty path, expected a folder or a FILE.mcap")
    out = Path(raw) if raw is not None else None
    if out is not None and out.suffix == ".mcap":
        if out.is_dir():
            raise HarnessError(f"--out {out}: is a folder, expected a FILE.mcap to write")
        if out.exists() and not force:
            raise HarnessError(f"--out {out}: a log is already there; give --force to overwrite it")
        return out
    if out is not None and out.exists() and not out.is_dir():
        raise HarnessError(
            f"--out {out}: is a file that is not a .mcap log, expected a folder or a FILE.mcap"
        )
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
    from harness.catalog import find_scenario
    from harness.metrics.expect import check_expectations
    from harness.metrics.summary import StopReason
    from harness.run.report import checks_table, print_summary
    from harness.run.signals import stop_on_signals
    from harness.scenario import load_scenario
    from harness.scenario.loader import locate, read_scenario_text
    from harness.scenario.model import without_avoidance

    args.scenario = find_scenario(args.scenario)
    scenario = load_scenario(args.scenario, args.overrides)
    if args.seed is not None:
        if not 0 <= args.seed < 2**63:
            raise HarnessError(f"--seed: got {args.seed}, expected an integer from 0 to 2**63 - 1")
        scenario = scenario.model_copy(update={"seed": args.seed})
    if args.no_avoid:
        scenario = without_avoidance(scenario)
    scenario = _with_ground_station(scenario, args.gcs, args.system_id)
    if args.realtime is not None and not 0.01 <= args.realtime <= 1000:
        raise HarnessError(f"--realtime: got {args.realtime}, expected a factor from 0.01 to 1000")
    text = read_scenario_text(args.scenario)
    log_path = None if args.no_log else _log_path(args.out, scenario.name, args.force)
    made = _check_writable(log_path) if log_path is not None else []
    with stop_on_signals() as stop:
        try:
            result = _run_with_progress(scenario, text, log_path, console, stop, args.realtime)
        except TrimError as exc:
            _remove_empty(made)  # it failed before the loop: no log, no folder left behind
            ids = [a.id for a in scenario.aircraft]
            if exc.aircraft_id not in ids:
                raise
            where = locate(
                text, str(args.scenario), ("aircraft", ids.index(exc.aircraft_id), "initial")
            )
            raise HarnessError(
                f"{where}: aircraft[{ids.index(exc.aircraft_id)}].initial: {exc}"
            ) from None
        except BaseException:
            _remove_empty(made)
            raise
        print_summary(console, result.summary)
        for aid, timing in result.planner_timing.items():
            if (line := timing.solves_line()) is not None:
                console.print(f"planner of {aid}: {line} (measured, not logged)")
        if result.log_path is not None:
            _thesis_tracking(scenario.name, result.log_path, console)
            console.print(f"log: {result.log_path}")
    status = EXIT_OK
    if stop.requested:
        status = stop.exit_code  # 130, 143 or 129, even if the run had just ended
    elif result.summary.stop_reason == StopReason.INTERRUPTED:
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


def _with_ground_station(scenario, gcs: str | None, system_id: int | None):  # type: ignore[no-untyped-def]
    """The scenario with ``--gcs`` and ``--system-id`` applied to its link."""
    from harness.scenario.sense import Endpoint

    if gcs is None and system_id is None:
        return scenario
    if scenario.link is None:
        raise HarnessError("--gcs/--system-id: the scenario has no link: section to apply them to")
    update: dict[str, object] = {}
    if gcs is not None:
        if gcs.lower() in ("off", "none"):
            update["ground_station"] = None
        else:
            host, sep, port = gcs.rpartition(":")
            if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
                raise HarnessError(
                    f"--gcs: got {gcs!r}, expected HOST:PORT such as 127.0.0.1:14551"
                )
            try:
                update["ground_station"] = Endpoint(host=host, port=int(port))
            except ValueError as exc:
                reason = str(exc).splitlines()[-2].strip() if "\n" in str(exc) else str(exc)
                raise HarnessError(f"--gcs: {reason}") from None
    if system_id is not None:
        if not 1 <= system_id <= 254:
            raise HarnessError(f"--system-id: got {system_id}, expected 1 to 254")
        update["system_id"] = system_id
    return scenario.model_copy(update={"link": scenario.link.model_copy(update=update)})


def _run_with_progress(scenario, text, log_path, console, stop, realtime=None):  # type: ignore[no-untyped-def]
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from harness.run.runner import run_scenario, wall_clock_pacer

    pace = wall_clock_pacer(realtime) if realtime is not None else None
    if not console.is_terminal:
        return run_scenario(scenario, text, log_path, stop=stop, pace=pace)
    with Progress(
        TextColumn(f"[bold]{scenario.name}"),
        BarColumn(),
        TextColumn("{task.completed:.0f}/{task.total:.0f} s simulated"),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as bar:
        task = bar.add_task("run", total=scenario.duration_s)
        return run_scenario(
            scenario,
            text,
            log_path,
            lambda t: bar.update(task, completed=t),
            stop=stop,
            pace=pace,
        )


def cmd_validate(args: argparse.Namespace, console: Console) -> int:
    """``harness validate``."""
    from harness.campaign.spec import load_campaign
    from harness.catalog import CAMPAIGNS_FOLDER, find_scenario
    from harness.scenario import load_scenario
    from harness.world.models import resolve_model

    failed = 0
    for f in args.files:
        try:
            path = find_scenario(f)
            if CAMPAIGNS_FOLDER in Path(path).parts[:-1]:
                load_campaign(path)  # a campaign file: its own model
                console.print(f"{f}: ok")
                continue
            s = load_scenario(path)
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


def cmd_layout(args: argparse.Namespace, console: Console) -> int:
    """``harness layout``."""
    from harness.replay.layout import write_layout

    out = args.out if args.out is not None else args.log.with_suffix(".layout.json")
    try:
        write_layout(args.log, out)
    except OSError as exc:
        raise HarnessError(f"{out}: cannot be written: {exc.strerror or exc}") from None
    console.print(f"layout: {out} (Foxglove: Layouts → Import, then open {args.log})")
    return EXIT_OK


def cmd_compare(args: argparse.Namespace, console: Console) -> int:
    """``harness compare``."""
    from harness.replay.compare import compare

    return compare(args.first, args.second, console)


def cmd_recover(args: argparse.Namespace, console: Console) -> int:
    """``harness recover``."""
    from harness.replay.salvage import recover

    src: Path = args.log
    out: Path = args.out
    if out is None:
        stem = src.name[: -len(".part")] if src.name.endswith(".part") else src.stem
        out = src.with_name(stem if stem.endswith(".mcap") else f"{stem}-recovered.mcap")
    if out.resolve() == src.resolve():
        raise HarnessError(f"--out {out}: is the log being recovered, expected another file")
    if out.exists() and not args.force:
        raise HarnessError(f"{out}: exists; give --force to overwrite it or --out another file")
    salvage = recover(src, out)
    console.print(
        f"recovered {len(salvage.messages)} messages on {len(salvage.channels)} channels "
        f"into {out}" + (f" (lost: {salvage.lost})" if salvage.lost else " (nothing lost)")
    )
    return EXIT_OK


def cmd_regress(args: argparse.Namespace, console: Console) -> int:
    """``harness regress``."""
    from harness.catalog import find_scenario, shipped_scenarios_dir
    from harness.run.regress import regress

    paths = [p if p.is_dir() else find_scenario(p) for p in args.paths]
    if not paths:
        root = shipped_scenarios_dir()
        if root is None:
            raise HarnessError("no shipped scenarios found; give the files or folders to run")
        paths = [root]
    return regress(paths, args.junit, args.jobs, args.out, console)


def cmd_sweep(args: argparse.Namespace, console: Console) -> int:
    """``harness sweep``."""
    from harness.catalog import find_scenario
    from harness.run.sweep import sweep

    if args.seeds < 1:
        raise HarnessError(f"--seeds: got {args.seeds}, expected at least 1")
    args.paths = [find_scenario(p) for p in args.paths]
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
    from harness.catalog import shipped_scenarios_dir
    from harness.run.table41 import table41

    folder = args.folder
    if folder is None:
        root = shipped_scenarios_dir()
        if root is None:
            raise HarnessError("no shipped scenarios found; give --folder with ch4_s1..s4.yaml")
        folder = root / "thesis"
    return table41(folder, args.jobs, console)


def cmd_weather_table(args: argparse.Namespace, console: Console) -> int:
    """``harness weather-table``."""
    from harness.catalog import shipped_scenarios_dir
    from harness.run.weather_table import CONDITION_KEYS, SCENARIOS, weather_table

    folder = args.folder
    if folder is None:
        root = shipped_scenarios_dir()
        if root is None:
            raise HarnessError("no shipped scenarios found; give --folder")
        folder = root / "thesis"
    if args.seeds < 1:
        raise HarnessError(f"--seeds {args.seeds}: expected at least 1")
    names = SCENARIOS
    if args.scenarios is not None:
        names = tuple(n.strip() for n in args.scenarios.split(",") if n.strip())
        unknown = [n for n in names if n not in SCENARIOS]
        if unknown or not names:
            raise HarnessError(
                f"--scenarios {args.scenarios!r}: expected some of {', '.join(SCENARIOS)}"
            )
    conditions = CONDITION_KEYS
    if args.conditions is not None:
        conditions = tuple(n.strip() for n in args.conditions.split(",") if n.strip())
        unknown = [n for n in conditions if n not in CONDITION_KEYS]
        if unknown or not conditions:
            raise HarnessError(
                f"--conditions {args.conditions!r}: expected some of {', '.join(CONDITION_KEYS)}"
            )
    return weather_table(folder, args.seeds, args.jobs, args.out, console, names, conditions)


def _thesis_tracking(name: str, log_path: Path, console: Console) -> None:
    """For a scenario that reproduces a reported e_tra, the tracking table beside it."""
    from harness.replay.control_metrics import (
        THESIS_E_TRA_DEG,
        control_metrics,
        print_control_metrics,
        read_control_channels,
    )

    if name in THESIS_E_TRA_DEG:
        channels = read_control_channels(log_path)
        metrics = [control_metrics(c) for c in channels.values()]
        print_control_metrics(console, metrics, THESIS_E_TRA_DEG[name])


def cmd_bench(args: argparse.Namespace, console: Console) -> int:
    """``harness bench``."""
    table_options = {
        "--json": args.json or None,
        "--ch4": args.ch4,
        "--head-on": args.head_on,
        "--cpa-n": args.cpa_n,
        "--cpa-large-n": args.cpa_large_n,
    }
    if args.record_problem is not None and str(args.scenario) != "mdp3d":
        raise HarnessError(
            f"--record-problem: an option of harness bench mdp3d, not of harness bench "
            f"{args.scenario or '(the table)'}"
        )
    if args.scenario is None:
        from harness.catalog import find_scenario
        from harness.run.bench import bench_targets
        from harness.run.bench_table import CH4_SCENARIO, CPA_LARGE_N, CPA_N, HEAD_ON_SCENARIO

        cpa_n = CPA_N if args.cpa_n is None else args.cpa_n
        cpa_large_n = CPA_LARGE_N if args.cpa_large_n is None else args.cpa_large_n
        for name, n in (("--cpa-n", cpa_n), ("--cpa-large-n", cpa_large_n)):
            if n < 2:
                raise HarnessError(f"{name}: expected at least 2 aircraft, got {n}")
        return bench_targets(
            console,
            find_scenario(args.ch4 or CH4_SCENARIO),
            find_scenario(args.head_on or HEAD_ON_SCENARIO),
            cpa_n,
            cpa_large_n,
            args.json,
        )
    given = [name for name, value in table_options.items() if value is not None]
    if given:
        raise HarnessError(
            f"{', '.join(given)}: options of the table (harness bench with no scenario), "
            f"not of harness bench {args.scenario}"
        )
    if str(args.scenario) == "bbo" and not args.scenario.exists():
        from harness.run.bench_bbo import bench_bbo

        return bench_bbo(console, seeds=args.seeds)
    if str(args.scenario) in ("mdp2d", "mdp3d") and not args.scenario.exists():
        from harness.run.bench_mdp import bench_mdp2d, bench_mdp3d

        if str(args.scenario) == "mdp2d":
            return bench_mdp2d(console, repeats=args.repeats or 20)
        if args.record_problem is not None:
            from harness.plan.mdp.problems import FIRST_REPLAN_3D
            from harness.run.first_replan import write_first_replan

            out = FIRST_REPLAN_3D if args.record_problem is True else args.record_problem
            data = write_first_replan(out)
            rec = data["record"]
            console.print(
                f"{data['scenario']} (seed {data['seed']}): first replan at t = {rec['t_s']:g} s, "
                f"{len(rec['problem']['intruders_m'])} predicted positions → {out}"
            )
            return 0
        return bench_mdp3d(console, repeats=args.repeats or 10)
    if str(args.scenario) == "campaign" and not args.scenario.exists():
        from harness.campaign.bench import bench_campaign

        return bench_campaign(console)
    from harness.catalog import find_scenario
    from harness.run.bench import bench

    return bench(find_scenario(args.scenario), console)


def cmd_scenarios(args: argparse.Namespace, console: Console) -> int:
    """``harness scenarios``."""
    from rich.table import Table

    from harness.catalog import shipped_scenarios, shipped_scenarios_dir

    table = Table(title=f"shipped scenarios ({shipped_scenarios_dir()})", title_justify="left")
    for column in ("name", "folder", "what it flies"):
        table.add_column(column, overflow="fold")
    for s in shipped_scenarios():
        table.add_row(s.name, s.folder, s.description)
    console.print(table)
    console.print("run one by name: harness run NAME (or FOLDER/NAME, or a path)")
    return EXIT_OK


def cmd_docs(args: argparse.Namespace, console: Console) -> int:
    """``harness docs``."""
    from harness.catalog import docs_dir

    folder = docs_dir()
    if folder is None:
        raise HarnessError("no documentation found beside this installation")
    console.print(f"documentation: {folder}")
    for page in sorted(folder.glob("*.md")):
        lines = page.read_text(encoding="utf-8").splitlines()
        title = next((x.lstrip("# ").strip() for x in lines if x.startswith("#")), page.stem)
        console.print(f"  {page.name:28} {title}")
    return EXIT_OK


def cmd_models(args: argparse.Namespace, console: Console) -> int:
    """``harness models``."""
    from harness.run.models import print_models

    return print_models(console)


_COMMANDS = {
    "run": cmd_run,
    "validate": cmd_validate,
    "schema": cmd_schema,
    "replay": cmd_replay,
    "recover": cmd_recover,
    "compare": cmd_compare,
    "layout": cmd_layout,
    "regress": cmd_regress,
    "bench": cmd_bench,
    "sweep": cmd_sweep,
    "table41": cmd_table41,
    "weather-table": cmd_weather_table,
    "scenarios": cmd_scenarios,
    "models": cmd_models,
    "docs": cmd_docs,
    "campaign": cmd_campaign,
    "import": cmd_import,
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
