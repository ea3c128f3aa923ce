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

``--law LAW`` gives the same against the gain of another adaptive law (default: SCENARIO's
``adaptation.law``, or mrac): for the MRAC family (sigma, emod, projection, ocm) the margins of
its linear equivalent over a window, eq 27 with the law's leakage, against Gamma, with MRAC's
G* beside them; for l1 the margins of its loop L0(s) against the filter bandwidth omega_c
(``--gammas`` then lists omega_c in rad/s). The law's own keys come from SCENARIO (``--set
adaptation.ocm.nu=1``); e-modification's leakage also takes the window mean of ``|e'Pb|``
(``--abs-epb``, default 0, where it is MRAC's).

Every number has an allowed range: the PI design and gains, the Lyapunov weight, Gamma and the
target margin those of the same scenario keys (Gamma also 0), 1e-06 <= alpha0 <= 1e4; a value
outside it is refused with its range. The analysis is the library's (gtm_adaptive.margins,
gtm_adaptive.plots.margins); this command parses the flags and prints.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from gtm_adaptive import blsa, margins
from gtm_adaptive.commands._common import add_figure_arguments, figure_options, plain_text
from gtm_adaptive.errors import UserError
from gtm_adaptive.fcc.laws import DEFAULT_LAW, law_module, law_names
from gtm_adaptive.margins import AXES, AXIS_NAMES, DEFAULT_TARGET_PM_DEG

#: The flag of each input, named in error messages.
LABELS = {"omega_n": "--omega-n", "zeta": "--zeta", "kp": "--kp", "ki": "--ki", "q": "--q",
          "target_pm_deg": "--target-pm", "alpha0": "--alpha0", "grid": "--gammas",
          "abs_epb": "--abs-epb"}


def add_parser(subparsers) -> None:
    p = subparsers.add_parser(
        "margins",
        help="BLSA phase and time-delay margins against the adaptive gain (Figs 2 and 4)",
        description=plain_text(__doc__.split("\n\n", 1)[1]) if __doc__ else None,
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
                   help="window mean of beta'beta for the Gamma table (default: SCENARIO's "
                        "adaptation.basis_scale squared, the alpha0 its flight measures: 0.36 "
                        "for the shipped scenarios)")
    p.add_argument("--gamma-alpha0", action="store_true",
                   help="tabulate against the product Gamma*alpha0 instead of Gamma")
    p.add_argument("--gammas", metavar="LIST",
                   help="comma-separated values of Gamma (or of Gamma*alpha0 with "
                        "--gamma-alpha0; of omega_c in rad/s with --law l1) for the table")
    p.add_argument("--target-pm", type=float, metavar="DEG",
                   help=f"target phase margin to solve for (default {DEFAULT_TARGET_PM_DEG:g} "
                        "deg, or the scenario's tuner.target_pm_deg)")
    p.add_argument("--plot", metavar="FILE", help="draw Figs 2 and 4 into this file (.png, "
                   ".pdf or .svg; or a name and --format)")
    add_figure_arguments(p, "--plot's file")
    p.add_argument("--off-nominal", action="store_true",
                   help="add the margins of the off-nominal open loop (eq 29) of the damaged "
                        "aircraft, from JSBSim's linearizations of the damaged and undamaged "
                        "aircraft at the scenario's trim (or the design point)")
    p.add_argument("--mimo", action="store_true",
                   help="add the three-axis margins at the surface commands (uniform delay "
                        "margin, ideal and damaged with actuators; singular-value phase margin)")
    p.add_argument("--law", choices=law_names(), metavar="LAW",
                   help="the adaptive law whose margins to give, one of "
                        f"{', '.join(law_names())} (default: SCENARIO's adaptation.law, or "
                        "mrac); its keys come from SCENARIO and --set")
    p.add_argument("--abs-epb", type=float, metavar="X",
                   help="emod only: the window mean of |e'Pb| in its leakage mu Gamma "
                        "mean|e'Pb| (default 0, where its linear equivalent is MRAC's)")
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


def _scenario(args):
    """The scenario of SCENARIO and --set, or None."""
    if not args.scenario:
        if args.overrides:
            raise UserError("--set needs a SCENARIO to override")
        return None
    from gtm_adaptive.scenario import load_scenario

    return load_scenario(args.scenario, overrides=args.overrides)


def default_alpha0(scenario) -> tuple[float, str]:
    """The alpha0 of the Gamma table when ``--alpha0`` is not given, and where it comes from:
    the scenario's (default: the shipped default scenario's) ``basis_scale ** 2``, which is the
    window mean of ``beta' beta`` its flight measures (the bias neuron's share; the tuner's
    first window reads it before the damage) and the alpha0 its tuner designs with."""
    if scenario is None:
        from gtm_adaptive.scenario import default_scenario_path, load_scenario

        scenario = load_scenario(default_scenario_path())
        where = "the default scenario's"
    else:
        where = "SCENARIO's"
    s = scenario.adaptation.basis_scale
    return s * s, (f"{where} adaptation.basis_scale^2 = {s:g}^2, the alpha0 its flight "
                   "measures; --alpha0 sets another")


def _plot_target(args) -> tuple[str | None, str, int | None]:
    """``--plot``'s file (its suffix the format's), the format and the dpi."""
    if not args.plot:
        if args.figure_format or args.dpi is not None:
            raise UserError("--format and --dpi: only with --plot FILE")
        return None, "png", None
    fmt, dpi = figure_options(args, "--plot", args.plot)
    path = args.plot if Path(args.plot).suffix.lower() == f".{fmt}" else f"{args.plot}.{fmt}"
    return path, fmt, dpi


def run(args) -> int:
    margins.check("alpha0", args.alpha0, "--alpha0")
    args.plot, args.plot_format, args.plot_dpi = _plot_target(args)
    scenario = _scenario(args)
    g = margins.axis_gains(args.axis, scenario=scenario, source=args.scenario,
                           omega_n=args.omega_n, zeta=args.zeta, kp=args.kp, ki=args.ki,
                           q=args.q_weight, target_pm_deg=args.target_pm, labels=LABELS)
    law = args.law or (scenario.adaptation.law if scenario is not None else DEFAULT_LAW)
    if law != DEFAULT_LAW:
        return _run_law(args, scenario, g, law)
    if args.abs_epb is not None:
        raise UserError("--abs-epb applies to --law emod only (its leakage mu Gamma "
                        "mean|e'Pb|); the mrac law has no such term")
    alpha0, args.alpha0_source = (None, None) if args.gamma_alpha0 else (
        (args.alpha0, "--alpha0") if args.alpha0 is not None else default_alpha0(scenario))
    if args.gamma_alpha0 and args.alpha0 is not None:
        raise UserError("--alpha0 and --gamma-alpha0 exclude each other: the table is against "
                        "Gamma at one alpha0, or against the product Gamma*alpha0")
    if args.gammas:
        grid = _parse_list(args.gammas, "--gammas")
    else:
        grid = list(margins.GAMMA_ALPHA0_GRID if alpha0 is None else margins.GAMMA_GRID)
    limit = margins.reachable_limit(g)
    try:
        target = margins.target_margins(g)
    except blsa.UnreachableMarginError as exc:
        raise _unreachable(args, g, exc) from None
    rows = margins.table(g, grid, alpha0, labels=LABELS)
    plants = three = None
    if args.off_nominal or args.mimo:
        from gtm_adaptive.scenario import default_scenario_path, load_scenario

        path = args.scenario or default_scenario_path()
        loop_scenario = scenario if scenario is not None else load_scenario(path)
        if args.off_nominal:
            plants = margins.off_nominal_plant(g.axis, loop_scenario)
            margins.add_off_nominal(rows, g, plants)
        if args.mimo:
            three = margins.add_three_axis(rows, loop_scenario, path)
    if args.plot:
        _plot(args, g, alpha0 if alpha0 is not None else default_alpha0(scenario)[0], limit,
              target)
    if args.json:
        from gtm_adaptive.commands._common import print_json

        out = {
            "axis": g.axis,
            "law": law,
            "law_title": law_module(law).TITLE,
            "law_settings": {},
            "abs_epb": None,
            "gains": g.as_dict(),
            "scenario": g.scenario,
            "abscissa": "gamma_alpha0" if alpha0 is None else "gamma",
            "alpha0": alpha0,
            "alpha0_source": args.alpha0_source,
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
    _print_text(g, alpha0, limit, target, rows, args.plot, plants, three, args.alpha0_source)
    return 0


def _unreachable(args, g, exc) -> blsa.UnreachableMarginError:
    """The target's error, naming where the target came from."""
    if args.target_pm is None and g.scenario:
        where = f"tuner.target_pm_deg of {g.scenario} (or give --target-pm)"
    elif args.target_pm is None:
        where = f"--target-pm (default {DEFAULT_TARGET_PM_DEG:g})"
    else:
        where = "--target-pm"
    return blsa.UnreachableMarginError(f"{where}: {exc}")


def _run_law(args, scenario, g, law: str) -> int:
    """``--law`` for a law other than MRAC: its margins against its own gain."""
    for flag, given in (("--off-nominal", args.off_nominal), ("--mimo", args.mimo)):
        if given:
            raise UserError(f"{flag} analyses MRAC's linear equivalent (eq 27); it is not "
                            f"available with --law {law} (use --law mrac)")
    settings = scenario.adaptation.law_settings(law) if scenario is not None else {}
    la = margins.law_axis(g, law, settings, abs_epb=args.abs_epb, labels=LABELS)
    if la.filtered and (args.alpha0 is not None or args.gamma_alpha0):
        flag = "--alpha0" if args.alpha0 is not None else "--gamma-alpha0"
        raise UserError(f"{flag}: the {law} law's gain is the filter bandwidth omega_c, which "
                        "no alpha0 scales; give omega_c values with --gammas")
    if args.gamma_alpha0 and args.alpha0 is not None:
        raise UserError("--alpha0 and --gamma-alpha0 exclude each other: the table is against "
                        "Gamma at one alpha0, or against the product Gamma*alpha0")
    if la.filtered or args.gamma_alpha0:
        alpha0, args.alpha0_source = None, None
    else:
        alpha0, args.alpha0_source = ((args.alpha0, "--alpha0") if args.alpha0 is not None
                                      else default_alpha0(scenario))
    if args.gammas:
        grid = _parse_list(args.gammas, "--gammas")
    elif la.filtered:
        grid = list(margins.OMEGA_C_GRID)
    else:
        grid = list(margins.GAMMA_ALPHA0_GRID if alpha0 is None else margins.GAMMA_GRID)
    rows = margins.law_table(la, grid, alpha0, labels=LABELS)
    limit = margins.law_limit(la)
    bounds = ((scenario.tuner.gamma_min, scenario.tuner.gamma_max) if scenario is not None
              else margins.DEFAULT_GAMMA_BOUNDS)
    try:
        target = margins.law_target(la, alpha0, bounds)
    except blsa.UnreachableMarginError as exc:
        raise _unreachable(args, g, exc) from None
    if args.plot:
        _plot_law(args, la, alpha0, limit, target)
    if args.json:
        from gtm_adaptive.commands._common import print_json

        t = target.margins
        print_json({
            "axis": g.axis,
            "law": law,
            "law_title": la.title,
            "law_settings": la.settings,
            "abs_epb": la.abs_epb,
            "gains": g.as_dict(),
            "scenario": g.scenario,
            "abscissa": ("omega_c_rad_s" if la.filtered else
                         "gamma_alpha0" if alpha0 is None else "gamma"),
            "alpha0": alpha0,
            "alpha0_source": args.alpha0_source,
            "pm_max_deg": limit.pm_deg,
            "pm_max_wg_rad_s": limit.wg_rad_s,
            "pm_max_tdm_s": limit.tdm_s,
            "target": {
                "pm_deg": target.target_pm_deg,
                "holds": "tdm_s" if la.filtered else "pm_deg",
                "value": target.target_value,
                "gain": target.gain,
                "every_gain": target.every_gain,
                "gamma_bounds": [target.gamma_min, target.gamma_max],
                "margins": {"pm_deg": t.pm_deg, "wg_rad_s": t.wg_rad_s, "tdm_s": t.tdm_s},
            },
            "rows": rows,
            "plot": args.plot,
        })
        return 0
    _print_law_text(la, alpha0, limit, target, rows, args.plot, args.alpha0_source)
    return 0


def _keys_text(la) -> str:
    keys = ", ".join(f"{k} = {v:g}" for k, v in la.settings.items()) or "none of its own"
    if la.abs_epb is not None:
        keys += f"; window mean |e'Pb| = {la.abs_epb:g}"
    return keys


def _print_law_text(la, alpha0, limit, target, rows, plot, alpha0_source=None) -> None:
    g = la.gains
    src = f" from {g.scenario}" if g.scenario else ""
    t = target.margins
    if la.filtered:
        print(f"Margins of the {la.law} law's loop L0(s) = [(k_p s + k_i)(s + w_c) + w_c s^2] "
              f"/ s^3 against its filter bandwidth w_c, {AXIS_NAMES[g.axis]} axis ({g.axis})")
        print(f"  law: {la.title}; keys{src}: {_keys_text(la)}")
        print(f"  gains{src}: k_p = {g.kp:.5g}, k_i = {g.ki:.5g}")
        print(f"  largest time-delay margin (w_c -> 0, the PI loop): {limit.tdm_s:.4f} s, "
              f"phase margin {limit.pm_deg:.2f} deg at w_g = {limit.wg_rad_s:.3f} rad/s")
        print(f"  target: TDM {target.target_value:.4f} s (for {target.target_pm_deg:g} deg): "
              f"w_c = {target.gain:.4g} rad/s, phase margin {t.pm_deg:.2f} deg, "
              f"w_g = {t.wg_rad_s:.3f} rad/s"
              + (" (held at every w_c of the bracket)" if target.every_gain else ""))
        print()
        print(f"  {'w_c':>10} {'phase margin':>13} {'w_g':>9} {'TDM':>8}")
        print(f"  {'(rad/s)':>10} {'(deg)':>13} {'(rad/s)':>9} {'(s)':>8}")
        for r in rows:
            print(f"  {r['omega_c_rad_s']:10.4g} {r['pm_deg']:13.2f} {r['wg_rad_s']:9.3f} "
                  f"{r['tdm_s']:8.4f}")
    else:
        print(f"BLSA margins of the {la.law} law's linear equivalent (eq 27 with its leakage "
              f"lambda), {AXIS_NAMES[g.axis]} axis ({g.axis})")
        print(f"  law: {la.title}; keys{src}: {_keys_text(la)}")
        print(f"  gains{src}: k_p = {g.kp:.5g}, k_i = {g.ki:.5g}; Q = {g.q:g} I -> "
              f"P12 = {g.p12:.5g}, P22 = {g.p22:.5g}")
        print(f"  largest reachable phase margin: {limit.pm_deg:.2f} deg at w_g = "
              f"{limit.wg_rad_s:.3f} rad/s, TDM {limit.tdm_s:.3f} s")
        name = "Gamma*alpha0" if alpha0 is None else "Gamma"
        at = "" if alpha0 is None else f" at alpha0 = {alpha0:g} ({alpha0_source})"
        line = (f"  target {target.target_pm_deg:g} deg: {name} = {target.gain:.4g}{at}, "
                f"phase margin {t.pm_deg:.2f} deg, w_g = {t.wg_rad_s:.3f} rad/s, "
                f"TDM {t.tdm_s:.3f} s")
        if target.every_gain:
            line += (f" (the margin stays above the target for every {name} up to "
                     f"tuner.gamma_max = {target.gamma_max:g}: the gain of its dip, the end of "
                     "the branch that keeps the delay margin)")
        print(line)
        print()
        head = f"  {'Gamma':>10} " if alpha0 is not None else "  "
        unit = f"  {'':>10} " if alpha0 is not None else "  "
        print(f"{head}{'Gamma*alpha0':>13} {'lambda':>9} {'phase margin':>13} {'w_g':>9} "
              f"{'TDM':>8} {'MRAC PM':>8} {'MRAC TDM':>9}")
        print(f"{unit}{'':>13} {'(1/s)':>9} {'(deg)':>13} {'(rad/s)':>9} {'(s)':>8} "
              f"{'(deg)':>8} {'(s)':>9}")
        for r in rows:
            lead = f"  {r['gamma']:10.4g} " if alpha0 is not None else "  "
            print(f"{lead}{r['gamma_alpha0']:13.4g} {r['leakage_1_s']:9.4g} {r['pm_deg']:13.2f} "
                  f"{r['wg_rad_s']:9.3f} {r['tdm_s']:8.4f} {r['mrac_pm_deg']:8.2f} "
                  f"{r['mrac_tdm_s']:9.4f}")
    if plot:
        print(f"\n  plot: {plot}")


def _print_text(g, alpha0, limit, target, rows, plot, plants=None, three=None,
                alpha0_source=None) -> None:
    print(f"BLSA margins of the ideal open loop G*(s) (eq 30), {AXIS_NAMES[g.axis]} axis "
          f"({g.axis})")
    src = f" from {g.scenario}" if g.scenario else ""
    design = (f" (w_n = {g.omega_n:g} rad/s, zeta = {g.zeta:.4g})"
              if g.omega_n is not None else "")
    print(f"  gains{src}: k_p = {g.kp:.5g}, k_i = {g.ki:.5g}{design}; Q = {g.q:g} I "
          f"-> P12 = {g.p12:.5g}, P22 = {g.p22:.5g}")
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
        print(f"  Fig 2 at alpha0 = {alpha0:g} ({alpha0_source})")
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


def _check_plot_path(path: Path) -> None:
    if not path.parent.exists():
        raise UserError(f"--plot: folder {path.parent} does not exist")


def _plot(args, g, alpha0: float, limit, target) -> None:
    from gtm_adaptive.plots import output
    from gtm_adaptive.plots.margins import margins_figure

    path = Path(args.plot)
    _check_plot_path(path)
    try:
        with output(args.plot_format, args.plot_dpi):
            margins_figure(path, g, alpha0, limit, target)
    except OSError as exc:
        raise UserError(f"--plot: cannot write {path}: {exc}") from None


def _plot_law(args, la, alpha0, limit, target) -> None:
    from gtm_adaptive.plots import output
    from gtm_adaptive.plots.margins import law_margins_figure

    path = Path(args.plot)
    _check_plot_path(path)
    try:
        with output(args.plot_format, args.plot_dpi):
            law_margins_figure(path, la, alpha0, limit, target)
    except OSError as exc:
        raise UserError(f"--plot: cannot write {path}: {exc}") from None
