"""Bad input to cohesive/disk gives a LAMMPS ERROR naming the problem, never a crash or a run."""
import pytest

from lammps_runner import requires_lammps, run_lammps

pytestmark = requires_lammps

GOOD = "kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3"


def script(coeffs=GOOD, dimension=2, atom_style="sphere", comm="comm_modify vel yes",
           skin=0.2, pair_style="cohesive/disk"):
    z = "-0.5 0.5" if dimension == 2 else "-2 2"
    mass = "mass * 1.0" if atom_style == "atomic" else ""
    return f"""plugin load ${{plugin}}
units lj
dimension {dimension}
atom_style {atom_style}
boundary p p p
{comm}
region box block -2 2 -2 2 {z}
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0.9999 0 0
{mass}
neighbor {skin} bin
pair_style {pair_style}
pair_coeff * * {coeffs}
run 0
"""


@pytest.mark.parametrize("coeffs, message", [
    ("kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1", "'d0' is required"),
    ("kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3", "'kn' is required"),
    (GOOD + " gamma 3", "unknown pair_coeff keyword 'gamma'"),
    (GOOD + " kr", "'kr' needs a value"),
    (GOOD.replace("kn 1e4", "kn -1e4"), "kn must be >= 0, got -10000"),
    (GOOD.replace("kn 1e4", "kn 0"), "kn must be > 0"),
    (GOOD.replace("f0 1", "f0 -1"), "f0 must be >= 0"),
    (GOOD.replace("d0 1e-3", "d0 -1e-3"), "d0 must be >= 0"),
    (GOOD.replace("d0 1e-3", "d0 0"), "needs an attraction range d0 > 0"),
    (GOOD.replace("mu 0.5", "mu -0.5"), "mu must be >= 0"),
    (GOOD.replace("zeta 0.8", "zeta -1"), "zeta must be >= 0"),
    (GOOD.replace("mu 0.5", "mu nan"), "instead of 'nan'"),
    (GOOD.replace("mu 0.5", "mu abc"), "Expected floating point parameter"),
    (GOOD + " kr 1.0", "kr and mur go together: 'mur' is missing"),
    (GOOD + " mur 0.01", "kr and mur go together: 'kr' is missing"),
    (GOOD + " kr 1.0 mur -0.01", "mur must be >= 0"),
    (GOOD + " kr 0 mur 0.01", "mur 0.01 > 0 needs kr > 0"),
    (GOOD.replace("kt 1e4", "kt 0"), "mu 0.5 > 0 needs kt > 0"),
    (GOOD + " mu 0.3", "'mu' given twice"),
])
def test_bad_pair_coeff_is_named(tmp_path, coeffs, message):
    run = run_lammps(script(coeffs=coeffs), tmp_path, check=False)
    assert run.returncode != 0
    assert message in run.output, run.error()


@pytest.mark.parametrize("kwargs, message", [
    (dict(dimension=3), "requires 'dimension 2'"),
    (dict(atom_style="atomic"), "requires atom attributes radius, rmass, omega"),
    (dict(comm=""), "comm_modify vel yes"),
    (dict(skin=5e-4), "skin 0.0005 must exceed the attraction range d0 0.001"),
    (dict(pair_style="cohesive/disk 2.5"), "takes no arguments"),
])
def test_bad_setup_is_named(tmp_path, kwargs, message):
    run = run_lammps(script(**kwargs), tmp_path, check=False)
    assert run.returncode != 0
    assert message in run.output, run.error()


def test_friction_can_be_switched_on_between_runs_of_a_scene_without_history(tmp_path):
    """No history was kept while friction was off, so it starts from zero: exact."""
    text = script(coeffs="kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 1 d0 1e-3") + \
        "pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3\nrun 10\n"
    run_lammps(text, tmp_path)


def test_rolling_switched_on_after_history_was_set_up_without_it_is_refused(tmp_path):
    text = script() + f"pair_coeff * * {GOOD} kr 1 mur 0.01\nrun 0\n"
    run = run_lammps(text, tmp_path, check=False)
    assert run.returncode != 0 and "mur was switched on after" in run.output
