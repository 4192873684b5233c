"""MAVLink 2 framing for one sender: a message packed with its sender's ids and sequence.

:func:`pack` packs a pymavlink message object. :func:`pack_fields` packs the same frame from
the message's field values alone, without building the object: the per-tick telemetry
(``ADSB_VEHICLE``, ``GLOBAL_POSITION_INT``, ``ATTITUDE``, ...) is packed tens of thousands
of times a run, and most of pymavlink's cost per message is the object, not the bytes.
Everything about the wire comes from pymavlink's own message class: its payload layout
(``unpacker``, fields in ``ordered_fieldnames`` order), id and CRC extra, and its checksum
(``x25crc``); the framing is pymavlink's ``MAVLink_message._pack`` for an unsigned MAVLink 2
frame (trailing zero bytes of the payload trimmed, at least one kept).
``tests/link/test_packing.py`` holds the two paths to the same bytes.
"""

import struct
from typing import Any

from pymavlink.dialects.v20 import common as mavlink

_HEADER = struct.Struct("<BBBBBBBHB")  # magic, length, incompat, compat, seq, sys, comp, id
_CRC = struct.Struct("<H")
_MAGIC_V2 = 253


def pack(mav: mavlink.MAVLink, msg: mavlink.MAVLink_message) -> bytes:
    """Pack a message with a sender's ids and sequence number, then advance the sequence."""
    data = bytes(msg.pack(mav))
    mav.seq = (mav.seq + 1) % 256
    return data


def pack_fields(mav: mavlink.MAVLink, cls: type[mavlink.MAVLink_message], **fields: Any) -> bytes:
    """The bytes of ``pack(mav, cls(**fields))``, then advance the sequence, without building
    the message.

    Parameters
    ----------
    mav : pymavlink MAVLink
        The sender: its system and component ids and sequence number.
    cls : type
        The pymavlink message class (``MAVLink_attitude_message``, ...).
    **fields
        Every field of the message by name, as its constructor takes them (a ``char[]``
        field as bytes).

    Raises
    ------
    KeyError
        A field is missing.
    struct.error
        A value does not fit its field (as pymavlink's own packing raises).
    """
    if mav.signing.sign_outgoing:  # signed frames: pymavlink's own path
        return pack(mav, cls(**fields))
    payload = cls.unpacker.pack(*[fields[name] for name in cls.ordered_fieldnames])
    n = len(payload.rstrip(b"\x00")) or 1
    msg_id = cls.id
    frame = bytearray(
        _HEADER.pack(
            _MAGIC_V2, n, 0, 0, mav.seq, mav.srcSystem, mav.srcComponent, msg_id & 0xFFFF,
            msg_id >> 16,
        )
    )  # fmt: skip
    frame += payload[:n]
    crc = mavlink.x25crc(frame[1:])
    crc.accumulate(bytes((cls.crc_extra,)))
    frame += _CRC.pack(crc.crc)
    mav.seq = (mav.seq + 1) % 256
    return bytes(frame)
