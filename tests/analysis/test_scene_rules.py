"""cohesive_disk.scene: the examples' time step, step scaling, default cell mass and command
lines, against scene.lmp's formula and in.method*'s variables."""
import math

import pytest

from cohesive_disk import scene


def test_scene_timestep_is_tau_over_divisor():
    # tau = 2 pi sqrt(0.125 / k), k = max(kappa, F0/D0), as scene.lmp states
    assert scene.scene_timestep(1e4) == pytest.approx(2 * math.pi * math.sqrt(0.125e-4) / 50)
    assert scene.scene_timestep(1e2, 20) == pytest.approx(2 * math.pi * math.sqrt(0.125e-3) / 20)
    assert scene.step_scale(1e5) == pytest.approx(math.sqrt(10))
    assert scene.step_scale(1e4, 100) == pytest.approx(2.0)
    assert scene.steps_at_divisor(1000, 20) == 400


def test_default_cell_mass():
    assert scene.default_cell_mass([1.0, 0.5], 10.0) == pytest.approx(0.3 * 1.25 * 1.0 / 10.0)


def test_method_commands(tmp_path):
    c1 = scene.method1_command(examples="ex", lmp="lmp", data="i.data", out="s", kappa=1e5,
                               mu=0.5, mur=0.005, cohesive=True, max_steps=100,
                               baro_extra="erate 0.1 cap area", dt_divisor=100)
    assert c1[:6] == ["lmp", "-in", "ex/method1/in.method1", "-log", "log.lammps", "-screen"]
    pairs = dict(zip(c1[8::3], c1[9::3]))
    assert pairs == {"data": "i.data", "out": "s", "kappa": "100000.0", "mu": "0.5",
                     "mur": "0.005", "cohesion": "1", "max_steps": "100",
                     "thermo_every": "20000", "baro_extra": "erate 0.1 cap area",
                     "dt_divisor": "100"}
    c2 = scene.method2_command(examples="ex", lmp="lmp", nprocs=2, data="i", out="s",
                               kappa=1e4, mu=0.5, mur=0.0, cohesive=False, max_steps=5,
                               kappa_agg=100.0, resume="P0")
    assert c2[:4] == ["mpirun", "-np", "2", "lmp"]
    assert "in.method2" in c2[5] and c2[-6:] == ["-var", "kappa_agg", "100.0", "-var",
                                                 "resume", "P0"]


def test_missing_examples_folder_is_named(monkeypatch):
    monkeypatch.delenv("COHESIVE_DISK_ROOT", raising=False)
    with pytest.raises(FileNotFoundError, match="COHESIVE_DISK_ROOT"):
        scene.method_script(1)
