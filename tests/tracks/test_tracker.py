"""The CV Kalman tracker follows noisy straight and turning intruders well inside the raw noise."""

import math

import numpy as np
import pytest

from harness.link.adsb import AdsbEncoder, AdsbIdentity
from harness.link.receiver import LinkReceiver
from harness.link.sensor import AdsbSensor, SensorConfig
from harness.tracks.tracker import Tracker, TrackerConfig
from harness.world.frames import EnuFrame
from harness.world.state import kinematic_state

FRAME = EnuFrame(45.47, -73.74, 36.0)
DT_S = 0.05  # [s] simulation step
SENSOR = SensorConfig(pos_sigma_m=10.0, vel_sigma_mps=1.5)
ICAO = 0x500001


def state(t_s, pos, vel):
    return kinematic_state(t_s, pos, vel, FRAME, heading_rad=0.0, airspeed_mps=60.0)


def straight(t):
    return state(t, [-2000 + 50 * t, 1000 + 30 * t, 900 + 1.5 * t], [50, 30, 1.5])


def turning(t):
    # 60 m/s, 3°/s coordinated turn (centripetal ≈ 3.1 m/s²) after 20 s of straight flight.
    v, omega = 60.0, math.radians(3.0)
    if t < 20.0:
        return state(t, [v * t, 0.0, 1000.0], [v, 0.0, 0.0])
    r, a = v / omega, omega * (t - 20.0)
    pos = [20.0 * v + r * math.sin(a), -r * (1.0 - math.cos(a)), 1000.0]
    return state(t, pos, [v * math.cos(a), -v * math.sin(a), 0.0])


def fly(truth_fn, duration_s, seed, settle_s=10.0):
    sensor = AdsbSensor(SENSOR, np.random.default_rng(seed))
    enc, rx = AdsbEncoder(), LinkReceiver(FRAME)
    tracker = Tracker(TrackerConfig.from_sensor(SENSOR))
    ident = AdsbIdentity(ICAO, "TRK")
    track_err, raw_err, nees = [], [], []
    for k in range(round(duration_s / DT_S) + 1):
        t = k * DT_S
        truth = truth_fn(t)
        samples = sensor.step(t, {ICAO: truth})
        reports = rx.receive([enc.encode(s.state, ident) for s in samples], t)
        tracks = tracker.step(t, reports)
        if t < settle_s:
            continue
        for r in reports:
            raw_err.append(np.linalg.norm(r.pos_enu_m - truth.pos_enu_m))
        (tr,) = tracks
        e = tr.pos_enu_m - truth.pos_enu_m
        track_err.append(np.linalg.norm(e))
        nees.append(float(e @ np.linalg.solve(tr.cov[:3, :3], e)))
    rms = lambda x: float(np.sqrt(np.mean(np.square(x))))  # noqa: E731
    return rms(track_err), rms(raw_err), float(np.mean(nees)), tracker


def test_straight_intruder():
    track_rms, raw_rms, nees, _ = fly(straight, 120.0, seed=10)
    assert raw_rms == pytest.approx(10.0 * math.sqrt(3), rel=0.1)
    assert track_rms < 0.3 * raw_rms  # measured ≈ 0.16–0.17
    assert 1.0 < nees < 6.0  # the covariance is consistent with the error (3 on average)


def test_turning_intruder():
    track_rms, raw_rms, _, _ = fly(turning, 120.0, seed=11, settle_s=25.0)
    assert track_rms < 0.35 * raw_rms  # measured ≈ 0.17–0.20


def test_prediction_between_reports_and_stale_drop():
    tracker = Tracker(TrackerConfig(stale_after_s=5.0))
    enc, rx = AdsbEncoder(), LinkReceiver(FRAME)
    ident = AdsbIdentity(ICAO)
    exact = SensorConfig(pos_sigma_m=0.0, vel_sigma_mps=0.0, att_sigma_rad=0.0)
    sensor = AdsbSensor(exact, np.random.default_rng(0))
    for k in range(41):  # 2 s of perfect reports
        t = k * DT_S
        rep = rx.receive(
            [enc.encode(s.state, ident) for s in sensor.step(t, {ICAO: straight(t)})], t
        )
        tracker.update(rep)
    (tr,) = tracker.tracks_at(3.3)  # 1.3 s after the last report
    np.testing.assert_allclose(tr.pos_enu_m, straight(3.3).pos_enu_m, atol=0.5)
    assert tr.t_s == 3.3 and tr.age_s == pytest.approx(1.3)
    assert tr.pos_sigma_m[0] > tracker.tracks_at(2.0)[0].pos_sigma_m[0]  # uncertainty grows
    assert tracker.step(6.9, []) != []  # 4.9 s of silence: kept
    assert tracker.step(7.1, []) == [] and len(tracker) == 0  # 5.1 s: dropped


def test_old_reports_ignored_and_same_seed_same_tracks():
    a = fly(straight, 15.0, seed=3)[3].tracks_at(15.0)[0]
    b = fly(straight, 15.0, seed=3)[3].tracks_at(15.0)[0]
    np.testing.assert_array_equal(a.pos_enu_m, b.pos_enu_m)
    np.testing.assert_array_equal(a.cov, b.cov)
    tracker = fly(straight, 15.0, seed=3)[3]
    enc, rx = AdsbEncoder(), LinkReceiver(FRAME)
    old = rx.receive([enc.encode(straight(1.0), AdsbIdentity(ICAO))], 1.0)
    tracker.update(old)
    assert tracker.n_ignored_old == 1
    np.testing.assert_array_equal(tracker.tracks_at(15.0)[0].pos_enu_m, a.pos_enu_m)


def _textbook_update(x, cov, z, r_diag, psd_h, psd_v, dt):
    """One predict-update of the CV filter written out with H, the reference for the
    tracker's full-measurement path (where H = I is dropped)."""
    from harness.tracks.tracker import process_noise, transition

    f = transition(dt)
    x, cov = f @ x, f @ cov @ f.T + process_noise(abs(dt), psd_h, psd_v)
    h, r = np.eye(6), np.diag(r_diag)
    s = h @ cov @ h.T + r
    gain = np.linalg.solve(s, h @ cov).T
    i_kh = np.eye(6) - gain @ h
    cov = i_kh @ cov @ i_kh.T + gain @ r @ gain.T
    return x + gain @ (z - h @ x), 0.5 * (cov + cov.T)


def test_the_full_measurement_update_matches_the_textbook_filter():
    sensor = AdsbSensor(SENSOR, np.random.default_rng(4))
    receiver = LinkReceiver(FRAME)
    encoder = AdsbEncoder()
    tracker = Tracker(TrackerConfig.from_sensor(SENSOR))
    ident = AdsbIdentity(ICAO, "TURN")
    x = cov = None
    c = tracker.config
    r_diag = [c.pos_sigma_m**2] * 3 + [c.vel_sigma_mps**2] * 3
    t_last = 0.0
    for k in range(round(40.0 / DT_S)):
        t = k * DT_S
        for sample in sensor.step(t, {ICAO: turning(t)}):
            for report in receiver.receive([encoder.encode(sample.state, ident)], t):
                z = np.concatenate([report.pos_enu_m, report.vel_enu_mps])
                tracker.update([report])
                if x is None:
                    x, cov = z, np.diag(r_diag)
                else:
                    x, cov = _textbook_update(
                        x, cov, z, r_diag, c.accel_psd_h_m2ps3, c.accel_psd_v_m2ps3, t - t_last
                    )
                t_last = t
    (track,) = tracker.tracks_at(t_last)
    np.testing.assert_allclose(track.pos_enu_m, x[:3], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(track.vel_enu_mps, x[3:], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(track.cov, cov, rtol=1e-12, atol=1e-12)


def test_transition_and_process_noise_are_the_written_out_matrices():
    from harness.tracks.tracker import process_noise, transition

    dt, qh, qv = 0.35, 1.0, 0.1
    f = np.eye(6)
    f[:3, 3:] = dt * np.eye(3)
    q = np.zeros((6, 6))
    for axis, psd in enumerate((qh, qh, qv)):
        q[axis, axis] = psd * dt**3 / 3.0
        q[axis, axis + 3] = q[axis + 3, axis] = psd * dt**2 / 2.0
        q[axis + 3, axis + 3] = psd * dt
    np.testing.assert_array_equal(transition(dt), f)
    np.testing.assert_array_equal(process_noise(dt, qh, qv), q)


def _report(icao, t_s, pos, vel):
    from harness.link.adsb import AdsbFlags, AdsbReport, EmitterType

    nan = float("nan")
    return AdsbReport(
        t_s=t_s,
        icao=icao,
        callsign="",
        emitter_type=EmitterType.LIGHT,
        squawk=None,
        flags=AdsbFlags(0),
        tslc_s=0.0,
        lat_deg=nan,
        lon_deg=nan,
        alt_m=nan,
        pos_enu_m=np.asarray(pos, dtype=float),
        vel_enu_mps=np.asarray(vel, dtype=float),
        course_rad=nan,
        ground_speed_mps=nan,
        vertical_speed_mps=nan,
    )


def test_the_per_axis_filter_matches_the_6x6_reference():
    """Two intruders, irregular report times, reports without altitude or without velocity,
    an out-of-date report and a gap that drops a track: the float filter gives the 6 × 6
    numpy reference's tracks to 1e-9 relative."""
    from harness.tracks.tracker import ReferenceTracker

    rng = np.random.default_rng(9)
    config = TrackerConfig(pos_sigma_m=8.0, vel_sigma_mps=1.2, stale_after_s=3.0)
    fast, ref = Tracker(config), ReferenceTracker(config)
    nan = float("nan")
    t = 0.0
    compared = 0
    for k in range(600):
        t += float(rng.choice([0.1, 0.2, 0.05]))
        reports = []
        for icao, v in ((0x10, [60.0, 10.0, 1.0]), (0x20, [-40.0, 30.0, -2.0])):
            if icao == 0x20 and 200 <= k < 260:
                continue  # a gap: the track goes stale and starts again
            if rng.random() < 0.3:
                continue
            pos = np.array(v) * t + rng.normal(0.0, 8.0, 3)
            vel = np.array(v) + rng.normal(0.0, 1.2, 3)
            kind = rng.random()
            if kind < 0.1:
                pos[2] = nan  # no altitude
            elif kind < 0.2:
                vel[:] = nan  # no velocity
            elif kind < 0.25:
                vel[2] = nan  # no vertical speed
            t_report = t - 0.5 if rng.random() < 0.03 else t  # now and then an old one
            reports.append(_report(icao, t_report, pos, vel))
        got, want = fast.step(t, reports), ref.step(t, reports)
        assert [g.icao for g in got] == [w.icao for w in want]
        for g, w in zip(got, want, strict=True):
            for name in ("pos_enu_m", "vel_enu_mps", "cov"):
                a, b = getattr(g, name), getattr(w, name)
                np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(b).max())
            assert (g.t_s, g.last_update_s, g.n_updates) == (w.t_s, w.last_update_s, w.n_updates)
            assert not g.pos_enu_m.flags.writeable and not g.cov.flags.writeable
            compared += 1
    assert fast.n_ignored_old == ref.n_ignored_old > 0
    assert compared > 800
