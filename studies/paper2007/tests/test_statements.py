"""The report's "paper's statements, checked": each verdict follows the records, and flips when
the records say the opposite (synthetic records, no LAMMPS)."""
import pytest

import statements
from statements import AGREES, CONTRADICTS, NOT_MEASURED


def record(**fields):
    base = dict(method=1, series=None, cohesive=True, mu=0.5, rolling=0.0, kappa=1e5, N=1400,
                seed=1, pstar=0.01, equilibrated=True, undamped=False, erate=None, z=3.0,
                z_zero=0.1, phi=0.7, phi_I=0.13, v0=None, k=0, settled=False)
    base.update(fields)
    return base


def method1(phi_coh, phi_nocoh, phi_I=0.13, **more):
    return [record(phi=phi_coh, phi_I=phi_I, **more),
            record(phi=phi_nocoh, phi_I=phi_I, cohesive=False, pstar=None, **more)]


def verdict(check, records):
    return check(records)[0]


def test_cohesion_effect_flips_at_ten_percent():
    assert verdict(statements.cohesion_effect, method1(0.75, 0.80)) == AGREES       # -6 %
    assert verdict(statements.cohesion_effect, method1(0.68, 0.80)) == CONTRADICTS  # -15 %
    # the paper's kappa wins over 1e4 when both are there
    mixed = method1(0.75, 0.80) + [record(phi=0.60, kappa=1e4)]
    assert verdict(statements.cohesion_effect, mixed) == AGREES
    assert verdict(statements.cohesion_effect, []) == NOT_MEASURED


def test_unequilibrated_records_are_not_used():
    rs = method1(0.75, 0.80) + [record(phi=0.5, seed=2, equilibrated=False)]
    assert verdict(statements.cohesion_effect, rs) == AGREES


def test_initial_density_trend_has_the_papers_sign_or_not():
    denser_at_low = [record(phi=0.72, phi_I=0.13), record(phi=0.70, phi_I=0.52)]
    assert verdict(statements.initial_density_trend, denser_at_low) == AGREES
    rising = [record(phi=0.68, phi_I=0.13), record(phi=0.74, phi_I=0.52)]
    assert verdict(statements.initial_density_trend, rising) == CONTRADICTS
    assert verdict(statements.initial_density_trend, rising[:1]) == NOT_MEASURED


def test_uncapped_rate_is_judged_on_the_areal_rate():
    rs = [record(peak_rate_axis=0.045, peak_rate_area=0.16)]
    verdict_, value, _ = statements.uncapped_rate(rs)
    assert verdict_ == AGREES and "0.160" in value and "0.045" in value
    assert verdict(statements.uncapped_rate, [record(peak_rate_axis=0.045,
                                                     peak_rate_area=0.09)]) == CONTRADICTS


def test_cap_effect_needs_about_ten_percent_from_the_low_caps():
    base = [record(phi=0.70)]
    ten = base + [record(phi=0.63, erate=0.05), record(phi=0.62, erate=0.015),
                  record(phi=0.69, erate=0.10)]
    assert verdict(statements.cap_effect, ten) == AGREES
    three = base + [record(phi=0.68, erate=0.05), record(phi=0.67, erate=0.015)]
    assert verdict(statements.cap_effect, three) == CONTRADICTS
    assert verdict(statements.cap_effect, base) == NOT_MEASURED


def test_coordination_of_the_two_methods():
    m1 = [record(phi=0.70, z=3.00, phi_I=0.36)]
    similar = m1 + [record(method=2, series="A", phi=0.50, z=3.05, phi_I=0.36)]
    assert verdict(statements.method_coordination, similar) == AGREES
    apart = m1 + [record(method=2, series="A", phi=0.50, z=3.30, phi_I=0.36)]
    assert verdict(statements.method_coordination, apart) == CONTRADICTS


def test_method2_looser_than_method1():
    m1 = [record(phi=0.70, phi_I=0.36)]
    def a(pstar, phi):
        return record(method=2, series="A", pstar=pstar, phi=phi, phi_I=0.36)
    assert verdict(statements.method2_looser, m1 + [a(0.0, 0.361), a(0.01, 0.50)]) == AGREES
    assert verdict(statements.method2_looser, m1 + [a(0.0, 0.361), a(0.01, 0.66)]) == CONTRADICTS
    assert verdict(statements.method2_looser, m1 + [a(0.0, 0.45), a(0.01, 0.50)]) == CONTRADICTS


def test_zero_force_fraction_order():
    def a(rolling, pstar, z0):
        return record(method=2, series="A", rolling=rolling, pstar=pstar, z=3.0, z_zero=z0)
    papers = [a(0.0, 0.0, 0.3), a(0.005, 0.0, 0.2), a(0.0, 0.01, 0.1), a(0.005, 0.01, 0.05)]
    assert verdict(statements.zero_force_fraction, papers) == AGREES
    more_with_rr = [a(0.0, 0.0, 0.2), a(0.005, 0.0, 0.3), a(0.0, 0.01, 0.1), a(0.005, 0.01, 0.05)]
    assert verdict(statements.zero_force_fraction, more_with_rr) == CONTRADICTS


def test_coordination_rises_with_v0_or_not():
    def v(v0, z):
        return record(method=2, series="V0A", v0=v0, z=z, pstar=0.0)
    assert verdict(statements.coordination_with_v0, [v(0.95, 2.5), v(9.5, 3.0)]) == AGREES
    assert verdict(statements.coordination_with_v0, [v(0.95, 3.1), v(9.5, 3.0)]) == CONTRADICTS


def test_series_a_with_rr_is_the_v0_scan_point_at_its_own_v0():
    def v(v0, z):
        return record(method=2, series="V0A", v0=v0, z=z, pstar=0.0)
    series_a = record(method=2, series="A", v0=9.48, z=3.2, pstar=0.0, rolling=0.005)
    no_rr = record(method=2, series="A", v0=9.48, z=2.0, pstar=0.0, rolling=0.0)
    assert verdict(statements.coordination_with_v0, [v(0.95, 2.5), series_a, no_rr]) == AGREES
    assert verdict(statements.coordination_with_v0,
                   [v(0.95, 2.5), v(95.0, 3.3), dict(series_a, z=3.1)]) == AGREES
    assert verdict(statements.coordination_with_v0,
                   [v(0.95, 2.5), v(95.0, 3.3), dict(series_a, z=3.4)]) == CONTRADICTS
    # another kappa is another scan: a series-A record at kappa 1e4 does not join a 1e5 one
    assert verdict(statements.coordination_with_v0,
                   [v(0.95, 2.5), dict(series_a, kappa=1e4, z=1.0)]) == NOT_MEASURED


def test_frictionless_floppy():
    def f(z, k):
        return record(method=2, series="B-frictionless", pstar=0.0, mu=0.0, z=z, k=k)
    assert verdict(statements.frictionless_floppy, [f(3.6, 40)]) == AGREES
    assert verdict(statements.frictionless_floppy, [f(4.0, 0)]) == CONTRADICTS
    # the state of the paper's dynamics is judged when there is one, the settled one listed
    paper = dict(f(3.7, 30), series="B-frictionless-undamped", equilibrated=False)
    verdict_, value, _ = statements.frictionless_floppy([f(4.0, 0), paper])
    assert verdict_ == AGREES and "settled" in value and "paper's dynamics" in value


def test_fractal_dimension_kept_within_the_spread():
    def fd(pstar, d, seed):
        return record(method=2, series="A", pstar=pstar, dF=d, seed=seed, fit_converged=True)
    kept = [fd(0.0, 1.70, 1), fd(0.0, 1.74, 2), fd(0.01, 1.73, 1), fd(0.01, 1.75, 2)]
    assert verdict(statements.fractal_dimension_kept, kept) == AGREES
    moved = [fd(0.0, 1.70, 1), fd(0.0, 1.71, 2), fd(0.01, 1.85, 1), fd(0.01, 1.86, 2)]
    assert verdict(statements.fractal_dimension_kept, moved) == CONTRADICTS


def test_blob_size_of_the_order_of_ten_diameters():
    def a(xi):
        return record(method=2, series="A", pstar=0.01, xi=xi, fit_converged=True)
    assert verdict(statements.blob_size, [a(8.0), a(12.0)]) == AGREES
    assert verdict(statements.blob_size, [a(1.4), a(1.6)]) == CONTRADICTS


def test_section_lists_every_statement_with_escaped_cells():
    text = statements.statements_section(method1(0.75, 0.80))
    rows = [line for line in text.splitlines() if line.startswith("| III") or
            line.startswith("| IV") or line.startswith("| V") or line.startswith("| abstract")]
    assert len(rows) == len(statements.CHECKS)
    for row in rows:   # five cells: no unescaped | inside a cell
        assert len(row.replace("\\|", "").split("|")) == 7, row
    assert "1 agree" in text


@pytest.mark.parametrize("check", [c for _, _, c in statements.CHECKS])
def test_every_check_says_not_measured_without_records(check):
    assert check([])[0] == NOT_MEASURED
