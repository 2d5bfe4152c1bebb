"""I(k), its fractal-blob fit and holes, against analytic results."""

import csv
import json

import numpy as np
import pytest
from scipy.special import gamma, hyp2f1, j1

from analysis_builders import make_state, save
from analysis_programs import run, run_json


def single_disk(tmp_path, radius=1.0, box=16.0):
    state = make_state([[box / 2 + 0.123, box / 2 - 0.071]], radius, [], (box, box))
    return save(tmp_path, "disk", state)


def modes(box, n):
    """|k| of every mode of an n x n grid of a box x box cell (full plane, k = 0 excluded)."""
    m = np.fft.fftfreq(n, d=1.0 / n)
    kx, ky = np.meshgrid(2 * np.pi * m / box, 2 * np.pi * m / box)
    k = np.hypot(kx, ky).ravel()
    return k[k > 0]


def test_one_disk_matches_the_form_factor(tmp_path):
    radius, box = 1.0, 16.0
    out = run_json("cd-structure", single_disk(tmp_path, radius, box), "--no-fit", "--nbins", "40")
    n = round(box / (2 * radius / 100))
    k_all = modes(box, n)
    analytic = lambda k: (2 * np.pi * radius ** 2 * j1(k * radius) / (k * radius)) ** 2 / box ** 2  # noqa: E731
    peak = analytic(1e-9)
    checked = 0
    for k, i, lo, hi, count in zip(out["k"], out["I"], out["k_lo"], out["k_hi"], out["n_modes"]):
        inside = k_all[(k_all >= lo) & (k_all < hi)]
        assert len(inside) == count
        if k * radius > 10:
            continue
        expected = analytic(inside).mean()
        assert i == pytest.approx(expected, rel=0.02, abs=2e-4 * peak)
        checked += 1
    assert checked > 15


def test_parseval(tmp_path):
    out = run_json("cd-structure", single_disk(tmp_path), "--no-fit")
    area = 16.0 ** 2
    # sum over every mode of I / A = C(0) = phi (grid), the k = 0 mode included
    total = (np.dot(out["I"], out["n_modes"]) + out["I_zero"]) / area
    assert total == pytest.approx(out["phi_grid"], rel=1e-9)
    assert out["parseval_sum_I_over_A"] == pytest.approx(out["phi_grid"], rel=1e-9)
    assert out["phi_grid"] == pytest.approx(np.pi / area, rel=2e-3)
    assert out["I_zero"] == pytest.approx(out["phi_grid"] ** 2 * area, rel=1e-9)


def fractal_blob(k, dF, xi, ell, cst, phi):
    """eq. (sk-exp), with scipy's 2F1."""
    return cst + phi * 2 * np.pi * ell ** 2 * gamma(dF) * (xi / ell) ** dF * \
        hyp2f1((1 + dF) / 2, dF / 2, 1, -(xi * k) ** 2)


@pytest.mark.parametrize("true", [(1.55, 8.0, 0.4, 0.02), (1.9, 20.0, 0.5, 0.005)])
def test_fit_recovers_synthetic_parameters(tmp_path, true):
    rng = np.random.default_rng(7)
    phi = 0.3
    k = np.geomspace(0.03, 6.0, 50)
    exact = fractal_blob(k, *true, phi)
    noisy = exact * (1 + 0.01 * rng.standard_normal(k.size))
    path = tmp_path / "ik.csv"
    with open(path, "w") as f:
        f.write("k,I,I_err\n")
        for row in zip(k, noisy, 0.01 * exact):
            f.write(",".join(f"{v:.12g}" for v in row) + "\n")
    out_path = tmp_path / "fit.json"
    run("cd-structure", "--fit-input", path, "--phi", phi, "--fit-kmax", 10, "--json", out_path)
    import json
    fit = json.load(open(out_path))["fit"]
    dF, xi, ell, cst = true
    assert fit["converged"]
    assert fit["dF"] == pytest.approx(dF, abs=max(4 * fit["dF_err"], 0.01))
    assert fit["xi"] == pytest.approx(xi, abs=max(4 * fit["xi_err"], 0.02 * xi))
    assert fit["ell"] == pytest.approx(ell, rel=0.1)
    assert fit["dF_err"] < 0.05 and fit["chi2"] / (fit["n_points"] - 4) < 2.0
    assert fit["reduced_chi2"] < 2.0 and fit["reason"] == ""


def test_hole_inside_a_ring_of_overlapping_disks(tmp_path):
    # 60 disks of radius 0.5 centred on a circle of radius 5: an annulus closed on itself.
    ang = 2 * np.pi * np.arange(60) / 60
    x = 10 + 5 * np.column_stack([np.cos(ang), np.sin(ang)])
    prefix = save(tmp_path, "ring", make_state(x, 0.5, [], (20, 20)))
    out = run_json("cd-structure", prefix, "--no-fit", "--csv-prefix", tmp_path / "ring")
    holes = out["holes"]
    # the disk inside the ring and the outer empty space, which wraps the periodic cell
    assert holes["count"] == 2 and holes["wrapping"] == 1 and holes["percolating"] is True
    # the hole's boundary runs between radius 4.5 (disk tips) and the inner intersections of
    # neighbouring disks; R_H of a disk is its radius, so R_H lies between these two radii
    half_chord = 5 * np.sin(np.pi / 60)
    outer = 5 * np.cos(np.pi / 60) - np.sqrt(0.25 - half_chord ** 2)
    assert 4.5 - 0.01 < holes["Rw"] < outer + 0.01
    with open(tmp_path / "ring_holes.csv") as f:
        rows = list(csv.DictReader(f))
    assert sorted(int(r["wraps"]) for r in rows) == [0, 1]


def test_states_are_averaged_with_standard_errors(tmp_path):
    from cohesive_disk import write_state
    a = make_state([[4.0, 4.0]], 1.0, [], (16, 16), timestep=1)
    b = make_state([[4.0, 4.0], [12.0, 12.0]], 1.0, [], (16, 16), timestep=2)
    write_state(tmp_path / "two", [a, b])
    both = run_json("cd-structure", tmp_path / "two", "--no-fit")
    one = run_json("cd-structure", tmp_path / "two", "--no-fit", "--timestep", "1")
    two = run_json("cd-structure", tmp_path / "two", "--no-fit", "--timestep", "2")
    assert both["n_states"] == 2
    i1, i2 = np.array(one["I"]), np.array(two["I"])
    assert np.allclose(both["I"], (i1 + i2) / 2)
    assert np.allclose(both["I_err"], np.abs(i1 - i2) / 2)


def test_too_few_points_for_the_fit_is_reported_not_fatal(tmp_path):
    prefix = save(tmp_path, "tiny", make_state([[1.0, 1.0]], 0.5, [], (3.0, 3.0)))
    out = run_json("cd-structure", prefix, "--fit-kmax", 2.5)
    assert out["fit"]["converged"] is False and "fewer than 5 points" in out["fit"]["error"]
    assert len(out["k"]) > 0


def rising_spectrum(tmp_path):
    """I(k) = 1e-3 (1 + k^2) with 1 % errors, as a --fit-input CSV: not a fractal blob."""
    k = np.geomspace(0.03, 6.0, 50)
    intensity = 1e-3 * (1 + k ** 2)
    path = tmp_path / "rising.csv"
    with open(path, "w") as f:
        f.write("k,I,I_err\n")
        for row in zip(k, intensity, 0.01 * intensity):
            f.write(",".join(f"{v:.12g}" for v in row) + "\n")
    return path


def test_fit_of_an_increasing_spectrum_is_not_converged(tmp_path):
    """I(k) rising with k is not a fractal blob: the optimiser stops (it reported converged with
    chi2 = 1e4), but a fit whose residuals are far beyond the errors does not describe the
    data: reduced chi2 > 10 is not converged, and the reason is given."""
    path = rising_spectrum(tmp_path)
    out = run_json_fit(tmp_path, path, 0.3)
    fit = out["fit"]
    assert fit["reduced_chi2"] == pytest.approx(fit["chi2"] / (fit["n_points"] - 4))
    assert fit["reduced_chi2"] > 10
    assert fit["converged"] is False and "reduced chi2" in fit["reason"]


def run_json_fit(tmp_path, csv_path, phi, *extra):
    out_path = tmp_path / "fit.json"
    run("cd-structure", "--fit-input", csv_path, "--phi", phi, "--json", out_path, *extra)
    import json
    with open(out_path) as f:
        return json.load(f)


# --- holes of known size: vacancies and a circular void in a dense lattice of disks ---------

def lattice_state(tmp_path, name, voids):
    """A triangular lattice of disks of diameter a = 1 covering the cell, with the disks within
    radius rho of each void centre removed; returns (prefix, reference <R>_w of eq. (RHave))."""
    from cohesive_disk.synthetic_structure import (hole_radius_reference, remove_disks,
                                                   triangular_lattice)
    centres, cell = triangular_lattice()
    cell = np.array(cell)
    for point, rho in voids:
        centres = remove_disks(centres, cell, point, rho)
    holes = [hole_radius_reference(centres, 0.5, cell, point, rho + 1.0) for point, rho in voids]
    area = np.array([h[0] for h in holes])
    radius = np.array([h[1] for h in holes])
    prefix = save(tmp_path, name, make_state(centres, 0.5, [], tuple(cell)))
    return prefix, float(np.sum(area * radius) / np.sum(area)), radius


def test_vacancies_of_a_lattice_have_their_radius_of_gyration(tmp_path):
    """Single vacancies (rho = 0.1 removes one disk) and a pair of neighbouring ones: eq. (RH)
    and eq. (RHave) within 2 % of a fine-grid computation of the same holes."""
    from cohesive_disk.synthetic_structure import triangular_lattice
    sites = triangular_lattice()[0]
    # three single vacancies and two neighbouring ones (rho = 0.5 around their midpoint, 0.425
    # from each)
    pair = 0.5 * (sites[30 * 25 + 10] + sites[30 * 25 + 11])
    voids = [(sites[30 * 4 + 4], 0.1), (sites[30 * 6 + 15], 0.1), (sites[30 * 18 + 24], 0.1),
             (pair, 0.5)]
    prefix, expected, radii = lattice_state(tmp_path, "vacancies", voids)
    holes = run_json("cd-structure", prefix, "--no-fit")["holes"]
    assert holes["count"] == 4 and holes["percolating"] is False
    assert holes["Rw"] == pytest.approx(expected, rel=0.02)
    assert holes["R_max"] == pytest.approx(radii.max(), rel=0.02)


def test_large_circular_void_has_the_radius_of_a_disk(tmp_path):
    """Disks within 5 a of a point removed: one void whose R_H is that of a disk of its size
    (R_H of a disk of radius R is R), within 2 % of the fine-grid value, and close to the
    radius of a disk of the void's area."""
    prefix, expected, radii = lattice_state(tmp_path, "void", [((12.0, 13.0), 5.0)])
    out = run_json("cd-structure", prefix, "--no-fit", "--csv-prefix", tmp_path / "void")
    holes = out["holes"]
    assert holes["count"] == 1 and holes["percolating"] is False
    assert holes["Rw"] == pytest.approx(expected, rel=0.02)
    with open(tmp_path / "void_holes.csv") as f:
        nodes = int(next(csv.DictReader(f))["nodes"])
    equal_area = np.sqrt(nodes * out["spacing"] ** 2 / np.pi)
    assert holes["Rw"] == pytest.approx(equal_area, rel=0.03)


@pytest.mark.parametrize("connectivity", [4, 8])
def test_connectivity_does_not_change_holes_bounded_by_overlapping_disks(tmp_path, connectivity):
    from cohesive_disk.synthetic_structure import triangular_lattice
    sites = triangular_lattice()[0]
    voids = [(sites[30 * 4 + 4], 0.1), (sites[30 * 20 + 15], 0.1)]
    prefix, expected, _ = lattice_state(tmp_path, "vac", voids)
    holes = run_json("cd-structure", prefix, "--no-fit", "--hole-connectivity",
                     connectivity)["holes"]
    assert holes["count"] == 2 and holes["Rw"] == pytest.approx(expected, rel=0.02)


# --- the fit against synthetic I(k) of a 42 a cell (cohesive_disk.synthetic_structure) -----

def fit_synthetic(tmp_path, curve, phi, *options):
    from cohesive_disk.synthetic_structure import write_curve_csv
    path = tmp_path / "synthetic.csv"
    write_curve_csv(path, curve)
    return run_json_fit(tmp_path, path, phi, *options)["fit"]


@pytest.mark.parametrize("dF", [1.5, 1.85])
@pytest.mark.parametrize("xi", [2.0, 5.0, 10.0, 15.0])
def test_fit_recovers_dF_and_xi_of_eq_sk_exp_with_disks_added(tmp_path, dF, xi):
    """eq. (sk-exp) (l = a/2, Cst = 0) plus the self term of uncorrelated disks of diameters in
    [a/2, a], averaged over the modes of each bin of a 42 a cell (4 states), with the errors of
    those mode counts: fitted over k <= 2 pi / (4 a), where the disks' form factor is still
    nearly flat (Cst takes most of it): d_F within 5 %, xi within 5 % for xi <= 5 a. Larger xi
    are biased upwards by what Cst cannot take of the form factor (+9 % at 10 a, +20 % at 15 a:
    the crossover k = 1/xi then lies below or at the smallest k = 2 pi / 42 of the cell), the
    acceptance of issue 13 (5 % up to 15 a) is not met there; measured in
    studies/structure_audit/report.md."""
    from cohesive_disk.synthetic_structure import synthetic_curve
    phi = 0.36
    curve = synthetic_curve(dF, xi, 0.5, phi, cell=42.0, samples=4, noise=False)
    fit = fit_synthetic(tmp_path, curve, phi, "--fit-kmax", np.pi / 2)
    assert fit["minimised"] and fit["weights"] == "I_err_modes"
    assert fit["dF"] == pytest.approx(dF, rel=0.05)
    assert fit["xi"] == pytest.approx(xi, rel={2.0: 0.05, 5.0: 0.05, 10.0: 0.12, 15.0: 0.25}[xi])


def test_fit_errors_of_noisy_synthetic_spectra_are_honest(tmp_path):
    """Speckle noise of 4 states of a 42 a cell (every independent mode exponential): over 12
    noise draws the fitted d_F scatters around the true value as its reported error says
    (median |pull| of a normal variable: 0.67)."""
    from cohesive_disk.synthetic_structure import synthetic_curve
    phi, dF, xi = 0.36, 1.85, 5.0
    pulls = []
    for seed in range(12):
        curve = synthetic_curve(dF, xi, 0.5, phi, cell=42.0, samples=4, seed=seed)
        fit = fit_synthetic(tmp_path, curve, phi, "--fit-kmax", np.pi / 2)
        pulls.append((fit["dF"] - dF) / fit["dF_err"])
    assert 0.2 < np.median(np.abs(pulls)) < 1.5
    assert abs(np.median(pulls)) < 1.0


def test_average_of_samples_has_the_speckle_error_of_all_their_modes(tmp_path):
    """Two single-state cd-structure results of the same cell: the average's I_err_modes is
    the speckle error of the pooled modes, I / sqrt(m1 + m2) for equal intensities, and the fit
    of the average uses it."""
    from cohesive_disk import write_state
    from cohesive_disk.scattering_average import average_spectra, write_fit_input
    rng = np.random.default_rng(3)
    outs = []
    for n in range(2):
        x = rng.uniform(0, 24, size=(200, 2))
        write_state(tmp_path / f"gas{n}", make_state(x, 0.5, [], (24.0, 24.0)))
        outs.append(run_json("cd-structure", tmp_path / f"gas{n}", "--no-fit", "--spacing",
                             0.05))
    avg = average_spectra(outs)
    assert np.allclose(avg["k"], outs[0]["k"])
    i1, i2 = np.array(outs[0]["I"]), np.array(outs[1]["I"])
    assert np.allclose(avg["I"], 0.5 * (i1 + i2))
    modes = np.array(outs[0]["n_modes"]) / 2    # independent modes of one state
    expected = np.sqrt(i1 ** 2 / np.maximum(1, modes) + i2 ** 2 / np.maximum(1, modes)) / 2
    assert np.allclose(avg["I_err_modes"], expected, rtol=1e-9)
    write_fit_input(tmp_path / "avg.csv", avg)
    fit = run_json_fit(tmp_path, tmp_path / "avg.csv", avg["phi"])["fit"]
    assert fit["weights"] == "I_err_modes"


@pytest.mark.parametrize("value, message", [
    ("6", "option --hole-connectivity must be 4 or 8, got 6"),
    ("2", "option --hole-connectivity must be an integer in [4, 8], got 2")])
def test_hole_connectivity_other_than_4_or_8_is_refused(tmp_path, value, message):
    prefix = save(tmp_path, "one", make_state([[1.0, 1.0]], 0.5, [], (3.0, 3.0)))
    proc = run("cd-structure", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               "--hole-connectivity", value, check=False)
    assert proc.returncode == 2 and f"cd-structure: error: {message}" in proc.stderr


def test_rising_spectrum_is_not_called_a_minimum(tmp_path):
    """On I(k) = 1e-3 (1 + k^2) the old fit started outside its admissible region (l ~ 1e-7 xi),
    took no step and returned its start dF = 1.3, xi = 0.5 / k_lo = 16.67 as "minimised". The
    model decreases with k: the optimiser now runs off to the edge (xi k_lo -> 1e6) and says it
    found no minimum there (the gradient of chi2 does not vanish)."""
    path = rising_spectrum(tmp_path)
    fit = run_json_fit(tmp_path, path, 0.3)["fit"]
    assert fit["iterations"] > 0
    assert (fit["dF"], fit["xi"]) != pytest.approx((1.3, 0.5 / 0.03))
    assert fit["minimised"] is False and "did not reach a minimum" in fit["reason"]


# --- the disks' self term as the background of the fit (--fit-background self) --------------

def test_self_term_of_one_disk_is_its_form_factor(tmp_path):
    """I_self of a single disk is (2 pi R^2 J1(kR) / (kR))^2 / A at the bins' k, and I itself
    (one disk: nothing but the self term) agrees with it below the first zero of J1 (x = 3.83),
    where the mean over the modes of a bin and the value at the bin's k differ little."""
    radius, box = 1.0, 16.0
    out = run_json("cd-structure", single_disk(tmp_path, radius, box), "--no-fit")
    k, intensity, self_term = (np.array(out[c]) for c in ("k", "I", "I_self"))
    x = k * radius
    expected = (2 * np.pi * radius ** 2 * j1(x) / x) ** 2 / box ** 2
    assert np.allclose(self_term, expected, rtol=1e-9, atol=0)
    small = x < 2.8
    assert small.sum() > 10
    assert np.allclose(intensity[small], self_term[small], rtol=0.01)


@pytest.mark.parametrize("dF", [1.5, 1.85])
@pytest.mark.parametrize("xi", [2.0, 5.0, 10.0, 15.0])
def test_fit_with_the_disks_self_term_as_background_recovers_dF_and_xi(tmp_path, dF, xi):
    """The synthetic I(k) of the test above (eq. (sk-exp) + the self term of the disks, 42 a
    cell, 4 states), fitted with Cst times the shape of the self term over the default range
    k <= 2 pi / a: d_F and xi within 5 % for xi from 2 a to 15 a (the flat Cst leaves +19 % at
    15 a over k <= pi / (2 a), and fails over k <= 2 pi / a)."""
    from cohesive_disk.synthetic_structure import synthetic_curve
    phi = 0.36
    curve = synthetic_curve(dF, xi, 0.5, phi, cell=42.0, samples=4, noise=False)
    fit = fit_synthetic(tmp_path, curve, phi, "--fit-background", "self")
    assert fit["converged"] and fit["background"] == "self"
    assert fit["dF"] == pytest.approx(dF, rel=0.05)
    assert fit["xi"] == pytest.approx(xi, rel=0.05)
    assert fit["cst"] == pytest.approx(curve["I_self"][0], rel=0.05)   # the disks' amplitude


@pytest.mark.parametrize("dF, xi", [(1.85, 2.0), (1.5, 5.0)])
def test_self_background_fit_of_noisy_spectra_is_unbiased_with_honest_errors(tmp_path, dF, xi):
    """Speckle noise of 4 states of a 42 a cell, 12 draws: the median d_F within 2 % and the
    median xi within 10 % of the true values (xi scatters by 10-20 % between draws at 2-5 a,
    and by 60-80 % at 10-15 a, beyond what a 42 a cell can tell), and the reported errors
    cover the scatter (median |pull| of a normal variable: 0.67)."""
    from cohesive_disk.synthetic_structure import synthetic_curve
    phi = 0.36
    fits = [fit_synthetic(tmp_path, synthetic_curve(dF, xi, 0.5, phi, cell=42.0, samples=4,
                                                    seed=seed), phi, "--fit-background", "self")
            for seed in range(12)]
    assert all(f["converged"] for f in fits)
    assert np.median([f["dF"] for f in fits]) == pytest.approx(dF, rel=0.02)
    assert np.median([f["xi"] for f in fits]) == pytest.approx(xi, rel=0.10)
    for key, true in (("dF", dF), ("xi", xi)):
        pulls = [abs(f[key] - true) / f[key + "_err"] for f in fits]
        assert 0.1 < np.median(pulls) < 1.5


def test_self_background_needs_the_self_term(tmp_path):
    path = rising_spectrum(tmp_path)
    proc = run("cd-structure", "--fit-input", path, "--phi", 0.3, "--fit-background", "self",
               check=False)
    assert proc.returncode == 2
    assert (f"option --fit-background self needs the column I_self in {path}"
            in proc.stderr)
    proc = run("cd-structure", "--fit-input", path, "--phi", 0.3, "--fit-background", "disks",
               check=False)
    assert proc.returncode == 2 and "--fit-background" in proc.stderr and "disks" in proc.stderr


def test_positions_alone_give_the_spectrum_and_the_holes(tmp_path):
    """I(k) and the holes need the disks' positions only: cd-structure runs on PREFIX.atoms
    without --contacts and gives what it gives with them."""
    ang = 2 * np.pi * np.arange(60) / 60
    x = 10 + 5 * np.column_stack([np.cos(ang), np.sin(ang)])
    prefix = save(tmp_path, "ring", make_state(x, 0.5, [], (20, 20)))
    both = run_json("cd-structure", prefix, "--no-fit", "--nbins", "30")
    out = tmp_path / "alone.json"
    (tmp_path / "ring.contacts").unlink()    # not needed, not read
    run("cd-structure", "--atoms", f"{prefix}.atoms", "--no-fit", "--nbins", "30", "--json", out)
    with open(out) as f:
        alone = json.load(f)
    assert alone["I"] == both["I"] and alone["k"] == both["k"]
    assert alone["holes"] == both["holes"] and alone["phi"] == both["phi"]
