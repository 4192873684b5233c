"""The sensing stage in real runs: ADS-B over real UDP, tracks, detection, ground station,
hostile input — with real JSBSim aircraft and real sockets on 127.0.0.1."""

import contextlib
import json
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from pymavlink.dialects.v20 import common as mavlink

from harness.run.runner import run_scenario
from harness.scenario import load_scenario_text

SCENARIO = """\
schema_version: 1
name: sense_test
seed: 5
duration_s: {duration}
origin: {{lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}}
aircraft:
  - id: own
    role: ownship
    model: "737"
    icao: 0xC0FFEE
    initial: {{position: {{enu_m: [0, -4500, 3000]}}, heading_deg: 0, airspeed_mps: 150}}
  - id: intr
    role: intruder
    model: "737"
    icao: 0xABC123
    initial: {{position: {{enu_m: [300, 4500, 3000]}}, heading_deg: 180, airspeed_mps: 150}}
link:
  receiver: {{port: {station_port}}}
  ground_station: {gcs}
  sensor: {{pos_sigma_m: 10, vel_sigma_mps: 1.5, att_sigma_rad: 0.01, latency_s: 0.2}}
expect:
  detection: {{all_conflicts_alerted: true, no_link_loss: true}}
"""


# Sends the length-prefixed datagrams read from stdin at the port, round and round,
# about 5 000 a second, until SIGTERM, on which it prints how many it sent and exits 0.
ATTACKER = """
import signal, socket, sys, time
port = int(sys.argv[1]); blob = open(sys.argv[2], "rb").read(); items = []; i = 0
while i < len(blob):
    n = int.from_bytes(blob[i:i + 2], "big"); items.append(blob[i + 2:i + 2 + n]); i += 2 + n
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); sent = 0
def done(*_):
    print(sent, flush=True); sys.exit(0)
signal.signal(signal.SIGTERM, done)
sys.stdin.readline()  # the go
while True:
    for d in items:
        s.sendto(d, ("127.0.0.1", port)); sent += 1
        if sent % 5 == 0:
            time.sleep(0.001)
"""


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def text(duration: float = 20.0, station_port: int = 0, gcs: str = "null") -> str:
    return SCENARIO.format(duration=duration, station_port=station_port, gcs=gcs)


def topic_data(path: Path, topic: str) -> list[bytes]:
    with open(path, "rb") as f:
        return [m.data for _s, _c, m in make_reader(f).iter_messages(topics=[topic])]


def test_intruder_is_tracked_and_alerted_through_the_link(tmp_path: Path) -> None:
    t = text(duration=40)
    result = run_scenario(load_scenario_text(t), t, tmp_path / "run.mcap")
    s = result.summary
    assert s.link is not None
    # 5 Hz for 40 s, minus the reports still in the 0.2 s latency queue at the end.
    assert 198 <= s.link.feed_sent <= 200
    assert s.link.counts["accepted"] == s.link.feed_sent and s.link.missing == 0
    (det,) = s.detection
    assert det.tracked and det.first_alert_s is not None and det.first_alert_s < 1.0
    # From a fresh track the prediction is rough; once the track has settled (after 10 s) the
    # predicted miss distance stays within 50 m of the true closest approach (about 300 m).
    late = [
        a["miss_distance_m"]
        for m in map(json.loads, topic_data(result.log_path, "/sa/detections"))
        if 10.0 <= m["t_s"] <= 28.0
        for a in m["assessments"]
    ]
    assert late and max(abs(x - det.actual_min_3d_m) for x in late) < 50.0
    assert det.warning_time_s == pytest.approx(30.0, abs=1.0)
    # Tracks follow the truth, latency compensated, to well below the 10 m report noise.
    truth = {
        round(m["t_s"], 3): m["pos_enu_m"]
        for m in map(json.loads, topic_data(result.log_path, "/aircraft/intr/state"))
    }
    errors = [
        float(np.linalg.norm(np.array(m["tracks"][0]["pos_enu_m"]) - truth[round(m["t_s"], 3)]))
        for m in map(json.loads, topic_data(result.log_path, "/sa/tracks"))
        if m["t_s"] >= 10.0 and round(m["t_s"], 3) in truth
    ]
    assert len(errors) > 100 and float(np.sqrt(np.mean(np.square(errors)))) < 5.0


def test_same_seed_gives_the_same_link_tracks_and_detections(tmp_path: Path) -> None:
    t = text(duration=10)
    a = run_scenario(load_scenario_text(t), t, tmp_path / "a.mcap")
    b = run_scenario(load_scenario_text(t), t, tmp_path / "b.mcap")
    for topic in ("/link/datagrams", "/sa/tracks", "/sa/detections"):
        da, db = topic_data(a.log_path, topic), topic_data(b.log_path, topic)
        assert da and da == db, topic


def test_ground_station_sees_ownship_and_collision(tmp_path: Path) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as gcs:
        gcs.bind(("127.0.0.1", 0))
        gcs.settimeout(0.0)
        port = gcs.getsockname()[1]
        t = text(duration=5, gcs=f"{{port: {port}}}")
        run_scenario(load_scenario_text(t), t, None)
        parser = mavlink.MAVLink(None)
        parser.robust_parsing = True
        seen: dict[str, list] = {}
        while True:
            try:
                data = gcs.recv(65535)
            except BlockingIOError:
                break
            for msg in parser.parse_buffer(data) or []:
                seen.setdefault(msg.get_type(), []).append(msg)
    assert len(seen["HEARTBEAT"]) == 5
    assert seen["HEARTBEAT"][0].type == mavlink.MAV_TYPE_FIXED_WING
    assert len(seen["GLOBAL_POSITION_INT"]) == len(seen["ATTITUDE"]) == 25
    gpi = seen["GLOBAL_POSITION_INT"][0]
    assert gpi.alt == pytest.approx(3_000_000, abs=5000)  # mm
    assert gpi.vx == pytest.approx(15000, abs=50)  # north, cm/s
    collision = seen["COLLISION"][-1]
    assert collision.id == 0xABC123 and collision.src == mavlink.MAV_COLLISION_SRC_ADSB
    assert collision.threat_level == mavlink.MAV_COLLISION_THREAT_LEVEL_HIGH
    assert 0 < collision.time_to_minimum_delta < 30
    assert collision.horizontal_minimum_delta == pytest.approx(300, abs=100)


def _hostile_batch(rng: np.random.Generator) -> list[bytes]:
    """Random bytes, a valid ADS-B for an unknown ICAO, one claiming the ownship's, a bad CRC."""
    mav = mavlink.MAVLink(None, srcSystem=9, srcComponent=mavlink.MAV_COMP_ID_ADSB)

    def adsb(icao: int, lat_deg: float = 45.5) -> bytes:
        msg = mavlink.MAVLink_adsb_vehicle_message(
            icao,
            round(lat_deg * 1e7),
            -736000000,
            1,
            3_000_000,
            0,
            15000,
            0,
            b"EVIL",
            2,
            1,
            0x1FF,
            0,
        )
        return bytes(msg.pack(mav))

    bad_crc = bytearray(adsb(0xABC123))
    bad_crc[-1] ^= 0xFF
    return [
        bytes(rng.integers(0, 256, int(rng.integers(1, 300)), dtype=np.uint8)),
        adsb(0x123456),  # unknown address
        adsb(0xC0FFEE),  # claims to be the ownship
        adsb(0xABC123, lat_deg=46.0),  # the real intruder's address, 55 km from its track
        bytes(bad_crc),
    ]


def test_hostile_datagrams_are_counted_and_valid_reports_all_arrive(tmp_path: Path) -> None:
    port = free_port()
    t = text(duration=10, station_port=port)
    clean = run_scenario(load_scenario_text(t), t, tmp_path / "clean.mcap")
    rng = np.random.default_rng(1)
    batches = [d for _ in range(500) for d in _hostile_batch(rng)]
    blob = tmp_path / "hostile.bin"
    blob.write_bytes(b"".join(len(d).to_bytes(2, "big") + d for d in batches))
    attacker = subprocess.Popen(
        [sys.executable, "-c", ATTACKER, str(port), str(blob)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
    )
    assert attacker.stdin is not None and attacker.stdout is not None
    stdin = attacker.stdin

    def go(_t_s: float) -> None:
        # The attack starts a simulated second in, once the intruder's track holds several
        # genuine fixes (a spoofed fix that came first would be the one its later reports are
        # held to: the receiver keeps an address's first track).
        if not stdin.closed:
            stdin.write(b"go\n")
            stdin.close()

    try:
        fuzzed = run_scenario(load_scenario_text(t), t, tmp_path / "fuzzed.mcap", progress=go)
    finally:
        attacker.terminate()  # SIGTERM: the attacker prints how many datagrams it sent
        reply = attacker.stdout.read()
        attacker.wait(timeout=10)
    assert attacker.returncode == 0 and reply.strip().isdigit(), (attacker.returncode, reply)
    sent = int(reply)
    link = fuzzed.summary.link
    assert link is not None
    # The station saw the attacker's datagrams beside the feed, and no more than it sent.
    hostile_received = link.station_received - link.feed_sent
    assert 100 < hostile_received <= sent, (hostile_received, sent)
    assert link.counts["accepted"] == link.feed_sent == clean.summary.link.feed_sent
    assert link.missing == 0
    assert link.counts["unknown_icao"] > 0 and link.counts["spoofed"] > 0
    assert link.counts["bad_crc"] > 0 and link.counts["garbage"] + link.counts["truncated"] > 0
    assert fuzzed.summary.stop_reason == "completed"
    # The rejects were logged as they happened.
    stats = [json.loads(d) for d in topic_data(fuzzed.log_path, "/link/stats")]
    assert len(stats) > 5 and stats[-1]["counts"]["bad_crc"] == link.counts["bad_crc"]
    # The valid reports, and so the tracks and detections, are exactly those of the clean run.
    for topic in ("/sa/tracks", "/sa/detections"):
        assert topic_data(fuzzed.log_path, topic) == topic_data(clean.log_path, topic)


# Sends 1400-byte garbage datagrams at the port as fast as it can, until SIGTERM.
FLOODER = """
import os, signal, socket, sys
port = int(sys.argv[1]); junk = [os.urandom(1400) for _ in range(64)]
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); sent = 0
def done(*_):
    print(sent, flush=True); sys.exit(0)
signal.signal(signal.SIGTERM, done)
sys.stdin.readline()  # the go
while True:
    for d in junk:
        try:
            s.sendto(d, ("127.0.0.1", port)); sent += 1
        except OSError:
            pass
"""


def test_a_full_rate_flood_changes_nothing_the_station_concludes(tmp_path: Path) -> None:
    """Garbage at full rate on the station's port: the same tracks, detections and
    separations as the clean run, a bounded log and bounded memory."""
    import resource
    import time

    port = free_port()
    t = text(duration=30, station_port=port)
    start = time.perf_counter()
    clean = run_scenario(load_scenario_text(t), t, tmp_path / "clean.mcap")
    clean_wall_s = time.perf_counter() - start
    rss_before_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    flooder = subprocess.Popen(
        [sys.executable, "-c", FLOODER, str(port)], stdout=subprocess.PIPE, text=True
    )
    time.sleep(0.5)  # at full rate before the run starts
    try:
        start = time.perf_counter()
        flooded = run_scenario(load_scenario_text(t), t, tmp_path / "flooded.mcap")
        flooded_wall_s = time.perf_counter() - start
    finally:
        flooder.terminate()
        out, _ = flooder.communicate(timeout=10)
    sent = int(out.strip())
    link = flooded.summary.link
    assert link is not None and clean.summary.link is not None
    assert link.counts["garbage"] + link.counts["flood"] > 1000, (sent, link.counts)
    assert link.missing == 0 and link.counts["accepted"] == clean.summary.link.feed_sent
    for topic in ("/sa/tracks", "/sa/detections"):
        assert topic_data(flooded.log_path, topic) == topic_data(clean.log_path, topic)
    assert flooded.summary.pairs == clean.summary.pairs
    size_ratio = flooded.log_path.stat().st_size / clean.log_path.stat().st_size
    assert size_ratio < 2.0, size_ratio
    grown_mib = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss_before_kib) / 1024
    assert grown_mib < 50, grown_mib
    # Wall time is reported, not asserted (speed belongs to benchmarks).
    print(f"flood: {sent} datagrams sent; wall {flooded_wall_s / clean_wall_s:.2f}x the clean run")


def _gcs_heartbeat() -> bytes:
    gcs = mavlink.MAVLink(None, srcSystem=255, srcComponent=190)
    msg = mavlink.MAVLink_heartbeat_message(
        mavlink.MAV_TYPE_GCS, mavlink.MAV_AUTOPILOT_INVALID, 0, 0, 0, 3
    )
    return bytes(msg.pack(gcs))


def test_a_run_reports_to_the_ground_station_given_on_the_command_line(tmp_path: Path) -> None:
    """--gcs and --system-id route the telemetry; the heartbeat names the mode; the ground
    station's own heartbeats are ground-station traffic, not rejects; --realtime paces."""
    from pymavlink import mavutil

    from harness.cli import main

    station_port = free_port()
    path = tmp_path / "sense.yaml"
    path.write_text(text(duration=6, station_port=station_port), encoding="utf-8")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as gcs:
        gcs.bind(("127.0.0.1", 0))
        gcs.settimeout(0.05)
        port = gcs.getsockname()[1]
        # The ground station talks first, as MAVProxy and QGroundControl do.
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "harness",
                "run",
                str(path),
                "--out",
                str(tmp_path / "run.mcap"),
                "--gcs",
                f"127.0.0.1:{port}",
                "--system-id",
                "42",
                "--realtime",
                "4",
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        heard: list[bytes] = []
        while proc.poll() is None:
            gcs.sendto(_gcs_heartbeat(), ("127.0.0.1", station_port))
            with contextlib.suppress(TimeoutError):
                heard.append(gcs.recv(65535))
        _out, err = proc.communicate()
    assert proc.returncode == 0, err
    parser = mavlink.MAVLink(None)
    messages = [m for d in heard for m in (parser.parse_buffer(d) or [])]
    beats = [m for m in messages if m.get_type() == "HEARTBEAT"]
    assert beats and all(m.get_srcSystem() == 42 for m in messages)
    assert {mavutil.mode_string_v10(m) for m in beats} <= {"AUTO", "AVOID_ADSB"}
    from harness.replay.reader import read_log

    log = read_log(tmp_path / "run.mcap")
    assert log.summary is not None and log.summary.link is not None
    counts = log.summary.link.counts
    assert counts["ground_station"] > 0 and counts["not_adsb"] == 0
    assert main(["run", str(path), "--no-log", "--gcs", "nowhere"]) == 2


def test_the_wall_clock_pacer_never_lets_simulated_time_run_ahead() -> None:
    import time

    from harness.run.pacing import wall_clock_pacer

    pace = wall_clock_pacer(4.0)
    start = time.monotonic()
    for k in range(1, 9):
        pace(0.1 * k)  # 0.8 s simulated at 4× real time: 0.2 s of wall clock at least
        assert time.monotonic() - start >= 0.1 * k / 4.0
