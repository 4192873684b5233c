"""The timed path: a path's course as one flatness reference, corners merged when too close."""

import math

import numpy as np

from harness.smooth.limits import HeadingLimits
from harness.smooth.reference import ScalarReference
from harness.smooth.timed_path import timed_path

# The Aerosonde of chapter 6.1: 20 m/s, its turns smoothed to 27° of bank and 36°/s of roll
# rate (60 % of its limits): a turn radius of 80 m.
LIMITS = HeadingLimits(20.0, None, math.radians(27.0), math.radians(36.0))
V = 20.0


def _north(t0_s: float = 0.0) -> ScalarReference:
    return ScalarReference(0.0, (), "course_rad")


def _distance_to_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    s = np.clip(float((p - a) @ ab) / float(ab @ ab), 0.0, 1.0)
    return float(np.hypot(*(p - (a + s * ab))))


def test_a_corner_far_apart_is_flown_by_and_the_path_ends_at_the_last_waypoint() -> None:
    wp = np.array([[0.0, 400.0], [400.0, 400.0]])
    tp = timed_path(_north(), 0.0, np.zeros(2), wp, LIMITS, V, 10.0)
    assert tp.merged == 0
    # The trajectory leaves the first leg and joins the second within a metre of the legs
    # once the 90° turn has settled (it cuts the corner inside it, as a fly-by does).
    d = np.array([
        min(_distance_to_segment(p, np.zeros(2), wp[0]), _distance_to_segment(p, wp[0], wp[1]))
        for p in tp.track_en_m
    ])  # fmt: skip
    ends = tp.track_en_m[:, 0] > 300.0
    assert d[ends].max() < 1.0
    assert np.hypot(*(tp.track_en_m[-1] - wp[-1])) < V * 0.05 + 1e-6
    # Timed: each sample a ground speed's step from the one before.
    step = np.hypot(*np.diff(tp.track_en_m, axis=0).T)
    assert np.allclose(step, V * 0.05, rtol=1e-3)


def test_corners_closer_than_a_turn_are_merged_within_the_roll_limits() -> None:
    # The grid MDP's jog: 45° right, 28 m on, 45° left (the end of chapter 6.1's path).
    wp = np.array([[0.0, 200.0], [20.0, 220.0], [20.0, 400.0]])
    tp = timed_path(_north(), 0.0, np.zeros(2), wp, LIMITS, V, 10.0)
    assert tp.merged >= 1
    s = tp.course.eval(tp.t_s)
    assert float(np.max(LIMITS.ratios(s))) <= 1.0
    # One smooth S-bend: the course never overshoots the jog's 45° and ends north again,
    # the track parallel to the last leg a few metres short of the jog's 20 m.
    assert float(np.max(s.value)) <= math.radians(45.0) + 1e-9
    assert abs(float(s.value[-1])) < math.radians(0.5)
    assert 10.0 < tp.track_en_m[-1, 0] < 20.0
    assert abs(tp.track_en_m[-1, 1] - 400.0) < 1.0


def test_a_path_continues_the_turn_under_way() -> None:
    # A turn begun 1 s ago: the new path's reference agrees with it now in value and rate.
    now = 1.0
    begun = timed_path(_north(), 0.0, np.zeros(2), np.array([[300.0, 300.0]]), LIMITS, V, 10.0)
    tp = timed_path(
        begun.course, now, np.array([3.0, 19.0]), np.array([[0.0, 600.0]]), LIMITS, V, 10.0
    )
    a, b = begun.course.at(now), tp.course.at(now)
    assert abs(a[0] - b[0]) < 1e-12 and abs(a[1] - b[1]) < 1e-12
