"""Every random draw of a scenario, seeded from one integer.

A flight's random draws are the turbulence's (``atmosphere.turbulence.seed``, JSBSim's
``atmosphere/randomseed``) and the measurements' (``sensors.seed``: the aircraft's instruments,
one stream each drawn from it, and the added noise). Nothing else in a flight is random, so a
scenario with these two keys set flies the same bits every time. :func:`seed_overrides` gives
the ``--set`` strings that set both from one integer (distinct, independent streams drawn by
``numpy.random.SeedSequence``), for a comparison over realisations::

    from gtm_adaptive.scenario import load_scenario, seed_overrides
    flights = [load_scenario("scenarios/turbulence_moderate.toml", seed_overrides(k))
               for k in range(20)]
"""

from __future__ import annotations

import numpy as np

__all__ = ["MAX_SEED", "SEED_KEYS", "is_disturbed", "seed_overrides"]

#: The keys that seed a scenario's random draws.
SEED_KEYS = ("atmosphere.turbulence.seed", "sensors.seed")

#: Largest flight seed :func:`seed_overrides` takes.
MAX_SEED = 2**63 - 1


def seed_overrides(seed: int) -> list[str]:
    """The ``--set`` strings that seed every random draw of a scenario from ``seed``.

    Parameters
    ----------
    seed : int
        Any non-negative integer.

    Returns
    -------
    list of str
        ``["atmosphere.turbulence.seed=<a>", "sensors.seed=<b>"]``, ``a`` in 0 .. 2**31 - 1 (a
        JSBSim integer) and ``b`` in 0 .. 2**32 - 1, both drawn from ``seed``.
    """
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
        raise ValueError(f"seed: {seed!r}; allowed: an integer from 0 to {MAX_SEED}")
    turbulence, sensors = np.random.SeedSequence(seed).generate_state(2, dtype=np.uint32).tolist()
    return [f"{SEED_KEYS[0]}={turbulence & 0x7FFFFFFF}", f"{SEED_KEYS[1]}={sensors}"]


def is_disturbed(scenario) -> bool:
    """Whether a flight of ``scenario`` has random inputs (turbulence, the instruments' noise, the
    added sensor noise), so that its verdicts and tolerated delay depend on the seed. Gusts and
    wind are deterministic and do not count."""
    return bool(scenario.sensors.noise or scenario.sensors.model != "ideal"
                or scenario.atmosphere.turbulence.model != "none")
