"""Live viewing in Foxglove: the flight served over Foxglove's WebSocket protocol.

:class:`FoxgloveServer` is a flight sink (``open/flush/window/event/close``, as
:class:`~gtm_adaptive.flightlog.sink.McapSink`) that serves the messages of the log, the same
bytes on the same topics, to the Foxglove app: open a connection to ``ws://127.0.0.1:8765``
(Foxglove WebSocket) and load the layout ``gtm_adaptive/viewer/foxglove_layout.json``. The
server is the Foxglove SDK's (``pip install 'gtm-adaptive[foxglove]'``), and listens on
127.0.0.1 (this machine only) unless told otherwise; it keeps serving after the flight until
:meth:`FoxgloveServer.stop`. The server keeps no history: a client sees what is sent while it
is connected, so ``fly --foxglove`` paces the flight at real time unless told otherwise, and the
shape of the aircraft and the scenario are sent again with every batch.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence

from gtm_adaptive.errors import UserError
from gtm_adaptive.flightdata import ATMOSPHERE, tuner_spec
from gtm_adaptive.flightlog.encoding import (
    EVENT_LEVELS,
    LOST_PARTS,
    StepRecords,
    event_message,
    event_text,
    log_message,
    pm_target_message,
    scenario_message,
    scene_message,
    window_log,
    window_message,
)
from gtm_adaptive.flightlog.format import (
    AIR_TOPIC,
    EVENT_SCHEMA,
    EVENTS_TOPIC,
    LOG_TOPIC,
    PM_TARGET_SCHEMA,
    PM_TARGET_TOPIC,
    SCENARIO_SCHEMA,
    SCENARIO_TOPIC,
    SCENE_TOPIC,
    STEP_ENCODING,
    SURFACES_TOPIC,
    TF_TOPIC,
    log_time_ns,
    plain,
    proto_schema,
    scenario_metadata,
)
from gtm_adaptive.flightlog.foxglove_schemas import SCHEMAS
from gtm_adaptive.flightlog.sink import scenario_view

DEFAULT_PORT = 8765
"""Foxglove's usual WebSocket port."""
DEFAULT_HOST = "127.0.0.1"
INSTALL_HINT = "pip install 'gtm-adaptive[foxglove]'"


class FoxgloveServerError(UserError):
    """The Foxglove server cannot be started (SDK missing, port taken)."""


def _sdk(what: str):
    """The Foxglove SDK's module, or the error naming what needs it."""
    try:
        import foxglove
    except ImportError:
        raise FoxgloveServerError(f"{what} needs the Foxglove SDK: {INSTALL_HINT}") from None
    return foxglove


class _ContextSink:
    """The messages of the log (the same bytes on the same topics) logged to a Foxglove SDK
    context, whose sinks (a WebSocket server, an MCAP writer) take them."""

    resend_scene = True  # the aircraft's shape again with every batch, for late clients

    def __init__(self, foxglove) -> None:
        self._fox = foxglove
        self._context = foxglove.Context()
        self._channels: list = []
        self._ids: dict[str, int] = {}
        self._steps: StepRecords | None = None
        self._base_ns = 0
        self._bounds: tuple[float, float] | None = None
        self._lost: tuple[str, ...] = ()
        self._scene = b""
        self._scenario = b""
        self._tuner: dict[str, int] = {}
        self._target: float | None = None

    def _channel(self, topic: str, encoding: str, schema_name: str, data: bytes) -> int:
        schema = self._fox.Schema(name=schema_name,
                                  encoding="jsonschema" if encoding == "json" else encoding,
                                  data=data)
        self._channels.append(self._fox.Channel(topic, schema=schema, message_encoding=encoding,
                                                context=self._context))
        return len(self._channels) - 1

    def open(self, data, *, scenario_resolved: Mapping[str, object], scenario_name: str,
             scenario_text: str, scenario_filename: str, tuned_axes: Sequence[str],
             target_pm_deg: float | None) -> None:
        """Advertise the channels (those of the log: the flight's step channels,
        :attr:`~gtm_adaptive.flightdata.FlightData.channels`)."""
        view = scenario_view(scenario_resolved)
        self._bounds = view["tuner_bounds"]
        self._lost = LOST_PARTS.get(view["damage_case"], ()) if view["damage_case"] else ()
        self._base_ns = time.time_ns()
        channels = tuple(data.channels)
        ids = [self._channel(spec.topic, STEP_ENCODING, *proto_schema(spec))
               for spec in channels]
        for topic, name in ((TF_TOPIC, "foxglove.FrameTransform"),
                            (SCENE_TOPIC, "foxglove.SceneUpdate"), (LOG_TOPIC, "foxglove.Log")):
            self._ids[topic] = self._channel(topic, "protobuf", name, SCHEMAS[name])
        air_id = None
        if ATMOSPHERE in channels:
            air_id = self._channel(AIR_TOPIC, "protobuf", "foxglove.SceneUpdate",
                                   SCHEMAS["foxglove.SceneUpdate"])
        surfaces_id = self._channel(SURFACES_TOPIC, "protobuf", "foxglove.SceneUpdate",
                                    SCHEMAS["foxglove.SceneUpdate"])
        self._ids[EVENTS_TOPIC] = self._channel(EVENTS_TOPIC, "json", EVENTS_TOPIC, EVENT_SCHEMA)
        self._ids[SCENARIO_TOPIC] = self._channel(SCENARIO_TOPIC, "json", SCENARIO_TOPIC,
                                                  SCENARIO_SCHEMA)
        for axis in tuned_axes:
            self._tuner[axis] = self._channel(tuner_spec(axis).topic, STEP_ENCODING,
                                              *proto_schema(tuner_spec(axis)))
        self._target = (float(target_pm_deg) if tuned_axes and target_pm_deg is not None
                        and math.isfinite(target_pm_deg) else None)
        if self._target is not None:
            self._ids[PM_TARGET_TOPIC] = self._channel(PM_TARGET_TOPIC, "json", PM_TARGET_TOPIC,
                                                       PM_TARGET_SCHEMA)
        self._steps = StepRecords(ids, self._ids[TF_TOPIC], self._base_ns, channels=channels,
                                  air_id=air_id, surfaces_id=surfaces_id, lost=self._lost)
        self._scene = scene_message(self._base_ns)
        self._log(SCENE_TOPIC, self._base_ns, self._scene)
        record = scenario_metadata(scenario_resolved=scenario_resolved,
                                   scenario_name=scenario_name,
                                   scenario_filename=scenario_filename, tuned_axes=tuned_axes,
                                   target_pm_deg=target_pm_deg)
        self._scenario = scenario_message(record, scenario_text)
        self._log(SCENARIO_TOPIC, self._base_ns, self._scenario)
        if self._target is not None:
            self._log(PM_TARGET_TOPIC, self._base_ns, pm_target_message(0.0, self._target))

    def _log(self, topic: str, ns: int, payload: bytes) -> None:
        self._channels[self._ids[topic]].log(payload, log_time=ns)

    def flush(self, data, start: int, stop: int) -> None:
        """Send rows ``[start, stop)`` (and the aircraft's shape and the scenario again, for late
        clients, when :attr:`resend_scene`)."""
        if self._steps is None or stop <= start:
            return
        batch = self._steps.encode(data.t, data.arrays, start, stop, start)
        channels = self._channels
        for cid, ns, payload in batch.messages():
            channels[cid].log(payload, log_time=ns)
        if self.resend_scene:
            self._log(SCENE_TOPIC, int(batch.log_times[0]), self._scene)
            self._log(SCENARIO_TOPIC, int(batch.log_times[0]), self._scenario)

    def window(self, axis: str, t_s: float, record: Mapping[str, float]) -> None:
        if self._steps is None or axis not in self._tuner:
            return
        ns = log_time_ns(t_s, self._base_ns)
        self._channels[self._tuner[axis]].log(window_message(t_s, record), log_time=ns)
        if self._target is not None and axis == next(iter(self._tuner)):
            self._log(PM_TARGET_TOPIC, ns, pm_target_message(t_s, self._target))
        line = window_log(axis, t_s, record, self._bounds)
        if line is not None:
            self._log(LOG_TOPIC, ns, log_message(ns, line[0], line[1], f"tuner/{axis}"))

    def event(self, t_s: float, kind: str, detail: Mapping[str, object]) -> None:
        if self._steps is None:
            return
        detail = plain(dict(detail))
        ns = log_time_ns(t_s, self._base_ns)
        self._log(EVENTS_TOPIC, ns, event_message(t_s, kind, detail))
        self._log(LOG_TOPIC, ns, log_message(ns, EVENT_LEVELS.get(kind, "info"),
                                             event_text(kind, detail), "flight"))
        if kind == "damage" and self._lost:
            self._scene = scene_message(ns, self._lost)
            self._log(SCENE_TOPIC, ns, self._scene)


class FoxgloveServer(_ContextSink):
    """Sink serving a flight live to the Foxglove app.

    Parameters
    ----------
    host : str
        Address to listen on (default 127.0.0.1, this machine only).
    port : int
        Port (default 8765; 0 takes a free one, see :attr:`port`).

    Raises
    ------
    FoxgloveServerError
        The Foxglove SDK is not installed or the server cannot listen.
    """

    mode = "serve"  # ``fly`` keeps serving after the flight, as for Rerun's web viewer

    def __init__(self, *, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT) -> None:
        super().__init__(_sdk("--foxglove"))
        self.host = host
        try:
            self._server = self._fox.start_server(name="gtm-adaptive", host=host, port=port,
                                                  context=self._context)
        except Exception as exc:  # noqa: BLE001 - the SDK raises its own error types
            raise FoxgloveServerError(f"--foxglove: cannot serve on {host}:{port} ({exc})") \
                from None
        self.port = self._server.port

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self.port}"

    def close(self, status: Mapping[str, object] | None = None) -> None:
        """The flight is over; the server keeps serving until :meth:`stop`."""

    def stop(self) -> None:
        """Stop the server."""
        server, self._server = getattr(self, "_server", None), None
        if server is not None:
            server.stop()


class FoxgloveMcap(_ContextSink):
    """Sink writing the log's messages to an MCAP file with the Foxglove SDK's writer (Rust).

    Not what ``fly`` writes: on the default scenario the SDK's writer added 98,200
    instructions a step to the flight (its Rust writer and threads included; a Python call per
    message), the log's own writer (:mod:`gtm_adaptive.flightlog.chunks`) 23,600 in the
    flight's process or 25,700 with its writer process, both processes together
    (``tools/loopcost.py --config loop --config log --config log-in-process --config
    log-foxglove-sdk``). This file holds the messages only (no metadata, attachment or
    status); kept to measure the two against each other.

    Parameters
    ----------
    path : str or Path
        The file (replaced if it exists).
    compression_level : int, optional
        zstd level (0: the SDK's default).
    """

    resend_scene = False

    def __init__(self, path, *, compression_level: int = 0) -> None:
        super().__init__(_sdk("the Foxglove SDK's MCAP writer"))
        options = self._fox.mcap.MCAPWriteOptions(compression_level=compression_level)
        self._writer = self._fox.open_mcap(path, allow_overwrite=True, context=self._context,
                                           writer_options=options)

    def close(self, status: Mapping[str, object] | None = None) -> None:
        writer, self._writer = self._writer, None
        if writer is not None:
            writer.close()
