"""The damage cases the aircraft carries: one registry entry each, picked by ``damage.case``.

Every case lives inside the aircraft (``aircraft/gtm/``): a JSBSim system arms it from three
properties, the same for every case, and reports it in a property of its own. This registry
names the cases and those properties, so that the scenario, the flight, trim and linearize take
a case by name. A new case is one entry in :data:`CASES` and its data (its aerodynamic
increments and mass figures in ``aircraft/gtm/data/gtm-aero-tables.json``, the part it loses in
the mass tool's table, a lost control surface in the damage system's hand-written channel "Lost
surfaces" if it has one); the aircraft's generators write the rest from them
(``aircraft/gtm/README.md``, "A new damage case", gives the steps).

Arming properties (inputs of the aircraft):

``damage/case-cmd``
    Which case, numbered as NASA's GTM simulation release numbers them (0: none).
``damage/severity-cmd``
    0..1, scaling every increment of the case (1: the full case).
``damage/trigger-time-s``
    Simulation time at which the damage happens (1e9: never).

The aircraft also reports ``damage/state``: the state property of whichever case is armed
(:data:`STATE`). Without a ``damage/case-cmd`` written, the aircraft arms case 4 (the wing tip),
so that a trigger time alone flies the default case.
"""

from __future__ import annotations

from dataclasses import dataclass

CASE_CMD = "damage/case-cmd"
SEVERITY_CMD = "damage/severity-cmd"
TRIGGER_TIME = "damage/trigger-time-s"
NEVER_S = 1.0e9
STATE = "damage/state"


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
        DamageCase("rudder", 1, "rudder lost", "damage/rudder-loss"),
        DamageCase("vertical_tail", 2, "vertical tail lost, with the rudder",
                   "damage/vertical-tail-loss"),
        DamageCase("left_outboard_flap", 3, "left outboard flap lost",
                   "damage/left-outboard-flap-loss"),
        DamageCase("left_wingtip", 4, "25 % of the left wing (tip) lost, with its aileron",
                   "damage/left-wingtip-loss"),
        DamageCase("left_elevator", 5, "left elevator lost", "damage/left-elevator-loss"),
        DamageCase("left_stabilizer", 6, "left horizontal stabilizer lost, with its elevator",
                   "damage/left-stabilizer-loss"),
    )
}
DEFAULT_CASE = "left_wingtip"


@dataclass(frozen=True)
class Damage:
    """A damage case at a severity: what trim, linearize and the flight are given.

    Attributes
    ----------
    case : DamageCase
    severity : float
        0..1, scaling every increment of the case.
    """

    case: DamageCase
    severity: float = 1.0

    def __post_init__(self) -> None:
        if not 0.0 <= float(self.severity) <= 1.0:
            raise ValueError(f"damage severity must be in [0, 1], got {self.severity!r}")

    @classmethod
    def named(cls, name: str, severity: float = 1.0) -> Damage:
        """``Damage(get_case(name), severity)``."""
        return cls(get_case(name), float(severity))

    def describe(self) -> str:
        """A short text such as ``left_wingtip at severity 0.5``."""
        return (self.case.name if self.severity == 1.0
                else f"{self.case.name} at severity {self.severity:g}")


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


def arm(fdm, damage: Damage | None, trigger_time_s: float | None = None) -> None:
    """Write the arming properties: ``damage`` from ``trigger_time_s`` on.

    ``damage=None`` or ``trigger_time_s=None`` leaves the aircraft undamaged for the flight (the
    case and severity are still written, so the aircraft reports the case it would fly).
    """
    fdm[CASE_CMD] = float(damage.case.number) if damage is not None else 0.0
    fdm[SEVERITY_CMD] = float(damage.severity) if damage is not None else 1.0
    fdm[TRIGGER_TIME] = (NEVER_S if damage is None or trigger_time_s is None
                         else float(trigger_time_s))
