"""The logged wind: a run in a steady wind replays that wind, a calm run replays none."""

from pathlib import Path

import numpy as np
import pytest

from harness.cli import main
from harness.replay.reader import read_log
from harness.replay.wind import from_deg, local_wind_mps, log_frame, wind_summaries

WIND = ("--set", "atmosphere.wind.from_deg=251", "--set", "atmosphere.wind.speed_mps=10")


def _fly(short_head_on, tmp_path: Path, name: str, *sets: str) -> Path:
    scenario = tmp_path / f"{name}.yaml"
    scenario.write_text(short_head_on(duration=3.0), encoding="utf-8")
    out = tmp_path / f"{name}.mcap"
    assert main(["run", str(scenario), "--out", str(out), *sets]) == 0
    return out


def test_a_steady_wind_is_logged_and_replayed_as_it_was_set(
    short_head_on, tmp_path: Path, capsys
) -> None:
    log = read_log(_fly(short_head_on, tmp_path, "windy", *WIND))
    frame = log_frame(log)
    assert frame is not None
    for aid in ("own", "intr"):
        track = log.tracks[aid]
        assert track.wind_enu_mps is not None and track.density_kgm3 is not None
        local = local_wind_mps(track, frame)
        assert local is not None and local.shape == (len(track.t_s), 3)
        # Every sample: 10 m/s from 251° (true north at the aircraft), level.
        assert np.hypot(local[:, 0], local[:, 1]) == pytest.approx(10.0, abs=1e-6)
        assert from_deg(local) == pytest.approx(251.0, abs=1e-6)
        assert local[:, 2] == pytest.approx(0.0, abs=1e-6)
        # ISA at 3000 m: 0.909 kg/m³.
        assert track.density_kgm3 == pytest.approx(0.909, abs=0.005)
    summaries = {s.aircraft: s for s in wind_summaries(log)}
    assert set(summaries) == {"own", "intr"}
    for s in summaries.values():
        assert s.mean_from_deg == pytest.approx(251.0, abs=1e-6)
        assert s.mean_speed_mps == pytest.approx(10.0, abs=1e-6)
        assert s.max_speed_mps == pytest.approx(10.0, abs=1e-6)
    capsys.readouterr()
    assert main(["replay", str(log.path)]) == 0
    out = capsys.readouterr().out
    assert "wind (the air mass at each aircraft)" in out and "251.0" in out and "10.00" in out
    plots = tmp_path / "plots"
    assert main(["replay", str(log.path), "--plots", str(plots)]) == 0
    assert (plots / "short_head_on-wind.png").stat().st_size > 0


def test_a_calm_run_logs_zero_wind_and_replay_shows_no_wind(
    short_head_on, tmp_path: Path, capsys
) -> None:
    log = read_log(_fly(short_head_on, tmp_path, "calm"))
    for track in log.tracks.values():
        assert track.wind_enu_mps is not None
        assert track.wind_enu_mps == pytest.approx(0.0, abs=1e-9)  # JSBSim's round-off
    assert wind_summaries(log) == []
    capsys.readouterr()
    assert main(["replay", str(log.path)]) == 0
    assert "wind (the air mass" not in capsys.readouterr().out
    assert main(["replay", str(log.path), "--plots", str(tmp_path / "plots")]) == 0
    assert not list((tmp_path / "plots").glob("*-wind.png"))


def test_a_windy_log_is_byte_identical_when_flown_again(short_head_on, tmp_path: Path) -> None:
    from mcap.reader import make_reader

    def data(path: Path) -> list[tuple[str, int, bytes]]:
        with open(path, "rb") as f:
            return [(c.topic, m.log_time, m.data) for _s, c, m in make_reader(f).iter_messages()]

    turbulent = (*WIND, "--set", "atmosphere.turbulence.severity=moderate")
    a = _fly(short_head_on, tmp_path, "a", *turbulent)
    b = _fly(short_head_on, tmp_path, "b", *turbulent)
    assert data(a) == data(b)
    track = read_log(a).tracks["own"]
    assert track.wind_enu_mps is not None and float(np.ptp(track.wind_enu_mps[:, 2])) > 0.0
