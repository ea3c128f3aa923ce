"""The commands under hostile and careless use: no flight log lost, overwritten or shared, no
traceback for bad paths, bad factors, non-finite values or interruptions at any moment, and
viewer servers on this machine only. Each test reproduces a defect found that way."""

from __future__ import annotations

import errno
import json
import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.flightlog import read_flight
from gtm_adaptive.paths import NAME_MAX_BYTES, scenarios_dir

DAMAGED = str(scenarios_dir() / "damaged_metrics_driven.toml")
BIN = Path(sys.executable).parent
SHORT = ["--set", "duration_s=3", "--quiet"]
STEPS = 361  # 3 s at 120 Hz, both ends


@pytest.fixture(autouse=True)
def private_rerun_config(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))


def fly(*args, **kw) -> subprocess.Popen:
    return subprocess.Popen([str(BIN / "gtm-adaptive"), "fly", DAMAGED, *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def finished(proc: subprocess.Popen, timeout: float = 180) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def complete(path: Path, steps: int = STEPS) -> bool:
    rec = read_flight(path)
    return (not rec.truncated and rec.warnings == [] and rec.data.n == steps
            and rec.status["status"] == "completed")


# -- logs are never lost, overwritten or shared ------------------------------------------------

@pytest.mark.slow
def test_flights_started_together_each_get_their_own_log(tmp_path):
    """Three flights started together printed the same log path, all exited 0, and the file
    held one flight or was damaged (ZstdError)."""
    out_dir = ["--set", f'outputs.directory="{tmp_path}"']
    procs = [fly(*SHORT, *out_dir) for _ in range(3)]
    results = [finished(p) for p in procs]
    assert [r[0] for r in results] == [0, 0, 0], [r[2] for r in results]
    logs = {line.removeprefix("log: ") for _, out, _ in results for line in out.splitlines()
            if line.startswith("log: ")}
    assert len(logs) == 3
    for log in logs:
        assert Path(log).parent == tmp_path and complete(Path(log))


@pytest.mark.slow
def test_one_mcap_given_to_two_flights_started_together(tmp_path):
    log = tmp_path / "same.mcap"
    results = [finished(p) for p in [fly(*SHORT, "--mcap", str(log)) for _ in range(2)]]
    assert sorted(r[0] for r in results) == [0, 2], [r[2] for r in results]
    refused = next(err for code, _, err in results if code == 2)
    assert str(log) in refused and ("already exists" in refused or "another flight" in refused)
    assert "Traceback" not in refused
    assert complete(log)


@pytest.mark.slow
def test_a_file_named_by_mcap_survives_a_run_that_fails_before_flying(tmp_path, capsys):
    """`fly --mcap keep.txt --set trim.mach=0.2` truncated keep.txt at once and its writer
    process deleted it a second or two after the command exited 2."""
    keep = tmp_path / "keep.txt"
    keep.write_text("precious\n")
    assert main(["fly", DAMAGED, "--mcap", str(keep), "--set", "trim.mach=0.2"]) == 2
    assert "already exists" in capsys.readouterr().err  # without --force: refused at once
    # with --force too (the run may replace it, but fails before the flight starts)
    code, _, err = finished(fly("--mcap", str(keep), "--set", "trim.mach=0.2", "--force"))
    assert code == 2 and "trim" in err and "Traceback" not in err
    assert keep.read_text() == "precious\n"
    time.sleep(2.5)  # the orphaned writer deleted it about then
    assert keep.read_text() == "precious\n"


def test_a_viewer_that_cannot_start_leaves_the_log_alone(tmp_path, monkeypatch, capsys):
    keep = tmp_path / "keep.txt"
    keep.write_text("precious\n")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(sys, "platform", "linux")
    assert main(["fly", DAMAGED, *SHORT, "--mcap", str(keep), "--force", "--rerun"]) == 2
    assert "no display" in capsys.readouterr().err
    assert keep.read_text() == "precious\n"


def test_an_existing_file_is_replaced_only_with_force(tmp_path, capsys):
    log = tmp_path / "f.mcap"
    log.write_text("an older file\n")
    assert main(["fly", DAMAGED, *SHORT, "--mcap", str(log)]) == 2
    err = capsys.readouterr().err
    assert "already exists" in err and "--force" in err
    assert log.read_text() == "an older file\n"
    assert main(["fly", DAMAGED, *SHORT, "--mcap", str(log), "--force"]) == 0
    assert complete(log)


def test_inputs_and_devices_are_never_outputs(tmp_path, capsys):
    scenario = tmp_path / "mine.toml"
    scenario.write_text('name = "mine"\nduration_s = 3.0\n')
    text = scenario.read_text()
    cases = [
        (["fly", str(scenario), "--quiet", "--mcap", str(scenario), "--force"],
         "the scenario file"),
        (["fly", str(scenario), "--quiet", "--no-log", "--rerun-save", str(scenario),
          "--force"], "the scenario file"),
        (["fly", str(scenario), "--quiet", "--mcap", "/dev/null", "--force"],
         "not a regular file"),
        (["fly", str(scenario), "--quiet", "--no-log", "--rerun-save", "/dev/null", "--force"],
         "not a regular file"),
        (["fly", str(scenario), "--quiet", "--mcap", str(tmp_path / "x.mcap"), "--rerun-save",
          str(tmp_path / "x.mcap")], "same file"),
    ]
    for args, needle in cases:
        assert main(args) == 2, args
        assert needle in capsys.readouterr().err, args
    assert scenario.read_text() == text and not (tmp_path / "x.mcap").exists()
    log = tmp_path / "f.mcap"
    assert main(["fly", str(scenario), "--quiet", "--mcap", str(log)]) == 0
    capsys.readouterr()
    assert main(["replay", str(log), "--save", str(log), "--force"]) == 2
    assert "the log being replayed" in capsys.readouterr().err and complete(log)
    rrd = tmp_path / "r.rrd"
    rrd.write_text("older\n")
    assert main(["replay", str(log), "--save", str(rrd)]) == 2
    assert "--force" in capsys.readouterr().err and rrd.read_text() == "older\n"
    assert main(["replay", str(log), "--save", str(rrd), "--force"]) == 0
    assert rrd.stat().st_size > 1000


def test_scenario_values_of_inf_replay(tmp_path, capsys):
    """`--set adaptation.weight_limit=inf` (documented "inf: no bound"): replay ended in
    `cannot write NoneType as TOML`. (Any non-finite value is kept: see
    test_non_finite_scenario_values_read_back.)"""
    log = tmp_path / "inf.mcap"
    assert main(["fly", DAMAGED, *SHORT, "--mcap", str(log),
                 "--set", "adaptation.weight_limit=inf"]) == 0
    capsys.readouterr()
    assert main(["replay", str(log), "--refly", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["refly"]["max_abs_diff_rad"] == 0.0 and out["steps"] == STEPS
    rec = read_flight(log)
    assert rec.scenario_resolved["adaptation"]["weight_limit"] == float("inf")


# -- no traceback, ever ---------------------------------------------------------------------

def test_json_output_is_always_valid_json(tmp_path, capsys):
    """--json with a non-finite value in the summary ended in `Out of range float values are
    not JSON compliant`."""
    sys.path.insert(0, str(Path(__file__).parents[1] / "flightlog"))
    from test_flightlog import craft_log
    from test_flightlog_safety import _scenario, defaults_resolved

    from gtm_adaptive.flightdata import STEP_CHANNELS

    msgs = [(spec.topic, k, json.dumps({"t_s": k / 120, **dict.fromkeys(spec.fields, None)})
             .encode()) for k in range(12) for spec in STEP_CHANNELS]
    path = craft_log(tmp_path / "nan.mcap", messages=msgs,
                     scenario=_scenario(resolved_json=defaults_resolved()))
    assert main(["replay", str(path), "--json"]) == 0
    text = capsys.readouterr().out
    out = json.loads(text, parse_constant=lambda c: pytest.fail(f"{c} in the JSON output"))
    assert out["rms_error_dps"]["p"] is None
    assert out["non_finite"]["rms_error_dps.p"] == "nan"


def test_print_json_never_writes_nan_or_infinity(capsys):
    import numpy as np

    from gtm_adaptive.commands._common import print_json

    print_json({"a": float("nan"), "b": [np.float64("inf"), 1.5], "c": np.array([-np.inf]),
                "d": {"e": np.int64(4)}})
    out = json.loads(capsys.readouterr().out,
                     parse_constant=lambda c: pytest.fail(f"{c} in the JSON output"))
    assert out == {"a": None, "b": [None, 1.5], "c": [None], "d": {"e": 4},
                   "non_finite": {"a": "nan", "b[0]": "inf", "c[0]": "-inf"}}


@pytest.mark.parametrize("args, needle", [
    (["--mcap", "m" * 300 + ".mcap"], "too long"),
    (["--no-log", "--rerun-save", "r" * 300 + ".rrd"], "too long"),
    (["--set", 'outputs.directory="a\\u0000b"', "--set", "outputs.mcap=true"], "NUL"),
    (["--no-log", "--realtime", "1e-300"], "0.01 to 10000"),
    (["--no-log", "--realtime", "nan"], "0.01 to 10000"),
    (["--no-log", "--realtime", "1e9"], "0.01 to 10000"),
    (["--no-log", "--rerun-address", "127.0.0.1"], "only with --rerun"),
    (["--no-log", "--rerun-serve", "--rerun-address", "localhost; rm"], "not an IP address"),
])
def test_bad_paths_and_flags_are_clear_errors(args, needle, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["fly", DAMAGED, *SHORT, *args]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1
    assert not list(tmp_path.glob("*.mcap")) and not list(tmp_path.glob("*.rrd"))


def _full_disk(limit: int):
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.getrlimit(
            resource.RLIMIT_FSIZE)[1]))
    return apply


@pytest.mark.slow
@pytest.mark.parametrize("args, needle", [
    (["--no-log", "--rerun-save", "full.rrd"], "cannot write the Rerun recording"),
    (["--mcap", "full.mcap"], "cannot write the flight log"),
])
def test_a_full_disk_is_a_clear_error(tmp_path, args, needle):
    code, _, err = finished(fly(*SHORT, *[str(tmp_path / a) if a.startswith("full") else a
                                          for a in args], preexec_fn=_full_disk(60_000)))
    assert code == 2, err
    assert needle in err and "full." in err and "Traceback" not in err


@pytest.mark.parametrize("error", [
    OSError(errno.ENOSPC, "No space left on device", "fig07.png"),
    PermissionError(errno.EACCES, "Permission denied", "report.md"),
])
def test_reproduce_out_onto_a_full_or_unwritable_folder(tmp_path, monkeypatch, capsys, error):
    import gtm_adaptive.reproduce

    def fails(out, **kw):
        raise error

    monkeypatch.setattr(gtm_adaptive.reproduce, "reproduce", fails)
    assert main(["reproduce", "--out", str(tmp_path / "out"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert error.filename in err and error.strerror in err and "--out" in err


def _children(pid: int) -> list[int]:
    try:
        return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _wait(what, timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not what():
        assert time.monotonic() < deadline
        time.sleep(0.01)


MOMENTS = {
    # (signal, when): when the writer process is starting, during the trim, when the log
    # has been taken (before the first step), while flying
    "SIGTERM while the writer process starts": (signal.SIGTERM, "child", 0.0),
    "SIGINT during the trim": (signal.SIGINT, "child", 0.5),
    "SIGTERM before the first step": (signal.SIGTERM, "log", 0.0),
    "SIGINT while flying, with a recording": (signal.SIGINT, "log", 0.8),
}


@pytest.mark.slow
@pytest.mark.skipif(not Path(f"/proc/{os.getpid()}/task/{os.getpid()}/children").exists(),
                    reason="needs /proc/<pid>/task/<pid>/children (Linux)")
def test_an_interruption_at_any_moment_exits_130_with_one_line(tmp_path):
    """Each moment: exit 130, one line on stderr, no traceback, no half-made file (a log
    taken is complete with every step flown, a recording passes `rerun rrd verify`), and the
    writer process gone."""
    runs = {}
    for name, (sig, when, delay) in MOMENTS.items():
        d = tmp_path / str(len(runs))
        d.mkdir()
        extra = ["--rerun-save", str(d / "r.rrd")] if "recording" in name else []
        runs[name] = (fly("--set", "duration_s=30", "--realtime", "4", "--quiet",
                          "--mcap", str(d / "f.mcap"), *extra), d, sig, when, delay)
    writers = {}
    for name, (proc, d, sig, when, delay) in runs.items():
        if when == "child":
            _wait(lambda p=proc: _children(p.pid) or p.poll() is not None)
        else:
            _wait(lambda d=d, p=proc: (d / "f.mcap").exists() or p.poll() is not None)
        writers[name] = _children(proc.pid)
        time.sleep(delay)
        proc.send_signal(sig)
    for name, (proc, d, *_rest) in runs.items():
        code, _, err = finished(proc)
        assert code == 130, (name, err)
        assert "Traceback" not in err and len(err.strip().splitlines()) == 1, (name, err)
        assert "interrupted" in err, (name, err)
        log = d / "f.mcap"
        if log.exists():
            rec = read_flight(log)
            assert not rec.truncated and rec.warnings == [], (name, rec.warnings)
            assert rec.status["status"] == "interrupted" and rec.data.n == rec.status["steps"]
        rrd = d / "r.rrd"
        if rrd.exists():
            check = subprocess.run([str(BIN / "rerun"), "rrd", "verify", str(rrd)],
                                   capture_output=True, text=True, check=False)
            assert check.returncode == 0, (name, check.stderr)
        for pid in writers[name]:
            _wait(lambda pid=pid: not Path(f"/proc/{pid}").exists()
                  or "Z" in Path(f"/proc/{pid}/stat").read_text().split()[2], 30)
    assert (tmp_path / "2" / "f.mcap").exists() and (tmp_path / "3" / "f.mcap").exists()


# -- paths built from a flight's name ---------------------------------------------------------

@pytest.mark.parametrize("name", ["a/b", "../../etc/passwd", "\x1b[2Jx", "x" * 1000, "", "..",
                                  "nul\x00byte", "✈" * 200, "name with spaces", "a\\b:c*?"])
def test_the_log_path_builder_is_safe_whatever_the_name(tmp_path, name):
    from types import SimpleNamespace

    from gtm_adaptive.commands.fly import default_log_path

    scenario = SimpleNamespace(name=name, outputs=SimpleNamespace(directory=str(tmp_path)))
    path = default_log_path(scenario)
    assert path.parent == tmp_path
    assert path.name.isprintable() and "/" not in path.name and not path.name.startswith(".")
    assert len(os.fsencode(path.name)) <= NAME_MAX_BYTES
    path.touch()  # the file system takes it
    assert path.exists()


# -- a closed terminal, and worker processes that outlive their parent -----------------------

@pytest.mark.slow
def test_a_closed_terminal_ends_the_flight_as_sigterm_does(tmp_path):
    """SIGHUP (the terminal closed) ended fly with 129 and a log without its status. The flight
    runs on a pseudo-terminal of its own; closing it sends SIGHUP to the flight and its log's
    writer, as a terminal that goes away does, and every write to it fails from then on."""
    import fcntl
    import pty
    import termios

    log = tmp_path / "hup.mcap"
    master, slave = pty.openpty()
    # the terminal becomes the new session's own (this process starts no thread of its own)
    proc = subprocess.Popen(
        [str(BIN / "gtm-adaptive"), "fly", DAMAGED, "--realtime", "4", "--mcap", str(log)],
        stdin=slave, stdout=slave, stderr=slave, start_new_session=True,
        preexec_fn=lambda: fcntl.ioctl(0, termios.TIOCSCTTY, 0))  # noqa: PLW1509
    os.close(slave)
    try:
        _wait(lambda: log.exists() or proc.poll() is not None)
        time.sleep(1.0)
        assert proc.poll() is None, "the flight ended before the terminal closed"
        os.close(master)
        assert proc.wait(60) == 130
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(10)
    rec = read_flight(log)
    assert not rec.truncated and rec.warnings == []
    assert rec.status["status"] == "interrupted" and rec.data.n == rec.status["steps"]


def test_pool_workers_end_with_their_parent_however_it_ends(tmp_path):
    """The delay-margin search's workers end with the command: killed with it (kill -9)."""
    script = ("import sys, time\n"
              "from gtm_adaptive.processes import start_pool\n"
              "pool = start_pool(2)\n"
              "futures = [pool.submit(time.sleep, 120) for _ in range(2)]\n"
              "time.sleep(0.5)\n"
              "print(' '.join(str(p) for p in pool._processes), flush=True)\n"
              "time.sleep(120)\n")
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    workers = proc.stdout.readline().split()
    assert len(workers) == 2 and all(Path(f"/proc/{w}").exists() for w in workers)
    proc.kill()
    proc.wait(10)
    _wait(lambda: not any(Path(f"/proc/{w}").exists()
                          and "Z" not in Path(f"/proc/{w}/stat").read_text().split()[2]
                          for w in workers), 20)
