"""Write a scenario's aircraft, air and instruments as a plain JSBSim script.

The script flies what JSBSim alone can fly of a scenario: the aircraft's actuator settings and
instruments (``Systems/sensors.xml``), the damage, the trim (JSBSim's full trim), then, after the
trim, the turbulence (with its seed), the 1 - cos gusts at their start times and a wind ramp
(JSBSim's own ``FG_RAMP``), with every control held at its trim value: the flight-control
computer is Python and is not in it. The values are the scenario's, resolved by the same
assembly that builds a flight, so the script and ``gtm-adaptive fly`` put the same properties in
the same aircraft. It writes ``<scenario>.csv`` (state, the disturbance, the instruments'
measurements at 60 Hz). Straight trims only (a turn is trimmed in mode 5 with its bank, which a
script's simple trim does not do), and no steady wind (the flight puts the trimmed aircraft in it
through the initial condition, which a script cannot do after its trim).

The shipped script is ``aircraft/gtm/scripts/turbulence_moderate.xml``, of
``scenarios/turbulence_moderate.toml``. Run from the repository root::

    python tools/scenario_script.py            # rewrite the shipped scripts
    python tools/scenario_script.py --check    # exit 1 if one differs from what it writes
    python tools/scenario_script.py scenarios/x.toml --out aircraft/gtm/scripts/x.xml

and fly it with the jsbsim package's runner (aircraft/gtm/README.md).
"""

from __future__ import annotations

import argparse
import sys
import textwrap
from pathlib import Path
from xml.sax.saxutils import escape

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "aircraft" / "gtm" / "scripts"
#: The scripts this tool owns: scenario file -> script file.
SHIPPED = {ROOT / "scenarios" / "turbulence_moderate.toml": SCRIPTS / "turbulence_moderate.xml"}

#: What the script writes at 60 Hz.
OUTPUTS = (
    "damage/state",
    "velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec",
    "aero/alpha-rad", "aero/beta-rad", "attitude/phi-rad", "attitude/theta-rad",
    "attitude/psi-rad", "position/h-sl-ft", "velocities/vt-fps",
    "sensors/p-rad_sec", "sensors/q-rad_sec", "sensors/r-rad_sec", "sensors/alpha-rad",
    "sensors/beta-rad", "sensors/phi-rad",
    "atmosphere/wind-north-fps", "atmosphere/wind-east-fps",
    "atmosphere/total-wind-north-fps", "atmosphere/total-wind-east-fps",
    "atmosphere/total-wind-down-fps",
    "atmosphere/turb-north-fps", "atmosphere/turb-east-fps", "atmosphere/turb-down-fps",
    "atmosphere/p-turb-rad_sec", "atmosphere/q-turb-rad_sec", "atmosphere/r-turb-rad_sec",
    "fcs/left-aileron-pos-rad", "fcs/elevator-pos-rad", "fcs/rudder-pos-rad",
)


class Unscriptable(ValueError):
    """The scenario has what a plain script cannot fly."""


def _value(v: float) -> str:
    return repr(float(v))


def _sets(props: dict[str, float], pad: str = "      ") -> list[str]:
    return [f'{pad}<set name="{escape(k)}" value="{_value(v)}"/>' for k, v in props.items()]


def script(scenario_path: Path) -> str:
    """The script of a scenario file."""
    from gtm_adaptive import assembly
    from gtm_adaptive.plant import atmosphere as air
    from gtm_adaptive.plant.damage import CASE_CMD, SEVERITY_CMD, TRIGGER_TIME
    from gtm_adaptive.scenario import load_scenario

    sc = load_scenario(scenario_path)
    condition = assembly.flight_condition(sc)
    if condition.bank_deg != 0.0:
        raise Unscriptable(f"{scenario_path.name}: trim.bank_deg = {condition.bank_deg:g}: a turn "
                           "is trimmed in JSBSim's mode 5, which a script's simple trim is not")
    atmosphere = assembly.atmosphere_of(sc)
    if atmosphere.wind.steady_ned_fps != (0.0, 0.0):
        raise Unscriptable(f"{scenario_path.name}: atmosphere.wind.speed_kt = "
                           f"{sc.atmosphere.wind.speed_kt:g}: a steady wind is set through the "
                           "initial condition after the trim, which a script cannot do")
    ic = {"ic/h-sl-ft": condition.altitude_ft}
    ic.update({"ic/mach": condition.mach} if condition.mach is not None
              else {"ic/vc-kts": condition.kcas})
    ic["ic/gamma-deg"] = condition.gamma_deg
    before = dict(sc.aircraft.jsbsim_properties())
    instruments = assembly.instruments_of(sc)
    if instruments is not None:
        before.update(instruments.properties())
    damage = assembly.damage_of(sc)
    if damage is not None:
        before.update({CASE_CMD: float(damage.case.number), TRIGGER_TIME: sc.damage.time_s,
                       SEVERITY_CMD: damage.severity})
    dt = sc.dt_s
    name = scenario_path.stem
    about = (f"The scenario {scenario_path.name} in plain JSBSim, with every control held at its "
             "trim value (the flight-control computer is not in it): "
             f"{sc.description or name}. Run it with the jsbsim command of the jsbsim Python "
             "package, its root option set to the folder holding aircraft/gtm "
             f"(aircraft/gtm/README.md). It writes {name}.csv (the state, the disturbance and "
             "the instruments' measurements at 60 Hz) in the output folder. Written by "
             f"tools/scenario_script.py from scenarios/{scenario_path.name} (do not edit).")
    lines = ['<?xml version="1.0"?>', "<!--",
             *textwrap.wrap(escape(about).replace("--", "- -"), width=100, initial_indent="  ",
                            subsequent_indent="  ", break_on_hyphens=False),
             "-->",
             f'<runscript name="GTM-like twin-jet, {escape(name)}, controls held">',
             '  <use aircraft="gtm" initialize="damage_case_init"/>',
             "",
             f'  <run start="0.0" end="{_value(sc.duration_s)}" dt="{dt:.10f}">',
             '    <event name="Aircraft, instruments, damage and trim">',
             "      <condition> simulation/sim-time-sec ge 0.0 </condition>",
             *_sets(before), *_sets(ic),
             '      <set name="simulation/do_simple_trim" value="1"/>',
             "      <notify>",
             "        <property>aero/alpha-deg</property>",
             "        <property>fcs/throttle-cmd-norm[0]</property>",
             "        <property>fcs/stabilizer-pos-rad</property>",
             "      </notify>",
             "    </event>"]
    turbulence = atmosphere.turbulence.properties()
    if turbulence:
        lines += ['    <event name="Turbulence, after the trim">',
                  "      <condition> simulation/sim-time-sec ge 0.0 </condition>",
                  *_sets(turbulence), "    </event>"]
    for i, g in enumerate(atmosphere.gusts):
        lines += [f'    <event name="1 - cos gust {i}">',
                  (f"      <condition> simulation/sim-time-sec ge {_value(g.start_s - dt / 2)} "
                   "</condition>"), *_sets(g.properties()), "    </event>"]
    w = atmosphere.wind
    if w.ramp_start_s is not None:
        north, east = air.wind_ned_fps(w.ramp_to_from_deg, w.ramp_to_speed_kt)
        tc = max(w.ramp_duration_s, dt)
        lines += ['    <event name="Wind ramp">',
                  (f"      <condition> simulation/sim-time-sec ge {_value(w.ramp_start_s)} "
                   "</condition>"),
                  *(f'      <set name="{p}" value="{_value(v)}" action="FG_RAMP" '
                    f'tc="{_value(tc)}"/>' for p, v in zip(air.WIND[:2], (north, east))),
                  "    </event>"]
    if damage is not None:
        lines += ['    <event name="Damage">',
                  f"      <condition> {damage.case.state_property} gt 0.0 </condition>",
                  "      <notify>", "        <property>velocities/p-rad_sec</property>",
                  "      </notify>", "    </event>"]
    lines += ["  </run>", "", f'  <output name="{name}.csv" type="CSV" rate="60">',
              *(f"    <property>{p}</property>" for p in OUTPUTS), "  </output>", "</runscript>"]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", help="a scenario file (default: the shipped ones)")
    ap.add_argument("--out", help="the script to write (with a scenario)")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 if a shipped script differs from what this tool writes")
    args = ap.parse_args(argv)
    if args.scenario:
        targets = {Path(args.scenario).resolve(): Path(args.out) if args.out
                   else SCRIPTS / (Path(args.scenario).stem + ".xml")}
    else:
        targets = SHIPPED
    try:
        texts = {out: script(src) for src, out in targets.items()}
    except Unscriptable as exc:
        print(f"scenario_script: {exc}", file=sys.stderr)
        return 2
    stale = [p for p, t in texts.items() if not p.exists() or p.read_text() != t]
    if args.check:
        for p in stale:
            print(f"{p} is out of date: run python tools/scenario_script.py")
        return 1 if stale else 0
    for p in stale:
        p.write_text(texts[p])
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
