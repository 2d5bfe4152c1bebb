"""Write the paper study's report.md and its figures from the records alone (and the written
states where they are: the run folders, the committed states/ archives).

    report.py --results records/results.json --lost records/results_history_lost.json \
        --superseded records/superseded.json --states states --runs runs --to .

(the Snakefile's rule report runs it: `snakemake -s studies/paper2007/Snakefile --cores 2 report`)

Every number in the report comes from the records.  Means and standard deviations are taken
over the samples that reached the equilibrium criterion ("equilibrated": true); samples that
did not (step cap reached, failure) are counted in the tables' n columns and listed, never
averaged in.  A second set of columns gives the same statistics over all samples at the end of
their run, labelled as such, because a packing whose structure is set but whose residual
vibrations exceed the tolerance still tells something (see "Equilibration" in the report).
"""
import argparse
import glob
import json
import math
import os
import tarfile
import tempfile

import numpy as np

from cohesive_disk import aggregation_rate, plot
from cohesive_disk.markdown import write_generated
from cohesive_disk.method_sample import (CAPPED_AGGREGATION, METHOD2_STAGES,
                                         one_aggregate_with_rattlers, stage_log)
from cohesive_disk.record_store import main_guard, read_records

import state_figures
import statements
import structure_section
from cases import v0_scan_records
from run_folders import RunFolders
from tables import group, mean_std, rr_label, table

GENERATOR = "studies/paper2007/scripts/report.py"
# the method-2 series of the paper's tables p0 and p001, and series A run on the paper's dynamics
# alone (seriesA_k1e5_undamped), shown beside them
SYSTEMATIC_SERIES = ("A", "A-undamped", "B", "A0")


def stat_columns(rs, fields, digits=3):
    """Table cells: equilibrated/total, then mean ± std of `fields` over the equilibrated
    records, then of the first two fields over all records."""
    eq = [r for r in rs if r.get("equilibrated")]
    cols = [f"{len(eq)}/{len(rs)}"]
    cols += [mean_std([r.get(f) for r in eq], digits) for f in fields]
    cols += [mean_std([r.get(f) for r in rs], digits) for f in fields[:2]]
    return cols


def settled_count(rs):
    """How many equilibrated records needed the damped settling."""
    return sum(1 for r in rs if r.get("equilibrated") and r.get("settled"))


def method1_tables(records):
    """The Markdown tables of the method-1 records (cohesionless and cohesive)."""
    parts = []
    for cohesive in (False, True):
        rs = [r for r in records if r["method"] == 1 and bool(r["cohesive"]) == cohesive
              and not r.get("undamped") and not r.get("erate")]
        if not rs:
            continue
        rows = []
        for (phi_i, mu, rr, kappa, n), g in group(rs, lambda r: (
                r["phi_I"], r["mu"], rr_label(r), r["kappa"], r["N"])).items():
            rows.append([phi_i, mu, rr, f"{kappa:.0e}", n]
                        + stat_columns(g, ["phi", "z", "z_star"]) + [settled_count(g)])
        title = ("Method 1 without cohesion, P/K_N = 1e-5" if not cohesive else
                 "Method 1 with cohesion, P* = 0.01")
        parts.append(f"### {title}\n\n" + table(rows, [
            "Φ_I", "μ", "RR", "κ", "N", "n eq/n", "Φ", "z", "z*", "Φ (all, at end)",
            "z (all, at end)", "eq. after settling"]))
    return "\n\n".join(parts)


def cap_table(records):
    """Method 1 under a cap on the areal rate (the paper's test of section III.C) beside the
    uncapped records of the same case, with the peak rates of every record."""
    rs = [r for r in records if r["method"] == 1 and r.get("phi_I") == 0.13 and r["cohesive"]
          and not r.get("undamped") and r.get("peak_rate_area") is not None]
    if not rs:
        return "No method-1 records with their peak rates."
    rows = []
    for (kappa, mu, rr, erate), g in group(rs, lambda r: (
            r["kappa"], r["mu"], rr_label(r), r.get("erate") or 0.0)).items():
        rows.append([f"{kappa:.0e}", mu, rr, f"{erate:g}" if erate else "uncapped"]
                    + stat_columns(g, ["phi", "z", "peak_rate_axis", "peak_rate_area"])
                    + [settled_count(g)])
    return table(rows, ["κ", "μ", "RR", "cap on −Ȧ/A (T0⁻¹)", "n eq/n", "Φ", "z",
                        "peak ε̇ per axis", "peak −Ȧ/A", "Φ (all, at end)", "z (all, at end)",
                        "eq. after settling"])


def peak_rate_table(records):
    """The peak strain rates (per axis and of the area) of every stage, by case group."""
    rs = [r for r in records if r.get("peak_rate_area") is not None]
    if not rs:
        return "No records with their peak rates (recorded since the CELLRATE lines)."
    rows = []
    for (method, series, stage, kappa, rr, erate), g in group(rs, lambda r: (
            r["method"], r.get("series") or "—", r["stage"], r["kappa"], rr_label(r),
            r.get("erate") or 0.0)).items():
        rows.append([method, series, stage, f"{kappa:.0e}", rr,
                     f"{erate:g}" if erate else "—", len(g),
                     mean_std([r["peak_rate_axis"] for r in g], 4),
                     mean_std([r["peak_rate_area"] for r in g], 4)])
    return table(rows, ["method", "series", "stage", "κ", "RR", "method-1 cap", "records",
                        "peak ε̇ per axis (T0⁻¹)", "peak −Ȧ/A (T0⁻¹)"])


def undamped_pairs(records):
    """[(undamped record, its twin or None)]: each stage of a sample run on the paper's dynamics
    alone (case suffix _undamped) with the same stage of the same sample in the main tables,
    in the order of case, seed and pressure."""
    settled = {(r["case"], r["seed"], r.get("stage")): r for r in records
               if not r.get("undamped")}
    return [(u, settled.get((u["case"].replace("_undamped", ""), u["seed"], u.get("stage"))))
            for u in sorted((r for r in records if r.get("undamped")),
                            key=lambda r: (r["case"], r["seed"], r.get("pstar") or 0.0))]


def undamped_difference_table(records):
    """Per table of the report (method, series, RR case, κ, stage): the main records minus the
    same stages on the paper's dynamics alone (undamped_pairs), mean ± sd over the pairs, with
    how many of each side met the criterion."""
    def per_disk_h(r):
        return r["h"] / r["N"] if r.get("h") is not None else None
    fields = (("phi", lambda r: r.get("phi")), ("z", lambda r: r.get("z")),
              ("z0", lambda r: r.get("z_zero")), ("h/N", per_disk_h))
    pairs = [(u, d) for u, d in undamped_pairs(records) if d is not None]
    rows = []
    for (method, series, coh, rr, kappa, stage), g in group(
            pairs, lambda p: (p[1]["method"], p[1].get("series") or "—",
                              "coh" if p[1].get("cohesive", True) else "no coh", rr_label(p[1]),
                              p[1].get("kappa"), p[1].get("stage") or "—")).items():
        diffs = []
        for _, get in fields:
            diffs.append(mean_std([get(d) - get(u) for u, d in g
                                   if get(d) is not None and get(u) is not None]))
        rows.append([method, series, coh, rr, f"{kappa:.0e}" if kappa else "—", stage, len(g),
                     sum(1 for u, _ in g if u.get("equilibrated")),
                     sum(1 for _, d in g if d.get("equilibrated"))] + diffs)
    if not rows:
        return "No undamped runs."
    return table(rows, ["method", "series", "cohesion", "RR", "κ", "stage", "pairs",
                        "eq (paper's dynamics)",
                        "eq (main)", "ΔΦ (main − paper's)", "Δz", "Δz0", "Δh/N"])


def undamped_table(records):
    """Samples run twice from the same I-state: with the settling stage after a short cap (the
    main tables) and on the paper's dynamics alone with a long cap (case suffix _undamped), a
    row per stage (method 2: P* = 0 and 0.01), each beside the same stage of its twin."""
    rows = []
    for u, d in undamped_pairs(records):
        def cols(r):
            if r is None:
                return ["—"] * 7
            h = r.get("h")
            return ["yes" if r.get("equilibrated") else "no",
                    "yes" if r.get("settled") else "no", f"{r['steps']:.3g}",
                    f"{r['phi']:.4f}" if r.get("phi") is not None else "—",
                    f"{r['z']:.3f}" if r.get("z") is not None else "—",
                    f"{r['z_zero']:.3f}" if r.get("z_zero") is not None else "—",
                    f"{h / r['N']:.3f}" if h is not None else "—"]
        rows.append([u["case"].replace("_undamped", ""), u["seed"], u.get("stage") or "—"]
                    + cols(u) + cols(d))
    if not rows:
        return "No undamped runs."
    return table(rows, ["case", "seed", "stage", "eq (undamped)", "settled", "steps", "Φ", "z", "z0",
                        "h/N", "eq (main)", "settled", "steps", "Φ", "z", "z0", "h/N"])


def method2_tables(records):
    """The Markdown table of the method-2 series A and B records."""
    rs = [r for r in records if r["method"] == 2 and r.get("series") in SYSTEMATIC_SERIES]
    if not rs:
        return "No method-2 series A/B records."
    rows = []
    for (series, phi_i, mu, rr, pstar, kappa, n), g in group(
            rs, lambda r: (r["series"], r["phi_I"], r["mu"], rr_label(r), r["pstar"], r["kappa"],
                           r["N"])).items():
        rows.append([series, phi_i, mu, rr, pstar, f"{kappa:.0e}", n]
                    + stat_columns(g, ["phi", "z", "z_plus", "z_minus", "z_zero"])
                    + [settled_count(g)])
    return table(rows, ["series", "Φ_I", "μ", "RR", "P*", "κ", "N", "n eq/n", "Φ", "z", "z+", "z−",
                        "z0", "Φ (all, at end)", "z (all, at end)", "eq. after settling"])


def special_tables(records):
    """The Markdown table of the V0-scan and extreme-parameter records."""
    rs = [r for r in records if r["method"] == 2 and r.get("series") not in SYSTEMATIC_SERIES]
    if not rs:
        return "No V0-scan or extreme-parameter records."
    rows = []
    for (series, v0, mu, rr, pstar, n), g in group(
            rs, lambda r: (r["series"], r.get("v0"), r["mu"], rr_label(r), r["pstar"],
                           r["N"])).items():
        rows.append([series, v0, mu, rr, pstar, n]
                    + stat_columns(g, ["phi", "z", "z_plus", "z_minus", "z_zero", "N_plus_mean",
                                       "N_minus_mean"]) + [settled_count(g)])
    return table(rows, ["series", "V0/V*", "μ", "RR", "P*", "N", "n eq/n", "Φ", "z", "z+", "z−",
                        "z0", "⟨N+⟩/F0", "⟨N−⟩/F0", "Φ (all, at end)", "z (all, at end)",
                        "eq. after settling"])


def fractal_table(records):
    """The Markdown table of the fractal fits (d_F, xi) of the method-2 records."""
    rs = [r for r in records if r["method"] == 2]
    if not rs:
        return "No method-2 records."
    rows = []
    for (series, v0, rr, pstar, kappa, n), g in group(
            rs, lambda r: (r["series"], r.get("v0"), rr_label(r), r["pstar"], r["kappa"],
                           r["N"])).items():
        eq = [r for r in g if r.get("equilibrated")]
        # a fit that did not converge (LM) gives no d_F, xi
        fit = [r for r in eq if r.get("fit_converged")]
        fit_all = [r for r in g if r.get("fit_converged")]
        rows.append([series, v0, rr, pstar, f"{kappa:.0e}", n, f"{len(eq)}/{len(g)}", len(fit),
                     mean_std([r.get("dF") for r in fit], 2), resolved_xi(fit),
                     mean_std([r.get("Rw") for r in eq], 2), len(fit_all),
                     mean_std([r.get("dF") for r in fit_all], 2), resolved_xi(fit_all)])
    return table(rows, ["series", "V0/V*", "RR", "P*", "κ", "N", "n eq/n", "fits converged (eq)",
                        "d_F", "ξ/a [resolved/fits]", "⟨R⟩_w/a", "fits converged (all)",
                        "d_F (all)", "ξ/a (all) [resolved/fits]"])


def resolved_xi(fits):
    """xi over the fits whose k range reaches below 1/xi (xi_resolved); a larger xi is only a
    bound the data cannot place.  Records without the key (older driver) count as resolved."""
    ok = [r for r in fits if r.get("xi_resolved", True)]
    return f"{mean_std([r.get('xi') for r in ok], 1)} [{len(ok)}/{len(fits)}]"


def rigidity_table(records):
    """The Markdown table of the rigidity measurements (h, k) and the Rumpf ratio."""
    rows = []
    for (method, series, coh, mu, rr, pstar, kappa, n), g in group(
            [r for r in records if not r.get("undamped")],
            lambda r: (r["method"], r.get("series") or "—", "coh" if r["cohesive"] else "no coh",
                       r["mu"], rr_label(r), r["pstar"], r["kappa"], r["N"])).items():
        eq = [r for r in g if r.get("equilibrated")]
        # at P* = 0 the Rumpf force vanishes: the ratio is meaningless there
        rumpf = [r.get("rumpf_ratio") if r["pstar"] != 0 else None for r in eq]
        load = "P/K_N=1e-5" if pstar is None else pstar
        rows.append([method, series, coh, mu, rr, load, f"{kappa:.0e}", n, f"{len(eq)}/{len(g)}",
                     mean_std([r["h"] / r["N"] if r.get("h") is not None else None for r in eq], 3),
                     mean_std([r["k"] / r["N"] if r.get("k") is not None else None for r in eq], 3),
                     mean_std(rumpf, 3),
                     sum(1 for r in g if r.get("rigidity_identity_holds") is False)])
    return table(rows, ["method", "series", "cohesion", "μ", "RR", "P*", "κ", "N", "n eq/n", "h/N",
                        "k/N", "Rumpf ratio", "identity N_f+h=M+k fails"])


def cost_table(records):
    """The Markdown table of the wall time per sample and per disk-step."""
    rows = []
    per_disk_step = []
    for (method, series, kappa, undamped, n), g in group(records, lambda r: (
            r["method"], r.get("series") or "—", r["kappa"], bool(r.get("undamped")),
            r["N"])).items():
        # a method-2 sample has two records with the same wall time: count it once
        samples = {(r["case"], r["seed"]): r for r in g}.values()
        walls = [r["wall_s"] for r in samples if r.get("wall_s")]
        steps = [max(x.get("steps") or 0 for x in g if (x["case"], x["seed"]) == (r["case"], r["seed"]))
                 for r in samples]
        for w, s in zip(walls, steps):
            if s:
                per_disk_step.append(w / (s * n))
        rows.append([method, series, f"{kappa:.0e}", "undamped" if undamped else "settled if capped",
                     n, len(samples), mean_std(walls, 0), mean_std(steps, 0),
                     f"{sum(walls) / 3600:.2f}"])
    return table(rows, ["method", "series", "κ", "protocol", "N", "samples", "wall s / sample",
                        "steps / sample", "core-hours"]), per_disk_step


def settling_summary(records):
    """How long the settled method-1 records needed beyond their undamped cap."""
    extra = [r["steps"] - r["max_steps_per_stage"] for r in records
             if r["method"] == 1 and r.get("equilibrated") and r.get("settled")
             and r.get("steps") is not None and r.get("max_steps_per_stage")]
    if not extra:
        return ""
    return (f"Settled method-1 records reached the criterion {np.median(extra):.3g} steps "
            f"(median; at most {max(extra):.3g}) after their undamped cap.")


def balance_summary(records):
    """The span of the max pair force balance of equilibrated records and of the others."""
    def span(rs):
        v = [r["max_pair_force_balance"] for r in rs if r.get("max_pair_force_balance") is not None]
        return f"{min(v):.2g} to {max(v):.2g} ({len(v)} records)" if v else "not measured"
    eq = [r for r in records if r.get("equilibrated")]
    rest = [r for r in records if not r.get("equilibrated")]
    return f"equilibrated {span(eq)}; the others {span(rest)}"


def status_lines(records):
    """The report's status lines: records, samples, equilibrated, settled, failed."""
    samples = {(r["case"], r["seed"]) for r in records}
    failed = [r for r in records if r.get("error")]
    eq = [r for r in records if r.get("equilibrated")]
    settled = [r for r in eq if r.get("settled")]
    lines = [f"- {len(records)} records from {len(samples)} samples "
             f"({len({r['case'] for r in records})} cases).",
             f"- {len(eq)} records reached the equilibrium criterion, {len(settled)} of them only "
             "after the damped settling stage; "
             f"{len(records) - len(eq)} did not (step caps), {len(failed)} carry an error.",
             "- Force balance of the written states, summed from their pair forces "
             "(`max_pair_force_balance`, max over disks of |net force|/F1): "
             + balance_summary(records) + "."]
    for r in failed[:20]:
        lines.append(f"  - {r['case']} seed {r['seed']} {r.get('stage')}: {r['error']}")
    return "\n".join(lines)


def figures(records, FIGURES):
    """Write the report's figures (FIGURES/*.png) from the records;
    returns the names of the files made."""
    plt = plot.pyplot()
    os.makedirs(FIGURES, exist_ok=True)
    made = []
    m1 = [r for r in records if r["method"] == 1 and r.get("phi") is not None]
    if m1:
        fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
        for (coh, mu, rr), g in group(m1, lambda r: (r["cohesive"], r["mu"], rr_label(r))).items():
            by = group(g, lambda r: (r["phi_I"],))
            x = [k[0] for k in by]
            for ax, f in zip(axes, ("phi", "z")):
                y = [np.mean([r[f] for r in v]) for v in by.values()]
                e = [np.std([r[f] for r in v]) for v in by.values()]
                ax.errorbar(x, y, e, marker="o" if coh else "s", ls="-" if coh else "--",
                            capsize=2, label=f"{'coh' if coh else 'no coh'} μ={mu} {rr}")
        axes[0].set_ylabel("Φ")
        axes[1].set_ylabel("z")
        for ax in axes:
            ax.set_xlabel("Φ_I")
        axes[1].legend(fontsize=6)
        fig.suptitle("Method 1, cohesive (circles) and not (squares): mean ± std over all samples",
                     fontsize=8)
        plot.save(fig, os.path.join(FIGURES, "method1_phi_z.png"), dpi=90)
        made.append(("method1_phi_z.png", "Method 1: Φ and z versus Φ_I (mean and std over all "
                     "samples at the end of their run)"))
    v0 = [r for r in v0_scan_records(records) if r.get("z") is not None]
    if v0:
        fig, ax = plt.subplots(figsize=(6.4, 3.2))
        for (series, kappa, pstar), g in group(
                v0, lambda r: (r["series"], r["kappa"], r["pstar"])).items():
            by_v0 = group(g, lambda r: (r["v0"],))
            if len(by_v0) < 2:
                continue    # a series-A group alone (no scan at its kappa): in its own tables
            v0s = sorted(by_v0)
            z = [(float(np.mean([r["z"] for r in by_v0[v]])),
                  float(np.std([r["z"] for r in by_v0[v]], ddof=1)) if len(by_v0[v]) > 1
                  else 0.0) for v in v0s]
            ax.errorbar([v[0] for v in v0s], [m for m, _ in z], yerr=[sd for _, sd in z],
                        fmt="o-" if series == "V0A" else "s--", capsize=2, ms=4,
                        label=f"{series} κ={kappa:g} P*={pstar:g}")
            eq = [(v[0], m) for v, (m, _) in zip(v0s, z)
                  if all(r.get("equilibrated") for r in by_v0[v])]
            ax.semilogx([v for v, _ in eq], [m for _, m in eq], "k*", ms=8)
        ax.set_xscale("log")
        ax.set_xlabel("V0/V*")
        ax.set_ylabel("z")
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        ax.set_title("V0 scan with RR: mean ± sd over seeds (★ = all equilibrated; V0A at 9.48 ="
                     " series A)", fontsize=7)
        plot.save(fig, os.path.join(FIGURES, "v0_scan_z.png"), dpi=90)
        made.append(("v0_scan_z.png", "Coordination number versus V0/V* (paper's fig. z-v0)"))
    xk = [r for r in records if r.get("x_k") and r.get("cohesive")]
    if xk:
        fig, ax = plt.subplots(figsize=(4, 3))
        for (method, pstar), g in group(xk, lambda r: (r["method"], r["pstar"])).items():
            width = max(len(r["x_k"]) for r in g)
            m = np.mean([np.pad(r["x_k"], (0, width - len(r["x_k"]))) for r in g], axis=0)
            ax.plot(range(width), 100 * m, "o-", label=f"method {method}, P*={pstar}")
        ax.set_xlabel("k (interacting neighbours)")
        ax.set_ylabel("x_k (%)")
        ax.legend(fontsize=7)
        plot.save(fig, os.path.join(FIGURES, "local_coordination.png"), dpi=90)
        made.append(("local_coordination.png", "Local coordination x_k, cohesive samples"))
    return made


def estimates(per_disk_step, records=()):
    """Core-hours of the paper's full program at the measured cost per disk-step, with the steps
    per sample measured here where the same protocol ran (at kappa = 1e4: times sqrt(10) for
    kappa = 1e5), else an assumption stated below."""
    if not per_disk_step:
        return "No measured cost yet."
    c = float(np.median(per_disk_step))
    dt_ratio = math.sqrt(10.0)  # kappa = 1e5: time step sqrt(10) smaller than at 1e4

    def measured(pick):
        per_sample = {}
        for r in records:
            if pick(r) and r.get("steps") and not r.get("undamped"):
                key = (r["case"], r["seed"])
                per_sample[key] = max(per_sample.get(key, 0), r["steps"])
        return (float(np.mean(list(per_sample.values()))), len(per_sample)) if per_sample else None

    rows = []
    # (what, N, samples, the measured analogue, assumed steps at 1e4, kappa 1e5?): steps
    # measured at the plan's kappa where there are such records, else at kappa = 1e4 times
    # sqrt(10) for a plan at 1e5, else the assumption (the aggregation/compaction durations
    # of the paper's fig. prep: method 2 ~1e4 T0 at N = 1400, ~2.3e7 steps at kappa = 1e4)
    def m2(series, n):
        return lambda r: r["method"] == 2 and r.get("series") == series and r["N"] == n
    def m1(r):
        return r["method"] == 1 and not r.get("erate") and r["N"] == 1400
    plan = [("method 1, κ=1e5, 3 Φ_I × 2 μ × 2 RR × 2 cohesion × 4 samples, N=1400", 1400, 24 * 4,
             m1, 2.3e5, True),
            ("series A, κ=1e5, Φ_I=0.36, 2 RR, N=1400", 1400, 8, m2("A", 1400), 2.3e7, True),
            ("series A, κ=1e5, Φ_I=0.36, 2 RR, N=5600", 5600, 6, m2("A", 5600), 4.6e7, True),
            ("series A0, κ=1e5, Φ_I=0.13, N=1400", 1400, 2, lambda r: False, 5e7, True),
            ("series B, κ=1e2→1e4, Φ_I=0.26, 2 RR, N=1400", 1400, 8, m2("B", 1400), 5e6, False),
            ("V0 scan (series A's conditions), 4 V0 × 2 samples, N=1400", 1400, 8,
             lambda r: m2("V0A", 1400)(r) or m2("V0", 1400)(r), 2.3e7, True)]
    for what, n, samples, pick, assumed, stiff in plan:
        at_1e5 = measured(lambda r: pick(r) and r["kappa"] == 1e5) if stiff else None
        at_1e4 = measured(lambda r: pick(r) and r["kappa"] == 1e4)
        if at_1e5:
            s, source = at_1e5[0], f"measured at κ=1e5 ({at_1e5[1]} samples)"
        elif at_1e4:
            s = at_1e4[0] * (dt_ratio if stiff else 1.0)
            source = f"measured at κ=1e4 ({at_1e4[1]} samples)" + (" × √10" if stiff else "")
        else:
            s, source = assumed * (dt_ratio if stiff else 1.0), "assumed" + (
                " × √10" if stiff else "")
        rows.append([what, samples, f"{s:.2g}", source, f"{c * n * s * samples / 3600:.1f}"])
    return (f"Measured cost: median {c * 1e6:.3f} µs per disk-step (single rank, this machine, "
            "shared with other jobs).  Estimates for the paper's program:\n\n"
            + table(rows, ["what", "samples", "steps / sample", "steps from", "core-hours"]))


def sample_aggregation_series(r, runs):
    """A method-2 record's aggregation series: its own (aggregates_series), else read from the
    sample's logs in the run folders `runs` (records made before the driver kept it); []."""
    if r.get("aggregates_series"):
        return [tuple(row) for row in r["aggregates_series"]]
    folder = runs.sample(r["case"], r["seed"]) if runs is not None else None
    if folder is None or not os.path.isdir(folder):
        return []
    texts = ([os.path.join(folder, stage_log(s)) for s in METHOD2_STAGES]
             + [os.path.join(folder, "log.lammps")])    # and the single log of older runs
    return aggregation_rate.aggregation_series(
        "".join(open(t).read() for t in texts if os.path.exists(t)))


def aggregation_budget(records, runs, per_disk_step):
    """The V0 scan's aggregations (series V0A, one row per sample, its latest record): when the
    count of aggregates first reached 1, or, for an aggregation stopped at its cap, the power
    law of its late decay (aggregation_rate.projected_time) extrapolated to one aggregate, in
    T0 and in steps, and the core-hours the rest would take at the sample's own cost per step
    (its wall time over its steps; else the median cost per disk-step)."""
    samples = {}
    for r in records:
        if r["method"] == 2 and r.get("series") == "V0A":
            samples[(r["case"], r["seed"])] = r
    if not samples:
        return "No V0 scan samples under series A's conditions yet."
    cost = float(np.median(per_disk_step)) if per_disk_step else None
    rows = []
    for (case_name, seed), r in sorted(samples.items()):
        series = sample_aggregation_series(r, runs)
        agg = r.get("aggregation") or {}
        capped = str(r.get("error") or "").startswith(CAPPED_AGGREGATION)
        proj = aggregation_rate.projected_time(series) if series else None
        # the record's own time, read from the whole series (its kept series is thinned)
        one = (r["one_aggregate_time"] if "one_aggregate_time" in r
               else aggregation_rate.time_first_one(series))
        dt = agg["time"] / agg["step"] if agg.get("step") else None
        if one is not None:
            exact = r.get("aggregates_exact")
            state = ("one aggregate" if exact in (1, None) else
                     f"one by cluster/atom, {exact} interacting (exact)")
            if exact in (1, None) and r.get("aggregates_counted_by") == "cohesive/aggregates":
                state = "one aggregate (exact count)"
            if one_aggregate_with_rattlers(r):
                state = (f"one aggregate and {r['isolated_disks']} isolated disk(s) left out as "
                         "rattlers (agg_rattlers exclude)")
            rows.append([case_name, seed, f"{r['v0']:g}", state, f"{one:.0f}", "—",
                         "—", "—", "—"])
        elif capped and proj and dt:
            more = max(0.0, proj["time_one"] - proj["time_end"]) / dt
            per_step = (r["wall_s"] / agg["step"] if r.get("wall_s") and r.get("nprocs", 1) == 1
                        else cost * r["N"] if cost else None)
            hours = f"{per_step * more / 3600:.1f}" if per_step else "—"
            rows.append([case_name, seed, f"{r['v0']:g}",
                         f"capped: {proj['aggregates_end']} at {proj['time_end']:.0f} T0",
                         "—", f"{proj['exponent']:.2f}", f"{proj['time_one']:.0f}",
                         f"{more:.3g}", hours])
        else:
            rows.append([case_name, seed, f"{r['v0']:g}",
                         "capped" if capped else "no aggregation series", "—", "—", "—", "—",
                         "—"])
    return ("The V0 scan's aggregations under series A's conditions (`v0scanA_k1e5`): the time "
            "the count of aggregates first reached 1 (compute cohesive/aggregates, exact; in "
            "records made before it, compute cluster/atom, a lower bound), or, for an "
            "aggregation stopped at its cap, the power law n ∝ t^-z fitted to the last half of "
            "its run (`aggregation_rate.projected_time`) and extrapolated to n = 1, with the steps "
            "still needed and their cost at the sample's own wall time per step; an estimate "
            "(the last mergers need not follow the law).  These records were made by the "
            "campaign driver that preceded the workflow, which continued a capped aggregation "
            "from its restart (`--retry-failed`); the workflow runs an aggregation once, to its "
            "cap (`agg_max_steps`), and records how it ended.  Where the lower "
            "bound ended the stage but the exact count of the written state (its interacting "
            "pairs) is still above 1, the state column says so and the sample's records are not "
            "equilibrated (a disk within the cluster cutoff, largest diameter + D0, but farther "
            "than D0 from every other); the driver aggregated such a sample on from its "
            "aggregation's restart, on the exact count (`--retry-unequilibrated`).  "
            "A sample whose aggregation reached its cap as one aggregate and isolated disks "
            "only goes on with those disks left out as rattlers (`agg_rattlers exclude`, "
            "the driver's `aggregation_reading`): the paper's words ask for every disk in the one "
            "aggregate, but an isolated disk at rest joins in no affordable time (V0/V* = "
            "0.095, seed 1: a disk drifting at 8.5e-7 a/T0, its gap 0.0299 a at 1.2e8 steps "
            "and 0.0278 a after 3e7 more, the aggregate's vibration then opening it; at its own "
            "speed it would need 2.5e8 steps to cross 0.03 a even straight at its neighbour).  "
            "Its records "
            "say so in the state column.\n\n"
            + table(rows, ["case", "seed", "V0/V*", "state", "one aggregate at (T0)",
                           "exponent z", "projected one aggregate (T0)", "steps still needed",
                           "core-hours still needed"]))


def history_loss_table(lost, records):
    """The records withdrawn because their stage restart lost the contact history (`lost`, the
    list of results_history_lost.json) beside the re-run of the same sample and stage in
    `records`, a row per stage: the same I-state and seed, so the difference is the loss alone
    (up to the chaotic divergence of two runs after it).  Records of a run that ended in an
    error (an aggregation at its cap) measured nothing and are left out."""
    if not lost:
        return "No withdrawn records."
    now = {(r["case"], r["seed"], r.get("stage")): r for r in records}
    fields = [("phi", "Φ", 4), ("z", "z", 3), ("z_zero", "z0", 3), ("N_plus_mean", "⟨N+⟩/F0", 4)]

    def cell(r, f, d):
        return f"{r[f]:.{d}f}" if r is not None and r.get(f) is not None else "—"
    rows = []
    measured = [r for r in lost if not r.get("error")]    # a capped aggregation measured nothing
    for r in sorted(measured, key=lambda r: (r["case"], r["seed"], r.get("pstar") or 0.0)):
        again = now.get((r["case"], r["seed"], r.get("stage")))
        rows.append([r["case"], r["seed"], r.get("stage") or "—"]
                    + [f"{cell(r, f, d)} → {cell(again, f, d)}" for f, _, d in fields]
                    + ["yes" if again is not None else "not yet"])
    return table(rows, ["case", "seed", "stage"] + [f"{t} (lost → re-run)" for _, t, _ in fields]
                 + ["re-run"])


def unique(records):
    """One record per (case, seed, stage): the latest run of the sample (records are appended in
    time order), whatever its outcome, so that a retry (of a crash, or of a missed criterion
    after a change of protocol) supersedes the earlier run without choosing by result; a run
    that crashed is superseded only by a later one.  The others are counted in the status."""
    chosen = {}
    for r in records:
        key = (r["case"], r["seed"], r.get("stage"))
        if key not in chosen or not r.get("error") or chosen[key].get("error"):
            chosen[key] = r
    return list(chosen.values())


def structure_figures(records, runs, FIGURES):
    """The sample-averaged spectra of the series A/B groups (structure_section.group_key) with
    their fits, from the written states (state_figures.averaged_spectra), their two figures
    and the force networks; needs the run folders `runs` (a folders.RunFolders).  Returns
    (averages, figures made, note: why the averages are missing, or "")."""
    eq = [r for r in structure_section.structure_records(records) if r.get("equilibrated")]
    groups = group(eq, structure_section.group_key)
    try:
        with tempfile.TemporaryDirectory() as scratch:
            averages = state_figures.averaged_spectra(groups, runs, scratch)
        made = state_figures.scattering_figures(averages, FIGURES)
    except (OSError, RuntimeError) as e:
        averages, made = {}, []
        note = f"Averaged fits not made: {e}."
    else:
        note = "" if averages else ("Averaged fits not made: no run folders with the states "
                                    f"({runs.root}).")
    try:
        made += state_figures.force_networks(records, runs, FIGURES)
    except OSError:
        pass  # the states are not there: the committed pictures stay
    return averages, made, note


def write_report(records, runs, to, lost=(), superseded=()):
    """`to`/report.md and `to`/figures/ from `records` (the current records, one per sample and
    stage), `lost` (the withdrawn records of results_history_lost.json) and `superseded` (the
    earlier runs of re-run samples, counted); the figures of the written states from the run
    folders `runs` (a RunFolders) where they are.  Returns the text."""
    duplicates = len(superseded)
    records = unique(records)
    FIGURES = os.path.join(to, "figures")
    os.makedirs(FIGURES, exist_ok=True)
    made = figures(records, FIGURES) if records else []
    averages, more, note = structure_figures(records, runs, FIGURES)
    made += more
    cost, per_disk_step = cost_table(records) if records else ("No records.", [])
    text = f"""<!-- generated by {GENERATOR}: do not edit -->
# Reproduction of the paper's assembling results

Generated by `{GENERATOR}` from `records/results.json` ({len(records)} records);
do not edit by hand.  Run: `snakemake -s studies/paper2007/Snakefile --cores 2` (the samples not
yet recorded) then `snakemake -s studies/paper2007/Snakefile --cores 2 report`.  Case definitions:
`studies/paper2007/cases.py`.

## Status

{status_lines(records) if records else "No records."}
- The records of the speed–accuracy study (`trade_*` cases, other time steps, tolerances,
  cell masses) are not this study's: they are studies/tradeoff's.
- {duplicates} records left out (`records/superseded.json`): superseded by a later run of the
  same sample (a retry of a crash, a re-run, or a sample run twice by two drivers at once); the
  report uses the latest run of each sample, whatever its outcome.

## Protocol and deviations from the paper

- Units a = 1 (largest diameter), F0 = 1, m(d = a) = 1; ζ = 0.8, K_T = K_N, D0 = 1e-3 a,
  K_r = 1e-4 K_N a², μ_r = 1e-2 μ a (RR) unless stated; dt = τ/50 with τ = 2π sqrt(0.125/k),
  k = max(K_N, F0/D0).
- **κ as in the κ column and the case name (`_k1e+05`)**: the paper uses 1e5 for method 1 and
  series A (case sets `method1_k1e5_cohesive` and `seriesA_k1e5`, step caps and settling scaled
  by √10 with the time step); κ = 1e4 records are kept as a measured variant (and cohesionless
  method 1 at 1e5 has one seed, `method1_k1e5`: at P = 1e-5 K_N its state does not depend on
  κ in reduced units).  Cohesionless packings use P = 1e-5 K_N (F1 = P a), as in the paper.
- **Strain rates** are read as areal rates −Ȧ/A (studies/compaction/report.md): method 1 runs
  uncapped (the paper's "original procedure"), method 2's P* = 0.01 stage is capped at
  −Ȧ/A ≤ 0.05 T0⁻¹ (`fix pr/baro ... erate 0.05 cap area`; records made before this carry the
  per-axis cap, which hardly engages); every record since has the peak rates of its stage
  (`peak_rate_axis`, `peak_rate_area`).
- **Contact kinematics under the barostat**: the relative velocity of a pair includes the
  affine part of the cell's deformation, (L̇/L)(x_j − x_i) (`domain->h_rate`, see
  docs/pair_cohesive_disk.rst), so the contact damping acts on the cell's motion too.  (A
  first implementation left it out: the cell then coasted through loose aggregates at P* = 0
  and packings kept creeping.)  {settling_summary(records)}
- **Step caps**: every stage runs at most `max_steps_per_stage` steps (in the records).
- **Damped settling**: a stage that has not met the criterion at its cap is continued with
  cycles of (1) a damping of translations and rotations (rate 1/T0; `fix langevin` at zero
  temperature with `omega yes` in the records made before 2026-12-17 evening, `fix
  viscous/disk` since: the same drag without the random numbers, the same trajectory bit for
  bit, about 4 times cheaper per step) until the criterion holds for the damped dynamics (at most
  `settle_steps`), then (2) the paper's undamped dynamics until the criterion holds (at most
  `settle_check_steps`); at most `settle_cycles` cycles (`examples/common/settle.lmp`).  Only
  (2) may end a stage as equilibrated, and the sample script checks the written state once more: the
  net force on every disk summed from the dumped pair forces must be below 1e-4 F1.  The
  damping is *not* the paper's model: the contact law damps only normal relative motion, and
  tangential/rolling vibrations with max net force 1e-3–1e-2 F0 survive for 1e6+ steps.
  Records say `settled: true` when it was used; tables give the count.  (A first set of
  records, settled with `fix viscous` and judged on the damped dynamics, flagged states whose
  contact forces were out of balance by up to 6e-3 F1; it was discarded and every case re-run
  with this protocol, `settle_protocol: 2`.)
- Method 2: the aggregation stage ends when `compute cohesive/aggregates` (the exact number
  of aggregates: connected components of the interacting pairs) is 1 and the criterion holds,
  or at the cap.  Records made before December 2026 ended it on `compute cluster/atom`
  (cutoff = largest diameter + D0, a lower bound of the number); their field
  `aggregates_counted_by` is absent or "cluster/atom".  An aggregation capped as one aggregate
  and isolated disks only (at rest: they would join in no affordable time) goes on with the
  isolated disks left out as rattlers (`agg_rattlers: exclude` in its records, which count it
  as aggregated; see the slow-aggregation table).  The exact number of aggregates of the
  written state (`python3 -m cohesive_disk.aggregates`, independent of the compute) is
  recorded; a method-2 record counts as equilibrated only if it is 1 and its own stage met the
  criterion.  Extreme cases use the series-B protocol (κ = 1e2 while aggregating, Φ_I =
  0.26); the V0 scan is run under series A's conditions (series `V0A`: Φ_I = 0.36, κ = 1e5
  throughout, as the paper varies V0 around its most used value), and, as a variant, under
  series B's soft aggregation (series `V0`, κ = 1e2 while aggregating, κ = 1e4).
- Columns "(all, at end)" average every sample at the end of its run, equilibrated or not;
  they are not results in the paper's sense.

### Records withdrawn: stage restarts that lost the contact history

From 2026-12-17 (`-var resume`, commit 2d4859b) to commit 8db1d98, in.method2 wrote its stage
restart files just after `write_state.lmp` had deleted its `compute pair/local`.  LAMMPS then
re-creates the neighbor lists, and `write_restart` packed the contact history from the new,
empty list: every tangential and rolling spring was written, and handed on to the next stage of
the same run, as zero (docs/pair_cohesive_disk.rst, "write_restart after a change of neighbor
lists").  The stage after each restart started out of balance and relaxed without its springs.
The records of those runs are withdrawn (kept in `results_history_lost.json`) and their samples
run again; beside each, its re-run:

{history_loss_table(lost, records)}

## The paper's statements, checked

Every statement of sections III–V that a record can measure, with our value, the criterion
applied and the verdict (`studies/paper2007/scripts/statements.py`).  The adopted reading of
the paper's strain rates: they are areal rates −Ȧ/A (studies/compaction/report.md), so method 1 is run
uncapped and method 2's P* = 0.01 stage is capped at −Ȧ/A ≤ 0.05 T0⁻¹ (`cap area`).

{statements.statements_section(records)}

## Method 1 (paper tables method1-nocoh and method1-coh)

{method1_tables(records) or "No method-1 records."}

### The strain-rate cap (section III.C)

Φ_I = 0.13: uncapped runs and runs with erate on the areal rate (case set
`method1_caps_k1e5`), with the peak rates each reached.

{cap_table(records)}

### Peak strain rates of every stage

{peak_rate_table(records)}

### The settling stage against the paper's dynamics alone

The same I-states run without any settling stage, with a cap of 3e6 steps instead of 2e5
(case set `method1_undamped`; series A: `seriesA_k1e5_undamped`, 3 times series A's cap
per stage), beside their records in the tables above, stage by stage.

{undamped_table(records)}

Per table, the main records minus the same stages on the paper's dynamics alone (a state that
did not meet the criterion on the paper's dynamics enters with its state at the cap):

{undamped_difference_table(records)}

## Method 2, series A and B (paper tables p0 and p001)

{method2_tables(records)}

## V0 scan with RR, frictionless and large-RR cases (paper table momfv, fig. z-v0)

{special_tables(records)}

## Fractal fits of I(k) (paper table fractal)

cd-structure fit of eq. (sk-exp) over k ≤ 2π/a; ξ averaged over the fits that resolve it
(smallest fitted k below 1/ξ), their count in brackets; ⟨R⟩_w only where holes do not percolate.
Dense method-1 packings are not fractal (the fit degenerates, ξ → 0); small N makes the
method-2 fits rough.

{fractal_table(records)}

## Structure: ξ and ⟨R⟩_w (paper section V)

{structure_section.structure_section(records, averages, note)}

## Rigidity and the Rumpf relation

h/N, k/N from cd-rigidity (friction / rolling / frictionless model as in the case), the
Rumpf ratio ⟨N⟩ / [(7πa/9) P/(zΦ)] from cd-forces.

{rigidity_table(records)}

## Figures

""" + "\n\n".join(f"![{cap}](figures/{name})\n\n{cap}" for name, cap in made) + f"""

## Cost

{cost}

## What was too costly, and what it would take

{estimates(per_disk_step, records)}

### Slow aggregations: their rate and budget

{aggregation_budget(records, runs, per_disk_step)}
"""
    return write_generated(os.path.join(to, "report.md"), text,
                           f"{len(records)} records, {len(made)} figures")


def main(argv=None):
    """The command line (see the module)."""
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", required=True, help="the gathered records (gather.py)")
    ap.add_argument("--lost", help="the withdrawn records (results_history_lost.json)")
    ap.add_argument("--superseded", help="the superseded records (superseded.json)")
    ap.add_argument("--states", help="a folder of <name>.tar.xz archives of run folders: the "
                                     "written states the structure section averages")
    ap.add_argument("--runs", help="the run folders RUNS/<case>/s<seed>/ (win over --states)")
    ap.add_argument("--to", required=True, help="the folder of report.md and figures/")
    a = ap.parse_args(argv)
    records = read_records(a.results)
    lost = read_records(a.lost) if a.lost and os.path.exists(a.lost) else []
    superseded = read_records(a.superseded) if a.superseded and os.path.exists(a.superseded) else []
    with tempfile.TemporaryDirectory() as unpacked:
        for archive in sorted(glob.glob(os.path.join(a.states or "", "*.tar.xz"))):
            with tarfile.open(archive) as tar:
                tar.extractall(unpacked)
        roots = [r for r in (a.runs, unpacked) if r]
        write_report(records, RunFolders(roots), a.to, lost, superseded)


if __name__ == "__main__":
    main_guard(main, "report.py")

