"""The flight commands end to end: fly, its log, replay, re-fly, interruption, Rerun files."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import FCC
from gtm_adaptive.flightlog import McapSink, read_flight
from gtm_adaptive.flightlog.format import MAGIC
from gtm_adaptive.paths import scenarios_dir

DAMAGED = str(scenarios_dir() / "damaged_metrics_driven.toml")
BIN = Path(sys.executable).parent


@pytest.fixture(autouse=True)
def private_rerun_config(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))


def cli(*args, env=None, **kw):
    return subprocess.run([str(BIN / "gtm-adaptive"), *args], capture_output=True, text=True,
                          check=False, env=env, **kw)


@pytest.mark.slow
def test_the_readme_first_command_flies_the_default_scenario(tmp_path):
    """``gtm-adaptive fly`` with no argument, as the README's set-up runs it: the default
    scenario to its end, its summary printed, its log in ``flights/`` of the working folder."""
    proc = cli("fly", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "damaged_metrics_driven: completed after 40.00 s" in proc.stdout
    logs = list((tmp_path / "flights").glob("damaged_metrics_driven-*.mcap"))
    assert len(logs) == 1 and f"log: flights/{logs[0].name}" in proc.stdout
    flight = read_flight(logs[0])
    assert flight.status["status"] == "completed" and flight.data.n > 4800
    # the README shows what this command prints: the same lines, but for the log's date
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    sample = readme.split("```text\n", 1)[1].split("```", 1)[0].splitlines()
    printed = proc.stdout.splitlines()
    assert sample[:-1] == printed[:-1], "README.md's sample of the first flight is out of date"
    assert sample[-1].startswith("log: flights/damaged_metrics_driven-")


@pytest.mark.slow
def test_fly_json_summary(tmp_path, capsys):
    code = main(["fly", DAMAGED, "--set", "duration_s=12", "--json", "--quiet",
                 "--mcap", str(tmp_path / "f.mcap")])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["status"] == "completed"
    for key in ("rms_error_dps", "max_error_dps", "max_uad", "gamma_final"):
        assert set(out[key]) == {"p", "q", "r"}
    assert out["duration_s"] == pytest.approx(12.0)
    assert set(out["pm_estimate_deg"]["q"]) == {"min", "median", "max"}
    assert out["logs"] == [str(tmp_path / "f.mcap")]
    # the figures of the paper's Figs 6, 9 and 11/13, checked against the log's own data
    data = read_flight(tmp_path / "f.mcap").data
    windows = [r for _, r in data.windows["q"]]
    tuner = out["tuner"]["q"]
    assert tuner["alpha0_first"] == windows[0]["alpha0"] and tuner["gamma_first"] == 1000.0
    assert tuner["gamma_next"] == windows[1]["gamma"] < 1000.0  # the tuned gain flies next
    assert tuner["alpha0_median"] == pytest.approx(np.median([w["alpha0"] for w in windows[1:]]))
    t, u = data.times(), data.column(FCC, "uad_p_rad_s2")
    rate = np.diff(u) / (t[1] - t[0])
    assert out["rms_duad_dt"]["p"] == pytest.approx(np.sqrt(np.mean(rate[t[1:] > 2.5] ** 2)))
    # 12 s is shorter than the criterion's shortest judged flight: undecided, and it says why
    assert out["verdict"]["kind"] == "undecided" and out["verdict"]["stable"] is False
    assert "too short" in out["verdict"]["reason"]


@pytest.mark.slow
def test_log_round_trip_equals_the_flight(tmp_path):
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario(DAMAGED, overrides=["duration_s=6"])
    path = tmp_path / "round.mcap"
    flight = Flight(sc, sinks=[McapSink(path)])
    flight.run()
    rec = read_flight(path)
    assert not rec.truncated and rec.status["status"] == "completed"
    assert rec.data.n == flight.data.n == sc.n_steps + 1
    np.testing.assert_array_equal(rec.data.times(), flight.data.times())
    for topic, arr in flight.data.arrays.items():
        np.testing.assert_array_equal(rec.data.arrays[topic][: rec.data.n], arr[: flight.data.n])
    assert [k for _, k, _ in rec.events] == [k for _, k, _ in flight.data.events]
    assert len(rec.windows["q"]) == len(flight.data.windows["q"])
    assert rec.scenario_resolved == sc.resolved()


@pytest.mark.slow
def test_replay_refly_is_exactly_zero(tmp_path, capsys):
    log = tmp_path / "r.mcap"
    assert main(["fly", DAMAGED, "--set", "duration_s=8", "--set", "sensors.noise=true",
                 "--quiet", "--mcap", str(log)]) == 0
    capsys.readouterr()
    assert main(["replay", str(log), "--refly", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["refly"]["max_abs_diff_rad"] == 0.0
    assert out["refly"]["steps"] == out["steps"] == 961
    assert out["status"] == "completed"


TRANSPORT_ACTUATORS = ["--set", "aircraft.actuator_bandwidth_rad_s=20",
                       "--set", "aircraft.elevator_rate_limit_deg_s=40",
                       "--set", "aircraft.aileron_rate_limit_deg_s=55",
                       "--set", "aircraft.spoiler_rate_limit_deg_s=60",
                       "--set", "aircraft.rudder_rate_limit_deg_s=50"]


@pytest.mark.slow
def test_a_departing_flight_ends_clearly_and_its_log_is_complete(tmp_path, capsys):
    # fixed Gamma = 1000 with the aircraft's transport actuators departs with no added delay
    log = tmp_path / "dep.mcap"
    code = main(["fly", str(scenarios_dir() / "damaged_fixed_gain.toml"), *TRANSPORT_ACTUATORS,
                 "--json", "--quiet", "--mcap", str(log)])
    out = json.loads(capsys.readouterr().out)
    assert code == 1 and out["status"] == "departed" and out["reason"]
    assert out["verdict"]["kind"] == "departed" and out["verdict"]["stable"] is False
    assert out["duration_s"] < 40.0
    rec = read_flight(log)
    assert not rec.truncated and rec.status["status"] == "departed"
    assert rec.data.n == out["steps"]
    kinds = [k for _, k, _ in rec.events]
    assert "departure" in kinds and kinds[-1] == "end_of_flight"
    assert main(["replay", str(log), "--refly", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["refly"]["max_abs_diff_rad"] == 0.0


@pytest.mark.slow
def test_replay_refly_finds_a_changed_controller(tmp_path, capsys):
    from gtm_adaptive.commands.replay import recorded_scenario
    from gtm_adaptive.refly import refly
    from gtm_adaptive.scenario import parse_scenario, to_toml

    log = tmp_path / "c.mcap"
    main(["fly", DAMAGED, "--set", "duration_s=8", "--quiet", "--mcap", str(log)])
    rec = read_flight(log)
    changed = rec.scenario_resolved | {"controller": rec.scenario_resolved["controller"]
                                       | {"kp": [5.0, 3.6, 3.6]}}
    result = refly(parse_scenario(to_toml(changed)), rec.data)
    # at step 0 the tracking error is zero, so a proportional gain changes nothing before step 1
    assert result.max_abs_diff_rad > 0 and result.first_diff_step == 1
    assert refly(recorded_scenario(rec), rec.data).max_abs_diff_rad == 0.0


def wait_for_file(path, proc, timeout_s=60.0):
    """Wait until the flight has taken its log (it does so when it starts flying)."""
    deadline = time.monotonic() + timeout_s
    while not path.exists():
        assert proc.poll() is None, "the flight ended before it took its log"
        assert time.monotonic() < deadline, f"{path} was not created"
        time.sleep(0.05)


@pytest.mark.slow
def test_sigterm_mid_flight_finalises_the_log(tmp_path):
    log = tmp_path / "term.mcap"
    proc = subprocess.Popen([str(BIN / "gtm-adaptive"), "fly", DAMAGED, "--realtime", "4",
                             "--mcap", str(log), "--quiet"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    wait_for_file(log, proc)
    time.sleep(1.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "interrupted" in err
    rec = read_flight(log)
    assert not rec.truncated
    assert rec.status["status"] == "interrupted"
    # the steps end where the flight stopped, well before the scenario's 40 s
    assert rec.data.n == int(rec.status["steps"])
    assert 1.0 < rec.data.t[rec.data.n - 1] < 30.0
    assert rec.data.t[rec.data.n - 1] == pytest.approx(float(rec.status["t_end_s"]))
    assert "interrupted" in [k for _, k, _ in rec.events]


@pytest.mark.slow
def test_hard_kill_keeps_every_whole_chunk(tmp_path):
    log = tmp_path / "kill.mcap"
    proc = subprocess.Popen([str(BIN / "gtm-adaptive"), "fly", DAMAGED, "--realtime", "4",
                             "--mcap", str(log), "--quiet"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    wait_for_file(log, proc)
    time.sleep(2.0)
    proc.kill()
    proc.wait(timeout=30)
    # the log's writer process outlives the flight: it writes every batch it was handed and
    # finishes the file, without the flight's status
    deadline = time.monotonic() + 60
    while not log.read_bytes().endswith(MAGIC):
        assert time.monotonic() < deadline, "the log writer did not finish the file"
        time.sleep(0.05)
    rec = read_flight(log)
    assert not rec.truncated
    assert rec.status is None and any("no flight status" in w for w in rec.warnings)
    # about 8 s of flight had been flown; at most the unfinished half-second batch is lost
    t_last = rec.data.t[rec.data.n - 1]
    assert t_last > 2.5
    assert rec.data.n % 60 == 0  # whole batches of 0.5 s at 120 Hz
    assert np.all(np.isfinite(rec.data.arrays["/fcc"][: rec.data.n]))
    assert [k for _, k, _ in rec.events if k == "damage"] == ["damage"]


@pytest.mark.slow
def test_rerun_files_pass_rerun_checks(tmp_path):
    env = dict(os.environ, XDG_CONFIG_HOME=str(tmp_path / "config"))
    rrd, log, rrd2 = tmp_path / "live.rrd", tmp_path / "f.mcap", tmp_path / "replay.rrd"
    run = cli("fly", DAMAGED, "--set", "duration_s=6", "--quiet", "--mcap", str(log),
              "--rerun-save", str(rrd), env=env)
    assert run.returncode == 0, run.stderr
    run = cli("replay", str(log), "--save", str(rrd2), env=env)
    assert run.returncode == 0, run.stderr
    for f in (rrd, rrd2):
        check = subprocess.run([str(BIN / "rerun"), "rrd", "verify", str(f)],
                               capture_output=True, text=True, env=env, check=False)
        assert check.returncode == 0, check.stderr + check.stdout
    check = subprocess.run([str(BIN / "rerun"), "mcap", "check", str(log)],
                           capture_output=True, text=True, env=env, check=False)
    assert check.returncode == 0, check.stderr + check.stdout


@pytest.mark.slow
@pytest.mark.parametrize("args, needle", [
    (["fly", "no/such/scenario.toml"], "no/such/scenario.toml"),
    (["fly", DAMAGED, "--set", "adaptation.gama=5"], "did you mean"),
    (["fly", DAMAGED, "--set", "tuner.target_pm_deg=70"], "65.5"),
    (["fly", DAMAGED, "--mcap", "/proc/forbidden/x.mcap"], "/proc/forbidden/x.mcap"),
    (["replay", "no/such/flight.mcap"], "no/such/flight.mcap"),
    (["fly", DAMAGED, "--realtime", "-1", "--no-log"], "--realtime"),
])
def test_bad_input_gets_a_clear_error_not_a_traceback(args, needle):
    run = cli(*args)
    assert run.returncode == 2, (run.stdout, run.stderr)
    assert needle in run.stderr
    assert "Traceback" not in run.stderr


def test_replay_of_a_file_that_is_not_a_log(tmp_path):
    bad = tmp_path / "x.mcap"
    bad.write_text("not an mcap file")
    run = cli("replay", str(bad))
    assert run.returncode == 2 and "Traceback" not in run.stderr and str(bad) in run.stderr
