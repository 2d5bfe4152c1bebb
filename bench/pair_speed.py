#!/usr/bin/python3
"""Pair-style speed, side by side in one run: cohesive/disk (full model and with features off),
LAMMPS's gran/hooke/history, and pair granular (hooke + linear_history + rolling sds +
mass_velocity damping), on a jammed 2D packing (Phi ~ 0.86, z ~ 4) and a loose cohesive
aggregate, at 1 and 2 MPI ranks.  Prints the pair time per atom-step and per contact-step, and
the ratios.

Every style evaluates the same frozen configuration (no time integration, so no style loses or
gains contacts, and the lists are built once): the pair loop alone is measured.  Times are the
best of --repeat runs, interleaved, because other work on the machine only ever adds time.
With --callgrind the pair compute() of each style is also counted in instructions (valgrind),
which does not depend on the machine's load.

    source build/env.sh && /usr/bin/python3 bench/pair_speed.py [--n 10000] [--steps 1000]

With --portable the full model is also timed with the portable build of the kernels
(COHESIVE_DISK_PORTABLE=1; src/cohesive_disk_hot.h), beside the AVX2 build the processor picks.

The packings are built once and cached in bench/out/ (a few minutes).
"""
import argparse
import math
import os
import re
import subprocess

import numpy as np

import harness
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk.lammps_input import HEAD_2D  # the tests' 2D head; plugin via -var plugin
from cohesive_disk.log import timer_breakdowns

KN = 1.0e4
TAU = 2 * math.pi * math.sqrt(0.125 / KN)  # shortest contact period, m_eff = m_min / 2
DT = TAU / 50



def frozen(data):
    """A scene read from `data` whose disks do not move: the pair loop alone is timed."""
    return HEAD_2D + f"read_data {data}\nneighbor 0.2 bin\ntimestep {DT}\n"


def moving(data):
    return frozen(data) + ("neigh_modify every 1 delay 0 check yes\n"
                           "fix 1 all nve/sphere disc\nfix 2 all enforce2d\n")


FULL = f"kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 1.0 d0 1e-3 kr {1e-4 * KN} mur 0.005"
STYLES = {
    "cohesive/disk full": f"pair_style cohesive/disk\npair_coeff * * {FULL}",
    "cohesive/disk no RR": f"pair_style cohesive/disk\npair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 1.0 d0 1e-3",
    "cohesive/disk no friction": f"pair_style cohesive/disk\npair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0 f0 1.0 d0 1e-3",
    "cohesive/disk elastic only": f"pair_style cohesive/disk\npair_coeff * * kn {KN} kt {KN} zeta 0 mu 0 f0 0 d0 0",
    # gran/hooke/history damps with meff * gamma_n: gamma_n = 2 zeta sqrt(K_N / meff) at meff = 1/2
    "gran/hooke/history": f"pair_style gran/hooke/history {KN} {KN} {2 * 0.8 * math.sqrt(KN / 0.5)} 0.0 0.5 0\npair_coeff * *",
    "granular hooke+rolling": "pair_style granular\n"
    f"pair_coeff * * hooke {KN} {2 * 0.8 * math.sqrt(KN / 0.5)} tangential linear_history {KN} 0.0 0.5 "
    f"rolling sds {1e-4 * KN} 0.0 0.005 damping mass_velocity",
}


# a style run with the portable build of the kernels (src/cohesive_disk_hot.h), beside the AVX2
# one the processor picks: the same forces, the time each build takes
PORTABLE = "cohesive/disk full, portable"


def lammps(script, cwd, nprocs=1, wrapper=(), extra_env=None):
    """The log of `script` (written to cwd/in.bench) run with the plugin (-var plugin)."""
    os.makedirs(cwd, exist_ok=True)
    with open(os.path.join(cwd, "in.bench"), "w") as fh:
        fh.write(script)
    _, plugin = harness.environment()
    return harness.lammps(["-in", "in.bench", "-var", "plugin", plugin], cwd, nprocs,
                          extra_env, wrapper, label="pair_speed")[0]


def build_packings(n, out):
    jammed = os.path.join(out, f"jammed_{n}.data")
    loose = os.path.join(out, f"loose_{n}.data")
    if not os.path.exists(jammed):
        print(f"building a jammed packing of {n} disks (cached in {jammed}) ...", flush=True)
        pos, diam, side = make_istate(n, 0.5, 11)
        write_data(os.path.join(out, "istate_jam.data"), pos, diam, side)
        final = side * math.sqrt(0.5 / 0.86)
        lammps(moving("istate_jam.data") + f"""
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0 f0 0 d0 0
fix squeeze all deform 10 x final 0 {final} y final 0 {final} remap x
fix drag all viscous 0.5
run 30000
unfix squeeze
run 5000
write_data jammed_{n}.data
""", out)
    if not os.path.exists(loose):
        print(f"building a loose cohesive aggregate of {n} disks (cached in {loose}) ...", flush=True)
        pos, diam, side = make_istate(n, 0.45, 12)
        rng = np.random.default_rng(13)
        v0 = 9.48 * math.sqrt(1e-3)
        vel = rng.normal(0, v0 / math.sqrt(2), (n, 2))
        write_data(os.path.join(out, "istate_loose.data"), pos, diam, side, velocities=vel)
        lammps(moving("istate_loose.data") + f"""
pair_style cohesive/disk
pair_coeff * * {FULL}
run 40000
write_data loose_{n}.data
""", out)
    return {"jammed": jammed, "loose": loose}


def pair_time(log):
    """Average over ranks of the pair time of the last run in the log."""
    return timer_breakdowns(log)[-1]["sections"]["Pair"]


def measure(data, style, steps, nprocs, cwd, wrapper=(), extra_env=None):
    log = lammps(frozen(data) + style + f"""
compute z all contact/atom
compute zsum all reduce sum c_z
thermo_style custom step c_zsum
thermo_modify norm no
run 10
run {steps}
""", cwd, nprocs, wrapper, extra_env)
    contacts = float(re.findall(r"^\s+\d+\s+([0-9.e+-]+)\s*$", log, re.M)[-1]) / 2
    natoms = int(re.search(r"with (\d+) atoms", log).group(1))
    return pair_time(log), natoms, contacts


def instructions(data, style, steps, cwd):
    """Instructions spent in the pair style's compute() per atom-step, counted by callgrind."""
    out = os.path.join(cwd, "callgrind.out")
    measure(data, style, steps, 1, cwd, wrapper=(
        "valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
        "--toggle-collect=*Pair*::compute*", "--toggle-collect=*Pair*::eval*"))
    text = subprocess.run(["callgrind_annotate", out], capture_output=True, text=True).stdout
    total = int(re.search(r"([0-9,]+) \(100.0%\)\s+PROGRAM TOTALS", text).group(1).replace(",", ""))
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=10000)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--callgrind", action="store_true", help="also count instructions (slow)")
    ap.add_argument("--portable", action="store_true",
                    help="also time the full model with the portable build of the kernels "
                         "(COHESIVE_DISK_PORTABLE=1), beside the one the processor picks")
    args = ap.parse_args()
    harness.environment()
    out = harness.out_folder()
    packings = build_packings(args.n, out)
    rows = []
    styles = dict(STYLES)
    if args.portable:
        styles[PORTABLE] = STYLES["cohesive/disk full"]
    for name, data in packings.items():
        for nprocs in [int(r) for r in args.ranks.split(",")]:
            best = {}
            for _ in range(args.repeat):
                for style_name, style in styles.items():
                    env = {"COHESIVE_DISK_PORTABLE": "1"} if style_name == PORTABLE else None
                    t, natoms, contacts = measure(data, style, args.steps, nprocs,
                                                  os.path.join(out, "runs"), extra_env=env)
                    if style_name not in best or t < best[style_name][0]:
                        best[style_name] = (t, natoms, contacts)
            for style_name, (t, natoms, contacts) in best.items():
                rows.append((name, nprocs, style_name, t, natoms, contacts))
                print(f"{name:7s} np={nprocs} {style_name:28s} pair {t:8.3f} s  "
                      f"{1e9 * t / (natoms * args.steps):7.1f} ns/atom-step  "
                      f"{1e9 * t / (contacts * args.steps):7.1f} ns/contact-step  "
                      f"z={2 * contacts / natoms:.2f}", flush=True)
    if args.callgrind:
        print("\ninstructions in compute() per atom-step (callgrind, 1 rank, 32 force evaluations):")
        for name, data in packings.items():
            counts = {sn: instructions(data, st, 20, os.path.join(out, "cg")) / (args.n * 32)
                      for sn, st in STYLES.items()}
            for sn, c in counts.items():
                print(f"  {name:7s} {sn:28s} {c:8.1f} instr/atom-step   "
                      f"{c / counts['cohesive/disk full']:.2f} x full")
    print("\nratios of pair time (same packing, same ranks):")
    for name in packings:
        for nprocs in sorted({r[1] for r in rows}):
            sel = {r[2]: r[3] for r in rows if r[0] == name and r[1] == nprocs}
            full = sel["cohesive/disk full"]
            print(f"  {name:7s} np={nprocs}: full/gran-hooke-history = {full / sel['gran/hooke/history']:.3f}"
                  f"   granular/full = {sel['granular hooke+rolling'] / full:.2f}"
                  f"   elastic-only/full = {sel['cohesive/disk elastic only'] / full:.2f}"
                  f"   no-friction/full = {sel['cohesive/disk no friction'] / full:.2f}"
                  f"   no-RR/full = {sel['cohesive/disk no RR'] / full:.2f}"
                  + (f"   portable/gran-hooke-history = {sel[PORTABLE] / sel['gran/hooke/history']:.3f}"
                     if PORTABLE in sel else ""))


if __name__ == "__main__":
    main()
