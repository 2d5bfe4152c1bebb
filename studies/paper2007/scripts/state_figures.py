"""Figures and fits of the reproduction report that need the written states, not only the
records: the scattering function I(k) averaged over the samples of a series with the fit of
eq. (sk-exp) to the average (the paper's fig. s(k) and table fractal are of averaged I(k)), the
residuals of those fits, and force networks of one sample (the paper's force-network figures).

They read the run folders (<runs>/<case>/s<seed>/state*_structure.json and
state*.atoms/.contacts): a clone without the runs keeps the committed pictures and the report
says the averaged fits were not made.
"""
import json
import os

import numpy as np

from cohesive_disk import plot, read_state
from cohesive_disk.lammps_run import run_command
from cohesive_disk.scattering_average import average_spectra, write_fit_input
from cohesive_disk.spectrum_peak import spectrum_peak
from tables import rr_order


def state_prefix(r, runs):
    """The state PREFIX of record `r` under the RunFolders `runs`."""
    return runs.state_prefix(r["case"], r["seed"], r["stage"])


def measured_spectra(records, runs):
    """The cd-structure outputs (<state>_structure.json: k, I, I_err, I_err_modes, phi, fit,
    holes) of the records whose file is in the run folders."""
    spectra = []
    for r in records:
        path = state_prefix(r, runs) + "_structure.json"
        if os.path.exists(path):
            with open(path) as fh:
                spectra.append(json.load(fh))
    return spectra


def fit_average(average, path):
    """cd-structure --fit-input on a sample average (scattering_average.average_spectra, written
    to path.csv): weighted with its I_err_modes over cd-structure's default k range, as the
    records' fits of single states are.  Returns the JSON output (its "fit")."""
    write_fit_input(path + ".csv", average)
    cmd = ["cd-structure", "--fit-input", path + ".csv", "--phi", repr(average["phi"]), "--json",
           path + ".json"]
    returncode, _, stderr = run_command(cmd)
    if returncode != 0:
        raise RuntimeError(f"cd-structure --fit-input failed: {stderr.strip()[-300:]}")
    with open(path + ".json") as fh:
        return json.load(fh)


def averaged_spectra(groups, runs, scratch):
    """groups: {(series, kappa, rr, pstar, N): [equilibrated records]}, their states in the run
    folders `runs`.  Returns {key: average} for the groups with spectra, each average a dict of
    scattering_average.average_spectra (k, I, I_err, I_err_modes, n_samples, phi) with the fit
    of eq. (sk-exp) to it ("fit", cd-structure's JSON fit) and the bump of I(k) ("peak",
    spectrum_peak over the bins below pi / a)."""
    averages = {}
    for n, (key, rs) in enumerate(groups.items()):
        spectra = measured_spectra(rs, runs)
        if not spectra:
            continue
        average = average_spectra(spectra)
        average["fit"] = fit_average(average, os.path.join(scratch, f"average{n}"))["fit"]
        average["peak"] = spectrum_peak(average["k"], average["I"], average["I_err_modes"])
        averages[key] = average
    return averages


def panel_layout(averages):
    """Rows (series, kappa, N) and columns (RR cases) of the averaged-I(k) figure: one panel per
    RR case of a series and N, the pressures together in it (the paper's fig. s(k))."""
    rows = sorted({(s, kappa, n) for s, kappa, _, _, n in averages},
                  key=lambda row: (str(row[0]), row[1], row[2]))
    columns = sorted({rr for _, _, rr, _, _ in averages}, key=rr_order)
    return rows, columns


def row_title(row):
    """'series A, κ = 1e+04, N = 1400' for a row (series, kappa, N)."""
    series, kappa, n = row
    return f"series {series}, κ = {kappa:.0e}, N = {n}"


BUMP_SIGMA = 2.0  # a maximum is drawn as the bump when it stands that far above the first bin


def is_bump(peak):
    """A maximum of I(k) (spectrum_peak) past the first bin and BUMP_SIGMA errors above it."""
    return bool(peak and peak["interior"] and peak["excess_sigma"] >= BUMP_SIGMA)


def scattering_panels(averages, k_max=4 * np.pi):
    """The figure of the averaged I(k): a row per (series, kappa, N), a panel per RR case with
    every pressure in it (plot.scattering: the data, their fit over the fitted range, the bump
    marked by a dotted line where is_bump).  Returns the Figure."""
    plt = plot.pyplot()
    rows, columns = panel_layout(averages)
    fig, axes = plt.subplots(len(rows), len(columns), figsize=(5.2 * len(columns),
                                                               5.6 * len(rows)), squeeze=False)
    for row, line in zip(rows, axes):
        for rr, ax in zip(columns, line):
            keys = sorted((key for key in averages if (key[0], key[1], key[4]) == row
                           and key[2] == rr), key=lambda key: key[3])
            if not keys:
                ax.set_axis_off()
                continue
            chosen = [averages[key] for key in keys]
            marks = [a["peak"]["k"] if is_bump(a.get("peak")) else None for a in chosen]
            plot.scattering(chosen, [f"P* = {key[3]:g} ({a['n_samples']} sample"
                                     f"{'' if a['n_samples'] == 1 else 's'}, Φ = {a['phi']:.3f})"
                                     for key, a in zip(keys, chosen)],
                            ax=ax, k_max=k_max, marks=marks)
            ax.set_title(f"{row_title(row)}: {rr}", fontsize=9)
    return fig


def residual_panels(averages):
    """The residuals of every averaged fit: a row per (series, kappa, N, RR case), a panel per
    pressure.  Returns the Figure."""
    plt = plot.pyplot()
    rows = sorted({(key[0], key[1], key[4], key[2]) for key in averages},
                  key=lambda row: (str(row[0]), row[1], row[2], rr_order(row[3])))
    pressures = sorted({key[3] for key in averages})
    fig, axes = plt.subplots(len(rows), len(pressures), figsize=(4.5 * len(pressures),
                                                                 2.6 * len(rows)), squeeze=False)
    for (series, kappa, n, rr), line in zip(rows, axes):
        for pstar, ax in zip(pressures, line):
            average = averages.get((series, kappa, rr, pstar, n))
            if average is None:
                ax.set_axis_off()
                continue
            plot.fit_residuals(average, ax=ax, label=f"{row_title((series, kappa, n))}: {rr}, "
                                                     f"P* = {pstar:g}")
    return fig


def scattering_figures(averages, figures):
    """Write the averaged-I(k) figure and the residual figure of its fits into the folder
    `figures`; returns [(file name, caption)]."""
    if not averages:
        return []
    plot.save(scattering_panels(averages), os.path.join(figures, "scattering_averaged.png"),
              dpi=100)
    plot.save(residual_panels(averages), os.path.join(figures, "scattering_residuals.png"),
              dpi=90)
    return [("scattering_averaged.png",
             "I(k) averaged over the equilibrated samples of each series and pressure, with the "
             "fit of eq. (sk-exp) to the average over its fitted range (paper's fig. s(k)); "
             "error bars: the speckle errors the fit is weighted with, lower bars clipped at "
             f"I/10; dotted: the bump of I(k) where it stands {BUMP_SIGMA:g} errors above the "
             "first bin (table \"Bump of I(k)\")"),
            ("scattering_residuals.png",
             "Residuals (ln model − ln I)/(σ/I) of the fits of the averaged I(k), at the fitted "
             "points")]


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
