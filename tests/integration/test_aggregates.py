"""compute cohesive/aggregates: the exact number of aggregates (connected components of the
interacting pairs, gap below the pair style's interaction range), against configurations whose
answer is known by construction and against an independent count made here from the dumped
positions; 1, 2 and 4 ranks."""
import math

import numpy as np
import pytest

from lammps_runner import HEAD_2D, requires_lammps, run_lammps

pytestmark = requires_lammps

D0 = 0.1


def three_disks(f0=1.0, group="id 1:3"):
    """Disk 1 (diameter 1) at the origin; disk 2 (diameter 0.3) at a gap 0.2 > D0 from it, its
    centre 0.85 away: within a cluster/atom cutoff of 1.09 (in.method2 used largest
    diameter + D0 = 1.1), but no force;
    disk 3 (diameter 1) at a gap 0.05 < D0 from disk 1 (attracted when f0 > 0).  (The pair
    cutoff, which bounds cluster/atom's, is 1 without cohesion.)"""
    return HEAD_2D + f"""region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0.85 0 0 units box
create_atoms 1 single -1.05 0 0 units box
set atom 1*3 diameter 1.0
set atom 2 diameter 0.3
set type 1 density/disc 1.0
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0 mu 0 f0 {f0} d0 {D0}
neighbor 0.3 bin
group chosen {group}
compute agg chosen cohesive/aggregates
compute cluster all cluster/atom {1.09 if f0 > 0 else 0.99}
variable label atom c_agg
variable root atom c_cluster==id
compute clusters all reduce sum v_root
thermo_style custom step c_agg c_clusters
run 0
print "COUNT $(c_agg) $(c_clusters)"
print "VECTOR $(c_agg[1]) $(c_agg[2]) $(c_agg[3])"
print "LABELS $(v_label[1]) $(v_label[2]) $(v_label[3])"
"""


@pytest.mark.parametrize("nprocs", [1, 2])
def test_a_disk_within_the_cluster_cutoff_but_beyond_d0_is_its_own_aggregate(tmp_path, nprocs):
    """cluster/atom with cutoff largest diameter + D0 (in.method2's old lower bound) sees one
    aggregate; the exact count is 2: {1, 3} (gap 0.05 < D0) and {2} (gap 0.2 > D0), labelled by
    their smallest atom ID."""
    run = run_lammps(three_disks(), tmp_path, nprocs=nprocs)
    assert run.printed("COUNT")[0].tolist() == [2.0, 1.0]
    assert run.printed("LABELS")[0].tolist() == [1.0, 2.0, 1.0]
    # the vector: aggregates, those of two disks or more, isolated disks
    assert run.printed("VECTOR")[0].tolist() == [2.0, 1.0, 1.0]


def test_without_cohesion_only_overlaps_join(tmp_path):
    """f0 = 0: the interaction range is 0 (a contact is an overlap), so disk 3 at a gap 0.05
    is alone too: three aggregates."""
    run = run_lammps(three_disks(f0=0.0), tmp_path)
    assert run.printed("COUNT")[0][0] == 3.0
    assert run.printed("LABELS")[0].tolist() == [1.0, 2.0, 3.0]
    assert run.printed("VECTOR")[0].tolist() == [3.0, 0.0, 3.0]


def test_disks_outside_the_group_join_nothing(tmp_path):
    """Disk 1 out of the group: disks 2 and 3 are two aggregates, and disk 1's label is 0."""
    run = run_lammps(three_disks(group="id 2 3"), tmp_path)
    assert run.printed("COUNT")[0][0] == 2.0
    assert run.printed("LABELS")[0].tolist() == [0.0, 2.0, 3.0]
    assert run.printed("VECTOR")[0].tolist() == [2.0, 0.0, 2.0]


@pytest.mark.parametrize("nprocs", [1, 2])
def test_a_chain_across_the_periodic_boundary_is_one_aggregate(tmp_path, nprocs):
    """A row of 20 touching disks (spacing 0.999, diameter 1) that closes on itself through the
    periodic boundary, created out of order so that the smallest ID is in the middle: one
    aggregate labelled by that ID; the row broken by one gap wider than D0 stays one
    aggregate (a line, not a ring), broken twice it is two."""
    spacing = 0.999
    order = list(range(10, 20)) + list(range(10))
    atoms = "\n".join(f"create_atoms 1 single {(k + 0.5) * spacing:.6f} 0 0 units box"
                      for k in order)
    script = HEAD_2D + f"""region box block 0 {20 * spacing} -5 5 -0.5 0.5
create_box 1 box
{atoms}
set type 1 diameter 1.0
set type 1 density/disc 1.0
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0 mu 0 f0 1 d0 {D0}
neighbor 0.3 bin
compute agg all cohesive/aggregates
compute lab all reduce max c_agg
compute low all reduce min c_agg
thermo_style custom step c_agg
run 0
print "RING $(c_agg) $(c_low) $(c_lab)"
displace_atoms all move 0 0 0
set atom 5 x $(0.999*(10+4+0.5)+0.2)
run 0
print "ONECUT $(c_agg)"
set atom 15 x $(0.999*(0+4+0.5)+0.2)
run 0
print "TWOCUTS $(c_agg)"
"""
    run = run_lammps(script, tmp_path, nprocs=nprocs)
    # atom 1 is the disk at k = 10 (the first created); every label is 1
    assert run.printed("RING")[0].tolist() == [1.0, 1.0, 1.0]
    assert run.printed("ONECUT")[0][0] == 1.0
    assert run.printed("TWOCUTS")[0][0] == 2.0
    # the thermo row of the last run 0 is labelled anew (not the count printed before the cut,
    # on the same step)
    assert run.thermo()["c_agg"].tolist() == [2.0]


def independent_labels(ids, x, y, radius, box, d0):
    """Smallest-ID labels of the components of the pairs at gap < d0 (minimum image), by plain
    breadth-first search over a dense distance matrix."""
    dx = x[:, None] - x[None, :]
    dy = y[:, None] - y[None, :]
    dx -= box[0] * np.round(dx / box[0])
    dy -= box[1] * np.round(dy / box[1])
    joined = np.hypot(dx, dy) < radius[:, None] + radius[None, :] + d0
    labels = np.zeros(len(ids))
    for start in np.argsort(ids):
        if labels[start]:
            continue
        members, frontier = {start}, [start]
        while frontier:
            k = frontier.pop()
            for m in np.nonzero(joined[k])[0]:
                if m not in members:
                    members.add(m)
                    frontier.append(m)
        labels[list(members)] = ids[start]
    return labels


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_random_bidisperse_disks_match_an_independent_count(tmp_path, nprocs):
    """400 disks of diameters 1 and 0.5 at random in a 24 x 24 periodic cell, D0 = 0.1: the
    count and every label agree with the components found here from the dumped positions
    (a breadth-first search on the minimum-image gaps), on 1, 2 and 4 ranks."""
    side = 24.0
    script = HEAD_2D + f"""region box block 0 {side} 0 {side} -0.5 0.5
create_box 2 box
create_atoms 1 random 200 4821 NULL
create_atoms 2 random 200 9133 NULL
set type 1 diameter 1.0
set type 2 diameter 0.5
set group all density/disc 1.0
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0 mu 0 f0 1 d0 {D0}
neighbor 0.3 bin
compute agg all cohesive/aggregates
dump d all custom 1 atoms.dump id radius x y c_agg
dump_modify d sort id format float %.17g
thermo_style custom step c_agg
run 0
print "COUNT $(c_agg) $(c_agg[2]) $(c_agg[3])"
"""
    run = run_lammps(script, tmp_path, nprocs=nprocs)
    count, multi, isolated = run.printed("COUNT")[0]
    rows = np.loadtxt(run.path("atoms.dump"), skiprows=9)
    ids, radius, x, y, label = rows.T
    expected = independent_labels(ids, x, y, radius, (side, side), D0)
    assert np.array_equal(label, expected)
    assert count == len(np.unique(expected))
    sizes = np.unique(expected, return_counts=True)[1]
    assert (multi, isolated) == (np.sum(sizes > 1), np.sum(sizes == 1))
    assert 20 < count < 380 and 10 < isolated < count - 10    # a real test


def test_the_count_between_runs_after_write_restart(tmp_path):
    """compute cluster/atom crashed when evaluated between runs after write_restart (LAMMPS
    4 Feb 2025); this compute gives its count there."""
    script = three_disks().replace('print "COUNT $(c_agg) $(c_clusters)"',
                                   'write_restart x.restart\nprint "AFTER $(c_agg)"')
    assert run_lammps(script, tmp_path).printed("AFTER")[0][0] == 2.0


@pytest.mark.parametrize("command, message", [
    ("compute agg all cohesive/aggregates 1.1", "unexpected argument '1.1' (it takes none)"),
    ("pair_style none\ncompute agg all cohesive/aggregates", "needs a pair style"),
])
def test_bad_input_is_a_clear_error(tmp_path, command, message):
    script = three_disks().replace("compute agg chosen cohesive/aggregates", command)
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0 and message in run.error()



def method2_three_disks(tmp_path, agg_rattlers):
    """in.method2's aggregation (stop_after AGGREGATE, cap 3000 steps) of two disks in balanced
    adhesive contact (overlap F0/K_N) and a third one at rest far from them, in a fixed cell:
    (exit status, log text)."""
    import os
    import subprocess

    from cohesive_disk import istate
    from lammps_runner import ENV, ROOT
    pos = np.array([[3.0, 3.0], [4.0 - 1e-5, 3.0], [7.0, 7.0]])
    istate.write_data(str(tmp_path / "three.data"), pos, np.ones(3), 10.0,
                      velocities=np.zeros((3, 2)))
    command = [ENV["LMP"], "-in", os.path.join(ROOT, "examples", "method2", "in.method2"),
               "-log", "log.lammps", "-screen", "none", "-var", "data", "three.data",
               "-var", "out", "three", "-var", "kappa", "1e5", "-var", "agg_max_steps", "3000",
               "-var", "stop_unaggregated", "1", "-var", "stop_after", "AGGREGATE",
               "-var", "agg_rattlers", agg_rattlers]
    proc = subprocess.run(command, cwd=tmp_path, env=ENV, capture_output=True, text=True,
                          timeout=120)
    return proc.returncode, open(tmp_path / "log.lammps").read()


@pytest.mark.parametrize("agg_rattlers, returncode, aggregates", [
    ("include", 3, 2), ("exclude", 0, 1)])
def test_in_method2_leaves_isolated_disks_out_only_when_asked(tmp_path, agg_rattlers, returncode,
                                                               aggregates):
    """With agg_rattlers include (the default) the aggregation of method2_three_disks reaches
    its cap with two aggregates and in.method2 stops (exit 3); with exclude the isolated disk is
    a rattler, the stage ends at its first check as one aggregate, and its EQUILIBRIUM line
    counts the isolated disk apart."""
    from cohesive_disk import log
    status, text = method2_three_disks(tmp_path, agg_rattlers)
    assert status == returncode, log.error_line(text)
    line = log.equilibrium_lines(text)["AGGREGATE"]
    assert line["aggregates"] == aggregates and line["isolated"] == 1
    assert line["step"] == (3000 if agg_rattlers == "include" else 1000)


def test_in_method2_names_a_bad_agg_rattlers(tmp_path):
    status, text = method2_three_disks(tmp_path, "some")
    assert status == 2
    assert "-var agg_rattlers some: agg_rattlers takes include or exclude" in text
