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
    assert sorted(t.column("case.id").to_pylist()) == ["x", "y"]
    assert not list((tmp_path / table.PARTS).glob("*.tmp"))


def test_parts_with_other_columns_and_types_gather_into_one_table(tmp_path):
    w = table.PartWriter(tmp_path)
    w.write([row("a", n=1), row("b", n=2)])  # an integer column
    w.write([row("c", n=2.5, only_here="text")])  # the same column as float, and a new one
    w.write([row("d", status="failed", error="boom")])  # a failed row without the measures
    t = table.gather(tmp_path, {"a": 0, "b": 1, "c": 2, "d": 3})
    rows = t.to_pylist()
    assert [r["case.id"] for r in rows] == ["a", "b", "c", "d"]
    assert [r["n"] for r in rows] == [1.0, 2.0, 2.5, None]
    assert rows[2]["only_here"] == "text" and rows[0]["only_here"] is None
    assert [r["case.index"] for r in rows] == [0, 1, 2, 3]


def test_each_case_once_its_ok_row_first_and_only_the_campaigns_cases(tmp_path):
    w = table.PartWriter(tmp_path)
    w.write([row("a", status="failed", error="first")])
    w.write([row("a", v=1.0), row("b", status="failed", error="first")])
    w.write([row("a", status="failed", error="later"), row("b", status="failed", error="later")])
    w.write([row("old", v=9.0)])
    assert table.done_ids(tmp_path) == {"a", "old"}
    path = table.write_results(tmp_path, {"b": 0, "a": 1})
    rows = pq.read_table(path).to_pylist()
    assert [(r["case.id"], r["case.status"]) for r in rows] == [("b", "failed"), ("a", "ok")]
    assert rows[0]["error"] == "later" and rows[1]["v"] == 1.0


def test_a_column_of_mixed_types_is_kept_as_json_text(tmp_path):
    w = table.PartWriter(tmp_path)
    w.write([row("a", mixed=1.5), row("b", mixed="text"), row("c", mixed=None)])
    rows = table.read_parts(tmp_path).to_pylist()
    assert [r["mixed"] for r in rows] == ["1.5", '"text"', None]
