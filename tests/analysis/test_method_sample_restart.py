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


def test_a_failed_sample_keeps_an_empty_last_restart_only_when_asked(tmp_path):
    # a sample that stopped before its last stage wrote a restart file (its record says why):
    # the kept restart exists, empty, so that a workflow keeps the record beside it
    for keep in (False, True):
        folder = tmp_path / str(keep)
        folder.mkdir()
        method_sample.last_restart(str(folder), "P001", keep)
        assert os.listdir(folder) == ([method_sample.LAST_RESTART] if keep else [])
        if keep:
            assert (folder / method_sample.LAST_RESTART).stat().st_size == 0
