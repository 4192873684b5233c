"""Chapter 5 end to end: the BBO planner avoids on the landing approach, keeps its separations,
goes around and lands; the same seed plans the same paths."""

from pathlib import Path

import pytest

from harness.metrics.expect import check_expectations
from harness.metrics.summary import StopReason
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario

NAME = "thesis/ch5_bbo_landing.yaml"
SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / NAME


@pytest.fixture
def flown(scenario_flight):
    flight = scenario_flight(NAME, log=True)
    assert flight.result.log_path is not None
    return flight.scenario, flight.result.summary, read_log(flight.result.log_path).events


def test_the_planner_avoids_then_goes_around(flown) -> None:
    _, summary, events = flown
    (avoid,) = summary.avoidance
    assert avoid.planner == "bbo"
    phases = [p for p, _ in avoid.phases]
    assert phases[0] == "avoid" and phases[-1] == "go_around"
    # No avoidance before x ≈ 14 km (162 s at 80 m/s from x = 1 km).
    assert avoid.phases[0][1] > 150.0
    assert avoid.details["go_arounds"] == 1.0
    # Every BBO plan of a static problem is within 1 % of the DP optimum.
    gap = avoid.details["gap_percent"]
    assert gap is not None and gap < 1.0
    own = [(e["kind"], e["index"]) for e in events if e["aircraft"] == "rcam"]
    assert ("circuit", 0) in own and ("approach", 1) in own


def test_separations_kept_and_the_second_approach_lands(flown) -> None:
    scenario, summary, _ = flown
    assert summary.stop_reason == StopReason.LANDED
    assert summary.landing is not None and summary.landing.runway == "09"
    assert all(p.min_3d_m >= scenario.detect.d_safe_m for p in summary.pairs)
    assert scenario.expect is not None
    failed = [
        c.name
        for c in check_expectations(summary, scenario.expect, scenario.detect.d_safe_m)
        if not c.passed
    ]
    assert failed == []


def _plan_events(tmp: Path, name: str) -> list[tuple[float, str, str]]:
    scenario = load_scenario(SCENARIO).model_copy(update={"duration_s": 175.0, "expect": None})
    result = run_scenario(scenario, SCENARIO.read_text(), tmp / f"{name}.mcap")
    assert result.log_path is not None
    return [
        (e["t_s"], e["kind"], e["detail"])
        for e in read_log(result.log_path).events
        if e["kind"] in ("avoid", "go_around")
    ]


def test_the_same_seed_plans_the_same_paths(tmp_path: Path) -> None:
    first = _plan_events(tmp_path, "a")
    assert first and first[0][1] == "avoid"
    assert _plan_events(tmp_path, "b") == first
