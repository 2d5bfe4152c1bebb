"""The speed-accuracy report from synthetic trade_m1 records: deviations in units of the
reference's seed spread, the within-2-sd verdict, free knobs, the N = 400 comparison."""
import pytest

from cohesive_disk.reproduction import tradeoff


def rec(label, seed, phi, wall, n=1400, phi_I=0.13, z=3.0):
    return dict(case=f"trade_m1_phi{phi_I}_{label}_N{n}", seed=seed, phi=phi, z=z,
                z_zero=0.1, x_k=[0, 0.1, 0.3, 0.4, 0.2], h=100, N=n, wall_s=wall, steps=1e5,
                equilibrated=True, error=None)


def study():
    rs = [rec("reference", s, p, 100.0) for s, p in ((1, 0.70), (2, 0.72), (3, 0.71))]
    rs += [rec("dt_divisor50", s, p, 50.0) for s, p in ((1, 0.705), (2, 0.715), (3, 0.71))]
    rs += [rec("kappa10000", s, p, 30.0) for s, p in ((1, 0.75), (2, 0.76), (3, 0.74))]
    rs += [rec("n400", s, p, 20.0, n=400) for s, p in ((1, 0.69), (2, 0.73), (3, 0.71))]
    rs += [rec("kappa1e+06", s, p, 80.0, n=400) for s, p in ((1, 0.70), (2, 0.72), (3, 0.72))]
    return rs


def row(rows, label):
    return next(r for r in rows if r["label"] == label)


def test_deviation_in_units_of_the_reference_spread():
    rows = tradeoff.comparison(study())
    assert row(rows, "reference")["worst"] == 0.0
    # kappa 1e4: mean 0.75 against 0.71 +- 0.01: 4 sd
    assert row(rows, "kappa10000")["deviation"]["phi"] == pytest.approx(4.0)
    assert not row(rows, "kappa10000")["within"]
    assert row(rows, "dt_divisor50")["within"]
    assert row(rows, "dt_divisor50")["speedup"] == pytest.approx(2.0)


def test_kappa_1e6_is_compared_with_the_setting_at_its_own_N():
    rows = tradeoff.comparison(study())
    k6 = row(rows, "kappa1e+06")
    assert k6["reference"][1:] == ("n400", 400)
    assert k6["deviation"]["phi"] == pytest.approx(abs(0.7133333 - 0.71) / 0.02, rel=1e-4)


def test_free_knobs_and_the_report(tmp_path):
    rows = tradeoff.comparison(study())
    assert tradeoff.free_knobs(rows) == ["dt_divisor"]
    text = tradeoff.write_tradeoff(study(), path=tmp_path / "tradeoff.md")
    assert "free speed" in text and "dt_divisor" in text and "kappa10000" in text


def test_knob_of_labels():
    assert tradeoff.knob_of("dt_divisor20") == "dt_divisor"
    assert tradeoff.knob_of("mass_scale0.1") == "mass_scale"
    assert tradeoff.knob_of("kappa1e+06") == "kappa"
    assert tradeoff.knob_of("reference") is None
