"""Landings end to end with real JSBSim: touchdown outcomes, the landing record, expect checks."""

import math
from dataclasses import replace
from pathlib import Path

import pytest

from harness.errors import HarnessError
from harness.metrics.expect import check_expectations
from harness.metrics.landing import Outcome
from harness.pilots.approach import flare_float_m
from harness.replay.reader import read_log
from harness.run.runner import RunResult, run_scenario
from harness.run.summary import RunSummary, StopReason
from harness.scenario import load_scenario
from harness.scenario.loader import load_scenario_text
from harness.scenario.model import Expect
from harness.scenario.runway import TouchdownExpect

LANDING = Path(__file__).resolve().parents[2] / "scenarios" / "landing"


def _run(name: str, tmp: Path) -> tuple[RunResult, list[str]]:
    path = LANDING / f"{name}.yaml"
    scenario = load_scenario(path)
    result = run_scenario(scenario, path.read_text(), tmp / f"{name}.mcap")
    assert result.log_path is not None
    kinds = [e["kind"] for e in read_log(result.log_path).events]
    return result, kinds


@pytest.fixture(scope="module")
def landing(tmp_path_factory: pytest.TempPathFactory) -> tuple[RunResult, list[str]]:
    """One run of rcam_landing.yaml shared by the tests of this module."""
    return _run("rcam_landing", tmp_path_factory.mktemp("landing"))


@pytest.fixture(scope="module")
def go_around(tmp_path_factory: pytest.TempPathFactory) -> tuple[RunResult, list[str]]:
    """One run of rcam_go_around.yaml shared by the tests of this module."""
    return _run("rcam_go_around", tmp_path_factory.mktemp("go_around"))


def _passes(summary: RunSummary, name: str) -> list[str]:
    scenario = load_scenario(LANDING / f"{name}.yaml")
    assert scenario.expect is not None
    checks = check_expectations(summary, scenario.expect, scenario.detect.d_safe_m)
    return [c.name for c in checks if not c.passed]


def test_rcam_lands_in_the_touchdown_zone_within_its_bounds(landing) -> None:
    result, kinds = landing
    s = result.summary
    assert s.stop_reason == StopReason.LANDED
    rec = s.landing
    assert rec is not None and rec.outcome == Outcome.LANDED and rec.runway == "09"
    assert 0.0 < rec.sink_rate_mps < 1.5
    assert 61.0 <= rec.threshold_distance_m <= 823.0  # in the autoland box
    assert rec.threshold_distance_m == pytest.approx(300.0 + rec.aim_point_distance_m)
    assert abs(rec.centreline_offset_m) < 3.0 and abs(rec.bank_deg) < 3.0
    assert 0.0 < rec.pitch_deg < 9.9  # nose up, the tail clear of the runway
    assert 65.0 < rec.ground_speed_mps < 80.0
    assert rec.t_s == pytest.approx(s.t_end_s, abs=0.01)
    assert _passes(s, "rcam_landing") == []
    assert kinds.index("approach") < kinds.index("flare") < kinds.index("touchdown")


def test_rcam_goes_around_flies_a_circuit_and_lands_on_the_second_approach(go_around) -> None:
    result, kinds = go_around
    s = result.summary
    assert s.stop_reason == StopReason.LANDED and s.landing is not None
    assert _passes(s, "rcam_go_around") == []
    ga = kinds.index("go_around")
    assert kinds.count("circuit") == 3  # crosswind, downwind, base
    assert "approach" in kinds[ga:] and kinds.index("flare") > ga
    assert kinds.count("flare") == 1  # no flare on the abandoned approach


def test_landing_record_round_trips_through_the_summary_json(landing) -> None:
    s = landing[0].summary
    back = RunSummary.from_json(s.to_json())
    assert back.landing is not None and s.landing is not None
    assert back.landing.outcome == s.landing.outcome
    assert back.landing.sink_rate_mps == pytest.approx(s.landing.sink_rate_mps, abs=1e-6)


def test_expect_checks_fail_when_a_touchdown_bound_is_broken(landing) -> None:
    s = landing[0].summary
    assert s.landing is not None
    tight = Expect(
        landed=True,
        touchdown=TouchdownExpect(
            max_sink_rate_mps=0.5 * s.landing.sink_rate_mps,
            max_aim_point_distance_m=0.5 * abs(s.landing.aim_point_distance_m),
        ),
    )
    failed = {c.name for c in check_expectations(s, tight, 1852.0) if not c.passed}
    assert failed == {"touchdown.sink_rate_mps", "touchdown.aim_point_distance_m"}
    x = s.landing.threshold_distance_m
    for box, ok in (((x - 1.0, x + 1.0), True), ((x + 1.0, x + 100.0), False)):
        expect = Expect(landed=True, touchdown=TouchdownExpect(beyond_threshold_m=box))
        (check,) = [c for c in check_expectations(s, expect, 1852.0) if "threshold" in c.name]
        assert check.passed == ok, box
    # The same touchdown, judged a crash: landed and completes both fail.
    crashed = replace(
        s,
        stop_reason=StopReason.CRASHED,
        landing=replace(s.landing, outcome=Outcome.CRASHED),
    )
    checks = check_expectations(crashed, Expect(landed=True), 1852.0)
    failed = {c.name for c in checks if not c.passed}
    assert failed == {"landed", "completes"}
    # Without landed: true, a landing is not the scenario's expected end.
    failed = {c.name for c in check_expectations(s, Expect(), 1852.0) if not c.passed}
    assert failed == {"completes"}


OFF_RUNWAY = """\
schema_version: 1
name: off_runway
duration_s: 120
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 100}
runways:
  - {id: "09", threshold: {enu_m: [0, 0, 0]}, heading_deg: 90, elevation_m: 100,
     length_m: 3000, width_m: 45}
aircraft:
  - id: rcam
    role: ownship
    model: rcam
    initial: {position: {enu_m: [-6000, 2000, 150]}, heading_deg: 90, airspeed_mps: 80}
    pilot:
      type: autopilot
      commands: [{at_s: 1, altitude_m: 0, climb_rate_mps: 2}]
expect: {landed: true}
"""


def test_a_touchdown_off_the_runway_ends_the_run_crashed(tmp_path: Path) -> None:
    scenario = load_scenario_text(OFF_RUNWAY)
    result = run_scenario(scenario, OFF_RUNWAY, None)
    s = result.summary
    assert s.stop_reason == StopReason.CRASHED, s.stop_detail
    rec = s.landing
    assert rec is not None and rec.runway is None and rec.outcome == Outcome.CRASHED
    assert "off every runway" in rec.detail
    assert math.isnan(rec.aim_point_distance_m) and math.isnan(rec.centreline_offset_m)
    assert rec.sink_rate_mps == pytest.approx(2.0, abs=0.5)
    assert rec.t_s < scenario.duration_s and s.t_end_s == pytest.approx(rec.t_s, abs=0.01)
    assert scenario.expect is not None
    checks = check_expectations(s, scenario.expect, scenario.detect.d_safe_m)
    failed = {c.name for c in checks if not c.passed}
    assert failed == {"landed", "completes"}


def test_the_flare_floats_as_far_as_its_exponential_carries_the_reference() -> None:
    # The reference's flare integrated step by step: from h_f on dh/dt = -(h + h0)/tau to
    # the ground, at 80 m/s, against where the 3 deg glide path would have met the ground.
    v, tan_gs, h_f, sink_td = 80.0, math.tan(math.radians(3.0)), 12.0, 0.5
    tau = h_f / (v * tan_gs - sink_td)
    h, t, dt = h_f, 0.0, 1e-4
    while h > 0.0:
        h -= (h + sink_td * tau) / tau * dt
        t += dt
    assert flare_float_m(v, tan_gs, h_f, sink_td) == pytest.approx(v * t - h_f / tan_gs, abs=0.1)


def test_the_glide_path_aimed_short_by_the_float_lands_that_much_nearer_the_aim_point(
    landing, tmp_path: Path
) -> None:
    path = LANDING / "rcam_landing.yaml"
    older = load_scenario(path, ["aircraft.0.pilot.approach.aim=glide_path"])
    old = run_scenario(older, path.read_text(), None).summary.landing
    new = landing[0].summary.landing
    assert old is not None and new is not None and old.outcome == Outcome.LANDED
    spec = older.aircraft[0].pilot.approach  # type: ignore[union-attr]
    shift = flare_float_m(75.0, math.tan(math.radians(3.0)), spec.flare_height_m,
                          spec.touchdown_sink_rate_mps)  # fmt: skip
    assert old.aim_point_distance_m - new.aim_point_distance_m == pytest.approx(shift, abs=30.0)
    assert abs(new.aim_point_distance_m) < abs(old.aim_point_distance_m)


def test_a_box_whose_ends_are_swapped_is_a_clear_error(tmp_path: Path) -> None:
    text = (
        (LANDING / "rcam_landing.yaml")
        .read_text()
        .replace("beyond_threshold_m: [61, 823]", "beyond_threshold_m: [823, 61]")
    )
    with pytest.raises(HarnessError) as err:
        load_scenario_text(text, "rcam_landing.yaml")
    assert "beyond_threshold_m" in str(err.value) and "near < far" in str(err.value)
