"""The figures of ``gtm-adaptive modes --plot`` and ``linearize --full --compare``.

:func:`modes_sweep` draws each mode's frequency and damping (the roll mode's time constant, the
spiral's real part) against the swept variable, a line per damage case, with the MIL-F-8785C
boundaries of Levels 1-3 of the flight-phase category; :func:`doublet_comparison` lays a doublet
flown on the nonlinear aircraft over the same doublet on its linear model.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from gtm_adaptive.modes import handling
from gtm_adaptive.modes.eigen import TITLES
from gtm_adaptive.plots import pyplot, save

#: Colours of the levels' boundaries.
LEVEL_COLORS = {1: "tab:green", 2: "tab:orange", 3: "tab:red"}
#: The panels: (mode, figure, label, criterion of the limits or None).
PANELS = (
    ("short_period", "wn_rad_s", "ωn (rad/s)", None),
    ("short_period", "zeta", "ζ", "short_period_damping"),
    ("phugoid", "wn_rad_s", "ωn (rad/s)", None),
    ("phugoid", "zeta", "ζ", "phugoid_damping"),
    ("dutch_roll", "wn_rad_s", "ωn (rad/s)", "dutch_roll_frequency"),
    ("dutch_roll", "zeta", "ζ", "dutch_roll_damping"),
    ("roll", "tau_s", "τR (s)", "roll_time_constant"),
    ("spiral", "sigma", "real part σ (1/s), > 0 divergent", "spiral_time_to_double"),
)
LINESTYLES = ("-", "--", ":", "-.")


def _value(result, mode: str, key: str) -> float:
    named = result.named.get(mode) if result.ok else None
    if named is None:
        return math.nan
    v = getattr(named, key)
    return float(v) if v is not None else math.nan


def _limits(ax, criterion: str, category: str) -> None:
    """The level boundaries of ``criterion`` as dashed lines, one label per distinct value."""
    grouped: dict[tuple[float, str], list[int]] = {}
    for level, kind, value in handling.limits(criterion, category):
        grouped.setdefault((value, kind), []).append(level)
    for (value, kind), levels in grouped.items():
        color = LEVEL_COLORS[max(levels)]
        ax.axhline(value, color=color, lw=0.9, ls="--", zorder=0)
        ax.annotate(f"L{', L'.join(str(v) for v in levels)} {kind}", (1.0, value),
                    xycoords=("axes fraction", "data"), xytext=(2, 0),
                    textcoords="offset points", fontsize=7, va="center", color=color,
                    annotation_clip=False)


def modes_sweep(path: Path, results: Sequence, x_key: str, x_label: str,
                series_key: str | None = None, title: str = "") -> str:
    """Each mode's figures against ``x_key`` of the results' conditions, a colour per case
    and, when ``series_key`` is given (a second swept condition key), a line style per value
    of it.

    Parameters
    ----------
    path : Path
        The PNG to write.
    results : sequence of CaseModes
    x_key : str
        ``mach``, ``kcas`` or ``altitude_ft``: the condition's attribute on the x axis.
    x_label : str
    series_key : str, optional
    title : str

    Returns
    -------
    str
        The file's name.
    """
    plt = pyplot()
    cases = list(dict.fromkeys(r.case for r in results))
    series = (list(dict.fromkeys(getattr(r.condition, series_key) for r in results))
              if series_key else [None])
    category = results[0].category if results else "B"
    fig, axes = plt.subplots(4, 2, figsize=(11, 12), sharex=True)
    for ax, (mode, key, label, criterion) in zip(axes.ravel(), PANELS):
        for ci, case in enumerate(cases):
            for si, sv in enumerate(series):
                pts = [r for r in results if r.case == case
                       and (series_key is None or getattr(r.condition, series_key) == sv)]
                pts.sort(key=lambda r: getattr(r.condition, x_key))
                x = [getattr(r.condition, x_key) for r in pts]
                y = [_value(r, mode, key) for r in pts]
                lab = case if si == 0 else None
                ax.plot(x, y, color=f"C{ci % 10}", ls=LINESTYLES[si % len(LINESTYLES)],
                        marker="o", ms=3, label=lab)
        if criterion is not None:
            _limits(ax, criterion, category)
        if mode == "spiral":
            ax.axhline(0.0, color="0.5", lw=0.7)
        ax.set_title(f"{TITLES[mode]}: {label}", fontsize=9)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel(x_label)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    if series_key:
        for si, sv in enumerate(series):
            handles.append(plt.Line2D([], [], color="0.3", ls=LINESTYLES[si % len(LINESTYLES)]))
            labels.append(f"{series_key} = {sv:g}")
    fig.legend(handles, labels, loc="lower center", ncol=min(5, len(labels)), fontsize=8)
    fig.suptitle(title or f"Modes of the aircraft, MIL-F-8785C Class III Category {category} "
                 "levels (dashed)", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 0.97, 0.97))
    return save(fig, path)


#: What each doublet's column shows: the states of its axis, then one of the other axis.
COMPARE_ROWS = {
    "elevator": ("alpha_rad", "q_rad_s", "theta_rad", "vt_fps", "p_rad_s"),
    "aileron": ("p_rad_s", "phi_rad", "beta_rad", "r_rad_s", "q_rad_s"),
    "rudder": ("beta_rad", "r_rad_s", "p_rad_s", "phi_rad", "q_rad_s"),
}
_UNIT = {"rad": ("deg", math.degrees(1.0)), "rad_s": ("deg/s", math.degrees(1.0)),
         "fps": ("ft/s", 1.0), "ft": ("ft", 1.0)}


def _scaled(state: str) -> tuple[str, float]:
    for suffix, (unit, k) in sorted(_UNIT.items(), key=lambda kv: -len(kv[0])):
        if state.endswith("_" + suffix):
            return f"{state[:-len(suffix) - 1]} ({unit})", k
    return state, 1.0


def doublet_comparison(path: Path, responses: Sequence, title: str) -> str:
    """A column per doublet (:class:`~gtm_adaptive.modes.doublet.Response`): the nonlinear
    aircraft (solid) and its linear model (dashed), the axis' own states and one of the other
    axis (where an asymmetric case couples them)."""
    plt = pyplot()
    n_rows = max(len(COMPARE_ROWS[r.doublet.surface]) for r in responses)
    fig, axes = plt.subplots(n_rows + 1, len(responses), figsize=(4.2 * len(responses), 12),
                             sharex="col", squeeze=False)
    for j, r in enumerate(responses):
        d = r.doublet
        ax = axes[0, j]
        ax.plot(r.t, np.degrees(r.command_rad), color="0.4")
        ax.set_title(f"{d.surface} doublet ±{d.amplitude_deg:g}°", fontsize=9)
        ax.set_ylabel(f"{d.surface} cmd (deg)", fontsize=8)
        for i, state in enumerate(COMPARE_ROWS[d.surface], start=1):
            label, k = _scaled(state)
            ax = axes[i, j]
            ax.plot(r.t, r.column(state) * k, color="C0", label="nonlinear (JSBSim)")
            ax.plot(r.t, r.column(state, "linear") * k, color="C3", ls="--",
                    label="linear model")
            ax.set_ylabel(label, fontsize=8)
            ax.grid(True, alpha=0.3)
        axes[-1, j].set_xlabel("time (s)")
    axes[1, 0].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    return save(fig, path)


def pole_map(path: Path, results: Sequence, title: str) -> str:
    """The eigenvalues of each case's model in the complex plane (upper half), the fast modes
    and, magnified, the slow ones near the origin."""
    plt = pyplot()
    fig, (fast, slow) = plt.subplots(1, 2, figsize=(12, 4.8))
    markers = "osD^v<>p*h"
    for i, r in enumerate(x for x in results if x.ok):
        lam = [m.eigenvalue for m in r.modes]
        for ax in (fast, slow):
            ax.scatter([v.real for v in lam], [v.imag for v in lam], s=28,
                       marker=markers[i % len(markers)], color=f"C{i % 10}",
                       label=r.case if ax is fast else None, alpha=0.85)
    for ax in (fast, slow):
        ax.axvline(0.0, color="0.4", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("real part σ (1/s)")
        ax.set_ylabel("imaginary part ω (rad/s)")
    fast.set_xlim(-2.2, 1.0)
    fast.set_ylim(-0.1, 2.6)
    fast.set_title("short period, Dutch roll, roll (and the finless aircraft's divergence)",
                   fontsize=9)
    slow.set_xlim(-0.03, 0.03)
    slow.set_ylim(-0.005, 0.09)
    slow.set_title("phugoid, spiral, height and heading (magnified)", fontsize=9)
    fast.legend(fontsize=8, loc="upper right")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return save(fig, path)
