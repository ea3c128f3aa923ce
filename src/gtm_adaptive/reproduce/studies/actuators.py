"""Actuator dynamics, which the paper's loop does not have.

Searches both paper cases' tolerated delays with other actuators: a slower first-order lag, the
aircraft's transport rate limits, and both (the ``[aircraft]`` defaults); writes the section
*Actuator dynamics* with the ratio and whether the BLSA estimate stays conservative.
"""

from __future__ import annotations

from dataclasses import dataclass

from gtm_adaptive.reproduce.experiments import (
    ADJUSTED,
    FIXED,
    Experiments,
    estimate_standing,
    tolerated,
)
from gtm_adaptive.reproduce.study import Results, Study

_NO_RATE_LIMIT = 10000.0
_TRANSPORT_RATE_LIMITS = {"aileron": 55.0, "spoiler": 60.0, "elevator": 40.0, "rudder": 50.0}


@dataclass(frozen=True)
class ActuatorCase:
    """One row of the actuator study: first-order lag bandwidth and rate limits."""

    label: str
    bandwidth_rad_s: float
    rate_limited: bool

    def overrides(self) -> list[str]:
        out = [f"aircraft.actuator_bandwidth_rad_s={self.bandwidth_rad_s:g}"]
        for surface, limit in _TRANSPORT_RATE_LIMITS.items():
            value = limit if self.rate_limited else _NO_RATE_LIMIT
            out.append(f"aircraft.{surface}_rate_limit_deg_s={value:g}")
        return out

    def describe(self) -> str:
        limits = ("transport rate limits (40-60 deg/s)" if self.rate_limited
                  else "no rate limits")
        return f"{self.bandwidth_rad_s:g} rad/s lag, {limits}"


CASES_FULL = (
    ActuatorCase("paper scenarios (fast, unlimited)", 100.0, False),
    ActuatorCase("lag only", 20.0, False),
    ActuatorCase("fast lag, rate limited", 100.0, True),
    ActuatorCase("in between", 50.0, True),
    ActuatorCase("transport ([aircraft] defaults)", 20.0, True),
)
CASES_QUICK = (CASES_FULL[0], CASES_FULL[-1])

def run(ex: Experiments, done: Results) -> list[dict]:
    """One row per case: ``case``, and for ``adj`` and ``fix`` the ``tolerated_s``,
    ``bracket``, BLSA estimate ``est_s`` and pitch RMS error ``rms_q``."""
    rows = []
    for case in CASES_QUICK if ex.options.quick else CASES_FULL:
        row = {"case": case}
        for key, path in (("adj", ADJUSTED), ("fix", FIXED)):
            ov = case.overrides()
            flight = ex.fly(f"{key}, {case.label}", path, ov)
            dm = ex.delay_margin(f"{key}, {case.label}", path, ov)
            row[key] = {"tolerated_s": dm.tolerated_delay_s, "bracket": dm.bracket_s,
                        "est_s": flight.window_median("tdm_est_s"),
                        "rms_q": flight.rms_dps("q")}
        rows.append(row)
    return rows


def from_json(rows: list) -> list[dict]:
    """The study's result from its form in ``results.json`` (``results["actuators"]``): the same
    section is written from it as from the run that stored it."""
    return [{**r, "case": ActuatorCase(**r["case"])} for r in rows]


def write(rows: list[dict], figures) -> dict[str, list[str]]:
    """The section *Actuator dynamics*: ``templates/actuators.md`` filled with each case's
    delays, estimates and where each estimate stands against its search's bracket."""
    from gtm_adaptive.reproduce.prose import render

    cases = [{"label": r["case"].label, "description": r["case"].describe(),
              **{k: {**r[k], "standing": estimate_standing(r[k]["est_s"], r[k]["bracket"]),
                     "tolerated": tolerated(r[k]["bracket"])} for k in ("adj", "fix")}}
             for r in rows]
    return {"beyond": render("actuators.md", cases=cases)}


STUDY = Study(key="actuators", title="actuator dynamics", run=run, write=write)
