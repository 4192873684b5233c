"""SIGINT, SIGTERM and SIGHUP mid-run, once or in a burst: a finished log and the shell's code."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from harness.metrics.summary import StopReason
from harness.replay.reader import read_log

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "thesis" / "ch4_s1.yaml"


def _signalled_run(tmp_path: Path, signum: int, repeats: int) -> tuple[int, Path, str]:
    """Start ``harness run``, wait until its log is open, send ``repeats`` signals."""
    out = tmp_path / "run.mcap"
    proc = subprocess.Popen(
        [sys.executable, "-m", "harness", "run", str(SCENARIO), "--out", str(out)],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    part = out.with_name(out.name + ".part")
    deadline = time.monotonic() + 60
    while not part.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.3)  # well inside the loop (the run takes several seconds)
    for _ in range(repeats):
        proc.send_signal(signum)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, out, err


@pytest.mark.parametrize(
    ("signum", "repeats", "code"),
    [
        (signal.SIGTERM, 1, 143),
        (signal.SIGHUP, 1, 129),
        (signal.SIGINT, 1, 130),
        (signal.SIGINT, 5, 130),  # a burst within a millisecond
        (signal.SIGTERM, 3, 143),
    ],
)
def test_a_stop_signal_leaves_a_finished_log_that_says_why(
    tmp_path: Path, signum: int, repeats: int, code: int
) -> None:
    rc, out, err = _signalled_run(tmp_path, signum, repeats)
    assert rc == code, err
    assert "Traceback" not in err
    assert out.exists() and not out.with_name(out.name + ".part").exists()
    log = read_log(out)
    assert log.summary.stop_reason is StopReason.INTERRUPTED
    assert signal.Signals(signum).name in log.summary.stop_detail
    assert 0 < log.summary.t_end_s < log.summary.duration_s
