"""The ``harness`` console command's first module: stop signals are handled before anything
else is imported.

Python's default SIGINT handler raises ``KeyboardInterrupt`` wherever the interpreter is, so a
Ctrl-C while :mod:`harness.cli` and its imports load would print a traceback. Importing this
module installs, through the interpreter's own ``_signal`` (no ``enum``, no ``signal``
wrapper to import first), handlers that end the process with one line and the shell's code
(130, 143, 129); :func:`harness.cli.main` then installs its own. Only the console command
imports it: a program importing :mod:`harness` keeps its own handlers.

The command also turns off pydantic's plugin discovery (``PYDANTIC_DISABLE_PLUGINS``, unless
the environment sets it): the scenario models would otherwise scan every installed package's
entry points at the first model built, about 20 ms of each command's start. A program that
imports :mod:`harness` keeps its plugins.
"""

import _signal
import os

_LINES = {
    _signal.SIGINT: b"harness: interrupted\n",
    _signal.SIGTERM: b"harness: stopped by SIGTERM\n",
    _signal.SIGHUP: b"harness: stopped by SIGHUP\n",
}


def _stop(signum: int, frame: object) -> None:
    os.write(2, _LINES[signum])
    os._exit(128 + signum)


for _signum in _LINES:
    _signal.signal(_signum, _stop)

os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "__all__")


def main() -> int:
    """Run the command line (:func:`harness.cli.main`) with the process's arguments."""
    from harness.cli import main as cli_main

    return cli_main()
