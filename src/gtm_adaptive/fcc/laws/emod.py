"""e-modification: MRAC with a leakage proportional to the tracking error (Narendra and
Annaswamy).

The law, per axis ``j`` in the signs of eq 10 (``a_j = P12_j z_j + P22_j omega_e_j``, column
``j`` of ``e' P b``)::

    W_dot_j = -Gamma_j (beta a_j + mu |a|_j W_j)

where the size of the error ``|a|_j`` is, by ``adaptation.emod.norm``,

- ``"axis"`` (the default): the axis' own ``|a_j|``. Each axis' leakage follows its own error,
  so the three axes stay decoupled, as the per-axis BLSA analysis (and the tuner, which
  analyses one axis) takes them; and an error on one axis does not pull the weights of the
  others, which on this aircraft's asymmetric damage would leak the roll error into pitch.
  It keeps the project's flights and figures as they were.
- ``"all"``: the norm over the axes ``|a| = sqrt(a_p^2 + a_q^2 + a_r^2)``, the same for every
  axis: the law as Narendra and Annaswamy state it for a multi-input plant
  (``W_dot = -Gamma (beta e'PB + mu |e'PB| W)``), whose Lyapunov proof bounds the weights of
  all axes together.

Like sigma-modification it bounds the weights under a persistent error that they cannot remove
(``|W_j| <= |beta| / mu`` is where the leakage outweighs the update), but the leakage vanishes
with the error, so that a constant uncertainty is still cancelled without a residual error.

Integration: forward Euler, ``W(k+1) = W(k) (1 - dt Gamma mu |a(k)|) - dt Gamma beta a(k)``,
then the optional hard clip of ``adaptation.weight_limit``. The discrete leakage is stable while
``dt Gamma mu |a| < 2``; a larger error at a high gain makes the weights oscillate and grow. The
error is a flight's, so the limit the tuner keeps (:meth:`EModification.stepped_limit`) is taken
with the largest ``|a|`` of the window that just ended.

Linear equivalent (BLSA). Over a window, ``d(u_ad)/dt = beta' W_dot = -Gamma alpha0 b' P e -
Gamma mu |b' P e| u_ad``. The leakage multiplies ``u_ad`` by the error's magnitude, so the law
is not linear; over the window it is bounded by the linear law with the leakage taken at the
window mean of ``|a_j|``::

    lambda = mu Gamma mean_window |a_j|

which this law accumulates itself: each update adds ``|a_j|`` of the step, and the metrics
tuner's window end (:meth:`EModAnalysis.end_window`) starts a new mean, so that the window's
estimate uses the mean of its own steps (and the next window's gain the same mean, as alpha0).
The open loop is then that of :func:`gtm_adaptive.blsa.loop_open_loop`::

    L(s) = [(k_p s + k_i)(s + lambda) + Gamma alpha0 (P22 s + P12)] / [s^2 (s + lambda)]

With ``lambda = (mu m / alpha0) g`` (``m`` the mean ``|a_j|``, ``g = Gamma alpha0``) it has the
shape of sigma-modification's, the leakage ratio set by the error of the window: small errors
leave the MRAC loop of eq 30. An analysis that has no window (the three-axis margins of
:mod:`gtm_adaptive.mimo`) sees ``m = 0``, MRAC's linear equivalent.

Sources: K. S. Narendra and A. M. Annaswamy, "A new adaptive law for robust adaptation without
persistent excitation", *IEEE Transactions on Automatic Control* 32(2), 1987; K. S. Narendra and
A. M. Annaswamy, *Stable Adaptive Systems* (Prentice Hall, 1989).
"""

from __future__ import annotations

import math

from gtm_adaptive.fcc.laws.base import AdaptiveLaw, AxisAnalysis, LinearEquivalent
from gtm_adaptive.jit import kernel
from gtm_adaptive.parameters import Key

NAME = "emod"
TITLE = "e-modification (Narendra and Annaswamy)"
NORMS = ("axis", "all")
PARAMETERS = (
    Key("mu", "float", 1.0, "Leakage mu of dW/dt = -Gamma (beta e'Pb + mu |e'Pb| W) "
              "(Narendra and Annaswamy); its BLSA leakage pole is mu Gamma times the window "
              "mean of |e'Pb|.", "", 0.0, 100.0),
    Key("norm", "choice", "axis", "Size |e'Pb| of the leakage: axis: each axis' own |e'Pb_j| "
        "(default: the axes decoupled, as the per-axis BLSA analysis takes them); all: the "
        "norm over the three axes, the same for each (Narendra and Annaswamy's multi-input "
        "law).", choices=NORMS),
)


@kernel
def update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state):
    """One Euler step: ``W(k+1) = W(k) (1 - dt Gamma mu |a|) - dt Gamma beta a`` per axis
    (``settings = [mu, norm]``, ``norm`` 1.0 for the norm over the axes, 0.0 for each axis'
    own ``|a_j|``); accounts ``|a|_j`` in the window's sums (``state[0:3]``), counts
    (``state[3:6]``) and peaks (``state[6:9]``)."""
    mu = settings[0]
    norm_all = settings[1] != 0.0
    size_all = 0.0
    if norm_all:
        size_all = math.sqrt(epb[0] * epb[0] + epb[1] * epb[1] + epb[2] * epb[2])
    n = W.shape[0]
    for j in range(3):
        a = epb[j]
        m = size_all if norm_all else abs(a)
        state[j] += m
        state[3 + j] += 1.0
        state[6 + j] = max(state[6 + j], m)
        k = gamma[j] * -dt
        f = 1.0 + (k * mu) * m
        ka = a * k
        for i in range(n):
            W[i, j] = W[i, j] * f + beta[i] * ka


class EModification(AdaptiveLaw):
    """e-modification with forward Euler and the optional norm clip (module docstring).

    ``settings``: ``mu``, ``norm`` (:data:`PARAMETERS`).

    Attributes
    ----------
    abs_epb_sum : ndarray, shape (3,)
        State: the sum of ``|a|_j`` over the updates of the current window, per axis (a view
        of :attr:`state`).
    abs_epb_count : ndarray, shape (3,)
        State: the number of those updates.
    abs_epb_max : ndarray, shape (3,)
        State: the largest ``|a|_j`` of those updates.
    """

    name = NAME
    parameters = PARAMETERS
    state_size = 9
    update = staticmethod(update)

    def configure(self) -> None:
        self.mu = self.settings["mu"]
        self.norm_all = self.settings["norm"] == "all"

    def update_settings(self) -> tuple[float, ...]:
        return (self.mu, 1.0 if self.norm_all else 0.0)

    @property
    def abs_epb_sum(self):
        return self.state[0:3]

    @property
    def abs_epb_count(self):
        return self.state[3:6]

    @property
    def abs_epb_max(self):
        return self.state[6:9]

    def window_mean_abs_epb(self, axis: int) -> float:
        """The mean ``|a|_j`` over the current window's updates (0 before the first)."""
        n = float(self.state[3 + axis])
        return float(self.state[axis]) / n if n else 0.0

    def start_window(self, axis: int) -> None:
        """Start a new mean (and peak) of ``|a|_j`` on ``axis``."""
        self.state[axis] = 0.0
        self.state[3 + axis] = 0.0
        self.state[6 + axis] = 0.0

    STEPPED_LIMIT = "dt Gamma mu |e'Pb| < 2"

    def stepped_limit(self, axis: int, alpha0: float) -> float:
        """``Gamma < 2 / (dt mu max|a|_j)`` with the largest ``|a|_j`` of the current window
        (inf before any error, or with ``mu = 0``)."""
        m = self.mu * float(self.state[6 + axis])
        return 2.0 / (self.dt * m) if m > 0.0 else math.inf

    def linear_equivalent(self, axis: int, gamma: float, alpha0: float) -> LinearEquivalent:
        """``g = Gamma alpha0``, ``lambda = mu Gamma mean|a_j|`` of the current window."""
        return LinearEquivalent(gamma * alpha0, self.mu * gamma * self.window_mean_abs_epb(axis))

    def analysis(self, axis: int) -> EModAnalysis:
        return EModAnalysis(self, axis)


class EModAnalysis(AxisAnalysis):
    """The generic search on e-modification's linear equivalent, with the window mean of
    ``|e' P b|`` restarted at each window's end."""

    def end_window(self) -> None:
        self.law.start_window(self.axis)


LAW = EModification
