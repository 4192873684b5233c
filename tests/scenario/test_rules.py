"""Cross-field rules: rates that tick on whole steps pass, others are refused with a fix."""

import pytest

from harness.errors import ScenarioError
from harness.scenario import load_scenario_text
from harness.scenario.rules import divisors_near, whole_ratio

SCENARIO = """\
schema_version: 1
name: rules
duration_s: 10
rates: {rates}
origin: {{lat_deg: 45, lon_deg: -73}}
aircraft:
  - id: own
    role: ownship
    model: rcam
    initial: {{position: {{enu_m: [0, 0, 1000]}}, heading_deg: 0, airspeed_mps: 80}}
    pilot: {pilot}
  - id: intr
    role: intruder
    model: "737"
    initial: {{position: {{enu_m: [0, 5000, 1000]}}, heading_deg: 180, airspeed_mps: 150}}
link: {link}
detect: {detect}
"""


def load(rates: str = "{}", pilot: str = "{}", link: str = "{}", detect: str = "{}"):
    return load_scenario_text(
        SCENARIO.format(rates=rates, pilot=pilot, link=link, detect=detect), "r.yaml"
    )


@pytest.mark.parametrize(
    ("rates", "pilot", "link", "detect"),
    [
        ("{}", "{}", "{}", "{}"),  # every default
        ("{fdm_hz: 100, pilot_hz: 50, log_hz: 10}", "{}", "{}", "{rate_hz: 10}"),
        ("{fdm_hz: 120, pilot_hz: 0.5, log_hz: 0.25}", "{}", "{}", "{}"),  # slow but whole
        ("{fdm_hz: 50, pilot_hz: 50, log_hz: 10}", "{}", "{sensor: {rate_hz: 1}}", "{rate_hz: 25}"),
        ("{pilot_hz: 60}", "{type: energy}", "{}", "{}"),
        ("{pilot_hz: 60}", "{type: energy, control_hz: 30}", "{}", "{}"),
        ("{pilot_hz: 120}", "{type: energy, control_hz: 40}", "{}", "{}"),
        ("{pilot_hz: 60}", "{type: sense_and_avoid, controller: energy}", "{}", "{}"),
        ("{}", "{type: sense_and_avoid}", "{}", "{}"),  # the autopilot has no control_hz
        ("{}", "{}", "{ground_station: null, sensor: {rate_hz: 0.5}}", "{rate_hz: 0.5}"),
    ],
)
def test_rates_on_whole_ticks_are_accepted(rates: str, pilot: str, link: str, detect: str) -> None:
    assert load(rates, pilot, link, detect).rates.fdm_hz > 0


def test_the_refusal_names_the_field_and_a_rate_that_works() -> None:
    with pytest.raises(ScenarioError) as info:
        load(rates="{fdm_hz: 100, pilot_hz: 30}")
    (line,) = str(info.value).splitlines()
    assert line.startswith("r.yaml:4:22: rates.pilot_hz: rates.pilot_hz = 30 must divide")
    assert line.endswith("expected e.g. 25 or 50")


def test_ratios_and_suggestions() -> None:
    assert whole_ratio(120.0, 20.0) == 6
    assert whole_ratio(120.0, 0.1) == 1200  # 120 / 0.1 is 1199.999… in binary
    assert whole_ratio(120.0, 50.0) is None
    assert whole_ratio(120.0, 240.0) is None
    assert divisors_near(120.0, 50.0) == [40.0, 60.0]
    assert divisors_near(120.0, 7.0) == [6.0, 8.0]
    assert divisors_near(10.0, 0.3) == [10.0 / 34, 1.0]
