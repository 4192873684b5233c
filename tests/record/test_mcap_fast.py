"""The lean MCAP writer writes the stock writer's file, byte for byte."""

import io

import numpy as np
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from harness.record.mcap_fast import FastWriter


def _write(cls: type[Writer], seed: int, chunk_size: int) -> bytes:
    rng = np.random.default_rng(seed)
    out = io.BytesIO()
    w = cls(out, chunk_size=chunk_size, compression=CompressionType.ZSTD)
    w.start(profile="", library="test")
    schema = w.register_schema("s", "jsonschema", b"{}")
    channels = [w.register_channel(f"/t{k}", "json", schema) for k in range(4)]
    w.add_metadata("m", {"a": "b"})
    t_ns = 1_000_000_000
    for n in range(3000):
        # Mostly increasing times, some out of order, payloads of any size (empty too).
        t_ns += int(rng.integers(-2_000_000, 20_000_000))
        data = rng.bytes(int(rng.integers(0, 700)))
        cid = channels[int(rng.integers(0, 4))]
        w.add_message(cid, log_time=t_ns, data=data, publish_time=t_ns + 5, sequence=n)
        if n in (1000, 2000):  # written between chunks: the one being compressed goes first
            w.add_metadata(f"m{n}", {"n": str(n)})
            w.add_attachment(t_ns, t_ns, f"a{n}", "text/plain", rng.bytes(100))
    w.finish()
    return out.getvalue()


def test_the_file_is_the_stock_writers_byte_for_byte() -> None:
    for seed, chunk in ((1, 256 * 1024), (2, 4096), (3, 1)):
        fast, stock = _write(FastWriter, seed, chunk), _write(Writer, seed, chunk)
        assert fast == stock
        messages = list(make_reader(io.BytesIO(fast)).iter_messages())
        assert len(messages) == 3000


def test_the_lean_path_is_the_one_taken() -> None:
    """mcap's private state is where the writer expects it (else it falls back silently)."""
    w = FastWriter(io.BytesIO())
    assert w._fast and w._background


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
