"""The protobuf wire format of the flight log's messages, built and read a whole batch at a time.

Every step message of the log is a flat protobuf message of doubles
(:class:`DoubleLayout`): field 1 is ``t_s``, fields 2, 3, ... the channel's fields in the order
of :mod:`gtm_adaptive.flightdata`, and every field is always written (proto3 leaves a zero
out; writing it is equally valid protobuf). Every message of a channel therefore has the same
bytes layout, so numpy writes a batch of them from the rows in one assignment per column group
and reads them back the same way: the doubles travel as their IEEE bits, so a value read back
is the computed one bit for bit, NaN included.

Why not a protobuf library: encoding through message objects costs a Python call per field and
message; built here the writer spends a few numpy calls on a whole batch (the writer
process's whole cost, some 20,600 instructions a step, is counted by ``tools/loopcost.py``). The rare messages (windows, events, the scene) use the
same few functions (:func:`key`, :func:`double`, :func:`string`, :func:`message`) message by
message. The tests decode everything with the ``protobuf`` library and Foxglove's own schemas.

:func:`file_descriptor_set` gives the schema of such a message as the ``FileDescriptorSet``
that MCAP's ``protobuf`` schema encoding asks for.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence

import numpy as np

VARINT, FIXED64, LEN = 0, 1, 2
"""Wire types."""

TIMESTAMP_VARINT_WIDTH = 5
"""Bytes of the timestamp varints of the messages written each step (the transform, the air's
arrows): any seconds and nanoseconds below 2**35 (the year 3058), each written in exactly five
bytes, so that every such message has the same layout. A varint longer than it needs is valid
protobuf (every byte but the last carries the continuation bit); the decoders of Foxglove,
Rerun and ``protobuf`` read it."""

_DOUBLE = struct.Struct("<d")


def varint(n: int) -> bytes:
    """The varint of a whole number ``0 <= n < 2**64``."""
    if not 0 <= n < 1 << 64:
        raise ValueError(f"varint {n} out of range")
    out = bytearray()
    while n > 0x7F:
        out.append(n & 0x7F | 0x80)
        n >>= 7
    out.append(n)
    return bytes(out)


def key(number: int, wire: int) -> bytes:
    """The key (tag) of field ``number`` with wire type ``wire``."""
    return varint(number << 3 | wire)


def double(number: int, value: float) -> bytes:
    return key(number, FIXED64) + _DOUBLE.pack(value)


def uint(number: int, value: int) -> bytes:
    return key(number, VARINT) + varint(value)


def string(number: int, text: str | bytes) -> bytes:
    data = text.encode() if isinstance(text, str) else text
    return key(number, LEN) + varint(len(data)) + data


def message(number: int, payload: bytes) -> bytes:
    return key(number, LEN) + varint(len(payload)) + payload


def varint_columns(values: np.ndarray, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Varints of whole numbers ``0 <= v < 2**(7 * width)`` in fixed slots of ``width`` bytes.

    Returns
    -------
    slots : ndarray of uint8, shape (n, width)
        Each varint at the start of its slot (the bytes after it are garbage).
    lengths : ndarray of int64, shape (n,)
        How many bytes of each slot are the varint.
    """
    v = np.asarray(values, dtype=np.uint64)
    shifts = np.arange(0, 7 * width, 7, dtype=np.uint64)
    slots = ((v[:, None] >> shifts) & np.uint64(0x7F)).astype(np.uint8)
    lengths = 1 + (v[:, None] >= (np.uint64(1) << shifts[1:])).sum(axis=1)
    slots[np.arange(width) < (lengths[:, None] - 1)] |= 0x80
    return slots, lengths


class DoubleLayout:
    """The fixed bytes layout of a flat protobuf message of doubles, fields numbered from 1.

    Parameters
    ----------
    names : sequence of str
        The fields, numbered 1, 2, ... in this order.

    Attributes
    ----------
    dtype : numpy.dtype
        One message: per field its key and its value (``<f8``), in two groups of subarrays,
        fields 1-15 (one-byte keys, ``"a"``) and 16 on (two-byte keys, ``"b"``).
    size : int
        Bytes of one message.
    """

    def __init__(self, names: Sequence[str]) -> None:
        self.names = tuple(names)
        n = len(self.names)
        if n == 0 or n > 2047:
            raise ValueError(f"a layout of {n} fields; allowed: 1 to 2047")
        self.na = min(n, 15)
        self.nb = n - self.na
        groups = [("a", [("key", "u1"), ("v", "<f8")], (self.na,))]
        self.keys_a = np.array([(k << 3) | FIXED64 for k in range(1, self.na + 1)], np.uint8)
        if self.nb:
            groups.append(("b", [("key", "<u2"), ("v", "<f8")], (self.nb,)))
        # two-byte varint keys of fields 16..: low 7 bits with the continuation bit, then the rest
        tags = [(k << 3) | FIXED64 for k in range(16, n + 1)]
        self.keys_b = np.array([(t & 0x7F | 0x80) | (t >> 7) << 8 for t in tags], np.uint16)
        self.dtype = np.dtype(groups)
        self.size = self.dtype.itemsize

    def fill(self, out: np.ndarray, block: np.ndarray) -> None:
        """Write the messages of the rows of ``block`` (shape ``(m, n)``) into ``out``, an array
        (or a field of a structured array) of :attr:`dtype` and length ``m``."""
        out["a"]["key"] = self.keys_a
        out["a"]["v"] = block[:, : self.na]
        if self.nb:
            out["b"]["key"] = self.keys_b
            out["b"]["v"] = block[:, self.na:]

    def fill_rows(self, out: np.ndarray, t: np.ndarray, rows: np.ndarray) -> None:
        """As :meth:`fill`, field 1 from ``t`` (shape ``(m,)``) and the others from ``rows``
        (shape ``(m, n - 1)``), without joining them first."""
        a = out["a"]
        a["key"] = self.keys_a
        va = a["v"]
        va[:, 0] = t
        va[:, 1:] = rows[:, : self.na - 1]
        if self.nb:
            out["b"]["key"] = self.keys_b
            out["b"]["v"] = rows[:, self.na - 1:]

    def encode(self, block: np.ndarray) -> bytes:
        """The messages of the rows of ``block``, one after another."""
        out = np.empty(block.shape[0], dtype=self.dtype)
        self.fill(out, block)
        return out.tobytes()

    def decode(self, datas: Sequence[bytes]) -> np.ndarray:
        """The rows, shape ``(len(datas), n)``, of messages in this layout.

        Raises
        ------
        ValueError
            A message is not in this layout; the message names the first such message.
        """
        sizes = np.fromiter(map(len, datas), dtype=np.int64, count=len(datas))
        bad = np.flatnonzero(sizes != self.size)
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"message {i} has {sizes[i]} bytes; this layout has {self.size}")
        rec = np.frombuffer(b"".join(datas), dtype=self.dtype)
        ok = (rec["a"]["key"] == self.keys_a).all(axis=1)
        if self.nb:
            ok &= (rec["b"]["key"] == self.keys_b).all(axis=1)
        bad = np.flatnonzero(~ok)
        if bad.size:
            raise ValueError(f"message {int(bad[0])} does not hold this layout's fields")
        values = rec["a"]["v"]
        if self.nb:
            values = np.concatenate((values, rec["b"]["v"]), axis=1)
        return values.reshape(len(datas), len(self.names))


def file_descriptor_set(package: str, name: str, fields: Sequence[str],
                        file_name: str | None = None) -> bytes:
    """The ``FileDescriptorSet`` of one proto3 message ``package.name`` whose fields are the
    doubles ``fields``, numbered from 1 (the schema of a :class:`DoubleLayout`)."""
    type_double, label_optional = 1, 1
    descriptor = string(1, name) + b"".join(
        message(2, string(1, f) + uint(3, i) + uint(4, label_optional) + uint(5, type_double)
                + string(10, _json_name(f)))
        for i, f in enumerate(fields, start=1))
    file = (string(1, file_name or f"{package.replace('.', '/')}/{name}.proto")
            + string(2, package) + message(4, descriptor) + string(12, "proto3"))
    return message(1, file)


def _json_name(field: str) -> str:
    head, *rest = field.split("_")
    return head + "".join(p[:1].upper() + p[1:] for p in rest)
