"""The harness command line: the entry point and its dispatch. The commands live in
:mod:`harness.commands` — ``run``, ``validate``, ``schema`` (``run``); ``replay``, ``layout``,
``compare``, ``recover`` (``logs``); ``regress``, ``sweep``, ``table41``, ``weather-table``,
``bench`` (``batch``); ``check-planner`` (``planners``); ``scenarios``, ``docs``,
``models`` (``listing``) — and in :mod:`harness.campaign.command` (``campaign``,
``import``); the parser in :mod:`harness.commands.parser`.

Every user error (a bad file, an unknown model, an unwritable log) is one line on stderr and
exit code 2; a failed ``--check`` or regression exits 1. Stop signals are handled from the
first moment: SIGINT, SIGTERM or SIGHUP before a run starts (while the harness imports, or
loads the scenario) end the process with one line and the shell's code for the signal (130,
143, 129); during a run the run's own handlers take over (:mod:`harness.run.signals`). This
module imports nothing heavy before its handlers are in: the commands are imported when one
is called.
"""

import importlib
import signal
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from types import FrameType
from typing import Any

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
    "scenarios": "harness.commands.listing:cmd_scenarios",
    "models": "harness.commands.listing:cmd_models",
    "docs": "harness.commands.listing:cmd_docs",
    "campaign": "harness.campaign.command:cmd_campaign",
    "import": "harness.campaign.command:cmd_import",
}


class _Stopped(KeyboardInterrupt):
    """A stop signal outside a run (raised by the early handler): a KeyboardInterrupt, so
    that every command's Ctrl-C clean-up runs for SIGTERM and SIGHUP too."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


def _raise_stopped(signum: int, frame: FrameType | None) -> None:
    # The first signal wins: repeats are ignored from here on, so that a second one cannot
    # land while the first is being handled.
    _stopping.append(signum)
    for s in _STOP_SIGNALS:
        signal.signal(s, signal.SIG_IGN)
    raise _Stopped(signum)


@contextmanager
def _early_signals() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP raise :class:`_Stopped` while the block runs (outside the
    main thread, where handlers cannot be installed, nothing changes)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _raise_stopped) for s in _STOP_SIGNALS}
    _stopping.clear()
    try:
        yield
    finally:
        if not _stopping:  # once stopped, repeats stay ignored until the process ends
            for s, handler in previous.items():
                signal.signal(s, handler)


_stopping: list[int] = []  # the stop signal being handled, if any


def _command(name: str) -> Callable[[Any, Any], int]:
    module, _, function = _COMMANDS[name].partition(":")
    return getattr(importlib.import_module(module), function)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``harness`` console command."""
    try:
        with _early_signals():
            return _main(argv)
    except _Stopped as stopped:
        return _stopped(stopped.signum)


def _main(argv: Sequence[str] | None) -> int:
    from harness.commands.parser import build_parser
    from harness.errors import HarnessError

    args = build_parser().parse_args(argv)
    console = _console()
    try:
        return _command(args.command)(args, console)
    except HarnessError as exc:
        print(f"harness: {exc}" if "\n" not in str(exc) else str(exc), file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt as exc:  # a stop signal a command's own handlers let through
        return _stopped(getattr(exc, "signum", signal.SIGINT))
    except BrokenPipeError:
        return _stdout_closed()


def _stopped(signum: int) -> int:
    """One line and the shell's code for the signal; repeats of it are ignored from now on."""
    if threading.current_thread() is threading.main_thread():
        _stopping.append(signum)
        for s in _STOP_SIGNALS:
            signal.signal(s, signal.SIG_IGN)
    name = signal.Signals(signum).name
    print(f"harness: {'interrupted' if signum == signal.SIGINT else f'stopped by {name}'}",
          file=sys.stderr)  # fmt: skip
    return 128 + signum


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
