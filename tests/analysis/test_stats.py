"""cohesive_disk.stats and cohesive_disk.markdown: the one statistics helper and its NaN policy."""
import math

import numpy as np
import pytest

from cohesive_disk.markdown import mean_std_cell, table
from cohesive_disk.stats import summarize, welch_p


def test_summary_against_numpy():
    v = [0.81, 0.79, 0.84, 0.80]
    s = summarize(v)
    assert s.n == 4
    assert s.mean == pytest.approx(np.mean(v), rel=1e-15)
    assert s.std == pytest.approx(np.std(v, ddof=1), rel=1e-15)
    assert s.sem == pytest.approx(np.std(v, ddof=1) / 2.0, rel=1e-15)


def test_none_and_nan_are_missing_not_counted():
    s = summarize([1.0, None, float("nan"), 3.0, np.nan])
    assert (s.n, s.mean, s.std) == (2, 2.0, math.sqrt(2.0))


def test_undefined_statistics_are_none_never_nan():
    assert summarize([]) == (0, None, None, None)
    assert summarize([None, float("nan")]) == (0, None, None, None)
    assert summarize([4.0]) == (1, 4.0, None, None)


def test_welch_p_matches_scipy():
    from scipy import stats
    a, b = [1.0, 1.2, 0.9, 1.1], [1.5, 1.4, 1.7]
    assert welch_p(a, b) == pytest.approx(stats.ttest_ind(a, b, equal_var=False).pvalue,
                                          rel=1e-10)
    assert welch_p([1.0], b) is None
    assert welch_p([2.0, 2.0], [2.0, 2.0]) == 1.0
    assert welch_p([2.0, 2.0], [3.0, 3.0]) == 0.0


def test_mean_std_cell_and_table():
    assert mean_std_cell([1.0, 2.0, 3.0]) == "2.000 ± 1.000"
    assert mean_std_cell([0.5, None]) == "0.500 (1)"
    assert mean_std_cell([None, float("nan")]) == "—"
    assert mean_std_cell([2e5, 4e5]) == "3.00e+05 ± 1.41e+05"
    assert table([[1, "a"]], ["n", "x"]) == "| n | x |\n|---|---|\n| 1 | a |"
