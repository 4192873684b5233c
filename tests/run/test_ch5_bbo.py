"""Chapter 5 end to end: the BBO planner avoids each of the three intruders on the landing
approach with a path of its own, keeps its separations, goes around after the last and lands;
the same seed plans the same paths."""

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import harness.plan.bbo as bbo_package
from harness.metrics.expect import check_expectations
from harness.metrics.summary import StopReason
from harness.plan.base import PlannerContext
from harness.plan.bbo.path import PathProblem, path_cost
from harness.plan.bbo.planner import BboPlanner, PlanRecord
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario
from harness.scenario.model import Role

NAME = "thesis/ch5_bbo_landing.yaml"
SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / NAME
# Past the third crossing (312.8 s) and the go-around after it.
AVOIDANCE_S = 330.0


@pytest.fixture
def flown(scenario_flight):
    flight = scenario_flight(NAME, log=True)
    assert flight.result.log_path is not None
    return flight.scenario, flight.result.summary, read_log(flight.result.log_path).events


def _avoidance(tmp: Path, name: str) -> tuple[list[tuple[float, str, str]], list[PlanRecord]]:
    """The planner's events and records over the avoidances (the run cut after them)."""
    planners: list[BboPlanner] = []
    build = bbo_package.build

    def keep(spec: Any, context: PlannerContext) -> Any:
        planner = build(spec, context)
        assert isinstance(planner, BboPlanner)
        planners.append(planner)
        return planner

    scenario = load_scenario(SCENARIO).model_copy(
        update={"duration_s": AVOIDANCE_S, "expect": None}
    )
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(bbo_package, "build", keep)  # the builder its entry names, kept
        result = run_scenario(scenario, SCENARIO.read_text(), tmp / f"{name}.mcap")
    assert result.log_path is not None
    events = [
        (e["t_s"], e["kind"], e["detail"])
        for e in read_log(result.log_path).events
        if e["kind"] in ("avoid", "go_around")
    ]
    (planner,) = planners
    return events, planner.records


@pytest.fixture(scope="module")
def avoidance(tmp_path_factory: pytest.TempPathFactory):
    return _avoidance(tmp_path_factory.mktemp("ch5"), "a")


def test_the_planner_avoids_then_goes_around(flown) -> None:
    _, summary, events = flown
    (avoid,) = summary.avoidance
    assert avoid.planner == "bbo"
    phases = [p for p, _ in avoid.phases]
    assert phases[0] == "avoid" and phases[-1] == "go_around"
    assert phases.count("go_around") == 1
    # No avoidance before x ≈ 14 km (162 s at 80 m/s from x = 1 km).
    assert avoid.phases[0][1] > 150.0
    assert avoid.details["go_arounds"] == 1.0
    # Every BBO plan of a static problem is within 1 % of the DP optimum.
    gap = avoid.details["gap_percent"]
    assert gap is not None and gap < 1.0
    own = [(e["kind"], e["index"]) for e in events if e["aircraft"] == "rcam"]
    assert ("circuit", 0) in own and ("approach", 1) in own


def _clears(problem: PathProblem, altitudes_m: np.ndarray, zone: int) -> bool:
    """The planned path crosses no part of zone ``zone`` (its cost is its length)."""
    alone = replace(
        problem, conflicts_m=problem.conflicts_m[zone : zone + 1], intruder_vel_mps=None
    )
    free = replace(problem, conflicts_m=np.zeros((0, 2)), intruder_vel_mps=None)
    inner = altitudes_m[None, 1:-1]
    return bool(path_cost(alone, inner)[0] == pytest.approx(path_cost(free, inner)[0]))


def test_each_intruder_is_avoided_by_a_plan_of_its_own(avoidance) -> None:
    events, records = avoidance
    scenario = load_scenario(SCENARIO)
    intruders = [a.icao for a in scenario.aircraft if a.role == Role.INTRUDER]
    # The plan that first holds an intruder's zone is that intruder's avoidance plan.
    first: dict[int, PlanRecord] = {}
    for r in records:
        for icao in r.icaos:
            first.setdefault(icao, r)
    assert sorted(first) == sorted(intruders)
    # One new intruder per avoidance plan, in the order they cross: three plans, three zones.
    starts = sorted(first.values(), key=lambda r: r.t_s)
    assert [r.icaos for r in starts] == [(i,) for i in intruders]
    for icao, record in first.items():
        zone = record.icaos.index(icao)
        assert _clears(record.problem, record.altitudes_m, zone), f"{icao:06X}"
        # Met on the descent: the zone is below the altitude the plan started from.
        assert record.problem.conflicts_m[zone, 1] < record.problem.start_alt_m
    # Between them, the returns to the descent profile; the go-around only after the last.
    # (The planner's go-around plan and the approach guidance's go-around: one instant.)
    go_arounds = {t for t, k, _ in events if k == "go_around"}
    assert len(go_arounds) == 1 and events[-1][1] == "go_around"
    (go_around_s,) = go_arounds
    assert go_around_s > starts[-1].t_s
    returns = [r for r in records if not r.icaos]
    assert len(returns) == 2
    assert all(
        a.t_s < r.t_s < b.t_s for a, b, r in zip(starts[:-1], starts[1:], returns, strict=True)
    )


def test_separations_kept_and_the_second_approach_lands(flown) -> None:
    scenario, summary, _ = flown
    assert summary.stop_reason == StopReason.LANDED
    assert summary.landing is not None and summary.landing.runway == "09"
    assert len(summary.pairs) == 3
    assert all(p.min_3d_m >= scenario.detect.d_safe_m for p in summary.pairs)
    assert scenario.expect is not None
    failed = [
        c.name
        for c in check_expectations(summary, scenario.expect, scenario.detect.d_safe_m)
        if not c.passed
    ]
    assert failed == []


def test_the_same_seed_plans_the_same_paths(avoidance, tmp_path: Path) -> None:
    first, records = avoidance
    assert first and first[0][1] == "avoid"
    again, records_again = _avoidance(tmp_path, "b")
    assert again == first
    assert all(
        np.array_equal(a.altitudes_m, b.altitudes_m)
        for a, b in zip(records, records_again, strict=True)
    )
