"""The whole loop on the thesis's chapter 4 encounter: sensed over UDP, detected, planned by
differential geometric guidance, smoothed, flown by JSBSim — and the baseline without it."""

import math
from pathlib import Path

import pytest

from harness.metrics.expect import check_expectations
from harness.run.runner import run_scenario
from harness.run.summary import RunSummary
from harness.scenario import load_scenario
from harness.scenario.model import without_avoidance

THESIS = Path(__file__).resolve().parents[2] / "scenarios" / "thesis"


@pytest.fixture
def with_avoidance(scenario_flight) -> dict[str, RunSummary]:
    """Chapter 4's scenarios 1 and 2 with sense and avoid, flown once for the test run."""
    return {
        name: scenario_flight(f"thesis/{name}.yaml").result.summary for name in ("ch4_s1", "ch4_s2")
    }


@pytest.mark.parametrize("name", ["ch4_s1", "ch4_s2"])
def test_avoidance_keeps_dsafe_and_returns_to_the_track(
    name: str, with_avoidance: dict[str, RunSummary]
) -> None:
    scenario = load_scenario(THESIS / f"{name}.yaml")
    s = with_avoidance[name]
    (pair,) = s.pairs
    assert pair.min_3d_m >= 1852.0
    (avoid,) = s.avoidance
    assert avoid.planner == "dgg"
    # The manoeuvre of chapter 4: a right turn about 70 s in, the turn back after 100 s, and
    # the rejoin of the original track.
    t_avoid = avoid.phase_start_s("avoid")
    t_return = avoid.phase_start_s("return")
    t_resume = avoid.phase_start_s("resume")
    assert t_avoid == pytest.approx(70.0, abs=3.0)
    assert t_return is not None and t_return > 100.0
    assert t_resume is not None and t_resume > t_return
    assert avoid.first_turn_deg is not None and avoid.first_turn_deg > 0.0  # to the right
    (route,) = s.route
    assert abs(route.final_cross_track_m) < 200.0
    assert abs(math.degrees(route.final_heading_error_rad)) < 2.0
    assert scenario.expect is not None
    assert all(c.passed for c in check_expectations(s, scenario.expect, scenario.detect.d_safe_m))


def test_a_faster_intruder_widens_the_turn(with_avoidance: dict[str, RunSummary]) -> None:
    (s1,) = with_avoidance["ch4_s1"].avoidance
    (s2,) = with_avoidance["ch4_s2"].avoidance
    psi1, psi2 = s1.details["psi_star_deg"], s2.details["psi_star_deg"]
    assert psi1 is not None and psi2 is not None
    assert psi2 > psi1 + 0.5


@pytest.mark.parametrize("name", ["ch4_s1", "ch4_s2", "ch4_s3", "ch4_s4"])
def test_without_avoidance_the_aircraft_come_closer_than_dsafe(name: str) -> None:
    scenario = without_avoidance(load_scenario(THESIS / f"{name}.yaml"))
    s = run_scenario(scenario, "", None).summary
    (pair,) = s.pairs
    assert pair.min_3d_m < 1852.0
    (avoid,) = s.avoidance
    assert avoid.plans == 0
    # It still saw the threat coming.
    (det,) = s.detection
    assert det.first_alert_s is not None and det.warning_time_s is not None
    assert det.warning_time_s > 60.0


def test_a_second_conflict_after_the_rejoin_gets_a_second_avoidance(scenario_flight) -> None:
    s = scenario_flight("thesis/ch4_sequential.yaml").result.summary
    (avoid,) = s.avoidance
    phases = [p for p, _ in avoid.phases]
    # A, then back on the track, then C: the second avoidance starts after the rejoin.
    assert phases[:3] == ["avoid", "return", "resume"]
    assert "avoid" in phases[3:] and phases[-1] == "resume"
    assert avoid.details["avoidances"] == 2.0
    assert all(p.min_3d_m >= 1852.0 for p in s.pairs)
    (route,) = s.route
    assert abs(route.final_cross_track_m) < 200.0


def test_simultaneous_conflicts_are_avoided_in_one_manoeuvre(scenario_flight) -> None:
    s = scenario_flight("thesis/ch4_simultaneous.yaml").result.summary
    (avoid,) = s.avoidance
    assert [p for p, _ in avoid.phases][:3] == ["avoid", "return", "resume"]
    assert avoid.details["avoidances"] == 1.0
    # Both intruders kept beyond D_safe by the one turn; it turned back only once both were
    # clear (B2 crosses 20 s after A's closest approach).
    assert {p.b for p in s.pairs} == {"aircraft_a", "aircraft_b2"}
    assert all(p.min_3d_m >= 1852.0 for p in s.pairs)
    t_return = avoid.phase_start_s("return")
    assert t_return is not None
    assert t_return >= max(p.t_min_3d_s for p in s.pairs) - 1.0
