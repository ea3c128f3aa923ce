"""The control surfaces of the aircraft's shape, deflected as the aircraft's actuators placed
them: a ``foxglove.SceneUpdate`` every :data:`EVERY` steps on
:data:`~gtm_adaptive.flightlog.format.SURFACES_TOPIC`.

One entity ``surfaces`` locked to the ``aircraft`` frame (forward, left, up) with a cube per
moving surface of :data:`MOVING`: the ailerons, the two elevator halves and the rudder, each
turned about its hinge line (the cube's forward edge) by the logged position of its surface
(``/aircraft``: ``aileron_left_rad``, ``aileron_right_rad``, ``elevator_rad``, ``rudder_rad``,
JSBSim's ``fcs/*-pos-rad``). The positions' signs are the aircraft's: ailerons and elevator
trailing edge down positive, the rudder positive trailing edge left (the sense of its
derivatives CY > 0, Cn < 0; :doc:`/reference/aircraft`). A surface the damage case takes away
turns transparent from the first row that shows the damage. The rest of the shape is the static
entity ``aircraft`` on :data:`~gtm_adaptive.flightlog.format.SCENE_TOPIC`, which leaves these
parts out.

The message has a fixed layout (every value always written, the timestamp's varints five bytes
each as in the transform), so each is one ``struct`` pack of its MCAP record, constant bytes and
values alternating (:class:`SurfaceCubes`): a few messages a batch, built in the log's writer
process from the rows it writes anyway, at no fixed cost per batch (no numpy call: at 10 Hz a
batch has five of them, and a numpy call costs about what one message does).
"""

from __future__ import annotations

import math
import struct
from collections.abc import Mapping, Sequence

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.flightlog.format import AIRCRAFT_FRAME
from gtm_adaptive.flightlog.wire import (
    FIXED64,
    TIMESTAMP_VARINT_WIDTH,
    VARINT,
    key,
    message,
    string,
    uint,
)

EVERY = 12
"""The surfaces are written at the steps whose index this divides: 10 Hz at the shipped
120 Hz; ``/aircraft`` keeps every step's positions."""
ENTITY = "surfaces"

#: The moving surfaces: part of the shape (:data:`gtm_adaptive.flightlog.encoding.PARTS`),
#: the ``/aircraft`` field of its position, and its hinge axis in the aircraft frame (``y``:
#: spanwise, ``z``: the rudder's, vertical).
MOVING = (
    ("aileron_left", "aileron_left_rad", "y"),
    ("aileron_right", "aileron_right_rad", "y"),
    ("elevator_left", "elevator_rad", "y"),
    ("elevator_right", "elevator_rad", "y"),
    ("rudder", "rudder_rad", "z"),
)
MOVING_PARTS = tuple(name for name, _, _ in MOVING)
_FIELDS = tuple(AIRCRAFT.index(f) for _, f, _ in MOVING)
_DAMAGE = AIRCRAFT.index("damage_norm")
_RECORD_HEAD = "<BQHIQQ"  # an MCAP message record's head: opcode, length, channel, sequence,
# log time, publish time
_OPCODE = 5
_AFTER_LENGTH = 2 + 4 + 8 + 8  # the head's bytes after its length field
_LIMIT = 4.0  # rad: a position beyond it (or NaN) is drawn neutral


def _placeholder(i: int) -> bytes:
    """Eight bytes found nowhere else in the template: a NaN with payload ``i``."""
    return struct.pack("<Q", 0x7FF8_0000_5EAF_0000 + i)


def _keyed(number: int, raw: bytes) -> bytes:
    return key(number, FIXED64) + raw


def _value(value: float) -> bytes:
    return struct.pack("<d", value)


class SurfaceCubes:
    """The ``foxglove.SceneUpdate`` of the deflected surfaces, one MCAP record at a time.

    Parameters
    ----------
    parts : mapping
        The shape's parts, name -> (centre, size, colour) in the aircraft frame (m), of which
        :data:`MOVING_PARTS` are taken.
    lost : sequence of str
        The parts the damage takes away (those of them that move turn transparent once the
        damage shows).

    Attributes
    ----------
    template : bytes
        One message, its values still placeholders (the constant bytes).
    size : int
        Its length in bytes.
    """

    def __init__(self, parts: Mapping[str, tuple], lost: Sequence[str] = ()) -> None:
        self.lost = tuple(name in lost for name in MOVING_PARTS)
        # per surface: its /aircraft column, the hinge (forward edge) coordinates along x and
        # along the axis the trailing edge moves in (z for a spanwise hinge, y for the
        # rudder's), half its chord and the sign of that move, whether it can be lost
        self._geometry = []
        for j, (name, _, axis) in enumerate(MOVING):
            centre, size, _ = parts[name]
            half = size[0] / 2.0
            other = centre[2] if axis == "y" else centre[1]
            self._geometry.append((_FIELDS[j], centre[0] + half, other, half,
                                   1.0 if axis == "y" else -1.0, self.lost[j]))
        self.template, chunks, formats = self._build(parts)
        self.size = len(self.template)
        self._struct = struct.Struct(_RECORD_HEAD + "".join(
            f"{len(c)}s{f}" for c, f in zip(chunks, formats)) + f"{len(chunks[-1])}s")
        self._chunks = chunks

    def _build(self, parts) -> tuple[bytes, list[bytes], list[str]]:
        """The template, its constant chunks and the formats of the values between them
        (the timestamp's two five-byte varints, then per surface x, the other coordinate, the
        quaternion's axis component and w, and the alpha of a surface that can be lost)."""
        holders: list[tuple[bytes, str]] = []

        def hold(fmt: str, width: int = 8) -> bytes:
            raw = _placeholder(len(holders))[:width] if width == 8 else \
                bytes([0xA0 + len(holders)] * (width - 1) + [0x01])
            holders.append((raw, fmt))
            return raw

        stamp = message(1, key(1, VARINT) + hold("5s", TIMESTAMP_VARINT_WIDTH)
                        + key(2, VARINT) + hold("5s", TIMESTAMP_VARINT_WIDTH))
        cubes = []
        for (name, _, axis), lost in zip(MOVING, self.lost):
            centre, size, rgb = parts[name]
            x, other, q, w = hold("d"), hold("d"), hold("d"), hold("d")
            if axis == "y":
                position = _keyed(1, x) + _keyed(2, _value(centre[1])) + _keyed(3, other)
                orientation = _keyed(2, q) + _keyed(4, w)
            else:
                position = _keyed(1, x) + _keyed(2, other) + _keyed(3, _value(centre[2]))
                orientation = _keyed(3, q) + _keyed(4, w)
            pose = message(1, position) + message(2, orientation)
            dims = b"".join(_keyed(i, _value(v)) for i, v in enumerate(size, 1))
            colour = b"".join(_keyed(i, _value(c)) for i, c in enumerate(rgb, 1))
            colour += _keyed(4, hold("d") if lost else _value(1.0))
            cubes.append(message(8, message(1, pose) + message(2, dims) + message(3, colour)))
        entity = (stamp + string(2, AIRCRAFT_FRAME) + string(3, ENTITY) + uint(5, 1)
                  + b"".join(cubes))
        data = message(2, entity)
        chunks, at = [], 0
        for raw, _ in holders:  # in the order they appear
            i = data.index(raw, at)
            chunks.append(data[at:i])
            at = i + len(raw)
        chunks.append(data[at:])
        return data, chunks, [f for _, f in holders]

    def records(self, channel: int, sequences, times, stamps, rows) -> bytes:
        """The MCAP message records of the messages at log times ``times`` (ns), with their
        ``sequences``, their timestamps' varints ``stamps`` (ten bytes each: seconds and
        nanoseconds, five bytes each) and the ``/aircraft`` rows ``rows`` (sequences)."""
        pack = self._struct.pack
        chunks = self._chunks
        length = _AFTER_LENGTH + self.size
        cos, sin = math.cos, math.sin
        geometry = self._geometry
        args = [None] * (2 * len(chunks) - 1)
        args[0::2] = chunks
        out = []
        for seq, t, stamp, row in zip(sequences, times, stamps, rows):
            alpha = 0.0 if row[_DAMAGE] > 0.0 else 1.0
            values = [stamp[:5], stamp[5:]]
            add = values.append
            for col, hinge_x, other, half, sign, lost in geometry:
                # trailing edge down (left) positive: a turn of theta = -delta about the axis;
                # its half angle's sine s and cosine c give sin(theta) = 2 s c and
                # cos(theta) = 1 - 2 s^2
                h = -0.5 * row[col]
                if not -_LIMIT < h < _LIMIT:  # NaN or beyond: neutral
                    h = 0.0
                s, c = sin(h), cos(h)
                add(hinge_x - half * (1.0 - 2.0 * s * s))
                add(other + sign * half * 2.0 * s * c)
                add(s)
                add(c)
                if lost:
                    add(alpha)
            args[1::2] = values
            out.append(pack(_OPCODE, length, channel, seq, t, t, *args))
        return b"".join(out)
