"""The ADS-B link receiver: raw datagrams in, valid ``AdsbReport``s out, rejects counted.

Every datagram is parsed on its own (a fresh pymavlink parser with ``robust_parsing=True``),
so a truncated or corrupt datagram can never swallow the bytes of the next one; a datagram
that is exactly one valid, unsigned MAVLink 2 frame (every genuine report) is decoded by
pymavlink's ``decode`` alone, which is all the parser would do with it. Nothing a
sender puts on the wire can make ``LinkReceiver.receive`` raise.

How pymavlink reports trouble with ``robust_parsing``: bytes before a start marker come back
as ``MAVLink_bad_data`` with reason "Bad prefix"; a CRC mismatch as ``MAVLink_bad_data``
whose reason starts "invalid MAVLink CRC"; other header faults (bad incompat flags, length)
as ``MAVLink_bad_data`` with their own reason; an unknown message id as ``MAVLink_unknown``
(its CRC cannot be checked without the id's CRC extra); an incomplete packet stays in the
parser's buffer and nothing is returned.

Reject reasons (``RejectReason``), checked in this order:

* FLOOD — datagram beyond ``max_datagrams_per_tick`` in one call, or packet beyond
  ``max_packets_per_datagram`` in one datagram: not parsed, only counted;
* GARBAGE — bytes that do not start a MAVLink packet (also an empty datagram);
* BAD_CRC — checksum mismatch;
* MALFORMED — any other header or payload fault pymavlink reports;
* TRUNCATED — a datagram that ends inside a packet;
* UNKNOWN_MESSAGE — a message id the ``common`` dialect does not define;
* NOT_ADSB — a valid MAVLink message other than ``ADSB_VEHICLE`` (ignored, not hostile),
  unless it is a ground station's: a message from system 255 (the ground stations'
  convention: QGroundControl, MAVProxy) or a HEARTBEAT of type GCS is counted as
  ``ground_station`` traffic, not as a reject;
* OUT_OF_RANGE — ICAO > 0xFFFFFF, |lat| > 90°, |lon| > 180° (with VALID_COORDS set), or
  heading ≥ 360° (with VALID_HEADING set);
* NO_POSITION — neither VALID_COORDS nor VALID_ALTITUDE set (ArduPilot drops these too);
* UNKNOWN_ICAO — ICAO not in the allow-list (when one is given);
* SPOOFED — a report claiming the ownship's own ICAO, or one whose position is farther
  from the last accepted report of that ICAO, extrapolated at its reported velocity, than
  ``jump_margin_m + max_speed_mps · Δt`` (Δt the receive-time gap). The allowance grows
  with Δt, so a genuine aircraft whose report was rejected is accepted again later.

Interface
---------
``LinkReceiver(to_enu, config).receive(datagrams, t_s) -> list[AdsbReport]``, once per tick;
``LinkReceiver.counts`` is a ``RejectCounts`` snapshot of the running totals;
``LinkReceiver.take_ground_station()`` the ground stations' messages parsed since the last
call (the station answers them, :mod:`harness.link.gcs`).
"""

import enum
import math
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, fields

import numpy as np
from pymavlink.dialects.v20 import common as mavlink

from harness.link.adsb import ICAO_MAX, AdsbFlags, AdsbReport, decode_adsb
from harness.link.frames import GeodeticToEnu

_COORDS, _ALTITUDE = int(AdsbFlags.VALID_COORDS), int(AdsbFlags.VALID_ALTITUDE)
_HEADING = int(AdsbFlags.VALID_HEADING)
_START_MARKERS = (0xFD, 0xFE)  # MAVLink 2 and MAVLink 1
_V2_MARKER = 0xFD
_V2_FRAME_MIN = 12  # [B] a MAVLink 2 frame's header and checksum around its payload
GCS_SYSTEM_ID = 255  # the system id ground stations use by convention


def _from_ground_station(msg: mavlink.MAVLink_message) -> bool:
    """A ground station's ordinary message (its heartbeat, parameter or stream requests)."""
    if msg.get_srcSystem() == GCS_SYSTEM_ID:
        return True
    return isinstance(msg, mavlink.MAVLink_heartbeat_message) and msg.type == mavlink.MAV_TYPE_GCS


class RejectReason(enum.Enum):
    """Why the receiver threw a datagram or packet away."""

    FLOOD = "flood"
    GARBAGE = "garbage"
    BAD_CRC = "bad_crc"
    MALFORMED = "malformed"
    TRUNCATED = "truncated"
    UNKNOWN_MESSAGE = "unknown_message"
    NOT_ADSB = "not_adsb"
    OUT_OF_RANGE = "out_of_range"
    NO_POSITION = "no_position"
    UNKNOWN_ICAO = "unknown_icao"
    SPOOFED = "spoofed"


@dataclass(frozen=True, slots=True)
class RejectCounts:
    """Running totals of accepted reports, of ground-station messages (ordinary traffic, not
    rejects) and of rejects by reason (one field per reason)."""

    accepted: int = 0
    ground_station: int = 0
    flood: int = 0
    garbage: int = 0
    bad_crc: int = 0
    malformed: int = 0
    truncated: int = 0
    unknown_message: int = 0
    not_adsb: int = 0
    out_of_range: int = 0
    no_position: int = 0
    unknown_icao: int = 0
    spoofed: int = 0

    def as_dict(self) -> dict[str, int]:
        """The counts by field name, in field order (``dataclasses.asdict`` without its
        recursive copy)."""
        return {name: getattr(self, name) for name in COUNT_NAMES}

    def __getitem__(self, reason: RejectReason) -> int:
        """Count for one reason."""
        value: int = getattr(self, reason.value)
        return value

    @property
    def rejected(self) -> int:
        """Total of all rejects."""
        return sum(
            getattr(self, f.name)
            for f in fields(self)
            if f.name not in ("accepted", "ground_station")
        )


COUNT_NAMES: tuple[str, ...] = tuple(f.name for f in fields(RejectCounts))
"""The fields of :class:`RejectCounts`, in order."""


@dataclass(frozen=True, slots=True)
class ReceiverConfig:
    """Limits and identity checks of the link receiver.

    Attributes
    ----------
    allowed_icaos : frozenset[int] | None
        ICAO addresses expected in the scenario; None accepts any.
    own_icao : int | None
        The ownship's ICAO; a report claiming it is SPOOFED.
    max_datagrams_per_tick : int
        Datagrams parsed per ``receive`` call; the rest count as FLOOD.
    max_packets_per_datagram : int
        MAVLink packets parsed per datagram; the rest count as FLOOD.
    max_speed_mps : float
        Largest believable ground speed for the jump check [m/s].
    jump_margin_m : float
        Position slack of the jump check [m] (noise and quantisation).
    start_marker_first : bool
        Count a datagram that does not begin with a MAVLink start marker as GARBAGE at once,
        without scanning it for a packet further in (for senders that never feed the
        tracker: scanning 1.4 kB of garbage byte by byte costs about a millisecond).
    """

    allowed_icaos: frozenset[int] | None = None
    own_icao: int | None = None
    max_datagrams_per_tick: int = 256
    max_packets_per_datagram: int = 16
    max_speed_mps: float = 400.0
    jump_margin_m: float = 500.0
    start_marker_first: bool = False


@dataclass(frozen=True, slots=True)
class _LastFix:
    t_s: float
    pos_enu_m: np.ndarray
    vel_enu_mps: np.ndarray


class LinkReceiver:
    """Parses raw ADS-B datagrams into reports and counts what it rejects.

    Parameters
    ----------
    to_enu : GeodeticToEnu
        Geodetic → ENU conversion of the scenario frame.
    config : ReceiverConfig
        Limits and identity checks.
    """

    def __init__(self, to_enu: GeodeticToEnu, config: ReceiverConfig | None = None) -> None:
        self._to_enu = to_enu
        self.config = config if config is not None else ReceiverConfig()
        self._counts: Counter[str] = Counter()
        self._last: dict[int, _LastFix] = {}
        self._from_gcs: list[mavlink.MAVLink_message] = []
        self._decoder = mavlink.MAVLink(None)  # decodes single frames (_one_frame); no state

    @property
    def counts(self) -> RejectCounts:
        """Snapshot of accepted and rejected totals since construction."""
        return RejectCounts(**self._counts)

    def count(self, name: str) -> int:
        """One running total by :class:`RejectCounts` field name (0 if none yet)."""
        return self._counts[name]

    @property
    def total(self) -> int:
        """The sum of every running total: the totals only grow, so it changes exactly when
        one of them does (a cheap test before a :attr:`counts` snapshot)."""
        return sum(self._counts.values())

    def count_flood(self, n: int = 1) -> None:
        """Count datagrams read off the socket and dropped unparsed as FLOOD."""
        self._counts[RejectReason.FLOOD.value] += n

    def _reject(self, reason: RejectReason, n: int = 1) -> None:
        self._counts[reason.value] += n

    def receive(self, datagrams: Iterable[bytes], t_s: float) -> list[AdsbReport]:
        """Parse one tick's datagrams.

        Parameters
        ----------
        datagrams : Iterable[bytes]
            Raw UDP payloads, in arrival order.
        t_s : float
            Simulation time of this tick [s]; stamped on the reports.

        Returns
        -------
        list[AdsbReport]
            Valid reports in arrival order.
        """
        reports: list[AdsbReport] = []
        for i, data in enumerate(datagrams):
            if i >= self.config.max_datagrams_per_tick:
                self._reject(RejectReason.FLOOD)
                continue
            for msg in self._parse_datagram(bytes(data)):
                report = self._check(msg, t_s)
                if report is not None:
                    reports.append(report)
        return reports

    def _parse_datagram(self, data: bytes) -> list[mavlink.MAVLink_message]:
        if not data or (self.config.start_marker_first and data[0] not in _START_MARKERS):
            self._reject(RejectReason.GARBAGE)
            return []
        one = self._one_frame(data)
        if one is not None:
            return [one]
        mav = mavlink.MAVLink(None)
        mav.robust_parsing = True
        out: list[mavlink.MAVLink_message] = []
        n_packets = 0
        try:
            msg = mav.parse_char(data)
            while msg is not None:
                n_packets += 1
                if n_packets > self.config.max_packets_per_datagram:
                    self._reject(RejectReason.FLOOD)
                    return out
                if isinstance(msg, mavlink.MAVLink_bad_data):
                    self._reject(_bad_data_reason(str(msg.reason)))
                elif isinstance(msg, mavlink.MAVLink_unknown):
                    self._reject(RejectReason.UNKNOWN_MESSAGE)
                else:
                    out.append(msg)
                msg = mav.parse_char(b"")
        except Exception:  # hostile bytes must never escape the receiver: count them instead
            self._reject(RejectReason.MALFORMED)
            return out
        if mav.buf_len() > 0:
            self._reject(RejectReason.TRUNCATED)
        return out

    def _one_frame(self, data: bytes) -> mavlink.MAVLink_message | None:
        """The message of a datagram that is exactly one valid, unsigned MAVLink 2 frame of a
        known message, else None (and the datagram goes through the parser).

        For such a datagram the parser's only work is its ``decode`` of the whole datagram:
        the same message, decoded here without the parser's buffering; anything else (a bad
        checksum, an unknown id, a second frame, a short or long datagram, a signature)
        returns None before or after ``decode`` and is parsed and counted as always.
        """
        if (
            len(data) < _V2_FRAME_MIN
            or data[0] != _V2_MARKER
            or data[2] != 0  # incompat flags: none (unsigned)
            or len(data) != data[1] + _V2_FRAME_MIN
            or self.config.max_packets_per_datagram < 1
        ):
            return None
        try:
            msg = self._decoder.decode(bytearray(data))
        except Exception:  # the parser meets the same fault and counts it
            return None
        if isinstance(msg, mavlink.MAVLink_bad_data | mavlink.MAVLink_unknown):
            return None
        return msg

    def take_ground_station(self) -> list[mavlink.MAVLink_message]:
        """The ground-station messages parsed since the last call (for answering)."""
        out, self._from_gcs = self._from_gcs, []
        return out

    def _check(self, msg: mavlink.MAVLink_message, t_s: float) -> AdsbReport | None:
        if not isinstance(msg, mavlink.MAVLink_adsb_vehicle_message):
            if _from_ground_station(msg):
                self._counts["ground_station"] += 1
                self._from_gcs.append(msg)
            else:
                self._reject(RejectReason.NOT_ADSB)
            return None
        flags = int(msg.flags)
        has_coords = bool(flags & _COORDS)
        if (
            msg.ICAO_address > ICAO_MAX
            or (has_coords and (abs(msg.lat) > 900_000_000 or abs(msg.lon) > 1_800_000_000))
            or (flags & _HEADING and msg.heading >= 36000)
        ):
            self._reject(RejectReason.OUT_OF_RANGE)
            return None
        if not flags & (_COORDS | _ALTITUDE):
            self._reject(RejectReason.NO_POSITION)
            return None
        icao = int(msg.ICAO_address)
        # A report claiming the ownship's own address is a spoof, whatever the allow-list.
        if self.config.own_icao is not None and icao == self.config.own_icao:
            self._reject(RejectReason.SPOOFED)
            return None
        allowed = self.config.allowed_icaos
        if allowed is not None and icao not in allowed:
            self._reject(RejectReason.UNKNOWN_ICAO)
            return None
        try:
            report = decode_adsb(msg, t_s, self._to_enu)
        except (ValueError, ArithmeticError):
            self._reject(RejectReason.MALFORMED)
            return None
        if self._jumped(report):
            self._reject(RejectReason.SPOOFED)
            return None
        self._last[icao] = _LastFix(t_s, report.pos_enu_m, report.vel_enu_mps)
        self._counts["accepted"] += 1
        return report

    def _jumped(self, report: AdsbReport) -> bool:
        last = self._last.get(report.icao)
        if last is None:
            return False
        dt = max(report.t_s - last.t_s, 0.0)
        # Components the report or the last fix lack (NaN) are left out; a NaN velocity
        # extrapolates nothing.
        sq, n = 0.0, 0
        for p, p0, v0 in zip(
            report.pos_enu_m.tolist(),
            last.pos_enu_m.tolist(),
            last.vel_enu_mps.tolist(),
            strict=True,
        ):
            d = p - (p0 + (v0 if math.isfinite(v0) else 0.0) * dt)
            if math.isfinite(d):
                sq += d * d
                n += 1
        if n == 0:
            return False
        allowance = self.config.jump_margin_m + self.config.max_speed_mps * dt
        return math.sqrt(sq) > allowance


def _bad_data_reason(reason: str) -> RejectReason:
    if reason.startswith("Bad prefix"):
        return RejectReason.GARBAGE
    if "CRC" in reason:
        return RejectReason.BAD_CRC
    return RejectReason.MALFORMED
