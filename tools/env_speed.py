"""Steps per second of the gymnasium environment against the plain flight, in one run.

Flies one scenario (``turbulence_moderate.toml``, shortened) with its seeds fixed, three ways,
interleaved over repetitions so that a slow spell of a shared machine hits each alike, and
prints the median of each in FCC steps per second (only the stepping is timed, not the trim):

- ``flight``: :class:`~gtm_adaptive.flight.Flight` reset and stepped to the end, no sinks;
- ``env``: :class:`~gtm_adaptive.envs.DamagedGTMEnv` stepped with a zero residual (the same
  flight, bit for bit), called directly;
- ``gym.make``: the same through ``gymnasium.make`` (its order-enforcing and passive checker
  wrappers);
- ``env x6``: the environment with ``steps_per_action = 6`` (one action per 20 Hz frame).

Usage::

    python tools/env_speed.py [--duration 10] [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium as gym
import numpy as np

from gtm_adaptive.envs import ENV_ID, DamagedGTMEnv
from gtm_adaptive.flight import Flight

SCENARIO = "turbulence_moderate"


def fly_plain(env: DamagedGTMEnv) -> float:
    flight = Flight(env.scenario)
    flight.reset()
    t0 = time.perf_counter()
    while flight.status.status == "running":
        flight.step()
    return flight.data.n / (time.perf_counter() - t0)


def fly_env(env) -> float:
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, np.float32)
    step = env.step
    t0 = time.perf_counter()
    while True:
        _, _, terminated, truncated, _ = step(zero)
        if terminated or truncated:
            break
    return env.unwrapped.flight.data.n / (time.perf_counter() - t0)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=10.0, help="flight seconds (default 10)")
    ap.add_argument("--repeat", type=int, default=5, help="repetitions (default 5)")
    args = ap.parse_args(argv)
    overrides = [f"duration_s={args.duration}"]
    env = DamagedGTMEnv(SCENARIO, overrides=overrides, reseed=False)
    made = gym.make(ENV_ID, scenario=SCENARIO, overrides=overrides, reseed=False)
    skip = DamagedGTMEnv(SCENARIO, overrides=overrides, reseed=False, steps_per_action=6)
    runs = {"flight": lambda: fly_plain(env), "env": lambda: fly_env(env),
            "gym.make": lambda: fly_env(made), "env x6": lambda: fly_env(skip)}
    rates: dict[str, list[float]] = {name: [] for name in runs}
    fly_env(env)  # warm: the linear models are cached per process
    for _ in range(args.repeat):
        for name, run in runs.items():
            rates[name].append(run())
    base = statistics.median(rates["flight"])
    print(f"{SCENARIO}, {args.duration:g} s at {env.scenario.rate_hz:g} Hz, median of "
          f"{args.repeat}:")
    for name, values in rates.items():
        m = statistics.median(values)
        print(f"  {name:9s} {m:8.0f} FCC steps/s  ({m / base:.2f} x flight)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
