"""Bounded linear stability analysis (BLSA) of the adaptive loop: margins of one axis.

The paper (§II-IV) bounds the adaptive law of one axis over a time window by a linear law,
``d(u_ad)/dt = -Gamma alpha0 b' P e`` (eq 27), where ``alpha0`` is the window mean of
``beta' beta`` (eq 26), ``e = [int omega_e, omega_e]`` and ``P`` solves the Lyapunov equation
of the PI error dynamics. With that bound the loop from the tracking error ``omega_e`` to the
rate ``omega`` is a linear transfer function and has classical margins.

Ideal open loop (eq 30), perfect model matching, ``g = Gamma alpha0``::

    G*(s) = (k_p s^2 + (k_i + g P22) s + g P12) / s^3

Only the product ``g = Gamma alpha0`` enters. At ``s = j w`` the numerator is
``N = (g P12 - k_p w^2) + j (k_i + g P22) w`` and ``(j w)^3 = -j w^3``, so

* phase margin (eq 31):  ``phi_m = atan2(k_p w_g^2 - g P12, (k_i + g P22) w_g)``, which is
  eq 31's ``arctan(...) - pi/2`` taken on the correct branch;
* gain crossover (eq 32): ``(g P12 - k_p w_g^2)^2 + (k_i + g P22)^2 w_g^2 = w_g^6``.

Eq 32 as printed has ``w^4 + w^6`` under the root, i.e. ``|(j w)^2 (j w + 1)|^2``; that does not
match eq 30, whose denominator gives ``|(j w)^3|^2 = w^6``. This module follows eq 30 (which
reproduces the paper's own figures). Eq 32 is a cubic in ``x = w_g^2`` and is solved in closed
form, so :func:`ideal_margins` costs a few microseconds.

Time-delay margin estimate: ``TDM = phi_m / w_g`` (``phi_m`` in radians).

Solving for a target margin. Eliminating ``g`` between eqs 31 and 32 for a given
``phi = phi_m``: the magnitude condition with the phase condition reads
``(k_i + g P22) w = w^3 cos(phi)``, i.e. ``g = (w^2 cos(phi) - k_i) / P22``, and substituting it
into eq 31 leaves the cubic in ``w``::

    f(w) = P22 sin(phi) w^3 + (P12 cos(phi) - P22 k_p) w^2 - k_i P12 = 0

which, for ``0 < phi < 90 deg``, has exactly one positive root (one sign change, Descartes).
So each target phase margin belongs to exactly one pair ``(w_g, g)``; ``g >= 0`` requires
``w_g >= sqrt(k_i / cos(phi))``. The root is found by Brent's method (scipy's ``brentq``) on
the bracket
``[sqrt(k_i / cos phi), 2 max(1, (|P12 cos phi - P22 k_p| + k_i P12) / (P22 sin phi))]``, where
``f`` is negative at the left end exactly when the target is reachable and provably positive at
the right end. The margin at ``g = 0`` (eq 30 with ``Gamma alpha0 -> 0``, i.e.
``G* = (k_p s + k_i) / s^2``) is the largest reachable one (the paper's Fig 4 limit): as the
unique ``g(phi)`` is continuous, vanishes only at that margin and grows without bound as
``phi -> 0``, ``g > 0`` exactly for targets below the limit. Whenever ``G*`` has a single gain
crossover for every ``g >= 0`` (always true with ``Q = q I`` and ``k_p^2 < 2 k_i (1 + k_i)``,
e.g. every ``zeta = 1/sqrt(2)`` design; see :func:`single_crossover`), ``g -> phi_m(g)`` is the
inverse of that continuous bijection and so decreases strictly from the limit to 0.

Off-nominal open loop (eq 29) uses the damaged aircraft's own linearization; see
:func:`offnominal_open_loop` for the one-axis derivation.

==============  ================================================================================
``loops``       gains, the Lyapunov matrix, the ideal (eq 30) and leaky loops, the gain for a
                target, tables and curves
``l1``          the L1 element's loop through its filter
``offnominal``  the off-nominal loop (eq 29), python-control's margins of a loop (cross-check)
==============  ================================================================================
"""

from gtm_adaptive.blsa.l1 import l1_margins, l1_open_loop
from gtm_adaptive.blsa.loops import (
    BLSAError,
    Margins,
    UnreachableMarginError,
    gamma_alpha0_on_phase_curve,
    gamma_alpha0_on_unit_gain_curve,
    ideal_margins,
    ideal_open_loop,
    loop_margins,
    loop_open_loop,
    lyapunov_p,
    margins_table,
    max_phase_margin,
    pi_gains,
    single_crossover,
    solve_gamma_alpha0,
)

# the helpers the FCC's laws and tuner share with the analysis
from gtm_adaptive.blsa.loops import _ideal_margins as _ideal_margins
from gtm_adaptive.blsa.loops import _positive as _positive
from gtm_adaptive.blsa.offnominal import (
    crosscheck_with_control,
    offnominal_margins,
    offnominal_open_loop,
)

__all__ = ["BLSAError", "Margins", "UnreachableMarginError", "crosscheck_with_control", "gamma_alpha0_on_phase_curve", "gamma_alpha0_on_unit_gain_curve", "ideal_margins", "ideal_open_loop", "l1_margins", "l1_open_loop", "loop_margins", "loop_open_loop", "lyapunov_p", "margins_table", "max_phase_margin", "offnominal_margins", "offnominal_open_loop", "pi_gains", "single_crossover", "solve_gamma_alpha0"]

# The package's names are its own: documented and cross-referenced as gtm_adaptive.blsa.<name>
# (the modules under it are how the code is split, not what a caller names), and pickled by
# that path, which the package provides.
for _name in __all__:
    _obj = globals()[_name]
    if getattr(_obj, "__module__", "").startswith(__name__ + "."):
        _obj.__module__ = __name__
del _name, _obj
