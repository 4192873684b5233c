"""Packing from field values gives pymavlink's own bytes, frame for frame."""

import re

import numpy as np
import pytest
from pymavlink.dialects.v20 import common as mavlink

from harness.link.adsb import AdsbEncoder, AdsbIdentity
from harness.link.ownship import OwnshipEncoder
from harness.link.packing import pack, pack_fields
from harness.world.state import AircraftState, Controls

# Each message the link sends per tick, with a generator of random field values that fill
# the fields' whole ranges (zeros too: MAVLink 2 trims the payload's trailing zero bytes).
_INT_RANGES = {"b": (-128, 127), "B": (0, 255), "h": (-32768, 32767), "H": (0, 65535),
               "i": (-(2**31), 2**31 - 1), "I": (0, 2**32 - 1), "q": (-(2**63), 2**63 - 1),
               "Q": (0, 2**63 - 1)}  # fmt: skip
MESSAGES = [
    mavlink.MAVLink_adsb_vehicle_message,
    mavlink.MAVLink_global_position_int_message,
    mavlink.MAVLink_attitude_message,
    mavlink.MAVLink_heartbeat_message,
    mavlink.MAVLink_collision_message,
    mavlink.MAVLink_param_value_message,
    mavlink.MAVLink_command_ack_message,
]


def _random_fields(cls: type, rng: np.random.Generator) -> dict[str, object]:
    """Random values for every field of ``cls``, by its wire layout (one struct code per
    field: these messages have no numeric arrays; ``16s`` is one text field)."""
    codes = re.findall(r"(\d*)([a-zA-Z])", cls.unpacker.format[1:])
    assert all(c == "s" or not n for n, c in codes), "a numeric array field"
    out: dict[str, object] = {}
    for name, (n, code) in zip(cls.ordered_fieldnames, codes, strict=True):
        zero = rng.random() < 0.3
        if code == "s":
            k = 0 if zero else int(rng.integers(1, int(n) + 1))
            out[name] = bytes(rng.integers(65, 91, k).astype(np.uint8))
        elif code in "fd":
            out[name] = 0.0 if zero else float(rng.normal(0.0, 1e3))
        else:
            lo, hi = _INT_RANGES[code]
            out[name] = 0 if zero else int(rng.integers(lo, hi, endpoint=True, dtype=np.int64))
    return out


@pytest.mark.parametrize("cls", MESSAGES, ids=lambda c: c.msgname)
def test_packing_fields_gives_pymavlinks_frame(cls: type) -> None:
    rng = np.random.default_rng(cls.id)
    fast = mavlink.MAVLink(None, srcSystem=7, srcComponent=190)
    slow = mavlink.MAVLink(None, srcSystem=7, srcComponent=190)
    for _ in range(300):  # more than 256: the sequence number wraps in both
        fields = _random_fields(cls, rng)
        assert pack_fields(fast, cls, **fields) == pack(slow, cls(**fields))
        assert fast.seq == slow.seq


def test_a_missing_field_is_an_error_not_a_zero() -> None:
    mav = mavlink.MAVLink(None)
    with pytest.raises(KeyError):
        pack_fields(mav, mavlink.MAVLink_attitude_message, time_boot_ms=1, roll=0.0)


def _state(rng: np.random.Generator) -> AircraftState:
    return AircraftState(
        t_s=float(rng.uniform(0, 4000)),
        pos_enu_m=rng.normal(0, 2e4, 3),
        vel_enu_mps=rng.normal(0, 80, 3),
        lat_deg=float(rng.uniform(-89, 89)),
        lon_deg=float(rng.uniform(-180, 180)),
        alt_msl_m=float(rng.uniform(-400, 15000)),
        roll_rad=float(rng.uniform(-1, 1)),
        pitch_rad=float(rng.uniform(-0.5, 0.5)),
        heading_rad=float(rng.uniform(0, 2 * np.pi)),
        rates_radps=rng.normal(0, 0.2, 3),
        airspeed_mps=float(rng.uniform(20, 250)),
        alpha_rad=0.05,
        beta_rad=0.0,
        controls=Controls(0.0, 0.0, 0.0, (0.5,)),
        climb_mps=float(rng.normal(0, 5)),
        density_kgm3=1.0,
    )


def test_the_encoders_send_what_their_messages_pack_to() -> None:
    """The telemetry each tick sends (ADS-B, position, attitude, heartbeat) is the frame of
    the pymavlink message with the same fields, sequence numbers included."""
    rng = np.random.default_rng(5)
    adsb = AdsbEncoder(system_id=3)
    adsb_ref = mavlink.MAVLink(None, srcSystem=3, srcComponent=mavlink.MAV_COMP_ID_ADSB)
    own = OwnshipEncoder(system_id=2, home_alt_m=120.0)
    own_ref = mavlink.MAVLink(None, srcSystem=2, srcComponent=mavlink.MAV_COMP_ID_AUTOPILOT1)
    for i in range(60):
        s = _state(rng)
        ident = AdsbIdentity(icao=int(rng.integers(1, 0xFFFFFF)), callsign="TEST" if i % 2 else "",
                             squawk=7700 if i % 3 == 0 else None)  # fmt: skip
        assert adsb.encode(s, ident, 1.0) == pack(adsb_ref, adsb.message(s, ident, 1.0))
        frames = [own.global_position_int(s), own.attitude(s), own.heartbeat(i % 2 == 0)]
        parser = mavlink.MAVLink(None)
        parsed = [parser.parse_char(f) for f in frames]
        assert [m.get_type() for m in parsed] == ["GLOBAL_POSITION_INT", "ATTITUDE", "HEARTBEAT"]
        for frame, msg in zip(frames, parsed, strict=True):
            same = type(msg)(**{n: _raw(msg, n) for n in msg.ordered_fieldnames})
            assert frame == pack(own_ref, same)


def _raw(msg: mavlink.MAVLink_message, name: str) -> object:
    return getattr(msg, f"_{name}_raw", getattr(msg, name))
