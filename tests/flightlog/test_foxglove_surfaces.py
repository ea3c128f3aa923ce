"""The control surfaces of the Foxglove scene, ``/surfaces``: each moving surface of the shape
turned about its hinge by the position the log holds for it (sign and size), the lost ones
transparent once the damage shows, and a real flight's log drawing its own positions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gtm_adaptive.flightdata import AIRCRAFT, STEP_CHANNELS, FlightData
from gtm_adaptive.flightlog import McapSink, read_flight
from gtm_adaptive.flightlog.encoding import PARTS, scene_message
from gtm_adaptive.flightlog.format import SCENE_TOPIC, SURFACES_TOPIC, TF_TOPIC
from gtm_adaptive.flightlog.surfaces import EVERY, MOVING, MOVING_PARTS, RESOLUTION_RAD

scene_update = pytest.importorskip("foxglove_schemas_protobuf.SceneUpdate_pb2").SceneUpdate

RATE = 120.0
N = 241  # 2 s
FIELD = {name: field for name, field, _ in MOVING}
AXIS = {name: axis for name, _, axis in MOVING}


def messages(path, topic):
    from mcap.reader import make_reader

    with open(path, "rb") as fh:
        return [msg for _, _, msg in make_reader(fh).iter_messages(topics=[topic])]


def deflections(data: FlightData) -> None:
    """Each surface swept through its own ramp: aileron left 0 -> 20 deg, right 0 -> -20, the
    elevator 0 -> 30 (trailing edge down), the rudder 0 -> -30 (trailing edge right)."""
    ac = data.arrays[AIRCRAFT.topic]
    ramp = data.t / data.t[-1]
    for field, top in (("aileron_left_rad", 20.0), ("aileron_right_rad", -20.0),
                       ("elevator_rad", 30.0), ("rudder_rad", -30.0)):
        ac[:, AIRCRAFT.index(field)] = math.radians(top) * ramp


def write(path, case: str | None = None, t_damage: float = 1.0) -> FlightData:
    data = FlightData(N, channels=STEP_CHANNELS)
    data.t[:] = np.arange(N) / RATE
    for a in data.arrays.values():
        a[:] = 0.0
    ac = data.arrays[AIRCRAFT.topic]
    ac[:, AIRCRAFT.index("latitude_rad")] = 0.6
    ac[:, AIRCRAFT.index("altitude_ft")] = 10000.0
    ac[:, AIRCRAFT.index("damage_norm")] = (data.t >= t_damage) * 1.0 if case else 0.0
    deflections(data)
    data.n = N
    resolved = {"damage": {"enabled": case is not None, "case": case or "left_wingtip"},
                "adaptation": {"mode": "tuned"}, "tuner": {"gamma_min": 1.0, "gamma_max": 1e5}}
    sink = McapSink(path, background=False)
    sink.open(data, scenario_resolved=resolved, scenario_name="sweep", scenario_text="",
              scenario_filename="sweep.toml", tuned_axes=["q"], target_pm_deg=45.0)
    for start in range(0, N, 60):
        if case and start <= t_damage * RATE < start + 60:
            sink.event(t_damage, "damage", {"severity": 1.0})
        sink.flush(data, start, min(N, start + 60))
    sink.close({"status": "completed", "t_end_s": (N - 1) / RATE, "reason": "", "steps": N})
    return data


def drawn(delta: float) -> float:
    """The position a surface is drawn at: the logged one to :data:`RESOLUTION_RAD`."""
    return round(delta / RESOLUTION_RAD) * RESOLUTION_RAD


def hinge_angle(cube, axis: str) -> float:
    """The cube's turn about its hinge axis (rad, right-handed about the aircraft frame's
    y or z), from its orientation; the other components are zero."""
    o = cube.pose.orientation
    assert o.x == 0.0 and (o.z if axis == "y" else o.y) == 0.0
    assert math.isclose(o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w, 1.0, rel_tol=1e-12)
    return 2.0 * math.atan2(o.y if axis == "y" else o.z, o.w)


def trailing_edge(cube, axis: str) -> np.ndarray:
    """The middle of the cube's trailing edge (aircraft frame: forward, left, up)."""
    from scipy.spatial.transform import Rotation

    o, p = cube.pose.orientation, cube.pose.position
    aft = Rotation.from_quat([o.x, o.y, o.z, o.w]).apply([-cube.size.x / 2.0, 0.0, 0.0])
    return np.array([p.x, p.y, p.z]) + aft


def test_each_surface_turns_about_its_hinge_by_its_logged_position(tmp_path):
    data = write(tmp_path / "sweep.mcap")
    ac = data.arrays[AIRCRAFT.topic]
    msgs = messages(tmp_path / "sweep.mcap", SURFACES_TOPIC)
    tfs = messages(tmp_path / "sweep.mcap", TF_TOPIC)
    steps = range(0, N, EVERY)
    assert len(msgs) == len(steps) and EVERY > 1
    last = {}
    for i, msg in zip(steps, msgs):
        assert msg.sequence == i and msg.log_time == tfs[i].log_time
        (entity,) = scene_update.FromString(msg.data).entities
        assert (entity.id, entity.frame_id, entity.frame_locked) == ("surfaces", "aircraft", True)
        assert entity.timestamp.seconds * 10**9 + entity.timestamp.nanos == msg.log_time
        assert [c.size.x for c in entity.cubes] == [PARTS[n][1][0] for n in MOVING_PARTS]
        for name, cube in zip(MOVING_PARTS, entity.cubes):
            logged = ac[i, AIRCRAFT.index(FIELD[name])]
            delta = drawn(logged)
            assert abs(delta - logged) <= RESOLUTION_RAD / 2 + 1e-15
            # trailing edge down (left for the rudder) positive: a turn of -delta about the axis
            assert hinge_angle(cube, AXIS[name]) == pytest.approx(-delta, abs=1e-12)
            centre, size, _ = PARTS[name]
            hinge = np.array(centre) + (size[0] / 2.0, 0.0, 0.0)
            edge = trailing_edge(cube, AXIS[name])
            # the hinge stays where the neutral cube's forward edge is
            p = cube.pose.position
            front = np.array([p.x, p.y, p.z]) - (edge - np.array([p.x, p.y, p.z]))
            assert np.allclose(front, hinge, atol=1e-12), name
            if AXIS[name] == "y":  # trailing edge down by chord sin(delta)
                assert edge[2] - hinge[2] == pytest.approx(-size[0] * math.sin(delta), abs=1e-12)
                assert edge[1] == hinge[1]
            else:  # the rudder's trailing edge left by chord sin(delta)
                assert edge[1] - hinge[1] == pytest.approx(size[0] * math.sin(delta), abs=1e-12)
                assert edge[2] == hinge[2]
            last[name] = edge
        assert entity.cubes[0].color.a == 1.0
    # at the end of the ramps: left aileron down, right up, elevator down, rudder to the right
    c = {n: np.array(PARTS[n][0]) for n in MOVING_PARTS}
    assert last["aileron_left"][2] < c["aileron_left"][2] - 0.3
    assert last["aileron_right"][2] > c["aileron_right"][2] + 0.3
    assert last["elevator_left"][2] < c["elevator_left"][2] - 0.4
    assert last["rudder"][1] < c["rudder"][1] - 0.4
    drop = c["elevator_left"][2] - last["elevator_left"][2]
    assert drop == pytest.approx(PARTS["elevator_left"][1][0] * math.sin(math.radians(30)),
                                 rel=1e-3)


def test_the_static_shape_leaves_the_moving_surfaces_out():
    (entity,) = scene_update.FromString(scene_message(0)).entities
    assert len(entity.cubes) == len(PARTS) - len(MOVING_PARTS)
    sizes = {tuple(round(v, 6) for v in (c.size.x, c.size.y, c.size.z)) for c in entity.cubes}
    assert all(tuple(PARTS[n][1]) not in sizes for n in ("aileron_left", "rudder"))


def test_a_lost_surface_turns_transparent_once_the_damage_shows(tmp_path):
    write(tmp_path / "elevator.mcap", case="left_elevator", t_damage=1.0)
    msgs = messages(tmp_path / "elevator.mcap", SURFACES_TOPIC)
    left = MOVING_PARTS.index("elevator_left")
    for i, msg in zip(range(0, N, EVERY), msgs):
        (entity,) = scene_update.FromString(msg.data).entities
        alphas = [c.color.a for c in entity.cubes]
        gone = i / RATE >= 1.0
        assert alphas[left] == (0.0 if gone else 1.0)
        assert all(a == 1.0 for j, a in enumerate(alphas) if j != left)
    assert len(messages(tmp_path / "elevator.mcap", SCENE_TOPIC)) == 2  # the shape, then damaged


def test_a_flights_log_draws_the_surfaces_it_logged(tmp_path):
    """A short flight of the damaged aircraft (the writer process): a ``/surfaces`` message at
    every EVERY-th step whose drawing changed, holding the positions of ``/aircraft`` at its
    step as the log reads them back; a step left out draws what the last message drew."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.paths import scenarios_dir
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario(scenarios_dir() / "damaged_metrics_driven.toml",
                       ["duration_s=2.5", "damage.time_s=0.5"])
    path = tmp_path / "flight.mcap"
    Flight(sc, sinks=[McapSink(path)]).run()
    flown = read_flight(path)
    ac = flown.data.arrays[AIRCRAFT.topic]
    msgs = {m.sequence: m for m in messages(path, SURFACES_TOPIC)}
    steps = range(0, flown.data.n, EVERY)
    assert 0 in msgs and set(msgs) <= set(steps) and len(msgs) > len(steps) // 3
    moved, last = set(), None
    for i in steps:
        want = [drawn(ac[i, AIRCRAFT.index(FIELD[name])]) for name in MOVING_PARTS]
        if i not in msgs:
            assert want == last, i  # nothing changed: the last message stands
            continue
        (entity,) = scene_update.FromString(msgs[i].data).entities
        for name, cube, delta in zip(MOVING_PARTS, entity.cubes, want):
            assert hinge_angle(cube, AXIS[name]) == pytest.approx(-delta, abs=1e-12), (i, name)
            if abs(delta) > math.radians(0.5):
                moved.add(name)
        assert want != last
        last = want
    assert {"aileron_left", "rudder"} <= moved  # the roll and yaw after the damage


def test_an_unknown_position_draws_the_surface_at_neutral():
    """A diverged flight's NaN position: the surface drawn neutral, no NaN in the message."""
    from gtm_adaptive.flightlog.surfaces import SurfaceCubes

    cubes = SurfaceCubes(PARTS)
    rows = np.zeros((2, len(AIRCRAFT.fields)))
    rows[:, AIRCRAFT.index("rudder_rad")] = (np.nan, math.radians(10))
    rows[:, AIRCRAFT.index("elevator_rad")] = math.radians(-5)
    stamp = bytes([0x80] * 4 + [0]) * 2
    data, written = cubes.records(3, [0, 1], [0, 1], [stamp, stamp], rows.tolist())
    assert written == [0, 1]  # every message, by default
    head = 1 + 8 + 2 + 4 + 8 + 8
    assert len(data) == 2 * (head + cubes.size)
    rudder = MOVING_PARTS.index("rudder")
    for i, delta in enumerate((0.0, math.radians(10))):
        payload = data[i * (head + cubes.size) + head:(i + 1) * (head + cubes.size)]
        assert b"\xf8\x7f" not in payload  # no NaN
        (entity,) = scene_update.FromString(payload).entities
        cube = entity.cubes[rudder]
        assert hinge_angle(cube, "z") == pytest.approx(-delta, abs=1e-12)
        assert cube.pose.position.y == pytest.approx(PARTS["rudder"][1][0] / 2 * math.sin(delta))
        elevator = entity.cubes[MOVING_PARTS.index("elevator_left")]
        assert hinge_angle(elevator, "y") == pytest.approx(math.radians(5), abs=1e-12)
