"""How busy a flight kept its surfaces and its adaptive law: what noise and turbulence pass on.

The laws are compared where they differ (disturbed air, real instruments) by what they do with
what they measure, besides how well they track and how much delay they tolerate:

- the RMS rate of each primary surface (how much of the noise reaches the actuators);
- the high-frequency content of the adaptive increment u_ad: its RMS above :data:`HF_HZ`,
  where neither the commands nor the aircraft's rigid-body response have content, so that what
  is there is noise passed through the law, or the high-gain oscillation the paper argues
  against;
- the norm of the weights at the end of the window and at the end of the flight (a law whose
  weights drift under persistent disturbance keeps growing after the window).

Plain functions over a flight's :class:`~gtm_adaptive.flightdata.FlightData`; every figure over
one time window ``[t0_s, t1_s]`` (the damage to the scenario's end, say), so that flights of
different lengths compare.
"""

from __future__ import annotations

import math

import numpy as np

from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC, FlightData
from gtm_adaptive.stats import rms

__all__ = ["HF_HZ", "SURFACES", "activity", "hf_rms", "surface_rate_rms_deg_s"]

#: The primary surfaces whose rates are reported: label -> the aircraft's channels (the two
#: ailerons together).
SURFACES = {"aileron": ("aileron_left_rad", "aileron_right_rad"), "elevator": ("elevator_rad",),
            "rudder": ("rudder_rad",)}

#: Lower edge of the "high-frequency" band of u_ad (Hz): well above the rate loops (3.5 rad/s
#: in pitch, 0.56 Hz), the doublet's 0.2 Hz and the short period's 0.3 Hz, below the actuators'
#: 100 rad/s (16 Hz) and the FCC's Nyquist frequency.
HF_HZ = 2.0


def _window(data: FlightData, t0_s: float, t1_s: float | None) -> slice:
    t = data.times()
    i0 = int(np.searchsorted(t, t0_s - 1e-9))
    i1 = len(t) if t1_s is None else int(np.searchsorted(t, t1_s + 1e-9))
    return slice(i0, max(i0, i1))


def surface_rate_rms_deg_s(data: FlightData, dt: float, t0_s: float = 0.0,
                           t1_s: float | None = None) -> dict[str, float]:
    """RMS rate (deg/s) of each primary surface of :data:`SURFACES` over ``[t0_s, t1_s]``
    (the two ailerons' samples together); nan for a window of fewer than two rows."""
    w = _window(data, t0_s, t1_s)
    out = {}
    for label, channels in SURFACES.items():
        rates = [np.diff(data.column(AIRCRAFT, ch)[w]) / dt for ch in channels]
        rates = np.concatenate(rates) if rates else np.zeros(0)
        out[label] = math.degrees(rms(rates)) if rates.size else math.nan
    return out


def hf_rms(x, dt: float, f_hz: float = HF_HZ) -> float:
    """RMS of the part of ``x`` above ``f_hz`` (Parseval over its real FFT, the mean removed);
    nan for fewer than four samples."""
    x = np.asarray(x, dtype=float)
    n = x.size
    if n < 4 or not np.all(np.isfinite(x)):
        return math.nan
    spectrum = np.fft.rfft(x - x.mean())
    f = np.fft.rfftfreq(n, dt)
    power = np.abs(spectrum) ** 2
    power[1:(n + 1) // 2] *= 2.0  # one-sided: every bin but DC (and Nyquist, for even n) twice
    return float(math.sqrt(power[f > f_hz].sum()) / n)


def activity(data: FlightData, dt: float, t0_s: float = 0.0,
             t1_s: float | None = None) -> dict:
    """The figures of the module text over ``[t0_s, t1_s]``.

    Returns
    -------
    dict
        ``rms_surface_rate_deg_s`` (per surface), ``uad_hf_rms`` (rad/s², per axis, above
        :data:`HF_HZ`), ``rms_error_dps`` (per axis, the FCC's tracking error),
        ``wnorm_window`` (the weights' norm at ``t1_s``), ``wnorm_end`` (at the flight's
        end), ``wnorm_growth`` (their ratio; nan without weights) and ``t_end_s``.
    """
    w = _window(data, t0_s, t1_s)
    n = data.n
    out: dict = {"rms_surface_rate_deg_s": surface_rate_rms_deg_s(data, dt, t0_s, t1_s)}
    out["uad_hf_rms"] = {a: hf_rms(data.column(FCC, f"uad_{a}_rad_s2")[w], dt) for a in AXES}
    out["rms_error_dps"] = {a: math.degrees(rms(data.column(FCC, f"err_{a}_rad_s")[w]))
                            for a in AXES}
    last = max(w.start, w.stop - 1)
    at_window, at_end, growth = {}, {}, {}
    for a in AXES:
        wn = data.column(ADAPTIVE, f"wnorm_{a}")
        at_window[a] = float(wn[last]) if n else math.nan
        at_end[a] = float(wn[n - 1]) if n else math.nan
        growth[a] = at_end[a] / at_window[a] if at_window[a] > 0 else math.nan
    out.update(wnorm_window=at_window, wnorm_end=at_end, wnorm_growth=growth,
               t_end_s=float(data.times()[-1]) if n else 0.0)
    return out
