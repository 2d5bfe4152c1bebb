"""A method-2 sample in parts: in.method2 writes a restart file after the aggregation and after
P* = 0, `-var stop_after` ends a run there and `-var resume` continues from one; the driver
continues an interrupted sample (no records) from the last stage its folder holds, and its
records are those of one uninterrupted run (smoke case: N = 100, series B, seconds)."""
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from cohesive_disk import log as lammps_log
from cohesive_disk.reproduction import cases, run
from cohesive_disk.reproduction.folders import RunFolders
from lammps_runner import ENV, ROOT, requires_lammps

CASE = cases.CASE_SETS["smoke"]()[2]      # the method-2 case of the smoke set
assert CASE["method"] == 2


@pytest.fixture(scope="module")
def full(tmp_path_factory):
    """One uninterrupted run of the case: its run folders and records."""
    os.environ.setdefault("LMP", ENV["LMP"])
    folders = RunFolders(str(tmp_path_factory.mktemp("full")))
    return folders, run.sample_records(CASE, 1, folders)


def interrupted_copy(full, tmp_path, after):
    """The run folder of `full` as a run killed just after writing the restart file `after`
    (state_agg.restart or state_p0.restart) leaves it: its log up to that point, no later files."""
    folders, _ = full
    src = folders.sample(CASE["case"], 1)
    mine = RunFolders(str(tmp_path))
    dst = mine.sample(CASE["case"], 1)
    shutil.copytree(src, dst)
    text = open(os.path.join(dst, "log.lammps")).read()
    cut = text.index("\n", text.index(f"shell mv {os.path.join(src, 'state')}"
                                      f"{after[len('state'):]}"))
    with open(os.path.join(dst, "log.lammps"), "w") as f:
        f.write(text[:cut + 1].replace(src, dst))
    later = {"state_agg.restart": ("_p0", "_p001", "state_p0.restart"),
             "state_p0.restart": ("_p001",)}[after]
    for name in os.listdir(dst):
        if any(name.startswith("state" + tag) if tag.startswith("_") else name == tag
               for tag in later):
            os.remove(os.path.join(dst, name))
    return mine, dst


def by_stage(records):
    return {r["stage"]: r for r in records}


@requires_lammps
@pytest.mark.parametrize("after, resumed", [("state_p0.restart", "P001"),
                                            ("state_agg.restart", "P0")])
def test_an_interrupted_sample_continues_from_its_last_stage(full, tmp_path, after, resumed):
    _, whole = full
    folders, folder = interrupted_copy(full, tmp_path, after)
    assert run.resume_stage(CASE, folder) == resumed
    parts = by_stage(run.sample_records(CASE, 1, folders, resume_allowed=True))
    assert os.path.exists(os.path.join(folder, "log.part1.lammps"))
    # the resumed part prints its thermo rows every thermo_every steps, as a whole run does
    with open(os.path.join(folder, "log.lammps")) as fh:
        tables = lammps_log.thermo_tables(fh.read())
    assert tables and max(len(t["Step"]) for t in tables) > 2
    for stage, r in by_stage(whole).items():
        p = parts[stage]
        assert p["resumed"] == resumed and p["parts"] == 2 and p["error"] is None
        # the same stage ends, the same states: a continuation from the stage's restart
        assert p["equilibrated"] == r["equilibrated"] and p["steps"] == r["steps"]
        assert p["phi"] == pytest.approx(r["phi"], rel=1e-6)
        assert p["z"] == pytest.approx(r["z"], rel=1e-6)
        assert p["peak_rate_area"] == pytest.approx(r["peak_rate_area"], rel=1e-3)
        assert p["aggregation"]["step"] == r["aggregation"]["step"]
        # the count of aggregates against time, read across the parts: the whole run's
        assert p["aggregates_series"][-1] == r["aggregates_series"][-1]
        assert p["one_aggregate_time"] == r["one_aggregate_time"] is not None
    # the loop times of the earlier part count in the wall time
    assert all(p["wall_s"] > 0 for p in parts.values())


@requires_lammps
@pytest.mark.parametrize("stage_end, restart, columns", [
    ("EQUILIBRIUM AGGREGATE", "state_agg.restart", (1, 2)),
    # P* = 0.01 starts without the P* = 0 cell fix, whose strain rate entered the contacts'
    # damping: the force balance moves (1.9e-3 against 9e-5 here), the moments must not
    ("EQUILIBRIUM P0 ", "state_p0.restart", (2,))])
def test_the_contact_history_survives_the_stage_restart(full, stage_end, restart, columns):
    """The run after a stage's write_restart starts from the state the stage ended in: its first
    row has the balance of the stage's EQUILIBRIUM line.  Before write_stage_restart.lmp's run 0,
    fix NEIGH_HISTORY wrote (and handed on) every tangential and rolling spring as zero there:
    on series A with RR the force balance jumped from 8e-5 to 0.58 and the moment balance fell
    to exactly 0."""
    folders, _ = full
    folder = folders.sample(CASE["case"], 1)
    with open(os.path.join(folder, "log.lammps")) as fh:
        text = fh.read()
    end = next(line.split() for line in text.splitlines() if line.startswith(stage_end))
    after = text[text.index(f"{restart}.part {os.path.join(folder, restart)}"):]
    first = lammps_log.thermo_tables(after)[0]
    for k in columns:
        balance = float(end[5 + k])      # c_eq[k] of the EQUILIBRIUM line
        assert balance > 0
        column = ("eq_force", "eq_moment", "eq_stress", "eq_kinetic")[k - 1]  # monitor.lmp's
        assert first[column][0] == pytest.approx(balance, rel=0.05), k


@requires_lammps
def test_a_sample_with_records_starts_afresh(full, tmp_path):
    """A retried sample (it has records) runs from its I-state: the earlier parts' logs and
    restart files are removed first."""
    folders, folder = interrupted_copy(full, tmp_path, "state_p0.restart")
    shutil.copy(os.path.join(folder, "log.lammps"), os.path.join(folder, "log.part1.lammps"))
    records = run.sample_records(CASE, 1, folders, resume_allowed=False)
    assert all(r["resumed"] is None and r["parts"] == 1 for r in records)
    assert not os.path.exists(os.path.join(folder, "log.part1.lammps"))


@requires_lammps
@pytest.mark.parametrize("var, value, message", [
    ("resume", "P2", "resume takes AGGREGATE, P0 or P001"),
    ("stop_after", "P001", "stop_after takes AGGREGATE or P0")])
def test_bad_stage_names_are_errors_naming_them(tmp_path, var, value, message):
    command = [ENV["LMP"], "-in", os.path.join(ROOT, "examples", "method2", "in.method2"),
               "-var", var, value, "-log", "log.lammps", "-screen", "none"]
    proc = subprocess.run(command, cwd=tmp_path, env=ENV, capture_output=True, text=True,
                          timeout=60)
    text = open(tmp_path / "log.lammps").read()
    assert proc.returncode == 2
    assert f"-var {var} {value}: {message}" in text


@requires_lammps
def test_a_capped_aggregation_aggregates_on_from_its_restart(tmp_path):
    """A first run whose aggregation reaches a short cap with several aggregates stops (its
    records carry the STOP line); the driver may continue such a sample, and its next run
    aggregates on from state_agg.restart (-var resume AGGREGATE) to the later stages."""
    folders = RunFolders(str(tmp_path))
    short = dict(CASE, agg_max_steps=20000)
    first = run.sample_records(short, 1, folders)
    assert all(r["error"].startswith(run.CAPPED_AGGREGATION) for r in first), first[0]["error"]
    assert first[0]["aggregation"]["aggregates"] > 1
    assert run.may_continue(first) and not run.may_continue([dict(first[0], error="ERROR: x")])
    assert run.may_continue([])
    folder = folders.sample(CASE["case"], 1)
    assert run.resume_stage(CASE, folder) == "AGGREGATE"
    on = by_stage(run.sample_records(CASE, 1, folders, resume_allowed=True))
    assert set(on) == {"P0", "P001"}
    # the capped part's log is kept whole: no later stage to cut off
    assert not os.path.exists(os.path.join(folder, run.SUPERSEDED_LOG.format(1)))
    for r in on.values():
        assert r["error"] is None and r["resumed"] == "AGGREGATE" and r["parts"] == 2
        assert r["aggregation"]["aggregates"] == 1
        assert r["aggregation"]["step"] > first[0]["aggregation"]["step"]
        # the aggregation's count runs on across the parts, down to one aggregate
        series = r["aggregates_series"]
        assert series[0][0] < first[0]["aggregates_series"][-1][0] < series[-1][0]
        assert series[-1][0] == pytest.approx(r["aggregation"]["time"], rel=1e-5)
        assert series[-1][1] == 1
        assert r["one_aggregate_time"] > first[0]["aggregation"]["time"]


@requires_lammps
def test_an_aggregation_ended_by_the_lower_bound_aggregates_on(full, tmp_path, monkeypatch):
    """Before compute cohesive/aggregates, in.method2 ended an aggregation on a lower bound of
    the count and went on to P* = 0 and 0.01; the records say so (aggregates_exact > 1, no
    error).  Such a sample may continue: from state_agg.restart (-var resume AGGREGATE), its
    part log cut after the aggregation (the whole one kept as log.superseded1.lammps), the later
    stages' restart gone; the continued aggregation ends on the exact count.  (The smoke run is
    one aggregate: the exact count of its written state is made 2 here.)"""
    folders, whole = full
    src = folders.sample(CASE["case"], 1)
    mine = RunFolders(str(tmp_path))
    folder = mine.sample(CASE["case"], 1)
    shutil.copytree(src, folder)
    with open(os.path.join(folder, "log.lammps")) as fh:
        text = fh.read().replace(src, folder)
    # the old in.method2's EQUILIBRIUM AGGREGATE line: no count of isolated disks at its end
    text = re.sub(r"^(EQUILIBRIUM AGGREGATE .*) \d+$", r"\1", text, flags=re.M)
    with open(os.path.join(folder, "log.lammps"), "w") as fh:
        fh.write(text)
    early = [dict(r, aggregates_exact=2) for r in whole]
    assert all(run.ended_unaggregated(r) for r in early) and run.may_continue(early)
    assert not run.ended_unaggregated(whole[0])
    assert run.resume_stage(CASE, folder) == "P001"       # exact count 1: the stages go on
    real = run.written_aggregates
    calls = []

    def two_at_first(folder):
        calls.append(folder)
        return (2, 0) if len(calls) == 1 else real(folder)
    monkeypatch.setattr(run, "written_aggregates", two_at_first)
    assert run.resume_stage(CASE, folder) == "AGGREGATE"
    calls.clear()
    on = by_stage(run.sample_records(CASE, 1, mine, resume_allowed=True))
    part1 = open(os.path.join(folder, "log.part1.lammps")).read()
    superseded = open(os.path.join(folder, "log.superseded1.lammps")).read()
    assert "EQUILIBRIUM AGGREGATE" in part1 and "EQUILIBRIUM P0" not in part1
    assert "EQUILIBRIUM P0" in superseded and superseded.startswith(part1.rstrip("\n"))
    ended = by_stage(whole)["P0"]["aggregation"]
    for stage, r in on.items():
        assert r["error"] is None and r["equilibrated"] == by_stage(whole)[stage]["equilibrated"]
        assert r["resumed"] == "AGGREGATE" and r["parts"] == 2
        assert r["aggregates_counted_by"] == "cohesive/aggregates" and r["aggregates_exact"] == 1
        assert r["isolated_disks"] == 0 and r["agg_rattlers"] == "include"
        assert r["aggregation"]["step"] > ended["step"]
        assert r["aggregates_series"][-1][0] == pytest.approx(r["aggregation"]["time"], rel=1e-5)


@requires_lammps
def test_a_checkpoint_carries_an_unfinished_sample_to_another_machine(tmp_path):
    """`driver.py checkpoint` packs a capped aggregation's run folder; `restore` unpacks it into
    other run folders (another machine's), where the sample aggregates on exactly as it does in
    place; once the sample is finished, the next `checkpoint` removes its checkpoint."""
    from cohesive_disk.reproduction import checkpoints
    here, there = RunFolders(str(tmp_path / "here")), RunFolders(str(tmp_path / "there"))
    first = run.sample_records(dict(CASE, agg_max_steps=20000), 1, here)
    store = str(tmp_path / "checkpoints")
    assert checkpoints.unfinished(first, ["smoke"], here) == [(CASE["case"], 1, "AGGREGATE")]
    written = checkpoints.pack(first, ["smoke"], here, store)
    assert [(os.path.basename(p), s) for p, s in written] == [
        (checkpoints.name(CASE["case"], 1), "AGGREGATE")]
    assert checkpoints.unpack(store, there) == [(CASE["case"], 1, True)]
    # never over a folder that holds a run
    assert checkpoints.unpack(store, there) == [(CASE["case"], 1, False)]
    moved = there.sample(CASE["case"], 1)
    assert not os.path.exists(os.path.join(moved, "istate.data"))
    assert run.resume_stage(CASE, moved) == "AGGREGATE"
    in_place = by_stage(run.sample_records(CASE, 1, here, resume_allowed=True))
    carried = by_stage(run.sample_records(CASE, 1, there, resume_allowed=True))
    for stage in ("P0", "P001"):
        for k in ("steps", "phi", "z", "z_zero", "aggregates_exact", "one_aggregate_time"):
            assert carried[stage][k] == in_place[stage][k], (stage, k)
        assert carried[stage]["parts"] == 2
    finished = first + list(carried.values())
    assert checkpoints.unfinished(finished, ["smoke"], there) == []
    assert checkpoints.pack(finished, ["smoke"], there, store) == []
    assert os.listdir(store) == []


def test_a_checkpoint_that_is_not_a_run_folder_is_refused(tmp_path):
    import tarfile
    from cohesive_disk.reproduction import checkpoints
    (tmp_path / "x").write_text("x")
    with tarfile.open(tmp_path / "bad.tar.xz", "w:xz") as tar:
        tar.add(tmp_path / "x", arcname="../x")
    with pytest.raises(checkpoints.CheckpointError, match="bad.tar.xz"):
        checkpoints.unpack(str(tmp_path), RunFolders(str(tmp_path / "runs")))


def test_isolated_disks_are_rattlers_only_after_a_capped_aggregation_of_one_aggregate(tmp_path):
    """aggregation_reading: a part that aggregates on (AGGREGATE) from a written state of one
    aggregate and isolated disks only leaves them out (agg_rattlers exclude); from two
    aggregates of several disks, or for any other stage, the strict count stays; the records of
    such a run count one aggregate with rattlers as aggregated."""
    from analysis_builders import make_state, save
    x = np.array([[1.0, 2.0], [2.0 - 1e-6, 2.0], [5.0, 2.0], [5.0, 5.0], [6.0 - 1e-6, 5.0]])
    pairs = [(0, 1, 1)]
    save(tmp_path, "state_agg", make_state(x[:3], 0.5, pairs, (8.0, 8.0)))
    assert run.written_aggregates(str(tmp_path)) == (2, 1)
    assert run.aggregation_reading(str(tmp_path), "AGGREGATE") == "exclude"
    assert run.aggregation_reading(str(tmp_path), "P0") is None
    save(tmp_path, "state_agg", make_state(x, 0.5, pairs + [(3, 4, 1)], (8.0, 8.0)))
    assert run.written_aggregates(str(tmp_path)) == (3, 1)
    assert run.aggregation_reading(str(tmp_path), "AGGREGATE") is None
    r = dict(aggregates_exact=2, isolated_disks=1, agg_rattlers="exclude", error=None)
    assert run.one_aggregate_with_rattlers(r) and not run.ended_unaggregated(r)
    strict = dict(r, agg_rattlers="include")
    assert not run.one_aggregate_with_rattlers(strict) and run.ended_unaggregated(strict)
