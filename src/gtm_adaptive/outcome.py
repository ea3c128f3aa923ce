"""How a flight ends, and whether it was stable: departure limits, status, stability criterion.

The closed loop (:mod:`gtm_adaptive.flight`) checks the departure limits every step and ends
with a :class:`FlightStatus`; the delay-margin search (:mod:`gtm_adaptive.delay_margin`) and the
reports judge a flight with :func:`judge`. Both use this module and neither imports the other.

Stability criterion (:data:`CRITERION`, stated in every output of the delay-margin search). The
tracking error's envelope is the RMS of the rate tracking error (p, q, r together, deg/s) over
each :data:`WINDOW_S` window; below :data:`FLOOR_DPS` (numerical dust, far below any sensor) it
counts as that floor. Over the tail (the last half of the flight flown so far) a least-squares
line through the log of the envelope gives its growth rate ``b`` (1/s) and the half-width ``c``
of its 95 % interval (:data:`Z` standard errors). A rate within :data:`FLAT_PER_S` of zero
(doubling or halving more slowly than once a minute) is flat. The excess amplitude ``A`` is the
RMS of the oscillation over the last :data:`AMPLITUDE_S` seconds (the error less its mean over
them: a steady offset is no oscillation) above the reference's over the same seconds
(``sqrt(max(rms^2 - rms_ref^2, 0))``); in still air the reference is zero. The verdict, each
with its reason:

- ``departed``: the flight left the scenario's ``[limits]`` or stopped being finite;
- ``growing``: ``b - c > FLAT_PER_S``: the envelope grows, at ``b`` per second;
- ``settled`` (the only stable verdict): ``b + c < FLAT_PER_S`` (it is not growing) and
  ``A`` below the settled bound: :data:`SETTLED_DPS` in still air, and in disturbed air the
  larger of that and the reference's own RMS (the delay adds less than the disturbance itself);
- ``limit cycle``: the whole interval within ``+-FLAT_PER_S`` (flat) and ``A`` above that
  bound: a sustained oscillation of RMS ``A``;
- ``undecided``: anything else: a transient still decaying from above the bound, a rate that the
  tail cannot tell from zero, or a flight shorter than :data:`MIN_TAIL_S` of tail. An undecided
  flight is flown on (:func:`gtm_adaptive.delay_margin.fly_judged`, every :data:`EXTEND_S`) up to
  :data:`CAP_S`; undecided at the cap is its answer, and it is not stable.

In disturbed air (sensor noise, turbulence) the reference is the same scenario with the same
seed (every random draw the same) and no added delay: the disturbance's own error is then never
called instability, and an oscillation that grows out of it is still growth. This is the
distinction of the paper's Fig 13: within the tolerated delay the tracking error settles after
the doublet; beyond it the error grows, or locks into a sustained oscillation, until the aircraft
departs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gtm_adaptive.flightdata import FCC
from gtm_adaptive.jit import kernel
from gtm_adaptive.stats import finite_median

#: Window of one envelope sample (s).
WINDOW_S = 1.0
#: Envelope values below this count as this (deg/s): integration dust, not a signal.
FLOOR_DPS = 1.0e-3
#: Growth rates within this of zero are flat (1/s): doubling or halving slower than once a minute.
FLAT_PER_S = math.log(2.0) / 60.0
#: Standard errors of the growth rate's interval (about 95 %).
Z = 2.0
#: Length of the tail over which the excess amplitude is taken (s).
AMPLITUDE_S = 5.0
#: Excess RMS below which a flight that does not grow has settled, in still air (deg/s).
SETTLED_DPS = 0.05
#: Shortest tail the fit takes (s); a shorter flight is undecided.
MIN_TAIL_S = 8.0
#: Flying on: an undecided flight is extended by this much at a time (s) ...
EXTEND_S = 10.0
#: ... up to this length (s); a flight longer than this is judged at its own end.
CAP_S = 120.0

#: The criterion in words, as every delay-margin result and the documentation state it.
CRITERION = (f"stable = settled: no departure, the growth rate of the RMS tracking error's "
             f"envelope ({WINDOW_S:g} s windows, fit over the last half of the flight, 95 % "
             f"interval) below {FLAT_PER_S:.4f}/s (doubling slower than once a minute), and its "
             f"RMS over the last {AMPLITUDE_S:g} s at most {SETTLED_DPS:g} deg/s above the same "
             f"seed's flight without added delay (in disturbed air: or at most that flight's "
             f"own); otherwise growing, limit cycle, or undecided (flown on every "
             f"{EXTEND_S:g} s up to {CAP_S:g} s)")

ERRORS = slice(FCC.index("err_p_rad_s"), FCC.index("err_r_rad_s") + 1)

#: The verdicts (:attr:`Verdict.kind`).
KINDS = ("departed", "growing", "settled", "limit cycle", "undecided")


@dataclass
class FlightStatus:
    """How a flight ended."""

    status: str = "running"  # running | completed | departed | interrupted
    t_end_s: float = 0.0
    reason: str = ""
    steps: int = 0

    def as_dict(self) -> dict:
        return {"status": self.status, "t_end_s": self.t_end_s, "reason": self.reason,
                "steps": self.steps}


@dataclass
class Limits:
    """Departure bounds in radians (from the scenario's ``[limits]`` in degrees)."""

    max_rate: float
    max_bank: float
    max_pitch: float
    max_alpha: float
    min_alpha: float
    max_beta: float
    min_altitude_ft: float

    @classmethod
    def from_scenario(cls, lim) -> Limits:
        return cls(lim.max_rate_rad_s, lim.max_bank_rad, lim.max_pitch_rad, lim.max_alpha_rad,
                   lim.min_alpha_rad, lim.max_beta_rad, lim.min_altitude_ft)

    @property
    def vector(self) -> np.ndarray:
        """The bounds in the order :func:`limits_exceeded` reads them."""
        return np.array([self.max_rate, self.max_bank, self.max_pitch, self.max_alpha,
                         self.min_alpha, self.max_beta, self.min_altitude_ft])

    def exceeded(self, v) -> bool:
        """Whether the aircraft row ``v`` (a sequence of floats) is outside the bounds or not
        finite; the fast test of every step (:func:`limits_exceeded`; :meth:`check` gives the
        reason)."""
        return bool(limits_exceeded(np.asarray(v, dtype=float), self.vector))

    def check(self, row) -> str:
        """Reason for departure, or ``""`` while inside the bounds."""
        p, q, r, alpha, beta, phi, theta = (float(x) for x in row[0:7])
        alt = float(row[9])
        if not all(map(math.isfinite, (p, q, r, alpha, beta, phi, theta, alt))):
            return "non-finite state"
        m = self.max_rate
        if abs(p) > m or abs(q) > m or abs(r) > m:
            return (f"body rate beyond {math.degrees(m):.0f} deg/s (p, q, r = "
                    f"{math.degrees(p):.1f}, {math.degrees(q):.1f}, {math.degrees(r):.1f} deg/s)")
        if abs(phi) > self.max_bank:
            return f"bank {math.degrees(phi):.1f} deg beyond {math.degrees(self.max_bank):.0f}"
        if abs(theta) > self.max_pitch:
            return f"pitch {math.degrees(theta):.1f} deg beyond {math.degrees(self.max_pitch):.0f}"
        if alpha > self.max_alpha or alpha < self.min_alpha:
            return (f"alpha {math.degrees(alpha):.1f} deg outside "
                    f"[{math.degrees(self.min_alpha):.0f}, {math.degrees(self.max_alpha):.0f}]")
        if abs(beta) > self.max_beta:
            return f"sideslip {math.degrees(beta):.1f} deg beyond {math.degrees(self.max_beta):.0f}"
        if alt < self.min_altitude_ft:
            return f"altitude {alt:.0f} ft below {self.min_altitude_ft:.0f} ft"
        return ""


@kernel
def limits_exceeded(row, limits):
    """Whether the aircraft row is outside the departure ``limits`` (:attr:`Limits.vector`) or
    not finite. Every bound is a chained comparison, false for NaN, so a NaN fails it too."""
    p = row[0]
    q = row[1]
    r = row[2]
    alpha = row[3]
    beta = row[4]
    phi = row[5]
    theta = row[6]
    alt = row[9]
    m = limits[0]
    b = limits[1]
    t = limits[2]
    s = limits[5]
    return not (-m <= p <= m and -m <= q <= m and -m <= r <= m and -b <= phi <= b
                and -t <= theta <= t and limits[4] <= alpha <= limits[3]
                and -s <= beta <= s and limits[6] <= alt < math.inf)


@dataclass(frozen=True)
class Verdict:
    """The stability criterion's answer for one flight (module text).

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    reason : str
        The verdict in words, with its figures (``growing at 0.021/s (doubling in 33 s)``).
    growth_per_s : float
        Fitted growth rate of the envelope over the tail (1/s); nan if not fitted.
    growth_ci_per_s : float
        Half-width of its 95 % interval (1/s).
    amplitude_dps : float
        RMS of the oscillation over the last :data:`AMPLITUDE_S` seconds (about its mean) above
        the reference's (deg/s).
    tail_rms_dps : float
        RMS over those seconds (deg/s), nan for a departed flight.
    judged_s : float
        Length of the flight the verdict is of (s).
    """

    kind: str
    reason: str
    growth_per_s: float = math.nan
    growth_ci_per_s: float = math.nan
    amplitude_dps: float = math.nan
    tail_rms_dps: float = math.nan
    judged_s: float = 0.0

    @property
    def stable(self) -> bool:
        return self.kind == "settled"

    @property
    def decided(self) -> bool:
        return self.kind != "undecided"

    def at_cap(self) -> Verdict:
        """This verdict as the last word: an undecided one says so."""
        if self.decided:
            return self
        return Verdict(self.kind, f"undecided at the cap ({self.judged_s:g} s): {self.reason}",
                       self.growth_per_s, self.growth_ci_per_s, self.amplitude_dps,
                       self.tail_rms_dps, self.judged_s)


@dataclass(frozen=True)
class Envelope:
    """Window statistics of a tracking error history, one row a whole :data:`WINDOW_S` window
    from the start: the mean and the mean square of each axis (deg/s, (deg/s)^2).

    From them any stretch of whole windows gives its RMS and the RMS about its own mean
    (:meth:`rms`), and :meth:`values` the envelope (each window's RMS, the three axes together).
    """

    mean: np.ndarray
    square: np.ndarray

    def __len__(self) -> int:
        return len(self.mean)

    def values(self) -> np.ndarray:
        return np.sqrt(self.square.mean(axis=1))

    def rms(self, start: int, stop: int, about_mean: bool = False) -> float:
        """RMS over windows ``start:stop`` (the three axes together); ``about_mean``: of the
        error less its mean over the stretch (the oscillation without a steady offset)."""
        sq = self.square[start:stop].mean(axis=0)
        if about_mean:
            sq = np.maximum(sq - self.mean[start:stop].mean(axis=0) ** 2, 0.0)
        return float(np.sqrt(sq.mean()))


def envelope(err_dps: np.ndarray, dt: float) -> Envelope:
    """The :class:`Envelope` of a tracking error history (rows of the three axes, deg/s)."""
    err = np.asarray(err_dps, dtype=float)
    n = max(1, round(WINDOW_S / dt))
    k = len(err) // n
    w = err[:k * n].reshape(k, n, -1)
    return Envelope(w.mean(axis=1), (w ** 2).mean(axis=1))


def growth_rate(env: np.ndarray) -> tuple[float, float]:
    """Growth rate of an envelope (1/s, one value a :data:`WINDOW_S` window) and the half-width
    of its 95 % interval (:data:`Z` standard errors): the slope of the least-squares line through
    ``log(max(env, FLOOR_DPS))`` against time."""
    y = np.log(np.maximum(np.asarray(env, dtype=float), FLOOR_DPS))
    n = y.size
    if n < 3 or not np.all(np.isfinite(y)):
        return math.nan, math.nan
    t = (np.arange(n) - (n - 1) / 2.0) * WINDOW_S
    sxx = float(t @ t)
    b = float(t @ (y - y.mean())) / sxx
    resid = y - y.mean() - b * t
    se = math.sqrt(max(float(resid @ resid), 0.0) / (n - 2) / sxx)
    return b, Z * se


def judge(data, status: str, dt: float, reference: Envelope | None = None,
          reason: str = "") -> Verdict:
    """The stability criterion on a flight's data (``reference``: the envelope of the reference
    flight, :func:`envelope`, or None in still air)."""
    err = np.degrees(data.arrays[FCC.topic][:data.n, ERRORS])
    return judge_errors(err, status, dt, reference, reason)


def judge_errors(err_dps: np.ndarray, status: str, dt: float,
                 reference: Envelope | None = None, reason: str = "") -> Verdict:
    """The stability criterion (module text) on a rate tracking error history (n, 3) in deg/s.

    Parameters
    ----------
    err_dps : ndarray, shape (n, 3)
        The tracking error, one row a step.
    status : str
        How the flight ended (``departed`` is the verdict whatever the error).
    dt : float
        Step (s).
    reference : Envelope, optional
        The reference flight's :func:`envelope` (same seed, no added delay), at least as long as
        this flight; None in still air.
    reason : str
        The flight's own reason for a departure.
    """
    err = np.asarray(err_dps, dtype=float)
    length = max(len(err) - 1, 0) * dt
    if status == "departed":
        return Verdict("departed", f"departed at {length:.1f} s" + (f": {reason}" if reason
                                                                     else ""), judged_s=length)
    env = envelope(err, dt)
    k = len(env)
    start = k // 2
    n_amp = max(1, round(AMPLITUDE_S / WINDOW_S))
    if k - start < round(MIN_TAIL_S / WINDOW_S) or k < n_amp:
        return Verdict("undecided", f"a flight of {length:.1f} s is too short to judge "
                       f"(at least {2 * MIN_TAIL_S:g} s)", judged_s=length)
    b, c = growth_rate(env.values()[start:])
    rms = env.rms(k - n_amp, k)
    osc = env.rms(k - n_amp, k, about_mean=True)
    if reference is not None:
        if len(reference) < k:
            raise ValueError(f"the reference flight ({len(reference)} windows) is shorter than "
                             f"the judged one ({k})")
        ref_rms = reference.rms(k - n_amp, k, about_mean=True)
        bound = max(SETTLED_DPS, ref_rms)
    else:
        ref_rms, bound = 0.0, SETTLED_DPS
    amp = math.sqrt(max(osc * osc - ref_rms * ref_rms, 0.0))
    offset = math.sqrt(max(rms * rms - osc * osc, 0.0))
    rate = f"{b:+.4f} +- {c:.4f}/s"
    if not math.isfinite(b) or not math.isfinite(rms):
        return Verdict("undecided", "the tracking error is not finite", b, c, amp, rms, length)
    if b - c > FLAT_PER_S:
        return Verdict("growing", f"growing at {b:.4f}/s (doubling in {math.log(2.0) / b:.0f} s; "
                       f"{rate})", b, c, amp, rms, length)
    ref_text = f" above the reference's {ref_rms:.3g}" if reference is not None else ""
    if b + c < FLAT_PER_S and amp < bound:
        steady = f", steady offset {offset:.3g} deg/s" if offset >= SETTLED_DPS else ""
        return Verdict("settled", f"settled: RMS {amp:.3g} deg/s{ref_text} (below "
                       f"{bound:.3g}){steady}, growth {rate}", b, c, amp, rms, length)
    if b - c > -FLAT_PER_S and b + c < FLAT_PER_S:
        return Verdict("limit cycle", f"limit cycle of amplitude (RMS) {amp:.3g} deg/s{ref_text} (above "
                       f"{bound:.3g}), growth {rate}", b, c, amp, rms, length)
    if b + c < FLAT_PER_S:
        why = f"still decaying at {-b:.4f}/s from RMS {amp:.3g} deg/s{ref_text}"
    else:
        why = f"growth {rate} cannot be told from zero"
    return Verdict("undecided", why, b, c, amp, rms, length)


def median_tdm_estimate(tdm_by_axis) -> float | None:
    """Median BLSA time-delay margin estimate over each axis' windows after its first (which
    flies the initial gain); ``tdm_by_axis`` maps an axis to its windows' estimates in order."""
    values = [v for seq in tdm_by_axis.values() for v in list(seq)[1:]]
    m = finite_median(values)
    return m if math.isfinite(m) else None
