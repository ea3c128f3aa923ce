"""Where the delay margin beyond the estimate comes from: the aircraft or the control law.

Two switches take G*'s two assumptions apart. The plant: the JSBSim aircraft, or the linear
rate model flown in its place, nominal (the ideal plant the inversion cancels) or damaged. The
basis: the weight k of its state neurons (k = 0 leaves the bias neuron alone, where eq 27 is
exact). Searches both paper cases for every k on every plant, predicts the k = 0 cases with the
three-axis analysis (:func:`gtm_adaptive.margins.three_axis_delay_margins`), and writes the
section *Where the delay margin beyond the estimate comes from*.
"""

from __future__ import annotations

from dataclasses import dataclass

from gtm_adaptive import margins
from gtm_adaptive.reproduce.experiments import ADJUSTED, FIXED, Experiments, tolerated
from gtm_adaptive.reproduce.study import Results, Study
from gtm_adaptive.reproduce.text import fmt, ratio_text

#: Weights k of the basis' state neurons (1 is the default).
STATE_SCALES_FULL = (0.0, 0.5, 1.0, 2.0)
STATE_SCALES_QUICK = (0.0, 1.0)
#: The plants of the cells: key -> delay-margin ``plant``.
PLANTS = {"jsbsim": "jsbsim", "nominal": "linear-nominal", "damaged": "linear-damaged"}


@dataclass
class MarginOrigin:
    """The study's cells and the three-axis predictions.

    Attributes
    ----------
    rows : list of dict
        Per weight: ``k``, ``overrides``, and for ``adj`` and ``fix`` the BLSA estimate
        ``est`` (s) and the bracket (s) on each plant of :data:`PLANTS`.
    predictions : dict
        ``{"adj": {"nominal": s, "damaged": s}, "fix": {...}}``: the three-axis delay margins
        of the two gains' linear-equivalent loops with the actuators and hold.
    """

    rows: list
    predictions: dict

    def by_k(self) -> dict:
        return {r["k"]: r for r in self.rows}


def run(ex: Experiments, done: Results) -> MarginOrigin:
    rows = []
    for k in STATE_SCALES_QUICK if ex.options.quick else STATE_SCALES_FULL:
        ov = [] if k == 1.0 else [f"adaptation.basis_state_scale={k:g}"]
        row = {"k": k, "overrides": ov}
        for key, path in (("adj", ADJUSTED), ("fix", FIXED)):
            label = f"{key}, state weight {k:g}"
            dm = ex.delay_margin(label, path, ov)
            row[key] = {"jsbsim": dm.bracket_s, "est": dm.tdm_estimate_s}
            for name, plant in PLANTS.items():
                if name != "jsbsim":
                    row[key][name] = ex.delay_margin(label, path, ov, plant).bracket_s
        rows.append(row)
    adj = ex.fly("adjusted Gamma", ADJUSTED)
    fix = ex.fly("fixed Gamma = 1000", FIXED)
    sc = ex.scenario(ADJUSTED)
    predictions = {
        "adj": margins.three_axis_delay_margins(sc, adj.window_median("gamma_alpha0")),
        "fix": margins.three_axis_delay_margins(sc, 1000.0 * fix.window_median("alpha0"))}
    return MarginOrigin(rows, predictions)


def from_json(d: dict) -> MarginOrigin:
    """The study's result from its form in ``results.json`` (``results["origin"]``): the same
    section is written from it as from the run that stored it."""
    return MarginOrigin([dict(r) for r in d["rows"]], dict(d["predictions"]))


def write(r: MarginOrigin, figures) -> dict[str, list[str]]:
    if not r.rows:
        return {}
    L = ["### Where the delay margin beyond the estimate comes from", "",
         ("G* (eq 30) assumes two things: that the inversion cancels the aircraft exactly, and "
          "that the adaptive law acts like its linear equivalent, eq 27 (d u_ad/dt = −Γα₀ bᵀPe). "
          "Two switches take them apart. The **plant**: the JSBSim aircraft, or the linear rate "
          "model of eq 18 flown in its place (`gtm-adaptive delay-margin --plant "
          "linear-nominal` or `linear-damaged`; α, β, φ held at trim), either *nominal* (the "
          "inversion cancels it exactly: the ideal plant of G*) or *damaged* from 2 s (the "
          "paper's own setting, a linear damaged aircraft). The **state "
          "weight k** of the basis (`--set adaptation.basis_state_scale=k`): k = 0 leaves the "
          "bias neuron alone, for which eq 27 is exact; k = 1 is the default. Everything else "
          "(controller, delay, 120 Hz sampling, 100 rad/s actuators, criterion) is the same in "
          "every cell. Each cell gives the tolerated delay adjusted / fixed Γ = 1000 in s, and "
          "their ratio:"), "",
         ("| state weight k | BLSA estimate adjusted / fixed (s) | JSBSim aircraft | linear "
          "nominal (ideal plant) | linear damaged |"),
         "|---|---|---|---|---|"]
    for row in r.rows:
        a, f = row["adj"], row["fix"]
        cells = []
        for plant in PLANTS:
            ta, tf = tolerated(a[plant]), tolerated(f[plant])
            cells.append(f"{ta:.3f} / {tf:.3f} ({ratio_text(ta, tf)})")
        L.append(f"| {row['k']:g}{' (default)' if row['k'] == 1.0 else ''} | "
                 f"{fmt(a['est'], '.4f')} / {fmt(f['est'], '.4f')} | " + " | ".join(cells)
                 + " |")
    L.append("")
    by_k = r.by_k()
    if 0.0 in by_k and 1.0 in by_k:
        L += _findings(r, by_k[0.0], by_k[1.0])
        L.append("")
    return {"beyond": L}


def _findings(r: MarginOrigin, r0: dict, r1: dict) -> list[str]:
    ea, ef = r1["adj"]["est"], r1["fix"]["est"]
    i0a, i0f = tolerated(r0["adj"]["nominal"]), tolerated(r0["fix"]["nominal"])
    i1a, i1f = tolerated(r1["adj"]["nominal"]), tolerated(r1["fix"]["nominal"])
    j1a, j1f = tolerated(r1["adj"]["jsbsim"]), tolerated(r1["fix"]["jsbsim"])
    d0a, d0f = tolerated(r0["adj"]["damaged"]), tolerated(r0["fix"]["damaged"])
    text = (f"- **With k = 0 on the ideal plant** all that G* leaves out is the sampling, "
            "the actuators, and the inversion's own feedback A1* ω, which the delay holds "
            f"back too. The flights tolerate {i0a:.3f} s and {i0f:.3f} s against estimates "
            f"of {ea:.3f} s and {ef:.3f} s. The sample-and-hold (half a step, 4 ms) and the "
            "100 rad/s actuators (about 0.01 s of lag at the crossover) are not in G*, so "
            "on its own the estimate is not conservative.")
    if r.predictions:
        pa, pf = r.predictions["adj"], r.predictions["fix"]
        text += (" The three-axis analysis of the same linear-equivalent loop, with the "
                 "actuators and the hold (`gtm-adaptive margins --mimo`), predicts "
                 f"{pa['nominal']:.3f} s and {pf['nominal']:.3f} s on the ideal plant and "
                 f"{pa['damaged']:.3f} s and {pf['damaged']:.3f} s on the damaged model. "
                 f"The flights' brackets are {fmt(r0['adj']['nominal'][0])}–"
                 f"{fmt(r0['adj']['nominal'][1])} s and {fmt(r0['fix']['nominal'][0])}–"
                 f"{fmt(r0['fix']['nominal'][1])} s (ideal plant), and "
                 f"{fmt(d0a)}–{fmt(r0['adj']['damaged'][1])} s and {fmt(d0f)}–"
                 f"{fmt(r0['fix']['damaged'][1])} s (damaged model).")
    L = [text]
    L.append(
        f"- **The state neurons** (k = 0 → 1, ideal plant) change the fixed gain's tolerated "
        f"delay from {i0f:.3f} s to {i1f:.3f} s and the adjusted gain's from {i0a:.3f} s "
        f"to {i1a:.3f} s. Their weights form an adapted state feedback that eq 27 leaves "
        "out (it is inside its bound Δ). The weights adapt Γ times as fast, so this "
        "feedback is far stronger with Γ = 1000 than with the adjusted Γ ≈ 160.")
    L.append(
        f"- **The aircraft** against the ideal plant, at k = 1: JSBSim gives {j1a:.3f} s / "
        f"{j1f:.3f} s where the ideal plant gives {i1a:.3f} s / {i1f:.3f} s "
        f"({(j1a - i1a) * 1000:+.0f} ms and {(j1f - i1f) * 1000:+.0f} ms).")
    cons = [row for row in r.rows if row["fix"]["est"] is not None
            and tolerated(row["fix"]["jsbsim"]) >= row["fix"]["est"]]
    span = ""
    if cons:
        ratios = [tolerated(row["adj"]["jsbsim"]) / tolerated(row["fix"]["jsbsim"])
                  for row in cons]
        ks = ", ".join(f"{row['k']:g}" for row in cons)
        span = (f" On the aircraft, the fixed gain's estimate stays below its tolerated "
                f"delay for k = {ks}. Over those weights the JSBSim ratio spans "
                f"{min(ratios):.1f}–{max(ratios):.1f}.")
    L.append(
        f"- **So the ratio** is set mostly by the control law. The estimates stand "
        f"{ea / ef:.1f} to 1 (paper 4). On the ideal plant the tolerated delays stand "
        f"{ratio_text(i0a, i0f)} to 1 with the bias alone and {ratio_text(i1a, i1f)} to 1 "
        f"with the state neurons, which move the fixed gain by {(i1f - i0f) * 1000:+.0f} ms "
        f"and the adjusted gain by {(i1a - i0a) * 1000:+.0f} ms. The aircraft brings it to "
        f"{ratio_text(j1a, j1f)}."
        f"{span} The paper "
        "gives neither its basis nor how much its state terms weigh, so this weight is a "
        "free choice. The project keeps k = 1 (the rates and angles in their own units) "
        "rather than pick a k for the paper's ratio.")
    return L


STUDY = Study(key="origin", title="where the delay margin comes from", run=run, write=write)
