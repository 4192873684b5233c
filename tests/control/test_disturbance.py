"""The weather terms of the energy controller: the gust split of the air data, the lateral
disturbance observer and the roll-rate margin, each against a case whose answer is known."""

import math

import numpy as np
import pytest

from harness.control.disturbance import AccelerationObserver, RollRateMargin
from harness.control.gust import CALM, GustEstimator

_LEVEL = (0.0, 0.0, 0.0)  # wings level, pitch 0, heading north


def test_calm_air_and_a_steady_wind_have_no_gust_part() -> None:
    est = GustEstimator(10.0)
    v = np.array([0.0, 150.0, 0.0])
    assert est.update(v, None, _LEVEL, 0.01) == CALM
    wind = np.array([7.0, -3.0, 0.0])
    for _ in range(100):
        assert est.update(v + wind, wind, _LEVEL, 0.01) == CALM


def test_round_off_in_the_wind_is_not_a_gust() -> None:
    est = GustEstimator(10.0)
    v = np.array([0.0, 80.0, -5.0])
    rng = np.random.default_rng(3)
    parts = [est.update(v, 1e-13 * rng.normal(size=3), _LEVEL, 0.01) for _ in range(3000)]
    assert all(p == CALM and not p.moving for p in parts)


def test_a_head_gust_is_the_gust_part_of_the_airspeed_then_becomes_the_wind() -> None:
    est = GustEstimator(10.0)
    v = np.array([0.0, 150.0, 0.0])  # flying north at 150 m/s over ground
    est.update(v, np.zeros(3), _LEVEL, 0.01)
    gust = np.array([0.0, -5.0, 0.0])  # 5 m/s from ahead: +5 m/s of airspeed
    first = est.update(v, gust, _LEVEL, 0.01)
    assert first.airspeed_mps == pytest.approx(5.0, abs=0.01)
    for _ in range(int(30.0 / 0.01)):  # three time constants later it is the steady wind
        last = est.update(v, gust, _LEVEL, 0.01)
    assert abs(last.airspeed_mps) < 0.05 * 5.0


def test_an_up_gust_is_the_gust_part_of_the_angle_of_attack() -> None:
    est = GustEstimator(10.0)
    v = np.array([0.0, 150.0, 0.0])
    est.update(v, np.zeros(3), _LEVEL, 0.01)
    part = est.update(v, np.array([0.0, 0.0, 3.0]), _LEVEL, 0.01)  # 3 m/s upward
    assert part.alpha_rad == pytest.approx(math.atan2(3.0, 150.0), rel=1e-3)


def test_the_observer_learns_a_constant_disturbance_and_cancels_it() -> None:
    dt, d_true = 1.0 / 60.0, (0.05, -0.02)  # rad/s² the model does not know
    obs = AccelerationObserver(0.02)
    p = r = 0.0
    for _ in range(120):
        d = obs.observe(p, r, dt)
        asked = (0.0 - d[0], 0.0 - d[1])  # the law wants no acceleration at all
        obs.asked(p, r, *asked, saturated=False)
        p += (asked[0] + d_true[0]) * dt
        r += (asked[1] + d_true[1]) * dt
    assert obs.estimate_radps2 == pytest.approx(d_true, rel=1e-6)
    p_before = p
    d = obs.observe(p, r, dt)
    p += (-d[0] + d_true[0]) * dt
    assert abs(p - p_before) < 1e-9  # the rate no longer drifts


def test_the_margin_is_three_and_a_half_sigma_of_the_steady_error_and_ignores_the_turns() -> None:
    rng = np.random.default_rng(1)
    m, dt, sigma = RollRateMargin(window_s=30.0, settle_s=5.0), 1.0 / 60.0, 0.004
    t = 0.0
    for _ in range(int(300 / dt)):
        turning = 100.0 <= t < 110.0  # a roll-in: its lag error must not count
        error = 0.05 if turning or 110.0 <= t < 115.0 else sigma * rng.normal()
        m.update(t, error, 0.05 if turning else 0.0, dt)
        t += dt
    assert m.margin_rps == pytest.approx(3.5 * sigma, rel=0.15)
