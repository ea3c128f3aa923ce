"""What the log's cheaper paths must keep: the same chunk bytes as the message-by-message path,
the signals of nested held blocks, the writer in a session of its own, and ``fly`` choosing
where a log is written by the flight's length."""

from __future__ import annotations

import io
import os
import signal
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.flightdata import STEP_CHANNELS
from gtm_adaptive.flightlog import McapSink, read_flight
from gtm_adaptive.flightlog import sink as sink_module
from gtm_adaptive.flightlog.chunks import ChunkedWriter, _interleave
from gtm_adaptive.flightlog.encoding import StepRecords, window_message
from gtm_adaptive.flightlog.wire import DoubleLayout
from gtm_adaptive.flightlog.writer_process import WriterProcess
from gtm_adaptive.signals import held_signals

BASE_NS = 1_700_000_000_000_000_000


def _batch(m: int, step0: int = 0):
    rng = np.random.default_rng(7)
    t = (step0 + np.arange(m)) / 120.0
    arrays = {spec.topic: rng.normal(size=(m, len(spec.fields))) for spec in STEP_CHANNELS}
    steps = StepRecords(list(range(1, len(STEP_CHANNELS) + 1)), 9, BASE_NS)
    return steps.encode(t, arrays, 0, m, step0), t


def _chunk(fill) -> bytes:
    out = io.BytesIO()
    w = ChunkedWriter(out)
    fill(w)
    w.finish()
    return out.getvalue()


@pytest.mark.parametrize("times_s", [[0.3], [0.0, 0.0, 0.41, 0.9], [-1.0, 0.55], [0.999]])
def test_messages_put_between_the_steps_in_one_pass_make_the_same_file(times_s) -> None:
    """_interleave against the path it replaced: the batch cut at each message, the pieces
    and the messages added one by one."""
    batch, _ = _batch(120)
    ns = batch.log_times[:: batch.per_row]
    due = [(BASE_NS + round(s * 1e9), 20 + i, f"message {i}".encode() * (i + 1))
           for i, s in enumerate(times_s)]

    def one_pass(w):
        w.add_records(*_interleave(batch, ns, due))

    def piece_by_piece(w):
        k, width = batch.per_row, batch.width
        cuts = np.searchsorted(ns, [p[0] for p in due], side="right").tolist()
        a = 0
        for cut, (pn, pc, pd) in [*zip(cuts, due), (len(ns), (None, 0, b""))]:
            if cut > a:
                w.add_records(batch.data[a * width:cut * width], batch.channels[a * k:cut * k],
                              batch.log_times[a * k:cut * k],
                              batch.offsets[a * k:cut * k] - a * width)
                a = cut
            if pn is not None:
                w.add_message(pc, pn, pd, pn)

    assert _chunk(one_pass) == _chunk(piece_by_piece)


def test_a_window_packed_with_struct_is_the_layout_s_message() -> None:
    from gtm_adaptive.flightdata import TUNER_FIELDS

    record = {f: (-1.5) ** i for i, f in enumerate(TUNER_FIELDS)}
    record["pm_est_deg"] = float("nan")
    layout = DoubleLayout(("t_s", *TUNER_FIELDS))
    row = np.array([[2.25, *(record[f] for f in TUNER_FIELDS)]])
    assert window_message(2.25, record) == layout.encode(row)


def test_a_signal_in_a_nested_held_block_takes_effect_when_the_outer_block_ends() -> None:
    got = []
    old = signal.signal(signal.SIGUSR1, signal.SIG_DFL)
    try:
        import gtm_adaptive.signals as signals_module

        held = (*signals_module.HELD_SIGNALS, signal.SIGUSR1)
        signals_module.HELD_SIGNALS, saved = held, signals_module.HELD_SIGNALS
        try:
            signal.signal(signal.SIGUSR1, lambda *a: got.append("handled"))
            with held_signals():
                with held_signals():
                    os.kill(os.getpid(), signal.SIGUSR1)
                got.append("inner ended")
            got.append("outer ended")
        finally:
            signals_module.HELD_SIGNALS = saved
    finally:
        signal.signal(signal.SIGUSR1, old)
    assert got == ["inner ended", "handled", "outer ended"]


@pytest.mark.skipif(not hasattr(os, "getsid"), reason="sessions are POSIX")
def test_the_writer_process_runs_in_a_session_of_its_own() -> None:
    proc = WriterProcess()
    try:
        assert proc.wait_ready() > 0.0
        assert os.getsid(proc.pid) == proc.pid != os.getsid(0)
    finally:
        proc.close(None)
    assert proc.proc.returncode == 0


@pytest.mark.parametrize("from_s, expected", [(sink_module.BACKGROUND_FROM_S, False),
                                               (1.0, True)])
def test_fly_writes_a_short_flight_s_log_in_its_own_process(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, from_s, expected) -> None:
    from gtm_adaptive.cli import main

    made = []
    real_init = McapSink.__init__

    def spy(self, *args, **kw):
        real_init(self, *args, **kw)
        made.append(self.background)

    monkeypatch.setattr(McapSink, "__init__", spy)
    monkeypatch.setattr(sink_module, "BACKGROUND_FROM_S", from_s)
    path = tmp_path / "short.mcap"
    assert main(["fly", "--set", "duration_s=3", "--mcap", str(path), "--quiet"]) == 0
    assert made == [expected]
    rec = read_flight(path)
    assert rec.status["status"] == "completed" and rec.data.n == 361
    assert not rec.truncated and rec.warnings == []


def test_the_source_revision_from_one_git_status_is_git_s_head() -> None:
    import shutil
    import subprocess

    from gtm_adaptive.flightlog import format as fmt

    src = Path(fmt.__file__).resolve().parent.parent
    if shutil.which("git") is None:
        pytest.skip("no git")
    head = subprocess.run(["git", "-C", str(src), "rev-parse", "HEAD"], capture_output=True,
                          text=True, check=False)
    rev, modified = fmt.source_revision()
    if head.returncode != 0:
        assert (rev, modified) == ("unknown", "unknown")
        return
    changed = subprocess.run(["git", "-C", str(src), "status", "--porcelain",
                              "--untracked-files=no", "--", "."], capture_output=True,
                             text=True, check=True).stdout.strip()
    assert (rev, modified) == (head.stdout.strip(), str(bool(changed)).lower())
