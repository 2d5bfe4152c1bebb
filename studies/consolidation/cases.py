"""The consolidation study's design (issue 31): the samples (cohesive_disk.method_sample
cases, assembled to P* = 0.01 by the product's rules) and the pressure path each one follows
(examples/consolidation/in.consolidation).

Every case is at kappa = KAPPA = 1e5 (K_N/P >= 1e3 up to P* = 100, the rigid limit's bound;
README.md) with the numerical knobs of the tradeoff study's "paper" preset (dt = tau/50, the
paper's tolerance 1e-4 F1), mu = 0.5, and the paper's small rolling resistance mu_r = 1e-2 mu a
where RR is on.
"""
import math

from cohesive_disk.method_sample import case, paper_rolling, samples_of

KAPPA = 1e5
MU = 0.5
PSTAR_START = 0.01
PER_DECADE = 3
# the step cap per stage of the method-2 paths with RR or with N > 1400 (at dt = tau/50):
# their samples keep the paper's 4.7e6; README "The RR paths and their step cap" has the
# measurements behind it (RR at N = 1400: 20 stages; no RR at N = 5600: stage 2 of seed 1)
PATH_MAX_STEPS = 1200000


def log_steps(p_from, p_to, per_decade=PER_DECADE):
    """P* from p_from to p_to (both included, either direction) at per_decade steps per decade
    of a log scale, each rounded to 3 significant digits."""
    n = round(abs(math.log10(p_to / p_from)) * per_decade)
    return [float(f"{p_from * (p_to / p_from) ** (k / n):.3g}") for k in range(n + 1)]


def protocol_path(p_cycle=1.0, p_max=100.0, per_decade=PER_DECADE):
    """The protocol of issue 31 as one path from P* = 0.01: loading to p_cycle, unloading to
    0.01, reloading to p_cycle (the elastic branch and the irreversibility of the first
    loading), loading on to p_max, unloading to 0.01."""
    up = log_steps(PSTAR_START, p_cycle, per_decade)
    down = log_steps(p_cycle, PSTAR_START, per_decade)
    on = log_steps(p_cycle, p_max, per_decade)
    back = log_steps(p_max, PSTAR_START, per_decade)
    return up + down[1:] + up[1:] + on[1:] + back[1:]


def with_path(cases, path):
    """The cases, each with the pressure path it follows."""
    return [dict(c, path=list(path)) for c in cases]


def rr_name(rolling):
    return "rr" if rolling else "norr"


def with_path_cap(c, cap=PATH_MAX_STEPS):
    """Case `c` with the lower step cap per stage of its path (pressure_path's max_steps) when
    its stages meet the undamped mode that holds the force criterion above its tolerance long
    after Phi and z are final (README "The RR paths and their step cap"): with rolling
    resistance, and at N above 1400; the sample keeps the case's max_steps."""
    return dict(c, path_max_steps=cap) if c["rolling"] > 0 or c["N"] > 1400 else c


def series_a(n=1400, seeds=tuple(range(1, 9)), rolling=(0.0, paper_rolling(MU)),
             max_steps=4700000):
    """Series A (method 2, Phi_I = 0.36, V0 = 9.48 V*), without and with RR (its paths capped
    at PATH_MAX_STEPS per stage with RR or above N = 1400)."""
    return [with_path_cap(case(f"A_{rr_name(r)}_N{n}", 2, 0.36, MU, r, series="A",
                                  kappa=KAPPA, n=n, seeds=seeds, max_steps=max_steps))
            for r in rolling]


def series_b(n=1400, seeds=(1, 2, 3, 4), max_steps=4700000):
    """Series B (method 2, Phi_I = 0.26, aggregated at kappa = 1e2, then ramped to KAPPA at
    P* = 0 geometrically in 100 T0: the linear ramp breaks the aggregate at KAPPA = 1e5,
    README "Series B"), without and with RR (its paths capped at PATH_MAX_STEPS with RR)."""
    return [with_path_cap(case(f"B_{rr_name(r)}_N{n}", 2, 0.26, MU, r, series="B",
                                  kappa=KAPPA, kappa_agg=1e2, n=n, seeds=seeds,
                                  max_steps=max_steps, ramp_shape="geometric"))
            for r in (0.0, paper_rolling(MU))]


def method1(n=1400, seeds=(1, 2, 3, 4), max_steps=630000):
    """Cohesive method 1 (Phi_I = 0.36, P* = 0.01 at once), without and with RR."""
    return [case(f"M1_{rr_name(r)}_N{n}", 1, 0.36, MU, r, series="M1", kappa=KAPPA, n=n,
                 seeds=seeds, max_steps=max_steps) for r in (0.0, paper_rolling(MU))]


def cohesionless(n=1400, seeds=(1, 2, 3, 4), max_steps=630000):
    """The cohesionless reference of regime III (issue 31: "the packing recovers the properties
    of cohesionless packs"): method 1 without cohesion (Phi_I = 0.36, mu = 0.5, P = 1e-5 K_N:
    in.method1's cohesionless pressure), without and with RR; samples only, no path (their
    Phi is compared with the cohesive paths' Phi at the highest P*)."""
    return [dict(case(f"M1c_{rr_name(r)}_N{n}", 1, 0.36, MU, r, cohesive=False, series="M1c",
                      kappa=KAPPA, n=n, seeds=seeds, max_steps=max_steps), path=[])
            for r in (0.0, paper_rolling(MU))]


def iso_variants(base, seeds=(1, 2, 3, 4)):
    """The cases `base` loaded under fix pr/baro's `couple iso` (one cell strain, the mean
    stress held at P) instead of `aniso` (sigma_xx and sigma_yy each held at P): the same
    samples (sample_of: the base case's run folder and restart file), the same path; issue
    31: say whether the "isotropic" states are (sigma_xy/P, Lx/Ly per stage)."""
    return [dict(c, case=f"{c['case']}_iso", couple="iso", sample_of=c["case"],
                 seeds=list(seeds)) for c in base]


def iso_aniso(seeds=(1, 2, 3, 4)):
    """Series A without RR, seeds `seeds`, along the protocol under aniso (the campaign's
    paths) and under iso (a second path from the same samples)."""
    aniso = with_path(series_a(seeds=seeds, rolling=(0.0,)), protocol_path())
    return aniso + iso_variants(aniso, seeds)


def smoke():
    """The workflow's test: a tiny method-1 sample and a 3-stage cycle, under aniso and, from
    the same sample, under iso (seconds)."""
    base = with_path([case("smoke_M1_N60", 1, 0.36, MU, 0.0, series="M1", kappa=1e4, n=60,
                           seeds=(1,), max_steps=200000)], [0.01, 1.0, 0.01])
    return base + iso_variants(base, seeds=(1,))


def smoke_failed():
    """The workflow's test of a failed sample: a tiny method-2 sample whose aggregation stops
    at its cap with several aggregates (in.method2's stop_unaggregated), and its path."""
    return with_path([case("smoke_M2_N60_capped", 2, 0.36, MU, 0.0, series="A", kappa=1e4,
                           n=60, seeds=(1,), max_steps=200000, agg_max_steps=2000)],
                     [0.01, 1.0, 0.01])


CASE_SETS = {
    "seriesA": lambda: with_path(series_a(), protocol_path()),
    # seed 8 of series A with RR did not aggregate: its aggregation reached the cap (4.7e6
    # steps, 660 T0) with 2 aggregates (its sample record says so; the report lists its path
    # as left out).  Seed 9 is the eighth path of the case (README "What is left")
    "seriesA_rr_seed9": lambda: with_path(series_a(seeds=(9,), rolling=(paper_rolling(MU),)),
                                          protocol_path()),
    "seriesA_N5600": lambda: with_path(series_a(n=5600, seeds=(1, 2), rolling=(0.0,)),
                                       protocol_path()),
    "seriesB": lambda: with_path(series_b(), protocol_path()),
    "method1": lambda: with_path(method1(), protocol_path()),
    "cohesionless": cohesionless,
    # not in the campaign yet (4 more paths, ~5 min each): --config sets=seriesA,iso_aniso
    "iso_aniso": iso_aniso,
    "smoke": smoke,
    "smoke_failed": smoke_failed,
}
NOT_CAMPAIGN = ("smoke", "smoke_failed", "iso_aniso")


def samples(sets=None):
    """{(case name, seed): case} of the case sets `sets` (default: every set but smoke)."""
    return samples_of(CASE_SETS, [n for n in CASE_SETS if n not in NOT_CAMPAIGN]
                      if sets is None else sets)


def find_case(name):
    """The case `name` of any set."""
    for c in samples(list(CASE_SETS)).values():
        if c["case"] == name:
            return c
    raise ValueError(f"no case {name} in the study's case sets")
