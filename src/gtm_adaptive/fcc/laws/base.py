"""What every adaptive law module shares: the declaration of its scenario keys."""

from __future__ import annotations

import math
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


@dataclass(frozen=True)
class LinearEquivalent:
    """A law's BLSA linear equivalent over one window, on one axis (as eq 27 is for MRAC).

    ``d(u_ad)/dt = -g b' P e - leakage u_ad``: the ideal open loop is then

        L(s) = [(k_p s + k_i)(s + leakage) + g (P22 s + P12)] / [s^2 (s + leakage)]

    which is eq 30's ``G*`` for ``leakage = 0``.

    Attributes
    ----------
    gamma_alpha0 : float
        ``g = Gamma alpha0`` (1/s per unit P).
    leakage : float
        ``lambda >= 0`` (1/s).
    """

    gamma_alpha0: float
    leakage: float = 0.0


class AdaptiveLaw:
    """The adaptive element of the MRAC family: weights ``W`` and ``u_ad = W' beta`` (eq 7).

    A law of the family differs from another only in how ``W`` changes over a step and in its
    linear equivalent; a subclass defines

    - :meth:`fused_update`: the step's new weights and their column norms, on plain floats (the
      hot path, one call per FCC step; sums left to right so a flight is bit-identical anywhere);
    - :meth:`reference_update`: the same update written as the law's equation with numpy arrays
      (the test oracle of :meth:`fused_update`);
    - :meth:`linear_equivalent`: its BLSA linear equivalent over a window.

    Parameters
    ----------
    n_basis : int
        Length of the basis vector beta.
    loops : LoopConstants
        The three axes' PI gains and Lyapunov entries.
    gamma : sequence of 3 float
        Initial adaptive gain per axis (0 turns adaptation off on that axis).
    dt : float
        Step (s).
    weight_limit : float
        Largest allowed norm of each axis' weight column (a clip; inf for none).
    settings : mapping
        The law's own scenario keys (:data:`PARAMETERS` of its module), by name.

    Attributes
    ----------
    weights : tuple of float, length 3 n_basis
        State: ``W`` row-major (``W[i, j]`` at ``3 i + j``); ``w`` is it as an array.
    gamma : list of 3 float
        Parameter that the metrics tuner changes between windows.
    norms : tuple of 3 float
        Output of the last update: the norm of each weight column.
    uad : tuple of 3 float
        Output: the adaptive signal (rad/s^2).
    """

    name = ""

    def __init__(self, n_basis: int, loops, gamma, dt: float, weight_limit: float,
                 settings=None) -> None:
        self.n_basis = int(n_basis)
        self.loops = loops
        self.gamma = [float(g) for g in gamma]
        self.dt = float(dt)
        self.weight_limit = float(weight_limit)
        self.settings = dict(settings or {})
        self.reset()

    @property
    def w(self):
        import numpy as np

        return np.array(self.weights).reshape(self.n_basis, 3)

    def reset(self) -> None:
        """Weights to zero."""
        self.weights = (0.0,) * (3 * self.n_basis)
        self.uad = (0.0, 0.0, 0.0)
        self.norms = (0.0, 0.0, 0.0)

    def output(self, beta) -> tuple[float, float, float]:
        """``u_ad = W' beta`` for the current step (summed left to right)."""
        w = self.weights
        beta = [float(b) for b in beta]
        out = []
        for j in range(3):
            acc = beta[0] * w[j]
            for i in range(1, len(beta)):
                acc += beta[i] * w[3 * i + j]
            out.append(acc)
        self.uad = tuple(out)
        return self.uad

    def advance(self, beta, z, omega_e) -> None:
        """Move the weights over the step (the slow, readable path: :meth:`fused_update`)."""
        self.weights, self.norms = self.fused_update(
            self.weights, tuple(float(b) for b in beta), tuple(omega_e), tuple(z), self.gamma)

    # -- what a law defines ------------------------------------------------------------------
    def fused_update(self, w, beta, e, z, gamma):  # pragma: no cover - abstract
        """New weights and column norms after one step.

        Parameters
        ----------
        w : tuple of float
            The weights now (row-major).
        beta : tuple of float
            The basis at this step.
        e, z : tuple of 3 float
            The tracking error ``omega_e`` and the PI integral ``z`` per axis.
        gamma : sequence of 3 float
            The adaptive gains in effect.

        Returns
        -------
        weights, norms : tuple of float
        """
        raise NotImplementedError

    def reference_update(self, W, beta, z, e, gamma):  # pragma: no cover - abstract
        """The update of :meth:`fused_update` as the law's equation on numpy arrays:
        ``W (n_basis, 3)`` to the weights one step later."""
        raise NotImplementedError

    def linear_equivalent(self, axis: int, gamma: float, alpha0: float) -> LinearEquivalent:
        """The BLSA linear equivalent on ``axis`` over a window with gain ``gamma`` and
        ``alpha0`` = the window mean of beta' beta (MRAC's: ``g = gamma alpha0``, no leakage)."""
        return LinearEquivalent(gamma * alpha0, 0.0)

    # -- the BLSA analysis of one axis (the metrics tuner's model) -----------------------------
    def analysis(self, axis: int) -> AxisAnalysis:
        """The BLSA margins of ``axis`` against the gain, for the tuner and the reports."""
        return AxisAnalysis(self, axis)


class AxisAnalysis:
    """Margins of one axis' linear-equivalent loop against the adaptive gain.

    The metrics tuner asks it, once per window, for the margins of the window that ended and for
    the gain that holds the target margin in the next one (the paper's §IV, for any law of the
    family). This generic form searches the gain numerically; a law with a closed form (MRAC)
    overrides :meth:`gamma_for_target`.

    Parameters
    ----------
    law : AdaptiveLaw
    axis : int
        0, 1, 2 for p, q, r.
    """

    def __init__(self, law: AdaptiveLaw, axis: int) -> None:
        self.law = law
        self.axis = int(axis)
        self.loop = law.loops[self.axis]

    def margins(self, gamma: float, alpha0: float):
        """:class:`gtm_adaptive.blsa.Margins` of the window with gain ``gamma`` and ``alpha0``."""
        from gtm_adaptive import blsa

        le = self.law.linear_equivalent(self.axis, gamma, alpha0)
        kp, ki, p12, p22 = self.loop.gains
        return blsa.loop_margins(kp, ki, le.gamma_alpha0, p12, p22, le.leakage)

    def max_phase_margin(self):
        """The largest phase margin any gain gives (the ``Gamma -> 0`` limit, the paper's Fig 4)."""
        from gtm_adaptive import blsa

        return blsa.max_phase_margin(*self.loop.gains)

    def check_target(self, target_pm_deg: float) -> None:
        """Refuse a target the loop cannot reach (:class:`~gtm_adaptive.blsa.UnreachableMarginError`
        naming the law's limit)."""
        from gtm_adaptive import blsa

        limit = self.max_phase_margin().pm_deg
        t = float(target_pm_deg)
        if not (0.0 < t <= limit):
            raise blsa.UnreachableMarginError(
                f"target phase margin {t:g} deg cannot be reached by the {self.law.name} law on "
                f"this axis: allowed 0 < target <= {limit:.2f} deg (its Gamma -> 0 limit for "
                f"k_p = {self.loop.kp:.6g}, k_i = {self.loop.ki:.6g})")

    def gamma_for_target(self, target_pm_deg: float, alpha0: float, gamma_min: float,
                         gamma_max: float) -> float:
        """The gain in ``[gamma_min, gamma_max]`` whose window margin is the target.

        The margin falls as the gain grows for every law of the family near the target; the
        search bisects ``log gamma`` on that bracket and returns a bound when the target lies
        beyond it.
        """
        def pm(g: float) -> float:
            return self.margins(g, alpha0).pm_deg - target_pm_deg

        lo, hi = float(gamma_min), float(gamma_max)
        f_lo, f_hi = pm(lo), pm(hi)
        if f_lo <= 0.0:
            return lo
        if f_hi >= 0.0:
            return hi
        a, b = math.log(lo), math.log(hi)
        for _ in range(60):
            m = 0.5 * (a + b)
            if pm(math.exp(m)) > 0.0:
                a = m
            else:
                b = m
            if b - a < 1e-10:
                break
        return math.exp(0.5 * (a + b))
