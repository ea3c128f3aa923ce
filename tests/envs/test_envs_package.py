"""Importing gtm_adaptive.envs registers its environment with gymnasium, once."""

from __future__ import annotations

import gymnasium

from gtm_adaptive import envs


def test_register_envs_registers_the_environment_once():
    saved = gymnasium.registry.pop(envs.ENV_ID)
    try:
        assert envs.ENV_ID not in gymnasium.registry
        envs.register_envs()
        spec = gymnasium.registry[envs.ENV_ID]
        assert spec.entry_point == "gtm_adaptive.envs.damaged_gtm:DamagedGTMEnv"
        envs.register_envs()  # a second call keeps the first registration
        assert gymnasium.registry[envs.ENV_ID] is spec
    finally:
        gymnasium.registry[envs.ENV_ID] = saved
