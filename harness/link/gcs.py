"""The ground station's side of the conversation: what the sense-and-avoid station answers.

A ground station that connects (QGroundControl, MAVProxy, a pymavlink script) asks an
autopilot for its parameters, its capabilities and its streams before it shows anything.
The station answers as a small, read-only autopilot would:

- ``PARAM_REQUEST_LIST`` → one ``PARAM_VALUE`` per parameter of :func:`station_parameters`
  (the system id, the stream rates, the detection's D_safe, look-ahead, threshold and rate,
  the sensor's rate), each ``MAV_PARAM_TYPE_REAL32``; ``PARAM_REQUEST_READ`` → that one (by
  name, or by index when the name is empty; an unknown one is ignored, as ArduPilot and PX4
  do); ``PARAM_SET`` → the ``PARAM_VALUE`` of the value kept: the parameters are read-only
  (the stream rates change through the stream requests below, the rest are the scenario's).
- ``COMMAND_LONG`` and ``COMMAND_INT`` addressed to this system (or to every system, 0) →
  ``COMMAND_ACK``: ``MAV_CMD_SET_MESSAGE_INTERVAL`` (a stream's interval, µs; −1 stops it,
  0 restores the default) and ``MAV_CMD_GET_MESSAGE_INTERVAL`` (answered with
  ``MESSAGE_INTERVAL``) for the streams sent, DENIED for a message the station does not
  send; ``MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES``, and ``MAV_CMD_REQUEST_MESSAGE`` for
  ``AUTOPILOT_VERSION``, → ``AUTOPILOT_VERSION`` (capabilities: MAVLink 2 only — no FTP,
  no mission, no parameter writes) and ACCEPTED; every other command UNSUPPORTED.
- ``REQUEST_DATA_STREAM``: ``MAV_DATA_STREAM_ALL`` sets every stream's rate,
  ``MAV_DATA_STREAM_POSITION`` that of ``GLOBAL_POSITION_INT``, ``MAV_DATA_STREAM_EXTRA1``
  that of ``ATTITUDE`` (ArduPilot's grouping); ``start_stop`` 0 stops them. No answer (none
  is defined), as ArduPilot.
- ``FILE_TRANSFER_PROTOCOL`` → a NAK with ``MAV_FTP_ERR_UNKNOWNCOMMAND`` for the request's
  opcode and sequence number + 1: the station holds no files, and a ground station that
  asks for its component metadata over FTP moves on at once instead of timing out.

Rates: telemetry goes out on the station's ticks (``detect.rate_hz``), so a faster request
is granted at the tick rate; the ACK says ACCEPTED and ``GET_MESSAGE_INTERVAL`` reports the
interval kept. Every answer goes to the address the request came from.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from pymavlink.dialects.v20 import common as mavlink

from harness.link.packing import pack

__all__ = [
    "STREAMS",
    "GroundStationResponder",
    "StreamRates",
    "station_parameters",
]

US_PER_S = 1_000_000
STREAMS = {  # message id → stream name
    mavlink.MAVLINK_MSG_ID_HEARTBEAT: "heartbeat",
    mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: "position",
    mavlink.MAVLINK_MSG_ID_ATTITUDE: "attitude",
    mavlink.MAVLINK_MSG_ID_COLLISION: "collision",
    mavlink.MAVLINK_MSG_ID_ADSB_VEHICLE: "adsb",
}
_DATA_STREAMS = {  # REQUEST_DATA_STREAM's stream id → the streams it sets
    mavlink.MAV_DATA_STREAM_ALL: ("position", "attitude", "collision", "adsb"),
    mavlink.MAV_DATA_STREAM_POSITION: ("position",),
    mavlink.MAV_DATA_STREAM_EXTRA1: ("attitude",),
}
_PARAM_ID_CHARS = 16


@dataclass
class StreamRates:
    """The rate of each telemetry stream [Hz] (0: stopped), the defaults kept for
    ``SET_MESSAGE_INTERVAL``'s 0, and the fastest the station's ticks allow.

    Attributes
    ----------
    rates_hz : dict[str, float]
        Per stream name (:data:`STREAMS`' values).
    max_hz : float
        The station's tick rate [Hz].
    """

    rates_hz: dict[str, float]
    max_hz: float
    defaults_hz: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.defaults_hz = dict(self.rates_hz)

    @classmethod
    def of(cls, telemetry_hz: float, tick_hz: float) -> "StreamRates":
        """The defaults: a heartbeat a second, everything else at ``telemetry_hz``."""
        rate = min(telemetry_hz, tick_hz)
        rates = {"heartbeat": min(1.0, tick_hz), "position": rate, "attitude": rate,
                 "collision": rate, "adsb": rate}  # fmt: skip
        return cls(rates, tick_hz)

    def set(self, stream: str, rate_hz: float) -> None:
        """Set a stream's rate [Hz], within the tick rate (≤ 0 stops it)."""
        self.rates_hz[stream] = min(max(rate_hz, 0.0), self.max_hz)

    def restore(self, stream: str) -> None:
        """Back to the default rate."""
        self.rates_hz[stream] = self.defaults_hz[stream]

    def interval_us(self, stream: str) -> int:
        """The stream's interval [µs], −1 when stopped."""
        rate = self.rates_hz[stream]
        return round(US_PER_S / rate) if rate > 0.0 else -1


def station_parameters(
    system_id: int, d_safe_m: float, lookahead_s: float, p_na: float, detect_hz: float,
    sensor_hz: float, rates: StreamRates,
) -> Callable[[], dict[str, float]]:  # fmt: skip
    """The station's read-only parameters (names ≤ 16 characters, SI units), evaluated when
    asked (the stream rates change)."""

    def values() -> dict[str, float]:
        r = rates.rates_hz
        return {
            "SYSID_THISMAV": float(system_id),
            "SA_DSAFE_M": d_safe_m,
            "SA_LOOKAHEAD_S": lookahead_s,
            "SA_P_NA": p_na,
            "SA_DETECT_HZ": detect_hz,
            "ADSB_RATE_HZ": sensor_hz,
            "SR_HEARTBEAT_HZ": r["heartbeat"],
            "SR_POSITION_HZ": r["position"],
            "SR_ATTITUDE_HZ": r["attitude"],
            "SR_COLLISION_HZ": r["collision"],
            "SR_ADSB_HZ": r["adsb"],
        }

    return values


@dataclass
class GroundStationResponder:
    """Answers a ground station's requests (module docstring).

    Parameters
    ----------
    mav : pymavlink MAVLink
        The station's own sender (its system and component ids, its sequence numbers).
    rates : StreamRates
        The telemetry's rates, changed by the stream requests.
    parameters : callable
        The parameters now, by name.
    answered : dict[str, int]
        Requests answered, by message type (for the run's counts).
    """

    mav: mavlink.MAVLink
    rates: StreamRates
    parameters: Callable[[], dict[str, float]]
    answered: dict[str, int] = field(default_factory=dict)

    @property
    def system_id(self) -> int:
        """This station's MAVLink system id."""
        return int(self.mav.srcSystem)

    def answer(self, msg: mavlink.MAVLink_message) -> list[bytes]:
        """The datagrams that answer ``msg`` (none for a message that asks nothing)."""
        kind = msg.get_type()
        handler = _HANDLERS.get(kind)
        if handler is None:
            return []
        out = handler(self, msg)
        if out is not None:
            self.answered[kind] = self.answered.get(kind, 0) + 1
        return out or []

    # -- parameters ---------------------------------------------------------------------------
    def _for_me(self, msg: mavlink.MAVLink_message) -> bool:
        target = int(getattr(msg, "target_system", 0))
        return target in (0, self.system_id)

    def _param_value(self, name: str, value: float, index: int, count: int) -> bytes:
        return pack(
            self.mav,
            mavlink.MAVLink_param_value_message(
                name.encode("ascii"), float(value), mavlink.MAV_PARAM_TYPE_REAL32, count, index
            ),
        )

    def _param_list(self, msg: mavlink.MAVLink_message) -> list[bytes] | None:
        if not self._for_me(msg):
            return None
        params = self.parameters()
        return [
            self._param_value(name, value, i, len(params))
            for i, (name, value) in enumerate(params.items())
        ]

    def _param_one(self, msg: mavlink.MAVLink_message) -> list[bytes] | None:
        if not self._for_me(msg):
            return None
        params = self.parameters()
        names = list(params)
        name = _param_name(msg.param_id)
        index = int(getattr(msg, "param_index", -1))
        if name in params:
            index = names.index(name)
        elif name or not 0 <= index < len(names):
            return None  # unknown: ignored
        return [self._param_value(names[index], params[names[index]], index, len(names))]

    # -- commands -----------------------------------------------------------------------------
    def _ack(self, msg: mavlink.MAVLink_message, result: int) -> bytes:
        return pack(
            self.mav,
            mavlink.MAVLink_command_ack_message(
                int(msg.command), result, 0, 0, msg.get_srcSystem(), msg.get_srcComponent()
            ),
        )

    def _command(self, msg: mavlink.MAVLink_message) -> list[bytes] | None:
        if not self._for_me(msg):
            return None
        cmd = int(msg.command)
        if cmd == mavlink.MAV_CMD_SET_MESSAGE_INTERVAL:
            stream = STREAMS.get(_message_id(msg.param1))
            if stream is None:
                return [self._ack(msg, mavlink.MAV_RESULT_DENIED)]
            interval = float(msg.param2)
            if interval == 0.0:
                self.rates.restore(stream)
            elif interval < 0.0:
                self.rates.set(stream, 0.0)
            else:
                self.rates.set(stream, US_PER_S / interval)
            return [self._ack(msg, mavlink.MAV_RESULT_ACCEPTED)]
        if cmd == mavlink.MAV_CMD_GET_MESSAGE_INTERVAL:
            msg_id = _message_id(msg.param1)
            stream = STREAMS.get(msg_id)
            if stream is None:
                return [self._ack(msg, mavlink.MAV_RESULT_DENIED)]
            reply = pack(
                self.mav,
                mavlink.MAVLink_message_interval_message(msg_id, self.rates.interval_us(stream)),
            )
            return [reply, self._ack(msg, mavlink.MAV_RESULT_ACCEPTED)]
        if cmd == mavlink.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES or (
            cmd == mavlink.MAV_CMD_REQUEST_MESSAGE
            and _message_id(msg.param1) == mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION
        ):
            return [self._version(), self._ack(msg, mavlink.MAV_RESULT_ACCEPTED)]
        return [self._ack(msg, mavlink.MAV_RESULT_UNSUPPORTED)]

    def _version(self) -> bytes:
        return pack(
            self.mav,
            mavlink.MAVLink_autopilot_version_message(
                mavlink.MAV_PROTOCOL_CAPABILITY_MAVLINK2, 0, 0, 0, 0,
                [0] * 8, [0] * 8, [0] * 8, 0, 0, 0,
            ),
        )  # fmt: skip

    def _data_stream(self, msg: mavlink.MAVLink_message) -> list[bytes] | None:
        if not self._for_me(msg):
            return None
        streams = _DATA_STREAMS.get(int(msg.req_stream_id))
        if streams is None:
            return []  # a stream the station does not send: nothing changes
        rate = float(msg.req_message_rate) if int(msg.start_stop) else 0.0
        for s in streams:
            self.rates.set(s, rate)
        return []

    # -- files --------------------------------------------------------------------------------
    def _ftp(self, msg: mavlink.MAVLink_message) -> list[bytes] | None:
        if int(msg.target_system) not in (0, self.system_id):
            return None
        req = bytes(msg.payload)
        if len(req) < 12:
            return None  # not a request header: nothing to answer
        seq = (int.from_bytes(req[0:2], "little") + 1) & 0xFFFF
        # seq (2), session, opcode NAK, size 1, req_opcode, burst_complete, padding,
        # offset (4), data[0] = the error
        header = (
            seq.to_bytes(2, "little")
            + bytes([req[2], mavlink.MAV_FTP_OPCODE_NAK, 1, req[3], 0, 0])
            + (0).to_bytes(4, "little")
        )
        payload = header + bytes([mavlink.MAV_FTP_ERR_UNKNOWNCOMMAND])
        payload += bytes(251 - len(payload))
        return [
            pack(
                self.mav,
                mavlink.MAVLink_file_transfer_protocol_message(
                    0, msg.get_srcSystem(), msg.get_srcComponent(), list(payload)
                ),
            )
        ]


def _param_name(raw: object) -> str:
    """A PARAM_* message's ``param_id`` as text (pymavlink gives str or bytes, NUL-padded)."""
    if isinstance(raw, bytes):
        raw = raw.decode("ascii", errors="replace")
    return str(raw).split("\x00", 1)[0][:_PARAM_ID_CHARS]


def _message_id(param: float) -> int:
    """A message id carried in a command's float parameter (−1 for none)."""
    return int(param) if math.isfinite(param) and 0 <= param < 1 << 24 else -1


_HANDLERS: dict[
    str, Callable[[GroundStationResponder, mavlink.MAVLink_message], list[bytes] | None]
] = {
    "PARAM_REQUEST_LIST": GroundStationResponder._param_list,
    "PARAM_REQUEST_READ": GroundStationResponder._param_one,
    "PARAM_SET": GroundStationResponder._param_one,
    "COMMAND_LONG": GroundStationResponder._command,
    "COMMAND_INT": GroundStationResponder._command,
    "REQUEST_DATA_STREAM": GroundStationResponder._data_stream,
    "FILE_TRANSFER_PROTOCOL": GroundStationResponder._ftp,
}
