"""Every complete message of an MCAP log, finished or not, and a finished copy of a damaged one.

A finished log is read through its index (``mcap.reader.make_reader``). A log whose writer
was killed (SIGKILL, power loss: only ``NAME.mcap.part`` is left) has no summary section and
may end inside a record; a log with a corrupted chunk fails to decompress. Both are read here
record by record from the start (``mcap.stream_reader.StreamReader``): a chunk that does not
decompress or fails its CRC is skipped, the first truncated or malformed record ends the
reading, and what was read is kept with a line saying what was lost. :func:`recover` writes the
salvaged records as a finished log (``harness recover``).
"""

import io
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, Message, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer

from harness.errors import LogError

try:  # zstandard is what mcap decompresses with; its error type names a bad chunk
    from zstandard import ZstdError
except ImportError:  # pragma: no cover - mcap depends on zstandard
    ZstdError = ValueError  # type: ignore[misc,assignment]

_READ_ERRORS = (
    McapError,
    ValueError,
    KeyError,
    EOFError,
    OSError,
    ZstdError,
    IndexError,
    OverflowError,  # a damaged length field
    MemoryError,
    struct.error,
)


@dataclass
class Salvage:
    """What could be read from a log.

    Attributes
    ----------
    schemas, channels : dict[int, Schema], dict[int, Channel]
        By id.
    messages : list[Message]
        Every complete message, in log-time order.
    metadata : list[Metadata]
        The metadata records (the scenario).
    finished : bool
        Whether the log was read whole through its index (nothing lost).
    lost : str
        What was skipped or cut off, empty when nothing was.
    """

    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    messages: list[Message] = field(default_factory=list)
    metadata: list[Metadata] = field(default_factory=list)
    finished: bool = True
    lost: str = ""

    def iter_messages(self) -> Iterator[tuple[Channel, Message]]:
        """Each message with its channel, in log-time order."""
        for message in self.messages:
            channel = self.channels.get(message.channel_id)
            if channel is not None:
                yield channel, message


def read_messages(path: Path) -> Salvage:
    """All messages of a log; a damaged or unfinished one is salvaged record by record.

    Raises
    ------
    LogError
        When the file is missing, unreadable, or not an MCAP file at all.
    """
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise LogError(f"{path}: no such log file") from None
    except OSError as exc:
        raise LogError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    try:
        return _indexed(data)
    except _READ_ERRORS:
        return _streamed(path, data)


def _indexed(data: bytes) -> Salvage:
    reader = make_reader(io.BytesIO(data), validate_crcs=True)
    out = Salvage(metadata=list(reader.iter_metadata()))
    for schema, channel, message in reader.iter_messages(log_time_order=True):
        if schema is not None:
            out.schemas[schema.id] = schema
        out.channels[channel.id] = channel
        out.messages.append(message)
    return out


def _streamed(path: Path, data: bytes) -> Salvage:
    out = Salvage(finished=False)
    bad_chunks = 0
    reader = StreamReader(io.BytesIO(data), emit_chunks=True, record_size_limit=len(data))
    records = reader.records
    try:
        for record in records:
            if isinstance(record, Chunk):
                try:
                    inner = breakup_chunk(record, validate_crc=True)
                except _READ_ERRORS:
                    bad_chunks += 1
                    continue
                for r in inner:
                    _keep(out, r)
            else:
                _keep(out, record)
        cut = ""
    except _READ_ERRORS as exc:
        if not out.channels and not out.metadata:
            raise LogError(
                f"{path}: not a readable MCAP log ({type(exc).__name__}: {exc}); "
                "expected a log written by 'harness run'"
            ) from None
        cut = f"it ends inside a record ({len(data)} bytes, {type(exc).__name__})"
    lost = [cut] if cut else []
    if bad_chunks:
        lost.append(f"{bad_chunks} damaged chunk{'s' if bad_chunks > 1 else ''} skipped")
    if not lost:
        lost.append("no summary section (the writer did not finish)")
    out.lost = "; ".join(lost)
    out.messages.sort(key=lambda m: m.log_time)  # stable: write order within a time
    return out


def _keep(out: Salvage, record: object) -> None:
    if isinstance(record, Schema):
        out.schemas[record.id] = record
    elif isinstance(record, Channel):
        out.channels[record.id] = record
    elif isinstance(record, Message):
        out.messages.append(record)
    elif isinstance(record, Metadata):
        out.metadata.append(record)


def recover(path: Path, out_path: Path) -> Salvage:
    """Write the salvaged records of ``path`` as a finished log at ``out_path``.

    The copy is written as ``out_path.part`` and renamed when complete; the metadata gain a
    ``recovered`` record saying from what and what was lost.

    Raises
    ------
    LogError
        When nothing can be read from ``path`` or ``out_path`` cannot be written.
    """
    salvage = read_messages(path)
    part = out_path.with_name(out_path.name + ".part")
    try:
        with open(part, "wb") as f:
            writer = Writer(f, compression=CompressionType.ZSTD)
            writer.start(profile="", library="harness recover")
            schema_ids = {
                s.id: writer.register_schema(s.name, s.encoding, s.data)
                for s in salvage.schemas.values()
            }
            ids: dict[int, int] = {}
            for channel in salvage.channels.values():
                ids[channel.id] = writer.register_channel(
                    channel.topic,
                    channel.message_encoding,
                    schema_ids.get(channel.schema_id, 0),
                    dict(channel.metadata),
                )
            for meta in salvage.metadata:
                writer.add_metadata(meta.name, dict(meta.metadata))
            writer.add_metadata("recovered", {"from": str(path), "lost": salvage.lost or "nothing"})
            for m in salvage.messages:
                if m.channel_id in ids:
                    writer.add_message(
                        ids[m.channel_id], m.log_time, m.data, m.publish_time, m.sequence
                    )
            writer.finish()
        part.replace(out_path)
    except OSError as exc:
        part.unlink(missing_ok=True)
        raise LogError(f"{out_path}: cannot be written: {exc.strerror or exc}") from None
    return salvage
