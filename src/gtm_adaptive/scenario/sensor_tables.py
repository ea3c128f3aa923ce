"""The scenario table of what the FCC measures: ``[sensors]`` (the aircraft's instruments of
``Systems/sensors.xml`` and their GTM T2 figures, :mod:`gtm_adaptive.plant.instruments`)."""

from __future__ import annotations

from typing import Any

from gtm_adaptive.parameters import (
    Derived,
    TableObject,
    choice,
    flag,
    integer,
    number,
    table,
)
from gtm_adaptive.scenario.constants import AXES
from gtm_adaptive.tomltext import number_text


def _instrument(signal: str, what: str, unit: str, lo: float, hi: float) -> Any:
    """An error figure of one instrument: its default the ``sensors.model``'s figure."""
    def default(values, signal=signal, what=what):
        from gtm_adaptive.plant.instruments import GTM_T2

        return GTM_T2[what][signal] if values["model"] == "gtm_t2" else 0.0

    from gtm_adaptive.plant.instruments import GTM_T2

    figure = GTM_T2[what][signal]
    name = {"noise": "white-noise standard deviation", "bias": "bias"}[what]
    return number(Derived(f"`{number_text(figure)}` with gtm_t2, `0` with ideal", default),
                  f"The {name} of the measured {SIGNAL_NAMES[signal]} (model gtm_t2; the "
                  "default is GTM DesignSim's T2 figure).", unit, lo, hi)


SIGNAL_NAMES = {"p": "roll rate", "q": "pitch rate", "r": "yaw rate", "alpha": "angle of attack",
                "beta": "sideslip", "phi": "bank"}
#: The keys of the instruments' errors, by (what, signal).
INSTRUMENT_KEYS = {(what, s): f"{s}_{what}_{'deg_s' if s in AXES else 'deg'}"
                   for what in ("noise", "bias") for s in SIGNAL_NAMES}


def _check_instruments(sc, ctx) -> None:
    if sc.sensors.model != "ideal":
        return
    for key in INSTRUMENT_KEYS.values():
        if ctx.given(f"sensors.{key}") and getattr(sc.sensors, key) != 0.0:
            raise ctx.error(f"sensors.{key}", "is an error of the aircraft's instruments, which "
                            "sensors.model = \"ideal\" does not fly (the FCC reads the truth); "
                            "allowed: with sensors.model = \"gtm_t2\", or 0")


@table("sensors", "what the FCC measures: the aircraft's instruments (built in JSBSim) and any "
       "noise added to them.", checks=(_check_instruments,))
class Sensors(TableObject):
    model: str = choice("ideal", ("ideal", "gtm_t2"),
                        "ideal: the FCC reads the truth (the state after each step); gtm_t2: it "
                        "reads the aircraft's instruments, built in its JSBSim model "
                        "(Systems/sensors.xml): p, q, r and bank from an inertial unit, alpha "
                        "and beta from air-data vanes, each the truth plus seeded white noise "
                        "and a bias, GTM DesignSim's figures from T2 flight data by default "
                        "(each replaceable by the keys below). The measured alpha and beta are "
                        "of the step before (JSBSim computes them after its flight-control "
                        "system, where the instruments run).")
    seed: int = integer(0, "Seed of every noise of the measurements: each instrument's own "
                        "stream is drawn from it (numpy SeedSequence), and the added noise's "
                        "generator is seeded with it.", "", 0, 2**63 - 1)
    p_noise_deg_s: float = _instrument("p", "noise", "deg/s", 0.0, 10.0)
    q_noise_deg_s: float = _instrument("q", "noise", "deg/s", 0.0, 10.0)
    r_noise_deg_s: float = _instrument("r", "noise", "deg/s", 0.0, 10.0)
    alpha_noise_deg: float = _instrument("alpha", "noise", "deg", 0.0, 5.0)
    beta_noise_deg: float = _instrument("beta", "noise", "deg", 0.0, 5.0)
    phi_noise_deg: float = _instrument("phi", "noise", "deg", 0.0, 5.0)
    p_bias_deg_s: float = _instrument("p", "bias", "deg/s", -10.0, 10.0)
    q_bias_deg_s: float = _instrument("q", "bias", "deg/s", -10.0, 10.0)
    r_bias_deg_s: float = _instrument("r", "bias", "deg/s", -10.0, 10.0)
    alpha_bias_deg: float = _instrument("alpha", "bias", "deg", -5.0, 5.0)
    beta_bias_deg: float = _instrument("beta", "bias", "deg", -5.0, 5.0)
    phi_bias_deg: float = _instrument("phi", "bias", "deg", -5.0, 5.0)
    noise: bool = flag(False, "Add seeded white noise to what the FCC reads (after the "
                       "instruments, if any), on every plant, the linear rate model too.")
    rate_noise_rad_s: float = number(1.0e-4, "Standard deviation of the added body-rate noise.",
                                     "rad/s", 0.0, 1.0)
    angle_noise_rad: float = number(1.0e-4, "Standard deviation of the added angle (alpha, "
                                    "beta, bank) noise.", "rad", 0.0, 1.0)

    def instrument_figures(self) -> tuple[dict[str, float], dict[str, float]]:
        """The instruments' noise and bias by signal, deg and deg/s (as the keys give them)."""
        return ({s: getattr(self, INSTRUMENT_KEYS["noise", s]) for s in SIGNAL_NAMES},
                {s: getattr(self, INSTRUMENT_KEYS["bias", s]) for s in SIGNAL_NAMES})


