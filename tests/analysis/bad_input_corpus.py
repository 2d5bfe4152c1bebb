"""The bad-input corpus (tests/analysis/data/bad), shared by the tests of every program."""

from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
GOOD_ATOMS, GOOD_CONTACTS = DATA / "good.atoms", DATA / "good.contacts"

# (atoms, contacts, file named in the message, line, words of the problem): the one list of bad
# files that the programs and the Python reader must reject alike.
CORPUS = [
    ("bad/truncated.atoms", None, "truncated.atoms", 11, "truncated"),
    ("bad/malformed.atoms", None, "malformed.atoms", 11, "cannot read column 'x'"),
    ("bad/nan.atoms", None, "nan.atoms", 12, "NaN"),
    ("bad/missing_column.atoms", None, "missing_column.atoms", 9, "missing column 'radius'"),
    ("bad/empty_state.atoms", None, "empty_state.atoms", 1, "empty state"),
    ("bad/empty_file.atoms", None, "empty_file.atoms", 1, "no timestep"),
    ("bad/bad_header.atoms", None, "bad_header.atoms", 3, "NUMBER OF ATOMS"),
    ("bad/zero_radius.atoms", None, "zero_radius.atoms", 11, "radius must be > 0, got 0"),
    ("bad/negative_radius.atoms", None, "negative_radius.atoms", 11,
     "radius must be > 0, got -0.5"),
    ("bad/duplicate_id.atoms", None, "duplicate_id.atoms", 12, "atom id 2 appears twice"),
    ("bad/non_integer_id.atoms", None, "non_integer_id.atoms", 11, "id is not an integer ('2.5')"),
    ("bad/non_integer_type.atoms", None, "non_integer_type.atoms", 11, "type is not an integer"),
    ("bad/zero_box.atoms", None, "zero_box.atoms", 7, "box has zero or negative length"),
    ("bad/inverted_box.atoms", None, "inverted_box.atoms", 6, "box has zero or negative length"),
    ("bad/triclinic.atoms", None, "triclinic.atoms", 5, "triclinic boxes are not supported"),
    ("bad/non_integer_timestep.atoms", None, "non_integer_timestep.atoms", 2,
     "timestep must be an integer, got '1000.5'"),
    ("bad/duplicate_column.atoms", None, "duplicate_column.atoms", 9, "column 'x' appears twice"),
    # atoms and contacts of different states (item 7 of issue 10)
    ("bad/shuffled_positions.atoms", None, "good.contacts", 10,
     "pair (1, 2): h = -1.5e-05 but |r_ij| - R_i - R_j = 0.0002"),
    ("bad/other_box.atoms", None, "good.contacts", 5,
     "box [0, 20] x [0, 20] differs from the box [0, 15.17] x [0, 15.17]"),
    (None, "bad/wrong_gap.contacts", "wrong_gap.contacts", 12, "h = 0.0004 but"),
    (None, "bad/unknown_id.contacts", "unknown_id.contacts", 11, "id2 = 7 is not an atom id"),
    (None, "bad/non_integer_pair_id.contacts", "non_integer_pair_id.contacts", 11,
     "id2 = 3.5 is not an atom id"),
    (None, "bad/self_pair.contacts", "self_pair.contacts", 11,
     "pair (2, 2) of an atom with itself"),
    (None, "bad/duplicate_pair.contacts", "duplicate_pair.contacts", 12,
     "pair (2, 1) listed twice"),
    (None, "bad/contact_flag_2.contacts", "contact_flag_2.contacts", 11,
     "contact flag must be 1, 0 or -1, got 2"),
    (None, "bad/contact_flag_half.contacts", "contact_flag_half.contacts", 11,
     "contact flag must be 1, 0 or -1, got 0.5"),
    (None, "bad/mismatched_timestep.contacts", "good.atoms", 1, "timestep 1000"),
    (None, "bad/duplicate_timestep.contacts", "duplicate_timestep.contacts", 13,
     "timestep 1000 appears twice"),
    (None, "bad/too_few_rows.contacts", "too_few_rows.contacts", 13,
     "table has 3 rows, header says 4"),
    (None, "bad/missing_column.contacts", "missing_column.contacts", 9, "missing column 'contact'"),
    (None, "bad/short_row.contacts", "short_row.contacts", 12, "expected 9"),
    (None, "bad/truncated.contacts", "truncated.contacts", 12, "truncated"),
    (None, "bad/inf.contacts", "inf.contacts", 10, "not finite"),
    # cut inside the last value (a full disk): still parses, but a dump ends with a newline
    ("bad/no_final_newline.atoms", None, "no_final_newline.atoms", 12,
     "does not end with a newline: it was cut"),
    (None, "bad/no_final_newline.contacts", "no_final_newline.contacts", 12,
     "does not end with a newline: it was cut"),
    # `Ne N` for `N Ne`: the columns contradict N = Ne + Nv - F0 (issue 33)
    (None, "bad/relabelled_header.contacts", "relabelled_header.contacts", 10,
     "pair (1, 2): columns N, Ne, Nv imply F0 = Ne + Nv - N = -1 < 0"),
]


def paths(atoms, contacts):
    return (DATA / atoms if atoms else GOOD_ATOMS), (DATA / contacts if contacts else GOOD_CONTACTS)
