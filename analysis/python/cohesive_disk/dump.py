"""Reading and writing LAMMPS text dumps of states (several timesteps per file allowed)."""

import math
import os

import numpy as np

from .state import PAIR_COLUMNS, Box, State

ATOM_COLUMNS_REQUIRED = ("id", "x", "y", "radius")


class DumpError(ValueError):
    """A malformed dump: the message names the file, the line and the problem."""

    def __init__(self, path, line, problem):
        super().__init__(f"{path}:{line}: {problem}")


def _frames(path, table_item):
    count_item = "NUMBER OF ATOMS" if table_item == "ATOMS" else "NUMBER OF ENTRIES"
    with open(path) as f:
        lines = f.read().splitlines()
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
        if not math.isfinite(v):
            raise DumpError(path, pos, f"{what} is {'NaN' if math.isnan(v) else 'not finite'}")
        return v

    while pos < len(lines):
        if not lines[pos].strip():
            pos += 1
            continue
        if lines[pos].startswith(("ITEM: UNITS", "ITEM: TIME")) and \
                not lines[pos].startswith("ITEM: TIMESTEP"):
            pos += 2
            continue
        first = pos + 1
        item(take("ITEM: TIMESTEP"), "TIMESTEP")
        timestep = int(number(take("timestep"), "timestep"))
        item(take(count_item), count_item)
        count = int(number(take("count"), "count"))
        flags = item(take("ITEM: BOX BOUNDS"), "BOX BOUNDS").split()
        bounds = []
        for _ in range(3):
            words = take("box bounds").split()
            if len(words) < 2:
                raise DumpError(path, pos, "box bounds line needs two numbers")
            bounds.append((number(words[0], "box bound"), number(words[1], "box bound")))
        columns = item(take("ITEM: " + table_item), table_item).split()
        header = pos
        rows = np.empty((count, len(columns)))
        for r in range(count):
            words = take(f"{count} rows").split()
            if len(words) != len(columns):
                raise DumpError(path, pos, f"row has {len(words)} values, expected {len(columns)}")
            rows[r] = [number(w, f"column '{c}'") for w, c in zip(words, columns)]
        periodic = tuple(f == "pp" for f in (flags + ["pp", "pp"])[:2])
        box = Box(np.array([bounds[0][0], bounds[1][0]]), np.array([bounds[0][1], bounds[1][1]]),
                  periodic)
        frames.append((timestep, box, columns, rows, first, header))
    if not frames:
        raise DumpError(path, max(1, len(lines)), "no timestep found (empty file?)")
    return frames


def _column(columns, rows, name, path, line):
    if name not in columns:
        raise DumpError(path, line, f"missing column '{name}'")
    return rows[:, columns.index(name)]


def _paths(prefix_or_paths):
    if isinstance(prefix_or_paths, (tuple, list)):
        return tuple(os.fspath(p) for p in prefix_or_paths)
    prefix = os.fspath(prefix_or_paths)
    return prefix + ".atoms", prefix + ".contacts"


def read_states(prefix_or_paths):
    """Every state of PREFIX.atoms / PREFIX.contacts (or an (atoms, contacts) pair of paths)."""
    atoms_path, contacts_path = _paths(prefix_or_paths)
    atom_frames = _frames(atoms_path, "ATOMS")
    pair_frames = {f[0]: f for f in _frames(contacts_path, "ENTRIES")}
    states = []
    for timestep, box, columns, rows, line, header in atom_frames:
        if timestep not in pair_frames:
            raise DumpError(atoms_path, line, f"timestep {timestep} has no frame in {contacts_path}")
        if len(rows) == 0:
            raise DumpError(atoms_path, line, f"empty state: no atoms at timestep {timestep}")
        _, _, pcols, prows, pline, pheader = pair_frames[timestep]
        get = lambda name: _column(columns, rows, name, atoms_path, header)  # noqa: E731
        mass = get("mass") if "mass" in columns else None
        types = get("type").astype(int) if "type" in columns else np.ones(len(rows), int)
        state = State(timestep, box, get("id").astype(np.int64), types,
                      np.column_stack([get("x"), get("y")]), get("radius"), mass)
        state.pairs = {c: _column(pcols, prows, c, contacts_path, pheader) for c in PAIR_COLUMNS}
        for c in ("id1", "id2", "contact"):
            state.pairs[c] = state.pairs[c].astype(np.int64)
        # compute pair/local lists every pair within the cutoff: -1 marks those not interacting
        interacting = state.pairs["contact"] != -1
        rows_kept = np.nonzero(interacting)[0]
        state.pairs = {c: v[interacting] for c, v in state.pairs.items()}
        known = set(state.ids.tolist())
        for k, (i, j) in enumerate(zip(state.pairs["id1"], state.pairs["id2"])):
            if i not in known or j not in known:
                raise DumpError(contacts_path, pheader + 1 + rows_kept[k],
                                f"pair ({i}, {j}) names an atom id not in {atoms_path}")
        states.append(state)
    extra = set(pair_frames) - {f[0] for f in atom_frames}
    if extra:
        raise DumpError(contacts_path, pair_frames[min(extra)][4],
                        f"timestep {min(extra)} has no frame in {atoms_path}")
    return states


def read_state(prefix_or_paths, timestep=None):
    """One state: the one at `timestep`, or the last one in the files."""
    states = read_states(prefix_or_paths)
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
