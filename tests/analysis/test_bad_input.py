"""A corpus of broken dumps: every program (and the Python reader) must stop with a message
naming the file, the line and the problem, and a non-zero exit code; never crash."""

import json
from pathlib import Path

import numpy as np
import pytest

from cohesive_disk import DumpError, read_states
from analysis_programs import run
from bad_input_corpus import CORPUS, DATA, GOOD_ATOMS, GOOD_CONTACTS, paths


def test_corpus_lists_every_bad_file():
    listed = {Path(a or c).name for a, c, *_ in CORPUS}
    assert listed == {p.name for p in (DATA / "bad").iterdir()}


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
    # a description without the coefficients that differ between the types keeps that
    # (docs/analysis.rst, "Several atom types"); one with its single f0 checks every pair by it
    Path(f"{prefix}.json").write_text(json.dumps({"coefficients": {"mu": 0.5, "zeta": 0.8}}))
    assert read_states(prefix)[0].n_pairs == 2
    run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts")
    Path(f"{prefix}.json").write_text(json.dumps({"coefficients": {"f0": 1}}))
    with pytest.raises(DumpError, match=r"pair \(3, 4\): columns N, Ne, Nv contradict .* F0 = 1 "
                                        r"\(from .*two.json"):
        read_states(prefix)
    proc = run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               check=False)
    assert proc.returncode == 2 and "pair (3, 4)" in proc.stderr and "two.json" in proc.stderr
    Path(f"{prefix}.json").unlink()
    state.types = np.array([1, 1, 1, 1])
    prefix = save(tmp_path, "one", state)
    with pytest.raises(DumpError) as err:
        read_states(prefix)
    assert "one.contacts:11: pair (3, 4): columns N, Ne, Nv contradict N = Ne + Nv - F0 in a " \
           "contact: N = 0.5, Ne = 2.5, Nv = 0, F0 = 1 (implied by line 10)" in str(err.value)
    proc = run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               check=False)
    assert proc.stderr.strip() == f"cd-forces: error: {err.value}"
