"""The in-memory link against real UDP: the same seed gives the same tracks, detections and
separations (the same MAVLink bytes through the same sensor model and receiver)."""

import json
from pathlib import Path

import pytest

from harness.link.transport import MemoryNetwork, endpoint_factory
from harness.link.udp import UdpEndpoint
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.scenario import load_scenario_text

SCENARIO = """\
schema_version: 1
name: transport_test
seed: 11
duration_s: 40
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: own
    role: ownship
    model: "737"
    icao: 0xC0FFEE
    initial: {position: {enu_m: [0, -4500, 3000]}, heading_deg: 0, airspeed_mps: 150}
  - id: intr
    role: intruder
    model: "737"
    icao: 0xABC123
    initial: {position: {enu_m: [300, 4500, 3000]}, heading_deg: 180, airspeed_mps: 150}
link:
  transport: TRANSPORT
  ground_station: null
  sensor: {pos_sigma_m: 10, vel_sigma_mps: 1.5, att_sigma_rad: 0.01, latency_s: 0.2,
           drop_prob: 0.05}
"""


def fly(tmp_path: Path, transport: str) -> tuple[dict, list, list]:
    text = SCENARIO.replace("TRANSPORT", transport)
    log = tmp_path / f"{transport}.mcap"
    result = run_scenario(load_scenario_text(text, "transport_test.yaml"), text, log)
    assert result.error is None
    run = read_log(log)
    return result.summary.to_json(), run.topics["/sa/tracks"], run.topics["/sa/detections"]


def test_udp_and_memory_give_identical_tracks_detections_and_separations(tmp_path) -> None:
    udp_summary, udp_tracks, udp_detections = fly(tmp_path, "udp")
    mem_summary, mem_tracks, mem_detections = fly(tmp_path, "memory")
    assert len(udp_tracks) == len(mem_tracks) > 300
    assert json.dumps(udp_tracks) == json.dumps(mem_tracks)
    assert json.dumps(udp_detections) == json.dumps(mem_detections)
    assert any(d["conflicts"] for d in mem_detections)  # the encounter is one
    assert udp_summary["pairs"] == mem_summary["pairs"]
    assert udp_summary["link"] == mem_summary["link"]  # the same datagrams, none missing
    assert udp_summary["detection"] == mem_summary["detection"]


def test_memory_endpoints_route_like_sockets() -> None:
    net = MemoryNetwork()
    station = net.endpoint("127.0.0.1", 0, shared=True)
    feed = net.endpoint("127.0.0.1", 0, peer=station.address)
    other = net.endpoint("127.0.0.1", 0)
    connected = net.endpoint(*station.address, shared=True)
    connected.connect(feed.address)
    feed.send(b"a")
    other.send(b"b", station.address)
    other.send(b"lost", ("127.0.0.1", 9))  # nobody listens: dropped, as UDP drops it
    assert connected.drain() == [b"a"]
    assert station.drain_with_source() == [(b"b", other.address)]
    with pytest.raises(OSError):
        net.endpoint(*other.address)
    assert endpoint_factory("udp") is UdpEndpoint
    with pytest.raises(ValueError, match="memory"):
        endpoint_factory("carrier-pigeon")
