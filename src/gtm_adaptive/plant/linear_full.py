"""The full linear model of the rigid aircraft flown as a plant (``--plant linear-full``).

Where the rate plant (:mod:`gtm_adaptive.plant.linear`) keeps alpha, beta and bank at their trim,
this one flies all ten states of :class:`~gtm_adaptive.plant.linear_model.FullModel`: speed,
angle of attack, pitch, bank, sideslip, heading, the three rates and altitude::

    x_dot = A (x - x0) + B_s (delta_act - delta0) + B_t (t0 - t0*)

with first-order actuators ``delta_act_dot = w_a (delta - delta_act)`` behind it and the
throttle held at the trim (the FCC does not command it). From the damage time the damaged
aircraft's model and trim replace the undamaged ones, its equation written about the undamaged
trim the flight started at: the offset ``A_d (x0 - x0_d) + B_d (u0 - u0_d)`` is the damage's
moment and force step, the changed matrices its changed dynamics. The heading of the two trims
is compared modulo 2 pi.

Each step is exact for a command held over it (zero-order hold), discretised once with a matrix
exponential. The aircraft log row has the rates, alpha, beta, bank, pitch, heading, true
airspeed and altitude from the state, the Mach number from the airspeed at the trim's speed of
sound, the surfaces from the actuators (left aileron = delta_a, right = -delta_a; no roll
spoilers, logged as 0), the stabilizer and throttle at the trim, and ``damage_norm`` the
severity from the damage on. The scenario's departure limits apply to it as to the aircraft.
The actuators have no rate limits.
"""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.flightdata import AIRCRAFT
from gtm_adaptive.plant.linear_model import SURFACE_INPUTS, FullModel
from gtm_adaptive.plant.sensors import Measurement

#: Aircraft log field -> the model's state it is read from.
_FROM_STATE = {"p_rad_s": "p_rad_s", "q_rad_s": "q_rad_s", "r_rad_s": "r_rad_s",
               "alpha_rad": "alpha_rad", "beta_rad": "beta_rad", "phi_rad": "phi_rad",
               "theta_rad": "theta_rad", "psi_rad": "psi_rad", "vt_fps": "vt_fps",
               "altitude_ft": "altitude_ft"}
_AILERON_LEFT = AIRCRAFT.index("aileron_left_rad")
_AILERON_RIGHT = AIRCRAFT.index("aileron_right_rad")
_ELEVATOR = AIRCRAFT.index("elevator_rad")
_RUDDER = AIRCRAFT.index("rudder_rad")
_DAMAGE = AIRCRAFT.index("damage_norm")
_MACH = AIRCRAFT.index("mach")
_VT = AIRCRAFT.index("vt_fps")


def _offset(model: FullModel, nominal: FullModel) -> np.ndarray:
    """``A (x0_nom - x0) + B (u0_nom - u0)`` with the surfaces' trim left to the actuators:
    the constant term of ``model``'s equation about ``nominal``'s trim (throttle at
    ``nominal``'s)."""
    dx = np.asarray(nominal.x0, dtype=float) - np.asarray(model.x0, dtype=float)
    k = model.state_index("psi_rad")
    dx[k] = math.remainder(dx[k], 2 * math.pi)
    t = model.input_index("throttle_norm")
    return model.A @ dx + model.B[:, t] * (nominal.u0[t] - model.u0[t])


def _discretise(model: FullModel, nominal: FullModel, bandwidth: float, dt: float,
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Phi, Gamma, c): z+ = Phi z + Gamma delta + c, z = [x - x0_nom (n), delta_act (3)]."""
    n = len(model.states)
    s = [model.input_index(u) for u in SURFACE_INPUTS]
    bs = model.B[:, s]
    delta0 = model.u0[s]
    m = np.zeros((n + 7, n + 7))
    m[:n, :n] = model.A
    m[:n, n:n + 3] = bs
    m[n:n + 3, n:n + 3] = -bandwidth * np.eye(3)
    m[n:n + 3, n + 3:n + 6] = bandwidth * np.eye(3)
    m[:n, n + 6] = _offset(model, nominal) - bs @ delta0
    from scipy.linalg import expm  # here: scipy.linalg is imported only when this plant flies

    e = expm(m * dt)
    k = n + 3
    return e[:k, :k].copy(), e[:k, k:k + 3].copy(), e[:k, n + 6].copy()


class LinearFullPlant:
    """The full linear model with first-order actuators (:class:`~gtm_adaptive.plant.base.Plant`).

    Parameters
    ----------
    nominal : FullModel
        The undamaged aircraft's model: flown until the damage, and the trim the flight starts
        from.
    dt : float
        Step (s).
    actuator_bandwidth_rad_s : float
        Bandwidth of the first-order actuators (rad/s).
    damaged : FullModel, optional
        The damaged aircraft's model, flown from ``damage_time_s`` on.
    damage_time_s : float
    severity : float
        Reported as ``damage_norm`` from the damage on.
    measurement : Measurement, optional
        The FCC's measurements (noise); default: exact.

    Attributes
    ----------
    omega : tuple of 3 float
        Output: p, q, r (rad/s).
    delta_max : numpy.ndarray
        Parameter: the command limits (rad), the model's command scales.
    z : numpy.ndarray
        State: the deviation of the ten states from the trim, then the three actuators (rad).
    """

    name = "linear-full"

    def __init__(self, nominal: FullModel, dt: float, actuator_bandwidth_rad_s: float,
                 damaged: FullModel | None = None, damage_time_s: float = 0.0,
                 severity: float = 1.0, measurement: Measurement | None = None) -> None:
        if not actuator_bandwidth_rad_s > 0:
            raise ValueError("actuator_bandwidth_rad_s must be > 0")
        self.dt = float(dt)
        self.nominal = nominal
        self.trim = nominal.trim
        self.severity = float(severity)
        self.measurement = measurement or Measurement()
        self.measures_truth = not self.measurement.noisy
        self.channels, self.channel_terms = (), ()
        self.delta_max = np.asarray(nominal.command_scale_rad, dtype=float)
        s = [nominal.input_index(u) for u in SURFACE_INPUTS]
        self.delta_trim = np.asarray(nominal.u0[s], dtype=float)
        self._n = len(nominal.states)
        self._x0 = np.asarray(nominal.x0, dtype=float)
        self._fields = [(AIRCRAFT.index(f), nominal.state_index(st))
                        for f, st in _FROM_STATE.items()]
        # the speed of sound at the trim, for the Mach number of the row
        self._a_fps = (self.trim.vt_fps / self.trim.mach if self.trim is not None
                       and self.trim.mach > 0 else math.nan)
        self._template = self._row_template()
        self._nominal = _discretise(nominal, nominal, actuator_bandwidth_rad_s, dt)
        self._damaged = (_discretise(damaged, nominal, actuator_bandwidth_rad_s, dt)
                         if damaged is not None else None)
        self.damage_step = round(damage_time_s / dt) if damaged is not None else None
        self.reset()

    def _row_template(self) -> list[float]:
        row = [0.0] * len(AIRCRAFT.fields)
        t = self.trim
        if t is not None:
            row[AIRCRAFT.index("stabilizer_rad")] = math.radians(t.stabilizer_deg)
            row[AIRCRAFT.index("throttle_norm")] = t.throttle
            row[_MACH] = t.mach
        return row

    def reset(self) -> np.ndarray:
        """At the trim: no deviation, the actuators at the trim commands."""
        self.k = 0
        self.z = np.concatenate((np.zeros(self._n), self.delta_trim))
        self.omega = (0.0, 0.0, 0.0)
        self.row = np.zeros(len(AIRCRAFT.fields))
        return self._row()

    def step(self, delta) -> np.ndarray:
        """Hold ``delta`` (rad, clipped to the limits) over one step; the measurement at its
        end."""
        d = np.clip(np.asarray(delta, dtype=float), -self.delta_max, self.delta_max)
        damaged = self.damage_step is not None and self.k >= self.damage_step
        phi, gam, c = self._damaged if damaged else self._nominal
        self.z = phi @ self.z + gam @ d + c
        self.k += 1
        row = self._row()
        self.omega = (float(row[0]), float(row[1]), float(row[2]))
        return row

    def _row(self) -> np.ndarray:
        row = list(self._template)
        x = (self.z[:self._n] + self._x0).tolist()
        for f, i in self._fields:
            row[f] = x[i]
        row[_MACH] = row[_VT] / self._a_fps
        a = self.z[self._n:].tolist()
        row[_AILERON_LEFT] = a[0]
        row[_AILERON_RIGHT] = -a[0]
        row[_ELEVATOR] = a[1]
        row[_RUDDER] = a[2]
        if self.damage_step is not None and self.k >= self.damage_step:
            row[_DAMAGE] = self.severity
        self.row[:] = row
        return self.row
