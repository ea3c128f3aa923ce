"""Delay-margin results: tolerated delays beside the BLSA estimates, and against the window T."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from gtm_adaptive.plots import pyplot, save


def tolerated_and_estimated(path: Path, labels: Sequence[str], colors: Sequence[str],
                            brackets: Sequence[tuple], estimates: Sequence[float],
                            paper_tolerated: Sequence[float], paper_estimates: Sequence[float],
                            title: str) -> str:
    """Tolerated delay (bars, the bisection bracket up to the first unstable probe as an error
    bar) beside the BLSA estimate, per case.

    Parameters
    ----------
    labels, colors : sequence of str
        One per case.
    brackets : sequence of (float or None, float or None)
        Each case's final bracket of the search (tolerated, first unstable).
    estimates : sequence of float
        Each case's BLSA delay-margin estimate (s).
    paper_tolerated, paper_estimates : sequence of float
        The paper's values, drawn as open diamonds.
    title : str
    """
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.6), sharey=True)
    x = np.arange(len(labels))
    tol = [b[0] if b[0] is not None else 0.0 for b in brackets]
    hi = [b[1] for b in brackets]
    ax[0].bar(x, tol, color=colors, width=0.55, label="tolerated (last stable probe)")
    # the bisection's bracket: the true margin lies between the last stable and the first
    # unstable probe
    up = [(h - t) if h is not None else 0.0 for h, t in zip(hi, tol)]
    if any(h is not None for h in hi):
        ax[0].errorbar(x, tol, yerr=[[0.0] * len(x), up], fmt="none", ecolor="k", capsize=8,
                       lw=1.5, label="bracket: up to the first unstable probe")
    for i in range(len(labels)):
        ax[0].text(x[i], tol[i] / 2, f"{tol[i]:.3f} s", ha="center", color="w",
                   fontweight="bold")
    for i, est in enumerate(estimates):
        ax[0].plot([x[i] - 0.27, x[i] + 0.27], [est] * 2, color="0.3", ls="--", lw=1.2,
                   label="BLSA estimate (right)" if i == 0 else None)
    ax[0].plot(x, list(paper_tolerated), "D", color="k", mfc="none", ms=9,
               label="paper: " + " / ".join(f"{v:g} s" for v in paper_tolerated))
    ax[0].set_title("tolerated added delay, nonlinear flight")
    ax[1].bar(x, list(estimates), color=colors, width=0.55, alpha=0.75,
              label="BLSA estimate phi_m / w_g")
    for i, v in enumerate(estimates):
        ax[1].text(x[i], v / 2, f"{v:.3f} s", ha="center", color="w", fontweight="bold")
    ax[1].plot(x, list(paper_estimates), "D", color="k", mfc="none", ms=9,
               label="paper: " + " / ".join(f"{v:g} s" for v in paper_estimates))
    ax[1].set_title("time-delay margin estimate (eq 30), pitch axis")
    for a in ax:
        a.set_xticks(x, labels)
        a.grid(alpha=0.3, axis="y")
        a.legend(fontsize=8, loc="upper right")
    ax[0].set_ylabel("time delay (s)")
    ax[0].set_ylim(0, 1.25 * max(*paper_tolerated, *(v for v in hi if v)))
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)


def against_window(path: Path, windows: Sequence[float], tolerated: Sequence[float],
                   first_unstable: Sequence[float | None], estimates: Sequence[float],
                   rms_dps: dict[str, Sequence[float]], paper_window_s: float,
                   title: str) -> str:
    """Tolerated delay (left) and tracking error without delay (right) against the tuner
    window T.

    Parameters
    ----------
    windows : sequence of float
        The windows T (s), a log abscissa.
    tolerated, first_unstable, estimates : sequence
        Per window: tolerated delay, first unstable delay (None: none found) and BLSA estimate.
    rms_dps : dict
        ``{"pitch": [...], "roll": [...], "yaw": [...]}``: RMS tracking errors (deg/s).
    paper_window_s : float
        The paper's T, marked.
    title : str
    """
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.4))
    up = [(h - t) if h is not None else 0.0 for h, t in zip(first_unstable, tolerated)]
    ax[0].errorbar(windows, tolerated, yerr=[[0.0] * len(up), up], fmt="o-", color="C0",
                   capsize=4, label="tolerated delay (bar: up to the first unstable probe)")
    ax[0].plot(windows, estimates, "s--", color="C1", label="BLSA estimate (median of windows)")
    ax[0].plot(windows, [h if h is not None else math.nan for h in first_unstable], "v",
               color="k", mfc="none", label="first unstable probe")
    ax[0].axvline(paper_window_s, color="0.5", ls=":",
                  label=f"paper's T = {paper_window_s:g} s")
    ax[0].set_xlabel("tuner window T (s)")
    ax[0].set_ylabel("time delay (s)")
    top = max(list(tolerated) + [h for h in first_unstable if h is not None])
    ax[0].set_ylim(0, 1.35 * top + 1e-3)
    ax[0].set_title("tolerated added delay against T")
    for (label, ys), (marker, color) in zip(rms_dps.items(),
                                            (("o-", "C0"), ("^-", "C2"), ("v-", "C4"))):
        ax[1].plot(windows, ys, marker, color=color, label=label)
    ax[1].axvline(paper_window_s, color="0.5", ls=":")
    ax[1].set_xlabel("tuner window T (s)")
    ax[1].set_ylabel("RMS rate tracking error (deg/s)")
    ax[1].set_ylim(bottom=0)
    ax[1].set_title("tracking error without added delay against T")
    for a in ax:
        a.set_xscale("log")
        a.set_xticks(windows, [f"{t:g}" for t in windows])
        a.minorticks_off()
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, path)
