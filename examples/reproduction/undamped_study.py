#!/usr/bin/python3
"""Issue 12, equilibrium by the paper's dynamics: why does the undamped dynamics of a method-1
packing need more than 1e6 steps to meet the equilibrium criterion?  Each sample runs
examples/reproduction/in.undamped_watch (method 1, the paper's dynamics only, then frames of
the state), and each frame is analysed: which disks carry the residual forces, where the
kinetic energy sits (by disk coordination, translation/rotation) and, from the linearised
dynamics (cohesive_disk.modal_damping), in which vibrational modes and how fast the contact
law damps them.  Records: docs/reproduction/undamped_study.json; report: docs/undamped_dynamics.md.

    source build/env.sh
    /usr/bin/python3 examples/reproduction/undamped_study.py run [--runs DIR]
    /usr/bin/python3 examples/reproduction/undamped_study.py report

Resumable: a sample already in the JSON is skipped.
"""
import argparse
import json
import math
import os
import subprocess
import time

import numpy as np

from cohesive_disk import modal_damping, read_frames, read_states
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk.log import thermo_tables
from cohesive_disk.scene import scene_timestep
from cohesive_disk.state import PairKind

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RECORDS = os.path.join(ROOT, "docs", "reproduction", "undamped_study.json")
REPORT = os.path.join(ROOT, "docs", "undamped_dynamics.md")
RUNS = os.path.join(HERE, "out", "undamped")
SCRIPT = os.path.join(HERE, "in.undamped_watch")
MODES = 300          # the softest modes computed (they carry > 99.9 % of the kinetic energy)
F_TOL, KE_TOL = 1e-4, 5e-8   # the criterion: net force / F1, kinetic energy per disk / (F1 a)

# the samples: the conditions of driver.py's method1_undamped set (Phi_I = 0.36, mu = 0.5,
# kappa = 1e4, N = 1400), 2e5 undamped steps (the main tables' cap), then 40 frames 250 apart
CASES = [dict(name=f"phi0.36_mu0.5_{'rr' if mur else 'norr'}", phi_I=0.36, mu=0.5, mur=mur,
              kappa=1e4, n=1400, max_steps=200000, frames=40, frame_every=250)
         for mur in (0.0, 0.005)]
SEEDS = (1, 2)


def load(path=RECORDS):
    return json.load(open(path)) if os.path.exists(path) else []


def store(record, path=RECORDS):
    records = [r for r in load(path) if r["sample"] != record["sample"]] + [record]
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(sorted(records, key=lambda r: r["sample"]), f, indent=1)
    os.replace(tmp, path)


def run_sample(case, seed, runs):
    folder = os.path.join(runs, case["name"], f"s{seed}")
    os.makedirs(folder, exist_ok=True)
    for ext in (".atoms", ".contacts", ".json"):   # the watch appends: start afresh
        if os.path.exists(os.path.join(folder, "w_watch" + ext)):
            os.remove(os.path.join(folder, "w_watch" + ext))
    pos, diam, side = make_istate(case["n"], case["phi_I"], seed)
    write_data(os.path.join(folder, "istate.data"), pos, diam, side)
    cmd = [os.environ["LMP"], "-in", SCRIPT, "-log", "log.lammps", "-screen", "none",
           "-var", "data", "istate.data", "-var", "out", "w"]
    for k in ("kappa", "mu", "mur", "max_steps", "frames", "frame_every"):
        cmd += ["-var", k, str(case[k])]
    start = time.time()
    subprocess.run(cmd, cwd=folder, check=True)
    return folder, time.time() - start


def interaction_counts(state):
    """Interactions (contacts and distant attractions) and contacts of every disk."""
    i, j = state.pair_indices()
    kind = state.pairs["contact"].astype(int)
    n = state.n_disks
    def count(mask):
        return np.bincount(i[mask], minlength=n) + np.bincount(j[mask], minlength=n)
    return count(kind != int(PairKind.NONE)), count(kind == int(PairKind.CONTACT))


def analyse_frame(state, frame, case, run_time, modes=MODES):
    """One frame: residual forces, kinetic energy by class and by mode."""
    c = state.coefficients
    a = frame.columns
    v = np.column_stack([a["vx"], a["vy"]])
    omega = a["omegaz"]
    n = state.n_disks
    f1 = max(1.0, c.get("f0", 1.0))      # F1 = max(F0, P a), P* = 0.01
    force = np.hypot(a["fx"], a["fy"]) / f1
    interactions, contacts = interaction_counts(state)
    cls = np.minimum(interactions, 4)
    m, r = state.mass, state.radius
    ke_t = 0.5 * m * (v ** 2).sum(axis=1)
    ke_r = 0.25 * m * r ** 2 * omega ** 2
    ke = ke_t + ke_r
    kind = state.pairs["contact"].astype(int)
    at_coulomb = (kind == int(PairKind.CONTACT)) & (
        np.abs(state.pairs["T"]) >= c["mu"] * state.pairs["Ne"] * (1 - 1e-9))

    lin = modal_damping.linearise(state, c["kn"], c["kt"], c["zeta"], c.get("f0", 0.0),
                                  c.get("d0", 0.0), c.get("kr", 0.0),
                                  rolling=c.get("mur", 0.0) > 0)
    mds = modal_damping.modes(lin, count=modes)
    vel = modal_damping.velocity_field(v, omega)
    e = modal_damping.modal_kinetic_energy(lin, mds, vel)
    total = modal_damping.kinetic_energy(lin, vel)
    positive = ~np.isnan(mds.zeta)
    decay = np.full(len(e), np.inf)   # energy decay time 1/(2 zeta omega)
    decay[positive] = 1.0 / (2.0 * mds.zeta[positive] * np.sqrt(mds.omega2[positive]))
    top = np.argsort(e)[::-1][:8]
    return dict(
        step=frame.timestep,
        max_force=float(force.max()),
        disks_over_force_tol=int((force > F_TOL).sum()),
        over_tol_by_interactions=np.bincount(cls[force > F_TOL], minlength=5).tolist(),
        disks_by_interactions=np.bincount(cls, minlength=5).tolist(),
        ke_per_disk=float(ke.sum() / n),
        ke_rotational_share=float(ke_r.sum() / ke.sum()),
        ke_share_by_interactions=(np.bincount(cls, weights=ke, minlength=5) / ke.sum()).tolist(),
        contacts=int((kind == int(PairKind.CONTACT)).sum()),
        contacts_at_coulomb=int(at_coulomb.sum()),
        dof=len(lin.mass),
        undamped_dimension=modal_damping.undamped_dimension(lin),
        zero_modes=int((~positive).sum()),
        modes_computed=len(e),
        ke_share_computed=float(e.sum() / total),
        ke_share_zero_modes=float(e[~positive].sum() / total),
        ke_share_slower_than_run=float(e[positive & (decay > run_time)].sum() / total),
        slowest_decay=float(decay[positive].max()),
        top_modes=[dict(omega=float(np.sqrt(max(mds.omega2[k], 0.0))),
                        zeta=None if np.isnan(mds.zeta[k]) else float(mds.zeta[k]),
                        decay=None if not np.isfinite(decay[k]) else float(decay[k]),
                        share=float(e[k] / total)) for k in top],
        softest_positive_omega=float(np.sqrt(mds.omega2[positive].min())),
    )


def measure(case, seed, folder, wall):
    prefix = os.path.join(folder, "w_watch")
    states = read_states(prefix)
    frames = read_frames(prefix + ".atoms")
    dt = scene_timestep(case["kappa"])
    run_time = case["max_steps"] * dt
    picked = sorted({0, len(frames) // 2, len(frames) - 1})
    analysed = [analyse_frame(states[k], frames[k], case, run_time) for k in picked]
    log = open(os.path.join(folder, "log.lammps")).read()
    lines = [line.split()[1:] for line in log.splitlines() if line.startswith("FRAME ")]
    series = np.array(lines, dtype=float) if lines else np.zeros((0, 7))
    table = thermo_tables(log)[0]
    return dict(sample=f"{case['name']}_s{seed}", **case, seed=seed, wall_s=round(wall, 1),
                dt=dt, run_time=run_time, analysed_frames=analysed,
                criteria_series=dict(step=series[:, 0].tolist(),
                                     force=series[:, 1].tolist(), moment=series[:, 2].tolist(),
                                     stress=series[:, 3].tolist(),
                                     kinetic=series[:, 4].tolist(),
                                     cell_rate=np.abs(series[:, 5:7]).max(axis=1).tolist()),
                thermo=dict(step=table["Step"].tolist(), eq_force=table["eq_force"].tolist(),
                            eq_kinetic=table["eq_kinetic"].tolist(), phi=table["phi"].tolist()))


def run(args):
    done = {r["sample"] for r in load()}
    for case in CASES:
        for seed in SEEDS:
            name = f"{case['name']}_s{seed}"
            if name in done:
                print(f"{name}: already recorded")
                continue
            folder, wall = run_sample(case, seed, args.runs)
            store(measure(case, seed, folder, wall))
            print(f"{name}: {wall:.0f} s")


def remeasure(args):
    """Measure the recorded samples again from their run folders (no LAMMPS run)."""
    for r in load():
        case = next(c for c in CASES if c["name"] == r["name"])
        folder = os.path.join(args.runs, case["name"], f"s{r['seed']}")
        store(measure(case, r["seed"], folder, r["wall_s"]))
        print(f"{r['sample']}: measured again")


def fmt_share(values):
    return " / ".join(f"{100 * v:.0f}" for v in values)


def report(_args):
    records = load()
    rows, modes_rows = [], []
    for r in records:
        for f in r["analysed_frames"]:
            rows.append(f"| {r['sample']} | {f['step']} | {f['max_force']:.1e} | "
                        f"{f['disks_over_force_tol']}/{sum(f['disks_by_interactions'])} | "
                        f"{f['ke_per_disk']:.1e} ({f['ke_per_disk'] / KE_TOL:.0f}×) | "
                        f"{100 * f['ke_rotational_share']:.0f} % | "
                        f"{fmt_share(f['ke_share_by_interactions'])} | "
                        f"{f['contacts_at_coulomb']}/{f['contacts']} | "
                        f"{f['undamped_dimension']}/{f['dof']} | {f['zero_modes']} | "
                        f"{100 * f['ke_share_zero_modes']:.0f} % | "
                        f"{100 * f['ke_share_slower_than_run']:.0f} % | "
                        f"{f['slowest_decay']:.0f} |")
        last = r["analysed_frames"][-1]
        modes_rows += [f"| {r['sample']} | {m['omega']:.2f} | "
                       f"{'—' if m['zeta'] is None else format(m['zeta'], '.4f')} | "
                       f"{'∞' if m['decay'] is None else format(m['decay'], '.0f')} | "
                       f"{100 * m['share']:.1f} % |" for m in last["top_modes"][:5]]
    if not records:
        text = "No records: run `examples/reproduction/undamped_study.py run`.\n"
    else:
        all_frames = [f for r in records for f in r["analysed_frames"]]
        zero = [f["ke_share_zero_modes"] for f in all_frames]
        slow = [f["ke_share_slower_than_run"] for f in all_frames]
        both = [a + b for a, b in zip(zero, slow)]
        undamped = [f["undamped_dimension"] / f["dof"] for f in all_frames]
        over = [f["disks_over_force_tol"] / sum(f["disks_by_interactions"]) for f in all_frames]
        ke = [f["ke_per_disk"] / KE_TOL for f in all_frames]
        coulomb = [f["contacts_at_coulomb"] for f in all_frames]
        decay = [f["slowest_decay"] for f in all_frames]
        run_time = records[0]["run_time"]
        dt = records[0]["dt"]
        # the modes that hold the energy: positive modes with >= 5 % of a frame's energy
        holding = [m for f in all_frames for m in f["top_modes"]
                   if m["zeta"] is not None and m["share"] >= 0.05]
        omegas = [m["omega"] for m in holding] or [float("nan")]
        zetas = [m["zeta"] for m in holding] or [float("nan")]
        computed = min(f["ke_share_computed"] for f in all_frames)
        cell_rate = max(max(r["criteria_series"].get("cell_rate") or [float("nan")])
                        for r in records)
        events = sum(f["max_force"] > 1e-2 for f in all_frames)
        text = f"""## Findings

Every number below is read from the records (min–max over the {len(all_frames)} analysed
frames of {len(records)} samples).

1. **The whole packing vibrates, not a few rattlers.** After the {records[0]['max_steps']:.0e}
   undamped steps of the main tables, {100 * min(over):.0f}–{100 * max(over):.0f} % of the disks
   carry a net force above the tolerance 1e-4 F1, in every coordination class, and the kinetic
   energy per disk is {min(ke):.0f}–{max(ke):.0f} times the criterion's 5e-8 F1 a.  Almost no
   contact slides ({min(coulomb)}–{max(coulomb)} at the Coulomb limit): friction dissipates
   nothing; only the normal viscous force can.
   In {events} of the {len(all_frames)} frames the largest force exceeds 1e-2 F1: contacts
   still open and close (rearrangements) at this stage.
2. **The contact law damps only normal relative motion, and half the directions of motion
   stretch no normal.**  The motions that change no contact's normal gap span
   {100 * min(undamped):.0f}–{100 * max(undamped):.0f} % of the 3N degrees of freedom
   (translations and spins; 3N minus the rank of the contacts' normal rows): they have no
   damping at all in the linearised dynamics.  Vibrational modes mix both kinds of motion,
   so their damping ratios ζ_k = φᵀCφ/(2ω) lie between the paper's ζ = 0.8 (normal-dominated
   modes) and nearly 0.
3. **The residual kinetic energy sits in the softest modes and in the floppy mechanisms.**
   {100 * min(both):.0f}–{100 * max(both):.0f} % of it is in zero modes (floppy
   mechanisms and free rattlers: {100 * min(zero):.0f}–{100 * max(zero):.0f} %, never
   damped in the linear dynamics: they drift until they run into contacts) or in modes whose
   energy decay time 1/(2ζω) exceeds the {run_time:.0f} T0 of the run
   ({100 * min(slow):.0f}–{100 * max(slow):.0f} %): a handful of the softest modes (those
   holding ≥ 5 % of a frame's energy: ω = {min(omegas):.2f}–{max(omegas):.2f} T0⁻¹, periods
   of {2 * math.pi / max(omegas):.0f}–{2 * math.pi / min(omegas):.0f} T0 against the contact
   period 2π√(m/2K_N) ≈ {2 * math.pi * math.sqrt(0.5 / records[0]['kappa']):.3f} T0 of unit
   disks), with ζ_k = {min(zetas):.4f}–{max(zetas):.4f}.
   The slowest computed decay time is {min(decay):.3g}–{max(decay):.3g} T0, i.e.
   {min(decay) / dt:.1e}–{max(decay) / dt:.1e} steps at dt = {dt:.2e}: that is why the paper's
   dynamics needs more than 1e6 steps, and why the damped settling (which damps every
   direction) is fast.
4. **What it means for the paper's dynamics.** By scaling (not measured here), the steps
   these modes need do not depend on κ (ω ∝ √K_N and dt ∝ 1/√K_N; ζ_k depends on the contact
   geometry only), so κ = 1e5 needs as many steps, each √10 shorter in time.  The cell is
   not where the energy is: it is held fixed in the linearisation, and its strain rate stays
   below {cell_rate:.1e} T0⁻¹ over the watched frames, so another cell mass or reading of the
   cell equation would not change this.  Reaching the criterion
   without help means integrating the slowest of these modes for a few decay times, several
   1e6 steps per sample; the main tables use the settling stage instead and show the
   difference on the same I-states (docs/reproduction/README.md, "The settling stage against
   the paper's dynamics alone").
"""
        text += """
## Frames

N = 1400, Φ_I = 0.36, μ = 0.5, κ = 1e4, P* = 0.01 (method 1, `in.undamped_watch`).  Columns:
largest net force / F1; disks above 1e-4 F1; kinetic energy per disk / (F1 a) (and in units of
the criterion); its rotational share; its share (%) carried by disks with 0 / 1 / 2 / 3 / ≥ 4
interactions; contacts at the Coulomb limit; dimension of the motions that stretch no contact
normal (undamped directions) over 3N; zero modes; the kinetic energy in the zero modes and in
the modes slower than the run; the slowest decay time 1/(2ζω) (T0) among the computed modes
(the {MODES} softest, which carry at least {COMPUTED} % of the kinetic energy).

| sample | step | max F | disks > tol | KE/disk | rot. | KE share by interactions (%) | at Coulomb | undamped dirs | zero modes | KE in zero modes | KE in modes slower than the run | slowest decay (T0) |
|---|---|---|---|---|---|---|---|---|---|---|---|---|
""".replace("{MODES}", str(MODES)).replace("{COMPUTED}", f"{100 * computed:.2f}") + \
            "\n".join(rows) + """

## The modes that hold the kinetic energy (last frame of each sample)

| sample | ω (T0⁻¹) | ζ_k | decay time (T0) | share of KE |
|---|---|---|---|---|
""" + "\n".join(modes_rows) + "\n"
    head = """# Why the paper's dynamics equilibrates slowly here (issue 12)

Generated by `examples/reproduction/undamped_study.py report` from
`docs/reproduction/undamped_study.json`; do not edit by hand.  The linearised dynamics:
`cohesive_disk.modal_damping` (stiffness of the contact springs and of the distant attraction,
normal viscous damping only, disk masses and inertias; the cell held fixed, prestress terms
left out).

"""
    with open(REPORT, "w") as f:
        f.write(head + text)
    print(f"wrote {os.path.relpath(REPORT, ROOT)} ({len(records)} samples)")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run and analyse the samples not yet recorded")
    r.add_argument("--runs", default=RUNS, help=f"run folders (default {RUNS})")
    r.set_defaults(func=run)
    m = sub.add_parser("remeasure", help="measure the recorded samples again from their runs")
    m.add_argument("--runs", default=RUNS, help=f"run folders (default {RUNS})")
    m.set_defaults(func=remeasure)
    sub.add_parser("report", help=f"write {REPORT}").set_defaults(func=report)
    args = p.parse_args()
    args.func(args)


if __name__ == "__main__":
    main()
