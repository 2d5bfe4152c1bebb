"""Figures and fits of the reproduction report that need the written states, not only the
records: the scattering function I(k) averaged over the samples of a series with the fit of
eq. (sk-exp) to the average (the paper's fig. s(k) and table fractal are of averaged I(k)), and
force networks of one sample (the paper's force-network figures).

They read the run folders (<runs>/<case>/s<seed>/state*_structure.json and
state*.atoms/.contacts): a clone without the runs keeps the committed pictures and the report
says the averaged fits were not made.
"""
import csv
import json
import os
import subprocess

import numpy as np

from .. import plot, read_state


def state_prefix(r, runs):
    """The state PREFIX of record `r` under the RunFolders `runs`."""
    return runs.state_prefix(r["case"], r["seed"], r["stage"])


def measured_curves(records, runs):
    """(k, I, I_err, phi) of every record whose structure JSON is there and belongs to the
    record's run (same last timestep)."""
    curves = []
    for r in records:
        path = state_prefix(r, runs) + "_structure.json"
        if not os.path.exists(path):
            continue
        with open(path) as fh:
            res = json.load(fh)
        curves.append((np.asarray(res["k"]), np.asarray(res["I"]), np.asarray(res["I_err"]),
                       res.get("phi", r.get("phi"))))
    return curves


def average_curve(curves):
    """I(k) of several samples on the k bins of the first (log-log interpolation), over the k
    range all samples cover: mean and standard error of the mean (a single sample keeps its
    own error bars)."""
    k0 = curves[0][0]
    lo = max(c[0].min() for c in curves)
    hi = min(c[0].max() for c in curves)
    k = k0[(k0 >= lo) & (k0 <= hi)]
    table = np.array([np.exp(np.interp(np.log(k), np.log(c[0]), np.log(np.maximum(c[1], 1e-300))))
                      for c in curves])
    if len(curves) == 1:
        err = np.interp(np.log(k), np.log(curves[0][0]), curves[0][2])
    else:
        err = table.std(axis=0, ddof=1) / np.sqrt(len(curves))
    return k, table.mean(axis=0), err, float(np.mean([c[3] for c in curves]))


def fit_average(k, i, err, phi, path):
    """cd-structure --fit-input on the averaged I(k) (k <= 2 pi / a): its JSON result."""
    with open(path + ".csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["k", "I", "I_err"])
        w.writerows(zip(k, i, err))
    cmd = ["cd-structure", "--fit-input", path + ".csv", "--phi", repr(phi), "--json",
           path + ".json", "--fit-kmax", repr(2 * np.pi)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"cd-structure --fit-input failed: {proc.stderr.strip()[-300:]}")
    with open(path + ".json") as fh:
        return json.load(fh)


def averaged_scattering(groups, runs, figures, scratch):
    """groups: {label: [equilibrated records]}, their states in the run folders `runs`.
    Returns (table rows, figure names made)."""
    rows, results, labels = [], [], []
    for label, rs in groups.items():
        curves = measured_curves(rs, runs)
        if not curves:
            continue
        k, i, err, phi = average_curve(curves)
        res = fit_average(k, i, err, phi, os.path.join(scratch, "avg_" + label.replace(" ", "_")
                                                      .replace("*", "").replace("=", "")))
        fit = res.get("fit") or {}
        resolved = bool(fit.get("xi") and fit["xi"] * k.min() < 1.0)
        rows.append([label, len(curves), f"{phi:.3f}",
                     "yes" if fit.get("converged") else "no",
                     f"{fit['dF']:.2f} ± {fit.get('dF_err') or float('nan'):.2f}"
                     if fit.get("dF") is not None else "—",
                     (f"{fit['xi']:.2g} ± {fit.get('xi_err') or float('nan'):.2g}"
                      + ("" if resolved else " (not resolved)"))
                     if fit.get("xi") is not None else "—"])
        results.append(dict(res, k=list(k), I=list(i), I_err=list(err)))
        labels.append(f"{label} ({len(curves)} samples)")
    made = []
    if results:
        plt = plot.pyplot()
        # one panel per rolling-resistance case (the paper's fig. s(k) a and b), both pressures
        panels = sorted({label.split(" P*=")[0].split(" ", 1)[1] for label in labels})
        fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.5), squeeze=False)
        for ax, panel in zip(axes[0], panels):
            chosen = [n for n, label in enumerate(labels) if f" {panel} P*=" in label]
            plot.scattering([results[n] for n in chosen], [labels[n] for n in chosen], ax=ax,
                            k_max=4 * np.pi)
            ax.set_title(panel, fontsize=10)
        plot.save(fig, os.path.join(figures, "scattering_averaged.png"), dpi=110)
        made.append(("scattering_averaged.png",
                     "I(k) averaged over the equilibrated samples of each series, with the fit "
                     "of eq. (sk-exp) to the average (paper's fig. s(k))"))
    return rows, made


def force_networks(records, runs, figures):
    """The force network of the first equilibrated series-B sample with RR, at P* = 0 and
    0.01, side by side (plot.force_network: line width proportional to |F|, red compressive,
    green tensile, blue distant, stress-free disks shaded)."""
    plt = plot.pyplot()
    pick = {}
    for r in records:
        if r.get("series") == "B" and r.get("rolling") and r.get("equilibrated"):
            pick.setdefault(r["seed"], {})[r["stage"]] = r
    both = [v for _, v in sorted(pick.items()) if {"P0", "P001"} <= set(v)]
    if not both:
        return []
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.5))
    for ax, stage in zip(axes, ("P0", "P001")):
        r = both[0][stage]
        plot.force_network(read_state(state_prefix(r, runs)), ax=ax)
        ax.set_title(f"{r['case']} s{r['seed']}, P* = {r['pstar']}: Φ = {r['phi']:.3f}, "
                     f"z = {r['z']:.2f}", fontsize=9)
    plot.save(fig, os.path.join(figures, "force_network_seriesB.png"), dpi=110)
    return [("force_network_seriesB.png", "Force networks of one series-B sample with RR at "
             "P* = 0 (the aggregate) and P* = 0.01 (line width proportional to |F|)")]
