"""The damage cases the aircraft carries: one registry entry each, picked by ``damage.case``.

Every case lives inside the aircraft (``aircraft/gtm/``): a JSBSim system arms it from three
properties, the same for every case, and reports it in a property of its own. This registry
names the cases and those properties, so that the scenario, the flight, trim and linearize take
a case by name; a new case is one aircraft system file and one entry in :data:`CASES`.

Arming properties (inputs of the aircraft):

``damage/case-cmd``
    Which case, numbered as NASA's GTM simulation release numbers them (0: none).
``damage/severity-cmd``
    0..1, scaling every increment of the case (1: the full case).
``damage/trigger-time-s``
    Simulation time at which the damage happens (1e9: never).
"""

from __future__ import annotations

from dataclasses import dataclass

CASE_CMD = "damage/case-cmd"
SEVERITY_CMD = "damage/severity-cmd"
TRIGGER_TIME = "damage/trigger-time-s"
NEVER_S = 1.0e9


@dataclass(frozen=True)
class DamageCase:
    """One damage case of the aircraft.

    Attributes
    ----------
    name : str
        The scenario's ``damage.case`` value.
    number : int
        ``damage/case-cmd`` value: the release's case number.
    title : str
        One line for listings and reports.
    state_property : str
        The aircraft property that reports the damage: 0 before it, the severity after.
    """

    name: str
    number: int
    title: str
    state_property: str


#: The cases the aircraft carries, by name. The default is :data:`DEFAULT_CASE`.
CASES: dict[str, DamageCase] = {
    c.name: c for c in (
        DamageCase("left_wingtip", 4, "25 % of the left wing (tip) lost, with its aileron",
                   "damage/left-wingtip-loss"),
    )
}
DEFAULT_CASE = "left_wingtip"


def case_names() -> tuple[str, ...]:
    """The registered case names, in the release's order."""
    return tuple(sorted(CASES, key=lambda n: CASES[n].number))


def get_case(name: str) -> DamageCase:
    """The case called ``name``.

    Raises
    ------
    KeyError
        For a name that is not registered (the message lists the registered ones).
    """
    try:
        return CASES[name]
    except KeyError:
        raise KeyError(f"unknown damage case {name!r}; known: {', '.join(case_names())}") \
            from None


def arm(fdm, case: DamageCase | None, *, severity: float = 1.0,
        trigger_time_s: float | None = None) -> None:
    """Write the arming properties: ``case`` at ``severity`` from ``trigger_time_s`` on.

    ``case=None`` or ``trigger_time_s=None`` leaves the aircraft undamaged for the flight.
    """
    fdm[CASE_CMD] = float(case.number) if case is not None else 0.0
    fdm[SEVERITY_CMD] = float(severity)
    fdm[TRIGGER_TIME] = (NEVER_S if case is None or trigger_time_s is None
                         else float(trigger_time_s))
