"""The BLSA margins of one axis against the adaptive gain: the paper's Figs 2 and 4.

``gtm-adaptive margins --plot`` draws both in one file (:func:`margins_figure`); the reproduction
report draws each in its own (:func:`paper_figures`). The curves are computed here from the
axis' gains (:class:`gtm_adaptive.margins.AxisGains`); ``limit`` and ``target`` are the
:class:`~gtm_adaptive.blsa.Margins` of :func:`gtm_adaptive.margins.reachable_limit` and
:func:`gtm_adaptive.margins.target_margins`.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from gtm_adaptive import blsa
from gtm_adaptive.margins import AXIS_NAMES, PAPER_FIXED_GAMMA, AxisGains
from gtm_adaptive.plots import pyplot, save


def draw_fig2(ax_pm, ax_tdm, g: AxisGains, alpha0: float, limit, target) -> None:
    """Fig 2: phase margin (``ax_pm``) and time-delay margin (``ax_tdm``) against Gamma.

    The axis' fixed ``g.scenario_gamma`` is marked (the paper's 1000 when None).
    """
    kp, ki, p12, p22 = g.gains
    gammas = np.logspace(0, 4, 300)
    rows = blsa.margins_table(kp, ki, p12, p22, gammas, alpha0=alpha0)
    pm = np.array([r["pm_deg"] for r in rows])
    tdm = np.array([r["tdm_s"] for r in rows])
    fixed = g.scenario_gamma or PAPER_FIXED_GAMMA
    m_fixed = blsa.ideal_margins(kp, ki, fixed * alpha0, p12, p22)
    gamma_t = target.gamma_alpha0 / alpha0
    a = ax_pm
    a.semilogx(gammas, pm, color="C0")
    a.axhline(limit.pm_deg, color="0.5", ls="--", lw=1,
              label=f"limit {limit.pm_deg:.2f} deg (Gamma*alpha0 -> 0)")
    a.plot([gamma_t], [target.pm_deg], "o", color="C2",
           label=f"target {target.pm_deg:g} deg: Gamma = {gamma_t:.4g}")
    a.plot([fixed], [m_fixed.pm_deg], "s", color="C3",
           label=f"Gamma = {fixed:g}: {m_fixed.pm_deg:.1f} deg")
    a.set_xlabel("adaptive gain Gamma")
    a.set_ylabel("phase margin (deg)")
    a.set_title(f"Fig 2 (left): phase margin, alpha0 = {alpha0:g}")
    a.set_ylim(0, 90)
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)

    a = ax_tdm
    a.semilogx(gammas, tdm, color="C1")
    a.axhline(limit.tdm_s, color="0.5", ls="--", lw=1, label=f"limit {limit.tdm_s:.3f} s")
    a.plot([gamma_t], [target.tdm_s], "o", color="C2",
           label=f"target: TDM {target.tdm_s:.3f} s")
    a.plot([fixed], [m_fixed.tdm_s], "s", color="C3",
           label=f"Gamma = {fixed:g}: TDM {m_fixed.tdm_s:.3f} s")
    a.set_xlabel("adaptive gain Gamma")
    a.set_ylabel("time-delay margin phi_m / w_g (s)")
    a.set_title(f"Fig 2 (right): time-delay margin, alpha0 = {alpha0:g}")
    a.set_ylim(bottom=0)
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)


def draw_fig4(ax_curves, ax_limit, g: AxisGains, limit, target) -> None:
    """Fig 4: the curves of eqs 31 and 32 (``ax_curves``) and phi_m against Gamma*alpha0."""
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    plt = pyplot()
    kp, ki, p12, p22 = g.gains
    # Fig 4 as in the paper: in the (w_g, Gamma*alpha0) plane, the curves of eq 31 for several
    # phase margins and the unit-gain curve of eq 32 (corrected); they meet only below the limit.
    a = ax_curves
    w = np.logspace(math.log10(0.5 * limit.wg_rad_s), math.log10(8.0 * limit.wg_rad_s), 800)
    unit = blsa.gamma_alpha0_on_unit_gain_curve(w, kp, ki, p12, p22)
    a.loglog(w, unit, color="k", lw=2.2, label="|G*(j w_g)| = 1 (eq 32, as eq 30)")
    phis = [10, 20, 30, 45, 60, 65, 70, 80]
    cmap = plt.get_cmap("viridis")
    for i, phi in enumerate(phis):
        gp = blsa.gamma_alpha0_on_phase_curve(phi, w, kp, ki, p12, p22)
        gp = np.where(gp > 0, gp, np.nan)
        color = cmap(i / (len(phis) - 1))
        if phi <= limit.pm_deg:
            sol = blsa.solve_gamma_alpha0(phi, kp, ki, p12, p22)
            a.loglog(w, gp, color=color, label=f"phi_m = {phi} deg (eq 31)")
            a.plot([sol.wg_rad_s], [sol.gamma_alpha0], "o", color=color, ms=5)
        else:
            a.loglog(w, gp, color=color, ls=":", label=f"phi_m = {phi} deg: no intersection")
    a.axvline(limit.wg_rad_s, color="C3", ls="--", lw=1,
              label=f"limit {limit.pm_deg:.2f} deg at w_g = {limit.wg_rad_s:.3f} rad/s")
    a.set_xlim(w[0], w[-1])
    ticks = [t for t in (1, 1.5, 2, 3, 4, 5, 7, 10, 15, 20, 30, 50, 70, 100, 150, 200)
             if w[0] <= t <= w[-1]]
    a.set_xticks(ticks)
    a.xaxis.set_major_formatter(ScalarFormatter())
    a.xaxis.set_minor_formatter(NullFormatter())
    a.set_ylim(1e-2, 1e4)
    a.set_xlabel("gain-crossover frequency w_g (rad/s)")
    a.set_ylabel("Gamma * alpha0")
    a.set_title("Fig 4: eqs 31 and 32 intersect only for phi_m <= limit")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=7, loc="lower right")

    a = ax_limit
    ga = np.logspace(-2, 4, 300)
    pm_ga = np.array([blsa.ideal_margins(kp, ki, v, p12, p22).pm_deg for v in ga])
    a.semilogx(ga, pm_ga, color="C0", label="phi_m(Gamma*alpha0)")
    a.axhline(limit.pm_deg, color="C3", ls="--",
              label=f"asymptote Gamma*alpha0 -> 0: {limit.pm_deg:.2f} deg")
    a.axhspan(limit.pm_deg, 90, color="C3", alpha=0.08, label="unreachable targets")
    a.plot([target.gamma_alpha0], [target.pm_deg], "o", color="C2",
           label=f"target {target.pm_deg:g} deg: Gamma*alpha0 = {target.gamma_alpha0:.4g}")
    a.set_xlabel("Gamma * alpha0")
    a.set_ylabel("phase margin (deg)")
    a.set_title("Fig 4: the largest reachable phase margin")
    a.set_ylim(0, 90)
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8, loc="lower left")


def margins_figure(path: Path, g: AxisGains, alpha0: float, limit, target) -> str:
    """Figs 2 (top) and 4 (bottom) in one PNG file; returns its name.

    Raises
    ------
    OSError
        The file cannot be written.
    """
    plt = pyplot()
    fig, ax = plt.subplots(2, 2, figsize=(12, 8.5))
    fig.suptitle(f"BLSA margins of G*(s), {AXIS_NAMES[g.axis]} axis: k_p = {g.kp:.4g}, "
                 f"k_i = {g.ki:.4g}, P12 = {g.p12:.4g}, P22 = {g.p22:.4g}")
    draw_fig2(ax[0, 0], ax[0, 1], g, alpha0, limit, target)
    draw_fig4(ax[1, 0], ax[1, 1], g, limit, target)
    fig.tight_layout()
    return save(fig, path, dpi=110)


def paper_figures(out: Path, g: AxisGains, alpha0: float, limit, target) -> dict[str, str]:
    """Fig 2 and Fig 4 as ``out/fig02.png`` and ``out/fig04.png``; returns figure -> file."""
    plt = pyplot()
    files = {}
    for label, name, draw, args in (
            ("Fig 2", "fig02.png", draw_fig2, (g, alpha0, limit, target)),
            ("Fig 4", "fig04.png", draw_fig4, (g, limit, target))):
        fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
        draw(ax[0], ax[1], *args)
        fig.tight_layout()
        files[label] = save(fig, Path(out) / name)
    return files


def draw_law_margins(ax_pm, ax_tdm, la, alpha0: float | None, limit, target) -> None:
    """One law's phase margin (``ax_pm``) and time-delay margin (``ax_tdm``) against its gain.

    ``la`` is a :class:`gtm_adaptive.margins.LawAxis`, ``limit`` and ``target`` the results of
    :func:`gtm_adaptive.margins.law_limit` and :func:`gtm_adaptive.margins.law_target`. For the
    MRAC family the abscissa is ``Gamma`` at ``alpha0`` (``Gamma alpha0`` when None) and MRAC's
    ``G*`` is drawn beside the law; for L1 it is ``omega_c``.
    """
    g = la.gains
    if la.filtered:
        xs = np.logspace(-2, 3, 300)
        name, fixed = "filter bandwidth omega_c (rad/s)", la.settings.get("omega_c_rad_s")
        m = [la.analysis.margins(x, 1.0) for x in xs]
        mrac = None
    else:
        a0 = 1.0 if alpha0 is None else alpha0
        xs = np.logspace(0, 4, 300) if alpha0 is not None else np.logspace(-1, 4, 300)
        name = "adaptive gain Gamma" if alpha0 is not None else "Gamma * alpha0"
        fixed = (g.scenario_gamma or PAPER_FIXED_GAMMA) if alpha0 is not None else None
        m = [la.analysis.margins(x, a0) for x in xs]
        mrac = [blsa.ideal_margins(g.kp, g.ki, x * a0, g.p12, g.p22) for x in xs]
    t = target.margins
    for ax, key, unit, lim in ((ax_pm, "pm_deg", "phase margin (deg)", limit.pm_deg),
                               (ax_tdm, "tdm_s", "time-delay margin phi_m / w_g (s)",
                                limit.tdm_s)):
        ax.semilogx(xs, [getattr(x, key) for x in m], color="C0", label=f"{la.law}")
        if mrac is not None:
            ax.semilogx(xs, [getattr(x, key) for x in mrac], color="0.5", ls="--", lw=1,
                        label="mrac (G*, eq 30)")
        ax.axhline(lim, color="0.6", ls=":", lw=1, label=f"limit {lim:.3g}")
        ax.plot([target.gain], [getattr(t, key)], "o", color="C2",
                label=f"target: {target.gain:.4g}")
        if fixed:
            fm = la.analysis.margins(fixed, 1.0 if alpha0 is None else alpha0)
            ax.plot([fixed], [getattr(fm, key)], "s", color="C3",
                    label=f"fixed {fixed:g}: {getattr(fm, key):.3g}")
        ax.set_xlabel(name)
        ax.set_ylabel(unit)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    ax_pm.set_ylim(0, 90)
    ax_tdm.set_ylim(bottom=0)
    at = "" if la.filtered or alpha0 is None else f", alpha0 = {alpha0:g}"
    ax_pm.set_title(f"{la.law}: phase margin{at}")
    ax_tdm.set_title(f"{la.law}: time-delay margin{at}")


def law_margins_figure(path: Path, la, alpha0: float | None, limit, target) -> str:
    """:func:`draw_law_margins` in one PNG file; returns its name.

    Raises
    ------
    OSError
        The file cannot be written.
    """
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.6))
    keys = ", ".join(f"{k} = {v:g}" for k, v in la.settings.items())
    fig.suptitle(f"{la.title}, {AXIS_NAMES[la.gains.axis]} axis"
                 + (f" ({keys})" if keys else ""), fontsize=10)
    draw_law_margins(ax[0], ax[1], la, alpha0, limit, target)
    fig.tight_layout()
    return save(fig, path, dpi=110)
