"""The report's Markdown tables: cells of mean ± std, the rolling-resistance label of a record,
grouping of records by a key."""
import math
from collections import defaultdict

import numpy as np


def mean_std(values, digits=3):
    """'mean ± std (count)' of the values that are not None or NaN; '—' when none."""
    v = [x for x in values if x is not None and not (isinstance(x, float) and math.isnan(x))]
    if not v:
        return "—"
    def fmt(x):
        return f"{x:.{digits}f}" if abs(x) < 1e4 else f"{x:.2e}"
    if len(v) == 1:
        return f"{fmt(v[0])} (1)"
    return f"{fmt(np.mean(v))} ± {fmt(np.std(v, ddof=1))}"


def rr_label(r):
    """'no RR' or 'RR μr=...a' for a record."""
    if not r["rolling"]:
        return "no RR"
    return f"RR μr={r['rolling']:g}a"


def rr_order(label):
    """Sort key of the rr_label()s: no RR first."""
    return (label != "no RR", label)


def table(rows, header):
    """A Markdown table of `rows` under `header`."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def group(records, key):
    """Records grouped by `key(record)`, as a dict sorted by key."""
    g = defaultdict(list)
    for r in records:
        g[key(r)].append(r)
    return dict(sorted(g.items(), key=lambda kv: tuple(str(x) for x in kv[0])))
