"""Gather the study's record files (records/samples/<case>/s<seed>.json, one per sample) into
one JSON list (records/results.json), in the order of their files.

    gather.py --records records/samples --to records/results.json
"""
import argparse

from cohesive_disk.record_store import RecordStore, main_guard, write_json_atomic


def main(argv=None):
    """The command line (see the module)."""
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--records", required=True, help="the folder of the record files")
    ap.add_argument("--to", required=True, help="the gathered list (JSON)")
    a = ap.parse_args(argv)
    records = RecordStore(a.records).load_all()
    write_json_atomic(a.to, records)
    print(f"gathered {len(records)} records into {a.to}")


if __name__ == "__main__":
    main_guard(main, "gather.py")
