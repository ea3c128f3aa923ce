"""One flight: a plant and the flight-control computer in lockstep (the loop that wires the blocks).

Per step ``k`` at time ``t_k``::

    plant    -> values, omega, sigma   (the aircraft row and the measurements at t_k)
    FCC      -> delta_cmd              (from the rate command omega_c(t_k))
    delay    -> delta                  (delta_cmd of step k - n reaches the plant)
    plant.step(delta)                  -> the measurement at t_(k+1)

The plant is the JSBSim aircraft (its sensors, actuators and FDM), the linear rate model, or a
recorded flight (:mod:`gtm_adaptive.plant`); the FCC is the scenario's
(:mod:`gtm_adaptive.assembly` builds both). Row ``k`` of the flight data holds the state at
``t_k``, the FCC's signals and the command the plant received at ``t_k``; a flight whose FCC
reads something else than the truth (instruments, noise) also logs what it read
(``/measured``), and a plant with channels of its own (the disturbance) logs their rows.
Sinks (MCAP, Rerun) receive finished rows in batches.

The shape follows gymnasium: :meth:`Flight.reset` puts the aircraft at the trim, :meth:`Flight.step`
advances one step and returns the status, :meth:`Flight.run` flies to the end.

A flight ends ``completed`` at ``duration_s``, ``departed`` when the state leaves the scenario's
``[limits]`` or stops being finite (:mod:`gtm_adaptive.outcome`), or ``interrupted`` (Ctrl-C /
SIGTERM); in every case the sinks get every finished step and are closed.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

import numpy as np

from gtm_adaptive import assembly
from gtm_adaptive.fcc.controller import OUT_ADAPTIVE, OUT_COMMAND, OUT_FCC
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC, MEASURED, FlightData
from gtm_adaptive.outcome import FlightStatus, Limits

DELAYED = slice(FCC.index("delta_a_rad"), FCC.index("delta_r_rad") + 1)
DAMAGE = AIRCRAFT.index("damage_norm")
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


@dataclass
class Flight:
    """A scenario flown by a plant with the scenario's flight-control computer.

    Parameters
    ----------
    scenario : Scenario
        The validated scenario.
    sinks : sequence
        Flight-data sinks (see :mod:`gtm_adaptive.flightlog`, :mod:`gtm_adaptive.viewer`).
    plant : str or Plant
        What flies: a name of :data:`gtm_adaptive.assembly.PLANTS` (default ``"jsbsim"``) or a
        plant object (:class:`gtm_adaptive.plant.base.Plant`).
    controller : Controller, optional
        What controls it: None (default) for the scenario's flight-control computer (its
        ``adaptation.law``, built at each :meth:`reset` for the plant's command limits), or a
        controller object (:class:`gtm_adaptive.fcc.controller.Controller`), reset at each
        :meth:`reset`.

    Attributes
    ----------
    data : FlightData
        The flight's rows (empty until :meth:`reset`; always present).
    status : FlightStatus
        ``running`` until the flight ends.
    """

    scenario: object
    sinks: list = field(default_factory=list)
    plant: object = "jsbsim"
    controller: object = None

    def __post_init__(self) -> None:
        sc = self.scenario
        self.sinks = list(self.sinks)
        self.dt = 1.0 / sc.rate_hz
        self.n_steps = sc.n_steps
        self.batch = max(1, round(BATCH_S * sc.rate_hz))
        self.limits = Limits.from_scenario(sc.limits)
        self.params = assembly.fcc_parameters(sc)
        self.status = FlightStatus()
        if isinstance(self.plant, str):
            self.plant = assembly.make_plant(sc, self.plant)
        self._measured = not getattr(self.plant, "measures_truth", True)
        self._plant_channels = tuple(getattr(self.plant, "channels", ()))
        self.channels = ((MEASURED,) if self._measured else ()) + self._plant_channels
        self.data = FlightData(self.n_steps + 1, self.channels)
        self.model = assembly.nominal_model(sc)
        t = np.arange(self.n_steps + 1) * self.dt
        self.commands = np.ascontiguousarray(sc.commands.rate_command_array(t))
        self._command_rows = [tuple(c) for c in self.commands.tolist()]
        self.fcc = None

    @property
    def delta_max(self) -> np.ndarray:
        """The plant's command limits (rad), known after :meth:`reset`."""
        return self.plant.delta_max

    @property
    def trim(self):
        """The trim the flight started from (after :meth:`reset`; None for a recorded plant)."""
        return self.plant.trim

    # -- gymnasium-shaped interface -------------------------------------------------------------
    def reset(self) -> FlightData:
        """Trim the plant (the damage armed), reset the FCC; returns the (empty) flight data."""
        sc = self.scenario
        self.data = FlightData(self.n_steps + 1, self.channels)
        self.status = FlightStatus()
        self._meas = self.plant.reset()
        self._plant_step = self.plant.step
        if self.controller is None:
            self.fcc = assembly.make_controller(sc, self.model, self.plant.delta_max,
                                                self.params)
        else:
            self.fcc = self.controller
            self.fcc.reset()
        self.delay = assembly.make_delay(sc, self.model)
        self.k = 0
        self._flushed = 0
        self._sat = (False, False, False)
        self._damaged = False
        self._rows = (self.data.arrays[AIRCRAFT.topic], self.data.arrays[FCC.topic],
                      self.data.arrays[ADAPTIVE.topic])
        self._stores = tuple(RowStore(a) for a in self._rows)
        self._puts = tuple((st.array, st.pack, st.row_bytes) for st in self._stores)
        self._more = tuple((s.array, s.pack, s.row_bytes) for s in (
            RowStore(self.data.arrays[c.topic]) for c in self.channels))
        tuned = tuple(axis for axis, _, _ in self.fcc.tuners)
        for sink in self.sinks:
            sink.open(self.data, scenario_resolved=sc.resolved(), scenario_name=sc.name,
                      scenario_text=sc.source_text, scenario_filename=sc.source_name,
                      tuned_axes=tuned,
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
        values, omega, sigma = self._meas
        ac_put(ac, k * ac_bytes, *values)
        if self._more:
            self._log_more(k, omega, sigma)
        out = fcc.compute(self._command_rows[k], omega, sigma)
        delta = self.delay.push(out[OUT_COMMAND])
        fc_put(fc, k * fc_bytes, *out[OUT_FCC], *delta)
        ad_put(ad, k * ad_bytes, *out[OUT_ADAPTIVE])
        data.n = k + 1
        if fcc.sat != self._sat or (not self._damaged and values[DAMAGE] > 0.0):
            self._events(t, values)
        if fcc.windows:
            self._windows(t, fcc.windows)
        if self.limits.exceeded(values):
            reason = self.limits.check(values)
            if reason:
                return self._finish("departed", t, reason)
        if k >= self.n_steps:
            return self._finish("completed", t, "")
        self._meas = self._plant_step(delta)
        self.k = k = k + 1
        if k - self._flushed >= self.batch:
            self._flush()
        return self.status

    def run(self, progress=None, check=None, check_steps=()) -> FlightStatus:
        """Reset and fly to the end; ``progress(k, n)`` is called every batch if given.

        ``check(flight)``, if given, is called when the flight has flown each step number of
        ``check_steps`` (ascending); when it returns True the flight ends there, ``completed``
        (the stability criterion flying a flight on only until it is decided).

        Ctrl-C (or a SIGTERM turned into ``KeyboardInterrupt``) ends the flight ``interrupted``
        with every finished step delivered to the sinks, then re-raises. If the reset fails (a
        trim that does not converge), the sinks are closed before the error goes on: a sink that
        had not opened leaves nothing behind.
        """
        try:
            self.reset()
        except BaseException:
            self._close_sinks({"status": "interrupted", "t_end_s": 0.0, "steps": 0,
                               "reason": "the flight could not start"})
            raise
        checks = iter(check_steps if check is not None else ())
        at = next(checks, -1)
        try:
            while self.status.status == "running":
                self.step()
                if progress is not None and self.k % self.batch == 0:
                    progress(self.k, self.n_steps)
                if self.k == at and self.status.status == "running":
                    if check(self):
                        self._finish("completed", self.data.t[self.data.n - 1], "")
                    at = next(checks, -1)
        except KeyboardInterrupt:
            self._finish("interrupted", self.data.n and self.data.t[self.data.n - 1] or 0.0,
                         "interrupted by the user")
            raise
        finally:
            if self.status.status == "running":  # an exception escaped: keep what was flown
                self._finish("interrupted", self.k * self.dt, "error during the flight")
            self._close_sinks(self.status.as_dict())  # an interrupt inside _finish
        return self.status

    # -- internals -----------------------------------------------------------------------------
    def _log_more(self, k: int, omega, sigma) -> None:
        """The step's rows of the flight's further channels: the measurement the FCC read, and
        the plant's own channels (in :attr:`channels` order)."""
        more = iter(self._more)
        if self._measured:
            array, put, nbytes = next(more)
            put(array, k * nbytes, *omega, *sigma)
        for (array, put, nbytes), row in zip(more, self.plant.rows):
            put(array, k * nbytes, *row)

    def _events(self, t: float, values) -> None:
        """Damage and saturation start/end events of the step (aircraft row ``values``)."""
        if not self._damaged and values[DAMAGE] > 0.0:
            self._damaged = True
            self._event(t, "damage", {"severity": float(values[DAMAGE])})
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
        """End the flight once: the last events, the last rows, the sinks closed."""
        if self.status.status != "running":
            return self.status
        self.status = FlightStatus(status, float(t), reason, self.data.n)
        if status == "departed":
            self._event(t, "departure", {"reason": reason})
        elif status == "interrupted":
            self._event(t, "interrupted", {"reason": reason})
        self._event(t, "end_of_flight", self.status.as_dict())
        self._flush()
        self._close_sinks(self.status.as_dict())
        return self.status

    def _close_sinks(self, status: dict) -> None:
        """Close every sink (closing is idempotent: a second close does nothing)."""
        for sink in self.sinks:
            sink.close(status)
