"""The route-mode BBO planner on hand-made tracks: it plans once for a conflict, replans
only when the threat moves, hands back to the route once clear, and plans altitude offsets
in the vertical plane."""

import math

import numpy as np

from harness.detect.conflicts import Detector, DetectorConfig
from harness.plan.base import PathTarget, Perception, Plan
from harness.plan.bbo.encounter import AVOID, RETURN, RoutePlanner
from harness.plan.bbo.placement import Performance
from harness.plan.bbo.spec import BboSpec
from harness.tracks.track import Track
from harness.world.state import AircraftState, kinematic_state

D_SAFE_M = 1852.0
DETECTOR = Detector(DetectorConfig(d_safe_m=D_SAFE_M, p_na=0.1, lookahead_s=120.0))


def own_at(t: float) -> AircraftState:
    """Flying north at 150 m/s and 3000 m from the origin."""
    return kinematic_state(t, [0.0, 150.0 * t, 3000.0], [0.0, 150.0, 0.0])


def head_on(t: float, speed: float = 150.0) -> Track:
    """A 737 met head-on at (0, 15 km) at t = 100 s (at ``speed`` [m/s] from t = 0)."""
    pos = np.array([0.0, 15000.0 + speed * (100.0 - t), 3000.0])
    return Track(0xA0000A, "B737", t, pos, np.array([0.0, -speed, 0.0]), np.eye(6), t, 50)


def perceive(own: AircraftState, *tracks: Track) -> Perception:
    return Perception(own.t_s, tracks, DETECTOR.detect(own, list(tracks)), D_SAFE_M)


def planner(plane: str = "horizontal") -> RoutePlanner:
    perf = Performance(math.radians(25), math.radians(2), math.radians(-25), math.radians(30))
    return RoutePlanner(BboSpec(), np.random.default_rng(2), perf, own_at(0.0), plane)  # type: ignore[arg-type]


def test_one_plan_per_conflict_a_replan_when_it_moves_and_a_hand_back() -> None:
    p = planner()
    first = p.update(own_at(1.0), perceive(own_at(1.0), head_on(1.0)))
    assert isinstance(first, Plan) and first.phase == AVOID
    assert isinstance(first.target, PathTarget) and first.target.altitudes_msl_m is None
    # The same traffic a second later: the threats are unchanged, no new plan.
    assert p.update(own_at(2.0), perceive(own_at(2.0), head_on(2.0))) is None
    # The intruder slowed by 20 m/s: predicted ≈ 2 km from where the plan placed it.
    slowed = Track(0xA0000A, "B737", 3.0, head_on(3.0).pos_enu_m, np.array([0.0, -130.0, 0.0]),
                   np.eye(6), 3.0, 50)  # fmt: skip
    again = p.update(own_at(3.0), perceive(own_at(3.0), slowed))
    assert again is not None and again.phase == AVOID
    assert len(p.records) == 2 and all(r.clean for r in p.records)
    # Past the intruder, the range opening: clear, back onto the route.
    behind = Track(0xA0000A, "B737", 130.0, np.array([0.0, 10000.0, 3000.0]),
                   np.array([0.0, -150.0, 0.0]), np.eye(6), 130.0, 50)  # fmt: skip
    back = p.update(own_at(130.0), perceive(own_at(130.0), behind))
    assert back is not None and back.phase == RETURN and p.phase == RETURN
    assert not p.records[-1].icaos and p.summary()["returns"] == 1.0
    assert p.update(own_at(131.0), perceive(own_at(131.0))) is None


def test_the_vertical_plane_climbs_or_descends_clear_within_the_climb_limit() -> None:
    p = planner("vertical")
    own = own_at(1.0)
    detector = Detector(DetectorConfig(d_safe_m=300.0, p_na=0.1, lookahead_s=120.0))
    perception = Perception(1.0, (head_on(1.0),), detector.detect(own, [head_on(1.0)]), 300.0)
    plan = p.update(own, perception)
    assert plan is not None and isinstance(plan.target, PathTarget)
    assert plan.target.altitudes_msl_m is not None
    record = p.records[-1]
    assert record.clean
    problem = record.problem
    q = problem.offsets_m(record.offsets_m)
    assert np.max(np.abs(q)) >= problem.zone_radius_m  # over or under the intruder's zone
    angles = np.arctan2(np.diff(q), np.diff(problem.stations_m))
    assert np.all(np.abs(angles) <= math.radians(6.0) + 1e-9)
    # The path stays on the route's line (east 0), its altitudes the route's plus q.
    assert np.allclose(plan.target.waypoints_enu_m[:, 0], 0.0, atol=1e-6)
    assert np.allclose(plan.target.altitudes_msl_m[:-1], 3000.0 + q[1:])
