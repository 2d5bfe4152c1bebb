"""A store of JSON records, one file per sample key, written atomically.

A record is a JSON object; a sample's records (e.g. one per stage of its run) are one JSON
list in the file the key names (``layout``, by default ``{case}/s{seed}.json``).  So there is
never more than one current set of records of a key: storing a key again (a retry) replaces its
file.  Writing is atomic: the list goes to a temporary file beside the target, is flushed and
fsync'ed, then renamed over it; on any failure the temporary file is removed and the old file,
if any, stays whole.  A full file system raises cohesive_disk.environment.DiskFull with a
one-line message (``main_guard`` prints it without a traceback).

>>> store = RecordStore("records/samples")
>>> store.put({"case": "m1", "seed": 1}, [{"stage": "METHOD1", "phi": 0.8}])
>>> store.get({"case": "m1", "seed": 1})[0]["phi"]
0.8
"""
import glob
import json
import os
import sys
import tempfile

from .environment import EnvironmentFailure, from_os_error


class StoreError(Exception):
    """A record file that is not a JSON list of objects (named with the reason)."""


def write_json_atomic(path, value):
    """Write `value` as JSON (indent 1) to `path` atomically (temporary file in the same
    folder, fsync, rename); the temporary file never outlives a failure.  DiskFull or
    IOFailure (one line naming `path`) when the file system refuses."""
    folder = os.path.dirname(os.path.abspath(path))
    tmp = None
    try:
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".", suffix=".tmp",
                                   dir=folder)
        with os.fdopen(fd, "w") as fh:
            json.dump(value, fh, indent=1)
            fh.write("\n")
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
        tmp = None
    except OSError as e:
        raise from_os_error(e, f"writing {path}") from None
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.remove(tmp)


def read_records(path):
    """The list of records in the JSON file `path`, checked (a list of objects); StoreError
    naming the file otherwise."""
    try:
        with open(path) as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as e:
        raise StoreError(f"{path} cannot be read: {e}") from None
    try:
        records = json.loads(text)
    except json.JSONDecodeError as e:
        raise StoreError(f"{path} is not valid JSON (truncated?): {e}") from None
    if not isinstance(records, list) or not all(isinstance(r, dict) for r in records):
        raise StoreError(f"{path} is not a JSON list of record objects")
    return records


class RecordStore:
    """The records under the folder `root`, one file per key (a dict of the key's fields)."""

    def __init__(self, root, layout="{case}/s{seed}.json"):
        self.root = os.path.abspath(root)
        self.layout = layout

    def path(self, key):
        """The file of `key` (a dict with the layout's fields)."""
        return os.path.join(self.root, self.layout.format(**key))

    def put(self, key, records):
        """Store `records` (a list of dicts) as the current records of `key`, replacing any."""
        write_json_atomic(self.path(key), list(records))

    def get(self, key):
        """The current records of `key`, None if there are none."""
        path = self.path(key)
        return read_records(path) if os.path.exists(path) else None

    def files(self):
        """Every record file of the store, sorted."""
        pattern = os.path.join(self.root, self.layout.format_map(_Anything()))
        return sorted(glob.glob(pattern))

    def load_all(self):
        """Every current record of the store, in the order of its files."""
        return [r for path in self.files() for r in read_records(path)]


class _Anything(dict):
    """format_map values that turn a layout into a glob pattern."""

    def __missing__(self, key):
        return "*"


def main_guard(main, prog):
    """Run main() and turn an EnvironmentFailure or a StoreError into a one-line message on
    stderr and exit status 1 (no traceback): for the command-line scripts of a study."""
    try:
        return main()
    except (EnvironmentFailure, StoreError) as e:
        sys.stderr.write(f"{prog}: {e}\n")
        sys.exit(1)
