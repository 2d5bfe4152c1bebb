"""The flagship's pictures come from the package's helpers: summary.py draws Phi(t) with
plot.phi_of_time and I(k) with plot.scattering (error bars, the fit curve, the y axis in units
of a^2), never labels an unconverged fit as a result, and writes at 150 dpi."""

import importlib.util
import json
import os
import subprocess
import sys

import pytest

from lammps_runner import ENV, ROOT, requires_lammps

matplotlib = pytest.importorskip("matplotlib")
from cohesive_disk import plot  # noqa: E402


@pytest.fixture(scope="module")
def flagship(tmp_path_factory):
    """The flagship on a tiny packing (N = 60, stages capped: seconds; fits not converged)."""
    out = tmp_path_factory.mktemp("flagship")
    proc = subprocess.run(["bash", os.path.join(ROOT, "examples", "flagship", "run.sh"), str(out)],
                          env=dict(ENV, N="60", MAX_STEPS="20000", ALLOW_SEVERAL_AGGREGATES="1"),
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return out


def drawn_figures(out, monkeypatch, capsys):
    """{file name: Figure} of summary.py run on `out`, and what it printed."""
    spec = importlib.util.spec_from_file_location(
        "flagship_summary", os.path.join(ROOT, "examples", "flagship", "summary.py"))
    summary = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(summary)
    figures, save = {}, plot.save

    def keep(fig, path, *args, **kwargs):
        assert not args and "dpi" not in kwargs    # the package's resolution
        figures[os.path.basename(path)] = fig      # still inspectable once closed
        save(fig, path)

    monkeypatch.setattr(plot, "save", keep)
    monkeypatch.setattr(sys, "argv", ["summary.py", str(out)])
    summary.main()
    return figures, capsys.readouterr().out


@requires_lammps
def test_summary_draws_the_fits_with_the_package_helpers(flagship, monkeypatch, capsys):
    figures, printed = drawn_figures(flagship, monkeypatch, capsys)
    ax = figures["structure.png"].axes[0]
    assert ax.get_ylabel() == "I(k) / a$^2$" and ax.get_xlabel() == "k a"
    fits = [json.loads((flagship / f"structure_{s}.json").read_text())["fit"]
            for s in ("p0", "p001")]
    lines = [line for line in ax.get_lines() if line.get_label().startswith("fit")]
    assert len(lines) == 2    # the fit curves are drawn
    for fit, line in zip(fits, lines):
        result, why = plot.fit_is_result(fit)
        if result:
            assert line.get_linestyle() == "-" and "$d_F$" in line.get_label()
        else:
            assert line.get_linestyle() == "--"
            assert line.get_label() == f"fit not converged: {why}"
            assert f"I(k) fit: not converged ({why})" in printed
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert not any("d_F" in label for label, fit in zip(labels[1::2], fits)
                   if not plot.fit_is_result(fit)[0])
    phi = figures["phi_time.png"].axes[0]
    assert phi.get_ylabel() == "Φ" and len(phi.get_lines()[0].get_xdata()) > 2


@requires_lammps
def test_flagship_pictures_are_written_at_150_dpi(flagship):
    from png_files import png_dpi
    for name in ("phi_time.png", "network_p0.png", "network_p001.png", "structure.png"):
        assert png_dpi(flagship / name) == pytest.approx(150, abs=0.1), name
