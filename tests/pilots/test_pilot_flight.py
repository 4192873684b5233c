"""Pilots flying real JSBSim aircraft hold their targets within the stated bands."""

import math
from pathlib import Path

import numpy as np
import pytest

from harness.metrics.expect import check_expectations
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios" / "pilots"


@pytest.mark.parametrize("name", ["airliner_maneuvers", "light_aircraft_waypoints"])
def test_pilot_holds_heading_altitude_and_airspeed(name: str) -> None:
    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    result = run_scenario(scenario, "", None)
    assert scenario.expect is not None
    checks = check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
    failed = [f"{c.name}: {c.measured} ({c.bound})" for c in checks if not c.passed]
    assert not failed


def test_turn_ends_on_the_commanded_heading(write_scenario, tmp_path: Path) -> None:
    text = """\
schema_version: 1
name: turn
duration_s: 80
origin: {lat_deg: 45.5, lon_deg: -73.6}
aircraft:
  - id: jet
    role: ownship
    model: global5000
    initial: {position: {enu_m: [0, 0, 5000]}, heading_deg: 350, airspeed_mps: 160}
    pilot:
      commands:
        - {at_s: 5, heading_deg: 40, turn_rate_dps: 2}
        - {at_s: 5, airspeed_mps: 170, accel_mps2: 0.5}
"""
    scenario = load_scenario(write_scenario(text))
    result = run_scenario(scenario, text, tmp_path / "turn.mcap")
    assert result.log_path is not None
    jet = read_log(result.log_path).tracks["jet"]
    # The right turn through north and the speed-up are complete well before the end.
    assert math.degrees(jet.heading_rad[-1]) == pytest.approx(40.0, abs=1.0)
    assert jet.airspeed_mps[-1] == pytest.approx(170.0, abs=2.0)
    # It turned right (through north), never left through 180°.
    headings = np.degrees(jet.heading_rad)
    assert np.all((headings > 340.0) | (headings < 45.0))
