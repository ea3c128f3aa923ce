"""One flight: a plant and the flight-control computer in lockstep (the loop that wires the blocks).

Per step ``k`` at time ``t_k``::

    plant    -> row                    (the aircraft row at t_k, its measured columns)
    FCC      -> delta_cmd              (from the rate command omega_c(t_k) and the measurement)
    delay    -> delta                  (delta_cmd of step k - n reaches the plant)
    plant.step(delta)                  -> the row at t_(k+1)

The plant is the JSBSim aircraft (its sensors, actuators and FDM), the linear rate model, or a
recorded flight (:mod:`gtm_adaptive.plant`); the FCC is the scenario's
(:mod:`gtm_adaptive.assembly` builds both). Everything of a step but the plant's own is one
compiled kernel, :func:`loop_step` (the measurement, the FCC's step, the delay, the rows of the
flight data, the departure limits; :mod:`gtm_adaptive.jit`); the Python around it acts on the
flags it returns (events, the tuners' windows, the end of the flight).

Row ``k`` of the flight data holds the state at ``t_k``, the FCC's signals and the command the
plant received at ``t_k``; a flight whose FCC reads something else than the truth (instruments,
noise) also logs what it read (``/measured``), and a plant with channels of its own (the
disturbance) logs their rows, made of its row by
:func:`~gtm_adaptive.plant.sensors.channel_row`. Sinks (MCAP, Rerun) receive finished rows in
batches.

The shape follows gymnasium: :meth:`Flight.reset` puts the aircraft at the trim, :meth:`Flight.step`
advances one step and returns the status, :meth:`Flight.run` flies to the end. A step is also two
calls, :meth:`Flight.command` (the FCC's command of step ``k`` from the row at ``t_k``, the row
recorded) then :meth:`Flight.actuate` (the plant steps with it), so that whatever acts between
them (an agent, :mod:`gtm_adaptive.envs`) acts on the same step's command; the two fly the same
bits as :meth:`Flight.step`, which stays one call for the loop's speed.

A flight ends ``completed`` at ``duration_s``, ``departed`` when the state leaves the scenario's
``[limits]`` or stops being finite (:mod:`gtm_adaptive.outcome`), or ``interrupted`` (Ctrl-C /
SIGTERM); in every case the sinks get every finished step and are closed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gtm_adaptive import assembly, jit
from gtm_adaptive.delay import delay_push
from gtm_adaptive.fcc.computer import family_step
from gtm_adaptive.fcc.controller import (
    COL_COMMAND,
    FCC_COLUMNS,
    OUT_FIELD,
    WINDOW_ENDED,
    CompiledController,
    share,
)
from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC, FlightData
from gtm_adaptive.flightdata import MEASURED as MEASURED_CHANNEL
from gtm_adaptive.jit import Layout, bind, kernel, matrix, matrix_row, scalar, vector
from gtm_adaptive.outcome import FlightStatus, Limits, limits_exceeded
from gtm_adaptive.plant.actuators import normalised
from gtm_adaptive.plant.sensors import MEASURED, channel_row, measure

DELAYED = slice(FCC.index("delta_a_rad"), FCC.index("delta_r_rad") + 1)
DAMAGE = AIRCRAFT.index("damage_norm")
BATCH_S = 0.5  # sinks receive rows every half second of flight
SURFACES = ("aileron", "elevator", "rudder")

#: The loop's memory: the measurement, the delay, the rate commands and noise of the flight.
MEMORY = Layout("Loop", (
    ("meas", len(MEASURED)), ("source", len(MEASURED)), ("noise", ("noise_steps", len(MEASURED))),
    ("commands", ("steps", 3)), ("limits", 7),
    ("delay_buffer", ("delay_size", 3)), ("delay_state", 4), ("delayed", 3),
    ("flags", 2),  # the saturated axes' bits of the last step; 1.0 once the damage is reported
    ("inv_scale", 3), ("normalise", 1), ("plant_command", 3),
))
F = MEMORY.fields

#: Bits of a step's flags: what the Python side of the loop acts on (the step's saturated axes
#: are in the bits from :data:`SAT_SHIFT` on).
WINDOW, SATURATION, DAMAGED, DEPARTED = 1, 2, 4, 8
SAT_SHIFT = 4

#: The controller step :func:`loop_step` calls; :func:`gtm_adaptive.jit.bind` binds the flown
#: FCC's (this is the default).
controller_step = family_step


@kernel
def record_step(k, t, row, out, delayed, times, aircraft, fcc, adaptive):
    """Row ``k`` of the flight data: the time, the aircraft row (the first columns of the plant's
    row), the controller's output and the delayed command (``/fcc``), its adaptive part."""
    times[k] = t
    for i in range(aircraft.shape[1]):
        aircraft[k, i] = row[i]
    for i in range(FCC_COLUMNS):
        fcc[k, i] = out[i]
    for i in range(fcc.shape[1] - FCC_COLUMNS):
        fcc[k, FCC_COLUMNS + i] = delayed[i]
    for i in range(adaptive.shape[1]):
        adaptive[k, i] = out[FCC_COLUMNS + i]


@kernel
def loop_step(k, t, row, mem, ctl, times, aircraft, fcc, adaptive, measured, terms, extra):
    """One step of the closed loop after the plant's: measure, compute, delay, record, check.

    Parameters
    ----------
    k : int
        The step.
    t : float
        Its time (s).
    row : array
        The plant's row of the step (the truth first).
    mem : array
        The loop's memory (:data:`MEMORY`).
    ctl : array
        The controller's memory (its step is ``controller_step``).
    times, aircraft, fcc, adaptive : array
        The flight data's time column and channels; row ``k`` is written.
    measured : array
        The ``/measured`` channel (row ``k`` written: what the FCC read), or no rows when the
        flight does not log it.
    terms, extra : array
        The plant's own channel: its :func:`~gtm_adaptive.plant.sensors.channel_row` table and
        its rows (row ``k`` written), or no rows.

    Returns
    -------
    flags : int
        :data:`WINDOW`, :data:`SATURATION` (a change), :data:`DAMAGED` (the first step the damage
        shows), :data:`DEPARTED` (a departure limit crossed), and the saturated axes in the bits
        from :data:`SAT_SHIFT`.
    delta_a, delta_e, delta_r : float
        The delayed surface command that reaches the plant now: in rad, or, when the memory's
        ``normalise`` is set, as the aircraft's normalised inputs (:func:`normalised`).
    """
    meas = vector(mem, F.meas)
    measure(row, vector(mem, F.source), matrix(mem, F.noise), k, meas)
    code = controller_step(matrix_row(mem, F.commands, k), meas[0:3], meas[3:7], ctl)
    return loop_record(k, t, row, mem, vector(ctl, OUT_FIELD), code, times, aircraft, fcc,
                       adaptive, measured, terms, extra)


@kernel
def loop_measure(k, row, mem):
    """The measurement of step ``k`` into the loop's memory (the first part of
    :func:`loop_step`, for a controller that is not a kernel)."""
    measure(row, vector(mem, F.source), matrix(mem, F.noise), k, vector(mem, F.meas))


@kernel
def loop_record(k, t, row, mem, out, code, times, aircraft, fcc, adaptive, measured, terms,
                extra):
    """The rest of :func:`loop_step` once the controller gave its output ``out`` and ``code``
    (:mod:`gtm_adaptive.fcc.controller`): delay, record, check; returns what it returns."""
    meas = vector(mem, F.meas)
    delayed = vector(mem, F.delayed)
    delay_push(out[COL_COMMAND:COL_COMMAND + 3], matrix(mem, F.delay_buffer),
               vector(mem, F.delay_state), delayed)
    record_step(k, t, row, out, delayed, times, aircraft, fcc, adaptive)
    if measured.shape[0] > 0:
        for i in range(meas.shape[0]):
            measured[k, i] = meas[i]
    if extra.shape[0] > 0:
        channel_row(row, terms, extra[k])
    flags = code & WINDOW
    sat = code >> 1
    last = vector(mem, F.flags)
    if sat != int(last[0]):
        flags |= SATURATION
        last[0] = sat
    if last[1] == 0.0 and row[DAMAGE] > 0.0:
        flags |= DAMAGED
        last[1] = 1.0
    if limits_exceeded(row, vector(mem, F.limits)):
        flags |= DEPARTED
    command = delayed
    if scalar(mem, F.normalise) != 0.0:
        command = vector(mem, F.plant_command)
        normalised(delayed, vector(mem, F.inv_scale), command)
    return flags | (sat << SAT_SHIFT), command[0], command[1], command[2]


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
        if len(self._plant_channels) > 1:
            raise ValueError(f"plant {self.plant.name}: a flight logs at most one channel of the "
                             f"plant's own, got {len(self._plant_channels)}")
        self.channels = ((MEASURED_CHANNEL,) if self._measured else ()) + self._plant_channels
        self.data = FlightData(self.n_steps + 1, self.channels)
        self.model = assembly.nominal_model(sc)
        t = np.arange(self.n_steps + 1) * self.dt
        self.commands = np.ascontiguousarray(sc.commands.rate_command_array(t))
        self.fcc = None
        self._pending = None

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
        self._row = self.plant.reset()
        if self.controller is None:
            self.fcc = assembly.make_controller(sc, self.model, self.plant.delta_max,
                                                self.params)
        else:
            self.fcc = self.controller
            self.fcc.reset()
        self.delay = assembly.make_delay(sc, self.model)
        self.k = 0
        self._pending = None
        self._flushed = 0
        self._sat = (False, False, False)
        self._memory()
        tuned = tuple(axis for axis, _, _ in self.fcc.tuners)
        for sink in self.sinks:
            sink.open(self.data, scenario_resolved=sc.resolved(), scenario_name=sc.name,
                      scenario_text=sc.source_text, scenario_filename=sc.source_name,
                      tuned_axes=tuned,
                      target_pm_deg=(self.params.target_pm_deg
                                     if self.params.adaptation == "tuned" else None))
        return self.data

    def _memory(self) -> None:
        """The loop's memory for this flight and its compiled step (after the reset)."""
        measurement = self.plant.measurement
        self.mem = MEMORY.allocate(noise_steps=len(measurement.noise), steps=len(self.commands),
                                   delay_size=len(self.delay.buffer))
        v = self.memory = MEMORY.views(self.mem)
        v.source[:] = measurement.source
        v.noise[:] = measurement.noise
        v.commands[:] = self.commands
        v.limits[:] = self.limits.vector
        # the kernel gives the aircraft its own inputs when the plant's class takes them (not a
        # wrapper that passes attributes through and changes the command in its own step)
        normalised_step = getattr(type(self.plant), "step_normalised", None)
        self._plant_step = None if normalised_step is None else self.plant.step_normalised
        if self._plant_step is not None:
            v.normalise[0] = 1.0
            v.inv_scale[:] = 1.0 / np.asarray(self.plant.delta_max, dtype=float)
        else:
            self._plant_step = self._step_plant
        share(self.delay, buffer=v.delay_buffer, state=v.delay_state, out=v.delayed)
        arrays = self.data.arrays
        # a controller of this package steps inside the loop's kernel; another (any object with
        # the Controller interface) is called between the loop's two halves
        self._foreign = not (isinstance(self.fcc, CompiledController)
                             and type(self.fcc).compute is CompiledController.compute)
        self.compiled = jit.plan(self.n_steps + 1) and not self._foreign
        if self._foreign:
            self._measure = jit.interpreted(loop_measure)
            self._record = jit.interpreted(loop_record)
            self._step = self._foreign_step
            args = jit.views(self._row, self.mem)
        elif self.compiled:
            self._step = jit.compiled(bind(loop_step, controller_step=self.fcc.kernel))
            args = (self._row, self.mem, self.fcc.mem)
        else:
            self._step = jit.interpreted(bind(loop_step, controller_step=self.fcc.kernel))
            args = jit.views(self._row, self.mem, self.fcc.mem)
        measured = (arrays[MEASURED_CHANNEL.topic] if self._measured
                    else np.zeros((0, len(MEASURED))))
        if self._plant_channels:
            terms = np.ascontiguousarray(self.plant.channel_terms[0])
            extra = arrays[self._plant_channels[0].topic]
        else:
            terms, extra = np.zeros((0, 1)), np.zeros((0, 1))
        self._args = args + (self.data.t, arrays[AIRCRAFT.topic], arrays[FCC.topic],
                             arrays[ADAPTIVE.topic], measured, terms, extra)

    def step(self) -> FlightStatus:
        """Fly one step; returns the status (``running`` until the flight ends).

        The same as :meth:`command` then :meth:`actuate`, in one call (the loop's own).
        """
        k = self.k
        t = k * self.dt
        flags, da, de, dr = self._step(k, t, *self._args)
        self.data.n = k + 1
        if flags and self._flags(t, flags):
            return self.status
        if k >= self.n_steps:
            return self._finish("completed", t, "")
        self._plant_step(da, de, dr)
        self.k = k = k + 1
        if k - self._flushed >= self.batch:
            self._flush()
        return self.status

    def command(self) -> FlightStatus:
        """The first half of :meth:`step`: the FCC's command of step ``k`` and its row.

        The row at ``t_k`` is measured, the FCC computes its command, the delay gives what
        reaches the plant, row ``k`` of the flight data is written and the departure limits are
        checked; the plant is not stepped. Between this and :meth:`actuate`, the step's row is
        ``data`` row ``k`` (``data.n - 1``) and :attr:`pending` holds the plant's command, so
        that an agent acting on row ``k`` (:mod:`gtm_adaptive.envs`, through the plant it
        wraps) acts on the command of the same step. Returns the status: a flight that ends
        at this row (``departed``, or ``completed`` at ``duration_s``) is not actuated.
        """
        if self._pending is not None:
            raise RuntimeError("command(): step k's command is pending: call actuate() first")
        if self.status.status != "running":
            raise RuntimeError(f"command(): the flight has ended ({self.status.status})")
        k = self.k
        t = k * self.dt
        flags, da, de, dr = self._step(k, t, *self._args)
        self.data.n = k + 1
        if flags and self._flags(t, flags):
            return self.status
        if k >= self.n_steps:
            return self._finish("completed", t, "")
        self._pending = (da, de, dr)
        return self.status

    def actuate(self) -> FlightStatus:
        """The second half of :meth:`step`: the plant flies step ``k`` with the command of
        :meth:`command` (:attr:`pending`), to the row at ``t_(k+1)``; returns the status."""
        pending = self._pending
        if pending is None:
            raise RuntimeError("actuate(): no command pending: call command() first")
        self._pending = None
        self._plant_step(*pending)
        self.k = k = self.k + 1
        if k - self._flushed >= self.batch:
            self._flush()
        return self.status

    @property
    def pending(self):
        """The plant's command of step ``k`` between :meth:`command` and :meth:`actuate`
        (the delayed command, in rad or as the aircraft's normalised inputs), else None."""
        return self._pending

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
    def _foreign_step(self, k, t, row, mem, *data):
        """:func:`loop_step` around a controller that is not a kernel: its ``compute`` between
        :func:`loop_measure` and :func:`loop_record`."""
        self._measure(k, row, mem)
        m = self.memory.meas.tolist()
        ctl = self.fcc
        out = ctl.compute(tuple(self.commands[k].tolist()), (m[0], m[1], m[2]),
                          (m[3], m[4], m[5], m[6]))
        sat = ctl.sat
        code = (int(sat[0]) | int(sat[1]) << 1 | int(sat[2]) << 2) << 1
        if ctl.windows:
            code |= WINDOW_ENDED
        return self._record(k, t, row, mem, memoryview(np.array(out, dtype=float)), code, *data)

    def _flags(self, t: float, flags: int) -> bool:
        """Act on the flags of a step (events, the tuners' windows, a departure); True when
        the flight ended there."""
        if flags & (SATURATION | DAMAGED):
            self._events(t, flags)
        if flags & WINDOW:
            self._windows(t, self.fcc.windows if self._foreign else self.fcc.close_windows())
        if flags & DEPARTED:
            reason = self.limits.check(self._row)
            if reason:
                self._finish("departed", t, reason)
                return True
        return False

    def _step_plant(self, da: float, de: float, dr: float) -> None:
        """Step a plant that takes the command in radians."""
        self.plant.step((da, de, dr))

    def _events(self, t: float, flags: int) -> None:
        """Damage and saturation start/end events of the step."""
        if flags & DAMAGED:
            self._event(t, "damage", {"severity": float(self._row[DAMAGE])})
        if flags & SATURATION:
            sat = tuple(bool(flags >> (SAT_SHIFT + j) & 1) for j in range(3))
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
