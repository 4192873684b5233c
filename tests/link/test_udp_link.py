"""The full link over real UDP on 127.0.0.1: sensor → ADS-B → socket → receiver → tracker."""

import time

import numpy as np
import pytest

from harness.link.adsb import AdsbEncoder, AdsbIdentity
from harness.link.receiver import LinkReceiver, ReceiverConfig
from harness.link.sensor import AdsbSensor, SensorConfig
from harness.link.udp import LOOPBACK, UdpEndpoint
from harness.tracks.tracker import Tracker, TrackerConfig
from harness.world.frames import EnuFrame
from harness.world.state import kinematic_state

FRAME = EnuFrame(45.47, -73.74, 36.0)


def state(t_s, pos, vel):
    return kinematic_state(t_s, pos, vel, FRAME, heading_rad=0.0, airspeed_mps=60.0)


def drain_until(rx: UdpEndpoint, n: int, timeout_s: float = 5.0) -> list[bytes]:
    got: list[bytes] = []
    deadline = time.monotonic() + timeout_s
    while len(got) < n and time.monotonic() < deadline:
        got += rx.drain()
        if len(got) < n:
            time.sleep(0.001)
    return got


def test_endpoints_bind_distinct_free_ports():
    with UdpEndpoint() as a, UdpEndpoint() as b:
        assert a.address[0] == LOOPBACK and a.port > 0 and b.port > 0 and a.port != b.port
        assert a.drain() == []
        with pytest.raises(ValueError, match="destination"):
            a.send(b"x")


def test_n_reports_through_the_socket_all_decoded():
    n = 400
    enc = AdsbEncoder()
    sent = [
        enc.encode(state(0.0, [10.0 * k, 5.0 * k, 900.0], [0, 60, 0]), AdsbIdentity(0x300000 + k))
        for k in range(n)
    ]
    with UdpEndpoint() as rx, UdpEndpoint(peer=("127.0.0.1", 0)) as tx:
        tx.peer = rx.address
        for data in sent:
            tx.send(data)
        got = drain_until(rx, n)
    assert got == sent  # loopback keeps order and content
    receiver = LinkReceiver(FRAME, ReceiverConfig(max_datagrams_per_tick=n))
    reports = receiver.receive(got, t_s=0.0)
    assert [r.icao for r in reports] == [0x300000 + k for k in range(n)]
    assert receiver.counts.rejected == 0
    for k, r in enumerate(reports):
        np.testing.assert_allclose(r.pos_enu_m, [10.0 * k, 5.0 * k, 900.0], atol=0.01)


def test_sensor_to_tracker_over_udp():
    # Two intruders flying straight; 20 s of 5 Hz noisy reports through a real socket.
    dt, sensor_cfg = 0.05, SensorConfig(pos_sigma_m=15.0, vel_sigma_mps=1.5)
    sensor = AdsbSensor(sensor_cfg, np.random.default_rng(8))
    enc = AdsbEncoder()
    idents = {0x400001: AdsbIdentity(0x400001, "ONE"), 0x400002: AdsbIdentity(0x400002, "TWO")}
    receiver = LinkReceiver(FRAME, ReceiverConfig(allowed_icaos=frozenset(idents)))
    tracker = Tracker(TrackerConfig.from_sensor(sensor_cfg))

    def truths(t):
        return {
            0x400001: state(t, [-3000 + 60 * t, 2000, 900], [60, 0, 0]),
            0x400002: state(t, [1000, 5000 - 45 * t, 1200 - 2 * t], [0, -45, -2]),
        }

    errors = []
    with UdpEndpoint() as rx, UdpEndpoint() as tx:
        tx.peer = rx.address
        for k in range(round(20.0 / dt) + 1):
            t = k * dt
            for s in sensor.step(t, truths(t)):
                tx.send(enc.encode(s.state, idents[s.icao]))
            tracks = tracker.step(t, receiver.receive(rx.drain(), t))
            if t >= 10.0:  # after the filter has settled
                truth = truths(t)
                errors += [np.linalg.norm(tr.pos_enu_m - truth[tr.icao].pos_enu_m) for tr in tracks]
    assert sorted(tracker.icaos) == sorted(idents)
    assert receiver.counts.rejected == 0 and receiver.counts.accepted >= 2 * 100 - 10
    raw_rms = 15.0 * np.sqrt(3)
    assert np.sqrt(np.mean(np.square(errors))) < 0.5 * raw_rms
