"""What the flight log promises, each promise against the defect that broke it: no log is
overwritten or shared, nothing is touched before the flight starts, every step is in the log
exactly once, every scenario that validates reads back, the reader says what it lost, refuses
files that do not follow the format, and never fails otherwise (a fuzzer of byte mutations)."""

from __future__ import annotations

import ast
import json
import math
import os
import resource
import signal
import stat
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gtm_adaptive.cli import main
from gtm_adaptive.flightdata import STEP_CHANNELS, TUNER_FIELDS, FlightData
from gtm_adaptive.flightlog import FlightLogError, McapSink, read_flight
from gtm_adaptive.flightlog.format import NONFINITE_SUFFIX
from gtm_adaptive.flightlog.writer_process import WriterProcess
from gtm_adaptive.paths import scenarios_dir

sys.path.insert(0, str(Path(__file__).parent))
from test_flightlog import RATE, craft_log, step_message, synthetic_flight

DAMAGED = scenarios_dir() / "damaged_metrics_driven.toml"
STATUS = {"status": "completed", "t_end_s": 1.0, "reason": "", "steps": 240}


def small_flight(n: int = 240) -> FlightData:
    data = synthetic_flight(seed=11)
    small = FlightData(n)
    small.t[:] = data.t[:n]
    for topic, arr in data.arrays.items():
        small.arrays[topic][:] = arr[:n]
    small.n = n
    return small


def open_sink(path: Path, data: FlightData, resolved=None, **kw) -> McapSink:
    sink = McapSink(path, **kw)
    sink.open(data, scenario_resolved=resolved or {"name": "s"}, scenario_name="s",
              scenario_text="name = 's'\n", scenario_filename="s.toml", tuned_axes=["q"],
              target_pm_deg=45.0)
    return sink


def fly_into(path: Path, data: FlightData, **kw) -> None:
    sink = open_sink(path, data, **kw)
    for a in range(0, data.n, 60):
        sink.flush(data, a, min(data.n, a + 60))
    sink.close(STATUS | {"steps": data.n})


def same_rows(rec, data: FlightData) -> bool:
    n = data.n
    if rec.data.n != n:
        return False
    return all(np.array_equal(np.where(np.isfinite(rec.data.arrays[t]), rec.data.arrays[t], 0),
                              np.where(np.isfinite(a[:n]), a[:n], 0))
               for t, a in data.arrays.items())


# -- a log is claimed when the flight starts, atomically -------------------------------------

@pytest.mark.parametrize("background", [True, False])
def test_nothing_is_touched_before_the_flight_starts(tmp_path: Path, background: bool) -> None:
    """`fly --mcap keep.txt` on a flight that fails before flying truncated keep.txt at once
    and its writer process deleted it: creating and closing a sink touches nothing."""
    keep = tmp_path / "keep.txt"
    keep.write_text("precious\n")
    sink = McapSink(keep, if_exists="replace", background=background)
    assert keep.read_text() == "precious\n"
    sink.close({"status": "interrupted", "reason": "trim failed", "t_end_s": 0.0, "steps": 0})
    assert keep.read_text() == "precious\n"
    if background:
        assert sink._proc is None or sink._proc.proc.returncode == 0
    new = tmp_path / "new.mcap"
    McapSink(new, background=background).close()
    assert not new.exists()
    with pytest.raises(FlightLogError, match=r"keep\.txt already exists.*--force"):
        McapSink(keep, if_exists="refuse", hint="pass --force to replace it")
    assert keep.read_text() == "precious\n"


def test_a_file_that_appears_before_the_start_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "late.mcap"
    sink = McapSink(path, if_exists="refuse")
    path.write_text("someone else's\n")
    with pytest.raises(FlightLogError, match="already exists"):
        open_sink_existing(sink, small_flight())
    sink.close()
    assert path.read_text() == "someone else's\n"


def open_sink_existing(sink: McapSink, data: FlightData) -> None:
    sink.open(data, scenario_resolved={}, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)


@pytest.mark.parametrize("mode, refusal", [("refuse", "already exists"),
                                           ("replace", "another flight is writing it")])
def test_two_flights_never_share_a_log(tmp_path: Path, mode: str, refusal: str) -> None:
    """Two flights given the same --mcap both exited 0 and the file held one flight, or was
    damaged: the second is refused while the first writes, and the first log is whole."""
    data = small_flight()
    path = tmp_path / "same.mcap"
    first, second = McapSink(path, if_exists=mode), McapSink(path, if_exists=mode)
    open_sink_existing(first, data)  # both were checked before either started
    with pytest.raises(FlightLogError, match=refusal):
        open_sink_existing(second, data)
    second.close()
    for a in range(0, data.n, 60):
        first.flush(data, a, a + 60)
    first.close(STATUS)
    rec = read_flight(path)
    assert not rec.truncated and same_rows(rec, data)


@pytest.mark.slow
def test_default_logs_take_the_next_free_name(tmp_path: Path) -> None:
    """The default name had one-second resolution and nothing claimed it: flights started
    together wrote one file. Each takes its own name now."""
    data = small_flight()
    path = tmp_path / "flight-20260101-120000.mcap"
    sinks = [open_sink(path, data, if_exists="rename") for _ in range(3)]
    assert [s.path.name for s in sinks] == ["flight-20260101-120000.mcap",
                                            "flight-20260101-120000-2.mcap",
                                            "flight-20260101-120000-3.mcap"]
    for s in sinks:
        for a in range(0, data.n, 60):
            s.flush(data, a, a + 60)
        s.close(STATUS)
    for s in sinks:
        assert same_rows(read_flight(s.path), data)


def test_devices_pipes_and_folders_are_never_written(tmp_path: Path) -> None:
    for mode in ("replace", "refuse"):
        with pytest.raises(FlightLogError, match="not a regular file"):
            McapSink("/dev/null", if_exists=mode)
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(FlightLogError, match="not a regular file"):
        McapSink(fifo, if_exists="replace")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    with pytest.raises(FlightLogError, match="is a directory"):
        McapSink(tmp_path, if_exists="replace")


def test_a_start_that_cannot_be_written_leaves_no_file(tmp_path: Path) -> None:
    path = tmp_path / "full.mcap"
    sink = McapSink(path, background=False)
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    resource.setrlimit(resource.RLIMIT_FSIZE, (200, hard))  # a disk that is full at once
    try:
        with pytest.raises(FlightLogError, match=r"full\.mcap: File too large"):
            open_sink_existing(sink, small_flight())
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
    sink.close(STATUS)
    assert not path.exists()


@pytest.mark.parametrize("bad", ["x" * 300 + ".mcap", "a\x00b.mcap"])
def test_paths_the_system_refuses_are_clear_errors(tmp_path: Path, bad: str) -> None:
    with pytest.raises(FlightLogError, match="too long|NUL"):
        McapSink(tmp_path / bad)


# -- every step flown is in the log exactly once ---------------------------------------------

@pytest.mark.parametrize("background", [True, False])
def test_rows_handed_over_twice_are_written_once(tmp_path: Path, background: bool) -> None:
    data = small_flight()
    path = tmp_path / "twice.mcap"
    sink = open_sink(path, data, background=background)
    for a, b in ((0, 120), (60, 180), (0, 180), (180, 240), (200, 240)):
        sink.flush(data, a, b)
    sink.close(STATUS)
    rec = read_flight(path)
    assert rec.warnings == [] and not rec.truncated and same_rows(rec, data)


def test_a_signal_during_a_hand_over_leaves_every_step_once(tmp_path: Path,
                                                            monkeypatch) -> None:
    """SIGTERM between a batch's hand-over and the flight's bookkeeping wrote the batch twice
    (2 of 94 runs); replay then kept 59 steps fewer than were flown. The signal is sent at
    exactly that moment here, from inside the hand-over."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import load_scenario

    real_post = WriterProcess.post
    sent = []

    def post_then_signal(self, msg):
        ok = real_post(self, msg)
        if msg[0] == "rows" and msg[2] >= 240 and not sent:
            sent.append(msg[2])
            os.kill(os.getpid(), signal.SIGINT)
        return ok

    monkeypatch.setattr(WriterProcess, "post", post_then_signal)
    path = tmp_path / "signal.mcap"
    flight = Flight(load_scenario(DAMAGED, ["duration_s=4"]), sinks=[McapSink(path)])
    with pytest.raises(KeyboardInterrupt):
        flight.run()
    assert sent and flight.status.status == "interrupted"
    rec = read_flight(path)
    assert rec.warnings == [] and not rec.truncated
    assert rec.data.n == flight.status.steps == flight.data.n
    assert np.array_equal(rec.data.t, flight.data.t[: flight.data.n])


_SIGNAL_AT_START = """
import signal, sys, threading, time
from pathlib import Path

import numpy as np

from gtm_adaptive.flightdata import STEP_CHANNELS, FlightData
from gtm_adaptive.flightlog import McapSink, read_flight
from gtm_adaptive.flightlog.writer_process import WriterProcess

data = FlightData(240)
data.t[:] = np.arange(240) / 120.0
for spec in STEP_CHANNELS:
    data.arrays[spec.topic][:] = 0.0
data.n = 240
helper = threading.Thread(target=time.sleep, args=(60,), daemon=True)
helper.start()
real_post = WriterProcess.post


def post_then_signal(self, msg):
    ok = real_post(self, msg)
    if msg[0] == "open":
        signal.pthread_kill(helper.ident, signal.SIGINT)
        time.sleep(0.05)  # room for Python to run the handler here, if it may
    return ok


WriterProcess.post = post_then_signal
path = Path(sys.argv[1])
sink = McapSink(path)
try:
    sink.open(data, scenario_resolved={}, scenario_name="s", scenario_text="",
              scenario_filename="s.toml", tuned_axes=[], target_pm_deg=None)
    time.sleep(5.0)  # a signal late on a busy machine still lands inside the try
    print("no interrupt")
except KeyboardInterrupt:
    print("interrupted")
sink.close({"status": "interrupted", "reason": "", "t_end_s": 0.0, "steps": 0})
rec = read_flight(path)
print(rec.data.n, rec.status["status"], len(rec.warnings))
"""


def test_a_signal_reaching_another_thread_cannot_cut_the_start_in_two(tmp_path: Path) -> None:
    """SIGTERM right after the log was taken left an empty file: the signal reached another
    thread (blocking it in this one is not enough), so Python raised KeyboardInterrupt between
    the `open` message and the file's descriptor, and the writer never got the file. (In a
    process of its own, so that the interrupt cannot reach the test run.)"""
    import subprocess

    script = tmp_path / "signal_at_start.py"
    script.write_text(_SIGNAL_AT_START)
    run = subprocess.run([sys.executable, str(script), str(tmp_path / "start.mcap")],
                         capture_output=True, text=True, timeout=120, check=False)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split("\n")[:2] == ["interrupted", "0 interrupted 0"], run.stdout


def test_steps_written_twice_by_the_earlier_writer_read_once(tmp_path: Path) -> None:
    msgs = [(spec.topic, k, step_message(spec, k / RATE, k)) for k in range(120)
            for spec in STEP_CHANNELS]
    msgs += [(spec.topic, k, step_message(spec, k / RATE, k)) for k in range(60, 120)
             for spec in STEP_CHANNELS]  # the last batch once more, as the old writer did
    rec = read_flight(craft_log(tmp_path / "dup.mcap", messages=msgs, flight={
        "status_json": json.dumps({"status": "interrupted", "steps": 120})}))
    assert rec.data.n == 120 and not rec.truncated
    assert np.array_equal(rec.data.arrays["/fcc"][:, 0], np.arange(120.0))
    assert any("written twice" in w for w in rec.warnings)
    msgs[-1] = (STEP_CHANNELS[-1].topic, 119, step_message(STEP_CHANNELS[-1], 119 / RATE, 7))
    with pytest.raises(FlightLogError, match="written twice with different values"):
        read_flight(craft_log(tmp_path / "clash.mcap", messages=msgs))


# -- every scenario that validates reads back ------------------------------------------------

def test_non_finite_scenario_values_read_back(tmp_path: Path) -> None:
    """A scenario with `adaptation.weight_limit = inf` went into the log as null, and replay
    failed (cannot write NoneType as TOML)."""
    data = small_flight(60)
    resolved = {"name": "s", "adaptation": {"weight_limit": math.inf, "gamma": [1.0, 2.0]},
                "commands": {"q": [{"kind": "step", "start_s": math.inf,
                                    "duration_s": -math.inf}]}}
    fly_into(tmp_path / "inf.mcap", data, resolved=resolved)
    rec = read_flight(tmp_path / "inf.mcap")
    assert rec.scenario_resolved == resolved and rec.warnings == []
    assert "resolved_json" + NONFINITE_SUFFIX in rec.metadata["scenario"]
    fly_into(tmp_path / "finite.mcap", data, resolved={"name": "s", "delay_s": 0.1})
    assert "resolved_json" + NONFINITE_SUFFIX not in read_flight(
        tmp_path / "finite.mcap").metadata["scenario"]  # finite scenarios: the same bytes


def test_a_null_of_an_earlier_log_reads_as_inf(tmp_path: Path) -> None:
    resolved = {"name": "old", "adaptation": {"weight_limit": None}}
    rec = read_flight(craft_log(tmp_path / "old.mcap", scenario={
        "name": "old", "resolved_json": json.dumps(resolved), "tuned_axes": "[]",
        "target_pm_deg": "null"}))
    assert rec.scenario_resolved["adaptation"]["weight_limit"] == math.inf
    assert any("adaptation.weight_limit" in w and "read as inf" in w for w in rec.warnings)


# -- the reader says what it lost --------------------------------------------------------------

@pytest.fixture(scope="module")
def real_log(tmp_path_factory) -> Path:
    """A real flight's log: 3 s, 361 steps in 7 chunks, damage, tuner windows, events."""
    from gtm_adaptive.flight import Flight
    from gtm_adaptive.scenario import load_scenario

    path = tmp_path_factory.mktemp("real") / "real.mcap"
    Flight(load_scenario(DAMAGED, ["duration_s=3"]), sinks=[McapSink(path)]).run()
    return path


def chunk_offsets(path: Path) -> list[int]:
    from mcap.reader import make_reader

    with open(path, "rb") as fh:
        return [c.chunk_start_offset for c in make_reader(fh).get_summary().chunk_indexes]


def flipped(path: Path, out: Path, offset: int, value: int | None = None) -> Path:
    blob = bytearray(path.read_bytes())
    blob[offset] = value if value is not None else blob[offset] ^ 0xFF
    out.write_bytes(bytes(blob))
    return out


@pytest.mark.parametrize("which", [0, 3])
def test_a_flipped_chunk_opcode_is_reported(tmp_path: Path, real_log: Path, which: int) -> None:
    """Flipping the first chunk's opcode gave 0 steps, exit 0 and no warning; flipping a later
    one dropped the rest of the flight with truncated: false."""
    offset = chunk_offsets(real_log)[which]
    rec = read_flight(flipped(real_log, tmp_path / "f.mcap", offset, 0x7F))
    assert rec.truncated and rec.steps_expected == 361
    assert rec.data.n < 361
    assert any(f"{361 - rec.data.n} steps are lost" in w for w in rec.warnings)
    assert any("statistics count" in w for w in rec.warnings)


def test_a_damaged_chunk_is_skipped_and_the_rest_read(tmp_path: Path, real_log: Path) -> None:
    offsets = chunk_offsets(real_log)
    rec = read_flight(flipped(real_log, tmp_path / "d.mcap", (offsets[2] + offsets[3]) // 2))
    assert rec.truncated and 0 < rec.data.n < 361
    assert any("damaged chunk was skipped" in w for w in rec.warnings)
    assert rec.status["status"] == "completed"  # read on after the damage


def test_replay_of_a_damaged_log_warns_and_says_truncated(tmp_path: Path, real_log: Path,
                                                          capsys) -> None:
    bad = flipped(real_log, tmp_path / "r.mcap", chunk_offsets(real_log)[0], 0x7F)
    assert main(["replay", str(bad), "--json"]) == 0
    out = capsys.readouterr()
    summary = json.loads(out.out)
    assert summary["truncated"] is True and summary["steps_expected"] == 361
    assert "warning" in out.err and "steps are lost" in out.err


# -- crafted files are refused with the file and the reason ---------------------------------

def defaults_resolved() -> str:
    from gtm_adaptive.scenario import parse_scenario

    return json.dumps(parse_scenario("").resolved())


def _scenario(**changes) -> dict:
    base = {"name": "crafted", "resolved_json": "{}", "filename": "c.toml",
            "tuned_axes": '["q"]', "target_pm_deg": "45.0"}
    return base | changes


FCC0 = STEP_CHANNELS[1]
CRAFTED = {
    "resolved_json is not JSON": ({"scenario": _scenario(resolved_json="{oops")},
                                  "resolved_json is not valid JSON"),
    "resolved_json is a list": ({"scenario": _scenario(resolved_json="[1, 2]")},
                                "not a JSON object"),
    "deeply nested resolved_json": ({"scenario": _scenario(resolved_json="[" * 100_000)},
                                    "not valid JSON"),
    "bad non-finite list": ({"scenario": _scenario(**{
        "resolved_json": "{}", "resolved_json" + NONFINITE_SUFFIX: '[[["x"], "inf"]]'})},
        "is not a null of resolved_json"),
    "tuned axes unknown": ({"scenario": _scenario(tuned_axes='["w"]')}, "tuned axes"),
    "tuned axes not a list": ({"scenario": _scenario(tuned_axes='"q"')}, "tuned axes"),
    "target not a number": ({"scenario": _scenario(target_pm_deg='"high"')},
                            "phase-margin target"),
    "step message not JSON": ({"messages": [(FCC0.topic, 0, b"\x00\xff")]}, "is not JSON"),
    "step message a list": ({"messages": [(FCC0.topic, 0, b"[1, 2]")]}, "not a JSON object"),
    "step message without a field": ({"messages": [(FCC0.topic, 0, b'{"t_s": 0}')]},
                                     "has no"),
    "step value a string": ({"messages": [(FCC0.topic, 0, step_message(FCC0, 0.0).replace(
        b'"t_s": 0.0', b'"t_s": "zero"'))]}, "not a number"),
    "step value beyond a double": ({"messages": [(FCC0.topic, 0, step_message(FCC0, 0.0).replace(
        b'"t_s": 0.0', b'"t_s": 1' + b"0" * 400))]}, "is not JSON|range of a double"),
    "event without kind": ({"extra": [("/events", b'{"t_s": 1.0, "detail": {}}')]},
                           "has no kind"),
    "event detail a list": ({"extra": [("/events", (b'{"t_s": 1.0, "kind": "damage", '
                                                   b'"detail": [1]}'))]}, "is not an object"),
    "event time a string": ({"extra": [("/events", b'{"t_s": "soon", "kind": "damage"}')]},
                            "not a number"),
    "event not JSON": ({"extra": [("/events", b"damage!")]}, "is not JSON"),
    "tuner window not JSON": ({"extra": [("/tuner/q", b"{")]}, "is not JSON"),
    "tuner window value a list": ({"extra": [("/tuner/q", json.dumps(
        {"t_s": 1.0, "alpha0": [1]}).encode())]}, "not a number"),
    "tuner of no axis": ({"topics": ["/tuner/"], "extra": [("/tuner/", b"{}")]},
                         "not of an axis"),
    "two channels for one step topic": ({"topics": [FCC0.topic]}, "carry /fcc"),
    "status not an object": ({"flight": {"status_json": "[]"}}, "status record"),
    "status steps negative": ({"flight": {"status_json": '{"status": "completed", '
                                                         '"steps": -5}'}}, "whole number"),
    "status not text": ({"flight": {"status_json": '{"status": 3}'}}, "not text"),
}


@pytest.mark.parametrize("case", sorted(CRAFTED))
def test_crafted_logs_are_refused_with_the_file_and_the_reason(tmp_path: Path, case: str,
                                                               capsys) -> None:
    kwargs, needle = CRAFTED[case]
    path = craft_log(tmp_path / "crafted.mcap", **kwargs)
    with pytest.raises(FlightLogError, match=needle) as info:
        read_flight(path)
    assert str(path) in str(info.value)
    assert main(["replay", str(path)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "Traceback" not in err


def test_a_crafted_scenario_that_cannot_be_rebuilt_is_refused(tmp_path: Path, capsys) -> None:
    bad = json.loads(defaults_resolved())
    bad["trim"] = {"altitude_ft": {"nested": [1, {"x": True}]}}
    path = craft_log(tmp_path / "sc.mcap", scenario=_scenario(resolved_json=json.dumps(bad)))
    assert main(["replay", str(path)]) == 2
    err = capsys.readouterr().err
    assert "recorded scenario" in err and "Traceback" not in err


def test_a_valid_crafted_log_replays(tmp_path: Path, capsys) -> None:
    """The crafting itself is sound: with a valid scenario the same file replays."""
    path = craft_log(tmp_path / "ok.mcap", scenario=_scenario(resolved_json=defaults_resolved()))
    assert main(["replay", str(path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] == 12


# -- the fuzzer: any mutation of a real log reads, with a warning when steps are lost, or is
#    refused with the project's own error ---------------------------------------------------

# where: anywhere, or in the first 3 kB (header, schemas, channels, metadata) or the last 6 kB
# (the last chunk, the flight record, the summary, the footer), counted from the end when < 0
places = st.one_of(st.integers(0, 10**9), st.integers(0, 3000), st.integers(-6000, -1))
mutations = st.lists(
    st.one_of(
        st.tuples(st.just("flip"), places, st.integers(1, 255)),
        st.tuples(st.just("set"), places, st.integers(0, 255)),
        st.tuples(st.just("cut"), places, st.just(0)),
        st.tuples(st.just("drop"), places, st.integers(1, 64)),
        st.tuples(st.just("insert"), places, st.integers(0, 255)),
    ), min_size=1, max_size=4)


def mutate(blob: bytes, ops) -> bytes:
    b = bytearray(blob)
    for op, where, arg in ops:
        if not b:
            break
        i = (len(b) + where) % len(b) if where < 0 else where % len(b)
        if op == "flip":
            b[i] ^= arg
        elif op == "set":
            b[i] = arg
        elif op == "cut":
            del b[i:]
        elif op == "drop":
            del b[i:i + arg]
        else:
            b[i:i] = bytes([arg])
    return bytes(b)


@pytest.mark.slow
@settings(max_examples=200, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture,
                                 HealthCheck.too_slow])
@given(ops=mutations)
def test_fuzzed_logs_read_with_a_warning_or_are_refused(tmp_path: Path, real_log: Path,
                                                        ops) -> None:
    from gtm_adaptive.commands.replay import recorded_scenario
    from gtm_adaptive.errors import UserError
    from gtm_adaptive.summary import summarize

    path = tmp_path / "fuzz.mcap"
    path.write_bytes(mutate(real_log.read_bytes(), ops))
    try:
        rec = read_flight(path)
    except FlightLogError as exc:
        assert str(path) in str(exc) or path.name in str(exc)
        return
    if rec.data.n < 361:
        assert rec.warnings, f"{361 - rec.data.n} steps lost without a warning ({ops})"
        assert rec.truncated
    summarize(rec.data, rec.status or {"status": "unfinished"}, None, 1 / RATE)
    for rows in rec.windows.values():
        assert all(set(r) == {"t_s", *TUNER_FIELDS} for r in rows)
    try:
        recorded_scenario(rec)
    except UserError:
        pass


# -- the package's imports run one way ------------------------------------------------------

FLIGHTLOG = Path(__file__).resolve().parents[2] / "src" / "gtm_adaptive" / "flightlog"
LAYERS = ["wire", "frames", "foxglove_schemas", "format", "air", "surfaces", "encoding", "chunks",
          "writer_process", "sink", "foxglove_server"]
ALLOWED = {name: set(LAYERS[:i]) for i, name in enumerate(LAYERS)} | {
    "reader": {"wire", "format"}}


@pytest.mark.slow
def test_flightlog_imports_run_one_way_and_touch_no_private_member() -> None:
    """wire, frames, schemas <- format <- air <- encoding <- chunks <- writer process <- sink;
    reader <- wire, format. No module reaches into another's private names."""
    assert {p.stem for p in FLIGHTLOG.glob("*.py")} == {*ALLOWED, "__init__"}
    for name, allowed in ALLOWED.items():
        tree = ast.parse((FLIGHTLOG / f"{name}.py").read_text())
        imported = set()
        siblings = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and \
                    node.module.startswith("gtm_adaptive.flightlog"):
                module = node.module.removeprefix("gtm_adaptive.flightlog").lstrip(".")
                assert module in allowed, f"{name} imports flightlog.{module or '__init__'}"
                for alias in node.names:
                    assert not alias.name.startswith("_"), f"{name} imports {alias.name}"
                    siblings.add(alias.asname or alias.name)
                imported.add(module)
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    assert not alias.name.startswith("gtm_adaptive.flightlog"), name
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and \
                    not node.attr.startswith("__"):
                base = node.value
                assert not (isinstance(base, ast.Name) and base.id in siblings), \
                    f"{name} uses {base.id}.{node.attr}"
    # an instance of another module's class is reached through attributes of self only
    sink = (FLIGHTLOG / "sink.py").read_text()
    for private in ("._pos", "._freed", "._writer", "._step_ids", "._start", "._write_rows"):
        assert f"proc{private}" not in sink and f"log{private}" not in sink


def test_a_small_file_cannot_make_the_reader_hold_much_more_than_it(tmp_path: Path,
                                                                    monkeypatch) -> None:
    """A 144 KB crafted log of 8 chunks of 290 MB zeros (valid CRCs) held 2.67 GB before it was
    refused: the limit was per chunk. All chunks together may decompress to MAX_EXPANSION times
    the file's size (or MIN_DECOMPRESSED_BYTES): here 8 MiB, against chunks of 4 MiB each."""
    import tracemalloc

    from gtm_adaptive.flightlog import reader

    monkeypatch.setattr(reader, "MIN_DECOMPRESSED_BYTES", 8 << 20)
    path = craft_log(tmp_path / "bomb.mcap", topics=["/junk"],
                     extra=[("/junk", bytes(4 << 20)) for _ in range(8)])
    assert path.stat().st_size < 64 << 10
    tracemalloc.start()
    try:
        try:
            rec = read_flight(path)
        except FlightLogError as exc:
            warnings, message = [], str(exc)
        else:
            warnings, message = rec.warnings, ""
            assert rec.truncated
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 24 << 20, peak  # the 8 MiB allowed, and the copies of what was read
    assert message or any("more than 32 times its size" in w for w in warnings), warnings
    # a real log reads whole: its chunks expand about 4 to 5 times
    monkeypatch.undo()
    data = small_flight()
    fly_into(tmp_path / "real.mcap", data)
    rec = read_flight(tmp_path / "real.mcap")
    assert not rec.truncated and rec.data.n == data.n
