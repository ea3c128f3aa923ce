"""Write the damage cases' channel and scripts from the registry (``gtm_adaptive.plant.damage``).

The registry (:data:`gtm_adaptive.plant.damage.CASES`) names every case, its release number, a
title and its state property. This tool writes from it, for every registered case:

``Systems/damage.xml``, generated block ``case channel``
    The channel "Damage cases": the clipped severity, one ``<switch>`` per case that sets its
    state property to the severity once the time has reached the trigger while
    ``damage/case-cmd`` is its number, and ``damage/state``, the sum of the states (one of them
    at most is nonzero).
``scripts/damage_case_<name>.xml``
    The case as a plain JSBSim script: trim at the design point (``damage_case_init.xml``), the
    case at 2 s with every control held, 20 s of flight written to ``damage_case_<name>.csv``.

The case's aerodynamics (``tools/gtm_aero_tables.py``), its mass model
(``tools/gtm_mass_cases.py``) and its lost surfaces (the hand-written channel "Lost surfaces")
are not written here. Run from the repository root::

    python tools/gtm_damage_cases.py          # rewrite the block and the scripts
    python tools/gtm_damage_cases.py --check  # exit 1 if any of them differs from what it writes
"""

from __future__ import annotations

import argparse
import sys
import textwrap
from pathlib import Path

from generated_blocks import rewrite_block

from gtm_adaptive.plant.damage import CASE_CMD, CASES, STATE, DamageCase, case_names

ROOT = Path(__file__).resolve().parents[1]
AIRCRAFT = ROOT / "aircraft" / "gtm"
DAMAGE_XML = AIRCRAFT / "Systems" / "damage.xml"
SCRIPTS = AIRCRAFT / "scripts"
#: The scripts this tool owns: ``SCRIPT.format(name=...)`` in :data:`SCRIPTS`.
SCRIPT = "damage_case_{name}.xml"

TOOL = Path(__file__).name

#: The time of the damage in the scripts, s, and the end of their flight.
SCRIPT_TRIGGER_S = 2.0
SCRIPT_END_S = 20.0
#: What the scripts write (at 60 Hz) besides the case's own state property, which comes third.
SCRIPT_OUTPUTS_BEFORE = (CASE_CMD, STATE)
SCRIPT_OUTPUTS_AFTER = (
    "velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec",
    "attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad",
    "aero/alpha-rad", "aero/beta-rad", "position/h-sl-ft", "velocities/vc-kts",
    "inertia/weight-lbs", "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in",
    "inertia/ixx-slugs_ft2", "inertia/iyy-slugs_ft2", "inertia/izz-slugs_ft2",
    "fcs/left-aileron-pos-rad", "fcs/right-aileron-pos-rad", "fcs/left-elevator-pos-rad",
    "fcs/right-elevator-pos-rad", "fcs/elevator-pos-rad", "fcs/stabilizer-pos-rad",
    "fcs/rudder-pos-rad", "fcs/throttle-cmd-norm[0]",
)


def registered() -> list[DamageCase]:
    """The registered cases in the release's order."""
    return [CASES[name] for name in case_names()]


def case_channel(pad: str) -> list[str]:
    """The channel "Damage cases" at indent ``pad``: the severity, a state per case, the sum."""
    out = [f'{pad}<channel name="Damage cases" execute="damage/update">',
           (f"{pad}  <!-- Each case's state: the severity (0..1) from the trigger on while "
            f"{CASE_CMD} is its number, else 0 -->"),
           f'{pad}  <pure_gain name="damage/severity">',
           f"{pad}    <input>damage/severity-cmd</input>",
           f"{pad}    <gain>1.0</gain>",
           f"{pad}    <clipto>",
           f"{pad}      <min>0.0</min>",
           f"{pad}      <max>1.0</max>",
           f"{pad}    </clipto>",
           f"{pad}  </pure_gain>"]
    for case in registered():
        out += [f"{pad}  <!-- case {case.number} ({case.name}): {case.title} -->",
                f'{pad}  <switch name="{case.state_property}">',
                f'{pad}    <default value="0.0"/>',
                f'{pad}    <test logic="AND" value="damage/severity">',
                f"{pad}      simulation/sim-time-sec GE damage/trigger-time-s",
                f"{pad}      {CASE_CMD} EQ {case.number}",
                f"{pad}    </test>",
                f"{pad}  </switch>"]
    out += [f"{pad}  <!-- {STATE}: the armed case's state (the others are 0) -->",
            f'{pad}  <summer name="{STATE}">']
    out += [f"{pad}    <input>{case.state_property}</input>" for case in registered()]
    out += [f"{pad}  </summer>", f"{pad}</channel>"]
    return out


def script(case: DamageCase) -> str:
    """The text of ``scripts/damage_case_<name>.xml`` for ``case``."""
    csv = f"damage_case_{case.name}.csv"
    about = (f"Damage case {case.number} ({case.name}) in plain JSBSim: {case.title}. The "
             "GTM-like twin-jet, trimmed at 15,000 ft, Mach 0.6, is damaged at "
             f"t = {SCRIPT_TRIGGER_S:g} s with every control held at its trim value. Run it with "
             "the jsbsim command of the jsbsim Python package, its root option set to the folder "
             "holding aircraft/gtm (the command line and what the flight shows are in "
             f"aircraft/gtm/README.md). It writes {csv} (the state, the damage and the mass "
             "properties at 60 Hz) in the output folder. Written by tools/gtm_damage_cases.py "
             "from gtm_adaptive.plant.damage.CASES (do not edit).")
    outputs = [*SCRIPT_OUTPUTS_BEFORE, case.state_property, *SCRIPT_OUTPUTS_AFTER]
    lines = ['<?xml version="1.0"?>', "<!--",
             *textwrap.wrap(about, width=100, initial_indent="  ", subsequent_indent="  ",
                           break_on_hyphens=False),
             "-->",
             (f'<runscript name="GTM-like twin-jet, damage case {case.number} ({case.title}), '
              'controls held">'),
             '  <use aircraft="gtm" initialize="damage_case_init"/>',
             "",
             f'  <run start="0.0" end="{SCRIPT_END_S:.1f}" dt="0.0083333333">',
             '    <event name="Trim at the design point">',
             "      <condition> simulation/sim-time-sec ge 0.0 </condition>",
             f'      <set name="{CASE_CMD}" value="{case.number}"/>',
             f'      <set name="damage/trigger-time-s" value="{SCRIPT_TRIGGER_S:.1f}"/>',
             '      <set name="damage/severity-cmd" value="1.0"/>',
             '      <set name="simulation/do_simple_trim" value="1"/>',
             "      <notify>",
             "        <property>aero/alpha-deg</property>",
             "        <property>fcs/throttle-cmd-norm[0]</property>",
             "        <property>fcs/stabilizer-pos-rad</property>",
             "      </notify>",
             "    </event>",
             '    <event name="Damage">',
             f"      <condition> {case.state_property} gt 0.0 </condition>",
             "      <notify>",
             "        <property>inertia/weight-lbs</property>",
             "        <property>inertia/cg-x-in</property>",
             "        <property>inertia/cg-y-in</property>",
             "      </notify>",
             "    </event>",
             '    <event name="Two seconds later">',
             (f"      <condition> simulation/sim-time-sec ge {SCRIPT_TRIGGER_S + 2.0:.1f} "
              "</condition>"),
             "      <notify>",
             "        <property>velocities/p-rad_sec</property>",
             "        <property>velocities/q-rad_sec</property>",
             "        <property>velocities/r-rad_sec</property>",
             "        <property>attitude/phi-deg</property>",
             "        <property>aero/beta-deg</property>",
             "      </notify>",
             "    </event>",
             "  </run>",
             "",
             f'  <output name="{csv}" type="CSV" rate="60">',
             *(f"    <property>{p}</property>" for p in outputs),
             "  </output>",
             "</runscript>"]
    return "\n".join(lines) + "\n"


def render() -> dict[Path, str | None]:
    """Every file this tool owns and the text it writes there (``None``: a script of a case that
    is no longer registered, to be removed)."""
    out: dict[Path, str | None] = {DAMAGE_XML: rewrite_block(
        DAMAGE_XML.read_text(), TOOL, "case channel", case_channel, DAMAGE_XML)}
    for case in registered():
        out[SCRIPTS / SCRIPT.format(name=case.name)] = script(case)
    for path in sorted(SCRIPTS.glob(SCRIPT.format(name="*"))):
        out.setdefault(path, None)
    return out


def stale(rendered: dict[Path, str | None]) -> list[Path]:
    """The files of ``rendered`` whose text on disk differs from it (or that should not exist)."""
    out = []
    for path, text in rendered.items():
        on_disk = path.read_text() if path.exists() else None
        if on_disk != text:
            out.append(path)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if the case channel or a case's script is not what this "
                             "tool writes")
    args = parser.parse_args(argv)
    rendered = render()
    old = stale(rendered)
    if args.check:
        for path in old:
            print(f"{path.relative_to(ROOT)} is out of date: run python tools/gtm_damage_cases.py")
        if not old:
            print(f"{DAMAGE_XML.relative_to(ROOT)} (case channel) and the {len(CASES)} scripts "
                  "are up to date")
        return 1 if old else 0
    for path in old:
        text = rendered[path]
        if text is None:
            path.unlink()
            print(f"removed {path.relative_to(ROOT)} (no such case registered)")
        else:
            path.write_text(text)
            print(f"wrote {path.relative_to(ROOT)}")
    if not old:
        print("nothing to write: every file is up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
