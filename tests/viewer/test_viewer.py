"""Rerun sink: a saved recording passes ``rerun rrd verify``, replay streams a log in order."""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.flightdata import AIRCRAFT, TUNER_FIELDS, FlightData
from gtm_adaptive.flightlog import read_flight
from gtm_adaptive.viewer import ANALYTICS_OPT_IN_ENV, RerunSink, ViewerError, log_recording
from gtm_adaptive.viewer import blueprint as bp
from gtm_adaptive.viewer.rerun_sink import (
    analytics_disabled,
    ensure_analytics_off,
    euler_to_quaternion_xyzw,
)

sys.path.insert(0, str(Path(__file__).parents[1] / "flightlog"))
from test_flightlog import (
    BATCH,
    STATUS,
    T_DAMAGE,
    N,
    synthetic_flight,
    write_flight,
)


@pytest.fixture(autouse=True)
def private_rerun_config(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Keep Rerun's analytics choice in a folder of the test's own."""
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.delenv(ANALYTICS_OPT_IN_ENV, raising=False)


def small_flight() -> FlightData:
    data = synthetic_flight(seed=5)
    ac = data.arrays[AIRCRAFT.topic]
    # attitude in a sane range for the 3-D view
    for f in ("phi_rad", "theta_rad", "psi_rad"):
        ac[:, AIRCRAFT.index(f)] = np.sin(data.t + len(f))
    return data


def rerun_cli() -> str:
    exe = Path(sys.executable).parent / "rerun"
    assert exe.exists(), f"the rerun command is expected beside {sys.executable}"
    return str(exe)


def test_saved_recording_passes_rrd_verify(tmp_path: Path) -> None:
    data = small_flight()
    path = tmp_path / "out" / "flight.rrd"
    sink = RerunSink("save", path)
    sink.open(data, scenario_resolved={}, scenario_name="synthetic", scenario_text="x = 1\n",
              scenario_filename="s.toml", tuned_axes=["p", "q"], target_pm_deg=45.0)
    for start in range(0, N, BATCH):
        stop = min(N, start + BATCH)
        if start <= T_DAMAGE * 120 < stop:
            sink.event(T_DAMAGE, "damage", {"fraction": 0.25})
        if start % 120 == 0 and start:
            rec = dict(zip(TUNER_FIELDS, (0.4, 1.0, 0.4, 50.0 + start / 1000, 0.2, 2.0)))
            sink.window("p", data.t[start], rec)
        sink.flush(data, start, stop)
    sink.close(STATUS)
    sink.close(STATUS)  # idempotent
    assert analytics_disabled()  # the sink turned Rerun's analytics off first
    assert path.stat().st_size > 0
    res = subprocess.run([rerun_cli(), "rrd", "verify", str(path)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert res.returncode == 0, res.stdout + res.stderr
    printed = subprocess.run([rerun_cli(), "rrd", "print", str(path)], capture_output=True,
                             text=True, timeout=120, check=False).stdout
    for entity in (*bp.RATE_PLOTS.values(), bp.ERROR_PLOT, bp.UAD_PLOT, bp.SURFACE_PLOT,
                   bp.GAMMA_PLOT, bp.AIRCRAFT, f"{bp.PM_PLOT}/target", f"{bp.PM_PLOT}/p",
                   f"{bp.ERROR_PLOT}/damage", bp.EVENTS):
        assert entity in printed, entity
    # every time plot's damage line spans that plot's data
    for plot, (lo, hi) in sink._extent.items():
        mlo, mhi = sink._marked[plot]
        assert mlo <= lo and mhi >= hi, plot


@pytest.mark.slow
def test_replayed_log_passes_rrd_verify(tmp_path: Path) -> None:
    data = small_flight()
    log = tmp_path / "flight.mcap"
    write_flight(log, data)
    rrd = tmp_path / "replay.rrd"
    log_recording(read_flight(log), RerunSink("save", rrd))
    res = subprocess.run([rerun_cli(), "rrd", "verify", str(rrd)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert res.returncode == 0, res.stdout + res.stderr


class CallRecorder:
    """A sink that records the calls it gets."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def open(self, data, **kw):
        self.calls.append(("open", kw))

    def flush(self, data, start, stop):
        self.calls.append(("flush", start, stop, float(data.t[stop - 1])))

    def window(self, axis, t_s, record):
        self.calls.append(("window", axis, t_s, dict(record)))

    def event(self, t_s, kind, detail):
        self.calls.append(("event", t_s, kind, dict(detail)))

    def close(self, status):
        self.calls.append(("close", status))


def test_log_recording_streams_everything_in_time_order(tmp_path: Path) -> None:
    data = small_flight()
    log = tmp_path / "flight.mcap"
    write_flight(log, data)
    recording = read_flight(log)
    sink = CallRecorder()
    log_recording(recording, sink, batch_s=0.5)
    kinds = [c[0] for c in sink.calls]
    assert kinds[0] == "open" and kinds[-1] == "close"
    assert sink.calls[0][1]["tuned_axes"] == ["p", "q"]
    assert sink.calls[0][1]["target_pm_deg"] == 45.0
    assert sink.calls[-1][1] == STATUS
    flushes = [c for c in sink.calls if c[0] == "flush"]
    assert flushes[0][1] == 0 and flushes[-1][2] == N
    assert all(a[2] == b[1] for a, b in itertools.pairwise(flushes))  # contiguous
    assert len(flushes) == math.ceil(N / 60)
    n_windows = sum(len(v) for v in recording.windows.values())
    assert kinds.count("window") == n_windows
    assert kinds.count("event") == len(recording.events)
    # a window or event goes out before the batch that covers its time, after the earlier ones
    last_flushed_t = -1.0
    for c in sink.calls[1:-1]:
        if c[0] == "flush":
            last_flushed_t = c[3]
        else:
            t = c[2] if c[0] == "window" else c[1]
            assert t > last_flushed_t or math.isclose(t, last_flushed_t)


def test_quaternion_matches_rotation_matrix() -> None:
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(2)
    phi, theta, psi = rng.uniform(-3, 3, 50), rng.uniform(-1.5, 1.5, 50), rng.uniform(-3, 3, 50)
    q = euler_to_quaternion_xyzw(phi, theta, psi)
    ref = Rotation.from_euler("ZYX", np.column_stack((psi, theta, phi))).as_quat()
    # q and -q are the same rotation
    same = np.minimum(np.abs(q - ref).max(axis=1), np.abs(q + ref).max(axis=1))
    assert same.max() < 1e-12


def test_bad_mode_and_unwritable_rrd_refused(tmp_path: Path) -> None:
    with pytest.raises(ViewerError, match="not one of spawn, serve, save"):
        RerunSink("browser")
    with pytest.raises(ViewerError, match="needs a .rrd path"):
        RerunSink("save")
    with pytest.raises(ViewerError, match="is a directory"):
        RerunSink("save", tmp_path)


def test_analytics_off_unless_opted_in(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    cfg = tmp_path / "config" / "rerun" / "analytics.json"
    monkeypatch.setenv(ANALYTICS_OPT_IN_ENV, "1")
    ensure_analytics_off()
    assert not cfg.exists()  # opted in: the user's Rerun setting is left alone
    monkeypatch.delenv(ANALYTICS_OPT_IN_ENV)
    ensure_analytics_off()
    assert json.loads(cfg.read_text())["analytics_enabled"] is False


def test_spawn_without_a_display_is_refused_clearly(monkeypatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(sys, "platform", "linux")
    with pytest.raises(ViewerError, match="--rerun-serve"):
        RerunSink("spawn")


def _listeners(port: int) -> set[str]:
    """Local addresses listening on ``port`` (from /proc/net/tcp and tcp6)."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = Path(table).read_text().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            local, state = line.split()[1], line.split()[3]
            addr, hexport = local.rsplit(":", 1)
            if state == "0A" and int(hexport, 16) == port:  # LISTEN
                found.add(addr)
    return found


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="reads /proc/net/tcp (Linux)")
def test_served_flight_listens_on_this_machine_only(tmp_path: Path) -> None:
    """The Rerun server listened on 0.0.0.0 (ports 9090 and 9876)."""
    web, grpc = _free_port(), _free_port()
    sink = RerunSink("serve", web_port=web, grpc_port=grpc)
    try:
        assert _listeners(web) == {"0100007F"} and _listeners(grpc) == {"0100007F"}  # 127.0.0.1
        assert sink.url.startswith(f"http://127.0.0.1:{web}/")
        data = small_flight()
        sink.open(data, scenario_resolved={}, scenario_name="s", scenario_text="",
                  scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)
        sink.flush(data, 0, data.n)
        sink.close(STATUS)
        assert _listeners(grpc)  # the server keeps the recording for the browser
        with pytest.raises(ViewerError, match=f"port {grpc}"):
            RerunSink("serve", web_port=_free_port(), grpc_port=grpc)  # taken: said clearly
    finally:
        sink.stop()
    assert not _listeners(web) and not _listeners(grpc)


def test_spawned_viewer_is_bound_to_the_address(monkeypatch) -> None:
    import rerun
    import rerun_bindings

    calls = {}
    monkeypatch.setenv("DISPLAY", ":99")
    monkeypatch.setattr(rerun_bindings, "spawn", lambda **kw: calls.update(kw))
    monkeypatch.setattr(rerun.RecordingStream, "connect_grpc",
                        lambda self, url=None, **kw: calls.update(url=url))
    RerunSink("spawn", grpc_port=9999)
    assert calls["extra_args"] == ["--bind", "127.0.0.1"]
    assert calls["url"] == "rerun+http://127.0.0.1:9999/proxy"
    RerunSink("spawn", grpc_port=9999, address="0.0.0.0")  # asked for: every interface
    assert calls["extra_args"] == ["--bind", "0.0.0.0"]
    assert calls["url"] == "rerun+http://127.0.0.1:9999/proxy"
    with pytest.raises(ViewerError, match="not an IP address"):
        RerunSink("spawn", address="example.org")


def test_a_recording_is_taken_only_when_the_flight_starts(tmp_path: Path) -> None:
    path = tmp_path / "late.rrd"
    RerunSink("save", path).close(STATUS)  # never started: nothing made
    assert not path.exists()
    path.write_text("older\n")
    with pytest.raises(ViewerError, match="already exists"):
        RerunSink("save", path, if_exists="refuse")
    sink = RerunSink("save", path, if_exists="rename")
    data = small_flight()
    sink.open(data, scenario_resolved={}, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)
    sink.flush(data, 0, data.n)
    sink.close(STATUS)
    assert sink.path == tmp_path / "late-2.rrd" and path.read_text() == "older\n"
    res = subprocess.run([rerun_cli(), "rrd", "verify", str(sink.path)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert res.returncode == 0, res.stdout + res.stderr


def test_a_disturbed_flight_shows_the_air_and_the_measured_rates(tmp_path: Path) -> None:
    """A flight in turbulence on the instruments: the air's plots and the measured rate (a
    fourth series of each rate plot) go out, and the layout has the air's tab."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import load_scenario

    path = tmp_path / "air.rrd"
    sink = RerunSink("save", path)
    flight = Flight(load_scenario("scenarios/turbulence_moderate.toml", ["duration_s=3"]),
                    sinks=[sink])
    flight.run()
    res = subprocess.run([rerun_cli(), "rrd", "verify", str(path)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert res.returncode == 0, res.stdout + res.stderr
    printed = subprocess.run([rerun_cli(), "rrd", "print", str(path)], capture_output=True,
                             text=True, timeout=120, check=False).stdout
    for entity in (bp.AIR_VELOCITY_PLOT, bp.AIR_RATES_PLOT, bp.RATE_PLOTS["q"]):
        assert entity in printed, entity
    assert sink._extent[bp.AIR_VELOCITY_PLOT][1] > 0.0  # the turbulence is in it

    def names(node) -> list[str]:
        out = [getattr(node, "name", None)]
        for child in getattr(node, "contents", None) or ():
            if not isinstance(child, str):
                out += names(child)
        return out

    assert "air" in names(bp.flight_blueprint(air=True).root_container)
    assert "air" not in names(bp.flight_blueprint().root_container)


def test_the_layout_opens_on_simulation_time_with_the_3d_view_on_the_aircraft() -> None:
    import rerun.blueprint as rrb

    blueprint = bp.flight_blueprint()
    assert blueprint.time_panel.timeline == bp.TIMELINE == "sim_time"

    def views(node) -> list:
        out = [node]
        for child in getattr(node, "contents", None) or ():
            if not isinstance(child, str):
                out += views(child)
        return out

    (view,) = [v for v in views(blueprint.root_container) if isinstance(v, rrb.Spatial3DView)]
    eye = view.properties["EyeControls3D"]
    assert eye.tracking_entity is not None and eye.position is not None
    assert str(eye.tracking_entity.as_arrow_array()[0]).strip("/") == bp.AIRCRAFT.strip("/")
