"""The report from hand-made path records whose answers are known (tests/synthetic_paths.py):
the regimes at their breakpoints, the moduli ratio (100 for B ~ P*^(1/2) over 4 decades), the
recovered fraction of an elastic unloading, the spread forgotten, the A-B merge at P* = 10,
Phi at the top against a cohesionless reference that agrees and one that does not; then the
whole report and its figures regenerated from record files alone."""
import pytest

import report
import synthetic_paths as syn

SEEDS = [1, 2, 3]


@pytest.fixture
def records(tmp_path):
    paths, samples = tmp_path / "paths", tmp_path / "samples"
    syn.write(paths, "A_norr_N1400", SEEDS, [-0.02, 0.0, 0.02])
    syn.write(paths, "B_norr_N1400", SEEDS, [0.04, 0.05, 0.06])      # denser, forgets at 10
    syn.write(paths, "A_rr_N1400", SEEDS, [-0.02, 0.0, 0.02], rolling=0.005)
    syn.write_reference(samples, "M1c_norr_N1400", 0.0, [0.695, 0.700, 0.705])
    syn.write_reference(samples, "M1c_rr_N1400", 0.005, [0.795, 0.800, 0.805])
    return tmp_path


def claims_of(records):
    paths = report.with_moduli(report.read_paths(records / "paths"), {})
    refs = report.references(report.read_paths(records / "samples"))
    rows = [r for case, seeds in sorted(paths.items())
            for r in report.case_claims(case, seeds, refs)] + report.cross_claims(paths)
    return {(r[0], r[1].split()[0]): (r[3], r[4]) for r in rows}


def test_the_verdicts_of_curves_with_known_answers(records):
    c = claims_of(records)
    measured, verdict = c[("three regimes of Φ(P*)", "A_norr_N1400")]
    assert verdict == "holds" and "I P* 0.01–0.1; II P* 0.1–10; III P* 10–100" in measured
    assert "steepest 0.100 per decade" in measured       # syn.SLOPE
    assert c[("e linear in log10 P* in regime II", "A_norr_N1400")][1] == "holds"
    assert c[("the moduli grow by a large factor (B)", "A_norr_N1400")] == (
        "100.0 ± 0.0 (3 seeds; prestressed stiffness not positive at the top in 0)", "holds")
    # elastic unloading from 1 to 0.01: 2 decades x 1e-4 over the compaction 0.1: 0.002
    assert c[("compaction irreversible (unloading from P* 1)", "A_norr_N1400")] == (
        "0.002 ± 0.000", "holds")
    assert c[("the seed spread of Φ shrinks (the initial state forgotten)",
              "A_norr_N1400")][1] == "holds"
    assert c[("the fractal range (ξ) shrinks", "A_norr_N1400")][1] == "holds"
    assert c[("plastic steps change the contact network little", "A_norr_N1400")][1] == "holds"
    measured, verdict = c[("Φ at the highest P* is that of cohesionless packs", "A_norr_N1400")]
    assert verdict == "holds" and "0.7000 ± 0.0050 (3 seeds)" in measured
    assert c[("Φ at the highest P* is that of cohesionless packs", "A_rr_N1400")][1] \
        == "contradicted"
    measured, verdict = c[("series A against series B (regime I's memory)", "A_norr_N1400")]
    assert verdict == "merge" and "ΔΦ -0.0500" in measured and "from P* 10 on" in measured
    assert "(within at 4 of 13 loading stages)" in measured     # P* 10, 21.5, 46.4, 100
    assert c[("series A against series B (regime I's memory)", "A_rr_N1400")][1] \
        == "not measured"
    assert c[("RR against no RR", "A_norr_N1400")][1] == "merge"


def test_the_size_effect_is_measured_where_n5600_has_paths(records):
    c = claims_of(records)
    assert c[("N = 1400 against N = 5600 (the size effect)", "A_norr_N1400")] == (
        "A_norr_N5600: no record", "not measured")
    # the same curve at N = 5600 (its seeds' offsets halved): it merges everywhere
    syn.write(records / "paths", "A_norr_N5600", [1, 2], [-0.01, 0.01])
    c = claims_of(records)
    measured, verdict = c[("N = 1400 against N = 5600 (the size effect)", "A_norr_N1400")]
    assert verdict == "merge" and "from P* 0.01 on" in measured
    # N = 5600 is without RR only: no RR-against-no-RR row for it
    assert ("RR against no RR", "A_norr_N5600") not in c


def test_each_verdict_says_whether_one_seed_left_out_changes_it(records):
    syn.write(records / "paths", "A_norr_N5600", [1, 2], [-0.01, 0.01])
    paths = report.with_moduli(report.read_paths(records / "paths"), {})
    refs = report.references(report.read_paths(records / "samples"))
    rows = [r for case, seeds in sorted(paths.items())
            for r in report.case_claims(case, seeds, refs)] + report.cross_claims(paths)
    robust = {report.row_key(r): k for r, k in zip(rows, report.leave_one_out(paths, refs, rows))}
    # the synthetic seeds differ only by their memory of the start: any 2 of the 3 give
    # every verdict of the 3
    assert robust[("the seed spread of Φ shrinks (the initial state forgotten)",
                   "A_norr_N1400")] == "3 of 3 the same"
    # the size effect merges with 2 seeds of N = 5600 and of N = 1400 alike; with one seed of
    # N = 5600 its standard error is gone: undecided
    assert robust[("N = 1400 against N = 5600 (the size effect)",
                   "A_norr_N1400 vs A_norr_N5600")] == (
        "3 of 5 the same (undecided without A_norr_N5600 s1, A_norr_N5600 s2)")
    # a case's own rows name the seed alone
    assert robust[("the seed spread of Φ shrinks (the initial state forgotten)",
                   "A_norr_N5600")] == "0 of 2 the same (undecided without s1, s2)"


def test_a_packing_still_compacting_at_the_top_contradicts_regime_three(records, tmp_path):
    syn.BREAKS, saved = (-1.0, 2.0), syn.BREAKS
    try:
        syn.write(tmp_path / "steep", "A_norr_N1400", SEEDS, [-0.02, 0.0, 0.02])
    finally:
        syn.BREAKS = saved
    seeds = report.read_paths(tmp_path / "steep")["A_norr_N1400"]
    rows = {r[0]: r for r in report.case_claims("A_norr_N1400", seeds, {})}
    assert rows["three regimes of Φ(P*)"][4] == "contradicted"
    assert "III none" in rows["three regimes of Φ(P*)"][3]
    assert rows["Φ at the highest P* is that of cohesionless packs"][4] == "not measured"


def test_the_report_and_its_figures_regenerate_from_the_record_files(records, tmp_path):
    (records / "paths" / "A_norr_N1400" / "s9.json").write_text(
        '[{"case": "A_norr_N1400", "seed": 9, "stage": null, "error": "ERROR: lost atoms"}]')
    out = tmp_path / "report"
    report.main(["--paths", str(records / "paths"), "--samples", str(records / "samples"),
                 "--to", str(out)])
    text = (out / "report.md").read_text()
    assert "| three regimes of Φ(P*) | A_norr_N1400 (3 seeds) |" in text
    assert "left out): A_norr_N1400 seed 9: ERROR: lost atoms." in text
    assert "## B_norr_N1400" in text and "| 37 | 0.01 | unload | 3 |" in text
    for name in ("phi_e.png", "moduli.png", "xi_z.png", "pN.png"):
        assert (out / "figures" / name).stat().st_size > 10000
    report.main(["--paths", str(records / "paths"), "--samples", str(records / "samples"),
                 "--to", str(tmp_path / "again")])
    assert (tmp_path / "again" / "report.md").read_text() == text


def test_the_cap_check_table_compares_the_lower_cap_with_the_seed_spread(records, tmp_path):
    """Two stages re-run with a lower cap (hand-made cap_check records): the table gives the
    largest changes, Phi's in seed standard deviations of the case's paths at those stages."""
    paths = report.with_moduli(report.read_paths(records / "paths"), {})
    seeds = paths["A_rr_N1400"]
    sd = {k: report.summarize([report.value(next(r for r in rs if r["stage"] == k), "phi")
                               for rs in seeds.values()]).std for k in (2, 3)}

    def check(stage, dphi, dz, db):
        full = dict(phi=0.6, z=3.0, steps=4800000, bulk=100.0, shear=50.0)
        low = dict(phi=0.6 + dphi, z=3.0 + dz, steps=1270000, bulk=100.0 + db, shear=50.0)
        return dict(case="A_rr_N1400", run_folder="runs/A_rr_N1400/s3/path", stage=stage,
                    cap=1200000, full_cap=4700000, full=full, low=low)
    checks = [check(2, 1e-4, 0.0, -2.0), check(3, -3e-4, 0.01, 1.0)]
    (row,) = report.cap_check_rows(checks, paths)
    assert row[:5] == ["A_rr_N1400", "1.2e+06", "4.7e+06", 2, 1]
    assert row[7] == f"0.0003 ({3e-4 / ((sd[2] + sd[3]) / 2):.2g} sd)"
    assert row[8].startswith("0.01 (") and row[9] == "0.02" and row[10] == "0"
    # without path records of the case there is no spread to compare with
    (alone,) = report.cap_check_rows(checks, {})
    assert alone[7].endswith("(no seed spread recorded)")
    folder = tmp_path / "cap_check"
    folder.mkdir()
    (folder / "A_rr_s3.json").write_text(report.json.dumps(checks))
    out = tmp_path / "report"
    report.main(["--paths", str(records / "paths"), "--cap-check", str(folder), "--to", str(out)])
    assert "## The paths' step cap (RR, N = 5600)" in (out / "report.md").read_text()
