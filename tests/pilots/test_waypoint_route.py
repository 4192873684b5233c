"""A sense-and-avoid pilot's waypoint route, flown by real JSBSim (``route_dogleg``: the RCAM on
three legs, a 737 head-on on the first and another on the second).

Unavoided, the route is flown through every waypoint and costs nothing against itself, and
both intruders come within a few tens of metres. With each planner's section alone, the
ownship avoids each intruder, the avoidance begun on the leg it is on, hands back to the
waypoints after each (the pilot flies them again), reaches every waypoint in order and ends
on the last leg.
"""

import math
from pathlib import Path

import pytest

from harness.errors import ScenarioError
from harness.metrics.summary import RunSummary
from harness.replay.reader import RunLog, read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario_text
from harness.scenario.model import without_avoidance

SCENARIO = Path(__file__).parents[2] / "scenarios" / "encounters" / "route_dogleg.yaml"


def _fly(planner: str | None, tmp_path: Path) -> tuple[RunSummary, RunLog]:
    text = SCENARIO.read_text()
    if planner is not None:
        text = text.replace("planner: {type: dgg}", f"planner: {{type: {planner}}}")
    scenario = load_scenario_text(text, SCENARIO.name)
    if planner is None:
        scenario = without_avoidance(scenario)
    log = tmp_path / "run.mcap"
    result = run_scenario(scenario, text, log)
    return result.summary, read_log(log)


def _ownship_events(log: RunLog) -> list[tuple[str, int, str]]:
    """(kind, index, detail) of the ownship's ``/events``, in order."""
    own = [e for e in log.events if e.get("aircraft") == "ownship"]
    return [(e["kind"], e["index"], e["detail"]) for e in own]


def test_unavoided_the_route_is_flown_and_costs_nothing_against_itself(tmp_path: Path) -> None:
    summary, log = _fly(None, tmp_path)
    assert summary.stop_reason.value == "completed"
    # Both encounters are real: each intruder comes within a few tens of metres.
    assert max(p.min_3d_m for p in summary.pairs) < 200.0
    events = _ownship_events(log)
    assert [i for k, i, _ in events if k == "waypoint"] == [1, 2, 3]
    assert [k for k, _, _ in events if k == "route"] == ["route"]  # flown once, from the start
    (route,) = summary.route
    # Measured against the route as the pilot flies it (fly-by corners), not its legs.
    assert abs(route.extra_path_m) < 200.0
    assert abs(route.max_cross_track_m) < 250.0
    assert abs(route.final_cross_track_m) < 100.0
    assert abs(math.degrees(route.final_heading_error_rad)) < 2.0


@pytest.mark.parametrize("planner", ["dgg", "bbo", "mdp", "mdp3d", "bands"])
def test_each_avoidance_hands_back_to_the_waypoints(planner: str, tmp_path: Path) -> None:
    summary, log = _fly(planner, tmp_path)
    assert summary.stop_reason.value == "completed"
    assert not any(p.nmac for p in summary.pairs)
    assert min(p.min_3d_m for p in summary.pairs) > 350.0  # unavoided: 6 m and 88 m
    events = _ownship_events(log)
    kinds = [k for k, _, _ in events]
    assert [i for k, i, _ in events if k == "waypoint"] == [1, 2, 3]
    # The route from the start, then after each of the two avoidances: route, avoid, route,
    # avoid, route (with the planner's other phases between).
    decisions = [k for k in kinds if k in ("route", "avoid")]
    collapsed = [k for j, k in enumerate(decisions) if j == 0 or decisions[j - 1] != k]
    assert collapsed == ["route", "avoid", "route", "avoid", "route"], kinds
    handed = [d for k, _, d in events if k == "route"][1:]
    assert all(d.startswith(f"{planner} handed back") for d in handed)
    if planner == "bands":  # the second avoidance leaves the second leg's course, 60°
        avoids = [d for k, _, d in events if k == "avoid"]
        assert avoids[-1].startswith("route 60.0° in a band"), avoids
    (route,) = summary.route
    assert abs(math.degrees(route.final_heading_error_rad)) < 10.0
    assert abs(route.final_cross_track_m) < 1500.0
    assert route.extra_path_m > 0.0  # every avoidance costs path


def test_the_pilot_takes_commands_or_waypoints_not_both() -> None:
    text = SCENARIO.read_text().replace(
        "      waypoints:\n",
        "      commands:\n        - {at_s: 10, heading_deg: 20}\n      waypoints:\n",
    )
    with pytest.raises(ScenarioError, match="commands or as waypoints, not both"):
        load_scenario_text(text, SCENARIO.name)


def test_a_waypoint_with_a_scripted_pilots_field_is_refused() -> None:
    text = SCENARIO.read_text().replace(
        "        - enu_m: [0, 36000]\n", "        - {enu_m: [0, 36000], turn_rate_dps: 3}\n"
    )
    with pytest.raises(ScenarioError, match="turn_rate_dps"):
        load_scenario_text(text, SCENARIO.name)
