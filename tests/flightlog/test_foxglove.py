"""Foxglove: the well-known messages of a log against Foxglove's own schemas, the schemas the
package stores against the SDK's, the transform's frames, the layout, and the live server
(a WebSocket client on 127.0.0.1 receives a FrameTransform)."""

from __future__ import annotations

import asyncio
import json
import math
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.flightdata import (
    AIRCRAFT,
    ATMOSPHERE,
    CHANNELS,
    MEASURED,
    STEP_CHANNELS,
    FlightData,
)
from gtm_adaptive.flightlog import McapSink
from gtm_adaptive.flightlog.format import (
    AIR_TOPIC,
    LOG_TOPIC,
    SCENE_TOPIC,
    SURFACES_TOPIC,
    TF_TOPIC,
)

RATE = 120.0
N = 361  # 3 s
T_DAMAGE = 1.0
RESOLVED = {"damage": {"enabled": True, "case": "left_wingtip"},
            "adaptation": {"mode": "tuned"}, "tuner": {"gamma_min": 1.0, "gamma_max": 1e5}}


def flight_data(channels=STEP_CHANNELS) -> FlightData:
    """A level turn: heading turning at 3 deg/s, rolled 20 deg, pitched 3 deg, flying east."""
    data = FlightData(N, channels=channels)
    data.t[:] = np.arange(N) / RATE
    rng = np.random.default_rng(5)
    for a in data.arrays.values():
        a[:] = rng.normal(size=a.shape)
    ac = data.arrays[AIRCRAFT.topic]
    ac[:, AIRCRAFT.index("phi_rad")] = math.radians(20)
    ac[:, AIRCRAFT.index("theta_rad")] = math.radians(3)
    ac[:, AIRCRAFT.index("psi_rad")] = math.radians(90) + math.radians(3) * data.t
    ac[:, AIRCRAFT.index("latitude_rad")] = 0.6
    ac[:, AIRCRAFT.index("longitude_rad")] = 0.1 + 1e-5 * data.t  # ~51 m/s east at lat 0.6
    ac[:, AIRCRAFT.index("altitude_ft")] = 15000.0 + 10.0 * data.t
    data.n = N
    return data


def fly_into(sink, data: FlightData) -> None:
    sink.open(data, scenario_resolved=RESOLVED, scenario_name="turn", scenario_text="",
              scenario_filename="turn.toml", tuned_axes=["q"], target_pm_deg=45.0)
    for start in range(0, N, 60):
        stop = min(N, start + 60)
        if start <= T_DAMAGE * RATE < stop:
            sink.event(T_DAMAGE, "damage", {"severity": 1.0})
            sink.window("q", T_DAMAGE, {"alpha0": 0.36, "gamma": 1e5, "gamma_alpha0": 36000.0,
                                        "pm_est_deg": 3.0, "tdm_est_s": 0.001,
                                        "wg_rad_s": 40.0})
        sink.flush(data, start, stop)
    status = {"status": "completed", "t_end_s": (N - 1) / RATE, "reason": "", "steps": N}
    sink.event((N - 1) / RATE, "end_of_flight", status)
    sink.close(status)


def foxglove_class(name: str):
    """Foxglove's generated protobuf class of a well-known message (foxglove-schemas-protobuf)."""
    module = pytest.importorskip(f"foxglove_schemas_protobuf.{name}_pb2")
    return getattr(module, name)


@pytest.fixture(scope="module")
def log(tmp_path_factory) -> tuple[Path, FlightData]:
    data = flight_data()
    path = tmp_path_factory.mktemp("fox") / "turn.mcap"
    fly_into(McapSink(path, background=False), data)
    return path, data


def messages(path: Path, topic: str):
    from mcap.reader import make_reader

    with open(path, "rb") as fh:
        reader = make_reader(fh)
        out = [(schema, msg) for schema, _, msg in reader.iter_messages(topics=[topic])]
    return out


def test_well_known_messages_decode_with_foxglove_schemas(log) -> None:
    """Read with the ``mcap`` library, decoded by Foxglove's generated classes: the schema
    names and encodings Foxglove recognises, and the content the flight gave."""
    path, data = log
    frame_transform = foxglove_class("FrameTransform")
    tfs = messages(path, TF_TOPIC)
    assert len(tfs) == N
    schema = tfs[0][0]
    assert (schema.name, schema.encoding) == ("foxglove.FrameTransform", "protobuf")
    ac = data.arrays[AIRCRAFT.topic]
    east = []
    for i, (_, msg) in enumerate(tfs):
        m = frame_transform.FromString(msg.data)
        assert (m.parent_frame_id, m.child_frame_id) == ("world", "aircraft")
        assert m.timestamp.seconds * 10**9 + m.timestamp.nanos == msg.log_time
        q = np.array([m.rotation.x, m.rotation.y, m.rotation.z, m.rotation.w])
        assert abs(np.linalg.norm(q) - 1.0) < 1e-12
        east.append((m.translation.x, m.translation.y, m.translation.z))
        if i == 0:
            assert east[0] == (0.0, 0.0, 0.0)  # the world frame's origin: the first step
    east = np.array(east)
    speed = np.diff(east, axis=0) * RATE
    assert np.allclose(speed[:, 0], 1e-5 * 6378137.0 * math.cos(0.6), rtol=5e-3)  # east
    assert np.allclose(speed[:, 1], 0.0, atol=1e-6) and np.allclose(speed[:, 2], 3.048)
    # the attitude: the nose (body x) points along the heading, the wings banked 20 deg right
    from scipy.spatial.transform import Rotation

    m = frame_transform.FromString(tfs[0][1].data)
    rot = Rotation.from_quat([m.rotation.x, m.rotation.y, m.rotation.z, m.rotation.w])
    nose = rot.apply([1.0, 0.0, 0.0])
    psi, theta = ac[0, AIRCRAFT.index("psi_rad")], math.radians(3)
    assert np.allclose(nose, [math.sin(psi) * math.cos(theta), math.cos(psi) * math.cos(theta),
                              math.sin(theta)], atol=1e-12)  # east, north, up
    left_wing = rot.apply([0.0, 1.0, 0.0])  # banked right: the left wing up
    assert math.isclose(left_wing[2], math.cos(theta) * math.sin(math.radians(20)),
                        abs_tol=1e-12)

    scene_update = foxglove_class("SceneUpdate")
    scenes = messages(path, SCENE_TOPIC)
    assert scenes[0][0].name == "foxglove.SceneUpdate"
    first, damaged = (scene_update.FromString(m.data) for _, m in scenes)
    assert [e.frame_id for e in first.entities] == ["aircraft"]
    assert first.entities[0].frame_locked
    assert len(damaged.entities[0].cubes) == len(first.entities[0].cubes) - 1  # the wing tip
    assert scenes[1][1].log_time == tfs[0][1].log_time + round(T_DAMAGE * 1e9)

    log_line = foxglove_class("Log")
    lines = [log_line.FromString(m.data) for _, m in messages(path, LOG_TOPIC)]
    assert messages(path, LOG_TOPIC)[0][0].name == "foxglove.Log"
    texts = [(ln.name, ln.level, ln.message) for ln in lines]
    assert ("flight", log_line.WARNING, "damage: severity 1") in texts
    assert any(n == "tuner/q" and lvl == log_line.WARNING and "gamma_max" in t
               for n, lvl, t in texts)
    assert any(n == "flight" and "end of flight" in t for n, _, t in texts)


def disturbed_data() -> FlightData:
    """The turn in moving air: a steady wind from the west (10 ft/s toward the east), a gust
    from the second second on (3 ft/s north, 4 ft/s up), turbulence random but for a step
    straight west and one of NaN."""
    data = flight_data(CHANNELS)
    air = data.arrays[ATMOSPHERE.topic]
    air[:] = 0.0
    air[:, ATMOSPHERE.index("wind_east_fps")] = 10.0
    late = data.t >= 1.0
    air[late, ATMOSPHERE.index("gust_north_fps")] = 3.0
    air[late, ATMOSPHERE.index("gust_down_fps")] = -4.0
    turb = [ATMOSPHERE.index(f"turb_{d}_fps") for d in ("north", "east", "down")]
    air[:, turb] = np.random.default_rng(9).normal(scale=8.0, size=(N, 3))
    air[52, turb] = (0.0, -5.0, 0.0)  # west: the arrow turned half round from +x
    air[60, turb] = np.nan
    return data


def test_the_air_is_drawn_as_arrows_of_its_velocities(tmp_path) -> None:
    """``/air``: a SceneUpdate every EVERY steps, read with Foxglove's generated class: three
    arrows above the aircraft in the world frame (east, north, up) pointing the way the air
    moves, as long as it is fast (1 m per ft/s), a zero or unknown velocity transparent."""
    from scipy.spatial.transform import Rotation

    from gtm_adaptive.flightlog.air import ABOVE_M, EVERY, M_PER_FPS

    data = disturbed_data()
    path = tmp_path / "air.mcap"
    fly_into(McapSink(path, background=False), data)
    scene_update = foxglove_class("SceneUpdate")
    frame_transform = foxglove_class("FrameTransform")
    airs = messages(path, AIR_TOPIC)
    tfs = messages(path, TF_TOPIC)
    steps = range(0, N, EVERY)
    assert len(airs) == len(steps) and airs[0][0].name == "foxglove.SceneUpdate"
    assert 1 < EVERY and 52 in steps and 60 in steps
    air = data.arrays[ATMOSPHERE.topic]
    for i, (_, msg) in zip(steps, airs):
        tf = tfs[i][1]
        assert msg.log_time == tf.log_time and msg.sequence == i
        update = scene_update.FromString(msg.data)
        (entity,) = update.entities
        assert (entity.frame_id, entity.id) == ("world", "air")
        assert entity.timestamp.seconds * 10**9 + entity.timestamp.nanos == msg.log_time
        where = frame_transform.FromString(tf.data).translation
        assert [a.pose.position.z for a in entity.arrows] == [where.z + ABOVE_M] * 3
        assert {a.pose.position.x for a in entity.arrows} == {where.x}
        for arrow, what in zip(entity.arrows, ("wind", "gust", "turb")):
            ned = air[i, [ATMOSPHERE.index(f"{what}_{d}_fps") for d in ("north", "east", "down")]]
            enu = np.array([ned[1], ned[0], -ned[2]])
            speed = float(np.linalg.norm(enu))
            if not speed > 0:  # still or unknown: nothing drawn
                assert arrow.color.a == 0.0 and arrow.shaft_length + arrow.head_length == 0.0
                continue
            o = arrow.pose.orientation
            pointing = Rotation.from_quat([o.x, o.y, o.z, o.w]).apply([1.0, 0.0, 0.0])
            assert np.allclose(pointing, enu / speed, atol=1e-12), (i, what)
            assert math.isclose(arrow.shaft_length + arrow.head_length, speed * M_PER_FPS,
                                rel_tol=1e-12)
            assert arrow.color.a == 1.0 and arrow.shaft_length > 0
    # the gust arrow appears at 1 s
    first_gust = next(i for i, (_, m) in zip(steps, airs)
                      if scene_update.FromString(m.data).entities[0].arrows[1].color.a)
    assert data.t[first_gust] == 1.0


def test_a_flight_in_still_air_has_no_air_channel(log) -> None:
    path, _ = log
    assert messages(path, AIR_TOPIC) == []


def test_the_sdks_mcap_writer_writes_the_same_messages(tmp_path) -> None:
    """The Foxglove SDK's MCAP writer (kept to measure it, ``tools/loopcost.py``) takes the
    same messages: its file holds the log's step messages byte for byte, and its arrows."""
    pytest.importorskip("foxglove")
    from gtm_adaptive.flightlog.air import EVERY
    from gtm_adaptive.flightlog.foxglove_server import FoxgloveMcap

    data = disturbed_data()
    ours, theirs = tmp_path / "ours.mcap", tmp_path / "sdk.mcap"
    fly_into(McapSink(ours, background=False), data)
    fly_into(FoxgloveMcap(theirs), data)
    for topic in (AIRCRAFT.topic, MEASURED.topic, ATMOSPHERE.topic):
        a = [m.data for _, m in messages(ours, topic)]
        assert len(a) == N and a == [m.data for _, m in messages(theirs, topic)], topic
    # the air's arrows alike but for their timestamps (each file's own wall-clock start)
    scene_update = foxglove_class("SceneUpdate")
    a, b = ([scene_update.FromString(m.data).entities[0].arrows for _, m in messages(f, AIR_TOPIC)]
            for f in (ours, theirs))
    assert len(a) == len(range(0, N, EVERY)) and a == b


def test_the_stored_schemas_are_the_sdks() -> None:
    pytest.importorskip("foxglove")
    import foxglove_schemas

    _, schemas = foxglove_schemas.sdk_schemas()
    from gtm_adaptive.flightlog.foxglove_schemas import SCHEMAS

    assert SCHEMAS == schemas, "run python tools/foxglove_schemas.py --write"


def test_the_shipped_layout_is_current_and_names_logged_fields() -> None:
    from gtm_adaptive.viewer.foxglove_layout import LAYOUT_PATH, layout

    shipped = json.loads(LAYOUT_PATH.read_text())
    assert shipped == layout(), "run python -m gtm_adaptive.viewer.foxglove_layout --write"
    fields = {spec.topic: set(spec.fields) | {"t_s"} for spec in CHANNELS}
    fields["/tuner/q"] = {"alpha0", "gamma", "pm_est_deg", "tdm_est_s"}
    fields["/pm_target"] = {"t_s", "target_pm_deg"}
    paths = [s["value"] for c in shipped["configById"].values() for s in c.get("paths", [])]
    assert len(paths) > 20
    for p in paths:
        topic, field = p.split(".")[:2]
        assert field in fields[topic], p
    assert {p.split(".")[0] for p in paths} >= {s.topic for s in CHANNELS}
    kinds = {k.split("!")[0] for k in shipped["configById"]}
    assert {"Plot", "3D", "RosOut"} <= kinds
    panels = set(shipped["configById"])

    def placed(node) -> set:
        if isinstance(node, str):
            return {node} | (placed(shipped["configById"][node]) if node.startswith("Tab!")
                             else set())
        if "tabs" in node:
            return set().union(*(placed(t["layout"]) for t in node["tabs"]))
        return placed(node["first"]) | placed(node["second"])

    assert placed(shipped["layout"]) == panels  # every panel configured is shown, and no other
    assert set(shipped["configById"]["3D!attitude"]["topics"]) == {SCENE_TOPIC, SURFACES_TOPIC,
                                                                    AIR_TOPIC}


def test_a_websocket_client_receives_a_frame_transform() -> None:
    """The live server on 127.0.0.1 (port chosen by the system): a client subscribes to the
    transform channel and receives FrameTransforms of the flight."""
    pytest.importorskip("foxglove")
    websockets = pytest.importorskip("websockets")
    from gtm_adaptive.flightlog.foxglove_server import FoxgloveServer

    frame_transform = foxglove_class("FrameTransform")
    server = FoxgloveServer(host="127.0.0.1", port=0)
    data = flight_data()

    async def client() -> list:
        uri = f"ws://127.0.0.1:{server.port}"
        async with websockets.connect(uri, subprotocols=["foxglove.sdk.v1"],
                                      close_timeout=0.5) as ws:
            channel = None
            while channel is None:
                msg = json.loads(await asyncio.wait_for(ws.recv(), 10))
                if msg["op"] == "advertise":
                    channel = next((c for c in msg["channels"] if c["topic"] == TF_TOPIC), None)
                    if channel is not None:
                        assert channel["schemaName"] == "foxglove.FrameTransform"
            await ws.send(json.dumps({"op": "subscribe",
                                      "subscriptions": [{"id": 7, "channelId": channel["id"]}]}))
            await asyncio.sleep(0.3)  # the subscription reaches the server
            got = []
            loop = asyncio.get_running_loop()
            loop.run_in_executor(None, fly_rest)
            while len(got) < 5:
                frame = await asyncio.wait_for(ws.recv(), 10)
                if isinstance(frame, bytes) and frame[0] == 0x01:  # message data
                    assert int.from_bytes(frame[1:5], "little") == 7
                    got.append((int.from_bytes(frame[5:13], "little"), frame[13:]))
            return got

    def fly_rest() -> None:
        for start in range(0, N, 60):
            server.flush(data, start, min(N, start + 60))

    try:
        server.open(data, scenario_resolved=RESOLVED, scenario_name="turn", scenario_text="",
                    scenario_filename="turn.toml", tuned_axes=["q"], target_pm_deg=45.0)
        got = asyncio.run(client())
    finally:
        server.stop()
    for log_time, payload in got:
        m = frame_transform.FromString(payload)
        assert (m.parent_frame_id, m.child_frame_id) == ("world", "aircraft")
        assert m.timestamp.seconds * 10**9 + m.timestamp.nanos == log_time
