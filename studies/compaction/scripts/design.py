"""The compaction study's design: the readings of the cell dynamics (fix pr/baro keywords),
the frictions, the caps, the samples of each set and the watched runs.  Plain Python, no
product import: the Snakefile loads it to name its jobs, the scripts import it.
"""
import itertools

# the readings of the cell dynamics: name -> fix pr/baro keywords (docs/fix_pr_baro.rst)
VARIANTS = {
    "remap": "",                                 # the default: main as it is
    "pr": "inertia pr",                          # Parrinello-Rahman peculiar velocities
    "lab": "inertia lab",                        # disks keep their lab momentum
    "lab_nokin": "inertia lab kinetic no",       # the same, no kinetic term in sigma^M
    "true": "strain true",                       # eps_dot = -Ldot/L
    "mass2d": "mass 246",                        # M = 0.3 sum(m) (N = 1400: sum m = 820..825)
    "mass0.1x": "mass 0.35",                     # M/10 (Phi_I = 0.13)
    "mass10x": "mass 35",                        # 10 M (Phi_I = 0.13)
}
MAIN_VARIANTS = ("remap", "pr", "lab", "lab_nokin", "true")
FRICTION = {"mu0.15_norr": (0.15, 0.0), "mu0.5_rr": (0.5, 0.005)}  # mu_r = 1e-2 mu a
# erate caps |eps_dot| of each axis; 0.05 (the paper's) is above the default's free-fall peak
# (0.045) and does not engage, so it is run once per friction as a check and 0.015 (the
# paper's lowest) is the slow compaction of the table
CAPS = {"uncapped": "", "cap0.05": "erate 0.05", "cap0.03": "erate 0.03",
        "cap0.015": "erate 0.015", "cap0.005": "erate 0.005", "cap0.0045": "erate 0.0045"}


def sample(variant, phi_I, seed, friction, cap, kappa=1e4, n=1400, max_steps=200000):
    mu, mur = FRICTION[friction]
    name = f"{variant}_phi{phi_I}_{friction}_{cap}_k{kappa:.0e}_N{n}_s{seed}"
    return dict(name=name, variant=variant, keywords=VARIANTS[variant], phi_I=phi_I, seed=seed,
                friction=friction, mu=mu, mur=mur, cap=cap, kappa=kappa, N=n,
                max_steps=max_steps)


def main_set():
    """Seed 1 first, all readings x (uncapped, cap 0.015) on each condition, then seed 2; cap
    0.05 on seed 1, Phi_I = 0.13 only."""
    return [sample(v, phi, seed, fr, cap)
            for seed, phi, fr, v, cap in itertools.product((1, 2), (0.13, 0.36), FRICTION,
                                                          MAIN_VARIANTS,
                                                          ("uncapped", "cap0.05", "cap0.015"))
            if cap != "cap0.05" or (seed == 1 and phi == 0.13)]


def caps_set():
    """The paper's caps read as areal true rates -Adot/A (its 'uncapped 0.15' is the default's
    peak -Adot/A): 0.10 and 0.015 areal are ~0.03 and ~0.005 per axis near the jamming."""
    return [sample("remap", 0.13, seed, fr, cap, max_steps=400000 if cap == "cap0.005" else 200000)
            for seed, fr, cap in itertools.product((1, 2), FRICTION, ("cap0.03", "cap0.005"))]


def k1e5_set():
    """The paper's kappa for the two readings that matter most (steps scaled by sqrt(10))."""
    return [sample(v, 0.13, 1, fr, cap, kappa=1e5, max_steps=630000)
            for v, fr, cap in itertools.product(("remap", "lab"), FRICTION,
                                                ("uncapped", "cap0.015"))]


def mass_set():
    """The 2D reading of the paper's M: a mass, 0.3 sum(m) (= 246 here, 70x the default 0.3
    sum(m)/L, the 3D expression): the free fall is sqrt(70) times longer."""
    return [dict(sample("mass2d", 0.13, seed, fr, "uncapped", max_steps=800000))
            for seed, fr in itertools.product((1,), FRICTION)]


def seed2_036_set():
    """The second seed of Phi_I = 0.36 for the default (the main set's budget ended before)."""
    return [sample("remap", 0.36, 2, fr, cap) for fr in FRICTION for cap in ("uncapped",
                                                                            "cap0.015")]


def phi052_set():
    return [sample(v, 0.52, seed, "mu0.15_norr", "uncapped")
            for seed, v in itertools.product((1, 2), ("remap", "lab", "pr"))]


def momentum_set():
    """Is it the rate or the cell's momentum M eps_dot at the jamming?  10 M capped at 0.0045
    has the default's peak momentum (3.5 x 0.045 = 0.158) at a tenth of its rate; 10 M uncapped
    three times it; M/10 a quarter."""
    return [sample(v, 0.13, seed, "mu0.15_norr", cap, max_steps=400000)
            for seed, (v, cap) in itertools.product((1, 2), (("mass10x", "cap0.0045"),
                                                             ("mass10x", "uncapped"),
                                                             ("mass0.1x", "uncapped")))]


SETS = {"main": main_set, "k1e5": k1e5_set, "phi0.52": phi052_set, "mass2d": mass_set,
        "caps": caps_set, "momentum": momentum_set, "seed2_0.36": seed2_036_set}


CAP_VALUE = {"cap0.05": 0.05, "cap0.015": 0.015, "cap0.03": 0.03, "cap0.005": 0.005,
             "cap0.0045": 0.0045}


def cap_cannot_engage(s, records):
    """A capped sample whose uncapped twin (same I-state, reading, friction) never reached the
    cap would run bit for bit the same: it is not run (the report says so)."""
    if s["cap"] == "uncapped":
        return False
    twin = uncapped_twin(s)
    return any(r["name"] == twin and "error" not in r and r["peak_rate"] < CAP_VALUE[s["cap"]]
               for r in records)


WATCHED = [sample("remap", 0.13, 1, "mu0.15_norr", "uncapped"),
           sample("remap", 0.13, 1, "mu0.15_norr", "cap0.015"),
           sample("lab", 0.13, 1, "mu0.15_norr", "uncapped"),
           sample("lab", 0.13, 1, "mu0.15_norr", "cap0.015")]


def samples():
    """{name: sample} of every set, in the sets' order."""
    return {s["name"]: s for make in SETS.values() for s in make()}


def uncapped_twin(s):
    """The name of the uncapped sample of the same I-state, reading and friction (the one a
    capped sample is compared with), None for an uncapped sample."""
    if s["cap"] == "uncapped":
        return None
    return s["name"].replace(f"_{s['cap']}_", "_uncapped_")
