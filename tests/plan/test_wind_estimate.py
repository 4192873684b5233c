"""The planners' wind: the DGG plans a course over ground and flies it with the crab angle of
the steady wind, not of the gust of the instant."""

import math

import numpy as np
import pytest

from harness.plan.dgg.geometry import predicted_miss_m, rate_limited_course, wind_correction_rad
from harness.plan.dgg.wind import WindEstimator
from harness.tracks.track import Track
from harness.world.state import AircraftState, kinematic_state


def _own(t_s: float, wind_en: tuple[float, float]) -> AircraftState:
    # 150 m/s through the air heading north; the ground velocity carries the wind.
    air = np.array([0.0, 150.0, 0.0])
    wind = np.array([*wind_en, 0.0])
    return kinematic_state(
        t_s, [0.0, 0.0, 3000.0], air + wind, heading_rad=0.0, airspeed_mps=150.0, wind_enu_mps=wind
    )


def test_the_wind_estimate_averages_out_gusts_and_follows_a_steady_wind() -> None:
    est = WindEstimator()
    rng = np.random.default_rng(1)
    for k in range(3000):  # 300 s at 10 Hz: 10 m/s from the west, gusts of 3 m/s
        gust = rng.normal(0.0, 3.0, 2)
        est.update(_own(0.1 * k, (10.0 + gust[0], gust[1])))
    out = est.update(_own(300.0, (10.0, 0.0)))
    assert out.wind_mps[:2] == pytest.approx([10.0, 0.0], abs=0.5)
    # The course of the low-passed ground velocity: atan(10/150) east of north.
    assert math.degrees(est.course_rad) == pytest.approx(math.degrees(math.atan2(10, 150)), abs=0.5)


def test_the_crab_angle_is_zero_in_calm_air_and_into_the_wind_across_it() -> None:
    calm = _own(0.0, (0.0, 0.0))
    assert wind_correction_rad(0.0, calm) == 0.0
    windy = _own(0.0, (10.0, 0.0))  # from the west: hold north with the nose left
    assert math.degrees(wind_correction_rad(0.0, windy)) == pytest.approx(
        -math.degrees(math.asin(10.0 / 150.0)), abs=1e-9
    )


def test_the_predicted_miss_drifts_with_the_wind() -> None:
    # An intruder parked 3 km ahead, 500 m east of the track: in calm air the ownship
    # passes it 500 m away; a 10 m/s wind from the west for the 20 s to it drifts the
    # ownship 200 m towards it.
    track = Track(0xA, "", 0.0, np.array([500.0, 3000.0, 3000.0]), np.zeros(3), np.eye(6), 0.0, 1)
    calm, windy = _own(0.0, (0.0, 0.0)), _own(0.0, (10.0, 0.0))
    miss_calm = predicted_miss_m(calm, track, rate_limited_course(calm, 0.0, 0.03), 40.0)
    miss_windy = predicted_miss_m(windy, track, rate_limited_course(windy, 0.0, 0.03), 40.0)
    assert miss_calm == pytest.approx(500.0, abs=1.0)
    assert miss_windy == pytest.approx(300.0, abs=5.0)
