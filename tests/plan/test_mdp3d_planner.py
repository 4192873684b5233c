"""The 3-D grid-MDP planner on hand-made tracks: one solve for a threat whose track holds its
course (the periodic checks find the path still clear), a new solve and path when the track
turns and the path flown loses its clearance."""

import numpy as np

from harness.detect.conflicts import Detector, DetectorConfig
from harness.geometry import densified
from harness.plan.base import PathTarget, Perception
from harness.plan.mdp.planner3d import AVOID, Mdp3dPlanner
from harness.plan.mdp.spec import Mdp3dSpec
from harness.tracks.track import Track
from harness.world.state import AircraftState, kinematic_state

D_SAFE_M = 300.0
ZONE_M = 400.0  # the planner's d_safe
TURN_S = 25.05  # when the turning intruder turns


def own_at(t: float) -> AircraftState:
    """The ownship flying north at 80 m/s from the origin, 920 m up."""
    return kinematic_state(t, [0.0, 80.0 * t, 920.0], [0.0, 80.0, 0.0])


def intruder(t: float, turns: bool) -> Track:
    """Westbound at 60 m/s across the ownship's track at 4.8 km north at 60 s; the turning one
    turns at ``TURN_S`` onto (−60, −20) m/s, towards the path's first detour."""
    if not turns or t < TURN_S:
        pos, vel = [60.0 * (60.0 - t), 4800.0, 920.0], [-60.0, 0.0, 0.0]
    else:
        vel = [-60.0, -20.0, 0.0]
        pos = np.array([60.0 * (60.0 - TURN_S), 4800.0, 920.0]) + (t - TURN_S) * np.array(vel)
    return Track(0xC17211, "C172", t, np.asarray(pos, float), np.asarray(vel, float),
                 np.eye(6), t, 50)  # fmt: skip


def fly(turns: bool) -> tuple[Mdp3dPlanner, list[tuple[float, PathTarget]]]:
    """20 s to 35 s at the sense-and-avoid rate (10 Hz); the plans made."""
    p = Mdp3dPlanner(
        Mdp3dSpec(type="mdp3d", replan_hz=0.2, d_safe_m=ZONE_M, w_cross=0.02, w_vertical=0.01)
    )
    detector = Detector(DetectorConfig(d_safe_m=D_SAFE_M, p_na=0.1, lookahead_s=120.0))
    plans = []
    for k in range(151):
        own = own_at(20.0 + 0.1 * k)
        tr = intruder(own.t_s, turns)
        plan = p.update(own, Perception(own.t_s, (tr,), detector.detect(own, [tr]), D_SAFE_M))
        if plan is not None:
            assert plan.phase == AVOID and isinstance(plan.target, PathTarget)
            plans.append((own.t_s, plan.target))
    return p, plans


def test_a_threat_holding_its_course_is_solved_once_and_checked() -> None:
    p, plans = fly(turns=False)
    assert [round(t, 1) for t, _ in plans] == [20.0]
    assert len(p.records) == 1 and p.checks == 3  # at 25, 30 and 35 s
    assert p.summary()["solves"] == 1.0 and p.summary()["checks"] == 3.0


def _clearance_m(start_m: np.ndarray, waypoints_m: np.ndarray, points_m: np.ndarray) -> float:
    """Least 3-D distance from a path (start, then waypoints) to points [m]."""
    path = densified(np.vstack([start_m, waypoints_m]), 10.0)
    return float(np.min(np.linalg.norm(path[:, None, :] - points_m[None, :, :], axis=2)))


def test_a_turning_threat_is_solved_again_when_the_path_loses_its_clearance() -> None:
    p, plans = fly(turns=True)
    assert [round(t, 1) for t, _ in plans] == [20.0, 30.0]  # the check at 30 s
    first, second = (r.waypoints_enu_m for r in p.records)
    before, now = (r.intruders_enu_m for r in p.records)
    start = own_at(30.0).pos_enu_m
    # The first path kept the zone from the positions it was solved for, not from those of
    # the turned track; the second keeps it (less half a cell).
    assert _clearance_m(own_at(20.0).pos_enu_m, first, before) >= ZONE_M - 50.0
    assert _clearance_m(start, first, now) < ZONE_M - 50.0
    assert _clearance_m(start, second, now) >= ZONE_M - 50.0
