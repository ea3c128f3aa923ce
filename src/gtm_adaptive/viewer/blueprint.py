"""Layout of the Rerun viewer for a flight: which entity goes in which plot.

Entity paths (all time plots under ``/plots``; every time plot also holds a ``damage`` marker,
a vertical red line at the damage time spanning the plot's data):

- ``/plots/rate/<axis>``  rate command, reference and actual (and measured, when the FCC read
  something else than the truth), deg/s
- ``/plots/error``        tracking errors omega_m - omega per axis, deg/s
- ``/plots/uad``          adaptive signal u_ad per axis, deg/s^2
- ``/plots/surfaces``     surface deflections, deg
- ``/plots/attitude``     alpha, beta, phi, theta, deg
- ``/plots/gamma``        adaptive gain Gamma per axis
- ``/plots/alpha0/<axis>`` tuner window alpha0 per tuned axis
- ``/plots/pm/<axis>``    phase-margin estimate per tuned axis, deg, and ``/plots/pm/target``
- ``/plots/tdm/<axis>``   time-delay-margin estimate per tuned axis, s
- ``/plots/air/velocity`` the air's velocity: turbulence, 1 - cos gust and wind (north, east,
  down), ft/s; ``/plots/air/rates`` the turbulence rates p, q, r, deg/s (flights not in still
  air)
- ``/world/aircraft``     attitude (quaternion per step) of a box-and-arrows aircraft body
- ``/events``             text log of the flight events
"""

from __future__ import annotations

import rerun.blueprint as rrb

from gtm_adaptive.flightdata import AXES

TIMELINE = "sim_time"

RATE_PLOTS = {a: f"/plots/rate/{a}" for a in AXES}
ERROR_PLOT = "/plots/error"
UAD_PLOT = "/plots/uad"
SURFACE_PLOT = "/plots/surfaces"
ATTITUDE_PLOT = "/plots/attitude"
GAMMA_PLOT = "/plots/gamma"
ALPHA0_PLOT = "/plots/alpha0"
PM_PLOT = "/plots/pm"
TDM_PLOT = "/plots/tdm"
AIR_VELOCITY_PLOT = "/plots/air/velocity"
AIR_RATES_PLOT = "/plots/air/rates"
WORLD = "/world"
AIRCRAFT = "/world/aircraft"
EVENTS = "/events"
SCENARIO_DOC = "/scenario"

TIME_PLOTS = (*RATE_PLOTS.values(), ERROR_PLOT, UAD_PLOT, SURFACE_PLOT, ATTITUDE_PLOT,
              GAMMA_PLOT, ALPHA0_PLOT, PM_PLOT, TDM_PLOT, AIR_VELOCITY_PLOT, AIR_RATES_PLOT)
"""Every time plot; each gets a damage marker entity ``<plot>/damage``."""

AXIS_NAMES = {"p": "roll rate p", "q": "pitch rate q", "r": "yaw rate r"}


def _plot(origin: str, name: str) -> rrb.TimeSeriesView:
    return rrb.TimeSeriesView(origin=origin, contents="$origin/**", name=name,
                              plot_legend=rrb.PlotLegend(corner=rrb.Corner2D.LeftTop))


#: Where the 3D view's eye starts, in the world's north-east-down metres: behind the aircraft
#: (which sits at the origin and only turns), to its left and above it, the body's 6 m span and
#: 5.6 m length filling the view.
EYE_POSITION = (-13.0, -9.0, -6.0)


def aircraft_eye() -> rrb.EyeControls3D:
    """The 3D view's eye: orbiting the aircraft (tracked), up the world's up (-down)."""
    return rrb.EyeControls3D(kind=rrb.Eye3DKind.Orbital, position=EYE_POSITION,
                             look_target=(0.0, 0.0, 0.0), eye_up=(0.0, 0.0, -1.0),
                             tracking_entity=AIRCRAFT)


def flight_blueprint(air: bool = False) -> rrb.Blueprint:
    """The viewer layout: tracking on the left, adaptation in the middle, margins and 3D right;
    with ``air`` (a flight not in still air) the disturbance is a tab beside the attitude, the
    one shown."""
    air_tab = [rrb.Vertical(
        _plot(AIR_VELOCITY_PLOT, "air velocity: turbulence, gust, wind (ft/s, north-east-down)"),
        _plot(AIR_RATES_PLOT, "turbulence rates (deg/s)"),
        name="air")] if air else []
    tracking = rrb.Vertical(
        *(_plot(RATE_PLOTS[a], f"{AXIS_NAMES[a]}: command, reference, actual (deg/s)")
          for a in AXES),
        _plot(ERROR_PLOT, "tracking error omega_m - omega (deg/s)"),
        name="Tracking",
    )
    adaptation = rrb.Vertical(
        _plot(UAD_PLOT, "adaptive signal u_ad (deg/s^2)"),
        _plot(SURFACE_PLOT, "surface deflections (deg)"),
        _plot(GAMMA_PLOT, "adaptive gain Gamma"),
        _plot(ALPHA0_PLOT, "tuner window alpha0"),
        name="Adaptation",
    )
    margins = rrb.Vertical(
        _plot(PM_PLOT, "phase-margin estimate and target (deg)"),
        _plot(TDM_PLOT, "time-delay-margin estimate (s)"),
        rrb.Spatial3DView(origin=WORLD, name="attitude", eye_controls=aircraft_eye()),
        rrb.Tabs(
            _plot(ATTITUDE_PLOT, "alpha, beta, phi, theta (deg)"),
            *air_tab,
            rrb.TextLogView(origin=EVENTS, name="events"),
            rrb.TextDocumentView(origin=SCENARIO_DOC, name="scenario"),
            active_tab=1 if air else None,  # the air tab, second
        ),
        row_shares=[1, 1, 1.4, 1],
        name="Margins and attitude",
    )
    return rrb.Blueprint(
        rrb.Horizontal(tracking, adaptation, margins, column_shares=[1, 1, 1]),
        rrb.TimePanel(state="collapsed", timeline=TIMELINE),  # simulation time, not log time
        collapse_panels=True,
    )
