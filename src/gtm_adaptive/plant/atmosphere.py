"""The air the aircraft flies in: JSBSim's own turbulence, 1 - cos gusts and wind (``FGWinds``).

Nothing here models the air: it names JSBSim's properties and says when to write them.

Turbulence
    ``atmosphere/turb-type`` selects one of ``FGWinds``' models; two are the MIL-F-8785C Dryden
    spectrum, with the specification's scale lengths and intensities (``L_u = L_w = 1750 ft`` and
    ``sigma_u = sigma_w`` from the probability-of-exceedance table above 2,000 ft; ``L_w = h``,
    ``sigma_w = 0.1 W20`` and MIL-F-8785C's figures 10 and 11 below 1,000 ft; interpolated
    between), differing in how the filters are discretised: ``"dryden"`` is ``ttMilspec`` (3,
    MIL-HDBK-1797A's first-order difference equations as cited by Yeager), ``"tustin"`` is
    ``ttTustin`` (4, Tustin transforms of the Dryden filters). Which number is which is checked
    by a test (on a first step of the same seed, the two differ by the ratios their equations
    give). The level is ``atmosphere/turbulence/milspec/severity``, the row of MIL-F-8785C's
    figure 7 (``FGWinds``' ``POE_Table``): 1 to 7 for probabilities of exceedance of 2e-1,
    1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6. MIL-F-8785C 3.7.2.1 calls 1e-2 light, 1e-3 moderate and
    1e-5 severe, so :data:`SEVERITY_INDEX` maps them to 3, 4 and 6, as ``FGWinds`` documents;
    its 20 ft winds W20 (3.7.3: 15, 30 and 45 kt) are :data:`W20_KT`. At 15,000 ft the table
    gives sigma_u = sigma_v = sigma_w = 4.6, 8.0 and 22.1 ft/s for the three levels. The noise
    of ``atmosphere/randomseed`` is the turbulence's own (``FGWinds`` makes a generator of it).
    The turbulence's axes are those of the mean wind (north, east and down in still air).

1 - cos gusts
    ``atmosphere/cosine-gust/*``: a rise, a steady part and a decay (durations), a magnitude
    and a direction in body, wind or local (north-east-down) axes, started by
    ``atmosphere/cosine-gust/start``. The direction of a body or wind-axis gust is taken at its
    start and held in local axes. ``FGWinds`` runs one gust at a time, so gusts may not
    overlap.

Wind
    ``atmosphere/wind-north-fps`` and ``-east-fps``: the air mass's velocity. The aircraft is
    trimmed in still air and then put in the steady wind with its air-relative state kept (its
    ground velocity gains the wind), so a steady wind changes nothing but the ground track; a
    ramp changes it linearly in time (the shear the aircraft meets), written every step of the
    ramp.

Turbulence, gusts and the ramp start after the trim (turbulence during the trim would spoil it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: ``atmosphere/turb-type`` of each model (FGWinds' enum: ttNone 0, ttStandard 1, ttCulp 2,
#: ttMilspec 3, ttTustin 4).
TURBULENCE_TYPES = {"none": 0, "dryden": 3, "tustin": 4}
#: MIL-F-8785C's levels as rows of its figure 7 (probability of exceedance 1e-2, 1e-3, 1e-5).
SEVERITY_INDEX = {"light": 3, "moderate": 4, "severe": 6}
#: MIL-F-8785C 3.7.3: the wind at 20 ft of each level, kt (the low-altitude model's intensity).
W20_KT = {"light": 15.0, "moderate": 30.0, "severe": 45.0}
#: Largest probability-of-exceedance index (the figure's seven curves).
MAX_INDEX = 7
#: ``atmosphere/cosine-gust/frame`` of each frame name (FGWinds' eGustFrame).
GUST_FRAMES = {"body": 1, "wind": 2, "local": 3}

KT_TO_FPS = 1852.0 / 3600.0 / 0.3048

TURB = "atmosphere/turb-type"
SEVERITY = "atmosphere/turbulence/milspec/severity"
W20 = "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"
SEED = "atmosphere/randomseed"
WIND = ("atmosphere/wind-north-fps", "atmosphere/wind-east-fps", "atmosphere/wind-down-fps")
GUST = "atmosphere/cosine-gust/"

#: What the disturbance channel reads each step: the wind, the total wind, the turbulence
#: velocities (local axes, ft/s) and the turbulence rates (body axes, rad/s); the 1 - cos gust
#: is the total less the wind and the turbulence.
READ = (*WIND,
        "atmosphere/total-wind-north-fps", "atmosphere/total-wind-east-fps",
        "atmosphere/total-wind-down-fps",
        "atmosphere/turb-north-fps", "atmosphere/turb-east-fps", "atmosphere/turb-down-fps",
        "atmosphere/p-turb-rad_sec", "atmosphere/q-turb-rad_sec", "atmosphere/r-turb-rad_sec")


#: MIL-F-8785C's figure 7 (``FGWinds``' ``POE_Table``): the turbulence intensity sigma (ft/s)
#: of the medium/high-altitude model, by probability-of-exceedance row (1..7), at
#: :data:`POE_ALTITUDES_FT` (linear between them, as ``FGTable`` reads it).
POE_ALTITUDES_FT = (500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0,
                    55000.0, 65000.0, 75000.0, 80000.0)
POE_SIGMA_FPS = {
    1: (3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    2: (4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    3: (6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0),
    4: (8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0),
    5: (11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1),
    6: (15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1),
    7: (18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2),
}


def mil_turbulence(altitude_ft: float, index: int, w20_kt: float) -> dict[str, float]:
    """MIL-F-8785C's Dryden intensities and scale lengths at an altitude, as ``FGWinds`` takes
    them: the reference the tests and ``tools/turbulence_statistics.py`` check JSBSim's
    turbulence against.

    Below 1,000 ft the low-altitude model (``sigma_w = 0.1 W20``, ``sigma_u = sigma_v =
    sigma_w / (0.177 + 0.000823 h)**0.4``, ``L_w = h``, ``L_u = h / (0.177 + 0.000823 h)**1.2``,
    MIL-F-8785C figures 10 and 11); above 2,000 ft ``sigma_u = sigma_v = sigma_w`` from figure 7
    and ``L = 1750 ft``; interpolated between.

    Returns
    -------
    dict
        ``sigma_u``, ``sigma_v``, ``sigma_w`` (ft/s) and ``L_u``, ``L_w`` (ft); ``v`` takes
        ``L_u`` (as ``FGWinds`` does).
    """
    h = max(float(altitude_ft), 10.0)
    w20 = w20_kt * KT_TO_FPS
    table = float(np.interp(h, POE_ALTITUDES_FT, POE_SIGMA_FPS[int(index)]))
    if h <= 1000.0:
        f = 0.177 + 0.000823 * h
        sw = 0.1 * w20
        su, lu, lw = sw / f ** 0.4, h / f ** 1.2, h
    elif h <= 2000.0:
        lu = lw = 1000.0 + (h - 1000.0) / 1000.0 * 750.0
        su = sw = 0.1 * w20 + (h - 1000.0) / 1000.0 * (table - 0.1 * w20)
    else:
        lu = lw = 1750.0
        su = sw = table
    return {"sigma_u": su, "sigma_v": su, "sigma_w": sw, "L_u": lu, "L_w": lw}


def sigma_record_uncertainty(model: str, component: str, scale_length_ft: float,
                             airspeed_fps: float, record_s: float) -> float:
    """Relative standard deviation of a sigma measured over a record of ``record_s``.

    For a stationary Gaussian signal of autocorrelation rho, the sample variance over a record
    T has ``Var(s^2) / sigma^4 = (2 / T) I``, ``I`` the integral of rho^2 over all lags, so the
    sample sigma's relative standard deviation is ``sqrt(I / (2 T))``. With ``T_L = L / V``:
    ``u`` is first order in both models (``I = T_L``); ``v`` and ``w`` are first order with
    ``T_L / 2`` in the milspec model (``I = T_L / 2``) and the Dryden second-order filter in the
    Tustin one (``rho = (1 - t / (2 T_L)) exp(-t / T_L)``, ``I = 5 T_L / 8``).
    """
    tl = scale_length_ft / airspeed_fps
    if component == "u":
        integral = tl
    elif model == "tustin":
        integral = 5.0 * tl / 8.0
    else:
        integral = tl / 2.0
    return math.sqrt(integral / (2.0 * record_s))


def severity_index(severity: str | int) -> int:
    """The probability-of-exceedance index of a level name or of an index itself."""
    if isinstance(severity, str):
        return SEVERITY_INDEX[severity]
    return int(severity)


def default_w20_kt(severity: str | int) -> float:
    """W20 of a level (:data:`W20_KT`); for an index, linear in the index through 0 kt at 0 and
    the three levels' (3, 4, 6), 45 kt from 6 up."""
    if isinstance(severity, str):
        return W20_KT[severity]
    points = sorted((SEVERITY_INDEX[k], v) for k, v in W20_KT.items())
    return float(np.interp(int(severity), [0, *(p for p, _ in points)],
                           [0.0, *(v for _, v in points)]))


@dataclass(frozen=True)
class Turbulence:
    """JSBSim's Dryden turbulence: ``model`` (:data:`TURBULENCE_TYPES`), the index of its level
    (0 to :data:`MAX_INDEX`), the 20 ft wind (kt) and the seed of its noise."""

    model: str = "none"
    index: int = 0
    w20_kt: float = 0.0
    seed: int = 0

    @property
    def on(self) -> bool:
        return self.model != "none" and self.index > 0

    def properties(self) -> dict[str, float]:
        """The properties that switch it on (none when off)."""
        if not self.on:
            return {}
        return {SEED: float(self.seed), TURB: float(TURBULENCE_TYPES[self.model]),
                SEVERITY: float(self.index), W20: self.w20_kt * KT_TO_FPS}


@dataclass(frozen=True)
class Gust:
    """One 1 - cos gust: it starts at ``start_s``, rises over ``rise_s``, holds ``steady_s``,
    decays over ``decay_s``; ``magnitude_fps`` along ``direction`` in ``frame`` axes."""

    start_s: float
    rise_s: float
    steady_s: float
    decay_s: float
    magnitude_fps: float
    frame: str = "body"
    direction: tuple[float, float, float] = (0.0, 0.0, 1.0)

    @property
    def end_s(self) -> float:
        return self.start_s + self.rise_s + self.steady_s + self.decay_s

    def properties(self) -> dict[str, float]:
        """The properties that start it (written at its start)."""
        x, y, z = self.direction
        return {GUST + "startup-duration-sec": self.rise_s,
                GUST + "steady-duration-sec": self.steady_s,
                GUST + "end-duration-sec": self.decay_s,
                GUST + "magnitude-ft_sec": self.magnitude_fps,
                GUST + "frame": float(GUST_FRAMES[self.frame]),
                GUST + "X-velocity-ft_sec": float(x), GUST + "Y-velocity-ft_sec": float(y),
                GUST + "Z-velocity-ft_sec": float(z), GUST + "start": 1.0}


def wind_ned_fps(from_deg: float, speed_kt: float) -> tuple[float, float]:
    """The air's velocity (north, east, ft/s) of a wind blowing from ``from_deg`` (deg true)."""
    v = speed_kt * KT_TO_FPS
    a = math.radians(from_deg)
    return (-v * math.cos(a), -v * math.sin(a))


@dataclass(frozen=True)
class Wind:
    """A steady wind (``speed_kt`` from ``from_deg``, deg true) and, from ``ramp_start_s`` over
    ``ramp_duration_s``, a linear change to ``ramp_to_speed_kt`` from ``ramp_to_from_deg`` (the
    velocity vector is interpolated; no ramp when ``ramp_start_s`` is None)."""

    from_deg: float = 0.0
    speed_kt: float = 0.0
    ramp_start_s: float | None = None
    ramp_duration_s: float = 0.0
    ramp_to_speed_kt: float = 0.0
    ramp_to_from_deg: float = 0.0

    @property
    def steady_ned_fps(self) -> tuple[float, float]:
        return wind_ned_fps(self.from_deg, self.speed_kt)

    @property
    def on(self) -> bool:
        return self.speed_kt != 0.0 or self.ramp_start_s is not None

    def ned_fps(self, t_s: float) -> tuple[float, float]:
        """The wind at time ``t_s`` (north, east, ft/s)."""
        n0, e0 = self.steady_ned_fps
        if self.ramp_start_s is None or t_s <= self.ramp_start_s:
            return (n0, e0)
        n1, e1 = wind_ned_fps(self.ramp_to_from_deg, self.ramp_to_speed_kt)
        f = 1.0 if self.ramp_duration_s <= 0.0 else min(
            1.0, (t_s - self.ramp_start_s) / self.ramp_duration_s)
        return (n0 + f * (n1 - n0), e0 + f * (e1 - e0))


@dataclass(frozen=True)
class Atmosphere:
    """Turbulence, gusts and wind of a flight (still air by default)."""

    turbulence: Turbulence = Turbulence()
    gusts: tuple[Gust, ...] = ()
    wind: Wind = Wind()

    @property
    def still(self) -> bool:
        """No turbulence, no gust, no wind: nothing to write (the flight is the still-air one)."""
        return not (self.turbulence.on or self.gusts or self.wind.on)

    def schedule(self, dt: float) -> dict[int, dict[str, float]]:
        """The properties to write before each step: ``{k: {property: value}}``, written before
        step ``k`` runs (the state at ``k dt`` to the one at ``(k + 1) dt``); the steps of the
        ramp, and each gust's first step."""
        out: dict[int, dict[str, float]] = {}
        w = self.wind
        if w.ramp_start_s is not None:
            first = max(0, math.floor(w.ramp_start_s / dt + 1e-9))
            last = math.ceil((w.ramp_start_s + w.ramp_duration_s) / dt - 1e-9)
            for k in range(first, last + 1):
                n, e = w.ned_fps(k * dt)
                out.setdefault(k, {}).update({WIND[0]: n, WIND[1]: e})
        for g in self.gusts:
            out.setdefault(round(g.start_s / dt), {}).update(g.properties())
        return out


def local_to_body(phi: float, theta: float, psi: float) -> np.ndarray:
    """The rotation from local north-east-down to body axes of Euler angles (rad)."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    return np.array([[ct * cp, ct * sp, -st],
                     [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
                     [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct]])


def put_in_wind(fdm, north_fps: float, east_fps: float) -> None:
    """Put a trimmed aircraft in a steady wind, its air-relative state kept.

    The trimmed state is written again as an initial condition, the ground velocity in body
    axes being the air-relative one plus the wind, and run in JSBSim's trim mode (actuators at
    their commands, engines settled), as the trim ends. The wind direction of the initial
    condition (``ic/vw-dir-deg``) is the direction the air moves towards.
    """
    if north_fps == 0.0 and east_fps == 0.0:
        return
    from gtm_adaptive.plant.model import quiet

    tl2b = local_to_body(fdm["attitude/phi-rad"], fdm["attitude/theta-rad"],
                         fdm["attitude/psi-rad"])
    air_body = [fdm["velocities/u-aero-fps"], fdm["velocities/v-aero-fps"],
                fdm["velocities/w-aero-fps"]]
    ground_body = np.asarray(air_body) + tl2b @ np.array([north_fps, east_fps, 0.0])
    state = {"ic/h-sl-ft": fdm["position/h-sl-ft"], "ic/phi-rad": fdm["attitude/phi-rad"],
             "ic/theta-rad": fdm["attitude/theta-rad"], "ic/psi-true-rad": fdm["attitude/psi-rad"],
             "ic/p-rad_sec": fdm["velocities/p-rad_sec"],
             "ic/q-rad_sec": fdm["velocities/q-rad_sec"],
             "ic/r-rad_sec": fdm["velocities/r-rad_sec"]}
    for name in ("ic/h-sl-ft", "ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad"):
        fdm[name] = state[name]
    fdm["ic/vw-mag-fps"] = math.hypot(north_fps, east_fps)
    fdm["ic/vw-dir-deg"] = math.degrees(math.atan2(east_fps, north_fps))
    fdm["ic/u-fps"], fdm["ic/v-fps"], fdm["ic/w-fps"] = (float(v) for v in ground_body)
    for name in ("ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"):
        fdm[name] = state[name]
    fdm.set_trim_status(True)
    try:
        with quiet():
            fdm.run_ic()
    finally:
        fdm.set_trim_status(False)
