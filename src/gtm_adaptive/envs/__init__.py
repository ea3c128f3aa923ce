"""Gymnasium environments of the damaged GTM (the optional extra ``gtm-adaptive[rl]``).

Importing the package registers :data:`ENV_ID`::

    import gymnasium as gym
    import gtm_adaptive.envs  # registers gtm_adaptive/DamagedGTM-v0

    env = gym.make("gtm_adaptive/DamagedGTM-v0", scenario="turbulence_moderate",
                   overrides=["duration_s=10"], action="residual")

Without the import, ``gym.make("gtm_adaptive.envs:gtm_adaptive/DamagedGTM-v0", ...)`` imports
it on the way, in any process. That ``module:id`` form is gymnasium 1.x's way to make an
installed package's environment: gymnasium 1.0 removed the plugin entry points (the
``gymnasium.envs`` group of 0.26 to 0.29), so nothing registers the bare id before this package
is imported.
The environment is :class:`~gtm_adaptive.envs.damaged_gtm.DamagedGTMEnv`: the scenario's
flight with its FCC in the loop, an agent adding a residual to the FCC's command, commanding the
surfaces or setting the adaptive gain per tuner window.
"""

from __future__ import annotations

try:
    import gymnasium
except ImportError as exc:  # pragma: no cover - the extra is not installed
    raise ImportError("gtm_adaptive.envs needs gymnasium: pip install 'gtm-adaptive[rl]'") \
        from exc

from gtm_adaptive.envs.damaged_gtm import ACTIONS, DamagedGTMEnv, EnvError

__all__ = ["ACTIONS", "ENV_ID", "DamagedGTMEnv", "EnvError", "register_envs"]

#: The registered id of :class:`DamagedGTMEnv`.
ENV_ID = "gtm_adaptive/DamagedGTM-v0"


def register_envs() -> None:
    """Register :data:`ENV_ID` with gymnasium (once; importing this package does it)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="gtm_adaptive.envs.damaged_gtm:DamagedGTMEnv")


register_envs()
