"""The report's table helpers: the rolling-resistance label of a record, grouping of records
by a key; the table and its mean ± std cells are cohesive_disk.markdown's."""
from collections import defaultdict

from cohesive_disk.markdown import mean_std_cell as mean_std  # noqa: F401 (the report's cells)
from cohesive_disk.markdown import table  # noqa: F401


def rr_label(r):
    """'no RR' or 'RR μr=...a' for a record."""
    if not r["rolling"]:
        return "no RR"
    return f"RR μr={r['rolling']:g}a"


def rr_order(label):
    """Sort key of the rr_label()s: no RR first."""
    return (label != "no RR", label)


def group(records, key):
    """Records grouped by `key(record)`, as a dict sorted by key."""
    g = defaultdict(list)
    for r in records:
        g[key(r)].append(r)
    return dict(sorted(g.items(), key=lambda kv: tuple(str(x) for x in kv[0])))
