"""Numbers as the report writes them."""

from __future__ import annotations

import math


def fmt(v, spec: str = ".3f", unit: str = "") -> str:
    """``v`` formatted with ``spec`` and ``unit``; an en dash for None or a non-finite value."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "–"
    return f"{v:{spec}}{unit}"


def ratio(a: float, f: float) -> float:
    """``a / f``; infinite when ``f`` is 0 (a case that tolerates no delay)."""
    return a / f if f > 0 else math.inf


def ratio_text(a: float, f: float, spec: str = ".1f") -> str:
    """:func:`ratio` as text, ∞ for an infinite ratio."""
    r = ratio(a, f)
    return "∞" if math.isinf(r) else f"{r:{spec}}"


def cell(text: str) -> str:
    """``text`` as a markdown table cell: ``|`` escaped, so that ``|u_ad|`` stays in one cell."""
    return str(text).replace("\\|", "|").replace("|", "\\|").replace("\n", " ")
