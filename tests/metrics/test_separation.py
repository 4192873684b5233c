"""Separation minima and NMAC from sampled states, against closed-form encounters."""

import math

import numpy as np
import pytest

from harness.metrics.separation import SeparationMonitor
from harness.world.state import AircraftState, kinematic_state


def state(t: float, pos, vel, alt: float | None = None) -> AircraftState:
    s = kinematic_state(t, pos, vel, heading_rad=0.0, airspeed_mps=100.0)
    return s if alt is None else kinematic_state(t, pos, vel, alt_msl_m=alt)


def fly(monitor: SeparationMonitor, p_a, v_a, p_b, v_b, t_end: float, dt: float) -> None:
    p_a, v_a, p_b, v_b = (np.asarray(x, dtype=float) for x in (p_a, v_a, p_b, v_b))
    for k in range(round(t_end / dt) + 1):
        t = k * dt
        monitor.update({"a": state(t, p_a + v_a * t, v_a), "b": state(t, p_b + v_b * t, v_b)})


def test_head_on_offset_minimum_found_between_samples() -> None:
    m = SeparationMonitor(["a", "b"], "a")
    # 300 m lateral offset, 3 km apart, closing at 300 m/s: CPA 300 m at t = 10 s.
    # Sampled at 0.7 s, the minimum falls between two samples.
    fly(m, [0, 0, 1000], [0, 150, 0], [300, 3000, 1000], [0, -150, 0], 20.0, 0.7)
    (p,) = m.summaries()
    assert p.min_3d_m == pytest.approx(300.0, abs=1e-6)
    assert p.t_min_3d_s == pytest.approx(10.0, abs=1e-6)
    assert p.min_horizontal_m == pytest.approx(300.0, abs=1e-6)
    assert p.cpa_a_enu_m == pytest.approx((0.0, 1500.0, 1000.0), abs=1e-6)
    assert not p.nmac


def test_vertical_crossing_minimum_is_zero_and_nmac_detected() -> None:
    m = SeparationMonitor(["a", "b"], None)
    # b climbs through a's altitude right over it.
    fly(m, [0, 0, 1000], [0, 100, 0], [0, 0, 900], [0, 100, 10], 20.0, 0.5)
    (p,) = m.summaries()
    assert p.min_vertical_m == pytest.approx(0.0, abs=1e-9)
    assert p.t_min_vertical_s == pytest.approx(10.0, abs=1e-9)
    assert p.nmac and p.t_nmac_s is not None and 6.0 < p.t_nmac_s < 8.0


def test_ownship_pairs_only_when_there_is_an_ownship() -> None:
    assert len(SeparationMonitor(["a", "b", "c", "d"], "a").summaries()) == 3
    assert len(SeparationMonitor(["a", "b", "c", "d"], None).summaries()) == 6


def test_diverging_aircraft_closest_at_the_start() -> None:
    m = SeparationMonitor(["a", "b"], "a")
    fly(m, [0, 0, 1000], [0, -100, 0], [0, 5000, 1000], [0, 100, 0], 10.0, 0.5)
    (p,) = m.summaries()
    assert p.t_min_3d_s == 0.0 and p.min_3d_m == pytest.approx(5000.0)
    assert math.isfinite(p.min_vertical_m)


def test_time_inside_the_threshold_is_measured_between_samples() -> None:
    m = SeparationMonitor(["a", "b"], "a", loss_threshold_m=500.0)
    # Head-on, 300 m lateral offset, closing at 300 m/s: inside 500 m while the along-track
    # distance is below 400 m, i.e. for 800 m / 300 m/s = 2.667 s.
    fly(m, [0, 0, 1000], [0, 150, 0], [300, 3000, 1000], [0, -150, 0], 20.0, 0.7)
    (p,) = m.summaries()
    assert p.time_lost_s == pytest.approx(800.0 / 300.0, rel=1e-6)
    assert p.loss_threshold_m == 500.0


def test_the_float_pair_tracker_matches_the_numpy_reference() -> None:
    """Curved, noisy encounters through both pair trackers: the same minima, times, CPA
    positions, NMAC, loss and well-clear figures, to 1e-9 relative."""
    from dataclasses import asdict

    from harness.metrics.pair_tracker import ReferencePairTracker, _PairTracker

    rng = np.random.default_rng(11)
    lost = 0
    for _ in range(20):
        fast, ref = _PairTracker("a", "b", 1852.0), ReferencePairTracker("a", "b", 1852.0)
        p_a, p_b = rng.normal(0, 300, 3), rng.normal(0, 300, 3) + np.array([0.0, 6000.0, 0.0])
        v_a, v_b = rng.normal([0, 100, 0], 20), rng.normal([0, -100, 0], 20)
        turn = rng.normal(0.0, 0.02)
        for k in range(400):
            t = k / 10.0
            c, s = math.cos(turn * t), math.sin(turn * t)
            va = np.array([c * v_a[0] - s * v_a[1], s * v_a[0] + c * v_a[1], v_a[2]])
            pa = p_a + va * t + rng.normal(0.0, 0.5, 3)
            pb = p_b + v_b * t
            sa = kinematic_state(t, pa, va, alt_msl_m=float(pa[2]) + 0.3)
            sb = kinematic_state(t, pb, v_b, alt_msl_m=float(pb[2]))
            fast.update(sa, sb)
            ref.update(sa, sb)
        got, want = asdict(fast.summary()), asdict(ref.summary())
        assert got.keys() == want.keys()
        for key, value in want.items():
            if isinstance(value, float | tuple):
                assert got[key] == pytest.approx(value, rel=1e-9, abs=1e-9), key
            else:
                assert got[key] == value, key
        lost += want["time_lost_s"] > 0.0
    assert lost >= 5  # the comparison covered losses of separation too


def test_small_uas_well_clear_is_the_2000_ft_by_250_ft_cylinder() -> None:
    # Parallel tracks 500 m apart (inside 2000 ft = 609.6 m), b 60 m above (inside 250 ft =
    # 76.2 m), then b climbs away at 2 m/s: in loss until it is 76.2 m above, 8.1 s later.
    m = SeparationMonitor(["a", "b"], None)
    for k in range(201):
        t = k * 0.1
        a = kinematic_state(t, [0.0, 30.0 * t, 1000.0], [0.0, 30.0, 0.0], alt_msl_m=1000.0)
        z = 1060.0 + 2.0 * t
        b = kinematic_state(t, [500.0, 30.0 * t, z], [0.0, 30.0, 2.0], alt_msl_m=z)
        m.update({"a": a, "b": b})
    (p,) = m.summaries()
    assert p.lowc_small_uas and p.t_lowc_small_uas_s == 0.0
    assert p.time_lowc_small_uas_s == pytest.approx(8.1, abs=0.11)
    # DO-365's volume is larger (4000 ft within 450 ft): lost the whole 20 s.
    assert p.lowc and p.time_lowc_s == pytest.approx(20.0, abs=0.11)
