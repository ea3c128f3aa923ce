"""gtm-adaptive: metrics-driven adaptive control of a damaged GTM-like twin-jet in JSBSim.

Data flow of a flight (one module per block)::

    plant (JSBSim, linear model or a recording)  ->  sensors  ->  FCC: reference model, PI,
         ^                                                   dynamic inversion, adaptive law,
         |                                                   BLSA tuner
         +--- actuators <--- transport delay <--------------------------+

with logging (MCAP) and viewing (Rerun) on the side. The scripting API::

    from gtm_adaptive import Flight, load_scenario

    flight = Flight(load_scenario("scenarios/damaged_metrics_driven.toml", ["delay_s=0.1"]))
    flight.reset()
    while flight.step().status == "running":
        pass

The names below are imported when first used, so that ``import gtm_adaptive.<module>`` stays
as light as the module itself.
"""

from __future__ import annotations

import importlib

from gtm_adaptive._version import __version__

#: name -> module it comes from
_API = {
    "Flight": "gtm_adaptive.flight",
    "FlightStatus": "gtm_adaptive.outcome",
    "judge": "gtm_adaptive.outcome",
    "CRITERION": "gtm_adaptive.outcome",
    "Scenario": "gtm_adaptive.scenario",
    "load_scenario": "gtm_adaptive.scenario",
    "parse_scenario": "gtm_adaptive.scenario",
    "default_scenario_path": "gtm_adaptive.scenario",
    "FlightData": "gtm_adaptive.flightdata",
    "AIRCRAFT": "gtm_adaptive.flightdata",
    "FCC": "gtm_adaptive.flightdata",
    "ADAPTIVE": "gtm_adaptive.flightdata",
    "summarize": "gtm_adaptive.summary",
    "read_flight": "gtm_adaptive.flightlog",
    "McapSink": "gtm_adaptive.flightlog",
    "PLANTS": "gtm_adaptive.assembly",
    "delay_margin_search": "gtm_adaptive.delay_margin",
    "LoopConstants": "gtm_adaptive.fcc.loop",
    "law_names": "gtm_adaptive.fcc.laws",
    "register_law": "gtm_adaptive.fcc.laws",
    "case_names": "gtm_adaptive.plant.damage",
    "FullModel": "gtm_adaptive.plant.linear_model",
    "linearize_full": "gtm_adaptive.plant.linear_model",
    "analyse_modes": "gtm_adaptive.modes",
}

__all__ = [
    "ADAPTIVE",
    "AIRCRAFT",
    "CRITERION",
    "FCC",
    "PLANTS",
    "Flight",
    "FlightData",
    "FlightStatus",
    "FullModel",
    "LoopConstants",
    "McapSink",
    "Scenario",
    "__version__",
    "analyse_modes",
    "case_names",
    "default_scenario_path",
    "delay_margin_search",
    "judge",
    "law_names",
    "linearize_full",
    "load_scenario",
    "parse_scenario",
    "read_flight",
    "register_law",
    "summarize",
]


def __getattr__(name: str):
    if name not in _API:
        raise AttributeError(f"module 'gtm_adaptive' has no attribute {name!r}")
    module = importlib.import_module(_API[name])
    value = getattr(module, {"delay_margin_search": "search",
                             "analyse_modes": "analyse"}.get(name, name))
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
