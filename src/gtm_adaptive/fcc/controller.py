"""The interface of a flight-control computer, and the layout of its per-step output.

The closed loop (:mod:`gtm_adaptive.flight`) steps any object with this interface: reference
model + PI + dynamic inversion + an MRAC-family law
(:class:`~gtm_adaptive.fcc.computer.FlightControlComputer`), or an FCC of another structure (an
L1 adaptive controller) in a module of its own.

Every step :meth:`Controller.compute` returns :data:`OUTPUT_SIZE` floats, named by the slices
below: the first 18 columns of the ``/fcc`` log row (command, reference, error, u_e, u_ad, the
surface command) and the ``/adaptive`` row (gains, weight norms, beta' beta). A controller that
has no such quantity (no reference model, no weights) reports what stands in its place and says
so in its docstring.
"""

from __future__ import annotations

from typing import Protocol

from gtm_adaptive.flightdata import ADAPTIVE, FCC

#: Columns of the ``/fcc`` row that the controller computes (the delayed command is the loop's).
FCC_COLUMNS = FCC.index("delta_r_cmd_rad") + 1
OUTPUT_SIZE = FCC_COLUMNS + len(ADAPTIVE.fields)

#: Named parts of :attr:`Controller.out`.
OUT_FCC = slice(0, FCC_COLUMNS)
OUT_ERROR = slice(FCC.index("err_p_rad_s"), FCC.index("err_r_rad_s") + 1)
OUT_UAD = slice(FCC.index("uad_p_rad_s2"), FCC.index("uad_r_rad_s2") + 1)
OUT_COMMAND = slice(FCC.index("delta_a_cmd_rad"), FCC_COLUMNS)
OUT_ADAPTIVE = slice(FCC_COLUMNS, OUTPUT_SIZE)
OUT_BETA_SQ = FCC_COLUMNS + ADAPTIVE.index("beta_sq")


class Controller(Protocol):
    """What the closed loop needs of a flight-control computer.

    Attributes
    ----------
    out : tuple of float
        The last step's output, :data:`OUTPUT_SIZE` floats (see the slices above).
    sat : tuple of 3 bool
        The axes whose surface command is at its limit this step.
    windows : list of (axis, record)
        Tuner windows that ended during the last step (usually empty); a record is a
        NamedTuple or mapping of :data:`gtm_adaptive.flightdata.TUNER_FIELDS` and more.
    tuners : list
        The axes' tuners, ``(axis, index, tuner)``; empty when nothing is analysed.
    """

    out: tuple[float, ...]
    sat: tuple[bool, bool, bool]
    windows: list
    tuners: list

    def reset(self) -> None:
        """Back to the state before the first step."""

    def compute(self, omega_c, omega, sigma) -> tuple[float, ...]:
        """This step's output from the rate command and the measurements; advances the state."""
