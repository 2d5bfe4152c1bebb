"""Audit of cd-structure's fractal fit and holes (issue 13): measures into a JSON of records,
then writes the study's report.md and its residual plots (figures/) from that JSON only.

    source build/env.sh
    /usr/bin/python3 scripts/structure_audit.py measure --runs RUNS [--results RESULTS.json ...]
    /usr/bin/python3 scripts/structure_audit.py measure-estimator
    /usr/bin/python3 scripts/structure_audit.py write

measure: synthetic I(k) (cohesive_disk.synthetic_structure) fitted by cd-structure
--fit-input; the states RUNS/<case>/s<seed>/state_p0 and state_p001 of series A (I(k), the fit
as a function of the ends of the fitted range, the bump, the holes at a/50, a/100, a/200 with 4
and 8 neighbours), the fit recorded by the driver's earlier analysis (the "before"), the wall
times of the records given by --results.  write: the report and figures from the JSON.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import tempfile

import numpy as np

STUDY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # studies/structure_audit
JSON = os.path.join(STUDY, "records", "structure_audit.json")
REPORT = os.path.join(STUDY, "report.md")
FIGURES = os.path.join(STUDY, "figures")
FINDINGS = os.path.join(STUDY, "scripts", "findings.md")  # the findings' template
PHI_SYNTHETIC = 0.36
K_RANGE_SCAN = [1.0, 1.5, 2.0, np.pi, 2 * np.pi]
K_LOW_SCAN = [0.0, 0.25, 0.4, 0.6]


def cd_structure(*args):
    with tempfile.TemporaryDirectory() as scratch:
        out = os.path.join(scratch, "out.json")
        subprocess.run(["cd-structure", *map(str, args), "--json", out], check=True,
                       capture_output=True, text=True)
        with open(out) as fh:
            return json.load(fh)


def fit_summary(fit):
    keys = ("dF", "dF_err", "xi", "xi_err", "cst", "reduced_chi2", "n_points", "minimised",
            "converged", "reason", "k_min", "k_max")
    return {k: fit.get(k) for k in keys}


def fit_csv(path, phi, k_min=0.0, k_max=2 * np.pi):
    return cd_structure("--fit-input", path, "--phi", phi, "--fit-kmin", k_min, "--fit-kmax", k_max)


def measure_synthetic(scratch):
    from cohesive_disk.synthetic_structure import synthetic_curve, write_curve_csv
    path = os.path.join(scratch, "synthetic.csv")
    rows = []
    for dF in (1.5, 1.85):
        for xi in (2.0, 5.0, 10.0, 15.0):
            for k_max in (np.pi / 2, np.pi, 2 * np.pi):
                write_curve_csv(path, synthetic_curve(dF, xi, 0.5, PHI_SYNTHETIC, cell=42.0,
                                                      samples=4, noise=False))
                fit = fit_csv(path, PHI_SYNTHETIC, 0.0, k_max)["fit"]
                rows.append(dict(fit_summary(fit), dF_true=dF, xi_true=xi, noise=False))
            draws = []
            for seed in range(12):
                write_curve_csv(path, synthetic_curve(dF, xi, 0.5, PHI_SYNTHETIC, cell=42.0,
                                                      samples=4, seed=seed))
                fit = fit_csv(path, PHI_SYNTHETIC, 0.0, np.pi / 2)["fit"]
                draws.append((fit["dF"], fit["xi"], fit["dF_err"], fit["xi_err"]))
            d = np.array(draws)
            rows.append(dict(dF_true=dF, xi_true=xi, k_max=np.pi / 2, noise=True, draws=12,
                             dF_median=float(np.median(d[:, 0])),
                             dF_iqr=float(np.subtract(*np.percentile(d[:, 0], [75, 25]))),
                             xi_median=float(np.median(d[:, 1])),
                             xi_iqr=float(np.subtract(*np.percentile(d[:, 1], [75, 25]))),
                             dF_err_median=float(np.median(d[:, 2])),
                             xi_err_median=float(np.median(d[:, 3]))))
    return rows


# (label, disks in the synthetic I(k), cell, --fit-background, k_max): estimator or information
ESTIMATOR_FITS = [("no disks, flat Cst, k ≤ 2π/a", False, 42.0, "flat", 2 * np.pi),
                  ("disks, flat Cst, k ≤ π/(2a)", True, 42.0, "flat", np.pi / 2),
                  ("disks, self-term background, k ≤ 2π/a", True, 42.0, "self", 2 * np.pi),
                  ("disks, self-term background, k ≤ 2π/a, 84 a cell", True, 84.0, "self",
                   2 * np.pi)]
ESTIMATOR_DRAWS = 16


def measure_estimator(args):
    """Is the bias of xi at large xi the estimator or the information of the cell?  Synthetic
    I(k) with and without the disks' self term, fitted with the flat Cst and with the self term
    as background (--fit-background self), noise-free and with the speckle noise of 4 states
    (ESTIMATOR_DRAWS draws): added to the JSON as "estimator" (the rest is kept)."""
    from cohesive_disk.synthetic_structure import synthetic_curve, write_curve_csv
    with open(JSON) as fh:
        data = json.load(fh)
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "synthetic.csv")

        def fit(curve, background, k_max):
            write_curve_csv(path, curve)
            return cd_structure("--fit-input", path, "--phi", PHI_SYNTHETIC, "--fit-kmax", k_max,
                                "--fit-background", background)["fit"]
        for dF in (1.5, 1.85):
            for xi in (2.0, 5.0, 10.0, 15.0):
                for label, disks, cell, background, k_max in ESTIMATOR_FITS:
                    exact = fit(synthetic_curve(dF, xi, 0.5, PHI_SYNTHETIC, cell=cell, samples=4,
                                                noise=False, disks=disks), background, k_max)
                    draws = np.array([(f["dF"] / dF - 1, f["xi"] / xi - 1) for f in (
                        fit(synthetic_curve(dF, xi, 0.5, PHI_SYNTHETIC, cell=cell, samples=4,
                                            seed=seed, disks=disks), background, k_max)
                        for seed in range(ESTIMATOR_DRAWS))])
                    iqr = lambda v: float(np.subtract(*np.percentile(v, [75, 25])))  # noqa: E731
                    rows.append(dict(dF_true=dF, xi_true=xi, fit=label, cell=cell,
                                     exact_dF=exact["dF"] / dF - 1, exact_xi=exact["xi"] / xi - 1,
                                     exact_converged=exact["converged"],
                                     dF_median=float(np.median(draws[:, 0])),
                                     dF_iqr=iqr(draws[:, 0]),
                                     xi_median=float(np.median(draws[:, 1])),
                                     xi_iqr=iqr(draws[:, 1]), draws=ESTIMATOR_DRAWS))
                    print(rows[-1], flush=True)
    data["estimator"] = rows
    data["self_term_states"] = [self_term_on_state(prefix) for prefix in args.states]
    with open(JSON, "w") as fh:
        json.dump(data, fh, indent=1)
    print("wrote", JSON)


def self_term_on_state(prefix):
    """A real state against the synthetic construction "fractal + disks' self term": I(k) over
    I_self(k) near the disk scale, and the fits with the flat Cst and with the self term as
    background."""
    atoms, contacts = prefix + ".atoms", prefix + ".contacts"
    flat = cd_structure("--atoms", atoms, "--contacts", contacts, "--fit-background", "flat")
    self_fit = cd_structure("--atoms", atoms, "--contacts", contacts, "--fit-background",
                            "self")["fit"]
    k, i, i_self = (np.array(flat[c]) for c in ("k", "I", "I_self"))
    near = (k >= 4.0) & (k <= 7.0)
    ratio = i[near] / i_self[near]
    case_folder = os.path.dirname(os.path.dirname(os.path.dirname(prefix)))
    return dict(state=os.path.relpath(prefix, case_folder),
                ratio_min=float(ratio.min()), ratio_max=float(ratio.max()),
                flat=fit_summary(flat["fit"]), self=fit_summary(self_fit))


def measure_synthetic_holes(scratch):
    from cohesive_disk import write_state
    from cohesive_disk.state import Box, State
    from cohesive_disk.synthetic_structure import (hole_radius_reference, remove_disks,
                                                   triangular_lattice)
    sites, cell = triangular_lattice()
    cell = np.array(cell)
    cases = {"vacancy": [(sites[30 * 4 + 4], 0.1)], "void_5a": [((12.0, 13.0), 5.0)]}
    rows = []
    for name, voids in cases.items():
        centres = sites
        for point, rho in voids:
            centres = remove_disks(centres, cell, point, rho)
        ref = [hole_radius_reference(centres, 0.5, cell, p, rho + 1.0) for p, rho in voids]
        expected = sum(a * r for a, r in ref) / sum(a for a, _ in ref)
        n = len(centres)
        state = State(0, Box(np.zeros(2), cell), np.arange(1, n + 1), np.ones(n, int), centres,
                      np.full(n, 0.5), mass=np.ones(n))
        state.pairs = {c: np.zeros(0, int if c in ("id1", "id2", "contact") else float)
                       for c in ("id1", "id2", "h", "contact", "N", "Ne", "Nv", "T", "Gr")}
        prefix = os.path.join(scratch, name)
        write_state(prefix, state)
        for spacing in (0.02, 0.01, 0.005):
            for conn in (4, 8):
                h = cd_structure("--atoms", prefix + ".atoms", "--contacts", prefix + ".contacts",
                                 "--no-fit", "--spacing", spacing, "--hole-connectivity",
                                 conn)["holes"]
                rows.append(dict(state=name, spacing=spacing, connectivity=conn, Rw=h["Rw"],
                                 count=h["count"], reference=expected))
    return rows


def measure_state(prefix, scratch):
    """One state: I(k) and the default fit, the fit against the ends of the range, the bump,
    the holes at three resolutions and both connectivities."""
    atoms, contacts = prefix + ".atoms", prefix + ".contacts"
    csv_prefix = os.path.join(scratch, "state")
    out = cd_structure("--atoms", atoms, "--contacts", contacts, "--csv-prefix", csv_prefix)
    phi = out["phi"]
    rec = dict(phi=phi, fit=fit_summary(out["fit"]), k=out["k"], I=out["I"],
               I_err_modes=out["I_err_modes"], k_fitted=out["fit"]["k_fitted"],
               residuals=out["fit"]["residuals"], I_model=out["fit"]["I_model"])
    path = csv_prefix + "_Ik.csv"
    rec["k_max_scan"] = [fit_summary(fit_csv(path, phi, 0.0, km)["fit"]) for km in K_RANGE_SCAN]
    rec["k_min_scan"] = [fit_summary(fit_csv(path, phi, k0)["fit"]) for k0 in K_LOW_SCAN]
    k, i = np.array(out["k"]), np.array(out["I"])
    low = (k >= 0.3) & (k <= 3.0)
    rec["bump_k"] = float(k[low][np.argmax(i[low])])
    # local power law of I(k) below and above the crossover: -d ln I / d ln k
    rec["slopes"] = {}
    for lo, hi in ((0.6, 2.0), (2.0, 2 * np.pi), (2 * np.pi, 20.0)):
        sel = (k >= lo) & (k <= hi) & (i > 0)
        rec["slopes"][f"{lo:.2f}-{hi:.2f}"] = float(-np.polyfit(np.log(k[sel]), np.log(i[sel]), 1)[0])
    rec["holes"] = []
    for spacing in (0.02, 0.01, 0.005):
        for conn in (4, 8):
            h = cd_structure("--atoms", atoms, "--contacts", contacts, "--no-fit", "--spacing",
                             spacing, "--hole-connectivity", conn)["holes"]
            rec["holes"].append(dict(spacing=spacing, connectivity=conn, Rw=h["Rw"],
                                     count=h["count"], percolating=h["percolating"],
                                     wrapping_fraction=h["wrapping_fraction"]))
    before = prefix + "_structure.json"
    if os.path.exists(before):
        with open(before) as fh:
            b = json.load(fh)
        rec["before"] = dict(fit=fit_summary(b.get("fit") or {}), Rw=b["holes"]["Rw"])
    return rec


def measure_averages(runs, scratch):
    """I(k) of the seeds of each series and stage averaged before the fit
    (cohesive_disk.scattering_average), fitted with the speckle weights; the per-sample xi and
    <R>_w and their spread."""
    from cohesive_disk.scattering_average import average_spectra, write_fit_input
    out = {}
    for case_dir in sorted(glob.glob(os.path.join(runs, "m2A_*"))):
        for stage in ("p0", "p001"):
            results = []
            for folder in sorted(glob.glob(os.path.join(case_dir, "s*"))):
                prefix = os.path.join(folder, "state_" + stage)
                if os.path.exists(prefix + ".contacts"):
                    results.append(cd_structure("--atoms", prefix + ".atoms", "--contacts",
                                                prefix + ".contacts"))
            if not results:
                continue
            avg = average_spectra(results)
            path = os.path.join(scratch, "average.csv")
            write_fit_input(path, avg)
            full = fit_csv(path, avg["phi"])
            fit = full["fit"]
            xi = [r["fit"]["xi"] for r in results]
            dF = [r["fit"]["dF"] for r in results]
            rw = [r["holes"]["Rw"] for r in results]
            out[f"{os.path.basename(case_dir)}/{stage}"] = dict(
                n_samples=len(results), phi=avg["phi"], fit=fit_summary(fit),
                xi_samples=xi, dF_samples=dF, Rw_samples=rw,
                percolating=[r["holes"]["percolating"] for r in results],
                k=list(avg["k"]), I=list(avg["I"]), I_err_modes=list(avg["I_err_modes"]),
                k_fitted=fit["k_fitted"], residuals=fit["residuals"], I_model=fit["I_model"])
    return out


def budget(walls):
    """Wall time against N of the series-A samples of one source (the committed records, run
    on a free core): t = c N^alpha through the N = 1400 and 5600 means, extrapolated to 22400."""
    by_source = {}
    for w in walls:
        by_source.setdefault(w["source"], {}).setdefault(w["N"], []).append(w["wall_s"])
    out = {}
    for source, by_n in by_source.items():
        if 1400 in by_n and 5600 in by_n:
            t1, t4 = np.mean(by_n[1400]), np.mean(by_n[5600])
            alpha = float(np.log(t4 / t1) / np.log(4))
            out[source] = dict(t1400=float(t1), t5600=float(t4), alpha=alpha,
                               t22400=float(t4 * 4 ** alpha))
    return out


def measure(args):
    data = {"synthetic_fit": [], "synthetic_holes": [], "states": {}, "wall_s": []}
    with tempfile.TemporaryDirectory() as scratch:
        data["synthetic_fit"] = measure_synthetic(scratch)
        data["synthetic_holes"] = measure_synthetic_holes(scratch)
        for folder in sorted(glob.glob(os.path.join(args.runs, "m2A_*", "s*"))):
            for stage in ("p0", "p001"):
                prefix = os.path.join(folder, "state_" + stage)
                if os.path.exists(prefix + ".contacts"):
                    tag = f"{os.path.basename(os.path.dirname(folder))}/{os.path.basename(folder)}/{stage}"
                    data["states"][tag] = measure_state(prefix, scratch)
        data["averaged"] = measure_averages(args.runs, scratch)
    data["records"] = []
    for path in args.results:
        with open(path) as fh:
            for r in json.load(fh):
                if not r["case"].startswith("m2A"):
                    continue
                source = os.path.basename(os.path.dirname(path))
                data["records"].append(dict(source=source, case=r["case"], seed=r["seed"],
                                            N=r["N"], stage=r["stage"], phi=r.get("phi"),
                                            dF=r.get("dF"), xi=r.get("xi"), Rw=r.get("Rw")))
                if r["stage"] == "P0":
                    data["wall_s"].append(dict(source=source, case=r["case"], seed=r["seed"],
                                               N=r["N"], wall_s=r["wall_s"],
                                               nprocs=r.get("nprocs")))
    data["budget"] = budget(data["wall_s"])
    with open(JSON, "w") as fh:
        json.dump(data, fh, indent=1)
    print("wrote", JSON)


# ------------------------------------------------------------------------------------------
# the report, from the JSON only

def residual_figure(tag, rec, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(5.5, 4.2), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    k, i, e = (np.array(rec[c]) for c in ("k", "I", "I_err_modes"))
    keep = i > 0
    top.errorbar(k[keep], i[keep], yerr=np.minimum(e[keep], 0.9 * i[keep]), fmt="o", ms=3,
                 lw=0.8, color="k", label="I(k)")
    kf = np.array(rec["k_fitted"])
    model = np.array(rec["I_model"])
    inside = (k >= kf.min()) & (k <= kf.max())
    top.plot(k[inside], model[inside], "-", color="tab:blue", label="eq. (sk-exp) fit")
    top.set_xscale("log")
    top.set_yscale("log")
    shown = keep & (k <= 30.0)
    top.set_xlim(0.8 * k.min(), 30.0)
    top.set_ylim(0.3 * i[shown].min(), 3 * i[shown].max())
    top.set_ylabel("I(k)")
    top.set_title(tag, fontsize=8)
    top.legend(fontsize=7, loc="lower left")
    bottom.axhline(0, color="grey", lw=0.8)
    bottom.plot(kf, rec["residuals"], "o", ms=3, color="tab:blue")
    bottom.set_ylabel("(ln model - ln I) / err", fontsize=7)
    bottom.set_xlabel("k a")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def fmt(v, digits=3):
    return "—" if v is None else (f"{v:.{digits}g}" if isinstance(v, float) else str(v))


def summary(data):
    """The numbers the findings quote, all taken from the JSON."""
    out = {}
    noise_free = [r for r in data["synthetic_fit"] if not r["noise"]]
    for r in noise_free:
        key = f"{r['dF_true']}_{int(r['xi_true'])}_{r['k_max']:.2f}".replace(".", "p")
        out["xi_rel_" + key] = f"{100 * (r['xi'] / r['xi_true'] - 1):+.0f} %"
        out["dF_rel_" + key] = f"{100 * (r['dF'] / r['dF_true'] - 1):+.0f} %"
    out["dF_worst_pi2"] = f"{100 * max(abs(r['dF'] / r['dF_true'] - 1) for r in noise_free if r['k_max'] < 2):.1f} %"
    out["dF_worst_2pi"] = f"{100 * max(abs(r['dF'] / r['dF_true'] - 1) for r in noise_free if r['k_max'] > 6):.0f} %"
    change = [rec["fit"]["xi"] / rec["before"]["fit"]["xi"] for rec in data["states"].values()
              if rec.get("before")]
    out["xi_change"] = f"{min(change):.2f}–{max(change):.2f}"
    holes = data["synthetic_holes"]
    out["synthetic_holes_worst"] = f"{100 * max(abs(r['Rw'] / r['reference'] - 1) for r in holes):.2f} %"
    spread_res, spread_conn, count_ratio = [], [], []
    for rec in data["states"].values():
        h = {(x["spacing"], x["connectivity"]): x for x in rec["holes"]}
        ref = h[(0.01, 4)]["Rw"]
        spread_res.append(max(abs(h[(s, 4)]["Rw"] / ref - 1) for s in (0.02, 0.005)))
        spread_conn.append(max(abs(h[(s, 8)]["Rw"] / h[(s, 4)]["Rw"] - 1) for s in (0.02, 0.01, 0.005)))
        count_ratio.append(h[(0.01, 8)]["count"] / h[(0.01, 4)]["count"])
    out["holes_resolution"] = f"{100 * max(spread_res):.1f} %"
    out["holes_connectivity"] = f"{100 * max(spread_conn):.1f} %"
    out["holes_count_ratio"] = f"{min(count_ratio):.2f}–{max(count_ratio):.2f}"
    xs = [rec["fit"]["xi"] for rec in data["states"].values()]
    out["xi_range"] = f"{min(xs):.2f}–{max(xs):.2f} a"
    bumps = [2 * np.pi / rec["bump_k"] for rec in data["states"].values()]
    out["bump_range"] = f"{min(bumps):.0f}–{max(bumps):.0f} a"
    slopes = [v for rec in data["states"].values() for r, v in rec["slopes"].items() if r.startswith("2.00")]
    out["slope_range"] = f"{min(slopes):.2f}–{max(slopes):.2f}"
    ratios = []
    for tag, a in data.get("averaged", {}).items():
        if tag.endswith("p001"):
            f = a["fit"]
            ratios.append(np.mean(a["Rw_samples"]) / (f["xi"] * np.sqrt(f["dF"] * (f["dF"] + 1))))
    out["blob_ratio"] = f"{min(ratios):.1f}–{max(ratios):.1f}" if ratios else "—"
    est = data.get("estimator") or []
    if est:
        def pick(fit, xis=(2.0, 5.0, 10.0, 15.0)):
            return [r for r in est if r["fit"] == fit and r["xi_true"] in xis]
        no_disks, flat, self42, self84 = (f[0] for f in ESTIMATOR_FITS)
        pct = lambda v: f"{100 * v:.1f} %"  # noqa: E731
        out["est_nodisk_exact_xi"] = pct(max(abs(r["exact_xi"]) for r in pick(no_disks)))
        out["est_self_exact_xi"] = pct(max(abs(r["exact_xi"]) for r in pick(self42)))
        out["est_self_exact_dF"] = pct(max(abs(r["exact_dF"]) for r in pick(self42)))
        out["est_self_noisy_dF"] = pct(max(abs(r["dF_median"]) for r in pick(self42)))
        out["est_self_noisy_xi_small"] = pct(max(abs(r["xi_median"])
                                                 for r in pick(self42, (2.0, 5.0))))
        out["est_self_iqr_small"] = "–".join(
            f"{100 * f(r['xi_iqr'] for r in pick(self42, (2.0, 5.0))):.0f}" for f in (min, max)) + " %"
        out["est_self_iqr_large"] = "–".join(
            f"{100 * f(r['xi_iqr'] for r in pick(self42, (10.0, 15.0))):.0f}" for f in (min, max)) + " %"
        out["est_self_median_large"] = " to ".join(
            f"{100 * f(r['xi_median'] for r in pick(self42, (10.0, 15.0))):+.0f} %"
            for f in (min, max))
        out["est_84_median_large"] = " to ".join(
            f"{100 * f(r['xi_median'] for r in pick(self84, (10.0, 15.0))):+.0f} %"
            for f in (min, max))
        out["est_flat_iqr_small"] = "–".join(
            f"{100 * f(r['xi_iqr'] for r in pick(flat, (2.0, 5.0))):.0f}" for f in (min, max)) + " %"
        out["est_nodisk_iqr_15"] = "–".join(
            f"{100 * f(r['xi_iqr'] for r in pick(no_disks, (15.0,))):.0f}" for f in (min, max)) + " %"
        out["est_84_iqr_15"] = "–".join(
            f"{100 * f(r['xi_iqr'] for r in pick(self84, (15.0,))):.0f}" for f in (min, max)) + " %"
    real = data.get("self_term_states") or []
    if real:
        span = lambda v, f: f"{f(min(v))}–{f(max(v))}"  # noqa: E731
        out["real_ratio"] = span([r["ratio_min"] for r in real] + [r["ratio_max"] for r in real],
                                 lambda x: f"{x:.2f}")
        out["real_self_cst"] = " to ".join(f"{f(r['self']['cst'] for r in real):+.3f}"
                                           for f in (min, max))
        out["real_dF_flat"] = span([r["flat"]["dF"] for r in real], lambda x: f"{x:.2f}")
        out["real_dF_self"] = span([r["self"]["dF"] for r in real], lambda x: f"{x:.2f}")
        out["real_count"] = str(len(real))
    rw_xi = [np.mean(a["Rw_samples"]) / a["fit"]["xi"] for t, a in data.get("averaged", {}).items()
             if t.endswith("p001")]
    out["rw_over_xi"] = f"{min(rw_xi):.1f}–{max(rw_xi):.1f}" if rw_xi else "—"
    return out


def write(args):
    with open(args.json) as fh:
        data = json.load(fh)
    lines = ["<!-- Generated by studies/structure_audit/scripts/structure_audit.py write from "
             "records/structure_audit.json; do not edit by hand. -->", "",
             "# Structure audit (issue 13): the fractal fit and the holes", "",
             "Generated by `scripts/structure_audit.py write` from `records/structure_audit.json` "
             "(measured by `scripts/structure_audit.py measure`); do not edit by hand.", ""]
    lines += ["## Synthetic I(k): eq. (sk-exp) + disk self term, 42 a cell, 4 states", "",
              "Noise-free (the mean over the modes of each bin, errors of 4 states' mode counts):"
              " relative error of the fitted values.", "",
              "| dF | xi/a | k_max a | dF fit − true | xi fit / true − 1 | reduced chi2 | reason |",
              "|---|---|---|---|---|---|---|"]
    for r in data["synthetic_fit"]:
        if not r["noise"]:
            lines.append(f"| {r['dF_true']} | {r['xi_true']} | {r['k_max']:.2f} | "
                         f"{r['dF'] - r['dF_true']:+.3f} | {r['xi'] / r['xi_true'] - 1:+.3f} | "
                         f"{r['reduced_chi2']:.2g} | {r['reason'] or ''} |")
    lines += ["", "With speckle noise (12 draws, k_max = π/2a): median and interquartile range, "
              "and the median reported error.", "",
              "| dF | xi/a | dF median (IQR) | dF_err | xi median (IQR) | xi_err |",
              "|---|---|---|---|---|---|"]
    for r in data["synthetic_fit"]:
        if r["noise"]:
            lines.append(f"| {r['dF_true']} | {r['xi_true']} | {r['dF_median']:.3f} "
                         f"({r['dF_iqr']:.3f}) | {r['dF_err_median']:.3f} | "
                         f"{r['xi_median']:.2f} ({r['xi_iqr']:.2f}) | {r['xi_err_median']:.2f} |")
    if data.get("estimator"):
        lines += ["", "### Estimator or information (`scripts/structure_audit.py measure-estimator`)",
                  "", "Relative errors of the fitted d_F and ξ (fit / true − 1): noise-free, and "
                  f"the median (interquartile range) over {data['estimator'][0]['draws']} draws "
                  "of the speckle noise of 4 states.", "",
                  "| dF | xi/a | fit | noise-free: dF, xi | noisy dF: median (IQR) | "
                  "noisy xi: median (IQR) |", "|---|---|---|---|---|---|"]
        for r in data["estimator"]:
            lines.append(f"| {r['dF_true']} | {r['xi_true']} | {r['fit']} | "
                         f"{r['exact_dF']:+.3f}, {r['exact_xi']:+.3f}"
                         f"{'' if r['exact_converged'] else ' (not converged)'} | "
                         f"{r['dF_median']:+.3f} ({r['dF_iqr']:.3f}) | "
                         f"{r['xi_median']:+.3f} ({r['xi_iqr']:.2f}) |")
    if data.get("self_term_states"):
        lines += ["", "Real states against that construction: I(k) / I_self(k) for 4 ≤ k a ≤ 7, "
                  "and the fits (k ≤ 2π/a) with the flat Cst and with the self-term background.",
                  "", "| state | I / I_self | flat: dF, xi, Cst | self term: dF, xi, Cst |",
                  "|---|---|---|---|"]
        for r in data["self_term_states"]:
            cells = [f"{f['dF']:.3f} ± {f['dF_err']:.3f}, {f['xi']:.2f} ± {f['xi_err']:.2f}, "
                     f"{f['cst']:+.3g}" for f in (r["flat"], r["self"])]
            lines.append(f"| {r['state']} | {r['ratio_min']:.2f}–{r['ratio_max']:.2f} | "
                         f"{cells[0]} | {cells[1]} |")
    lines += ["", "## Synthetic holes: <R>_w against a fine-grid (a/1000) computation", "",
              "| state | spacing | neighbours | count | <R>_w | reference | ratio − 1 |",
              "|---|---|---|---|---|---|---|"]
    for r in data["synthetic_holes"]:
        lines.append(f"| {r['state']} | {r['spacing']} | {r['connectivity']} | {r['count']} | "
                     f"{r['Rw']:.4f} | {r['reference']:.4f} | {r['Rw'] / r['reference'] - 1:+.4f} |")
    lines += ["", "## Series A states (N = 1400, run here into a private folder; seeds 1 and 2)", ""]
    lines += ["| state | phi | before: dF, xi | after: dF ± err, xi ± err | reduced chi2 | "
              "converged (reason) | <R>_w before / after (a/100, 4) | bump k a (2π/k) |",
              "|---|---|---|---|---|---|---|---|"]
    for tag, rec in data["states"].items():
        b = rec.get("before") or {}
        bf = b.get("fit") or {}
        f = rec["fit"]
        hole = next(h for h in rec["holes"] if h["spacing"] == 0.01 and h["connectivity"] == 4)
        lines.append(f"| {tag} | {rec['phi']:.3f} | {fmt(bf.get('dF'))}, {fmt(bf.get('xi'))} | "
                     f"{f['dF']:.3f} ± {f['dF_err']:.3f}, {f['xi']:.2f} ± {f['xi_err']:.2f} | "
                     f"{f['reduced_chi2']:.2f} | {f['converged']} {f['reason'] or ''} | "
                     f"{fmt(b.get('Rw'))} / {hole['Rw']:.3f} | "
                     f"{rec['bump_k']:.2f} ({2 * np.pi / rec['bump_k']:.1f} a) |")
    lines += ["", "Local power law −d ln I / d ln k of each state, by k range (a⁻¹):", ""]
    for tag, rec in data["states"].items():
        lines.append(f"- {tag}: " + ", ".join(f"{r}: {v:.2f}" for r, v in rec["slopes"].items()))
    lines += ["", "### Averaged over the samples before the fit (speckle weights), and per sample", "",
              "| series/stage | samples | phi | averaged fit: dF ± err | xi ± err | converged | "
              "per-sample xi | per-sample <R>_w | blob radius xi sqrt(dF (dF+1)) |",
              "|---|---|---|---|---|---|---|---|---|"]
    for tag, a in data.get("averaged", {}).items():
        f = a["fit"]
        lines.append(f"| {tag} | {a['n_samples']} | {a['phi']:.3f} | {f['dF']:.3f} ± "
                     f"{f['dF_err']:.3f} | {f['xi']:.2f} ± {f['xi_err']:.2f} | {f['converged']} | "
                     + ", ".join(f"{v:.2f}" for v in a["xi_samples"]) + " | "
                     + ", ".join(f"{v:.2f}" for v in a["Rw_samples"]) + " | "
                     f"{f['xi'] * np.sqrt(f['dF'] * (f['dF'] + 1)):.2f} |")
    lines += ["", "### Records (fit before this audit; <R>_w unchanged by it) against N", "",
              "| source | case | seed | N | stage | phi | dF | xi | <R>_w |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in data.get("records", []):
        lines.append(f"| {r['source']} | {r['case']} | {r['seed']} | {r['N']} | {r['stage']} | "
                     f"{fmt(r['phi'])} | {fmt(r['dF'])} | {fmt(r['xi'])} | {fmt(r['Rw'])} |")
    for end, title in (("k_max", "the upper end of the range (k_min = 0)"),
                       ("k_min", "the lower end of the range (k_max = 2π/a)")):
        lines += ["", f"### Fit against {title}", "",
                  f"| state | {end} a | dF ± err | xi ± err | reduced chi2 | reason |",
                  "|---|---|---|---|---|---|"]
        for tag, rec in data["states"].items():
            for s in rec[f"{end}_scan"]:
                lines.append(f"| {tag} | {s[end]:.2f} | {s['dF']:.3f} ± {s['dF_err']:.2g} | "
                             f"{s['xi']:.3g} ± {s['xi_err']:.2g} | {s['reduced_chi2']:.2f} | "
                             f"{s['reason'] or ''} |")
    lines += ["", "### Holes: resolution and connectivity", "",
              "| state | spacing | neighbours | count | <R>_w | percolating | wrapping fraction |",
              "|---|---|---|---|---|---|---|"]
    for tag, rec in data["states"].items():
        for h in rec["holes"]:
            lines.append(f"| {tag} | {h['spacing']} | {h['connectivity']} | {h['count']} | "
                         f"{h['Rw']:.3f} | {h['percolating']} | {h['wrapping_fraction']:.3f} |")
    lines += ["", "### Residuals of the fits", ""]
    for n, (tag, rec) in enumerate(data["states"].items()):
        name = f"structure_audit_residuals_{n}.png"
        residual_figure(tag, rec, os.path.join(args.figures, name))
        lines.append(f"![{tag}](figures/{name})")
    for n, (tag, rec) in enumerate(data.get("averaged", {}).items()):
        name = f"structure_audit_residuals_average_{n}.png"
        residual_figure(f"{tag}, average of {rec['n_samples']} samples", rec,
                        os.path.join(args.figures, name))
        lines.append(f"![{tag} averaged](figures/{name})")
    lines += ["", "## Cost of a series-A sample (wall time of the records)", "",
              "| source | case | seed | N | wall s |", "|---|---|---|---|---|"]
    for w in data["wall_s"]:
        lines.append(f"| {w['source']} | {w['case']} | {w['seed']} | {w['N']} | {w['wall_s']} |")
    for source, b in data["budget"].items():
        lines += ["", f"Budget from `{source}` records: N = 1400: {b['t1400']:.0f} s, N = 5600: "
                  f"{b['t5600']:.0f} s, so t ∝ N^{b['alpha']:.2f}; N = 22400 (series A, one "
                  f"sample, one rank): about {b['t22400']:.0f} s = {b['t22400'] / 3600:.1f} h "
                  "(the sample since run: its wall time is in its records)."]
    with open(FINDINGS) as fh:
        lines += ["", fh.read().format_map(summary(data))]
    with open(args.report, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    print("wrote", args.report)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    m = sub.add_parser("measure")
    m.add_argument("--runs", required=True, help="run folders of the driver (--runs DIR)")
    m.add_argument("--results", nargs="*", default=[], help="results.json files (wall times)")
    m.set_defaults(func=measure)
    e = sub.add_parser("measure-estimator", help="add the estimator-or-information table to "
                       "the JSON (synthetic spectra only)")
    e.add_argument("--states", nargs="*", default=[],
                   help="state PREFIXes to compare with the synthetic construction")
    e.set_defaults(func=measure_estimator)
    w = sub.add_parser("write", help="the report and its figures from the record")
    w.add_argument("--json", default=JSON, help="the record (default: %(default)s)")
    w.add_argument("--report", default=REPORT, help="the report to write (default: %(default)s)")
    w.add_argument("--figures", default=FIGURES,
                   help="the folder of the report's figures (default: %(default)s)")
    w.set_defaults(func=write)
    args = p.parse_args()
    args.func(args)


if __name__ == "__main__":
    main()
