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
    assert w._fast
