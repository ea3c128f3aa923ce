"""The modes of a linear model: eigenvalues, what each is made of, and the classical names.

A mode is an eigenvalue of ``A`` (one of each complex pair, the one with a positive imaginary
part) with its natural frequency and damping ratio, or its time constant, and its time to half
(or double) amplitude. What it is made of is told by its *participation factors*
``p_k = |w_k v_k| / sum_j |w_j v_j|``, with ``v`` its right eigenvector and ``w`` the matching row
of ``V^-1`` (its left eigenvector scaled so that ``w v = 1``): the share of state ``k`` in the
mode and of the mode in state ``k``, which, unlike the eigenvector itself, does not depend on
the states' units (Pérez-Arriaga, Verghese and Schweppe, IEEE Trans. PAS-101, 1982).

The classical names are given by those shares, not guessed from the eigenvalue (:func:`identify`):

=============== ================= =========================== ============
mode            axis              the states that make it      kind
=============== ================= =========================== ============
short period    longitudinal      alpha, q                    oscillatory
phugoid         longitudinal      Vt, theta                   oscillatory
Dutch roll      lateral           beta, r                     oscillatory
roll subsidence lateral           p                           real
spiral          lateral           phi, r                      any
=============== ================= =========================== ============

Each name goes to the mode of its kind with the largest share of those states, if that share
is at least :data:`MIN_SHARE`. An oscillatory mode whose pair has split into two real roots (the
Dutch roll of an aircraft without a fin: N_beta < 0) is the two real modes with the largest
shares. A named mode whose share of its own axis is below :data:`PURE_SHARE` is *coupled* (the
damage has mixed the axes), one whose share of its own states is below :data:`CLEAR_SHARE` is
*mixed* (its axis' modes have merged, as the lateral ones of the finless aircraft do at high
altitude): either is shown by the states that dominate it rather than by its name alone. Every
mode not named is listed with its dominant states too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: A name needs at least this share of its states in the mode.
MIN_SHARE = 0.3
#: A named mode with less than this share in its own axis is shown as coupled.
PURE_SHARE = 0.9
#: A named mode with less than this share of its own states is shown as mixed.
CLEAR_SHARE = 0.6
#: An eigenvalue smaller than this (1/s) is neutral (the heading): no mode to name.
NEUTRAL = 1e-5
#: The imaginary part (rad/s) above which an eigenvalue is oscillatory.
OSCILLATORY = 1e-7

LONGITUDINAL = ("vt_fps", "alpha_rad", "theta_rad", "q_rad_s", "altitude_ft")
LATERAL = ("beta_rad", "phi_rad", "p_rad_s", "psi_rad", "r_rad_s")

#: How each classical mode is recognised: its axis, its states and its kind.
SIGNATURES = {
    "short_period": ("longitudinal", ("alpha_rad", "q_rad_s"), "oscillatory"),
    "phugoid": ("longitudinal", ("vt_fps", "theta_rad"), "oscillatory"),
    "dutch_roll": ("lateral", ("beta_rad", "r_rad_s"), "oscillatory"),
    "roll": ("lateral", ("p_rad_s",), "real"),
    "spiral": ("lateral", ("phi_rad", "r_rad_s"), "any"),
}
NAMES = tuple(SIGNATURES)
TITLES = {"short_period": "short period", "phugoid": "phugoid", "dutch_roll": "Dutch roll",
          "roll": "roll subsidence", "spiral": "spiral"}
#: Short names of the states, for listings.
SYMBOLS = {"vt_fps": "Vt", "alpha_rad": "α", "theta_rad": "θ", "q_rad_s": "q",
           "altitude_ft": "h", "beta_rad": "β", "phi_rad": "φ", "p_rad_s": "p",
           "psi_rad": "ψ", "r_rad_s": "r"}


def _times(sigma: float) -> tuple[float, float]:
    """(time to half, time to double) amplitude of a real part ``sigma`` (s; nan if n/a)."""
    if sigma < 0:
        return math.log(2.0) / -sigma, math.nan
    if sigma > 0:
        return math.nan, math.log(2.0) / sigma
    return math.nan, math.nan


@dataclass(frozen=True, eq=False)
class Mode:
    """One eigenvalue of the model (of a complex pair, the one with ``imag > 0``).

    Attributes
    ----------
    eigenvalue : complex
        1/s.
    participation : dict
        State name -> participation factor (the shares sum to 1).
    vector : numpy.ndarray
        The right eigenvector, in the model's state order.
    states : tuple of str
        The model's state names.
    """

    eigenvalue: complex
    participation: dict[str, float]
    vector: np.ndarray = field(repr=False)
    states: tuple[str, ...] = field(repr=False)

    @property
    def oscillatory(self) -> bool:
        return abs(self.eigenvalue.imag) > OSCILLATORY

    @property
    def neutral(self) -> bool:
        return abs(self.eigenvalue) < NEUTRAL

    @property
    def sigma(self) -> float:
        """Real part, 1/s."""
        return float(self.eigenvalue.real)

    @property
    def wn_rad_s(self) -> float:
        """Natural frequency ``|lambda|`` (rad/s)."""
        return float(abs(self.eigenvalue))

    @property
    def zeta(self) -> float:
        """Damping ratio ``-Re(lambda)/|lambda|`` (for a real root: 1 stable, -1 unstable)."""
        wn = self.wn_rad_s
        return -self.sigma / wn if wn > 0 else math.nan

    @property
    def period_s(self) -> float:
        """Period of an oscillatory mode (s; nan for a real one)."""
        return 2 * math.pi / abs(self.eigenvalue.imag) if self.oscillatory else math.nan

    @property
    def tau_s(self) -> float:
        """Time constant -1/lambda of a stable real mode (s; nan otherwise)."""
        return -1.0 / self.sigma if (not self.oscillatory and self.sigma < 0) else math.nan

    @property
    def t_half_s(self) -> float:
        return _times(self.sigma)[0]

    @property
    def t_double_s(self) -> float:
        return _times(self.sigma)[1]

    def share(self, states) -> float:
        """The mode's share in ``states``."""
        return float(sum(self.participation.get(s, 0.0) for s in states))

    def dominant(self, min_share: float = 0.1, most: int = 4) -> list[tuple[str, float]]:
        """The states with at least ``min_share`` (at most ``most``), largest first."""
        ranked = sorted(self.participation.items(), key=lambda kv: -kv[1])
        return [(s, v) for s, v in ranked[:most] if v >= min_share] or ranked[:1]

    def dominant_text(self, min_share: float = 0.1) -> str:
        """``α 50 %, q 50 %``."""
        return ", ".join(f"{SYMBOLS.get(s, s)} {100 * v:.0f} %"
                         for s, v in self.dominant(min_share))

    def amplitude_ratio(self, num: str, den: str) -> float:
        """``|v_num / v_den|`` of the right eigenvector (rad/rad for angles: ``|phi/beta|``)."""
        i, j = self.states.index(num), self.states.index(den)
        d = abs(self.vector[j])
        return float(abs(self.vector[i]) / d) if d > 0 else math.inf

    def as_dict(self) -> dict[str, object]:
        return {"eigenvalue": [self.sigma, float(self.eigenvalue.imag)],
                "oscillatory": self.oscillatory, "wn_rad_s": self.wn_rad_s, "zeta": self.zeta,
                "period_s": self.period_s, "tau_s": self.tau_s, "t_half_s": self.t_half_s,
                "t_double_s": self.t_double_s,
                "longitudinal_share": self.share(LONGITUDINAL),
                "dominant": {s: v for s, v in self.dominant()},
                "participation": dict(self.participation)}


def modes_of(A: np.ndarray, states) -> list[Mode]:
    """The modes of ``A``, fastest first (one per complex pair).

    Parameters
    ----------
    A : numpy.ndarray
        (n, n) system matrix.
    states : sequence of str
        The names of its states.

    Returns
    -------
    list of Mode
    """
    A = np.asarray(A, dtype=float)
    states = tuple(states)
    lam, V = np.linalg.eig(A)
    W = np.linalg.inv(V)
    out = []
    for i, l in enumerate(lam):
        if l.imag < -OSCILLATORY:
            continue
        p = np.abs(W[i, :] * V[:, i])
        total = p.sum()
        p = p / total if total > 0 else p
        out.append(Mode(complex(l.real, l.imag if abs(l.imag) > OSCILLATORY else 0.0),
                        {s: float(v) for s, v in zip(states, p)}, V[:, i].copy(), states))
    out.sort(key=lambda m: -abs(m.eigenvalue))
    return out


@dataclass(frozen=True)
class Named:
    """A classical mode found in a model's modes.

    Attributes
    ----------
    name : str
        One of :data:`NAMES`.
    modes : tuple of Mode
        The mode, or for an oscillatory mode split into two real roots, those two.
    score : float
        The share of the signature's states (the smaller of the two for a split pair).
    axis_share : float
        The share of its own axis' states.
    """

    name: str
    modes: tuple[Mode, ...]
    score: float
    axis_share: float

    @property
    def title(self) -> str:
        return TITLES[self.name]

    @property
    def coupled(self) -> bool:
        """Its share of its own axis is below :data:`PURE_SHARE`."""
        return self.axis_share < PURE_SHARE

    @property
    def mixed(self) -> bool:
        """Its share of its own states is below :data:`CLEAR_SHARE`."""
        return self.score < CLEAR_SHARE

    @property
    def clear(self) -> bool:
        """Neither coupled nor mixed: the name alone says what the mode is."""
        return not (self.coupled or self.mixed)

    @property
    def split(self) -> bool:
        """An oscillatory mode found as two real roots."""
        return len(self.modes) == 2

    @property
    def oscillatory(self) -> bool:
        return self.modes[0].oscillatory

    @property
    def stable(self) -> bool:
        return all(m.sigma < 0 for m in self.modes)

    @property
    def wn_rad_s(self) -> float:
        """Natural frequency; for a split pair sqrt(l1 l2) (nan when one root is divergent)."""
        if self.split:
            prod = self.modes[0].sigma * self.modes[1].sigma
            return math.sqrt(prod) if prod > 0 else math.nan
        return self.modes[0].wn_rad_s

    @property
    def zeta(self) -> float:
        """Damping ratio; for a split pair -(l1 + l2) / (2 sqrt(l1 l2)) (nan when divergent)."""
        if self.split:
            wn = self.wn_rad_s
            s = self.modes[0].sigma + self.modes[1].sigma
            return -s / (2 * wn) if wn > 0 else math.nan
        return self.modes[0].zeta

    @property
    def sigma(self) -> float:
        """Largest real part (1/s): what decides its stability."""
        return max(m.sigma for m in self.modes)

    @property
    def tau_s(self) -> float:
        return self.modes[0].tau_s if not self.split else math.nan

    @property
    def t_half_s(self) -> float:
        return _times(self.sigma)[0]

    @property
    def t_double_s(self) -> float:
        return _times(self.sigma)[1]

    def dominant_text(self) -> str:
        return "; ".join(m.dominant_text() for m in self.modes)

    def as_dict(self) -> dict[str, object]:
        return {"name": self.name, "title": self.title, "split": self.split,
                "coupled": self.coupled, "mixed": self.mixed, "stable": self.stable, "score": self.score,
                "axis_share": self.axis_share, "wn_rad_s": self.wn_rad_s, "zeta": self.zeta,
                "sigma": self.sigma, "tau_s": self.tau_s, "t_half_s": self.t_half_s,
                "t_double_s": self.t_double_s,
                "eigenvalues": [[m.sigma, float(m.eigenvalue.imag)] for m in self.modes],
                "dominant": [{s: v for s, v in m.dominant()} for m in self.modes]}


def identify(modes: list[Mode], names=NAMES) -> tuple[dict[str, Named], list[Mode]]:
    """Name the classical modes among ``modes`` (see the module text).

    Parameters
    ----------
    modes : list of Mode
    names : sequence of str
        The names to look for, in the order they take their mode (default :data:`NAMES`).

    Returns
    -------
    named : dict
        Name -> :class:`Named`, for the names found.
    others : list of Mode
        The modes no name took (the neutral heading among them).
    """
    free = [m for m in modes if not m.neutral]
    named: dict[str, Named] = {}
    for name in names:
        axis, sig, kind = SIGNATURES[name]
        axis_states = LONGITUDINAL if axis == "longitudinal" else LATERAL
        cands = [m for m in free if kind == "any" or m.oscillatory == (kind == "oscillatory")]
        best = max(cands, key=lambda m: m.share(sig), default=None)
        if best is not None and best.share(sig) >= MIN_SHARE:
            named[name] = Named(name, (best,), best.share(sig), best.share(axis_states))
            free.remove(best)
            continue
        if kind == "oscillatory":
            reals = sorted((m for m in free if not m.oscillatory), key=lambda m: -m.share(sig))
            if len(reals) >= 2 and reals[1].share(sig) >= MIN_SHARE:
                pair = tuple(sorted(reals[:2], key=lambda m: -m.sigma))
                named[name] = Named(name, pair, min(m.share(sig) for m in pair),
                                    min(m.share(axis_states) for m in pair))
                for m in pair:
                    free.remove(m)
    others = [m for m in modes if all(m is not x for n in named.values() for x in n.modes)]
    return named, others
