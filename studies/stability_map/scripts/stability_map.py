#!/usr/bin/python3
"""Where the numerics of cohesive/disk break: the largest time step, in units of the shortest
period tau the pair style computes (contact_law.h shortest_period(): normal K_N or F0/D0,
tangential 3 K_T / m_eff, rolling K_r (1/I_i + 1/I_j), on the lightest disks), at which

- a conservative gas (zeta = mu = mu_r = 0, the other coefficients of the setting) conserves
  the energy E = kinetic (translations, disk rotations m R^2/4 omega^2) + pe to 1e-4 of the
  largest kinetic energy of the run over --steps steps, and
- a dissipative packing (the setting's zeta, mu = 0.5, its mu_r), compacted from a gas by
  fix pr/baro at the setting's P*, loses no atom, stays finite, lets no disk reach the centre of
  another (overlap below half the smallest diameter: at P* = 100, kappa = K_N/P = 100, overlaps of
  0.07 a are the physics, not a blow-up) and (at P* = 0, fixed cell) never gains energy beyond 1 % of the
  largest kinetic energy (velocity Verlet's own error in the sticky contacts reaches a few
  1e-5 of it at tau/50: a blow-up is what this looks for).

Each setting (the Snakefile's SETTINGS) changes one knob of the reference (kappa = 1e4,
zeta = 0.8, mu_r = 0.005 a, D0 = 1e-3 a, diameters in [a/2, a], P* = 0).  The time steps tried
are tau/500 ... tau/2; the answer is the largest one at which that test and every smaller one
passed.

    source build/env.sh
    /usr/bin/python3 scripts/stability_map.py measure --setting "kappa 100" --change kappa=100 \
        --json records/kappa_100.json [--steps 100000] [--n 150]
    /usr/bin/python3 scripts/stability_map.py report records/*.json --markdown report.md
"""
import argparse
import json
import math
import os
import re
import subprocess
import tempfile

import numpy as np

LMP = os.environ.get("LMP")
PLUGIN = os.environ.get("COHESIVE_DISK_PLUGIN")
RUN_TIMEOUT = 300  # s; a stable run of the default size takes 2-20 s
FRACTIONS = [500, 200, 100, 50, 30, 20, 14, 10, 7, 5, 3, 2]  # dt = tau / fraction

REFERENCE = dict(kappa=1e4, zeta=0.8, mur=0.005, d0=1e-3, dmin=0.5, pstar=0.0)


def shortest_period(s, m_min, mr2_min, conservative):
    """An independent copy of the style's tau (contact_law.h) for the law the test runs: F0 = 1,
    K_T = K_N (counted only with friction, i.e. not in the conservative gas), K_r = 1e-4 K_N a^2
    (only with rolling resistance); m_min the lightest mass, mr2_min the smallest m R^2."""
    kn, d0 = s["kappa"], s["d0"]
    m_eff = m_min / 2
    omega_sq = max(kn, 1.0 / d0) / m_eff
    if not conservative:
        omega_sq = max(omega_sq, 3 * kn / m_eff)
        if s["mur"] > 0:
            omega_sq = max(omega_sq, 1e-4 * kn * 2 * (2 / mr2_min))
    return 2 * math.pi / math.sqrt(omega_sq)


def gas(folder, s, n, seed=7):
    from cohesive_disk.istate import place, relax, write_data  # measuring needs the build
    rng = np.random.default_rng(seed)
    diam = rng.uniform(s["dmin"], 1.0, n)
    side = math.sqrt(np.sum(math.pi * diam ** 2 / 4) / 0.4)
    pos = relax(place(diam, side, rng), diam, side)
    mass = diam ** 2
    vel = rng.normal(0.0, 0.05, (n, 2))
    vel -= (mass[:, None] * vel).sum(axis=0) / mass.sum()
    path = os.path.join(folder, "gas.data")
    write_data(path, pos, diam, side, velocities=vel)
    radius = diam / 2
    return path, mass.min(), np.min(mass * radius ** 2)


def script(data, s, dt, steps, conservative):
    from cohesive_disk.lammps_input import HEAD_2D
    kn = s["kappa"]
    if conservative:
        law = f"kn {kn} kt {kn} zeta 0 mu 0 f0 1 d0 {s['d0']}"
    else:
        rolling = f"kr {1e-4 * kn} mur {s['mur']}" if s["mur"] > 0 else ""
        law = f"kn {kn} kt {kn} zeta {s['zeta']} mu 0.5 f0 1 d0 {s['d0']} {rolling}"
    skin = max(0.2, 5 * s["d0"])  # docs: a skin below ~5 D0 lets closing pairs be missed
    baro = ""
    if not conservative and s["pstar"] > 0:
        baro = f"fix baro all pr/baro x {s['pstar']} y {s['pstar']}\n"
    return HEAD_2D + f"""read_data {data}
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * {law}
fix 1 all nve/sphere disc
fix 2 all enforce2d
{baro}compute rot all erotate/sphere
variable erot equal c_rot*1.25
variable etot equal ke+v_erot+pe
compute gap all pair/local p6
compute hmin all reduce min c_gap inputs local
thermo_style custom step atoms ke v_erot pe v_etot c_hmin
thermo_modify lost warn norm no format float %.15g
thermo {max(1, steps // 50)}
timestep {dt}
run {steps}
"""


def run(folder, text):
    with open(os.path.join(folder, "in.map"), "w") as fh:
        fh.write(text)
    try:
        proc = subprocess.run([LMP, "-in", "in.map", "-log", "log.lammps", "-screen", "none",
                               "-var", "plugin", PLUGIN],
                              cwd=folder, capture_output=True, text=True, timeout=RUN_TIMEOUT)
    except subprocess.TimeoutExpired:  # a cell that collapsed or exploded crawls: unstable
        return None
    log = open(os.path.join(folder, "log.lammps")).read()
    blocks = re.findall(r"^\s*Step(.*?)\n(.*?)^Loop time", log, re.M | re.S)
    if proc.returncode != 0 or not blocks:
        return None
    names = ["Step"] + blocks[-1][0].split()
    rows = [r.split() for r in blocks[-1][1].strip().splitlines()]
    rows = [r for r in rows if len(r) == len(names)]
    try:
        data = np.array(rows, dtype=float)
    except ValueError:  # nan or inf printed
        return None
    return {k: data[:, c] for c, k in enumerate(names)}


def passes(th, n, dmin, conservative, fixed_cell):
    if th is None or not np.all(np.isfinite(np.concatenate(list(th.values())))):
        return False
    if np.any(th["Atoms"] != n) or np.min(th["c_hmin"]) < -0.5 * dmin:
        return False
    # the energy scale: the largest kinetic energy of the run (a cohesive gas that condenses
    # turns attraction energy into kinetic energy: its initial value would be too small)
    e, scale = th["v_etot"], np.max(th["KinEng"] + th["v_erot"])
    if conservative:
        return bool(np.max(np.abs(e - e[0])) < 1e-4 * scale)
    return bool(not fixed_cell or np.max(e - e[0]) < 1e-2 * scale)


def largest_stable(folder, s, n, steps, conservative):
    data, m_min, mr2 = gas(folder, s, n)
    tau = shortest_period(s, m_min, mr2, conservative)
    best = None
    for fraction in FRACTIONS:
        th = run(folder, script(data, s, tau / fraction, steps, conservative))
        if not passes(th, n, s["dmin"], conservative, s["pstar"] == 0):
            break
        best = fraction
    return tau, best


def measure_setting(name, change, steps, n):
    """The record of one setting: its coefficients, tau and the largest stable tau/k of the
    conservative gas (not for the knobs it does not have) and of the dissipative packing."""
    s = dict(REFERENCE, **change)
    row = dict(setting=name, **s)
    for conservative in (True, False):
        if conservative and change.keys() & {"zeta", "pstar", "mur"}:
            continue  # the conservative gas does not depend on these knobs
        with tempfile.TemporaryDirectory() as folder:
            tau, best = largest_stable(folder, s, n, steps, conservative)
        row["tau_gas" if conservative else "tau_packing"] = tau
        row["gas" if conservative else "packing"] = best
    return dict(steps=steps, n=n, result=row)


def write_markdown(path, records):
    """The report: one line per record, in the order given."""
    sizes = {(r["n"], r["steps"]) for r in records}
    if len(sizes) != 1:
        raise SystemExit(f"stability_map.py: the records mix run sizes (n, steps) {sorted(sizes)}")
    (n, steps), = sizes

    def cell(v):
        return "-" if v is None else f"τ/{v}"

    def tau(v):
        return "" if v is None else f" (τ = {v:.3g})"
    lines = ["<!-- Generated by studies/stability_map/scripts/stability_map.py report from "
             "records/*.json; do not edit by hand. -->", "",
             "# Stability map: the largest stable time step of cohesive/disk", "",
             "| setting | conservative gas | dissipative packing |", "|---|---|---|"]
    for r in (record["result"] for record in records):
        lines.append(f"| {r['setting']} | {cell(r.get('gas'))}{tau(r.get('tau_gas'))} | "
                     f"{cell(r.get('packing'))}{tau(r.get('tau_packing'))} |")
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
        fh.write(f"\n{n} disks, {steps} steps each; the largest dt = τ/k that passed with every "
                 "smaller one; '-': failed even at τ/500, or not applicable (the conservative "
                 "gas has no damping, friction, rolling resistance or pressure).  τ is the "
                 "shortest period the pair style computes for the law of the test.\n")


def change_value(text):
    key, _, value = text.partition("=")
    if key not in REFERENCE or not value:
        raise argparse.ArgumentTypeError(f"--change {text}: expected KNOB=VALUE with KNOB one of "
                                         f"{', '.join(REFERENCE)}")
    return key, float(value)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    m = sub.add_parser("measure", help="measure one setting into a record")
    m.add_argument("--setting", required=True, help="the setting's name (the report's first column)")
    m.add_argument("--change", type=change_value, nargs="*", default=[],
                   help="KNOB=VALUE changes to the reference " + str(REFERENCE))
    m.add_argument("--steps", type=int, default=100000)
    m.add_argument("--n", type=int, default=150)
    m.add_argument("--json", required=True, help="the record to write")
    r = sub.add_parser("report", help="write the table of the records, in their order")
    r.add_argument("records", nargs="+")
    r.add_argument("--markdown", required=True)
    a = ap.parse_args()
    if a.command == "report":
        records = []
        for path in a.records:
            with open(path) as fh:
                records.append(json.load(fh))
        write_markdown(a.markdown, records)
        return
    if not (LMP and PLUGIN):
        ap.error("source build/env.sh first (LMP, COHESIVE_DISK_PLUGIN)")
    record = measure_setting(a.setting, dict(a.change), a.steps, a.n)
    row = record["result"]
    print(f"{a.setting:14s} gas: tau/{row.get('gas', '-')} (tau {row.get('tau_gas', 0):.4g})  "
          f"packing: tau/{row['packing']} (tau {row['tau_packing']:.4g})", flush=True)
    with open(a.json, "w") as fh:
        json.dump(record, fh, indent=1)


if __name__ == "__main__":
    main()
