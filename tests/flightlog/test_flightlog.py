"""MCAP flight log: round trip bit for bit, truncated files, foreign files, unwritable paths, and
the writer process of the background mode (same bytes as in-process, errors, signals, a flight
process that dies)."""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from mcap.writer import Writer

from gtm_adaptive.errors import UserError
from gtm_adaptive.flightdata import STEP_CHANNELS, TUNER_FIELDS, FlightData
from gtm_adaptive.flightlog import PROFILE, FlightLogError, McapSink, read_flight
from gtm_adaptive.flightlog.format import MAGIC
from gtm_adaptive.flightlog.writer_process import RING_ROWS

RATE = 120.0
N = 3001  # 25 s at 120 Hz
BATCH = 60
T_DAMAGE = 10.0
SCENARIO_TEXT = 'name = "synthetic"\n[damage]\ntime_s = 10.0\n'
RESOLVED = {"name": "synthetic", "damage": {"time_s": 10.0, "fraction": 0.25},
            "fcc": {"rate_hz": 120, "delay_s": 0.02}}
STATUS = {"status": "completed", "t_end_s": (N - 1) / RATE, "reason": "end of scenario",
          "steps": N}


def synthetic_flight(seed: int = 0) -> FlightData:
    """A flight's worth of values: full-precision doubles over many magnitudes, some NaN."""
    rng = np.random.default_rng(seed)
    data = FlightData(N)
    data.t[:] = np.arange(N) / RATE
    for spec in STEP_CHANNELS:
        shape = data.arrays[spec.topic].shape
        data.arrays[spec.topic][:] = rng.standard_normal(shape) * 10.0 ** rng.integers(-12, 12,
                                                                                      shape)
    fcc = data.arrays["/fcc"]
    fcc[5, 0] = np.nan
    fcc[7, 1] = np.inf
    fcc[9, :] = np.nan
    fcc[11, 2] = -0.0
    fcc[13, 3] = 5e-324
    fcc[15, 4] = -1.7976931348623157e308
    data.n = N
    return data


def windows_for(seed: int = 1) -> list[tuple[str, float, dict[str, float]]]:
    rng = np.random.default_rng(seed)
    out = []
    for k in range(1, 25):
        for axis in ("p", "q"):
            rec = dict(zip(TUNER_FIELDS, rng.standard_normal(len(TUNER_FIELDS)).tolist()))
            if k == 3:
                rec["tdm_est_s"] = float("nan")
            out.append((axis, k * 1.0, rec))
    return out


def write_flight(path: Path, data: FlightData, *, close: bool = True,
                 background: bool = True) -> McapSink:
    sink = McapSink(path, background=background)
    assert sink.background == background
    sink.open(data, scenario_resolved=RESOLVED, scenario_name="synthetic",
              scenario_text=SCENARIO_TEXT, scenario_filename="scenarios/synthetic.toml",
              tuned_axes=["p", "q"], target_pm_deg=45.0)
    wins = windows_for()
    wi = 0
    for start in range(0, N, BATCH):
        stop = min(N, start + BATCH)
        t_stop = data.t[stop - 1]
        while wi < len(wins) and wins[wi][1] <= t_stop:
            axis, t, rec = wins[wi]
            sink.window(axis, t, rec)
            wi += 1
        if start <= T_DAMAGE * RATE < stop:
            sink.event(T_DAMAGE, "damage", {"fraction": 0.25, "note": np.float64(1.5)})
            sink.event(T_DAMAGE + 0.5, "saturation_start", {"surface": "aileron_left"})
        sink.flush(data, start, stop)
    sink.event(data.t[N - 1], "end_of_flight", {"nan_detail": float("nan")})
    if close:
        sink.close(STATUS)
    return sink


def _bits(a: np.ndarray) -> np.ndarray:
    """Bit patterns (the protobuf messages carry every double as its bits, NaN and inf
    too)."""
    return np.ascontiguousarray(a).view(np.int64)


@pytest.fixture(scope="module")
def flight() -> FlightData:
    return synthetic_flight()


@pytest.fixture(scope="module")
def log_path(tmp_path_factory: pytest.TempPathFactory, flight: FlightData) -> Path:
    path = tmp_path_factory.mktemp("log") / "flight.mcap"
    write_flight(path, flight)
    return path


def test_round_trip_every_step_bit_identical(log_path: Path, flight: FlightData) -> None:
    rec = read_flight(log_path)
    assert not rec.truncated
    assert rec.warnings == []
    assert rec.data.n == N
    assert np.array_equal(rec.data.t.view(np.int64), flight.t.view(np.int64))
    for spec in STEP_CHANNELS:
        got = rec.data.arrays[spec.topic]
        assert got.shape == (N, len(spec.fields))
        assert np.array_equal(_bits(got), _bits(flight.arrays[spec.topic])), spec.topic
    fcc = rec.data.arrays["/fcc"]
    assert fcc[7, 1] == np.inf and np.isnan(fcc[9]).all()
    assert np.signbit(fcc[11, 2]) and fcc[11, 2] == 0.0


def test_round_trip_windows_events_metadata(log_path: Path) -> None:
    rec = read_flight(log_path)
    wins = windows_for()
    assert set(rec.windows) == {"p", "q"}
    for axis in ("p", "q"):
        expect = [(t, r) for a, t, r in wins if a == axis]
        got = rec.windows[axis]
        assert len(got) == len(expect)
        for g, (t, r) in zip(got, expect):
            assert g["t_s"] == t
            for f in TUNER_FIELDS:
                assert np.array_equal(np.float64(g[f]), np.float64(r[f]), equal_nan=True)
    assert len(rec.data.windows["p"]) == len(rec.windows["p"])
    kinds = [(t, k) for t, k, _ in rec.events]
    assert kinds == [(T_DAMAGE, "damage"), (T_DAMAGE + 0.5, "saturation_start"),
                     ((N - 1) / RATE, "end_of_flight")]
    assert rec.events[0][2] == {"fraction": 0.25, "note": 1.5}
    assert rec.events[2][2] == {"nan_detail": None}
    assert rec.scenario_resolved == RESOLVED
    assert rec.scenario_name == "synthetic"
    assert rec.scenario_text == SCENARIO_TEXT
    assert rec.tuned_axes == ["p", "q"] and rec.target_pm_deg == 45.0
    assert rec.status == STATUS
    v = rec.metadata["versions"]
    assert {"gtm_adaptive", "jsbsim", "python", "numpy", "source_revision"} <= set(v)
    assert v["python"] == ".".join(map(str, sys.version_info[:3]))
    ch = json.loads(rec.metadata["channels"]["/aircraft"])
    assert ch["units"]["p_rad_s"] == "rad/s" and ch["units"]["altitude_ft"] == "ft"
    assert rec.metadata["flight"]["status"] == "completed"


def test_messages_are_protobuf_with_the_wall_clock_as_time_base(log_path: Path) -> None:
    """Step and tuner channels in protobuf that the ``protobuf`` library decodes with the
    file's own schema; log time = the wall-clock start + the simulation time in every
    message."""
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
    from mcap.reader import make_reader

    with open(log_path, "rb") as fh:
        reader = make_reader(fh)
        header = reader.get_header()
        summary = reader.get_summary()
        assert header.profile == PROFILE
        topics = {c.topic: c for c in summary.channels.values()}
        assert {"/aircraft", "/fcc", "/adaptive", "/tuner/p", "/tuner/q", "/events", "/tf",
                "/scene", "/log"} <= set(topics)
        for topic, c in topics.items():
            schema = summary.schemas[c.schema_id]
            if topic in ("/events", "/scenario", "/pm_target"):
                assert (c.message_encoding, schema.encoding) == ("json", "jsonschema")
            else:
                assert c.message_encoding == schema.encoding == "protobuf"
        counts = summary.statistics.channel_message_counts
        for spec in STEP_CHANNELS:
            assert counts[topics[spec.topic].id] == N
        assert summary.statistics.chunk_count >= N // (2 * BATCH)
        atts = list(reader.iter_attachments())
        assert [(a.name, a.media_type) for a in atts] == [("synthetic.toml", "application/toml")]
        base = int(next(m for m in reader.iter_metadata() if m.name == "time").metadata[
            "base_ns"])
        assert abs(base - time.time_ns()) < 3600e9  # the wall clock when the flight started
        schema = summary.schemas[topics["/fcc"].schema_id]
        pool = descriptor_pool.DescriptorPool()
        for f in descriptor_pb2.FileDescriptorSet.FromString(schema.data).file:
            pool.Add(f)
        cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(schema.name))
        assert [f.name for f in cls.DESCRIPTOR.fields] == ["t_s", *STEP_CHANNELS[1].fields]
        seen = 0
        for _, _, msg in reader.iter_messages(topics=["/fcc"]):
            d = cls.FromString(msg.data)
            assert msg.log_time == msg.publish_time == base + round(d.t_s * 1e9)
            assert msg.sequence == seen
            seen += 1
        assert seen == N


def test_double_layout_round_trip_bit_for_bit() -> None:
    from gtm_adaptive.flightlog import wire

    rng = np.random.default_rng(3)
    block = rng.standard_normal((500, 20)) * 10.0 ** rng.integers(-300, 300, (500, 20))
    block[3, 2] = np.nan
    block[4, 1] = -0.0
    block[5, 17] = -np.inf
    layout = wire.DoubleLayout([f"f{i}" for i in range(20)])  # keys of one and two bytes
    raw = layout.encode(block)
    msgs = [raw[i * layout.size:(i + 1) * layout.size] for i in range(500)]
    assert np.array_equal(layout.decode(msgs).view(np.int64), block.view(np.int64))
    with pytest.raises(ValueError, match="message 7 has"):
        layout.decode(msgs[:7] + [msgs[7][:-1]])
    with pytest.raises(ValueError, match="message 2 does not hold"):
        layout.decode(msgs[:2] + [b"\x00" + msgs[2][1:]])


def test_truncated_file_reads_whole_chunks(tmp_path: Path, log_path: Path,
                                           flight: FlightData) -> None:
    blob = log_path.read_bytes()
    size = len(blob)
    last_n = -1
    for frac in (0.12, 0.37, 0.5, 0.81, 0.97):
        cut = tmp_path / f"cut_{frac}.mcap"
        cut.write_bytes(blob[: int(size * frac)])
        rec = read_flight(cut)
        assert rec.truncated
        assert rec.warnings and str(cut) in rec.warnings[0]
        assert rec.status is None
        n = rec.data.n
        assert 0 < n < N
        assert n % BATCH == 0  # whole batches only: a chunk ends at every flush
        assert n > last_n
        last_n = n
        assert np.array_equal(rec.data.t[:n], flight.t[:n])
        for spec in STEP_CHANNELS:
            assert np.array_equal(_bits(rec.data.arrays[spec.topic]),
                                  _bits(flight.arrays[spec.topic][:n]))
        assert rec.scenario_resolved == RESOLVED  # metadata precedes the data


def test_unfinished_log_without_footer(tmp_path: Path, flight: FlightData) -> None:
    """An in-process writer killed after its last flush: every row handed over is on disk,
    and at most the last second's rows (still gathering for a chunk) are not."""
    path = tmp_path / "killed.mcap"
    sink = write_flight(path, flight, close=False, background=False)
    snapshot = tmp_path / "snapshot.mcap"
    snapshot.write_bytes(path.read_bytes())  # what a hard kill would leave
    written = sink.steps_written
    sink.close(STATUS)
    rec = read_flight(snapshot)
    assert rec.truncated and rec.status is None
    from gtm_adaptive.flightlog.sink import HANDOVER_S

    assert rec.data.n == written and 0 < N - written <= HANDOVER_S * RATE + 1
    assert "not finalised" in rec.warnings[0]


def step_message(spec, t: float, value: float = 0.0) -> bytes:
    """A valid step message of ``spec`` at ``t`` with every field ``value``."""
    return json.dumps({"t_s": t, **dict.fromkeys(spec.fields, value)}).encode()


def craft_log(path: Path, *, steps: int = 12, scenario: dict | None = None,
              messages: list | None = None, extra: list | None = None,
              flight: dict | None = None, topics: list | None = None) -> Path:
    """A log in this package's profile, written with the mcap library's own writer.

    ``messages`` replaces the step messages ``(topic, sequence, data)`` (default: ``steps``
    valid steps on every step channel); ``extra`` adds ``(topic, data)`` messages; ``flight``
    is the status record (default: completed after ``steps`` steps); ``topics`` adds channels.
    """
    scenario = scenario if scenario is not None else {
        "name": "crafted", "resolved_json": json.dumps(RESOLVED), "filename": "crafted.toml",
        "tuned_axes": '["q"]', "target_pm_deg": "45.0"}
    if messages is None:
        messages = [(spec.topic, k, step_message(spec, k / RATE))
                    for k in range(steps) for spec in STEP_CHANNELS]
    if flight is None:
        flight = {"status_json": json.dumps({"status": "completed", "reason": "",
                                             "t_end_s": (steps - 1) / RATE, "steps": steps})}
    with open(path, "wb") as fh:
        w = Writer(fh)
        w.start(profile=PROFILE, library="crafted")
        ids = {}
        for topic in [*(s.topic for s in STEP_CHANNELS), "/tuner/q", "/events", *(topics or [])]:
            sid = w.register_schema(topic, "jsonschema", b"{}")
            ids.setdefault(topic, []).append(w.register_channel(topic, "json", sid))
        w.add_metadata("scenario", scenario)
        for topic, seq, data in messages:
            t = int(seq * 1e9 / RATE)
            w.add_message(ids[topic][0], log_time=t, data=data, publish_time=t, sequence=seq)
        for topic, data in extra or []:
            w.add_message(ids[topic][-1], log_time=0, data=data, publish_time=0)
        if flight:
            w.add_metadata("flight", flight)
        w.finish()
    return path


def test_rows_aligned_across_channels_when_cut_mid_channel(tmp_path: Path) -> None:
    # one more step on the first channel only, as if the others were lost
    msgs = [(spec.topic, k, step_message(spec, k / RATE))
            for k in range(100) for spec in STEP_CHANNELS]
    msgs.append((STEP_CHANNELS[0].topic, 100, step_message(STEP_CHANNELS[0], 100 / RATE)))
    rec = read_flight(craft_log(tmp_path / "uneven.mcap", messages=msgs,
                                flight={"status_json": '{"status": "completed", "steps": 100}'}))
    assert rec.data.n == 100
    assert any("kept the 100 steps common to all" in w for w in rec.warnings)


def test_not_mcap_and_missing_file(tmp_path: Path) -> None:
    junk = tmp_path / "junk.mcap"
    junk.write_text("this is not a flight log\n")
    with pytest.raises(FlightLogError, match=r"junk\.mcap is not an MCAP file"):
        read_flight(junk)
    with pytest.raises(FlightLogError, match="does not exist"):
        read_flight(tmp_path / "missing.mcap")
    assert issubclass(FlightLogError, UserError)


def test_foreign_mcap_refused(tmp_path: Path) -> None:
    path = tmp_path / "foreign.mcap"
    with open(path, "wb") as fh:
        w = Writer(fh)
        w.start(profile="ros1", library="someone else")
        sid = w.register_schema("x", "jsonschema", b"{}")
        cid = w.register_channel("/x", "json", sid)
        w.add_message(cid, 0, b"{}", 0)
        w.finish()
    with pytest.raises(FlightLogError, match=r"foreign\.mcap was not written by gtm-adaptive"):
        read_flight(path)


def test_unwritable_paths_refused(tmp_path: Path) -> None:
    with pytest.raises(FlightLogError, match="it is a directory"):
        McapSink(tmp_path)
    nested = tmp_path / "a" / "b" / "flight.mcap"
    sink = McapSink(nested)  # missing folders are created
    sink.close()
    assert nested.parent.is_dir() and not nested.exists()  # never opened: no empty file
    if os.geteuid() != 0:  # root may write anywhere
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(0o500)
        with pytest.raises(FlightLogError, match="permission denied"):
            McapSink(locked / "f.mcap")
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(FlightLogError, match="cannot create its folder"):
        McapSink(blocker / "f.mcap")


def test_close_is_idempotent_and_safe_after_error(tmp_path: Path, flight: FlightData) -> None:
    path = tmp_path / "err.mcap"
    with pytest.raises(RuntimeError), McapSink(path) as sink:
        sink.open(flight, scenario_resolved=RESOLVED, scenario_name="s",
                  scenario_text="", scenario_filename="s.toml", tuned_axes=["p"],
                  target_pm_deg=45.0)
        sink.flush(flight, 0, 240)
        raise RuntimeError("boom")
    sink.close(STATUS)  # second close: no effect, no error
    rec = read_flight(path)
    assert not rec.truncated and rec.data.n == 240
    assert rec.status["status"] == "interrupted"


def test_long_batch_cut_into_chunks_of_one_second(tmp_path: Path, flight: FlightData) -> None:
    from mcap.reader import make_reader

    path = tmp_path / "long.mcap"
    sink = McapSink(path)
    sink.open(flight, scenario_resolved=RESOLVED, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)
    sink.flush(flight, 0, N)  # 25 s in one batch
    sink.close(STATUS)
    with open(path, "rb") as fh:
        summary = make_reader(fh).get_summary()
    spans = [(ci.message_end_time - ci.message_start_time) / 1e9 for ci in summary.chunk_indexes]
    assert len(spans) >= 25
    assert max(spans) <= 1.0


def rerun_cli() -> str:
    exe = Path(sys.executable).parent / "rerun"
    assert exe.exists(), f"the rerun command is expected beside {sys.executable}"
    return str(exe)


def rerun_env(tmp: Path) -> dict[str, str]:
    """Environment for the rerun command with analytics off, in a private config folder."""
    env = {**os.environ, "XDG_CONFIG_HOME": str(tmp / "config")}
    subprocess.run([rerun_cli(), "analytics", "disable"], env=env, capture_output=True,
                   timeout=60, check=True)
    return env


def test_rerun_mcap_check_accepts_the_log(tmp_path: Path, log_path: Path) -> None:
    env = rerun_env(tmp_path)
    res = subprocess.run([rerun_cli(), "mcap", "check", str(log_path)], env=env,
                         capture_output=True, text=True, timeout=120, check=False)
    assert res.returncode == 0, res.stdout + res.stderr


# -- background mode: the writer process ------------------------------------------------------

def open_sink(path: Path, data: FlightData, **kw) -> McapSink:
    sink = McapSink(path, **kw)
    sink.open(data, scenario_resolved=RESOLVED, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=["p"], target_pm_deg=45.0)
    return sink


def wait_for_footer(path: Path, timeout_s: float = 60.0) -> None:
    """Wait until the file ends with the MCAP magic (its writer has finished it)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.exists() and path.stat().st_size > 16:
            with open(path, "rb") as fh:
                fh.seek(-len(MAGIC), os.SEEK_END)
                if fh.read() == MAGIC:
                    return
        time.sleep(0.05)
    pytest.fail(f"{path} was not finished within {timeout_s} s")


@pytest.mark.slow
def test_background_and_in_process_modes_write_the_same_bytes(
        tmp_path: Path, flight: FlightData, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(time, "time_ns", lambda: 1_700_000_000_000_000_000)  # attachment time
    a, b = tmp_path / "process.mcap", tmp_path / "inline.mcap"
    write_flight(a, flight, background=True)
    write_flight(b, flight, background=False)
    assert a.read_bytes() == b.read_bytes()
    # with one long batch cut into one-second chunks
    for bg, name in ((True, "p2.mcap"), (False, "i2.mcap")):
        sink = open_sink(tmp_path / name, flight, background=bg)
        sink.window("p", 3.0, dict.fromkeys(TUNER_FIELDS, 0.5))
        sink.event(2.0, "damage", {"severity": 0.25})
        sink.flush(flight, 0, 900)
        sink.flush(flight, 900, 1000)
        sink.close(STATUS)
    assert (tmp_path / "p2.mcap").read_bytes() == (tmp_path / "i2.mcap").read_bytes()


def test_without_a_writer_process_the_sink_writes_in_process(
        tmp_path: Path, flight: FlightData, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sys, "executable", str(tmp_path / "no-such-python"))
    sink = open_sink(tmp_path / "fallback.mcap", flight)
    assert not sink.background and sink.wait_until_ready() == 0.0
    sink.flush(flight, 0, 120)
    sink.close(STATUS)
    rec = read_flight(tmp_path / "fallback.mcap")
    assert rec.data.n == 120 and rec.status == STATUS


def test_background_checks_arguments_in_the_flight(tmp_path: Path, flight: FlightData) -> None:
    sink = open_sink(tmp_path / "args.mcap", flight)
    with pytest.raises(ValueError, match="not a tuned axis"):
        sink.window("r", 1.0, dict.fromkeys(TUNER_FIELDS, 0.0))
    with pytest.raises(ValueError, match="unknown event kind"):
        sink.event(1.0, "explosion", {})
    sink.close(STATUS)
    assert read_flight(tmp_path / "args.mcap").status == STATUS


def test_writer_error_is_raised_in_the_flight(tmp_path: Path, flight: FlightData) -> None:
    """A writer that cannot write (here: a file size limit, like a full disk) makes the next
    flush or the close raise a FlightLogError naming the file, once."""
    path = tmp_path / "full.mcap"
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    # a limit above the ring (sized in the flight), below the log; inherited by the writer
    resource.setrlimit(resource.RLIMIT_FSIZE, (1_000_000, hard))
    try:
        sink = McapSink(path)
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
    assert sink.background
    sink.open(flight, scenario_resolved=RESOLVED, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)
    with pytest.raises(FlightLogError, match=r"full\.mcap: File too large"):
        for start in range(0, N, BATCH):
            sink.flush(flight, start, min(N, start + BATCH))
        sink.close(STATUS)
    sink.flush(flight, 0, BATCH)  # reported once: the sink ignores further rows
    sink.close(STATUS)
    assert sink._proc.proc.returncode == 0  # the writer let the file go and exited


def test_writer_that_dies_is_reported(tmp_path: Path, flight: FlightData) -> None:
    sink = open_sink(tmp_path / "dead.mcap", flight)
    sink.flush(flight, 0, BATCH)
    sink.wait_until_ready()
    os.kill(sink._proc.pid, signal.SIGKILL)
    sink._proc.proc.wait(timeout=30)
    with pytest.raises(FlightLogError, match="ended unexpectedly"):
        sink.flush(flight, BATCH, 2 * BATCH)
        sink.close(STATUS)


def test_writer_ignores_sigint_and_sigterm(tmp_path: Path, flight: FlightData) -> None:
    """Ctrl-C reaches the whole process group: the writer keeps writing until the flight
    closes it, also when the signal comes while it is starting."""
    path = tmp_path / "signals.mcap"
    sink = McapSink(path)
    pid = sink._proc.pid
    os.kill(pid, signal.SIGINT)  # before it is ready: the signals are held until ignored
    sink.open(flight, scenario_resolved=RESOLVED, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)
    sink.flush(flight, 0, 600)
    sink.wait_until_ready()
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGINT):
        os.kill(pid, sig)
    sink.flush(flight, 600, N)
    sink.close(STATUS)
    assert sink._proc.proc.returncode == 0
    rec = read_flight(path)
    assert rec.status == STATUS and rec.data.n == N
    assert np.array_equal(_bits(rec.data.arrays["/fcc"]), _bits(flight.arrays["/fcc"]))


def test_flush_waits_when_the_ring_is_full(tmp_path: Path, flight: FlightData) -> None:
    """A writer that falls behind holds the flight back: never more than the ring is
    outstanding, and nothing is lost."""
    path = tmp_path / "slow.mcap"
    sink = open_sink(path, flight)
    proc = sink._proc
    sink.wait_until_ready()
    os.kill(proc.pid, signal.SIGSTOP)  # a writer that makes no progress (a stalled disk)
    try:
        def fly() -> None:
            for start in range(0, N, BATCH):
                sink.flush(flight, start, min(N, start + BATCH))

        flyer = threading.Thread(target=fly)
        flyer.start()
        deadline = time.monotonic() + 30
        while proc._pos - proc._freed + BATCH <= RING_ROWS and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.2)
        assert flyer.is_alive()  # N rows do not fit: the flush waits for the writer
        assert proc._pos - proc._freed <= RING_ROWS
    finally:
        os.kill(proc.pid, signal.SIGCONT)
    flyer.join(timeout=60)
    assert not flyer.is_alive()
    sink.close(STATUS)
    rec = read_flight(path)
    assert rec.data.n == N and rec.status == STATUS


PARENT_DIES = textwrap.dedent("""
    import os, signal, sys
    import numpy as np
    from gtm_adaptive.flightdata import FlightData
    from gtm_adaptive.flightlog import McapSink

    data = FlightData(1200)
    data.t[:] = np.arange(1200) / 120.0
    rng = np.random.default_rng(7)
    for a in data.arrays.values():
        a[:] = rng.standard_normal(a.shape)
    data.n = 1200
    sink = McapSink(sys.argv[1])
    sink.open(data, scenario_resolved={"name": "x"}, scenario_name="x", scenario_text="",
              scenario_filename="x.toml", tuned_axes=[], target_pm_deg=None)
    sink.event(1.0, "damage", {"severity": 0.25})
    for start in range(0, 600, 60):
        sink.flush(data, start, start + 60)
    os.kill(os.getpid(), signal.SIGKILL)  # dies without closing its sink
""")


def test_flight_process_death_leaves_a_finished_file(tmp_path: Path) -> None:
    """The flight's process killed (SIGKILL): the writer writes every row it was handed and
    finishes the file without the flight's status."""
    path = tmp_path / "orphan.mcap"
    run = subprocess.run([sys.executable, "-c", PARENT_DIES, str(path)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert run.returncode == -signal.SIGKILL, run.stderr
    wait_for_footer(path)
    rec = read_flight(path)
    assert not rec.truncated and rec.status is None
    assert any("no flight status record" in w for w in rec.warnings)
    assert rec.data.n == 600
    rng = np.random.default_rng(7)
    for spec in STEP_CHANNELS:
        want = rng.standard_normal((1200, len(spec.fields)))
        assert np.array_equal(rec.data.arrays[spec.topic], want[:600])
    assert [k for _, k, _ in rec.events] == ["damage"]
