"""The strict path-following error: against the timed reference, along and across track,
never reset at a new plan (the lenient reading resets, and has no along-track error)."""

import numpy as np
import pytest

from harness.metrics.path_tracking import PathErrorLog
from harness.metrics.timed_tracking import TimedPathErrorLog

V = 20.0  # [m/s]
EAST = np.array([[0.0, 0.0], [2000.0, 0.0]])


def _fly(log: TimedPathErrorLog, t0: float, t1: float, pos_at) -> None:
    for t in np.arange(t0, t1, 0.1):
        log.sample(float(t), pos_at(float(t)))


def test_flying_the_reference_on_time_is_no_error() -> None:
    log = TimedPathErrorLog()
    log.start(0.0, EAST, V, EAST[0])
    _fly(log, 0.0, 50.0, lambda t: np.array([V * t, 0.0]))
    s = log.summary("uav")
    assert s is not None
    assert s.xy.x_peak_m == pytest.approx(0.0, abs=1e-9)
    assert s.along_peak_m == pytest.approx(0.0, abs=1e-9)
    assert s.xy.x_within_fraction == 1.0


def test_lagging_the_clock_is_an_along_track_error_and_an_offset_a_cross_track_one() -> None:
    log = TimedPathErrorLog()
    log.start(0.0, EAST, V, EAST[0])
    # 2 s late (40 m behind the clock), 1 m north of the path (left of an eastbound course).
    _fly(log, 0.0, 50.0, lambda t: np.array([V * (t - 2.0), 1.0]))
    s = log.summary("uav")
    assert s is not None
    assert s.along_final_m == pytest.approx(-2.0 * V)
    assert s.along_rms_m == pytest.approx(2.0 * V)
    assert s.cross_rms_m == pytest.approx(1.0)
    assert s.xy.x_within_fraction == 0.0 and s.xy.y_within_fraction == 0.0


def test_a_new_plan_carries_the_lag_on_where_the_lenient_reading_resets_it() -> None:
    strict, lenient = TimedPathErrorLog(), PathErrorLog()
    strict.start(0.0, EAST, V, EAST[0])
    lenient.start(EAST)

    def late(t: float) -> np.ndarray:
        return np.array([V * (t - 1.0), 0.0])  # 20 m behind the clock all along

    for t in np.arange(1.0, 30.0, 0.1):
        strict.sample(float(t), late(float(t)))
        lenient.sample(float(t), late(float(t)))
    # A replan at t = 30 s from the aircraft's position, turning north.
    here = late(30.0)
    north = np.array([here, here + np.array([0.0, 1000.0])])
    strict.start(30.0, north, V, here)
    lenient.start(north)

    def up(t: float) -> np.ndarray:
        return here + np.array([0.0, V * (t - 30.0)])  # flies the new path from its start, on time

    for t in np.arange(30.0, 60.0, 0.1):
        strict.sample(float(t), up(float(t)))
        lenient.sample(float(t), up(float(t)))
    s, s_len = strict.summary("uav"), lenient.summary("uav")
    assert s is not None and s_len is not None
    assert s.plans == 2
    assert s_len.x_peak_m == pytest.approx(0.0, abs=1e-9)  # lenient: nothing to see
    assert s_len.y_peak_m == pytest.approx(0.0, abs=1e-9)
    # Strict: the reference was 20 m ahead on the old leg and stays 20 m ahead on the new.
    assert s.along_final_m == pytest.approx(-20.0)
    assert s.xy.y_peak_m == pytest.approx(20.0)


def test_between_plans_the_reference_flies_on() -> None:
    log = TimedPathErrorLog()
    log.start(0.0, EAST, V, EAST[0])
    log.stop(10.0)  # e.g. a heading plan: no samples while it flies
    log.sample(12.0, np.array([0.0, 0.0]))
    assert log.summary("uav") is None or log.summary("uav").xy.samples == 0
    here = np.array([V * 20.0, 0.0])  # at t = 20 s, on time
    log.start(20.0, np.array([here, here + np.array([1000.0, 0.0])]), V, here)
    log.sample(25.0, here + np.array([V * 5.0, 0.0]))
    s = log.summary("uav")
    assert s is not None and s.xy.x_peak_m == pytest.approx(0.0, abs=1e-6)
