"""mcap's ``Writer`` with a leaner ``add_message``: the same bytes, a third of the cost.

A run logs tens of thousands of small messages; the stock ``add_message`` builds a
``Message`` record object and writes it field by field (seven ``struct.pack`` calls and
a seek back to patch the length). :class:`FastWriter` packs the record header in one call
straight into the open chunk and keeps the writer's statistics and message index exactly as
the stock method does; each chunk's message index is packed in one call too. It relies on
the writer's private state (mcap 1.x); when that is not there it uses the stock method
unchanged. ``tests/record/test_mcap_fast.py`` checks that a file written through it is
byte-for-byte the stock writer's.
"""

import struct
from typing import Any

from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import MessageIndex
from mcap.writer import Writer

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


class FastWriter(Writer):
    """``mcap.writer.Writer`` whose :meth:`add_message` writes the identical record faster
    (same constructor arguments; chunked files only, which is the default)."""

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

    def add_message(
        self,
        channel_id: int,
        log_time: int,
        data: bytes,
        publish_time: int,
        sequence: int = 0,
    ) -> None:
        """Add a message to the open chunk; see ``mcap.writer.Writer.add_message``."""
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
