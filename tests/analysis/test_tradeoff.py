"""The speed-accuracy report from synthetic trade_m1 records: deviations in units of the
reference's seed spread, the within-2-sd verdict, free knobs, the N = 400 comparison."""
import pytest

from cohesive_disk.reproduction import tradeoff
from tradeoff_records import rec, study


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
    assert tradeoff.knob_of("reference") is None and tradeoff.knob_of("paper") is None


def series_a(kappa, rolling, pstar, seed, z, xi):
    return dict(case=f"m2A_k{kappa:g}", method=2, series="A", N=1400, seed=seed, stage="P001",
                kappa=kappa, rolling=rolling, pstar=pstar, equilibrated=True, error=None,
                erate=None, phi=0.36 + 1e-5 * seed, z=z, z_zero=0.1, x_k=[0, 0.1, 0.3, 0.4],
                h=10, dF=1.8, xi=xi, Rw=3.0, steps=1e6, wall_s=10.0)


def test_series_a_kappa_against_the_paper_kappa():
    rs = [series_a(1e5, 0.005, 0.01, 1, 3.0, 1.0), series_a(1e5, 0.005, 0.01, 2, 3.2, 1.2),
          series_a(1e4, 0.005, 0.01, 1, 3.5, 1.1), series_a(1e4, 0.005, 0.01, 2, 3.5, 1.1),
          series_a(1e4, 0.0, 0.01, 1, 3.5, 1.1)]          # no RR: no reference to compare with
    rows = {(r["rolling"], r["kappa"]): r for r in tradeoff.series_a_kappa(rs)}
    dev = rows[(True, 1e4)]["deviation"]
    assert dev["z"] == pytest.approx(0.4 / (0.2 / 2 ** 0.5))
    assert dev["xi"] == pytest.approx(0.0, abs=1e-9)
    assert rows[(False, 1e4)]["deviation"] == {} and rows[(True, 1e5)]["worst"] is None
    # at P* = 0 the freed cell keeps Phi_I: no deviation of Phi there
    p0 = [dict(r, pstar=0.0) for r in rs]
    assert "phi" not in {(r["rolling"], r["kappa"]): r for r in tradeoff.series_a_kappa(p0)}[
        (True, 1e4)]["deviation"]
    assert "ξ" in tradeoff.series_a_table(tradeoff.series_a_kappa(rs))


def sa_rec(label, seed, pstar, z, xi, rolling=0.005, steps=1e7, case=None):
    rr = "rr" if rolling else "norr"
    return dict(case=case or f"trade_sA_{rr}_{label}_N1400", method=2, series="A", N=1400,
                seed=seed, stage="P001" if pstar else "P0", pstar=pstar, rolling=rolling,
                kappa=1e5, equilibrated=True, error=None, phi=0.5 if pstar else 0.36,
                z=z, z_zero=0.1, x_k=[0, 0.1, 0.3, 0.4], h=10, dF=1.8, xi=xi, Rw=3.0,
                steps=steps, wall_s=steps / 1e4)


def series_a_study():
    rs = []
    for pstar in (0.0, 0.01):
        rs += [sa_rec("reference", s, pstar, z, xi, steps=2e7)
               for s, z, xi in ((1, 2.9, 1.0), (2, 3.0, 1.2), (3, 3.1, 1.1))]
        rs += [sa_rec("dt_divisor20", s, pstar, z, 1.1, steps=4e6)
               for s, z in ((1, 3.0), (2, 3.05), (3, 2.95))]
        # the reproduction's series A at the paper's kappa: the "paper" setting (two seeds)
        rs += [sa_rec(None, s, pstar, 3.6, 1.1, steps=1e7,
                      case="m2A_phi0.36_mu0.5_rr_N1400_k1e+05") for s in (1, 2)]
    # no trade records without RR: its reproduction records make no case of the study
    rs += [sa_rec(None, 1, 0.01, 3.0, 1.0, rolling=0.0, case="m2A_phi0.36_mu0.5_norr_N1400_k1e+05")]
    return rs


def test_series_a_cases_compare_the_structure_and_take_paper_from_the_reproduction():
    rows = tradeoff.comparison(series_a_study())
    groups = {r["group"] for r in rows}
    assert groups == {"series A, RR, P* = 0", "series A, RR, P* = 0.01"}
    by = {(r["group"], r["label"]): r for r in rows}
    paper = by[("series A, RR, P* = 0.01", "paper")]
    assert paper["seeds"] == 2 and paper["reference"][1] == "reference"
    assert paper["deviation"]["z"] == pytest.approx(6.0)          # 3.6 against 3.0 +- 0.1
    assert not paper["within"]
    fast = by[("series A, RR, P* = 0.01", "dt_divisor20")]
    assert fast["within"] and fast["speedup"] == pytest.approx(5.0)
    assert fast["deviation"]["xi"] == pytest.approx(0.0, abs=1e-9)   # the structure compared
    assert "phi" in fast["deviation"]
    assert "phi" not in by[("series A, RR, P* = 0", "dt_divisor20")]["deviation"]


def test_fast_must_be_within_in_series_a_too(tmp_path):
    from cohesive_disk.reproduction import presets
    rs = study() + [rec("dt_divisor20", s, p, 20.0) for s, p in ((1, 0.705), (2, 0.715), (3, 0.71))]
    assert presets.fast_setting(tradeoff.comparison(rs))[0] == "dt_divisor20"
    # series A measured: dt_divisor20 is within there, still fast
    both = rs + series_a_study()
    assert presets.fast_setting(tradeoff.comparison(both))[0] == "dt_divisor20"
    # series A's tau/20 off by 5 sd in z: the next cheapest setting within everywhere is
    # not measured in series A, so none is fast
    off = [dict(r, z=r["z"] + 0.5) if "dt_divisor20" in r["case"] and "sA" in r["case"] else r
           for r in both]
    assert presets.fast_setting(tradeoff.comparison(off)) is None
    text = tradeoff.write_tradeoff(both, path=tmp_path / "tradeoff.md")
    assert "| series A, RR, P* = 0.01 | dt_divisor20 |" in text


def test_a_knob_that_saves_nothing_is_no_free_speed():
    """A setting whose cost is the reference's up to the chance of its step counts (speed-up
    1.004, within) does not make its knob free speed; one 10 % cheaper does."""
    rows = [dict(label="erate0.1", speedup=1.004, within=True),
            dict(label="erate0.05", speedup=0.93, within=False),
            dict(label="dt_divisor50", speedup=2.0, within=True),
            dict(label="tolerance0.001", speedup=1.1, within=True)]
    assert tradeoff.free_knobs(rows) == ["dt_divisor", "tolerance"]


def test_a_case_whose_reference_has_one_seed_judges_nothing_yet():
    """A series-A case with one reference seed (no spread): its settings have no deviation and
    within None; dt_divisor20, within in method 1, stays fast and dt_divisor a free knob."""
    from cohesive_disk.reproduction import presets
    rs = study() + [rec("dt_divisor20", s, p, 20.0) for s, p in ((1, 0.705), (2, 0.715), (3, 0.71))]
    one = [r for r in series_a_study() if r["seed"] == 1]
    rows = tradeoff.comparison(rs + one)
    lone = [r for r in rows if r["group"].startswith("series A")]
    assert lone and all(r["within"] is None and r["deviation"] == {} for r in lone)
    assert presets.fast_setting(rows)[0] == "dt_divisor20"
    assert "dt_divisor" in tradeoff.free_knobs(rows)


def test_an_observable_one_reference_seed_gives_has_no_spread():
    """<R>_w missing from two of the three reference seeds (their holes percolate): that
    observable has no spread, so it takes no deviation (not an infinite one) and judges
    nothing; the other observables still do."""
    rs = series_a_study()
    rs = [dict(r, Rw=None) if "reference" in r["case"] and r["seed"] > 1 else r for r in rs]
    rs = [dict(r, Rw=9.0) if "dt_divisor20" in r["case"] else r for r in rs]
    rows = {(r["group"], r["label"]): r for r in tradeoff.comparison(rs)}
    fast = rows[("series A, RR, P* = 0.01", "dt_divisor20")]
    assert "Rw" not in fast["deviation"] and "z" in fast["deviation"]
    assert fast["within"] and fast["worst"] < 2


def test_welch_p_is_that_of_scipys_welch_test_and_handles_no_spread():
    """welch_p against scipy.stats.ttest_ind(equal_var=False), an independent implementation;
    no spread on either side: 1 for equal means, 0 otherwise; fewer than two values: None."""
    from scipy import stats
    a, b = [0.70, 0.72, 0.71], [0.75, 0.76, 0.74, 0.78]
    assert tradeoff.welch_p(a, b) == pytest.approx(
        stats.ttest_ind(a, b, equal_var=False).pvalue, rel=1e-12)
    assert tradeoff.welch_p([1.0, 1.0], [1.0, 1.0, None]) == 1.0
    assert tradeoff.welch_p([1.0, 1.0], [2.0, 2.0]) == 0.0
    assert tradeoff.welch_p([1.0], [1.0, 2.0]) is None


def test_distinguishable_corrects_for_the_number_of_observables():
    """Bonferroni: with ten observables a p of 0.01 is not enough at 0.05 (0.01 > 0.005), one
    of 0.001 is; with one observable 0.01 is."""
    ten = {f"o{k}": 0.5 for k in range(9)}
    assert tradeoff.distinguishable(dict(ten, x=0.01)) is False
    assert tradeoff.distinguishable(dict(ten, x=0.001)) is True
    assert tradeoff.distinguishable({"x": 0.01}) is True
    assert tradeoff.distinguishable({}) is None


def test_the_study_reports_whether_welchs_test_tells_a_setting_apart():
    """kappa 1e4 (0.75 +- 0.01 against 0.71 +- 0.01) differs; dt/50 (0.71 +- 0.005) does not;
    the reference does not differ from itself."""
    rows = tradeoff.comparison(study())
    assert row(rows, "kappa10000")["distinguishable"] is True
    assert row(rows, "dt_divisor50")["distinguishable"] is False
    assert row(rows, "reference")["distinguishable"] is False
