"""The Python package: reading, writing and comparing states; aggregates, PairKind, logs."""

import numpy as np
import pytest

from analysis_builders import make_state, save
from cohesive_disk import assert_states_close, compare_states, read_state, read_states, write_state


def two_disks(shift=0.0, n=0.5):
    return make_state([[0.2 + shift, 5.0], [9.3 + shift, 5.0]], 0.5, [(0, 1, 1)], (10.0, 10.0),
                      timestep=7, forces={"N": [n], "Ne": [n + 1], "T": [0.1], "Gr": [0.01]})


def test_write_read_round_trip(tmp_path):
    state = two_disks()
    prefix = save(tmp_path, "rt", state)
    back = read_state(prefix)
    assert back.timestep == 7 and back.n_disks == 2 and back.n_pairs == 1
    assert np.array_equal(back.x, state.x) and np.array_equal(back.pairs["N"], state.pairs["N"])
    assert compare_states(state, back).ok
    # the pair crosses the periodic boundary: |r_ij| = 0.9
    assert np.linalg.norm(back.branch_vectors()[0]) == pytest.approx(0.9)
    assert back.solid_fraction() == pytest.approx(2 * np.pi * 0.25 / 100)


def test_positions_are_compared_modulo_the_cell(tmp_path):
    a, b = two_disks(), two_disks()
    b.x[0, 0] += 10.0  # the same disk, one periodic image away
    assert compare_states(a, b, pos_tol=1e-12).ok
    b.x[1, 1] += 1e-6
    report = compare_states(a, b, pos_tol=1e-8)
    assert not report.ok and "id 2 by 1e-06" in report.message
    assert report.max_position_difference == pytest.approx(1e-6)


def test_reversed_pair_is_the_same_pair():
    a, b = two_disks(), two_disks()
    b.pairs["id1"], b.pairs["id2"] = b.pairs["id2"].copy(), b.pairs["id1"].copy()
    b.pairs["Gr"] = -b.pairs["Gr"]
    assert compare_states(a, b).ok


def test_force_and_contact_set_differences_are_reported():
    a, b = two_disks(), two_disks(n=0.5 + 1e-3)
    report = compare_states(a, b, force_tol=1e-6)
    assert not report.ok and "differ in N" in report.message and "differ in Ne" in report.message
    assert compare_states(a, b, force_tol=1e-2).ok
    c = make_state(a.x, 0.5, [], (10.0, 10.0), timestep=7)
    report = compare_states(a, c)
    assert report.pairs_only_in_a == [(1, 2)] and "contact sets differ" in report.message
    with pytest.raises(AssertionError, match="contact sets differ"):
        assert_states_close(a, c)


def test_multi_state_files(tmp_path):
    states = [two_disks(), two_disks(shift=0.1)]
    states[1].timestep = 8
    write_state(tmp_path / "m", states)
    assert [s.timestep for s in read_states(tmp_path / "m")] == [7, 8]
    assert read_state(tmp_path / "m", timestep=7).x[0, 0] == pytest.approx(0.2)
    with pytest.raises(KeyError):
        read_state(tmp_path / "m", timestep=9)


def test_net_forces_sum_the_pair_forces_across_the_periodic_boundary():
    """Three disks in a row, the last pair across the boundary: disk 1 (middle) is pushed by
    both neighbours and balanced; the outer disks carry one normal and one tangential force."""
    x = [[0.5, 5.0], [1.45, 5.0], [9.55, 5.0]]  # 3 touches 1 through the x boundary (L = 10)
    state = make_state(x, 0.5, [(0, 1, 1), (2, 0, 1)], box=(10.0, 10.0),
                       forces={"N": [2.0, 2.0], "T": [0.0, 0.5]})
    net = state.net_forces()
    # pair (0, 1): n = +x, repulsion 2 pushes 1 to +x and 0 to -x
    # pair (2, 0): n = +x (minimum image), N = 2 pushes 0 to +x, T = 0.5 along t = +y on 0
    np.testing.assert_allclose(net[0], [0.0, 0.5], atol=1e-12)
    np.testing.assert_allclose(net[1], [2.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(net[2], [-2.0, -0.5], atol=1e-12)
    np.testing.assert_allclose(net.sum(axis=0), [0.0, 0.0], atol=1e-12)


def test_aggregates_are_the_components_of_the_interacting_pairs_through_the_boundary(tmp_path):
    """Six disks: a chain 0-1 (contact) and 1-2 (distant attraction) across the x boundary,
    a contact 3-4, and disk 5 alone: three aggregates (counted by hand).  The reader drops the
    pair 2-5 dumped as not interacting (PairKind.NONE), so it joins nothing."""
    from cohesive_disk import PairKind
    from cohesive_disk.aggregates import aggregate_labels, count_aggregates
    x = [[9.6, 5.0], [0.55, 5.0], [1.5505, 5.0], [5.0, 2.0], [5.95, 2.0], [2.6, 5.0]]
    kinds = [(0, 1, PairKind.CONTACT), (1, 2, PairKind.DISTANT), (3, 4, PairKind.CONTACT),
             (2, 5, PairKind.NONE)]
    prefix = save(tmp_path, "agg", make_state(x, 0.5, kinds, box=(10.0, 10.0)))
    state = read_state(prefix)
    assert state.n_pairs == 3
    assert count_aggregates(state) == 3
    assert aggregate_labels(state).tolist() == [0, 0, 0, 1, 1, 2]


def test_pair_kinds_are_the_codes_of_the_cpp_enum():
    """PairKind is the dump's `contact` column: the values of the C++ enum class."""
    import pathlib
    import re
    from cohesive_disk import PairKind
    header = pathlib.Path(__file__).resolve().parents[2] / "src/PAIR_COHESIVE_DISK/contact_kernel.h"
    enum = re.search(r"enum class PairKind : int \{(.*?)\}", header.read_text()).group(1)
    values = {name.strip(): int(v) for name, v in (e.split("=") for e in enum.split(","))}
    assert values == {k.name.lower(): k.value for k in PairKind}


def test_equilibrium_lines_and_thermo_tables_of_a_log():
    from cohesive_disk import log
    text = """LAMMPS (4 Feb 2025)
   Step          Time           v_phi
         0   0              0.26
       100   0.5            0.27
WARNING: something (src/x.cpp:1)
       200   1.0            0.28
Loop time of 0.1 on 1 procs for 200 steps with 60 atoms
EQUILIBRIUM P0 200 1.0 0.28 2.9 6.7e-05 1e-06 2e-06 4.8e-09 1 0
EQUILIBRIUM AGGREGATE 100 0.5 0.27 2.5 0.0385 1e-3 0 1.4e-3 0 1 6 2
   Step          Time           v_phi
       200   1.0            0.28
Loop time of 0.1 on 1 procs for 0 steps with 60 atoms
ERROR: Pair cohesive/disk: kn must be > 0, got -1 (src/pair.cpp:10)
"""
    eq = log.equilibrium_lines(text)
    assert eq["P0"] == dict(step=200, time=1.0, phi=0.28, z=2.9,
                            criteria=[6.7e-05, 1e-06, 2e-06, 4.8e-09], eq=True, settled=False,
                            aggregates=None, isolated=None, stage_steps=None,
                            wall_s=None)
    assert eq["AGGREGATE"]["aggregates"] == 6 and not eq["AGGREGATE"]["eq"]
    assert eq["AGGREGATE"]["isolated"] == 2
    first, second = log.thermo_tables(text)
    assert first["Step"].tolist() == [0, 100, 200] and first["v_phi"].tolist() == [0.26, 0.27, 0.28]
    assert second["Time"].tolist() == [1.0]
    assert log.error_line(text) == "ERROR: Pair cohesive/disk: kn must be > 0, got -1 (src/pair.cpp:10)"
    # a method-2 run stopped after a capped aggregation: its STOP line (no ERROR in the log)
    stop = "STOP: the aggregation stage reached its cap (agg_max_steps 10) with 3 aggregates"
    assert log.error_line("print 'STOP: ...'\n" + stop + "\nTotal wall time: 0:00:01\n") == stop
    assert log.error_line("Total wall time: 0:00:01\n") is None
    assert log.cell_rate_lines("CELLRATE P001 0.0123 0.05\nCELLRATE P0 1e-06 2e-06\n") == {
        "P001": dict(axis=0.0123, area=0.05), "P0": dict(axis=1e-06, area=2e-06)}


def test_timer_breakdowns_of_a_log_give_each_run_its_sections():
    from cohesive_disk import log
    text = """Loop time of 0.0012 on 2 procs for 0 steps with 60 atoms

Loop time of 2.5 on 2 procs for 1000 steps with 1400 atoms

Performance: 1.2 tau/day
99.0% CPU use with 2 MPI tasks x 1 OpenMP threads

MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 0.9        | 1.0        | 1.1        |   1.0 | 40.00
Neigh   | 0.2        | 0.25       | 0.3        |   0.5 | 10.00
Comm    | 0.1        | 0.2        | 0.3        |   0.5 |  8.00
Output  | 0.01       | 0.01       | 0.01       |   0.0 |  0.40
Modify  | 0.9        | 1.0        | 1.1        |   2.0 | 40.00
Other   |            | 0.04       |            |       |  1.60

Nlocal:            700 ave         710 max         690 min
"""
    first, second = log.timer_breakdowns(text)
    assert first == dict(loop=0.0012, procs=2, steps=0, atoms=60, sections={})
    assert (second["loop"], second["procs"], second["steps"], second["atoms"]) == (2.5, 2, 1000, 1400)
    assert second["sections"] == {"Pair": 1.0, "Neigh": 0.25, "Comm": 0.2, "Output": 0.01,
                                  "Modify": 1.0, "Other": 0.04}


def test_read_frames_reads_custom_and_local_dumps_by_column(tmp_path):
    from cohesive_disk import read_frames
    prefix = save(tmp_path, "f", two_disks())
    atoms, = read_frames(f"{prefix}.atoms")
    pairs, = read_frames(f"{prefix}.contacts")
    assert atoms.timestep == 7 and atoms.columns["x"].tolist() == [0.2, 9.3]
    assert atoms.bounds.shape == (3, 2) and atoms.box.lengths.tolist() == [10.0, 10.0]
    assert pairs.columns["N"].tolist() == [0.5] and pairs.columns["contact"].tolist() == [1.0]


def test_read_frames_gives_ids_types_and_pair_ends_as_integers(tmp_path):
    from cohesive_disk import DumpError, read_frames
    prefix = save(tmp_path, "f", two_disks())
    atoms, = read_frames(f"{prefix}.atoms")
    pairs, = read_frames(f"{prefix}.contacts")
    for column in (atoms.columns["id"], atoms.columns["type"], pairs.columns["id1"],
                   pairs.columns["id2"], pairs.columns["contact"]):
        assert column.dtype == np.int64
    assert atoms.columns["id"].tolist() == [1, 2] and atoms.columns["x"].dtype == float
    text = open(f"{prefix}.atoms").read().splitlines()
    text[-1] = "2.5" + text[-1][1:]
    (tmp_path / "bad.atoms").write_text("\n".join(text) + "\n")
    with pytest.raises(DumpError, match=r"bad\.atoms:11: column 'id' is not an integer \('2\.5'\)"):
        read_frames(tmp_path / "bad.atoms")


def test_repr_of_a_state_is_one_line():
    state = two_disks()
    assert repr(state) == ("State(timestep=7, 2 disks, 1 pairs (1 contacts, 0 distant), box "
                           f"[0, 10] x [0, 10], phi={state.solid_fraction():.4g}, "
                           "no description)")
