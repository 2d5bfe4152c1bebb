"""Comparison of two states with tolerances: positions modulo the periodic cell, pair forces,
contact sets. For users' pytest checks of dumped states and the project's integration tests."""

from dataclasses import dataclass, field

import numpy as np

FORCE_COLUMNS = ("N", "Ne", "Nv", "T", "Gr")


@dataclass
class Report:
    ok: bool = True
    problems: list = field(default_factory=list)
    max_position_difference: float = 0.0
    max_force_difference: float = 0.0
    pairs_only_in_a: list = field(default_factory=list)
    pairs_only_in_b: list = field(default_factory=list)

    def fail(self, text):
        """Record the problem `text` and mark the comparison failed."""
        self.ok = False
        self.problems.append(text)

    @property
    def message(self):
        """One line when the states agree (the largest differences), else the list of problems."""
        if self.ok:
            return (f"states agree (max position difference {self.max_position_difference:.3g}, "
                    f"max force difference {self.max_force_difference:.3g})")
        return "states differ:\n  " + "\n  ".join(self.problems)

    def __bool__(self):
        return self.ok

    def __str__(self):
        return self.message


def _pair_table(state):
    """{(min id, max id): (row, sign)}: sign -1 when the pair is stored as (max id, min id)."""
    table = {}
    for k, (i, j) in enumerate(zip(state.pairs["id1"], state.pairs["id2"])):
        key = (int(min(i, j)), int(max(i, j)))
        table[key] = (k, 1.0 if i <= j else -1.0)
    return table


def compare_states(a, b, pos_tol=1e-8, force_tol=1e-8, compare_forces=True, max_listed=5):
    """Compare state b with state a.

    Positions are compared by atom id, modulo the periodic cell (minimum image in a's box);
    the boxes must agree within pos_tol. Pairs are matched by their unordered ids: a pair stored
    as (j, i) in one file and (i, j) in the other has the same N, Ne, Nv, T (F is the force of the
    first atom on the second, with n and t both reversed) and the opposite rolling moment Gr.
    Forces are compared with the absolute tolerance force_tol. Returns a Report."""
    r = Report()
    if a.timestep != b.timestep:
        r.problems.append(f"note: timesteps {a.timestep} and {b.timestep}")
    for name, va, vb in (("lo", a.box.lo, b.box.lo), ("hi", a.box.hi, b.box.hi)):
        if np.max(np.abs(va - vb)) > pos_tol:
            r.fail(f"box {name} differs: {va.tolist()} vs {vb.tolist()}")
    ids_a, ids_b = set(a.ids.tolist()), set(b.ids.tolist())
    if ids_a != ids_b:
        only_a, only_b = sorted(ids_a - ids_b)[:max_listed], sorted(ids_b - ids_a)[:max_listed]
        r.fail(f"atom ids differ: only in a {only_a}, only in b {only_b}")
    common = np.array(sorted(ids_a & ids_b), dtype=np.int64)
    if len(common):
        ia, ib = a.index_of(common), b.index_of(common)
        d = np.linalg.norm(a.box.minimum_image(b.x[ib] - a.x[ia]), axis=1)
        r.max_position_difference = float(d.max())
        bad = np.nonzero(d > pos_tol)[0]
        if len(bad):
            worst = bad[np.argsort(-d[bad])][:max_listed]
            listed = ", ".join(f"id {common[k]} by {d[k]:.3g}" for k in worst)
            r.fail(f"{len(bad)} positions differ by more than {pos_tol:g}: {listed}")
        dr = np.abs(b.radius[ib] - a.radius[ia])
        if dr.max() > pos_tol:
            r.fail(f"radii differ (max {dr.max():.3g})")
    ta, tb = _pair_table(a), _pair_table(b)
    r.pairs_only_in_a = sorted(set(ta) - set(tb))
    r.pairs_only_in_b = sorted(set(tb) - set(ta))
    if r.pairs_only_in_a or r.pairs_only_in_b:
        r.fail(f"contact sets differ: {len(r.pairs_only_in_a)} pairs only in a "
               f"{r.pairs_only_in_a[:max_listed]}, {len(r.pairs_only_in_b)} only in b "
               f"{r.pairs_only_in_b[:max_listed]}")
    shared = sorted(set(ta) & set(tb))
    flag_changes = [key for key in shared
                    if a.pairs["contact"][ta[key][0]] != b.pairs["contact"][tb[key][0]]]
    if flag_changes:
        r.fail(f"{len(flag_changes)} pairs change contact flag: {flag_changes[:max_listed]}")
    if compare_forces and shared:
        ka = np.array([ta[key][0] for key in shared])
        kb = np.array([tb[key][0] for key in shared])
        sign = np.array([ta[key][1] * tb[key][1] for key in shared])
        worst_column, worst = None, 0.0
        for c in FORCE_COLUMNS:
            vb = b.pairs[c][kb] * (sign if c == "Gr" else 1.0)
            diff = np.abs(vb - a.pairs[c][ka])
            if diff.max() > worst:
                worst_column, worst = c, float(diff.max())
            bad = np.nonzero(diff > force_tol)[0]
            if len(bad):
                k = bad[np.argmax(diff[bad])]
                r.fail(f"{len(bad)} pairs differ in {c} by more than {force_tol:g} "
                       f"(worst {shared[k]}: {a.pairs[c][ka[k]]:.6g} vs {vb[k]:.6g})")
        r.max_force_difference = worst
    return r


def assert_states_close(a, b, pos_tol=1e-8, force_tol=1e-8, **kwargs):
    """pytest helper: raise AssertionError with a readable message when the states differ."""
    report = compare_states(a, b, pos_tol, force_tol, **kwargs)
    if not report.ok:
        raise AssertionError(report.message)
    return report
