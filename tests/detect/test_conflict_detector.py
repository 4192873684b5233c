"""The detector's conflict set: τ window, P > P_NA, threat levels and ordering."""

import numpy as np
import pytest

from harness.detect.conflicts import ConflictSet, Detector, DetectorConfig, ThreatLevel
from harness.tracks.track import Track
from harness.world.state import AircraftState, Controls


def own_state(t_s, pos, vel):
    return AircraftState(
        t_s=t_s,
        pos_enu_m=np.asarray(pos, float),
        vel_enu_mps=np.asarray(vel, float),
        lat_deg=45.0,
        lon_deg=-73.0,
        alt_msl_m=float(pos[2]),
        roll_rad=0.0,
        pitch_rad=0.0,
        heading_rad=float(np.arctan2(vel[0], vel[1]) % (2 * np.pi)),
        rates_radps=np.zeros(3),
        airspeed_mps=float(np.linalg.norm(vel)),
        alpha_rad=0.0,
        beta_rad=0.0,
        controls=Controls(0.0, 0.0, 0.0, (0.5,)),
    )


def track(icao, t_s, pos, vel, sig_p=30.0, sig_v=1.0):
    return Track(
        icao=icao,
        callsign=f"T{icao:X}",
        t_s=t_s,
        pos_enu_m=np.asarray(pos, float),
        vel_enu_mps=np.asarray(vel, float),
        cov=np.diag([sig_p**2] * 3 + [sig_v**2] * 3),
        last_update_s=t_s,
        n_updates=10,
    )


OWN = own_state(10.0, [0, 0, 1000], [0, 50, 0])


def test_head_on_is_high_threat_and_fields_are_consistent():
    # Closing at 100 m/s from 3 km with a 300 m lateral offset: τ = 30 s, miss 300 m.
    det = Detector(DetectorConfig(d_safe_m=1852.0, p_na=0.1, lookahead_s=120.0))
    cs = det.detect(OWN, [track(0xABC123, 10.0, [300, 3000, 1000], [0, -50, 0])])
    assert isinstance(cs, ConflictSet) and len(cs) == 1
    c = cs.conflicts[0]
    assert c.icao == 0xABC123 and c.callsign == "TABC123"
    assert c.tau_s == pytest.approx(30.0) and c.t_cpa_s == pytest.approx(40.0)
    assert c.miss_distance_m == pytest.approx(300.0)
    assert c.horizontal_miss_m == pytest.approx(300.0) and c.vertical_miss_m == pytest.approx(0.0)
    np.testing.assert_allclose(c.own_cpa_enu_m, [0, 1500, 1000])
    np.testing.assert_allclose(c.intruder_cpa_enu_m, [300, 1500, 1000])
    np.testing.assert_allclose(c.intruder_cpa_enu_m - c.own_cpa_enu_m, c.miss_vector_m)
    assert c.probability > 0.99 and c.threat_level is ThreatLevel.HIGH
    assert c.sigma_m == pytest.approx(np.hypot(30.0, 30.0 * 1.0))


def test_window_probability_and_levels():
    det = Detector(
        DetectorConfig(d_safe_m=1852.0, p_na=0.1, lookahead_s=120.0, high_threat_tau_s=35.0)
    )
    tracks = [
        track(1, 10.0, [0, 6000, 1000], [0, -50, 0]),  # τ = 60 s, direct hit → LOW
        track(2, 10.0, [0, 2000, 1000], [0, -50, 0]),  # τ = 20 s → HIGH
        track(3, 10.0, [0, 20000, 1000], [0, -50, 0]),  # τ = 200 s > lookahead → none
        track(4, 10.0, [200, 1000, 1000], [0, 80, 0]),  # diverging (τ < 0) → none
        track(5, 10.0, [5000, 3000, 1000], [0, -50, 0]),  # 5 km miss, P ≈ 0 → none
        track(6, 10.0, [100, 500, 1000], [0, 50, 0]),  # co-moving, τ = 0 → none
    ]
    cs = det.detect(OWN, tracks)
    assert cs.icaos == (2, 1)  # soonest first
    assert [c.threat_level for c in cs] == [ThreatLevel.HIGH, ThreatLevel.LOW]
    most = cs.most_serious()
    assert most is not None and most.icao == 2


def test_p_na_threshold_on_a_marginal_miss():
    # Miss of 1852 m exactly: P ≈ 0.5. Conflict with P_NA 0.4, none with P_NA 0.6.
    tr = [track(7, 10.0, [1852, 4000, 1000], [0, -50, 0], sig_p=100.0)]
    p = Detector(DetectorConfig(p_na=0.4)).detect(OWN, tr)
    assert len(p) == 1 and p.conflicts[0].probability == pytest.approx(0.5, abs=0.01)
    assert len(Detector(DetectorConfig(p_na=0.6)).detect(OWN, tr)) == 0


def test_track_at_an_older_time_is_extrapolated():
    # The same intruder given 2 s earlier (and 100 m farther) yields the same CPA.
    now = Detector().detect(OWN, [track(8, 10.0, [300, 3000, 1000], [0, -50, 0])]).conflicts[0]
    old = Detector().detect(OWN, [track(8, 8.0, [300, 3100, 1000], [0, -50, 0])]).conflicts[0]
    assert old.tau_s == pytest.approx(now.tau_s)
    np.testing.assert_allclose(old.miss_vector_m, now.miss_vector_m, atol=1e-9)
    assert old.sigma_m > now.sigma_m  # the older estimate is more uncertain


def test_no_tracks_and_bad_config():
    cs = Detector().detect(OWN, [])
    assert not cs and cs.most_serious() is None and cs.t_s == 10.0
    with pytest.raises(ValueError, match="p_na"):
        DetectorConfig(p_na=1.5)


def _random_tracks(rng, n, t_s):
    out = []
    for k in range(n):
        a = rng.normal(0.0, 1.0, (6, 6))
        cov = a @ a.T * rng.uniform(1.0, 400.0) + np.eye(6)
        out.append(
            Track(
                icao=0x100 + k,
                callsign="",
                t_s=t_s - rng.choice([0.0, 0.1, 0.35]),
                pos_enu_m=rng.normal(0.0, 5000.0, 3),
                vel_enu_mps=rng.normal(0.0, 100.0, 3),
                cov=cov,
                last_update_s=t_s - 0.5,
                n_updates=5,
            )
        )
    return out


FIELDS = (
    "tau_s",
    "miss_vector_m",
    "miss_distance_m",
    "horizontal_miss_m",
    "vertical_miss_m",
    "range_m",
    "sigma_m",
    "probability",
    "own_cpa_enu_m",
    "intruder_cpa_enu_m",
)


def _same_assessment(fast, ref) -> None:
    assert fast.t_s == ref.t_s and fast.icaos == ref.icaos
    for name in FIELDS:
        got, want = getattr(fast, name), getattr(ref, name)
        assert got.shape == want.shape, name
        # 1e-9 relative, with a floor for values that are zero up to rounding.
        scale = max(1.0, float(np.max(np.abs(want)))) if want.size else 1.0
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * scale, err_msg=name)
    np.testing.assert_array_equal(fast.in_conflict, ref.in_conflict)


def test_the_few_track_path_matches_the_vectorised_reference():
    rng = np.random.default_rng(7)
    det = Detector(DetectorConfig(d_safe_m=1852.0, p_na=0.1, lookahead_s=120.0))
    n_conflicts = 0
    for _ in range(300):
        own = own_state(10.0, rng.normal(0.0, 3000.0, 3), rng.normal(0.0, 100.0, 3))
        tracks = _random_tracks(rng, int(rng.integers(1, 5)), 10.0)
        fast, ref = det.assess(own, tracks), det.assess_vectorised(own, tracks)
        _same_assessment(fast, ref)
        n_conflicts += int(ref.in_conflict.sum())
    assert n_conflicts > 10  # the comparison covered conflicts, not only misses


def test_the_few_track_path_matches_on_the_degenerate_geometries():
    det = Detector()
    own = own_state(10.0, [0, 0, 1000], [0, 50, 0])
    cases = [
        track(1, 10.0, [0, 3000, 1000], [0, -50, 0]),  # a direct hit: no miss direction
        track(2, 10.0, [500, 0, 1000], [0, 50, 0]),  # co-moving: no relative velocity
        track(3, 10.0, [0, 0, 1000], [0, 50, 0]),  # co-located and co-moving
        track(4, 10.0, [300, 3000, 1000], [0, -50, 0], sig_p=0.0, sig_v=0.0),  # exact
    ]
    for tr in cases:
        _same_assessment(det.assess(own, [tr]), det.assess_vectorised(own, [tr]))
    _same_assessment(det.assess(own, cases), det.assess_vectorised(own, cases))
