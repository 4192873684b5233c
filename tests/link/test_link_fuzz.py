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
