"""examples/consolidation/in.consolidation: a pressure path from a sample's restart file, one
stage per pressure, each ending on the equilibrium criterion, with one table line per stage.

At reduced size: a load/unload cycle P* 0.01 -> 1 -> 0.01 of a loose cohesive packing
(method 1, N = 100, Phi 0.699 at P* = 0.01), whose table is checked against the states it wrote (Phi from the disks
and the cell, z and sigma_xy from cd-forces on the written pair forces) and whose unloading
does not give Phi back (irreversibility); and the same cycle of a crystal (equal disks on a
hexagonal lattice), which is elastic: Phi returns to its loading value within 1e-6."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

from cohesive_disk import read_state
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk.state_change import read_table
from lammps_runner import ENV, LMP, ROOT, requires_lammps

pytestmark = requires_lammps

EXAMPLES = os.path.join(ROOT, "examples")
BIN = os.path.join(ENV.get("COHESIVE_DISK_BUILD", os.path.join(ROOT, "build")), "bin")
CYCLE = "0.01 1 0.01"
FAST = dict(max_steps=200000, settle_damping=1.0, settle_steps=100000, ramp_time=2)


def lammps(folder, script, **variables):
    cmd = [LMP, "-in", os.path.join(EXAMPLES, script), "-log", "log.lammps", "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    proc = subprocess.run(cmd, cwd=folder, env=ENV, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:]
    return open(os.path.join(folder, "log.lammps")).read()


def cd_forces(prefix):
    out = subprocess.run([os.path.join(BIN, "cd-forces"), "--atoms", prefix + ".atoms",
                          "--contacts", prefix + ".contacts", "--json", prefix + "_forces.json"],
                         capture_output=True, text=True, env=ENV)
    assert out.returncode == 0, out.stderr
    return json.load(open(prefix + "_forces.json"))


def path_from(folder, data, **extra):
    """in.method1 to equilibrium at P* = 0.01 (its restart file), then the cycle."""
    lammps(folder, "method1/in.method1", data=data, out="m1", mur=0, **FAST)
    lammps(folder, "consolidation/in.consolidation", restart="m1.restart", out="path",
           path=CYCLE, mur=0, **FAST, **extra)
    return read_table(os.path.join(folder, "path.table"))


@pytest.fixture(scope="module")
def loose(tmp_path_factory):
    folder = tmp_path_factory.mktemp("loose")
    pos, diam, side = make_istate(100, 0.36, 1)
    write_data(folder / "is.data", pos, diam, side)
    return str(folder), path_from(str(folder), "is.data")


def hexagonal_data(path, nx=8, ny=8, d=1.0):
    """Equal disks (diameter d = a, mass 1) touching on a hexagonal lattice in a rectangular
    periodic cell nx d by ny d sqrt(3)/2 (ny even)."""
    dy = d * math.sqrt(3) / 2
    pos = [((i + 0.5 * (j % 2) + 0.25) * d, (j + 0.5) * dy) for j in range(ny) for i in range(nx)]
    density = 1.0 / (4.0 / 3.0 * math.pi * (d / 2) ** 3)
    with open(path, "w") as fh:
        fh.write(f"hexagonal crystal\n\n{len(pos)} atoms\n1 atom types\n\n0 {nx * d!r} xlo xhi\n"
                 f"0 {ny * dy!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for k, (x, y) in enumerate(pos):
            fh.write(f"{k + 1} 1 {d!r} {density!r} {x!r} {y!r} 0.0\n")


def test_the_table_is_that_of_the_written_states(loose):
    folder, table = loose
    assert table["pstar"].tolist() == [0.01, 1.0, 0.01]
    assert table["eq"].tolist() == [1, 1, 1]
    for k in range(3):
        prefix = os.path.join(folder, f"path_{k + 1}")
        s = read_state(prefix)
        forces = cd_forces(prefix)
        assert table["phi"][k] == pytest.approx(s.solid_fraction(), rel=1e-9)
        assert table["e"][k] == pytest.approx(1 / s.solid_fraction() - 1, rel=1e-8)
        assert table["z"][k] == pytest.approx(forces["z"], abs=1e-9)
        lx, ly = s.box.lengths
        assert table["lx_over_ly"][k] == pytest.approx(lx / ly, rel=1e-9)
        # cd-forces' stress [sxx, syy, sxy] from the written pair forces
        assert table["sxy_over_p"][k] == pytest.approx(forces["stress"][2] / table["pstar"][k],
                                                       abs=1e-4)
        assert s.description["pstar"] == table["pstar"][k]
        assert os.path.getsize(prefix + ".restart") > 0


def test_stages_report_their_steps_wall_time_and_peak_rates(loose):
    """The table's steps and wall seconds are the stage's EQUILIBRIUM line's (ramp
    included); each stage prints its own CELLRATE peaks, the loading stage's the largest."""
    from cohesive_disk import log
    folder, table = loose
    text = open(os.path.join(folder, "log.lammps")).read()
    lines, rates = log.equilibrium_lines(text), log.cell_rate_lines(text)
    for k in range(3):
        line = lines[f"PATH{k + 1}"]
        assert table["steps"][k] == line["stage_steps"] and table["steps"][k] > 0
        assert table["wall_s"][k] >= line["wall_s"] > 0
    assert rates["PATH2"]["area"] > max(rates["PATH1"]["area"], rates["PATH3"]["area"])
    assert rates["PATH2"]["area"] <= 0.05 * (1 + 1e-9)    # the cap erate 0.05 on |Adot/A|


def test_unloading_a_loose_packing_does_not_give_phi_back(loose):
    _, table = loose
    phi = table["phi"]
    assert phi[1] > phi[0] + 0.02          # compaction under P* = 1
    # kept after unloading (measured: 0.6987 -> 0.7368 -> 0.7364)
    assert phi[2] > phi[0] + 0.02
    assert phi[2] < phi[1]


def test_unloading_a_crystal_is_elastic(tmp_path):
    hexagonal_data(tmp_path / "hex.data")
    table = path_from(str(tmp_path), "hex.data", mu=0.5)
    phi = table["phi"]
    assert table["eq"].tolist() == [1, 1, 1]
    assert phi[1] > phi[0] + 1e-6          # it is compressed (elastically) ...
    assert phi[2] == pytest.approx(phi[0], abs=1e-6)    # ... and gives it all back


def test_a_missing_restart_file_is_an_error_naming_it(tmp_path):
    cmd = [LMP, "-in", os.path.join(EXAMPLES, "consolidation/in.consolidation"), "-var",
           "restart", "nothing.restart", "-log", "none"]
    proc = subprocess.run(cmd, cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "ERROR: -var restart nothing.restart: no such file" in proc.stdout


def test_iso_coupling_keeps_the_aspect_ratio(tmp_path):
    """couple iso: one strain rate for both axes, so Lx/Ly stays that of the restart file
    while the loose packing compacts (under aniso it drifts: the loose test's table)."""
    pos, diam, side = make_istate(100, 0.36, 1)
    write_data(tmp_path / "is.data", pos, diam, side)
    table = path_from(str(tmp_path), "is.data", couple="iso")
    assert table["phi"][1] > table["phi"][0] + 0.01
    np.testing.assert_allclose(table["lx_over_ly"], table["lx_over_ly"][0], rtol=1e-9)


def test_a_bad_coupling_is_an_error_naming_it(tmp_path):
    cmd = [LMP, "-in", os.path.join(EXAMPLES, "consolidation/in.consolidation"), "-var",
           "restart", "x.restart", "-var", "couple", "xy", "-log", "none"]
    (tmp_path / "x.restart").write_text("")
    proc = subprocess.run(cmd, cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "ERROR: -var couple xy: couple takes aniso or iso" in proc.stdout


def bad_path(folder, tmp_path, path):
    cmd = [LMP, "-in", os.path.join(EXAMPLES, "consolidation/in.consolidation"), "-var",
           "restart", os.path.join(folder, "m1.restart"), "-var", "out", "bad", "-var", "path",
           path, "-var", "mur", "0", "-var", "ramp_time", "0.1", "-var", "max_steps", "100",
           "-log", "none"]
    return subprocess.run(cmd, cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=60)


def test_a_negative_pressure_of_the_path_is_an_error_naming_it(loose, tmp_path):
    proc = bad_path(loose[0], tmp_path, "0.01 -1")
    assert proc.returncode == 2
    assert "ERROR: -var path: pressure -1 of stage 2 is negative" in proc.stdout
    assert not (tmp_path / "bad_1.restart").exists()       # before the first stage


def test_a_word_of_the_path_that_is_not_a_number_stops_before_the_first_stage(loose, tmp_path):
    proc = bad_path(loose[0], tmp_path, "0.01 0.1 abc 0.01")
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert "-var path: stage 3 at abc" in out
    assert "ERROR" in out and "abc" in out.split("-var path: stage 3 at abc", 1)[1]
    assert not (tmp_path / "bad_1.restart").exists() and not (tmp_path / "bad.table").exists()


def cut_after_stage_one(folder, to):
    """A copy of a finished 3-stage path folder as if the run had stopped after stage 1."""
    import shutil
    for ext in (".atoms", ".contacts", ".json", ".restart"):
        shutil.copy(os.path.join(folder, "path_1" + ext), to / ("path_1" + ext))
    lines = open(os.path.join(folder, "path.table")).read().splitlines()
    (to / "path.table").write_text("\n".join(lines[:2]) + "\n")
    if os.path.exists(os.path.join(folder, "path_variables.json")):    # run_path's
        shutil.copy(os.path.join(folder, "path_variables.json"), to / "path_variables.json")
    return to


def test_a_path_cut_after_a_stage_goes_on_from_its_restart_file(loose, tmp_path):
    """-var first_stage 2 from stage 1's restart file: stages 2 and 3 numbered as in the whole
    run, their lines appended to the table, and (N = 100, a short path) the same steps and Phi
    as the uninterrupted run."""
    folder, whole = loose
    cut = cut_after_stage_one(folder, tmp_path)
    log = lammps(cut, "consolidation/in.consolidation", restart="path_1.restart", out="path",
                 path=CYCLE, mur=0, first_stage=2, **FAST)
    assert "EQUILIBRIUM PATH1 " not in log and "EQUILIBRIUM PATH2 " in log
    table = read_table(cut / "path.table")
    assert table["pstar"].tolist() == [0.01, 1.0, 0.01]
    assert table["steps"].tolist() == whole["steps"].tolist()
    assert table["phi"] == pytest.approx(whole["phi"], rel=1e-6)
    assert (cut / "path_3.restart").exists() and not (cut / "path_4.atoms").exists()


@pytest.mark.parametrize("first", ["0", "4", "1.5"])
def test_a_first_stage_outside_the_path_is_an_error_naming_it(loose, tmp_path, first):
    folder, _ = loose
    cmd = [LMP, "-in", os.path.join(EXAMPLES, "consolidation/in.consolidation"), "-var",
           "restart", os.path.join(folder, "path_1.restart"), "-var", "out", "bad", "-var",
           "path", CYCLE, "-var", "mur", "0", "-var", "first_stage", first, "-log", "none"]
    proc = subprocess.run(cmd, cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert (f"ERROR: -var first_stage {first}: a stage of the path, an integer from 1 to 3"
            in proc.stdout)


def test_run_path_resumes_a_cut_path_and_returns_every_stage(loose, tmp_path):
    """cohesive_disk.pressure_path: resume_stage finds stage 2 after a cut; run_path from it
    returns the three stages, stage 1's EQUILIBRIUM line from the earlier log; with every stage
    finished it runs nothing and reads them all back."""
    import shutil
    from cohesive_disk import method_sample, pressure_path
    folder, whole = loose
    c = method_sample.case("m1", 1, 0.36, 0.5, 0.0, n=100, kappa=1e4, max_steps=200000)
    first = tmp_path / "whole"
    first.mkdir()
    full = pressure_path.run_path(c, os.path.join(folder, "m1.restart"), str(first),
                                  [0.01, 1.0, 0.01], ramp_time=2)
    assert full.run.returncode == 0 and sorted(full.run.stages) == ["PATH1", "PATH2", "PATH3"]
    cut = cut_after_stage_one(str(first), tmp_path)
    shutil.copy(first / "log.lammps", cut / "log.lammps")
    assert pressure_path.resume_stage(str(cut), [0.01, 1.0, 0.01]) == 2
    # a path goes on only from stages run with its own variables (here another ramp time)
    with pytest.raises(pressure_path.StalePath, match=r"ramp_time 2 \(now None\)"):
        pressure_path.run_path(c, "not used", str(cut), [0.01, 1.0, 0.01], first_stage=2)
    assert not (cut / "log_from_2.lammps").exists()
    resumed = pressure_path.run_path(c, "not used", str(cut), [0.01, 1.0, 0.01], ramp_time=2,
                                     first_stage=2)
    assert resumed.run.returncode == 0 and (cut / "log_from_2.lammps").exists()
    assert sorted(resumed.run.stages) == ["PATH1", "PATH2", "PATH3"]
    assert resumed.run.stages["PATH1"] == full.run.stages["PATH1"]
    assert resumed.table["pstar"].tolist() == [0.01, 1.0, 0.01] and len(resumed.states) == 3
    assert pressure_path.resume_stage(str(cut), [0.01, 1.0, 0.01]) == 4
    again = pressure_path.run_path(c, "not used", str(cut), [0.01, 1.0, 0.01], ramp_time=2,
                                   first_stage=4)
    assert again.run.stages == resumed.run.stages and again.table["phi"].tolist() == \
        resumed.table["phi"].tolist()
    assert not (cut / "log_from_4.lammps").exists()
