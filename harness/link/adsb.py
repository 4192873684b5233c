"""ADS-B over MAVLink 2: encode an intruder's state to ``ADSB_VEHICLE`` (246) and decode it back.

Wire format (``common`` dialect) and the quantisation applied, as on the wire:

==============  =========  ======================================  ====================
field           type       meaning                                 step
==============  =========  ======================================  ====================
ICAO_address    uint32     24-bit address, ≤ 0xFFFFFF              —
lat, lon        int32      geodetic latitude / longitude [degE7]   1e-7 deg (≈ 1.1 cm)
altitude_type   uint8      1 = ADSB_ALTITUDE_TYPE_GEOMETRIC        —
altitude        int32      altitude [mm]                           1 mm
heading         uint16     course over ground [cdeg], 0…35999      0.01 deg
hor_velocity    uint16     ground speed [cm/s], ≤ 655.35 m/s       1 cm/s
ver_velocity    int16      vertical speed [cm/s], positive up      1 cm/s
callsign        char[9]    up to 8 characters, NUL-terminated      —
emitter_type    uint8      ADSB_EMITTER_TYPE                       —
tslc            uint8      time since last communication [s]       1 s
flags           uint16     ADSB_FLAGS bits                         —
squawk          uint16     Mode A code, its four octal digits      —
                           written as a decimal number (7700)
==============  =========  ======================================  ====================

All values are rounded to the nearest step and saturated at the field's limits. The
altitude sent is the state's ``alt_msl_m`` labelled geometric; the decoder hands the same
number to the ENU frame, so encode → decode is consistent whatever datum the frame uses.

Interfaces
----------
``AdsbEncoder(system_id, component_id).encode(state, identity, tslc_s) -> bytes`` packs one
datagram from an ``AircraftState`` (usually the sensor's noisy copy of the truth).
``decode_adsb(msg, t_s, to_enu) -> AdsbReport`` turns a parsed, validated message into SI
units; ``harness.link.receiver.LinkReceiver`` is the hostile-input-safe path from bytes.
"""

import enum
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from pymavlink.dialects.v20 import common as mavlink

from harness.geometry import wrap_2pi
from harness.link.frames import GeodeticToEnu
from harness.link.packing import pack_fields
from harness.units import CDEG_PER_DEG, CM_PER_M, DEGE7_PER_DEG, MM_PER_M
from harness.world.state import AircraftState

ICAO_MAX = 0xFFFFFF  # largest 24-bit ICAO address
CALLSIGN_MAX_CHARS = 8  # char[9] including the terminating NUL

_UINT8_MAX = 255
_UINT16_MAX = 65535
_INT16_MIN, _INT16_MAX = -32768, 32767
_INT32_MIN, _INT32_MAX = -(2**31), 2**31 - 1


class AdsbFlags(enum.IntFlag):
    """``ADSB_FLAGS`` bits of ``ADSB_VEHICLE.flags``."""

    VALID_COORDS = mavlink.ADSB_FLAGS_VALID_COORDS
    VALID_ALTITUDE = mavlink.ADSB_FLAGS_VALID_ALTITUDE
    VALID_HEADING = mavlink.ADSB_FLAGS_VALID_HEADING
    VALID_VELOCITY = mavlink.ADSB_FLAGS_VALID_VELOCITY
    VALID_CALLSIGN = mavlink.ADSB_FLAGS_VALID_CALLSIGN
    VALID_SQUAWK = mavlink.ADSB_FLAGS_VALID_SQUAWK
    SIMULATED = mavlink.ADSB_FLAGS_SIMULATED
    VERTICAL_VELOCITY_VALID = mavlink.ADSB_FLAGS_VERTICAL_VELOCITY_VALID
    BARO_VALID = mavlink.ADSB_FLAGS_BARO_VALID
    SOURCE_UAT = mavlink.ADSB_FLAGS_SOURCE_UAT


class EmitterType(enum.IntEnum):
    """``ADSB_EMITTER_TYPE`` (the common ones; other wire values decode to NO_INFO)."""

    NO_INFO = mavlink.ADSB_EMITTER_TYPE_NO_INFO
    LIGHT = mavlink.ADSB_EMITTER_TYPE_LIGHT
    SMALL = mavlink.ADSB_EMITTER_TYPE_SMALL
    LARGE = mavlink.ADSB_EMITTER_TYPE_LARGE
    HIGH_VORTEX_LARGE = mavlink.ADSB_EMITTER_TYPE_HIGH_VORTEX_LARGE
    HEAVY = mavlink.ADSB_EMITTER_TYPE_HEAVY
    HIGHLY_MANUV = mavlink.ADSB_EMITTER_TYPE_HIGHLY_MANUV
    ROTOCRAFT = mavlink.ADSB_EMITTER_TYPE_ROTOCRAFT
    GLIDER = mavlink.ADSB_EMITTER_TYPE_GLIDER
    ULTRA_LIGHT = mavlink.ADSB_EMITTER_TYPE_ULTRA_LIGHT
    UAV = mavlink.ADSB_EMITTER_TYPE_UAV


# What a simulated intruder with a full, valid state sets.
FULL_FLAGS = (
    AdsbFlags.VALID_COORDS
    | AdsbFlags.VALID_ALTITUDE
    | AdsbFlags.VALID_HEADING
    | AdsbFlags.VALID_VELOCITY
    | AdsbFlags.VERTICAL_VELOCITY_VALID
    | AdsbFlags.SIMULATED
)
# The bits as plain ints: IntFlag arithmetic costs microseconds an operation, per report.
_ALL_FLAGS = sum(int(f) for f in AdsbFlags)
_COORDS = int(AdsbFlags.VALID_COORDS)
_ALTITUDE = int(AdsbFlags.VALID_ALTITUDE)
_HEADING = int(AdsbFlags.VALID_HEADING)
_VELOCITY = int(AdsbFlags.VALID_VELOCITY)
_VERTICAL = int(AdsbFlags.VERTICAL_VELOCITY_VALID)
_CALLSIGN = int(AdsbFlags.VALID_CALLSIGN)
_SQUAWK = int(AdsbFlags.VALID_SQUAWK)
_EMITTERS = {int(e): e for e in EmitterType}


@dataclass(frozen=True, slots=True)
class AdsbIdentity:
    """Who an intruder says it is.

    Attributes
    ----------
    icao : int
        24-bit ICAO address, 0 … 0xFFFFFF.
    callsign : str
        Up to 8 characters (A–Z, 0–9, space); empty for none.
    emitter_type : EmitterType
        ADS-B emitter category.
    squawk : int | None
        Mode A code as its four octal digits read as a decimal number (e.g. 7000), or None.
    """

    icao: int
    callsign: str = ""
    emitter_type: EmitterType = EmitterType.LIGHT
    squawk: int | None = None

    def __post_init__(self) -> None:
        if not 0 <= self.icao <= ICAO_MAX:
            raise ValueError(f"ICAO address must be in 0…0xFFFFFF; got {self.icao:#x}")
        if len(self.callsign) > CALLSIGN_MAX_CHARS or not self.callsign.isascii():
            raise ValueError(f"callsign must be ≤ 8 ASCII characters; got {self.callsign!r}")
        if self.squawk is not None and (
            not 0 <= self.squawk <= 7777 or any(c in "89" for c in str(self.squawk))
        ):
            raise ValueError(f"squawk must be four octal digits 0000…7777; got {self.squawk}")


@dataclass(frozen=True, slots=True)
class AdsbReport:
    """One decoded ``ADSB_VEHICLE`` report in SI units.

    Quantities whose validity flag is clear are NaN.

    Attributes
    ----------
    t_s : float
        Simulation time the report was received [s].
    icao : int
        24-bit ICAO address.
    callsign : str
        Callsign ("" when VALID_CALLSIGN is clear).
    emitter_type : EmitterType
        Emitter category.
    squawk : int | None
        Mode A code (None when VALID_SQUAWK is clear).
    flags : AdsbFlags
        The flags as received.
    tslc_s : float
        Time since last communication reported by the transponder [s], 1 s resolution.
    lat_deg, lon_deg : float
        Geodetic position [deg] (NaN unless VALID_COORDS).
    alt_m : float
        Geometric altitude [m] (NaN unless VALID_ALTITUDE).
    pos_enu_m : numpy.ndarray
        The position in the local ENU frame [m], shape (3,); east/north NaN unless
        VALID_COORDS, up NaN unless VALID_ALTITUDE.
    course_rad : float
        Course over ground, clockwise from north, [0, 2π) [rad] (NaN unless VALID_HEADING).
    ground_speed_mps : float
        Horizontal speed [m/s] (NaN unless VALID_VELOCITY).
    vertical_speed_mps : float
        Climb rate, positive up [m/s] (NaN unless VERTICAL_VELOCITY_VALID).
    vel_enu_mps : numpy.ndarray
        ENU velocity [m/s], shape (3,); horizontal NaN unless VALID_HEADING and
        VALID_VELOCITY, vertical NaN unless VERTICAL_VELOCITY_VALID.
    """

    t_s: float
    icao: int
    callsign: str
    emitter_type: EmitterType
    squawk: int | None
    flags: AdsbFlags
    tslc_s: float
    lat_deg: float
    lon_deg: float
    alt_m: float
    pos_enu_m: np.ndarray
    course_rad: float
    ground_speed_mps: float
    vertical_speed_mps: float
    vel_enu_mps: np.ndarray

    @property
    def simulated(self) -> bool:
        """True when the sender marked the report as simulated."""
        return bool(self.flags & AdsbFlags.SIMULATED)


def _round_clip(x: float, lo: int, hi: int) -> int:
    return int(min(max(round(x), lo), hi))


class AdsbEncoder:
    """Packs ``ADSB_VEHICLE`` datagrams as one MAVLink 2 sender (system, component).

    The sender is a pymavlink ``MAVLink`` object with no file; the sequence number advances
    by one per datagram, so the bytes are deterministic.

    Parameters
    ----------
    system_id, component_id : int
        MAVLink source system and component of the simulated ADS-B receiver.
    """

    def __init__(self, system_id: int = 1, component_id: int = mavlink.MAV_COMP_ID_ADSB) -> None:
        self._mav = mavlink.MAVLink(None, srcSystem=system_id, srcComponent=component_id)

    def message(
        self, state: AircraftState, identity: AdsbIdentity, tslc_s: float = 0.0
    ) -> mavlink.MAVLink_adsb_vehicle_message:
        """Build the ``ADSB_VEHICLE`` message for a state, quantised as on the wire.

        Parameters
        ----------
        state : AircraftState
            The (possibly noisy) intruder state; uses lat/lon/alt and ``vel_enu_mps``.
        identity : AdsbIdentity
            ICAO, callsign, emitter type and squawk.
        tslc_s : float
            Time since the last communication [s], rounded and clipped to 0…255.

        Returns
        -------
        pymavlink.dialects.v20.common.MAVLink_adsb_vehicle_message
        """
        return mavlink.MAVLink_adsb_vehicle_message(**self.fields(state, identity, tslc_s))

    def fields(
        self, state: AircraftState, identity: AdsbIdentity, tslc_s: float = 0.0
    ) -> dict[str, Any]:
        """The ``ADSB_VEHICLE`` fields of :meth:`message`, by name."""
        ve, vn, vu = (float(v) for v in state.vel_enu_mps)
        flags = int(FULL_FLAGS)
        if identity.callsign:
            flags |= _CALLSIGN
        if identity.squawk is not None:
            flags |= _SQUAWK
        course = wrap_2pi(math.atan2(ve, vn))
        heading_cdeg = round(math.degrees(course) * CDEG_PER_DEG) % 36000
        return {
            "ICAO_address": identity.icao,
            "lat": _round_clip(state.lat_deg * DEGE7_PER_DEG, -900_000_000, 900_000_000),
            "lon": _round_clip(state.lon_deg * DEGE7_PER_DEG, -1_800_000_000, 1_800_000_000),
            "altitude_type": mavlink.ADSB_ALTITUDE_TYPE_GEOMETRIC,
            "altitude": _round_clip(state.alt_msl_m * MM_PER_M, _INT32_MIN, _INT32_MAX),
            "heading": heading_cdeg,
            "hor_velocity": _round_clip(math.hypot(ve, vn) * CM_PER_M, 0, _UINT16_MAX),
            "ver_velocity": _round_clip(vu * CM_PER_M, _INT16_MIN, _INT16_MAX),
            "callsign": identity.callsign.upper().encode("ascii"),
            "emitter_type": int(identity.emitter_type),
            "tslc": _round_clip(tslc_s, 0, _UINT8_MAX),
            "flags": flags,
            "squawk": identity.squawk if identity.squawk is not None else 0,
        }

    def encode(self, state: AircraftState, identity: AdsbIdentity, tslc_s: float = 0.0) -> bytes:
        """Pack one ``ADSB_VEHICLE`` datagram (MAVLink 2 bytes); see :meth:`message` (the same
        bytes, packed from the fields: :func:`harness.link.packing.pack_fields`)."""
        fields = self.fields(state, identity, tslc_s)
        return pack_fields(self._mav, mavlink.MAVLink_adsb_vehicle_message, **fields)


def decode_adsb(
    msg: mavlink.MAVLink_adsb_vehicle_message, t_s: float, to_enu: GeodeticToEnu
) -> AdsbReport:
    """Convert a parsed ``ADSB_VEHICLE`` message to an ``AdsbReport`` in SI units.

    The message is assumed in range (``LinkReceiver`` checks that first).

    Parameters
    ----------
    msg : MAVLink_adsb_vehicle_message
        The parsed message.
    t_s : float
        Reception time [s].
    to_enu : GeodeticToEnu
        Geodetic (deg, deg, m) → ENU [m] conversion of the scenario frame.

    Returns
    -------
    AdsbReport
    """
    bits = int(msg.flags) & _ALL_FLAGS
    nan = math.nan
    has_coords = bool(bits & _COORDS)
    has_alt = bool(bits & _ALTITUDE)
    lat = msg.lat / DEGE7_PER_DEG if has_coords else nan
    lon = msg.lon / DEGE7_PER_DEG if has_coords else nan
    alt = msg.altitude / MM_PER_M if has_alt else nan
    if has_coords:
        pos = np.asarray(to_enu(lat, lon, alt if has_alt else 0.0), dtype=np.float64).copy()
        if not has_alt:
            pos[2] = nan
    else:
        # Without coordinates there is no ENU point, not even its up component.
        pos = np.array([nan, nan, nan])

    course = math.radians(msg.heading / CDEG_PER_DEG) if bits & _HEADING else nan
    speed = msg.hor_velocity / CM_PER_M if bits & _VELOCITY else nan
    climb = msg.ver_velocity / CM_PER_M if bits & _VERTICAL else nan
    vel = np.array([speed * math.sin(course), speed * math.cos(course), climb])

    raw_call = msg.callsign
    callsign = (
        raw_call.decode("ascii", errors="replace") if isinstance(raw_call, bytes) else raw_call
    )
    return AdsbReport(
        t_s=float(t_s),
        icao=int(msg.ICAO_address),
        callsign=callsign.strip() if bits & _CALLSIGN else "",
        emitter_type=_EMITTERS.get(int(msg.emitter_type), EmitterType.NO_INFO),
        squawk=int(msg.squawk) if bits & _SQUAWK else None,
        flags=AdsbFlags(bits),
        tslc_s=float(msg.tslc),
        lat_deg=lat,
        lon_deg=lon,
        alt_m=alt,
        pos_enu_m=pos,
        course_rad=course,
        ground_speed_mps=speed,
        vertical_speed_mps=climb,
        vel_enu_mps=vel,
    )
