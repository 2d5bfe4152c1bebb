"""The force-network figure's stages (scripts/networks.py): the first, the first-loading stage
nearest the geometric middle of the P* range, the highest; and the figure and its record from
the smoke path's run folder."""
import json

import cases
import networks


def test_the_three_stages_of_the_protocol_are_its_first_p1_and_p100():
    path = cases.protocol_path()
    chosen = networks.three_stages(path)
    assert [path[k] for k in chosen] == [0.01, 1.0, 100.0]
    assert chosen[1] == path.index(1.0)         # the first loading's, not the reloading's
    # an unloading stage at the middle is not a first-loading one
    assert networks.three_stages([0.01, 0.05, 2.0, 1.0, 100.0]) == [0, 2, 4]


def test_the_figure_and_its_record_from_a_run_folder(smoke, tmp_path):
    folder = smoke / "runs" / "smoke_M1_N60" / "s1" / "path"
    networks.main(["--folder", str(folder), "--source", "smoke", "--figure",
                   str(tmp_path / "figures" / "networks.png"), "--record",
                   str(tmp_path / "networks.json")])
    record = json.loads((tmp_path / "networks.json").read_text())
    assert record["pstar"][-1] == 1.0 and record["stages"][-1] == 2
    assert record["figure"] == "networks.png"
    assert (tmp_path / "figures" / "networks.png").stat().st_size > 10000
