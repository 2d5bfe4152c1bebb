"""The hot loops (the pair kernel, fix nve/disk's passes) are built twice, for any x86-64 and for
AVX2, and the processor's features choose one at run time (src/cohesive_disk_hot.h).  The two
must compute the same numbers: the same trajectory, forces, torques, energies and pressures bit
for bit, whichever runs.  COHESIVE_DISK_PORTABLE=1 makes a run take the portable code."""
import subprocess

import numpy as np
import pytest

import lammps_runner
from lammps_runner import HEAD_2D, PLUGIN, requires_lammps, run_lammps
from colliding_scenes import FULL
from final_states import final_state

pytestmark = requires_lammps

DUMP = ("write_dump all custom final.dump id x y vx vy omegaz fx fy tqz "
        "modify sort id format float %.17g\n")
SCENES = {
    # every feature, energy and virial tallied at the thermo steps, the cell folded into
    # nve/disk's passes
    "full, pr/baro": f"""
pair_style cohesive/disk
pair_coeff * * {FULL}
fix int all nve/disk
fix baro all pr/baro aniso 0.01
""",
    # newton off, three laws (so the per-type kernel), rolling resistance in one, a fixed cell
    "newton off, two laws": f"""
newton off on
set type 1*2 type/fraction 2 0.5 7
pair_style cohesive/disk
pair_coeff 1 1 {FULL}
pair_coeff 1 2 kn 1e4 kt 1e4 zeta 0.5 mu 0.3 f0 0.5 d0 1e-3
pair_coeff 2 2 kn 2e4 kt 2e4 zeta 0.3 mu 0.2 f0 0 d0 0
fix int all nve/disk
""",
}


def avx2_built():
    """Whether the plugin holds the AVX2 build of the kernels (CMake's COHESIVE_DISK_AVX2)."""
    symbols = subprocess.run(["nm", "-C", PLUGIN], capture_output=True, text=True).stdout
    return "eval_avx2" in symbols


def cpu_has_avx2():
    with open("/proc/cpuinfo") as fh:
        return any(line.startswith("flags") and " avx2" in line for line in fh)


def scene(data, body):
    return HEAD_2D + f"""
read_data {data} extra/atom/types 1
neighbor 0.1 bin
neigh_modify every 1 delay 0 check yes
{body}
timestep 4e-4
thermo_style custom step ke pe press pxx pyy pxy
thermo_modify norm no format float %.17g
thermo 250
run 3000
""" + DUMP


@pytest.mark.skipif(not avx2_built() or not cpu_has_avx2(),
                    reason="no AVX2 build of the kernels, or a processor without AVX2")
@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("name", list(SCENES))
def test_avx2_and_portable_code_give_the_same_run(tmp_path, colliding_packing, monkeypatch,  # noqa: F811
                                                 name, nprocs):
    script = scene(colliding_packing, SCENES[name])
    avx2 = run_lammps(script, tmp_path / "avx2", nprocs)
    monkeypatch.setitem(lammps_runner.ENV, "COHESIVE_DISK_PORTABLE", "1")
    portable = run_lammps(script, tmp_path / "portable", nprocs)
    # each run says which code it took: the test compares two different builds of the loops
    assert "Pair cohesive/disk: AVX2 kernels" in avx2.output
    assert "Fix nve/disk: AVX2 passes" in avx2.output
    assert "Pair cohesive/disk: portable kernels" in portable.output
    assert "Fix nve/disk: portable passes" in portable.output
    thermo_avx2, thermo_portable = avx2.thermo(), portable.thermo()
    assert len(thermo_avx2["Step"]) == 13
    for column, values in thermo_avx2.items():
        assert np.array_equal(values, thermo_portable[column]), column
    (_, a), (_, p) = final_state(avx2), final_state(portable)
    assert np.any(a["omegaz"] != 0.0) and np.any(a["tqz"] != 0.0)
    for k in ("x", "y", "vx", "vy", "omegaz", "fx", "fy", "tqz"):
        assert np.array_equal(a[k], p[k]), k


@pytest.mark.skipif(not avx2_built() or not cpu_has_avx2(),
                    reason="no AVX2 build of the kernels, or a processor without AVX2")
def test_portable_set_to_0_keeps_the_avx2_code(tmp_path, colliding_packing, monkeypatch):  # noqa: F811
    monkeypatch.setitem(lammps_runner.ENV, "COHESIVE_DISK_PORTABLE", "0")
    run = run_lammps(scene(colliding_packing, SCENES["full, pr/baro"]).replace("run 3000", "run 10"),
                     tmp_path)
    assert "Pair cohesive/disk: AVX2 kernels" in run.output
    assert "Fix nve/disk: AVX2 passes" in run.output
