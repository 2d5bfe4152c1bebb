"""The report's structure section and its I(k) figures, on synthetic spectra and
records: one panel per RR case with both pressures, log axes bounded by the data when an error
bar reaches zero, the fit drawn over its fitted range only, the legend outside the data, a
residual panel per averaged fit; the bump of I(k) located; xi and <R>_w tabulated with their
spread and N dependence, and the sentence on their agreement following the numbers."""
import json
import os
import shutil

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
import matplotlib.pyplot as plt  # noqa: E402

import state_figures  # noqa: E402
import structure_section  # noqa: E402
from run_folders import RunFolders  # noqa: E402
from cohesive_disk.spectrum_peak import spectrum_peak  # noqa: E402
from cohesive_disk.synthetic_structure import (disk_self_term, fractal_blob,  # noqa: E402
                                               synthetic_curve)

PHI = 0.36
RR = "RR μr=0.005a"


def synthetic_average(dF, xi, seed, k_fit=(0.3, 2 * np.pi)):
    """A sample average of 4 synthetic states of a 42 a cell (eq. (sk-exp) + disks, speckle
    noise) up to k = 4 pi / a, with a fit dict as cd-structure writes it: the true model at
    every k, fitted over k_fit."""
    curve = synthetic_curve(dF, xi, 0.5, PHI, cell=42.0, samples=4, seed=seed, k_max=4 * np.pi)
    k = curve["k"]
    model = fractal_blob(k, dF, xi, 0.5, 0.0, PHI) + disk_self_term(k, PHI)
    fitted = (k >= k_fit[0]) & (k <= k_fit[1])
    fit = dict(dF=dF, dF_err=0.05, xi=xi, xi_err=0.1 * xi, converged=True, reason="",
               weights="I_err_modes", I_model=list(model), k_fitted=list(k[fitted]),
               residuals=list(np.log(model[fitted] / curve["I"][fitted])
                              / (curve["I_err_modes"][fitted] / curve["I"][fitted])),
               reduced_chi2=1.0)
    average = dict(k=k, I=curve["I"], I_err=curve["I_err_modes"].copy(),
                   I_err_modes=curve["I_err_modes"].copy(), n_samples=4, phi=PHI, fit=fit)
    average["peak"] = spectrum_peak(k, average["I"], average["I_err_modes"])
    return average


def four_averages():
    """Series A, kappa 1e5, N = 1400: no RR and RR, P* = 0 and 0.01."""
    return {("A", 1e5, rr, pstar, 1400): synthetic_average(1.8, xi, seed)
            for seed, (rr, pstar, xi) in enumerate([("no RR", 0.0, 3.0), ("no RR", 0.01, 2.0),
                                                    (RR, 0.0, 4.0), (RR, 0.01, 2.5)])}


def drawn_panels(fig):
    return [ax for ax in fig.axes if ax.axison]


def test_one_panel_per_rr_case_with_both_pressures():
    fig = state_figures.scattering_panels(four_averages())
    panels = drawn_panels(fig)
    assert len(panels) == 2
    assert [ax.get_title().split(": ")[-1] for ax in panels] == ["no RR", RR]
    for ax in panels:
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert sum(label.startswith("P* = 0 (") for label in labels) == 1
        assert sum(label.startswith("P* = 0.01 (") for label in labels) == 1
        assert sum(label.startswith("fit:") for label in labels) == 2
        assert ax.get_xlabel() == "k a" and ax.get_ylabel() == "I(k) / a$^2$"
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    plt.close("all")


def test_log_axis_is_bounded_by_the_data_when_an_error_bar_reaches_zero():
    """A bin whose error equals or exceeds I (few modes) would send the lower bar to zero and
    the axis to 1e-16; its bar stops at I/10, and the axis at the clipped bars."""
    averages = four_averages()
    key = ("A", 1e5, RR, 0.01, 1400)
    a = averages[key]
    a["I_err_modes"][3] = 2.0 * a["I"][3]
    fig = state_figures.scattering_panels(averages)
    ax = drawn_panels(fig)[1]
    shown = [avg for k, avg in averages.items() if k[2] == RR]
    lows, highs = [], []
    for avg in shown:
        keep = avg["k"] <= 4 * np.pi
        i, e = avg["I"][keep], avg["I_err_modes"][keep]
        lows.append(i - np.minimum(e, 0.9 * i))
        highs.append(i + e)
    low, high = ax.get_ylim()
    smallest = min(avg["I"][avg["k"] <= 4 * np.pi].min() for avg in shown)
    assert low == pytest.approx(np.concatenate(lows).min() / 1.5)
    assert low >= 0.1 * smallest / 1.5 * (1 - 1e-12)
    assert high == pytest.approx(np.concatenate(highs).max() * 1.5)
    plt.close("all")


def test_fit_is_drawn_over_the_fitted_range_only():
    averages = {("A", 1e5, "no RR", 0.0, 1400): synthetic_average(1.8, 3.0, 1, k_fit=(0.4, 3.0))}
    ax = drawn_panels(state_figures.scattering_panels(averages))[0]
    (line,) = [l for l in ax.get_lines() if l.get_label().startswith("fit:")]
    fitted = np.array(averages[("A", 1e5, "no RR", 0.0, 1400)]["fit"]["k_fitted"])
    x = np.asarray(line.get_xdata())
    assert x.min() == pytest.approx(fitted.min()) and x.max() == pytest.approx(fitted.max())
    assert len(x) == len(fitted)
    data_k = averages[("A", 1e5, "no RR", 0.0, 1400)]["k"]
    assert data_k.min() < 0.4 and data_k.max() > 3.0     # the data extend beyond the fit
    plt.close("all")


def test_legend_lies_outside_the_data_area():
    fig = state_figures.scattering_panels(four_averages())
    fig.tight_layout()
    fig.canvas.draw()
    for ax in drawn_panels(fig):
        legend = ax.get_legend().get_window_extent()
        assert not legend.overlaps(ax.get_window_extent())
    plt.close("all")


def test_a_residual_panel_for_every_averaged_fit():
    averages = four_averages()
    fig = state_figures.residual_panels(averages)
    panels = drawn_panels(fig)
    assert len(panels) == len(averages)
    for ax in panels:
        (points,) = [l for l in ax.get_lines() if l.get_marker() == "o"]
        assert len(points.get_xdata()) > 5
        assert "reduced χ² = 1.00" in ax.get_title()
    plt.close("all")


# --- the bump of I(k) ----------------------------------------------------------------------

def test_a_bump_is_marked_only_where_it_stands_above_the_noise():
    """A bump of 3 times I at 2 pi / k = 10 a (as the paper's) is marked by a dotted line at
    the maximum; the same spectrum without it (speckle maxima of 1-2 errors) is not."""
    plain = synthetic_average(1.8, 2.0, 3)
    k = plain["k"]
    bump = 1 + 3.0 * np.exp(-0.5 * (np.log(k / (2 * np.pi / 10.0)) / 0.2) ** 2)
    bumped = dict(plain, I=plain["I"] * bump, I_err_modes=plain["I_err_modes"] * bump)
    bumped["peak"] = spectrum_peak(k, bumped["I"], bumped["I_err_modes"])
    assert bumped["peak"]["excess_sigma"] >= state_figures.BUMP_SIGMA
    ax = drawn_panels(state_figures.scattering_panels(
        {("A", 1e5, "no RR", 0.0, 1400): bumped}))[0]
    dotted = [l for l in ax.get_lines() if l.get_linestyle() == ":"]
    assert len(dotted) == 1 and dotted[0].get_xdata()[0] == pytest.approx(bumped["peak"]["k"])
    assert not state_figures.is_bump(dict(plain["peak"], excess_sigma=1.0))
    plt.close("all")


def test_bump_of_aggregates_is_located_and_a_decreasing_spectrum_has_none():
    k = np.geomspace(2 * np.pi / 42, 4 * np.pi, 60)
    base = fractal_blob(k, 1.8, 2.0, 0.5, 0.0, PHI)
    k0 = 2 * np.pi / 10.0                      # the paper's bump at 2 pi / k = 10 a
    bumped = base * (1 + 3.0 * np.exp(-0.5 * (np.log(k / k0) / 0.15) ** 2))
    err = 0.05 * bumped
    peak = spectrum_peak(k, bumped, err)
    step = np.log(k[1] / k[0])
    assert peak["interior"] and abs(np.log(peak["k"] / k0)) <= step
    assert peak["wavelength"] == pytest.approx(2 * np.pi / peak["k"])
    assert peak["excess_sigma"] > 3
    flat = spectrum_peak(k, base, 0.05 * base)
    assert not flat["interior"] and flat["k"] == pytest.approx(k[0])
    # the disks' contact peak near 2 pi / a is above the searched range
    contact = 0.1 + 50 * np.exp(-0.5 * ((k - 2 * np.pi) / 0.3) ** 2)
    assert np.argmax(contact) > np.searchsorted(k, np.pi)
    assert spectrum_peak(k, contact, 0.05 * contact)["k"] <= np.pi


# --- the report section on synthetic records -----------------------------------------------

def records(rw_over_xi, sizes=(1400,), xi=2.0):
    """Equilibrated series-A records (2 seeds, no RR and RR, P* = 0 and 0.01) whose <R>_w is
    rw_over_xi[rr] times xi (the averages' xi at P* = 0.01), +-10 % between the seeds."""
    out = []
    for n in sizes:
        for rolling, rr in ((0.0, "no RR"), (0.005, RR)):
            for pstar, stage in ((0.0, "P0"), (0.01, "P001")):
                for seed, spread in ((1, 0.9), (2, 1.1)):
                    out.append(dict(case=f"m2A_{rr}_N{n}", method=2, series="A", kappa=1e5,
                                    rolling=rolling, pstar=pstar, N=n, seed=seed, stage=stage,
                                    equilibrated=True, fit_converged=True, xi_resolved=True,
                                    phi=0.5, dF=1.8, xi=xi * spread,
                                    Rw=rw_over_xi[rr] * xi * spread))
    return out


def averages_for(sizes=(1400,), xi=2.0):
    return {("A", 1e5, rr, pstar, n): synthetic_average(1.8, xi, seed)
            for n in sizes for seed, (rr, pstar) in enumerate(
                [("no RR", 0.0), ("no RR", 0.01), (RR, 0.0), (RR, 0.01)])}


def test_sentence_follows_the_ratio_of_rw_to_xi():
    averages = averages_for()
    agree = structure_section.structure_section(records({"no RR": 1.2, RR: 0.8}), averages)
    assert "ξ and ⟨R⟩_w agree as the paper says" in agree
    assert "⟨R⟩_w/ξ = 0.8–1.2 in the 2 groups" in agree
    assert "criterion: 1/1.5 ≤ ⟨R⟩_w/ξ ≤ 1.5" in agree
    disagree = structure_section.structure_section(records({"no RR": 3.5, RR: 4.0}), averages)
    assert "ξ and ⟨R⟩_w do not agree as the paper says" in disagree
    assert "⟨R⟩_w/ξ = 3.5–4 in the 2 groups" in disagree
    mixed = structure_section.structure_section(records({"no RR": 1.2, RR: 4.0}), averages)
    assert "agree in 1 of them only, so not as the paper says" in mixed


def test_table_gives_xi_of_the_averaged_fit_and_the_spread_of_the_samples():
    rows = structure_section.structure_rows(records({"no RR": 2.0, RR: 2.0}), averages_for())
    assert len(rows) == 4
    row = [r for r in rows if r["rr"] == "no RR" and r["pstar"] == 0.01][0]
    assert row["average"]["xi"] == 2.0 and row["xi_source"] == "averaged fit"
    assert row["xi_samples"] == pytest.approx([1.8, 2.2])
    assert row["ratio"] == pytest.approx(2.0)
    # the error: standard error of the mean <R>_w (sd 0.566 / sqrt 2) and 10 % of xi
    assert row["ratio_err"] == pytest.approx(2.0 * np.hypot(0.4 / 4.0, 0.1))
    text = structure_section.main_table(rows)
    assert "| A | 1e+05 | no RR | 0.01 | 1400 | 2/2 |" in text
    assert "2 ± 0.2 |" in text and "4.00 ± 0.57 |" in text and "[2/2]" in text
    # without the states, xi falls back to the mean of the samples' fits, and says so
    rows = structure_section.structure_rows(records({"no RR": 2.0, RR: 2.0}), {})
    assert {r["xi_source"] for r in rows} == {"samples"}
    assert "(per-sample ξ)" in structure_section.main_table(rows)


def test_n_dependence_puts_the_sizes_side_by_side():
    sizes = (1400, 5600)
    text = structure_section.structure_section(records({"no RR": 2.0, RR: 2.0}, sizes),
                                               averages_for(sizes))
    header = [line for line in text.splitlines() if line.startswith("| series | κ | RR | P* | "
                                                                   "samples N=1400")]
    assert header and "ξ/a N=1400 | ξ/a N=5600 | ⟨R⟩_w/a N=1400 | ⟨R⟩_w/a N=5600" in header[0]
    one = structure_section.structure_section(records({"no RR": 2.0, RR: 2.0}), averages_for())
    assert "no N dependence measured" in one


def test_n_convergence_compares_the_two_largest_sizes_within_their_errors():
    """xi (averaged fits, error 10 %) and <R>_w (2 seeds at 1400 and 5600, +-10 %; 1 seed at
    22400, its error taken from the 5600 spread): the same xi, and a <R>_w 30 % larger at
    N = 22400, are within twice the combined error (one seed is uncertain); twice as large is
    beyond it.  N = 1400, far off, plays no part."""
    recs = records({"no RR": 2.0, RR: 2.0}, (1400, 5600, 22400))
    big = [r for r in recs if r["N"] == 22400]
    recs = [r for r in recs if r not in big]
    for r in big:
        if r["seed"] == 1:
            r["Rw"] = 2.0 * 2.0 * (1.3 if r["rolling"] == 0.0 else 1.0)
            recs.append(r)
    for r in recs:   # at 1400, a xi and <R>_w far off: only the two largest sizes are compared
        if r["N"] == 1400:
            r["Rw"] *= 3
    averages = averages_for((1400, 5600, 22400))
    text = structure_section.structure_section(recs, averages)
    lines = [line for line in text.splitlines() if line.startswith("- series A")]
    assert len(lines) == 4 and all("N = 5600 → 22400" in line for line in lines)
    no_rr = [line for line in lines if "no RR, P* = 0.01" in line][0]
    assert "ξ 2 ± 0.2 → 2 ± 0.2 a (converged)" in no_rr
    # <R>_w: 4.0 ± 0.4 (2 seeds, sd 0.57) against 5.2 ± 0.57 (one seed: the sd of the two)
    assert "⟨R⟩_w 4 ± 0.4 → 5.2 ± 0.57 a (converged)" in no_rr   # 1.2 < 2 x 0.69
    rr = [line for line in lines if "RR μr=0.005a, P* = 0.01" in line][0]
    assert "⟨R⟩_w 4 ± 0.4 → 4 ± 0.57 a (converged)" in rr
    assert "ξ in 4 of 4, ⟨R⟩_w in 4 of 4 cases" in text
    # a jump beyond twice the combined error is not converged
    for r in recs:
        if r["N"] == 22400 and r["rolling"] == 0.0:
            r["Rw"] = 8.0
    text = structure_section.structure_section(recs, averages)
    no_rr = [line for line in text.splitlines() if line.startswith("- series A")
             and "no RR, P* = 0.01" in line][0]
    assert "⟨R⟩_w 4 ± 0.4 → 8 ± 0.57 a (not converged)" in no_rr
    assert "⟨R⟩_w in 2 of 4 cases" in text


def write_spectra(runs, recs):
    """A cd-structure JSON per record in its run folder: one synthetic state of a 42 a cell
    (d_F = 1.8, xi = 3 a, speckle noise), up to k = 4 pi / a."""
    for n, r in enumerate(recs):
        curve = synthetic_curve(1.8, 3.0, 0.5, PHI, cell=42.0, samples=1, seed=n,
                                k_max=4 * np.pi)
        out = {key: [float(x) for x in v] for key, v in curve.items()}
        out.update(I_err=out["I_err_modes"], phi=PHI)
        prefix = runs.state_prefix(r["case"], r["seed"], r["stage"])
        os.makedirs(os.path.dirname(prefix), exist_ok=True)
        with open(prefix + "_structure.json", "w") as fh:
            json.dump(out, fh)


def needs_cd_structure():
    if shutil.which("cd-structure") is None:
        pytest.skip("cd-structure is not on PATH (source build/env.sh)")


def test_averaged_fit_of_written_spectra_uses_the_speckle_weights(tmp_path):
    """End to end: structure JSONs of 2 samples x 2 pressures in run folders, averaged and
    fitted by cd-structure --fit-input (I_err_modes weights), tabulated and drawn."""
    needs_cd_structure()
    runs = RunFolders(str(tmp_path / "runs"))
    recs = records({"no RR": 2.0, RR: 2.0}, xi=3.0)
    recs = [r for r in recs if r["rolling"] == 0.0]
    write_spectra(runs, recs)
    groups = {structure_section.group_key(r): [] for r in recs}
    for r in recs:
        groups[structure_section.group_key(r)].append(r)
    averages = state_figures.averaged_spectra(groups, runs, str(tmp_path))
    assert len(averages) == 2
    for average in averages.values():
        assert average["n_samples"] == 2 and average["fit"]["weights"] == "I_err_modes"
        assert max(average["fit"]["k_fitted"]) <= 2 * np.pi
    made = state_figures.scattering_figures(averages, str(tmp_path))
    assert [name for name, _ in made] == ["scattering_averaged.png", "scattering_residuals.png"]
    assert all((tmp_path / name).stat().st_size > 0 for name, _ in made)
    text = structure_section.structure_section(recs, averages)
    fit = averages[("A", 1e5, "no RR", 0.01, 1400)]["fit"]
    assert f"{fit['xi']:.2g} ± {fit['xi_err']:.2g}" in text
    plt.close("all")


def test_report_has_the_structure_section_and_its_figures(tmp_path):
    """write_report on synthetic series-A records with their spectra in run folders: the
    section, its sentence and both figures are in report.md."""
    import report
    needs_cd_structure()
    runs = RunFolders(str(tmp_path / "runs"))
    recs = records({"no RR": 1.2, RR: 1.3}, xi=3.0)
    for r in recs:   # the fields the report's other tables read
        r.update(cohesive=True, mu=0.5, phi_I=0.36, v0=9.48, steps=1000, wall_s=10.0,
                 undamped=False, h=10, k=2, z=3.0)
    write_spectra(runs, recs)
    report.write_report(recs, runs, str(tmp_path / "docs"))
    text = (tmp_path / "docs" / "report.md").read_text()
    section = text.split("## Structure: ξ and ⟨R⟩_w")[1].split("\n## ")[0]
    assert "as the paper says" in section and "### Bump of I(k)" in section
    assert "Averaged fits not made" not in section
    for name in ("scattering_averaged.png", "scattering_residuals.png"):
        assert f"(figures/{name})" in text and (tmp_path / "docs" / "figures" / name).exists()
    plt.close("all")
