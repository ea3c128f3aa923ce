"""The damaged GTM as a gymnasium environment, flown by the scenario's FCC.

Every episode is one :class:`~gtm_adaptive.flight.Flight` of the scenario: the JSBSim aircraft
(or another plant), the damage, the transport delay, the adaptive law and its tuner are the
scenario's, and the FCC flies in the loop. The agent acts through one of three modes
(``action=``):

``"residual"`` (default)
    a residual added to the FCC's surface command, ``a * residual_scale * delta_max`` (rad) for
    ``a`` in [-1, 1]^3 (aileron, elevator, rudder), delayed as the FCC's command is; ``a = 0``
    flies the FCC's flight bit for bit;
``"surfaces"``
    the surface command itself, ``delta_trim + a * delta_max`` held within the limits; the FCC
    still runs (its reference model and error are in the observation) but its command is
    dropped;
``"gain"``
    the adaptive gain of each tuned axis (``tuner.axes``) per tuner window: ``a`` in [-1, 1]
    maps log-uniformly onto [``tuner.gamma_min``, ``tuner.gamma_max``]; one step flies one
    window (a learned tuner in the metrics tuner's place). Axes that follow the tuned gain
    (``tuner.apply_to = "all"``) take the smallest, as with the metrics tuner.

Timing: :meth:`DamagedGTMEnv.reset` trims the aircraft and computes the FCC's command of the
first FCC step (t = 0, :meth:`~gtm_adaptive.flight.Flight.command`); its observation is that
step's row. The action of a step is applied with the FCC's command of the step whose row the
agent observed (:meth:`~gtm_adaptive.flight.Flight.actuate`): the agent and the FCC act on the
same measurement in the same step, with no step of computation delay between them; the
scenario's transport delay applies to the action as to the FCC's command. The observation
returned is the row the step ends at (the FCC's next command computed). A step of
``steps_per_action`` FCC steps holds the action over them.

Observation (float32, clipped to finite bounds): the measured body rates p, q, r (rad/s), the
measured alpha, beta, phi and the true theta (rad), the rate command, the reference-model output
and the FCC's tracking error (rad/s), all of the last FCC step flown. In the gain mode, per tuned
axis, ``log10`` of the gain in effect in the window just ended, its ``alpha0`` and the estimated
phase margin (deg) follow.

Reward of each FCC step, summed over the step: ``-(tracking_weight * |e|^2 + effort_weight *
|u|^2)``, with ``e`` the true tracking error at the row the FCC step ends at (reference-model
output minus the true rates, rad/s: the action's consequence) and ``u`` the surface command the
aircraft held over the step, as a deviation from the trim command in fractions of the command
limits; ``departure_penalty`` is subtracted once when the aircraft
departs. The episode is *terminated* when the flight departs (the scenario's ``[limits]``) and
*truncated* at the scenario's end (``duration_s``).

``reset(seed=...)`` seeds the environment's generator; each reset draws from it the seeds of the
turbulence and of the sensors (:func:`gtm_adaptive.scenario.seed_overrides`), so one seed flies
one realisation of the air and the instruments, the same every time (``reseed=False`` flies the
scenario's own seeds instead). ``reset(options={"overrides": [...]})`` adds ``--set`` strings
for that episode.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from gtm_adaptive import assembly
from gtm_adaptive.envs.actuation import ActuatedPlant
from gtm_adaptive.errors import UserError
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT, FCC, MEASURED
from gtm_adaptive.scenario import Scenario, load_scenario, parse_scenario, seed_overrides
from gtm_adaptive.scenario.loading import default_scenario_path, scenarios_dir
from gtm_adaptive.tomltext import to_toml

ACTIONS = ("residual", "surfaces", "gain")

#: Observation fields, in order, and their bounds (the gain mode adds :data:`WINDOW_FIELDS`).
OBSERVATION = (
    ("p_rad_s", math.pi), ("q_rad_s", math.pi), ("r_rad_s", math.pi),
    ("alpha_rad", math.pi), ("beta_rad", math.pi), ("phi_rad", math.pi),
    ("theta_rad", math.pi / 2),
    ("cmd_p_rad_s", math.pi), ("cmd_q_rad_s", math.pi), ("cmd_r_rad_s", math.pi),
    ("ref_p_rad_s", math.pi), ("ref_q_rad_s", math.pi), ("ref_r_rad_s", math.pi),
    ("err_p_rad_s", math.pi), ("err_q_rad_s", math.pi), ("err_r_rad_s", math.pi),
)
#: Per tuned axis in the gain mode: (name, low, high).
WINDOW_FIELDS = (("log10_gamma", -12.0, 12.0), ("alpha0", 0.0, 1.0e3),
                 ("pm_est_deg", -180.0, 180.0))

# The observation's columns in the flight data: p .. phi measured (or the truth), theta, and the
# FCC's command, reference and error (each a run of neighbouring fields of its channel).
_MEASURED = slice(MEASURED.index("p_rad_s"), MEASURED.index("phi_rad") + 1)
_TRUTH = slice(AIRCRAFT.index("p_rad_s"), AIRCRAFT.index("phi_rad") + 1)
_THETA = AIRCRAFT.index("theta_rad")
_SIGNALS = slice(FCC.index("cmd_p_rad_s"), FCC.index("err_r_rad_s") + 1)
_P, _Q, _R = (AIRCRAFT.index(f"{a}_rad_s") for a in "pqr")
_REF = FCC.index("ref_p_rad_s")


class EnvError(UserError, ValueError):
    """A bad argument of the environment; the message names it and what is allowed."""


def _positive_or_zero(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = math.nan
    if isinstance(value, bool) or not (math.isfinite(v) and v >= 0.0):
        raise EnvError(f"{name} = {value!r}; allowed: a finite number >= 0")
    return v


def _scenario_source(scenario) -> tuple[str, str]:
    """The scenario as (TOML text, source name), from a Scenario, a path or a shipped name."""
    if isinstance(scenario, Scenario):
        return to_toml(scenario.resolved()), scenario.source_name
    if scenario is None:
        scenario = default_scenario_path()
    if not isinstance(scenario, (str, Path)):
        raise EnvError(f"scenario = {scenario!r}; allowed: a Scenario, a scenario file or the "
                       "name of a shipped scenario")
    path = Path(scenario)
    if not path.exists():
        shipped = scenarios_dir() / (path.name if path.suffix == ".toml" else f"{path.name}.toml")
        if path.parent == Path(".") and shipped.exists():
            path = shipped
    # the loader reads and checks the file once, with its one-line messages
    sc = load_scenario(path)
    return sc.source_text, str(path)


class DamagedGTMEnv(gym.Env):
    """The damaged GTM flown by the scenario's FCC, with an agent in the loop.

    Registered as ``gtm_adaptive/DamagedGTM-v0`` when :mod:`gtm_adaptive.envs` is imported;
    ``gymnasium.make("gtm_adaptive.envs:gtm_adaptive/DamagedGTM-v0", **kwargs)`` imports it
    first, so it works in a fresh process (gymnasium 1.x loads no plugin entry points).

    Parameters
    ----------
    scenario : Scenario, str or Path, optional
        A scenario, a scenario file or the name of a shipped one (``"nominal"``); default the
        default scenario (``scenarios/damaged_metrics_driven.toml``).
    overrides : sequence of str
        ``--set`` strings (``"duration_s=5"``, ``"delay_s=0.05"``, ``"damage.severity=0.5"``,
        ``"adaptation.law=sigma"``) applied to the scenario of every episode.
    action : str
        ``"residual"``, ``"surfaces"`` or ``"gain"`` (see the module).
    residual_scale : float
        The residual at ``a = 1`` as a fraction of the command limits (residual mode).
    steps_per_action : int
        FCC steps per environment step (residual and surfaces modes; the gain mode steps a
        window).
    tracking_weight, effort_weight, departure_penalty : float
        The reward's weights (>= 0).
    reseed : bool
        Draw the turbulence and sensor seeds of each episode from the environment's generator
        (default); False flies the scenario's own seeds.
    plant : str
        The plant (:data:`gtm_adaptive.assembly.PLANTS`), default ``"jsbsim"``.

    Attributes
    ----------
    flight : Flight
        The episode's flight; ``flight.data`` holds every row flown (the FCC's signals, the
        events, the tuner windows) for analysis.
    scenario : Scenario
        The episode's scenario (its seeds included): ``Flight(env.scenario).run()`` flies the
        FCC's own flight of the episode.
    """

    metadata: ClassVar[dict] = {"render_modes": []}

    def __init__(self, scenario=None, *, overrides=(), action: str = "residual",
                 residual_scale: float = 0.25, steps_per_action: int = 1,
                 tracking_weight: float = 1.0, effort_weight: float = 0.01,
                 departure_penalty: float = 100.0, reseed: bool = True,
                 plant: str = "jsbsim", render_mode=None) -> None:
        if action not in ACTIONS:
            raise EnvError(f"action = {action!r}; allowed: {', '.join(ACTIONS)}")
        if render_mode is not None:
            raise EnvError(f"render_mode = {render_mode!r}; allowed: None (the flight's data "
                           "and logs are the rendering: gtm-adaptive replay)")
        if isinstance(overrides, str) or not all(isinstance(o, str) for o in overrides):
            raise EnvError(f"overrides = {overrides!r}; allowed: a sequence of 'key=value' "
                           "strings")
        if (isinstance(steps_per_action, bool) or not isinstance(steps_per_action, int)
                or steps_per_action < 1):
            raise EnvError(f"steps_per_action = {steps_per_action!r}; allowed: an integer >= 1")
        if plant not in assembly.PLANTS:
            raise EnvError(f"plant = {plant!r}; allowed: {', '.join(assembly.PLANTS)}")
        self.residual_scale = _positive_or_zero("residual_scale", residual_scale)
        self.tracking_weight = _positive_or_zero("tracking_weight", tracking_weight)
        self.effort_weight = _positive_or_zero("effort_weight", effort_weight)
        self.departure_penalty = _positive_or_zero("departure_penalty", departure_penalty)
        self.action_mode = action
        self.steps_per_action = steps_per_action
        self.reseed = bool(reseed)
        self.plant_name = plant
        self.render_mode = None
        self._text, self._source = _scenario_source(scenario)
        self._overrides = tuple(overrides)
        self.scenario = self._scenario(())
        sc = self.scenario
        self._tuned = tuple(sc.tuner.axes) if sc.adaptation.mode != "off" else ()
        if action == "gain":
            if not self._tuned:
                raise EnvError("action = 'gain' needs tuner windows: adaptation.mode = "
                               f"{sc.adaptation.mode!r} with tuner.axes = {list(sc.tuner.axes)}; "
                               "allowed: adaptation.mode 'tuned' or 'fixed' and one axis or more")
            self._log_gamma = (math.log(sc.tuner.gamma_min), math.log(sc.tuner.gamma_max))
        n_act = len(self._tuned) if action == "gain" else 3
        self.action_space = spaces.Box(-1.0, 1.0, (n_act,), np.float32)
        low = [-b for _, b in OBSERVATION]
        high = [b for _, b in OBSERVATION]
        if action == "gain":
            for _ in self._tuned:
                low += [lo for _, lo, _ in WINDOW_FIELDS]
                high += [hi for _, _, hi in WINDOW_FIELDS]
        self.observation_names = tuple(n for n, _ in OBSERVATION) + tuple(
            f"{n}_{axis}" for axis in (self._tuned if action == "gain" else ())
            for n, _, _ in WINDOW_FIELDS)
        self._low = np.array(low, np.float32)
        self._high = np.array(high, np.float32)
        self._low64, self._high64 = self._low.astype(float), self._high.astype(float)
        self.observation_space = spaces.Box(self._low, self._high, dtype=np.float32)
        self.flight = None
        self._done = True

    # -- episodes -------------------------------------------------------------------------------
    def _scenario(self, extra) -> Scenario:
        return parse_scenario(self._text, source=self._source,
                              overrides=self._overrides + tuple(extra))

    def reset(self, *, seed=None, options=None):
        """Start an episode: a new flight of the scenario (new seeds), its first command.

        Parameters
        ----------
        seed : int, optional
            Seeds the environment's generator (the episode's turbulence and sensor seeds).
        options : dict, optional
            ``{"overrides": [...]}``: ``--set`` strings for this episode only.

        Returns
        -------
        observation : numpy.ndarray
        info : dict
        """
        super().reset(seed=seed)
        options = options or {}
        unknown = set(options) - {"overrides"}
        if unknown:
            raise EnvError(f"options: {', '.join(sorted(map(str, unknown)))}; allowed: overrides")
        extra = tuple(options.get("overrides", ()))
        if self.reseed:
            extra = tuple(seed_overrides(int(self.np_random.integers(0, 2**63 - 1)))) + extra
        self.scenario = sc = self._scenario(extra)
        mode = {"residual": "residual", "surfaces": "surfaces"}.get(self.action_mode, "fcc")
        self._actuated = ActuatedPlant(assembly.make_plant(sc, self.plant_name), sc.delay_steps,
                                       assembly.nominal_model(sc).delta_trim_rad, mode)
        self.flight = flight = Flight(sc, plant=self._actuated)
        flight.reset()
        self._trim = np.asarray(flight.model.delta_trim_rad, dtype=float)
        self._trim_t = tuple(self._trim.tolist())
        self._limits = tuple(np.asarray(flight.delta_max, dtype=float).tolist())
        self._scale_t = tuple(1.0 / m for m in self._limits)
        self._window = {axis: (0.0, 0.0, 0.0) for axis in self._tuned}
        self._windows_seen = 0
        self._done = False
        if self.action_mode == "gain":
            for axis, _, tuner in flight.fcc.tuners:
                self._window[axis] = (tuner.gamma, 0.0, 0.0)
        flight.command()
        self._done = flight.status.status != "running"
        return self._observation(), self._info()

    def step(self, action):
        """Apply ``action`` and fly one environment step (see the module)."""
        if self._done:
            raise RuntimeError("the episode has ended: call reset() first")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape or not np.isfinite(a).all():
            raise EnvError(f"action = {action!r}; allowed: {self.action_space.shape[0]} finite "
                           "numbers in [-1, 1]")
        a = [min(max(x, -1.0), 1.0) for x in a.tolist()]
        act = self._actuated
        if self.action_mode == "residual":
            s = self.residual_scale
            act.command = tuple(x * s * m for x, m in zip(a, self._limits))
            reward = self._fly(self.steps_per_action)
        elif self.action_mode == "surfaces":
            act.command = tuple(min(max(t + x * m, -m), m)
                                for t, x, m in zip(self._trim_t, a, self._limits))
            reward = self._fly(self.steps_per_action)
        else:
            self._set_gains(a)
            reward = self._fly(None)
        status = self.flight.status.status
        terminated = status == "departed"
        truncated = status == "completed"
        if terminated:
            reward -= self.departure_penalty
        self._done = terminated or truncated or status != "running"
        return self._observation(), float(reward), terminated, truncated, self._info()

    # -- internals -----------------------------------------------------------------------------
    def _fly(self, steps) -> float:
        """Fly ``steps`` FCC steps (None: to the end of the next tuner window); the reward.

        Each FCC step: the plant flies the pending command of the observed row ``k`` (the
        agent's action applied to it), then the FCC computes the command of row ``k + 1``.
        """
        flight = self.flight
        actuate, command = flight.actuate, flight.command
        data = flight.data
        ac, fc = data.arrays[AIRCRAFT.topic], data.arrays[FCC.topic]
        (ta, te, tr), (sa, se, sr), act = self._trim_t, self._scale_t, self._actuated
        wt, wu = self.tracking_weight, self.effort_weight
        reward = 0.0
        n = 0
        while flight.status.status == "running":
            actuate()
            k = flight.k
            command()
            a, f = ac[k], fc[k]
            ep, eq, er = f[_REF] - a[_P], f[_REF + 1] - a[_Q], f[_REF + 2] - a[_R]
            da, de, dr = act.applied
            ua, ue, ur = (da - ta) * sa, (de - te) * se, (dr - tr) * sr
            reward -= (wt * float(ep * ep + eq * eq + er * er)
                       + wu * (ua * ua + ue * ue + ur * ur))
            n += 1
            if steps is None:
                if self._window_ended():
                    break
            elif n >= steps:
                break
        return reward

    def _window_ended(self) -> bool:
        windows = self.flight.data.windows
        count = sum(len(v) for v in windows.values())
        if count == self._windows_seen:
            return False
        self._windows_seen = count
        for axis in self._tuned:
            if windows.get(axis):
                rec = windows[axis][-1][1]
                self._window[axis] = (rec["gamma"], rec["alpha0"], rec["pm_est_deg"])
        return True

    def _set_gains(self, a: np.ndarray) -> None:
        """The agent's gains for the coming window, set as the tuner would set them."""
        lo, hi = self._log_gamma
        gains = {axis: math.exp(lo + (float(x) + 1.0) * 0.5 * (hi - lo))
                 for axis, x in zip(self._tuned, a)}
        fcc = self.flight.fcc
        for axis, j, tuner in fcc.tuners:
            tuner.gamma = gains[axis]
            _set_gain(fcc, j, gains[axis])
        for j in getattr(fcc, "followers", ()):
            _set_gain(fcc, j, min(gains.values()))

    def _observation(self) -> np.ndarray:
        data = self.flight.data
        k = data.n - 1
        ac = data.arrays[AIRCRAFT.topic][k]
        values = (data.arrays[MEASURED.topic][k, _MEASURED] if data.has(MEASURED)
                  else ac[_TRUTH]).tolist()
        values.append(float(ac[_THETA]))
        values += data.arrays[FCC.topic][k, _SIGNALS].tolist()
        if self.action_mode == "gain":
            for axis in self._tuned:
                g, alpha0, pm = self._window[axis]
                values += (math.log10(g) if g > 0.0 else -12.0, alpha0, pm)
        obs = np.array(values)
        if np.isnan(obs).any():  # a diverged flight's last row: nan stands as 0
            np.nan_to_num(obs, copy=False, nan=0.0)
        return np.clip(obs, self._low64, self._high64, out=obs).astype(np.float32)

    def _info(self) -> dict:
        st = self.flight.status
        return {"t_s": float(self.flight.data.t[self.flight.data.n - 1]), "status": st.status,
                "reason": st.reason}


def _set_gain(fcc, j: int, gain: float) -> None:
    """Set the adaptive gain of axis ``j`` of the flight's FCC (its own setter where it has
    one: the L1 controller's filter bandwidth)."""
    setter = getattr(fcc, "set_gain", None) or getattr(fcc, "set_omega_c", None)
    if setter is not None:
        setter(j, gain)
    else:
        fcc.law.gamma[j] = gain
