"""Tables of the paper study's report built from synthetic records."""
import report


def stage_record(case, stage, pstar, phi, undamped=False, settled=False):
    return dict(case=case, seed=1, stage=stage, pstar=pstar, method=2, N=1400, phi=phi, z=3.0,
                z_zero=0.1, h=14, steps=1e6, equilibrated=True, settled=settled,
                undamped=undamped)


def test_undamped_stages_sit_beside_the_same_stage_of_their_twin():
    """A method-2 sample on the paper's dynamics alone: its P* = 0 row beside the settled
    twin's P* = 0 record, its P* = 0.01 row beside the twin's P* = 0.01 one (not both beside the
    twin's last record)."""
    records = [stage_record("m2A_x", "P0", 0.0, 0.36), stage_record("m2A_x", "P001", 0.01, 0.50,
                                                                     settled=True),
               stage_record("m2A_x_undamped", "P001", 0.01, 0.49, undamped=True),
               stage_record("m2A_x_undamped", "P0", 0.0, 0.361, undamped=True)]
    rows = [line for line in report.undamped_table(records).splitlines()
            if line.startswith("| m2A_x |")]
    assert len(rows) == 2
    p0, p001 = rows       # in the order of the pressure
    assert "| P0 |" in p0 and "0.3610" in p0 and "0.3600" in p0 and "0.5000" not in p0
    assert "| P001 |" in p001 and "0.4900" in p001 and "0.5000" in p001


def test_withdrawn_records_sit_beside_the_re_run_of_their_stage():
    """A record withdrawn for its lost contact history beside the re-run of the same sample and
    stage; a sample not run again yet says so."""
    lost = [dict(stage_record("m2A_x", "P0", 0.0, 0.36), z_zero=1.014),
            dict(stage_record("m2A_y", "P001", 0.01, 0.52), z_zero=0.2),
            dict(stage_record("m2A_z", "P0", 0.0, None), error="STOP: capped")]
    records = [dict(stage_record("m2A_x", "P0", 0.0, 0.36), z_zero=0.31),
               dict(stage_record("m2A_x", "P001", 0.01, 0.5), z_zero=0.9)]
    rows = {line.split("|")[1].strip(): line
            for line in report.history_loss_table(lost, records).splitlines()
            if line.startswith("| m2A_")}
    assert "1.014 → 0.310" in rows["m2A_x"] and "| yes |" in rows["m2A_x"]
    assert "0.200 → —" in rows["m2A_y"] and "not yet" in rows["m2A_y"]
    assert "m2A_z" not in rows
    assert report.history_loss_table([], records) == "No withdrawn records."


def test_the_settled_minus_undamped_difference_per_table():
    """Two samples of one table, each on both dynamics: the difference main − paper's per field,
    mean ± sd over the pairs, with the criterion counts of each side; a stage without a twin is
    left out."""
    base = dict(method=2, series="A", rolling=0.005, kappa=1e5)
    records = []
    for seed, (zm, zu) in ((1, (3.10, 3.00)), (2, (3.30, 3.00))):
        records += [dict(stage_record("m2A_x", "P001", 0.01, 0.50, settled=True), seed=seed,
                         z=zm, **base),
                    dict(stage_record("m2A_x_undamped", "P001", 0.01, 0.48, undamped=True),
                         seed=seed, z=zu, equilibrated=seed == 1, **dict(base,
                                                                          series="A-undamped"))]
    records.append(dict(stage_record("m2A_y_undamped", "P0", 0.0, 0.36, undamped=True), **base))
    rows = [line for line in report.undamped_difference_table(records).splitlines()
            if line.startswith("| 2 |")]
    assert len(rows) == 1
    cells = [c.strip() for c in rows[0].split("|")[1:-1]]
    assert cells[:9] == ["2", "A", "coh", "RR μr=0.005a", "1e+05", "P001", "2", "1", "2"]
    assert cells[9] == "0.020 ± 0.000"          # ΔΦ
    assert cells[10] == "0.200 ± 0.141"         # Δz: 0.1 and 0.3
    assert cells[11] == "0.000 ± 0.000"         # Δz0


def test_series_a_on_the_paper_s_dynamics_sits_with_the_systematic_series():
    """Series A run undamped (series A-undamped) is a row group of the method-2 tables, not of
    the table of V0 scans and extreme parameters."""
    r = dict(stage_record("m2A_x_undamped", "P0", 0.0, 0.36, undamped=True), series="A-undamped",
             phi_I=0.36, mu=0.5, rolling=0.005, kappa=1e5, z_plus=1.0, z_minus=1.0)
    assert "| A-undamped |" in report.method2_tables([r])
    assert "A-undamped" not in report.special_tables([r])
