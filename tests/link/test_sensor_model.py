"""Sensor model: publish rate, noise statistics, latency queue, drops and same-seed determinism."""

import numpy as np
import pytest

from harness.link.sensor import AdsbSensor, SensorConfig
from harness.world.frames import EnuFrame
from harness.world.state import kinematic_state

FRAME = EnuFrame(45.47, -73.74, 36.0)
DT_S = 0.02  # [s] simulation step


def truth(t_s, icao_offset_m=0.0):
    pos = [icao_offset_m, 60.0 * t_s, 1000.0]
    return kinematic_state(
        t_s, pos, [0.0, 60.0, 0.0], FRAME, roll_rad=0.1, pitch_rad=0.05, heading_rad=0.0
    )


def run(config, seed, duration_s=10.0, n_intruders=2):
    sensor = AdsbSensor(config, np.random.default_rng(seed))
    out = []
    for k in range(round(duration_s / DT_S) + 1):
        t = k * DT_S
        out += sensor.step(t, {100 + i: truth(t, 1000.0 * i) for i in range(n_intruders)})
    return out


def test_default_rate_and_noise_statistics():
    cfg = SensorConfig()
    assert cfg.rate_hz == 5.0 and cfg.vel_sigma_mps == 1.5 and cfg.att_sigma_rad == 0.01
    samples = run(cfg, seed=1, duration_s=200.0, n_intruders=1)
    times = np.array([s.t_sampled_s for s in samples])
    assert len(samples) == 1001  # 0, 0.2, …, 200 s
    np.testing.assert_allclose(np.diff(times), 0.2, atol=1e-9)
    d_pos = np.array([s.state.pos_enu_m - truth(s.t_sampled_s).pos_enu_m for s in samples])
    d_vel = np.array([s.state.vel_enu_mps - [0.0, 60.0, 0.0] for s in samples])
    d_roll = np.array([s.state.roll_rad - 0.1 for s in samples])
    np.testing.assert_allclose(d_pos.std(axis=0), cfg.pos_sigma_m, rtol=0.1)
    np.testing.assert_allclose(d_vel.std(axis=0), cfg.vel_sigma_mps, rtol=0.1)
    assert d_roll.std() == pytest.approx(cfg.att_sigma_rad, rel=0.1)
    assert abs(d_pos.mean()) < 1.0


def test_geodetic_moves_with_the_enu_noise():
    # The noise is applied in the intruder's own tangent frame, which is tilted against the
    # scenario frame by range / R_earth: the geodetic and ENU positions then differ by a few
    # millimetres, below the 1e-7° (about 1 cm) quantisation of ADS-B positions.
    for s in run(SensorConfig(pos_sigma_m=50.0), seed=2, duration_s=2.0):
        back = FRAME.to_enu(s.state.lat_deg, s.state.lon_deg, s.state.alt_msl_m)
        noise = np.linalg.norm(
            s.state.pos_enu_m - truth(s.t_sampled_s, 1000.0 * (s.icao - 100)).pos_enu_m
        )
        tilt = np.linalg.norm(s.state.pos_enu_m[:2]) / 6.3e6
        assert np.linalg.norm(back - s.state.pos_enu_m) <= 5e-3 + 2 * noise * tilt


def test_latency_queue_and_drops():
    samples = run(SensorConfig(latency_s=0.35), seed=3, duration_s=5.0)
    for s in samples:
        assert s.t_delivered_s == pytest.approx(s.t_sampled_s + 0.35)
    # Delivered at the first step at or after sampling + latency; nothing sampled after
    # 5 − 0.35 s is out yet.
    assert max(s.t_sampled_s for s in samples) <= 5.0 - 0.35 + 1e-9
    dropped = run(SensorConfig(drop_prob=0.3), seed=4, duration_s=100.0)
    kept = len(dropped) / (2 * 501)
    assert kept == pytest.approx(0.7, abs=0.04)


def test_same_seed_same_samples():
    a = run(SensorConfig(drop_prob=0.2, latency_s=0.1), seed=42)
    b = run(SensorConfig(drop_prob=0.2, latency_s=0.1), seed=42)
    c = run(SensorConfig(drop_prob=0.2, latency_s=0.1), seed=43)
    key = [(s.icao, s.t_sampled_s, *s.state.pos_enu_m) for s in a]
    assert key == [(s.icao, s.t_sampled_s, *s.state.pos_enu_m) for s in b]
    assert key != [(s.icao, s.t_sampled_s, *s.state.pos_enu_m) for s in c]


def test_config_validation():
    with pytest.raises(ValueError, match="drop_prob"):
        SensorConfig(drop_prob=1.5)
    with pytest.raises(ValueError, match="rate_hz"):
        SensorConfig(rate_hz=0.0)


def test_zero_noise_delivers_the_truth_itself():
    """Nothing to add, nothing to convert: the geodetic position is the truth's, exactly."""
    cfg = SensorConfig(pos_sigma_m=0.0, vel_sigma_mps=0.0, att_sigma_rad=0.0)
    sensor = AdsbSensor(cfg, np.random.default_rng(1))
    t = truth(3.0)
    (sample,) = sensor.step(3.0, {100: t})
    s = sample.state
    assert (s.lat_deg, s.lon_deg, s.alt_msl_m) == (t.lat_deg, t.lon_deg, t.alt_msl_m)
    np.testing.assert_array_equal(s.pos_enu_m, t.pos_enu_m)
    np.testing.assert_array_equal(s.vel_enu_mps, t.vel_enu_mps)


def test_noisy_geodetic_position_moves_with_the_enu_noise():
    """The noisy lat/lon/alt is the truth moved by the ENU noise (pymap3d reference, 1 mm)."""
    import pymap3d

    sensor = AdsbSensor(SensorConfig(), np.random.default_rng(2))
    for k in range(20):
        t = truth(0.2 * k)
        (sample,) = sensor.step(0.2 * k, {100: t})
        d = sample.state.pos_enu_m - t.pos_enu_m
        ref = pymap3d.enu2geodetic(*d, t.lat_deg, t.lon_deg, t.alt_msl_m)
        got = (sample.state.lat_deg, sample.state.lon_deg, sample.state.alt_msl_m)
        gap = np.subtract(pymap3d.geodetic2ecef(*got), pymap3d.geodetic2ecef(*ref))
        assert np.linalg.norm(gap) < 1e-3
