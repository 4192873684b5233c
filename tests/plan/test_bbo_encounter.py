"""``planner: {type: bbo}`` alone in chapter 4's encounter class (the RCAM at 150 m/s
against a 737, real JSBSim): without avoidance the pair loses D_safe; the BBO route mode
keeps it, hands back to the route and replans only when the conflicts change."""

from dataclasses import dataclass
from typing import Any

import pytest

import harness.plan.bbo as bbo_package
from harness.campaign.generator import build_scenario
from harness.campaign.spec import GeneratorSource
from harness.metrics.summary import RunSummary
from harness.plan.base import PlannerContext
from harness.plan.bbo.encounter import RoutePlanner
from harness.run.runner import run_scenario
from harness.scenario import load_scenario_text
from harness.scenario.model import without_avoidance

_SRC = GeneratorSource(type="generator")
# ch4_geometry.yaml's encounter class with the generator's defaults for the rest.
BASE: dict[str, Any] = {
    "ownship.model": "rcam", "ownship.speed_mps": 150.0, "ownship.altitude_m": 3000.0,
    "ownship.heading_deg": 161.0, "ownship.pilot": _SRC.ownship.pilot,
    "intruder.model": "737", "intruder.speed_mps": 150.0, "intruder.speed_change_mps": 0.0,
    "intruder.speed_change_range_m": 14000.0, "intruder.speed_change_accel_mps2": 1.0,
    "vertical_miss_m": 0.0, "time_to_cpa_s": 117.0, "after_cpa_s": 100.0,
    "detect": _SRC.detect, "link": _SRC.link, "rates": _SRC.rates,
}  # fmt: skip
D_SAFE_M = float(_SRC.detect["d_safe_m"])
ENCOUNTERS = {
    "head_on": {"relative_heading_deg": 180.0, "horizontal_miss_m": 0.0},
    "crossing": {"relative_heading_deg": 90.0, "horizontal_miss_m": 0.0},
    "converging": {"relative_heading_deg": 135.0, "horizontal_miss_m": 500.0},
}
MAX_FINAL_CROSS_TRACK_M = 200.0  # as chapter 4's scenarios expect of DGG


@dataclass(frozen=True)
class Flown:
    none: RunSummary
    bbo: RunSummary
    planner: RoutePlanner


def _fly(name: str) -> Flown:
    p = {**BASE, **ENCOUNTERS[name]}
    text = build_scenario(p, name, {"type": "bbo"})
    scenario = load_scenario_text(text, f"{name}.yaml")
    none = run_scenario(without_avoidance(scenario), text, None).summary
    planners: list[RoutePlanner] = []
    build = bbo_package.build

    def keep(spec: Any, context: PlannerContext) -> Any:
        planner = build(spec, context)
        assert isinstance(planner, RoutePlanner)
        planners.append(planner)
        return planner

    with pytest.MonkeyPatch.context() as patch:  # the builder its entry names, kept
        patch.setattr(bbo_package, "build", keep)
        bbo = run_scenario(scenario, text, None).summary
    (planner,) = planners
    return Flown(none, bbo, planner)


@pytest.fixture(scope="module", params=sorted(ENCOUNTERS))
def flown(request: pytest.FixtureRequest) -> Flown:
    return _fly(request.param)


def test_bbo_alone_keeps_d_safe_where_no_avoidance_loses_it(flown: Flown) -> None:
    (none,) = flown.none.pairs
    (bbo,) = flown.bbo.pairs
    assert none.min_3d_m < D_SAFE_M
    assert bbo.min_3d_m >= D_SAFE_M
    assert not bbo.lowc  # DO-365 well clear too
    (avoid,) = flown.bbo.avoidance
    assert avoid.planner == "bbo" and avoid.phases[0][0] == "avoid"


def test_bbo_hands_back_to_the_route(flown: Flown) -> None:
    (avoid,) = flown.bbo.avoidance
    assert avoid.phases[-1][0] == "return"
    (route,) = [r for r in flown.bbo.route if r.aircraft == "ownship"]
    assert abs(route.max_cross_track_m) > D_SAFE_M / 2  # it did leave the route
    assert abs(route.final_cross_track_m) <= MAX_FINAL_CROSS_TRACK_M


def test_bbo_replans_only_when_the_conflicts_change(flown: Flown) -> None:
    records = flown.planner.records
    avoiding = [r for r in records if r.icaos]
    # One path around the intruder (a replan at most, as the track firms up), one back.
    assert 1 <= len(avoiding) <= 2
    assert len(records) - len(avoiding) == 1 and not records[-1].icaos
    assert all(r.clean for r in records)
