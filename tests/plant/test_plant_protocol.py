"""Every plant by name has the interface of :class:`gtm_adaptive.plant.base.Plant`: its
methods with their parameters, and its attributes once reset."""

from __future__ import annotations

import inspect

import pytest

from gtm_adaptive import assembly
from gtm_adaptive.paths import scenarios_dir
from gtm_adaptive.plant.base import Plant
from gtm_adaptive.scenario import load_scenario

METHODS = [name for name, value in vars(Plant).items()
           if inspect.isfunction(value) and not name.startswith("_")]
ATTRIBUTES = ("name", "delta_max", "trim", "row", "measurement")  # the docstring's Attributes


def test_the_protocol_declares_reset_and_step():
    assert METHODS == ["reset", "step"]
    assert "name" in Plant.__annotations__


@pytest.mark.parametrize("name", ["linear-nominal", "linear-damaged"])
def test_a_plant_by_name_has_the_protocols_methods_and_attributes(name):
    plant = assembly.make_plant(load_scenario(scenarios_dir() / "damaged_metrics_driven.toml"),
                                name)
    for method in METHODS:
        ours = inspect.signature(getattr(Plant, method)).parameters
        theirs = inspect.signature(getattr(plant, method)).parameters
        assert list(theirs) == list(ours)[1:], (name, method)  # without self
    row = plant.reset()
    assert row is plant.row
    for attribute in ATTRIBUTES:
        assert hasattr(plant, attribute), (name, attribute)
    assert plant.name == name and plant.delta_max.shape == (3,)
