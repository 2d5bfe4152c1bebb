"""The criteria by which the report checks the claims of issue 31 (Gilabert, Roux, Castellanos,
PRE 78, 031305, 2008, abstract), each a function of plain curves (lists of numbers), so that
each is tested on hand-made curves whose answer is known (tests/test_claims.py).  Every
threshold is a named constant, quoted by the report beside its verdict.

Curves are over the first-loading envelope (the stages of branch "load": every P* above all
earlier ones), x = log10 P*, the values the mean over seeds at each stage."""
import math

import numpy as np

from cohesive_disk.stats import summarize, welch_p

# regime II: the segments of the loading envelope where dPhi/dlog10 P* exceeds this (per
# decade; 0.01 is a seed-to-seed standard deviation of Phi at P* = 0.01 per decade, far below
# the collapse's slope, README.md's cost curve: 0.41 per decade)
REGIME_SLOPE = 0.01
# e linear in log10 P* over regime II: the fit's coefficient of determination at least this
LINEAR_R2 = 0.95
# the moduli "grow by a large factor" between P* = 0.01 and the highest P*: at least this
LARGE_FACTOR = 10.0
# a plastic step: a loading stage whose Phi exceeds the stage before's by more than this
PLASTIC_DPHI = 1e-3
# "changes the contact network's topology very little": a plastic step's changed fraction
# (contacts opened + closed + slid over the contacts before) below this
LITTLE_CHANGE = 0.1
# "unloading gives back little": the fraction of the compaction recovered below this
LITTLE_RECOVERY = 0.1
# the seed spread of Phi "shrinks" when its standard deviation at the highest P* is below this
# fraction of the one at the first P*
SPREAD_SHRINK = 0.5
# two means differ when Welch's two-sided p-value is below this
SIGNIFICANCE = 0.05
# a fractal range of I(k) is the power law between the disks' scale a and the cut-off xi of
# eq. (sk-exp): it exists when the fit converged, resolved its cut-off inside the cell, and
# xi is at least this (in a); a cut-off below one diameter leaves no range between a and xi
FRACTAL_MIN_XI = 1.0


def slopes(x, y):
    """dy/dx of every segment between consecutive points."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    return np.diff(y) / np.diff(x)


def regimes(x, phi, threshold=REGIME_SLOPE):
    """The regimes of Phi(x), x = log10 P*: regime II runs from the first to the last segment
    whose slope exceeds `threshold`, I before it, III after it.  A dict of point index ranges
    {"I": (0, i), "II": (i, j), "III": (j, n - 1)} (inclusive; a regime without a segment is
    None), and "slopes"."""
    s = slopes(x, phi)
    n = len(phi)
    steep = np.flatnonzero(s > threshold)
    if steep.size == 0:
        return {"I": (0, n - 1) if n > 1 else None, "II": None, "III": None, "slopes": s}
    first, last = int(steep[0]), int(steep[-1]) + 1
    return {"I": (0, first) if first > 0 else None, "II": (first, last),
            "III": (last, n - 1) if last < n - 1 else None, "slopes": s}


def three_regimes(found):
    """Claim "three regimes": each of I, II and III has at least one segment."""
    return all(found[k] is not None for k in ("I", "II", "III"))


def linear_fit(x, y):
    """Least-squares line y = slope x + intercept: dict slope, intercept, rms residual, r2
    (coefficient of determination; None with fewer than 3 points or no spread of y)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (slope * x + intercept)
    spread = float(((y - y.mean()) ** 2).sum())
    r2 = None if len(x) < 3 or spread == 0 else 1.0 - float((residual ** 2).sum()) / spread
    return dict(slope=float(slope), intercept=float(intercept),
                rms=float(np.sqrt((residual ** 2).mean())), r2=r2, points=len(x))


def is_linear(fit, r2_min=LINEAR_R2):
    """Claim "e falls linearly with log P": r2 of the fit at least r2_min (3 points or more)."""
    return fit["r2"] is not None and fit["r2"] >= r2_min


def ratios(first, last):
    """The per-seed ratios last/first (None where either is missing or first is 0) and their
    Summary."""
    out = [None if a is None or b is None or a == 0 else b / a for a, b in zip(first, last)]
    return out, summarize(out)


def plastic_steps(phi, threshold=PLASTIC_DPHI):
    """Indices k >= 1 of the stages where phi[k] - phi[k - 1] > threshold."""
    return [k for k in range(1, len(phi)) if phi[k] - phi[k - 1] > threshold]


def recovered_fraction(phi_start, phi_top, phi_back):
    """The fraction of a loading's compaction (phi_top - phi_start) given back on unloading to
    phi_back; None without compaction."""
    gained = phi_top - phi_start
    return None if gained <= 0 else (phi_top - phi_back) / gained


def spread_ratio(first, last):
    """sd of `last` over sd of `first` (seed values), None with fewer than 2 seeds or no
    spread at first."""
    a, b = summarize(first), summarize(last)
    return None if a.std in (None, 0.0) or b.std is None else b.std / a.std


def differ(a, b, alpha=SIGNIFICANCE):
    """(p, differs): Welch's p-value of the seed samples a and b and whether p < alpha (None
    when either has fewer than 2 values)."""
    p = welch_p(a, b)
    return p, (None if p is None else p < alpha)


def merge_index(distance, tolerance):
    """The first index from which |distance| stays at or below tolerance (per point: both
    lists), None if the last point is above."""
    k = None
    for i in range(len(distance) - 1, -1, -1):
        d, t = distance[i], tolerance[i]
        if d is None or t is None or math.isnan(d) or abs(d) > t:
            break
        k = i
    return k


def decreases(first, last):
    """(difference last - first of the means, its combined standard error, whether it is
    negative by more than 2 combined standard errors); None's without 2 values on a side."""
    a, b = summarize(first), summarize(last)
    if a.sem is None or b.sem is None:
        return None, None, None
    diff, err = b.mean - a.mean, math.hypot(a.sem, b.sem)
    return diff, err, diff < -2 * err


def fractal_xi(xi, converged, resolved, xi_min=FRACTAL_MIN_XI):
    """xi of a stage when its I(k) has a fractal range (fit converged, cut-off resolved, xi at
    least xi_min), None otherwise."""
    if xi is None or not converged or not resolved or math.isnan(xi) or xi < xi_min:
        return None
    return xi


def range_vanishes(stages):
    """Claim "the fractal range shrinks" in its limit: the fractal range of most seeds at the
    first stage, and from some later stage on none in any seed.  `stages`: per loading stage,
    the fractal xi (fractal_xi) of every seed.  The index of the first stage from which no
    seed has one, None when the first stage has none in most seeds or one persists to the end."""
    if not stages:
        return None
    first = stages[0]
    if sum(v is not None for v in first) * 2 <= len(first):
        return None
    k = None
    for i in range(len(stages) - 1, 0, -1):
        if any(v is not None for v in stages[i]):
            break
        k = i
    return k
