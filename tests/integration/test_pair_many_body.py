"""Many-disk checks of cohesive/disk: conservation laws, an independent numpy evaluation of the
law, and trajectories that must not depend on ranks, newton, atom order or restarts."""
import math

import numpy as np
import pytest

from cohesive_disk import PairKind
from cohesive_disk.istate import make_istate, write_data
from final_states import DUMP_FINAL, assert_same_state, final_state
from lammps_runner import HEAD_2D, read_dump, requires_lammps, run_lammps


pytestmark = requires_lammps

KN, F0, D0 = 1.0e4, 1.0, 1.0e-3
FULL = f"kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0} kr {1e-4 * KN} mur 0.05"


def gas(path, n=200, phi=0.4, v0=0.5, seed=3, reverse=False):
    """A cohesive granular gas: I-state positions with random velocities and spins."""
    pos, diam, side = make_istate(n, phi, seed)
    rng = np.random.default_rng(seed + 100)
    vel = rng.normal(0.0, v0 / math.sqrt(2), (n, 2))
    mass = diam ** 2
    vel -= (mass[:, None] * vel).sum(axis=0) / mass.sum()  # zero total momentum
    if reverse:
        pos, diam, vel = pos[::-1].copy(), diam[::-1].copy(), vel[::-1].copy()
    write_data(path, pos, diam, side, velocities=vel)
    return str(path)


def scene(data, coeffs, extra=""):
    return HEAD_2D + f"""{extra}
read_data {data}
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * {coeffs}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 2e-4
"""


def test_energy_is_conserved_without_dissipation(tmp_path):
    """zeta = 0 and mu = 0: elastic contacts and the attraction potential conserve energy over
    thousands of collisions; the relative drift stays below 1e-5."""
    data = gas(tmp_path / "gas.data", v0=0.1)
    script = scene(data, f"kn {KN} kt {KN} zeta 0 mu 0 f0 {F0} d0 {D0}") + """
timestep 5e-5
thermo_style custom step ke pe etotal
thermo_modify norm no format float %.15g
thermo 1000
run 40000
"""
    th = run_lammps(script, tmp_path).thermo()
    drift = np.max(np.abs(th["TotEng"] - th["TotEng"][0])) / th["KinEng"][0]
    assert drift < 1e-5
    assert np.ptp(th["PotEng"]) > 1e-3 * th["KinEng"][0]  # contacts did happen


def test_linear_momentum_is_conserved_with_every_feature(tmp_path):
    data = gas(tmp_path / "gas.data")
    script = scene(data, FULL) + """
variable px atom mass*vx
variable py atom mass*vy
compute p all reduce sum v_px v_py
thermo_style custom step c_p[1] c_p[2] pe
thermo_modify norm no format float %.17g
thermo 500
run 5000
"""
    th = run_lammps(script, tmp_path).thermo()
    assert np.max(np.abs(th["c_p[1]"])) < 1e-12 and np.max(np.abs(th["c_p[2]"])) < 1e-12


def numpy_law(atoms, pairs, side, coeffs):
    """The interaction law written again from the paper, in numpy, for the pairs LAMMPS lists."""
    index = {int(t): k for k, t in enumerate(atoms["id"])}
    i = np.array([index[int(t)] for t in pairs["id1"]])
    j = np.array([index[int(t)] for t in pairs["id2"]])
    d = np.stack([atoms["x"][j] - atoms["x"][i], atoms["y"][j] - atoms["y"][i]], axis=1)
    d -= side * np.round(d / side)
    r = np.linalg.norm(d, axis=1)
    n = d / r[:, None]
    t = np.stack([-n[:, 1], n[:, 0]], axis=1)
    h = r - atoms["radius"][i] - atoms["radius"][j]
    mi, mj = atoms["mass"][i], atoms["mass"][j]
    dv = np.stack([atoms["vx"][j] - atoms["vx"][i], atoms["vy"][j] - atoms["vy"][i]], axis=1)
    contact = h < 0
    ne = np.where(contact, -coeffs["kn"] * h, 0.0)
    eta = coeffs["zeta"] * np.sqrt(4 * coeffs["kn"] * mi * mj / (mi + mj))
    nv = np.where(contact, -eta * np.einsum("ij,ij->i", n, dv), 0.0)
    attraction = -coeffs["f0"] * (1 - h / coeffs["d0"])
    normal = np.where(contact, ne + nv - coeffs["f0"], np.where(h <= coeffs["d0"], attraction, 0))
    return i, j, n, t, h, ne, nv, normal


def test_forces_and_torques_agree_with_an_independent_numpy_evaluation(tmp_path):
    """After an aggregating run (history built up), LAMMPS's per-pair values and per-disk forces
    and torques are recomputed in numpy from positions, velocities and the dumped elastic
    tangential force and rolling moment; every pair within reach must be listed."""
    data = gas(tmp_path / "gas.data")
    script = scene(data, FULL) + """
run 4000
compute ids all property/local patom1 patom2
compute pf all pair/local p1 p2 p3 p4 p5 p6 p7
compute tq all property/atom tqz
dump a all custom 1 atoms.dump id x y vx vy radius mass fx fy c_tq
dump_modify a format float %.17g
dump c all local 1 pairs.dump c_ids[1] c_ids[2] c_pf[*]
dump_modify c colname 1 id1 colname 2 id2 colname 3 N colname 4 Ne colname 5 Nv &
            colname 6 T colname 7 Gr colname 8 h colname 9 contact format float %.17g
run 0
"""
    run = run_lammps(script, tmp_path)
    _, box, atoms = read_dump(run.path("atoms.dump"))[0]
    _, _, pairs = read_dump(run.path("pairs.dump"))[0]
    side = box[0, 1] - box[0, 0]
    coeffs = dict(kn=KN, zeta=0.8, f0=F0, d0=D0)
    i, j, n, t, h, ne, nv, normal = numpy_law(atoms, pairs, side, coeffs)

    live = pairs["contact"] != PairKind.NONE
    assert np.sum(pairs["contact"] == PairKind.CONTACT) > 50
    assert np.sum(pairs["contact"] == PairKind.DISTANT) > 0
    assert np.allclose(pairs["h"], h, rtol=0, atol=1e-12)
    assert np.array_equal(pairs["contact"][live],
                          np.where(h[live] < 0, PairKind.CONTACT, PairKind.DISTANT))
    assert np.allclose(pairs["Ne"], ne, rtol=1e-9, atol=1e-12)
    assert np.allclose(pairs["Nv"], nv, rtol=1e-9, atol=1e-12)
    assert np.allclose(pairs["N"][live], normal[live], rtol=1e-9, atol=1e-12)
    # the Coulomb and rolling conditions on the elastic repulsion alone
    assert np.all(np.abs(pairs["T"]) <= 0.5 * pairs["Ne"] * (1 + 1e-12))
    assert np.all(np.abs(pairs["Gr"]) <= 0.05 * pairs["Ne"] * (1 + 1e-12))
    assert np.any(np.abs(pairs["T"]) > 1e-3)

    # every pair within reach is listed (independent all-pairs search)
    x = np.stack([atoms["x"], atoms["y"]], axis=1)
    within = 0
    for a in range(len(x)):
        d = x[a + 1:] - x[a]
        d -= side * np.round(d / side)
        gap = np.linalg.norm(d, axis=1) - atoms["radius"][a] - atoms["radius"][a + 1:]
        within += np.sum(gap <= D0 * (1 - 1e-9))
    assert np.sum(live) == within

    # per-disk sums: F_ij = N n + T t on j, its opposite on i; moments -T R + Gr on j,
    # -T R_i - Gr on i (eq. (gamma))
    force = np.zeros((len(x), 2))
    torque = np.zeros(len(x))
    fij = (pairs["N"] * live)[:, None] * n + pairs["T"][:, None] * t
    np.add.at(force, j, fij)
    np.add.at(force, i, -fij)
    np.add.at(torque, j, -pairs["T"] * atoms["radius"][j] + pairs["Gr"])
    np.add.at(torque, i, -pairs["T"] * atoms["radius"][i] - pairs["Gr"])
    assert np.allclose(force[:, 0], atoms["fx"], rtol=1e-9, atol=1e-10)
    assert np.allclose(force[:, 1], atoms["fy"], rtol=1e-9, atol=1e-10)
    assert np.allclose(torque, atoms["c_tq"], rtol=1e-9, atol=1e-10)


def run_final(tmp_path, data, extra_head="", nprocs=1, steps=2000, coeffs=FULL):
    script = scene(data, coeffs, extra_head) + f"run {steps}\n" + DUMP_FINAL
    return final_state(run_lammps(script, tmp_path, nprocs=nprocs))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    path = tmp_path_factory.mktemp("reference")
    data = gas(path / "gas.data")
    return data, run_final(path, data)


def test_two_ranks_give_the_same_trajectory(tmp_path, reference):
    data, ref = reference
    assert_same_state(run_final(tmp_path, data, nprocs=2), ref, rtol=1e-10)


def test_newton_off_gives_the_same_trajectory(tmp_path, reference):
    data, ref = reference
    assert_same_state(run_final(tmp_path, data, "newton off", nprocs=2), ref, rtol=1e-10)


def test_atom_order_does_not_matter(tmp_path, reference):
    """The same gas with its atoms listed in reverse order: every pair is stored the other way
    round, so the law must be symmetric under the exchange i <-> j."""
    _, ref = reference
    data = gas(tmp_path / "reversed.data", reverse=True)
    box, state = run_final(tmp_path, data)
    n = len(state["id"])
    # reversed file: atom k of the reference is atom n+1-k here
    order = np.argsort(n + 1 - state["id"])
    flipped = {k: v[order] for k, v in state.items()}
    assert_same_state((box, flipped), ref, rtol=1e-10)


def test_atom_sorting_does_not_change_the_trajectory(tmp_path, reference):
    """Sorting atoms every step renumbers them and rebuilds the lists with the history carried
    over (the flip of a stored pair itself is tested in test_pair_friction.py)."""
    data, ref = reference
    box, state = run_final(tmp_path, data, "atom_modify sort 1 0.7")
    assert_same_state((box, state), ref, rtol=1e-10)


UNDAMPED = FULL.replace("zeta 0.8", "zeta 0")


def continuation(restart, steps=1000):
    """The gas scene read back from `restart` and run on for `steps` steps, its final state
    dumped (the pair style and its coefficients come from the file)."""
    return HEAD_2D.replace("newton on\n", "") + f"""
read_restart {restart}
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 2e-4
run {steps}
""" + DUMP_FINAL


@pytest.mark.parametrize("coeffs, rtol", [(UNDAMPED, 1e-10), (FULL, 1e-5)])
def test_restart_continues_the_trajectory(tmp_path, coeffs, rtol):
    """Friction and rolling history come back from the restart file.  Without damping the
    continuation follows the trajectory to rounding; with damping it is not quite: the
    restarted run evaluates its first forces with full-step velocities where the uninterrupted
    run used half-step ones."""
    data = gas(tmp_path / "gas.data")
    ref = run_final(tmp_path / "ref", data, coeffs=coeffs)
    first = scene(data, coeffs) + "run 1000\nrun 0 post no\nwrite_restart half.restart\n"
    run_lammps(first, tmp_path / "a")
    continued = final_state(run_lammps(continuation(tmp_path / "a" / "half.restart"), tmp_path / "b"))
    assert_same_state(continued, ref, rtol=rtol)


DUMP_STEP = ("write_dump all custom step.dump id x y vx vy omegaz modify sort id "
             "format float %.17g\n")


@pytest.fixture(scope="module")
def gas_400(tmp_path_factory):
    """400 disks, undamped, 2000 steps: the state where the last list build is 134 steps old
    and disks 156 and 273 touch across the periodic boundary in y, with history."""
    path = tmp_path_factory.mktemp("gas400")
    return gas(path / "gas.data", n=400)


def test_write_restart_long_after_a_list_build_stops_instead_of_misplacing_history(tmp_path,
                                                                                 gas_400):
    """LAMMPS's write_restart remaps the atoms and rebuilds the ghosts, then fix NEIGH_HISTORY
    packs the history from the list built 134 steps before: the ghost partner of a contact
    across the periodic boundary is then another atom, and that pair's springs are lost (it
    was measured: 2.8e-3 in v of disks 156 and 273 on the first step, in the file and in the
    run that wrote it).  The pair style stops, naming the remedy."""
    run = run_lammps(scene(gas_400, UNDAMPED) + "run 2000\nwrite_restart x.restart\n", tmp_path,
                     check=False)
    assert run.returncode != 0
    assert ("write_restart 134 steps after the last neighbor list build would hand the contact "
            "history of pairs across periodic boundaries or ranks to the wrong partners"
            in run.output), run.error()
    assert "do 'run 0 post no' right before write_restart" in run.output


def test_restart_after_run_0_continues_bit_for_bit(tmp_path, gas_400):
    """With the remedy, the first 100 steps after read_restart are those of the uninterrupted
    run to the last bit (later the neighbor order of the rebuilt lists shows in the rounding:
    4e-14 in x after 2000 steps)."""
    ref = final_state(run_lammps(scene(gas_400, UNDAMPED) + "run 2100\n" + DUMP_STEP,
                                 tmp_path / "ref"), "step.dump")
    run_lammps(scene(gas_400, UNDAMPED) + "run 2000\nrun 0 post no\nwrite_restart x.restart\n",
               tmp_path / "a")
    script = continuation(tmp_path / "a" / "x.restart", steps=100).replace(DUMP_FINAL, DUMP_STEP)
    _, state = final_state(run_lammps(script, tmp_path / "b"), "step.dump")
    for k in ("x", "y", "vx", "vy", "omegaz"):
        assert np.array_equal(state[k], ref[1][k]), k


# a compute with a neighbor list of its own, used and deleted between two runs: LAMMPS then
# re-creates the lists (empty until the next build)
LIST_CHANGE = ("compute pl all pair/local p1\ndump d all local 1 pl.dump c_pl\nrun 0 post no\n"
               "undump d\nuncompute pl\n")


def test_write_restart_after_a_change_of_lists_stops_instead_of_losing_the_history(tmp_path):
    """fix NEIGH_HISTORY packs the history for write_restart from the pair's list; after the
    lists were re-created that list is empty and the file, and the run after it, would get
    every spring as zero.  LAMMPS 4 Feb 2025 does so silently (checked: the trajectory after
    such a write_restart differs from the uninterrupted one); the pair style stops instead.
    So it does when a restart file is written again before any run: the history read from the
    first file sits in the per-atom arrays, and the list it would be packed from is empty."""
    data = gas(tmp_path / "gas.data")
    script = scene(data, UNDAMPED) + "run 1000\n" + LIST_CHANGE + "write_restart mid.restart\n"
    run = run_lammps(script, tmp_path / "a", check=False)
    assert run.returncode != 0
    assert "write_restart would write the contact history as zeros" in run.output, run.error()
    assert "run 0 post no" in run.error()

    run_lammps(scene(data, UNDAMPED) + "run 1000\nrun 0 post no\nwrite_restart good.restart\n",
               tmp_path / "b")
    again = HEAD_2D.replace("newton on\n", "") + f"""
read_restart {tmp_path / 'b' / 'good.restart'}
neighbor 0.2 bin
write_restart copy.restart
"""
    run = run_lammps(again, tmp_path / "c", check=False)
    assert run.returncode != 0
    assert "no run since read_restart" in run.output, run.error()


def test_run_0_before_write_restart_keeps_the_history_across_a_change_of_lists(tmp_path, reference):
    """The remedy the error names (examples/method2/write_stage_restart.lmp uses it): run 0
    rebuilds the lists, and both the file and the continuing run carry the history."""
    data = gas(tmp_path / "gas.data")
    ref = run_final(tmp_path / "ref", data, coeffs=UNDAMPED)
    script = (scene(data, UNDAMPED) + "run 1000\n" + LIST_CHANGE
              + "run 0 post no\nwrite_restart mid.restart\nrun 1000\n" + DUMP_FINAL)
    assert_same_state(final_state(run_lammps(script, tmp_path / "a")), ref, rtol=1e-13)
    continued = final_state(run_lammps(continuation(tmp_path / "a" / "mid.restart"), tmp_path / "b"))
    assert_same_state(continued, ref, rtol=1e-10)


def test_write_restart_of_a_scene_without_history_is_not_refused(tmp_path):
    """No run yet, so no history to lose: the guard does not fire on a fresh list."""
    data = gas(tmp_path / "gas.data")
    run_lammps(scene(data, UNDAMPED) + LIST_CHANGE.replace("run 0 post no\n", "")
               + "write_restart fresh.restart\n", tmp_path)


def test_split_damped_run_with_pre_no_continues_exactly(tmp_path, reference):
    """`run 1000` then `run 1000 pre no` keeps the forces of the last step (evaluated with the
    half-step velocities of velocity Verlet) instead of re-evaluating them at setup with the
    full-step ones: the damped trajectory is that of `run 2000` (docs: Restarts)."""
    data, ref = reference
    script = scene(data, FULL) + "run 1000\nrun 1000 pre no\n" + DUMP_FINAL
    assert_same_state(final_state(run_lammps(script, tmp_path)), ref, rtol=1e-13)


TWO_TYPES = {(1, 1): FULL,
             (2, 2): f"kn {2 * KN} kt {KN} zeta 0.5 mu 0.15 f0 0.5 d0 {2 * D0}",
             (1, 2): f"kn {KN} kt {KN} zeta 0.8 mu 0.3 f0 {F0} d0 {D0} kr {1e-4 * KN} mur 0.01"}


def test_hybrid_with_one_instance_per_type_equals_one_style(tmp_path):
    """pair_style hybrid with two cohesive/disk instances, each on its own type pairs (and the
    cross pair on the first), gives the forces and the trajectory of one cohesive/disk with the
    same coefficients per type pair (each instance keeps its own contact history)."""
    data = gas(tmp_path / "gas.data")
    types = "set atom 1*100 type 2\n"
    single = "\n".join(f"pair_coeff {i} {j} {c}" for (i, j), c in TWO_TYPES.items())
    sub = {(1, 1): 1, (2, 2): 2, (1, 2): 1}
    hybrid = "\n".join(f"pair_coeff {i} {j} cohesive/disk {sub[i, j]} {c}"
                       for (i, j), c in TWO_TYPES.items())

    def run(style, coeffs, folder):
        script = HEAD_2D + f"""read_data {data} extra/atom/types 1
{types}neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
pair_style {style}
{coeffs}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 2e-4
run 2000
""" + DUMP_FINAL
        return final_state(run_lammps(script, tmp_path / folder))

    one = run("cohesive/disk", single, "one")
    two = run("hybrid cohesive/disk cohesive/disk", hybrid, "hybrid")
    assert_same_state(two, one, rtol=1e-10)
    assert np.max(np.abs(one[1]["omegaz"])) > 0  # friction and rolling acted


@pytest.mark.parametrize("other", ["same", "unused"])
def test_the_one_law_kernel_and_the_per_type_kernel_give_the_same_trajectory(tmp_path, other):
    """A scene whose type pairs all follow one law runs a kernel that reads no type and keeps
    the coefficients on the stack.  The gas with one type (that kernel) against the same gas
    with a second type: "same", every disk of type 2 for half of them and every type pair with
    the same coefficients (the one-law kernel again, chosen from the coefficients, not from the
    number of types); "unused", no disk of type 2 and other laws for 1-2 and 2-2 (the per-type
    kernel, which looks each pair's law up).  The final states agree to the last digit."""
    data = gas(tmp_path / "gas.data")
    if other == "same":
        types, coeffs = "set atom 1*100 type 2\n", "pair_coeff * * " + FULL
    else:
        # other laws of the same range: the same cutoffs, bins and neighbour order
        types = ""
        coeffs = (f"pair_coeff 1 1 {FULL}\npair_coeff 2 2 {FULL.replace('mu 0.5', 'mu 0.3')}\n"
                  f"pair_coeff 1 2 {FULL.replace('zeta 0.8', 'zeta 0.5')}")
    script = HEAD_2D + f"""read_data {data} extra/atom/types 1
{types}neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
{coeffs}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 2e-4
run 2000
""" + DUMP_FINAL
    two = run_lammps(script, tmp_path / "two")
    one = run_lammps(scene(data, FULL) + "run 2000\n" + DUMP_FINAL, tmp_path / "one")
    with open(one.path("final.dump")) as a, open(two.path("final.dump")) as b:
        assert a.read() == b.read()
    _, state = final_state(one)
    assert np.max(np.abs(state["omegaz"])) > 0  # friction and rolling acted
