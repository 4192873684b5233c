"""The route's cost of a manoeuvre: extra path, heading and altitude change, time off it."""

import math

import numpy as np
import pytest

from harness.metrics.route import RouteMonitor
from harness.world.state import kinematic_state


def _fly(legs: list[tuple[float, float, float]], dt: float = 0.1):
    """States along legs of (heading [deg], speed [m/s], duration [s]) from the origin."""
    pos, t, out = np.array([0.0, 0.0, 1000.0]), 0.0, []
    for heading_deg, speed, duration in legs:
        h = math.radians(heading_deg)
        vel = np.array([speed * math.sin(h), speed * math.cos(h), 0.0])
        for _ in range(round(duration / dt)):
            out.append(kinematic_state(t, pos.copy(), vel, heading_rad=h, alt_msl_m=pos[2]))
            pos, t = pos + vel * dt, t + dt
    return out


def test_a_45_degree_dogleg_costs_its_extra_path_and_time_off_route() -> None:
    states = _fly([(0, 100, 10), (45, 100, 10), (-45, 100, 10), (0, 100, 10)])
    monitor = RouteMonitor("own", states[0])
    for s in states[1:]:
        monitor.update(s)
    r = monitor.summary()
    # 2 legs of 1000 m at 45° make good 2 × 707 m along the track: 586 m of extra path.
    assert r.extra_path_m == pytest.approx(2000.0 - 2000.0 * math.cos(math.pi / 4), abs=15.0)
    assert math.degrees(r.max_heading_change_rad) == pytest.approx(45.0, abs=1e-6)
    assert r.max_cross_track_m == pytest.approx(707.1, abs=10.0)
    assert r.max_altitude_change_m == 0.0
    # Beyond 100 m of the line from 1.41 s into the first 45° leg until 1.41 s before its end.
    assert r.time_off_route_s == pytest.approx(20.0 - 2 * 100.0 / 70.71, abs=0.25)


def test_a_straight_flight_costs_nothing() -> None:
    states = _fly([(30, 150, 60)])
    monitor = RouteMonitor("own", states[0])
    for s in states[1:]:
        monitor.update(s)
    r = monitor.summary()
    assert abs(r.extra_path_m) < 1e-6 and r.time_off_route_s == 0.0
    assert r.max_heading_change_rad == 0.0
