"""Campaign cases that keep their MCAP logs (``keep_logs``, ``--keep-logs``): the logs are the
flights of ``fly`` alone, survive a resume, and a log that cannot be written fails its case
only."""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path

import campaign_support as support
import pytest
from campaign_support import rows_of
from regression_digests import values_digest as payload_digest

from gtm_adaptive.campaign import engine, logs
from gtm_adaptive.campaign.measures import run_batch
from gtm_adaptive.campaign.spec import load_campaign
from gtm_adaptive.cli import main
from gtm_adaptive.flightlog import read_flight

BASE = support.BASE
#: Short flights: damage at 1 s, a 1 s pitch doublet at 1 s.
SHORT = ["duration_s=4.0", "damage.time_s=1.0", "commands.q[0].start_s=1.0",
         "commands.q[0].half_period_s=1.0"]


def write_campaign(path: Path, body: str, overrides=SHORT) -> Path:
    return support.write_campaign(path, body, overrides)


def severities(*values: float) -> str:
    return f'[[axes]]\nkey = "damage.severity"\nvalues = [{", ".join(map(repr, values))}]\n'


def fly_alone(row: dict, path: Path) -> Path:
    args = [a for s in row["case.overrides"] for a in ("--set", s)]
    assert main(["fly", str(BASE), *args, "--mcap", str(path), "--quiet"]) == 0
    return path


def file_state(path: Path) -> tuple:
    st = path.stat()
    return st.st_ino, st.st_mtime_ns, st.st_size, payload_digest(path)


def test_log_names_sort_by_index_and_never_take_a_finished_cases_log():
    assert logs.log_name(3, "0123456789abcdef0123") == "case-000003-01234567.mcap"
    names = [logs.log_name(i, "ff" * 10) for i in (10, 2, 100, 1)]
    assert sorted(names) == [logs.log_name(i, "ff" * 10) for i in (1, 2, 10, 100)]
    taken = {"logs/case-000003-01234567.mcap"}
    assert logs.log_name(3, "0123456789abcdef0123", taken) == \
        "case-000003-0123456789abcdef0123.mcap"


@pytest.mark.slow
def test_kept_logs_are_the_flights_of_fly_alone(tmp_path, client, capsys):
    path = write_campaign(tmp_path / "c.toml", """keep_logs = true
measure = ["fly", "delay_margin"]
[delay_margin]
resolution_s = 0.1
max_delay_s = 0.3
[[axes]]
key = "adaptation.mode"
values = ["tuned", "fixed"]
""")
    out = tmp_path / "out"
    out.mkdir()
    result = engine.run(load_campaign(path), out, client)
    assert result.ok == 2 and result.failed == 0
    rows = rows_of(out)
    names = [logs.log_name(r["case.index"], r["case.id"]) for r in rows]
    assert [r["fly.log"] for r in rows] == [f"logs/{n}" for n in names]
    # one log per case: the probe flights of the delay-margin search keep none
    assert sorted(p.name for p in (out / "logs").iterdir()) == sorted(names)
    assert all(r["delay_margin.n_probes"] >= 2 for r in rows)
    for r in rows:
        log = out / r["fly.log"]
        rec = read_flight(log)
        assert not rec.truncated and rec.warnings == []
        assert rec.status["status"] == r["fly.status"] == "completed"
        assert rec.data.n == r["fly.steps"] == 481  # 4 s at 120 Hz and the first step
        alone = fly_alone(r, tmp_path / f"alone-{r['case.index']}.mcap")
        assert payload_digest(log) == payload_digest(alone)
    capsys.readouterr()
    # the two cases are different flights: the comparison can tell them apart
    assert payload_digest(out / rows[0]["fly.log"]) != payload_digest(out / rows[1]["fly.log"])


@pytest.mark.slow
def test_resume_keeps_the_logs_of_done_cases_and_writes_fresh_ones(tmp_path, client, capsys):
    out = tmp_path / "out"
    out.mkdir()
    # a case measured without its log ...
    engine.run(load_campaign(write_campaign(tmp_path / "a.toml", severities(0.0))), out, client)
    assert "fly.log" not in rows_of(out)[0] and not (out / "logs").exists()
    # ... flies again when the campaign keeps logs; the new case flies with its log
    kept = write_campaign(tmp_path / "b.toml", "keep_logs = true\n" + severities(0.0, 1.0))
    result = engine.run(load_campaign(kept), out, client, resume=True)
    assert result.skipped == 0 and result.submitted == 2 and result.ok == 2
    first = {r["damage.severity"]: out / r["fly.log"] for r in rows_of(out)}
    before = {s: file_state(p) for s, p in first.items()}

    # the edited campaign adds a case, whose last run was killed: it left a partial log and a
    # whole log under its name without its row (killed between the two)
    edited = load_campaign(write_campaign(tmp_path / "c.toml", severities(0.0, 0.5, 1.0)))
    new = next(c for c in edited.cases() if c.values["damage.severity"] == 0.5)
    name = logs.log_name(new.index, new.id)
    partial = out / "logs" / f".{name}.12345-deadbeef{logs.PARTIAL}"
    partial.write_bytes(b"\x89MCAP0\r\n half a log")
    (out / "logs" / name).write_bytes(b"\x89MCAP0\r\n a log without its row")
    assert main(["campaign", str(tmp_path / "c.toml"), "--out", str(out), "--resume",
                 "--keep-logs", "--workers", "2", "--dashboard-address", "127.0.0.1:0", "--quiet",
                 "--no-report"]) == 0
    capsys.readouterr()
    runs = json.loads((out / "runs.json").read_text())
    assert runs[-1]["skipped"] == 2 and runs[-1]["submitted"] == 1
    rows = {r["damage.severity"]: r for r in rows_of(out)}
    assert sorted(rows) == [0.0, 0.5, 1.0]
    # the done cases keep their logs, untouched; the new case has a fresh, whole log
    assert {s: file_state(out / rows[s]["fly.log"]) for s in first} == before
    assert rows[0.5]["fly.log"] == f"logs/{name}"
    rec = read_flight(out / rows[0.5]["fly.log"])
    assert not rec.truncated and rec.data.n == rows[0.5]["fly.steps"]
    assert not partial.exists()
    assert sorted(p.name for p in (out / "logs").iterdir()) == sorted(
        Path(r["fly.log"]).name for r in rows.values())


@pytest.mark.slow
def test_an_unwritable_logs_folder_gives_failed_rows_with_the_reason(tmp_path, client):
    path = write_campaign(tmp_path / "c.toml", "keep_logs = true\n" + severities(0.0, 1.0),
                          ["duration_s=3.0"])
    out = tmp_path / "out"
    out.mkdir()

    def no_logs_folder(payloads):  # as on a worker where DIR/logs cannot be made
        folder = Path(payloads[0]["log"]["folder"])
        with contextlib.suppress(OSError):
            folder.rmdir()
            folder.write_text("not a folder")
        return run_batch(payloads)

    result = engine.run(load_campaign(path), out, client, task=no_logs_folder)
    assert result.failed == 2 and result.ok == 0 and not result.interrupted
    for r in rows_of(out):
        assert r["case.status"] == "failed"
        assert r["case.error"].startswith("FlightLogError: cannot write the case's flight log")
        assert f"logs{os.sep}case-" in r["case.error"] and "cannot create its folder" in \
            r["case.error"]
    # once the folder can be written, --resume runs the failed cases with their logs
    (out / "logs").unlink()
    result = engine.run(load_campaign(path), out, client, resume=True)
    assert result.ok == 2 and result.skipped == 0
    assert all(read_flight(out / r["fly.log"]).data.n == r["fly.steps"] for r in rows_of(out))
