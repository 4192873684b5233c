"""The grid-MDP planner on hand-made tracks: it plans when a conflict appears, its path
keeps clear of the tracks' predicted positions and reaches the goal, it re-solves at its
rate, and what it avoids comes from the tracks it is given."""

import itertools

import numpy as np
import pytest

from harness.detect.conflicts import Detector, DetectorConfig
from harness.plan.base import PathTarget, Perception
from harness.plan.mdp.planner2d import AVOID, CRUISE, MdpPlanner, corners
from harness.plan.mdp.spec import MdpSpec
from harness.tracks.track import Track
from harness.world.state import AircraftState, kinematic_state

D_SAFE_M = 60.0
GOAL = (710.0, 710.0)
V = 20.0 / np.sqrt(2.0)  # [m/s] each of east and north, 20 m/s north-east


def own_at(t: float) -> AircraftState:
    """The ownship flying north-east at 20 m/s from (90, 90) m, 300 m up."""
    return kinematic_state(t, [90.0 + V * t, 90.0 + V * t, 300.0], [V, V, 0.0])


def track(t: float, pos, vel, icao: int = 0xA0B001) -> Track:
    return Track(icao, "UAV", t, np.asarray(pos, float), np.asarray(vel, float),
                 np.eye(6), t, 50)  # fmt: skip


def perceive(own: AircraftState, *tracks: Track) -> Perception:
    detector = Detector(DetectorConfig(d_safe_m=D_SAFE_M, p_na=0.1, lookahead_s=60.0))
    return Perception(own.t_s, tracks, detector.detect(own, list(tracks)), D_SAFE_M)


def planner(**fields: object) -> MdpPlanner:
    return MdpPlanner(MdpSpec.model_validate({"type": "mdp", "goal_enu_m": GOAL, **fields}))


def crossing(t: float) -> Track:
    """An intruder westbound at 15 m/s that crosses (400, 400) m when the ownship does."""
    t_cross = np.hypot(310.0, 310.0) / 20.0
    return track(t, [400.0 + 15.0 * (t_cross - t), 400.0, 300.0], [-15.0, 0.0, 0.0])


def _min_distance(waypoints: np.ndarray, start: np.ndarray, point: np.ndarray) -> float:
    pts = np.vstack([start, waypoints])
    d = []
    for a, b in itertools.pairwise(pts):
        s = np.linspace(0.0, 1.0, 200)[:, None]
        d.append(np.min(np.hypot(*((a + s * (b - a)) - point).T)))
    return float(min(d))


def test_no_plan_without_a_conflict_then_a_path_when_one_appears() -> None:
    p = planner()
    assert p.update(own_at(0.0), perceive(own_at(0.0))) is None
    assert p.phase == CRUISE and not p.records
    own = own_at(1.0)
    plan = p.update(own, perceive(own, crossing(1.0)))
    assert plan is not None and plan.phase == AVOID == p.phase
    assert isinstance(plan.target, PathTarget)
    wp = plan.target.waypoints_enu_m
    assert wp.shape[1] == 2 and np.allclose(wp[-1], GOAL)
    # Around the predicted crossing point, by more than d_safe.
    (point,) = p.predicted_positions_m(own)
    assert np.allclose(point, [400.0, 400.0], atol=5.0)
    assert _min_distance(wp, own.pos_enu_m[:2], point) > D_SAFE_M


def test_it_re_solves_at_its_rate_and_only_sends_a_changed_path() -> None:
    p = planner(replan_hz=2.0)
    for k in range(11):  # 0 … 1 s at the sense-and-avoid rate of 10 Hz
        t = 1.0 + 0.1 * k
        own = own_at(t)
        p.update(own, perceive(own, crossing(t)))
    times = [r.t_s for r in p.records]
    assert times == pytest.approx([1.0, 1.5, 2.0])
    assert p.records[0].sent and not any(r.sent for r in p.records[1:])


def test_the_path_avoids_what_the_tracks_say_not_where_the_intruder_is() -> None:
    """The same intruder reported 40 m further south: the zone the path avoids moves with
    the track (the planner has nothing but the perception)."""
    own = own_at(1.0)
    honest = crossing(1.0)
    shifted = track(1.0, honest.pos_enu_m - [0.0, 40.0, 0.0], honest.vel_enu_mps)
    a, b = planner(), planner()
    a.update(own, perceive(own, honest))
    b.update(own, perceive(own, shifted))
    pa, pb = a.predicted_positions_m(own)[0], b.predicted_positions_m(own)[0]
    assert pa[1] - pb[1] == pytest.approx(40.0, abs=1e-6)
    assert not np.array_equal(a.records[0].path_cells, b.records[0].path_cells)


def test_back_to_the_goal_once_the_threat_is_clear() -> None:
    p = planner()
    own = own_at(1.0)
    p.update(own, perceive(own, crossing(1.0)))
    # 40 s later the intruder is 600 m west and opening: clear; no conflict reported.
    own = kinematic_state(41.0, [600.0, 600.0, 300.0], [V, V, 0.0])
    plan = p.update(own, perceive(own, crossing(41.0)))
    assert plan is not None and plan.phase == CRUISE
    assert isinstance(plan.target, PathTarget)
    assert np.allclose(plan.target.waypoints_enu_m[-1], GOAL)


def test_corners_of_a_staircase() -> None:
    """E, NE, E, NE … within half a cell of a straight line is one leg; an L is two."""
    stair = np.array([[0, 0], [20, 0], [40, 20], [60, 20], [80, 40], [100, 40]], float)
    assert np.allclose(corners(stair, 10.0), [[0, 0], [100, 40]])
    ell = np.array([[0, 0], [20, 0], [40, 0], [40, 20], [40, 40]], float)
    assert np.allclose(corners(ell, 10.0), [[0, 0], [40, 0], [40, 40]])
