"""The adaptive laws, one module each, picked by the scenario's ``adaptation.law``.

A law module names itself and declares its own scenario keys; the scenario schema reads them
from here (table ``[adaptation.<name>]``), so a new law is one module and one entry in
:data:`LAWS` — in this package, in another package's entry points (group
``gtm_adaptive.laws``), or registered by a script (:func:`register_law`). Each module defines:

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

The registered laws::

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

from types import ModuleType

from gtm_adaptive.registry import Registry

__all__ = ["DEFAULT_LAW", "LAWS", "axis_analysis", "law_module", "law_names", "register_law"]


def _check_law(name: str, module) -> None:
    """A law module's shape (see the module docstring); a fault names what is missing."""
    where = f"adaptive law {name!r} ({getattr(module, '__name__', module)!s})"
    if not isinstance(module, ModuleType):
        raise TypeError(f"{where}: a law is a module, got {type(module).__name__}")
    if getattr(module, "NAME", None) != name:
        raise TypeError(f"{where}: its NAME is {getattr(module, 'NAME', None)!r}; it must be "
                        f"the name it is registered by, {name!r}")
    if not isinstance(getattr(module, "TITLE", None), str):
        raise TypeError(f"{where}: TITLE, one line saying what the law is, is missing")
    if not isinstance(getattr(module, "PARAMETERS", None), tuple):
        raise TypeError(f"{where}: PARAMETERS, a tuple of gtm_adaptive.parameters.Key, is "
                        "missing")
    family = hasattr(module, "LAW")
    own = hasattr(module, "make_controller") and hasattr(module, "analysis")
    if family == own:
        raise TypeError(f"{where}: it defines {'both ' if family else 'neither '}LAW (a law "
                        "of the MRAC family) and make_controller with analysis (an FCC of its "
                        "own); exactly one of the two")


#: The adaptive laws: the package's own (the first is the default, the paper's MRAC), those of
#: installed plugins (entry-point group ``gtm_adaptive.laws``, each naming a law module) and those
#: a script registers with :func:`register_law`.
LAWS = Registry("gtm_adaptive.laws", {
    "mrac": "gtm_adaptive.fcc.laws.mrac",
    "sigma": "gtm_adaptive.fcc.laws.sigma",
    "emod": "gtm_adaptive.fcc.laws.emod",
    "projection": "gtm_adaptive.fcc.laws.projection",
    "ocm": "gtm_adaptive.fcc.laws.ocm",
    "l1": "gtm_adaptive.fcc.laws.l1",
}, "adaptive law", _check_law)
DEFAULT_LAW = LAWS.default


def law_names() -> tuple[str, ...]:
    """The registered law names, the default first."""
    return LAWS.names()


def law_module(name: str) -> ModuleType:
    """The module of law ``name``.

    Raises
    ------
    KeyError
        For a name that is not registered (the message lists the registered ones).
    """
    return LAWS.get(name)


def register_law(module: str | ModuleType) -> str:
    """Register a law module (by its dotted path, or the imported module) for this process and
    the worker processes it starts; returns its name (the module's ``NAME``).

    The module has the shape of those in this package (its ``NAME``, ``TITLE``,
    ``PARAMETERS``, and ``LAW`` or ``make_controller`` with ``analysis``): it is then a value of
    ``adaptation.law``, with its table ``[adaptation.<NAME>]``. An installed package declares one
    instead in its entry-point group ``gtm_adaptive.laws``.

    Raises
    ------
    TypeError
        For a module of another shape.
    ValueError
        For a name another law already has.
    """
    path = module if isinstance(module, str) else module.__name__
    import importlib

    name = getattr(importlib.import_module(path), "NAME", None)
    if not isinstance(name, str):
        raise TypeError(f"law module {path}: NAME, the value of adaptation.law, is missing")
    LAWS.register(name, path)
    return name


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
