"""The harness command line: the entry point and its dispatch. The commands live in
:mod:`harness.commands` — ``run``, ``validate``, ``schema`` (``run``); ``replay``, ``layout``,
``compare``, ``recover`` (``logs``); ``regress``, ``sweep``, ``table41``, ``weather-table``,
``bench`` (``batch``); ``check-planner`` (``planners``); ``scenarios``, ``docs``,
``models`` (``listing``) — in :mod:`harness.campaign.command` (``campaign``, ``import``)
and :mod:`harness.reproduce.command` (``reproduce``); the parser in
:mod:`harness.commands.parser`.

Every user error (a bad file, an unknown model, an unwritable log) is one line on stderr and
exit code 2; a failed ``--check`` or regression exits 1. Stop signals are handled from the
first moment: SIGINT, SIGTERM or SIGHUP end the process with one line and the shell's code for
the signal (130, 143, 129) — while the harness imports, parses its arguments, or runs a
command with nothing to finish — and a command that has something to finish installs its own
handlers (a run finishes its log, a campaign its rows: :mod:`harness.run.signals`). This
module imports nothing heavy before its handlers are in: the commands are imported when one
is called.
"""

import contextlib
import importlib
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from types import FrameType
from typing import Any

from harness.start_up import start_up_done

EXIT_USAGE, EXIT_BROKEN_PIPE = 2, 128 + 13  # 141: the shell's code for SIGPIPE
_STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

# Command → "module:function", imported only when called.
_COMMANDS = {
    "run": "harness.commands.run:cmd_run",
    "validate": "harness.commands.run:cmd_validate",
    "schema": "harness.commands.run:cmd_schema",
    "replay": "harness.commands.logs:cmd_replay",
    "recover": "harness.commands.logs:cmd_recover",
    "compare": "harness.commands.logs:cmd_compare",
    "layout": "harness.commands.logs:cmd_layout",
    "regress": "harness.commands.batch:cmd_regress",
    "bench": "harness.commands.batch:cmd_bench",
    "check-planner": "harness.commands.planners:cmd_check_planner",
    "sweep": "harness.commands.batch:cmd_sweep",
    "table41": "harness.commands.batch:cmd_table41",
    "weather-table": "harness.commands.batch:cmd_weather_table",
    "reproduce": "harness.reproduce.command:cmd_reproduce",
    "scenarios": "harness.commands.listing:cmd_scenarios",
    "models": "harness.commands.listing:cmd_models",
    "docs": "harness.commands.listing:cmd_docs",
    "campaign": "harness.campaign.command:cmd_campaign",
    "import": "harness.campaign.command:cmd_import",
}


def _exit_now(signum: int, frame: FrameType | None) -> None:
    """A stop signal where no command has handlers of its own (start-up, or a command with
    nothing to finish): one line, and the shell's code for the signal, at once."""
    name = signal.Signals(signum).name
    line = "harness: interrupted\n" if signum == signal.SIGINT else f"harness: stopped by {name}\n"
    # Only what wrote a temporary file imported this module; importing it here could meet a
    # module half-imported by the interrupted frame (pathlib, say) and fail.
    remove = getattr(sys.modules.get("harness.run.signals"), "remove_temporaries", None)
    if remove is not None:
        remove()
    os.write(2, line.encode())
    os._exit(128 + signum)


@contextmanager
def _early_signals(restore: bool) -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP end the process with one line and their code while the block
    runs, unless a command installs handlers of its own (a run finishes its log, a campaign
    its rows: :mod:`harness.run.signals`), which it restores when done. With ``restore``
    False they stay in after the block (the process is ending: a signal during its exit
    still gets its code). Outside the main thread, where handlers cannot be installed,
    nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _exit_now) for s in _STOP_SIGNALS}
    try:
        yield
    finally:
        if restore:
            for s, handler in previous.items():
                signal.signal(s, handler)


# Commands that end the start-up's pause of the garbage collector themselves, once loaded.
_RESUME_THEMSELVES = frozenset({"run"})


def _command(name: str) -> Callable[[Any, Any], int]:
    module, _, function = _COMMANDS[name].partition(":")
    return getattr(importlib.import_module(module), function)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``harness`` console command (``argv`` None: the process's own
    arguments, and the process ends after it; otherwise a caller's, and its signal handlers
    are put back on return)."""
    with _early_signals(restore=argv is not None):
        code = _main(argv)
    if argv is None and code in _STOPPED_CODES:
        # Stopped by a signal: end now. Python's own exit puts the default handlers back
        # first, so a repeat of the signal during it would kill the process by the signal.
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):
                stream.flush()
        os._exit(code)
    return code


_STOPPED_CODES = frozenset(128 + s for s in _STOP_SIGNALS)


def _main(argv: Sequence[str] | None) -> int:
    from harness.commands.parser import build_parser
    from harness.errors import HarnessError

    args = build_parser().parse_args(argv)
    console = _console()
    try:
        command = _command(args.command)
        if args.command not in _RESUME_THEMSELVES:
            start_up_done()
        return command(args, console)
    except HarnessError as exc:
        print(f"harness: {exc}" if "\n" not in str(exc) else str(exc), file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:  # raised by a command's own handling of a stop
        print("harness: interrupted", file=sys.stderr)
        return 128 + signal.SIGINT
    except BrokenPipeError:
        return _stdout_closed()


def _console() -> Any:
    from rich.console import Console

    class _Console(Console):
        """Rich's console, but a closed stdout reaches :func:`main` (rich would exit 1
        silently)."""

        def on_broken_pipe(self) -> None:
            """Raise, for :func:`main` to say so and exit with the shell's code."""
            raise BrokenPipeError

    return _Console() if sys.stdout.isatty() else _Console(width=120)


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
