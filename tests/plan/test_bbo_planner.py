"""The BBO planner on hand-made tracks: a path over the predicted conflict, replans, a
go-around once clear, and the same stream giving the same plans."""

import math

import numpy as np

from harness.detect.conflicts import Detector, DetectorConfig
from harness.plan.base import GoAround, PathTarget, Perception, Plan
from harness.plan.bbo import planner as bbo_planner
from harness.plan.bbo.path import path_cost
from harness.plan.bbo.planner import BboPlanner
from harness.plan.bbo.spec import BboSpec
from harness.tracks.track import Track
from harness.world.runway import Runway
from harness.world.state import AircraftState, kinematic_state

D_SAFE_M = 200.0
RUNWAY = Runway("09", (30000.0, 0.0), math.radians(90.0), 0.0, 3000.0, 45.0, 300.0)


def own_at(t: float, x: float, alt: float, climb: float = 0.0) -> AircraftState:
    """The ownship flying east at 80 m/s at ``alt`` (ENU up = altitude here)."""
    return kinematic_state(t, [x, 0.0, alt], [80.0, 0.0, climb])


def track(t: float, pos, vel, icao: int = 0xC17201) -> Track:
    return Track(icao, "C172", t, np.asarray(pos, float), np.asarray(vel, float),
                 np.eye(6), t, 50)  # fmt: skip


def perceive(own: AircraftState, *tracks: Track) -> Perception:
    detector = Detector(DetectorConfig(d_safe_m=D_SAFE_M, p_na=0.1, lookahead_s=120.0))
    return Perception(own.t_s, tracks, detector.detect(own, list(tracks)), D_SAFE_M)


def planner(seed: int = 1, **fields: object) -> BboPlanner:
    spec = BboSpec.model_validate({"type": "bbo", **fields}).landing()
    return BboPlanner(spec, np.random.default_rng(seed), RUNWAY)


def crossing(t: float, icao: int = 0xC17201) -> Track:
    """A Cessna flying north at 60 m/s and 700 m, crossing the ownship's track at x = 17000 m
    at t = 200 s (the ownship from x = 1000 m at 80 m/s)."""
    return track(t, [17000.0, -60.0 * (200.0 - t), 700.0], [0.0, 60.0, 0.0], icao)


def path_points(plan: Plan) -> np.ndarray:
    """(east, north, altitude MSL) of a plan's waypoints [m], shape (K, 3)."""
    assert isinstance(plan.target, PathTarget)
    assert plan.target.altitudes_msl_m is not None  # planned in altitude, flown as altitude
    return np.column_stack([plan.target.waypoints_enu_m, plan.target.altitudes_msl_m])


def path_alt_at(plan: Plan, x_m: float) -> float:
    wp = path_points(plan)
    return float(np.interp(x_m, wp[:, 0], wp[:, 2]))


def test_a_path_over_the_conflict_point_clear_of_its_zone() -> None:
    # 5 km before the crossing: room to climb over the zone within 6°.
    p = planner(detection_range_m=8000.0)
    own = own_at(137.5, 12000.0, 700.0)
    plan = p.update(own, perceive(own, crossing(137.5)))
    assert plan is not None and plan.phase == bbo_planner.AVOID
    wp = path_points(plan)
    assert wp.shape == (19, 3)  # k = 20 waypoints, the start (here) left out
    assert np.allclose(wp[:, 1], 0.0)  # along the present course
    assert wp[-1, 0] == 22000.0  # 10 km ahead
    # Over or under the intruder at the conflict point, by at least the zone radius (250 m).
    assert abs(path_alt_at(plan, 17000.0) - 700.0) >= 250.0
    (record,) = p.records
    problem = record.problem
    zone_cost = path_cost(problem, record.altitudes_m[None, 1:-1])[0]
    assert record.dp_cost is not None and zone_cost <= 1.01 * record.dp_cost
    assert len(record.history) == 500 and np.all(np.diff(record.history) <= 0.0)


def test_from_above_the_intruder_a_flyable_path_near_the_optimum() -> None:
    # The scenario's first plan: 160 m above the Cessna, 3 km before the crossing.
    p = planner(zone_radius_m=300.0)
    own = own_at(162.5, 14000.0, 860.0, climb=-4.2)
    plan = p.update(own, perceive(own, crossing(162.5)))
    assert plan is not None and isinstance(plan.target, PathTarget)
    assert path_alt_at(plan, 17000.0) >= 700.0 + 300.0
    wp = np.vstack([[14000.0, 0.0, 860.0], path_points(plan)])
    slopes = np.diff(wp, axis=0)
    assert np.max(np.abs(slopes[:, 2] / slopes[:, 0])) <= math.tan(math.radians(6.0)) + 1e-9
    (record,) = p.records
    assert record.dp_cost is not None and record.cost <= 1.005 * record.dp_cost


def test_no_plan_for_a_conflict_beyond_the_detection_range() -> None:
    p = planner(detection_range_m=2000.0)
    own = own_at(162.5, 14000.0, 700.0)
    assert p.update(own, perceive(own, crossing(162.5))) is None
    assert p.phase == bbo_planner.CRUISE and not p.records


def test_a_new_intruder_replans_and_an_unchanged_set_does_not() -> None:
    p = planner(detection_range_m=9000.0)
    own = own_at(162.5, 14000.0, 700.0)
    first = crossing(162.5)
    assert p.update(own, perceive(own, first)) is not None
    own = own_at(163.5, 14080.0, 700.0)
    assert p.update(own, perceive(own, crossing(163.5))) is None  # same conflict point
    second = track(163.5, [20500.0, 60.0 * (244.0 - 163.5), 520.0], [0.0, -60.0, 0.0], 0xC17202)
    plan = p.update(own, perceive(own, crossing(163.5), second))
    assert plan is not None and len(p.records) == 2
    assert p.records[-1].problem.conflicts_m.shape == (2, 2)


def test_once_every_threat_is_clear_it_goes_around() -> None:
    p = planner()
    own = own_at(162.5, 14000.0, 700.0)
    assert p.update(own, perceive(own, crossing(162.5))) is not None
    # Past the crossing, 300 m above the Cessna and opening.
    own = own_at(215.0, 18200.0, 1000.0)
    plan = p.update(own, perceive(own, crossing(215.0)))
    assert plan is not None and plan.phase == bbo_planner.GO_AROUND
    assert isinstance(plan.target, GoAround)
    assert p.summary()["go_arounds"] == 1.0 and p.summary()["plans"] == 1.0
    assert p.update(own, perceive(own, crossing(216.0))) is None  # the circuit is flown


def test_the_same_stream_gives_the_same_plan() -> None:
    own = own_at(162.5, 14000.0, 700.0)
    plans = [planner(seed).update(own, perceive(own, crossing(162.5))) for seed in (4, 4, 5)]
    targets = [p.target for p in plans if p is not None]
    assert all(isinstance(t, PathTarget) for t in targets)
    a, b, c = (path_points(p) for p in plans if p is not None)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_moving_zones_follow_the_tracks() -> None:
    p = planner(moving=True)
    own = own_at(162.5, 14000.0, 700.0)
    plan = p.update(own, perceive(own, crossing(162.5)))
    assert plan is not None
    (record,) = p.records
    assert record.dp_cost is None  # no DP for moving zones
    # The zone starts where the Cessna is now (3000 m ahead), at rest along the track.
    assert np.allclose(record.problem.conflicts_m[0], [3000.0, 700.0])
    assert record.problem.intruder_vel_mps is not None
    assert np.allclose(record.problem.intruder_vel_mps[0], [0.0, 0.0])
