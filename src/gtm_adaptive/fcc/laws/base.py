"""What every adaptive law module shares: the check of its settings, the weights and update of
the MRAC family, and the BLSA analysis of one axis against the adaptive gain.

A law declares its scenario keys (``PARAMETERS``, the table ``[adaptation.<law>]``) as
:class:`gtm_adaptive.parameters.Key`, the one declaration type of every parameter.

A law of the MRAC family is its module's ``update`` kernel (:mod:`gtm_adaptive.jit`), the
step of its weights::

    update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state)

``W`` (n_basis, 3) is changed in place from the weights of this step to those of the next;
``beta`` (n_basis) is the basis, ``z`` and ``e`` (3) the PI integral and the tracking error
``omega_e`` of this step, ``epb`` (3) ``e' P b = P12 z + P22 omega_e`` per axis,
``u_ad`` (3) the adaptive signal ``W' beta`` of this step, ``gamma`` (3) the gains, ``dt`` the
step, ``settings`` the numbers of :meth:`AdaptiveLaw.update_settings` and ``state`` the law's
own :attr:`AdaptiveLaw.state_size` numbers (e-modification's window sums). The FCC's compiled
step calls it (then the norm clip, :func:`clip_columns`), and so does
:meth:`AdaptiveLaw.fused_update`: one source for the flight and the tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.jit import kernel
from gtm_adaptive.parameters import resolve


def setting_error(path: str, message: str) -> ScenarioError:
    """The error of a law's setting ``path`` (``adaptation.sigma.sigma``): the
    :data:`~gtm_adaptive.parameters.Fail` of the laws' settings."""
    return ScenarioError(f"{path}: {message}")


def resolve_settings(law: str, parameters, settings) -> dict:
    """A law's settings with every key filled in: the given values, checked, and the defaults of
    its ``PARAMETERS`` (:class:`~gtm_adaptive.parameters.Key`) for the keys not given (an empty
    mapping gives all the defaults).

    Raises
    ------
    ScenarioError
        For a key the law does not declare, or a value outside its range (naming
        ``adaptation.<law>.<key>``).
    """
    return resolve(parameters, settings, f"adaptation.{law}", setting_error, f"the {law} law")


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


@kernel
def adaptive_output(W, beta, u_ad):
    """``u_ad = W' beta`` (eq 7), each column's sum left to right (``u_ad`` written)."""
    n = W.shape[0]
    for j in range(3):
        acc = beta[0] * W[0, j]
        for i in range(1, n):
            acc += beta[i] * W[i, j]
        u_ad[j] = acc


@kernel
def error_projection(z, omega_e, p12, p22, epb):
    """``e' P b = P12 z + P22 omega_e`` per axis (``epb`` written), with ``e = [z, omega_e]``."""
    for j in range(3):
        epb[j] = p12[j] * z[j] + p22[j] * omega_e[j]


@kernel
def clip_columns(W, limit, norms):
    """Each weight column whose norm exceeds ``limit`` scaled back onto it (the hard clip of
    ``adaptation.weight_limit``); ``norms`` written with the columns' norms (sums left to right).
    """
    n = W.shape[0]
    for j in range(3):
        acc = 0.0
        for i in range(n):
            acc += W[i, j] * W[i, j]
        norm = math.sqrt(acc)
        if norm > limit:
            f = limit / norm
            for i in range(n):
                W[i, j] = W[i, j] * f
            norm = limit
        norms[j] = norm


class AdaptiveLaw:
    """The adaptive element of the MRAC family: weights ``W`` and ``u_ad = W' beta`` (eq 7).

    A law of the family differs from another only in how ``W`` changes over a step and in its
    linear equivalent; a subclass sets

    - :attr:`update`: its module's ``update`` kernel (the module docstring gives its signature),
      and :meth:`update_settings`, the numbers it reads, and :attr:`state_size`;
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
        The law's own scenario keys (:data:`PARAMETERS` of its module), by name; a key not given
        takes its default (:func:`resolve_settings`).

    Attributes
    ----------
    W : ndarray, shape (n_basis, 3)
        State: the weights, one column per axis; ``weights`` is it row-major as a tuple
        (``W[i, j]`` at ``3 i + j``), ``w`` a copy.
    gamma : ndarray, shape (3,)
        Parameter that the metrics tuner changes between windows.
    norm : ndarray, shape (3,)
        Output of the last update: the norm of each weight column; ``norms`` is it as a tuple.
    u_ad : ndarray, shape (3,)
        Output: the adaptive signal (rad/s^2); ``uad`` is it as a tuple.
    state : ndarray, shape (state_size,)
        State of the law's own (none but for e-modification).
    p12, p22 : ndarray, shape (3,)
        The Lyapunov entries of ``e' P b``.

    In an FCC these arrays are the FCC's own memory (they are shared, not copied).
    """

    name = ""
    #: The law's scenario keys (its module's :data:`PARAMETERS`).
    parameters: tuple = ()
    #: Numbers of the law's own state the update keeps.
    state_size = 0
    #: The per-step update: a kernel ``update(W, beta, z, e, epb, u_ad, gamma, dt, settings, state)``.
    update = None

    def __init__(self, n_basis: int, loops, gamma, dt: float, weight_limit: float,
                 settings=None) -> None:
        self.n_basis = int(n_basis)
        self.loops = loops
        self.gamma = np.array(gamma, dtype=float)
        self.dt = float(dt)
        self.weight_limit = float(weight_limit)
        self.settings = resolve_settings(self.name, self.parameters, settings)
        self.p12 = np.array(loops.column("p12"))
        self.p22 = np.array(loops.column("p22"))
        self.W = np.zeros((self.n_basis, 3))
        self.norm = np.zeros(3)
        self.u_ad = np.zeros(3)
        self.state = np.zeros(self.state_size)
        self.configure()
        self.update_vector = np.array(self.update_settings(), dtype=float)
        self.reset()

    def configure(self) -> None:
        """Derive the law's own constants from :attr:`settings` (called once, before
        :meth:`update_settings`)."""

    def update_settings(self) -> tuple[float, ...]:
        """The numbers the update kernel reads as ``settings`` (default: the law's scenario
        keys in the order of :data:`PARAMETERS`)."""
        return tuple(self.settings[p.name] for p in self.parameters)

    @property
    def weights(self) -> tuple[float, ...]:
        return tuple(self.W.ravel().tolist())

    @property
    def w(self) -> np.ndarray:
        return self.W.copy()

    @property
    def norms(self) -> tuple[float, float, float]:
        return tuple(self.norm.tolist())

    @property
    def uad(self) -> tuple[float, float, float]:
        return tuple(self.u_ad.tolist())

    def reset(self) -> None:
        """Weights (and the law's own state) to zero."""
        self.W[:] = 0.0
        self.norm[:] = 0.0
        self.u_ad[:] = 0.0
        self.state[:] = 0.0

    def output(self, beta) -> tuple[float, float, float]:
        """``u_ad = W' beta`` for the current step."""
        adaptive_output(self.W, np.asarray(beta, dtype=float), self.u_ad)
        return self.uad

    def advance(self, beta, z, omega_e) -> None:
        """Move the weights over the step (:meth:`fused_update` on the law's own weights)."""
        w, norms = self.fused_update(self.weights, beta, omega_e, z, self.gamma)
        self.W[:] = np.reshape(w, self.W.shape)
        self.norm[:] = norms

    def fused_update(self, w, beta, e, z, gamma):
        """New weights and column norms after one step: the law's :attr:`update` kernel, then
        the norm clip (the law's own state, if any, advances too).

        Parameters
        ----------
        w : sequence of float
            The weights now (row-major).
        beta : sequence of float
            The basis at this step.
        e, z : sequence of 3 float
            The tracking error ``omega_e`` and the PI integral ``z`` per axis.
        gamma : sequence of 3 float
            The adaptive gains in effect.

        Returns
        -------
        weights, norms : tuple of float
        """
        W = np.array(w, dtype=float).reshape(self.n_basis, 3)
        beta = np.asarray(beta, dtype=float)
        epb, u_ad, norms = np.zeros(3), np.zeros(3), np.zeros(3)
        z = np.asarray(z, dtype=float)
        e = np.asarray(e, dtype=float)
        error_projection(z, e, self.p12, self.p22, epb)
        adaptive_output(W, beta, u_ad)
        self.update(W, beta, z, e, epb, u_ad, np.asarray(gamma, dtype=float), self.dt,
                    self.update_vector, self.state)
        clip_columns(W, self.weight_limit, norms)
        return tuple(W.ravel().tolist()), tuple(norms.tolist())

    def linear_equivalent(self, axis: int, gamma: float, alpha0: float) -> LinearEquivalent:
        """The BLSA linear equivalent on ``axis`` over a window with gain ``gamma`` and
        ``alpha0`` = the window mean of beta' beta (MRAC's: ``g = gamma alpha0``, no leakage)."""
        return LinearEquivalent(gamma * alpha0, 0.0)

    #: The stability condition of the law's stepped update, as its module states it.
    STEPPED_LIMIT = "none: the update has no leakage of its own (the margin target bounds Gamma)"

    def stepped_limit(self, axis: int, alpha0: float) -> float:
        """The largest gain at which the law's stepped (forward-Euler) update on ``axis`` is
        still stable at the FCC rate (inf when the update has no such limit).

        Over a step the leakage ``lambda`` of the linear equivalent multiplies ``u_ad`` (and the
        weights along it) by ``1 - dt lambda``, which decays only while ``dt lambda < 2``. The
        leakage of every law of the family is proportional to the gain, so the limit is
        ``Gamma < 2 / (dt lambda(Gamma = 1))`` (:data:`STEPPED_LIMIT` states it per law)."""
        per_gain = self.linear_equivalent(axis, 1.0, alpha0).leakage
        return 2.0 / (self.dt * per_gain) if per_gain > 0.0 else math.inf

    # -- the BLSA analysis of one axis (the metrics tuner's model) -----------------------------
    def analysis(self, axis: int) -> AxisAnalysis:
        """The BLSA margins of ``axis`` against the gain, for the tuner and the reports."""
        return AxisAnalysis(self, axis)


class AxisAnalysis:
    """Margins of one axis' linear-equivalent loop against the adaptive gain.

    The metrics tuner asks it, once per window, for the margins of the window that ended and for
    the gain that holds the target margin in the next one (the paper's §IV, for any law of the
    family), then tells it the window is over (:meth:`end_window`). This generic form takes the
    law's :meth:`AdaptiveLaw.linear_equivalent` into :func:`gtm_adaptive.blsa.loop_margins` and
    searches the gain numerically (:meth:`gamma_for_target`); a law with a closed form (MRAC)
    overrides it.

    Parameters
    ----------
    law : AdaptiveLaw
    axis : int
        0, 1, 2 for p, q, r.
    """

    #: Grid points per decade of the gain in the scan of :meth:`gamma_for_target`.
    SCAN_PER_DECADE = 16
    #: The share of the stepped update's stability limit (:meth:`AdaptiveLaw.stepped_limit`)
    #: that the tuner may use: at the limit itself the stepped leakage flips the sign of
    #: ``u_ad`` every step without decaying; at half of it (``dt lambda <= 1``) it decays
    #: without flipping.
    LIMIT_SHARE = 0.5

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

    def metric(self, gamma: float, alpha0: float) -> float:
        """The margin the target is a bound on (deg): the phase margin of :meth:`margins`."""
        return self.margins(gamma, alpha0).pm_deg

    def target_value(self, target_pm_deg: float) -> float:
        """The bound on :meth:`metric` that a target phase margin means (the margin itself)."""
        return float(target_pm_deg)

    def metric_function(self, alpha0: float):
        """``metric(·, alpha0)`` as a function of the gain alone, for the search of
        :meth:`gamma_for_target`, which calls it some hundred times a window: the same numbers
        as :meth:`metric`, bit for bit, without checking the loop's constants again at every
        call, and with the leaky loop's closed form compiled when the process runs compiled
        kernels (:func:`gtm_adaptive.jit.in_use`). An analysis that overrides :meth:`metric`
        or :meth:`margins` gets its own :meth:`metric` unless it overrides this too."""
        cls = type(self)
        if cls.metric is not AxisAnalysis.metric or cls.margins is not AxisAnalysis.margins:
            return lambda g: self.metric(g, alpha0)
        from gtm_adaptive import jit
        from gtm_adaptive.blsa import loops

        kp, ki, p12, p22 = loops._check_loop(*self.loop.gains)
        equivalent, axis = self.law.linear_equivalent, self.axis
        ideal = loops._ideal
        leaky = jit.compiled(loops._leaky) if jit.in_use() else loops._leaky

        def metric(g: float) -> float:
            le = equivalent(axis, g, alpha0)
            ga, lam = le.gamma_alpha0, le.leakage
            if not (0.0 <= ga < math.inf and 0.0 <= lam < math.inf):
                return self.metric(g, alpha0)  # what loop_margins says of it (it refuses it)
            ga, lam = float(ga), float(lam)
            return (ideal(kp, ki, ga, p12, p22) if lam == 0.0
                    else leaky(kp, ki, ga, p12, p22, lam))[0]

        return metric

    def end_window(self) -> None:
        """Called by the tuner after each window's analysis (a law that accumulates window
        statistics of its own resets them here)."""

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

    def gamma_limit(self, alpha0: float) -> float:
        """The largest gain the tuner gives (:data:`LIMIT_SHARE` of the law's stepped limit;
        inf for a law without one)."""
        limit = getattr(self.law, "stepped_limit", None)
        if limit is None:
            return math.inf
        return self.LIMIT_SHARE * limit(self.axis, alpha0)

    def limit_text(self, alpha0: float) -> str:
        """The stepped limit in words, for the messages that refuse a target."""
        lim = self.gamma_limit(alpha0)
        return (f"the {self.law.name} law's stepped update is stable only for "
                f"{self.law.STEPPED_LIMIT} (Gamma < {lim / self.LIMIT_SHARE:.4g} here); the tuner "
                f"keeps Gamma <= {lim:.4g}, {self.LIMIT_SHARE:g} of it")

    def gamma_for_target(self, target_pm_deg: float, alpha0: float, gamma_min: float,
                         gamma_max: float) -> float:
        """The gain that holds the target margin, on the branch that keeps the delay margin,
        within ``[gamma_min, gamma_max]`` and never above :meth:`gamma_limit`.

        With a leakage the margin need not fall monotonically with the gain: it falls from the
        ``Gamma -> 0`` limit (the *falling branch*, on which the delay margin falls with it, as
        for MRAC), may reach a minimum and rise again towards the high-gain limit of the leaky
        loop (the *rising branch*, whose phase margin recovers while the crossover frequency
        keeps rising, so that its delay margin does not follow). The gains from ``gamma_min`` to
        ``gamma_max`` are scanned (:data:`SCAN_PER_DECADE` points a
        decade of ``log gamma``, the scan of :meth:`_branch_gain`); the answer, at most
        :meth:`gamma_limit` (which on the falling branch still meets the target), is

        - on the falling branch, the largest gain that meets the target: where the margin
          crosses it (bisected on ``log gamma``), or, when the margin's minimum still meets it
          (the target holds for every gain), the gain of that minimum; a margin that falls
          and meets the target all the way to ``gamma_max`` gives ``gamma_max``;
        - for a target that only the rising branch reaches (above the ``Gamma -> 0`` limit),
          the smallest gain there that meets it;
        - a target met by no gain of the scan: the scanned gain with the largest margin.

        A target that no gain up to the limit meets is refused before the flight (the scenario
        check, :func:`gtm_adaptive.scenario.tables._check_reachable`, names the limit).
        """
        limit = self.gamma_limit(alpha0)
        return min(self._branch_gain(target_pm_deg, alpha0, gamma_min, gamma_max), limit)

    def _branch_gain(self, target_pm_deg, alpha0, gamma_min, gamma_max) -> float:
        """:meth:`gamma_for_target` before the stepped limit: the scan of
        ``[gamma_min, gamma_max]``."""
        lo, hi = float(gamma_min), float(gamma_max)
        target = self.target_value(target_pm_deg)
        metric = self.metric_function(alpha0)

        def f(g: float) -> float:
            return metric(g) - target

        if hi <= lo:
            return lo
        n = max(2, math.ceil(self.SCAN_PER_DECADE * math.log10(hi / lo)) + 1)
        step = math.log(hi / lo) / (n - 1)
        grid = [lo * math.exp(step * i) for i in range(n - 1)] + [hi]
        values = [f(grid[0])]
        for i in range(1, n):
            v = f(grid[i])
            values.append(v)
            if values[0] >= 0.0:  # on the falling branch from the start
                if v < 0.0:
                    return self._bisect(f, grid[i - 1], grid[i])
                if v > values[i - 1]:  # past the margin's minimum: the falling branch ended
                    return self._minimum(f, grid[max(0, i - 2)], grid[i])
            elif v >= 0.0:  # the rising branch reaches the target
                return self._bisect(f, grid[i], grid[i - 1])
        if values[0] >= 0.0:
            return hi
        return grid[max(range(n), key=values.__getitem__)]

    @staticmethod
    def _minimum(f, a: float, b: float) -> float:
        """The gain in ``[a, b]`` where ``f`` is smallest (golden section on ``log gamma``)."""
        x0, x1 = math.log(a), math.log(b)
        r = (math.sqrt(5.0) - 1.0) / 2.0
        c, d = x1 - r * (x1 - x0), x0 + r * (x1 - x0)
        fc, fd = f(math.exp(c)), f(math.exp(d))
        for _ in range(60):
            if abs(x1 - x0) < 1e-9:
                break
            if fc <= fd:
                x1, d, fd = d, c, fc
                c = x1 - r * (x1 - x0)
                fc = f(math.exp(c))
            else:
                x0, c, fc = c, d, fd
                d = x0 + r * (x1 - x0)
                fd = f(math.exp(d))
        return math.exp(0.5 * (x0 + x1))

    @staticmethod
    def _bisect(f, good: float, bad: float) -> float:
        """The gain where ``f`` changes sign between ``good`` (f >= 0) and ``bad`` (f < 0), on
        ``log gamma`` (either may be the larger); returns the side where ``f >= 0``."""
        a, b = math.log(good), math.log(bad)
        for _ in range(80):
            if abs(b - a) < 1e-12:
                break
            m = 0.5 * (a + b)
            if f(math.exp(m)) >= 0.0:
                a = m
            else:
                b = m
        return math.exp(a)
