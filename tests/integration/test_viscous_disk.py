"""fix viscous/disk: the drag of `fix langevin 0 0 Tdamp seed omega yes` at zero temperature,
without its random numbers.  Checked against the closed form of velocity Verlet under that drag
for one free disk, and against LAMMPS's own fix langevin (an independent implementation) on a
cohesive packing: the same trajectory bit for bit.
"""
import numpy as np
import pytest

from lammps_runner import HEAD_2D, requires_lammps, run_lammps
from colliding_scenes import DUMP, cohesive_run
from final_states import final_state

pytestmark = requires_lammps

DT, TDAMP, STEPS = 1e-3, 0.05, 200
V0, W0, MASS, DIAMETER = (0.03, -0.02), 0.7, 2.0, 1.2


def free_disk(damping):
    return HEAD_2D + f"""
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 single 5 5 0
set atom 1 diameter {DIAMETER}
set atom 1 mass {MASS}
velocity all set {V0[0]} {V0[1]} 0
set atom 1 omega 0 0 {W0}
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1.0 d0 1e-3
fix int all nve/disk
fix damp all {damping}
timestep {DT}
run {STEPS}
""" + DUMP


def verlet_decay(rate, steps):
    """Velocity Verlet with the drag -rate v evaluated after the first half kick (post_force):
    with a = rate dt / 2, the velocity at the end of step n is (1 - a)^2 (1 - 2a)^(n-1) v0."""
    a = rate * DT / 2
    return (1 - a) ** 2 * (1 - 2 * a) ** (steps - 1)


def test_free_disk_decays_at_the_rates_of_langevins_drag(tmp_path):
    """Velocity at the rate 1/Tdamp, spin at (10/3)(2/5)/(1/2) / Tdamp = (8/3)/Tdamp: langevin's
    rotational drag -(10/3)(2/5) m R^2 omega / Tdamp acting on a disk's inertia m R^2/2."""
    _, s = final_state(run_lammps(free_disk(f"viscous/disk {TDAMP}"), tmp_path))
    translation, spin = verlet_decay(1 / TDAMP, STEPS), verlet_decay(8 / 3 / TDAMP, STEPS)
    assert s["vx"][0] == pytest.approx(V0[0] * translation, rel=1e-12)
    assert s["vy"][0] == pytest.approx(V0[1] * translation, rel=1e-12)
    assert s["omegaz"][0] == pytest.approx(W0 * spin, rel=1e-12)
    # and it is the exponential decay of the continuous drag, ln(v/v0) = -rate t, to within
    # the scheme's error, about rate^2 dt t / 2 on the logarithm
    t = STEPS * DT
    for value, start, rate in ((s["vx"][0], V0[0], 1 / TDAMP), (s["omegaz"][0], W0, 8 / 3 / TDAMP)):
        assert abs(np.log(value / start) + rate * t) < rate ** 2 * DT * t


def test_omega_no_leaves_the_spin_alone(tmp_path):
    _, s = final_state(run_lammps(free_disk(f"viscous/disk {TDAMP} omega no"), tmp_path))
    assert s["omegaz"][0] == W0
    assert s["vx"][0] == pytest.approx(V0[0] * verlet_decay(1 / TDAMP, STEPS), rel=1e-12)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_trajectory_is_that_of_langevin_at_zero_temperature(tmp_path, colliding_packing, nprocs):
    """A cohesive, frictional, rolling packing under fix pr/baro, 3000 steps: positions,
    velocities and spins equal to those under fix langevin 0 0 Tdamp seed omega yes, bit for bit
    (its random terms are zero at T = 0, and the drag is computed in langevin's arithmetic)."""
    cell = "fix baro all pr/baro aniso 0.01\n"
    states = {}
    for name, damping in (("langevin", "langevin 0.0 0.0 0.2 4928459 omega yes"),
                          ("viscous", "viscous/disk 0.2")):
        script = cohesive_run(colliding_packing, "fix int all nve/disk\n",
                              cell + f"fix damp all {damping}\n")
        states[name] = final_state(run_lammps(script, tmp_path / name, nprocs))
    (_, ref), (_, new) = states["langevin"], states["viscous"]
    assert np.any(ref["omegaz"] != 0.0) and np.any(ref["vx"] != 0.0)
    for k in ("x", "y", "vx", "vy", "omegaz"):
        assert np.array_equal(new[k], ref[k]), k


@pytest.mark.parametrize("rate_dt, grows", [(1.98, False), (2.02, True)])
def test_drag_beyond_rate_dt_2_makes_the_velocity_grow_and_is_warned_about(tmp_path, rate_dt,
                                                                           grows):
    """Velocity Verlet multiplies a dragged half-step velocity by 1 - rate dt per step
    (verlet_decay; the end-of-step velocity is that times 1 - rate dt / 2): rate dt = 1.98
    decays it (by 0.98^199 here), 2.02 makes it grow (1.02^199), and only that one is warned
    about, with the rate, the product and the Tdamp that is stable."""
    tdamp = DT / rate_dt
    run = run_lammps(free_disk(f"viscous/disk {tdamp!r} omega no"), tmp_path)
    _, s = final_state(run)
    assert s["vx"][0] == pytest.approx(V0[0] * verlet_decay(1 / tdamp, STEPS), rel=1e-9)
    half_kick = 1 - rate_dt / 2
    assert (abs(s["vx"][0] / half_kick ** 2) > abs(V0[0])) == grows
    warned = "Fix viscous/disk: the drag rate" in run.output
    assert warned == grows
    if grows:
        assert (f"(1/Tdamp) times the timestep 0.001 is {rate_dt:.6g}, not below 2, where "
                "velocity Verlet's update of a dragged velocity, v -> v (1 - rate dt), is "
                "unstable; use Tdamp > 0.0005") in run.output, run.output[-1500:]


def test_spin_drag_is_warned_about_at_its_own_rate(tmp_path):
    """The spins decay at (8/3)/Tdamp: Tdamp = dt (translation 1/dt, stable) is unstable for
    them, warned about with Tdamp > (4/3) dt; Tdamp = 0.05 (the drag tested above) is not."""
    warned = run_lammps(free_disk(f"viscous/disk {DT}"), tmp_path / "fast", check=False).output
    assert "(8/3) for the spins/Tdamp) times the timestep 0.001 is 2.66667" in warned
    assert "use Tdamp > 0.00133333" in warned
    quiet = run_lammps(free_disk(f"viscous/disk {TDAMP}"), tmp_path / "slow").output
    assert "Fix viscous/disk: the drag rate" not in quiet


@pytest.mark.parametrize("args, message", [
    ("", "Illegal fix viscous/disk command: missing argument"),
    ("0", "Fix viscous/disk: damping time Tdamp must be > 0, got 0"),
    ("-1.0", "Fix viscous/disk: damping time Tdamp must be > 0, got -1.0"),
    ("1.0 omega", "Illegal fix viscous/disk omega command: missing argument"),
    ("1.0 omega maybe", "Expected boolean parameter instead of 'maybe'"),
    ("1.0 spin yes", "Fix viscous/disk: unknown keyword 'spin' (expected: omega)"),
])
def test_bad_input_is_refused_with_its_value(tmp_path, args, message):
    script = HEAD_2D + f"""
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
fix damp all viscous/disk {args}
"""
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0 and message in run.error(), run.error()


def test_three_dimensions_are_refused(tmp_path):
    script = HEAD_2D.replace("dimension 2", "dimension 3") + """
region box block 0 10 0 10 0 10
create_box 1 box
fix damp all viscous/disk 1.0
"""
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0 and "Fix viscous/disk requires 'dimension 2'" in run.error()
