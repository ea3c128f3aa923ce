"""The adaptive laws, one module each, picked by the scenario's ``adaptation.law``.

A law module names itself and declares its own scenario keys; the scenario schema reads them
from here (table ``[adaptation.<name>]``), so a new law is one module and one entry in
:data:`LAWS`. Each module defines:

``NAME``
    The registry name (the value of ``adaptation.law``).
``TITLE``
    One line for listings and reports.
``PARAMETERS``
    Its scenario keys, a tuple of :class:`Parameter` (possibly empty).

and the law itself (see :mod:`gtm_adaptive.fcc.laws.base`).
"""

from __future__ import annotations

import importlib
from types import ModuleType

from gtm_adaptive.fcc.laws.base import Parameter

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

__all__ = ["DEFAULT_LAW", "LAWS", "Parameter", "law_module", "law_names"]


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
