"""Fuzzing the receiver: random bytes and every single-byte corruption never raise or leak."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from harness.link.adsb import AdsbEncoder, AdsbIdentity
from harness.link.receiver import LinkReceiver, ReceiverConfig
from harness.world.frames import EnuFrame
from harness.world.state import kinematic_state

FRAME = EnuFrame(45.47, -73.74, 36.0)


def _state(north_m):
    return kinematic_state(0.0, [0.0, north_m, 900.0], [0, 50.0, 0], FRAME, heading_rad=0.0)


ENC = AdsbEncoder()
VALID = [ENC.encode(_state(10.0 * k), AdsbIdentity(0x200000 + k, "FZ")) for k in range(4)]


@settings(max_examples=300, deadline=None)
@given(
    junk=st.lists(st.binary(min_size=0, max_size=320), max_size=12),
    where=st.lists(st.integers(min_value=0, max_value=12), min_size=4, max_size=4),
)
def test_random_datagrams_never_raise_and_never_block_valid_ones(junk, where):
    batch = list(junk)
    for pos, pkt in zip(where, VALID, strict=True):
        batch.insert(min(pos, len(batch)), pkt)
    rx = LinkReceiver(FRAME, ReceiverConfig(allowed_icaos=frozenset(range(0x200000, 0x200004))))
    reports = rx.receive(batch, t_s=0.0)
    assert sorted(r.icao for r in reports) == list(range(0x200000, 0x200004))
    assert rx.counts.accepted == 4


@settings(max_examples=300, deadline=None)
@given(st.binary(min_size=0, max_size=2000))
def test_random_bytes_with_markers(data):
    # Sprinkle start markers so the parser goes deep into header and payload decoding.
    mixed = bytes(b if i % 7 else 0xFD for i, b in enumerate(data))
    rx = LinkReceiver(FRAME)
    assert rx.receive([data, mixed], t_s=0.0) == []


def test_every_single_byte_corruption_is_rejected():
    rng = np.random.default_rng(1)
    pkt = VALID[0]
    rx = LinkReceiver(FRAME, ReceiverConfig(jump_margin_m=1e9))
    n = 0
    for index in range(len(pkt)):
        for mask in range(1, 256):
            bad = bytearray(pkt)
            bad[index] ^= mask
            assert rx.receive([bytes(bad)], t_s=0.0) == [], (index, mask)
            n += 1
    # Seeded random multi-byte corruption as well.
    for _ in range(2000):
        bad = np.frombuffer(pkt, dtype=np.uint8).copy()
        idx = rng.choice(len(pkt), size=rng.integers(2, 6), replace=False)
        bad[idx] ^= rng.integers(1, 256, size=idx.size, dtype=np.uint8)
        rx.receive([bad.tobytes()], t_s=0.0)  # must not raise (a 2⁻¹⁶ CRC pass is allowed)
    assert rx.counts.rejected >= n


class _ParserOnly(LinkReceiver):
    """The receiver with every datagram through pymavlink's parser (no single-frame decode)."""

    def _one_frame(self, data: bytes) -> None:
        return None


def _outcome(rx: LinkReceiver, batches: list[list[bytes]]) -> list[object]:
    out: list[object] = []
    for t, batch in enumerate(batches):
        reports = rx.receive(batch, t_s=float(t))
        out.append([(r.icao, r.t_s, r.flags, r.pos_enu_m.tolist(), r.vel_enu_mps.tolist(),
                     r.callsign, r.squawk, r.tslc_s) for r in reports])  # fmt: skip
        out.append(
            [(m.get_type(), m.get_srcSystem(), m.to_dict()) for m in rx.take_ground_station()]
        )
    out.append(rx.counts)
    return out


def test_single_frames_decode_as_the_parser_decodes_them() -> None:
    """Genuine reports, other messages, and every kind of damaged, short, long, signed,
    doubled and unknown frame: the same reports, ground-station messages and counts with
    the single-frame decode as through the parser alone."""
    from pymavlink.dialects.v20 import common as mavlink

    from harness.link.ownship import OwnshipEncoder

    rng = np.random.default_rng(8)
    own = OwnshipEncoder(system_id=255)  # a "ground station" sender too
    others = [own.heartbeat(), own.attitude(_state(5.0)), own.global_position_int(_state(7.0))]
    batches: list[list[bytes]] = []
    for t in range(120):
        batch: list[bytes] = []
        for k in range(4):
            pkt = ENC.encode(_state(10.0 * k + 60.0 * t), AdsbIdentity(0x200000 + k, "FZ"))
            kind = rng.integers(0, 9)
            if kind == 1:  # one byte flipped anywhere
                bad = bytearray(pkt)
                bad[int(rng.integers(0, len(bad)))] ^= int(rng.integers(1, 256))
                pkt = bytes(bad)
            elif kind == 2:  # cut short or padded
                pkt = pkt[: int(rng.integers(1, len(pkt)))] if rng.random() < 0.5 else pkt + b"\0"
            elif kind == 3:  # two frames in one datagram
                pkt = pkt + ENC.encode(_state(3.0), AdsbIdentity(0x200009, "FZ"))
            elif kind == 4:  # the signed flag set, no signature
                bad = bytearray(pkt)
                bad[2] = mavlink.MAVLINK_IFLAG_SIGNED
                pkt = bytes(bad)
            elif kind == 5:  # an unknown message id
                bad = bytearray(pkt)
                bad[7:10] = (0xFFFFF0).to_bytes(3, "little")
                pkt = bytes(bad)
            elif kind == 6:
                pkt = others[int(rng.integers(0, len(others)))]
            elif kind == 7:  # a genuine frame whose position jumps: a spoof
                pkt = ENC.encode(_state(9e5), AdsbIdentity(0x200000 + k, "FZ"))
            batch.append(pkt)
        batches.append(batch)
    outcomes = []
    for config in (ReceiverConfig(), ReceiverConfig(max_packets_per_datagram=0)):
        fast = _outcome(LinkReceiver(FRAME, config), batches)
        assert fast == _outcome(_ParserOnly(FRAME, config), batches)
        outcomes.append(fast[-1])
    counts = outcomes[0]  # every path taken: accepted, damaged, other senders, flooded
    assert min(counts.accepted, counts.bad_crc, counts.ground_station, counts.spoofed) > 0
    assert min(counts.truncated, counts.garbage, counts.unknown_message) > 0
