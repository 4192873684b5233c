"""ADSB_VEHICLE encode → decode round trip within the wire quantisation, and the wire fields."""

import math

import numpy as np
import pytest
from pymavlink.dialects.v20 import common as mavlink

from harness.link.adsb import (
    AdsbEncoder,
    AdsbFlags,
    AdsbIdentity,
    EmitterType,
    decode_adsb,
)
from harness.world.frames import EnuFrame
from harness.world.state import kinematic_state

FRAME = EnuFrame(45.47, -73.74, 36.0)


def state_at(pos_enu, vel_enu, t_s=0.0):
    return kinematic_state(t_s, pos_enu, vel_enu, FRAME, heading_rad=0.0, airspeed_mps=0.0)


def parse_one(data: bytes):
    mav = mavlink.MAVLink(None)
    msgs = mav.parse_buffer(data)
    assert msgs is not None and len(msgs) == 1
    return msgs[0]


def test_wire_fields():
    ident = AdsbIdentity(0xC0FFEE, "INTR1", EmitterType.LIGHT, squawk=1200)
    # Climbing at 2.5 m/s, flying south-west at 60 m/s.
    st = state_at([1000.0, -2000.0, 914.4], [-60 / math.sqrt(2), -60 / math.sqrt(2), 2.5])
    msg = parse_one(AdsbEncoder().encode(st, ident, tslc_s=1.4))
    assert msg.get_type() == "ADSB_VEHICLE" and msg.get_msgId() == 246
    assert msg.ICAO_address == 0xC0FFEE
    assert msg.altitude_type == mavlink.ADSB_ALTITUDE_TYPE_GEOMETRIC
    assert msg.lat == round(st.lat_deg * 1e7) and msg.lon == round(st.lon_deg * 1e7)
    assert msg.altitude == round(st.alt_msl_m * 1000)
    assert msg.heading == 22500  # course over ground 225°
    assert msg.hor_velocity == 6000 and msg.ver_velocity == 250  # cm/s, positive up
    assert msg.callsign == "INTR1" and msg.squawk == 1200 and msg.tslc == 1
    assert msg.emitter_type == mavlink.ADSB_EMITTER_TYPE_LIGHT
    expected = (
        AdsbFlags.VALID_COORDS
        | AdsbFlags.VALID_ALTITUDE
        | AdsbFlags.VALID_HEADING
        | AdsbFlags.VALID_VELOCITY
        | AdsbFlags.VALID_CALLSIGN
        | AdsbFlags.VALID_SQUAWK
        | AdsbFlags.SIMULATED
        | AdsbFlags.VERTICAL_VELOCITY_VALID
    )
    assert msg.flags == int(expected)
    assert msg.get_header().srcComponent == mavlink.MAV_COMP_ID_ADSB


def test_round_trip_within_quantisation():
    rng = np.random.default_rng(11)
    enc = AdsbEncoder()
    ident = AdsbIdentity(0x00A1B2, "", EmitterType.UAV)
    for _ in range(300):
        pos = rng.uniform([-30000, -30000, 50], [30000, 30000, 12000])
        speed, course = rng.uniform(0.5, 300.0), rng.uniform(0, 2 * math.pi)
        vel = np.array([speed * math.sin(course), speed * math.cos(course), rng.uniform(-50, 50)])
        st = state_at(pos, vel)
        rep = decode_adsb(parse_one(enc.encode(st, ident)), 5.0, FRAME)
        assert abs(rep.lat_deg - st.lat_deg) <= 0.5e-7 + 1e-12
        assert abs(rep.lon_deg - st.lon_deg) <= 0.5e-7 + 1e-12
        assert abs(rep.alt_m - st.alt_msl_m) <= 0.5e-3 + 1e-9
        # 0.5e-7 deg is ≤ 5.6 mm of arc in latitude (less in longitude).
        assert np.linalg.norm(rep.pos_enu_m - pos) < 0.01
        assert abs(rep.ground_speed_mps - speed) <= 0.005 + 1e-9
        assert abs(rep.vertical_speed_mps - vel[2]) <= 0.005 + 1e-9
        dcourse = (rep.course_rad - course + math.pi) % (2 * math.pi) - math.pi
        assert abs(dcourse) <= math.radians(0.005) + 1e-12
        # Velocity error: speed step plus the course step times the speed.
        bound = 0.005 + speed * math.radians(0.005) + 0.005
        assert np.linalg.norm(rep.vel_enu_mps - vel) <= bound
        assert rep.icao == 0x00A1B2 and rep.callsign == "" and rep.squawk is None
        assert rep.simulated and rep.t_s == 5.0 and rep.emitter_type is EmitterType.UAV


def test_saturation_and_determinism():
    ident = AdsbIdentity(1)
    st = state_at([0, 0, 100], [700.0, 0.0, -400.0])
    a = AdsbEncoder().encode(st, ident, tslc_s=1000.0)
    b = AdsbEncoder().encode(st, ident, tslc_s=1000.0)
    assert a == b  # same sender, same sequence, same bytes
    msg = parse_one(a)
    assert msg.hor_velocity == 65535 and msg.ver_velocity == -32768 and msg.tslc == 255
    enc = AdsbEncoder()
    seqs = [parse_one(enc.encode(st, ident)).get_seq() for _ in range(3)]
    assert seqs == [0, 1, 2]


def test_invalid_flags_decode_to_nan():
    msg = mavlink.MAVLink_adsb_vehicle_message(
        ICAO_address=5,
        lat=455000000,
        lon=-737000000,
        altitude_type=1,
        altitude=500000,
        heading=9000,
        hor_velocity=5000,
        ver_velocity=0,
        callsign=b"",
        emitter_type=0,
        tslc=0,
        flags=int(AdsbFlags.VALID_COORDS),
        squawk=0,
    )
    rep = decode_adsb(msg, 0.0, FRAME)
    assert np.isfinite(rep.pos_enu_m[:2]).all() and math.isnan(rep.pos_enu_m[2])
    assert np.isnan(rep.vel_enu_mps).all() and math.isnan(rep.alt_m)


def test_identity_validation():
    with pytest.raises(ValueError, match="ICAO"):
        AdsbIdentity(0x1000000)
    with pytest.raises(ValueError, match="callsign"):
        AdsbIdentity(1, "TOOLONGCS")
    with pytest.raises(ValueError, match="squawk"):
        AdsbIdentity(1, squawk=1280)
