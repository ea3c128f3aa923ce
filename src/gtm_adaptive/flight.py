"""One flight: JSBSim and the flight-control computer in lockstep (the loop that wires the blocks).

Per step ``k`` at time ``t_k``::

    sensors  -> omega, sigma        (aircraft state at t_k)
    FCC      -> delta_cmd           (from the rate command omega_c(t_k))
    delay    -> delta               (delta_cmd of step k - n reaches the aircraft)
    actuators <- delta ; JSBSim run -> state at t_(k+1)

Row ``k`` of the flight data holds the state at ``t_k``, the FCC's signals and the command the
aircraft received at ``t_k``. Sinks (MCAP, Rerun) receive finished rows in batches.

The shape follows gymnasium: :meth:`Flight.reset` puts the aircraft at the trim, :meth:`Flight.step`
advances one step and returns the status, :meth:`Flight.run` flies to the end.

A flight ends ``completed`` at ``duration_s``, ``departed`` when the state leaves the scenario's
``[limits]`` or stops being finite, or ``interrupted`` (Ctrl-C / SIGTERM); in every case the sinks
get every finished step and are closed.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

import numpy as np

from gtm_adaptive.actuators import Actuators
from gtm_adaptive.delay import TransportDelay
from gtm_adaptive.fcc.computer import FCCParameters, FlightControlComputer
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC, FlightData
from gtm_adaptive.outcome import FlightStatus, Limits
from gtm_adaptive.sensors import Sensors

DELAYED = slice(FCC.index("delta_a_rad"), FCC.index("delta_r_rad") + 1)
BATCH_S = 0.5  # sinks receive rows every half second of flight
SURFACES = ("aileron", "elevator", "rudder")


class RowStore:
    """Writes one row of floats per step into a preallocated C-contiguous float64 array.

    A row of ``n`` floats goes into the array's memory in one call (``struct.pack_into``), which
    is several times faster than assigning a sequence to a numpy row.
    """

    def __init__(self, array: np.ndarray) -> None:
        if array.dtype != np.float64 or not array.flags.c_contiguous or array.ndim != 2:
            raise ValueError("a row store needs a C-contiguous 2-D float64 array")
        self.array = array
        self.row_bytes = array.shape[1] * 8
        self.pack = struct.Struct(f"={array.shape[1]}d").pack_into

    def put(self, k: int, *values: float) -> None:
        self.pack(self.array, k * self.row_bytes, *values)


def fcc_parameters(scenario) -> FCCParameters:
    """The FCC's parameters from a scenario (radians and rad/s)."""
    c, a, t = scenario.controller, scenario.adaptation, scenario.tuner
    dt = 1.0 / scenario.rate_hz
    return FCCParameters(
        dt=dt,
        reference_bandwidth=tuple(c.reference_model_rad_s),
        kp=tuple(c.kp_resolved), ki=tuple(c.ki_resolved),
        lyapunov_q=tuple(c.lyapunov_q),
        adaptation=a.mode, gamma=tuple(a.gamma), basis=a.basis, basis_scale=a.basis_scale,
        basis_state_scale=a.basis_state_scale,
        weight_limit=a.weight_limit, tuned_axes=tuple(t.axes), gamma_apply_to=t.apply_to,
        target_pm_deg=t.target_pm_deg, window_steps=scenario.window_steps,
        gamma_min=t.gamma_min, gamma_max=t.gamma_max,
    )


def flight_condition(scenario):
    from gtm_adaptive.plant import FlightCondition

    tr = scenario.trim
    return FlightCondition(altitude_ft=tr.altitude_ft, mach=tr.mach, kcas=tr.kcas)


_MODEL_CACHE: dict = {}


def nominal_model(scenario):
    """The undamaged aircraft's linear rate model at the scenario's trim (cached per condition)."""
    return _rate_model(scenario, damaged=False)


def damaged_model(scenario):
    """The damaged aircraft's linear rate model at the scenario's trim condition (cached)."""
    return _rate_model(scenario, damaged=True)


def _rate_model(scenario, *, damaged: bool):
    from gtm_adaptive.plant import linearize

    key = (flight_condition(scenario), scenario.rate_hz, damaged)
    if key not in _MODEL_CACHE:
        _MODEL_CACHE[key] = linearize(key[0], damaged=damaged)
    return _MODEL_CACHE[key]


@dataclass
class Flight:
    """A scenario flown in JSBSim with the flight-control computer.

    Parameters
    ----------
    scenario : Scenario
        The validated scenario.
    sinks : sequence
        Flight-data sinks (see :mod:`gtm_adaptive.flightlog`, :mod:`gtm_adaptive.viewer`).
    """

    scenario: object
    sinks: list = field(default_factory=list)

    def __post_init__(self) -> None:
        sc = self.scenario
        self.dt = 1.0 / sc.rate_hz
        self.n_steps = sc.n_steps
        self.batch = max(1, round(BATCH_S * sc.rate_hz))
        self.delay_steps = sc.delay_steps
        self.limits = Limits.from_scenario(sc.limits)
        self.model = nominal_model(sc)
        self.params = fcc_parameters(sc)
        t = np.arange(self.n_steps + 1) * self.dt
        self.commands = np.ascontiguousarray(sc.commands.rate_command_array(t))
        self._command_rows = [tuple(c) for c in self.commands.tolist()]
        self.fdm = None
        self.status = FlightStatus()

    # -- gymnasium-shaped interface -------------------------------------------------------------
    def reset(self) -> FlightData:
        """Trim the aircraft, arm the damage, reset the FCC; returns the (empty) flight data."""
        from gtm_adaptive.plant import load_fdm, trim

        sc = self.scenario
        self.fdm = fdm = load_fdm(self.dt)
        for name, value in sc.aircraft.jsbsim_properties().items():
            fdm[name] = value
        dmg = sc.damage
        fdm["damage/trigger-time-s"] = dmg.time_s if dmg.enabled else 1e9
        fdm["damage/severity-cmd"] = dmg.severity
        self.trim = trim(fdm, flight_condition(sc))
        self.data = FlightData(self.n_steps + 1)
        s = sc.sensors
        self.sensors = Sensors(fdm, noise=s.noise, seed=s.seed,
                               rate_noise_rad_s=s.rate_noise_rad_s,
                               angle_noise_rad=s.angle_noise_rad, capacity=self.n_steps + 1)
        self.actuators = Actuators(fdm)
        self.fcc = FlightControlComputer(self.params, self.model, self.actuators.delta_max)
        self.delay = TransportDelay(self.delay_steps, self.model.delta_trim_rad)
        self.k = 0
        self._flushed = 0
        self._sat = (False, False, False)
        self._damaged = False
        self.status = FlightStatus()
        self._rows = (self.data.arrays[AIRCRAFT.topic], self.data.arrays[FCC.topic],
                      self.data.arrays[ADAPTIVE.topic])
        self._stores = tuple(RowStore(a) for a in self._rows)
        self._puts = tuple((st.array, st.pack, st.row_bytes) for st in self._stores)
        for sink in self.sinks:
            sink.open(self.data, scenario_resolved=sc.resolved(), scenario_name=sc.name,
                      scenario_text=sc.source_text, scenario_filename=sc.source_name,
                      tuned_axes=tuple(self.params.tuned_axes) if self.fcc.tuners else (),
                      target_pm_deg=(self.params.target_pm_deg
                                     if self.params.adaptation == "tuned" else None))
        return self.data

    def step(self) -> FlightStatus:
        """Fly one step; returns the status (``running`` until the flight ends)."""
        k = self.k
        data = self.data
        fcc = self.fcc
        (ac, ac_put, ac_bytes), (fc, fc_put, fc_bytes), (ad, ad_put, ad_bytes) = self._puts
        t = k * self.dt
        data.t[k] = t
        values, omega, sigma = self.sensors.sample()
        ac_put(ac, k * ac_bytes, *values)
        out = fcc.compute(self._command_rows[k], omega, sigma)
        delta = self.delay.push(out[15:18])
        fc_put(fc, k * fc_bytes, *out[0:18], *delta)
        ad_put(ad, k * ad_bytes, *out[18:25])
        data.n = k + 1
        if fcc.sat != self._sat or (not self._damaged and values[19] > 0.0):
            self._events(t, values)
        if fcc.windows:
            self._windows(t, fcc.windows)
        if self.limits.exceeded(values):
            reason = self.limits.check(np.array(values))
            if reason:
                return self._finish("departed", t, reason)
        if k >= self.n_steps:
            return self._finish("completed", t, "")
        self.actuators.write(delta)
        self.fdm.run()
        self.k = k = k + 1
        if k - self._flushed >= self.batch:
            self._flush()
        return self.status

    def run(self, progress=None) -> FlightStatus:
        """Reset and fly to the end; ``progress(k, n)`` is called every batch if given.

        Ctrl-C (or a SIGTERM turned into ``KeyboardInterrupt``) ends the flight ``interrupted``
        with every finished step delivered to the sinks, then re-raises.
        """
        self.reset()
        try:
            while self.status.status == "running":
                self.step()
                if progress is not None and self.k % self.batch == 0:
                    progress(self.k, self.n_steps)
        except KeyboardInterrupt:
            self._finish("interrupted", self.data.n and self.data.t[self.data.n - 1] or 0.0,
                         "interrupted by the user")
            raise
        finally:
            if self.status.status == "running":  # an exception escaped: keep what was flown
                self._finish("interrupted", self.k * self.dt, "error during the flight")
        return self.status

    # -- internals -----------------------------------------------------------------------------
    def _events(self, t: float, values) -> None:
        """Damage and saturation start/end events of the step (aircraft row ``values``)."""
        if not self._damaged and values[19] > 0.0:
            self._damaged = True
            self._event(t, "damage", {"severity": float(values[19])})
        sat = self.fcc.sat
        if sat != self._sat:
            for j in range(3):
                if sat[j] != self._sat[j]:
                    kind = "saturation_start" if sat[j] else "saturation_end"
                    self._event(t, kind, {"axis": AXES[j], "surface": SURFACES[j]})
            self._sat = sat

    def _windows(self, t: float, windows) -> None:
        """Tuner windows that ended this step, to the flight data and the sinks."""
        for axis, rec in windows:
            record = rec._asdict() if hasattr(rec, "_asdict") else dict(vars(rec))
            self.data.windows.setdefault(axis, []).append((t, record))
            for sink in self.sinks:
                sink.window(axis, t, record)

    def _event(self, t: float, kind: str, detail: dict) -> None:
        self.data.events.append((t, kind, detail))
        for sink in self.sinks:
            sink.event(t, kind, detail)

    def _flush(self) -> None:
        start, stop = self._flushed, self.data.n
        if stop > start:
            for sink in self.sinks:
                sink.flush(self.data, start, stop)
            self._flushed = stop

    def _finish(self, status: str, t: float, reason: str) -> FlightStatus:
        self.status = FlightStatus(status, float(t), reason, self.data.n)
        if status == "departed":
            self._event(t, "departure", {"reason": reason})
        elif status == "interrupted":
            self._event(t, "interrupted", {"reason": reason})
        self._event(t, "end_of_flight", self.status.as_dict())
        self._flush()
        for sink in self.sinks:
            sink.close(self.status.as_dict())
        return self.status
