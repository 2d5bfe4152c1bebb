"""Fixtures of the consolidation study's tests (helpers in workflow_runs.py)."""
import pytest

from workflow_runs import needs_build, snakemake


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The smoke set (one method-1 sample of 60 disks, a 3-stage path) through the workflow,
    then its report: the folder."""
    needs_build()
    folder = tmp_path_factory.mktemp("smoke")
    snakemake(folder, "--cores", "1", config=["sets=smoke"])
    snakemake(folder, "--cores", "1", "report", config=["sets=smoke"])
    return folder
