"""The control surfaces of the aircraft's shape, deflected as the aircraft's actuators placed
them: a ``foxglove.SceneUpdate`` on :data:`~gtm_adaptive.flightlog.format.SURFACES_TOPIC` at the
steps :data:`EVERY` divides, in the log only those whose drawing changed since the last message
(a viewer shows a topic's last message; the live server sends every one).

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

Each surface is drawn at its position rounded to :data:`RESOLUTION_RAD`, so that a message is
the join of a few byte strings: its MCAP record head, the timestamp (varints five bytes each,
as in the transform) and each surface's cube, taken from a cache by its rounded position
(:class:`SurfaceCubes`), built in the log's writer process from the rows it writes anyway. Most
messages of a flight find every cube in the cache; the first time a position is seen costs
the encoding of one cube.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Mapping, Sequence

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.flightlog.format import AIRCRAFT_FRAME
from gtm_adaptive.flightlog.wire import (
    FIXED64,
    LEN,
    TIMESTAMP_VARINT_WIDTH,
    VARINT,
    double,
    key,
    message,
    string,
    uint,
    varint,
)

EVERY = 60
"""The surfaces are written at the steps whose index this divides: 2 Hz at the shipped
120 Hz; ``/aircraft`` keeps every step's positions. The drawing costs the log's writer about
450 instructions a step per hertz, and some 800 whatever the rate
(``python tools/loopcost.py --marks --config loop --config log``: the log's total 23,175
without it, 24,789-25,125 at 2 Hz, 25,502 at 3 Hz, 27,931 at 10 Hz), against a log held to
25,000."""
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
RESOLUTION_RAD = math.radians(0.1)
"""A surface is drawn at its logged position rounded to this (0.1 deg): half of it at most
between the drawing and the log, and a cache of one cube per position seen."""
_RECORD_HEAD = struct.Struct("<BQHIQQ")  # an MCAP message record's head: opcode, length,
# channel, sequence, log time, publish time
_OPCODE = 5
_AFTER_LENGTH = 2 + 4 + 8 + 8  # the head's bytes after its length field
_LIMIT = 4.0  # rad: a position beyond it (or NaN) is drawn neutral


class SurfaceCubes:
    """The ``foxglove.SceneUpdate`` of the deflected surfaces, as MCAP message records.

    Parameters
    ----------
    parts : mapping
        The shape's parts, name -> (centre, size, colour) in the aircraft frame (m), of which
        :data:`MOVING_PARTS` are taken.
    lost : sequence of str
        The parts the damage takes away (those of them that move turn transparent once the
        damage shows).
    changes_only : bool
        Write a message only when a surface's drawing changed since the last one (the log: a
        viewer shows the last message of the topic); False writes every one (the live server,
        for a client that connects late).

    Attributes
    ----------
    size : int
        The length of a message in bytes (every message has the same layout).
    """

    def __init__(self, parts: Mapping[str, tuple], lost: Sequence[str] = (),
                 changes_only: bool = False) -> None:
        self._parts = parts
        self._packers: dict[int, tuple] = {}
        self.changes_only = changes_only
        self._last = None  # the rounded positions of the last message written
        self.lost = tuple(name in lost for name in MOVING_PARTS)
        # per surface: its /aircraft column, its index, whether it can be lost, its cubes by
        # rounded position (and transparency)
        self._surfaces = [(_FIELDS[j], j, self.lost[j], {}) for j in range(len(MOVING))]
        width = TIMESTAMP_VARINT_WIDTH
        cubes = b"".join(self._cube(j, 0.0, 1.0) for j in range(len(MOVING)))
        tail = string(2, AIRCRAFT_FRAME) + string(3, ENTITY) + uint(5, 1)
        stamp_len = 2 * (1 + width)
        entity_len = 1 + len(varint(stamp_len)) + stamp_len + len(tail) + len(cubes)
        # the bytes before the seconds' varint, between it and the nanoseconds', after those
        self._pre = (key(2, LEN) + varint(entity_len) + key(1, LEN) + varint(stamp_len)
                     + key(1, VARINT))
        self._mid = key(2, VARINT)
        self._post = tail
        self.size = len(self._pre) + width + len(self._mid) + width + len(tail) + len(cubes)

    def _cube(self, j: int, delta: float, alpha: float) -> bytes:
        """The cube of surface ``j`` at position ``delta`` (rad), turned about its hinge (its
        forward edge) by theta = -delta: trailing edge down (left, for the rudder) positive."""
        got = self._packers.get(j)
        if got is None:
            got = self._packers[j] = self._packer(j)
        pack, chunks, hinge_x, other, half, sign = got
        s, c = math.sin(-0.5 * delta), math.cos(-0.5 * delta)
        values = (hinge_x - half * (1.0 - 2.0 * s * s), other + sign * half * 2.0 * s * c, s, c,
                  alpha)
        args = [None] * (2 * len(values) + 1)
        args[0::2] = chunks
        args[1::2] = values
        return pack(*args)

    def _packer(self, j: int):
        """The ``struct`` packing of surface ``j``'s cube: its constant bytes and, between
        them, x, the coordinate the trailing edge moves along (z for a spanwise hinge, y for
        the rudder's vertical one), the quaternion's axis component and w (the other two zero,
        left out) and the colour's alpha."""
        name, _, axis = MOVING[j]
        centre, size, rgb = self._parts[name]
        marks = [struct.pack("<Q", 0x7FF8_0000_5EAF_0000 + i) for i in range(5)]

        def put(i: int, number: int) -> bytes:
            return key(number, FIXED64) + marks[i]

        if axis == "y":
            position = put(0, 1) + double(2, centre[1]) + put(1, 3)
            orientation = put(2, 2) + put(3, 4)
        else:
            position = put(0, 1) + put(1, 2) + double(3, centre[2])
            orientation = put(2, 3) + put(3, 4)
        pose = message(1, position) + message(2, orientation)
        dims = b"".join(double(i, v) for i, v in enumerate(size, 1))
        colour = b"".join(double(i, v) for i, v in enumerate(rgb, 1)) + put(4, 4)
        data = message(8, message(1, pose) + message(2, dims) + message(3, colour))
        chunks, at = [], 0
        for mark in marks:
            i = data.index(mark, at)
            chunks.append(data[at:i])
            at = i + 8
        chunks.append(data[at:])
        fmt = "<" + "".join(f"{len(c)}sd" for c in chunks[:-1]) + f"{len(chunks[-1])}s"
        half = size[0] / 2.0
        moving = centre[2] if axis == "y" else centre[1]
        return (struct.Struct(fmt).pack, chunks, centre[0] + half, moving, half,
                1.0 if axis == "y" else -1.0)

    def records(self, channel: int, sequences, times, stamps, rows) -> tuple[bytes, list]:
        """The MCAP message records of the messages at log times ``times`` (ns), with their
        ``sequences``, their timestamps' varints ``stamps`` (ten bytes each: seconds and
        nanoseconds, five bytes each) and the ``/aircraft`` rows ``rows`` (sequences); and
        the indexes of the messages written (all, unless :attr:`changes_only`)."""
        pack = _RECORD_HEAD.pack
        length = _AFTER_LENGTH + self.size
        surfaces = self._surfaces
        changes_only = self.changes_only
        out, written = [], []
        for i, row in enumerate(rows):
            damaged = row[_DAMAGE] > 0.0
            keys = []
            for col, _, lost, _ in surfaces:
                delta = row[col]
                if not -_LIMIT < delta < _LIMIT:  # NaN or beyond: neutral
                    delta = 0.0
                keys.append((round(delta / RESOLUTION_RAD), lost and damaged))
            if changes_only and keys == self._last:
                continue
            self._last = keys
            t, stamp = times[i], stamps[i]
            parts = [pack(_OPCODE, length, channel, sequences[i], t, t), self._pre, stamp[:5],
                     self._mid, stamp[5:], self._post]
            for (_, j, _, cache), k in zip(surfaces, keys):
                cube = cache.get(k)
                if cube is None:
                    cube = cache[k] = self._cube(j, k[0] * RESOLUTION_RAD,
                                                 0.0 if k[1] else 1.0)
                parts.append(cube)
            out.append(b"".join(parts))
            written.append(i)
        return b"".join(out), written
