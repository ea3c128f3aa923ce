"""Figures as PNG, PDF or SVG files (matplotlib with the Agg backend: no display needed).

:mod:`gtm_adaptive.plots.margins` draws the BLSA margins (the paper's Figs 2 and 4) for
``gtm-adaptive margins --plot`` and the reproduction report; :mod:`~gtm_adaptive.plots.flights`
draws flights' signals and :mod:`~gtm_adaptive.plots.delays` the delay-margin results of the
report. Every function takes plain numbers, :class:`~gtm_adaptive.flightdata.FlightData` or
results of the library; none runs a flight.

Every figure is written by :func:`save`, in the format and resolution of :func:`output` (PNG at
the figure's own resolution unless a command says otherwise: ``--format png|pdf|svg`` and
``--dpi``), its symbols set as mathtext on the way (:func:`mathtext`: ``Gamma`` as Γ,
``alpha0`` as α₀, ``phi_m`` as φ_m, ``w_g`` as ω_g, ``u_ad`` with its subscript), and PDF and SVG
without a creation date, so that one figure drawn twice is the same file.
"""

from __future__ import annotations

import contextlib
import contextvars
import re
from pathlib import Path

#: Colours of the report's flights.
COLORS = {"adjusted": "C0", "fixed": "C3", "g50": "C2", "g700": "C1", "cmd": "0.45"}


def pyplot():
    """``matplotlib.pyplot`` with the Agg backend selected."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # fonts embedded as TrueType (journals refuse Type 3), SVG ids the same at every run
    plt.rcParams.update({"pdf.fonttype": 42, "svg.hashsalt": "gtm-adaptive"})
    return plt


#: The formats a figure is written in (``--format``).
FORMATS = ("png", "pdf", "svg")
#: The resolutions ``--dpi`` takes (dots per inch; PNG only, PDF and SVG are vector files).
DPI_RANGE = (20, 1200)

_OUTPUT: contextvars.ContextVar[tuple[str, int | None]] = contextvars.ContextVar(
    "figure_output", default=("png", None))


@contextlib.contextmanager
def output(fmt: str = "png", dpi: int | None = None):
    """Within the block, :func:`save` writes ``fmt`` files (the path's suffix replaced) at
    ``dpi`` (None: each figure's own)."""
    if fmt not in FORMATS:
        raise ValueError(f"format {fmt!r}; allowed: {', '.join(FORMATS)}")
    token = _OUTPUT.set((fmt, dpi))
    try:
        yield
    finally:
        _OUTPUT.reset(token)


def output_format() -> str:
    """The format :func:`save` writes now (the suffix without its dot)."""
    return _OUTPUT.get()[0]


#: Plain-text symbols of the figures and their mathtext, applied in this order.
SYMBOLS = (
    (r"\bGamma\s*\*\s*alpha_?0\b", r"$\Gamma\alpha_0$"),
    (r"\bGamma\s*alpha_?0\b", r"$\Gamma\alpha_0$"),
    (r"\bGamma\b", r"$\Gamma$"),
    (r"\balpha_?0\b", r"$\alpha_0$"),
    (r"\bphi_m\s*/\s*w_g\b", r"$\phi_m/\omega_g$"),
    (r"\bphi_m\b", r"$\phi_m$"),
    (r"\bw_g\b", r"$\omega_g$"),
    (r"\bomega_([a-z])\b", r"$\omega_\1$"),
    (r"\bdu_ad/dt\b", r"$du_{ad}/dt$"),
    (r"\bu_ad\b", r"$u_{ad}$"),
    (r"\bk_([pi])\b", r"$k_\1$"),
    (r"\bbeta' beta\b", r"$\beta^T\beta$"),
    (r"\brad/s\^([23])", r"rad/s$^\1$"),
    (r"\b([pqr])_m\b", r"$\1_m$"),
    (r" -> ", " → "),
    (r" <= ", " ≤ "),
)
_SYMBOLS = tuple((re.compile(a), b) for a, b in SYMBOLS)
_MATH = re.compile(r"(\$[^$]*\$)")


def mathtext(text: str) -> str:
    """``text`` with the plain symbols of :data:`SYMBOLS` as mathtext (a text that already
    holds a ``$`` is left as it is)."""
    if "$" in text:
        return text
    for pattern, repl in _SYMBOLS:  # repl taken literally but for \1, the pattern's group
        parts = _MATH.split(text)  # odd items: the mathtext made so far, left alone
        for i in range(0, len(parts), 2):
            parts[i] = pattern.sub(
                lambda mo, r=repl: r.replace("\\1", (mo.groups() or ("",))[0]), parts[i])
        text = "".join(parts)
    return text


def _set_mathtext(fig) -> None:
    from matplotlib.text import Text

    for t in fig.findobj(Text):
        text = t.get_text()
        if text:
            new = mathtext(text)
            if new != text:
                t.set_text(new)


def save(fig, path: Path, dpi: int = 100) -> str:
    """Write ``fig`` to ``path`` with its suffix made :func:`output`'s format, close it and
    return the file's name."""
    fmt, chosen = _OUTPUT.get()
    path = Path(path).with_suffix("." + fmt)
    try:
        write(fig, path, dpi=chosen or dpi, fmt=fmt)
    finally:
        pyplot().close(fig)
    return path.name


def write(fig, target, dpi: int, fmt: str) -> None:
    """``fig.savefig`` into a path or a binary file, symbols as mathtext, no dates in PDF or
    SVG."""
    _set_mathtext(fig)
    metadata = {"pdf": {"CreationDate": None}, "svg": {"Date": None}}.get(fmt)
    fig.savefig(target, dpi=dpi, format=fmt, metadata=metadata)
