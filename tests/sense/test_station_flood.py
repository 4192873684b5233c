"""A sender faster than the station can read: one read of the listening socket is bounded, so
neither a tick's time nor its memory grows with the flood."""

from harness.link.transport import MemoryEndpoint
from harness.randomness import RandomStreams
from harness.scenario import load_scenario_text
from harness.sense.loop import SensingLoop
from harness.sense.station import MAX_FOREIGN_PER_TICK, MAX_READ_PER_DRAIN
from harness.world.frames import EnuFrame

SCENARIO = """\
schema_version: 1
name: station_flood
seed: 3
duration_s: 10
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
  transport: memory
  ground_station: null
"""


def test_one_read_takes_at_most_its_budget_and_leaves_the_rest_queued() -> None:
    scenario = load_scenario_text(SCENARIO, "station_flood.yaml")
    frame = EnuFrame(scenario.origin.lat_deg, scenario.origin.lon_deg, scenario.origin.alt_m)
    loop = SensingLoop.build(scenario, frame, RandomStreams(scenario.seed))
    try:
        station = loop.station
        assert isinstance(station.endpoint, MemoryEndpoint)
        n = 3 * MAX_READ_PER_DRAIN
        for _ in range(n):
            station.endpoint.put(b"\x00" * 1400, ("127.0.0.9", 5000))
        got = station.collect(0.0, loop.feed.endpoint.address)
        # No more than the foreign budget is kept for parsing; the rest of the read is
        # counted as flood; what was not read stays queued for later ticks.
        assert len(got) == MAX_FOREIGN_PER_TICK
        assert station.counts.flood == MAX_READ_PER_DRAIN - MAX_FOREIGN_PER_TICK
        assert len(station.endpoint.drain()) == n - MAX_READ_PER_DRAIN
    finally:
        loop.close()
