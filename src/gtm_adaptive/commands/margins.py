"""``gtm-adaptive margins``: BLSA margins of the ideal open loop against the adaptive gain.

Prints the paper's Fig 2 table (phase margin and time-delay margin of ``G*``, eq 30, against
``Gamma`` at a given ``alpha0``, or against ``Gamma alpha0``), the Fig 4 limit (the largest
reachable phase margin) and the ``Gamma alpha0`` of a target margin, for one axis' PI gains:
by default the pitch axis with ``w_n = 2.5 rad/s``, ``zeta = 1/sqrt(2)``, ``Q = I`` (the gains of
the default scenario), or those of a scenario file. ``--plot FILE.png`` draws Figs 2 and 4;
``--json`` prints one JSON object with ``pm_max_deg`` and ``rows``.

``--mimo`` adds the three axes taken together (:mod:`gtm_adaptive.mimo`, beyond the paper): the
loop broken at the surface commands, with every axis' PI gains from SCENARIO (default: the
shipped default scenario) and the one scalar ``Gamma alpha0`` on all axes. Per row: the delay
margin common to the three channels on the undamaged model (the ideal plant) without and with
the scenario's actuators and sample-and-hold, the same on the damaged model with them, and that
damaged loop's simultaneous (singular-value) phase margin.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from gtm_adaptive import blsa
from gtm_adaptive.errors import UserError
from gtm_adaptive.fcc.loop import AxisLoop, LoopConstants
from gtm_adaptive.plotting import pyplot

AXES = ("p", "q", "r")
AXIS_NAMES = {"p": "roll", "q": "pitch", "r": "yaw"}
DEFAULT_OMEGA_N = {"p": 3.5, "q": 2.5, "r": 2.0}
DEFAULT_ALPHA0 = 0.37
DEFAULT_TARGET_PM_DEG = 45.0
GAMMA_GRID = (10, 20, 50, 100, 200, 300, 500, 700, 1000, 1500, 2000, 3000)
GAMMA_ALPHA0_GRID = (0, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000)
#: The paper's fixed adaptive gain, marked on the plot.
PAPER_FIXED_GAMMA = 1000.0


def add_parser(subparsers) -> None:
    p = subparsers.add_parser(
        "margins",
        help="BLSA phase and time-delay margins against the adaptive gain (Figs 2 and 4)",
        description=__doc__.split("\n\n", 1)[1] if __doc__ else None,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="take the axis' PI gains, Q and target margin from this scenario TOML "
                        "(flags below override them)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a value of SCENARIO (repeatable)")
    p.add_argument("--axis", choices=AXES, default="q",
                   help="axis: p (roll), q (pitch, default) or r (yaw)")
    p.add_argument("--omega-n", type=float, metavar="RAD_S",
                   help="natural frequency of the PI error dynamics (default: the axis' "
                        "reference-model frequency, 2.5 rad/s for pitch)")
    p.add_argument("--zeta", type=float, metavar="ZETA",
                   help="damping ratio of the PI error dynamics (default 1/sqrt(2))")
    p.add_argument("--kp", type=float, help="proportional gain (overrides --omega-n/--zeta)")
    p.add_argument("--ki", type=float, help="integral gain (overrides --omega-n/--zeta)")
    p.add_argument("--q", dest="q_weight", type=float, metavar="Q",
                   help="Lyapunov weight, Q = q I (default 1)")
    p.add_argument("--alpha0", type=float, metavar="ALPHA0",
                   help=f"window mean of beta'beta for the Gamma table (default {DEFAULT_ALPHA0})")
    p.add_argument("--gamma-alpha0", action="store_true",
                   help="tabulate against the product Gamma*alpha0 instead of Gamma")
    p.add_argument("--gammas", metavar="LIST",
                   help="comma-separated values of Gamma (or of Gamma*alpha0 with "
                        "--gamma-alpha0) for the table")
    p.add_argument("--target-pm", type=float, metavar="DEG",
                   help=f"target phase margin to solve for (default {DEFAULT_TARGET_PM_DEG:g} "
                        "deg, or the scenario's tuner.target_pm_deg)")
    p.add_argument("--plot", metavar="FILE.png", help="draw Figs 2 and 4 into this PNG file")
    p.add_argument("--off-nominal", action="store_true",
                   help="add the margins of the off-nominal open loop (eq 29) of the damaged "
                        "aircraft, from JSBSim's linearizations of the damaged and undamaged "
                        "aircraft at the scenario's trim (or the design point)")
    p.add_argument("--mimo", action="store_true",
                   help="add the three-axis margins at the surface commands (uniform delay "
                        "margin, ideal and damaged with actuators; singular-value phase margin)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run)


def _parse_list(text: str, flag: str) -> list[float]:
    values = []
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        try:
            v = float(item)
        except ValueError:
            raise UserError(f"{flag}: {item!r} is not a number; give comma-separated "
                            "non-negative numbers, e.g. 10,100,1000") from None
        if not (math.isfinite(v) and v >= 0.0):
            raise UserError(f"{flag}: {item!r} must be a non-negative finite number")
        values.append(v)
    if not values:
        raise UserError(f"{flag}: give at least one value, e.g. 10,100,1000")
    return values


def _check_flag(flag: str, value: float | None) -> None:
    if value is not None and not (math.isfinite(value) and value > 0.0):
        raise UserError(f"{flag} must be a positive number, got {value:g}")


def _scenario_values(args) -> dict:
    """PI gains, Q weight, target margin and gamma of the axis from the scenario, if given."""
    if not args.scenario:
        if args.overrides:
            raise UserError("--set needs a SCENARIO to override")
        return {}
    try:
        from gtm_adaptive.scenario import load_scenario
    except ImportError as exc:
        raise UserError(f"cannot read SCENARIO {args.scenario}: scenario support failed to "
                        f"load ({exc}); give the gains with --omega-n/--zeta or --kp/--ki") \
            from None
    scn = load_scenario(args.scenario, overrides=args.overrides)
    j = AXES.index(args.axis)
    return {
        "kp": float(scn.controller.kp[j]),
        "ki": float(scn.controller.ki[j]),
        "q": float(scn.controller.lyapunov_q[j]),
        "target": float(scn.tuner.target_pm_deg),
        "gamma": float(scn.adaptation.gamma[j]),
        "source": str(args.scenario),
    }


def _gains(args) -> dict:
    for flag, value in (("--omega-n", args.omega_n), ("--zeta", args.zeta), ("--kp", args.kp),
                        ("--ki", args.ki), ("--q", args.q_weight), ("--alpha0", args.alpha0)):
        _check_flag(flag, value)
    scn = _scenario_values(args)
    omega_n = args.omega_n if args.omega_n is not None else DEFAULT_OMEGA_N[args.axis]
    zeta = args.zeta if args.zeta is not None else 1.0 / math.sqrt(2.0)
    if scn and args.omega_n is None and args.zeta is None:
        kp, ki = scn["kp"], scn["ki"]
        omega_n = zeta = None
    else:
        kp, ki = blsa.pi_gains(omega_n, zeta)
    if args.kp is not None:
        kp = args.kp
    if args.ki is not None:
        ki = args.ki
    if args.kp is not None or args.ki is not None:
        omega_n = zeta = None
    q = args.q_weight if args.q_weight is not None else scn.get("q", 1.0)
    loop = AxisLoop.from_gains(kp, ki, q)
    target = args.target_pm if args.target_pm is not None else scn.get(
        "target", DEFAULT_TARGET_PM_DEG)
    return {"axis": args.axis, "kp": kp, "ki": ki, "omega_n": omega_n, "zeta": zeta, "q": q,
            "p12": loop.p12, "p22": loop.p22, "target_pm_deg": target,
            "scenario": scn.get("source"), "scenario_gamma": scn.get("gamma")}


def run(args) -> int:
    g = _gains(args)
    kp, ki, p12, p22 = g["kp"], g["ki"], g["p12"], g["p22"]
    alpha0 = None if args.gamma_alpha0 else (
        args.alpha0 if args.alpha0 is not None else DEFAULT_ALPHA0)
    if args.gamma_alpha0 and args.alpha0 is not None:
        raise UserError("--alpha0 and --gamma-alpha0 exclude each other: the table is against "
                        "Gamma at one alpha0, or against the product Gamma*alpha0")
    if args.gammas:
        grid = _parse_list(args.gammas, "--gammas")
    else:
        grid = list(GAMMA_ALPHA0_GRID if alpha0 is None else GAMMA_GRID)
    limit = blsa.max_phase_margin(kp, ki, p12, p22)
    try:
        target = blsa.solve_gamma_alpha0(g["target_pm_deg"], kp, ki, p12, p22)
    except blsa.UnreachableMarginError as exc:
        if args.target_pm is None and g["scenario"]:
            where = f"tuner.target_pm_deg of {g['scenario']} (or give --target-pm)"
        elif args.target_pm is None:
            where = f"--target-pm (default {DEFAULT_TARGET_PM_DEG:g})"
        else:
            where = "--target-pm"
        raise blsa.UnreachableMarginError(f"{where}: {exc}") from None
    rows = blsa.margins_table(kp, ki, p12, p22, grid, alpha0=alpha0)
    plants = _off_nominal(args, rows, g) if args.off_nominal else None
    three = _mimo(args, rows) if args.mimo else None
    if args.plot:
        _plot(Path(args.plot), g, alpha0 if alpha0 is not None else DEFAULT_ALPHA0, limit,
              target)
    if args.json:
        from gtm_adaptive.commands._common import print_json

        out = {
            "axis": g["axis"],
            "gains": {k: g[k] for k in ("kp", "ki", "omega_n", "zeta", "q", "p12", "p22")},
            "scenario": g["scenario"],
            "abscissa": "gamma_alpha0" if alpha0 is None else "gamma",
            "alpha0": alpha0,
            "pm_max_deg": limit.pm_deg,
            "pm_max_wg_rad_s": limit.wg_rad_s,
            "pm_max_tdm_s": limit.tdm_s,
            "target": {
                "pm_deg": target.pm_deg,
                "gamma_alpha0": target.gamma_alpha0,
                "wg_rad_s": target.wg_rad_s,
                "tdm_s": target.tdm_s,
                "gamma": None if alpha0 is None else target.gamma_alpha0 / alpha0,
            },
            "rows": rows,
            "off_nominal_plant": plants,
            "mimo": three,
            "plot": args.plot,
        }
        print_json(out)
        return 0
    _print_text(g, alpha0, limit, target, rows, args.plot, plants, three)
    return 0


def _mimo(args, rows: list[dict]) -> dict:
    """Add the three-axis margins (:func:`gtm_adaptive.mimo.mimo_margins`) to every row."""
    from gtm_adaptive import mimo
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    path = args.scenario or default_scenario_path()
    sc = load_scenario(path, overrides=args.overrides if args.scenario else ())
    for r in rows:
        g = r["gamma_alpha0"]
        r["mimo_ideal"] = mimo.scenario_margins(sc, g).as_dict()
        r["mimo_ideal_lags"] = mimo.scenario_margins(sc, g, lags=True).as_dict()
        r["mimo_damaged"] = mimo.scenario_margins(sc, g, damaged=True, lags=True).as_dict()
    return {"scenario": str(path), **LoopConstants.from_controller(sc.controller).keywords(),
            "actuator_bandwidth_rad_s": float(sc.aircraft.actuator_bandwidth_rad_s),
            "hold_s": sc.dt_s}


def _off_nominal(args, rows: list[dict], g: dict) -> dict:
    """Add eq 29's margins, with the damaged aircraft's own linearization, to every row."""
    from gtm_adaptive.assembly import damaged_model, nominal_model
    from gtm_adaptive.scenario import default_scenario_path, load_scenario

    sc = (load_scenario(args.scenario, overrides=args.overrides) if args.scenario
          else load_scenario(default_scenario_path()))
    j = AXES.index(g["axis"])
    nominal, damaged = nominal_model(sc), damaged_model(sc)
    plant = {"a_true": float(damaged.A1[j, j]), "b_true": float(damaged.B[j, j]),
             "a_nom": float(nominal.A1[j, j]), "b_nom": float(nominal.B[j, j])}
    for r in rows:
        m = blsa.offnominal_margins(g["kp"], g["ki"], r["gamma_alpha0"], g["p12"], g["p22"],
                                    **plant)
        r["pm_offnominal_deg"] = m.pm_deg
        r["tdm_offnominal_s"] = m.tdm_s
    return plant


def _print_text(g, alpha0, limit, target, rows, plot, plants=None, three=None) -> None:
    axis = g["axis"]
    print(f"BLSA margins of the ideal open loop G*(s) (eq 30), {AXIS_NAMES[axis]} axis ({axis})")
    src = f" from {g['scenario']}" if g["scenario"] else ""
    design = (f" (w_n = {g['omega_n']:g} rad/s, zeta = {g['zeta']:.4g})"
              if g["omega_n"] is not None else "")
    print(f"  gains{src}: k_p = {g['kp']:.5g}, k_i = {g['ki']:.5g}{design}; Q = {g['q']:g} I "
          f"-> P12 = {g['p12']:.5g}, P22 = {g['p22']:.5g}")
    print(f"  largest reachable phase margin (Gamma*alpha0 -> 0, Fig 4): {limit.pm_deg:.2f} deg "
          f"at w_g = {limit.wg_rad_s:.3f} rad/s, TDM {limit.tdm_s:.3f} s")
    line = (f"  target {target.pm_deg:g} deg: Gamma*alpha0 = {target.gamma_alpha0:.2f}, "
            f"w_g = {target.wg_rad_s:.3f} rad/s, TDM {target.tdm_s:.3f} s")
    if alpha0 is not None:
        line += f"; Gamma = {target.gamma_alpha0 / alpha0:.4g} at alpha0 = {alpha0:g}"
    print(line)
    print()
    if plants:
        print(f"  off-nominal loop (eq 29), damaged aircraft: a = {plants['a_true']:.4g} 1/s, "
              f"b = {plants['b_true']:.4g}; nominal a* = {plants['a_nom']:.4g} 1/s, "
              f"b* = {plants['b_nom']:.4g} (rad/s^2 per rad)")
    if three:
        print(f"  three axes at the surface commands (gains of {three['scenario']}): TDM 3ax = "
              "delay common to the three channels: ideal plant; ideal plant and damaged model "
              f"with {three['actuator_bandwidth_rad_s']:g} rad/s actuators and half a "
              f"{three['hold_s'] * 1000:.2f} ms hold; sv-PM = simultaneous phase margin of the "
              "damaged loop")
    extra_h = (f" {'PM eq 29':>9} {'TDM eq 29':>9}" if plants else "") + (
        f" {'TDM 3ax':>8} {'+lags':>8} {'TDM 3ax':>8} {'sv-PM':>6}" if three else "")
    extra_u = (f" {'(deg)':>9} {'(s)':>9}" if plants else "") + (
        f" {'ideal':>8} {'ideal':>8} {'damaged':>8} {'(deg)':>6}" if three else "")

    def _num(v, spec: str, width: int) -> str:
        return f"{v:{width}{spec}}" if v is not None else f"{'-':>{width}}"

    def extra(r) -> str:
        text = f" {r['pm_offnominal_deg']:9.2f} {r['tdm_offnominal_s']:9.4f}" if plants else ""
        if three:
            i, il, d = r["mimo_ideal"], r["mimo_ideal_lags"], r["mimo_damaged"]
            text += (f" {_num(i['tdm_s'], '.4f', 8)} {_num(il['tdm_s'], '.4f', 8)} "
                     f"{_num(d['tdm_s'], '.4f', 8)} {_num(d['sv_pm_deg'], '.1f', 6)}")
        return text

    if alpha0 is not None:
        print(f"  Fig 2 at alpha0 = {alpha0:g}")
        print(f"  {'Gamma':>10} {'Gamma*alpha0':>13} {'phase margin':>13} {'w_g':>9} "
              f"{'TDM':>8}{extra_h}")
        print(f"  {'':>10} {'':>13} {'(deg)':>13} {'(rad/s)':>9} {'(s)':>8}{extra_u}")
        for r in rows:
            print(f"  {r['gamma']:10.4g} {r['gamma_alpha0']:13.4g} {r['pm_deg']:13.2f} "
                  f"{r['wg_rad_s']:9.3f} {r['tdm_s']:8.4f}{extra(r)}")
    else:
        print(f"  {'Gamma*alpha0':>13} {'phase margin':>13} {'w_g':>9} {'TDM':>8}{extra_h}")
        print(f"  {'':>13} {'(deg)':>13} {'(rad/s)':>9} {'(s)':>8}{extra_u}")
        for r in rows:
            print(f"  {r['gamma_alpha0']:13.4g} {r['pm_deg']:13.2f} {r['wg_rad_s']:9.3f} "
                  f"{r['tdm_s']:8.4f}{extra(r)}")
    if plot:
        print(f"\n  plot: {plot}")


def draw_fig2(ax_pm, ax_tdm, g: dict, alpha0: float, limit, target) -> None:
    """Fig 2: phase margin (``ax_pm``) and time-delay margin (``ax_tdm``) against Gamma.

    ``g`` holds the axis' ``kp``, ``ki``, ``p12``, ``p22`` and the scenario's fixed
    ``scenario_gamma`` (marked; the paper's 1000 when None); ``limit`` and ``target`` are
    :class:`~gtm_adaptive.blsa.Margins`.
    """
    import numpy as np

    kp, ki, p12, p22 = g["kp"], g["ki"], g["p12"], g["p22"]
    gammas = np.logspace(0, 4, 300)
    rows = blsa.margins_table(kp, ki, p12, p22, gammas, alpha0=alpha0)
    pm = np.array([r["pm_deg"] for r in rows])
    tdm = np.array([r["tdm_s"] for r in rows])
    fixed = g["scenario_gamma"] or PAPER_FIXED_GAMMA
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



def draw_fig4(ax_curves, ax_limit, g: dict, limit, target) -> None:
    """Fig 4: the curves of eqs 31 and 32 (``ax_curves``) and phi_m against Gamma*alpha0."""
    import numpy as np
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    plt = pyplot()
    kp, ki, p12, p22 = g["kp"], g["ki"], g["p12"], g["p22"]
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



def _plot(path: Path, g: dict, alpha0: float, limit, target) -> None:
    if path.suffix.lower() != ".png":
        raise UserError(f"--plot: {path} must be a .png file")
    if not path.parent.exists():
        raise UserError(f"--plot: folder {path.parent} does not exist")
    plt = pyplot()
    fig, ax = plt.subplots(2, 2, figsize=(12, 8.5))
    fig.suptitle(f"BLSA margins of G*(s), {AXIS_NAMES[g['axis']]} axis: k_p = {g['kp']:.4g}, "
                 f"k_i = {g['ki']:.4g}, P12 = {g['p12']:.4g}, P22 = {g['p22']:.4g}")
    draw_fig2(ax[0, 0], ax[0, 1], g, alpha0, limit, target)
    draw_fig4(ax[1, 0], ax[1, 1], g, limit, target)
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=110)
    except OSError as exc:
        raise UserError(f"--plot: cannot write {path}: {exc}") from None
    finally:
        plt.close(fig)
