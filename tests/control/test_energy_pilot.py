"""The energy pilot on the real JSBSim RCAM: pitch, altitude and heading references reached."""

import math
from collections.abc import Callable
from pathlib import Path

import pytest

from harness.errors import ScenarioError
from harness.metrics.expect import check_expectations
from harness.run.runner import run_scenario
from harness.scenario import load_scenario

SCENARIO = """\
schema_version: 1
name: energy_short
seed: 2
duration_s: {duration}
rates: {{fdm_hz: 120, pilot_hz: {pilot_hz}, log_hz: 10}}
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}}
aircraft:
  - id: uav
    role: ownship
    model: rcam
    initial: {{position: {{enu_m: [0, 0, 1000]}}, heading_deg: 90, airspeed_mps: 80}}
    pilot:
      type: energy
      control_hz: 60
{pilot}
"""


def _run(write: Callable[[str, str], Path], pilot: str, duration: float = 60.0, pilot_hz: int = 60):
    path = write(SCENARIO.format(duration=duration, pilot=pilot, pilot_hz=pilot_hz), "s.yaml")
    scenario = load_scenario(path)
    result = run_scenario(scenario, path.read_text(), None)
    assert result.error is None, result.summary.stop_detail
    (summary,) = result.summary.control
    return result, summary


def test_a_pitch_step_is_reached_without_saturation(
    write_scenario: Callable[[str, str], Path],
) -> None:
    pilot = """\
      pitch_schedule:
        - {t_s: 5, pitch_deg: 0}
        - {t_s: 6, pitch_deg: 3}
        - {t_s: 30, pitch_deg: 3}"""
    _, s = _run(write_scenario, pilot, duration=40.0)
    assert s.pitch_error_max_deg < 0.2  # θ tracks θ_d throughout
    assert s.saturated_fraction == 0.0
    assert s.elevator_min_deg > -25.0 and s.elevator_max_deg < 10.0
    assert s.pitch_rate_max_dps < 5.0
    assert s.airspeed_min_mps > 79.0 and s.airspeed_max_mps < 81.0  # the energy loop holds V


def test_an_altitude_step_is_reached_and_held(write_scenario: Callable[[str, str], Path]) -> None:
    pilot = """\
      min_settling_s: 20
      altitude_schedule:
        - {t_s: 5, altitude_m: 1000}
        - {t_s: 6, altitude_m: 1050}"""
    result, s = _run(write_scenario, pilot, duration=70.0)
    assert s.altitude_error_max_m < 3.0
    assert s.saturated_fraction == 0.0
    (tracking,) = result.summary.tracking
    assert tracking.max_altitude_error_m < 1.0  # once the reference sits on 1050 m


def test_a_heading_turn_settles_on_its_target(write_scenario: Callable[[str, str], Path]) -> None:
    pilot = """\
      heading_changes:
        - {at_s: 5, heading_deg: 150, turn_direction: right}"""
    result, s = _run(write_scenario, pilot, duration=160.0)
    assert s.settled_heading_error_deg < 0.5
    assert s.roll_max_deg < 25.0 and s.roll_rate_max_dps < 3.0
    assert s.altitude_error_max_m < 5.0
    assert s.saturated_fraction == 0.0
    assert math.degrees(result.summary.tracking[0].max_heading_error_rad) < 0.5


def test_noise_comes_from_the_pilots_seeded_stream(
    write_scenario: Callable[[str, str], Path],
) -> None:
    pilot = """\
      noise: {enabled: true}
      pitch_schedule:
        - {t_s: 0, pitch_deg: 0}"""
    _, a = _run(write_scenario, pilot, duration=10.0)
    _, b = _run(write_scenario, pilot, duration=10.0)
    assert a == b
    assert a.elevator_max_deg - a.elevator_min_deg > 0.5  # the noise reaches the elevator


def test_a_control_rate_above_the_pilot_rate_is_rejected_when_loaded(
    write_scenario: Callable[[str, str], Path],
) -> None:
    path = write_scenario(SCENARIO.format(duration=2.0, pilot="", pilot_hz=20), "s.yaml")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert "s.yaml:14:7: aircraft[0].pilot.control_hz:" in message  # the control_hz line
    assert "control_hz = 60" in message and "rates.pilot_hz = 20" in message
    assert "rates.pilot_hz: 60" in message  # what would work


@pytest.mark.parametrize(
    ("pilot", "message"),
    [
        ("      wobble: 1", "unknown key 'wobble'"),
        (
            "      pitch_schedule: [{t_s: 0, pitch_deg: 0}]\n"
            "      altitude_schedule: [{t_s: 0, altitude_m: 1000}]",
            "not both",
        ),
        ("      heading_changes: [{at_s: 1, change_deg: 10, heading_deg: 20}]", "exactly one"),
        ("      noise: {enabled: true, sigma: 2}", "unknown key 'sigma'"),
    ],
)
def test_the_energy_section_is_strict(
    write_scenario: Callable[[str, str], Path], pilot: str, message: str
) -> None:
    path = write_scenario(SCENARIO.format(duration=2.0, pilot=pilot, pilot_hz=60), "s.yaml")
    with pytest.raises(ScenarioError, match=message) as info:
        load_scenario(path)
    assert "s.yaml:" in str(info.value)
    assert "aircraft[0].pilot" in str(info.value)


def test_expect_control_names_its_bounds_and_fails_unmeasured_ones(
    write_scenario: Callable[[str, str], Path],
) -> None:
    pilot = "      pitch_schedule: [{t_s: 0, pitch_deg: 0}]"
    text = SCENARIO.format(duration=3.0, pilot=pilot, pilot_hz=60) + (
        "expect:\n  control:\n    uav: {max_pitch_error_deg: 1, max_altitude_error_m: 5,"
        " max_settled_heading_error_deg: 1}\n"
    )
    path = write_scenario(text, "s.yaml")
    scenario = load_scenario(path)
    result = run_scenario(scenario, text, None)
    assert scenario.expect is not None
    checks = {
        c.name: c
        for c in check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
    }
    assert checks["max_pitch_error_deg[uav]"].passed
    assert checks["max_settled_heading_error_deg[uav]"].passed  # holds its initial heading
    assert not checks["max_altitude_error_m[uav]"].passed  # a pitch schedule: no altitude ref
    assert checks["max_altitude_error_m[uav]"].measured == "not measured"
