"""The campaign table: parts written atomically, gathered with each case once (no cluster)."""

from __future__ import annotations

import pyarrow.parquet as pq

from gtm_adaptive.campaign import table


def row(cid: str, status: str = "ok", **extra) -> dict:
    return {"case.id": cid, "case.index": 0, "case.status": status, **extra}


def test_two_writers_of_one_process_in_one_second_keep_both_parts(tmp_path):
    a, b = table.PartWriter(tmp_path), table.PartWriter(tmp_path)
    a.write([row("x", v=1.0)])
    b.write([row("y", v=2.0)])
    t = table.read_parts(tmp_path)
    assert sorted(t.column("case_id").to_pylist()) == ["x", "y"]
    assert not list((tmp_path / table.PARTS).glob("*.tmp"))


def test_parts_with_other_columns_and_types_gather_into_one_table(tmp_path):
    w = table.PartWriter(tmp_path)
    w.write([row("a", n=1), row("b", n=2)])  # an integer column
    w.write([row("c", n=2.5, only_here="text")])  # the same column as float, and a new one
    w.write([row("d", status="failed", error="boom")])  # a failed row without the measures
    t = table.gather(tmp_path, {"a": 0, "b": 1, "c": 2, "d": 3})
    rows = t.to_pylist()
    assert [r["case_id"] for r in rows] == ["a", "b", "c", "d"]
    assert [r["n"] for r in rows] == [1.0, 2.0, 2.5, None]
    assert rows[2]["only_here"] == "text" and rows[0]["only_here"] is None
    assert [r["case_index"] for r in rows] == [0, 1, 2, 3]


def test_each_case_once_its_ok_row_first_and_only_the_campaigns_cases(tmp_path):
    w = table.PartWriter(tmp_path)
    w.write([row("a", status="failed", error="first")])
    w.write([row("a", v=1.0), row("b", status="failed", error="first")])
    w.write([row("a", status="failed", error="later"), row("b", status="failed", error="later")])
    w.write([row("old", v=9.0)])
    assert table.done_ids(tmp_path) == {"a", "old"}
    path = table.write_results(tmp_path, {"b": 0, "a": 1})
    rows = pq.read_table(path).to_pylist()
    assert [(r["case_id"], r["case_status"]) for r in rows] == [("b", "failed"), ("a", "ok")]
    assert rows[0]["error"] == "later" and rows[1]["v"] == 1.0


def test_a_column_of_mixed_types_is_kept_as_json_text(tmp_path):
    w = table.PartWriter(tmp_path)
    w.write([row("a", mixed=1.5), row("b", mixed="text"), row("c", mixed=None)])
    rows = table.read_parts(tmp_path).to_pylist()
    assert [r["mixed"] for r in rows] == ["1.5", '"text"', None]


def _measured_row(cid: str, severity: float, **extra) -> dict:
    """A row as a worker measures it (keyed by JSON path)."""
    return {"case.id": cid, "case.index": 0, "case.status": "ok", "case.error": None,
            "case.started": 1.7e9 + severity, "case.wall_s": 1.5, "damage.severity": severity,
            "fly.rms_error_dps.q": 0.1 + severity, "fly.only_null": None,
            "delay_margin.tolerated_delay_s": 0.1, "delay_margin.bracket_s": [0.1, None],
            "delay_margin.probes": [{"delay_s": 0.0, "stable": True, "verdict": "settled",
                                     "tdm_estimate_s": None},
                                    {"delay_s": 0.2, "stable": False, "verdict": "growing",
                                     "tdm_estimate_s": 0.3}], **extra}


def test_the_table_is_queried_unquoted_in_sql_and_pandas_with_typed_described_columns(tmp_path):
    import datetime

    import duckdb
    import pandas
    import pyarrow as pa

    from gtm_adaptive.campaign.columns import plain_rows

    w = table.PartWriter(tmp_path)
    w.write([_measured_row("a", 0.5)])
    w.write([_measured_row("b", 1.0, **{"case.error": None})])
    path = table.write_results(tmp_path, {"a": 0, "b": 1})
    t = pq.read_table(path)
    schema = t.schema
    assert not any(pa.types.is_null(f.type) for f in schema)  # no column of the null type
    assert "fly_only_null" not in schema.names and schema.field("case_error").type == pa.string()
    assert schema.field("case_started").type == pa.timestamp("us", tz="UTC")
    probe = schema.field("delay_margin_probes").type
    assert pa.types.is_list(probe) and pa.types.is_struct(probe.value_type)
    meta = schema.field("fly_rms_error_dps_q").metadata
    assert meta[b"unit"] == b"deg/s" and meta[b"path"] == b"fly.rms_error_dps.q"
    assert b"fly --json" in meta[b"description"]
    assert schema.field("delay_margin_bracket_s").metadata[b"unit"] == b"s"
    got = duckdb.sql(f"SELECT case_id, damage_severity, delay_margin_probes[2].verdict AS v, "
                     f"case_started FROM '{path}' WHERE fly_rms_error_dps_q > 1 "
                     "AND case_status = 'ok'").fetchall()
    assert [(r[0], r[1], r[2]) for r in got] == [("b", 1.0, "growing")]
    assert got[0][3] == datetime.datetime.fromtimestamp(1.7e9 + 1.0, datetime.UTC)
    df = pandas.read_parquet(path)
    assert df.query("damage_severity < 1 and case_status == 'ok'")["case_id"].tolist() == ["a"]
    rows = plain_rows(t)  # back to the measured paths, the start in Unix seconds
    assert rows[1]["case.started"] == 1.7e9 + 1.0 and rows[0]["delay_margin.bracket_s"] == [
        0.1, None]


def test_a_part_of_the_older_dotted_layout_is_read_as_todays(tmp_path):
    import json

    import pyarrow as pa

    (tmp_path / table.PARTS).mkdir()
    old = pa.table({"case.id": ["a"], "case.status": ["ok"], "case.started": [1.7e9],
                    "delay_margin.probes": [json.dumps([{"delay_s": 0.0, "stable": True}])]})
    pq.write_table(old, tmp_path / table.PARTS / "part-0-old.parquet")
    table.PartWriter(tmp_path).write([_measured_row("b", 1.0)])
    t = table.gather(tmp_path, {"a": 0, "b": 1})
    assert t.column("case_id").to_pylist() == ["a", "b"]
    assert t.column("delay_margin_probes").to_pylist()[0][0]["stable"] is True
    assert t.schema.field("case_started").type == pa.timestamp("us", tz="UTC")


def test_report_metrics_take_the_json_path_or_the_tables_name():
    from gtm_adaptive.campaign.report import metrics_of

    rows = [{"case.status": "ok", "fly.rms_error_dps.q": 1.0}]
    for name in ("fly.rms_error_dps.q", "fly_rms_error_dps_q"):
        assert metrics_of({"report": {"metrics": [name]}}, rows) == ["fly.rms_error_dps.q"]
