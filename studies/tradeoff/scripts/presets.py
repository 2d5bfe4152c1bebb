"""The examples' presets: `-var preset fast|paper|converged` makes
examples/method1/in.method1 and examples/method2/in.method2 include
examples/common/presets/<name>.lmp, which sets the numerical knobs (kappa, the time step's
divisor, the criterion's tolerance) and scales the step caps so that every stage lasts as long
in time units as under the examples' defaults.  They are `index` variables: a -var on the
command line still wins over the preset.

- converged: the reference of the speed-accuracy study (trade_cases.TRADE_REFERENCE);
- paper: the paper's parameters for method 1 and series A (kappa = 1e5, its criterion 1e-4 F1,
  its cell mass, method 1 uncapped).  The paper gives no time step: dt = tau/50, the examples'
  rule.  Series B keeps its own kappa on the command line (-var kappa 1e4 -var kappa_agg 1e2);
- fast: the cheapest numerical setting of the study whose every observable is within 2 seed
  standard deviations of the reference in every case (`fast_setting`), written by
  trade_report.py from the records.

They are written into the study's presets/ and copied to examples/common/presets/ (the
examples use them; a study test checks the copies are what the records give).

Only numerical knobs make a preset: the cell's mass and the strain-rate cap change the
compaction (the protocol), and N the sample, so the study measures them but no preset sets them.
"""
import os

from cohesive_disk.scene import step_scale

from trade_cases import TRADE_REFERENCE, trade_settings

NUMERICAL_KNOBS = ("kappa", "dt_divisor", "tolerance")
PAPER = dict(trade_settings())["paper"]
# the examples' step caps at kappa = 1e4, dt = tau/50 (in.method1/in.method2, equilibrate.lmp,
# settle.lmp), scaled by each preset with cohesive_disk.scene.step_scale
EXAMPLE_STEPS = {"max_steps": 3000000, "settle_steps": 200000, "settle_check_steps": 20000}


def preset_variables(settings):
    """{LAMMPS variable: value} of a setting (a dict like trade_cases.TRADE_REFERENCE)."""
    for knob in ("mass_scale", "erate"):
        if settings.get(knob) is not None:
            raise ValueError(f"preset: {knob} is not a numerical knob: no preset sets it")
    scale = step_scale(settings["kappa"], settings["dt_divisor"])
    out = {"kappa": f"{settings['kappa']:g}", "dt_divisor": f"{settings['dt_divisor']:g}",
           "eq_tolerance": f"{settings['tolerance']:g}" if settings.get("tolerance") else "0"}
    out.update({k: str(int(round(v * scale))) for k, v in EXAMPLE_STEPS.items()})
    return out


def preset_text(name, settings, why):
    """The LAMMPS file of preset `name`: a comment (`why`, lines) and its index variables."""
    lines = [f"# preset \"{name}\" (written by studies/tradeoff/scripts/presets.py; do not "
             "edit)"]
    lines += [f"# {line}" for line in why]
    lines += ["# -var on the command line wins over every value here (index variables)"]
    lines += [f"variable {k} index {v}" for k, v in preset_variables(settings).items()]
    return "\n".join(lines) + "\n"


def fast_setting(rows):
    """(label, settings, speed-up) of the cheapest numerical setting within 2 sd in every case
    of the study (rows of tradeoff.comparison; the speed-up is its smallest over the cases),
    or None when no setting is.  A setting counts only where it was measured in every case
    the reference was with a seed spread (a case whose reference has one seed judges
    nothing yet, within None)."""
    cases_of_ref = {r["group"] for r in rows if r["label"] == "reference"
                    and r["within"] is not None}
    known = dict(trade_settings())
    best = None
    for label, settings in known.items():
        if label == "reference" or not any(
                settings[k] != TRADE_REFERENCE[k] for k in NUMERICAL_KNOBS) or any(
                settings[k] != TRADE_REFERENCE[k] for k in TRADE_REFERENCE
                if k not in NUMERICAL_KNOBS):
            continue
        mine = [r for r in rows if r["label"] == label and r["N"] == settings["n"]
                and r["group"] in cases_of_ref]
        if not cases_of_ref or {r["group"] for r in mine} != cases_of_ref:
            continue
        if not all(r["within"] and r["speedup"] for r in mine):
            continue
        speedup = min(r["speedup"] for r in mine)
        if speedup > 1.0 and (best is None or speedup > best[2]):
            best = (label, settings, speedup)
    return best


def write_presets(rows, folder):
    """Write converged.lmp, paper.lmp and fast.lmp into `folder`; returns the fast choice
    (label, speed-up), None if no setting is within (fast is then the reference)."""
    os.makedirs(folder, exist_ok=True)
    fast = fast_setting(rows)
    texts = {
        "converged": preset_text("converged", TRADE_REFERENCE, [
            "the reference of the speed-accuracy study (studies/tradeoff): kappa = 1e5,",
            "dt = tau/100, tolerance 1e-5 F1 on forces and moments (kinetic 5e-10)"]),
        "paper": preset_text("paper", PAPER, [
            "the paper's parameters for method 1 and series A: kappa = 1e5, its criterion",
            "(1e-4 F1), its cell mass, method 1 uncapped; dt = tau/50 (the paper gives none)"]),
        "fast": preset_text("fast", fast[1] if fast else TRADE_REFERENCE, [
            f"the study's setting {fast[0]}: the cheapest numerical setting whose every",
            "observable is within 2 seed sd of the reference in every case (studies/tradeoff),",
            f"{fast[2]:.2f}x faster than the reference"] if fast else [
            "no numerical setting of the study is within 2 seed sd of the reference in",
            "every case yet (studies/tradeoff): fast is the reference"]),
    }
    for name, text in texts.items():
        with open(os.path.join(folder, f"{name}.lmp"), "w") as f:
            f.write(text)
    return (fast[0], fast[2]) if fast else None
