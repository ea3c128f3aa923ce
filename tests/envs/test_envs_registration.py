"""The environment's id from a process that imported nothing of the package: gymnasium's
``module:id`` form imports :mod:`gtm_adaptive.envs` on the way (gymnasium 1.x has no plugin
entry points)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

pytest.importorskip("gymnasium")

FRESH = """
import json, sys
import gymnasium as gym
before = "gtm_adaptive" in sys.modules or "gtm_adaptive/DamagedGTM-v0" in gym.registry
env = gym.make("gtm_adaptive.envs:gtm_adaptive/DamagedGTM-v0", scenario="nominal",
               overrides=["duration_s=0.5"], action="gain")
obs, info = env.reset(seed=1)
print(json.dumps({"before": before, "class": type(env.unwrapped).__name__,
                  "mode": env.unwrapped.action_mode, "duration": env.unwrapped.scenario.duration_s,
                  "obs": len(obs), "registered": "gtm_adaptive/DamagedGTM-v0" in gym.registry}))
"""


def test_the_module_form_of_the_id_makes_the_environment_in_a_fresh_process():
    proc = subprocess.run([sys.executable, "-c", FRESH], capture_output=True, text=True,
                          check=False, timeout=300)
    assert proc.returncode == 0, proc.stderr
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    assert got["before"] is False  # nothing of the package known before gym.make
    assert got["class"] == "DamagedGTMEnv" and got["mode"] == "gain"
    assert got["duration"] == 0.5 and got["obs"] > 16
    assert got["registered"]  # and the bare id is known from then on
