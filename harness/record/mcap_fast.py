"""mcap's ``Writer`` with a leaner ``add_message`` and its chunks compressed off the loop: the
same bytes, a fraction of the cost.

A run logs tens of thousands of small messages; the stock ``add_message`` builds a
``Message`` record object and writes it field by field (seven ``struct.pack`` calls and
a seek back to patch the length). :class:`FastWriter` packs the record header in one call
straight into the open chunk and keeps the writer's statistics and message index exactly as
the stock method does; each chunk's message index is packed in one call too.

Each full chunk (256 kiB of a run's log) is compressed (zstd) and checksummed on a worker
thread while the loop fills the next one: both release the interpreter's lock, so on a
second core the compression costs the run nothing. The chunk's records are written when the
next chunk is full, or before anything else is written to the file (metadata, an
attachment, the summary at ``finish``), exactly as the stock writer writes them then, so
the file's bytes do not change; a write that fails (a full disk) raises from that later call.

Where it is built, the open chunk's message records accumulate in compiled code
(``harness/record/_mcap_chunk.c``): each message a record packed and its index entry kept
there, without the interpreter; what accumulated moves into mcap's chunk builder and
statistics (:meth:`FastWriter._sync`) before anything else reads or writes them — a channel or
schema registered, the chunk closed — as if each message had been added through the Python
path, which stays beside it (``HARNESS_PURE_PYTHON=1``, or a value the compiled code does not
take).

All of this relies on the writer's private state (mcap 1.x); when that is not there it uses
the stock methods unchanged. ``tests/record/test_mcap_fast.py`` checks that a file written
through it is byte-for-byte the stock writer's.
"""

import struct
import zlib
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Any

import zstandard
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import Chunk, ChunkIndex, MessageIndex
from mcap.writer import CompressionType, IndexType, Writer

from harness.compiled import extension

MCAP_CHUNK = "harness.record._mcap_chunk"

# Opcode, record length, then the MESSAGE fields: channel id, sequence, log and publish time.
_MESSAGE_HEADER = struct.Struct("<BQHIQQ")
_MESSAGE_FIXED_BYTES = 2 + 4 + 8 + 8  # [B] the record's fields before the data


class _MessageIndex(MessageIndex):
    """``MessageIndex`` whose record is packed in one call (the stock one packs each of its
    two numbers per message separately when a chunk closes)."""

    def write(self, stream: RecordBuilder) -> None:
        n = len(self.records)
        stream.write(
            struct.pack(
                f"<BQHI{2 * n}Q",
                Opcode.MESSAGE_INDEX,
                2 + 4 + 16 * n,
                self.channel_id,
                16 * n,
                *(v for record in self.records for v in record),
            )
        )


def _compressed(compression: CompressionType, data: bytes, crc: bool) -> tuple[str, bytes, int]:
    """A chunk's compression name, compressed bytes and uncompressed CRC-32 (0 without
    CRCs), as ``Writer.__finalize_chunk`` makes them (zstd or none: the harness writes no
    LZ4)."""
    if compression == CompressionType.ZSTD:
        name, out = "zstd", zstandard.compress(data)
    else:
        name, out = "", data
    return name, out, zlib.crc32(data) if crc else 0


class FastWriter(Writer):
    """``mcap.writer.Writer`` whose :meth:`add_message` writes the identical record faster,
    and whose chunks are compressed on a worker thread (same constructor arguments;
    chunked files only, which is the default)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        state = self.__dict__
        self._stats = state.get("_Writer__statistics")
        self._chunk = state.get("_Writer__chunk_builder")
        self._chunk_size = state.get("_Writer__chunk_size")
        self._finalize = getattr(self, "_Writer__finalize_chunk", None)
        self._fast = (
            self._stats is not None
            and self._chunk is not None
            and isinstance(self._chunk_size, int)
            and self._finalize is not None
            and hasattr(self._chunk, "record_writer")
            and hasattr(self._chunk.record_writer, "_buffer")
        )
        # What the stock __finalize_chunk writes with (its private state).
        self._compression = state.get("_Writer__compression")
        self._crcs = state.get("_Writer__enable_crcs")
        self._stream = state.get("_Writer__stream")
        self._records = state.get("_Writer__record_builder")
        self._index_types = state.get("_Writer__index_types")
        self._chunk_indices = state.get("_Writer__chunk_indices")
        self._flush = getattr(self, "_Writer__flush", None)
        self._background = (
            self._fast
            and self._compression in (CompressionType.ZSTD, CompressionType.NONE)
            and isinstance(self._crcs, bool)
            and self._stream is not None
            and isinstance(self._records, RecordBuilder)
            and self._index_types is not None
            and isinstance(self._chunk_indices, list)
            and callable(self._flush)
        )
        self._pool: ThreadPoolExecutor | None = None
        # The chunk being compressed: its future, uncompressed size, times and indexes.
        self._pending: tuple[Future[tuple[str, bytes, int]], int, int, int, dict[int, Any]] | None
        self._pending = None
        self._in_order = False  # finish(): the last chunk is written at once
        # The open chunk's messages in compiled code, when it is built and this writer
        # closes its chunks itself (only then does every path out of the chunk sync first).
        compiled = extension(MCAP_CHUNK) if self._background else None
        self._acc: Any = compiled.Accumulator() if compiled is not None else None
        self._rebase()

    def add_message(
        self,
        channel_id: int,
        log_time: int,
        data: bytes,
        publish_time: int,
        sequence: int = 0,
    ) -> None:
        """Add a message to the open chunk; see ``mcap.writer.Writer.add_message``."""
        acc = self._acc
        if acc is not None:
            full = acc.add(channel_id, log_time, data, publish_time, sequence)
            if full is not None:
                if full:
                    self._Writer__finalize_chunk()
                return
            # One it does not take (a field out of range, data not bytes): the Python path,
            # after the messages before it; the accumulator then starts past its record.
            self._sync()
            try:
                self._add(channel_id, log_time, data, publish_time, sequence)
            finally:
                self._rebase()
            return
        self._add(channel_id, log_time, data, publish_time, sequence)

    def _add(
        self, channel_id: int, log_time: int, data: bytes, publish_time: int, sequence: int
    ) -> None:
        """:meth:`add_message` in Python: the record packed into the open chunk."""
        if not self._fast:
            super().add_message(channel_id, log_time, data, publish_time, sequence)
            return
        stats, chunk = self._stats, self._chunk
        assert stats is not None and chunk is not None and self._finalize is not None
        if stats.message_count == 0 or log_time < stats.message_start_time:
            stats.message_start_time = log_time
        if log_time > stats.message_end_time:
            stats.message_end_time = log_time
        stats.channel_message_counts[channel_id] += 1
        stats.message_count += 1
        if chunk.num_messages == 0 or log_time < chunk.message_start_time:
            chunk.message_start_time = log_time
        if log_time > chunk.message_end_time:
            chunk.message_end_time = log_time
        index = chunk.message_indices.get(channel_id)
        if index is None:
            index = chunk.message_indices[channel_id] = _MessageIndex(
                channel_id=channel_id, records=[]
            )
        buffer = chunk.record_writer._buffer
        index.records.append((log_time, buffer.tell()))
        chunk.num_messages += 1
        buffer.write(
            _MESSAGE_HEADER.pack(
                Opcode.MESSAGE,
                _MESSAGE_FIXED_BYTES + len(data),
                channel_id,
                sequence,
                log_time,
                publish_time,
            )
        )
        buffer.write(data)
        if buffer.tell() > self._chunk_size:
            self._finalize()

    def _Writer__finalize_chunk(self) -> None:  # noqa: N802  (replaces the stock, name-mangled method)
        """Close the open chunk: compress it on the worker thread and write it later
        (:meth:`_write_pending`); the previous chunk's records are written first."""
        if not self._background:
            Writer._Writer__finalize_chunk(self)  # type: ignore[attr-defined]
            return
        self._sync()
        self._write_pending()
        chunk, stats = self._chunk, self._stats
        assert chunk is not None and stats is not None
        if chunk.num_messages == 0:
            return
        stats.chunk_count += 1
        data = chunk.end()
        # reset() empties the dict of indexes; the indexes themselves stay as they are.
        indices = dict(chunk.message_indices)
        start, end = chunk.message_start_time, chunk.message_end_time
        chunk.reset()
        self._rebase()
        if self._pool is None:
            self._pool = ThreadPoolExecutor(1, thread_name_prefix="mcap-chunk")
        compression, crcs = self._compression, self._crcs
        assert isinstance(compression, CompressionType) and isinstance(crcs, bool)
        future = self._pool.submit(_compressed, compression, data, crcs)
        self._pending = (future, len(data), start, end, indices)
        if self._in_order:
            self._write_pending()

    def _rebase(self) -> None:
        """Tell the accumulator where the open chunk stands (its bytes so far)."""
        if self._acc is not None:
            assert self._chunk is not None and isinstance(self._chunk_size, int)
            self._acc.rebase(self._chunk.record_writer.count, self._chunk_size)

    def _sync(self) -> None:
        """Move the accumulated messages into mcap's chunk builder and statistics, as
        :meth:`add_message`'s Python path would have put them there one by one."""
        acc = self._acc
        if acc is None or acc.count == 0:
            return
        chunk, stats = self._chunk, self._stats
        assert chunk is not None and stats is not None
        records, n, start, end, indexes, counts = acc.take()
        chunk.record_writer._buffer.write(records)
        if chunk.num_messages == 0 or start < chunk.message_start_time:
            chunk.message_start_time = start
        if end > chunk.message_end_time:
            chunk.message_end_time = end
        chunk.num_messages += n
        for cid, entries in indexes:
            index = chunk.message_indices.get(cid)
            if index is None:
                index = chunk.message_indices[cid] = _MessageIndex(channel_id=cid, records=[])
            index.records.extend(entries)
        if stats.message_count == 0 or start < stats.message_start_time:
            stats.message_start_time = start
        if end > stats.message_end_time:
            stats.message_end_time = end
        per_channel = stats.channel_message_counts
        for cid, c in counts:
            per_channel[cid] += c
        stats.message_count += n
        self._rebase()

    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        """``Writer.register_schema``, after the accumulated messages (its record goes into
        the open chunk after them)."""
        self._sync()
        sid: int = super().register_schema(name, encoding, data)
        self._rebase()
        return sid

    def register_channel(
        self,
        topic: str,
        message_encoding: str,
        schema_id: int,
        metadata: dict[str, str] | None = None,
    ) -> int:
        """``Writer.register_channel``, after the accumulated messages."""
        self._sync()
        cid: int = super().register_channel(
            topic, message_encoding, schema_id, {} if metadata is None else metadata
        )
        self._rebase()
        return cid

    def _write_pending(self) -> None:
        """Write the compressed chunk's records, as the stock ``__finalize_chunk`` writes
        them: the chunk, then its message indexes, and its entry for the summary."""
        if self._pending is None:
            return
        future, size, start, end, indices = self._pending
        self._pending = None
        compression, compressed, crc = future.result()
        chunk = Chunk(
            compression=compression,
            data=compressed,
            message_start_time=start,
            message_end_time=end,
            uncompressed_crc=crc,
            uncompressed_size=size,
        )
        flush, stream, records = self._flush, self._stream, self._records
        assert flush is not None and stream is not None and records is not None
        assert self._chunk_indices is not None and self._index_types is not None
        flush()
        chunk_start_offset = stream.tell()
        chunk.write(records)
        chunk_index = ChunkIndex(
            message_start_time=start,
            message_end_time=end,
            chunk_start_offset=chunk_start_offset,
            chunk_length=records.count,
            message_index_offsets={},
            message_index_length=0,
            compression=compression,
            compressed_size=len(compressed),
            uncompressed_size=size,
        )
        flush()
        message_index_start_offset = stream.tell()
        if self._index_types & IndexType.MESSAGE:
            for cid, index in indices.items():
                chunk_index.message_index_offsets[cid] = message_index_start_offset + records.count
                index.write(records)
        chunk_index.message_index_length = records.count
        flush()
        self._chunk_indices.append(chunk_index)

    def add_metadata(self, name: str, data: dict[str, str]) -> None:
        """``Writer.add_metadata``, after the chunk being compressed is written."""
        self._write_pending()
        super().add_metadata(name, data)

    def add_attachment(
        self, create_time: int, log_time: int, name: str, media_type: str, data: bytes
    ) -> None:
        """``Writer.add_attachment``, after the chunk being compressed is written."""
        self._write_pending()
        super().add_attachment(create_time, log_time, name, media_type, data)

    def finish(self) -> None:
        """``Writer.finish``: the chunks written in order, then the summary; the worker
        thread ends."""
        self._in_order = True
        try:
            self._write_pending()
            super().finish()
        finally:
            if self._pool is not None:
                self._pool.shutdown(wait=True)
                self._pool = None
