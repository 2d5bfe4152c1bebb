"""cohesive_disk.state_change on hand-made states whose answer is known by construction: the
contacts opened, closed and slid between two states, the non-affine displacement field of a
deforming periodic cell, and the reader of in.consolidation's table."""
import numpy as np
import pytest

from cohesive_disk import Box, State
from cohesive_disk.state_change import (TABLE_COLUMNS, contact_changes, nonaffine_displacements,
                                        read_table)

MU = 0.5


def state(pairs, x=None, lo=(0.0, 0.0), hi=(10.0, 10.0), mu=MU):
    """Six disks; pairs: (id1, id2, kind, Ne, T) rows."""
    x = np.zeros((6, 2)) if x is None else x
    rows = np.array(pairs, dtype=float)
    return State(timestep=0, box=Box(np.array(lo), np.array(hi)), ids=np.arange(1, 7),
                 types=np.ones(6, int), x=x, radius=np.full(6, 0.5),
                 pairs=dict(id1=rows[:, 0].astype(int), id2=rows[:, 1].astype(int),
                            contact=rows[:, 2].astype(int), Ne=rows[:, 3], T=rows[:, 4]),
                 description={"coefficients": {"mu": mu}})


BEFORE = state([(1, 2, 1, 0.2, 0.01),          # kept
                (2, 3, 1, 0.2, -MU * 0.2),      # at the Coulomb limit before: slid
                (3, 4, 1, 0.1, 0.0),            # opens
                (5, 6, 1, 0.3, 0.02),           # slides to the limit after
                (1, 4, 0, 0.0, 0.0)])           # a distant attraction, not a contact
AFTER = state([(2, 1, 1, 0.25, 0.02),           # stored the other way round: the same pair
               (2, 3, 1, 0.3, 0.01),
               (5, 6, 1, 0.4, MU * 0.4),
               (4, 1, 1, 0.1, 0.0)])            # the distant pair is now a contact: closed


def test_contacts_opened_closed_slid_and_kept():
    c = contact_changes(BEFORE, AFTER)
    assert c["opened"] == [(3, 4)]
    assert c["closed"] == [(1, 4)]
    assert c["slid"] == [(2, 3), (5, 6)]
    assert c["kept"] == [(1, 2)]
    assert (c["n_opened"], c["n_closed"], c["n_slid"], c["n_kept"]) == (1, 1, 2, 1)
    assert c["changed_fraction"] == pytest.approx(4 / 4)


def test_below_the_coulomb_limit_nothing_slides_and_without_friction_never():
    c = contact_changes(BEFORE, AFTER, mu=10.0)
    assert c["slid"] == [] and c["kept"] == [(1, 2), (2, 3), (5, 6)]
    assert c["changed_fraction"] == pytest.approx(2 / 4)
    assert contact_changes(BEFORE, AFTER, mu=0.0)["slid"] == []


def test_mu_comes_from_the_states_or_must_be_given():
    other = state([(1, 2, 1, 0.2, 0.0)], mu=0.15)
    with pytest.raises(ValueError, match="give mu"):
        contact_changes(BEFORE, other)
    assert contact_changes(BEFORE, other, mu=0.5)["opened"] == [(2, 3), (3, 4), (5, 6)]


def test_nonaffine_field_of_a_compressed_cell_is_what_was_added_to_the_affine_map():
    """Disks carried by a homogeneous compression of the cell (10 x 10 -> 9 x 8, shifted),
    plus a known field u of zero mean and a drift of the whole packing, several of them
    across the cell's edges (wrapped back, as LAMMPS dumps them)."""
    rng = np.random.default_rng(4)
    x0 = rng.uniform(0, 10, (6, 2))
    u = rng.normal(0, 0.3, (6, 2))
    u -= u.mean(axis=0)
    lo1, hi1 = np.array([0.5, 1.0]), np.array([9.5, 9.0])
    x1 = lo1 + x0 / 10.0 * (hi1 - lo1) + u + np.array([2.0, -3.0])
    x1 = lo1 + np.mod(x1 - lo1, hi1 - lo1)
    before = state([(1, 2, 1, 0.1, 0.0)], x=x0)
    # the same disks listed in another order
    order = np.array([3, 0, 5, 1, 4, 2])
    after = state([(1, 2, 1, 0.1, 0.0)], x=x1[order], lo=lo1, hi=hi1)
    after.ids = after.ids[order]
    got, strain = nonaffine_displacements(before, after)
    np.testing.assert_allclose(got, u, atol=1e-12)
    np.testing.assert_allclose(strain, [0.1, 0.2], atol=1e-15)


def test_the_table_of_a_path_is_read_by_column_names(tmp_path):
    path = tmp_path / "path.table"
    path.write_text("# " + " ".join(TABLE_COLUMNS) + "\n"
                    "0.01 0.667 0.4993 2.52 -0.253 1.0089 22600 0.126 1 0\n"
                    "0.1 0.6867 0.4563 2.72 -0.147 1.0139 3034800 11.697 1 1\n")
    t = read_table(path)
    assert list(t) == list(TABLE_COLUMNS)
    np.testing.assert_array_equal(t["pstar"], [0.01, 0.1])
    assert t["steps"].tolist() == [22600, 3034800] and t["settled"].tolist() == [0, 1]
    bad = tmp_path / "bad.table"
    bad.write_text("# pstar phi\n0.01 0.6\n")
    with pytest.raises(ValueError, match="bad.table:1: not an in.consolidation table"):
        read_table(bad)
    bad.write_text("# " + " ".join(TABLE_COLUMNS) + "\n0.01 0.6\n")
    with pytest.raises(ValueError, match="bad.table:2: 2 values"):
        read_table(bad)
