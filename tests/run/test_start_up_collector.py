"""The console command pauses the garbage collector while it loads (harness._start) and every
command runs with it back on: a long run or campaign frees its garbage cycles as any Python
program does. A program calling the command line itself keeps its collector as it set it."""

import subprocess
import sys

import pytest

_PROBE = """
import gc, sys
import harness._start
paused = not gc.isenabled()
from harness.cli import main
code = main(sys.argv[1:])
print(paused, gc.isenabled(), gc.get_freeze_count() > 0, code)
"""


@pytest.mark.parametrize(
    "argv",
    [["run", "head_on", "--no-log", "--set", "duration_s=0.05"], ["scenarios"]],
    ids=["run", "scenarios"],
)
def test_the_collector_is_paused_while_loading_and_back_on_for_the_command(
    argv: list[str],
) -> None:
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, *argv], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "True True True 0"


def test_a_program_calling_the_command_line_keeps_its_own_collector() -> None:
    probe = """
import gc
gc.disable()
from harness.cli import main
main(["scenarios"])
print(gc.isenabled())
"""
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "False"
