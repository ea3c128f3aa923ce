"""The signals of a flight, by channel, in preallocated arrays.

A flight writes one row per step into each per-step channel (:class:`FlightData`); sinks (the
MCAP logger, the Rerun viewer) are handed ranges of finished rows in batches, and replay fills the
same structure from a recording. Field names carry their units: ``_rad``, ``_rad_s``, ``_norm``,
``_ft``, ``_fps``; the FCC works in radians and rad/s throughout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

AXES = ("p", "q", "r")


@dataclass(frozen=True)
class ChannelSpec:
    """One logged channel: a topic and its float fields, one message per step (or per window)."""

    topic: str
    fields: tuple[str, ...]
    description: str

    def index(self, name: str) -> int:
        return self.fields.index(name)


def _axes(prefix: str, suffix: str) -> tuple[str, ...]:
    return tuple(f"{prefix}_{a}_{suffix}" for a in AXES)


AIRCRAFT = ChannelSpec(
    "/aircraft",
    (
        "p_rad_s", "q_rad_s", "r_rad_s",
        "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad",
        "vt_fps", "altitude_ft", "mach",
        "aileron_left_rad", "aileron_right_rad", "spoiler_left_rad", "spoiler_right_rad",
        "elevator_rad", "stabilizer_rad", "rudder_rad", "throttle_norm",
        "damage_norm",
        "latitude_rad", "longitude_rad",
    ),
    "Aircraft state from JSBSim: body rates, aerodynamic angles, attitude, airspeed, altitude, "
    "surface positions, throttle, damage state, geodetic latitude and longitude",
)

FCC = ChannelSpec(
    "/fcc",
    _axes("cmd", "rad_s") + _axes("ref", "rad_s") + _axes("err", "rad_s")
    + _axes("ue", "rad_s2") + _axes("uad", "rad_s2")
    + ("delta_a_cmd_rad", "delta_e_cmd_rad", "delta_r_cmd_rad")
    + ("delta_a_rad", "delta_e_rad", "delta_r_rad"),
    "Flight-control computer: rate command (omega_c), reference (omega_m), tracking error "
    "(omega_e = omega_m - omega), PI output u_e, adaptive signal u_ad, surface commands as computed "
    "and as they reach the aircraft after the transport delay",
)

ADAPTIVE = ChannelSpec(
    "/adaptive",
    tuple(f"gamma_{a}" for a in AXES)
    + tuple(f"wnorm_{a}" for a in AXES) + ("beta_sq",),
    "Adaptive law state: adaptive gain Gamma per axis, Frobenius norm of each axis' weights, "
    "and beta'beta of the basis",
)

TUNER_FIELDS = ("alpha0", "gamma", "gamma_alpha0", "pm_est_deg", "tdm_est_s", "wg_rad_s")


def tuner_spec(axis: str) -> ChannelSpec:
    """Channel of one tuned axis: one message per BLSA time window."""
    return ChannelSpec(
        f"/tuner/{axis}",
        TUNER_FIELDS,
        f"BLSA metrics tuner, {axis} axis, one message per window: window mean alpha0 of "
        "beta'beta, the adaptive gain in effect in the window, their product, the ideal open "
        "loop's phase margin, time-delay margin and gain-crossover frequency",
    )


MEASURED = ChannelSpec(
    "/measured",
    ("p_rad_s", "q_rad_s", "r_rad_s", "alpha_rad", "beta_rad", "phi_rad", "throttle_norm"),
    "What the flight-control computer read: omega and sigma as its instruments (and any added "
    "noise) gave them; /aircraft holds the truth. Logged when they differ from the truth",
)

ATMOSPHERE = ChannelSpec(
    "/atmosphere",
    ("wind_north_fps", "wind_east_fps", "wind_down_fps",
     "gust_north_fps", "gust_east_fps", "gust_down_fps",
     "turb_north_fps", "turb_east_fps", "turb_down_fps",
     "p_turb_rad_s", "q_turb_rad_s", "r_turb_rad_s"),
    "The air the aircraft flew in (JSBSim's FGWinds): steady wind and its ramp, the 1 - cos "
    "gust and the turbulence velocities (local north-east-down axes, ft/s), and the turbulence "
    "rates (body axes). Logged when the air is not still",
)

STEP_CHANNELS = (AIRCRAFT, FCC, ADAPTIVE)
"""The channels every flight logs."""

OPTIONAL_CHANNELS = (MEASURED, ATMOSPHERE)
"""Step channels a flight logs when it has them (:attr:`FlightData.channels`)."""

CHANNELS = STEP_CHANNELS + OPTIONAL_CHANNELS
"""Every step channel a log can hold, in the order a flight's channels take."""


@dataclass
class FlightData:
    """Per-step signals of one flight: ``t`` (s) and one 2-D array per step channel.

    Parameters
    ----------
    capacity : int
        Number of steps the arrays can hold (a flight's ``duration_s * rate_hz`` plus one).
    channels : tuple of ChannelSpec
        The flight's step channels: :data:`STEP_CHANNELS` and any of :data:`OPTIONAL_CHANNELS`
        (put in the order of :data:`CHANNELS`). Sinks log exactly these.
    """

    capacity: int
    channels: tuple[ChannelSpec, ...] = STEP_CHANNELS
    t: np.ndarray = field(init=False)
    arrays: dict[str, np.ndarray] = field(init=False)
    windows: dict[str, list[tuple[float, dict]]] = field(init=False)  # axis -> [(t_end, record)]
    events: list[tuple[float, str, dict]] = field(init=False)
    n: int = field(init=False, default=0)  # number of complete rows

    def __post_init__(self) -> None:
        wanted = set(self.channels) | set(STEP_CHANNELS)
        unknown = wanted - set(CHANNELS)
        if unknown:
            raise ValueError(f"unknown step channels: {', '.join(c.topic for c in unknown)}")
        self.channels = tuple(c for c in CHANNELS if c in wanted)
        self.t = np.full(self.capacity, np.nan)
        self.arrays = {c.topic: np.full((self.capacity, len(c.fields)), np.nan)
                       for c in self.channels}
        self.windows = {}
        self.events = []

    def has(self, spec: ChannelSpec) -> bool:
        """Whether the flight logs channel ``spec``."""
        return spec.topic in self.arrays

    def column(self, spec: ChannelSpec, name: str) -> np.ndarray:
        """One field of a step channel over the complete rows (a view)."""
        return self.arrays[spec.topic][: self.n, spec.index(name)]

    def times(self) -> np.ndarray:
        return self.t[: self.n]

    def to_arrow(self, topic: str):
        """One channel as a ``pyarrow.Table`` (:func:`to_arrow`)."""
        return to_arrow(self, topic)

    def to_pandas(self, topic: str):
        """One channel as a ``pandas.DataFrame`` indexed by simulation time (:func:`to_pandas`)."""
        return to_pandas(self, topic)

    def to_polars(self, topic: str):
        """One channel as a ``polars.DataFrame`` (:func:`to_polars`)."""
        return to_polars(self, topic)


# -- the channels as tables (Arrow, pandas, polars) ----------------------------------------------

#: Unit of a field, from the suffix its name carries (the first that matches).
_UNITS = (("_rad_s2", "rad/s^2"), ("_rad_s", "rad/s"), ("_rad", "rad"), ("_deg_s", "deg/s"),
          ("_deg", "deg"), ("_fps", "ft/s"), ("_ft", "ft"), ("_norm", "1"), ("_s", "s"),
          ("_mps", "m/s"))

TIME_COLUMN = "t_s"


def field_unit(name: str) -> str:
    """The unit a field name carries (``q_rad_s`` -> ``rad/s``; ``""`` for none: ``mach``)."""
    for suffix, unit in _UNITS:
        if name.endswith(suffix):
            return unit
    return ""


def _step_spec(data: FlightData, topic: str) -> ChannelSpec | None:
    return next((c for c in data.channels if c.topic == topic), None)


def _arrow():
    try:
        import pyarrow
    except ImportError as exc:  # pragma: no cover - pyarrow is a dependency
        raise ImportError("flight tables need pyarrow (a dependency of gtm-adaptive)") from exc
    return pyarrow


def _table(columns: dict, units: dict, description: str, topic: str):
    pa = _arrow()
    fields = [pa.field(name, pa.array(values).type if not isinstance(values, np.ndarray)
                       else pa.from_numpy_dtype(values.dtype),
                       metadata={"unit": units.get(name, ""), "description": description})
              for name, values in columns.items()]
    schema = pa.schema(fields, metadata={"topic": topic, "description": description})
    return pa.Table.from_arrays([pa.array(v) for v in columns.values()], schema=schema)


def channel_topics(data: FlightData) -> tuple[str, ...]:
    """The topics :func:`to_arrow` takes for ``data``: its step channels, each tuned axis'
    windows (``/tuner/<axis>``) and ``/events``."""
    return (tuple(c.topic for c in data.channels)
            + tuple(f"/tuner/{axis}" for axis in data.windows) + ("/events",))


def to_arrow(data: FlightData, topic: str):
    """One channel of a flight as a ``pyarrow.Table``: a row per step (per window for
    ``/tuner/<axis>``, per event for ``/events``), the simulation time first (``t_s``), each
    field's unit and description in its Arrow field metadata.

    The values are the flight's own (float64, bit for bit); an event's detail is its JSON text.

    Raises
    ------
    KeyError
        For a topic the flight does not have (the message lists :func:`channel_topics`).
    """
    spec = _step_spec(data, topic)
    if spec is not None:
        rows = data.arrays[topic][: data.n]
        columns = {TIME_COLUMN: data.t[: data.n].copy()}
        columns.update({name: rows[:, i].copy() for i, name in enumerate(spec.fields)})
        units = {TIME_COLUMN: "s", **{f: field_unit(f) for f in spec.fields}}
        return _table(columns, units, spec.description, topic)
    if topic.startswith("/tuner/") and topic[len("/tuner/"):] in data.windows:
        axis = topic[len("/tuner/"):]
        windows = data.windows[axis]
        # the logged fields; a flight in memory also has the next gain and the window's index
        extra = [n for n in ("gamma_next", "index") if windows and all(n in r for _, r in windows)]
        columns = {TIME_COLUMN: np.array([t for t, _ in windows], dtype=float)}
        for name in (*TUNER_FIELDS, *extra):
            kind = np.int64 if name == "index" else float
            columns[name] = np.array([rec[name] for _, rec in windows], dtype=kind)
        units = {TIME_COLUMN: "s", "tdm_est_s": "s", "wg_rad_s": "rad/s", "pm_est_deg": "deg"}
        return _table(columns, units, tuner_spec(axis).description, topic)
    if topic == "/events":
        import json

        columns = {TIME_COLUMN: np.array([t for t, _, _ in data.events], dtype=float),
                   "kind": [k for _, k, _ in data.events],
                   "detail": [json.dumps(d, sort_keys=True) for _, _, d in data.events]}
        return _table(columns, {TIME_COLUMN: "s"}, "Flight events: damage, saturation, "
                      "departure, the end of the flight (detail as JSON)", topic)
    raise KeyError(f"the flight has no channel {topic!r}; it has "
                   f"{', '.join(channel_topics(data))}")


def to_pandas(data: FlightData, topic: str):
    """:func:`to_arrow` as a ``pandas.DataFrame`` indexed by the simulation time ``t_s``
    (pandas is optional: ``pip install 'gtm-adaptive[analysis]'``)."""
    try:
        import pandas  # noqa: F401
    except ImportError:
        raise ImportError("to_pandas needs pandas: pip install 'gtm-adaptive[analysis]' (or "
                          "pandas)") from None
    frame = to_arrow(data, topic).to_pandas()
    return frame.set_index(TIME_COLUMN)


def to_polars(data: FlightData, topic: str):
    """:func:`to_arrow` as a ``polars.DataFrame`` (polars is optional: ``pip install
    'gtm-adaptive[analysis]'``)."""
    try:
        import polars
    except ImportError:
        raise ImportError("to_polars needs polars: pip install 'gtm-adaptive[analysis]' (or "
                          "polars)") from None
    return polars.from_arrow(to_arrow(data, topic))
