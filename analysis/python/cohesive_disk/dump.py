"""Reading and writing LAMMPS text dumps (several timesteps per file allowed): the one Python
reader of the format.  read_frames() reads any custom or local text dump as Frames (columns by
name); read_state() / read_states() make States of a pair PREFIX.atoms, PREFIX.contacts.

The reader checks what the C++ reader (analysis/lib/dump_reader.cpp) checks, with the same
messages: the two programs must accept and reject the same files (tests/analysis/data/bad).
"""

import json
import math
import os
from dataclasses import dataclass

import numpy as np

from .state import PAIR_COLUMNS, Box, PairKind, State

ATOM_COLUMNS_REQUIRED = ("id", "x", "y", "radius")
# The two files must describe the same state: the same box (within BOX_TOLERANCE of its
# lengths) and, for every pair, the dumped gap h within GAP_TOLERANCE (R_i + R_j) of
# |r_ij| - R_i - R_j from the positions (minimum image). As in dump_reader.h.
GAP_TOLERANCE = 1e-6
BOX_TOLERANCE = 1e-9
# The columns must satisfy the pair law (within FORCE_TOLERANCE of the row's largest force):
# N = Ne + Nv - F0 with Ne >= 0 in contact, N = -F0 (1 - h/D0) at a distance, F0 and D0 from the
# description PREFIX.json or implied by the rows (one pair law per pair of types). As in
# dump_reader.h, which explains the rule.
FORCE_TOLERANCE = 1e-6


class DumpError(ValueError):
    """A malformed dump: the message names the file, the line and the problem."""

    def __init__(self, path, line, problem):
        super().__init__(f"{path}:{line}: {problem}")


def _format(v):
    """A value as read, in the shortest form that round-trips (as the C++ reader prints it)."""
    for digits in range(6, 17):
        text = f"{v:.{digits}g}"
        if float(text) == v:
            return text
    return f"{v:.17g}"


def _is_integer(v, limit=9.0e15):
    return v == math.floor(v) and abs(v) <= limit


def _frames(path, table_item):
    count_item = "NUMBER OF ATOMS" if table_item == "ATOMS" else "NUMBER OF ENTRIES"
    with open(path) as f:
        text = f.read()
    lines = text.splitlines()
    if text and not text.endswith("\n"):
        raise DumpError(path, len(lines), "the file does not end with a newline: it was cut "
                                          "(truncated, a full disk?) inside its last line")
    pos = 0
    frames = []

    def take(what):
        nonlocal pos
        if pos >= len(lines):
            raise DumpError(path, pos, f"file ends early (truncated?): expected {what}")
        pos += 1
        return lines[pos - 1]

    def item(line, name):
        if not line.startswith("ITEM: " + name):
            raise DumpError(path, pos, f"expected 'ITEM: {name}', found '{line[:60]}'")
        return line[len("ITEM: " + name):]

    def number(word, what):
        try:
            v = float(word)
        except ValueError:
            raise DumpError(path, pos, f"cannot read {what} from '{word}'") from None
        if math.isnan(v):
            raise DumpError(path, pos, f"{what} is NaN")
        if not math.isfinite(v):
            raise DumpError(path, pos, f"{what} is not finite ('{word}')")
        return v

    def integer(line, what):
        words = line.split()
        if len(words) != 1:
            raise DumpError(path, pos, f"{what} line must hold one integer")
        v = number(words[0], what)
        if not _is_integer(v):
            raise DumpError(path, pos, f"{what} must be an integer, got '{words[0]}'")
        return int(v)

    while pos < len(lines):
        if not lines[pos].strip():
            pos += 1
            continue
        if lines[pos].startswith(("ITEM: UNITS", "ITEM: TIME")) and \
                not lines[pos].startswith("ITEM: TIMESTEP"):
            pos += 1
            take("value")
            continue
        first = pos + 1
        item(take("ITEM: TIMESTEP"), "TIMESTEP")
        timestep = integer(take("timestep value"), "timestep")
        item(take(f"'ITEM: {count_item}'"), count_item)
        count = integer(take("count"), "count")
        if count < 0:
            raise DumpError(path, pos, "negative count")
        flags = item(take("'ITEM: BOX BOUNDS'"), "BOX BOUNDS").split()
        box_line = pos
        if len(flags) == 6 or (flags and flags[0] == "xy"):
            raise DumpError(path, pos, "triclinic boxes are not supported")
        bounds = []
        for d in range(3):
            words = take("box bounds").split()
            if len(words) < 2:
                raise DumpError(path, pos, "box bounds line needs two numbers")
            lo, hi = number(words[0], "box lower bound"), number(words[1], "box upper bound")
            if d < 2 and not hi > lo:
                raise DumpError(path, pos, "box has zero or negative length")
            bounds.append((lo, hi))
        columns = item(take(f"'ITEM: {table_item}'"), table_item).split()
        header = pos
        if not columns:
            raise DumpError(path, pos, f"no column names after 'ITEM: {table_item}'")
        for k, c in enumerate(columns):
            if c in columns[:k]:
                raise DumpError(path, pos, f"column '{c}' appears twice")
        rows = np.empty((count, len(columns)))
        for r in range(count):
            row = take(f"{count} rows, got {r}")
            words = row.split()
            if len(words) != len(columns):
                if row.startswith("ITEM:"):
                    raise DumpError(path, pos, f"table has {r} rows, header says {count}")
                raise DumpError(path, pos, f"row has {len(words)} values, expected {len(columns)}")
            rows[r] = [number(w, f"column '{c}'") for w, c in zip(words, columns)]
        periodic = tuple(f == "pp" for f in (flags + ["pp", "pp"])[:2])
        box = Box(np.array([bounds[0][0], bounds[1][0]]), np.array([bounds[0][1], bounds[1][1]]),
                  periodic)
        frames.append({"timestep": timestep, "box": box, "bounds": np.array(bounds),
                       "columns": columns, "rows": rows, "first": first, "box_line": box_line,
                       "header": header})
    if not frames:
        raise DumpError(path, max(1, len(lines)), "no timestep found (empty file?)")
    return frames


@dataclass
class Frame:
    """One timestep of a dump: its box (the x, y cell; bounds: the three lines of BOX BOUNDS
    as read, shape (3, 2)) and its table as {column name: array}."""
    timestep: int
    box: Box
    bounds: np.ndarray
    columns: dict


# Columns of whole numbers (atom ids and types, the ends and kind of a pair): read as integers.
INTEGER_COLUMNS = ("id", "type", "mol", "proc", "id1", "id2", "contact")


def _frame_columns(frame, path):
    """{name: column} of a frame, INTEGER_COLUMNS as int64 (DumpError at a non-integer)."""
    columns = {}
    for k, c in enumerate(frame["columns"]):
        v = frame["rows"][:, k]
        if c in INTEGER_COLUMNS:
            bad = np.nonzero(~_integers(v))[0]
            if bad.size:
                raise DumpError(path, frame["header"] + 1 + bad[0],
                                f"column '{c}' is not an integer ('{_format(v[bad[0]])}')")
            v = v.astype(np.int64)
        columns[c] = v
    return columns


def read_frames(path):
    """Every timestep of a LAMMPS text dump, custom (ITEM: ATOMS) or local (ITEM: ENTRIES), as
    Frames, with the checks of the format (counts, numbers, box) but none of a state's; the
    INTEGER_COLUMNS (ids, types, pair ends and kinds) as integers."""
    path = os.fspath(path)
    with open(path) as f:
        local = any(line.startswith("ITEM: NUMBER OF ENTRIES") for line in f)
    return [Frame(f["timestep"], f["box"], f["bounds"], _frame_columns(f, path))
            for f in _frames(path, "ENTRIES" if local else "ATOMS")]


def _column(frame, name, path):
    if name not in frame["columns"]:
        raise DumpError(path, frame["header"],
                        f"missing column '{name}' (timestep {frame['timestep']})")
    return frame["rows"][:, frame["columns"].index(name)]


def _paths(prefix_or_paths):
    if isinstance(prefix_or_paths, (tuple, list)):
        return tuple(os.fspath(p) for p in prefix_or_paths)
    prefix = os.fspath(prefix_or_paths)
    return prefix + ".atoms", prefix + ".contacts"


def _box_text(box):
    return (f"[{_format(box.lo[0])}, {_format(box.hi[0])}] x "
            f"[{_format(box.lo[1])}, {_format(box.hi[1])}]")


def _same_box(a, b):
    tol = BOX_TOLERANCE * a.lengths
    return bool(np.all(np.abs(a.lo - b.lo) <= tol) and np.all(np.abs(a.hi - b.hi) <= tol)
                and tuple(a.periodic) == tuple(b.periodic))


def _make_state(atoms, atoms_path, pairs, contacts_path, law=None):
    """One state from matching frames, checked as make_state() in dump_reader.cpp."""
    timestep = atoms["timestep"]
    n = len(atoms["rows"])
    if n == 0:
        raise DumpError(atoms_path, atoms["first"],
                        f"empty state: no atoms at timestep {timestep}")
    ids, x, y, radius = (_column(atoms, c, atoms_path) for c in ATOM_COLUMNS_REQUIRED)
    types = _column(atoms, "type", atoms_path) if "type" in atoms["columns"] else np.ones(n)
    mass = _column(atoms, "mass", atoms_path) if "mass" in atoms["columns"] else None
    line_of_atom = atoms["header"] + 1 + np.arange(n)
    if _atoms_ok(ids, types, radius):
        index = dict(zip(ids.astype(np.int64).tolist(), range(n)))
    else:
        index = _check_atoms(ids, types, radius, atoms_path, line_of_atom)
    state = State(timestep, atoms["box"], ids.astype(np.int64), types.astype(int),
                  np.column_stack([x, y]), radius.copy(), mass)
    for field, (cx, cy) in (("v", ("vx", "vy")), ("f", ("fx", "fy"))):
        if cx in atoms["columns"] and cy in atoms["columns"]:
            setattr(state, field, np.column_stack([_column(atoms, c, atoms_path) for c in (cx, cy)]))
    if "omegaz" in atoms["columns"]:
        state.omega = _column(atoms, "omegaz", atoms_path).copy()
    if not _same_box(atoms["box"], pairs["box"]):
        raise DumpError(contacts_path, pairs["box_line"],
                        f"box {_box_text(pairs['box'])} differs from the box "
                        f"{_box_text(atoms['box'])} of {atoms_path} at timestep {timestep} "
                        "(the files do not describe the same state)")
    columns = {c: _column(pairs, c, contacts_path) for c in PAIR_COLUMNS}
    # compute pair/local lists every pair within the cutoff: -1 marks those not interacting
    kept = np.nonzero(columns["contact"] != PairKind.NONE)[0]
    if not _pairs_ok(state, {c: v[kept] for c, v in columns.items()}):
        _check_pairs(state, index, columns, kept, pairs["header"], atoms_path, contacts_path)
    state.pairs = {c: v[kept] for c, v in columns.items()}
    for c in ("id1", "id2", "contact"):
        state.pairs[c] = state.pairs[c].astype(np.int64)
    _check_pair_law(state, pairs["header"] + 1 + kept, contacts_path, law or {})
    return state


def _first_rows(group, rows):
    """{group: first of `rows` (indices, ascending) in that group}."""
    groups, at = np.unique(group[rows], return_index=True)
    return dict(zip(groups.tolist(), rows[at].tolist()))


def _type_pair_laws(state, group, lines, law):
    """F0, D0 and K_N of every group of rows (a pair of types), NaN where unknown, and where
    each came from: the description's values (law: {"f0", "d0", "kn", "source"}), else, for F0
    and D0, implied by the group's first rows (see dump_reader.h)."""
    p = state.pairs
    count = int(group.max()) + 1
    f0, d0 = np.full(count, np.nan), np.full(count, np.nan)
    f0_source, d0_source = [""] * count, [""] * count
    described = f"from {law.get('source')}"
    contact = p["contact"] == PairKind.CONTACT
    if law.get("f0") is not None:
        f0[:], f0_source = float(law["f0"]), [described] * count
    else:
        for g, r in _first_rows(group, np.nonzero(contact)[0]).items():
            f0[g], f0_source[g] = p["Ne"][r] + p["Nv"][r] - p["N"][r], f"implied by line {lines[r]}"
    if law.get("d0") is not None:
        d0[:], d0_source = float(law["d0"]), [described] * count
    else:
        f = f0[group]
        with np.errstate(invalid="ignore"):
            implies = ~contact & (p["h"] > 0.0) & (p["N"] + f > FORCE_TOLERANCE * f)
        for g, r in _first_rows(group, np.nonzero(implies)[0]).items():
            d0[g], d0_source[g] = p["h"][r] * f0[g] / (p["N"][r] + f0[g]), \
                f"implied by line {lines[r]}"
    # K_N only from the description: rows cannot imply it (hand-made states, e.g. the tests',
    # give touching disks h = 0 and any Ne)
    kn = np.full(count, float(law["kn"]) if law.get("kn") is not None else np.nan)
    return f0, f0_source, d0, d0_source, kn, [described] * count


def _check_pair_law(state, lines, contacts_path, law):
    """Raise at the first pair row that contradicts the pair law, as check_pair_law() in
    dump_reader.cpp: the row, the columns and the law's values in the message."""
    p = state.pairs
    if not len(p["N"]):
        return
    i, j = state.pair_indices()
    ti, tj = state.types[i], state.types[j]
    _, group = np.unique(np.column_stack([np.minimum(ti, tj), np.maximum(ti, tj)]), axis=0,
                         return_inverse=True)
    group = group.ravel()
    f0_group, f0_source, d0_group, d0_source, kn_group, kn_source = _type_pair_laws(
        state, group, lines, law)
    f0, d0, kn = f0_group[group], d0_group[group], kn_group[group]
    n, ne, nv, h = p["N"], p["Ne"], p["Nv"], p["h"]
    contact = p["contact"] == PairKind.CONTACT
    tol = FORCE_TOLERANCE * np.fmax(np.maximum(np.abs(n), np.where(
        contact, np.maximum(np.abs(ne), np.abs(nv)), 0.0)), np.nan_to_num(f0))
    with np.errstate(invalid="ignore", divide="ignore"):
        elastic = np.isnan(kn) | (np.abs(ne + kn * h) <= tol)
        bad_contact = contact & ((ne < -tol) | (f0 < -tol) | ~(np.abs(n - (ne + nv - f0)) <= tol)
                                 | ~elastic)
        out_of_range = (n > tol) | (n < np.where(np.isnan(f0), -np.inf, -f0) - tol)
        law_known = ~np.isnan(f0) & ~np.isnan(d0)
        bad_distant = ~contact & (out_of_range | (law_known & ~(np.abs(n + f0 * (1.0 - h / d0))
                                                                <= tol)))
    bad = np.nonzero(bad_contact | bad_distant)[0]
    if not bad.size:
        return
    k = bad[0]
    g = group[k]
    f0_text = f"F0 = {_format(f0[k])} ({f0_source[g]})" if not np.isnan(f0[k]) else ""
    if contact[k]:
        if ne[k] < -tol[k]:
            problem = f"column Ne = {_format(ne[k])} < 0 in a contact (Ne = -K_N h >= 0)"
        elif f0[k] < -tol[k]:
            problem = (f"columns N, Ne, Nv imply F0 = Ne + Nv - N = {f0[k]:.6g} < 0 (N = "
                       f"{_format(n[k])}, Ne = {_format(ne[k])}, Nv = {_format(nv[k])})")
        elif not np.abs(n[k] - (ne[k] + nv[k] - f0[k])) <= tol[k]:
            problem = (f"columns N, Ne, Nv contradict N = Ne + Nv - F0 in a contact: N = "
                       f"{_format(n[k])}, Ne = {_format(ne[k])}, Nv = {_format(nv[k])}, {f0_text}")
        else:
            problem = (f"columns Ne, h contradict Ne = -K_N h in a contact: Ne = {_format(ne[k])}, "
                       f"h = {_format(h[k])}, K_N = {_format(kn[k])} ({kn_source[g]})")
    elif out_of_range[k]:
        problem = (f"column N = {_format(n[k])} of a distant pair is not in [-F0, 0] "
                   + (f"({f0_text})" if f0_text else "(an attraction)"))
    else:
        problem = (f"columns N, h contradict N = -F0 (1 - h/D0) of a distant pair: N = "
                   f"{_format(n[k])}, h = {_format(h[k])}, {f0_text}, D0 = {_format(d0[k])} "
                   f"({d0_source[g]})")
    raise DumpError(contacts_path, lines[k], f"pair ({state.ids[i[k]]}, {state.ids[j[k]]}): "
                                             f"{problem} (a relabelled header?)")


def _integers(v, limit=9.0e15):
    return (v == np.floor(v)) & (np.abs(v) <= limit)


def _atoms_ok(ids, types, radius):
    """Every atom row valid (the fast path; _check_atoms finds the first bad row)."""
    return bool(np.all(_integers(ids)) and np.all(_integers(types, 1e9)) and np.all(radius > 0.0)
                and np.unique(ids).size == ids.size)


def _check_atoms(ids, types, radius, atoms_path, line_of_atom):
    """Index of every id, raising at the first bad row in the order of dump_reader.cpp."""
    index = {}
    for r in range(len(ids)):
        if not _is_integer(ids[r]):
            raise DumpError(atoms_path, line_of_atom[r],
                            f"id is not an integer ('{_format(ids[r])}')")
        if not _is_integer(types[r], 1e9):
            raise DumpError(atoms_path, line_of_atom[r],
                            f"type is not an integer ('{_format(types[r])}')")
        if not radius[r] > 0.0:
            raise DumpError(atoms_path, line_of_atom[r],
                            f"radius must be > 0, got {_format(radius[r])}")
        if int(ids[r]) in index:
            raise DumpError(atoms_path, line_of_atom[r], f"atom id {int(ids[r])} appears twice")
        index[int(ids[r])] = r
    return index


def _gaps(state, i, j):
    """|r_ij| - R_i - R_j from the positions (minimum image)."""
    r = state.box.minimum_image(state.x[j] - state.x[i])
    return np.linalg.norm(r, axis=-1) - state.radius[i] - state.radius[j]


def _pairs_ok(state, p):
    """Every kept pair row valid (the fast path; _check_pairs finds the first bad row)."""
    if not (np.all(_integers(p["id1"])) and np.all(_integers(p["id2"]))):
        return False
    order = np.argsort(state.ids)
    ends = []
    for name in ("id1", "id2"):
        v = p[name].astype(np.int64)
        at = np.minimum(np.searchsorted(state.ids[order], v), len(order) - 1)
        if not np.all(state.ids[order][at] == v):
            return False
        ends.append(order[at])
    i, j = ends
    keys = np.minimum(i, j) * state.n_disks + np.maximum(i, j)
    tolerance = GAP_TOLERANCE * (state.radius[i] + state.radius[j])
    return bool(np.all(i != j) and np.unique(keys).size == keys.size
                and np.all((p["contact"] == PairKind.DISTANT) | (p["contact"] == PairKind.CONTACT))
                and np.all(np.abs(p["h"] - _gaps(state, i, j)) <= tolerance))


def _check_pairs(state, index, columns, kept, header, atoms_path, contacts_path):
    """Raise at the first bad pair row, with the checks in the order of dump_reader.cpp."""
    timestep, radius = state.timestep, state.radius
    seen = set()
    for r in kept:
        line = header + 1 + r
        ends = []
        for name in ("id1", "id2"):
            v = columns[name][r]
            if not _is_integer(v) or int(v) not in index:
                raise DumpError(contacts_path, line, f"{name} = {_format(v)} is not an atom id of "
                                                     f"{atoms_path} at timestep {timestep}")
            ends.append(index[int(v)])
        i, j = ends
        ids_text = f"pair ({state.ids[i]}, {state.ids[j]})"
        if i == j:
            raise DumpError(contacts_path, line, f"{ids_text} of an atom with itself")
        if (min(i, j), max(i, j)) in seen:
            raise DumpError(contacts_path, line, f"{ids_text} listed twice")
        seen.add((min(i, j), max(i, j)))
        flag = columns["contact"][r]
        if flag not in (PairKind.DISTANT, PairKind.CONTACT):
            raise DumpError(contacts_path, line,
                            f"contact flag must be 1, 0 or -1, got {_format(flag)}")
        gap = float(_gaps(state, i, j))
        h = columns["h"][r]
        if not abs(h - gap) <= GAP_TOLERANCE * (radius[i] + radius[j]):
            raise DumpError(contacts_path, line,
                            f"{ids_text}: h = {_format(h)} but |r_ij| - R_i - R_j = {gap:.6g} "
                            f"from the positions in {atoms_path} (the files do not describe the "
                            "same state, or the dump has too few digits: dump_modify format "
                            "float %.17g)")
    raise AssertionError("a pair row failed a check that _check_pairs does not know")


def read_description(atoms_path, coefficients=None):
    """The description write_state.lmp writes beside PREFIX.atoms, PREFIX.json (None when there
    is none), its coefficients updated by `coefficients` (explicit values win; with no file,
    a description holding them alone).  DumpError when the file is not such a description."""
    atoms_path = os.fspath(atoms_path)
    description = None
    path = atoms_path[:-len(".atoms")] + ".json" if atoms_path.endswith(".atoms") else None
    if path and os.path.exists(path):
        try:
            with open(path) as f:
                description = json.load(f)
        except json.JSONDecodeError as e:
            raise DumpError(path, e.lineno, f"not a JSON state description: {e.msg}") from None
        if not isinstance(description, dict) or not isinstance(description.get("coefficients"), dict):
            raise DumpError(path, 1, "not a state description (no \"coefficients\" object)")
    if coefficients:
        description = dict(description or {})
        description["coefficients"] = dict(description.get("coefficients") or {}, **coefficients)
    return description


def _described_law(atoms_path):
    """F0, D0 and K_N the files were written with, from PREFIX.json itself (the values a
    caller overrides do not change what the columns must satisfy): {"f0", "d0", "kn",
    "source"}."""
    description = read_description(atoms_path)
    if description is None:
        return {}
    c = description["coefficients"]
    path = atoms_path[:-len(".atoms")] + ".json"
    d0 = c.get("d0")
    return {"f0": c.get("f0"), "d0": d0 if d0 is not None and d0 > 0 else None,
            "kn": c.get("kn"), "source": path}


def read_states(prefix_or_paths, coefficients=None):
    """Every state of PREFIX.atoms / PREFIX.contacts (or an (atoms, contacts) pair of paths),
    each with the description PREFIX.json if there is one (read_description; `coefficients`,
    a dict, override its values)."""
    atoms_path, contacts_path = _paths(prefix_or_paths)
    description = read_description(atoms_path, coefficients)
    law = _described_law(atoms_path)
    atom_frames = _frames(atoms_path, "ATOMS")
    pair_frames = {}
    for f in _frames(contacts_path, "ENTRIES"):
        if f["timestep"] in pair_frames:
            raise DumpError(contacts_path, f["first"], f"timestep {f['timestep']} appears twice")
        pair_frames[f["timestep"]] = f
    states, atom_steps = [], set()
    for f in atom_frames:
        step = f["timestep"]
        if step in atom_steps:
            raise DumpError(atoms_path, f["first"], f"timestep {step} appears twice")
        atom_steps.add(step)
        if step not in pair_frames:
            raise DumpError(atoms_path, f["first"], f"timestep {step} has no frame in "
                                                    f"{contacts_path} (mismatched timesteps)")
        states.append(_make_state(f, atoms_path, pair_frames[step], contacts_path, law))
        states[-1].description = description
    for step, f in pair_frames.items():
        if step not in atom_steps:
            raise DumpError(contacts_path, f["first"], f"timestep {step} has no frame in "
                                                       f"{atoms_path} (mismatched timesteps)")
    return states


def read_state(prefix_or_paths, timestep=None, coefficients=None):
    """One state: the one at `timestep`, or the last one in the files (see read_states)."""
    states = read_states(prefix_or_paths, coefficients)
    if timestep is None:
        return states[-1]
    for s in states:
        if s.timestep == timestep:
            return s
    raise KeyError(f"no timestep {timestep} in {_paths(prefix_or_paths)[0]}")


def _box_lines(box):
    flags = " ".join("pp" if p else "ff" for p in box.periodic) + " pp"
    return [f"ITEM: BOX BOUNDS {flags}", f"{box.lo[0]:.16g} {box.hi[0]:.16g}",
            f"{box.lo[1]:.16g} {box.hi[1]:.16g}", "-0.5 0.5"]


def write_state(prefix_or_paths, states, append=False):
    """Write one state (or a list of states, as successive timesteps) in the dump format."""
    atoms_path, contacts_path = _paths(prefix_or_paths)
    states = [states] if isinstance(states, State) else list(states)
    mode = "a" if append else "w"
    with open(atoms_path, mode) as fa, open(contacts_path, mode) as fc:
        for s in states:
            mass = s.mass is not None
            head = ["ITEM: TIMESTEP", str(s.timestep), "ITEM: NUMBER OF ATOMS", str(s.n_disks)]
            fa.write("\n".join(head + _box_lines(s.box)
                               + ["ITEM: ATOMS id type x y radius" + (" mass" if mass else "")]) + "\n")
            for k in range(s.n_disks):
                row = f"{s.ids[k]} {s.types[k]} {s.x[k, 0]:.16g} {s.x[k, 1]:.16g} {s.radius[k]:.16g}"
                fa.write(row + (f" {s.mass[k]:.16g}" if mass else "") + "\n")
            head = ["ITEM: TIMESTEP", str(s.timestep), "ITEM: NUMBER OF ENTRIES", str(s.n_pairs)]
            fc.write("\n".join(head + _box_lines(s.box)
                               + ["ITEM: ENTRIES " + " ".join(PAIR_COLUMNS)]) + "\n")
            p = s.pairs
            for k in range(s.n_pairs):
                values = [f"{int(p['id1'][k])}", f"{int(p['id2'][k])}"]
                values += [f"{p[c][k]:.16g}" for c in PAIR_COLUMNS[2:8]]
                values.append(str(int(p["contact"][k])))
                fc.write(" ".join(values) + "\n")
