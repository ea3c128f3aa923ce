"""Figures as PNG files (matplotlib with the Agg backend: no display needed).

:mod:`gtm_adaptive.plots.margins` draws the BLSA margins (the paper's Figs 2 and 4) for
``gtm-adaptive margins --plot`` and the reproduction report; :mod:`~gtm_adaptive.plots.flights`
draws flights' signals and :mod:`~gtm_adaptive.plots.delays` the delay-margin results of the
report. Every function takes plain numbers, :class:`~gtm_adaptive.flightdata.FlightData` or
results of the library; none runs a flight.
"""

from __future__ import annotations

from pathlib import Path

#: Colours of the report's flights.
COLORS = {"adjusted": "C0", "fixed": "C3", "g50": "C2", "g700": "C1", "cmd": "0.45"}


def pyplot():
    """``matplotlib.pyplot`` with the Agg backend selected."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: Path, dpi: int = 100) -> str:
    """Write ``fig`` to ``path``, close it and return the file's name."""
    path = Path(path)
    try:
        fig.savefig(path, dpi=dpi)
    finally:
        pyplot().close(fig)
    return path.name
