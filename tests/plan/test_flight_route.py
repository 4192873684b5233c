"""The ownship's route: the pilot's waypoints as legs, the leg an avoidance begun now leaves,
and the route metrics' track through them."""

import math

import numpy as np
import pytest

from harness.metrics.route import RouteMonitor, RouteTrack
from harness.plan.route import FlightRoute, Route, route_of
from harness.world.state import AircraftState, Controls


def _state(e: float, n: float, course_deg: float = 0.0, t_s: float = 0.0) -> AircraftState:
    c = math.radians(course_deg)
    v = np.array([150.0 * math.sin(c), 150.0 * math.cos(c), 0.0])
    return AircraftState(
        t_s=t_s,
        pos_enu_m=np.array([e, n, 3000.0]),
        vel_enu_mps=v,
        lat_deg=45.5,
        lon_deg=-73.6,
        alt_msl_m=3000.0,
        roll_rad=0.0,
        pitch_rad=0.0,
        heading_rad=c,
        rates_radps=np.zeros(3),
        airspeed_mps=150.0,
        alpha_rad=0.0,
        beta_rad=0.0,
        controls=Controls(0.0, 0.0, 0.0, (0.5,)),
    )


def _dogleg() -> FlightRoute:
    # North 10 km, then north-east 10 km, then east 10 km (climbing to 3500 m on the last).
    pts = np.array([[0.0, 0.0], [0.0, 10000.0], [7071.1, 17071.1], [17071.1, 17071.1]])
    return FlightRoute(pts, np.array([3000.0, 3000.0, 3000.0, 3500.0]))


def test_a_leg_is_its_course_its_first_point_and_the_altitude_it_flies_to() -> None:
    route = _dogleg()
    assert route.legs == 3
    first, second, third = (route.leg(i) for i in range(3))
    assert math.degrees(first.course_rad) == pytest.approx(0.0, abs=1e-9)
    assert math.degrees(second.course_rad) == pytest.approx(45.0, abs=1e-3)
    assert math.degrees(third.course_rad) == pytest.approx(90.0, abs=1e-9)
    assert third.origin_en_m == pytest.approx([7071.1, 17071.1])
    assert third.altitude_m == 3500.0


def test_an_avoidance_leaves_the_active_leg_or_without_waypoints_the_present_track() -> None:
    route = _dogleg()
    route.leg_index = 1
    own = _state(3000.0, 11000.0, course_deg=80.0)  # off the leg, on another course
    assert math.degrees(route_of(route, own).course_rad) == pytest.approx(45.0, abs=1e-3)
    assert math.degrees(route_of(None, own).course_rad) == pytest.approx(80.0)
    # Its line is the leg's: 3 km east of the first leg's line is 1.41 km right of the second's.
    assert route_of(route, own).cross_track_m(own) == pytest.approx(1000.0 * math.sqrt(2.0))
    assert Route.of(own).cross_track_m(own) == pytest.approx(0.0, abs=1e-9)


def test_catching_up_passes_the_legs_whose_end_is_behind_but_never_the_last() -> None:
    route = _dogleg()
    # Past the first leg's end and the second's (an avoidance carried it on): on the third.
    assert route.catch_up(_state(9000.0, 18000.0, 90.0), reach_m=50.0) == [1, 2]
    assert route.leg_index == 2
    assert route.catch_up(_state(40000.0, 17071.1, 90.0), reach_m=50.0) == []
    waypoints, altitudes = route.ahead()
    assert waypoints == pytest.approx(np.array([[17071.1, 17071.1]]))
    assert altitudes.tolist() == [3500.0]


def test_a_route_needs_a_waypoint_and_an_altitude_for_each_point() -> None:
    with pytest.raises(ValueError, match="K >= 1"):
        FlightRoute(np.zeros((1, 2)), np.zeros(1))
    with pytest.raises(ValueError, match="altitudes"):
        FlightRoute(np.zeros((3, 2)), np.zeros(2))


def test_the_route_metrics_measure_against_the_track_and_its_altitudes() -> None:
    # An L-shaped track: north 10 km, then east; the altitude climbs 100 m along the second.
    track = RouteTrack(
        np.array([[0.0, 0.0], [0.0, 10000.0], [10000.0, 10000.0]]),
        np.array([0.0, 10000.0, 20000.0]),
        np.array([3000.0, 3000.0, 3100.0]),
    )
    monitor = RouteMonitor("own", _state(0.0, 0.0), track)
    # Along the first leg, 200 m right of it; then on the second, 300 m left of it.
    monitor.update(_state(200.0, 5000.0, 0.0, 1.0))
    monitor.update(_state(5000.0, 10300.0, 90.0, 2.0))
    s = monitor.summary()
    assert s.final_cross_track_m == pytest.approx(-300.0)
    assert s.max_cross_track_m == pytest.approx(-300.0)
    assert math.degrees(s.final_heading_error_rad) == pytest.approx(0.0, abs=1e-6)
    # The climbing leg's altitude at 15 km of progress is 3050 m: 50 m above the ownship.
    assert s.max_altitude_change_m == pytest.approx(50.0)
    # Path flown less progress made good along the track (15 km).
    flown = math.hypot(200.0, 5000.0) + math.hypot(4800.0, 5300.0)
    assert s.extra_path_m == pytest.approx(flown - 15000.0)
