"""The end of a command's start-up: the garbage collector, paused by the console command
while it loads (:mod:`harness._start`), resumes."""

import sys


def start_up_done() -> None:
    """The command has loaded: resume the garbage collector the console command paused while
    it did (:func:`harness._start.resume_collection`); nothing when another program calls the
    command line (it keeps its collector as it set it)."""
    start = sys.modules.get("harness._start")
    if start is not None:
        start.resume_collection()
