"""Figures as PNG files (matplotlib with the Agg backend: no display needed).

:mod:`gtm_adaptive.plots.margins` draws the BLSA margins (the paper's Figs 2 and 4) for
``gtm-adaptive margins --plot`` and the reproduction report. Every function takes plain
numbers or results of the library; none runs a flight.
"""

from __future__ import annotations

from pathlib import Path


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
