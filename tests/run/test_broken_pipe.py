"""A reader of stdout that goes away (`| head -1`, `| true`): one line on stderr, the shell's
SIGPIPE code, no traceback, and a run's log still finished."""

import subprocess
import sys
from pathlib import Path


def _closed_early(*args: str) -> subprocess.CompletedProcess[str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "harness", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # the reader is gone before anything is written
    err = proc.stderr.read()
    return subprocess.CompletedProcess(proc.args, proc.wait(timeout=300), "", err)


def test_a_closed_stdout_is_one_line_and_exit_141(tmp_path: Path) -> None:
    listing = _closed_early("scenarios")
    assert listing.returncode == 141
    assert listing.stderr.strip() == (
        "harness: the output was closed before it was all written (broken pipe)"
    )
    log = tmp_path / "short.mcap"
    run = _closed_early("run", "head_on", "--out", str(log), "--set", "duration_s=2")
    assert run.returncode == 141 and "Traceback" not in run.stderr
    assert log.is_file()  # the run flew and its log was finished before the summary's print
