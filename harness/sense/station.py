"""The sense-and-avoid side: receive ADS-B over UDP, track, detect conflicts, report out.

It sees intruders only through the datagrams on its socket. Each tick, in this order:
receive (waiting, in wall time, for the datagrams the feed announced so runs are
deterministic) → validate and count rejects → update tracks → detect conflicts (eqs. 11–17)
→ send the ownship's telemetry, a COLLISION per threat (and one clearing it when it ends) and
the traffic it tracks (ADSB_VEHICLE) to the ground station, each stream at its rate, and
answer what a ground station asked (:mod:`harness.link.gcs`: parameters, commands, stream
rates, FTP).

Only datagrams from the configured traffic source feed the tracker. They arrive on a
socket of their own, connected to the source and bound to the station's port beside the
listening one (:meth:`SenseStation.connect_feed`), so the kernel queues them apart: a flood
on the port can neither crowd them out of a full buffer nor delay them. Anything else on the
port is parsed, counted by reject reason and dropped — at most :data:`MAX_FOREIGN_PER_TICK`
datagrams a tick; past that they are read off the socket and counted as a flood without
being parsed or kept, so a flood costs a ``recvfrom`` a datagram and no memory.
"""

import select
import time
from dataclasses import dataclass, field, replace

from harness.detect.conflicts import Assessment, ConflictSet, Detector, DetectorConfig
from harness.link.adsb import AdsbReport
from harness.link.gcs import GroundStationResponder, StreamRates, station_parameters
from harness.link.ownship import CollisionAction, OwnshipEncoder
from harness.link.receiver import COUNT_NAMES, LinkReceiver, ReceiverConfig, RejectCounts
from harness.link.sensor import SensorConfig
from harness.link.transport import Endpoint, EndpointFactory
from harness.link.udp import UdpEndpoint
from harness.scenario.sense import DetectSpec, LinkSpec
from harness.tracks.track import Track
from harness.tracks.tracker import Tracker, TrackerConfig
from harness.world.frames import EnuFrame
from harness.world.state import AircraftState

DETECT_SPEC_ONLY = frozenset({"rate_hz"})  # read by the run loop, not the detector
MAX_FOREIGN_PER_TICK = 64  # datagrams from other senders parsed (and kept) per tick
MAX_READ_PER_DRAIN = 4096
"""Datagrams read from the listening socket in one drain. A sender faster than the reader
would otherwise keep one drain going (and its list growing) for as long as it sends; what is
left waits in the kernel's buffer, which drops the excess."""


def detector_config(spec: DetectSpec) -> DetectorConfig:
    """The detector's thresholds from the scenario's ``detect:`` section.

    Every field but the station's ``rate_hz`` carries over by name; the two types' fields are
    checked against each other in tests/scenario/test_spec_configs.py.
    """
    return DetectorConfig(**spec.model_dump(exclude=set(DETECT_SPEC_ONLY)))


@dataclass(frozen=True)
class Received:
    """One datagram the station received.

    Attributes
    ----------
    t_s : float
        Simulation time of the tick that read it [s].
    source : tuple[str, int]
        Sender's address.
    data : bytes
        Raw payload.
    """

    t_s: float
    source: tuple[str, int]
    data: bytes


@dataclass(frozen=True)
class StationTick:
    """What one sense-and-avoid tick saw and decided.

    Attributes
    ----------
    t_s : float
        Simulation time [s].
    received : list[Received]
        Every datagram read this tick, hostile ones included.
    reports : list[AdsbReport]
        The valid ADS-B reports among them.
    tracks : list[Track]
        Tracks at ``t_s``.
    assessment : Assessment
        Every track's closest approach and probability of conflict.
    conflicts : ConflictSet
        The predicted conflicts (the thesis's Col set).
    sent : list[bytes]
        Datagrams sent to the ground station this tick.
    answers : list[tuple[tuple[str, int], bytes]]
        Answers to ground stations' requests this tick, each with the address it went to.
    missing : int
        Datagrams announced by the feed that did not arrive within the timeout.
    dropped : int
        Datagrams from other senders read past the tick's budget and dropped unparsed.
    """

    t_s: float
    received: list[Received]
    reports: list[AdsbReport]
    tracks: list[Track]
    assessment: Assessment
    conflicts: ConflictSet
    sent: list[bytes]
    missing: int
    dropped: int = 0
    answers: list[tuple[tuple[str, int], bytes]] = field(default_factory=list)


class SenseStation:
    """The sense-and-avoid side of the link.

    Parameters
    ----------
    link : LinkSpec
        Sockets, rates, staleness.
    detect : DetectSpec
        Detection thresholds.
    frame : EnuFrame
        Scenario frame (geodetic → ENU for received reports).
    sensor : SensorConfig
        The sensor model's noise, used as the tracker's measurement noise (a receiver's
        documented accuracy); zero noise is floored to the wire quantisation.
    allowed_icaos : frozenset[int]
        Addresses the station expects; others are counted as unknown.
    own_icao : int | None
        The ownship's own address (a report claiming it is spoofed).
    home_alt_m : float
        Altitude of the scenario origin [m], datum of GLOBAL_POSITION_INT's relative_alt.
    open_endpoint : EndpointFactory
        Opens the station's endpoints (:mod:`harness.link.transport`; UDP sockets by default).
    """

    def __init__(
        self,
        link: LinkSpec,
        detect: DetectSpec,
        frame: EnuFrame,
        sensor: SensorConfig,
        allowed_icaos: frozenset[int],
        own_icao: int | None,
        home_alt_m: float,
        open_endpoint: EndpointFactory = UdpEndpoint,
    ) -> None:
        self._open = open_endpoint
        self.endpoint: Endpoint = open_endpoint(link.receiver.host, link.receiver.port, shared=True)
        self._feed_endpoint: Endpoint | None = None
        self._gcs = (
            (link.ground_station.host, link.ground_station.port) if link.ground_station else None
        )
        config = ReceiverConfig(allowed_icaos=allowed_icaos, own_icao=own_icao)
        self._receiver = LinkReceiver(frame.to_enu, config)
        # Datagrams from any sender but the configured traffic source are parsed by a
        # receiver of their own, only to count them: they never reach the tracker, and a
        # well-formed report among them counts as spoofed.
        self._foreign = LinkReceiver(frame.to_enu, replace(config, start_marker_first=True))
        self._foreign_kept = 0
        self._dropped = 0
        self._latency_s = link.sensor.latency_s
        self._tracker = Tracker(
            TrackerConfig.from_sensor(
                sensor,
                pos_sigma_m=max(sensor.pos_sigma_m, 0.5),
                vel_sigma_mps=max(sensor.vel_sigma_mps, 0.1),
                stale_after_s=link.stale_after_s,
            )
        )
        self._detector = Detector(detector_config(detect))
        self._encoder = OwnshipEncoder(system_id=link.system_id, home_alt_m=home_alt_m)
        self._timeout_s = link.receive_timeout_s
        self.rates = StreamRates.of(link.telemetry_hz, detect.rate_hz)
        self._next_s = dict.fromkeys(self.rates.rates_hz, 0.0)
        params = station_parameters(
            link.system_id, detect.d_safe_m, detect.lookahead_s, detect.p_na, detect.rate_hz,
            link.sensor.rate_hz, self.rates,
        )  # fmt: skip
        self.responder = GroundStationResponder(self._encoder.mav, self.rates, params)
        self._reported: set[int] = set()  # threats the ground station was last told of
        self._last_report: dict[int, AdsbReport] = {}  # the latest accepted, per ICAO
        self._forwarded_s: dict[int, float] = {}  # its time when last forwarded, per ICAO

    @property
    def address(self) -> tuple[str, int]:
        """The station's bound address (where the feed sends)."""
        return self.endpoint.address

    @property
    def counts(self) -> RejectCounts:
        """Datagram and report counts by outcome, since the start (foreign senders included)."""
        own, foreign = self._receiver.count, self._foreign.count
        merged = {k: own(k) + foreign(k) for k in COUNT_NAMES}
        merged["accepted"] = own("accepted")
        merged["spoofed"] += foreign("accepted")
        return RejectCounts(**merged)

    @property
    def counts_total(self) -> int:
        """The sum of both receivers' running totals: it changes exactly when :attr:`counts`
        does (every total only grows)."""
        return self._receiver.total + self._foreign.total

    def collect(self, t_s: float, feed: tuple[str, int]) -> list[Received]:
        """Read what is waiting now (before the feed sends, so a flood that filled the
        socket's buffer cannot make the kernel drop the feed's datagrams)."""
        got: list[Received] = []
        self._read(t_s, feed, got)
        return got

    def connect_feed(self, feed: tuple[str, int]) -> None:
        """Receive the traffic source's datagrams on a socket connected to it alone."""
        host, port = self.endpoint.address
        self._feed_endpoint = self._open(host, port, shared=True)
        self._feed_endpoint.connect(feed)

    def _read(self, t_s: float, feed: tuple[str, int], got: list[Received]) -> int:
        """Drain the sockets into ``got``; returns how many came from the feed."""
        from_feed = 0
        if self._feed_endpoint is not None:
            for data in self._feed_endpoint.drain():
                got.append(Received(t_s, feed, data))
                from_feed += 1
        for data, src in self.endpoint.drain_with_source(MAX_READ_PER_DRAIN):
            source = (str(src[0]), int(src[1]))
            if source == feed:  # before connect_feed
                from_feed += 1
            elif self._foreign_kept >= MAX_FOREIGN_PER_TICK:
                self._foreign.count_flood()
                self._dropped += 1
                continue
            else:
                self._foreign_kept += 1
            got.append(Received(t_s, source, data))
        return from_feed

    def _receive(
        self, t_s: float, feed: tuple[str, int], expected: int, backlog: list[Received]
    ) -> tuple[list[Received], int]:
        """Everything on the socket, waiting until the feed's ``expected`` datagrams are in."""
        got: list[Received] = list(backlog)
        from_feed = sum(1 for r in backlog if r.source == feed)
        deadline = time.monotonic() + self._timeout_s
        while True:
            from_feed += self._read(t_s, feed, got)
            remaining = deadline - time.monotonic()
            if from_feed >= expected or remaining <= 0.0 or self.endpoint.synchronous:
                break  # (in memory, whatever was sent is in already: waiting brings no more)
            sockets = [self.endpoint.fileno()]
            if self._feed_endpoint is not None:
                sockets = [self._feed_endpoint.fileno()]  # the others are read when it is in
            select.select(sockets, [], [], remaining)
        return got, max(0, expected - from_feed)

    def tick(
        self,
        t_s: float,
        own: AircraftState,
        feed: tuple[str, int],
        expected: int,
        backlog: list[Received] | None = None,
        action: CollisionAction = CollisionAction.REPORT,
    ) -> StationTick:
        """One sense-and-avoid step at simulation time ``t_s`` [s].

        Parameters
        ----------
        t_s : float
            Simulation time [s].
        own : AircraftState
            The ownship's own navigation state.
        feed : tuple[str, int]
            The traffic feed's address.
        expected : int
            Datagrams the feed sent since the last tick.
        backlog : list[Received] | None
            What :meth:`collect` read earlier in this tick.
        action : CollisionAction
            What the ownship is doing about its threats (COLLISION's ``action``).
        """
        received, missing = self._receive(t_s, feed, expected, backlog or [])
        # Reports are stamped with their sampling time: the link's nominal latency is a known
        # property of the installation (the thesis's LAN), and ADS-B's own time since last
        # contact has only whole seconds.
        t_report = t_s - self._latency_s
        reports = self._receiver.receive([r.data for r in received if r.source == feed], t_report)
        self._receiver.take_ground_station()  # the feed asks nothing
        answers = self._answer(received, feed, t_report)
        for r in reports:
            self._last_report[r.icao] = r
        tracks = self._tracker.step(t_s, reports)
        assessment = self._detector.assess(own, tracks)
        conflicts = self._detector.conflict_set(assessment, tracks)
        sent = self._report(t_s, own, conflicts, tracks, action)
        dropped, self._dropped, self._foreign_kept = self._dropped, 0, 0  # the next tick's budget
        return StationTick(
            t_s, received, reports, tracks, assessment, conflicts, sent, missing, dropped, answers
        )

    def _answer(
        self, received: list[Received], feed: tuple[str, int], t_report: float
    ) -> list[tuple[tuple[str, int], bytes]]:
        """Parse the other senders' datagrams (counted by outcome) and answer the ground
        stations' requests among them, each to the address it came from."""
        answers: list[tuple[tuple[str, int], bytes]] = []
        for r in received:
            if r.source == feed:
                continue
            self._foreign.receive([r.data], t_report)
            for msg in self._foreign.take_ground_station():
                answers.extend((r.source, d) for d in self.responder.answer(msg))
        for addr, data in answers:
            self.endpoint.send(data, addr)
        return answers

    def _due(self, stream: str, t_s: float) -> bool:
        """A stream's message is due at ``t_s`` (then its next time is set)."""
        rate = self.rates.rates_hz[stream]
        if rate <= 0.0 or t_s + 1e-9 < self._next_s[stream]:
            return False
        period = 1.0 / rate
        # Phase kept from the start; a stream restarted (or slowed) begins afresh from now.
        self._next_s[stream] = max(self._next_s[stream] + period, t_s + 0.5 * period)
        return True

    def _report(
        self,
        t_s: float,
        own: AircraftState,
        conflicts: ConflictSet,
        tracks: list[Track],
        action: CollisionAction,
    ) -> list[bytes]:
        if self._gcs is None:
            return []
        out: list[bytes] = []
        enc = self._encoder
        if self._due("heartbeat", t_s):
            out.append(enc.heartbeat(avoiding=bool(conflicts)))
        if self._due("position", t_s):
            out.append(enc.global_position_int(own))
        if self._due("attitude", t_s):
            out.append(enc.attitude(own))
        if self._due("collision", t_s):
            now = {c.icao for c in conflicts}
            out.extend(enc.collision(c, action) for c in conflicts)
            out.extend(enc.collision_cleared(icao) for icao in sorted(self._reported - now))
            self._reported = now
        if self._due("adsb", t_s):
            for tr in tracks:
                report = self._last_report.get(tr.icao)
                if report is not None and report.t_s > self._forwarded_s.get(tr.icao, -1.0):
                    out.append(enc.adsb_vehicle(report))
                    self._forwarded_s[tr.icao] = report.t_s
        for data in out:
            self.endpoint.send(data, self._gcs)
        return out

    def close(self) -> None:
        """Close the sockets."""
        self.endpoint.close()
        if self._feed_endpoint is not None:
            self._feed_endpoint.close()
