"""A corpus of broken dumps: every program (and the Python reader) must stop with a message
naming the file, the line and the problem, and a non-zero exit code; never crash."""

import json
from pathlib import Path

import numpy as np
import pytest

from cohesive_disk import DumpError, read_states
from analysis_programs import run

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


def test_corpus_lists_every_bad_file():
    listed = {Path(a or c).name for a, c, *_ in CORPUS}
    assert listed == {p.name for p in (DATA / "bad").iterdir()}


def paths(atoms, contacts):
    return (DATA / atoms if atoms else GOOD_ATOMS), (DATA / contacts if contacts else GOOD_CONTACTS)


@pytest.mark.parametrize("program", ["cd-rigidity", "cd-forces", "cd-structure"])
@pytest.mark.parametrize("atoms,contacts,file,line,problem", CORPUS)
def test_programs_reject_bad_input(program, atoms, contacts, file, line, problem):
    a, c = paths(atoms, contacts)
    proc = run(program, "--atoms", a, "--contacts", c, check=False)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    message = proc.stderr.strip()
    assert message.startswith(f"{program}: error: ") and "\n" not in message
    assert f"{file}:{line}: " in message and problem.lower() in message.lower(), message


@pytest.mark.parametrize("atoms,contacts,file,line,problem", CORPUS)
def test_python_reader_rejects_bad_input(atoms, contacts, file, line, problem):
    with pytest.raises(DumpError) as err:
        read_states(paths(atoms, contacts))
    message = str(err.value)
    assert f"{file}:{line}: " in message and problem.lower() in message.lower(), message


@pytest.mark.parametrize("atoms,contacts,file,line,problem", CORPUS)
def test_python_reader_and_programs_give_the_same_message(atoms, contacts, file, line, problem):
    with pytest.raises(DumpError) as err:
        read_states(paths(atoms, contacts))
    a, c = paths(atoms, contacts)
    proc = run("cd-forces", "--atoms", a, "--contacts", c, check=False)
    assert proc.stderr.strip() == f"cd-forces: error: {err.value}"



def test_good_input_is_read():
    (state,) = read_states((GOOD_ATOMS, GOOD_CONTACTS))
    assert state.timestep == 1000 and state.n_disks == 3 and state.n_pairs == 3
    proc = run("cd-forces", "--atoms", GOOD_ATOMS, "--contacts", GOOD_CONTACTS)
    assert '"z": 2.0' in proc.stdout


def test_rows_of_non_interacting_pairs_are_skipped(tmp_path):
    # compute pair/local lists every pair within the cutoff; contact = -1 marks the others
    text = GOOD_CONTACTS.read_text().replace("NUMBER OF ENTRIES\n3", "NUMBER OF ENTRIES\n4")
    text += "3 1 0 0 0 0 0 0.5 -1\n"
    (tmp_path / "s.contacts").write_text(text)
    (state,) = read_states((GOOD_ATOMS, tmp_path / "s.contacts"))
    assert state.n_pairs == 3
    proc = run("cd-forces", "--atoms", GOOD_ATOMS, "--contacts", tmp_path / "s.contacts")
    assert '"n_pairs": 3' in proc.stdout


@pytest.mark.parametrize("args,problem", [
    (["--model", "sticky"], "unknown --model"),
    (["--bogus", "1"], "unknown option --bogus"),
    (["--kn"], "needs a value"),
    (["--kn", "abc"], "not a number"),
    (["--timestep", "5"], "no frame at timestep 5"),
])
def test_bad_options(args, problem):
    proc = run("cd-rigidity", "--atoms", GOOD_ATOMS, "--contacts", GOOD_CONTACTS, *args, check=False)
    assert proc.returncode == 2 and problem in proc.stderr


# Every option is checked when it is read: the message names the option and the value.
BAD_OPTIONS = [
    ("cd-structure", ["--spacing", "0"], "option --spacing must be > 0, got 0"),
    ("cd-structure", ["--spacing", "-1"], "option --spacing must be > 0, got -1"),
    ("cd-structure", ["--spacing", "100"], "option --spacing must be in (0, 0.5], got 100"),
    ("cd-structure", ["--nbins", "0"], "option --nbins must be an integer in [1, 1000000], got 0"),
    ("cd-structure", ["--min-hole-nodes", "0"], "option --min-hole-nodes must be an integer >= 1"),
    ("cd-structure", ["--fit-kmin", "-1"], "option --fit-kmin must be >= 0, got -1"),
    ("cd-structure", ["--fit-kmin", "2", "--fit-kmax", "1"],
     "option --fit-kmax must be > 2, got 1"),
    ("cd-structure", ["--phi", "0.3"], "option --phi is used with --fit-input only"),
    ("cd-forces", ["--tol", "-1"], "option --tol must be >= 0, got -1"),
    ("cd-forces", ["--f0", "-1"], "option --f0 must be >= 0, got -1"),
    ("cd-forces", ["--force-unit", "bogus"],
     "option --force-unit must be one of F0, mean, got 'bogus'"),
    ("cd-forces", ["--bins", "0"], "option --bins must be an integer in [1, 1000000], got 0"),
    ("cd-forces", ["--bins", "2.5"], "option --bins must be an integer, got 2.5"),
    ("cd-forces", ["--f0", "0", "--csv-prefix", "/tmp/x"], "--force-unit F0 needs --f0 > 0, got 0"),
    ("cd-rigidity", ["--kn", "-1"], "option --kn must be > 0, got -1"),
    ("cd-rigidity", ["--kt", "0"], "option --kt must be > 0, got 0"),
    ("cd-rigidity", ["--kr", "0"], "option --kr must be > 0, got 0"),
    ("cd-rigidity", ["--d0", "0"], "option --d0 must be > 0, got 0"),
    ("cd-rigidity", ["--f0", "-1"], "option --f0 must be >= 0, got -1"),
    ("cd-rigidity", ["--svd-limit", "-2"], "option --svd-limit must be an integer >= -1, got -2"),
    ("cd-rigidity", ["--a", "0"], "option --a must be > 0, got 0"),
    ("cd-forces", ["--a", "-1"], "option --a must be > 0, got -1"),
    ("cd-forces", ["--timestep", "-1"], "option --timestep must be an integer >= 0, got -1"),
]


@pytest.mark.parametrize("program,args,problem", BAD_OPTIONS)
def test_options_are_checked_with_their_name_and_value(program, args, problem):
    proc = run(program, "--atoms", GOOD_ATOMS, "--contacts", GOOD_CONTACTS, *args, check=False)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith(f"{program}: error: {problem}"), proc.stderr


@pytest.mark.parametrize("args,problem", [
    (["--phi", "2"], "option --phi must be in (0, 1), got 2"),
    (["--phi", "0"], "option --phi must be in (0, 1), got 0"),
    ([], "--fit-input needs --phi in (0, 1)"),
    (["--phi", "0.3", "--spacing", "0.01"], "option --spacing describes a state"),
])
def test_fit_input_options(tmp_path, args, problem):
    path = tmp_path / "ik.csv"
    path.write_text("k,I\n" + "".join(f"{0.1 * n},{1.0 / n}\n" for n in range(1, 10)))
    proc = run("cd-structure", "--fit-input", path, *args, check=False)
    assert proc.returncode == 2 and proc.stderr.startswith(f"cd-structure: error: {problem}"), \
        proc.stderr


def test_missing_files_and_help():
    proc = run("cd-forces", "--atoms", "/nonexistent.atoms", "--contacts", GOOD_CONTACTS, check=False)
    assert proc.returncode == 2 and "/nonexistent.atoms: cannot open file" in proc.stderr
    proc = run("cd-forces", "--contacts", GOOD_CONTACTS, check=False)
    assert proc.returncode == 2 and "--atoms is required" in proc.stderr
    for program in ("cd-rigidity", "cd-forces", "cd-structure"):
        proc = run(program, "--help")
        assert proc.returncode == 0 and proc.stdout.startswith("usage: " + program)


# The pair law the columns must satisfy: F0 and D0 from the description PREFIX.json when there is
# one, else implied by the rows (dump_reader.h). good.contacts implies F0 = 1, D0 = 0.00025.
LAW_CASES = [
    # (description's coefficients, (line, replaced by), line of the message, words of the problem)
    ({"f0": 1.0, "d0": 1e-3}, None, 12,
     "pair (1, 3): columns N, h contradict N = -F0 (1 - h/D0) of a distant pair: N = -0.2, "
     "h = 0.0002, F0 = 1 (from"),
    ({"f0": 2.0, "d0": 2.5e-4}, None, 10,
     "pair (1, 2): columns N, Ne, Nv contradict N = Ne + Nv - F0 in a contact: N = 0.5, Ne = 1.5, "
     "Nv = 0, F0 = 2 (from"),
    ({}, (11, "2 3 -1.1 -0.1 0.0 0.0 0.0 -1.0e-5 1"), 11, "column Ne = -0.1 < 0 in a contact"),
    ({}, (12, "1 3 0.1 0.0 0.0 0.0 0.0 0.0002 0"), 12,
     "column N = 0.1 of a distant pair is not in [-F0, 0] (F0 = 1 (implied by line 10))"),
]


@pytest.mark.parametrize("coefficients,row,line,problem", LAW_CASES)
def test_columns_must_satisfy_the_pair_law(tmp_path, coefficients, row, line, problem):
    atoms = GOOD_ATOMS.read_text()
    contacts = GOOD_CONTACTS.read_text().splitlines()
    if row is not None:
        contacts[row[0] - 1] = row[1]
    (tmp_path / "s.atoms").write_text(atoms)
    (tmp_path / "s.contacts").write_text("\n".join(contacts) + "\n")
    if coefficients:
        (tmp_path / "s.json").write_text(json.dumps({"coefficients": coefficients}))
    with pytest.raises(DumpError) as err:
        read_states(tmp_path / "s")
    assert f"s.contacts:{line}: " in str(err.value) and problem in str(err.value), err.value
    proc = run("cd-forces", "--atoms", tmp_path / "s.atoms", "--contacts", tmp_path / "s.contacts",
               check=False)
    assert proc.returncode == 2 and proc.stderr.strip() == f"cd-forces: error: {err.value}"


def test_the_implied_pair_law_is_one_per_pair_of_types(tmp_path):
    """Without a description, two pairs of types may have their own F0 (pair_coeff per type
    pair): contacts 1-1 with F0 = 1 and 2-2 with F0 = 2 are read; the same rows within one
    pair of types contradict each other."""
    from analysis_builders import make_state, save
    x = [[1.0, 1.0], [2.0 - 1e-5, 1.0], [5.0, 1.0], [6.0 - 1e-5, 1.0]]
    state = make_state(x, 0.5, [(0, 1, 1), (2, 3, 1)], (10.0, 10.0),
                       forces={"N": [0.5, 0.5], "Ne": [1.5, 2.5]})
    state.types = np.array([1, 1, 2, 2])
    prefix = save(tmp_path, "two", state)
    assert read_states(prefix)[0].n_pairs == 2
    run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts")
    state.types = np.array([1, 1, 1, 1])
    prefix = save(tmp_path, "one", state)
    with pytest.raises(DumpError) as err:
        read_states(prefix)
    assert "one.contacts:11: pair (3, 4): columns N, Ne, Nv contradict N = Ne + Nv - F0 in a " \
           "contact: N = 0.5, Ne = 2.5, Nv = 0, F0 = 1 (implied by line 10)" in str(err.value)
    proc = run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               check=False)
    assert proc.stderr.strip() == f"cd-forces: error: {err.value}"
