"""Where the reproduction lives: the repository (its inputs examples/method*/in.method*, its
records docs/reproduction/results.json) and the run folders <runs>/<case>/s<seed>/, each
stage's state written there as state<suffix>.atoms/.contacts."""
import os
from pathlib import Path

ROOT = str(Path(__file__).resolve().parents[4])   # analysis/python/cohesive_disk/reproduction
DOCS = os.path.join(ROOT, "docs", "reproduction")  # the report and its figures
# the defaults of the driver's --results and --runs
RESULTS = os.environ.get("CD_REPRO_RESULTS", os.path.join(DOCS, "results.json"))
RUNS = os.environ.get("CD_REPRO_RUNS", os.path.join(ROOT, "examples", "reproduction", "out"))
# the checkpoints of unfinished samples, kept across machines (checkpoints.py)
CHECKPOINTS = os.path.join(DOCS, "checkpoints")
STATE_SUFFIX = {"METHOD1": "", "P0": "_p0", "P001": "_p001"}


class RunFolders:
    """The run folders under `root` (RUNS by default)."""

    def __init__(self, root=RUNS):
        self.root = os.path.abspath(root)

    def sample(self, case, seed):
        """The run folder of one sample: <root>/<case>/s<seed>."""
        return os.path.join(self.root, case, f"s{seed}")

    def state_prefix(self, case, seed, stage):
        """The state PREFIX written by a sample's stage (state, state_p0, ...)."""
        return os.path.join(self.sample(case, seed), "state" + STATE_SUFFIX[stage])
