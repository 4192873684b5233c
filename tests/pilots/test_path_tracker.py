"""The path tracker on chapter 6.1's crossing, in JSBSim: the MDP's paths flown inside the
thesis's bands, where the fly-by follower is not; a tracked path needs the energy controller."""

import math
from pathlib import Path

import pytest

from harness.errors import ScenarioError
from harness.pilots.path_tracker import TrackGains
from harness.run.runner import Flight
from harness.scenario.loader import load_scenario, read_scenario_text
from harness.scenario.model import PathTrackSpec

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "thesis" / "ch6_mdp2d.yaml"
FOLLOWING = "aircraft.0.pilot.path_following"


def _fly(*overrides: str) -> Flight:
    flight = Flight(load_scenario(SCENARIO, overrides), read_scenario_text(SCENARIO), None)
    ticks = flight.ticks()
    with pytest.raises(StopIteration):
        while True:
            next(ticks)
    return flight


@pytest.fixture(scope="module")
def flights() -> dict[str, Flight]:
    return {mode: _fly(f"{FOLLOWING}={mode}") for mode in ("track", "fly_by")}


def test_tracked_paths_stay_inside_the_thesis_bands(flights: dict[str, Flight]) -> None:
    follower = flights["track"].pilots["uav"].follower  # type: ignore[attr-defined]
    lenient = follower.errors.summary("uav")
    strict = follower.timed_errors.summary("uav")
    # The thesis's Figs. 6.5-6.6: x within ±0.35 m 89 % of the time, y within ±0.8 m 85 %;
    # the scenario seed is held to them in both readings (the strict one against the timed
    # trajectory, never reset), its peaks to the thesis's 0.55 and 1.3 m.
    for s in (lenient, strict.xy):
        assert s.x_within_fraction >= 0.89 and s.y_within_fraction >= 0.85
        assert s.x_peak_m <= 0.55 and s.y_peak_m <= 1.3
    assert strict.plans >= 3  # replans spliced in, the error carried across them


def test_the_fly_by_follower_is_far_looser(flights: dict[str, Flight]) -> None:
    follower = flights["fly_by"].pilots["uav"].follower  # type: ignore[attr-defined]
    strict = follower.timed_errors.summary("uav")
    assert strict.xy.x_within_fraction < 0.5 and strict.xy.x_peak_m > 2.0


def test_tracking_reaches_the_goal_without_saturating_a_control(flights: dict[str, Flight]) -> None:
    pilot = flights["track"].pilots["uav"]
    assert pilot.planner.summary()["goal_reached_s"] is not None  # type: ignore[attr-defined]
    monitor = pilot.inner.pilot.monitor.summary()  # type: ignore[attr-defined]
    assert monitor.saturated_fraction == 0.0


def test_in_a_wind_the_tracked_path_stays_inside_the_bands() -> None:
    # A 4 m/s wind from 300° (a fifth of the airspeed, across the diagonal): the crab angle,
    # and the airspeed change that holds the ground speed as the course turns.
    flight = _fly(f"{FOLLOWING}=track", "atmosphere={wind: {from_deg: 300, speed_mps: 4}}")
    follower = flight.pilots["uav"].follower  # type: ignore[attr-defined]
    lenient = follower.errors.summary("uav")
    assert lenient.x_within_fraction >= 0.89 and lenient.y_within_fraction >= 0.85
    assert follower.timed_errors.summary("uav").along_rms_m < 3.0


def test_a_tracked_path_needs_the_energy_controller() -> None:
    with pytest.raises(ScenarioError, match="path_following: track needs controller: energy"):
        load_scenario(SCENARIO, [f"{FOLLOWING}=track", "aircraft.0.pilot.controller=autopilot"])


def test_the_scenario_defaults_are_the_trackers() -> None:
    spec, gains = PathTrackSpec(), TrackGains()
    assert spec.cross_track_per_s == gains.cross_track_per_s
    assert spec.cross_track_integral_per_s2 == gains.cross_track_integral_per_s2
    assert spec.along_track_per_s == gains.along_track_per_s
    assert spec.along_track_integral_per_s2 == gains.along_track_integral_per_s2
    assert math.radians(spec.max_correction_deg) == gains.max_correction_rad
    assert spec.max_speed_change_mps == gains.max_speed_change_mps
    assert spec.filter_rad_per_s == gains.filter_radps
