"""docs/ovito.rst's LAMMPS lines for OVITO's bonds run after write_state.lmp and write a dump
local file whose sections OVITO's dump local reader takes as bonds (ITEM: NUMBER OF BONDS,
ITEM: BONDS id1 id2 N T contact), with the same pairs and values as the state's contacts.
(OVITO itself is not available here: what OVITO does with the file is not tested.)"""

import re
import subprocess
from pathlib import Path

import numpy as np

from cohesive_disk import read_frames
from cohesive_disk.istate import make_istate, write_data
from lammps_runner import ENV, LMP, ROOT, requires_lammps

DOC = Path(ROOT) / "docs" / "ovito.rst"


def documented_lines():
    """The literal block after 'after ``include .../write_state.lmp``::' in docs/ovito.rst."""
    text = DOC.read_text()
    block = re.search(r"write_state\.lmp``::\n\n((?:   .*\n|\n)+)", text).group(1)
    return "\n".join(line[3:] for line in block.splitlines()) + "\n"


@requires_lammps
def test_documented_bonds_dump_matches_the_state_contacts(tmp_path):
    pos, diam, side = make_istate(80, 0.45, 2)
    write_data(tmp_path / "istate.data", pos, diam, side)
    (tmp_path / "in.ovito").write_text(f"include {ROOT}/examples/method1/in.method1\n"
                                       + documented_lines())
    proc = subprocess.run([LMP, "-in", "in.ovito", "-var", "data", "istate.data", "-var", "out",
                           "m1", "-var", "max_steps", "2000", "-log", "none"],
                          cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:]
    text = (tmp_path / "m1.bonds").read_text()
    assert "ITEM: NUMBER OF BONDS" in text and "ITEM: BONDS id1 id2 N T contact" in text
    bonds = np.loadtxt(text.split("ITEM: BONDS id1 id2 N T contact\n")[1].splitlines(), ndmin=2)
    contacts = read_frames(str(tmp_path / "m1.contacts"))[-1].columns
    assert len(bonds) == len(contacts["id1"]) > 0
    for k, name in enumerate(("id1", "id2", "N", "T", "contact")):
        np.testing.assert_array_equal(bonds[:, k], contacts[name])
