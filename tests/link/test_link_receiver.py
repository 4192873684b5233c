"""Hostile input is counted by reason and ignored, while every valid report still comes through."""

import math
import struct

import numpy as np
from pymavlink.dialects.v20 import common as mavlink

from harness.link.adsb import AdsbEncoder, AdsbFlags, AdsbIdentity
from harness.link.ownship import OwnshipEncoder
from harness.link.packing import pack
from harness.link.receiver import LinkReceiver, ReceiverConfig, RejectReason
from harness.world.frames import EnuFrame
from harness.world.state import kinematic_state

FRAME = EnuFrame(45.47, -73.74, 36.0)
KNOWN = frozenset({0x100001, 0x100002, 0x100003})
OWN_ICAO = 0x0A0A0A


def state_at(pos_enu, vel_enu, t_s=0.0):
    return kinematic_state(t_s, pos_enu, vel_enu, FRAME, heading_rad=0.0, airspeed_mps=50.0)


def raw_adsb(icao=0x100001, lat=455000000, lon=-737000000, flags=None, heading=0):
    mav = mavlink.MAVLink(None, srcSystem=1, srcComponent=mavlink.MAV_COMP_ID_ADSB)
    msg = mavlink.MAVLink_adsb_vehicle_message(
        ICAO_address=icao,
        lat=lat,
        lon=lon,
        altitude_type=1,
        altitude=500000,
        heading=heading,
        hor_velocity=5000,
        ver_velocity=0,
        callsign=b"X",
        emitter_type=1,
        tslc=0,
        flags=int(AdsbFlags.VALID_COORDS | AdsbFlags.VALID_ALTITUDE) if flags is None else flags,
        squawk=0,
    )
    return pack(mav, msg)


def unknown_msgid_packet(msgid=60000, payload=b"\x01\x02\x03\x04"):
    header = struct.pack("<BBBBBBB", 0xFD, len(payload), 0, 0, 0, 1, 1)
    return header + struct.pack("<I", msgid)[:3] + payload + b"\x00\x00"


def receiver():
    cfg = ReceiverConfig(allowed_icaos=KNOWN | {OWN_ICAO}, own_icao=OWN_ICAO)
    return LinkReceiver(FRAME, cfg)


def valid_datagrams(enc, n_each=3, t_s=0.0):
    out = []
    for k in range(n_each):
        for j, icao in enumerate(sorted(KNOWN)):
            pos = [1000.0 * j, 50.0 * (k + t_s), 900.0]
            out.append(enc.encode(state_at(pos, [0, 50, 0]), AdsbIdentity(icao, f"AC{j}")))
    return out


def test_hostile_batch_counted_and_valid_reports_all_come_through():
    rng = np.random.default_rng(5)
    enc = AdsbEncoder()
    valid = valid_datagrams(enc)
    good = valid[0]
    flipped = bytearray(good)
    flipped[14] ^= 0x5A  # inside the payload: the checksum no longer matches
    garbage = bytes(b for b in rng.integers(0, 256, 64, dtype=np.uint8) if b not in (0xFD, 0xFE))
    far = enc.encode(state_at([0.0, 60000.0, 900.0], [0, 50, 0]), AdsbIdentity(0x100001))
    hostile = {
        RejectReason.GARBAGE: [garbage, b""],
        RejectReason.BAD_CRC: [bytes(flipped)],
        RejectReason.TRUNCATED: [good[:-5], good[:7]],
        RejectReason.UNKNOWN_MESSAGE: [unknown_msgid_packet()],
        RejectReason.NOT_ADSB: [OwnshipEncoder().heartbeat()],
        RejectReason.OUT_OF_RANGE: [
            raw_adsb(icao=0x1000000),
            raw_adsb(lat=910000000),
            raw_adsb(lon=-1800000001),
            raw_adsb(heading=36000, flags=0b111),
        ],
        RejectReason.NO_POSITION: [raw_adsb(flags=int(AdsbFlags.VALID_HEADING))],
        RejectReason.UNKNOWN_ICAO: [raw_adsb(icao=0x777777)],
        RejectReason.SPOOFED: [raw_adsb(icao=OWN_ICAO), far],
    }
    # Interleave: valid first (so the jump check has a track), hostile in between.
    batch = list(valid[:3])
    rest = list(valid[3:])
    for items in hostile.values():
        for item in items:
            batch.append(item)
            if rest:
                batch.append(rest.pop(0))
    batch.extend(rest)
    # One datagram carrying garbage, then a valid packet: the packet still comes through.
    mixed_valid = enc.encode(state_at([1000, 120, 900], [0, 50, 0]), AdsbIdentity(0x100002))
    batch.append(b"\x00\x11\x22" + mixed_valid)
    hostile[RejectReason.GARBAGE].append(b"prefix")

    rx = receiver()
    reports = rx.receive(batch, t_s=1.0)
    assert len(reports) == len(valid) + 1
    assert [r.icao for r in reports[:3]] == sorted(KNOWN)
    counts = rx.counts
    for reason, items in hostile.items():
        assert counts[reason] == len(items), reason
    assert counts.accepted == len(valid) + 1
    assert counts.flood == 0 and counts.malformed == 0
    assert counts.rejected == sum(len(v) for v in hostile.values())


def test_several_packets_in_one_datagram():
    enc = AdsbEncoder()
    valid = valid_datagrams(enc, n_each=1)
    rx = receiver()
    reports = rx.receive([b"".join(valid)], t_s=0.0)
    assert [r.icao for r in reports] == sorted(KNOWN)


def test_flood_is_bounded_and_counted():
    enc = AdsbEncoder()
    cfg = ReceiverConfig(allowed_icaos=KNOWN, max_datagrams_per_tick=50)
    rx = LinkReceiver(FRAME, cfg)
    valid = valid_datagrams(enc, n_each=4)  # 12 valid datagrams first
    junk = [b"\x55" * 40] * 500
    reports = rx.receive(valid + junk, t_s=0.0)
    assert len(reports) == len(valid)
    assert rx.counts.garbage == 50 - len(valid)
    assert rx.counts.flood == len(valid) + len(junk) - 50
    # The next tick starts a fresh budget.
    assert len(rx.receive(valid_datagrams(enc, n_each=1, t_s=0.2), t_s=0.2)) == 3


def test_packets_per_datagram_bound():
    enc = AdsbEncoder()
    rx = LinkReceiver(FRAME, ReceiverConfig(max_packets_per_datagram=4))
    many = b"".join(valid_datagrams(enc, n_each=3))  # 9 packets in one datagram
    assert len(rx.receive([many], t_s=0.0)) == 4
    assert rx.counts.flood == 1


def test_jump_allowance_grows_with_time():
    enc = AdsbEncoder()
    rx = LinkReceiver(FRAME, ReceiverConfig(max_speed_mps=400.0, jump_margin_m=500.0))
    ident = AdsbIdentity(0x100001)
    assert rx.receive([enc.encode(state_at([0, 0, 900], [0, 50, 0]), ident)], 0.0)
    jumped = enc.encode(state_at([0, 10000, 900], [0, 50, 0]), ident)
    assert not rx.receive([jumped], 1.0)  # 10 km in 1 s
    assert rx.counts.spoofed == 1
    assert rx.receive([jumped], 30.0)  # 10 km in 30 s is believable
    assert math.isclose(rx.counts.accepted, 2)
