"""cohesive_disk.record_store: one current record list per key, atomic writes, a full disk
reported in one line with no temporary file left."""
import errno
import os
import subprocess
import sys

import pytest

from cohesive_disk import record_store
from cohesive_disk.environment import DiskFull
from cohesive_disk.record_store import RecordStore, StoreError, write_json_atomic

KEY = {"case": "m1_coh", "seed": 3}


def test_put_replaces_never_appends(tmp_path):
    store = RecordStore(tmp_path)
    store.put(KEY, [{"stage": "METHOD1", "error": "capped"}])
    store.put(KEY, [{"stage": "METHOD1", "phi": 0.8}])
    assert store.get(KEY) == [{"stage": "METHOD1", "phi": 0.8}]
    assert store.files() == [str(tmp_path / "m1_coh" / "s3.json")]
    assert store.load_all() == [{"stage": "METHOD1", "phi": 0.8}]
    assert store.get({"case": "m1_coh", "seed": 4}) is None


def test_bad_record_file_is_named(tmp_path):
    store = RecordStore(tmp_path)
    os.makedirs(tmp_path / "m1_coh")
    (tmp_path / "m1_coh" / "s3.json").write_text('[{"phi": 0.8}')
    with pytest.raises(StoreError, match="s3.json is not valid JSON"):
        store.get(KEY)
    (tmp_path / "m1_coh" / "s3.json").write_text('{"phi": 0.8}')
    with pytest.raises(StoreError, match="not a JSON list"):
        store.load_all()


def no_space(*args, **kwargs):
    raise OSError(errno.ENOSPC, "No space left on device")


def test_full_disk_leaves_old_file_and_no_temporary(tmp_path, monkeypatch):
    store = RecordStore(tmp_path)
    store.put(KEY, [{"phi": 0.7}])
    monkeypatch.setattr(record_store.os, "fsync", no_space)
    with pytest.raises(DiskFull, match=r"s3.json: No space left on device"):
        store.put(KEY, [{"phi": 0.8}])
    assert os.listdir(tmp_path / "m1_coh") == ["s3.json"]
    assert store.get(KEY) == [{"phi": 0.7}]


def test_any_failure_removes_the_temporary(tmp_path):
    with pytest.raises(TypeError):
        write_json_atomic(str(tmp_path / "r.json"), [object()])
    assert os.listdir(tmp_path) == []


def test_full_disk_is_one_line_without_traceback(tmp_path):
    """main_guard: the message a study's script prints on ENOSPC, exit status 1."""
    code = ("import errno, os\n"
            "from cohesive_disk import record_store\n"
            "def full(*a): raise OSError(errno.ENOSPC, 'No space left on device')\n"
            "os.fsync = full\n"
            f"store = record_store.RecordStore({str(tmp_path)!r})\n"
            "record_store.main_guard(lambda: store.put({'case': 'c', 'seed': 1}, [{}]), 'sample')\n")
    package = os.path.dirname(os.path.dirname(record_store.__file__))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=package))
    assert proc.returncode == 1
    assert proc.stderr.strip().splitlines() == [
        f"sample: writing {tmp_path}/c/s1.json: No space left on device"]
    assert os.listdir(tmp_path / "c") == []
