"""The gymnasium environment: the checker, the FCC's flight at a zero residual, the modes, the
seeds, the scenario's delay, damage and law, departures, and the vector environment."""

from __future__ import annotations

import math

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env

from gtm_adaptive.envs import ENV_ID, DamagedGTMEnv, EnvError
from gtm_adaptive.flight import Flight
from gtm_adaptive.flightdata import AIRCRAFT, FCC

TURBULENT = "turbulence_moderate"  # damage at 2 s, Dryden turbulence, the T2's instruments
SHORT = ("duration_s=3",)


def make(action="residual", overrides=SHORT, scenario=TURBULENT, **kw):
    return DamagedGTMEnv(scenario, overrides=list(overrides), action=action, **kw)


def episode(env, policy, seed=0):
    """Run one episode; the observations, rewards and the last step's flags."""
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs], []
    while True:
        obs, r, terminated, truncated, info = env.step(policy(obs))
        observations.append(obs)
        rewards.append(r)
        if terminated or truncated:
            return np.array(observations), np.array(rewards), terminated, truncated, info


def zero(obs):
    return np.zeros(3, np.float32)


def same_flight(a, b) -> None:
    """Two flights' data are the same bits: every channel, the events, the tuner windows."""
    assert a.n == b.n
    assert set(a.arrays) == set(b.arrays)
    for topic in a.arrays:
        assert a.arrays[topic].tobytes() == b.arrays[topic].tobytes(), topic
    assert a.t.tobytes() == b.t.tobytes()
    assert a.events == b.events
    assert a.windows == b.windows


class _no_warnings:
    """Fail on any warning the checker gives (it warns rather than fails on most findings)."""

    def __enter__(self):
        import warnings
        self._cm = warnings.catch_warnings(record=True)
        self._rec = self._cm.__enter__()
        warnings.simplefilter("always")
        return self

    def __exit__(self, *exc):
        self._cm.__exit__(*exc)
        messages = [str(w.message) for w in self._rec]
        assert not messages, messages


@pytest.mark.slow
@pytest.mark.parametrize("action", ["residual", "surfaces", "gain"])
def test_check_env_passes(action):
    env = make(action, overrides=("duration_s=1.5", "damage.time_s=0.5"))
    with _no_warnings():
        check_env(env, skip_render_check=True)


def test_registered_id_makes_the_environment_with_keywords():
    env = gym.make(ENV_ID, scenario=TURBULENT, overrides=list(SHORT), action="gain")
    assert isinstance(env.unwrapped, DamagedGTMEnv)
    assert env.unwrapped.action_mode == "gain"
    assert env.unwrapped.scenario.duration_s == 3.0
    env.close()


@pytest.mark.parametrize("overrides", [
    SHORT,
    # the delay, another law, a fixed gain and another damage case apply as in a plain flight
    SHORT + ("delay_s=0.05", "adaptation.law=sigma"),
    SHORT + ("adaptation.mode=fixed", "damage.case=left_elevator", "damage.time_s=1"),
])
def test_zero_residual_is_the_fcc_flight_bit_for_bit(overrides):
    env = make("residual", overrides)
    _, rewards, terminated, truncated, _ = episode(env, zero, seed=7)
    flown = env.unwrapped.flight.data
    plain = Flight(env.unwrapped.scenario)
    plain.run()
    assert plain.status.status == "completed" and truncated and not terminated
    same_flight(flown, plain.data)
    assert len(rewards) == env.unwrapped.scenario.n_steps  # the first step is the reset's


def test_random_policy_flies_and_changes_the_flight():
    env = make("residual", residual_scale=0.5)
    env.action_space.seed(3)
    obs, rewards, terminated, truncated, _info = episode(env, lambda o: env.action_space.sample())
    assert terminated or truncated
    assert all(env.observation_space.contains(o) for o in obs)
    assert np.all(np.isfinite(rewards)) and np.all(rewards <= 0.0)
    plain = Flight(env.unwrapped.scenario)
    plain.run()
    surfaces = AIRCRAFT.index("elevator_rad")
    n = min(plain.data.n, env.unwrapped.flight.data.n)
    assert not np.array_equal(plain.data.arrays["/aircraft"][:n, surfaces],
                              env.unwrapped.flight.data.arrays["/aircraft"][:n, surfaces])


def test_reset_seed_seeds_the_turbulence_and_the_sensors():
    env = make("residual")
    a, _, _, _, _ = episode(env, zero, seed=11)
    seeds_a = (env.unwrapped.scenario.atmosphere.turbulence.seed,
               env.unwrapped.scenario.sensors.seed)
    b, _, _, _, _ = episode(env, zero, seed=11)
    c, _, _, _, _ = episode(env, zero, seed=12)
    seeds_c = (env.unwrapped.scenario.atmosphere.turbulence.seed,
               env.unwrapped.scenario.sensors.seed)
    assert a.tobytes() == b.tobytes()
    assert seeds_a[0] != seeds_c[0] and seeds_a[1] != seeds_c[1]
    assert not np.array_equal(a, c)
    # without reseeding the scenario's own seeds fly, whatever the environment's seed
    env = make("residual", reseed=False)
    d, _, _, _, _ = episode(env, zero, seed=11)
    assert env.unwrapped.scenario.sensors.seed == 1
    e, _, _, _, _ = episode(env, zero, seed=12)
    assert d.tobytes() == e.tobytes()


@pytest.mark.parametrize("delay_s, steps", [(0.0, 0), (0.05, 6)])
def test_the_residual_reaches_the_aircraft_after_the_scenario_delay(delay_s, steps):
    """A residual in the first step only: the aircraft's elevator leaves the FCC's flight at the
    row after the delayed command reaches it (row 1 without a delay: the first action applies
    to the command of the reset's row 0)."""
    overrides = ("duration_s=0.5", "damage.time_s=0.2", f"delay_s={delay_s}")
    env = make("residual", overrides, reseed=False)
    first = [True]

    def once(obs):
        a = np.array([0.0, 1.0 if first[0] else 0.0, 0.0], np.float32)
        first[0] = False
        return a

    episode(env, once)
    plain = Flight(env.unwrapped.scenario)
    plain.run()
    e = AIRCRAFT.index("elevator_rad")
    flown = env.unwrapped.flight.data.arrays["/aircraft"][:, e]
    differ = np.flatnonzero(flown != plain.data.arrays["/aircraft"][:, e])
    assert differ.size and differ[0] == 1 + steps


def test_damage_and_the_law_of_the_scenario_apply():
    env = make("residual", SHORT + ("damage.time_s=1",))
    episode(env, zero)
    dt = env.unwrapped.scenario.dt_s
    damage = [t for t, kind, _ in env.unwrapped.flight.data.events if kind == "damage"]
    assert len(damage) == 1 and 1.0 <= damage[0] <= 1.0 + 2 * dt  # shown the step after
    env = make("residual", SHORT + ("damage.enabled=false",))
    episode(env, zero)
    assert "damage" not in [kind for _, kind, _ in env.unwrapped.flight.data.events]
    laws = {}
    for law in ("mrac", "sigma"):
        env = make("residual", SHORT + (f"adaptation.law={law}",), reseed=False)
        laws[law], _, _, _, _ = episode(env, zero)
    assert not np.array_equal(laws["mrac"], laws["sigma"])


def test_gain_mode_sets_the_gain_of_each_window():
    env = make("gain", SHORT)
    sc = env.unwrapped.scenario
    obs, _ = env.reset(seed=1)
    assert env.action_space.shape == (len(sc.tuner.axes),) == (1,)
    actions = [0.0, -1.0, -0.5]  # +1, gamma_max = 1e5, departs within the next window
    times = []
    for a in actions:
        obs, _r, _terminated, _truncated, info = env.step(np.array([a], np.float32))
        times.append(info["t_s"])
    dt = 1.0 / sc.rate_hz
    assert times == pytest.approx([(w + 1) * sc.window_steps * dt - dt for w in range(3)])
    lo, hi = math.log(sc.tuner.gamma_min), math.log(sc.tuner.gamma_max)
    expected = [math.exp(lo + (a + 1.0) / 2.0 * (hi - lo)) for a in actions]
    assert expected[1] == pytest.approx(sc.tuner.gamma_min)
    records = [rec for _, rec in env.unwrapped.flight.data.windows["q"]]
    assert [rec["gamma"] for rec in records] == pytest.approx(expected)
    # the gain in effect is the agent's in every step of its window but the reset's first
    gamma = env.unwrapped.flight.data.arrays["/adaptive"][:, 1]
    w = sc.window_steps
    assert np.all(gamma[1:w] == pytest.approx(expected[0]))
    assert np.all(gamma[w:2 * w] == pytest.approx(expected[1]))
    assert obs[-3] == pytest.approx(math.log10(expected[2]), rel=1e-6)
    with pytest.raises(EnvError, match="adaptation.mode"):
        make("gain", SHORT + ("adaptation.mode=off",))


def test_departure_terminates_with_the_penalty():
    env = make("surfaces", ("duration_s=8", "damage.enabled=false"), departure_penalty=50.0)
    _obs, rewards, terminated, truncated, info = episode(
        env, lambda o: np.array([1.0, 0.0, 0.0], np.float32))
    assert terminated and not truncated and info["status"] == "departed"
    assert info["t_s"] < 8.0
    assert rewards[-1] < -50.0 < rewards[-2]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(3, np.float32))


def test_surfaces_mode_commands_the_surfaces():
    env = make("surfaces", ("duration_s=0.5", "damage.enabled=false"), reseed=False)
    episode(env, lambda o: np.array([0.0, 0.5, 0.0], np.float32))
    data = env.unwrapped.flight.data
    fcc_cmd = data.arrays["/fcc"][:, FCC.index("delta_e_rad")]
    elevator = data.arrays["/aircraft"][:, AIRCRAFT.index("elevator_rad")]
    limit = float(env.unwrapped.flight.delta_max[1])
    # the aircraft holds the agent's elevator; the FCC's command (here fighting the pitch the
    # agent makes) is dropped
    assert elevator[-1] == pytest.approx(0.5 * limit + env.unwrapped._trim[1], rel=0.05)
    assert abs(fcc_cmd[-1] - elevator[-1]) > 0.5 * limit


def test_async_vector_env_runs_two_short_episodes():
    from gymnasium.vector import AsyncVectorEnv

    def factory():
        return lambda: gym.make(ENV_ID, scenario=TURBULENT, overrides=["duration_s=0.5", "damage.time_s=0.2"],
                                steps_per_action=6)

    envs = AsyncVectorEnv([factory(), factory()])
    try:
        obs, _ = envs.reset(seed=[1, 2])
        assert obs.shape == (2, 16) and not np.array_equal(obs[0], obs[1])
        ends = np.zeros(2, bool)
        for _ in range(20):
            obs, rewards, terminated, truncated, _ = envs.step(
                np.zeros((2, 3), np.float32))
            assert np.all(np.isfinite(rewards))
            ends |= terminated | truncated
            if ends.all():
                break
        assert ends.all()  # 60 steps of 6 FCC steps each end in 10 environment steps
    finally:
        envs.close()


@pytest.mark.parametrize("kw, field", [
    ({"action": "throttle"}, "action"),
    ({"residual_scale": -1.0}, "residual_scale"),
    ({"tracking_weight": math.nan}, "tracking_weight"),
    ({"steps_per_action": 0}, "steps_per_action"),
    ({"overrides": "duration_s=3"}, "overrides"),
    ({"plant": "glider"}, "plant"),
])
def test_bad_arguments_name_the_argument(kw, field):
    kw = {"overrides": list(SHORT), **kw}
    with pytest.raises(EnvError) as exc:
        DamagedGTMEnv(TURBULENT, **kw)
    message = str(exc.value)
    assert message.startswith(f"{field} = ") and "allowed" in message and "\n" not in message


def test_observation_names_its_columns_of_the_flight_data():
    env = make("residual", reseed=False)
    obs, _ = env.reset(seed=0)
    data = env.unwrapped.flight.data
    names = env.unwrapped.observation_names
    assert len(names) == obs.shape[0] == env.observation_space.shape[0]
    for i, name in enumerate(names):
        if name == "theta_rad":
            value = data.arrays["/aircraft"][0, AIRCRAFT.index(name)]
        elif i < 6:  # measured: the FCC's instruments in this scenario
            value = data.arrays["/measured"][0, i]
        else:
            value = data.arrays["/fcc"][0, FCC.index(name)]
        assert obs[i] == np.float32(value), name
    assert not np.array_equal(obs[:6], data.arrays["/aircraft"][0, :6].astype(np.float32))


def test_a_scenario_object_and_episode_overrides():
    from gtm_adaptive.scenario import load_scenario
    from gtm_adaptive.scenario.loading import scenarios_dir

    sc = load_scenario(scenarios_dir() / "turbulence_moderate.toml", ["duration_s=3",
                                                                     "delay_s=0.025"])
    env = DamagedGTMEnv(sc, reseed=False)
    assert env.scenario == sc
    env.reset(options={"overrides": ["damage.severity=0.5"]})
    assert env.scenario.damage.severity == 0.5 and env.scenario.delay_s == 0.025
    env.reset()
    assert env.scenario.damage.severity == sc.damage.severity
    with pytest.raises(EnvError, match="options"):
        env.reset(options={"seed": 3})


def test_the_how_to_pages_code_runs(capsys):
    import re
    from pathlib import Path

    page = Path(__file__).resolve().parents[2] / "docs" / "how-to" / "rl-environment.md"
    blocks = re.findall(r"^```python\n(.*?)^```", page.read_text(encoding="utf-8"),
                        flags=re.DOTALL | re.MULTILINE)
    assert len(blocks) == 2
    namespace: dict = {}
    for code in blocks:
        exec(compile(code, page.name, "exec"), namespace)  # noqa: S102 - the page's own code
    status, t_end, _ = capsys.readouterr().out.split()
    assert status in ("completed", "departed") and 0.0 < float(t_end) <= 3.0


def test_gain_mode_sets_the_l1_filter_bandwidth():
    """For L1 the tuned 'gain' is the filter bandwidth omega_c, set through its own setter."""
    env = make("gain", SHORT + ("adaptation.law=l1",))
    env.reset(seed=1)
    env.step(np.array([-0.5], np.float32))
    sc = env.unwrapped.scenario
    want = math.sqrt(math.sqrt(sc.tuner.gamma_min ** 3 * sc.tuner.gamma_max))  # a = -1/2
    flown = env.unwrapped.flight.data.arrays["/adaptive"][1:sc.window_steps, 1]
    assert type(env.unwrapped.flight.fcc).__name__ == "L1Controller"
    assert np.all(flown == pytest.approx(want))
