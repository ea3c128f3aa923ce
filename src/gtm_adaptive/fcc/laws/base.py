"""What every adaptive law module shares: the declaration of its scenario keys."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Parameter:
    """One scenario key of a law, in the law's table ``[adaptation.<law>]``.

    Attributes
    ----------
    name : str
        The key (``nu``, ``omega_c_rad_s``); the unit is part of the name where there is one.
    default : float
        Its value when the scenario does not give it.
    doc : str
        What it means, with its equation and source.
    unit : str
        Its unit, for the documentation ("" for none).
    lo, hi : float or None
        Range (None: unbounded on that side); ``lo_open`` / ``hi_open`` make a bound strict.
    """

    name: str
    default: float
    doc: str
    unit: str = ""
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
