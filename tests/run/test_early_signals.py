"""A stop signal before the run starts (while the harness imports or loads the scenario) ends
the process with one line and the shell's code for the signal, never a traceback or a silent
death; a second signal right after the first changes nothing."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest


def handles(pid: int, sig: signal.Signals) -> bool:
    """Whether the process has a handler of its own for ``sig`` (its SigCgt mask)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("SigCgt:"):
            return bool(int(line.split()[1], 16) >> (sig - 1) & 1)
    return False


@pytest.mark.parametrize(
    ("sig", "code", "line"),
    [
        (signal.SIGTERM, 143, "harness: stopped by SIGTERM"),
        (signal.SIGHUP, 129, "harness: stopped by SIGHUP"),
        (signal.SIGINT, 130, "harness: interrupted"),
    ],
)
@pytest.mark.parametrize("after_s", [0.0, 0.3])
def test_a_signal_during_start_up_is_one_line_and_its_exit_code(
    sig: signal.Signals, code: int, line: str, after_s: float
) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-m", "harness", "run", "ch4_s1", "--no-log"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    # The interpreter's own start (before any of the harness runs) is out of reach; from the
    # moment the harness's handlers are in, every signal must be handled. (SIGTERM's marks
    # the moment: Python catches SIGINT itself from its start.)
    deadline = time.monotonic() + 30
    while not handles(proc.pid, signal.SIGTERM) and time.monotonic() < deadline:
        time.sleep(0.002)
    time.sleep(after_s)
    proc.send_signal(sig)
    time.sleep(0.1)
    if proc.poll() is None:
        proc.send_signal(sig)  # a second one, 100 ms after the first
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == code, err
    assert "Traceback" not in err and "Exception ignored" not in err
    # Before the run: the harness's one line. Once the run has started, the run stops with
    # a finished log and its summary instead (harness.run.signals).
    assert err.strip() == line or "interrupted" in out, (out, err)
