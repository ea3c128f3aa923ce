"""Flights' signals against time: rates, per-axis FCC signals, and the tuner's windows.

Each function takes flights as ``(data, label, colour)`` triples, ``data`` a
:class:`~gtm_adaptive.flightdata.FlightData`, draws one PNG file and returns its name.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, AXES, FCC, FlightData
from gtm_adaptive.margins import AXIS_NAMES
from gtm_adaptive.plots import COLORS, pyplot, save

Runs = Sequence[tuple[FlightData, str, str]]


def _axis_label(axis: str) -> str:
    return f"{AXIS_NAMES[axis]} rate {axis} (deg/s)"


def _unit(name: str) -> str:
    return "rad_s2" if name == "uad" else "rad_s"


def rates(path: Path, runs: Runs, title: str, reference_from: FlightData | None = None,
          axes=AXES) -> str:
    """Body rates p, q, r against time for several flights, with the command and the reference
    model of ``reference_from`` (default the first flight)."""
    plt = pyplot()
    fig, ax = plt.subplots(len(axes), 1, figsize=(10, 2.6 * len(axes) + 0.6), sharex=True)
    ax = np.atleast_1d(ax)
    ref = reference_from if reference_from is not None else runs[0][0]
    for a, axis in zip(ax, axes):
        a.plot(ref.times(), np.degrees(ref.column(FCC, f"cmd_{axis}_rad_s")),
               color=COLORS["cmd"], lw=1, ls=":", label="command omega_c")
        a.plot(ref.times(), np.degrees(ref.column(FCC, f"ref_{axis}_rad_s")), color="k", lw=1,
               ls="--", label="reference model omega_m")
        for data, label, color in runs:
            a.plot(data.times(), np.degrees(data.column(AIRCRAFT, f"{axis}_rad_s")),
                   color=color, lw=1.2, label=label)
        a.set_ylabel(_axis_label(axis))
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=8, loc="upper right", ncol=2)
    ax[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)


def signal(path: Path, runs: Runs, name: str, ylabel: str, title: str, scale: float = 1.0,
           ylim_from: int | None = None) -> str:
    """One FCC signal per axis (``uad`` or ``err``) against time for several flights.

    ``ylabel`` may hold ``{axis}`` and ``{name}`` (the axis' name); with ``ylim_from`` the
    vertical scale is that flight's.
    """
    plt = pyplot()
    fig, ax = plt.subplots(3, 1, figsize=(10, 8.4), sharex=True)
    unit = _unit(name)
    for a, axis in zip(ax, AXES):
        for i, (data, label, color) in enumerate(runs):
            y = scale * data.column(FCC, f"{name}_{axis}_{unit}")
            a.plot(data.times(), y, color=color, lw=1.1, label=label)
            if ylim_from is not None and i == ylim_from:
                m = float(np.nanmax(np.abs(y))) if y.size else 1.0
                a.set_ylim(-1.3 * m - 1e-9, 1.3 * m + 1e-9)
        a.set_ylabel(ylabel.format(axis=axis, name=AXIS_NAMES[axis]))
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=8, loc="upper right")
    ax[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)


def columns(path: Path, left: Runs, right: Runs, name: str, ylabel: str, title: str,
            scale: float = 1.0) -> str:
    """One FCC signal per axis: the ``left`` flights in one column, the ``right`` in another.

    Each column has its own vertical scale, so a stable flight stays readable beside one that
    oscillates; each panel shows the whole of every trace in it (a departed flight's last
    values included) and every panel is labelled.
    """
    plt = pyplot()
    fig, ax = plt.subplots(3, 2, figsize=(13, 8.4), sharex=True)
    unit = _unit(name)
    for col, runs in enumerate((left, right)):
        for row, axis in enumerate(AXES):
            a = ax[row, col]
            lo, hi = math.inf, -math.inf
            for i, (data, label, color) in enumerate(runs):
                y = scale * data.column(FCC, f"{name}_{axis}_{unit}")
                a.plot(data.times(), y, color=color, lw=1.0 if i else 1.3, label=label,
                       alpha=1.0 if i == 0 else 0.6, zorder=3 if i == 0 else 2)
                finite = y[np.isfinite(y)]
                if finite.size:
                    lo, hi = min(lo, float(finite.min())), max(hi, float(finite.max()))
            if lo <= hi:
                pad = 0.08 * (hi - lo) + 1e-9
                a.set_ylim(lo - pad, hi + pad)
            a.set_ylabel(ylabel.format(axis=axis, name=AXIS_NAMES[axis]))
            a.grid(alpha=0.3)
        ax[0, col].legend(fontsize=8, loc="best")
        ax[-1, col].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)


def alpha0_and_gamma(path: Path, data: FlightData, window_s: float, fixed_gamma: float,
                     title: str) -> str:
    """α₀ of each pitch tuner window (left) and the adaptive gain in effect (right)."""
    plt = pyplot()
    w = data.windows.get("q", [])
    tw = np.array([t for t, _ in w])
    alpha0 = np.array([r["alpha0"] for _, r in w])
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.4))
    ax[0].step(tw, alpha0, where="pre", color="C0", marker=".", ms=4)
    ax[0].set_xlabel("time (s), end of each window")
    ax[0].set_ylabel("alpha_0 = window mean of beta' beta")
    ax[0].set_title(f"alpha_0, pitch axis, window T = {window_s:g} s")
    ax[0].grid(alpha=0.3)
    ax[1].plot(data.times(), data.column(ADAPTIVE, "gamma_q"), color="C0", lw=1.4,
               label="Gamma in effect (per step)")
    ax[1].plot(tw, [r["gamma_next"] for _, r in w], "o", color="C1", ms=3,
               label="Gamma chosen at the end of each window")
    ax[1].axhline(fixed_gamma, color=COLORS["fixed"], ls="--", lw=1,
                  label=f"fixed Gamma = {fixed_gamma:g}")
    ax[1].set_yscale("log")
    later = [r["gamma"] for _, r in w[1:]]
    if later:
        ax[1].text(0.98, 0.55, f"after the first window: Gamma {min(later):.1f} to "
                   f"{max(later):.1f}", transform=ax[1].transAxes, ha="right", fontsize=9)
    ax[1].set_xlabel("time (s)")
    ax[1].set_ylabel("adaptive gain Gamma")
    ax[1].set_title("adjusted adaptive gain Gamma (target phase margin 45 deg)")
    ax[1].grid(alpha=0.3, which="both")
    ax[1].legend(fontsize=8)
    for a in ax:
        a.axvspan(5.0, 10.0, color="0.9", zorder=-1)
    ax[0].text(7.5, ax[0].get_ylim()[1], "pitch doublet", ha="center", va="top", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)


def margin_estimates(path: Path, runs: Runs,
                     lines: Sequence[tuple[float, str, str, str, float]], title: str) -> str:
    """The pitch tuner's phase margin estimate per window for several flights, with
    horizontal ``(value, label, colour, linestyle, linewidth)`` lines."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(10, 4.6))
    for data, label, color in runs:
        w = data.windows.get("q", [])
        ax.plot([t for t, _ in w], [r["pm_est_deg"] for _, r in w], "o-", ms=3, color=color,
                label=label)
    for value, label, color, ls, lw in lines:
        ax.axhline(value, color=color, ls=ls, lw=lw, label=label)
    ax.set_ylim(0, 70)
    ax.set_xlabel("time (s), end of each window")
    ax.set_ylabel("estimated phase margin of G* (deg)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return save(fig, path)

