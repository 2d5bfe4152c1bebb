"""How fast a method-2 aggregation proceeds, and how long it would take to end as one aggregate
(a slow aggregation is budgeted from its measured rate: a step cap is not a result).

The aggregation stage of examples/method2/in.method2 prints the number of aggregates
(v_aggregates: compute cohesive/aggregates, exact; in runs made before December 2026 compute
cluster/atom, a lower bound) in its thermo table.  aggregation_series() reads it from a sample's logs (every part, in order) up to the
stage's EQUILIBRIUM AGGREGATE line; projected_time() fits the late decay by a power law,
n = A t^-z (cluster-cluster aggregation), and extrapolates it to n = 1.
"""
import math

import numpy as np

from . import log

COLUMN = "v_aggregates"
MIN_EXPONENT = 0.05


def aggregation_series(log_text):
    """[(time, aggregates)] of the aggregation stage of a method-2 log (the parts of a sample
    concatenated in order): the rows of thermo tables with the aggregates column up to the time
    of the last EQUILIBRIUM AGGREGATE line (all of them when the log has none: an interrupted
    aggregation), in increasing time (a part continued from a restart repeats no time)."""
    end = (log.equilibrium_lines(log_text).get("AGGREGATE") or {}).get("time", math.inf)
    end *= 1.0 + 1e-5    # thermo prints 6 digits, the EQUILIBRIUM line 8: the same instant
    rows, last = [], -math.inf
    for table in log.thermo_tables(log_text):
        if COLUMN not in table:
            continue
        for t, n in zip(table["Time"], table[COLUMN]):
            if last < t <= end:
                rows.append((float(t), int(n)))
                last = t
    return rows


def thinned(rows, points=100):
    """At most about `points` of the rows (for a record): half spread evenly in log(time) (the
    early decay), half evenly in time (the late one, which projected_time fits); the last row
    always kept."""
    if len(rows) <= points:
        return list(rows)
    times = np.array([t for t, _ in rows])
    first = times[times > 0][0]
    grid = np.concatenate([np.geomspace(first, times[-1], points // 2),
                           np.linspace(first, times[-1], points // 2)])
    keep = sorted({int(np.searchsorted(times, g)) for g in grid} | {len(rows) - 1})
    return [rows[k] for k in keep if k < len(rows)]


def time_first_one(series):
    """The first time the count is 1 (one aggregate), None if it never is."""
    return next((t for t, n in series if n <= 1), None)


def projected_time(series, tail=0.5, min_points=4):
    """The power law n = A t^-z fitted (least squares on log n against log t) to the rows of
    `series` with t >= (1 - tail) t_end and n >= 2, and the time at which it reaches n = 1:
    dict(exponent=z, time_one, time_end, aggregates_end, points); None when fewer than
    `min_points` rows qualify or the count hardly falls (z <= MIN_EXPONENT).  time_one is an estimate
    (the last mergers of a few large aggregates need not follow the law), and, for runs made
    before compute cohesive/aggregates, from a lower bound of the count (cluster/atom)."""
    if not series:
        return None
    t_end, n_end = series[-1]
    rows = [(t, n) for t, n in series if t >= (1.0 - tail) * t_end and n >= 2 and t > 0]
    if n_end <= 1:
        return dict(exponent=None, time_one=t_end, time_end=t_end, aggregates_end=n_end,
                    points=len(rows))
    if len(rows) < min_points:
        return None
    x = np.log([t for t, _ in rows])
    y = np.log([n for _, n in rows])
    slope, intercept = np.polyfit(x, y, 1)
    z = -slope
    # a count that hardly falls (z below MIN_EXPONENT) projects no end worth a number
    if not z > MIN_EXPONENT:
        return None
    return dict(exponent=float(z), time_one=float(math.exp(intercept / z)), time_end=t_end,
                aggregates_end=n_end, points=len(rows))
