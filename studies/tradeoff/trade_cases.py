"""The speed-accuracy study's design: a reference setting of the numerical knobs and one knob
changed at a time, on method 1 (mu = 0.5 with RR, Phi_I = 0.13 and 0.36) and on series A
(mu = 0.5, without and with RR); the named sets and their samples (case, seed) that the
Snakefile runs and records.  The cases are cohesive_disk.method_sample's format."""
import math
import re

from cohesive_disk.method_sample import case, paper_rolling, samples_of
from cohesive_disk.scene import scene_timestep, step_scale

ROLLING = paper_rolling(0.5)   # the paper's small rolling resistance at mu = 0.5


# a reference setting and one knob changed at a time
TRADE_REFERENCE = dict(kappa=1e5, dt_divisor=100, tolerance=1e-5, mass_scale=None, erate=None,
                       n=1400)
TRADE_KNOBS = {"kappa": (1e3, 1e4, 1e6), "dt_divisor": (20, 50), "tolerance": (1e-3, 1e-4),
               "mass_scale": (0.1, 10.0), "erate": (0.10, 0.05, 0.015), "n": (400, 5600)}


def trade_settings():
    """(label, settings) of the study: the reference, each knob's other values, and the
    reference at N = 400 (kappa = 1e6 is run at N = 400 and compared with it)."""
    out = [("reference", dict(TRADE_REFERENCE)),
           # the examples' "paper" preset (scripts/presets.py's PAPER): two knobs at once, measured as it is
           ("paper", dict(TRADE_REFERENCE, dt_divisor=50, tolerance=None))]
    for knob, values in TRADE_KNOBS.items():
        for v in values:
            settings = dict(TRADE_REFERENCE, **{knob: v})
            if knob == "kappa" and v >= 1e6:
                settings["n"] = 400
            out.append((f"{knob}{v:g}", settings))
    return out


def trade_method1_set(seeds=(1, 2, 3), phis=(0.13, 0.36)):
    """Method 1 cohesive (mu = 0.5, RR) for every setting of trade_settings()."""
    out = []
    for phi in phis:
        for label, st in trade_settings():
            steps = int(round(200000 * math.sqrt(max(st["kappa"], 1e3) / 1e4)))
            if st["erate"]:
                # a capped compaction from Phi_I to ~0.65 lasts at least ln(0.65/Phi_I)/cap
                # T0: three times that, in steps of the examples' dt (the driver scales by
                # the divisor), as method1_caps_set does
                steps = max(steps, int(3 * math.log(0.65 / phi) / st["erate"]
                                       / scene_timestep(st["kappa"])))
            out.append(case(f"trade_m1_phi{phi}_{label}_N{st['n']}", 1, phi, 0.5, ROLLING,
                            seeds=seeds, max_steps=steps, kappa=st["kappa"], n=st["n"],
                            erate=st["erate"], dt_divisor=st["dt_divisor"],
                            tolerance=st["tolerance"], mass_scale=st["mass_scale"]))
    return out


# series A's part of the study: the numerical knobs only (the presets' candidates); its
# "paper" setting is the reproduction's series A at kappa = 1e5 (studies/paper2007's seriesA_k1e5: same I-states)
TRADE_SERIES_A_LABELS = ("reference", "dt_divisor20", "dt_divisor50", "kappa10000",
                         "tolerance0.001")
# settings run with two more seeds: with 3, series A without RR at P* = 0.01 puts tau/20 and
# tau/50 4.5 and 5.5 reference sd away (outside 2 sd), while Welch's test cannot tell either
# from the reference (report.md); the spread of 5 seeds says which reading holds
TRADE_SERIES_A_MORE_SEEDS = {"reference": (4, 5), "dt_divisor20": (4, 5),
                             "dt_divisor50": (4, 5)}


def trade_series_a_set(seeds=(1, 2, 3), max_steps=4700000,
                       more_seeds=TRADE_SERIES_A_MORE_SEEDS):
    """Series A (mu = 0.5, without and with RR, N = 1400) for the settings
    TRADE_SERIES_A_LABELS of trade_settings(), with the seeds `seeds` and, for the settings
    of `more_seeds`, those too.  max_steps is series A's per-stage cap at
    kappa = 1e5 and dt = tau/50; other kappa get the cap that lasts as long in time units
    (the driver scales it with the time step's divisor)."""
    known = dict(trade_settings())
    out = []
    for label in TRADE_SERIES_A_LABELS:
        st = known[label]
        steps = int(round(max_steps * step_scale(st["kappa"]) / step_scale(1e5)))
        for with_rr in (False, True):
            out.append(case(f"trade_sA_{'rr' if with_rr else 'norr'}_{label}_N{st['n']}", 2,
                            0.36, 0.5, ROLLING if with_rr else 0.0, series="A", n=st["n"],
                            seeds=tuple(seeds) + tuple(more_seeds.get(label, ())),
                            max_steps=steps, kappa=st["kappa"],
                            dt_divisor=st["dt_divisor"], tolerance=st["tolerance"]))
    return out


CASE_SETS = {
    "trade_method1": trade_method1_set,
    # series A's numerical knobs (about 7 core-hours at 3 seeds: the reference's samples
    # ~1500 s each, tau/20 ~300 s); resumable stage by stage like every method-2 sample
    "trade_seriesA": trade_series_a_set,
}
# subsets to run first: the reference alone (3 seeds of each case), then the numerical knobs
# (the presets' candidates) and the reference, before the others
SUBSETS = {
    "trade_method1_reference": lambda: [c for c in trade_method1_set()
                                        if "_reference_" in c["case"]],
    "trade_method1_numerical": lambda: [
        c for c in trade_method1_set()
        if re.search(r"_(reference|paper|kappa1000|kappa10000|dt_divisor\d+|tolerance[0-9.e-]+)"
                     r"_N", c["case"])],
}


def samples(sets=None):
    """{(case name, seed): case} of the case sets `sets` (default every set of CASE_SETS; a
    SUBSETS name is taken too)."""
    return samples_of({**CASE_SETS, **SUBSETS}, list(CASE_SETS) if sets is None else sets)
