"""The plotting helpers behave as matplotlib users expect: the user's backend is kept, every
helper takes ax=None and returns its Axes (one panel) or its Figure (several), the N-T scatter
follows the data, forces are labelled in units of F0, the network has a force-scale key and
the double-triangle figure draws capped runs apart from balanced ones."""

import inspect
import os
import subprocess
import sys

import numpy as np
import pytest

from analysis_builders import make_state
from analysis_programs import REPO

matplotlib = pytest.importorskip("matplotlib")
import matplotlib.pyplot as plt  # noqa: E402

from cohesive_disk import plot  # noqa: E402


def triangle_state():
    x = np.array([[0.3, 2.0], [1.3, 2.0], [0.8, 2.0 + np.sqrt(0.75)], [3.6, 2.0]])
    pairs = [(0, 1, 1), (1, 2, 1), (0, 2, 1), (3, 0, 0)]
    forces = {"N": [0.5, -0.3, 0.2, -0.1], "T": [0.1, 0.0, 0.0, 0.0]}
    return make_state(x, 0.5, pairs, (4.0, 4.0), forces=forces)


def write_force_csvs(prefix, n, t):
    """The three CSV files of cd-forces --csv-prefix, with the N-T pairs given."""
    edges = np.linspace(-1, 1, 5)
    with open(f"{prefix}_pdf_N.csv", "w") as fh:
        fh.write("N_over_F1_lo,N_over_F1,N_over_F1_hi,pdf\n")
        for lo, hi in zip(edges[:-1], edges[1:]):
            fh.write(f"{lo},{(lo + hi) / 2},{hi},0.5\n")
    with open(f"{prefix}_NT.csv", "w") as fh:
        fh.write("N,T\n" + "".join(f"{a},{b}\n" for a, b in zip(n, t)))
    with open(f"{prefix}_theta.csv", "w") as fh:
        fh.write("theta_deg_lo,theta_deg,theta_deg_hi,pdf\n0,45,90,0.01\n90,135,180,0.01\n")


def test_importing_and_drawing_keep_the_users_backend():
    code = ("import matplotlib, cohesive_disk.plot as p; b = matplotlib.get_backend();"
            "import numpy as np; from cohesive_disk import Box, State;"
            "s = State(0, Box(np.zeros(2), np.ones(2) * 4), np.arange(1, 3), np.ones(2, int),"
            " np.array([[1.0, 2.0], [2.0, 2.0]]), np.ones(2) * 0.5);"
            "s.pairs = {k: np.zeros(0) for k in ('id1', 'id2', 'N', 'T', 'contact', 'h')};"
            "s.pairs['id1'] = s.pairs['id2'] = np.zeros(0, int);"
            "p.force_network(s); print(b, matplotlib.get_backend())")
    env = dict(os.environ, MPLBACKEND="svg", PYTHONPATH=str(REPO / "analysis" / "python"))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["svg", "svg"]


def test_no_helper_calls_matplotlib_use():
    assert "matplotlib.use(" not in inspect.getsource(plot)


def test_force_network_draws_on_the_given_axes_and_returns_them():
    fig, ax = plt.subplots()
    assert plot.force_network(triangle_state(), ax=ax) is ax
    assert isinstance(plot.force_network(triangle_state()), matplotlib.axes.Axes)
    plt.close("all")


def test_force_network_has_a_force_scale_key_in_units_of_f0():
    # largest |F| = hypot(0.5, 0.1) = 0.5099 in force units; with F0 = 0.5 that is 1.02 F0
    ax = plot.force_network(triangle_state(), f0=0.5)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels[:3] == ["compressive", "tensile", "distant"]
    assert labels[3:] == ["|F| = 1 F0", "|F| = 0.51 F0", "|F| = 0.1 F0"]
    legend = ax.get_legend()
    handles = getattr(legend, "legend_handles", None) or legend.legendHandles  # matplotlib < 3.7
    widths = [h.get_linewidth() for h in handles[3:]]
    assert widths[0] == pytest.approx(2 * widths[1])
    plt.close("all")


def test_force_distributions_follow_the_data_and_label_f0(tmp_path):
    prefix = str(tmp_path / "f")
    n, t = np.array([0.3, -0.2, 0.1]), np.array([0.05, -0.02, 0.0])
    write_force_csvs(prefix, n * 2.0, t * 2.0)  # forces in units where F0 = 2
    fig = plot.force_distributions(prefix, f0=2.0)
    assert isinstance(fig, matplotlib.figure.Figure)
    scatter = fig.axes[1]
    assert scatter.get_xlim() == pytest.approx((-0.33, 0.33))  # 1.1 max|N|/F0, not +-1 F0
    assert scatter.get_ylim() == pytest.approx((-0.055, 0.055))
    assert scatter.get_xlabel() == "N / F0" and scatter.get_ylabel() == "T / F0"
    _, axes = plt.subplots(1, 3)
    assert plot.force_distributions(prefix, ax=axes) is axes[0].figure
    with pytest.raises(ValueError, match="ax: 3 Axes"):
        plot.force_distributions(prefix, ax=axes[0])
    assert "unit" not in inspect.signature(plot.force_distributions).parameters
    plt.close("all")


def test_scattering_returns_its_axes():
    k = np.geomspace(0.1, 5, 10)
    result = {"k": k, "I": 1 / (1 + k ** 2), "I_err": 0.01 / (1 + k ** 2)}
    ax = plot.scattering(result)
    assert isinstance(ax, matplotlib.axes.Axes)
    _, given = plt.subplots()
    assert plot.scattering([result], ["a"], ax=given) is given
    plt.close("all")


def test_double_triangle_draws_capped_runs_as_open_squares():
    records = [dict(speed=s, delta=0.1, equilibrated=s > 0, error="", N12=0.4 + s, N13=-0.1)
               for s in (0.0, 1.0, 3.0)]
    records.append(dict(speed=1.0, delta=0.2, equilibrated=True, error="LAMMPS exit 1"))
    fig = plot.double_triangle_forces(records, [(1, 2), (1, 3)])
    assert len(fig.axes) == 2
    markers = {(l.get_marker(), l.get_markerfacecolor() == "none"): l.get_xydata().tolist()
               for l in fig.axes[0].lines if l.get_marker() not in ("None", None, "")}
    assert markers[("o", False)] == [[1.0, 1.4], [3.0, 3.4]]       # balanced
    assert markers[("s", True)] == [[0.03, 0.4]]                     # capped: speed 0 at 0.03
    labels = [t.get_text() for t in fig.axes[-1].get_legend().get_texts()]
    assert "step cap (not balanced)" in labels and "balanced" in labels
    plt.close("all")


def spectrum_with_fit(**fit):
    k = np.geomspace(0.1, 5, 20)
    model = 1 / (1 + k ** 2)
    return {"k": k, "I": model, "I_err": 0.01 * model,
            "fit": dict(dict(k_fitted=k.tolist(), I_model=model.tolist(), converged=True,
                             dF=1.5, dF_err=0.1, xi=3.0, xi_err=0.5), **fit)}


def fit_lines(ax):
    return [line for line in ax.get_lines() if line.get_label().startswith("fit")]


def test_a_converged_fit_is_drawn_solid_with_its_numbers():
    (line,) = fit_lines(plot.scattering(spectrum_with_fit()))
    assert line.get_linestyle() == "-"
    assert line.get_label() == "fit: $d_F$ = 1.50 ± 0.1, $\\xi$ = 3 ± 0.5 a"
    plt.close("all")


@pytest.mark.parametrize("fit,why", [
    # the picture of issue 32: converged by the optimiser, errors larger than the values
    (dict(dF=0.07, dF_err=86.0, xi=2.6e6, xi_err=1e15), "dF_err = 86.0 not below dF = 0.07"),
    (dict(converged=False, reason="reduced chi2 = 1e4 > 10"), "reduced chi2 = 1e4 > 10"),
    (dict(dF_err=None), "dF_err = None not below dF = 1.5"),
    (dict(xi_err=float("inf")), "xi_err = inf not below xi = 3.0"),
])
def test_an_unconverged_fit_is_drawn_dashed_and_labelled_so(fit, why):
    ax = plot.scattering(spectrum_with_fit(**fit))
    (line,) = fit_lines(ax)
    assert line.get_linestyle() == "--"
    assert line.get_label() == f"fit not converged: {why}"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert f"fit not converged: {why}" in labels
    assert not any("d_F" in label or "xi" in label.replace(why, "") for label in labels)
    assert plot.fit_is_result(spectrum_with_fit(**fit)["fit"]) == (False, why)
    plt.close("all")


def test_an_unconverged_fit_of_cd_structure_is_drawn_dashed(tmp_path):
    """I(k) rising with k (not a fractal blob): cd-structure's fit is not converged, and the
    picture says so."""
    import json
    from analysis_programs import run
    k = np.geomspace(0.03, 6.0, 50)
    intensity = 1e-3 * (1 + k ** 2)
    (tmp_path / "rising.csv").write_text("k,I,I_err\n" + "".join(
        f"{a:.12g},{b:.12g},{0.01 * b:.12g}\n" for a, b in zip(k, intensity)))
    run("cd-structure", "--fit-input", tmp_path / "rising.csv", "--phi", 0.3, "--json",
        tmp_path / "fit.json")
    result = json.loads((tmp_path / "fit.json").read_text())
    assert result["fit"]["converged"] is False
    (line,) = fit_lines(plot.scattering(result))
    assert line.get_linestyle() == "--" and line.get_label().startswith("fit not converged: ")
    plt.close("all")


LOG = """LAMMPS (4 Feb 2025)
   Step          Time           phi            z
         0   0              0.26           0
       100   1              0.30           2.5
Loop time of 0.1 on 1 procs for 100 steps with 10 atoms
EQUILIBRIUM AGGREGATE 100 1 0.30 2.5 1e-5 1e-5 1e-5 1e-9 1 0
   Step          Time           phi            z
       100   1              0.30           2.5
       200   2.5            0.41           3.0
Loop time of 0.1 on 1 procs for 100 steps with 10 atoms
EQUILIBRIUM P0 200 2.5 0.41 3.0 1e-3 1e-5 1e-5 1e-9 0 0
"""


def test_phi_of_time_draws_the_logs_solid_fraction(tmp_path):
    (tmp_path / "log.lammps").write_text(LOG)
    for given in (tmp_path / "log.lammps", str(tmp_path / "log.lammps"), LOG):
        ax = plot.phi_of_time(given)
        line = ax.get_lines()[0]
        assert list(line.get_xdata()) == [0, 1, 1, 2.5]
        assert list(line.get_ydata()) == [0.26, 0.30, 0.30, 0.41]
        assert ax.get_ylabel() == "Φ" and ax.get_xlabel() == "t / T0"
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert labels == ["AGGREGATE: Φ = 0.300", "P0: Φ = 0.410 (not equilibrated)"]
    from cohesive_disk.log import thermo_tables
    t, phi = plot.phi_time_series(thermo_tables(LOG))
    assert list(t) == [0, 1, 1, 2.5] and list(phi) == [0.26, 0.30, 0.30, 0.41]
    with pytest.raises(ValueError, match="no thermo table has a time column .* columns found: "
                                         "Phi, Step, Time, z"):
        plot.phi_time_series(LOG.replace("phi", "Phi"))
    plt.close("all")


def test_the_documented_phi_of_time_block_runs_in_an_empty_folder(tmp_path, monkeypatch):
    """docs/analysis.rst's Phi(t) block, run as a user would, on a log in out/."""
    text = (REPO / "docs" / "analysis.rst").read_text()
    block = text.split(".. code-block:: python\n\n")
    block = next(b for b in block[1:] if "phi_of_time" in b.split("\n\n")[0])
    code = "\n".join(line[3:] for line in block.split("\n\n")[0].splitlines())
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "log.lammps").write_text(LOG)
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "analysis.rst", "exec"), {})
    assert (tmp_path / "phi.png").read_bytes()[:4] == b"\x89PNG"
    plt.close("all")
