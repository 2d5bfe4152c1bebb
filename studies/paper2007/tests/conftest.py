"""Shared fixtures of the paper study's tests: the study's folder, the environment of
build/env.sh (the tests need it: `source build/env.sh` first), and one run of the smoke set
through the workflow in the module's own temporary folders (no default path of the study is
used by any test: records, runs, results, report and .snakemake are all under tmp)."""
import json

import pytest

from workflow_runs import needs_build, snakemake


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The smoke set (two method-1 samples and one method-2 sample, N = 100) run through the
    workflow on 2 cores: (its folder, {(case, seed): records})."""
    needs_build()
    folder = tmp_path_factory.mktemp("smoke")
    snakemake(folder, "--cores", "2", config=["sets=smoke"])
    records = {}
    for path in sorted((folder / "records").glob("*/s*.json")):
        records[(path.parent.name, int(path.stem[1:]))] = json.loads(path.read_text())
    return folder, records
