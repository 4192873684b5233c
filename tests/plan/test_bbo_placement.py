"""The route-mode BBO problem is placed from the ownship and the encounter: its range covers
the predicted conflicts, its turns and bounds come from the turn radius, explicit fields
override, and the path found keeps clear of the moving intruder with flyable turns."""

import math

import numpy as np
import pytest

from harness.detect.conflicts import Detector, DetectorConfig
from harness.plan.bbo.placement import (
    SMOOTH_FACTOR,
    ZONE_MARGIN,
    Performance,
    Threat,
    place_problem,
)
from harness.plan.bbo.route_search import heading_change_rad, search_route
from harness.plan.bbo.spec import BboSpec
from harness.plan.route import Route
from harness.tracks.track import Track
from harness.units import G_MPS2
from harness.world.state import AircraftState, kinematic_state

D_SAFE_M = 1852.0
RCAM = Performance(math.radians(25.0), math.radians(2.0))


def encounter(
    speed: float, intruder_speed: float, rel_heading_deg: float, t_cpa: float, alt: float = 3000
) -> tuple[AircraftState, dict[int, Threat]]:
    """The ownship flying north from the origin; an intruder that meets it head-on or at
    an angle at (0, speed · t_cpa) after ``t_cpa`` [s]."""
    own = kinematic_state(0.0, [0.0, 0.0, alt], [0.0, speed, 0.0])
    h = math.radians(rel_heading_deg)
    vel = intruder_speed * np.array([math.sin(h), math.cos(h), 0.0])
    meet = np.array([0.0, speed * t_cpa, alt])
    track = Track(0xA0000A, "B737", 0.0, meet - vel * t_cpa, vel, np.eye(6), 0.0, 50)
    detector = Detector(DetectorConfig(d_safe_m=D_SAFE_M, p_na=0.1, lookahead_s=120.0))
    (conflict,) = detector.detect(own, [track])
    return own, {track.icao: Threat(track, conflict)}


@pytest.mark.parametrize("rel_heading_deg", [180.0, 90.0, 135.0])
def test_the_range_covers_the_conflicts_and_the_bounds_come_from_the_turn_radius(
    rel_heading_deg: float,
) -> None:
    own, threats = encounter(150.0, 150.0, rel_heading_deg, 100.0)
    p = place_problem(own, Route.of(own), threats, D_SAFE_M, BboSpec(), RCAM, "horizontal")
    radius = max(150.0**2 / (G_MPS2 * math.tan(math.radians(25.0))), 150.0 / math.radians(2))
    assert p.turn_radius_m == pytest.approx(radius)
    # The meeting point is 15 km ahead; the path ends past it by the zone and two radii.
    assert p.conflict_along_m >= 15000.0 - 1.0
    assert p.range_m == pytest.approx(p.conflict_along_m + p.zone_radius_m + 2 * radius)
    assert p.zone_radius_m == pytest.approx(ZONE_MARGIN * D_SAFE_M)
    spacing = np.diff(p.stations_m[:-1])
    assert np.allclose(spacing, spacing[0]) and spacing[0] <= radius
    assert p.max_turn_rad == pytest.approx(2 * math.atan(spacing[0] / (2 * SMOOTH_FACTOR * radius)))
    assert p.upper_m == pytest.approx(2 * p.zone_radius_m + radius) and p.lower_m == -p.upper_m
    # The intruder's zone moves with its track, from where it is now.
    (centre,) = p.centres_m
    assert centre[1] == pytest.approx(threats[0xA0000A].track.pos_enu_m[0])


def test_a_slow_ownship_gets_a_problem_of_its_own_size() -> None:
    # An Aerosonde-class UAV at 22 m/s against a 40 m/s intruder, D_safe 150 m.
    own, threats = encounter(22.0, 40.0, 180.0, 60.0, alt=300.0)
    p = place_problem(own, Route.of(own), threats, 150.0, BboSpec(), Performance(), "horizontal")
    assert p.turn_radius_m == pytest.approx(22.0**2 / (G_MPS2 * math.tan(math.radians(25))))
    assert p.conflict_along_m == pytest.approx(22.0 * 60.0, rel=0.01)
    assert p.range_m < 3000.0 and 5 <= p.waypoints <= 20
    assert p.zone_radius_m == pytest.approx(ZONE_MARGIN * 150.0)


def test_explicit_fields_override_the_derived_sizes() -> None:
    own, threats = encounter(150.0, 150.0, 180.0, 100.0)
    spec = BboSpec(range_m=30000.0, waypoints=11, zone_radius_m=2000.0, height_m=5000.0)
    p = place_problem(own, Route.of(own), threats, D_SAFE_M, spec, RCAM, "horizontal")
    assert p.range_m == 30000.0 and p.waypoints == 11
    assert p.zone_radius_m == 2000.0 and p.upper_m == 5000.0


def test_the_vertical_plane_is_bounded_by_the_climb_limit() -> None:
    own, threats = encounter(150.0, 150.0, 180.0, 100.0)
    perf = Performance(math.radians(25), math.radians(2), math.radians(-25), math.radians(30))
    p = place_problem(own, Route.of(own), threats, D_SAFE_M, BboSpec(), perf, "vertical")
    assert p.angle_max_rad == pytest.approx(math.radians(6.0))
    assert p.angle_min_rad == pytest.approx(-math.radians(6.0))
    assert p.upper_m == pytest.approx(0.5 * p.range_m * math.tan(math.radians(6.0)))


@pytest.mark.parametrize("rel_heading_deg", [180.0, 90.0])
def test_the_path_found_clears_the_moving_intruder_with_flyable_turns(
    rel_heading_deg: float,
) -> None:
    own, threats = encounter(150.0, 150.0, rel_heading_deg, 100.0)
    p = place_problem(own, Route.of(own), threats, D_SAFE_M, BboSpec(), RCAM, "horizontal")
    found = search_route(p, BboSpec(), np.random.default_rng(3))
    assert found.clean
    turns = heading_change_rad(p, found.offsets_m)
    assert np.all(np.abs(turns) <= p.max_turn_rad + 1e-9)
    # Fly the planned polyline at the ground speed and sample the distance to the intruder.
    q = p.offsets_m(found.offsets_m)
    pts = np.column_stack([p.stations_m, q])
    seg = np.hypot(*np.diff(pts, axis=0).T)
    t_nodes = np.concatenate([[0.0], np.cumsum(seg) / p.ground_speed_mps])
    t = np.linspace(0.0, t_nodes[-1], 4000)
    path = np.column_stack([np.interp(t, t_nodes, pts[:, 0]), np.interp(t, t_nodes, pts[:, 1])])
    intruder = p.centres_m[0, :2] + t[:, None] * p.velocities_mps[0, :2]
    assert float(np.min(np.hypot(*(path - intruder).T))) >= p.zone_radius_m - 1.0
    # Straight on the route would have met it.
    straight = np.column_stack([t * p.ground_speed_mps, np.zeros_like(t)])
    assert float(np.min(np.hypot(*(straight - intruder).T))) < D_SAFE_M
