"""Where the reproduction runs live: examples/reproduction/out/<case>/s<seed>/ (CD_REPRO_RUNS
moves them; the tests do), each stage's state written there as state<suffix>.atoms/.contacts."""
import os

RUNS = os.environ.get("CD_REPRO_RUNS",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "out"))
STATE_SUFFIX = {"METHOD1": "", "P0": "_p0", "P001": "_p001"}


def sample_folder(case, seed):
    return os.path.join(RUNS, case, f"s{seed}")


def state_prefix(case, seed, stage):
    return os.path.join(sample_folder(case, seed), "state" + STATE_SUFFIX[stage])
