"""Tables of the reproduction report built from synthetic records."""
from cohesive_disk.reproduction import report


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
