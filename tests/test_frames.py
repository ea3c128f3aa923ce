"""A flight's channels as tables: Arrow, pandas and polars from memory or from the log, and
``replay --export`` to Parquet and CSV that DuckDB reads."""

from __future__ import annotations

import duckdb
import numpy as np
import pandas as pd
import polars as pl
import pyarrow.parquet as pq
import pytest

from gtm_adaptive.cli import main
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, FCC, channel_topics, field_unit
from gtm_adaptive.flightlog import McapSink, read_flight
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.scenario import load_scenario


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    log = tmp_path_factory.mktemp("frames") / "flight.mcap"
    sc = load_scenario(scenarios_dir() / "damaged_metrics_driven.toml", ["duration_s=3"])
    flight = Flight(sc, sinks=[McapSink(log, background=False)])
    flight.run()
    return flight, log


def test_units_come_from_the_field_names():
    assert [field_unit(n) for n in ("q_rad_s", "uad_q_rad_s2", "alpha_rad", "vt_fps",
                                    "altitude_ft", "throttle_norm", "mach", "t_s")] == [
        "rad/s", "rad/s^2", "rad", "ft/s", "ft", "1", "", "s"]


@pytest.mark.parametrize("spec", [AIRCRAFT, FCC, ADAPTIVE], ids=lambda s: s.topic)
def test_to_pandas_round_trips_a_channel_exactly_from_memory_and_from_the_log(flown, spec):
    flight, log = flown
    want = flight.data.arrays[spec.topic][: flight.data.n]
    for frame in (flight.data.to_pandas(spec.topic), read_flight(log).to_pandas(spec.topic)):
        assert frame.index.name == "t_s"
        assert np.array_equal(frame.index.to_numpy(), flight.data.times())
        assert list(frame.columns) == list(spec.fields)
        assert np.array_equal(frame.to_numpy(), want)  # bit for bit
        assert all(frame.dtypes == np.float64)


def test_arrow_fields_carry_units_and_the_channel_description(flown):
    table = flown[0].data.to_arrow("/fcc")
    field = table.schema.field("uad_q_rad_s2")
    assert field.metadata[b"unit"] == b"rad/s^2"
    assert b"adaptive signal" in field.metadata[b"description"]
    assert table.schema.metadata[b"topic"] == b"/fcc"


def test_windows_events_and_polars(flown):
    flight, log = flown
    assert channel_topics(flight.data) == ("/aircraft", "/fcc", "/adaptive", "/tuner/q",
                                           "/events")
    windows = read_flight(log).to_pandas("/tuner/q")
    assert len(windows) == len(flight.data.windows["q"])
    assert np.array_equal(windows["gamma"].to_numpy(),
                          [r["gamma"] for _, r in flight.data.windows["q"]])
    events = flight.data.to_pandas("/events")
    assert "damage" in set(events["kind"])
    frame = read_flight(log).to_polars("/aircraft")
    assert isinstance(frame, pl.DataFrame) and frame.columns[0] == "t_s"
    assert np.array_equal(frame["q_rad_s"].to_numpy(), flight.data.column(AIRCRAFT, "q_rad_s"))
    with pytest.raises(KeyError, match="has no channel '/x'.*/aircraft"):
        flight.data.to_arrow("/x")


def test_replay_exports_parquet_and_csv_that_duckdb_and_pandas_read(flown, tmp_path, capsys):
    flight, log = flown
    out = tmp_path / "tables"
    assert main(["replay", str(log), "--export", "parquet", "--export-dir", str(out)]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["adaptive.parquet", "aircraft.parquet", "events.parquet", "fcc.parquet",
                     "tuner_q.parquet"]
    table = pq.read_table(out / "aircraft.parquet")
    assert table.schema.field("q_rad_s").metadata[b"unit"] == b"rad/s"
    got = duckdb.sql(f"SELECT count(*), max(q_rad_s) FROM '{out / 'aircraft.parquet'}'").fetchall()
    q = flight.data.column(AIRCRAFT, "q_rad_s")
    assert got == [(flight.data.n, float(q.max()))]
    # a second export into the same folder is refused, naming the files, unless --force
    capsys.readouterr()
    assert main(["replay", str(log), "--export", "parquet", "--export-dir", str(out)]) == 2
    assert "aircraft.parquet" in capsys.readouterr().err
    assert main(["replay", str(log), "--export", "csv", "--export-dir", str(out)]) == 0
    csv = pd.read_csv(out / "fcc.csv")
    assert np.array_equal(csv["err_q_rad_s"].to_numpy(), flight.data.column(FCC, "err_q_rad_s"))
