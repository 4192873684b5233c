"""The grid-MDP planners with their section alone in chapter 4's encounter class (the RCAM at
150 m/s against a 737, real JSBSim): without avoidance the pair comes within d_safe; with
``{type: mdp}`` or ``{type: mdp3d}`` alone it keeps d_safe, re-plans only a few times
(when the conflict set changes) and hands back to the route (the 3-D planner ends on it)."""

import math

import pytest

from harness.campaign.mdp_encounters import Encounter, fly_encounter

D_SAFE_M = 1852.0  # the generator's detect.d_safe_m
AFTER_CPA_S = 200.0  # [s] long enough for the return to the route to end
ENCOUNTERS = [
    Encounter(180.0, 0.0),  # head-on
    Encounter(180.0, 1500.0, 20.0),  # offset head-on, the intruder speeding up at 14 km
    Encounter(90.0, 0.0),  # crossing at right angles from the left
]


@pytest.mark.parametrize("encounter", ENCOUNTERS, ids=["head-on", "offset-faster", "crossing"])
def test_without_avoidance_the_pair_comes_within_d_safe(encounter: Encounter) -> None:
    summary = fly_encounter(encounter, None).summary
    assert min(p.min_3d_m for p in summary.pairs) < D_SAFE_M


@pytest.mark.parametrize("planner", ["mdp", "mdp3d"])
@pytest.mark.parametrize("encounter", ENCOUNTERS, ids=["head-on", "offset-faster", "crossing"])
def test_the_section_alone_keeps_d_safe_and_hands_back_to_the_route(
    planner: str, encounter: Encounter
) -> None:
    result = fly_encounter(encounter, {"type": planner}, AFTER_CPA_S)
    summary = result.summary
    assert summary.stop_reason.value == "completed"
    assert min(p.min_3d_m for p in summary.pairs) >= D_SAFE_M
    (avoid,) = summary.avoidance
    assert avoid.planner == planner
    phases = [p for p, _ in avoid.phases]
    # The first plan, a re-plan or two, the return, and the route held past its goal.
    assert phases[0] == "avoid" and phases[-2:] == ["rejoin", "cruise"], phases
    assert 3 <= avoid.plans <= 6
    # Back on the route's line and course.
    (route,) = summary.route
    assert abs(route.final_cross_track_m) < 300.0
    assert abs(math.degrees(route.final_heading_error_rad)) < 5.0
