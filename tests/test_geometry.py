"""Angle wrapping and the closest-approach time of eq. (16)."""

import math

import numpy as np
import pytest

from harness.detect.cpa import closest_approach_all_pairs
from harness.geometry import (
    REL_SPEED_EPS_M2PS2,
    time_of_closest_approach_s,
    wrap_2pi,
    wrap_pi,
    wrap_pi_array,
)


@pytest.mark.parametrize(
    ("angle", "wrapped"),
    [(0.0, 0.0), (math.pi, -math.pi), (-math.pi, -math.pi), (3.0 * math.pi / 2, -math.pi / 2)],
)
def test_wrap_pi_lands_in_minus_pi_to_pi(angle: float, wrapped: float) -> None:
    assert wrap_pi(angle) == pytest.approx(wrapped)


def test_wraps_keep_the_direction_and_their_ranges() -> None:
    angles = np.linspace(-20.0, 20.0, 4001)
    for a in angles:
        w, w2 = wrap_pi(float(a)), wrap_2pi(float(a))
        assert -math.pi <= w < math.pi
        assert 0.0 <= w2 < 2.0 * math.pi
        assert math.cos(w) == pytest.approx(math.cos(a), abs=1e-12)
        assert math.sin(w2) == pytest.approx(math.sin(a), abs=1e-12)
    assert wrap_pi_array(angles).tolist() == [wrap_pi(float(a)) for a in angles]


def test_the_heading_error_across_north_is_small() -> None:
    assert wrap_pi(math.radians(359.0) - math.radians(1.0)) == pytest.approx(math.radians(-2.0))


def test_tau_minimises_the_distance() -> None:
    rng = np.random.default_rng(3)
    for _ in range(200):
        r, v = rng.normal(0.0, 1000.0, 3), rng.normal(0.0, 50.0, 3)
        tau = time_of_closest_approach_s(r, v)
        assert isinstance(tau, float)
        d = np.linalg.norm(r + v * tau)
        for dt in (-1.0, -0.01, 0.01, 1.0):
            assert d <= np.linalg.norm(r + v * (tau + dt)) + 1e-9


def test_head_on_closing_and_opening() -> None:
    # 10 km apart, closing at 200 m/s: CPA in 50 s; the same pair opening: CPA 50 s ago.
    assert time_of_closest_approach_s([0.0, 10_000.0, 0.0], [0.0, -200.0, 0.0]) == 50.0
    assert time_of_closest_approach_s([0.0, 10_000.0, 0.0], [0.0, 200.0, 0.0]) == -50.0


def test_the_horizontal_plane_works_too() -> None:
    assert time_of_closest_approach_s([300.0, 400.0], [-3.0, -4.0]) == 100.0


def test_co_moving_aircraft_have_tau_zero() -> None:
    small = math.sqrt(REL_SPEED_EPS_M2PS2) / 2.0
    assert time_of_closest_approach_s([100.0, 0.0, 0.0], [0.0, 0.0, 0.0]) == 0.0
    assert time_of_closest_approach_s([100.0, 0.0, 0.0], [-small, 0.0, 0.0]) == 0.0


def test_rows_give_the_detectors_tau_bit_for_bit() -> None:
    rng = np.random.default_rng(5)
    pos = rng.uniform(-50_000.0, 50_000.0, (40, 3))
    vel = rng.normal(0.0, 100.0, (40, 3))
    vel[7] = vel[3]  # one co-moving pair
    all_pairs = closest_approach_all_pairs(pos, vel)
    # Row 3 of the all-pairs result is aircraft 3 against every aircraft.
    own3 = time_of_closest_approach_s(pos - pos[3], vel - vel[3])
    assert isinstance(own3, np.ndarray) and own3.shape == (40,)
    assert np.array_equal(own3, all_pairs.tau_s[3])
    assert own3[7] == 0.0 and own3[3] == 0.0


def test_shapes_that_are_not_vectors_are_refused() -> None:
    with pytest.raises(ValueError, match="shape"):
        time_of_closest_approach_s([1.0, 2.0], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="shape"):
        time_of_closest_approach_s(np.zeros((2, 2, 3)), np.zeros((2, 2, 3)))
    with pytest.raises(ValueError, match="shape"):
        time_of_closest_approach_s(np.zeros((2, 3)), np.zeros((3, 3)))


def test_the_one_pair_tau_is_the_array_tau() -> None:
    from harness.geometry import tau_from_products_one_s, tau_from_products_s

    rng = np.random.default_rng(5)
    rv = [*rng.normal(0.0, 1e5, 200).tolist(), 3.0, 3.0, -2.0, math.nan]
    vv = [*rng.uniform(0.0, 1e4, 200).tolist(), 0.0, 1e-13, math.nan, 4.0]
    want = tau_from_products_s(np.array(rv), np.array(vv))
    got = [tau_from_products_one_s(a, b) for a, b in zip(rv, vv, strict=True)]
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("course_deg", [0.0, 37.0, 161.0, 250.0, 359.0])
@pytest.mark.parametrize("wind_en", [(10.0, 0.0), (-4.0, 7.0), (0.0, -15.0)])
def test_the_crab_angle_holds_the_course_over_ground(
    course_deg: float, wind_en: tuple[float, float]
) -> None:
    # Flying the heading course + crab at 150 m/s through the air, the ground velocity
    # (air velocity + wind) points along the course.
    from harness.geometry import crab_angle_rad

    chi = math.radians(course_deg)
    psi = chi + crab_angle_rad(chi, wind_en, 150.0)
    ground = 150.0 * np.array([math.sin(psi), math.cos(psi)]) + np.array(wind_en)
    assert wrap_pi(math.atan2(ground[0], ground[1]) - chi) == pytest.approx(0.0, abs=1e-12)
    assert float(ground @ np.array([math.sin(chi), math.cos(chi)])) > 0.0
