"""Fixtures shared by the integration test modules: the data files of the packings they run."""
import pytest

from packing_scenes import istate


@pytest.fixture(scope="module")
def packing_data(tmp_path_factory):
    return istate(tmp_path_factory.mktemp("istate") / "istate.data")
