"""What changed between two states of one packing (e.g. two stages of a pressure path,
examples/consolidation/in.consolidation), and the path's table.

- contact_changes(before, after): the contacts opened, closed and slid;
- nonaffine_displacements(before, after): the displacement field of a deforming periodic cell
  with its affine part removed;
- read_table(path): the table of in.consolidation (one line per stage).

States are cohesive_disk.State objects (read_state(prefix)); disks are matched by atom id.
Only contacts (pairs of kind CONTACT, h < 0) count as contacts here: a distant attraction
(0 <= h < D0) is not a contact.

"Slid": a contact present in both states whose tangential force is at the Coulomb limit,
abs(T) >= (1 - rtol) mu N^e with mu N^e > 0, in either state (the elastic tangential
displacement K_T du^T of the contact history was then cut back to the cone: the contact
slid).  A contact that opened and closed again between the two states (its history reset)
cannot be seen from the two states: it counts as kept.  With mu = 0 no contact slides.
"""
import numpy as np

from .state import PairKind

# in.consolidation's table, in its column order
TABLE_COLUMNS = ("pstar", "phi", "e", "z", "sxy_over_p", "lx_over_ly", "steps", "wall_s",
                 "eq", "settled")
_INTEGER_COLUMNS = ("steps", "eq", "settled")


def read_table(path):
    """in.consolidation's table: {column: numpy array} (TABLE_COLUMNS; steps, eq and settled
    as integers), one row per stage.  A header that is not in.consolidation's, or a row with
    another number of values, is a ValueError naming the file and the line."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    if not lines or lines[0].lstrip("#").split() != list(TABLE_COLUMNS):
        raise ValueError(f"{path}:1: not an in.consolidation table (header "
                         f"'# {' '.join(TABLE_COLUMNS)}' expected)")
    rows = []
    for k, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        words = line.split()
        if len(words) != len(TABLE_COLUMNS):
            raise ValueError(f"{path}:{k}: {len(words)} values, {len(TABLE_COLUMNS)} expected")
        rows.append([float(w) for w in words])
    data = np.array(rows, dtype=float).reshape(len(rows), len(TABLE_COLUMNS))
    return {name: (data[:, c].astype(int) if name in _INTEGER_COLUMNS else data[:, c])
            for c, name in enumerate(TABLE_COLUMNS)}


def _contacts(state):
    """{(smaller id, larger id): row} of the state's contacts."""
    kind = state.pairs["contact"]
    id1, id2 = state.pairs["id1"], state.pairs["id2"]
    return {(int(min(a, b)), int(max(a, b))): k
            for k, (a, b) in enumerate(zip(id1, id2)) if kind[k] == PairKind.CONTACT}


def _at_coulomb_limit(state, row, mu, rtol):
    limit = mu * state.pairs["Ne"][row]
    return limit > 0 and abs(state.pairs["T"][row]) >= (1.0 - rtol) * limit


def contact_changes(before, after, mu=None, rtol=1e-6):
    """The contacts of `before` and `after` compared: dict of sorted lists of id pairs
    (smaller id first) opened (in contact before, not after), closed (in contact after, not
    before), slid (in both, at the Coulomb limit in either: see the module) and kept (in both,
    not slid), their counts n_opened ..., and changed_fraction = (opened + closed + slid) /
    the contacts of `before` (0 without any).  mu: the friction coefficient, default the
    states' description (ValueError if neither gives it, or the two states' differ)."""
    if mu is None:
        mus = {s.coefficients.get("mu") for s in (before, after)}
        if len(mus) != 1 or None in mus:
            raise ValueError(f"contact_changes: give mu (the states describe {sorted(mus, key=str)})")
        mu = mus.pop()
    first, second = _contacts(before), _contacts(after)
    both = sorted(set(first) & set(second))
    slid = [p for p in both if _at_coulomb_limit(before, first[p], mu, rtol)
            or _at_coulomb_limit(after, second[p], mu, rtol)]
    out = dict(opened=sorted(set(first) - set(second)), closed=sorted(set(second) - set(first)),
               slid=slid, kept=sorted(set(both) - set(slid)))
    out.update({f"n_{k}": len(v) for k, v in list(out.items())})
    changed = out["n_opened"] + out["n_closed"] + out["n_slid"]
    out["changed_fraction"] = changed / len(first) if first else 0.0
    return out


def nonaffine_displacements(before, after):
    """The non-affine displacement of every disk of `before` (its id order) from `before` to
    `after`, shape (N, 2), and the affine strain: (u, strain) with strain = 1 - L_after /
    L_before per axis (compression positive).  The cell deforms homogeneously: a disk that
    follows the cell keeps its fractional coordinates s = (x - lo)/L.  u = (s_after -
    s_before) L_after, the change of s taken to its nearest periodic image (a disk moves less
    than half a cell between the two states) and its mean over the disks removed (a drift of
    the whole packing, which a periodic cell does not fix)."""
    rows = after.index_of(before.ids)
    s0 = (before.x - before.box.lo) / before.box.lengths
    s1 = (after.x[rows] - after.box.lo) / after.box.lengths
    ds = s1 - s0
    ds -= np.round(ds)
    u = ds * after.box.lengths
    u -= u.mean(axis=0)
    strain = 1.0 - after.box.lengths / before.box.lengths
    return u, strain
