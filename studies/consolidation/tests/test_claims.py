"""The report's criteria on hand-made curves whose answer is known: a piecewise-linear Phi(log P)
with known breakpoints, an e(log P) line with a known slope, known ratios, spreads and
merges."""
import numpy as np
import pytest

import claims

# 3 points per decade from P* = 0.01 to 100, x = log10 P*
X = np.linspace(-2, 2, 13)


def piecewise(x, start, end, slope, phi0=0.5):
    """Flat, then rising at `slope` per decade from x = start to x = end, then flat."""
    return phi0 + slope * (np.clip(x, start, end) - start)


def test_regimes_are_located_at_the_breakpoints_of_a_piecewise_linear_curve():
    phi = piecewise(X, X[3], X[9], 0.1)          # breakpoints at P* = 0.1 and 10
    found = claims.regimes(X, phi)
    assert found["I"] == (0, 3) and found["II"] == (3, 9) and found["III"] == (9, 12)
    assert claims.three_regimes(found)
    assert found["slopes"][3:9] == pytest.approx(0.1)


def test_a_curve_steep_from_its_start_has_no_regime_one():
    found = claims.regimes(X, piecewise(X, X[0], X[6], 0.2))
    assert found["I"] is None and found["II"] == (0, 6) and found["III"] == (6, 12)
    assert not claims.three_regimes(found)


def test_a_flat_curve_has_no_regime_two():
    found = claims.regimes(X, piecewise(X, X[0], X[12], 0.005))      # below the threshold
    assert found["II"] is None and not claims.three_regimes(found)


def test_the_fit_of_a_line_recovers_its_slope_and_a_curve_is_not_linear():
    fit = claims.linear_fit(X[3:10], 0.9 - 0.17 * X[3:10])
    assert fit["slope"] == pytest.approx(-0.17) and fit["intercept"] == pytest.approx(0.9)
    assert fit["rms"] < 1e-12 and claims.is_linear(fit)
    bent = claims.linear_fit(X, np.where(X < 0, 0.0, X ** 2))
    assert not claims.is_linear(bent) and bent["rms"] > 0.1


def test_ratios_are_per_seed():
    values, s = claims.ratios([100.0, 200.0, None], [3000.0, 4000.0, 1.0])
    assert values == [30.0, 20.0, None] and s.n == 2 and s.mean == 25.0


def test_plastic_steps_and_the_recovered_fraction():
    assert claims.plastic_steps([0.5, 0.5005, 0.6, 0.6, 0.7]) == [2, 4]
    assert claims.recovered_fraction(0.5, 0.7, 0.69) == pytest.approx(0.05)
    assert claims.recovered_fraction(0.5, 0.5, 0.5) is None


def test_the_spread_ratio_and_the_decrease():
    assert claims.spread_ratio([0.45, 0.50, 0.55], [0.79, 0.80, 0.81]) == pytest.approx(0.2)
    diff, err, down = claims.decreases([10.0, 11.0, 12.0], [5.0, 5.5, 6.0])
    assert diff == pytest.approx(-5.5) and down
    assert claims.decreases([10.0, 11.0, 12.0], [10.0, 12.0, 11.0])[2] is False


def test_two_curves_merge_from_the_first_point_after_which_they_stay_close():
    distance = [0.06, 0.04, 0.005, 0.02, 0.004, 0.003]
    assert claims.merge_index(distance, [0.01] * 6) == 4
    assert claims.merge_index([0.0, 0.05], [0.01, 0.01]) is None


def test_means_differ_by_welch():
    assert claims.differ([0.50, 0.51, 0.49], [0.60, 0.61, 0.59])[1] is True
    assert claims.differ([0.50, 0.51, 0.49], [0.50, 0.49, 0.51])[1] is False
    assert claims.differ([0.5], [0.6]) == (None, None)


def test_a_fractal_range_needs_a_converged_resolved_cut_off_above_one_diameter():
    assert claims.fractal_xi(1.6, True, True) == 1.6
    assert claims.fractal_xi(0.79, True, True) is None       # below a: no range between a and xi
    assert claims.fractal_xi(5.0, False, True) is None       # the fit did not converge
    assert claims.fractal_xi(5.0, True, False) is None       # cut-off beyond the cell
    assert claims.fractal_xi(None, True, True) is None


def test_the_fractal_range_vanishes_from_the_first_stage_where_no_seed_keeps_one():
    assert claims.range_vanishes([[1.6, 1.5], [None, 1.2], [None, None], [None, None]]) == 2
    assert claims.range_vanishes([[1.6, 1.5], [None, None], [1.1, None]]) is None   # back again
    assert claims.range_vanishes([[1.6, None, None], [None, None, None]]) is None  # not most
    assert claims.range_vanishes([[1.6, 1.5], [1.4, 1.3]]) is None
