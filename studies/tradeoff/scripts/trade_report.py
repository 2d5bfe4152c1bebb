"""The speed-accuracy study's report: report.md from the records of the trade_* case sets
(trade_cases.trade_settings: a reference setting and one knob changed at a time), and the
examples' presets (presets.py).

    trade_report.py --records records/samples --paper-records ../paper2007/records/samples \
        --to . --presets presets

(the Snakefile's rule report runs it).

For every case (method 1 from Phi_I = 0.13 and 0.36, mu = 0.5 with RR; series A, mu = 0.5
with and without RR, at P* = 0 and 0.01, from the trade_sA records) and setting: the mean
of each observable over the seeds, its deviation from the reference in units of the
reference's seed-to-seed standard deviation, and the cost (disk-steps, wall time and steps to
equilibrium).  A setting is "within" when every observable deviates by less than 2 standard
deviations; a knob is "free speed" when all its settings are within and cheaper.  (An
alternative reading is reported beside it, for information: whether a two-sample test tells
the setting from the reference at all, Welch's t per observable with a Bonferroni correction
for the number of observables; see distinguishable().)  The N
settings are compared with the reference at their own N where the study has one (kappa 1e6
is run at N = 400 and compared with the N = 400 setting).  Series A's "paper" setting is the
reproduction's own series A at kappa = 1e5 (the same I-states, dt = tau/50 and the paper's
tolerance: the examples' protocol), not a run of its own.
"""
import argparse
import math
import os
import re

import numpy as np

from cohesive_disk.markdown import table, write_generated
from cohesive_disk.record_store import RecordStore, main_guard
from cohesive_disk.stats import summarize, welch_p

import presets
import trade_cases

GENERATOR = "studies/tradeoff/scripts/trade_report.py"

OBSERVABLES = [("phi", "Φ"), ("z", "z"), ("z_zero", "z0"), ("x2", "x_2"), ("x3", "x_3"),
               ("h_per_n", "h/N")]
SERIES_A_OBSERVABLES = OBSERVABLES + [("dF", "d_F"), ("xi", "ξ"), ("Rw", "⟨R⟩_w")]
WITHIN = 2.0   # standard deviations
# family-wise level of the alternative reading (Welch's t, Bonferroni over the observables)
SIGNIFICANCE = 0.05
# seeds a reference needs for its seed-to-seed spread, the unit of every deviation
MIN_REFERENCE_SEEDS = 2
_CASE = re.compile(r"^trade_m1_phi(?P<phi>[0-9.]+)_(?P<label>.+)_N(?P<n>\d+)$")
_CASE_SA = re.compile(r"^trade_sA_(?P<rr>rr|norr)_(?P<label>.+)_N(?P<n>\d+)$")
# the reproduction's series A at the paper's kappa: the study's "paper" setting of series A
_PAPER_SA = re.compile(r"^m2A_phi0\.36_mu0\.5_(?P<rr>rr|norr)_N(?P<n>\d+)_k1e\+05$")


def observables(r):
    """The observables of one record (None where not measured); the structure's d_F, ξ and
    ⟨R⟩_w too (method 2)."""
    xk = r.get("x_k") or []
    return {"phi": r.get("phi"), "z": r.get("z"), "z_zero": r.get("z_zero"),
            "x2": xk[2] if len(xk) > 2 else None, "x3": xk[3] if len(xk) > 3 else None,
            "h_per_n": r["h"] / r["N"] if r.get("h") is not None else None,
            "dF": r.get("dF"), "xi": r.get("xi"), "Rw": r.get("Rw")}


def method1_group(phi_I):
    """The case label of method 1 from Phi_I."""
    return f"method 1, Φ_I = {phi_I:g}"


def series_a_group(rolling, pstar):
    """The case label of series A with (True) or without RR at P* = pstar."""
    return f"series A, {'RR' if rolling else 'no RR'}, P* = {pstar:g}"


def group_observables(group):
    """The observables compared in a case: method 1's, and for series A the structure's too
    but Φ at P* = 0 (the freed cell keeps the I-state's Φ, spread ~1e-5)."""
    if not group.startswith("series A"):
        return OBSERVABLES
    return [o for o in SERIES_A_OBSERVABLES if not (o[0] == "phi" and group.endswith("P* = 0"))]


def settings(records):
    """{(case group, label, N): [records]} of the trade_m1 and trade_sA records that reached a
    state (the state at the end counts even if the criterion did not hold: the tolerance is a
    knob); a series-A group with trade records also gets the "paper" setting from the
    reproduction's series A at kappa = 1e5 (equilibrated records, the latest run of each
    sample: the record stores hold one run per sample)."""
    out = {}
    for r in records:
        if r.get("phi") is None or r.get("error"):
            continue
        case = r.get("case", "")
        m, sa = _CASE.match(case), _CASE_SA.match(case)
        if m:
            key = (method1_group(float(m["phi"])), m["label"], int(m["n"]))
        elif sa and r.get("pstar") is not None:
            key = (series_a_group(sa["rr"] == "rr", r["pstar"]), sa["label"], int(sa["n"]))
        else:
            continue
        out.setdefault(key, []).append(r)
    series_a = {(g, n) for g, _, n in out if g.startswith("series A")}
    for r in records:
        m = _PAPER_SA.match(r.get("case", ""))
        if m and r.get("equilibrated") and not r.get("error") and r.get("pstar") is not None:
            group = series_a_group(m["rr"] == "rr", r["pstar"])
            if (group, int(m["n"])) in series_a:
                out.setdefault((group, "paper", int(m["n"])), []).append(r)
    return out


def _stats(obs, names=OBSERVABLES):
    """Mean and seed-to-seed sd of each observable over `obs` (observables() of each record)."""
    mean = {k: _mean([o[k] for o in obs]) for k, _ in names}
    sd = {k: _sd([o[k] for o in obs]) for k, _ in names}
    return mean, sd


def _mean(v):
    return summarize(v).mean


def _sd(v):
    return summarize(v).std


def distinguishable(p_values, significance=SIGNIFICANCE):
    """Whether a setting differs from its reference on some observable: the smallest p-value
    below significance / (number of observables tested), i.e. Welch's t per observable with
    a Bonferroni correction, a family-wise level of `significance`; None with no p-value.
    With 3 seeds a side it detects only large differences: "not distinguishable" says the
    seeds cannot tell, not that the setting is accurate."""
    p = [v for v in p_values.values() if v is not None]
    return (min(p) < significance / len(p)) if p else None


def reference_for(key, by_setting):
    """The reference of setting `key`: the 'reference' label in the same case and N, else the
    N = ... setting ('n<N>') at that N, else None."""
    group, label, n = key
    for ref in ((group, "reference", n), (group, f"n{n}", n)):
        if ref in by_setting and ref != key:
            return ref
    return None


def disk_steps(r):
    """The cost of a sample that does not depend on the machine's load: N times the steps to
    its end (a step costs about the same per disk whatever kappa, dt or the tolerance)."""
    return r["N"] * r["steps"] if r.get("steps") and r.get("N") else None


def comparison(records):
    """Rows of the study: dict(group (the case), phi_I (method 1, else None), label, N, seeds,
    mean, deviation {obs: in sd}, worst, within, wall, steps, speedup), reference rows
    included (deviation 0).  Where the reference has fewer than MIN_REFERENCE_SEEDS seeds
    there is no spread to measure a deviation in: deviation is empty and within None."""
    by = settings(records)
    rows = []
    for key in sorted(by):
        rs = by[key]
        names = group_observables(key[0])
        obs = [observables(r) for r in rs]
        mean, _ = _stats(obs, names)
        wall = _mean([r.get("wall_s") for r in rs])
        cost = _mean([disk_steps(r) for r in rs])
        steps = _mean([r.get("steps") for r in rs])
        ref_key = key if key[1] == "reference" else reference_for(key, by)
        dev, ref_cost = {}, None
        # a reference of one seed has no spread: its case judges no setting yet
        judged = ref_key is not None and len(by[ref_key]) >= MIN_REFERENCE_SEEDS
        if ref_key is not None:
            ref_cost = _mean([disk_steps(r) for r in by[ref_key]])
        if judged:
            ref_obs = [observables(r) for r in by[ref_key]]
            ref_mean, ref_sd = _stats(ref_obs, names)
            for k, _ in names:
                # an observable fewer than two reference seeds give (<R>_w, undefined where the
                # holes percolate the cell) has no spread either: no deviation
                if mean[k] is None or ref_mean[k] is None or ref_sd[k] is None:
                    continue
                if ref_sd[k]:
                    dev[k] = abs(mean[k] - ref_mean[k]) / ref_sd[k]
                elif mean[k] == ref_mean[k]:
                    dev[k] = 0.0
                else:
                    dev[k] = math.inf
        worst = max(dev.values()) if dev else None
        p_values = {}
        if judged:
            for k in dev:    # the observables the 2-sd rule compares
                p_values[k] = welch_p([o[k] for o in obs], [o[k] for o in ref_obs])
        phi_I = _CASE.match(rs[0]["case"])
        rows.append(dict(group=key[0], phi_I=float(phi_I["phi"]) if phi_I else None,
                         label=key[1], N=key[2], seeds=len(rs), mean=mean,
                         deviation=dev, worst=worst, reference=ref_key,
                         within=(worst is not None and worst < WITHIN) if judged else None,
                         p_values=p_values, distinguishable=distinguishable(p_values),
                         wall=wall, steps=steps,
                         cost=cost, speedup=(ref_cost / cost) if ref_cost and cost else None,
                         equilibrated=sum(bool(r.get("equilibrated")) for r in rs)))
    return rows


def knob_of(label):
    """The knob of a setting label ('dt_divisor20' -> 'dt_divisor'), None for the reference
    and for the paper preset (two knobs at once)."""
    if label in ("reference", "paper"):
        return None
    return re.match(r"^([a-z_]+?)(?=[0-9])", label).group(1) if re.match(
        r"^[a-z_]+?[0-9]", label) else label


# a setting is "cheaper" when it saves at least this factor of the reference's cost: a knob
# that does not change the cost (a cap that hardly engages) is no speed, free or not, whatever
# the chance of its runs' step counts
FREE_SPEEDUP = 1.1


def free_knobs(rows):
    """Knobs every cheaper setting (speed-up ≥ FREE_SPEEDUP) of which is within 2 sd in every
    case."""
    by_knob = {}
    for r in rows:
        knob = knob_of(r["label"])
        if knob is None or r["speedup"] is None or r["speedup"] < FREE_SPEEDUP:
            continue
        if r.get("within", False) is None:
            continue    # a case whose reference has no spread yet judges nothing
        by_knob.setdefault(knob, []).append(r["within"])
    return sorted(k for k, v in by_knob.items() if v and all(v))


def pareto_figure(rows, path):
    """Cost (disk-steps per sample) against the worst deviation, one panel per case (two
    panels a row)."""
    from cohesive_disk.plot import pyplot
    plt = pyplot()
    groups = sorted({r["group"] for r in rows})
    ncols = min(2, len(groups))
    nrows = (len(groups) + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.5 * ncols, 4.2 * nrows), squeeze=False)
    for ax in axes.flat[len(groups):]:
        ax.set_visible(False)
    for ax, group in zip(axes.flat, groups):
        for r in (r for r in rows if r["group"] == group and r["worst"] is not None and r["cost"]):
            worst = min(r["worst"], 50.0)    # (an infinite one: a reference without spread)
            ax.plot(r["cost"], worst, "o", color="C0" if r["within"] else "C3")
            ax.annotate(r["label"] + (" (≥ 50)" if r["worst"] > 50 else ""), (r["cost"], worst),
                        fontsize=7, xytext=(3, 3),
                        textcoords="offset points")
        ax.axhline(WITHIN, color="0.5", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_yscale("symlog", linthresh=1.0)
        ax.set_ylim(bottom=0.0)
        ax.set_xlabel("cost per sample (disk-steps to equilibrium)")
        ax.set_ylabel("worst deviation from the reference (seed sd)")
        ax.set_title(group + (", μ = 0.5, RR" if group.startswith("method 1") else ", μ = 0.5"))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def series_a_kappa(records, reference_kappa=1e5):
    """Series A (N = 1400) at each kappa against the paper's kappa, from the reproduction's
    records (the latest run of each sample, equilibrated ones): rows dict(rolling, pstar,
    kappa, seeds, mean, deviation {obs: in units of the reference kappa's seed sd}, worst,
    steps, wall).  These runs are the reproduction's (dt = tau/50, the paper's tolerance), not
    the study's reference: their difference is kappa's alone."""
    rs = [r for r in records if r.get("method") == 2 and r.get("series") == "A"
          and r.get("N") == 1400 and r.get("equilibrated") and not r.get("erate")]
    groups = {}
    for r in rs:
        groups.setdefault((bool(r.get("rolling")), r["pstar"], r["kappa"]), []).append(r)
    rows = []
    for (rolling, pstar, kappa), g in sorted(groups.items()):
        obs = [observables(r) for r in g]
        mean = {k: _mean([o[k] for o in obs]) for k, _ in SERIES_A_OBSERVABLES}
        ref = groups.get((rolling, pstar, reference_kappa))
        dev = {}
        if ref is not None and kappa != reference_kappa:
            ref_obs = [observables(r) for r in ref]
            for k, _ in SERIES_A_OBSERVABLES:
                if k == "phi" and pstar == 0.0:
                    continue    # the freed cell keeps the I-state's Phi: a spread of ~1e-5
                m, sd = _mean([o[k] for o in ref_obs]), _sd([o[k] for o in ref_obs])
                if mean[k] is not None and m is not None and sd:
                    dev[k] = abs(mean[k] - m) / sd
        rows.append(dict(rolling=rolling, pstar=pstar, kappa=kappa, seeds=len(g), mean=mean,
                         deviation=dev, worst=max(dev.values()) if dev else None,
                         steps=_mean([r.get("steps") for r in g]),
                         wall=_mean([r.get("wall_s") for r in g])))
    return rows


def series_a_table(rows):
    """The markdown table of series_a_kappa's rows."""
    head = ["RR", "P*", "κ", "seeds"] + [name for _, name in SERIES_A_OBSERVABLES] + [
        "worst (sd)", "steps"]
    cells = [["RR" if r["rolling"] else "no RR", f"{r['pstar']:g}", f"{r['kappa']:.0e}",
              r["seeds"]]
             + [("—" if r["mean"][k] is None else f"{r['mean'][k]:.3f}")
                + ("" if k not in r["deviation"] else f" ({r['deviation'][k]:.1f})")
                for k, _ in SERIES_A_OBSERVABLES]
             + ["—" if r["worst"] is None else f"{r['worst']:.1f}",
                "—" if r["steps"] is None else f"{r['steps']:.3g}"] for r in rows]
    return table(cells, head)


def study_table(rows, names, first, first_cell):
    """The Markdown table of comparison rows: the case, setting, N, seeds, equilibrated count,
    each observable's mean (deviation in sd), the worst deviation, within, whether Welch's
    test tells it from the reference, wall, steps and speed-up."""
    head = [first, "setting", "N", "seeds", "eq"] + [name for _, name in names] + [
        "worst (sd)", "within 2 sd", "Welch: differs", "wall (s)", "steps", "speed-up"]
    cells = []
    for r in rows:
        cells.append([first_cell(r), r["label"], r["N"], r["seeds"], r["equilibrated"]]
                     + [("—" if r["mean"].get(k) is None else f"{r['mean'][k]:.3f}")
                        + ("" if k not in r["deviation"] else f" ({r['deviation'][k]:.1f})")
                        for k, _ in names]
                     + ["—" if r["worst"] is None else f"{r['worst']:.1f}",
                        "—" if r["within"] is None else "yes" if r["within"] else "no",
                        "—" if r["distinguishable"] is None else
                        "yes" if r["distinguishable"] else "no",
                        "—" if r["wall"] is None else f"{r['wall']:.0f}",
                        "—" if r["steps"] is None else f"{r['steps']:.3g}",
                        "—" if r["speedup"] is None else f"{r['speedup']:.2f}"])
    return table(cells, head)


def fast_sentence(fast):
    """What the fast preset is, from presets.fast_setting."""
    if fast is None:
        return ("is the reference for now: no numerical setting is within "
                f"{WITHIN:g} sd in every case yet.")
    return (f"is the setting {fast[0]}, the cheapest numerical one within {WITHIN:g} sd in every "
            f"case ({fast[2]:.2f}× faster than the reference in the slower case).")


def write_tradeoff(records, path, presets_folder=None):
    """The report `path` (and its figure in figures/ beside it) from the records (the study's
    and the paper study's series A); returns the text.  With `presets_folder` the presets are
    written there too."""
    rows = comparison(records)
    sa_rows = [r for r in series_a_kappa(records)]
    fast = presets.fast_setting(rows)
    if presets_folder:
        presets.write_presets(rows, presets_folder)
    m1_rows = [r for r in rows if r["phi_I"] is not None]
    sa_study = [r for r in rows if r["phi_I"] is None]
    figure = ""
    if rows:   # beside the report
        folder = os.path.join(os.path.dirname(os.path.abspath(path)), "figures")
        os.makedirs(folder, exist_ok=True)
        pareto_figure(rows, os.path.join(folder, "tradeoff_pareto.png"))
        figure = "![cost against deviation](figures/tradeoff_pareto.png)\n\n"
    free = free_knobs(rows)
    # the alternative reading: "within" wherever the seeds cannot tell the setting apart
    fast_welch = presets.fast_setting([dict(r, within=None if r["distinguishable"] is None
                                            else not r["distinguishable"]) for r in rows])
    text = f"""<!-- generated by {GENERATOR}: do not edit -->
# What accuracy costs: the speed–accuracy study (issue 14)

Generated by `{GENERATOR}` from the records of the `trade_*`
case sets (`trade_cases.trade_settings`); do not edit by hand.  Reference: κ = 1e5, Δt = τ/100,
tolerance 1e-5 F1 (the kinetic one as its square), the default cell mass, no cap; each other
setting changes one knob, but "paper" (the paper preset: Δt = τ/50 and the paper's tolerance
1e-4).  Observables: mean over the seeds, and in brackets the deviation
from the reference in units of the reference's seed-to-seed standard deviation; "within"
when every deviation is below {WITHIN:g}.  A case whose reference has fewer than
{MIN_REFERENCE_SEEDS} seeds has no spread yet: its deviations are left blank, "within" is "—",
and it neither vetoes nor makes a free knob or the fast preset; so is an observable that fewer
than 2 of the reference's seeds give (⟨R⟩_w, undefined in a seed whose holes percolate).  Cost: disk-steps to the end of the run (N × steps;
a step costs about the same per disk at any κ, Δt or tolerance), and the speed-up is the
reference's disk-steps over the setting's; wall times, on a machine shared with other runs,
are shown for scale only.

{len(rows)} settings measured.  Knobs that are free speed (every setting at least
{FREE_SPEEDUP:g} times cheaper than the reference within {WITHIN:g} sd in every case with a reference spread): {", ".join(free) if free else "none so far"}.

Presets: `-var preset NAME` in examples/method1/in.method1 and examples/method2/in.method2
(files examples/common/presets/NAME.lmp, copies of the study's presets/NAME.lmp written with
this page by `studies/tradeoff/scripts/presets.py`; a -var given beside it wins).  Only the numerical knobs
(κ, Δt, tolerance) make presets: the cell mass and the cap change the compaction itself, N the
sample.
- "converged": the reference.
- "paper": the paper's parameters (κ = 1e5, tolerance 1e-4 F1; Δt = τ/50, the paper gives none).
- "fast": {fast_sentence(fast)}

Another reading of "within", reported for information (the presets follow the one above): the
column "Welch: differs" says whether a two-sample test tells the setting from the reference
on some observable, Welch's t test per observable (the setting's seeds against the
reference's) with a Bonferroni correction for the number of observables compared, at a
family-wise level of {SIGNIFICANCE:g}.  The 2-sd rule asks more than that test: it compares a
mean over the seeds with one seed's spread, so with about ten observables chance alone makes
some deviation exceed 2 sd more often than not; the test controls that chance, but with 3 to 5
seeds a side it detects only large differences, so "no" means the seeds cannot tell, not that
the setting is accurate.  Under this reading the cheapest numerical setting no case tells apart
{"would be " + fast_welch[0] + f" ({fast_welch[2]:.2f}× faster than the reference in the slower case)" if fast_welch else "would be none"}.

{figure}{study_table(m1_rows, OBSERVABLES, "Φ_I", lambda r: f"{r['phi_I']:g}") if m1_rows else "No records of the trade_m1 sets yet: run the case set `trade_method1`."}

## Series A, the numerical knobs

Case set `trade_seriesA` (`trade_cases.trade_series_a_set`): series A (Φ_I = 0.36, V0 = 9.48 V*,
μ = 0.5, N = 1400, 3 seeds and 2 more for {", ".join(sorted(trade_cases.TRADE_SERIES_A_MORE_SEEDS))}: the table's seeds column says how many have run, with and without RR), the reference and the numerical knobs Δt
(τ/20, τ/50), κ = 1e4 and the tolerance 1e-3, each stage's step cap lasting as long in time
units as series A's; "paper" is the reproduction's series A at κ = 1e5 (Δt = τ/50, the paper's
tolerance; the same I-states).  Observables at each stage's end, d_F, ξ and ⟨R⟩_w from the
records' fits; Φ is not compared at P* = 0 (the freed cell keeps the I-state's).  Cost: disk-steps
from the I-state to the end of the stage.

{study_table(sa_study, SERIES_A_OBSERVABLES, "case", lambda r: r["group"]) if sa_study else "No records of `trade_seriesA` yet."}

## Series A: κ = 1e4 against the paper's 1e5, from the reproduction's records

What the reproduction's own series-A records measure of κ, apart from the study above.
Both κ ran with Δt = τ/50 and the paper's tolerance; mean over the
equilibrated samples, in brackets the deviation from κ = 1e5 in units of its seed-to-seed
standard deviation (few seeds: a rough scale; none for Φ at P* = 0, which stays at the
I-state's 0.36 to 1e-4), steps to the stage's equilibrium (absolute step of the run, from the
I-state).

{series_a_table(sa_rows) if sa_rows else "No series-A records at two κ yet."}
"""
    return write_generated(path, text, f"{len(rows)} settings")


def main(argv=None):
    """The command line (see the module)."""
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--records", required=True, help="the study's record files")
    ap.add_argument("--paper-records", required=True,
                    help="the paper study's record files (its series A: the 'paper' setting "
                         "and the kappa comparison)")
    ap.add_argument("--to", required=True, help="the folder of report.md and figures/")
    ap.add_argument("--presets", help="the folder of the presets written (default none)")
    a = ap.parse_args(argv)
    records = RecordStore(a.records).load_all() + RecordStore(a.paper_records).load_all()
    write_tradeoff(records, os.path.join(a.to, "report.md"), a.presets)


if __name__ == "__main__":
    main_guard(main, "trade_report.py")
