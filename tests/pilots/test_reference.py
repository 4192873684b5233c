"""Ramped references: bounded rate and acceleration, no overshoot, target reached."""

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from harness.pilots.reference import RampedReference


@settings(max_examples=200, deadline=None)
@given(
    start=st.floats(-1000, 1000),
    target=st.floats(-1000, 1000),
    rate=st.floats(0.1, 20),
    accel=st.floats(0.05, 5),
)
def test_linear_reference_respects_bounds_and_never_overshoots(start, target, rate, accel) -> None:
    ref = RampedReference(start, target, rate, accel)
    dt = 0.05
    prev_rate = 0.0
    sign = math.copysign(1.0, target - start)
    bound = int((abs(target - start) / rate + 2 * rate / accel) / dt) + 1000
    for _ in range(bound):
        ref.advance(dt)
        assert abs(ref.rate) <= rate + 1e-9
        assert abs(ref.rate - prev_rate) <= accel * dt + 1e-9 or ref.rate == 0.0
        assert (target - ref.value) * sign >= -1e-9  # never past the target
        prev_rate = ref.rate
        if ref.settled:
            break
    assert ref.settled and ref.value == target


@settings(max_examples=100, deadline=None)
@given(
    start=st.floats(0, 2 * math.pi - 1e-6),
    target=st.floats(0, 2 * math.pi - 1e-6),
    direction=st.sampled_from([-1, 0, 1]),
)
def test_angular_reference_turns_the_commanded_way(start, target, direction) -> None:
    ref = RampedReference(
        start, target, math.radians(3), math.radians(1), angular=True, direction=direction
    )
    first = ref.remaining()
    if direction and abs(first) > 1e-6:
        assert math.copysign(1.0, first) == direction
    for _ in range(100000):
        ref.advance(0.05)
        if ref.settled:
            break
    assert ref.settled
    assert abs((ref.value - target + math.pi) % (2 * math.pi) - math.pi) < 1e-9
