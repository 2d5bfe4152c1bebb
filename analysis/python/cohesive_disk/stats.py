"""Sample statistics of a measured quantity over samples: the one place where a mean, a
standard deviation and a standard error are taken.

NaN policy: a value that is None or NaN is a missing measurement (a sample whose program
failed, a field a record lacks); it is left out and does not count in ``n``.  An undefined
statistic is None, never NaN: the mean of no value, the standard deviation and the standard
error of fewer than two values.  The standard deviation is the sample one (ddof = 1), the
standard error std/sqrt(n).

>>> from cohesive_disk.stats import summarize
>>> s = summarize([1.0, 2.0, None, float("nan"), 3.0])
>>> s.n, s.mean, s.std
(3, 2.0, 1.0)
"""
import math
from typing import NamedTuple, Optional

import numpy as np


class Summary(NamedTuple):
    """n values kept, their mean, sample standard deviation and standard error of the mean
    (None where undefined, see the module's NaN policy)."""
    n: int
    mean: Optional[float]
    std: Optional[float]
    sem: Optional[float]


def finite_values(values):
    """The values that are measurements: None and NaN left out, the rest as floats."""
    out = []
    for v in values:
        if v is None:
            continue
        v = float(v)
        if not math.isnan(v):
            out.append(v)
    return out


def summarize(values):
    """The Summary of `values` under the module's NaN policy."""
    v = finite_values(values)
    if not v:
        return Summary(0, None, None, None)
    mean = float(np.mean(v))
    if len(v) < 2:
        return Summary(1, mean, None, None)
    std = float(np.std(v, ddof=1))
    return Summary(len(v), mean, std, std / math.sqrt(len(v)))


def welch_p(a, b):
    """The two-sided p-value of Welch's t-test that the samples `a` and `b` (NaN policy as
    above) have the same mean; None with fewer than two values on a side.  Without spread on
    either side: 1.0 if the means agree, else 0.0."""
    a, b = finite_values(a), finite_values(b)
    if len(a) < 2 or len(b) < 2:
        return None
    # the squared standard errors of the two means, and the Welch-Satterthwaite dof
    ea, eb = np.var(a, ddof=1) / len(a), np.var(b, ddof=1) / len(b)
    diff = abs(np.mean(a) - np.mean(b))
    if ea + eb == 0.0:
        return 1.0 if diff == 0.0 else 0.0
    dof = (ea + eb) ** 2 / (ea ** 2 / (len(a) - 1) + eb ** 2 / (len(b) - 1))
    from scipy import stats as scipy_stats
    return float(2.0 * scipy_stats.t.sf(diff / math.sqrt(ea + eb), dof))
