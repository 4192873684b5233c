"""Every intruder on the link has its own ICAO address, written or assigned at validation."""

import pytest

from harness.run.runner import run_scenario
from harness.scenario import load_scenario_text
from harness.scenario.rules import DEFAULT_ICAO_BASE
from harness.sense.traffic import intruder_icaos

# intr1 has no address; intr2 is written with the address intr1 used to get by default
# (0xC00000 + 1), which hid intr1 from the link: its conflict went unalerted while intr2,
# passing 4 km abeam, was all the station heard.
SCENARIO = """\
schema_version: 1
name: icao_clash
seed: 3
duration_s: 14
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: own
    role: ownship
    model: "737"
    initial: {position: {enu_m: [0, -1500, 3000]}, heading_deg: 0, airspeed_mps: 150}
  - id: intr1
    role: intruder
    model: "737"
    initial: {position: {enu_m: [300, 2500, 3000]}, heading_deg: 180, airspeed_mps: 150}
  - id: intr2
    role: intruder
    model: "737"
    icao: 0xC00001
    initial: {position: {enu_m: [-4000, 2500, 3000]}, heading_deg: 180, airspeed_mps: 150}
link:
  ground_station: null
expect:
  detection: {all_conflicts_alerted: true, no_link_loss: true}
"""


def test_a_default_address_never_takes_a_written_one() -> None:
    scenario = load_scenario_text(SCENARIO)
    icaos = intruder_icaos(scenario.aircraft)
    assert icaos["intr2"] == 0xC00001
    assert icaos["intr1"] == DEFAULT_ICAO_BASE + 2  # the next free address up
    assert scenario.aircraft[0].icao is None  # the ownship is not on the feed


def test_addresses_are_assigned_the_same_way_every_time() -> None:
    a = load_scenario_text(SCENARIO)
    b = load_scenario_text(SCENARIO)
    assert [x.icao for x in a.aircraft] == [x.icao for x in b.aircraft]


def test_two_intruders_with_clashing_defaults_are_both_reported_and_alerted() -> None:
    from harness.metrics.expect import check_expectations

    scenario = load_scenario_text(SCENARIO)
    result = run_scenario(scenario, SCENARIO, None)
    assert result.error is None, result.summary.stop_detail
    detections = {d.aircraft: d for d in result.summary.detection}
    assert set(detections) == {"intr1", "intr2"}
    assert detections["intr1"].icao != detections["intr2"].icao
    assert all(d.tracked for d in detections.values())
    assert detections["intr1"].actual_min_3d_m < scenario.detect.d_safe_m  # a real conflict
    assert detections["intr1"].first_alert_s is not None  # alerted
    assert detections["intr2"].actual_min_3d_m > scenario.detect.d_safe_m
    assert detections["intr2"].alert_ticks == 0  # no false alert from the far one
    link = result.summary.link
    # Both intruders are reported at 5 Hz for 14 s: 2 × 70 reports, all accepted.
    assert link is not None and link.feed_sent == 140 and link.counts["accepted"] == 140
    assert scenario.expect is not None
    checks = check_expectations(result.summary, scenario.expect, scenario.detect.d_safe_m)
    assert [c.name for c in checks if not c.passed] == []


def test_the_feed_refuses_an_address_map_that_is_not_one_to_one() -> None:
    scenario = load_scenario_text(SCENARIO)
    clashing = [a.model_copy(update={"icao": 0xC00001}) for a in scenario.aircraft]
    with pytest.raises(RuntimeError, match="not one-to-one"):
        intruder_icaos(clashing)
