"""The record store: results.json, a JSON list of records (one per sample and stage of a run),
rewritten atomically under a lock.  KEYS is the record format of docs/reproduction/results.json."""
import fcntl
import json
import os
import threading

KEYS = ["case", "method", "series", "phi_I", "cohesive", "mu", "rolling", "kappa", "pstar", "N",
        "seed", "phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
        "wall_s", "steps", "equilibrated"]
# the measurements of a record: missing in a record made before one was added, until reanalysed
MEASURED = ["phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw"]
RECORD_KEYS = [k for k in KEYS if k not in MEASURED]  # in every record


class ResultsError(Exception):
    """The file is not a list of records: nothing is run or written until it is mended."""


def json_type(value):
    """The JSON name of the type of `value` (for error messages)."""
    return {dict: "an object", list: "an array", str: "a string", bool: "a boolean",
            int: "a number", float: "a number", type(None): "null"}[type(value)]


def by_sample(records):
    """{(case, seed): its records, in order}."""
    out = {}
    for r in records:
        out.setdefault((r["case"], r["seed"]), []).append(r)
    return out


def record_key(r):
    """A record is one run of one stage: case, seed, stage, steps, wall time."""
    return (r["case"], r["seed"], r["stage"], r.get("steps"), r.get("wall_s"))


class Records:
    """The records of the file `path` (several drivers, and the threads of one, may share it)."""

    _lock = threading.Lock()

    def __init__(self, path):
        self.path = os.path.abspath(path)

    def load(self):
        """The records ([] if there is no such file yet), checked: a JSON list of objects, each
        with the RECORD_KEYS.  Anything else is a ResultsError naming the file."""
        if not os.path.exists(self.path):
            return []
        try:
            with open(self.path) as fh:
                text = fh.read()
        except (OSError, UnicodeDecodeError) as e:
            raise ResultsError(f"{self.path} cannot be read: {e}") from None
        if not text.strip():
            raise ResultsError(f"{self.path} is empty, not a JSON list of records (remove it to "
                               "start with none)")
        try:
            records = json.loads(text)
        except json.JSONDecodeError as e:
            raise ResultsError(f"{self.path} is not valid JSON (truncated?): {e}") from None
        if not isinstance(records, list):
            raise ResultsError(f"{self.path} holds {json_type(records)}, not a JSON list of "
                               "records")
        for i, r in enumerate(records):
            if not isinstance(r, dict):
                raise ResultsError(f"{self.path}: record {i} is {json_type(r)}, not an object")
            missing = [k for k in RECORD_KEYS if k not in r]
            if missing:
                raise ResultsError(f"{self.path}: record {i} lacks the record keys "
                                   f"{', '.join(missing)}")
        return records

    def rewrite(self, change):
        """The file := change(its records), under a thread lock and an exclusive file lock
        (path + ".lock"), written to a temporary file then renamed: a reader never sees a
        partial file."""
        os.makedirs(os.path.dirname(self.path), exist_ok=True)
        with self._lock, open(self.path + ".lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            allr = change(self.load())
            tmp = f"{self.path}.tmp{os.getpid()}"
            with open(tmp, "w") as fh:
                json.dump(allr, fh, indent=1)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, self.path)

    def append(self, records):
        """Add `records` (a list of dicts) to the store, under its lock, atomically."""
        self.rewrite(lambda old: old + records)

    def replace(self, updated):
        """Replace the records with the record_key of `updated`."""
        by_key = {record_key(r): r for r in updated}
        self.rewrite(lambda old: [by_key.get(record_key(r), r) for r in old])

    def done(self, retry_failed=False, retry_unequilibrated=False):
        """(case, seed) of the samples with records; with retry_failed, those whose every
        record carries an error (a crash, not a missed criterion) count as not done; with
        retry_unequilibrated, those with no equilibrated record.  A retry appends new records;
        the old ones stay in the file and the report uses the latest run of each sample,
        whatever its outcome."""
        records = self.load()
        done = {(r["case"], r["seed"]) for r in records}
        if retry_failed:
            done &= {(r["case"], r["seed"]) for r in records if not r.get("error")}
        if retry_unequilibrated:
            done &= {(r["case"], r["seed"]) for r in records if r.get("equilibrated")}
        return done
