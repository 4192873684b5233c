"""Differential geometric guidance: eq. (25), the influence factor, the manoeuvre's phases,
sequential and simultaneous conflicts, and lost tracks."""

import math

import numpy as np
import pytest

from harness.detect.conflicts import Detector, DetectorConfig
from harness.plan.base import HeadingTarget, Perception, Plan
from harness.plan.dgg import planner as dgg
from harness.plan.dgg.planner import DggConfig, DggPlanner, dgg_heading_change, influence_factor
from harness.tracks.track import Track
from harness.world.state import AircraftState, kinematic_state


def own_state(t: float, pos, vel) -> AircraftState:
    return kinematic_state(t, pos, vel)


def track(t: float, pos, vel, icao: int = 0xABC123) -> Track:
    return Track(
        icao=icao,
        callsign="A",
        t_s=t,
        pos_enu_m=np.asarray(pos, dtype=float),
        vel_enu_mps=np.asarray(vel, dtype=float),
        cov=np.eye(6) * 1.0,
        last_update_s=t,
        n_updates=50,
    )


def perceive(own: AircraftState, *tracks: Track) -> Perception:
    detector = Detector(DetectorConfig(d_safe_m=1852.0, p_na=0.1, lookahead_s=200.0))
    return Perception(own.t_s, tracks, detector.detect(own, list(tracks)), 1852.0)


def heading(plan: Plan | None) -> float:
    assert plan is not None and isinstance(plan.target, HeadingTarget)
    return plan.target.heading_rad


def flying(t: float, pos, heading_rad: float, v: float = 150.0) -> AircraftState:
    vel = [v * math.sin(heading_rad), v * math.cos(heading_rad), 0.0]
    return own_state(t, pos, vel)


def test_eq25_tangent_to_the_safety_circle() -> None:
    psi = dgg_heading_change(1852.0, 10000.0)
    assert math.sin(psi) / (1 + math.cos(psi)) == pytest.approx(1852.0 / 10000.0)
    # The tangent from range R to a circle of radius D: its angle at the apex.
    assert psi == pytest.approx(2 * math.atan(0.1852))


@pytest.mark.parametrize(("v_intruder", "rho"), [(150.0, 1.0), (180.0, 1.1), (120.0, 0.9)])
def test_influence_factor_grows_with_the_closing_speed(v_intruder: float, rho: float) -> None:
    assert influence_factor(np.array([0.0, 150.0, 0.0]), np.array([0.0, -v_intruder, 0.0])) == (
        pytest.approx(rho)
    )


def test_phases_turn_right_then_back_then_rejoin() -> None:
    planner = DggPlanner(DggConfig(detection_range_m=10000.0))
    own = own_state(0.0, [0, 0, 3000], [0, 150, 0])
    far = track(0.0, [0, 20000, 3000], [0, -150, 0])
    assert planner.update(own, perceive(own, far)) is None  # conflict, but beyond R
    near = track(0.0, [0, 9000, 3000], [0, -150, 0])
    plan = planner.update(own, perceive(own, near))
    assert plan is not None and plan.phase == dgg.AVOID
    psi = dgg_heading_change(1852.0, 9000.0)
    assert heading(plan) == pytest.approx(psi)  # a right turn from north, ρ = 1
    assert isinstance(plan.target, HeadingTarget)
    assert plan.target.heading_rate_radps == pytest.approx(math.radians(2.0))
    # Still closing: keep avoiding.
    own2 = own_state(20.0, [1000, 2900, 3000], [150 * math.sin(psi), 150 * math.cos(psi), 0])
    closing = track(20.0, [0, 6000, 3000], [0, -150, 0])
    assert planner.update(own2, perceive(own2, closing)) is None
    # Past the closest approach and outside D_safe: turn back by −2ψ*.
    own3 = own_state(40.0, [2000, 5800, 3000], [150 * math.sin(psi), 150 * math.cos(psi), 0])
    passed = track(40.0, [0, 3000, 3000], [0, -150, 0])
    back = planner.update(own3, perceive(own3, passed))
    assert back is not None and back.phase == dgg.RETURN
    assert heading(back) == pytest.approx(2 * math.pi - psi)
    assert planner.cross_track_m(own3) == pytest.approx(2000.0)
    # Near the original track: the final turn to the original heading.
    own4 = own_state(80.0, [30, 11000, 3000], [-150 * math.sin(psi), 150 * math.cos(psi), 0])
    done = planner.update(own4, perceive(own4, passed))
    assert done is not None and done.phase == dgg.RESUME and heading(done) == 0.0
    assert planner.update(own4, perceive(own4, passed)) is None
    assert planner.summary()["psi_star_deg"] == pytest.approx(math.degrees(psi))


def test_a_second_conflict_after_the_rejoin_starts_a_second_avoidance() -> None:
    planner = DggPlanner(DggConfig(detection_range_m=10000.0))
    own = flying(0.0, [0, 0, 3000], 0.0)
    first = track(0.0, [0, 9000, 3000], [0, -150, 0], icao=0x000001)
    assert heading(planner.update(own, perceive(own, first))) > 0.0
    behind = track(40.0, [0, 3000, 3000], [0, -150, 0], icao=0x000001)
    own = flying(40.0, [2000, 5800, 3000], 0.2)
    assert planner.update(own, perceive(own, behind)).phase == dgg.RETURN  # type: ignore[union-attr]
    own = flying(80.0, [30, 11000, 3000], -0.2)
    assert planner.update(own, perceive(own, behind)).phase == dgg.RESUME  # type: ignore[union-attr]
    # Back on track, heading north: a second intruder comes head-on.
    own = flying(100.0, [0, 14000, 3000], 0.0)
    second = track(100.0, [0, 23000, 3000], [0, -150, 0], icao=0x000002)
    again = planner.update(own, perceive(own, second))
    assert again is not None and again.phase == dgg.AVOID and heading(again) > 0.0
    assert planner.summary()["avoidances"] == 2.0
    # Its turn is relative to the original track's heading.
    assert heading(again) == pytest.approx(dgg_heading_change(1852.0, 9000.0))


def test_simultaneous_conflicts_turn_back_only_when_every_threat_is_clear() -> None:
    planner = DggPlanner(DggConfig(detection_range_m=12000.0))
    own = flying(0.0, [0, 0, 3000], 0.0)
    a = track(0.0, [0, 9000, 3000], [0, -150, 0], icao=0x00000A)  # head-on, CPA in 30 s
    b = track(0.0, [-6000, 9000, 3000], [100, 0, 0], icao=0x00000B)  # from the left, 60 s
    assert planner.update(own, perceive(own, a, b)).phase == dgg.AVOID  # type: ignore[union-attr]
    # A has passed and is opening; B is still closing from the left: keep avoiding.
    own = flying(40.0, [2000, 5800, 3000], 0.2)
    a_past = track(40.0, [0, 3000, 3000], [0, -150, 0], icao=0x00000A)
    b_near = track(40.0, [-2000, 9000, 3000], [100, 0, 0], icao=0x00000B)
    assert planner.update(own, perceive(own, a_past, b_near)) is None
    assert planner.phase == dgg.AVOID
    # Both past: turn back.
    own = flying(80.0, [4000, 11000, 3000], 0.2)
    a_gone = track(80.0, [0, -3000, 3000], [0, -150, 0], icao=0x00000A)
    b_gone = track(80.0, [2000, 9000, 3000], [100, 0, 0], icao=0x00000B)
    back = planner.update(own, perceive(own, a_gone, b_gone))
    assert back is not None and back.phase == dgg.RETURN


def test_a_lost_track_keeps_the_avoidance_until_its_cpa_is_well_behind() -> None:
    planner = DggPlanner(DggConfig(detection_range_m=10000.0, lost_track_margin_s=10.0))
    own = flying(0.0, [0, 0, 3000], 0.0)
    intruder = track(0.0, [0, 9000, 3000], [0, -150, 0])  # CPA 30 s ahead
    assert planner.update(own, perceive(own, intruder)) is not None
    # The track drops out 10 s later, still closing: the turn is held.
    for t in (10.0, 20.0, 30.0, 39.0):
        own = flying(t, [150 * t * 0.2, 150 * t, 3000], 0.2)
        assert planner.update(own, perceive(own)) is None
        assert planner.phase == dgg.AVOID
    # 10 s past the predicted CPA, extrapolated beyond D_safe and opening: turn back.
    own = flying(41.0, [1230, 6150, 3000], 0.2)
    back = planner.update(own, perceive(own))
    assert back is not None and back.phase == dgg.RETURN
