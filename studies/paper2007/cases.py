"""The paper study's design: the paper's cases (section III, table I parameters; kappa = 1e4
throughout unless named, see the report), the named sets of them, and the samples
(case, seed) the workflow (Snakefile) runs and records."""
import itertools
import math

from cohesive_disk.method_sample import PAPER_V0, VSTAR, case, samples_of  # noqa: F401
from cohesive_disk.method_sample import paper_rolling as rr
from cohesive_disk.scene import scene_timestep

# the case format, V* and the settling protocol of the records are the product's
# (cohesive_disk.method_sample); series A's V0 is every method-2 case's unless named
SERIES_A_V0 = PAPER_V0


def method1_set(n=1400, seeds=(1, 2), max_steps=200000, kappa=1e4, cohesion=(True, False)):
    """Every Phi_I x mu x RR x cohesion; kappa != 1e4 is named in the case ("_k1e+05")."""
    out = []
    for cohesive, phi, mu, with_rr in itertools.product(cohesion, (0.13, 0.36, 0.52),
                                                      (0.15, 0.5), (False, True)):
        name = (f"m1_{'coh' if cohesive else 'nocoh'}_phi{phi}_mu{mu}_{'rr' if with_rr else 'norr'}"
                f"_N{n}" + ("" if kappa == 1e4 else f"_k{kappa:.0e}"))
        out.append(case(name, 1, phi, mu, rr(mu) if with_rr else 0.0, cohesive, n=n, seeds=seeds,
                        max_steps=max_steps, kappa=kappa))
    return out


def method1_caps_set(seeds=(1, 2), max_steps=630000, kappa=1e5, caps=(0.10, 0.05, 0.015)):
    """The paper's test of the cap (section III.C): method 1 from Phi_I = 0.13 at kappa = 1e5
    with erate 0.10, 0.05 and 0.015 on the areal rate; the uncapped samples are those of
    method1_k1e5_cohesive (same I-states)."""
    def steps(cap):
        # a capped compaction from Phi_I to ~0.65 lasts at least ln(0.65/0.13)/cap T0: give it
        # three times that (dt = tau/50 at kappa: 1.4e-4 T0 at 1e5)
        return max(max_steps, int(3 * math.log(0.65 / 0.13) / cap / scene_timestep(kappa)))
    return [case(f"m1_coh_phi0.13_mu{mu}_{'rr' if with_rr else 'norr'}_N1400_k{kappa:.0e}"
                 f"_capA{cap:g}", 1, 0.13, mu, rr(mu) if with_rr else 0.0, seeds=seeds,
                 max_steps=steps(cap), kappa=kappa, erate=cap)
            for cap in caps for mu, with_rr in ((0.15, False), (0.5, True))]


def undamped_set(max_steps=3000000):
    """Method-1 samples of the main set again, on the paper's dynamics alone with a 15x longer
    cap: does the criterion hold without the settling stage, and do the settled states differ?"""
    picked = [("coh", 0.36, 0.5, False, (1, 2)), ("coh", 0.36, 0.5, True, (1, 2)),
              ("nocoh", 0.36, 0.5, False, (1,))]
    return [case(f"m1_{coh}_phi{phi}_mu{mu}_{'rr' if with_rr else 'norr'}_N1400_undamped", 1,
                 phi, mu, rr(mu) if with_rr else 0.0, coh == "coh", seeds=seeds,
                 max_steps=max_steps, undamped=True)
            for coh, phi, mu, with_rr, seeds in picked]


def series_b_set(n=1400, seeds=(1, 2), max_steps=1000000):
    """Method-2 series B cases (Phi_I = 0.26, kappa 1e2 -> 1e4), with and without RR."""
    return [case(f"m2B_phi0.26_mu0.5_{'rr' if r else 'norr'}_N{n}", 2, 0.26, 0.5,
                 rr(0.5) if r else 0.0, series="B", kappa_agg=1e2, n=n, seeds=seeds,
                 max_steps=max_steps) for r in (False, True)]


def series_a_set(n=1400, seeds=(1, 2, 3, 4), max_steps=1500000, kappa=1e4):
    """Method-2 series A cases (Phi_I = 0.36, one kappa throughout), with and without RR;
    kappa != 1e4 is named in the case ("_k1e+05")."""
    suffix = "" if kappa == 1e4 else f"_k{kappa:.0e}"
    return [case(f"m2A_phi0.36_mu0.5_{'rr' if r else 'norr'}_N{n}{suffix}", 2, 0.36, 0.5,
                 rr(0.5) if r else 0.0, series="A", n=n, seeds=seeds, max_steps=max_steps,
                 kappa=kappa) for r in (False, True)]


def v0_scan_set(n=1400, seeds=(1,), max_steps=2000000, kappa_agg=1e2, kappa=1e4, series="V0",
                v0s=(0.095, 0.95, 9.5, 95.0), agg_max_steps=None):
    """Method-2 cases with RR for V0/V* = 0.095, 0.95, 9.5, 95 at Phi_I = 0.36 (series "V0":
    series B's soft aggregation, kappa_agg = 1e2; series "V0A": series A's conditions, one
    kappa throughout, as the paper varies V0 around its most used value)."""
    tag = "" if series == "V0" else f"A_k{kappa:.0e}"
    return [case(f"v0scan{tag}_{v0}_N{n}", 2, 0.36, 0.5, rr(0.5), series=series,
                 kappa_agg=kappa_agg, kappa=kappa, v0=v0, n=n, seeds=seeds, max_steps=max_steps,
                 agg_max_steps=agg_max_steps)
            for v0 in v0s]


def v0_scan_records(records):
    """The V0 scan's records: series V0 and V0A, and series A's RR records (N = 1400) as the
    V0A point at series A's V0, relabelled series "V0A": the paper says so ("V0/V* = 9.5
    corresponding to the simulation series labelled A", section on the V0 dependence; its
    series A uses V0 = 9.48 V*)."""
    out = [r for r in records if r.get("series") in ("V0", "V0A")]
    out += [dict(r, series="V0A") for r in records
            if r.get("series") == "A" and r.get("method") == 2 and r.get("rolling")
            and r.get("N") == 1400 and r.get("v0") == SERIES_A_V0]
    return out


def extremes_set(n=1400, seeds=(1,), max_steps=2000000):
    """Method-2 series-B cases at the extremes: frictionless cohesive, and mu_r = 0.5 a."""
    return [case(f"m2B_frictionless_N{n}", 2, 0.26, 0.0, 0.0, series="B-frictionless",
                 kappa_agg=1e2, n=n, seeds=seeds, max_steps=max_steps),
            case(f"m2B_largeRR_N{n}", 2, 0.26, 0.5, 0.5, series="B-largeRR", kappa_agg=1e2,
                 n=n, seeds=seeds, max_steps=max_steps)]


CASE_SETS = {
    # (the method-2 sample needs ~4e5 steps to become one aggregate: a run stops after an
    # aggregation capped with several, so its cap lets it finish)
    "smoke": lambda: method1_set(n=100, seeds=(1,), max_steps=20000)[:2]
    + series_b_set(n=100, seeds=(1,), max_steps=400000)[:1],
    "method1": method1_set,
    "method1_undamped": undamped_set,
    # the paper's kappa for method 1: dt is sqrt(10) smaller, so are the caps in time units
    # unless scaled: the caps (and the settling steps, see run.lammps_command) scale with 1/dt
    "method1_k1e5": lambda: method1_set(seeds=(1,), max_steps=630000, kappa=1e5),
    # issue 12: every cohesive combination at the paper's kappa, two seeds
    "method1_k1e5_cohesive": lambda: method1_set(seeds=(1, 2), max_steps=630000, kappa=1e5,
                                                 cohesion=(True,)),
    "method1_caps_k1e5": method1_caps_set,
    # series A at the paper's kappa (step caps scaled by sqrt(10) with the time step)
    "seriesA_k1e5": lambda: series_a_set(seeds=(1, 2, 3, 4), max_steps=4700000, kappa=1e5),
    # issue 12: series A on the paper's dynamics alone (no settling stage; 3 times series A's
    # cap per stage), beside seriesA_k1e5's settled records of the same I-states
    "seriesA_k1e5_undamped": lambda: [
        dict(c, case=c["case"] + "_undamped", series="A-undamped", undamped=True)
        for c in series_a_set(seeds=(1, 2), max_steps=3 * 4700000, kappa=1e5)],
    # issue 13's N dependence (series A, no RR, P* = 0.01; two samples, as the paper averages
    # I(k) over 2 of 5600) and issue 12's N = 5600 at kappa 1e5
    "seriesA_k1e5_N5600_norr": lambda: series_a_set(n=5600, seeds=(1, 2), max_steps=4700000,
                                                    kappa=1e5)[:1],
    "seriesA_k1e5_N5600_rr": lambda: series_a_set(n=5600, seeds=(1,), max_steps=4700000,
                                                  kappa=1e5)[1:],
    # issue 13's larger sample: each stage ~1-2 h on one core (4.7e6 steps at ~1 ms), so it
    # spans sessions stage by stage (the driver continues it from its restart files)
    "seriesA_k1e5_N22400_norr": lambda: series_a_set(n=22400, seeds=(1,), max_steps=4700000,
                                                     kappa=1e5)[:1],
    # the V0 scan under series A's conditions (Phi_I = 0.36, kappa = 1e5 throughout, RR); its
    # point at V0/V* = 9.48 is series A's RR records (v0_scan_records).  The aggregation's cap:
    # at kappa = 1e4 with a soft aggregation V0/V* = 0.95 and 95 took ~3200 T0 to aggregate,
    # 0.095 more than 2800 T0; at kappa = 1e5 a T0 is ~7100 steps.  The later stages have
    # series A's caps, so that their undamped runs before any settling last as long
    "v0scanA_k1e5": lambda: v0_scan_set(seeds=(1, 2), max_steps=4700000, kappa_agg=1e5,
                                        kappa=1e5, series="V0A", v0s=(0.95, 95.0, 0.095),
                                        agg_max_steps=30000000),
    "seriesB": series_b_set,
    "seriesA": series_a_set,
    "seriesA_N5600": lambda: series_a_set(n=5600, seeds=(1,)),
    "v0scan": v0_scan_set,
    "v0scan_small": lambda: v0_scan_set(n=400, max_steps=300000),
    "extremes": extremes_set,
    # issue 12: the frictionless aggregate as the paper describes it, on its dynamics alone
    # (no settling stage: the state at the step cap, floppy modes counted by cd-rigidity)
    "frictionless_undamped": lambda: [case("m2B_frictionless_N1400_undamped", 2, 0.26, 0.0, 0.0,
                                           series="B-frictionless-undamped", kappa_agg=1e2,
                                           seeds=(1,), max_steps=2000000, undamped=True)],
    "extremes_small": lambda: extremes_set(n=400, max_steps=300000),
}


# sets that are not part of the study's records: the smoke set (seconds, for the tests)
NOT_RECORDED = ("smoke",)


def samples(sets=None):
    """{(case name, seed): case} of the case sets `sets` (default: every set but NOT_RECORDED)."""
    return samples_of(CASE_SETS, [n for n in CASE_SETS if n not in NOT_RECORDED]
                      if sets is None else sets)
