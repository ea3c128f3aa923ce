"""A flight's own step channels through the log: a disturbed flight's ``/measured`` and
``/atmosphere`` are written as the other step channels are (protobuf, a batch at a time, by the
writer process), read back bit for bit, as tables, and ``replay --refly`` flies the FCC on the
recorded measurements exactly."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import ATMOSPHERE, CHANNELS, MEASURED, STEP_CHANNELS
from gtm_adaptive.flightlog import McapSink, read_flight
from gtm_adaptive.flightlog.format import STEP_ENCODING
from gtm_adaptive.scenario import load_scenario


@pytest.fixture(scope="module")
def disturbed(tmp_path_factory):
    """3 s of the moderate-turbulence scenario on the T2 instruments, logged by the writer
    process."""
    path = tmp_path_factory.mktemp("channels") / "turbulent.mcap"
    flight = Flight(load_scenario("scenarios/turbulence_moderate.toml", ["duration_s=3"]),
                    sinks=[McapSink(path)])
    assert flight.run().status == "completed"
    return flight, path


def test_the_flight_has_both_optional_channels(disturbed):
    flight, _ = disturbed
    assert flight.data.channels == CHANNELS
    air = flight.data.arrays[ATMOSPHERE.topic][: flight.data.n]
    assert np.abs(air[:, ATMOSPHERE.index("turb_down_fps")]).max() > 0.1  # turbulent air


def test_every_channel_reads_back_bit_for_bit(disturbed):
    flight, path = disturbed
    rec = read_flight(path)
    assert rec.warnings == []
    assert rec.data.channels == flight.data.channels and rec.data.n == flight.data.n
    n = flight.data.n
    assert np.array_equal(rec.data.t.view(np.uint64), flight.data.t[:n].view(np.uint64))
    for spec in CHANNELS:
        got, want = rec.data.arrays[spec.topic], flight.data.arrays[spec.topic][:n]
        assert np.array_equal(got.view(np.uint64), want.view(np.uint64)), spec.topic


def test_the_optional_channels_are_protobuf_with_their_fields(disturbed):
    from mcap.reader import make_reader

    _, path = disturbed
    with open(path, "rb") as fh:
        summary = make_reader(fh).get_summary()
    channels = {c.topic: c for c in summary.channels.values()}
    for spec in (MEASURED, ATMOSPHERE):
        channel = channels[spec.topic]
        assert channel.message_encoding == STEP_ENCODING
        assert summary.schemas[channel.schema_id].encoding == STEP_ENCODING
        assert summary.statistics.channel_message_counts[channel.id] == 361
    with open(path, "rb") as fh:
        meta = {m.name: m.metadata for m in make_reader(fh).iter_metadata()}
    for spec in (MEASURED, ATMOSPHERE):
        assert json.loads(meta["channels"][spec.topic])["fields"] == list(spec.fields)


def test_a_still_flight_logs_only_the_channels_of_every_flight(tmp_path):
    path = tmp_path / "still.mcap"
    flight = Flight(load_scenario("scenarios/nominal.toml", ["duration_s=0.5"]),
                    sinks=[McapSink(path, background=False)])
    flight.run()
    rec = read_flight(path)
    assert rec.data.channels == STEP_CHANNELS
    with pytest.raises(KeyError, match="/atmosphere"):
        rec.to_pandas("/atmosphere")


def test_the_air_as_a_table(disturbed):
    flight, path = disturbed
    frame = read_flight(path).to_pandas(ATMOSPHERE.topic)
    assert list(frame.columns) == list(ATMOSPHERE.fields)
    assert np.array_equal(frame["gust_north_fps"].to_numpy(),
                          flight.data.column(ATMOSPHERE, "gust_north_fps"))
    assert np.array_equal(frame.index.to_numpy(), flight.data.times())


def test_replay_refly_of_the_log_is_exact(disturbed, capsys):
    from gtm_adaptive.cli import main

    _, path = disturbed
    assert main(["replay", str(path), "--refly", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["refly"]["steps"] == 361 and out["refly"]["max_abs_diff_rad"] == 0.0
