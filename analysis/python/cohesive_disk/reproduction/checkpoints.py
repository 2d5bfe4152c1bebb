"""Campaign checkpoints: an unfinished method-2 sample's run folder (its stage restart files,
the logs of its parts and the states written so far) packed into <dir>/<case>_s<seed>.tar.xz,
so that a campaign longer than a session outlives the machine's run folders (a fresh machine
starts with none), and unpacked into the run folders of the next machine, where
`driver.py run` continues the sample from it (run.resume_stage).

A sample is unfinished when it has no records but a restart to continue from (its run was
interrupted), or when its records all end at a capped aggregation (--retry-failed continues
it).  Checkpoints of samples finished since are removed by the next `checkpoint`."""
import os
import tarfile

from .cases import CASE_SETS
from .records import by_sample
from .run import may_continue, resume_stage

# not packed: the folder's lock and the I-state (made again from the seed by the driver)
SKIPPED = ("lock", "istate.data")


def name(case, seed):
    """The checkpoint file of a sample."""
    return f"{case}_s{seed}.tar.xz"


def unfinished(records, sets, runs):
    """(case, seed, stage) of the method-2 samples of the case sets `sets` that a run would
    continue from their folders in `runs` (a RunFolders), with the stage they continue from."""
    samples = by_sample(records)
    found = []
    for set_name in sets:
        for c in CASE_SETS[set_name]():
            for seed in c["seeds"]:
                mine = samples.get((c["case"], seed), [])
                if c["method"] != 2 or not may_continue(mine):
                    continue
                stage = resume_stage(c, runs.sample(c["case"], seed))
                if stage and (c["case"], seed, stage) not in found:
                    found.append((c["case"], seed, stage))
    return found


def pack(records, sets, runs, to):
    """Write the checkpoint of every unfinished sample of `sets` (see unfinished) into the
    folder `to`, each atomically (a temporary file renamed), and remove the checkpoints there
    of samples of `sets` that are finished now.  Returns [(path, stage)] of those written."""
    os.makedirs(to, exist_ok=True)
    written = []
    keep = set()
    for case, seed, stage in unfinished(records, sets, runs):
        folder = runs.sample(case, seed)
        path = os.path.join(to, name(case, seed))
        tmp = path + f".tmp{os.getpid()}"
        with tarfile.open(tmp, "w:xz") as tar:
            for f in sorted(os.listdir(folder)):
                full = os.path.join(folder, f)
                if f not in SKIPPED and os.path.isfile(full):
                    tar.add(full, arcname=f"{case}/s{seed}/{f}")
        os.replace(tmp, path)
        keep.add(name(case, seed))
        written.append((path, stage))
    samples = by_sample(records)
    named = {name(c["case"], seed): (c["case"], seed)
             for s in sets for c in CASE_SETS[s]() for seed in c["seeds"]}
    for f in os.listdir(to):
        mine = samples.get(named.get(f), [])
        if f not in keep and mine and not may_continue(mine):
            os.remove(os.path.join(to, f))
    return written


class CheckpointError(Exception):
    """A checkpoint file that is not a sample's run folder."""


def unpack(frm, runs):
    """Unpack every checkpoint of the folder `frm` into the run folders `runs` (a RunFolders),
    except those whose sample folder there already holds a log (a live or newer run is never
    overwritten).  Returns [(case, seed, unpacked?)]."""
    done = []
    for f in sorted(os.listdir(frm)) if os.path.isdir(frm) else []:
        if not f.endswith(".tar.xz"):
            continue
        with tarfile.open(os.path.join(frm, f)) as tar:
            members = tar.getmembers()
            parts = {tuple(m.name.split("/")[:2]) for m in members}
            if (len(parts) != 1 or any(m.name.startswith("/") or ".." in m.name.split("/")
                                       or not m.isfile() for m in members)):
                raise CheckpointError(f"{f}: not one sample's run folder <case>/s<seed>/")
            case, s = parts.pop()
            if not (s[:1] == "s" and s[1:].isdigit()):
                raise CheckpointError(f"{f}: not one sample's run folder <case>/s<seed>/")
            seed = int(s[1:])
            folder = runs.sample(case, seed)
            if os.path.exists(os.path.join(folder, "log.lammps")):
                done.append((case, seed, False))
                continue
            tar.extractall(runs.root)
            done.append((case, seed, True))
    return done
