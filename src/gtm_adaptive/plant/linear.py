"""The linear angular-rate model flown as a plant (paper eq 18), beside JSBSim.

The paper evaluated its controller on a linear model of the damaged aircraft. This block flies the
same kind of model: the rate equation of a :class:`~gtm_adaptive.plant.linearize.RateModel`
with the trim state sigma held at its trim value (eq 18 treats sigma as the trim state to keep)::

    omega_dot = A1 omega + A2 (sigma_0 - sigma*) + B (delta_act - delta*)

and first-order actuators ``delta_act_dot = w_a (delta - delta_act)`` behind it. From the time of
the damage the damaged model's matrices and trim (``*``) replace the nominal ones, with sigma
still held at the nominal trim ``sigma_0`` where the flight started: the change of trim is the
damage's moment step, the changed matrices its changed dynamics.

With ``damaged_dynamics=False`` only the moment step comes from the damaged model: the plant
keeps the nominal matrices, which the flight-control computer's dynamic inversion (eq 23, on the
same nominal model) cancels exactly. That is the ideal plant of eq 30 (perfect model matching)
with a matched, constant uncertainty for the adaptive law to learn, which excites all three axes
as the damage does. What remains of G*'s assumptions is the adaptive law's own linear
equivalent (eq 27), the sample-and-hold, the actuators and the added delay.

Each step is exact for a command held over the step (zero-order hold): the augmented system is
discretised once with a matrix exponential.

The state's rates are deviations from the trim's (``omega_trim``, zero in straight flight, those
of the turn in a turning trim), as eq 19's are. As a plant (:class:`gtm_adaptive.plant.base.Plant`)
it gives the aircraft log row of each step: the rates, trim rates added; alpha, beta, bank,
pitch, speed, altitude and throttle held at the
nominal trim; the surfaces from its three actuators, mapped as the aircraft mixes them for the
ailerons (left = delta_a, right = -delta_a; it has no roll spoilers, logged as 0) and the
stabilizer at its trim; ``damage_norm`` the severity from the damage on.
"""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.plant.sensors import Measurement

_AILERON_LEFT = AIRCRAFT.index("aileron_left_rad")
_AILERON_RIGHT = AIRCRAFT.index("aileron_right_rad")
_ELEVATOR = AIRCRAFT.index("elevator_rad")
_RUDDER = AIRCRAFT.index("rudder_rad")
_DAMAGE = AIRCRAFT.index("damage_norm")


def _discretise(model, sigma0, bandwidth: float, dt: float, moment=None,
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Phi, Gamma_u, c) with x+ = Phi x + Gamma_u delta + c, x = [omega, delta_act].

    ``moment`` (rad/s^2, shape (3,)) is a constant angular acceleration added to the model's.
    """
    from scipy.linalg import expm  # here: scipy.linalg is imported only when a linear plant flies

    m = np.zeros((10, 10))
    m[0:3, 0:3] = model.A1
    m[0:3, 3:6] = model.B
    m[3:6, 3:6] = -bandwidth * np.eye(3)
    m[3:6, 6:9] = bandwidth * np.eye(3)
    # constant input: the moment of the held sigma and of the trim offsets
    m[0:3, 9] = model.A2 @ (np.asarray(sigma0) - model.sigma_trim) - model.B @ model.delta_trim_rad
    if moment is not None:
        m[0:3, 9] += np.asarray(moment, dtype=float)
    e = expm(m * dt)
    return e[0:6, 0:6].copy(), e[0:6, 6:9].copy(), e[0:6, 9].copy()


class LinearRatePlant:
    """Angular rates of a linear rate model with first-order actuators.

    Parameters
    ----------
    nominal : RateModel
        The model flown until the damage (and the trim the flight starts at).
    dt : float
        Step (s).
    actuator_bandwidth_rad_s : float
        Bandwidth of the first-order actuators (rad/s).
    damaged : RateModel, optional
        The model flown from ``damage_time_s`` on.
    damage_time_s : float
        Time of the switch (ignored without ``damaged``).
    damaged_dynamics : bool
        From the damage on, fly the damaged model's matrices (default) or keep the nominal ones
        and add only its moment step.
    severity : float
        The damage's severity, reported in the log row from the damage on.
    measurement : Measurement, optional
        The FCC's measurements (noise); default: exact.

    Attributes
    ----------
    omega : tuple of 3 float
        Output: the body rates p, q, r (rad/s) at the current step (trim rates included).
    sigma : tuple of 4 float
        Output: the held trim state [alpha, beta, phi, throttle].
    delta_max : ndarray, shape (3,)
        Parameter: the command limits (rad), the nominal model's command scales.
    x : ndarray, shape (6,)
        State: rates and actuator positions.
    """

    name = "linear"

    def __init__(self, nominal, dt: float, actuator_bandwidth_rad_s: float, damaged=None,
                 damage_time_s: float = 0.0, damaged_dynamics: bool = True,
                 severity: float = 1.0, measurement: Measurement | None = None) -> None:
        if not actuator_bandwidth_rad_s > 0:
            raise ValueError("actuator_bandwidth_rad_s must be > 0")
        self.name = "linear-damaged" if damaged_dynamics else "linear-nominal"
        self.dt = float(dt)
        self.trim = getattr(nominal, "trim", None)
        self.severity = float(severity)
        self.measurement = measurement or Measurement()
        self.measures_truth = not self.measurement.noisy
        self.channels, self.channel_terms = (), ()
        self._template = _row_template(nominal, self.trim)
        sigma0 = nominal.sigma_trim
        self.sigma = tuple(float(v) for v in sigma0)
        self.delta_max = np.asarray(nominal.command_scale_rad, dtype=float)
        self.delta_trim = np.asarray(nominal.delta_trim_rad, dtype=float)
        rates = getattr(nominal, "omega_trim", None)
        self.omega_trim = (None if rates is None or not np.any(rates)
                           else [float(v) for v in np.asarray(rates, dtype=float)])
        self._nominal = _discretise(nominal, sigma0, actuator_bandwidth_rad_s, dt)
        self._damaged = None
        if damaged is not None:
            if damaged_dynamics:
                self._damaged = _discretise(damaged, sigma0, actuator_bandwidth_rad_s, dt)
            else:
                # the damaged aircraft's moment at the nominal trim, on the nominal dynamics
                step = (np.asarray(damaged.A2) @ (np.asarray(sigma0) - damaged.sigma_trim)
                        + np.asarray(damaged.B) @ (self.delta_trim - damaged.delta_trim_rad))
                self._damaged = _discretise(nominal, sigma0, actuator_bandwidth_rad_s, dt, step)
        self.damage_step = (round(damage_time_s / dt) if damaged is not None else None)
        self.reset()

    def reset(self) -> np.ndarray:
        """Trimmed: the trim rates, actuators at the nominal trim; the row at t = 0."""
        self.k = 0
        self.x = np.concatenate((np.zeros(3), self.delta_trim))
        self.omega = tuple(self.omega_trim) if self.omega_trim else (0.0, 0.0, 0.0)
        self.row = np.zeros(len(AIRCRAFT.fields))
        return self._row()

    def step(self, delta) -> np.ndarray:
        """Hold the command ``delta`` (rad, clipped to the limits) over one step; the row at
        its end (the rates are also in :attr:`omega`)."""
        d = np.clip(np.asarray(delta, dtype=float), -self.delta_max, self.delta_max)
        damaged = self.damage_step is not None and self.k >= self.damage_step
        phi, gam, c = self._damaged if damaged else self._nominal
        self.x = phi @ self.x + gam @ d + c
        self.k += 1
        row = self._row()
        self.omega = (float(row[0]), float(row[1]), float(row[2]))
        return row

    def _row(self) -> np.ndarray:
        """The aircraft log row of the current state, into :attr:`row`."""
        row = list(self._template)
        x = self.x.tolist()
        row[0:3] = x[0:3]
        if self.omega_trim is not None:
            row[0:3] = [v + t for v, t in zip(x[0:3], self.omega_trim)]
        row[_AILERON_LEFT] = x[3]
        row[_AILERON_RIGHT] = -x[3]
        row[_ELEVATOR] = x[4]
        row[_RUDDER] = x[5]
        if self.damage_step is not None and self.k >= self.damage_step:
            row[_DAMAGE] = self.severity
        self.row[:] = row
        return self.row


def _row_template(nominal, trim) -> list[float]:
    """The aircraft row's fields that the rate model holds at the trim (see the module doc)."""
    sigma = [float(v) for v in np.asarray(nominal.sigma_trim, dtype=float)]
    deg = math.radians
    theta = deg(trim.theta_deg) if trim is not None else sigma[0]
    vt = trim.vt_fps if trim is not None else 0.0
    alt = trim.altitude_ft if trim is not None else 0.0
    mach = trim.mach if trim is not None else 0.0
    stab = deg(trim.stabilizer_deg) if trim is not None else 0.0
    held = {"alpha_rad": sigma[0], "beta_rad": sigma[1], "phi_rad": sigma[2], "theta_rad": theta,
            "vt_fps": vt, "altitude_ft": alt, "mach": mach, "stabilizer_rad": stab,
            "throttle_norm": sigma[3]}
    return [float(held.get(f, 0.0)) for f in AIRCRAFT.fields]
