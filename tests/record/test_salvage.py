"""A log whose writer was killed, or whose chunk is damaged: replayed in part, recovered whole."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from harness.cli import main
from harness.replay.reader import read_log

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "thesis" / "ch4_s1.yaml"


@pytest.fixture(scope="module")
def killed_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The ``.part`` a SIGKILL leaves, a few seconds into chapter 4's run."""
    out = tmp_path_factory.mktemp("killed") / "run.mcap"
    part = out.with_name(out.name + ".part")
    proc = subprocess.Popen(
        [sys.executable, "-m", "harness", "run", str(SCENARIO), "--out", str(out)],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 60
    while (not part.exists() or part.stat().st_size < 200_000) and time.monotonic() < deadline:
        if proc.poll() is not None:
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert part.exists() and not out.exists(), "the run ended before it could be killed"
    return part


def test_replay_of_a_killed_run_says_it_is_unfinished_and_plots_what_was_read(
    killed_log: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rc = main(["replay", str(killed_log), "--plots", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 0
    assert "unfinished or damaged log" in err and "harness recover" in err
    assert "Traceback" not in err
    assert list(tmp_path.glob("*.png"))


def test_recover_writes_a_finished_log_with_every_salvaged_state(
    killed_log: Path, tmp_path: Path
) -> None:
    partial = read_log(killed_log)
    out = tmp_path / "recovered.mcap"
    assert main(["recover", str(killed_log), "--out", str(out)]) == 0
    whole = read_log(out)
    assert whole.lost == ""  # a finished, indexed MCAP now
    assert whole.scenario["name"] == "ch4_s1"
    for aid, track in partial.tracks.items():
        assert len(track.t_s) > 10
        assert (whole.tracks[aid].t_s == track.t_s).all()
        assert (whole.tracks[aid].pos_enu_m == track.pos_enu_m).all()
    assert main(["recover", str(killed_log), "--out", str(out)]) == 2  # exists: needs --force


def test_a_damaged_chunk_is_skipped_and_the_rest_replayed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    log = tmp_path / "run.mcap"
    args = ["run", str(SCENARIO), "--out", str(log), "--set", "duration_s=60"]
    assert main(args) == 0
    whole = read_log(log)
    data = bytearray(log.read_bytes())
    middle = len(data) // 2
    data[middle : middle + 64] = bytes(64)  # zero a stretch inside a compressed chunk
    damaged = tmp_path / "damaged.mcap"
    damaged.write_bytes(bytes(data))
    capsys.readouterr()
    rc = main(["replay", str(damaged)])
    err = capsys.readouterr().err
    assert rc == 0, err
    assert "damaged" in err and "Traceback" not in err
    partial = read_log(damaged)
    for aid, track in partial.tracks.items():
        assert 0 < len(track.t_s) < len(whole.tracks[aid].t_s)


@pytest.mark.parametrize(
    "content",
    [b"", b"not an mcap at all\n" * 10, b"\x89MCAP0\r\n" + b"\xff" * 100],
)
def test_a_foreign_file_is_one_line_and_exit_2(
    content: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "foreign.mcap"
    path.write_bytes(content)
    assert main(["replay", str(path)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


@pytest.mark.parametrize("payload", [b"[1, 2, 3]", b'{"t_s": "soon", "pos_enu_m": "here"}'])
def test_a_log_with_malformed_states_is_one_line_and_exit_2(
    payload: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from mcap.writer import Writer

    path = tmp_path / "odd.mcap"
    with open(path, "wb") as f:
        w = Writer(f)
        w.start()
        w.add_metadata("scenario", {"name": "odd", "text": ""})
        schema = w.register_schema("harness.AircraftState", "jsonschema", b"{}")
        channel = w.register_channel("/aircraft/a/state", "json", schema)
        for i in range(3):
            w.add_message(channel, i, payload, i)
        w.finish()
    assert main(["replay", str(path)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
