"""cohesive_disk.method_sample keeps a sample's last restart file only when asked (a study that
continues from it, e.g. along a pressure path); by default it goes with the chain's files."""
import os

from cohesive_disk import method_sample


def test_the_last_restart_is_removed_unless_kept(tmp_path):
    for stage, name in (("METHOD1", "state.restart"), ("P001", "state_p001.restart")):
        for keep in (False, True):
            folder = tmp_path / f"{stage}_{keep}"
            folder.mkdir()
            (folder / name).write_text("restart")
            method_sample.last_restart(str(folder), stage, keep)
            assert not (folder / name).exists()
            kept = folder / method_sample.LAST_RESTART
            assert kept.exists() == keep
            if keep:
                assert kept.read_text() == "restart"


def test_a_missing_last_restart_is_no_error(tmp_path):
    method_sample.last_restart(str(tmp_path), "P001", True)
    assert os.listdir(tmp_path) == []
