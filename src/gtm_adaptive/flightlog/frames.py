"""The 3D frames of the flight log's transforms: the world and the aircraft, as 3D viewers
(Foxglove, ROS' REP 103) expect them.

- ``world``: a local-level frame at the flight's first step (its latitude, longitude and
  altitude), axes east, north, up (ENU), metres: east and north are the longitude and latitude
  differences along the WGS-84 ellipsoid's radii of curvature at that point, up the altitude
  above it. The aircraft starts at the origin; over a flight of some tens of kilometres this is
  the tangent plane to within the curvature of the earth (about 10 m at 12 km).
- ``aircraft``: body axes forward, left, up (FLU), at the centre of gravity: JSBSim's body axes
  (forward, right, down) turned half a turn about the forward axis.

JSBSim gives the attitude as Euler angles from north-east-down (NED) to the body (yaw psi,
pitch theta, roll phi). The same attitude from ENU to FLU is yaw pi/2 - psi, pitch -theta,
roll phi (the same z-y-x sequence), which :func:`attitude_quaternion` turns into a quaternion.

Both functions take a batch of rows at once, in a few numpy calls (the log's writer calls them
on every batch).
"""

from __future__ import annotations

import math

import numpy as np

WGS84_A_M = 6378137.0
"""WGS-84 semi-major axis, m."""
WGS84_F = 1.0 / 298.257223563
"""WGS-84 flattening."""
_E2 = WGS84_F * (2.0 - WGS84_F)
FT_M = 0.3048
"""Metres in a foot."""

def zyx_quaternion(yaw: np.ndarray, pitch: np.ndarray, roll: np.ndarray) -> np.ndarray:
    """The rotation of z-y-x Euler angles (radians) as quaternions, columns x, y, z, w."""
    return _quaternion(np.column_stack((roll, pitch, yaw)) * 0.5)


def _quaternion(half: np.ndarray) -> np.ndarray:
    """Quaternions (x, y, z, w) of half angles, columns roll, pitch, yaw (few numpy calls:
    the log's writer runs this on every batch)."""
    c, s = np.cos(half), np.sin(half)
    cr, cp, cy = c.T
    sr, sp, sy = s.T
    a, b, e, d = cr * cp, sr * sp, sr * cp, cr * sp
    q = np.empty((len(half), 4))
    x, y, z, w = q.T
    np.multiply(e, cy, out=x)
    x -= d * sy
    np.multiply(d, cy, out=y)
    y += e * sy
    np.multiply(a, sy, out=z)
    z -= b * cy
    np.multiply(a, cy, out=w)
    w += b * sy
    return q


_ATTITUDE_SCALE = np.array([0.5, -0.5, -0.5])
_ATTITUDE_SHIFT = np.array([0.0, 0.0, math.pi / 4])


def attitude_quaternion(euler: np.ndarray) -> np.ndarray:
    """The aircraft frame (FLU) in the world frame (ENU) from JSBSim's NED-to-body Euler
    angles, rows ``(phi, theta, psi)`` in radians, as quaternions ``(x, y, z, w)``."""
    return _quaternion(euler * _ATTITUDE_SCALE + _ATTITUDE_SHIFT)


def local_level(lat_rad: float, lon_rad: float, altitude_m: float) -> tuple[np.ndarray,
                                                                            np.ndarray]:
    """The origin and scales of the world frame at a point: :func:`world_position` of rows
    ``(longitude rad, latitude rad, altitude)`` is ``(row - origin) * scale``."""
    s = math.sin(lat_rad)
    w = 1.0 - _E2 * s * s
    n = WGS84_A_M / math.sqrt(w)  # prime vertical radius of curvature
    m = WGS84_A_M * (1.0 - _E2) / w ** 1.5  # meridian radius of curvature
    return (np.array([lon_rad, lat_rad, altitude_m]),
            np.array([(n + altitude_m) * math.cos(lat_rad), m + altitude_m, 1.0]))


def world_position(lon_lat_alt: np.ndarray, origin: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """East, north, up (m) of rows ``(longitude rad, latitude rad, altitude m)`` in the world
    frame of :func:`local_level`."""
    return (lon_lat_alt - origin) * scale
