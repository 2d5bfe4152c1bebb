"""The run folders of the study's samples, <root>/<case>/s<seed>/, looked up under several
roots (the workflow's runs folder first, then the committed states unpacked), and the state
PREFIX each stage writes there."""
import os

from cohesive_disk.method_sample import STATE_SUFFIX


class RunFolders:
    """Run folders under the roots `roots` (a path or a list): a sample's folder is the first
    root's that exists."""

    def __init__(self, roots):
        self.roots = [os.path.abspath(r) for r in ([roots] if isinstance(roots, str) else roots)]
        self.root = ", ".join(self.roots)    # for messages

    def sample(self, case, seed):
        """The run folder of one sample: <root>/<case>/s<seed> under the first root holding it
        (the first root's path if none does)."""
        paths = [os.path.join(r, case, f"s{seed}") for r in self.roots]
        return next((p for p in paths if os.path.isdir(p)), paths[0])

    def state_prefix(self, case, seed, stage):
        """The state PREFIX written by a sample's stage (state, state_agg, state_p0, ...)."""
        return os.path.join(self.sample(case, seed), "state" + STATE_SUFFIX[stage])
