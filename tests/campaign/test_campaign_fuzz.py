"""Property-based fuzzing of campaign files and campaign folders.

Campaign files (random and mutated text, documents of random values, random bytes, base
scenarios that are not files): the only outcomes allowed are a campaign whose first cases
validate or are refused, or the project's :class:`CampaignError` with a one-line message.

Campaign folders (random files of the campaign's own names, random bytes, partial and valid
Parquet parts and JSON, folders, links pointing outside, pipes): ``campaign-report`` and the
campaign's claim of the folder either succeed or refuse with exit 2 and one line, never a
traceback, and nothing outside the folder is written (the links' targets are checked byte for
byte, and the folders around it stay as they were).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

import campaign_support as support
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parents[1] / "scenario"))
from test_scenario_fuzz import FUZZ, TOKENS, values

from gtm_adaptive.campaign import engine, table
from gtm_adaptive.campaign.spec import CampaignError, load_campaign, parse_campaign
from gtm_adaptive.cli import main
from gtm_adaptive.scenario import to_toml

BASE = support.BASE
SHIPPED = {p.name: p.read_text() for p in sorted((BASE.parent / "campaigns").glob("*.toml"))}
CAMPAIGN_KEYS = ["name", "description", "scenario", "measure", "set", "combine", "n", "seed",
                 "keep_logs", "axes", "delay_margin", "margins", "report", "key", "values",
                 "start", "stop", "step", "count", "scale", "label", "resolution_s",
                 "max_delay_s", "plant", "axis", "metrics"]
CAMPAIGN_TOKENS = [*TOKENS, *CAMPAIGN_KEYS, "[[axes]]\n", "[delay_margin]\n", "[report]\n",
                   '"damage.severity"', '"adaptation.mode"', '"all"', '"grid"', '"random"',
                   '"latin_hypercube"', '"log"', '["fly"]', '["fly", "delay_margin"]',
                   f'"{BASE}"', '"/dev/zero"', '"/dev/null"', '"."', '"nowhere.toml"',
                   "1e308", "-1e308", "1e-300", "1000000", "2147483648"]
campaign_text = st.lists(st.sampled_from(CAMPAIGN_TOKENS), max_size=40).map("".join)
SCENARIOS = [str(BASE), "/dev/zero", "/dev/null", "/", "nowhere.toml", "a\x00b", ".", "..",
             "fifo.toml", "loop.toml"]


def outcome(text: str, base_dir: Path, cases: int = 2) -> None:
    """Parse ``text`` and validate its first ``cases``: a campaign, or a one-line refusal."""
    try:
        campaign = parse_campaign(text, source="fuzz.toml", base_dir=base_dir)
        for i, _case in enumerate(campaign.iter_cases()):
            if i + 1 >= cases:
                break
    except CampaignError as exc:
        message = str(exc)
        assert message and "\n" not in message, repr(message)
        message.encode("utf-8")


@contextlib.contextmanager
def odd_files():
    """A folder with the odd files a campaign may name: a pipe and a loop of links."""
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        os.mkfifo(folder / "fifo.toml")
        os.symlink("loop.toml", folder / "loop.toml")
        yield folder


@FUZZ
@given(campaign_text)
def test_random_campaign_text_loads_or_is_refused(text):
    with odd_files() as folder:
        outcome(text, folder)
        outcome(f'scenario = "{BASE}"\n' + text, folder)


@pytest.mark.slow
@FUZZ
@given(st.sampled_from(sorted(SHIPPED)), st.data())
def test_mutated_shipped_campaigns_load_or_are_refused(name, data):
    text = SHIPPED[name].replace('"../', f'"{BASE.parent}/')
    for _ in range(data.draw(st.integers(1, 3))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 20)))
        token = data.draw(st.sampled_from(CAMPAIGN_TOKENS))
        text = data.draw(st.sampled_from([text[:i] + token + text[i:], text[:i] + text[j:],
                                          text[:i] + token + text[j:]]))
    with odd_files() as folder:
        outcome(text, folder)


axis_documents = st.dictionaries(st.sampled_from(CAMPAIGN_KEYS[13:21]), values, max_size=5)


@pytest.mark.slow
@settings(FUZZ, max_examples=80)
@given(st.dictionaries(st.sampled_from(CAMPAIGN_KEYS[:13]), values, max_size=6),
       st.lists(axis_documents, max_size=3), st.sampled_from(SCENARIOS))
def test_campaign_documents_of_random_values_load_or_are_refused(doc, axes, scenario):
    doc = {**doc, "scenario": scenario}
    if axes:
        doc["axes"] = axes
    with odd_files() as folder:
        outcome(to_toml(doc), folder)


@settings(FUZZ, max_examples=40)
@given(st.one_of(st.binary(max_size=200), campaign_text.map(
    lambda t: t.encode("utf-8", "surrogatepass"))))
def test_random_campaign_files_load_or_are_refused(data):
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "c.toml"
        path.write_bytes(data)
        try:
            load_campaign(path)
        except CampaignError as exc:
            assert "\n" not in str(exc)


# --- folders --------------------------------------------------------------------------------

NAMES = ["campaign.toml", "campaign.json", "runs.json", "results.parquet", "report.md",
         "figure.png", ".campaign.lock", ".gtm-adaptive-campaign", "parts", "logs",
         "parts/part-0.parquet", "parts/part-1.parquet", "parts/.part-2.parquet.1-x.tmp",
         "logs/case-000000-abcdef01.mcap", "logs/.case-000000-x.mcap.1-y.partial", "notes.txt"]
KINDS = ["bytes", "json", "parquet", "partial parquet", "empty", "folder", "link to a file",
         "link to a folder", "link to /dev/zero", "pipe"]


def _parquet(rows: list[dict]) -> bytes:
    buf = io.BytesIO()
    pq.write_table(table.rows_table(rows) if rows else pa.table({"x": [1]}), buf)
    return buf.getvalue()


@st.composite
def folder_contents(draw):
    """What a damaged or hostile campaign folder holds: (relative name, kind, content)."""
    entries = []
    for name in draw(st.lists(st.sampled_from(NAMES), max_size=8, unique=True)):
        kind = draw(st.sampled_from(KINDS))
        if kind == "json":
            content = json.dumps(draw(st.one_of(values, st.fixed_dictionaries(
                {"name": values, "cases": st.lists(st.fixed_dictionaries(
                    {"id": st.one_of(st.text(max_size=4), values), "index": values}),
                    max_size=3), "axes": values, "report": values, "measures": values})))).encode()
        elif kind in ("parquet", "partial parquet"):
            rows = draw(st.lists(st.fixed_dictionaries(
                {"case.id": st.one_of(st.sampled_from(["a", "b"]), st.integers(0, 3)),
                 "case.status": st.sampled_from(["ok", "failed", None]),
                 "fly.rms_error_dps.q": st.one_of(st.floats(), st.text(max_size=3)),
                 "damage.severity": st.one_of(st.floats(), st.integers(-5, 5), st.none(),
                                              st.text(max_size=3))}), max_size=3))
            content = _parquet(rows)
            if kind == "partial parquet":
                content = content[:draw(st.integers(0, len(content)))]
        elif kind == "bytes":
            content = draw(st.binary(max_size=64))
        else:
            content = b""
        entries.append((name, kind, content))
    return entries


def _make(root: Path, entries) -> None:
    outside = root / "outside"
    for name, kind, content in entries:
        path = root / "out" / name
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
        except OSError:  # its folder is a file, a pipe or a link drawn before
            continue
        if not path.parent.is_dir() or path.parent.is_symlink():
            continue
        if path.is_symlink() or path.is_file():
            path.unlink()
        elif path.is_dir():
            shutil.rmtree(path)
        elif path.exists():
            continue
        if kind == "folder":
            path.mkdir()
        elif kind == "link to a file":
            os.symlink(outside / "target", path)
        elif kind == "link to a folder":
            os.symlink(outside / "folder", path)
        elif kind == "link to /dev/zero":
            os.symlink("/dev/zero", path)
        elif kind == "pipe":
            os.mkfifo(path)
        else:
            path.write_bytes(content)


def _snapshot(root: Path) -> dict:
    """Everything outside ``root/out``: names, kinds and bytes."""
    seen = {}
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root)
        if rel.parts[0] == "out":
            continue
        seen[str(rel)] = p.read_bytes() if p.is_file() and not p.is_symlink() else p.is_dir()
    return seen


def _check_messages(err: str) -> None:
    assert "Traceback" not in err, err
    for line in err.splitlines():
        assert line.startswith(("gtm-adaptive campaign-report: ", "gtm-adaptive campaign: ")), err


@pytest.mark.slow
@settings(FUZZ, max_examples=40)
@given(folder_contents(), st.booleans(), st.booleans())
def test_campaign_folders_of_any_content_report_or_refuse_and_stay_inside(entries, resume,
                                                                         measured):
    with tempfile.TemporaryDirectory() as d:
        root = Path(d)
        (root / "outside" / "folder").mkdir(parents=True)
        (root / "outside" / "target").write_text("precious\n")
        (root / "out").mkdir()
        campaign_path = support.write_campaign(root / "c.toml", '[[axes]]\nkey = '
                                               '"damage.severity"\nvalues = [0.0]\n',
                                               ["duration_s=3.0"])
        if measured:  # damage a campaign's folder, not only an empty one
            case = engine.prepare(load_campaign(campaign_path), root / "out", False)[0][0]
            table.PartWriter(root / "out").write([{"case.id": case.id, "case.index": 0,
                                                   "case.status": "ok"}])
        _make(root, entries)
        before = _snapshot(root)
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            assert main(["campaign-report", str(root / "out")]) in (0, 2)
        _check_messages(err.getvalue())
        try:  # what a campaign does before its first case: claim the folder and write into it
            engine.prepare(load_campaign(campaign_path), root / "out", resume)
        except CampaignError as exc:
            assert "\n" not in str(exc)
        after = _snapshot(root)
        assert after == before, "a file outside the campaign folder changed"
        shutil.rmtree(root / "out")
