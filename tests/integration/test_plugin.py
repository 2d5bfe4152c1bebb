"""The plugin loads into the LAMMPS it was built for, serial and under MPI, and nowhere else."""
import os
import subprocess

import pytest

from lammps_runner import BUILD, ENV, LMP, requires_lammps, run_lammps

pytestmark = requires_lammps

LIST = "plugin load ${plugin}\nplugin list\n"


@pytest.mark.parametrize("nprocs", [1, 2])
def test_plugin_registers_its_styles(tmp_path, nprocs):
    run = run_lammps(LIST, tmp_path, nprocs=nprocs)
    assert "pair style plugin cohesive/disk" in run.output
    assert "fix style plugin pr/baro" in run.output
    assert "fix style plugin nve/disk" in run.output
    assert "compute style plugin cohesive/equilibrium" in run.output
    assert "compute style plugin cohesive/aggregates" in run.output


def test_plugin_built_for_another_version_is_refused(tmp_path):
    wrong = os.path.join(BUILD, "test-plugins", "cohesivediskplugin_wrongversion.so")
    if not os.path.exists(wrong):
        pytest.skip("test plugin not built")
    run = run_lammps(LIST, tmp_path, plugin=wrong, check=False)
    assert run.returncode != 0
    assert "built for LAMMPS 1 Jan 1970" in run.output
    assert "cohesive/disk" not in run.output.split("plugin list")[-1]


def test_lammps_library_is_the_one_built_for_the_plugin():
    """lmp must not resolve another liblammps.so (e.g. Debian's, which lacks PLUGIN)."""
    out = subprocess.run(["ldd", LMP], capture_output=True, text=True, env=ENV).stdout
    line = next(l for l in out.splitlines() if "liblammps" in l)
    resolved = line.split("=>")[1].split()[0]
    assert os.path.realpath(os.path.dirname(resolved)) == os.path.realpath(
        os.path.join(os.path.dirname(os.path.dirname(LMP)), "lib")), line


def test_autoload_from_plugin_path(tmp_path):
    """LAMMPS_PLUGIN_PATH from env.sh lets lmp find the styles without `plugin load`."""
    env = dict(ENV)
    env["LAMMPS_PLUGIN_PATH"] = BUILD
    (tmp_path / "in.auto").write_text("plugin list\n")
    out = subprocess.run([LMP, "-in", "in.auto", "-log", "none"], cwd=tmp_path, env=env,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "cohesive/disk" in out.stdout


@pytest.mark.parametrize("styles", ["pair", "fix", "compute", "pair fix compute"])
def test_every_style_cites_the_paper_once(tmp_path, styles):
    """Like LAMMPS's own models, each style registers the paper with citeme (listed once)."""
    script = """plugin load ${plugin}
units lj
dimension 2
atom_style sphere
comm_modify vel yes
region b block 0 2 0 2 -0.5 0.5
create_box 1 b
create_atoms 1 single 1 1 0
set type 1 diameter 0.5
""" + ("""pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0 mu 0 f0 0 d0 0
""" if "pair" in styles else "") + ("fix nve all nve/sphere disc\nfix b all pr/baro aniso 0.01\n"
                                    if "fix" in styles else "") + (
        "compute eq all cohesive/equilibrium f1 1\n" if "compute" in styles else "") + "run 0\n"
    run = run_lammps(script, tmp_path)
    assert run.output.count("doi:10.1103/PhysRevE.75.011303") == 1
    assert "cohesive-disk (pair cohesive/disk, fix pr/baro, compute cohesive/equilibrium): " \
        "doi:10.1103/PhysRevE.75.011303" in run.output
    assert "Gilabert2007" in open(run.path("log.lammps")).read()
