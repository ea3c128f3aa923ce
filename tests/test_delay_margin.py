"""Delay-margin search: the stability criterion, the bisection and the command line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.delay_margin import probe, search
from gtm_adaptive.outcome import CRITERION
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario

DT = 1.0 / 120.0
ADJUSTED = scenarios_dir() / "damaged_metrics_driven.toml"
FIXED = scenarios_dir() / "damaged_fixed_gain.toml"
CHEAP = ["duration_s=30"]  # long enough that the criterion's last 10 s follow the doublet
RESOLUTION = 0.02


@pytest.fixture(scope="module")
def searches():
    out = {}
    for name, path in (("adjusted", ADJUSTED), ("fixed", FIXED)):
        sc = load_scenario(path, overrides=CHEAP)
        out[name] = (sc, search(sc, resolution_s=RESOLUTION, max_delay_s=0.5, workers=2))
    return out


@pytest.mark.slow
def test_bracket_ends_are_stable_then_unstable(searches):
    sc, result = searches["adjusted"]
    lo, hi = result.bracket_s
    assert lo is not None and hi is not None and 0.0 < lo < hi
    assert hi - lo <= max(RESOLUTION, sc.dt_s) + 1e-9
    assert result.tolerated_delay_s == lo
    text = sc.to_toml()
    assert probe(text, lo, "test").stable
    assert not probe(text, hi, "test").stable
    probed = {round(p.delay_s / sc.dt_s): p.stable for p in result.probes}
    assert probed[0] is True  # the flight without delay is stable
    assert all(s for k, s in probed.items() if k * sc.dt_s <= lo + 1e-12)


@pytest.mark.slow
def test_adjusted_gain_tolerates_more_delay_than_fixed(searches):
    adj = searches["adjusted"][1]
    fix = searches["fixed"][1]
    assert adj.tolerated_delay_s > 1.5 * fix.tolerated_delay_s > 0.0
    # the BLSA estimates of the same flights without delay: about 0.167 s and 0.046 s
    assert adj.tdm_estimate_s == pytest.approx(0.167, abs=0.005)
    assert fix.tdm_estimate_s == pytest.approx(0.0455, abs=0.003)
    assert adj.criterion == CRITERION


@pytest.mark.slow
def test_cli_json(capsys, tmp_path):
    rc = main(["delay-margin", str(FIXED), "--set", "duration_s=30", "--resolution-s", "0.04",
               "--workers", "2", "--json", "--quiet", "--keep", str(tmp_path / "keep")])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    lo, hi = out["bracket_s"]
    assert out["tolerated_delay_s"] == lo and lo < hi
    assert out["criterion"] == CRITERION and out["tdm_estimate_s"] > 0
    assert out["unstable_without_delay"] is False
    delays = [p["delay_s"] for p in out["probes"]]
    assert delays == sorted(delays) and 0.0 in delays
    for p in out["probes"]:
        assert set(p) >= {"delay_s", "stable", "status", "reason", "tail_rms_dps", "growth_per_s",
                          "verdict", "verdict_reason", "judged_s"}
        assert p["stable"] == (p["verdict"] == "settled")
        if p["status"] == "departed":
            assert p["tail_rms_dps"] is None and not p["stable"]
    for label in ("stable", "unstable"):
        path = out["logs"][label]
        assert path.endswith(".mcap") and (tmp_path / "keep").exists()
        with open(path, "rb") as fh:
            assert fh.read(8) == b"\x89MCAP0\r\n"


def test_cli_text_names_the_criterion_and_unstable_without_delay(capsys):
    # Actuator rate limits make fixed gamma = 1000 depart without any added delay.
    rc = main(["delay-margin", str(FIXED), "--set", "duration_s=20",
               "--set", "aircraft.actuator_bandwidth_rad_s=20",
               "--set", "aircraft.elevator_rate_limit_deg_s=40",
               "--set", "aircraft.aileron_rate_limit_deg_s=55",
               "--set", "aircraft.spoiler_rate_limit_deg_s=60",
               "--set", "aircraft.rudder_rate_limit_deg_s=50",
               "--resolution-s", "0.1", "--no-keep", "--quiet"])
    text = capsys.readouterr().out
    assert rc == 1
    assert "criterion: stable = settled: no departure" in text
    assert "UNSTABLE ALREADY WITHOUT ADDED DELAY" in text


@pytest.mark.parametrize("flags, word", [
    (["--resolution-s", "0"], "--resolution-s"),
    (["--max-delay-s", "2"], "--max-delay-s"),
    (["--workers", "0"], "--workers"),
    (["--set", "adaptation.mode=sometimes"], "adaptation.mode"),
])
def test_cli_bad_input_is_a_clear_error(capsys, flags, word):
    assert main(["delay-margin", str(ADJUSTED), "--no-keep", *flags]) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err


@pytest.mark.slow
def test_the_tolerated_delay_does_not_depend_on_the_worker_count(searches):
    """One pool of two and one process alone probe the same delays and find the same bracket."""
    sc, two = searches["adjusted"]
    one = search(sc, resolution_s=RESOLUTION, max_delay_s=0.5, workers=1)
    assert one.bracket_s == two.bracket_s
    assert sorted(p.delay_s for p in one.probes) == sorted(p.delay_s for p in two.probes)


def test_workers_beyond_the_cores_need_oversubscribe(capsys):
    from gtm_adaptive.delay_margin import default_workers

    too_many = str(default_workers() + 1)
    assert main(["delay-margin", str(ADJUSTED), "--no-keep", "--workers", too_many]) == 2
    err = capsys.readouterr().err
    assert "--oversubscribe" in err and "Traceback" not in err


@pytest.mark.slow
def test_a_group_interrupt_ends_the_search_with_one_message(tmp_path):
    """Ctrl-C reaches the whole process group: the pool's workers leave it to the parent."""
    import os
    import signal
    import subprocess
    import sys
    import time

    proc = subprocess.Popen(
        [sys.executable, "-m", "gtm_adaptive", "delay-margin", str(ADJUSTED), "--no-keep",
         "--quiet", "--workers", "2", "--set", "duration_s=300", "--resolution-s", "0.001"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
        cwd=tmp_path)
    time.sleep(3.0)  # loading, then the first round of 5-minute flights (some 10 s each)
    os.killpg(proc.pid, signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, (out, err)
    assert "Traceback" not in err and err.count("interrupted") == 1, err


def test_workers_are_bounded_even_with_oversubscribe(capsys):
    """``--workers 100000 --oversubscribe`` forked until the load average reached 3,922 on two
    cores: at most OVERSUBSCRIBE times the cores, for delay-margin and campaign alike."""
    from gtm_adaptive.delay_margin import OVERSUBSCRIBE, default_workers

    most = OVERSUBSCRIBE * default_workers()
    assert main(["delay-margin", str(ADJUSTED), "--no-keep", "--workers", "100000",
                 "--oversubscribe"]) == 2
    err = capsys.readouterr().err
    assert f"up to {most}" in err and "Traceback" not in err
    campaign = scenarios_dir() / "campaigns" / "damage_severity.toml"
    assert main(["campaign", str(campaign), "--dry-run", "--workers", "100000",
                 "--oversubscribe"]) == 2
    assert f"up to {most}" in capsys.readouterr().err


def fake_probe(scenario_toml, delay_s, source, log_path=None, plant="jsbsim"):
    """A probe without a flight: stable below 0.2 s; its log, if asked, a few bytes."""
    from gtm_adaptive.delay_margin import Probe

    if log_path:
        with open(log_path, "wb") as fh:
            fh.write(f"flight at {delay_s}".encode())
    return Probe(delay_s, delay_s < 0.2, "completed", "", 0.0, 1.0, 0.1)


@pytest.mark.slow
def test_the_search_runs_no_more_workers_than_a_round_flies(monkeypatch):
    from concurrent.futures import ThreadPoolExecutor

    from gtm_adaptive import delay_margin

    asked = []

    def pool(workers):
        asked.append(workers)
        return ThreadPoolExecutor(workers)

    monkeypatch.setattr(delay_margin, "probe", fake_probe)
    monkeypatch.setattr(delay_margin, "start_pool", pool)
    result = search(load_scenario(ADJUSTED), resolution_s=0.05, workers=8)
    assert asked == [delay_margin.PARALLEL_PROBES] and result.bracket_s[1] is not None


@pytest.mark.slow
def test_a_second_search_never_replaces_the_first_ones_logs(tmp_path, monkeypatch):
    """The bracket's logs were written to fixed names, replaced by every run."""
    from gtm_adaptive import delay_margin

    monkeypatch.setattr(delay_margin, "probe", fake_probe)
    sc = load_scenario(ADJUSTED)
    first = search(sc, resolution_s=0.05, workers=1, keep_dir=tmp_path).logs
    kept = {p: Path(p).read_bytes() for p in first.values()}
    second = search(sc, resolution_s=0.05, workers=1, keep_dir=tmp_path).logs
    assert set(first) == set(second) == {"stable", "unstable"}
    assert not set(first.values()) & set(second.values())  # new names, even in one second
    assert {p: Path(p).read_bytes() for p in first.values()} == kept
    assert len(list(tmp_path.iterdir())) == 4
    name = second["stable"].rsplit("/", 1)[1]
    assert name.startswith(f"{sc.name}-delay-stable-") and name.endswith(".mcap")


@pytest.mark.slow
def test_a_hangup_ends_the_search_and_its_workers_at_once(tmp_path):
    """After a SIGHUP the pool's workers went on flying, holding the command's pipes open."""
    import os
    import signal
    import subprocess
    import sys
    import time

    proc = subprocess.Popen(
        [sys.executable, "-m", "gtm_adaptive", "delay-margin", str(ADJUSTED), "--no-keep",
         "--quiet", "--workers", "2", "--set", "duration_s=300", "--resolution-s", "0.001"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    children: list[str] = []
    deadline = time.monotonic() + 60
    while len(children) < 2 and time.monotonic() < deadline:
        time.sleep(0.2)
        children = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True,
                                  text=True, check=False).stdout.split()
    assert len(children) >= 2, "the pool did not start"
    time.sleep(1.0)  # flying
    proc.send_signal(signal.SIGHUP)  # the command alone, as a closed terminal's shell may
    _, err = proc.communicate(timeout=30)  # the pipes close: no worker holds them
    assert proc.returncode == 130 and "interrupted" in err and "Traceback" not in err, err
    alive = [c for c in children if os.path.exists(f"/proc/{c}")
             and "State:\tZ" not in Path(f"/proc/{c}/status").read_text()]
    assert not alive
