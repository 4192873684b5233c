"""Weather in the world: the atmosphere section validates with located errors, a steady wind
drifts the ground track off the heading, a gust shows in the air data, turbulence is
reproducible from the seed, and ADS-B reports the motion over ground."""

import math
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader

from harness.errors import ScenarioError
from harness.link.adsb import AdsbEncoder, AdsbIdentity, decode_adsb
from harness.run.runner import run_scenario
from harness.scenario import load_scenario, load_scenario_text
from harness.world.world import World

BASE = """\
schema_version: 1
name: weather
seed: {seed}
duration_s: {duration}
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}}
aircraft:
  - id: uav
    role: ownship
    model: rcam
    initial: {{position: {{enu_m: [0, 0, 3000]}}, heading_deg: 0, airspeed_mps: 150}}
atmosphere:
{atmosphere}
"""


def _text(atmosphere: str, duration: float = 20.0, seed: int = 3) -> str:
    return BASE.format(atmosphere=atmosphere, duration=duration, seed=seed)


def _fly(text: str, seconds: float) -> World:
    world = World(load_scenario_text(text))
    for _ in range(round(seconds * world.clock.fdm_hz)):
        world.step()
    return world


def _error(tmp_path: Path, atmosphere: str) -> str:
    path = tmp_path / "weather.yaml"
    path.write_text(_text(atmosphere), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    return str(info.value).replace(str(path), "FILE")


def test_bad_atmosphere_fields_name_file_line_and_column(tmp_path: Path) -> None:
    msg = _error(tmp_path, "  wind: {from_deg: 400, speed_mps: 10}")
    assert msg.startswith("FILE:12:")
    assert "atmosphere.wind.from_deg" in msg and "400" in msg
    msg = _error(tmp_path, "  turbulence: {severity: extreme}")
    assert msg.startswith("FILE:12:") and "atmosphere.turbulence.severity" in msg
    msg = _error(tmp_path, "  wnd: {from_deg: 90, speed_mps: 10}")
    assert msg.startswith("FILE:12:3: atmosphere.wnd: unknown key")
    msg = _error(tmp_path, "  wind: {from_deg: 90}")
    assert "atmosphere.wind" in msg and "give both from_deg and speed_mps" in msg


def test_atmosphere_is_calm_by_default_and_set_from_the_command_line() -> None:
    text = _text("  {}")
    assert load_scenario_text(text).atmosphere.calm
    windy = load_scenario_text(
        text, overrides=["atmosphere.wind.from_deg=270", "atmosphere.wind.speed_mps=10"]
    )
    assert windy.atmosphere.wind is not None and windy.atmosphere.wind.speed_mps == 10.0


def test_a_crosswind_drifts_the_track_off_the_heading_by_the_drift_angle() -> None:
    # 10 m/s from the west across a 150 m/s northbound aircraft: it keeps its heading and
    # airspeed through the air, and its ground track leans east by atan(10/150) = 3.81°.
    world = _fly(_text("  wind: {from_deg: 270, speed_mps: 10}"), 20.0)
    s = world.states()["uav"]
    drift = math.degrees(s.course_rad - s.heading_rad)
    assert drift == pytest.approx(math.degrees(math.atan2(10.0, 150.0)), abs=0.1)
    assert s.airspeed_mps == pytest.approx(150.0, abs=0.5)
    assert s.wind_mps[:2] == pytest.approx([10.0, 0.0], abs=1e-3)  # local east, in ENU
    assert s.pos_enu_m[0] == pytest.approx(200.0, abs=5.0)  # 10 m/s for 20 s
    # Started trimmed in the moving air: no sideslip step at t = 0.
    assert abs(s.beta_rad) < math.radians(0.1)


def test_adsb_reports_ground_velocity_and_track_not_heading() -> None:
    world = _fly(_text("  wind: {from_deg: 270, speed_mps: 10}"), 5.0)
    s = world.states()["uav"]
    frame = world.frame
    msg = AdsbEncoder().message(s, AdsbIdentity(0xABCDEF))
    report = decode_adsb(msg, s.t_s, frame)
    assert math.degrees(report.course_rad) == pytest.approx(math.degrees(s.course_rad), abs=0.01)
    assert abs(math.degrees(report.course_rad - s.heading_rad)) > 3.0
    assert report.ground_speed_mps == pytest.approx(s.ground_speed_mps, abs=0.01)
    assert report.ground_speed_mps == pytest.approx(math.hypot(150.0, 10.0), abs=0.6)


def test_a_vertical_gust_shows_in_the_air_data() -> None:
    # U = 6 m/s up over H = 150 m from t = 2 s: at 150 m/s the peak is 1 s in, gone after 2.
    world = World(
        load_scenario_text(
            _text("  gusts: [{start_s: 2, amplitude_mps: 6, length_m: 150, axis: vertical}]")
        )
    )
    up, alpha = {}, {}
    for _ in range(round(5.0 * world.clock.fdm_hz)):
        s = world.states()["uav"]
        up[round(s.t_s, 3)], alpha[round(s.t_s, 3)] = s.wind_mps[2], s.alpha_rad
        world.step()
    assert abs(up[1.5]) < 1e-9
    assert up[3.0] == pytest.approx(6.0, abs=0.1)
    assert abs(up[4.5]) < 1e-9
    # The updraught raises the angle of attack, by at most U/V = 2.3° (less as the
    # aircraft heaves up with the extra lift: its heave time constant is about a second).
    assert 0.5 < math.degrees(alpha[3.0] - alpha[1.5]) < math.degrees(6.0 / 150.0)


def _messages(path: Path) -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (c.topic, m.log_time, m.data)
            for _s, c, m in make_reader(f).iter_messages(log_time_order=True)
        ]


def test_same_seed_with_turbulence_gives_identical_logs(tmp_path: Path) -> None:
    atmosphere = "  turbulence: {model: milspec, severity: moderate}"
    logs = []
    for n, seed in enumerate((4, 4, 5)):
        text = _text(atmosphere, duration=8.0, seed=seed)
        result = run_scenario(load_scenario_text(text), text, tmp_path / f"run{n}.mcap")
        assert result.error is None
        logs.append(result.log_path)
    assert _messages(logs[0]) == _messages(logs[1])
    assert logs[0].read_bytes() == logs[1].read_bytes()
    assert _messages(logs[0]) != _messages(logs[2])  # another seed, other turbulence


def test_turbulence_moves_the_air_and_each_aircraft_draws_its_own() -> None:
    text = _text("  turbulence: {severity: moderate}").replace(
        "atmosphere:",
        "  - id: other\n    role: intruder\n    model: rcam\n"
        "    initial: {position: {enu_m: [3000, 0, 3000]}, heading_deg: 0, airspeed_mps: 150}\n"
        "atmosphere:",
    )
    world = World(load_scenario_text(text))
    seen = []
    for _ in range(round(10.0 * world.clock.fdm_hz)):
        world.step()
        st = world.states()
        seen.append((st["uav"].wind_mps.copy(), st["other"].wind_mps.copy()))
    uav = np.array([a for a, _ in seen])
    other = np.array([b for _, b in seen])
    assert np.std(uav, axis=0).max() > 0.3  # moderate turbulence: metres per second
    assert not np.allclose(uav, other)


def test_a_campaign_sweeps_the_wind_and_the_turbulence() -> None:
    from harness.campaign.encounters import build_encounters
    from harness.campaign.spec import load_campaign

    path = Path(__file__).resolve().parents[2] / "scenarios" / "campaigns" / "ch4_weather.yaml"
    encounters = build_encounters(load_campaign(path), path.parent)
    atmospheres = [
        load_scenario_text(e.text, e.filename, e.overrides).atmosphere for e in encounters
    ]
    winds = [a.wind for a in atmospheres if a.wind is not None]
    assert len(winds) == len(encounters) == 20
    assert len({round(w.from_deg) for w in winds}) > 10
    assert all(0.0 <= w.speed_mps <= 15.0 for w in winds)
    severities = {a.turbulence.severity for a in atmospheres if a.turbulence is not None}
    assert severities == {"light", "moderate"}
