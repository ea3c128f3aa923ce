"""Trim of the GTM-like twin-jet with JSBSim's own trim routine (``FGTrim``).

JSBSim's full trim (mode 1) balances the six body accelerations with angle of attack, throttle,
pitch trim, bank, aileron and rudder, at the flight-path angle of the initial condition (level,
or a steady climb or descent). Its turn trim (mode 5, for a condition with a bank) holds the
bank and balances the side force with the sideslip instead; before each axis it sets the body
rates of a steady coordinated turn, ``psi_dot = g tan(phi) / V_t``,
``[p, q, r] = psi_dot [-sin(theta), cos(theta) sin(phi), cos(theta) cos(phi)]``, so the trimmed
aircraft turns at those rates (:attr:`TrimResult.p_deg_s`, ...). Its pitch control is the
pitch-trim command, which in this aircraft drives the horizontal stabilizer alone: with the
elevator command held at zero, the stabilizer carries the whole pitching moment and the elevator
is exactly zero at trim, leaving the elevator's full travel to the flight-control computer.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import jsbsim

from gtm_adaptive.errors import TrimError
from gtm_adaptive.plant import model
from gtm_adaptive.plant.damage import NEVER_S, TRIGGER_TIME, Damage, arm

FT_TO_M = 0.3048
TRIM_FULL = int(jsbsim.TrimMode.FULL)  # FGTrim's tFull (1): all six accelerations
TRIM_TURN = int(jsbsim.TrimMode.TURN)  # FGTrim's tTurn (5): a steady turn at the initial bank
ACCEL_TOLERANCE_SI = 1.0e-3  # m/s^2 and rad/s^2
ANGLE_TOLERANCE_DEG = 0.01  # bank and flight path of a manoeuvring trim against the condition


@dataclass(frozen=True)
class TrimResult:
    """A trimmed flight condition.

    Angles in degrees, surfaces in degrees of their own deflection (``aileron_deg`` is the
    right-aileron-equivalent roll command, > 0 rolling right), throttle in norm (0..1), the
    residual accelerations in ft/s^2 (``udot``, ``vdot``, ``wdot``) and rad/s^2 (``pdot``,
    ``qdot``, ``rdot``). ``gamma_deg`` is the flight-path angle and ``p_deg_s``, ``q_deg_s``,
    ``r_deg_s`` the body rates of the trim (zero unless it is a turn).
    """

    alpha_deg: float
    beta_deg: float
    theta_deg: float
    phi_deg: float
    throttle: float
    elevator_deg: float
    stabilizer_deg: float
    aileron_deg: float
    rudder_deg: float
    mach: float
    altitude_ft: float
    weight_lbs: float
    vt_fps: float
    vc_kts: float
    qbar_psf: float
    CL: float
    damaged: bool
    damage_case: str | None
    damage_severity: float
    udot: float
    vdot: float
    wdot: float
    pdot: float
    qdot: float
    rdot: float
    gamma_deg: float = 0.0
    p_deg_s: float = 0.0
    q_deg_s: float = 0.0
    r_deg_s: float = 0.0

    def as_dict(self) -> dict[str, float | bool]:
        """The result as a plain dictionary (JSON-ready)."""
        return asdict(self)

    def max_residual_si(self) -> float:
        """Largest residual acceleration, m/s^2 or rad/s^2."""
        linear = max(abs(self.udot), abs(self.vdot), abs(self.wdot)) * FT_TO_M
        angular = max(abs(self.pdot), abs(self.qdot), abs(self.rdot))
        return max(linear, angular)


def _explain(condition: model.FlightCondition, damage: Damage | None, messages: list[str],
             reason: str) -> str:
    what = f"damaged ({damage.describe()})" if damage is not None else "undamaged"
    detail = "; ".join(m for m in messages if "trim" in m.lower() or "sorry" in m.lower())
    hints = []
    if "wdot" in detail:
        hints.append("lift cannot balance weight (too slow for the altitude, or beyond CL max)")
    if "udot" in detail:
        hints.append("thrust cannot balance drag")
    if "qdot" in detail:
        hints.append("the stabilizer cannot balance the pitching moment")
    if "pdot" in detail or "rdot" in detail:
        hints.append("aileron, spoilers or rudder cannot balance the rolling/yawing moments")
    text = f"cannot trim the {what} aircraft at {condition.describe()}: {reason}"
    if not hints and messages is not None and reason.lower().startswith("trim failed"):
        hints.append("no balance of lift, thrust and pitching moment was found; the condition is "
                     "likely outside the aircraft's envelope")
    if hints:
        text += " (" + "; ".join(hints) + ")"
    if detail:
        text += f" [JSBSim: {detail}]"
    return text


def trim_rates_rad_s(fdm: jsbsim.FGFDMExec, condition: model.FlightCondition) -> tuple[
        float, float, float]:
    """The body rates ``(p, q, r)`` (rad/s) of a trimmed aircraft: those of its turn, or exactly
    zero when the condition has no bank (a straight trim, where JSBSim's trim sets no rates)."""
    if condition.bank_deg == 0.0:
        return (0.0, 0.0, 0.0)
    return (fdm["velocities/p-rad_sec"], fdm["velocities/q-rad_sec"],
            fdm["velocities/r-rad_sec"])


def read_trim(fdm: jsbsim.FGFDMExec, *, damage: Damage | None,
              condition: model.FlightCondition | None = None) -> TrimResult:
    """Collect the trim quantities of the model's current state.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The aircraft, just trimmed.
    damage : Damage or None
        The damage applied (recorded in the result).
    condition : FlightCondition, optional
        The condition trimmed at (its bank says whether the trim has body rates); default:
        straight flight.

    Returns
    -------
    TrimResult
    """
    deg = math.degrees
    rates = trim_rates_rad_s(fdm, condition or model.FlightCondition())
    scales = model.command_scales_rad(fdm)
    qbar = fdm["aero/qbar-psf"]
    weight = fdm["inertia/weight-lbs"]
    # Lift coefficient from the aerodynamic forces.
    coeffs = model.aero_coefficients(fdm)
    return TrimResult(
        alpha_deg=fdm["aero/alpha-deg"],
        beta_deg=fdm["aero/beta-deg"],
        theta_deg=fdm["attitude/theta-deg"],
        phi_deg=fdm["attitude/phi-deg"],
        throttle=fdm[model.THROTTLE_CMDS[0]],
        elevator_deg=deg(fdm["fcs/elevator-pos-rad"]),
        stabilizer_deg=deg(fdm["fcs/stabilizer-pos-rad"]),
        aileron_deg=deg(fdm[model.AILERON_CMD] * scales[0]),
        rudder_deg=deg(fdm["fcs/rudder-pos-rad"]),
        mach=fdm["velocities/mach"],
        altitude_ft=fdm["position/h-sl-ft"],
        weight_lbs=weight,
        vt_fps=fdm["velocities/vt-fps"],
        vc_kts=fdm["velocities/vc-kts"],
        qbar_psf=qbar,
        CL=float(coeffs.CL),
        damaged=damage is not None,
        damage_case=damage.case.name if damage is not None else None,
        damage_severity=float(damage.severity) if damage is not None else 0.0,
        udot=fdm["accelerations/udot-ft_sec2"],
        vdot=fdm["accelerations/vdot-ft_sec2"],
        wdot=fdm["accelerations/wdot-ft_sec2"],
        pdot=fdm["accelerations/pdot-rad_sec2"],
        qdot=fdm["accelerations/qdot-rad_sec2"],
        rdot=fdm["accelerations/rdot-rad_sec2"],
        gamma_deg=fdm["flight-path/gamma-deg"],
        p_deg_s=deg(rates[0]),
        q_deg_s=deg(rates[1]),
        r_deg_s=deg(rates[2]),
    )


def trim(fdm: jsbsim.FGFDMExec, condition: model.FlightCondition, *,
         damage: Damage | None = None) -> TrimResult:
    """Trim the aircraft in steady flight at a flight condition.

    The model is initialized at the condition (engines running; wings level and a level flight
    path unless the condition has a bank or a flight-path angle) and trimmed with JSBSim's full
    trim, or its turn trim when the condition has a bank. With ``damage`` the case is applied from the
    start (armed with a trigger time in the past) and the trim finds the aileron, rudder, bank
    and sideslip that balance the damaged aircraft. Without it the undamaged aircraft is trimmed
    and a damage armed beforehand (:func:`gtm_adaptive.plant.damage.arm`) stays armed for the
    flight.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A model from :func:`gtm_adaptive.plant.load_fdm`; its state is overwritten.
    condition : FlightCondition
        Altitude, speed, and the bank and flight-path angle of a manoeuvring trim.
    damage : Damage, optional
        Trim the aircraft with this damage case at its severity.

    Returns
    -------
    TrimResult
        The trim; the model is left at the trimmed state, ready to run.

    Raises
    ------
    TrimError
        When JSBSim's trim does not converge or leaves residual accelerations above 1e-3
        (m/s^2, rad/s^2); the message names the condition and the failing balance.
    """
    scheduled = fdm[TRIGGER_TIME]
    if damage is not None:
        arm(fdm, damage, trigger_time_s=-1.0)
    else:
        fdm[TRIGGER_TIME] = NEVER_S
    fdm[model.ELEVATOR_CMD] = 0.0
    fdm[model.AILERON_CMD] = 0.0
    fdm[model.RUDDER_CMD] = 0.0
    fdm[model.PITCH_TRIM_CMD] = 0.0
    fdm[model.LEFT_AILERON_TEST_OFFSET] = 0.0
    for throttle in model.THROTTLE_CMDS:
        fdm[throttle] = 0.5
    model.set_condition(fdm, condition)

    with model.quiet() as messages:
        try:
            fdm.do_trim(TRIM_TURN if condition.bank_deg != 0.0 else TRIM_FULL)
            failed = None
        except jsbsim.TrimFailureError as exc:
            failed = str(exc) or "JSBSim's trim did not converge"
    if failed:
        if damage is None:
            fdm[TRIGGER_TIME] = scheduled
        raise TrimError(_explain(condition, damage, messages, failed))
    result = read_trim(fdm, damage=damage, condition=condition)
    if damage is None:
        fdm[TRIGGER_TIME] = scheduled  # an armed damage stays armed for the flight
    if abs(fdm[model.PITCH_TRIM_CMD]) >= 0.999:
        reason = f"the stabilizer is at its limit ({result.stabilizer_deg:.1f} deg)"
        raise TrimError(_explain(condition, damage, [], reason))
    if result.throttle >= 0.999 or result.throttle <= 1e-3:
        raise TrimError(_explain(condition, damage, [],
                                 f"the throttle is at its limit ({result.throttle:.3f})"))
    # a turn holds its bank; a straight trim leaves the bank to the trim (a damaged aircraft
    # flies straight with a wing down)
    if condition.manoeuvring and (
            (condition.bank_deg != 0.0
             and abs(result.phi_deg - condition.bank_deg) > ANGLE_TOLERANCE_DEG)
            or abs(result.gamma_deg - condition.gamma_deg) > ANGLE_TOLERANCE_DEG):
        raise TrimError(_explain(
            condition, damage, [], f"the trim reached {result.phi_deg:.3f} deg of bank and "
            f"{result.gamma_deg:.3f} deg of flight path, not the condition's"))
    if result.max_residual_si() > ACCEL_TOLERANCE_SI:
        raise TrimError(_explain(
            condition, damage, [],
            f"residual acceleration {result.max_residual_si():.2g} (SI) after trim"))
    return result
