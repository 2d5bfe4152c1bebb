"""The same scene in lj and in SI units is the same physics: a method-1 compaction of cohesive
disks with friction and rolling resistance, written in the paper's reduced units (a = F0 = m(a)
= 1) and in SI with a = 10 um, F0 = 1e-7 N, m(a) = 1e-12 kg (T0 = sqrt(m a / F0) = 1e-5 s),
gives the same trajectory in reduced units, the same equilibrium-criterion ratios and the same
analysis of the written state (cd-forces with --a and --f0)."""
import json
import os
import subprocess

import numpy as np
import pytest

from cohesive_disk.istate import make_istate, write_data
from lammps_runner import BUILD, read_dump, requires_lammps, run_lammps

pytestmark = requires_lammps

UNITS = {"lj": dict(a=1.0, f0=1.0, m=1.0), "si": dict(a=1e-5, f0=1e-7, m=1e-12)}

SCENE = """plugin load ${plugin}
units ${units}
dimension 2
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
variable a equal ${A}
variable F0 equal ${F}
variable M0 equal ${M}
variable T0 equal sqrt(v_M0*v_a/v_F0)
read_data istate.data
variable m atom v_M0*(2*radius/v_a)^2
set group all mass v_m
variable kn equal 1e4*v_F0/v_a
variable d0 equal 1e-3*v_a
variable kr equal 1e-4*v_kn*v_a^2
variable mur equal 0.005*v_a
variable skin equal 0.2*v_a
neighbor ${skin} bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * kn ${kn} kt ${kn} zeta 0.8 mu 0.5 f0 ${F0} d0 ${d0} kr ${kr} mur ${mur}
fix int all nve/sphere disc
fix 2d all enforce2d
variable p equal 0.01*v_F0/v_a
fix baro all pr/baro aniso ${p}
compute eq all cohesive/equilibrium baro baro
variable dt equal 2*PI*sqrt(0.125/1e4)/50*v_T0
timestep ${dt}
thermo_style custom step c_eq[1] c_eq[2] c_eq[3] c_eq[4] f_baro[1] f_baro[5]
thermo_modify norm no format float %.15g
thermo 1000
run 12000
compute pairs all pair/local p1 p2 p3 p4 p5 p6 p7
compute ids all property/local patom1 patom2
dump atoms all custom 1 state.atoms id type x y radius mass vx vy omegaz fx fy
dump_modify atoms sort id format float %.17g
dump contacts all local 1 state.contacts c_ids[1] c_ids[2] c_pairs[1] c_pairs[2] c_pairs[3] &
     c_pairs[4] c_pairs[5] c_pairs[6] c_pairs[7]
dump_modify contacts colname 1 id1 colname 2 id2 colname 3 N colname 4 Ne colname 5 Nv &
            colname 6 T colname 7 Gr colname 8 h colname 9 contact format float %.17g
run 0 post no
"""


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    pos, diam, side = make_istate(150, 0.3, 3)
    out = {}
    for name, u in UNITS.items():
        folder = tmp_path_factory.mktemp(name)
        write_data(folder / "istate.data", pos * u["a"], diam * u["a"], side * u["a"])
        run = run_lammps(SCENE, folder, variables=dict(units=name, A=u["a"], F=u["f0"],
                                                       M=u["m"]))
        out[name] = (run, folder)
    return out


def test_si_trajectory_is_the_lj_one_in_reduced_units(runs):
    lj, si = (read_dump(str(runs[n][1] / "state.atoms"))[-1][2] for n in ("lj", "si"))
    u = UNITS["si"]
    t0 = np.sqrt(u["m"] * u["a"] / u["f0"])
    scale = dict(x=u["a"], y=u["a"], vx=u["a"] / t0, vy=u["a"] / t0, omegaz=1 / t0,
                 fx=u["f0"], fy=u["f0"], mass=u["m"], radius=u["a"])
    for column, factor in scale.items():
        reference = np.max(np.abs(lj[column]))
        assert np.max(np.abs(si[column] / factor - lj[column])) < 1e-7 * reference, column


def test_si_criterion_and_cell_are_the_lj_ones(runs):
    """The criterion's ratios are dimensionless; the strain rate is in 1/T0 once scaled: the
    default cell mass 0.3 sum(m) a / L is a mass in every unit system."""
    lj, si = (runs[n][0].thermo() for n in ("lj", "si"))
    t0 = 1e-5
    for k in (1, 2, 3, 4):
        c = f"c_eq[{k}]"
        assert np.allclose(si[c], lj[c], rtol=1e-6, atol=1e-12), c
    assert np.allclose(si["f_baro[1]"] * t0, lj["f_baro[1]"], rtol=1e-6, atol=1e-12)
    assert lj["f_baro[1]"][-1] > 1e-3  # the cell did move


def test_si_state_has_the_lj_analysis(runs):
    bin_dir = os.path.join(BUILD, "bin")
    result = {}
    for name, (_, folder) in runs.items():
        u = UNITS[name]
        out = subprocess.run([os.path.join(bin_dir, "cd-forces"), "--atoms",
                              str(folder / "state.atoms"), "--contacts",
                              str(folder / "state.contacts"), "--a", str(u["a"]), "--f0",
                              str(u["f0"]), "--json", str(folder / "forces.json")],
                             capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        result[name] = json.load(open(folder / "forces.json"))
    for key in ("z", "z_plus", "z_minus", "z_zero", "phi", "P_star", "rattler_fraction"):
        assert result["si"][key] == pytest.approx(result["lj"][key], rel=1e-6, abs=1e-9), key
