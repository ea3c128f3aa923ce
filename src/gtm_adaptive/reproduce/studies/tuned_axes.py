"""The tuner on all three axes, where the paper tuned pitch only.

Flies and searches the adjusted case with the pitch tuner's Γ on every axis (the scenario's
default, eq 10's one scalar), with roll and yaw keeping Γ = 1000, and with each axis tuned for
45° on its own PI gains; writes the section *The tuner on all three axes*.
"""

from __future__ import annotations

from gtm_adaptive.flightdata import AXES
from gtm_adaptive.reproduce.experiments import ADJUSTED, Experiments
from gtm_adaptive.reproduce.study import Results, Study

#: (label, overrides) of each tuner case.
CASES = (
    ("pitch only (scenario default: roll and yaw follow the pitch Gamma)", []),
    ("pitch only, roll and yaw keep Gamma = 1000", ["tuner.apply_to=tuned"]),
    ("all three axes, each tuned for 45 deg", ['tuner.axes=["p", "q", "r"]',
                                               "tuner.apply_to=tuned"]),
)


def run(ex: Experiments, done: Results) -> list[dict]:
    """One row per case: ``label``, ``overrides``, ``tolerated_s``, ``bracket``, ``est`` (per
    tuned axis, s), ``gamma`` (final, per axis), ``rms`` (deg/s, per axis) and ``status``."""
    rows = []
    for label, ov in CASES:
        flight = ex.fly(label, ADJUSTED, ov)
        dm = ex.delay_margin(label, ADJUSTED, ov)
        rows.append({"label": label, "overrides": ov, "tolerated_s": dm.tolerated_delay_s,
                     "bracket": dm.bracket_s,
                     "est": {a: flight.window_median("tdm_est_s", a) for a in AXES
                             if flight.windows(a)},
                     "gamma": {a: float(flight.summary["gamma_final"][a]) for a in AXES},
                     "rms": {a: flight.rms_dps(a) for a in AXES},
                     "status": flight.status["status"]})
    return rows


def from_json(rows: list) -> list[dict]:
    """The study's result from its form in ``results.json`` (``results["tuned_axes"]``): the same
    section is written from it as from the run that stored it."""
    return [dict(r) for r in rows]


def write(rows: list[dict], figures) -> dict[str, list[str]]:
    """The section *The tuner on all three axes*: ``templates/tuned_axes.md`` filled with the
    rows."""
    from gtm_adaptive.reproduce.prose import render

    return {"beyond": render("tuned_axes.md", rows=rows, axes=list(AXES))}


STUDY = Study(key="tuned_axes", title="the tuner on all three axes", run=run, write=write)
