"""``harness run``, ``validate`` and ``schema``: flying one scenario (with its log, its
ground station and its signals), checking files, and the scenario JSON Schema."""

import argparse
import datetime as dt
import json
import sys
from pathlib import Path

from rich.console import Console

from harness.commands import EXIT_FAIL, EXIT_INTERRUPTED, EXIT_OK, EXIT_USAGE
from harness.errors import HarnessError, TrimError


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
    blocking = next((p for p in (folder, *folder.parents) if p.exists() and not p.is_dir()), None)
    if blocking is not None:
        raise HarnessError(
            f"cannot write the log {path}: {blocking} is a file, not a folder; expected a "
            "path whose folders are folders"
        )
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
    from harness.start_up import start_up_done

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
    if args.live is not None and args.no_log:
        raise HarnessError(
            "--live serves the log's channels as they are written: it needs the log (drop --no-log)"
        )
    text = read_scenario_text(args.scenario)
    log_path = None if args.no_log else _log_path(args.out, scenario.name, args.force)
    made = _check_writable(log_path) if log_path is not None else []
    live = _start_live(args.live, scenario.name, console, made)
    start_up_done()  # loaded: the garbage collector resumes (harness._start)
    with stop_on_signals() as stop:
        try:
            result = _run_with_progress(
                scenario, text, log_path, console, stop, args.realtime, live
            )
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
        finally:
            if live is not None:
                live.close()
        print_summary(console, result.summary)
        for aid, timing in result.planner_timing.items():
            if (line := timing.solves_line()) is not None:
                console.print(f"planner of {aid}: {line} (measured, not logged)")
        if result.log_path is not None:
            _thesis_tracking(scenario.name, result.log_path, console)
            console.print(f"log: {result.log_path}")
    if result.log_error is not None:
        print(f"harness: {result.log_error}", file=sys.stderr)
        return EXIT_USAGE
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


def _start_live(endpoint: str | None, name: str, console: Console, made: list[Path]):  # type: ignore[no-untyped-def]
    """The ``--live`` server, started before the run (None without ``--live``)."""
    if endpoint is None:
        return None
    from harness.record.live import LiveServer, parse_endpoint

    try:
        server = LiveServer(*parse_endpoint(endpoint), name=f"harness: {name}")
    except HarnessError:
        _remove_empty(made)
        raise
    console.print(f"live: {server.url} (Foxglove: Open connection → Foxglove WebSocket)")
    return server


def _run_with_progress(scenario, text, log_path, console, stop, realtime=None, live=None):  # type: ignore[no-untyped-def]
    from harness.run.pacing import wall_clock_pacer
    from harness.run.runner import run_scenario

    pace = wall_clock_pacer(realtime) if realtime is not None else None
    if not console.is_terminal:
        return run_scenario(scenario, text, log_path, stop=stop, pace=pace, live=live)
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn  # a bar to draw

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
            live=live,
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
