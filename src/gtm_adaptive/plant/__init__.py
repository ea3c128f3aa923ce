"""The plant: the GTM-like twin-jet in JSBSim, its trim and its linear angular-rate model."""

from __future__ import annotations

from gtm_adaptive.plant.linearize import RateModel, linearize, rate_model_from_fdm
from gtm_adaptive.plant.model import (
    AeroCoefficients,
    FlightCondition,
    aero_coefficients,
    command_scales_rad,
    load_fdm,
    quiet,
    set_condition,
    set_damage,
)
from gtm_adaptive.plant.trim import TrimResult, trim

__all__ = [
    "AeroCoefficients",
    "FlightCondition",
    "RateModel",
    "TrimResult",
    "aero_coefficients",
    "command_scales_rad",
    "linearize",
    "load_fdm",
    "quiet",
    "rate_model_from_fdm",
    "set_condition",
    "set_damage",
    "trim",
]
