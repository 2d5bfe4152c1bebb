"""fix nve/disk: velocity Verlet of 2D disks (inertia m R^2/2) with the planar constraint, in
one pass.  Its trajectory is compared with LAMMPS's own `fix nve/sphere disc` + `fix enforce2d`
(an independent implementation of the same scheme), and with the closed form of velocity
Verlet under a constant force; out-of-plane forces must not move a disk.
"""
import numpy as np
import pytest

from colliding_scenes import DT, DUMP, KN, cohesive_run
from lammps_runner import HEAD_2D, requires_lammps, run_lammps
from final_states import final_state

pytestmark = requires_lammps

LAMMPS_INTEGRATOR = "fix int all nve/sphere disc\nfix 2d all enforce2d\n"
FUSED_INTEGRATOR = "fix int all nve/disk\n"


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("cell", [
    "",
    "fix baro all pr/baro aniso 0.01\n",    # nve/disk folds the cell's remap and kinetic sums
    "variable p equal ramp(0.01,0.02)\nfix baro all pr/baro aniso v_p\n",    # it does not
], ids=["fixed", "pr/baro folded", "pr/baro ramp"])
def test_trajectory_is_that_of_nve_sphere_disc_with_enforce2d(tmp_path, colliding_packing, nprocs,
                                                              cell):
    """Same operations in the same order as LAMMPS's two fixes: the same positions, velocities
    and spins after 3000 steps of a cohesive, frictional, rolling packing (to 1e-12, and in
    practice bit for bit), on 1 and 2 ranks, in a fixed cell and under fix pr/baro, whose remap
    and kinetic sums nve/disk takes into its own passes when the stress is a number (and leaves
    to the fix under a ramp, which may read the positions)."""
    states = {}
    for name, integrator in (("lammps", LAMMPS_INTEGRATOR), ("fused", FUSED_INTEGRATOR)):
        run = run_lammps(cohesive_run(colliding_packing, integrator, cell), tmp_path / name, nprocs)
        states[name] = final_state(run)
    (box, ref), (_, fused) = states["lammps"], states["fused"]
    assert np.any(ref["omegaz"] != 0.0) and np.any(ref["vx"] != 0.0)
    for k in ("x", "y", "vx", "vy", "omegaz"):
        scale = np.max(np.abs(ref[k]))
        assert np.max(np.abs(fused[k] - ref[k])) <= 1e-12 * scale, k
    for k in ("z", "vz", "omegax", "omegay", "fz", "tqx", "tqy"):
        assert np.all(fused[k] == 0.0), k


@pytest.mark.parametrize("nprocs", [1, 2])
def test_kick_factors_follow_sorting_and_changing_sizes(tmp_path, colliding_packing, nprocs):
    """nve/disk keeps each disk's dt/2m and dt/2I from step to step (kick_factors.h): they must
    follow the disks when LAMMPS sorts them (every 50 steps) or moves them between ranks, and
    change when fix adapt grows every diameter (and with it every mass) every 7 steps, between
    reneighbourings.  The trajectory must stay that of nve/sphere disc + enforce2d, which
    divides afresh at every step; a stale factor would part them at the first change.  The
    cutoffs are reserved for the grown disks (radii <= 0.5 * 1.03)."""
    grow = ("atom_modify sort 50 0.5\n"
            "variable s equal ramp(1.0,1.03)\n"
            "fix grow all adapt 7 atom diameter/disc v_s scale yes\n")
    states = {}
    for name, integrator in (("lammps", LAMMPS_INTEGRATOR), ("fused", FUSED_INTEGRATOR)):
        script = cohesive_run(colliding_packing, grow + integrator,
                              "fix baro all pr/baro aniso 0.01\n",
                              pair_style="cohesive/disk radius/max 0.52")
        script = script.replace("atom_style sphere\n", "atom_style sphere 1\n")    # radii change
        states[name] = final_state(run_lammps(script, tmp_path / name, nprocs))
    (_, ref), (_, fused) = states["lammps"], states["fused"]
    for k in ("x", "y", "vx", "vy", "omegaz"):
        assert np.array_equal(fused[k], ref[k]), k


def test_constant_force_gives_the_closed_form_of_velocity_verlet(tmp_path):
    """One disk of mass m under a constant force F (fix addforce): velocity Verlet is exact,
    x(t) = x0 + v0 t + F t^2 / (2 m) and v(t) = v0 + F t / m; the force's z component and the
    initial out-of-plane velocity and spin are removed, as enforce2d would."""
    m, fx, fy, fz, steps = 2.0, 0.3, -0.2, 5.0, 1000
    script = HEAD_2D + f"""
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 single 5 5 0
set atom 1 diameter 1.0
set atom 1 mass {m}
velocity all set 0.01 0.02 0
set atom 1 vz 0.5
set atom 1 omega 0.1 0.2 0.3
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 1.0 d0 1e-3
fix push all addforce {fx} {fy} {fz}
fix int all nve/disk
timestep {DT}
run {steps}
""" + DUMP
    _, s = final_state(run_lammps(script, tmp_path))
    t = steps * DT
    assert s["x"][0] == pytest.approx(5 + 0.01 * t + fx * t * t / (2 * m), rel=1e-13)
    assert s["y"][0] == pytest.approx(5 + 0.02 * t + fy * t * t / (2 * m), rel=1e-13)
    assert s["vx"][0] == pytest.approx(0.01 + fx * t / m, rel=1e-13)
    assert s["vy"][0] == pytest.approx(0.02 + fy * t / m, rel=1e-13)
    assert s["omegaz"][0] == 0.3    # no torque: the spin about z is kept
    assert (s["z"][0], s["vz"][0], s["omegax"][0], s["omegay"][0], s["fz"][0]) == (0, 0, 0, 0, 0)


@pytest.mark.parametrize("fix, message", [
    ("fix int all nve/disk disc", "Fix nve/disk takes no arguments, got 'disc'"),
])
def test_bad_input_is_refused_with_its_value(tmp_path, fix, message):
    script = HEAD_2D + f"""
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
{fix}
"""
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0 and message in run.error()


def test_three_dimensions_are_refused(tmp_path):
    script = HEAD_2D.replace("dimension 2", "dimension 3") + """
region box block 0 10 0 10 0 10
create_box 1 box
fix int all nve/disk
"""
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0 and "Fix nve/disk requires 'dimension 2'" in run.error()
