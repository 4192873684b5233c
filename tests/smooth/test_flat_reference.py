"""Property tests of the flatness smoother: references keep their limits and reach their targets."""

import itertools
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from harness.smooth import (
    SETTLING_FACTOR,
    AltitudeLimits,
    Component,
    FlightReference,
    HeadingLimits,
    InfeasibleReferenceError,
    PitchAuthority,
    PitchLimits,
    ScalarReference,
    Shape,
    altitude_reference,
    flight_path,
    heading_reference,
    piecewise_linear,
    pitch_reference,
    waypoint_heading,
)
from harness.units import G_MPS2

G = G_MPS2  # [m/s²] the harness's g, the one the smoother uses
# The RCAM at 80 m/s and 1000 m (harness.control.rcam at ρ = 1.112): I_y, M_θ,δe, c_q, trim.
RCAM_AUTHORITY = PitchAuthority(
    inertia_kgm2=7.68e6,
    elevator_power_nm_per_rad=-1.70e7,
    damping_nms_per_rad=6.85e6,
    elevator_trim_rad=math.radians(-6.95),
    elevator_min_rad=math.radians(-25.0),
    elevator_max_rad=math.radians(10.0),
)
PITCH_LIMITS = PitchLimits(
    math.radians(5.0), math.radians(-25.0), math.radians(30.0), RCAM_AUTHORITY
)
SLACK = 1.0 + 1e-6  # evaluation on an independent grid, a hair of rounding


def _fine(ref: ScalarReference, pad_s: float = 0.0) -> np.ndarray:
    comps = ref.components
    if not comps:
        return np.linspace(0.0, 10.0, 11)
    t0 = comps[0].t0_s
    t1 = max(c.t0_s + 4.0 * c.settling_s for c in comps) + pad_s
    dt = min(c.settling_s for c in comps) / 2000.0
    return np.arange(t0, t1, max(dt, 1e-3))


@given(
    delta=st.floats(0.01, 3.0) | st.floats(-3.0, -0.01),
    t_s=st.floats(1.0, 200.0),
)
def test_a_step_settles_to_two_percent_at_its_settling_time(delta: float, t_s: float) -> None:
    c = Component(Shape.STEP, 5.0, delta, t_s)
    value, rate, _, _ = c.at(5.0 + t_s)
    assert value == pytest.approx(
        delta * (1.0 - (1.0 + SETTLING_FACTOR) * math.exp(-SETTLING_FACTOR))
    )
    assert abs(delta - value) <= 0.021 * abs(delta)
    assert c.at(5.0 + 10.0 * t_s)[0] == pytest.approx(delta, rel=1e-6)
    # eq. (36): the peak rate is ω|Δ|/e, at t_s/5.83
    assert abs(c.at(5.0 + t_s / SETTLING_FACTOR)[1]) == pytest.approx(c.peak_rate())
    assert rate * delta >= 0.0


@given(shape=st.sampled_from(list(Shape)), size=st.floats(-2.0, 2.0), t_s=st.floats(0.5, 50.0))
def test_closed_form_derivatives_match_finite_differences(
    shape: Shape, size: float, t_s: float
) -> None:
    c = Component(shape, 1.0, size, t_s)
    t = np.linspace(1.0 + 0.05 * t_s, 1.0 + 3.0 * t_s, 50)
    h = 1e-5 * t_s
    d = c.derivatives(t)
    for k in range(3):
        numeric = (c.derivatives(t + h)[k] - c.derivatives(t - h)[k]) / (2 * h)
        scale = max(1e-9, float(np.max(np.abs(d[k + 1]))))
        assert np.max(np.abs(numeric - d[k + 1])) <= 1e-4 * scale + 1e-9


heading_steps = st.lists(
    st.tuples(st.floats(0.0, 300.0), st.floats(-3.0, 3.0).filter(lambda x: abs(x) > 1e-3)),
    min_size=1,
    max_size=4,
).map(lambda xs: sorted(xs))


@settings(max_examples=40, deadline=None)
@given(
    steps=heading_steps,
    v=st.floats(15.0, 160.0),
    roll_max_deg=st.floats(10.0, 45.0),
    roll_rate_dps=st.floats(1.0, 60.0),
    rate_dps=st.none() | st.floats(0.5, 10.0),
)
def test_heading_references_keep_roll_roll_rate_and_heading_rate_limits(
    steps: list[tuple[float, float]],
    v: float,
    roll_max_deg: float,
    roll_rate_dps: float,
    rate_dps: float | None,
) -> None:
    limits = HeadingLimits(
        v,
        None if rate_dps is None else math.radians(rate_dps),
        math.radians(roll_max_deg),
        math.radians(roll_rate_dps),
    )
    ref = heading_reference(0.3, steps, limits)
    t = _fine(ref)
    s = ref.eval(t)
    roll = np.arctan(v * s.rate / G)  # eq. (75)
    roll_rate = v * G * s.accel / (G * G + (v * s.rate) ** 2)  # eq. (76), corrected
    assert np.max(np.abs(roll)) <= math.radians(roll_max_deg) * SLACK
    assert np.max(np.abs(roll_rate)) <= math.radians(roll_rate_dps) * SLACK
    if rate_dps is not None:
        assert np.max(np.abs(s.rate)) <= math.radians(rate_dps) * SLACK
    # it reaches the sum of its steps, and the flight reference's roll is the same
    assert ref.at(t[-1] + 20.0 * ref.end_s)[0] == pytest.approx(0.3 + sum(d for _, d in steps))
    fr = FlightReference(ScalarReference(v), ref)
    mid = float(t[len(t) // 3])
    assert fr.at(mid).roll_rad == pytest.approx(math.atan(v * ref.at(mid)[1] / G))


def test_the_chapter_6_turn_needs_the_roll_rate_bound_of_the_corrected_eq_76() -> None:
    limits = HeadingLimits(80.0, None, math.radians(25.0), math.radians(3.0))
    delta = math.radians(-85.0)
    closed = limits.step_settling(delta)
    assert closed == pytest.approx(5.83 * math.sqrt(80.0 * abs(delta) / (G * math.radians(3.0))))
    # eq. (78) alone (roll angle) would allow a faster turn
    eq78 = 5.83 * abs(delta) * 80.0 / (math.e * G * math.tan(math.radians(25.0)))
    assert eq78 < closed
    ref = heading_reference(0.0, [(10.0, delta)], limits)
    assert ref.components[0].settling_s == pytest.approx(closed, rel=0.02)


pitch_knots = st.lists(
    st.tuples(st.floats(5.0, 100.0), st.floats(-10.0, 10.0)), min_size=1, max_size=6
)


def _pitch_schedule(segments: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Knots (time [s], pitch [rad]) from (duration [s], pitch [deg]) segments, from (0, 0)."""
    t, knots = 0.0, [(0.0, 0.0)]
    for dt, value_deg in segments:
        t += dt
        knots.append((t, math.radians(value_deg)))
    return knots


@settings(max_examples=30, deadline=None)
@given(segments=pitch_knots, min_settling=st.floats(0.0, 20.0))
def test_pitch_references_keep_pitch_rate_elevator_and_range(
    segments: list[tuple[float, float]], min_settling: float
) -> None:
    # Ramps of at most 20° over at least 5 s: 4°/s, always inside the 5°/s rate limit.
    knots = _pitch_schedule(segments)
    ref = pitch_reference(0.0, knots, PITCH_LIMITS, min_settling)
    if not ref.components:  # a flat schedule
        assert all(v == 0.0 for _, v in knots) and ref.at(1e3)[0] == 0.0
        return
    s = ref.eval(_fine(ref, pad_s=10.0))
    assert np.max(np.abs(s.rate)) <= PITCH_LIMITS.pitch_rate_max_rps * SLACK
    assert np.max(RCAM_AUTHORITY.ratio(s.rate, s.accel)) <= SLACK
    lo, hi = min(v for _, v in knots), max(v for _, v in knots)
    assert lo - 1e-9 <= s.value.min() and s.value.max() <= hi + 1e-9
    assert ref.at(knots[-1][0] + 50.0 * max(c.settling_s for c in ref.components))[
        0
    ] == pytest.approx(knots[-1][1], abs=1e-6)


@settings(max_examples=20, deadline=None)
@given(
    segments=st.lists(
        st.tuples(st.floats(0.5, 3.0), st.floats(-25.0, 30.0)), min_size=1, max_size=4
    )
)
def test_a_pitch_ramp_steeper_than_the_rate_limit_is_slowed_down_to_it(
    segments: list[tuple[float, float]],
) -> None:
    # The schedule's total change is bounded, so a slower reference always fits: it lags the
    # steep ramp instead of following it, and still ends on the last knot.
    knots = _pitch_schedule(segments)
    slopes = [abs(b[1] - a[1]) / (b[0] - a[0]) for a, b in itertools.pairwise(knots)]
    assume(max(slopes) > PITCH_LIMITS.pitch_rate_max_rps * 1.05)
    ref = pitch_reference(0.0, knots, PITCH_LIMITS)
    s = ref.eval(_fine(ref, pad_s=10.0))
    assert np.max(np.abs(s.rate)) <= PITCH_LIMITS.pitch_rate_max_rps * SLACK
    assert np.max(RCAM_AUTHORITY.ratio(s.rate, s.accel)) <= SLACK
    assert ref.at(knots[-1][0] + 50.0 * max(c.settling_s for c in ref.components))[
        0
    ] == pytest.approx(knots[-1][1], abs=1e-6)


def test_a_pitch_schedule_outside_the_pitch_range_is_infeasible() -> None:
    knots = [(0.0, 0.0), (20.0, math.radians(35.0))]  # the range is −25°…30°
    with pytest.raises(InfeasibleReferenceError, match="outside the limits"):
        pitch_reference(0.0, knots, PITCH_LIMITS)


def test_a_pitch_step_elevator_bound_is_the_thesis_eq_50_form_at_t0() -> None:
    # eq. (50): δe*(0) − δe_trim = I_y ω² Δθ / M_θ,δe ("14θ/t_s²" at ρ = 1.225, 80 m/s)
    dtheta = math.radians(5.0)
    ts = RCAM_AUTHORITY.step_settling(dtheta)
    w = SETTLING_FACTOR / ts
    de0 = RCAM_AUTHORITY.inertia_kgm2 * w * w * dtheta / RCAM_AUTHORITY.elevator_power_nm_per_rad
    room = RCAM_AUTHORITY.elevator_min_rad - RCAM_AUTHORITY.elevator_trim_rad
    assert de0 == pytest.approx(room * (1.0 - 1e-3), rel=1e-3)  # nose up: the −25° side


@settings(max_examples=30, deadline=None)
@given(
    segments=st.lists(
        st.tuples(st.floats(20.0, 120.0), st.floats(-300.0, 300.0)), min_size=1, max_size=5
    )
)
def test_altitude_references_keep_flight_path_pitch_rate_and_elevator(
    segments: list[tuple[float, float]],
) -> None:
    v = 80.0
    limits = AltitudeLimits(v, math.radians(-10.0), math.radians(10.0), PITCH_LIMITS)
    t, h, knots = 0.0, 1000.0, [(0.0, 1000.0)]
    for dt, dh in segments:
        t, h = t + dt, h + dh
        knots.append((t, h))
    climb = max(abs(b[1] - a[1]) / (b[0] - a[0]) for a, b in itertools.pairwise(knots))
    assume(climb <= v * math.sin(math.radians(10.0)) * 0.99)  # else steeper than γ allows
    ref = altitude_reference(knots, limits, 5.0)
    s = ref.eval(_fine(ref, pad_s=10.0))
    gamma, gamma_rate, gamma_accel = flight_path(s, v)
    assert np.max(np.abs(gamma)) <= math.radians(10.0) * SLACK
    assert np.max(np.abs(gamma_rate)) <= PITCH_LIMITS.pitch_rate_max_rps * SLACK
    assert np.max(RCAM_AUTHORITY.ratio(gamma_rate, gamma_accel)) <= SLACK
    assert ref.at(t + 1000.0)[0] == pytest.approx(h, abs=1e-6)


def test_piecewise_linear_schedules_follow_their_ramps_after_each_corner() -> None:
    ref = piecewise_linear([(0.0, 0.0), (10.0, 0.0), (50.0, 20.0), (60.0, 20.0)], 4.0)
    # long after the first corner the response runs parallel to the ramp, 2/ω behind it
    _, rate, _, _ = ref.at(45.0)
    assert rate == pytest.approx(0.5, rel=1e-3)
    assert ref.schedule(30.0) == pytest.approx(10.0)
    assert ref.target == pytest.approx(20.0)
    assert ref.at(200.0)[0] == pytest.approx(20.0)


def test_waypoint_references_fly_over_their_waypoints() -> None:
    limits = HeadingLimits(80.0, None, math.radians(25.0), math.radians(3.0))
    waypoints = [(0.0, 6000.0), (6000.0, 12000.0), (6000.0, 2000.0)]
    ref = waypoint_heading((0.0, 0.0), 0.0, waypoints, limits)
    fr = FlightReference(ScalarReference(80.0), ref)
    t = np.arange(0.0, ref.end_s + 200.0, 0.1)
    traj = fr.trajectory(t)
    for e, n in waypoints:
        miss = np.min(np.hypot(traj.pos_enu_m[:, 0] - e, traj.pos_enu_m[:, 1] - n))
        assert miss < 60.0
    assert np.max(np.abs(traj.roll_rad)) <= math.radians(25.0) * SLACK
