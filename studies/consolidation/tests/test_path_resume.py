"""scripts/path.py's start: a path cut short goes on from its last finished stage, unless its
sample was made again after the path began (then the old stages are of another sample)."""
import os

import path

HEADER = "# pstar phi e z sxy_over_p lx_over_ly steps wall_s eq settled\n"


def cut_path(folder, pressures):
    folder.mkdir(parents=True, exist_ok=True)
    lines = "".join(f"{p:.6g} 0.5 1 3 0 1 100 1.0 1 0\n" for p in pressures)
    (folder / "path.table").write_text(HEADER + lines)
    for k in range(1, len(pressures) + 1):
        for ext in (".atoms", ".contacts", ".restart"):
            (folder / f"path_{k}{ext}").write_text("")
    return folder


def test_a_cut_path_goes_on_after_its_last_finished_stage(tmp_path):
    restart = tmp_path / "state_last.restart"
    restart.write_text("")
    folder = cut_path(tmp_path / "path", [0.01, 0.0215])
    os.utime(restart, (1000, 1000))                      # the sample before the path
    assert path.start_stage(str(folder), str(restart), [0.01, 0.0215, 0.0464]) == 3


def test_a_path_of_a_sample_made_again_starts_over(tmp_path):
    restart = tmp_path / "state_last.restart"
    folder = cut_path(tmp_path / "path", [0.01, 0.0215])
    os.utime(folder / "path.table", (1000, 1000))
    restart.write_text("")                                # made again, after the path began
    assert path.start_stage(str(folder), str(restart), [0.01, 0.0215, 0.0464]) == 1
    assert path.start_stage(str(tmp_path / "none"), str(restart), [0.01]) == 1
