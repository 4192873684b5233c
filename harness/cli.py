"""The harness command line: the entry point and its dispatch. The commands live in
:mod:`harness.commands` — ``run``, ``validate``, ``schema`` (``run``); ``replay``, ``layout``,
``compare``, ``recover`` (``logs``); ``regress``, ``sweep``, ``table41``, ``weather-table``,
``bench`` (``batch``); ``check-planner`` (``planners``); ``scenarios``, ``docs``,
``models`` (``listing``) — and in :mod:`harness.campaign.command` (``campaign``,
``import``); the parser in :mod:`harness.commands.parser`.

Every user error (a bad file, an unknown model, an unwritable log) is one line on stderr and
exit code 2; a failed ``--check`` or regression exits 1.
"""

import sys
from collections.abc import Sequence

from rich.console import Console

from harness.campaign.command import cmd_campaign, cmd_import
from harness.commands import EXIT_INTERRUPTED, EXIT_USAGE
from harness.commands.batch import (
    cmd_bench,
    cmd_regress,
    cmd_sweep,
    cmd_table41,
    cmd_weather_table,
)
from harness.commands.listing import cmd_docs, cmd_models, cmd_scenarios
from harness.commands.logs import cmd_compare, cmd_layout, cmd_recover, cmd_replay
from harness.commands.parser import build_parser
from harness.commands.planners import cmd_check_planner
from harness.commands.run import cmd_run, cmd_schema, cmd_validate
from harness.errors import HarnessError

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
    "check-planner": cmd_check_planner,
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
    args = build_parser().parse_args(argv)
    console = _Console() if sys.stdout.isatty() else _Console(width=120)
    try:
        return _COMMANDS[args.command](args, console)
    except HarnessError as exc:
        print(f"harness: {exc}" if "\n" not in str(exc) else str(exc), file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("harness: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return _stdout_closed()


class _Console(Console):
    """Rich's console, but a closed stdout reaches :func:`main` (rich would exit 1 silently)."""

    def on_broken_pipe(self) -> None:
        """Raise, for :func:`main` to say so and exit with the shell's code."""
        raise BrokenPipeError


EXIT_BROKEN_PIPE = 128 + 13  # the shell's code for SIGPIPE


def _stdout_closed() -> int:
    """The reader of stdout went away (``| head -1``, ``| true``): no traceback, one line, and
    no second error when Python flushes stdout at exit."""
    import os

    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    os.close(devnull)
    print("harness: the output was closed before it was all written (broken pipe)", file=sys.stderr)
    return EXIT_BROKEN_PIPE


if __name__ == "__main__":
    sys.exit(main())
