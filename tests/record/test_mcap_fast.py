"""The lean MCAP writer writes the stock writer's file, byte for byte: with the open chunk's
messages accumulated in compiled code (``harness/record/_mcap_chunk.c``) and through its
Python path alike."""

import io
import struct

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from harness.compiled import extension
from harness.record.mcap_fast import MCAP_CHUNK, FastWriter

_MAX_U64 = 2**64 - 1


def _writer(kind: str, out: io.BytesIO, chunk_size: int) -> Writer:
    if kind == "stock":
        return Writer(out, chunk_size=chunk_size, compression=CompressionType.ZSTD)
    w = FastWriter(out, chunk_size=chunk_size, compression=CompressionType.ZSTD)
    if kind == "python":
        w._acc = None  # the Python path beside the compiled one
    return w


def _write(kind: str, seed: int, chunk_size: int) -> bytes:
    rng = np.random.default_rng(seed)
    out = io.BytesIO()
    w = _writer(kind, out, chunk_size)
    w.start(profile="", library="test")
    schema = w.register_schema("s", "jsonschema", b"{}")
    channels = [w.register_channel(f"/t{k}", "json", schema) for k in range(4)]
    w.add_metadata("m", {"a": "b"})
    t_ns = 1_000_000_000
    for n in range(3000):
        # Mostly increasing times, some out of order, payloads of any size (empty too).
        t_ns += int(rng.integers(-2_000_000, 20_000_000))
        data = rng.bytes(int(rng.integers(0, 700)))
        cid = channels[int(rng.integers(0, len(channels)))]
        w.add_message(cid, log_time=t_ns, data=data, publish_time=t_ns + 5, sequence=n)
        if n in (1000, 2000):  # written between chunks: the one being compressed goes first
            w.add_metadata(f"m{n}", {"n": str(n)})
            w.add_attachment(t_ns, t_ns, f"a{n}", "text/plain", rng.bytes(100))
        if n in (500, 1500, 2500):  # its records go into the open chunk, after its messages
            schema = w.register_schema(f"s{n}", "jsonschema", b"{}")
            channels.append(w.register_channel(f"/late{n}", "json", schema))
        if n == 2600:  # the fields' extremes, and a bytearray (the compiled path's fallback)
            w.add_message(channels[0], log_time=_MAX_U64, data=b"x", publish_time=0,
                          sequence=2**32 - 1)  # fmt: skip
            w.add_message(channels[1], log_time=0, data=bytearray(b"yz"), publish_time=_MAX_U64)
    w.finish()
    return out.getvalue()


@pytest.mark.parametrize("kind", ["compiled", "python"])
def test_the_file_is_the_stock_writers_byte_for_byte(kind: str) -> None:
    for seed, chunk in ((1, 256 * 1024), (2, 4096), (3, 1)):
        fast, stock = _write(kind, seed, chunk), _write("stock", seed, chunk)
        assert fast == stock
        messages = list(make_reader(io.BytesIO(fast)).iter_messages())
        assert len(messages) == 3002


@pytest.mark.parametrize("kind", ["compiled", "python", "stock"])
def test_a_field_out_of_range_is_refused_as_by_mcap(kind: str) -> None:
    """A sequence past a uint32 (or a negative time) raises struct's error, whichever path."""
    w = _writer(kind, io.BytesIO(), 1024)
    w.start(profile="", library="test")
    cid = w.register_channel("/t", "json", w.register_schema("s", "jsonschema", b"{}"))
    w.add_message(cid, log_time=1, data=b"a", publish_time=1, sequence=0)
    with pytest.raises(struct.error):
        w.add_message(cid, log_time=2, data=b"b", publish_time=2, sequence=2**32)
    with pytest.raises(struct.error):
        w.add_message(cid, log_time=-1, data=b"c", publish_time=3, sequence=1)


def test_the_lean_path_is_the_one_taken() -> None:
    """mcap's private state is where the writer expects it (else it falls back silently),
    and the compiled accumulator is used where it is built."""
    w = FastWriter(io.BytesIO())
    assert w._fast and w._background
    assert (w._acc is not None) == (extension(MCAP_CHUNK) is not None)


def test_a_chunk_is_compressed_while_the_next_fills() -> None:
    """A full chunk is handed to the worker thread and written only when the next one
    closes (or at finish): the file holds no chunk until then, and every one after."""
    out = io.BytesIO()
    w = FastWriter(out, chunk_size=1024, compression=CompressionType.ZSTD)
    w.start(profile="", library="test")
    cid = w.register_channel("/t", "json", w.register_schema("s", "jsonschema", b"{}"))
    header = out.tell()
    for n in range(12):  # 100-byte messages: a chunk closes every ~9
        w.add_message(cid, log_time=n, data=bytes(100), publish_time=n, sequence=n)
    assert w._pending is not None and out.tell() == header  # compressing, not yet written
    for n in range(12, 24):
        w.add_message(cid, log_time=n, data=bytes(100), publish_time=n, sequence=n)
    assert out.tell() > header  # the first chunk is in the file now
    w.finish()
    assert w._pending is None and w._pool is None
    assert len(list(make_reader(io.BytesIO(out.getvalue())).iter_messages())) == 24
