"""Rerun sink of a flight: live viewing (spawned viewer or web viewer) or a ``.rrd`` file.

Data goes out in columns (``send_columns``), one call per plot entity for a whole stretch of
rows, on the ``sim_time`` timeline (simulation time). Rows handed to :meth:`RerunSink.flush`
are held until :attr:`RerunSink.send_interval_s` of wall time has passed since the last send
(or :attr:`RerunSink.max_pending_rows` have gathered), so that the per-call cost is spread over
many steps; a viewer still sees the flight move several times a second.

Viewer units are degrees and degrees per second (the flight itself works in radians).

Rerun's usage analytics are turned off (Rerun's own ``rerun analytics disable``, which
records the choice in Rerun's configuration) unless the environment variable
:data:`ANALYTICS_OPT_IN_ENV` is set to ``1``.

Addresses: the viewer's gRPC server (``spawn``, ``serve``) and the web viewer (``serve``) listen
on :data:`DEFAULT_ADDRESS` (this machine only) unless another address is asked for. Rerun's
in-process server listens on every interface, so ``serve`` runs Rerun's own server (the
``rerun --serve-web`` command, bound to the address) in a process of its own and streams to it;
that server keeps the recording for the browser until :meth:`RerunSink.stop`.

Files: ``save`` checks its path when the sink is created and takes the file
(:func:`gtm_adaptive.paths.claim_file`) only when the flight starts (:meth:`RerunSink.open`).
"""

from __future__ import annotations

import atexit
import ipaddress
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.parse
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from gtm_adaptive import paths
from gtm_adaptive.errors import UserError
from gtm_adaptive.flightdata import (
    ADAPTIVE,
    AIRCRAFT,
    ATMOSPHERE,
    AXES,
    FCC,
    MEASURED,
    TUNER_FIELDS,
    FlightData,
)
from gtm_adaptive.viewer import blueprint as bp

ANALYTICS_OPT_IN_ENV = "GTM_ADAPTIVE_RERUN_ANALYTICS"
MODES = ("spawn", "serve", "save")
DEG = 180.0 / math.pi

# colours
GREY, BLUE, ORANGE, RED = (150, 150, 150), (60, 120, 230), (245, 140, 30), (230, 40, 40)
AXIS_COLOURS = {"p": (230, 80, 80), "q": (80, 180, 80), "r": (80, 120, 230)}


FLUSH_TIMEOUT_S = 10.0  # longest wait for a viewer (spawn, serve) to take the last data
SERVER_START_S = 30.0  # longest wait for Rerun's server (serve) to listen

DEFAULT_ADDRESS = "127.0.0.1"
"""Where the viewer's servers listen unless asked otherwise: this machine only."""


class ViewerError(UserError):
    """The Rerun viewer cannot be started or its output file cannot be written."""


def rerun_executable() -> str | None:
    """Path of the ``rerun`` command installed with the SDK (or on PATH), None if absent."""
    try:
        import rerun_cli

        exe = Path(rerun_cli.__file__).parent / ("rerun.exe" if os.name == "nt" else "rerun")
        if exe.exists():
            return str(exe)
    except ImportError:
        pass
    beside = Path(sys.executable).parent / "rerun"
    if beside.exists():
        return str(beside)
    return shutil.which("rerun")


def _analytics_config() -> Path | None:
    if sys.platform.startswith("linux"):
        base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
        return Path(base) / "rerun" / "analytics.json"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Application Support" / "rerun" / "analytics.json"
    return None


def analytics_disabled() -> bool:
    """Whether Rerun's analytics configuration says analytics are off."""
    cfg = _analytics_config()
    try:
        return cfg is not None and json.loads(cfg.read_text()).get("analytics_enabled") is False
    except (OSError, ValueError):
        return False


def ensure_analytics_off() -> None:
    """Turn Rerun's usage analytics off unless the user opted in (``GTM_ADAPTIVE_RERUN_ANALYTICS=1``)."""
    if os.environ.get(ANALYTICS_OPT_IN_ENV, "").strip().lower() in ("1", "true", "yes", "on"):
        return
    if analytics_disabled():
        return
    exe = rerun_executable()
    if exe is None:
        return
    try:
        subprocess.run([exe, "analytics", "disable"], capture_output=True, timeout=30,
                       check=False)
    except (OSError, subprocess.SubprocessError):
        pass


def euler_to_quaternion_xyzw(phi: np.ndarray, theta: np.ndarray, psi: np.ndarray) -> np.ndarray:
    """Body-to-NED rotation (yaw psi, pitch theta, roll phi; radians) as quaternions xyzw."""
    cr, sr = np.cos(phi / 2), np.sin(phi / 2)
    cp, sp = np.cos(theta / 2), np.sin(theta / 2)
    cy, sy = np.cos(psi / 2), np.sin(psi / 2)
    w = cr * cp * cy + sr * sp * sy
    x = sr * cp * cy - cr * sp * sy
    y = cr * sp * cy + sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    return np.column_stack((x, y, z, w))


def _series(data: FlightData, rows: slice) -> dict[str, np.ndarray]:
    """Values of every per-step plot entity over ``rows``, shape ``(n, k)``, viewer units."""
    ac = data.arrays[AIRCRAFT.topic][rows]
    fc = data.arrays[FCC.topic][rows]
    ad = data.arrays[ADAPTIVE.topic][rows]
    ia, ifc, iad = AIRCRAFT.index, FCC.index, ADAPTIVE.index
    measured = data.arrays[MEASURED.topic][rows] if data.has(MEASURED) else None
    out = {}
    for a in AXES:
        cols = [fc[:, ifc(f"cmd_{a}_rad_s")], fc[:, ifc(f"ref_{a}_rad_s")],
                ac[:, ia(f"{a}_rad_s")]]
        if measured is not None:
            cols.append(measured[:, MEASURED.index(f"{a}_rad_s")])
        out[bp.RATE_PLOTS[a]] = np.column_stack(cols) * DEG
    out[bp.ERROR_PLOT] = fc[:, [ifc(f"err_{a}_rad_s") for a in AXES]] * DEG
    out[bp.UAD_PLOT] = fc[:, [ifc(f"uad_{a}_rad_s2") for a in AXES]] * DEG
    out[bp.SURFACE_PLOT] = ac[:, [ia(f) for f in SURFACE_FIELDS]] * DEG
    out[bp.ATTITUDE_PLOT] = ac[:, [ia(f) for f in ATTITUDE_FIELDS]] * DEG
    out[bp.GAMMA_PLOT] = ad[:, [iad(f"gamma_{a}") for a in AXES]]
    if data.has(ATMOSPHERE):
        air = data.arrays[ATMOSPHERE.topic][rows]
        out[bp.AIR_VELOCITY_PLOT] = air[:, [ATMOSPHERE.index(f) for f in AIR_VELOCITY_FIELDS]]
        out[bp.AIR_RATES_PLOT] = air[:, [ATMOSPHERE.index(f"{a}_turb_rad_s")
                                         for a in AXES]] * DEG
    return out


AIR_VELOCITY_FIELDS = tuple(f"{what}_{d}_fps" for what in ("turb", "gust", "wind")
                            for d in ("north", "east", "down"))


SURFACE_FIELDS = ("aileron_left_rad", "aileron_right_rad", "spoiler_left_rad",
                  "spoiler_right_rad", "elevator_rad", "stabilizer_rad", "rudder_rad")
ATTITUDE_FIELDS = ("alpha_rad", "beta_rad", "phi_rad", "theta_rad")

SERIES_STYLE = {
    **{bp.RATE_PLOTS[a]: (["command", "reference", "actual"], [GREY, BLUE, ORANGE]) for a in AXES},
    bp.ERROR_PLOT: ([f"e_{a}" for a in AXES], [AXIS_COLOURS[a] for a in AXES]),
    bp.UAD_PLOT: ([f"u_ad {a}" for a in AXES], [AXIS_COLOURS[a] for a in AXES]),
    bp.SURFACE_PLOT: (["aileron L", "aileron R", "spoiler L", "spoiler R", "elevator",
                       "stabilizer", "rudder"],
                      [(230, 80, 80), (240, 150, 150), (150, 90, 200), (200, 160, 230),
                       (80, 180, 80), (40, 120, 40), (80, 120, 230)]),
    bp.ATTITUDE_PLOT: (["alpha", "beta", "phi", "theta"],
                       [(230, 80, 80), (80, 180, 80), (80, 120, 230), (200, 150, 40)]),
    bp.GAMMA_PLOT: ([f"Gamma {a}" for a in AXES], [AXIS_COLOURS[a] for a in AXES]),
    bp.AIR_VELOCITY_PLOT: ([f"{what} {d}" for what in ("turbulence", "gust", "wind")
                            for d in ("N", "E", "D")],
                           [(230, 80, 80), (80, 180, 80), (80, 120, 230),
                            (240, 150, 150), (150, 220, 150), (150, 170, 240),
                            (150, 60, 60), (60, 120, 60), (60, 80, 150)]),
    bp.AIR_RATES_PLOT: ([f"turbulence {a}" for a in AXES], [AXIS_COLOURS[a] for a in AXES]),
}
MEASURED_STYLE = (["command", "reference", "actual", "measured"],
                  [GREY, BLUE, ORANGE, (170, 170, 60)])


class RerunSink:
    """Sink sending a flight to Rerun.

    Parameters
    ----------
    mode : {"spawn", "serve", "save"}
        ``spawn`` starts the native viewer; ``serve`` serves the recording over gRPC with the
        web viewer (its address is :attr:`url`); ``save`` writes ``path``.
    path : str or Path, optional
        The ``.rrd`` file (``save`` mode only). Refused here if it cannot be written; taken
        when the flight starts.
    web_port, grpc_port : int
        Ports of the web viewer and of the gRPC server (``serve``; ``spawn`` uses ``grpc_port``).
    address : str
        IP address the servers listen on (``spawn``, ``serve``): :data:`DEFAULT_ADDRESS`,
        this machine only, unless another is asked for (``0.0.0.0``: every interface).
    if_exists : {"replace", "refuse", "rename"}
        ``save``: what happens to a file that exists (see :func:`gtm_adaptive.paths.claim_file`).
    hint : str
        Added to the message that refuses an existing file.
    send_interval_s : float
        Wall time between two sends of held rows.
    application_id : str
        Rerun application id.

    Notes
    -----
    State: the recording stream, the rows not yet sent (``[sent, flushed)``), the damage time
    and the extent of each plot's data (for the damage markers); in ``serve`` mode, the server
    process. ``close`` is idempotent; ``stop`` ends the server.
    """

    max_pending_rows = 50_000

    def __init__(self, mode: str, path: str | os.PathLike[str] | None = None, *,
                 web_port: int = 9090, grpc_port: int = 9876, address: str = DEFAULT_ADDRESS,
                 if_exists: str = "replace", hint: str = "", send_interval_s: float = 0.25,
                 application_id: str = "gtm-adaptive") -> None:
        if mode not in MODES:
            raise ViewerError(f"Rerun mode {mode!r} is not one of {', '.join(MODES)}")
        if if_exists not in paths.IF_EXISTS:
            raise ValueError(f"if_exists={if_exists!r}; allowed: {', '.join(paths.IF_EXISTS)}")
        if mode == "save":
            if path is None:
                raise ViewerError("Rerun 'save' mode needs a .rrd path")
            path = Path(path)
            paths.check_writable(path, WHAT, ViewerError, exists_ok=if_exists != "refuse",
                                 hint=hint)
        self.mode = mode
        self.path = Path(path) if path is not None else None
        self.if_exists = if_exists
        self._hint = hint
        self.address = _check_address(address)
        self.url: str | None = None
        self.grpc_url: str | None = None
        self.send_interval_s = send_interval_s
        self.opened = False
        self._claim: paths.Claim | None = None
        self._server: subprocess.Popen | None = None
        ensure_analytics_off()
        import rerun as rr

        self._rr = rr
        self.rec = rr.RecordingStream(application_id, send_properties=False)
        try:
            if mode == "spawn":
                if sys.platform.startswith("linux") and not (
                        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
                    raise ViewerError("no display here for the native viewer (neither DISPLAY "
                                      "nor WAYLAND_DISPLAY is set); use --rerun-serve to watch "
                                      "in a browser, or --rerun-save FILE.rrd")
                self._spawn(grpc_port)
            elif mode == "serve":
                self._serve(web_port, grpc_port)
        except ViewerError:
            self.stop()
            raise
        except Exception as exc:  # noqa: BLE001 - report any start failure as a user error
            self.stop()
            raise ViewerError(f"cannot start the Rerun viewer ({mode}): {exc}") from None
        self._sent = 0
        self._flushed = 0
        self._last_send = 0.0
        self._t_damage: float | None = None
        self._extent: dict[str, tuple[float, float]] = {}
        self._marked: dict[str, tuple[float, float]] = {}
        self._tuned: tuple[str, ...] = ()
        self._target_pm: float | None = None
        self._windows: list[tuple[str, float, float, float, float]] = []  # held, not yet sent
        self._closed = False
        self._data: FlightData | None = None
        self.send_s = 0.0  # wall time spent sending, s (for cost reports)

    # -- viewers and servers -------------------------------------------------------------------

    def _spawn(self, grpc_port: int) -> None:
        """The native viewer (the one installed with the SDK, even off PATH), its server bound
        to :attr:`address`."""
        import rerun_bindings

        rerun_bindings.spawn(port=grpc_port, memory_limit="75%", server_memory_limit="1GiB",
                             executable_name="rerun", executable_path=rerun_executable(),
                             extra_args=["--bind", self.address],
                             extra_env=[("RERUN_APP_ONLY", "true")])
        self.grpc_url = f"rerun+http://{_host(self.address)}:{grpc_port}/proxy"
        self.rec.connect_grpc(self.grpc_url)

    def _serve(self, web_port: int, grpc_port: int) -> None:
        """Rerun's own server and web viewer in a process of their own, bound to
        :attr:`address`; the recording streams to it."""
        exe = rerun_executable()
        if exe is None:
            raise ViewerError("the rerun command (installed with rerun-sdk) was not found")
        for port in (grpc_port, web_port):
            _check_port_free(self.address, port)
        cmd = [exe, "--serve-web", "--bind", self.address, "--port", str(grpc_port),
               "--web-viewer-port", str(web_port)]
        self._server = subprocess.Popen(cmd, stdin=subprocess.DEVNULL,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                        preexec_fn=_end_with_parent)  # noqa: PLW1509
        _SERVERS.add(self._server)
        host = _host(self.address)
        deadline = time.monotonic() + SERVER_START_S
        while not (_listening(host, grpc_port) and _listening(host, web_port)):
            if self._server.poll() is not None:
                raise ViewerError(f"Rerun's server ended at start (exit code "
                                  f"{self._server.returncode}); ports {grpc_port} and "
                                  f"{web_port} on {self.address}")
            if time.monotonic() > deadline:
                raise ViewerError(f"Rerun's server did not listen on {self.address} ports "
                                  f"{grpc_port} and {web_port} within {SERVER_START_S:g} s")
            time.sleep(0.05)
        self.grpc_url = f"rerun+http://{host}:{grpc_port}/proxy"
        self.rec.connect_grpc(self.grpc_url)
        self.url = (f"http://{host}:{web_port}/?url="
                    f"{urllib.parse.quote(self.grpc_url, safe='')}")

    def stop(self) -> None:
        """End Rerun's server (``serve``): the browser keeps what it has, nothing more is
        served. Idempotent; nothing to do in the other modes."""
        server, self._server = self._server, None
        if server is None:
            return
        try:
            self.rec.disconnect()  # nothing more goes to it (and no complaint that it left)
        except Exception:  # noqa: BLE001, S110 - the server is ended anyway
            pass
        _SERVERS.discard(server)
        _end(server)

    # -- sink protocol -------------------------------------------------------------------------

    def open(self, data: FlightData, *, scenario_resolved: Mapping[str, object],
             scenario_name: str, scenario_text: str, scenario_filename: str,
             tuned_axes: Sequence[str], target_pm_deg: float | None) -> None:
        """Send the layout and the static parts: series names and colours, the aircraft body."""
        rr, rec = self._rr, self.rec
        if self.mode == "save" and not self.opened:
            claim = paths.claim_file(self.path, WHAT, ViewerError, if_exists=self.if_exists,
                                     hint=self._hint)
            try:
                rec.save(str(claim.path))
            except Exception as exc:  # noqa: BLE001 - reported as a user error
                claim.remove()
                claim.close()
                raise ViewerError(f"cannot write {WHAT} {paths.shown(claim.path)}: "
                                  f"{exc}") from None
            self._claim = claim  # held (with its lock) until the file is complete
            self.path = claim.path
        self.opened = True
        self._tuned = tuple(tuned_axes)
        self._target_pm = target_pm_deg
        rec.send_recording_name(f"gtm-adaptive: {scenario_name}")
        rec.send_blueprint(bp.flight_blueprint(air=data.has(ATMOSPHERE)))
        for entity, (names, colours) in SERIES_STYLE.items():
            if entity in bp.RATE_PLOTS.values() and data.has(MEASURED):
                names, colours = MEASURED_STYLE
            rec.log(entity, rr.SeriesLines(names=names, colors=colours), static=True)
        for axis in tuned_axes:
            c = [AXIS_COLOURS.get(axis, GREY)]
            rec.log(f"{bp.ALPHA0_PLOT}/{axis}", rr.SeriesLines(names=[f"alpha0 {axis}"],
                    colors=c), static=True)
            rec.log(f"{bp.PM_PLOT}/{axis}", rr.SeriesLines(names=[f"PM {axis}"], colors=c),
                    static=True)
            rec.log(f"{bp.TDM_PLOT}/{axis}", rr.SeriesLines(names=[f"TDM {axis}"], colors=c),
                    static=True)
        if target_pm_deg is not None:
            rec.log(f"{bp.PM_PLOT}/target", rr.SeriesLines(
                names=[f"target {target_pm_deg:g} deg"], colors=[GREY], widths=[2.0]),
                static=True)
        for plot in bp.TIME_PLOTS:
            rec.log(f"{plot}/damage", rr.SeriesLines(names=["damage"], colors=[RED], widths=[2.5],
                    aggregation_policy="Off"), static=True)
        rec.log(bp.SCENARIO_DOC, rr.TextDocument(scenario_text, media_type="text/plain"),
                static=True)
        self._log_body()

    def flush(self, data: FlightData, start: int, stop: int) -> None:
        """Take rows ``[start, stop)``; send what is held when the send interval has passed."""
        self._flushed = max(self._flushed, stop)
        now = time.perf_counter()
        if (now - self._last_send >= self.send_interval_s
                or self._flushed - self._sent >= self.max_pending_rows):
            self._send(data)

    def window(self, axis: str, t_s: float, record: Mapping[str, float]) -> None:
        """Plot one tuner window: alpha0, phase margin (with the target), delay margin.

        Windows are held and go out as columns with the next send of rows (or at close).
        """
        self._windows.append((axis, float(t_s), float(record["alpha0"]),
                              float(record["pm_est_deg"]), float(record["tdm_est_s"])))

    def _send_windows(self) -> None:
        """Send the held windows, one column per plot entity."""
        if not self._windows:
            return
        rr, rec = self._rr, self.rec
        t0 = time.perf_counter()
        held, self._windows = self._windows, []
        times_all = [w[1] for w in held]
        for axis in dict.fromkeys(w[0] for w in held):
            rows = [w for w in held if w[0] == axis]
            times = [rr.TimeColumn(bp.TIMELINE, duration=[w[1] for w in rows])]
            for plot, col in ((bp.ALPHA0_PLOT, 2), (bp.PM_PLOT, 3), (bp.TDM_PLOT, 4)):
                vals = np.array([w[col] for w in rows])
                rec.send_columns(f"{plot}/{axis}", indexes=times,
                                 columns=rr.Scalars.columns(scalars=vals))
                if plot == bp.PM_PLOT and self._target_pm is not None:
                    vals = np.append(vals, float(self._target_pm))
                self._grow(plot, vals)
        if self._target_pm is not None:
            rec.send_columns(f"{bp.PM_PLOT}/target",
                             indexes=[rr.TimeColumn(bp.TIMELINE, duration=times_all)],
                             columns=rr.Scalars.columns(
                                 scalars=np.full(len(times_all), float(self._target_pm))))
        self._mark_damage()
        self.send_s += time.perf_counter() - t0

    def event(self, t_s: float, kind: str, detail: Mapping[str, object]) -> None:
        """Log an event in the text log; the damage event also marks every time plot."""
        rr, rec = self._rr, self.rec
        rec.set_time(bp.TIMELINE, duration=float(t_s))
        text = f"t = {float(t_s):.3f} s  {kind}"
        if detail:
            text += "  " + ", ".join(f"{k}={_fmt(v)}" for k, v in detail.items())
        level = {"damage": "WARN", "departure": "ERROR", "interrupted": "WARN"}.get(kind, "INFO")
        rec.log(bp.EVENTS, rr.TextLog(text, level=level))
        if kind == "damage" and self._t_damage is None:
            self._t_damage = float(t_s)
            self._mark_damage()

    def close(self, status: Mapping[str, object] | None = None) -> None:
        """Send every held row, log the status and finish (a saved file is completed)."""
        if self._closed:
            return
        self._closed = True
        if not self.opened:  # never started: nothing was sent, no file was made
            if self.mode != "save":
                self.rec.disconnect()
            return
        error = None
        try:
            if self._data is not None:
                self._send(self._data)
            self._send_windows()
            if status is not None:
                t_end = status.get("t_end_s")
                if isinstance(t_end, (int, float)) and math.isfinite(float(t_end)):
                    self.rec.set_time(bp.TIMELINE, duration=float(t_end))
                self.rec.log(bp.EVENTS, self._rr.TextLog(
                    "flight " + ", ".join(f"{k}={_fmt(v)}" for k, v in status.items()),
                    level="INFO"))
            # a file is flushed to the end; a viewer that has gone away must not hang the flight
            self.rec.flush(**({} if self.mode == "save" else {"timeout_sec": FLUSH_TIMEOUT_S}))
        except Exception as exc:  # noqa: BLE001 - Rerun reports a failed write this way
            if self.mode == "save":
                error = exc
        finally:
            if self.mode == "save":
                try:
                    self.rec.disconnect()
                except Exception as exc:  # noqa: BLE001
                    error = error or exc
                if self._claim is not None:
                    self._claim.close()
                    self._claim = None
        if error is not None:
            raise ViewerError(f"cannot write {WHAT} {paths.shown(self.path)}: {error} (the "
                              "disk may be full, or the file's folder not writable)")

    # -- internals ----------------------------------------------------------------------------

    def _send(self, data: FlightData) -> None:
        self._data = data
        self._send_windows()
        a, b = self._sent, self._flushed
        if b <= a:
            return
        rr, rec = self._rr, self.rec
        t0 = time.perf_counter()
        rows = slice(a, b)
        times = [rr.TimeColumn(bp.TIMELINE, duration=data.t[rows])]
        with np.errstate(over="ignore", invalid="ignore"):
            series = _series(data, rows)
        for entity, vals in series.items():
            # a 2-D (n, k) array is n rows of k scalars (a partition, built in one pass)
            cols = rr.Scalars.columns(scalars=np.ascontiguousarray(vals))
            rec.send_columns(entity, indexes=times, columns=cols)
            self._grow(entity, vals)
        ac = data.arrays[AIRCRAFT.topic][rows]
        q = euler_to_quaternion_xyzw(ac[:, AIRCRAFT.index("phi_rad")],
                                     ac[:, AIRCRAFT.index("theta_rad")],
                                     ac[:, AIRCRAFT.index("psi_rad")])
        q[~np.isfinite(q).all(axis=1)] = (0.0, 0.0, 0.0, 1.0)
        rec.send_columns(bp.AIRCRAFT, indexes=times, columns=rr.Transform3D.columns(quaternion=q))
        self._mark_damage()
        self._sent = b
        self._last_send = time.perf_counter()
        self.send_s += self._last_send - t0

    def _grow(self, plot: str, vals: np.ndarray) -> None:
        finite = vals[np.isfinite(vals)]
        if finite.size == 0:
            return
        lo, hi = float(finite.min()), float(finite.max())
        old = self._extent.get(plot)
        self._extent[plot] = (lo, hi) if old is None else (min(lo, old[0]), max(hi, old[1]))

    def _mark_damage(self) -> None:
        """Draw (or lengthen) the vertical damage line of every plot to span its data."""
        if self._t_damage is None:
            return
        rr, rec = self._rr, self.rec
        for plot in bp.TIME_PLOTS:
            ext = self._extent.get(plot)
            if ext is None:
                continue
            lo, hi = ext
            if hi - lo < 1e-9:
                lo, hi = lo - 1.0, hi + 1.0
            marked = self._marked.get(plot)
            if marked is not None and marked[0] <= lo and marked[1] >= hi:
                continue
            if marked is not None:
                lo, hi = min(lo, marked[0]), max(hi, marked[1])
            self._marked[plot] = (lo, hi)
            rec.send_columns(f"{plot}/damage",
                             indexes=[rr.TimeColumn(bp.TIMELINE,
                                                    duration=[self._t_damage] * 2)],
                             columns=rr.Scalars.columns(scalars=[lo, hi]))

    def _log_body(self) -> None:
        """A box-and-arrows aircraft in body axes (x forward, y right, z down), metres."""
        rr, rec = self._rr, self.rec
        rec.log(bp.WORLD, rr.ViewCoordinates.FRD, static=True)  # north, east, down
        centers = [(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (-2.6, 0.0, 0.0), (-2.6, 0.0, -0.55)]
        half = [(2.8, 0.22, 0.22), (0.55, 2.9, 0.04), (0.3, 1.0, 0.03), (0.3, 0.03, 0.5)]
        colours = [(200, 200, 210), (90, 140, 220), (90, 140, 220), (90, 140, 220)]
        rec.log(f"{bp.AIRCRAFT}/body", rr.Boxes3D(centers=centers, half_sizes=half,
                colors=colours, fill_mode="solid"), static=True)
        rec.log(f"{bp.AIRCRAFT}/axes", rr.Arrows3D(
            vectors=[(4.0, 0, 0), (0, 3.5, 0), (0, 0, 2.0)],
            colors=[(230, 60, 60), (60, 200, 60), (60, 100, 230)],
            labels=["x body", "y body", "z body"]), static=True)
        rec.log(f"{bp.WORLD}/horizon", rr.Boxes3D(centers=[(0, 0, 1.5)],
                half_sizes=[(4.0, 4.0, 0.0)], colors=[(120, 170, 120, 90)]), static=True)


def log_recording(recording: object, sink: object, *, batch_s: float = 1.0) -> None:
    """Stream a :class:`~gtm_adaptive.flightlog.Recording` through a sink's methods.

    Windows and events go out interleaved with the row batches in time order, so a replay has
    the layout and the timing marks of a live flight. The sink is closed with the recorded
    status (or ``{"status": "unknown"}`` for a file that was not finalised).
    """
    data: FlightData = recording.data
    sink.open(data, scenario_resolved=recording.scenario_resolved,
              scenario_name=recording.scenario_name, scenario_text=recording.scenario_text,
              scenario_filename=recording.scenario_filename, tuned_axes=recording.tuned_axes,
              target_pm_deg=recording.target_pm_deg)
    marks: list[tuple[float, int, tuple]] = []
    for axis, rows in recording.windows.items():
        for r in rows:
            marks.append((r["t_s"], 1, ("window", axis, r)))
    for t, kind, detail in recording.events:
        marks.append((t, 0, ("event", kind, detail)))
    marks.sort(key=lambda m: (m[0], m[1]))
    n = data.n
    t = data.times()
    dt = float(np.median(np.diff(t))) if n > 1 else 1.0
    step = max(1, round(batch_s / dt)) if dt > 0 else n
    j = 0
    for a in range(0, n, step):
        b = min(n, a + step)
        while j < len(marks) and marks[j][0] <= t[b - 1]:
            _replay_mark(sink, marks[j])
            j += 1
        sink.flush(data, a, b)
    for m in marks[j:]:
        _replay_mark(sink, m)
    status = recording.status if recording.status is not None else {"status": "unknown"}
    sink.close(status)


def _replay_mark(sink: object, mark: tuple) -> None:
    t, _, (what, name, payload) = mark
    if what == "window":
        rec = {k: payload[k] for k in TUNER_FIELDS}
        sink.window(name, t, rec)
    else:
        sink.event(t, name, payload)


def _fmt(v: object) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


WHAT = "the Rerun recording"


def _check_address(address: str) -> str:
    try:
        return str(ipaddress.ip_address(str(address).strip("[]")))
    except ValueError:
        raise ViewerError(f"Rerun address {str(address)[:60]!r} is not an IP address; allowed: "
                          f"an address of this machine ({DEFAULT_ADDRESS}, the default: this "
                          "machine only; 0.0.0.0: every interface)") from None


def _host(address: str) -> str:
    """Where to connect to a server bound to ``address``, as a URL writes it."""
    ip = ipaddress.ip_address(address)
    if ip.is_unspecified:
        return "127.0.0.1" if ip.version == 4 else "[::1]"
    return f"[{ip}]" if ip.version == 6 else str(ip)


def _check_port_free(address: str, port: int) -> None:
    family = socket.AF_INET6 if ipaddress.ip_address(address).version == 6 else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as the server binds
        try:
            s.bind((address, port))
        except OSError as exc:
            raise ViewerError(f"cannot serve on {address} port {port}: "
                              f"{exc.strerror or exc} (another viewer, or another flight "
                              "serving?)") from None


def _listening(host: str, port: int) -> bool:
    try:
        with socket.create_connection((host.strip("[]"), port), timeout=0.5):
            return True
    except OSError:
        return False


_SERVERS: set[subprocess.Popen] = set()


def _end(server: subprocess.Popen) -> None:
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait(timeout=5.0)


@atexit.register
def _end_servers() -> None:
    for server in list(_SERVERS):
        _end(server)


try:  # Linux: a server ends with the process that started it, even a killed one
    import ctypes

    _prctl = ctypes.CDLL(None, use_errno=True).prctl
except (OSError, AttributeError):  # pragma: no cover - not Linux
    _prctl = None


def _end_with_parent() -> None:
    """In the server's process, before it runs: end it when its parent ends."""
    if _prctl is not None:
        _prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG

