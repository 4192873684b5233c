"""Differential geometric guidance: eq. (25), the influence factor, the manoeuvre's phases."""

import math

import numpy as np
import pytest

from harness.detect.conflicts import Detector, DetectorConfig
from harness.plan.base import Perception, Phase
from harness.plan.dgg import DggConfig, DggPlanner, dgg_heading_change, influence_factor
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


def perceive(own: AircraftState, tr: Track) -> Perception:
    detector = Detector(DetectorConfig(d_safe_m=1852.0, p_na=0.1, lookahead_s=200.0))
    return Perception(own.t_s, (tr,), detector.detect(own, [tr]), 1852.0)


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
    assert plan is not None and plan.phase is Phase.AVOID
    psi = dgg_heading_change(1852.0, 9000.0)
    assert plan.heading_rad == pytest.approx(psi)  # a right turn from north, ρ = 1
    assert plan.heading_rate_radps == pytest.approx(math.radians(2.0))
    # Still closing: keep avoiding.
    own2 = own_state(20.0, [1000, 2900, 3000], [150 * math.sin(psi), 150 * math.cos(psi), 0])
    closing = track(20.0, [0, 6000, 3000], [0, -150, 0])
    assert planner.update(own2, perceive(own2, closing)) is None
    # Past the closest approach and outside D_safe: turn back by −2ψ*.
    own3 = own_state(40.0, [2000, 5800, 3000], [150 * math.sin(psi), 150 * math.cos(psi), 0])
    passed = track(40.0, [0, 3000, 3000], [0, -150, 0])
    back = planner.update(own3, perceive(own3, passed))
    assert back is not None and back.phase is Phase.RETURN
    assert back.heading_rad == pytest.approx(2 * math.pi - psi)
    assert planner.cross_track_m(own3) == pytest.approx(2000.0)
    # Near the original track: the final turn to the original heading.
    own4 = own_state(80.0, [30, 11000, 3000], [-150 * math.sin(psi), 150 * math.cos(psi), 0])
    done = planner.update(own4, perceive(own4, passed))
    assert done is not None and done.phase is Phase.RESUME and done.heading_rad == 0.0
    assert planner.update(own4, perceive(own4, passed)) is None
