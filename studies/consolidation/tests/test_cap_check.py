"""scripts/cap_check.py: which stages it re-runs, and how (the lower cap, from the restart of
the stage before, alone); the measurement itself is records/cap_check/ (README, "The RR paths
and their step cap")."""
import json

import cap_check
import cases

HEADER = "# pstar phi e z sxy_over_p lx_over_ly steps wall_s eq settled\n"


def run_folder(tmp_path, settled):
    tmp_path.mkdir(exist_ok=True)
    lines = [f"{0.01 * 2 ** k:.6g} {0.5 + 0.01 * k} 1 3 0 1 {4800000 if s else 90000} 9.0 1 {s}\n"
             for k, s in enumerate(settled)]
    (tmp_path / "path.table").write_text(HEADER + "".join(lines))
    for k in range(1, len(settled) + 1):
        for ext in (".atoms", ".contacts", ".json", ".restart"):
            (tmp_path / f"path_{k}{ext}").write_text(f"stage {k}")
    return tmp_path


def test_only_settled_stages_with_the_restart_before_are_run_again(tmp_path):
    folder = run_folder(tmp_path, [1, 0, 1, 1, 0])
    assert cap_check.settled_stages(folder) == [3, 4]     # stage 1 has no stage before it
    (folder / "path_3.restart").unlink()
    assert cap_check.settled_stages(folder) == [3]


def test_a_stage_is_run_alone_from_the_restart_before_with_the_lower_cap(tmp_path, monkeypatch):
    folder = run_folder(tmp_path / "run", [0, 1, 1])
    calls = []

    class Result:
        class run:
            error = None
        table = None

    def fake_run_path(c, restart, work, path, first_stage=1, **options):
        calls.append(dict(c=c, work=work, path=path, first_stage=first_stage))
        with open(f"{work}/path.table") as fh:
            kept = fh.read()
        with open(f"{work}/path.table", "w") as fh:     # cut to stage first_stage - 1, as run_path
            fh.write("".join(kept.splitlines(True)[:first_stage]))
            fh.write(f"{path[-1]:.6g} 0.7 1 3 0 1 1270000 4.0 1 1\n")
        Result.table = cap_check.read_table(f"{work}/path.table")
        Result.kept = kept
        return Result

    monkeypatch.setattr(cap_check, "run_path", fake_run_path)
    c = cases.find_case("A_rr_N1400")
    row, prefix = cap_check.rerun_stage(c, str(folder), 3, 1200000, str(tmp_path / "scratch"))
    (call,) = calls
    assert call["first_stage"] == 3 and call["c"]["max_steps"] == 1200000
    assert call["path"] == [0.01, 0.02, 0.04]
    # the table whole: run_path from stage 3 cuts it to stages 1, 2 (test_consolidation_example)
    assert Result.kept == (folder / "path.table").read_text()
    assert open(f"{call['work']}/path_2.restart").read() == "stage 2"
    assert row["steps"] == 1270000 and prefix.endswith("stage_3/path_3")
    json.dumps(row)                                          # plain numbers, as recorded
