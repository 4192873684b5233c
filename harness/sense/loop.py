"""The sensing stage of the run loop: traffic feed → UDP → station, with its records.

Built from the scenario's ``link:`` and ``detect:`` sections; the runner calls :meth:`tick`
at the detection rate, before the pilots, and hands the result to :meth:`record`.
"""

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from harness.errors import HarnessError
from harness.link.ownship import CollisionAction
from harness.link.transport import endpoint_factory
from harness.metrics.detection import DetectionMonitor
from harness.plan.base import Perception
from harness.randomness import RandomStreams
from harness.scenario.model import Role, Scenario
from harness.sense.station import SenseStation, StationTick
from harness.sense.traffic import SentDatagram, TrafficFeed, intruder_icaos, sensor_config
from harness.world.frames import EnuFrame
from harness.world.state import AircraftState

if TYPE_CHECKING:
    from harness.record.writer import LogWriter

DATAGRAMS_TOPIC = "/link/datagrams"
TRACKS_TOPIC = "/sa/tracks"
DETECTIONS_TOPIC = "/sa/detections"
STATS_TOPIC = "/link/stats"

_DATAGRAM_SCHEMA: dict[str, Any] = {
    "title": "harness.Datagram",
    "type": "object",
    "properties": {
        "t_s": {"type": "number"},
        "direction": {"enum": ["feed_to_station", "station_received", "station_to_gcs"]},
        "peer": {"type": "string"},
        "length": {"type": "integer"},
        "hex": {"type": "string"},
    },
}
_TRACKS_SCHEMA: dict[str, Any] = {"title": "harness.Tracks", "type": "object"}
_STATS_SCHEMA: dict[str, Any] = {
    "title": "harness.LinkStats",
    "type": "object",
    "properties": {"t_s": {"type": "number"}, "counts": {"type": "object"}},
}
_DETECTIONS_SCHEMA: dict[str, Any] = {"title": "harness.Detections", "type": "object"}


def _addr(a: tuple[str, int] | None) -> str:
    return "" if a is None else f"{a[0]}:{a[1]}"


def _datagram(t_s: float, direction: str, peer: str, data: bytes) -> dict[str, Any]:
    return {
        "t_s": t_s,
        "direction": direction,
        "peer": peer,
        "length": len(data),
        "hex": data.hex(),
    }


def tick_messages(tick: StationTick) -> tuple[dict[str, Any], dict[str, Any]]:
    """The ``/sa/tracks`` and ``/sa/detections`` JSON messages of one tick."""
    tracks = {
        "t_s": tick.t_s,
        "tracks": [
            {
                "icao": tr.icao,
                "callsign": tr.callsign,
                "pos_enu_m": tr.pos_enu_m.tolist(),
                "vel_enu_mps": tr.vel_enu_mps.tolist(),
                "pos_sigma_m": tr.pos_sigma_m.tolist(),
                "vel_sigma_mps": tr.vel_sigma_mps.tolist(),
                "last_update_s": tr.last_update_s,
                "n_updates": tr.n_updates,
            }
            for tr in tick.tracks
        ],
    }
    a = tick.assessment
    # Each array once to Python floats (and bools), then row by row.
    rows = zip(
        a.icaos,
        a.tau_s.tolist(),
        a.range_m.tolist(),
        a.miss_distance_m.tolist(),
        a.horizontal_miss_m.tolist(),
        a.vertical_miss_m.tolist(),
        a.sigma_m.tolist(),
        a.probability.tolist(),
        a.in_conflict.tolist(),
        strict=True,
    )
    detections = {
        "t_s": tick.t_s,
        "assessments": [
            {
                "icao": icao,
                "tau_s": tau,
                "range_m": rng,
                "miss_distance_m": miss,
                "horizontal_miss_m": hmiss,
                "vertical_miss_m": vmiss,
                "sigma_m": sigma,
                "probability": prob,
                "conflict": hit,
            }
            for icao, tau, rng, miss, hmiss, vmiss, sigma, prob, hit in rows
        ],
        "conflicts": [
            {
                "icao": c.icao,
                "threat_level": c.threat_level.name,
                "tau_s": c.tau_s,
                "t_cpa_s": c.t_cpa_s,
                "miss_distance_m": c.miss_distance_m,
                "horizontal_miss_m": c.horizontal_miss_m,
                "vertical_miss_m": c.vertical_miss_m,
                "probability": c.probability,
                "own_cpa_enu_m": c.own_cpa_enu_m.tolist(),
                "intruder_cpa_enu_m": c.intruder_cpa_enu_m.tolist(),
            }
            for c in tick.conflicts
        ],
    }
    return tracks, detections


FOREIGN_LOGGED_PER_S = 4  # datagrams from other senders kept in the log per simulated second


@dataclass
class SensingLoop:
    """The link and the station of one run.

    Attributes
    ----------
    feed : TrafficFeed
        The flight-simulator side (reads intruder truth).
    station : SenseStation
        The sense-and-avoid side (sees datagrams only).
    monitor : DetectionMonitor
        Detection and link metrics.
    ownship : str
        The ownship's id.
    gcs : tuple[str, int] | None
        Ground-station address.
    """

    feed: TrafficFeed
    station: SenseStation
    monitor: DetectionMonitor
    ownship: str
    gcs: tuple[str, int] | None
    d_safe_m: float
    _last_total: int = -1
    _foreign_logged: dict[int, int] = field(default_factory=dict)  # second -> datagrams
    _feed_address: tuple[str, int] = field(init=False, default=("", 0))

    def __post_init__(self) -> None:
        # The feed's socket is bound once and never connected: its address is fixed (asking
        # the kernel every tick costs a system call).
        self._feed_address = self.feed.endpoint.address

    @classmethod
    def build(cls, scenario: Scenario, frame: EnuFrame, streams: RandomStreams) -> "SensingLoop":
        """Open the endpoints of a scenario that has a ``link:`` section: UDP sockets, or a
        network in memory of its own (``link.transport``, :mod:`harness.link.transport`)."""
        link = scenario.link
        assert link is not None
        open_endpoint = endpoint_factory(link.transport)
        own = next(a for a in scenario.aircraft if a.role == Role.OWNSHIP)
        icaos = intruder_icaos(scenario.aircraft)
        station: SenseStation | None = None
        try:
            # The station binds first so the feed can be pointed at it.
            station = SenseStation(
                link,
                scenario.detect,
                frame,
                sensor_config(link.sensor),
                allowed_icaos=frozenset(icaos.values()),
                own_icao=own.icao,
                home_alt_m=frame.alt0_m,
                open_endpoint=open_endpoint,
            )
            feed = TrafficFeed(
                link, scenario.aircraft, station.address, streams.stream("sensor"), open_endpoint
            )
            station.connect_feed(feed.endpoint.address)
        except OSError as exc:
            if station is not None:
                station.close()
            raise HarnessError(
                f"link: cannot open the UDP sockets ({exc.strerror or exc}); expected free "
                f"ports on {link.receiver.host} and {link.traffic.host} (port 0 picks one)"
            ) from None
        gcs = (link.ground_station.host, link.ground_station.port) if link.ground_station else None
        return cls(feed, station, DetectionMonitor(icaos), own.id, gcs, scenario.detect.d_safe_m)

    def tick(
        self,
        t_s: float,
        states: dict[str, AircraftState],
        action: CollisionAction = CollisionAction.REPORT,
    ) -> tuple[list[SentDatagram], StationTick]:
        """Publish what is due and run one station tick at ``t_s`` [s]; ``action`` is what
        the ownship is doing about its threats (the ground station's COLLISION)."""
        feed = self._feed_address
        due = self.feed.prepare(t_s, states)  # encoded first: the send follows the drain at once
        backlog = self.station.collect(t_s, feed)
        sent = self.feed.send(due)
        tick = self.station.tick(t_s, states[self.ownship], feed, len(sent), backlog, action)
        self.monitor.update(
            tick.tracks,
            tick.conflicts,
            feed_sent=len(sent),
            received=len(tick.received) + tick.dropped,
            missing=tick.missing,
            ground_station_sent=len(tick.sent) + len(tick.answers),
        )
        return sent, tick

    def perception(self, tick: StationTick) -> Perception:
        """What the sense-and-avoid side knows after a tick, for the ownship's planner."""
        return Perception(tick.t_s, tuple(tick.tracks), tick.conflicts, self.d_safe_m)

    def register(self, log: "LogWriter") -> None:
        """Register the sensing channels in a log."""
        log.register_json(DATAGRAMS_TOPIC, _DATAGRAM_SCHEMA)
        log.register_json(TRACKS_TOPIC, _TRACKS_SCHEMA)
        log.register_json(DETECTIONS_TOPIC, _DETECTIONS_SCHEMA)
        log.register_json(STATS_TOPIC, _STATS_SCHEMA)

    def record(self, log: "LogWriter", sent: list[SentDatagram], tick: StationTick) -> None:
        """Log the tick's datagrams (raw bytes as hex), the tracks and the detection.

        Every datagram of the feed and of the ground-station link is logged; of other
        senders' only a sample, :data:`FOREIGN_LOGGED_PER_S` a simulated second, since a
        flood would otherwise fill the log — their counts by reject reason are all in
        ``/link/stats``. Peers are named ``feed``, ``station`` and ``gcs`` (the kernel picks
        the sockets' ports, so naming them keeps logs of one seed identical); any other
        sender is logged with its address.
        """
        feed = self._feed_address
        for d in sent:
            log.json(DATAGRAMS_TOPIC, d.t_s, _datagram(d.t_s, "feed_to_station", "feed", d.data))
        for r in tick.received:
            if r.source == feed:
                peer = "feed"
            else:
                second = int(r.t_s)
                logged = self._foreign_logged.get(second, 0)
                if logged >= FOREIGN_LOGGED_PER_S:
                    continue
                self._foreign_logged = {second: logged + 1}
                peer = _addr(r.source)
            log.json(DATAGRAMS_TOPIC, r.t_s, _datagram(r.t_s, "station_received", peer, r.data))
        for data in tick.sent:
            log.json(
                DATAGRAMS_TOPIC,
                tick.t_s,
                _datagram(tick.t_s, "station_to_gcs", f"gcs {_addr(self.gcs)}", data),
            )
        for addr, data in tick.answers:
            log.json(
                DATAGRAMS_TOPIC,
                tick.t_s,
                _datagram(tick.t_s, "station_to_gcs", f"gcs {_addr(addr)}", data),
            )
        tracks, detections = tick_messages(tick)
        log.json(TRACKS_TOPIC, tick.t_s, tracks)
        log.json(DETECTIONS_TOPIC, tick.t_s, detections)
        total = self.station.counts_total
        if total != self._last_total:
            # Cumulative receiver outcomes, whenever they change (a reject shows at once);
            # a total that moved is a count that moved, and none moves back.
            self._last_total = total
            counts = self.station.counts.as_dict()
            log.json(STATS_TOPIC, tick.t_s, {"t_s": tick.t_s, "counts": counts})

    def close(self) -> None:
        """Close both sockets."""
        self.feed.close()
        self.station.close()
