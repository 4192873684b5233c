"""``harness replay``, ``layout``, ``compare`` and ``recover``: what is done with logs."""

import argparse
from pathlib import Path

from rich.console import Console

from harness.commands import EXIT_OK
from harness.errors import HarnessError


def cmd_replay(args: argparse.Namespace, console: Console) -> int:
    """``harness replay``."""
    from harness.replay.command import replay

    return replay(args.log, args.plots, args.json, console)


def cmd_layout(args: argparse.Namespace, console: Console) -> int:
    """``harness layout``."""
    from harness.replay.layout import write_layout

    if args.live:
        return _live_layout(args, console)
    out = args.out if args.out is not None else args.log.with_suffix(".layout.json")
    try:
        write_layout(args.log, out)
    except OSError as exc:
        raise HarnessError(f"{out}: cannot be written: {exc.strerror or exc}") from None
    console.print(f"layout: {out} (Foxglove: Layouts → Import, then open {args.log})")
    return EXIT_OK


def _live_layout(args: argparse.Namespace, console: Console) -> int:
    """``harness layout --live SCENARIO``: the layout of a live connection to its run."""
    from harness.catalog import find_scenario
    from harness.replay.layout import write_scenario_layout
    from harness.scenario import load_scenario

    scenario = load_scenario(find_scenario(str(args.log)))
    default = Path("logs") / f"{scenario.name.replace('/', '_')}.live.layout.json"
    out = args.out if args.out is not None else default
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        write_scenario_layout(scenario, out)
    except OSError as exc:
        raise HarnessError(f"{out}: cannot be written: {exc.strerror or exc}") from None
    console.print(
        f"layout: {out} (Foxglove: Layouts → Import, then connect to "
        f"`harness run {args.log} --live`)"
    )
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
    from harness.replay.cut_short import cut_short_summary

    done = recover(
        src,
        out,
        delete_input=args.delete_input,
        summary=lambda salvage: cut_short_summary(salvage, str(src)),
    )
    salvage = done.salvage
    console.print(
        f"recovered {len(salvage.messages)} messages on {len(salvage.channels)} channels "
        f"into {out}" + (f" (lost: {salvage.lost})" if salvage.lost else " (nothing lost)")
    )
    if done.summary_added:
        console.print("added a /summary: the run was cut short (harness replay reads it)")
    console.print(
        f"deleted {src}" if done.input_deleted else f"kept {src} (--delete-input removes it)"
    )
    return EXIT_OK
