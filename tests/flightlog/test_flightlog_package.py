"""The package's names (gtm_adaptive.flightlog), imported from their modules when first used."""

from __future__ import annotations

import pytest

from gtm_adaptive import flightlog


def test_each_name_is_its_modules_and_an_unknown_one_is_refused_by_name():
    from gtm_adaptive.flightlog import format, reader, sink

    owners = {"PROFILE": format, "FlightLogError": format, "McapSink": sink,
              "Recording": reader, "read_flight": reader}
    assert sorted(owners) == sorted(flightlog.__all__)
    for name, module in owners.items():
        flightlog.__dict__.pop(name, None)  # as if never used: __getattr__ imports it again
        assert getattr(flightlog, name) is getattr(module, name)
        assert name in flightlog.__dict__  # kept: the next use is a plain lookup
    assert set(flightlog.__all__) <= set(dir(flightlog))
    with pytest.raises(AttributeError, match="'gtm_adaptive.flightlog' has no attribute 'nope'"):
        flightlog.nope  # noqa: B018
