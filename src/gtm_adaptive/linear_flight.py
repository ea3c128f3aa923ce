"""A scenario flown against the linear rate model instead of JSBSim (paper eq 18).

The same flight-control computer, reference commands, transport delay and stability criterion as
:class:`gtm_adaptive.flight.Flight` and :mod:`gtm_adaptive.delay_margin`; only the plant is
:class:`gtm_adaptive.plant.linear.LinearRatePlant`:

- ``plant="nominal"``: the undamaged model's dynamics throughout, which the dynamic inversion
  cancels exactly: the ideal plant that the BLSA open loop G* (eq 30) assumes. The damage enters
  only as its moment step at the damage time (a matched constant uncertainty, which excites all
  three axes). Differences between its tolerated delay and the BLSA estimate belong to the
  control law (the adaptive law against its linear equivalent, eq 27), the sampling and the
  actuators, not to the aircraft.
- ``plant="damaged"``: the damaged model from the scenario's damage time, the paper's own setting
  (a linear damaged aircraft behind an inversion on the nominal model).

``gtm-adaptive delay-margin --plant linear-nominal`` (or ``linear-damaged``) bisects the delay
on it, and ``gtm-adaptive reproduce`` uses it to tell apart what the aircraft and what the
control law contribute to the tolerated delay.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gtm_adaptive.flight import damaged_model, fcc_parameters, nominal_model
from gtm_adaptive.outcome import judge_errors, median_tdm_estimate

PLANTS = ("nominal", "damaged")


@dataclass(frozen=True)
class LinearFlightResult:
    """Outcome of :func:`fly_linear`."""

    plant: str
    delay_s: float
    status: str
    reason: str
    stable: bool
    tail_rms_dps: float
    growth: float
    peak_error_dps: float
    tdm_estimate_s: float | None


def fly_linear(scenario, *, plant: str = "nominal", delay_steps: int | None = None,
               ) -> LinearFlightResult:
    """Fly ``scenario`` against the linear rate model.

    Parameters
    ----------
    scenario : Scenario
        The flight (commands, controller, adaptation, tuner, damage time, actuator bandwidth).
        Actuator rate limits and the JSBSim-only settings do not apply.
    plant : {"nominal", "damaged"}
        The model flown (see the module docstring).
    delay_steps : int, optional
        Added transport delay in steps (default: the scenario's own).

    Returns
    -------
    LinearFlightResult
    """
    from gtm_adaptive.delay import TransportDelay
    from gtm_adaptive.fcc.computer import FlightControlComputer
    from gtm_adaptive.plant.linear import LinearRatePlant

    if plant not in PLANTS:
        raise ValueError(f"plant = {plant!r}; allowed: {', '.join(PLANTS)}")
    params = fcc_parameters(scenario)
    dt = params.dt
    nom = nominal_model(scenario)
    dmg = damaged_model(scenario) if scenario.damage.enabled else None
    model = LinearRatePlant(nom, dt, scenario.aircraft.actuator_bandwidth_rad_s, damaged=dmg,
                            damage_time_s=scenario.damage.time_s,
                            damaged_dynamics=plant == "damaged")
    fcc = FlightControlComputer(params, nom, model.delta_max)
    steps = scenario.delay_steps if delay_steps is None else delay_steps
    delay = TransportDelay(steps, nom.delta_trim_rad)
    n = scenario.n_steps
    t = np.arange(n + 1) * dt
    commands = [tuple(c) for c in scenario.commands.rate_command_array(t).tolist()]
    sigma = model.sigma
    limit = scenario.limits.max_rate_rad_s
    err = np.empty((n + 1, 3))
    status, reason = "completed", ""
    omega = model.omega
    tdm_by_axis: dict[str, list[float]] = {}
    for k in range(n + 1):
        out = fcc.compute(commands[k], omega, sigma)
        err[k] = out[6:9]
        for axis, rec in fcc.windows:
            tdm_by_axis.setdefault(axis, []).append(rec.tdm_est_s)
        if k == n:
            break
        omega = model.step(delay.push(out[15:18]))
        if not (abs(omega[0]) <= limit and abs(omega[1]) <= limit and abs(omega[2]) <= limit):
            status = "departed"
            reason = (f"body rate beyond {math.degrees(limit):.0f} deg/s at "
                      f"{(k + 1) * dt:.2f} s")
            err = err[:k + 1]
            break
    err_dps = np.degrees(err)
    stable, tail, growth = judge_errors(err_dps, status, dt)
    return LinearFlightResult(plant, steps * dt, status, reason, stable, tail, growth,
                              float(np.max(np.abs(err_dps))), median_tdm_estimate(tdm_by_axis))
