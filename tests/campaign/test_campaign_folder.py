"""A campaign folder is the campaign's alone: whose folder, which campaign, no links followed,
one writer at a time, every file whole; and ``campaign-report`` on folders of any content.

The folders are made without flying: :func:`engine.prepare` writes what a campaign writes before
its first case, and :class:`table.PartWriter` the rows a finished task writes."""

from __future__ import annotations

import json
import multiprocessing
import os
import resource
import shutil
import signal
import sys
from pathlib import Path

import campaign_support as support
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from campaign_support import rows_of

from gtm_adaptive.campaign import engine, table
from gtm_adaptive.campaign.folder import LOCK, MARKER, Folder, hold
from gtm_adaptive.campaign.spec import load_campaign
from gtm_adaptive.cli import main

SEVERITY = '[[axes]]\nkey = "damage.severity"\nvalues = [{}]\n'


def campaign_file(path: Path, values: str = "0.0, 1.0", body: str = "") -> Path:
    return support.write_campaign(path, body + SEVERITY.format(values), ["duration_s=3.0"])


def measured_folder(tmp_path: Path, name: str = "out", values: str = "0.0, 1.0",
                    rows: int | None = None) -> tuple[Path, object]:
    """A campaign folder as a run leaves it: prepared, with a part of (fake) finished rows."""
    campaign = load_campaign(campaign_file(tmp_path / f"{name}.toml", values))
    out = tmp_path / name
    out.mkdir()
    cases, _ = engine.prepare(campaign, out, resume=False)
    writer = table.PartWriter(out)
    for c in cases[:rows]:
        writer.write([{"case.id": c.id, "case.index": c.index, "case.status": "ok",
                       "damage.severity": c.values["damage.severity"],
                       "fly.rms_error_dps.q": 1.0 + c.index, "fly.rms_error_dps.p": 2.0,
                       "fly.status": "completed"}])
    return out, campaign


def refused(capsys, args, *needles) -> str:
    assert main(args) == 2, args
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") >= 1
    for n in needles:
        assert n in err, err
    return err


# ---------------------------------------------------------------------------------------------
# whose folder, which campaign


def test_a_users_folder_is_refused_naming_what_it_holds_and_left_untouched(tmp_path, capsys):
    path = campaign_file(tmp_path / "c.toml")
    user = tmp_path / "mine"
    user.mkdir()
    files = {"campaign.toml": "my notes\n", "report.md": "# mine\n", "runs.json": "not json",
             "results.parquet": "my table", "data.csv": "1,2\n"}
    for name, text in files.items():
        (user / name).write_text(text)
    before = {p.name: (p.stat().st_mtime_ns, p.read_text()) for p in user.iterdir()}
    refused(capsys, ["campaign", str(path), "--out", str(user), "--workers", "1"],
            "is not a campaign folder", "campaign.toml", "data.csv", "choose another folder")
    refused(capsys, ["campaign", str(path), "--out", str(user), "--resume", "--workers", "1"],
            "is not a campaign folder")
    refused(capsys, ["campaign-report", str(user)], "is not a campaign folder")
    assert {p.name: (p.stat().st_mtime_ns, p.read_text()) for p in user.iterdir()} == before


def test_a_campaign_folder_whose_parts_were_deleted_keeps_its_table(tmp_path, capsys):
    out, campaign = measured_folder(tmp_path)
    table.write_results(out, {c.id: c.index for c in campaign.cases()})
    for part in (out / "parts").iterdir():
        part.unlink()
    (out / "parts").rmdir()
    other = campaign_file(tmp_path / "other.toml", "0.25")
    before = (out / "results.parquet").read_bytes()
    refused(capsys, ["campaign", str(other), "--out", str(out), "--workers", "1"],
            "holds the campaign", "choose another folder")
    assert (out / "results.parquet").read_bytes() == before
    # the table is a source of the cases done: resuming runs none of them again
    assert table.done_ids(out) == {c.id for c in campaign.cases()}
    assert engine.prepare(campaign, out, resume=True)[1] == {c.id for c in campaign.cases()}


def test_resume_with_another_campaigns_file_is_refused_and_changes_nothing(tmp_path, capsys):
    out, _ = measured_folder(tmp_path)
    def state():  # but for the lock each command takes
        return {p.name: p.read_bytes() for p in out.iterdir() if p.is_file() and p.name != LOCK}

    before = state()
    other = campaign_file(tmp_path / "other.toml", "0.25, 0.75")
    err = refused(capsys, ["campaign", str(other), "--out", str(out), "--resume",
                           "--workers", "1"], "holds the campaign \"out\"", "2 cases",
                  "not cases of this file", "damage.severity=0.0", "choose another folder")
    assert "every one of its cases" in err
    # without --resume the refusal does not suggest --resume for another campaign
    err = refused(capsys, ["campaign", str(other), "--out", str(out), "--workers", "1"],
                  "not cases of this file")
    assert "--resume" not in err
    # the same campaign without --resume is told to add it
    refused(capsys, ["campaign", str(tmp_path / "out.toml"), "--out", str(out), "--workers",
                     "1"], "holds the results of this campaign (2 of its 2 cases done); add "
            "--resume")
    assert state() == before


def test_resume_accepts_an_edited_campaign_that_keeps_every_case(tmp_path):
    out, _ = measured_folder(tmp_path)
    wider = load_campaign(campaign_file(tmp_path / "wider.toml", "0.0, 0.5, 1.0"))
    cases, done = engine.prepare(wider, out, resume=True)
    assert len(cases) == 3 and len(done) == 2
    assert json.loads((out / MARKER).read_text())["campaign"] == "out"  # marked once
    assert len(json.loads((out / "campaign.json").read_text())["cases"]) == 3


def test_a_folder_of_an_earlier_version_is_adopted(tmp_path):
    out, campaign = measured_folder(tmp_path)
    (out / MARKER).unlink()  # as written before the marker existed
    assert Folder(out).inspect().kind == "campaign"
    engine.prepare(campaign, out, resume=True)
    assert (out / MARKER).is_file()
    (out / MARKER).unlink()
    (out / "notes.txt").write_text("mine")  # then it is not only a campaign's
    assert Folder(out).inspect().kind == "foreign"


# ---------------------------------------------------------------------------------------------
# links


@pytest.mark.slow
def test_links_inside_the_folder_are_refused_and_nothing_outside_is_written(tmp_path, capsys):
    out, _ = measured_folder(tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    target = outside / "precious"
    target.write_text("precious\n")
    (outside / "logs").mkdir()
    path = str(tmp_path / "out.toml")
    for name in ("campaign.toml", LOCK, "report.md", "runs.json", "logs", "parts"):
        kept = out / f"kept-{name}"
        if (out / name).exists():
            (out / name).rename(kept)
        os.symlink(outside / "logs" if name in ("logs", "parts") else target, out / name)
        args = (["campaign-report", str(out)] if name == "report.md" else
                ["campaign", path, "--out", str(out), "--resume", "--keep-logs", "--workers",
                 "1"])
        refused(capsys, args, "is a symbolic link", name)
        (out / name).unlink()
        if kept.exists():
            kept.rename(out / name)
    assert target.read_text() == "precious\n" and not list((outside / "logs").iterdir())
    # a part that is a link is skipped and named, never read
    os.symlink("/dev/zero", out / "parts" / "part-zzz.parquet")
    assert main(["campaign-report", str(out)]) == 0
    err = capsys.readouterr().err
    assert "skipped" in err and "part-zzz.parquet is a symbolic link" in err


def test_a_log_folder_that_is_a_link_fails_the_case_not_the_target(tmp_path):
    from gtm_adaptive.campaign.logs import CaseLog
    from gtm_adaptive.flightlog import FlightLogError

    (tmp_path / "elsewhere").mkdir()
    os.symlink(tmp_path / "elsewhere", tmp_path / "logs")
    with pytest.raises(FlightLogError, match="is a symbolic link"):
        CaseLog(tmp_path / "logs", "case-000000-x.mcap")
    assert not list((tmp_path / "elsewhere").iterdir())


# ---------------------------------------------------------------------------------------------
# one writer at a time, every file whole


def _report(out: str, result: multiprocessing.Queue) -> None:
    import io

    err = io.StringIO()
    sys.stderr = err
    sys.stdout = io.StringIO()
    rc = main(["campaign-report", out])
    result.put((rc, err.getvalue()))


@pytest.mark.slow
def test_concurrent_reports_each_finish_without_a_traceback(tmp_path):
    out, _ = measured_folder(tmp_path, values="0.0, 0.25, 0.5, 0.75, 1.0")
    (out / "campaign.json").write_text(json.dumps({  # no metric: no figure, a quick report
        **json.loads((out / "campaign.json").read_text()), "measures": []}))
    ctx = multiprocessing.get_context("fork")
    results = ctx.Queue()
    procs = [ctx.Process(target=_report, args=(str(out), results)) for _ in range(8)]
    for p in procs:
        p.start()
    outcomes = [results.get(timeout=120) for _ in procs]
    for p in procs:
        p.join(30)
    assert [rc for rc, _ in outcomes] == [0] * 8, outcomes
    assert not any("Traceback" in err for _, err in outcomes)
    assert len(rows_of(out)) == 5
    assert not [p.name for p in out.rglob("*.tmp")]  # every temporary name renamed or removed


def test_a_report_is_refused_while_a_campaign_runs_into_the_folder(tmp_path, capsys):
    out, _ = measured_folder(tmp_path)
    with hold(out):  # as a campaign running in another process holds it
        refused(capsys, ["campaign-report", str(out)], "another campaign is running into this "
                f"folder (process {os.getpid()})")
    assert not (out / "report.md").exists()
    assert main(["campaign-report", str(out)]) == 0


def _report_with_a_file_limit(out: str, limit: int, result) -> None:
    import io

    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write beyond the limit fails (EFBIG)
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    err = io.StringIO()
    sys.stderr, sys.stdout = err, io.StringIO()
    result.put((main(["campaign-report", out]), err.getvalue()))


def test_a_table_that_cannot_be_written_says_the_parts_are_kept(tmp_path):
    out, _ = measured_folder(tmp_path)
    ctx = multiprocessing.get_context("fork")
    results = ctx.Queue()
    p = ctx.Process(target=_report_with_a_file_limit, args=(str(out), 2048, results))
    p.start()
    rc, err = results.get(timeout=120)
    p.join(30)
    assert rc == 2 and "Traceback" not in err and err.count("\n") == 1, err
    assert "cannot write" in err and "results.parquet" in err and "File too large" in err
    assert "every finished case is kept" in err and "--resume" in err
    assert not (out / "results.parquet").exists()
    assert len(list((out / "parts").glob("part-*.parquet"))) == 2
    # once there is room, gathering again finishes the table
    assert main(["campaign-report", str(out)]) == 0
    assert len(rows_of(out)) == 2


def test_a_part_that_cannot_be_written_stops_the_campaign_with_a_message(tmp_path, monkeypatch):
    out, _ = measured_folder(tmp_path, rows=0)
    writer = table.PartWriter(out)

    def full(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(table.pq, "write_table", full)
    with pytest.raises(table.TableWriteError, match="No space left on device.*parts.*kept"):
        writer.write([{"case.id": "x", "case.status": "ok"}])
    assert not list(out.rglob("*.tmp"))


# ---------------------------------------------------------------------------------------------
# campaign-report on folders of any content


def _json(text: str):
    return lambda out: (out / "campaign.json").write_text(text)


def _part_without(column: str):
    def make(out: Path) -> None:
        t = table.read_parts(out).drop_columns([column])
        for p in (out / "parts").iterdir():
            p.unlink()
        pq.write_table(t, out / "parts" / "part-0.parquet")
    return make


def _only_garbage_table(out: Path) -> None:
    for p in (out / "parts").iterdir():
        p.unlink()
    (out / "results.parquet").write_text("garbage")


def _folder_named(name: str):
    def make(out: Path) -> None:
        (out / name).unlink(missing_ok=True)
        (out / name).mkdir()
    return make


def _figure_folder(out: Path) -> None:  # with the metrics that make the report draw it
    spec = json.loads((out / "campaign.json").read_text())
    (out / "campaign.json").write_text(json.dumps({**spec, "measures": ["fly"]}))
    _folder_named("figure.png")(out)


def _part_of_integer_ids(out: Path) -> None:
    pq.write_table(pa.table({"case.id": [1, 2], "case.status": ["ok", "ok"]}),
                   out / "parts" / "part-99999999999999999999-crafted.parquet")


GARBAGE = {
    "campaign.json a list": (_json("[1, 2]"), 2, "not a JSON object"),
    "campaign.json cases a number": (_json('{"cases": 5}'), 2, "cases: is not a list"),
    "campaign.json axes a string": (_json('{"axes": "x"}'), 2, "axes: is not a list"),
    "campaign.json cases of text": (_json('{"cases": ["a"]}'), 2, "cases[0]: is not a case"),
    "campaign.json report a list": (_json('{"report": [1]}'), 2, "report: is not an object"),
    "campaign.json metrics a number": (_json('{"report": {"metrics": 3}}'), 2,
                                       "report.metrics"),
    "campaign.json measures a number": (_json('{"measures": 3}'), 2, "measures"),
    "campaign.json options a list": (_json('{"options": {"delay_margin": [1]}}'), 2,
                                     "options"),
    "campaign.json name an object": (_json('{"name": {"a": 1}}'), 2, "name: is not text"),
    "campaign.json nested 2,000 deep": (_json("[" * 2000 + "]" * 2000), 2, "cannot be read"),
    "campaign.json not UTF-8": (lambda out: (out / "campaign.json").write_bytes(b"\xff{"), 2,
                                "cannot be read"),
    "campaign.json a folder": (_folder_named("campaign.json"), 2, "campaign.json is a directory"),
    "parts without case.id": (_part_without("case_id"), 2, "has no case_id column"),
    "parts without case.status": (_part_without("case_status"), 2,
                                  "has no case_status column"),
    "a garbage table and no parts": (_only_garbage_table, 2, "not a readable Parquet table"),
    "figure.png a folder": (_figure_folder, 2, "figure.png is a directory"),
    "report.md a folder": (_folder_named("report.md"), 2, "report.md is a directory"),
    "results.parquet a folder": (_folder_named("results.parquet"), 2,
                                 "results.parquet is a directory"),
    "a part whose case.id is integers": (_part_of_integer_ids, 0, "holds int64, not text"),
    "a garbage part": (lambda out: (out / "parts" / "part-x.parquet").write_bytes(b"PAR1xPAR1"),
                       0, "part-x.parquet: it is not a readable Parquet table"),
    "a FIFO as a part": (lambda out: os.mkfifo(out / "parts" / "part-fifo.parquet"), 0,
                         "part-fifo.parquet is a pipe"),
    "runs.json of the wrong shape": (lambda out: (out / "runs.json").write_text(
        '[{"submitted": "x"}, 3]'), 0, ""),
    "runs.json an object": (lambda out: (out / "runs.json").write_text('{"a": 1}'), 0, ""),
}


@pytest.fixture(scope="module")
def plain_folder(tmp_path_factory):
    """A measured folder whose campaign draws no figure (no metric): quick to report on."""
    out, _ = measured_folder(tmp_path_factory.mktemp("plain"))
    (out / "campaign.json").write_text(json.dumps({
        **json.loads((out / "campaign.json").read_text()), "measures": []}))
    return out


@pytest.mark.parametrize("name", sorted(GARBAGE))
def test_campaign_report_on_a_damaged_folder_reports_or_refuses_with_a_message(
        tmp_path, capsys, plain_folder, name):
    out = tmp_path / "out"
    shutil.copytree(plain_folder, out, symlinks=True)
    damage, code, needle = GARBAGE[name]
    damage(out)
    assert main(["campaign-report", str(out)]) == code
    err = capsys.readouterr().err
    assert "Traceback" not in err and needle in err, err
    if code == 0:
        assert (out / "report.md").is_file()
        assert len(rows_of(out)) == 2  # the crafted part is skipped; the others reported
        # and a resume is not blocked by it either
        assert len(table.done_ids(out)) == 2
