"""Campaigns on real Dask clusters: a LocalCluster of worker processes, a cluster started by hand
with ``dask scheduler`` and ``dask worker``, a run killed and resumed, a worker that dies, and
the equality of a campaign's row with the same scenario run alone."""

from __future__ import annotations

import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import campaign_support as support
import pytest
from campaign_support import rows_of

from gtm_adaptive.campaign import engine
from gtm_adaptive.campaign.spec import flatten, load_campaign
from gtm_adaptive.cli import main

BASE = support.BASE
VENV_BIN = Path(sys.executable).parent
#: A short flight whose delay-margin search still brackets a delay: damage at 1 s, a 1 s pitch
#: doublet at 1 s, 12 s of flight (the criterion compares the last 5 s with the 5 s before).
SHORT = ["duration_s=12.0", "damage.time_s=1.0", "commands.q[0].start_s=1.0",
         "commands.q[0].half_period_s=1.0"]
#: Columns that differ between two runs of the same case.
VOLATILE = ("case.wall_s", "case.cpu_s", "case.started", "case.worker", "case.attempts")


def write_campaign(path: Path, body: str, overrides=SHORT) -> Path:
    return support.write_campaign(path, body, overrides)


def stable(row: dict) -> dict:
    return {k: v for k, v in row.items() if k not in VOLATILE}


# ---------------------------------------------------------------------------------------------
# a campaign on a LocalCluster, and its rows against the commands run alone


@pytest.fixture(scope="module")
def measured(tmp_path_factory, client):
    folder = tmp_path_factory.mktemp("measured")
    path = write_campaign(folder / "c.toml", """
measure = ["fly", "delay_margin", "margins"]
[delay_margin]
resolution_s = 0.04
max_delay_s = 0.3
[[axes]]
key = "adaptation.mode"
values = ["tuned", "fixed"]
[[axes]]
key = "trim.altitude_ft"
values = [15000.0, 45000.0]
""")
    out = folder / "out"
    out.mkdir()
    campaign = load_campaign(path)
    result = engine.run(campaign, out, client)
    return campaign, result, out


@pytest.mark.slow
def test_local_cluster_campaign_gives_one_row_per_case(measured):
    _campaign, result, out = measured
    rows = rows_of(out)
    assert [r["case.index"] for r in rows] == [0, 1, 2, 3]
    assert len({r["case.id"] for r in rows}) == 4
    assert result.workers == 2 and result.submitted == 4 and not result.interrupted
    assert [(r["adaptation.mode"], r["trim.altitude_ft"]) for r in rows] == [
        ("tuned", 15000.0), ("tuned", 45000.0), ("fixed", 15000.0), ("fixed", 45000.0)]
    # the keys the campaign's set changes differ from the base in every case: columns too
    assert all(r["duration_s"] == 12.0 and r["damage.time_s"] == 1.0
               and r["commands.q[0].half_period_s"] == 1.0 for r in rows)
    assert "trim.mach" not in rows[0]  # the same in every case as in the base
    workers = {r["case.worker"] for r in rows if r["case.worker"]}
    assert all(re.fullmatch(r".+:\d+", w) for w in workers)
    assert all(w.split(":")[1] != str(os.getpid()) for w in workers)  # worker processes
    for r in rows:
        assert r["version.gtm_adaptive"] and r["version.source_revision"]


@pytest.mark.slow
def test_a_case_that_cannot_trim_is_a_failed_row_and_the_others_are_measured(measured):
    _, result, out = measured
    rows = rows_of(out)
    high = [r for r in rows if r["trim.altitude_ft"] == 45000.0]
    low = [r for r in rows if r["trim.altitude_ft"] == 15000.0]
    assert all(r["case.status"] == "failed" and "TrimError" in r["case.error"]
               and "45,000 ft" in r["case.error"] for r in high)
    assert all(r["case.status"] == "ok" and r["case.error"] is None for r in low)
    assert result.failed == 2 and result.ok == 2


@pytest.mark.slow
def test_campaign_row_equals_fly_json_of_the_same_scenario(measured, capsys):
    _, _, out = measured
    for r in (r for r in rows_of(out) if r["case.status"] == "ok"):
        args = [a for s in r["case.overrides"] for a in ("--set", s)]
        assert main(["fly", str(BASE), *args, "--json", "--no-log", "--quiet"]) == 0
        alone = json.loads(capsys.readouterr().out)
        alone.pop("logs")
        # the JSON's note of its non-finite values is print_json's; a column without a value
        # in any row is left out of the table (no column of the null type)
        expected = {k: v for k, v in flatten(alone, "fly").items()
                    if not k.startswith("fly.non_finite.") and (v is not None or k in r)}
        got = {k: v for k, v in r.items() if k.startswith("fly.")}
        assert got == {**{k: None for k in got}, **expected}
        assert r["fly.rms_error_dps.q"] > 0 and r["fly.status"] == "completed"


@pytest.mark.slow
def test_campaign_row_equals_delay_margin_json_of_the_same_scenario(measured, capsys):
    _, _, out = measured
    for r in (r for r in rows_of(out) if r["case.status"] == "ok"):
        args = [a for s in r["case.overrides"] for a in ("--set", s)]
        main(["delay-margin", str(BASE), *args, "--json", "--no-keep", "--workers", "1",
              "--resolution-s", "0.04", "--max-delay-s", "0.3", "--quiet"])
        alone = json.loads(capsys.readouterr().out)
        lo, hi = alone["bracket_s"]
        assert lo is not None and hi is not None  # a real bracket, not a degenerate one
        assert r["delay_margin.tolerated_delay_s"] == alone["tolerated_delay_s"]
        assert r["delay_margin.bracket_s"] == [lo, hi]
        assert r["delay_margin.tdm_estimate_s"] == alone["tdm_estimate_s"]
        assert r["delay_margin.resolution_s"] == alone["resolution_s"]
        assert r["delay_margin.unstable_without_delay"] is False
        assert r["delay_margin.probes"] == alone["probes"]  # a list of structs


@pytest.mark.slow
def test_campaign_row_equals_margins_json_at_the_cases_gain(measured, capsys):
    _, _, out = measured
    for r in (r for r in rows_of(out) if r["case.status"] == "ok"):
        args = [a for s in r["case.overrides"] for a in ("--set", s)]
        g = r["margins.gamma_alpha0"]
        assert main(["margins", str(BASE), *args, "--gamma-alpha0", "--gammas", repr(g),
                     "--off-nominal", "--mimo", "--json"]) == 0
        row = json.loads(capsys.readouterr().out)["rows"][0]
        expected = flatten(row, "margins")
        got = {k: v for k, v in r.items() if k.startswith("margins.") and k != "margins.axis"}
        assert got == expected
    tuned = next(r for r in rows_of(out) if r["adaptation.mode"] == "tuned")
    assert tuned["margins.pm_deg"] == pytest.approx(45.0, abs=1e-6)  # the tuner's target


@pytest.mark.slow
def test_report_marks_the_failed_cases(measured):
    from gtm_adaptive.campaign.report import write_report

    _, _, out = measured
    text = write_report(out).read_text()
    assert "2 failed" in text and "TrimError" in text
    assert (out / "figure.png").stat().st_size > 10_000


# ---------------------------------------------------------------------------------------------
# a worker that dies


@pytest.mark.slow
def test_a_case_whose_worker_dies_is_retried_once_alone(tmp_path, client):
    from gtm_adaptive.campaign.measures import run_batch

    marker = tmp_path / "died-once"

    def dying_task(payloads):
        for p in payloads:
            if p["index"] == 1 and not os.path.exists(marker):  # dies on the first attempt
                open(marker, "w").close()
                os._exit(3)
            if p["index"] == 2:  # dies every time
                os._exit(4)
        return run_batch(payloads)

    path = write_campaign(tmp_path / "c.toml", '[[axes]]\nkey = "damage.severity"\n'
                          'values = [0.0, 0.5, 1.0, 0.25]\n', ["duration_s=3.0"])
    out = tmp_path / "out"
    out.mkdir()
    result = engine.run(load_campaign(path), out, client, batch_size=2, task=dying_task)
    rows = {r["case.index"]: r for r in rows_of(out)}
    assert sorted(rows) == [0, 1, 2, 3]
    assert rows[1]["case.status"] == "ok" and rows[1]["case.attempts"] == 2
    assert rows[2]["case.status"] == "failed" and "died again" in rows[2]["case.error"]
    assert rows[0]["case.status"] == rows[3]["case.status"] == "ok"
    assert result.retried == 4 and result.failed == 1  # both batches were split
    # the workers that died are named in the run's result and notes, not passed over
    assert len(result.workers_left) >= 2 and len(set(result.workers_left)) == len(
        result.workers_left)


# ---------------------------------------------------------------------------------------------
# killed midway and resumed


@pytest.mark.slow
def test_killed_campaign_resumed_gives_the_straight_table_with_no_case_twice(tmp_path, client):
    path = write_campaign(tmp_path / "c.toml", """
[[axes]]
key = "damage.severity"
start = 0.0
stop = 1.0
count = 8
[[axes]]
key = "adaptation.mode"
values = ["tuned", "fixed"]
""", ["duration_s=6.0"])
    straight = tmp_path / "straight"
    straight.mkdir()
    engine.run(load_campaign(path), straight, client)

    killed = tmp_path / "killed"
    proc = subprocess.Popen(
        [str(VENV_BIN / "gtm-adaptive"), "campaign", str(path), "--out", str(killed),
         "--workers", "1", "--batch-size", "1", "--dashboard-address", "127.0.0.1:0", "--quiet"],
        start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if len(list((killed / "parts").glob("part-*.parquet"))) >= 3:
                break
            time.sleep(0.02)
        assert proc.poll() is None, "the campaign ended before it could be killed"
    finally:
        with_group = proc.poll() is None
        if with_group:
            os.killpg(proc.pid, signal.SIGKILL)  # the campaign and its worker processes
        proc.wait(30)
    parts_before = len(list((killed / "parts").glob("part-*.parquet")))
    assert 3 <= parts_before < 16
    assert not (killed / "results.parquet").exists()  # killed: nothing gathered, parts kept

    assert main(["campaign", str(path), "--out", str(killed)]) == 2  # refused without --resume
    assert main(["campaign", str(path), "--out", str(killed), "--resume", "--workers", "2",
                 "--dashboard-address", "127.0.0.1:0", "--quiet", "--no-report"]) == 0
    runs = json.loads((killed / "runs.json").read_text())
    assert runs[-1]["skipped"] == parts_before and runs[-1]["submitted"] == 16 - parts_before
    resumed = rows_of(killed)
    assert len(resumed) == 16 and len({r["case.id"] for r in resumed}) == 16
    assert [stable(r) for r in resumed] == [stable(r) for r in rows_of(straight)]


@pytest.mark.slow
def test_resume_of_an_edited_campaign_flies_only_its_new_cases(tmp_path, client):
    from gtm_adaptive.campaign.spec import CampaignError

    out = tmp_path / "out"
    out.mkdir()
    axis = '[[axes]]\nkey = "damage.severity"\nvalues = [{}]\n'
    first = write_campaign(tmp_path / "a.toml", axis.format("0.0, 1.0"), ["duration_s=3.0"])
    engine.run(load_campaign(first), out, client)
    with pytest.raises(CampaignError, match="--resume"):
        engine.run(load_campaign(first), out, client)
    edited = write_campaign(tmp_path / "b.toml", axis.format("0.0, 0.5, 1.0"), ["duration_s=3.0"])
    result = engine.run(load_campaign(edited), out, client, resume=True)
    assert result.skipped == 2 and result.submitted == 1 and result.ok == 1
    rows = rows_of(out)
    assert [r["damage.severity"] for r in rows] == [0.0, 0.5, 1.0]
    assert [r["case.index"] for r in rows] == [0, 1, 2]


def test_a_folder_another_campaign_runs_into_is_refused(tmp_path, capsys):
    from gtm_adaptive.campaign import table

    path = write_campaign(tmp_path / "c.toml", '[[axes]]\nkey = "damage.severity"\n'
                          'values = [0.0]\n')
    out = tmp_path / "out"
    out.mkdir()
    with table.hold_folder(out):  # as a campaign running in another process holds it
        assert main(["campaign", str(path), "--out", str(out), "--workers", "1"]) == 2
        err = capsys.readouterr().err
        assert "another campaign is running into this folder" in err
        assert f"(process {os.getpid()})" in err and "Traceback" not in err
        assert sorted(p.name for p in out.iterdir()) == [table.LOCK]  # nothing written
    # released when the holder is done, and by the operating system if it dies
    probe = subprocess.run([sys.executable, "-c", (
        "import os, sys; from gtm_adaptive.campaign import table\n"
        "with table.hold_folder(sys.argv[1]): os._exit(0)"), str(out)], check=False)
    assert probe.returncode == 0
    with table.hold_folder(out):
        pass


@pytest.mark.slow
def test_ctrl_c_keeps_every_finished_case_with_one_message(tmp_path):
    # long enough (about a minute on 2 workers) that it cannot finish before the Ctrl-C lands,
    # however long a loaded machine keeps this test from looking at the parts
    path = write_campaign(tmp_path / "c.toml", '[[axes]]\nkey = "damage.severity"\n'
                          'start = 0.0\nstop = 1.0\ncount = 200\n', ["duration_s=20.0"])
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [str(VENV_BIN / "gtm-adaptive"), "campaign", str(path), "--out", str(out),
         "--workers", "2", "--batch-size", "1", "--dashboard-address", "127.0.0.1:0",
         "--no-report"],
        start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if len(list((out / "parts").glob("part-*.parquet"))) >= 2:
                break
            time.sleep(0.02)
        assert proc.poll() is None, "the campaign ended before Ctrl-C"
        os.killpg(proc.pid, signal.SIGINT)  # as a terminal does: the whole process group
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(30)
    assert proc.returncode == 130
    assert "Traceback" not in stderr and stderr.count("interrupted") == 1
    rows = rows_of(out)
    parts = len(list((out / "parts").glob("part-*.parquet")))
    assert 2 <= len(rows) == parts < 200
    assert all(r["case.status"] == "ok" for r in rows)
    assert f"{len(rows)} done" in stdout


# ---------------------------------------------------------------------------------------------
# a cluster made by hand: dask scheduler and two dask workers on 127.0.0.1


@pytest.mark.slow
def test_campaign_on_an_existing_cluster(tmp_path, capsys):
    sched_file = tmp_path / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "1"}
    procs = [subprocess.Popen([str(VENV_BIN / "dask"), "scheduler", "--host", "127.0.0.1",
                               "--port", "0", "--no-dashboard", "--scheduler-file",
                               str(sched_file)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 60
        while not sched_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for _ in range(2):
            procs.append(subprocess.Popen(
                [str(VENV_BIN / "dask"), "worker", address, "--nthreads", "1", "--nworkers",
                 "1", "--no-dashboard", "--host", "127.0.0.1"], env=env,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        path = write_campaign(tmp_path / "c.toml", '[[axes]]\nkey = "adaptation.mode"\n'
                              'values = ["tuned", "fixed", "off"]\n', ["duration_s=3.0"])
        out = tmp_path / "out"
        from distributed import Client

        with Client(address, timeout="20s") as c:  # both workers up before the campaign
            c.wait_for_workers(2, timeout=60)
        assert main(["campaign", str(path), "--out", str(out), "--scheduler", address,
                     "--json", "--quiet"]) == 0
        result = json.loads(capsys.readouterr().out)
        assert result["workers"] == 2 and result["ok"] == 3 and result["failed"] == 0
        rows = rows_of(out)
        assert [r["adaptation.mode"] for r in rows] == ["tuned", "fixed", "off"]
        assert all(r["fly.status"] == "completed" for r in rows)
        assert all(math.isfinite(r["fly.rms_error_dps.q"]) for r in rows)
        assert (out / "report.md").exists()
        # the environment variable names the cluster as the flag does
        os.environ["DASK_SCHEDULER_ADDRESS"] = address
        try:
            assert main(["campaign", str(path), "--out", str(tmp_path / "env"), "--json",
                         "--quiet", "--no-report"]) == 0
        finally:
            del os.environ["DASK_SCHEDULER_ADDRESS"]
        assert json.loads(capsys.readouterr().out)["workers"] == 2
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(10)


def test_unreachable_scheduler_is_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "CONNECT_TIMEOUT_S", 1.0)
    path = write_campaign(tmp_path / "c.toml", "", ["duration_s=3.0"])
    assert main(["campaign", str(path), "--out", str(tmp_path / "o"), "--scheduler",
                 "tcp://127.0.0.1:9", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "--scheduler tcp://127.0.0.1:9" in err and "Traceback" not in err
    # refused before the folder is written: no campaign.json or campaign.toml left behind
    assert not any(p.name.startswith("campaign") for p in (tmp_path / "o").iterdir())


@pytest.mark.slow
def test_a_full_disk_stops_the_run_with_a_message_and_a_resume_finishes(tmp_path, client,
                                                                       monkeypatch, capsys):
    """A full disk while writing the table was a traceback (OSError 28), and one while writing
    a part was reported as a lost scheduler; the parts written are kept either way."""
    import errno

    import pyarrow.parquet as pq

    from gtm_adaptive.campaign import table

    path = write_campaign(tmp_path / "c.toml", '[[axes]]\nkey = "damage.severity"\n'
                          'values = [0.0, 0.5, 1.0]\n', ["duration_s=3.0"])
    out = tmp_path / "out"
    out.mkdir()
    real = pq.write_table
    written = []

    def fills_up(table_, where, *args, **kwargs):
        if len(written) >= 1:  # the first part fits, nothing after it
            raise OSError(errno.ENOSPC, "No space left on device")
        written.append(1)
        return real(table_, where, *args, **kwargs)

    monkeypatch.setattr(table.pq, "write_table", fills_up)
    result = engine.run(load_campaign(path), out, client, batch_size=1)
    assert "No space left on device" in result.error and "kept" in result.error
    assert not result.lost and result.ok == 1
    assert len(list((out / "parts").glob("part-*.parquet"))) == 1
    assert not list(out.rglob("*.tmp"))
    monkeypatch.undo()
    result = engine.run(load_campaign(path), out, client, resume=True)
    assert result.skipped == 1 and result.ok == 2 and not result.error
    assert [r["damage.severity"] for r in rows_of(out)] == [0.0, 0.5, 1.0]
