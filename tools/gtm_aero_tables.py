"""Write the GTM database's alpha-beta tables into the aircraft (``aircraft/gtm/gtm.xml``).

The aircraft's static aerodynamics and the damage cases' aerodynamic increments come from
NASA's GTM DesignSim aero database ("version 0.2 with damage", LAR-17625), kept on its own grid
points in ``aircraft/gtm/data/gtm-aero-tables.json``. This tool turns that file into JSBSim
functions and replaces the generated blocks of ``gtm.xml`` with them (21, each between its
markers):

``<C> basic`` (C = CX, CY, CZ, Cl, Cm, Cn)
    The axis function of the clean aircraft's coefficient (``aero/force/X_basic`` ...
    ``aero/moment/Cn_basic``): q-bar S (b, c-bar) times the database's 2-D table over alpha x
    beta on its own breakpoints (``aero/coefficient/<C>_basic``), and for CX, CZ and Cm, beyond
    the database's alpha range (-5 to 16 deg), a stall extension (:data:`STALL_BELOW`,
    :data:`STALL_ABOVE`) on top of the clamped table (``aero/coefficient/<C>_stall``).
``<C> damage``
    The axis function of the active case's static increment (``aero/force/X_damage`` ...):
    q-bar S (b, c-bar) times ``aero/coefficient/<C>_damage``, the case's table over its own
    alpha x beta grid times its state.
``<C>_<rate> factor``, ``<C>_<rate> increment``
    Inside the hand-written rate terms: the rate-damping factors
    (``aero/coefficient/<C>_<rate>_factor``: 1 - state x (1 - scale(alpha))) and the
    rate-derivative increments (``aero/coefficient/<C>_<rate>_increment``: state x
    increment(alpha)).

The cases are those of the registry (``gtm_adaptive.plant.damage.CASES``), each with the entry
of the data file's ``damage_cases`` that has its number. The armed case's table is picked by its
number (a JSBSim ``<switch>`` on ``damage/case-cmd``, which evaluates only the entry it
selects), so that a damaged step evaluates one table per term and no other case's, and an
undamaged step (``damage/state`` = 0) none. Every coefficient is a
named element inside the one function that uses it: it is a property (evaluated when read, from
the same inputs), and costs no caching and no property read of its own each step.

Everything else in ``gtm.xml`` is written by hand. Run from the repository root::

    python tools/gtm_aero_tables.py          # rewrite the blocks
    python tools/gtm_aero_tables.py --check  # exit 1 if gtm.xml differs from what it would write
    python tools/gtm_aero_tables.py --case4  # the figures' case-4 curves against beta = 0
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from generated_blocks import rewrite_block

from gtm_adaptive.plant.damage import CASES, case_names

ROOT = Path(__file__).resolve().parents[1]
AIRCRAFT = ROOT / "aircraft" / "gtm"
DATA = AIRCRAFT / "data" / "gtm-aero-tables.json"
GTM_XML = AIRCRAFT / "gtm.xml"

COEFFICIENTS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
#: Each coefficient's axis function (its name without the _basic / _damage suffix), the
#: dimensional factor it starts with, and the descriptions of its clean-aircraft and damage
#: functions.
AXES = {
    "CX": ("aero/force/X", "aero/qbarS-lbs",
           "Axial force of the clean aircraft (tables and stall extension)",
           "Axial force increment of the active damage case"),
    "CY": ("aero/force/Y", "aero/qbarS-lbs", "Side force of the clean aircraft (tables)",
           "Side force increment of the active damage case"),
    "CZ": ("aero/force/Z", "aero/qbarS-lbs",
           "Normal force of the clean aircraft (tables and stall extension), Z down",
           "Normal force increment of the active damage case"),
    "Cl": ("aero/moment/Cl", "aero/qbarSb-lbsft", "Rolling moment of the clean aircraft (tables)",
           "Rolling moment increment of the active damage case"),
    "Cm": ("aero/moment/Cm", "aero/qbarScbar-lbsft",
           "Pitching moment of the clean aircraft (tables and stall extension)",
           "Pitching moment increment of the active damage case"),
    "Cn": ("aero/moment/Cn", "aero/qbarSb-lbsft", "Yawing moment of the clean aircraft (tables)",
           "Yawing moment increment of the active damage case"),
}
#: The coefficients with a stall extension beyond the tables' alpha range.
STALL_COEFFICIENTS = ("CX", "CZ", "Cm")
#: The order of the rate terms in the generated block (every key the database uses).
RATE_KEYS = ("CX_qhat", "CZ_qhat", "Cm_qhat", "Cl_qhat", "Cl_phat", "Cn_phat",
             "CY_rhat", "Cl_rhat", "Cn_rhat")

#: Beyond the database's alpha range the static coefficients hold the end row's beta shape and
#: follow these beta = 0 curves (CL, CD, Cm): the lift curve bends over past its maximum near
#: 16-18 deg and falls to 0.84 at 30 deg while the normal force stays near 1.0 (CD rising to
#: 0.53), the pitching moment keeps falling at -0.02/deg; below -5 deg the negative lift levels
#: off near -0.68. Inside the range the extension is exactly zero.
STALL_BELOW = ((-15.0, -0.68, 0.200, 0.52), (-10.0, -0.66, 0.095, 0.44),
               (-8.0, -0.60, 0.075, 0.40))
STALL_ABOVE = ((18.0, 0.983, 0.324, -0.36), (20.0, 0.935, 0.356, -0.40),
               (25.0, 0.866, 0.437, -0.50), (30.0, 0.835, 0.534, -0.60))

TOOL = Path(__file__).name
INDENT = "    "


def load(path: Path = DATA) -> dict:
    """The database file as a dictionary (see the keys in the file's ``axes``/``source``)."""
    return json.loads(path.read_text())


def _num(value: float) -> str:
    """A table entry: enough digits to be exact for the database's 5-6 significant figures."""
    text = f"{value:.10g}"
    return "0" if text in ("-0", "0") else text


def _named(name: str | None) -> str:
    return f' name="{name}"' if name else ""


def table_2d(rows_deg: list[float], cols_deg: list[float], values: list[list[float]],
             pad: str, name: str | None = None) -> list[str]:
    """A JSBSim 2-D table over alpha (rows) and beta (columns), degrees; ``name``: its
    property."""
    width = 16
    out = [f"{pad}<table{_named(name)}>",
           f'{pad}  <independentVar lookup="row">aero/alpha-deg</independentVar>',
           f'{pad}  <independentVar lookup="column">aero/beta-deg</independentVar>',
           f"{pad}  <tableData>",
           f"{pad}    {'':>8}" + "".join(f" {_num(b):>{width - 1}}" for b in cols_deg)]
    for a, row in zip(rows_deg, values, strict=True):
        out.append(f"{pad}    {_num(a):>8}" + "".join(f" {_num(v):>{width - 1}}" for v in row))
    out += [f"{pad}  </tableData>", f"{pad}</table>"]
    return out


def table_1d(rows_deg: list[float], values: list[float], pad: str,
             name: str | None = None) -> list[str]:
    """A JSBSim 1-D table over alpha, degrees; ``name``: its property."""
    out = [f"{pad}<table{_named(name)}>",
           f'{pad}  <independentVar lookup="row">aero/alpha-deg</independentVar>',
           f"{pad}  <tableData>"]
    out += [f"{pad}    {_num(a):>8} {_num(v):>14}" for a, v in zip(rows_deg, values, strict=True)]
    out += [f"{pad}  </tableData>", f"{pad}</table>"]
    return out


def basic_axis_block(db: dict, name: str, pad: str) -> list[str]:
    """The axis function of the clean aircraft's coefficient ``name``.

    q-bar S (b, c-bar) times its 2-D table, named ``aero/coefficient/<name>_basic``, plus for
    CX, CZ and Cm the stall extension, ``aero/coefficient/<name>_stall``.
    """
    grid = db["nominal_grid"]
    alphas = grid["alpha_deg"]
    axis, factor, description, _ = AXES[name]
    terms = ([(f"{pad}    <!-- {name}_basic: {name} of the clean aircraft, body axes, about "
               "25 % MAC, stabilizer 0 (database alpha x beta) -->")]
             + table_2d(alphas, grid["beta_deg"], db["nominal"][name], pad + "    ",
                        f"aero/coefficient/{name}_basic"))
    if name in STALL_COEFFICIENTS:
        rows, ext = stall_rows(db)
        terms += ([(f"{pad}    <!-- {name}_stall: {name} beyond the tables' alpha range "
                    f"({_num(alphas[0])} to {_num(alphas[-1])} deg, zero inside): the stall "
                    "extension -->")]
                  + table_1d(rows, ext[name], pad + "    ", f"aero/coefficient/{name}_stall"))
        terms = [f"{pad}    <sum>"] + ["  " + line for line in terms] + [f"{pad}    </sum>"]
    return ([f'{pad}<function name="{axis}_basic">',
             f"{pad}  <description>{description}</description>",
             f"{pad}  <product>",
             f"{pad}    <property>{factor}</property>"]
            + terms + [f"{pad}  </product>", f"{pad}</function>"])


def stall_rows(db: dict) -> tuple[list[float], dict[str, list[float]]]:
    """Alpha breakpoints and the CX, CZ, Cm extension (target minus the clamped table, beta = 0)."""
    grid = db["nominal_grid"]
    alphas, j0 = grid["alpha_deg"], grid["beta_deg"].index(0.0)
    ends = {a: {c: db["nominal"][c][alphas.index(a)][j0] for c in ("CX", "CZ", "Cm")}
            for a in (alphas[0], alphas[-1])}
    rows, ext = [], {"CX": [], "CZ": [], "Cm": []}

    def add(alpha, cl, cd, cm, end):
        s, c = math.sin(math.radians(alpha)), math.cos(math.radians(alpha))
        target = {"CX": cl * s - cd * c, "CZ": -cl * c - cd * s, "Cm": cm}
        rows.append(alpha)
        for k, values in ext.items():
            values.append(round(target[k] - end[k], 6))

    for alpha, cl, cd, cm in STALL_BELOW:
        add(alpha, cl, cd, cm, ends[alphas[0]])
    for alpha in (alphas[0], alphas[-1]):
        rows.append(alpha)
        for values in ext.values():
            values.append(0.0)
    for alpha, cl, cd, cm in STALL_ABOVE:
        add(alpha, cl, cd, cm, ends[alphas[-1]])
    return rows, ext


def _when_damaged(body: list[str], pad: str, otherwise: str, name: str) -> list[str]:
    """``body`` while any case is active (damage/state > 0), else ``otherwise``; ``name``: its
    property."""
    return ([f"{pad}<ifthen{_named(name)}>",
             f"{pad}  <gt><property>damage/state</property><value>0</value></gt>"]
            + body
            + [f"{pad}  <value>{otherwise}</value>", f"{pad}</ifthen>"])


def _by_case(entries: dict[int, list[str]], labels: dict[int, str], pad: str) -> list[str]:
    """The entry of the armed case (``damage/case-cmd``), 0 for a case without one.

    A JSBSim ``<switch>`` evaluates only the entry its index selects. It is read only while a
    case is active, and then the case number is exactly one of the cases (each case's state is
    nonzero only while ``damage/case-cmd`` equals its number), so the index is always in range.
    """
    out = [f"{pad}<switch>",
           f"{pad}  <property>damage/case-cmd</property>",
           f"{pad}  <value>0</value>"]
    for number in range(1, max(labels) + 1):
        if number in labels:
            out.append(f"{pad}  <!-- case {number}: {labels[number]} -->")
        out += entries.get(number, [f"{pad}  <value>0</value>"])
    out += [f"{pad}</switch>"]
    return out


def _state_times(table: list[str], pad: str) -> list[str]:
    """``damage/state`` times ``table`` (written at ``pad`` + 2)."""
    return ([f"{pad}<product>", f"{pad}  <property>damage/state</property>"] + table
            + [f"{pad}</product>"])


def damage_cases(db: dict) -> list[dict]:
    """The data of the registered cases (:data:`gtm_adaptive.plant.damage.CASES`), in the
    release's order; the data file may hold more cases, which the aircraft does not carry.

    Raises
    ------
    SystemExit
        Naming a registered case that the data file has no entry for, or a rate term of its
        entry that is not one of :data:`RATE_KEYS`.
    """
    data = {c["case"]: c for c in db["damage_cases"]}
    out = []
    for name in case_names():
        number = CASES[name].number
        if number not in data:
            raise SystemExit(f"{DATA}: no damage_cases entry with \"case\": {number} "
                             f"(the registered case {name!r})")
        for field in ("rate_damping_scale", "rate_derivative_increment"):
            unknown = sorted(set(data[number].get(field, {})) - set(RATE_KEYS))
            if unknown:
                raise SystemExit(f"{DATA}: case {number} {field}: {', '.join(unknown)} is not a "
                                 f"rate term of the aircraft ({', '.join(RATE_KEYS)})")
        out.append(data[number])
    return out


def _labels(db: dict) -> dict[int, str]:
    return {c["case"]: c["name"] for c in damage_cases(db)}


def damage_axis_block(db: dict, name: str, pad: str) -> list[str]:
    """The axis function of the damage increment of ``name``: q-bar S (b, c-bar) times
    ``aero/coefficient/<name>_damage``, the armed case's state times its table over the case's
    alpha x beta grid, chosen by the case number while a case is active, else 0.

    That is exactly the sum over the cases of each case's state times its table, since one case
    at most is active and its state is then ``damage/state``.
    """
    grid = db["damage_grid"]
    axis, factor, _, description = AXES[name]
    tables = {c["case"]: table_2d(grid["alpha_deg"], grid["beta_deg"],
                                  c["static_increment"][name], pad + "          ")
              for c in damage_cases(db)}
    body = ([f"{pad}      <product>", f"{pad}        <property>damage/state</property>"]
            + _by_case(tables, _labels(db), pad + "        ")
            + [f"{pad}      </product>"])
    return ([f'{pad}<function name="{axis}_damage">',
             f"{pad}  <description>{description}</description>",
             f"{pad}  <product>",
             f"{pad}    <property>{factor}</property>",
             (f"{pad}    <!-- {name}_damage: {name} increment of the active damage case: its "
              "state times its table over the case's alpha x beta grid -->")]
            + _when_damaged(body, pad + "    ", "0", f"aero/coefficient/{name}_damage")
            + [f"{pad}  </product>", f"{pad}</function>"])


def rate_terms(db: dict) -> list[tuple[str, str]]:
    """The rate terms the cases change: (key, "factor" or "increment"), in the database's keys."""
    out = []
    for key in RATE_KEYS:
        for kind, field in (("factor", "rate_damping_scale"),
                            ("increment", "rate_derivative_increment")):
            if any(key in c.get(field, {}) for c in damage_cases(db)):
                out.append((key, kind))
    return out


def rate_block(db: dict, key: str, kind: str, pad: str) -> list[str]:
    """``aero/coefficient/<key>_factor``, the factor on a nominal rate term (1 - the active
    case's state x (1 - scale(alpha)), else 1), or ``<key>_increment``, the increment of its
    derivative (the active case's state x increment(alpha), else 0)."""
    rate_alpha = db["rate_grid"]["alpha_deg"]
    field = "rate_damping_scale" if kind == "factor" else "rate_derivative_increment"
    cases = sorted((c for c in damage_cases(db) if key in c.get(field, {})),
                   key=lambda c: c["case"])
    numbers = ", ".join(str(c["case"]) for c in cases)
    inner = pad + ("    " if kind == "factor" else "  ")
    entries = {c["case"]: _state_times(
        table_1d(rate_alpha, [1.0 - v for v in c[field][key]] if kind == "factor"
                 else c[field][key], inner + "    "), inner + "  ")
               for c in cases}
    if kind == "factor":
        comment = (f"{pad}<!-- {key}_factor: factor on the nominal {key} contribution: 1 - the "
                   f"active case's state x (1 - scale(alpha)), cases {numbers} -->")
        body = ([f"{pad}  <difference>", f"{pad}    <value>1</value>"]
                + _by_case(entries, _labels(db), pad + "    ") + [f"{pad}  </difference>"])
        return [comment] + _when_damaged(body, pad, "1", f"aero/coefficient/{key}_factor")
    comment = (f"{pad}<!-- {key}_increment: increment of the {key} derivative: the active "
               f"case's state x increment(alpha), cases {numbers} -->")
    return [comment] + _when_damaged(_by_case(entries, _labels(db), pad + "  "), pad, "0",
                                     f"aero/coefficient/{key}_increment")


def blocks(db: dict) -> list[tuple[str, object]]:
    """Every generated block: its name and the function that writes it at a given indent."""
    out = []
    for name in COEFFICIENTS:
        out.append((f"{name} basic", lambda pad, n=name: basic_axis_block(db, n, pad)))
        out.append((f"{name} damage", lambda pad, n=name: damage_axis_block(db, n, pad)))
    for key, kind in rate_terms(db):
        out.append((f"{key} {kind}", lambda pad, k=key, t=kind: rate_block(db, k, t, pad)))
    return out


def render(text: str, db: dict) -> str:
    """``gtm.xml``'s text with its generated blocks rewritten from ``db``."""
    for name, write in blocks(db):
        text = rewrite_block(text, TOOL, name, write, GTM_XML)
    return text


def case4_against_figures(db: dict) -> list[str]:
    """Case 4's beta = 0 slice (lift and drag from CX, CZ) against the figures' dmg_* curves.

    The figures' curves are the ones the aircraft flew before the alpha-beta tables: dmg_dCL,
    dCD, dCY, dCl, dCm, dCn over alpha = 0..12 deg and the sideslip derivatives dmg_dCl_beta,
    dmg_dCn_beta.
    """
    fig = {
        "CL": [0.002915, -0.02228, -0.04043, -0.05451, -0.05819, -0.07817, -0.0643],
        "CD": [0.0003966, -0.0009226, -0.0005804, -0.0007638, 0.002034, -0.002226, -0.01134],
        "CY": [-0.0009001, -0.001226, -0.002592, -0.00379, -0.00634, -0.00685, -0.00762],
        "Cl": [0.0006997, -0.005324, -0.01105, -0.01636, -0.02073, -0.02415, -0.02148],
        "Cm": [-0.003443, 0.007222, 0.02097, 0.03042, 0.04148, 0.04597, 0.04416],
        "Cn": [0.0006089, 0.0004501, -0.0004075, -0.00148, -0.002736, -0.002309, -0.0006336],
        "Cl_beta": [0.01164, 0.01144, 0.01167, 0.0109, 0.01184, 0.0148, -0.01168],
        "Cn_beta": [-0.0003951, 0.002775, 0.004141, 0.005025, 0.00434, 0.01331, -0.003602],
    }
    case = next(c for c in db["damage_cases"] if c["case"] == 4)
    inc = case["static_increment"]
    alphas = db["damage_grid"]["alpha_deg"]
    betas = db["damage_grid"]["beta_deg"]
    j0, jp, jm = betas.index(0.0), betas.index(2.0), betas.index(-2.0)
    lines = ["alpha  quantity   figures    table(beta=0)  difference"]
    worst = 0.0
    for i, a in enumerate((0, 2, 4, 6, 8, 10, 12)):
        k = alphas.index(float(a))
        s, c = math.sin(math.radians(a)), math.cos(math.radians(a))
        cx, cz = inc["CX"][k][j0], inc["CZ"][k][j0]
        table = {"CL": -cz * c + cx * s, "CD": -cx * c - cz * s, "CY": inc["CY"][k][j0],
                 "Cl": inc["Cl"][k][j0], "Cm": inc["Cm"][k][j0], "Cn": inc["Cn"][k][j0],
                 "Cl_beta": (inc["Cl"][k][jp] - inc["Cl"][k][jm]) / math.radians(4.0),
                 "Cn_beta": (inc["Cn"][k][jp] - inc["Cn"][k][jm]) / math.radians(4.0)}
        for q, v in table.items():
            diff = v - fig[q][i]
            worst = max(worst, abs(diff))
            lines.append(f"{a:5d}  {q:8s} {fig[q][i]:10.5f} {v:14.5f} {diff:12.2e}")
    lines.append(f"largest difference: {worst:.2e}")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if gtm.xml is not what this tool writes")
    parser.add_argument("--case4", action="store_true",
                        help="print case 4's beta = 0 slice against the figures' curves")
    args = parser.parse_args(argv)
    db = load()
    if args.case4:
        print("\n".join(case4_against_figures(db)))
        return 0
    text = GTM_XML.read_text()
    new = render(text, db)
    if args.check:
        if new != text:
            print(f"{GTM_XML} is out of date: run python tools/gtm_aero_tables.py")
            return 1
        print(f"{GTM_XML} is up to date")
        return 0
    GTM_XML.write_text(new)
    print(f"wrote the generated blocks of {GTM_XML}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
