"""Mass, CG and inertia of the damage cases: point masses solved from the release's figures.

NASA's GTM simulation gives, for each damage case, ten mass figures: the weight change, the CG
shift (3) and the inertia change (Ixx, Iyy, Izz, Ixz, Iyz, Ixy), scaled to full size in
``aircraft/gtm/data/gtm-aero-tables.json`` (``full_scale``). This tool builds the point masses
that reproduce them and writes them into the aircraft:

- every lost part is three point masses of a third of its weight. Their centroid lies on the
  major principal axis of the part's second moment (about the nominal CG) at its radius of
  gyration, and they spread over the two other principal axes as much as the published
  inertias require. The vertical tail is the rudder (case 1) plus the fin; the left stabilizer
  is the left elevator (case 5) plus the rest of it.
- the published CG shifts are larger than the removal of such a body gives (the inertias put
  the parts closer in, by about 13 %). The remainder of the CG shift comes from shifting the two
  wing-fuel point masses (15,000 lb each) together, by the amount that closes it, at the same
  instant.

The increments are those of the inertia about the CG: JSBSim reports inertia about the current
CG, and the release adds its increments to the CG-referenced inertia of its equations of motion.
With a severity s below 1 the parts keep (1 - s) of their weight and the fuel moves s times the
shift.

The cases are those of the registry (``gtm_adaptive.plant.damage.CASES``): each defines one part
of :data:`PARTS` from its figures (the entry of the data file's ``damage_cases`` with its number),
and its state property takes the parts it loses away.

Run from the repository root::

    python tools/gtm_mass_cases.py           # solve, write gtm.xml and Systems/damage.xml
    python tools/gtm_mass_cases.py --check   # compare the aircraft in JSBSim with the figures
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from generated_blocks import rewrite_block

from gtm_adaptive.plant.damage import CASES, case_names

ROOT = Path(__file__).resolve().parents[1]
AIRCRAFT = ROOT / "aircraft" / "gtm"
DATA = AIRCRAFT / "data" / "gtm-aero-tables.json"
GTM_XML = AIRCRAFT / "gtm.xml"
DAMAGE_XML = AIRCRAFT / "Systems" / "damage.xml"

LB_PER_SLUG = 32.174049  # JSBSim's slugtolb
#: Nominal totals (gtm-figures.md, full scale): weight lb; CG in the structural frame, in;
#: Ixx, Iyy, Izz and the products as integrals over body axes (Pxz = integral of x z dm), slug ft2.
WEIGHT_LBS = 218500.0
CG_IN = np.array([1093.99, 0.0, 0.0])
INERTIA = {"Ixx": 1.527e6, "Iyy": 5.822e6, "Izz": 6.988e6, "Pxz": 0.343e6, "Pxy": 0.0, "Pyz": 0.0}
#: The centre tank (a JSBSim tank, fuel frozen) and the two wing-fuel point masses.
TANK = (10000.0, np.array([1093.99, 0.0, 0.0]))
WING_FUEL = ((15000.0, np.array([1093.99, -240.0, 0.0])),
             (15000.0, np.array([1093.99, 240.0, 0.0])))
#: Smallest spread of a part, as the second moment of a 1 ft thick plate (m t^2 / 12): the
#: published inertias of thin parts leave the third direction at rounding level, or below zero.
THICKNESS_FT = 1.0
#: The release's figures have the T2's last digits (0.001 in, 1e-5 slug ft2, 0.01 lb) scaled to
#: full size: 1/0.055 for lengths, 0.6295/0.055^5 for inertias, 0.6295/0.055^3 for weights.
RESOLUTION = {"weight_lbs": 0.01 * 0.6295 / 0.055 ** 3, "cg_in": 0.001 / 0.055,
              "inertia_slugft2": 1e-5 * 0.6295 / 0.055 ** 5}

FIGURES = ("dweight_lbs", "dcg_fwd_in", "dcg_right_in", "dcg_down_in",
           "dIxx", "dIyy", "dIzz", "dIxz", "dIyz", "dIxy")

TOOL = Path(__file__).name


@dataclass(frozen=True)
class Part:
    """A part some damage cases lose.

    Attributes
    ----------
    name : str
        Point-mass name stem in gtm.xml.
    lost_in : tuple of str
        The registered cases (:data:`gtm_adaptive.plant.damage.CASES`) that lose it. The first
        is the case whose figures define it (with ``contains`` already known).
    contains : str or None
        The part it is the rest of (the vertical tail's fin contains the rudder's case).
    """

    name: str
    lost_in: tuple[str, ...]
    contains: str | None = None

    @property
    def case(self) -> int:
        """Number of the case whose figures define the part."""
        return CASES[self.lost_in[0]].number

    @property
    def states(self) -> tuple[str, ...]:
        """The state properties of the cases that lose it."""
        return tuple(CASES[name].state_property for name in self.lost_in)


#: Every case defines one part (the first of its ``lost_in``); a case that loses more (the
#: vertical tail, the left stabilizer) also names the parts of the cases it contains.
PARTS = (
    Part("rudder", ("rudder", "vertical_tail")),
    Part("fin", ("vertical_tail",), contains="rudder"),
    Part("left-outboard-flap", ("left_outboard_flap",)),
    Part("left-wing-tip", ("left_wingtip",)),
    Part("left-elevator", ("left_elevator", "left_stabilizer")),
    Part("left-stabilizer", ("left_stabilizer",), contains="left-elevator"),
)
#: Point-mass indices in gtm.xml: the wing fuel first, then three per part in PARTS order.
FUEL_INDEX = (0, 1)


def part_indices(k: int) -> tuple[int, int, int]:
    """Point-mass indices of the ``k``-th part of :data:`PARTS`."""
    first = len(FUEL_INDEX) + 3 * k
    return first, first + 1, first + 2


def to_body_ft(r_in: np.ndarray) -> np.ndarray:
    """Structural position (in) to body axes relative to the nominal CG (ft)."""
    d = np.asarray(r_in, dtype=float) - CG_IN
    return np.array([-d[0], d[1], -d[2]]) / 12.0


def to_structural_in(v_ft: np.ndarray) -> np.ndarray:
    """Body axes relative to the nominal CG (ft) to structural position (in)."""
    v = np.asarray(v_ft, dtype=float) * 12.0
    return CG_IN + np.array([-v[0], v[1], -v[2]])


def inertia_matrix(ixx, iyy, izz, pxz, pyz, pxy) -> np.ndarray:
    """The inertia tensor from moments and product integrals (J_ij = -P_ij off the diagonal)."""
    return np.array([[ixx, -pxy, -pxz], [-pxy, iyy, -pyz], [-pxz, -pyz, izz]])


def parallel_axis(mass_slug: float, v_ft: np.ndarray) -> np.ndarray:
    """Inertia tensor of a point mass at ``v_ft`` (body axes) about the origin."""
    v = np.asarray(v_ft, dtype=float)
    return mass_slug * (v @ v * np.eye(3) - np.outer(v, v))


def case_figures(case: dict) -> np.ndarray:
    """The ten published full-scale figures of a case, in :data:`FIGURES` order."""
    f = case["full_scale"]
    return np.array([f["dweight_lb"], *f["dcg_in"], *f["dinertia_slugft2_Ixx_Iyy_Izz_Ixz_Iyz_Ixy"]])


def part_targets(case: dict) -> tuple[float, np.ndarray, np.ndarray]:
    """What the lost parts of ``case`` must remove, if the fuel did not move.

    Returns
    -------
    m : float
        Removed mass, slug.
    T : ndarray (3, 3)
        Its second moment about the nominal CG (body axes, slug ft2), with the thickness floor.
    F0 : ndarray (3,)
        Its first moment about the nominal CG (slug ft): the CG shift times the new mass.
    """
    fig = case_figures(case)
    m = -fig[0] / LB_PER_SLUG
    mass_after = WEIGHT_LBS / LB_PER_SLUG - m
    d = fig[1:4] / 12.0
    dj = inertia_matrix(*fig[4:10])
    ds = 0.5 * np.trace(dj) * np.eye(3) - dj  # second-moment change about the CG
    t = -ds - mass_after * np.outer(d, d)
    f0 = -mass_after * d
    return m, t, f0


def _cloud(m: float, second: np.ndarray, first_target: np.ndarray) -> dict:
    """Three equal point masses with second moment ``second``: centroid on the major axis."""
    ev, vec = np.linalg.eigh(second)
    ev = np.maximum(ev, m * THICKNESS_FT ** 2 / 12.0)
    axis = vec[:, 2] if vec[:, 2] @ first_target >= 0.0 else -vec[:, 2]
    centroid = np.sqrt(ev[2] / m) * axis
    points = []
    for angle in np.radians([90.0, 210.0, 330.0]):
        spread = np.sqrt(2.0 / m) * (np.sqrt(ev[1]) * vec[:, 1] * np.cos(angle)
                                     + np.sqrt(ev[0]) * vec[:, 0] * np.sin(angle))
        points.append(centroid + spread)
    first = m * centroid
    second_model = sum((m / 3.0) * np.outer(p, p) for p in points)
    return {"m": m, "first": first, "second": second_model, "points": points}


def registered_cases(db: dict) -> dict[int, dict]:
    """The data of every registered case, by number, in the release's order.

    Raises
    ------
    SystemExit
        Naming a registered case the data file has no entry for, a part lost in a case that is
        not registered, or a registered case that defines no part of :data:`PARTS` or several.
    """
    data = {c["case"]: c for c in db["damage_cases"]}
    for part in PARTS:
        unknown = [name for name in part.lost_in if name not in CASES]
        if unknown:
            raise SystemExit(f"{Path(__file__).name}: part {part.name!r} is lost in "
                             f"{', '.join(unknown)}, which is not a registered damage case "
                             f"(registered: {', '.join(case_names())})")
    out = {}
    for name in case_names():
        number = CASES[name].number
        if number not in data:
            raise SystemExit(f"{DATA}: no damage_cases entry with \"case\": {number} "
                             f"(the registered case {name!r})")
        defines = [p.name for p in PARTS if p.lost_in[0] == name]
        if len(defines) != 1:
            raise SystemExit(f"{Path(__file__).name}: the case {name!r} must define exactly one "
                             f"part of PARTS (the first of its lost_in), not {len(defines)}"
                             + (f" ({', '.join(defines)})" if defines else ""))
        out[number] = data[number]
    return out


def solve(db: dict) -> dict:
    """Point masses of every part and the fuel shift of every case.

    Returns
    -------
    dict
        ``parts``: name -> {weight_lbs, points_in (3 structural positions)};
        ``fuel_shift_in``: case -> structural shift of both wing-fuel masses (in).
    """
    cases = registered_cases(db)
    wf = sum(w for w, _ in WING_FUEL) / LB_PER_SLUG
    clouds: dict[str, dict] = {}
    shifts: dict[int, np.ndarray] = {}
    for part in PARTS:
        m, t, f0 = part_targets(cases[part.case])
        sub = clouds[part.contains] if part.contains else {"m": 0.0, "first": np.zeros(3),
                                                           "second": np.zeros((3, 3))}
        delta = np.zeros(3)
        for _ in range(100):  # the fuel's own second moment depends on its shift: iterate
            second = t + wf * np.outer(delta, delta) - sub["second"]
            cloud = _cloud(m - sub["m"], second, f0 - sub["first"])
            new = (cloud["first"] + sub["first"] - f0) / wf
            done = np.abs(new - delta).max() < 1e-12
            delta = new
            if done:
                break
        clouds[part.name] = cloud
        shifts[part.case] = delta
    result = {"parts": {}, "fuel_shift_in": {}}
    for part in PARTS:
        c = clouds[part.name]
        result["parts"][part.name] = {
            "weight_lbs": c["m"] * LB_PER_SLUG / 3.0,
            "points_in": [to_structural_in(p) for p in c["points"]],
        }
    for case, delta in shifts.items():
        v = delta * 12.0
        result["fuel_shift_in"][case] = np.array([-v[0], v[1], -v[2]])
    return result


def point_masses(solution: dict) -> list[tuple[str, float, np.ndarray]]:
    """Every point mass of the nominal aircraft in gtm.xml order: (name, weight lb, position in)."""
    out = [("left-wing-fuel", *WING_FUEL[0]), ("right-wing-fuel", *WING_FUEL[1])]
    for part in PARTS:
        p = solution["parts"][part.name]
        for i, r in enumerate(p["points_in"]):
            out.append((f"{part.name}-{i + 1}", p["weight_lbs"], r))
    return out


def base(solution: dict) -> dict:
    """The base (empty) weight, CG and inertia about its CG that give the nominal totals."""
    masses = point_masses(solution) + [("tank", *TANK)]
    w = WEIGHT_LBS - sum(m for _, m, _ in masses)
    cg = (WEIGHT_LBS * CG_IN - sum(m * r for _, m, r in masses)) / w
    j0 = inertia_matrix(INERTIA["Ixx"], INERTIA["Iyy"], INERTIA["Izz"], INERTIA["Pxz"],
                        INERTIA["Pyz"], INERTIA["Pxy"])
    j = j0 - sum(parallel_axis(m / LB_PER_SLUG, to_body_ft(r)) for _, m, r in masses)
    j -= parallel_axis(w / LB_PER_SLUG, to_body_ft(cg))
    return {"weight_lbs": w, "cg_in": cg, "J": j}


def mass_properties(masses: list[tuple[float, np.ndarray]], base_: dict) -> dict:
    """Weight, CG (structural, in) and inertia tensor about the CG of base + masses (+ tank)."""
    allm = [(base_["weight_lbs"], base_["cg_in"])] + masses + [TANK]
    w = sum(m for m, _ in allm)
    cg = sum(m * r for m, r in allm) / w

    def about_cg(r: np.ndarray) -> np.ndarray:
        d = r - cg
        return np.array([-d[0], d[1], -d[2]]) / 12.0

    j = base_["J"] + sum(parallel_axis(m / LB_PER_SLUG, about_cg(r)) for m, r in allm)
    return {"weight_lbs": w, "cg_in": cg, "J": j}


def configuration(solution: dict, case: int | None, severity: float = 1.0) -> list:
    """Point masses (weight, position) with ``case`` applied at ``severity`` (None: nominal)."""
    state = None if case is None else next(
        c.state_property for c in CASES.values() if c.number == case)
    out = []
    for name, w, r in point_masses(solution):
        if name.endswith("wing-fuel") and case is not None:
            r = r + severity * solution["fuel_shift_in"][case]
        for part in PARTS:
            if name.startswith(part.name + "-") and state in part.states:
                w = w * (1.0 - severity)
        out.append((w, r))
    return out


def increments(before: dict, after: dict) -> np.ndarray:
    """The ten figures between two mass states (body axes: CG forward, right, down)."""
    dcg = after["cg_in"] - before["cg_in"]
    dj = after["J"] - before["J"]
    return np.array([after["weight_lbs"] - before["weight_lbs"], -dcg[0], dcg[1], -dcg[2],
                     dj[0, 0], dj[1, 1], dj[2, 2], -dj[0, 2], -dj[1, 2], -dj[0, 1]])


def tolerance(figure: np.ndarray) -> np.ndarray:
    """1 % of each figure, or the release's resolution where that is larger."""
    floor = np.array([RESOLUTION["weight_lbs"]] + [RESOLUTION["cg_in"]] * 3
                     + [RESOLUTION["inertia_slugft2"]] * 6)
    return np.maximum(0.01 * np.abs(figure), floor)


def _xml_mass_balance(solution: dict, pad: str) -> list[str]:
    b = base(solution)
    j = b["J"]
    cg = b["cg_in"]
    out = [f'{pad}<ixx unit="SLUG*FT2"> {j[0, 0]:.6f} </ixx>',
           f'{pad}<iyy unit="SLUG*FT2"> {j[1, 1]:.6f} </iyy>',
           f'{pad}<izz unit="SLUG*FT2"> {j[2, 2]:.6f} </izz>',
           f'{pad}<ixy unit="SLUG*FT2"> {-j[0, 1]:.6f} </ixy>',
           f'{pad}<ixz unit="SLUG*FT2"> {j[0, 2]:.6f} </ixz>',
           f'{pad}<iyz unit="SLUG*FT2"> {-j[1, 2]:.6f} </iyz>',
           f'{pad}<emptywt unit="LBS"> {b["weight_lbs"]:.8f} </emptywt>',
           f'{pad}<location name="CG" unit="IN">',
           f"{pad}  <x> {cg[0]:.10f} </x>",
           f"{pad}  <y> {cg[1]:.10f} </y>",
           f"{pad}  <z> {cg[2]:.10f} </z>",
           f"{pad}</location>"]
    for i, (name, w, r) in enumerate(point_masses(solution)):
        out += [f'{pad}<!-- [{i}] -->',
                f'{pad}<pointmass name="{name}">',
                f'{pad}  <weight unit="LBS"> {w:.8f} </weight>',
                f'{pad}  <location unit="IN">',
                f"{pad}    <x> {r[0]:.8f} </x>",
                f"{pad}    <y> {r[1]:.8f} </y>",
                f"{pad}    <z> {r[2]:.8f} </z>",
                f"{pad}  </location>",
                f"{pad}</pointmass>"]
    return out


def _guard(body: list[str], pad: str, otherwise: str) -> list[str]:
    """``body`` while a case is active (damage/state > 0), else the constant ``otherwise``."""
    return ([f"{pad}<ifthen>",
             f"{pad}  <gt><property>damage/state</property><value>0</value></gt>"]
            + body + [f"{pad}  <value>{otherwise}</value>", f"{pad}</ifthen>"])


def _xml_mass_channel(solution: dict, pad: str) -> list[str]:
    out = [f'{pad}<channel name="Mass" execute="damage/update">',
           (f"{pad}  <!-- Run only when the arming changes (damage/update): the weights and "
            "locations written are those of the last run until then -->"),
           f"{pad}  <!-- Each lost part: three point masses keeping (1 - loss) of their weight -->"]
    inner = pad + "        "
    for k, part in enumerate(PARTS):
        w = f"{solution['parts'][part.name]['weight_lbs']:.8f}"
        if len(part.states) == 1:
            loss = [f"{inner}      <property>{part.states[0]}</property>"]
        else:
            loss = ([f"{inner}      <sum>"]
                    + [f"{inner}        <property>{s}</property>" for s in part.states]
                    + [f"{inner}      </sum>"])
        body = ([f"{inner}<product>",
                 f"{inner}  <value>{w}</value>",
                 f"{inner}  <difference>",
                 f"{inner}    <value>1.0</value>"]
                + [line[:len(inner)] + line[len(inner) + 2:] for line in loss]
                + [f"{inner}  </difference>", f"{inner}</product>"])
        out += [f'{pad}  <fcs_function name="damage/mass/{part.name}-weight-lbs">',
                f"{pad}    <function>"]
        out += _guard(body, pad + "      ", w)
        out += [f"{pad}    </function>"]
        out += [f"{pad}    <output>inertia/pointmass-weight-lbs[{i}]</output>"
                for i in part_indices(k)]
        out += [f"{pad}  </fcs_function>"]
    out += [(f"{pad}  <!-- The wing fuel (both point masses) shifts by damage/state x the armed "
             "case's shift (in, by case number) -->")]
    axes = (("x", "X", 0), ("y", "Y", 1), ("z", "Z", 2))
    for label, prop, col in axes:
        groups = [(f"wing-fuel-{label}-in", [0, 1])] if col != 1 else \
                 [(f"left-wing-fuel-{label}-in", [0]), (f"right-wing-fuel-{label}-in", [1])]
        for name, which in groups:
            nominal = f"{WING_FUEL[which[0]][1][col]:.8f}"
            body = [f"{inner}<sum>",
                    f"{inner}  <value>{nominal}</value>",
                    f"{inner}  <product>",
                    f"{inner}    <property>damage/state</property>",
                    f"{inner}    <table>",
                    f'{inner}      <independentVar lookup="row">damage/case-cmd</independentVar>',
                    f"{inner}      <tableData>"]
            for case in sorted(solution["fuel_shift_in"]):
                shift = solution["fuel_shift_in"][case][col]
                body += [f"{inner}        {case} {shift:16.8f}"]
            body += [f"{inner}      </tableData>",
                     f"{inner}    </table>",
                     f"{inner}  </product>",
                     f"{inner}</sum>"]
            out += [f'{pad}  <fcs_function name="damage/mass/{name}">',
                    f"{pad}    <function>"]
            out += _guard(body, pad + "      ", nominal)
            out += [f"{pad}    </function>"]
            out += [f"{pad}    <output>inertia/pointmass-location-{prop}-inches[{FUEL_INDEX[i]}]"
                    "</output>" for i in which]
            out += [f"{pad}  </fcs_function>"]
    out += [f"{pad}</channel>"]
    return out


def render(solution: dict) -> tuple[str, str]:
    """The texts of gtm.xml and Systems/damage.xml with their generated blocks from ``solution``."""
    gtm = GTM_XML.read_text()
    gtm = rewrite_block(gtm, TOOL, "mass balance",
                        lambda pad: _xml_mass_balance(solution, pad), GTM_XML)
    dmg = DAMAGE_XML.read_text()
    dmg = rewrite_block(dmg, TOOL, "mass channel",
                        lambda pad: _xml_mass_channel(solution, pad), DAMAGE_XML)
    return gtm, dmg


def write(solution: dict) -> None:
    """Rewrite the generated blocks of gtm.xml and Systems/damage.xml."""
    gtm, dmg = render(solution)
    GTM_XML.write_text(gtm)
    DAMAGE_XML.write_text(dmg)


def report(db: dict, solution: dict) -> list[str]:
    """The parts, the shifts and the predicted figures against the published ones."""
    lines = []
    for part in PARTS:
        p = solution["parts"][part.name]
        pts = np.array([to_body_ft(r) for r in p["points_in"]])
        c = pts.mean(axis=0)
        lines.append(f"{part.name:20s} 3 x {p['weight_lbs']:8.2f} lb, centroid (fwd, right, down)"
                     f" {c[0]:7.2f} {c[1]:7.2f} {c[2]:7.2f} ft from the CG, spread "
                     + " ".join(f"{s:5.2f}" for s in pts.std(axis=0) * np.sqrt(1.5)) + " ft")
    b = base(solution)
    nominal = mass_properties(configuration(solution, None), b)
    for case, c in registered_cases(db).items():
        fig = case_figures(c)
        got = increments(nominal, mass_properties(configuration(solution, case), b))
        s = solution["fuel_shift_in"][case]
        worst = np.max(np.abs(got - fig) / tolerance(fig))
        lines.append(f"case {case}: fuel shift (aft, right, up) {s[0]:6.2f} {s[1]:6.2f} "
                     f"{s[2]:6.2f} in; worst figure {worst:.3f} of its tolerance")
        for name, f, g in zip(FIGURES, fig, got, strict=True):
            lines.append(f"    {name:13s} {f:12.2f} {g:12.2f}")
    return lines


def check_in_jsbsim(db: dict) -> tuple[bool, list[str]]:
    """Arm each case in the aircraft and compare its ten figures with the published ones."""
    from gtm_adaptive.plant import FlightCondition, load_fdm, set_condition

    def state(fdm):
        names = ("ixx", "iyy", "izz", "ixz", "iyz", "ixy")
        i = {n: fdm[f"inertia/{n}-slugs_ft2"] for n in names}
        # JSBSim reports Ixy and Iyz as the product integrals and Ixz negated.
        return np.array([fdm["inertia/weight-lbs"], -fdm["inertia/cg-x-in"],
                         fdm["inertia/cg-y-in"], -fdm["inertia/cg-z-in"], i["ixx"], i["iyy"],
                         i["izz"], -i["ixz"], i["iyz"], i["ixy"]])

    ok, lines = True, []
    for c in registered_cases(db).values():
        fdm = load_fdm()
        fdm["damage/case-cmd"] = float(c["case"])
        fdm["damage/trigger-time-s"] = 1.0e9
        set_condition(fdm, FlightCondition())
        before = state(fdm)
        fdm["damage/trigger-time-s"] = -1.0
        fdm.run_ic()
        got = state(fdm) - before
        fig = case_figures(c)
        err = np.abs(got - fig) / tolerance(fig)
        ok &= bool(np.all(err <= 1.0))
        lines.append(f"case {c['case']}: worst figure {err.max():.3f} of its tolerance "
                     f"({FIGURES[int(np.argmax(err))]})")
    return ok, lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare the aircraft (in JSBSim) with the published figures")
    args = parser.parse_args(argv)
    db = json.loads(DATA.read_text())
    if args.check:
        ok, lines = check_in_jsbsim(db)
        print("\n".join(lines))
        return 0 if ok else 1
    solution = solve(db)
    print("\n".join(report(db, solution)))
    write(solution)
    print(f"wrote {GTM_XML.relative_to(ROOT)} (mass balance), "
          f"{DAMAGE_XML.relative_to(ROOT)} (mass channel)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
