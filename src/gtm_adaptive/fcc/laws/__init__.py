"""The adaptive laws, one module each, picked by the scenario's ``adaptation.law``.

A law module names itself and declares its own scenario keys; the scenario schema reads them
from here (table ``[adaptation.<name>]``), so a new law is one module and one entry in
:data:`LAWS`. Each module defines:

``NAME``
    The registry name (the value of ``adaptation.law``).
``TITLE``
    One line for listings and reports.
``PARAMETERS``
    Its scenario keys, a tuple of :class:`gtm_adaptive.parameters.Key` (possibly empty).

and the law itself: ``LAW``, an :class:`~gtm_adaptive.fcc.laws.base.AdaptiveLaw` of the MRAC
family (flown in :class:`~gtm_adaptive.fcc.computer.FlightControlComputer`), or, for an FCC of
another structure (L1), ``make_controller(params, model, delta_max)`` and ``analysis(loops,
axis, settings)``. See :mod:`gtm_adaptive.fcc.laws.base`.

| name | law | its linear equivalent over a window (``d u_ad/dt = -g b'P e - lambda u_ad``) |
|---|---|---|
| ``mrac`` | eq 10 | ``g = Gamma alpha0``, ``lambda = 0`` (eq 27) |
| ``sigma`` | sigma-modification | ``lambda = sigma Gamma`` |
| ``emod`` | e-modification | ``lambda = mu Gamma mean|e'Pb|`` |
| ``projection`` | smooth projection | MRAC's inside the bound |
| ``ocm`` | optimal control modification | ``lambda = nu Gamma alpha0 |b'P A_c^-1 b|`` |
| ``l1`` | L1, piecewise constant | none: the loop ``L0(s)`` through the filter ``C(s)`` |
"""

from __future__ import annotations

import importlib
from types import ModuleType

#: Registered laws: name -> module. The first is the default (today's MRAC).
LAWS: dict[str, str] = {
    "mrac": "gtm_adaptive.fcc.laws.mrac",
    "sigma": "gtm_adaptive.fcc.laws.sigma",
    "emod": "gtm_adaptive.fcc.laws.emod",
    "projection": "gtm_adaptive.fcc.laws.projection",
    "ocm": "gtm_adaptive.fcc.laws.ocm",
    "l1": "gtm_adaptive.fcc.laws.l1",
}
DEFAULT_LAW = "mrac"

__all__ = ["DEFAULT_LAW", "LAWS", "axis_analysis", "law_module", "law_names"]


def law_names() -> tuple[str, ...]:
    """The registered law names, the default first."""
    return tuple(LAWS)


def law_module(name: str) -> ModuleType:
    """The module of law ``name``.

    Raises
    ------
    KeyError
        For a name that is not registered (the message lists the registered ones).
    """
    try:
        path = LAWS[name]
    except KeyError:
        raise KeyError(f"unknown adaptive law {name!r}; known: {', '.join(LAWS)}") from None
    return importlib.import_module(path)


def axis_analysis(name: str, loops, axis: int, settings=None, dt: float = 1.0 / 120.0):
    """The BLSA analysis of law ``name`` on ``axis`` (its margins against the gain, its
    ``check_target``), without building an FCC: for checking a scenario's target before a flight.

    Parameters
    ----------
    name : str
        A registered law.
    loops : LoopConstants
        The axes' PI gains and Lyapunov entries.
    axis : int
        0, 1, 2 for p, q, r.
    settings : mapping, optional
        The law's keys (defaults for those not given).
    dt : float
        The FCC step (s).

    Raises
    ------
    KeyError
        For a name that is not registered.
    ScenarioError
        For settings the law does not take.
    """
    module = law_module(name)
    if hasattr(module, "analysis"):
        return module.analysis(loops, axis, settings)
    law = module.LAW(7, loops, [0.0] * 3, dt, float("inf"), settings)
    return law.analysis(axis)
