"""The thesis's chapter-5 and chapter-6 path-following cases, and the Aerosonde's: checks pass."""

import pytest

from harness.metrics.expect import check_expectations
from harness.run.summary import RunSummary, StopReason

CASES = [
    "thesis/ch5_pitch_tracking.yaml",
    "thesis/ch5_pitch_tracking_noise.yaml",
    "thesis/ch5_altitude_tracking.yaml",
    "thesis/ch5_altitude_tracking_noise.yaml",
    "thesis/ch6_turn.yaml",
    "aircraft/aerosonde_energy.yaml",
]


@pytest.mark.parametrize("case", CASES)
def test_the_case_meets_its_expect_block(scenario_flight, case: str) -> None:
    # The replay test reads the turn's log: asking for it too makes it one flight for both.
    flight = scenario_flight(case, log=case == "thesis/ch6_turn.yaml")
    result, scenario = flight.result, flight.scenario
    assert result.summary.stop_reason == StopReason.COMPLETED, result.summary.stop_detail
    assert scenario.expect is not None and scenario.expect.control
    failed = [
        c
        for c in check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
        if not c.passed
    ]
    assert not failed, failed
    (control,) = result.summary.control
    assert control.saturated_fraction == 0.0  # no actuator ever clipped
    # the summary survives its JSON round trip
    again = RunSummary.from_json(result.summary.to_json())
    assert again.control[0].samples == control.samples


def test_the_pitch_case_tracks_table_5_1_within_the_issues_targets(scenario_flight) -> None:
    (c,) = scenario_flight("thesis/ch5_pitch_tracking.yaml").result.summary.control
    assert c.pitch_error_rms_deg <= 0.2
    assert c.elevator_min_deg >= -25.0 and c.elevator_max_deg <= 10.0
    assert c.throttle_min_deg >= 0.5 and c.throttle_max_deg <= 10.0
    assert c.pitch_rate_max_dps <= 5.0
    assert c.airspeed_min_mps >= 78.0 and c.airspeed_max_mps <= 82.0
