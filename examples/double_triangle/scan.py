#!/usr/bin/python3
"""Final contact forces of the double triangle versus impact speed and impact parameter.

    source build/env.sh
    /usr/bin/python3 examples/double_triangle/scan.py [--out DIR] [--speeds 0 0.3 1 3 10]
        [--deltas 0 0.1 0.2 0.3 0.4] [--jobs 2]

Runs in.double_triangle for every (speed, delta), reads the final pair forces of the written
state and writes DIR/forces.csv (one row per run: speed/V*, delta/a, balanced (forces and moments < 1e-4 F0 with
5 contacts), settled (always false here),
number of contacts, N of pairs 1-2 (common base), 1-3, 2-3, 1-4, 2-4 in units of F0) and
DIR/forces.png (N versus speed, one panel per pair, a line per delta; runs stopped by the
step cap drawn as open squares: cohesive_disk.plot.double_triangle_forces).
"""
import argparse
import csv
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

from cohesive_disk import log, plot, read_state

HERE = os.path.dirname(os.path.abspath(__file__))

PAIRS = [(1, 2), (1, 3), (2, 3), (1, 4), (2, 4)]


def run_one(out, speed, delta, extra):
    tag = f"v{speed:g}_d{delta:g}"
    folder = os.path.join(out, tag)
    os.makedirs(folder, exist_ok=True)
    cmd = [os.environ["LMP"], "-in", os.path.join(HERE, "in.double_triangle"), "-log", "log.lammps",
           "-screen", "none", "-var", "speed", str(speed), "-var", "delta", str(delta),
           "-var", "out", "state"] + extra
    p = subprocess.run(cmd, cwd=folder, capture_output=True, text=True)
    eq = log.equilibrium_lines(open(os.path.join(folder, "log.lammps")).read()).get(
        "DOUBLE_TRIANGLE")
    if p.returncode != 0 or not eq:
        return dict(speed=speed, delta=delta, error=f"LAMMPS exit {p.returncode}")
    pairs = read_state(os.path.join(folder, "state")).pairs  # the interacting pairs
    forces = {tuple(sorted((int(i), int(j)))): n
              for i, j, n in zip(pairs["id1"], pairs["id2"], pairs["N"])}
    rec = dict(speed=speed, delta=delta, equilibrated=eq["eq"], settled=eq["settled"],
               contacts=len(forces), steps=eq["step"], error="")
    for pair in PAIRS:
        rec[f"N{pair[0]}{pair[1]}"] = forces.get(pair, float("nan"))
    return rec


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(HERE, "out"))
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.0, 0.3, 1.0, 3.0, 10.0])
    ap.add_argument("--deltas", type=float, nargs="+", default=[0.0, 0.1, 0.2, 0.3, 0.4])
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    extra = []
    grid = [(s, d) for d in a.deltas for s in a.speeds]
    with ThreadPoolExecutor(a.jobs) as pool:
        recs = list(pool.map(lambda sd: run_one(a.out, sd[0], sd[1], extra), grid))
    keys = ["speed", "delta", "equilibrated", "settled", "contacts", "steps"] + [
        f"N{i}{j}" for i, j in PAIRS] + ["error"]
    with open(os.path.join(a.out, "forces.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(recs)
    for r in recs:
        print(" ".join(f"{k}={r.get(k)}" if not isinstance(r.get(k), float) else f"{k}={r[k]:.4g}"
                       for k in keys if k in r))
    plot.save(plot.double_triangle_forces(recs, PAIRS), os.path.join(a.out, "forces.png"), dpi=90)
    print(f"wrote {os.path.join(a.out, 'forces.csv')} and forces.png")


if __name__ == "__main__":
    main()
