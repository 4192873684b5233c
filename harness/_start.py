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

And it pauses the garbage collector while the command loads: start-up builds some sixty
thousand long-lived objects (modules, classes, pydantic's validators) and almost no garbage
(under two thousand unreachable objects), and the collector would traverse the growing heap
again and again, about 6 % of ``harness run``'s start. :func:`resume_collection` (called by
:mod:`harness.cli` once a command has loaded; ``harness run`` once its scenario has) freezes
what start-up built, so later collections leave it alone, and turns collection back on.
"""

import _signal
import gc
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

_paused = gc.isenabled()
gc.disable()


def resume_collection() -> None:
    """End the start-up's pause of the garbage collector: what exists now moves to the
    permanent generation (``gc.freeze``) and collection resumes. Once; nothing when the
    collector was off before the pause."""
    global _paused
    if _paused:
        _paused = False
        gc.freeze()
        gc.enable()


def main() -> int:
    """Run the command line (:func:`harness.cli.main`) with the process's arguments."""
    from harness.cli import main as cli_main

    return cli_main()
