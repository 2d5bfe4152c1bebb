"""A written state resumed with its contact history (issue 31): python3 -m cohesive_disk.state_data
writes its disks and cell as a data file, fix cohesive/contacts sets its tangential and rolling
springs back from PREFIX.contacts (T = -K_T s_t, Gr = -K_r s_r), and the resumed run has the
forces of the run that wrote it and continues it as a restart file does.

The scene: 200 cohesive disks with friction and rolling resistance (conftest's colliding
packing) compressed under P = 2 F0/a for 5000 steps, then 300 steps in a fixed cell (no cell
rate in the relative velocities of the state): about 270 contacts, every one with T != 0 and
Gr != 0, about 50 at their Coulomb bound and 20 at their rolling bound.  Each LAMMPS run takes
under a second."""
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from cohesive_disk import read_frames, read_state
from lammps_runner import ENV, HEAD_2D, LMP, ROOT, requires_lammps, run_lammps

pytestmark = requires_lammps

EXAMPLES = os.path.join(ROOT, "examples")
MU, MUR = 0.5, 0.05
LAW = f"kn 1e4 kt 1e4 zeta 0.8 mu {MU} f0 1.0 d0 1e-3"
ROLLING = f"kr 1.0 mur {MUR}"
# the coefficient variables write_state.lmp records in PREFIX.json
COEFFICIENTS = f"""variable root getenv COHESIVE_DISK_ROOT
variable kn equal 1e4
variable kt equal 1e4
variable zeta equal 0.8
variable mu equal {MU}
variable f0 equal 1.0
variable d0 equal 1e-3
variable kr equal 1.0
variable mur equal {MUR}
"""
DYNAMICS = """neighbor 0.1 bin
fix int all nve/disk
timestep 4e-4
"""


def head(newton):
    return HEAD_2D.replace("newton on", f"newton {newton}") + COEFFICIENTS


def scene(newton, data, law=f"{LAW} {ROLLING}"):
    return head(newton) + f"""read_data {data}
pair_style cohesive/disk
pair_coeff * * {law}
""" + DYNAMICS


WRITE = """fix baro all pr/baro iso 2.0
run 5000
unfix baro
run 300
variable state string first
include ${root}/examples/common/write_state.lmp
variable restart_file string first.restart
include ${root}/examples/method2/write_stage_restart.lmp
"""


def resume(newton, state="first", contacts=None, law=f"{LAW} {ROLLING}", fix=True):
    """The state's data file read, the pair style set, the fix on the state's contacts."""
    contacts = contacts or f"{state}.contacts"
    fixline = f"fix cdReadContacts all cohesive/contacts {contacts}\n" if fix else ""
    return scene(newton, f"{state}.data", law) + fixline


def state_data(folder, prefix="first", data=None):
    proc = subprocess.run([sys.executable, "-m", "cohesive_disk.state_data", prefix,
                           data or prefix + ".data"], cwd=folder, env=ENV, capture_output=True,
                          text=True)
    assert proc.returncode == 0, proc.stderr
    return proc


_written = {}


def written(tmp_path_factory, packing, nprocs, newton):
    """The first state (first.atoms/.contacts/.json, first.restart, first.data), written on
    `nprocs` ranks with `newton`: the resumed run is compared on the same decomposition."""
    key = (nprocs, newton)
    if key not in _written:
        folder = tmp_path_factory.mktemp(f"written_{nprocs}_{newton}")
        run_lammps(scene(newton, packing) + WRITE, folder, nprocs=nprocs)
        state_data(folder)
        _written[key] = folder
    return _written[key]


@pytest.fixture
def first(tmp_path_factory, colliding_packing):
    return written(tmp_path_factory, colliding_packing, 1, "on")


def pair_rows(state):
    """{(smaller id, larger id): (N, T, Gr seen from the smaller id)} of the contacts."""
    p = state.pairs
    rows = {}
    for k in np.nonzero(p["contact"] == 1)[0]:
        i, j = int(p["id1"][k]), int(p["id2"][k])
        sign = 1.0 if i < j else -1.0       # Gr changes sign with the order, T does not
        rows[(min(i, j), max(i, j))] = (p["N"][k], p["T"][k], sign * p["Gr"][k])
    return rows


def assert_close(got, want, what, rtol=1e-10):
    """Each value within rtol of the first state's, or of the column's largest value for the
    values near zero (the net force of a disk in balance)."""
    got, want = np.asarray(got), np.asarray(want)
    np.testing.assert_allclose(got, want, rtol=rtol, atol=rtol * np.max(np.abs(want)),
                               err_msg=what)


def assert_same_forces(a, b):
    ra, rb = pair_rows(a), pair_rows(b)
    assert set(ra) == set(rb)
    keys = sorted(ra)
    for k, name in enumerate(("N", "T", "Gr")):
        assert_close([rb[p][k] for p in keys], [ra[p][k] for p in keys], name)
    assert np.array_equal(a.ids, b.ids)
    assert_close(b.f[:, 0], a.f[:, 0], "fx")
    assert_close(b.f[:, 1], a.f[:, 1], "fy")
    assert_close(b.omega, a.omega, "omegaz")
    # read_data's masses from the density column: the state's (exact here, 1e-12 asked)
    np.testing.assert_allclose(b.mass, a.mass, rtol=1e-12, atol=0)


def test_the_scene_has_springs_at_and_below_their_bounds(first):
    s = read_state(os.path.join(first, "first"))
    c = s.pairs["contact"] == 1
    T, Gr, Ne = s.pairs["T"][c], s.pairs["Gr"][c], s.pairs["Ne"][c]
    assert c.sum() > 200
    assert np.count_nonzero(T) == c.sum() and np.count_nonzero(Gr) == c.sum()
    at_coulomb = np.abs(T) >= MU * Ne * (1 - 1e-12)
    assert 10 < at_coulomb.sum() < c.sum() - 10       # measured: 54 of 272
    assert (np.abs(Gr) >= MUR * Ne * (1 - 1e-12)).sum() > 5     # measured: 21


@pytest.mark.parametrize("nprocs, newton", [(1, "on"), (2, "on"), (2, "off")])
def test_a_resumed_state_has_the_forces_of_the_run_that_wrote_it(tmp_path_factory,
                                                                 colliding_packing, nprocs,
                                                                 newton):
    """Every contact's N, T, Gr and every disk's force and spin to 1e-10 (measured: identical
    but for fx, fy at 2e-12 of the largest with newton off, the sums' order)."""
    folder = written(tmp_path_factory, colliding_packing, nprocs, newton)
    run = run_lammps(resume(newton) + "variable state string second\n"
                     "include ${root}/examples/common/write_state.lmp\n", folder, nprocs=nprocs)
    a, b = read_state(os.path.join(folder, "first")), read_state(os.path.join(folder, "second"))
    contacts = int(np.sum(a.pairs["contact"] == 1))
    assert (f"Fix cohesive/contacts: history of {contacts} contacts from first.contacts "
            f"(timestep {a.timestep} of the file): tangential and rolling parts set"
            in run.output)
    assert_same_forces(a, b)


def edit_contacts(path, edit):
    """Apply edit(row, words, names) to every row of the contacts file (row 0, 1, ...; names:
    its columns)."""
    lines = open(path).read().splitlines()
    header = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ENTRIES"))
    names = lines[header].split()[2:]
    for k in range(header + 1, len(lines)):
        lines[k] = " ".join(edit(k - header - 1, lines[k].split(), names))
    open(path, "w").write("\n".join(lines) + "\n")


def reversed_contacts(path):
    """The same contacts with every row seen from id2 to id1: T unchanged, Gr negated."""
    def reverse(row, w, names):
        i1, i2, gr = names.index("id1"), names.index("id2"), names.index("Gr")
        w[i1], w[i2], w[gr] = w[i2], w[i1], repr(-float(w[gr]))
        return w
    edit_contacts(path, reverse)


def test_pairs_the_file_lists_the_other_way_round_take_the_exchanged_history(first, tmp_path):
    """The list stores each pair opposite to the file: transfer_history()'s signs (tangential
    +1, rolling -1) must give the same forces."""
    for ext in (".atoms", ".contacts", ".json", ".data"):
        shutil.copy(os.path.join(first, "first" + ext), tmp_path / ("first" + ext))
    shutil.copy(tmp_path / "first.contacts", tmp_path / "reversed.contacts")
    reversed_contacts(tmp_path / "reversed.contacts")
    run_lammps(resume("on", contacts="reversed.contacts") + "variable state string second\n"
               "include ${root}/examples/common/write_state.lmp\n", tmp_path)
    assert_same_forces(read_state(tmp_path / "first"), read_state(tmp_path / "second"))


def test_without_the_fix_the_springs_are_lost(first, tmp_path):
    """The negative control: read_data alone starts every spring at zero."""
    for ext in (".data", ".json"):
        shutil.copy(os.path.join(first, "first" + ext), tmp_path / ("first" + ext))
    run_lammps(resume("on", fix=False) + "variable state string second\n"
               "include ${root}/examples/common/write_state.lmp\n", tmp_path)
    a, b = pair_rows(read_state(os.path.join(first, "first"))), pair_rows(
        read_state(tmp_path / "second"))
    T_a = np.array([a[p][1] for p in sorted(a)])
    T_b = np.array([b[p][1] for p in sorted(a)])
    assert np.max(np.abs(T_a)) > 0 and np.all(T_b == 0.0)


RESTART = ("plugin load ${plugin}\nread_restart first.restart\ncomm_modify vel yes\nnewton on\n"
           + DYNAMICS)


K = 2000
FINAL = ("write_dump all custom final.dump id x y vx vy omegaz modify sort id "
         "format float %.17g\n")


def final_positions(folder):
    f = read_frames(os.path.join(folder, "final.dump"))[-1]
    return f.bounds, np.column_stack([f.columns["x"], f.columns["y"]])


def test_the_resumed_state_continues_as_the_restart_file_does(first, tmp_path):
    """K = 2000 steps from the state (data file + fix) and from the restart file written at the
    same step: the largest distance between the two runs' final positions (minimum image),
    measured 6.7e-13 a; without the fix 0.034 a."""
    runs = {}
    for name, script in (
            ("state", resume("on")),
            ("restart", RESTART),
            ("nofix", resume("on", fix=False))):
        folder = tmp_path / name
        folder.mkdir()
        for ext in (".contacts", ".data", ".restart"):
            shutil.copy(os.path.join(first, "first" + ext), folder / ("first" + ext))
        run_lammps(script + f"run {K}\n" + FINAL, folder)
        runs[name] = final_positions(folder)
    bounds, x = runs["restart"]
    side = bounds[:2, 1] - bounds[:2, 0]

    def distance(other):
        d = other - x
        d -= side * np.round(d / side)
        return np.max(np.abs(d))

    assert distance(runs["state"][1]) < 1e-9
    assert distance(runs["nofix"][1]) > 1e-6


def test_later_runs_keep_their_own_history(first, tmp_path):
    """The fix sets the history at the first run only: two runs of 100 steps from the state
    follow two runs of 100 steps from the restart file (a fix that set the file's springs again
    at the second setup would undo 100 steps of sliding; measured 6e-14 a apart)."""
    finals = []
    for name, script in (("state", resume("on")), ("restart", RESTART)):
        folder = tmp_path / name
        folder.mkdir()
        for ext in (".contacts", ".data", ".restart"):
            shutil.copy(os.path.join(first, "first" + ext), folder / ("first" + ext))
        run_lammps(script + "run 100\nrun 100\n" + FINAL, folder)
        finals.append(final_positions(folder)[1])
    assert np.max(np.abs(finals[0] - finals[1])) < 1e-11


# ---- errors: each check of the fix, its message matched


def copy_state(first, folder, exts=(".atoms", ".contacts", ".json", ".data")):
    for ext in exts:
        shutil.copy(os.path.join(first, "first" + ext), os.path.join(folder, "first" + ext))


def move_atom(data, atom, dx):
    """Shift atom `atom` of a data file by dx along x."""
    lines = open(data).read().splitlines()
    start = lines.index("Atoms # sphere") + 2
    for k in range(start, len(lines)):
        w = lines[k].split()
        if not w:
            break
        if int(w[0]) == atom:
            w[4] = repr(float(w[4]) + dx)
            lines[k] = " ".join(w)
    open(data, "w").write("\n".join(lines) + "\n")


def failing(script, folder, nprocs=1):
    run = run_lammps(script + "run 0\n", folder, nprocs=nprocs, check=False)
    assert run.returncode != 0
    return run.output


def test_a_missing_file_is_an_error_naming_it(first, tmp_path):
    copy_state(first, tmp_path, (".data",))
    out = failing(resume("on", contacts="nothing.contacts"), tmp_path)
    assert "ERROR: Fix cohesive/contacts: cannot open contacts file nothing.contacts" in out


def test_a_file_that_is_not_a_contacts_dump_is_an_error_naming_it(first, tmp_path):
    copy_state(first, tmp_path)
    out = failing(resume("on", contacts="first.atoms"), tmp_path)
    step = read_state(tmp_path / "first").timestep
    assert (f"ERROR: Fix cohesive/contacts: the last snapshot of first.atoms (timestep {step}) "
            "has no ITEM: ENTRIES line") in out


def test_the_last_snapshot_of_the_file_is_used(first, tmp_path):
    """A file of two snapshots, the first with every T and Gr doubled: the forces are those of
    the last."""
    copy_state(first, tmp_path)
    text = open(tmp_path / "first.contacts").read()
    shutil.copy(tmp_path / "first.contacts", tmp_path / "doubled.contacts")

    def double(row, w, names):
        for c in ("T", "Gr"):
            w[names.index(c)] = repr(2 * float(w[names.index(c)]))
        return w
    edit_contacts(tmp_path / "doubled.contacts", double)
    with open(tmp_path / "two.contacts", "w") as fh:
        fh.write(open(tmp_path / "doubled.contacts").read() + text)
    run_lammps(resume("on", contacts="two.contacts") + "variable state string second\n"
               "include ${root}/examples/common/write_state.lmp\n", tmp_path)
    assert_same_forces(read_state(tmp_path / "first"), read_state(tmp_path / "second"))


def test_a_missing_column_is_an_error_naming_it(first, tmp_path):
    copy_state(first, tmp_path)
    text = open(tmp_path / "first.contacts").read().replace(" Gr ", " G ")
    open(tmp_path / "first.contacts", "w").write(text)
    out = failing(resume("on"), tmp_path)
    assert "ERROR: Fix cohesive/contacts: first.contacts has no column 'Gr'" in out


def test_an_unknown_atom_id_is_an_error_naming_it(first, tmp_path):
    copy_state(first, tmp_path)
    edit_contacts(tmp_path / "first.contacts",
                  lambda row, w, names: [("9999" if row == 0 and k == names.index("id2")
                                          else v) for k, v in enumerate(w)])
    out = failing(resume("on"), tmp_path)
    assert ("ERROR: Fix cohesive/contacts: first.contacts names atom ID 9999, which does not "
            "exist") in out


def atom_in_contact(first):
    """The id1 of the first contact of the first state."""
    s = read_state(os.path.join(first, "first"))
    return int(s.pairs["id1"][np.nonzero(s.pairs["contact"] == 1)[0][0]])


@pytest.mark.parametrize("nprocs", [1, 2])
def test_an_atom_moved_far_leaves_contacts_out_of_the_neighbor_list(first, tmp_path, nprocs):
    copy_state(first, tmp_path)
    move_atom(tmp_path / "first.data", atom_in_contact(first), 3.0)
    out = failing(resume("on"), tmp_path, nprocs=nprocs)
    assert "contacts of first.contacts are not pairs of the neighbor list on step 0" in out
    assert "(atoms moved since the file was written, or another state's file)" in out
    assert "first missing pair" in out


def test_an_atom_moved_a_little_opens_its_contacts(first, tmp_path):
    """Moved by 0.02 a (less than the skin 0.1, more than any overlap): its pairs are
    listed, those behind it no longer in contact."""
    copy_state(first, tmp_path)
    move_atom(tmp_path / "first.data", atom_in_contact(first), 0.02)
    out = failing(resume("on"), tmp_path)
    assert "is not in contact on step 0: its gap h = " in out, out[-2000:]
    assert "(atoms moved since the file was written, or another state's file)" in out


@pytest.mark.parametrize("law, message", [
    (f"{LAW.replace(f'mu {MU}', 'mu 0')} {ROLLING}",
     "has T = {T} but pair cohesive/disk keeps no tangential history (friction is off: mu 0"),
    (LAW, "has Gr = {Gr} but pair cohesive/disk keeps no rolling history (rolling is off: "
          "mur 0")])
def test_history_off_with_non_zero_springs_is_an_error_naming_it(first, tmp_path, law,
                                                                 message):
    copy_state(first, tmp_path)
    out = failing(resume("on", law=law), tmp_path)
    assert "ERROR: Fix cohesive/contacts: contact " in out
    s = read_state(tmp_path / "first")
    k = int(np.nonzero(s.pairs["contact"] == 1)[0][0])
    head = message.split("{")[0]
    assert head in out and message.split("}")[1] in out, out[-2000:]
    assert f"contact {s.pairs['id1'][k]} {s.pairs['id2'][k]} of first.contacts" in out


def test_another_pair_style_is_an_error_naming_it(first, tmp_path):
    copy_state(first, tmp_path, (".data", ".contacts"))
    script = head("on") + ("read_data first.data\npair_style zero 1.0\npair_coeff * *\n"
                           "fix cdReadContacts all cohesive/contacts first.contacts\n")
    out = failing(script, tmp_path)
    assert "ERROR: Fix cohesive/contacts requires pair style cohesive/disk, not zero" in out


# ---- the documented commands: state_data from an empty folder, in.consolidation -var state


def test_state_data_from_an_empty_folder_as_a_user_would(tmp_path, colliding_packing):
    """A user's session: LAMMPS writes a state, the README's command writes its data file,
    read_state.lmp resumes it with its springs (T of the first contact unchanged)."""
    shutil.copy(colliding_packing, tmp_path / "is.data")
    run_lammps(scene("on", "is.data") + WRITE.replace("first.restart", "unused.restart"),
               tmp_path)
    proc = subprocess.run(["/usr/bin/python3", "-m", "cohesive_disk.state_data", "first",
                           "first.data"], cwd=tmp_path, env=ENV, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "(the last of the files, default)" in proc.stdout
    assert "fix cohesive/contacts first.contacts" in proc.stdout
    run_lammps(head("on") + "variable state string first\n"
               "include ${root}/examples/common/read_state.lmp\n"
               f"pair_style cohesive/disk\npair_coeff * * {LAW} {ROLLING}\n" + DYNAMICS
               + "variable state string second\n"
               "include ${root}/examples/common/write_state.lmp\n", tmp_path)
    assert_same_forces(read_state(tmp_path / "first"), read_state(tmp_path / "second"))


def test_read_state_without_its_data_file_is_an_error_naming_the_command(tmp_path):
    run = run_lammps(head("on") + "variable state string out/none\n"
                     "include ${root}/examples/common/read_state.lmp\n", tmp_path, check=False)
    assert ("ERROR: out/none.data: no such file (make it with: python3 -m "
            "cohesive_disk.state_data out/none out/none.data)") in run.output


FAST = dict(max_steps=200000, settle_damping=1.0, settle_steps=100000, ramp_time=2)


def lammps(folder, script, **variables):
    cmd = [LMP, "-in", os.path.join(EXAMPLES, script), "-log", "log.lammps", "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    return subprocess.run(cmd, cwd=folder, env=ENV, capture_output=True, text=True, timeout=600)


def first_stage(folder, out):
    with open(os.path.join(folder, out + ".table")) as fh:
        return fh.read().splitlines()[1].split()


def test_consolidation_from_a_state_is_the_path_from_its_restart_file(tmp_path):
    """in.method1 (N = 100, the consolidation example test's scene) writes m1 and m1.restart at
    the same step; the path's first stage (P* 0.01 held to the criterion) from -var state m1
    has the restart-started stage's table row to the printed digits but the wall time
    (measured: Phi 0.6987229276, 4600 steps, both)."""
    from cohesive_disk.istate import make_istate, write_data
    pos, diam, side = make_istate(100, 0.36, 1)
    write_data(tmp_path / "is.data", pos, diam, side)
    assert lammps(tmp_path, "method1/in.method1", data="is.data", out="m1", mur=0,
                  **FAST).returncode == 0
    state_data(tmp_path, "m1")
    rows = {}
    for start, value in (("restart", "m1.restart"), ("state", "m1")):
        proc = lammps(tmp_path, "consolidation/in.consolidation", out=start, path="0.01", mur=0,
                      **{start: value}, **FAST)
        assert proc.returncode == 0, proc.stdout[-3000:]
        rows[start] = first_stage(tmp_path, start)
    wall = 7    # pstar phi e z sxy_over_p lx_over_ly steps wall_s eq settled
    assert rows["state"][:wall] + rows["state"][wall + 1:] == \
        rows["restart"][:wall] + rows["restart"][wall + 1:]
    assert rows["state"][-2] == "1"


@pytest.mark.parametrize("variables, message", [
    ({}, "ERROR: in.consolidation starts from -var restart FILE"),
    ({"restart": "a.restart", "state": "a"},
     "ERROR: -var restart a.restart -var state a: give one of them, not both")])
def test_consolidation_takes_exactly_one_start(tmp_path, variables, message):
    proc = lammps(tmp_path, "consolidation/in.consolidation", **variables)
    assert proc.returncode == 2
    assert message in open(tmp_path / "log.lammps").read()
