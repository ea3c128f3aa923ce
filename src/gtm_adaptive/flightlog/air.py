"""The air the aircraft flies in, as arrows Foxglove's 3D panel draws: a ``foxglove.SceneUpdate``
every :data:`EVERY` steps on :data:`~gtm_adaptive.flightlog.format.AIR_TOPIC`, for flights that
log :data:`~gtm_adaptive.flightdata.ATMOSPHERE`.

One entity ``air`` in the ``world`` frame with three arrows from a point :data:`ABOVE_M` above
the aircraft: the steady wind, the 1 - cos gust and the turbulence velocity, each
:data:`M_PER_FPS` metres long per ft/s of air speed and pointing the way the air moves (east,
north, up: the ``world`` frame's axes; the local north-east-down axes at the aircraft are those
of the ``world`` frame's origin to within the angle the flight covers over the Earth, 0.1 deg
for a 10 km flight). An arrow whose velocity is zero is transparent.

The message has a fixed layout (every field always written, the timestamp's varints five bytes
each as in the transform), so a batch of them is a few numpy column assignments into one
structured record per step (:class:`AirArrows`), as the other step messages are.
"""

from __future__ import annotations

import struct

import numpy as np

from gtm_adaptive.flightdata import ATMOSPHERE
from gtm_adaptive.flightlog.format import WORLD_FRAME
from gtm_adaptive.flightlog.wire import (
    FIXED64,
    TIMESTAMP_VARINT_WIDTH,
    VARINT,
    key,
    message,
    string,
)

EVERY = 4
"""The arrows are written at the steps whose index this divides: 30 Hz at the shipped 120 Hz,
smooth to the eye. Every step, the arrows would be the largest message of a step, costing a
disturbed flight's log 9,400 instructions a step where one in four costs 5,400
(``tools/loopcost.py --scenario turbulence_moderate.toml``); ``/atmosphere`` keeps every
step."""
M_PER_FPS = 1.0
"""Length of an arrow, metres per ft/s (the aircraft is 40 m long: 8 ft/s of moderate
turbulence is a fifth of it)."""
ABOVE_M = 15.0
"""The arrows start this far above the aircraft's centre of gravity (clear of the fin)."""
HEAD_M = 2.5
"""Length of an arrow's head; shorter arrows are 40 % head."""
SHAFT_DIAMETER_M = 0.6
HEAD_DIAMETER_M = 1.6
ENTITY = "air"

#: The arrows: name, the :data:`~gtm_adaptive.flightdata.ATMOSPHERE` fields of the velocity
#: (north, east, down, ft/s) and colour (r, g, b).
ARROWS = (
    ("wind", ("wind_north_fps", "wind_east_fps", "wind_down_fps"), (0.35, 0.55, 0.86)),
    ("gust", ("gust_north_fps", "gust_east_fps", "gust_down_fps"), (0.95, 0.60, 0.20)),
    ("turbulence", ("turb_north_fps", "turb_east_fps", "turb_down_fps"), (0.80, 0.30, 0.80)),
)
_VELOCITY = np.array([[ATMOSPHERE.index(f) for f in fields] for _, fields, _ in ARROWS])

_DOUBLES = ("px", "py", "pz", "qx", "qy", "qz", "qw", "shaft", "head", "alpha")


def _placeholder(i: int) -> bytes:
    """Eight bytes found nowhere else in the template: a NaN with payload ``i``."""
    return struct.pack("<Q", 0x7FF8_0000_DEAD_0000 + i)


def _keyed(number: int, raw: bytes) -> bytes:
    return key(number, FIXED64) + raw


def _arrow(rgb: tuple[float, float, float]) -> bytes:
    """One ``ArrowPrimitive`` (field 7 of a ``SceneEntity``) with placeholders for the
    doubles of :data:`_DOUBLES`."""
    ph = {name: _placeholder(i) for i, name in enumerate(_DOUBLES)}
    position = b"".join(_keyed(i, ph[n]) for i, n in enumerate(("px", "py", "pz"), 1))
    orientation = b"".join(_keyed(i, ph[n]) for i, n in enumerate(("qx", "qy", "qz", "qw"), 1))
    pose = message(1, position) + message(2, orientation)
    colour = b"".join(_keyed(i, struct.pack("<d", c)) for i, c in enumerate(rgb, 1))
    colour += _keyed(4, ph["alpha"])
    return message(7, message(1, pose) + _keyed(2, ph["shaft"])
                   + _keyed(3, struct.pack("<d", SHAFT_DIAMETER_M)) + _keyed(4, ph["head"])
                   + _keyed(5, struct.pack("<d", HEAD_DIAMETER_M)) + message(6, colour))


def _template() -> tuple[bytes, np.dtype]:
    """The message's bytes (placeholders where the values go) and the dtype of its values."""
    sec = b"\xf1" * (TIMESTAMP_VARINT_WIDTH - 1) + b"\x01"
    nsec = b"\xf2" * (TIMESTAMP_VARINT_WIDTH - 1) + b"\x02"
    stamp = message(1, key(1, VARINT) + sec + key(2, VARINT) + nsec)
    arrows = [_arrow(rgb) for _, _, rgb in ARROWS]
    head = stamp + string(2, WORLD_FRAME) + string(3, ENTITY)
    data = message(2, head + b"".join(arrows))
    size = len(arrows[0])
    assert all(len(a) == size for a in arrows)
    first = data.index(arrows[0])
    offsets = [arrows[0].index(_placeholder(i)) for i in range(len(_DOUBLES))]
    arrow = np.dtype({"names": list(_DOUBLES), "formats": ["<f8"] * len(_DOUBLES),
                      "offsets": offsets, "itemsize": size})
    dtype = np.dtype({"names": ["sec", "nsec", "arrows"],
                      "formats": [("u1", (TIMESTAMP_VARINT_WIDTH,)),
                                  ("u1", (TIMESTAMP_VARINT_WIDTH,)), (arrow, (len(ARROWS),))],
                      "offsets": [data.index(sec), data.index(nsec), first],
                      "itemsize": len(data)})
    return data, dtype


class AirArrows:
    """The ``foxglove.SceneUpdate`` of the air's arrows, a batch of steps at a time.

    Attributes
    ----------
    template : bytes
        One message, its values still placeholders (the constant bytes).
    dtype : numpy.dtype
        One message's values at their places: ``sec`` and ``nsec`` (the timestamp's varints)
        and ``arrows`` (per arrow the position, orientation, shaft and head lengths and the
        alpha of the colour).
    """

    def __init__(self) -> None:
        self.template, self.dtype = _template()
        self.size = len(self.template)

    def fill(self, out: np.ndarray, sec: np.ndarray, nsec: np.ndarray, enu: np.ndarray,
             air: np.ndarray) -> None:
        """Write the values of ``m`` steps into ``out`` (a field of :attr:`dtype`, its constant
        bytes already :attr:`template`): the timestamp varints ``sec`` and ``nsec`` (shape
        ``(m, 5)``), the aircraft's position ``enu`` (m, shape ``(m, 3)``) and the
        :data:`~gtm_adaptive.flightdata.ATMOSPHERE` rows ``air``."""
        out["sec"] = sec
        out["nsec"] = nsec
        ned = air[:, _VELOCITY]  # (m, arrows, north-east-down)
        v = np.empty_like(ned)
        v[..., 0] = ned[..., 1]  # east
        v[..., 1] = ned[..., 0]  # north
        np.negative(ned[..., 2], out=v[..., 2])  # up
        speed = np.sqrt((v * v).sum(axis=-1))
        ok = np.isfinite(speed) & (speed > 0.0)
        u = np.divide(v, speed[..., None], out=np.zeros_like(v), where=ok[..., None])
        # the rotation taking +x to u: axis x cross u, w = 1 + x . u (half-angle form)
        q = np.empty(v.shape[:-1] + (4,))
        q[..., 0] = 0.0
        q[..., 1] = -u[..., 2]
        q[..., 2] = u[..., 1]
        q[..., 3] = 1.0 + u[..., 0]
        norm = np.sqrt((q * q).sum(axis=-1))
        back = norm < 1e-9  # straight back along -x: half a turn about z
        q[back] = (0.0, 0.0, 1.0, 0.0)
        norm[back] = 1.0
        q /= norm[..., None]
        length = np.where(ok, speed * M_PER_FPS, 0.0)
        head = np.minimum(HEAD_M, 0.4 * length)
        a = out["arrows"]
        position = np.where(np.isfinite(enu), enu, 0.0)
        a["px"] = position[:, 0, None]
        a["py"] = position[:, 1, None]
        a["pz"] = position[:, 2, None] + ABOVE_M
        a["qx"] = q[..., 0]
        a["qy"] = q[..., 1]
        a["qz"] = q[..., 2]
        a["qw"] = q[..., 3]
        a["shaft"] = length - head
        a["head"] = head
        a["alpha"] = ok
