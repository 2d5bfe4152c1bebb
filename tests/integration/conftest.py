"""Fixtures shared by the integration test modules: the data files of the packings they run."""
import numpy as np
import pytest

from cohesive_disk.istate import make_istate, maxwell_velocities, write_data
from packing_scenes import istate


@pytest.fixture(scope="module")
def packing_data(tmp_path_factory):
    return istate(tmp_path_factory.mktemp("istate") / "istate.data")


@pytest.fixture(scope="module")
def colliding_packing(tmp_path_factory):
    """200 disks at Phi = 0.45 with Maxwell velocities (V0 = 9.48 V*): in 3000 steps they
    collide, stick, rub and roll, so forces, torques and history all shape the trajectory."""
    pos, diam, side = make_istate(200, 0.45, 5)
    vel = maxwell_velocities(diam, 9.48 * 1e-3 ** 0.5 * 3, np.random.default_rng(6))
    path = tmp_path_factory.mktemp("packing") / "istate.data"
    write_data(path, pos, diam, side, velocities=vel)
    return str(path)
