"""The path-following metrics of Figs. 6.5–6.7 on synthetic cases with known answers."""

import math

import numpy as np
import pytest

from harness.metrics.path_tracking import DesiredPath, PathErrorLog, summarise_errors
from harness.smooth.limits import HeadingLimits
from harness.smooth.path import corner_lead_m, smoothed_path_m


def test_fractions_peaks_and_sums_of_known_errors() -> None:
    t = np.arange(10) * 0.1
    ex = np.array([0.1, -0.2, 0.3, -0.34, 0.35, 0.4, -0.5, 0.0, 0.1, -0.55])
    ey = np.array([0.5, -0.9, 0.8, 1.3, 0.0, -0.1, 0.2, 0.3, -0.79, 0.81])
    s = summarise_errors("uav", t, np.column_stack([ex, ey]))
    assert s.samples == 10
    assert s.x_within_fraction == pytest.approx(0.7)  # 0.4, 0.5, 0.55 are outside ±0.35
    assert s.y_within_fraction == pytest.approx(0.7)  # 0.9, 1.3, 0.81 are outside ±0.8
    assert s.x_peak_m == pytest.approx(0.55)
    assert s.y_peak_m == pytest.approx(1.3)
    assert s.x_sum_m == pytest.approx(np.abs(ex).sum())
    assert s.y_sum_m == pytest.approx(np.abs(ey).sum())
    assert s.x_integral_m_s == pytest.approx(np.trapezoid(np.abs(ex), t))
    assert s.duration_s == pytest.approx(0.9)


def test_an_offset_line_has_its_offset_as_the_error() -> None:
    """Flying 0.5 m east of a northbound path: x error 0.5 m, y error 0, all samples."""
    log = PathErrorLog()
    log.start(np.array([[0.0, 0.0], [0.0, 100.0], [0.0, 200.0]]))
    for k in range(50):
        log.sample(0.1 * k, np.array([0.5, 4.0 * k]))
    s = log.summary("uav")
    assert s is not None
    assert s.x_peak_m == pytest.approx(0.5)
    assert s.y_peak_m == pytest.approx(0.0, abs=1e-12)
    assert s.x_within_fraction == 0.0 and s.y_within_fraction == 1.0


def test_the_nearest_point_searches_forward_only() -> None:
    """A path that comes back past its start: the point found moves on, never back."""
    path = DesiredPath(np.array([[0.0, 0.0], [0.0, 100.0], [10.0, 100.0], [10.0, 0.0]]))
    assert np.allclose(path.nearest_m(np.array([2.0, 99.5])), [2.0, 100.0])
    # Near the first leg again, but it was passed: the return leg is nearer than going back.
    assert path.nearest_m(np.array([4.0, 50.0]))[0] == pytest.approx(10.0)


def test_the_smoothed_corner_ends_on_the_next_leg() -> None:
    """A 90° fly-by: the smoothed turn starts its lead before the corner and ends on the
    new leg, its bank within the roll limit (eqs. 75–78)."""
    limits = HeadingLimits(
        airspeed_mps=20.0,
        heading_rate_max_rps=None,
        roll_max_rad=math.radians(45),
        roll_rate_max_rps=math.radians(60),
    )
    lead = corner_lead_m(0.0, math.pi / 2, limits, 20.0, 1.0)
    legs = np.array([[0.0, 400.0], [400.0, 400.0]])
    track = smoothed_path_m(np.zeros(2), 0.0, legs, limits, 20.0, 1.0)
    # Straight north to the turn's start, then the turn ends on the line north = 400 m.
    assert np.allclose(track[1], [0.0, 400.0 - lead])
    turn_end = track[-2]  # the last sample of the turn, before the final waypoint
    assert turn_end[1] == pytest.approx(400.0, abs=0.5)
    assert track[:, 1].max() <= 400.0 + 0.5  # critically damped: no overshoot of the leg
    # A turn flown at the roll limit needs at least the radius V²/(g tan φ_max) = 41 m.
    assert lead > 20.0**2 / (9.80665 * math.tan(math.radians(45)))
