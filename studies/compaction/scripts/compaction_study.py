#!/usr/bin/python3
"""Issue 12, the compaction dynamics of method 1: which reading of the cell dynamics gives the
paper's sign of dPhi/d(eps_dot)?  Runs examples/method1/in.method1 for each reading (fix
pr/baro keywords strain, inertia, kinetic; docs/fix_pr_baro.rst), uncapped and with erate 0.015
(and 0.05), records peak strain rate, Phi and z of each sample in records/NAME.json (the design:
design.py), and writes report.md and figures/ from those records.  The Snakefile runs it:

    source build/env.sh
    snakemake -s studies/compaction/Snakefile -n             # the samples not yet recorded
    snakemake -s studies/compaction/Snakefile --cores 2      # run them, then the report

by hand, from studies/compaction (what the Snakefile's rules call):

    /usr/bin/python3 scripts/compaction_study.py sample NAME       # records/NAME.json
    /usr/bin/python3 scripts/compaction_study.py watch NAME        # records/watch_NAME.json
    /usr/bin/python3 scripts/compaction_study.py snapshots         # figures/compaction_snapshots.png
    /usr/bin/python3 scripts/compaction_study.py remeasure         # records from their runs
    /usr/bin/python3 scripts/compaction_study.py report            # report.md, figures/compaction_watch.png

Each run is the paper's (undamped) dynamics for max_steps steps, no settling stage: Phi and z
are those at the end (with the equilibrium flag), which is what the compaction made.  A capped
sample whose uncapped twin never reached the cap is not run (it would repeat the twin bit for
bit): its record says so and the report counts it as not run.  Runs go to out/ (git-ignored).
"""
import argparse
import glob
import json
import math
import os
import re
import time

import numpy as np

from cohesive_disk import read_frames
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk.lammps_run import run_lammps
from cohesive_disk.log import error_line
from cohesive_disk.method_sample import VSTAR  # V* = sqrt(F0 D0)
from cohesive_disk.scene import method_script, scene_timestep
from cohesive_disk.stats import summarize
from design import CAPS, SETS, VARIANTS, WATCHED, cap_cannot_engage, samples, uncapped_twin

STUDY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # studies/compaction
RECORDS = os.path.join(STUDY, "records")
REPORT = os.path.join(STUDY, "report.md")
FIGURES = os.path.join(STUDY, "figures")
RUNS = os.path.join(STUDY, "out")
SERIES_EVERY = 20
SKIPPED = "skipped"  # the key of a record of a sample not run (its reason)

# --------------------------------------------------------------------------------------------
# one run


def istate(folder, phi_I, seed, n):
    path = os.path.join(folder, "istate.data")
    if not os.path.exists(path):
        pos, diam, side = make_istate(n, phi_I, seed)
        write_data(path, pos, diam, side)
    return path


def run_method1(s, folder, extra_vars=None):
    """Run in.method1 on the sample `s` in `folder`: (LammpsRun, wall time in s)."""
    os.makedirs(folder, exist_ok=True)
    data = istate(folder, s["phi_I"], s["seed"], s["N"])
    keywords = " ".join(k for k in (s["keywords"], CAPS[s["cap"]]) if k)
    var = {"data": data, "out": os.path.join(folder, "state"), "kappa": s["kappa"], "mu": s["mu"],
           "mur": s["mur"], "max_steps": s["max_steps"], "settle_damping": 0,
           "thermo_every": 20000, "series_every": SERIES_EVERY}
    var.update(extra_vars or {})
    if keywords:
        var["baro_extra"] = keywords
    start = time.time()
    run = run_lammps(method_script(1), var, folder)
    return run, time.time() - start


def read_series(folder):
    """step, eps_dot_x, eps_dot_y, phi every SERIES_EVERY steps (fix ave/time file)."""
    return np.loadtxt(os.path.join(folder, "state.series"), comments="#")


def measure(s, folder, returncode, wall):
    """The record of sample `s` from its run folder (the run's exit code `returncode`)."""
    r = dict(s, wall_s=round(wall, 1))
    log = open(os.path.join(folder, "log.lammps")).read()
    m = re.search(r"^EQUILIBRIUM METHOD1 (.*)$", log, re.M)
    if returncode != 0 or not m:
        r["error"] = error_line(log) or f"exit {returncode}"
        return r
    v = [float(x) for x in m.group(1).split()]
    r.update(steps=int(v[0]), time=v[1], phi=v[2], z=v[3], equilibrated=bool(v[8]))
    series = read_series(folder)
    step, rate, phi = series[:, 0], np.abs(series[:, 1:3]).max(axis=1), series[:, 3]
    k = int(np.argmax(rate))
    dt = scene_timestep(s["kappa"])
    r.update(peak_rate=float(rate[k]), t_peak=float(step[k] * dt), phi_at_peak=float(phi[k]),
             final_rate=float(rate[-1]))
    # the cell's inertia and its momentum M eps_dot at the peak: M = 0.3 sum(m)/sqrt(Lx Ly)
    # (fix pr/baro's default) or the 'mass' keyword
    data = open(os.path.join(folder, "istate.data")).read()
    side = float(re.search(r"^0 (\S+) xlo xhi", data, re.M).group(1))
    atoms = data.split("Atoms")[1].splitlines()
    total_mass = sum(float(line.split()[2]) ** 2 for line in atoms if len(line.split()) >= 7)
    given = re.search(r"mass (\S+)", s["keywords"])
    r["cell_mass"] = float(given.group(1)) if given else 0.3 * total_mass / side
    r["cell_momentum_peak"] = r["cell_mass"] * r["peak_rate"]
    # the areal (volumetric) true strain rate -Adot/A = dln(Phi)/dt, its peak
    areal = np.gradient(np.log(phi), step * dt)
    r["peak_areal_rate"] = float(areal.max())
    # has Phi stopped moving? its change over the last quarter of the run
    late = step >= 0.75 * step[-1]
    r["phi_drift_last_quarter"] = float(phi[late][-1] - phi[late][0])
    # Phi when the strain rate has fallen to 1/10 of its peak after it (the end of the collapse)
    after = np.nonzero((np.arange(len(rate)) > k) & (rate < 0.1 * rate[k]))[0]
    r["t_collapse_end"] = float(step[after[0]] * dt) if len(after) else None
    r["phi_collapse_end"] = float(phi[after[0]]) if len(after) else None
    return r


# --------------------------------------------------------------------------------------------
# records: one JSON file per sample, records/NAME.json (the Snakefile's job outputs)


def record_path(name):
    return os.path.join(RECORDS, f"{name}.json")


def write_record(record, path=None):
    with open(path or record_path(record["name"]), "w") as fh:
        json.dump(record, fh, indent=1, sort_keys=True)
        fh.write("\n")


def load(folder=RECORDS):
    """The records of the samples that were run (not the ones skipped), in the design's order
    (the sets, then the watched runs, then any other by name)."""
    order = list(samples()) + ["watch_" + s["name"] for s in WATCHED]
    records = []
    for path in glob.glob(os.path.join(folder, "*.json")):
        with open(path) as fh:
            record = json.load(fh)
        if SKIPPED not in record:
            records.append(record)
    return sorted(records, key=lambda r: (order.index(r["name"]) if r["name"] in order
                                          else len(order), r["name"]))


def run_sample(s):
    """The record of sample `s`: its run and measurement, or why it is not run."""
    twin = uncapped_twin(s)
    if twin and os.path.exists(record_path(twin)):
        with open(record_path(twin)) as fh:
            if cap_cannot_engage(s, [json.load(fh)]):
                return dict(name=s["name"], **{SKIPPED: f"the cap cannot engage: {twin} "
                                                        "never reached it"})
    folder = os.path.join(RUNS, s["name"])
    run, wall = run_method1(s, folder)
    return measure(s, folder, run.returncode, wall)


# --------------------------------------------------------------------------------------------
# watching the collapse: contacts formed and broken per unit strain, approach speeds


def watch_frames(folder):
    """[(step, box (2x2: lo, hi per axis), atoms (id x y vx vy, by id), pairs (id1 id2 kind))]
    of the watch dumps of a run (cohesive_disk.read_frames)."""
    atoms = read_frames(os.path.join(folder, "state_watch.atoms"))
    pairs = read_frames(os.path.join(folder, "state_watch.contacts"))
    out = []
    for a, p in zip(atoms, pairs):
        table = np.column_stack([a.columns[c] for c in ("id", "x", "y", "vx", "vy")])
        kinds = np.column_stack(list(p.columns.values()))  # id1 id2 kind, in the dump's order
        box = np.column_stack([a.box.lo, a.box.hi])
        out.append((a.timestep, box, table[np.argsort(table[:, 0])], kinds))
    return out


def istate_diameters(folder):
    """The diameters of the I-state of a run folder, in the order of its Atoms section."""
    data = open(os.path.join(folder, "istate.data")).read().split("Atoms")[1].split("\n")
    return np.array([float(line.split()[2]) for line in data if len(line.split()) >= 7])


def approach_speeds(atoms, box, diameters, gap=0.1):
    """True normal approach speeds (peculiar plus affine) of the pairs whose surfaces are within
    `gap` of each other and closing; needs the cell rate, so returns (pairs, dx, dv_peculiar)."""
    from scipy.spatial import cKDTree
    side = box[:, 1] - box[:, 0]
    pos = (atoms[:, 1:3] - box[:, 0]) % side
    tree = cKDTree(pos, boxsize=side)
    pairs = tree.query_pairs(1.0 + gap, output_type="ndarray")
    d = pos[pairs[:, 1]] - pos[pairs[:, 0]]
    d -= side * np.round(d / side)
    dist = np.linalg.norm(d, axis=1)
    h = dist - 0.5 * (diameters[pairs[:, 0]] + diameters[pairs[:, 1]])
    keep = (h > 0) & (h < gap)
    dv = atoms[pairs[keep, 1], 3:5] - atoms[pairs[keep, 0], 3:5]
    return d[keep], dist[keep], dv


def centre_and_border_fractions(atoms, box, diameters):
    """Solid fraction of the disks whose centres are in the central square (half the cell's
    sides, a quarter of its area) and of the rest: a homogeneous packing has both equal; a lab
    frame compaction, which the images carry in from the cell's boundary, does not."""
    side = box[:, 1] - box[:, 0]
    f = ((atoms[:, 1:3] - box[:, 0]) % side) / side
    centre = np.all(np.abs(f - 0.5) < 0.25, axis=1)
    area = math.pi * diameters ** 2 / 4
    cell_area = side[0] * side[1]
    return (float(area[centre].sum() / (0.25 * cell_area)),
            float(area[~centre].sum() / (0.75 * cell_area)))


def watch(s, watch_every, run=True, runs=RUNS):
    """The watched record of sample `s` (frames every `watch_every` steps: contacts formed and
    broken, approach speeds; Phi(t) and the strain rate), from a run made now or, with
    run=False, from the one already in its folder."""
    name = "watch_" + s["name"]
    folder = os.path.join(runs, name)
    if run:
        lammps_run, wall = run_method1(s, folder, {"watch_every": watch_every})
        returncode = lammps_run.returncode
    else:  # analyse the run already in the folder again
        returncode = 0
        wall = next((r["wall_s"] for r in load() if r["name"] == name), None)
    r = measure(s, folder, returncode, wall)
    r["name"] = name
    r["watch_every"] = watch_every
    if "error" in r:
        return r
    series = read_series(folder)
    watched = watch_frames(folder)
    diam = istate_diameters(folder)
    dt = scene_timestep(s["kappa"])
    rate_at = dict(zip(series[:, 0].astype(int), series[:, 1:3]))
    frames = []
    previous = None
    for step, box, a, p in watched:
        side = box[:, 1] - box[:, 0]
        contacts = {(int(min(i, j)), int(max(i, j))) for i, j, kind in p if kind >= 0}
        frame = dict(step=int(step), t=step * dt, phi=None, strain=None, contacts=len(contacts),
                     formed=None, broken=None)
        frame["strain"] = float(1.0 - math.sqrt(side[0] * side[1] / frames[0]["area"])
                                ) if frames else 0.0
        frame["area"] = float(side[0] * side[1])
        frame["phi"] = float(np.sum(math.pi * diam ** 2 / 4) / frame["area"])
        if previous is not None:
            frame["formed"] = len(contacts - previous)
            frame["broken"] = len(previous - contacts)
        previous = contacts
        rate = rate_at.get(int(step))
        if rate is not None:
            # true relative velocity: peculiar difference + affine (Ldot/L) dx, Ldot = -L0 eps_dot
            # (engineering; 'strain true' has Ldot = -L eps_dot)
            lengths0 = np.array([frames[0]["side"][0], frames[0]["side"][1]]) if frames else side
            ref = side if "strain true" in s["keywords"] else lengths0
            ldot_over_l = -rate * ref / side
            d, dist, dv = approach_speeds(a, box, diam)
            if len(dist):
                vn = -np.einsum("ij,ij->i", dv + d * ldot_over_l, d) / dist
                closing = vn[vn > 0]
                frame["approaching_pairs"] = int(len(closing))
                if len(closing):
                    frame["approach_median_over_vstar"] = float(np.median(closing) / VSTAR)
                    frame["approach_p90_over_vstar"] = float(np.percentile(closing, 90) / VSTAR)
            speed = np.linalg.norm(a[:, 3:5], axis=1)
            frame["peculiar_speed_rms_over_vstar"] = float(np.sqrt(np.mean(speed ** 2)) / VSTAR)
        frame["side"] = [float(x) for x in side]
        frames.append(frame)
    for f in frames:
        f.pop("side", None)
    r["frames"] = frames
    r["phi_centre"], r["phi_border"] = centre_and_border_fractions(watched[-1][2], watched[-1][1],
                                                                   diam)
    # Phi(t) and eps_dot(t), every 10th sample, for the figure
    thin = series[::10]
    r["series"] = dict(t=[round(x * dt, 4) for x in thin[:, 0]],
                       rate=[round(float(x), 6) for x in np.abs(thin[:, 1:3]).max(axis=1)],
                       phi=[round(float(x), 5) for x in thin[:, 3]])
    return r


# --------------------------------------------------------------------------------------------
# the report

def mean_std(values):
    """(mean, sample standard deviation) of the values (cohesive_disk.stats: None and NaN are
    missing; None where undefined)."""
    summary = summarize(values)
    return summary.mean, summary.std


def fmt(mean, std, digits=3):
    if mean is None:
        return "–"
    return f"{mean:.{digits}f}" + (f" ± {std:.{digits}f}" if std is not None else "")


def main_table(records):
    rows = ["| reading (keywords) | Φ_I | μ, RR | cap | seeds | peak ε̇ (T0⁻¹) | peak −Ȧ/A "
            "(T0⁻¹) | Φ | z | Φ drift, last ¼ | eq | wall (s) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    keys = sorted({(r["kappa"], r["variant"], r["phi_I"], r["friction"], r["cap"])
                   for r in records if "frames" not in r and "error" not in r},
                  key=lambda k: (k[0], k[2], k[3], list(VARIANTS).index(k[1]),
                                 list(CAPS).index(k[4])))
    for kappa, variant, phi_I, friction, cap in keys:
        rs = [r for r in records if "frames" not in r and "error" not in r and
              (r["kappa"], r["variant"], r["phi_I"], r["friction"], r["cap"]) ==
              (kappa, variant, phi_I, friction, cap)]
        label = f"{variant} (`{VARIANTS[variant] or 'default'}`)"
        if kappa != 1e4:
            label += f", κ = {kappa:.0e}"
        rows.append(
            f"| {label} | {phi_I} | {friction.replace('_', ', ')} | {cap} | "
            f"{','.join(str(r['seed']) for r in rs)} | "
            f"{fmt(*mean_std([r['peak_rate'] for r in rs]), digits=4)} | "
            f"{fmt(*mean_std([r.get('peak_areal_rate') for r in rs]), digits=3)} | "
            f"{fmt(*mean_std([r['phi'] for r in rs]))} | {fmt(*mean_std([r['z'] for r in rs]), 2)}"
            f" | {max(abs(r['phi_drift_last_quarter']) for r in rs):.1e} | "
            f"{sum(r['equilibrated'] for r in rs)}/{len(rs)} | "
            f"{np.mean([r['wall_s'] for r in rs]):.0f} |")
    return "\n".join(rows)


def verdict(differences):
    """The paper's sign (negative: capped or higher Phi_I less dense) resolved when the mean
    is beyond two standard errors of zero."""
    m, sd = mean_std(differences)
    if m is None or sd is None:
        return "not resolved (n < 2)"
    if abs(m) <= 2 * sd / math.sqrt(len(differences)):
        return "not resolved"
    return "paper's sign" if m < 0 else "opposite"


def effect_rows(records):
    """Per reading: the caps' effect on Phi (capped - uncapped, same I-state, friction, seed)
    and the Phi_I trend (Phi(0.13) - Phi(0.36), uncapped, same friction and seed)."""
    ok = [r for r in records if "frames" not in r and "error" not in r and r["kappa"] == 1e4]
    index = {(r["variant"], r["phi_I"], r["friction"], r["cap"], r["seed"]): r for r in ok}

    def differences(variant, change):
        out = []
        for (v, p, f, c, s) in index:
            if v != variant or c != "uncapped":
                continue
            other = change(v, p, f, c, s)
            if other in index and other != (v, p, f, c, s):
                out.append(index[other]["phi"] - index[(v, p, f, c, s)]["phi"])
        return out

    rows = ["| reading | Φ(cap 0.015) − Φ(uncapped) | n | Φ(cap 0.05) − Φ(uncapped) | n | "
            "Φ(Φ_I = 0.36) − Φ(Φ_I = 0.13), uncapped | n | paper's signs? |",
            "|---|---|---|---|---|---|---|---|"]
    out = {}
    for variant in VARIANTS:
        slow = differences(variant, lambda v, p, f, c, s: (v, p, f, "cap0.015", s))
        cap05 = differences(variant, lambda v, p, f, c, s: (v, p, f, "cap0.05", s))
        phi = differences(variant, lambda v, p, f, c, s: (v, 0.36, f, c, s) if p == 0.13
                          else None)
        if not slow and not phi:
            continue
        sm, ss = mean_std(slow)
        pm, ps = mean_std(phi)
        paper = f"cap: {verdict(slow)}; Φ_I: {verdict(phi)}"
        out[variant] = dict(slow=sm, slow_std=ss, cap05=mean_std(cap05)[0], phi_I=pm,
                            phi_I_std=ps)
        rows.append(f"| {variant} | {fmt(sm, ss)} | {len(slow)} | {fmt(*mean_std(cap05))} | "
                    f"{len(cap05)} | {fmt(pm, ps)} | {len(phi)} | {paper} |")
    return "\n".join(rows), out


def watch_section(records):
    watched = [r for r in records if "frames" in r]
    if not watched:
        return "No watched runs recorded."
    parts = []
    for r in watched:
        rows = ["| t (T0) | Φ | strain | contacts | formed | broken | formed/N per unit strain "
                "| broken/N per unit strain | approach median / V* | approach p90 / V* | "
                "rms peculiar speed / V* |", "|---|---|---|---|---|---|---|---|---|---|---|"]
        frames = r["frames"]
        settled = [k for k, f in enumerate(frames) if abs(f["phi"] - frames[-1]["phi"]) < 1e-3]
        shown = frames[:min(len(frames), (settled[0] if settled else len(frames)) + 3)]
        for prev, f in zip([None] + shown[:-1], shown):
            per = ["–", "–"]
            if prev is not None and f["strain"] - prev["strain"] > 1e-4:
                de = f["strain"] - prev["strain"]
                per = [f"{f['formed'] / r['N'] / de:.1f}", f"{f['broken'] / r['N'] / de:.1f}"]
            rows.append(
                f"| {f['t']:.1f} | {f['phi']:.3f} | {f['strain']:.3f} | {f['contacts']} | "
                f"{f['formed'] if f['formed'] is not None else '–'} | "
                f"{f['broken'] if f['broken'] is not None else '–'} | {per[0]} | {per[1]} | "
                f"{f.get('approach_median_over_vstar', float('nan')):.2f} | "
                f"{f.get('approach_p90_over_vstar', float('nan')):.2f} | "
                f"{f.get('peculiar_speed_rms_over_vstar', float('nan')):.2f} |")
        parts.append(f"### {r['name']} (`{r['keywords'] or 'default'} {CAPS[r['cap']]}`)\n\n"
                     f"Peak ε̇ = {r['peak_rate']:.4f} T0⁻¹ at t = {r['t_peak']:.1f} T0 "
                     f"(Φ = {r['phi_at_peak']:.3f}); final Φ = {r['phi']:.3f}, z = {r['z']:.2f} "
                     f"after {r['steps']} steps.  Frames every {r['watch_every']} steps, shown "
                     f"until Φ is within 1e-3 of its final value.  Final solid fraction of "
                     f"the central quarter of the cell {r.get('phi_centre', float('nan')):.3f}, "
                     f"of the rest {r.get('phi_border', float('nan')):.3f}.\n\n"
                     + "\n".join(rows))
    return "\n\n".join(parts)


def figure(records, figures=FIGURES):
    """figures/compaction_watch.png: Phi(t) and eps_dot(t) of the watched runs."""
    watched = [r for r in records if "series" in r]
    if not watched:
        return ""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
    for r in watched:
        label = f"{r['variant']} {r['cap']}"
        a.plot(r["series"]["t"], r["series"]["phi"], label=label)
        b.plot(r["series"]["t"], r["series"]["rate"], label=label)
    a.set_xlabel("t / T0"), a.set_ylabel("Φ"), b.set_xlabel("t / T0")
    b.set_ylabel("max |ε̇| (T0⁻¹)")
    a.set_xlim(0, 80), b.set_xlim(0, 80)
    a.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(figures, "compaction_watch.png")
    fig.savefig(path, dpi=90)
    text = "![Φ(t) and ε̇(t) of the watched runs](figures/compaction_watch.png)"
    if os.path.exists(os.path.join(FIGURES, "compaction_snapshots.png")):
        text += ("\n\n![The watched sample compacted uncapped (top) and with the cap 0.015 per "
                 "axis (bottom), at Φ ≈ 0.2, 0.35, 0.5 and at the end (`compaction_study.py "
                 "snapshots`)](figures/compaction_snapshots.png)")
    return text


SNAPSHOT_PHI = (0.2, 0.35, 0.5)   # the instants drawn, by solid fraction, and the end


def snapshots(every=2000):
    """figures/compaction_snapshots.png: the fast (uncapped) and the slow (cap 0.015 per axis)
    compaction of the watched sample seen at a few instants: disks coloured by their number of
    interactions, the interacting pairs as lines (the runs are made again if their folders
    are gone: the paper's dynamics, 2e5 steps, pairs dumped every `every` steps)."""
    from cohesive_disk.plot import pyplot
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle
    plt = pyplot()
    picked = WATCHED[:2]
    fig, axes = plt.subplots(len(picked), len(SNAPSHOT_PHI) + 1, figsize=(12.5, 6.6))
    fig.subplots_adjust(left=0.04, right=0.88, bottom=0.03, top=0.94, wspace=0.06, hspace=0.14)
    for row, s in zip(axes, picked):
        folder = os.path.join(RUNS, "snap_" + s["name"])
        if not os.path.exists(os.path.join(folder, "state_watch.contacts")):
            lammps_run, _ = run_method1(s, folder, {"watch_every": every})
            if lammps_run.returncode:
                raise RuntimeError(lammps_run.error)
        watched = watch_frames(folder)
        atoms = [(step, box, a) for step, box, a, _ in watched]
        pairs = [(step, box, p) for step, box, _, p in watched]
        data = open(os.path.join(folder, "istate.data")).read().split("Atoms")[1].split("\n")
        rows = [line.split() for line in data if len(line.split()) >= 7]
        diam = dict((int(r[0]), float(r[2])) for r in rows)
        area = [float(np.prod(b[:, 1] - b[:, 0])) for _, b, _ in atoms]
        solid = sum(math.pi * d ** 2 / 4 for d in diam.values())
        phis = [solid / a for a in area]
        chosen = [int(np.argmin([abs(p - target) for p in phis])) for target in SNAPSHOT_PHI]
        chosen.append(len(atoms) - 1)
        for ax, k in zip(row, chosen):
            step, box, a = atoms[k]
            _, _, p = pairs[k]
            ids = a[:, 0].astype(int)
            pos = {i: xy for i, xy in zip(ids, a[:, 1:3])}
            side = box[:, 1] - box[:, 0]
            inter = p[p[:, 2] >= 0]
            count = dict.fromkeys(ids, 0)
            segments = []
            for i, j, _ in inter:
                i, j = int(i), int(j)
                count[i] += 1
                count[j] += 1
                d = pos[j] - pos[i]
                d -= side * np.round(d / side)
                segments.append([pos[i], pos[i] + d])
            colours = plt.get_cmap("viridis")(np.minimum([count[i] for i in ids], 4) / 4.0)
            circles = [Circle(pos[i], diam[i] / 2) for i in ids]
            ax.add_collection(PatchCollection(circles, facecolors=colours, edgecolors="none"))
            ax.add_collection(LineCollection(segments, colors="k", linewidths=0.4))
            ax.set_xlim(box[0]), ax.set_ylim(box[1])
            ax.set_aspect("equal")
            ax.set_xticks([]), ax.set_yticks([])
            ax.set_title(f"t = {step * scene_timestep(s['kappa']):.1f} T0, Φ = {phis[k]:.2f}",
                         fontsize=9)
        row[0].set_ylabel("uncapped" if s["cap"] == "uncapped" else
                          f"cap {s['cap'][3:]} per axis", fontsize=10)
    mappable = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0, 4))
    bar = fig.colorbar(mappable, cax=fig.add_axes([0.9, 0.25, 0.015, 0.5]), ticks=range(5))
    bar.set_label("interactions per disk (4: ≥ 4)")
    path = os.path.join(FIGURES, "compaction_snapshots.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    print(f"wrote {os.path.relpath(path, STUDY)}")


def not_run_section(records):
    """The samples of each set that have no record: not run for the budget, or capped samples
    whose uncapped twin never reached the cap (they would repeat it bit for bit)."""
    names = {r["name"] for r in records if "error" not in r}
    lines = []
    for set_name, make in SETS.items():
        missing = [x for x in make() if x["name"] not in names]
        if not missing:
            continue
        twins = [x for x in missing if cap_cannot_engage(x, records)]
        budget = [x["name"] for x in missing if x not in twins]
        lines.append(f"- set `{set_name}`: {len(missing)} of {len(make())} samples without a "
                     f"record; {len(twins)} of them capped below their uncapped twin's peak (the "
                     f"cap cannot engage: the run would be the twin's)" +
                     (f"; not run for the time budget: {', '.join(budget)}" if budget else ""))
    return "\n".join(lines) or "Every sample of every set has a record."


def report(path=REPORT, figures=FIGURES):
    """report.md (and the watch figure in `figures`) from the records only."""
    records = load()
    effects, _ = effect_rows(records)
    text = f"""<!-- Generated by studies/compaction/scripts/compaction_study.py report from records/*.json; do not edit by hand. -->

# Compaction dynamics of method 1: readings of the cell equation (issue 12)

Generated by `scripts/compaction_study.py report` from the study's `records/`
({len(records)} records); do not edit by hand.

{findings(records)}

## Protocol

`examples/method1/in.method1`, N = 1400, P* = 0.01, κ = K_N a/F0 = 1e4 unless said, the paper's
(undamped) dynamics for `max_steps` steps and no settling stage: Φ and z are those of the state
the compaction made, at the end of the run (`eq` counts the samples where the paper's criterion
held; without the settling stage it holds in a few records only, as the issue found for the
undamped dynamics). Readings are fix pr/baro keywords (docs/fix_pr_baro.rst): `remap` the default (the
cell carries the collapse, disk velocities peculiar and untouched), `pr` Parrinello–Rahman
peculiar velocities (u̇ = F/m − (L̇/L) u), `lab` Newton's law in the lab frame (u̇ = F/m −
(L̈/L)(r − c) − (L̇/L) u: the disks carry the momentum of the collapse, the images carry the
compaction into the cell), `lab_nokin` the same without the kinetic term of σ^M, `true` the
strain ε̇ = −L̇/L (in the equation and the cap). μ = 0.15 without RR, μ = 0.5 with RR μ_r = 1e-2
μ a. Peak ε̇: the largest |ε̇_x|, |ε̇_y| sampled every {SERIES_EVERY} steps over the run (the
only stage). "Φ drift, last ¼": the largest |ΔΦ| over the last quarter of the run among the
seeds (whether Φ had stopped moving).

## Table: every reading, every condition

{main_table(records)}

## What sets Φ under the remap: the cell's kinetic energy at the jamming

{energy_table(records)}

## The two trends the paper states

{effects}

The paper: the caps (0.05 and 0.015 T0⁻¹) gave ~10 % *lower* Φ than the uncapped procedure
(negative cap columns), and a lower Φ_I gives denser states (negative Φ_I column).

## What was not run

{not_run_section(records)}

Errors: {sum('error' in r for r in records)} records.

## Watching the collapse

Pairs counted: contacts and distant attractions (pair/local kind ≥ 0), compared between
frames; "approach": the true normal approach speed (peculiar plus affine relative velocity) of
the pairs whose surfaces are within 0.1 a and closing, at each frame, against V* = √(F0 D0) =
0.0316 a/T0.  Between frames, contacts that formed and broke again are not seen.

{figure(records, figures)}

{watch_section(records)}
"""
    with open(path, "w") as fh:
        fh.write(text)
    print(f"wrote {path}")


def cell(records, variant, phi_I, friction, cap, key="phi", kappa=1e4):
    """Mean and standard deviation over the seeds of one table cell (None if not run)."""
    return mean_std([r.get(key) for r in records if "frames" not in r and "error" not in r
                     and (r["variant"], r["phi_I"], r["friction"], r["cap"], r["kappa"]) ==
                     (variant, phi_I, friction, cap, kappa)])


def relative(records, variant, phi_I, friction, cap, base="uncapped", kappa=1e4):
    """Phi(cap)/Phi(base) - 1, in %, over the seeds both were run for."""
    pick = {}
    for r in records:
        if "frames" in r or "error" in r or r["kappa"] != kappa:
            continue
        if (r["variant"], r["phi_I"], r["friction"]) == (variant, phi_I, friction):
            pick[(r["cap"], r["seed"])] = r["phi"]
    ratios = [100 * (pick[(cap, s)] / pick[(base, s)] - 1) for c, s in pick
              if c == base and (cap, s) in pick]
    return mean_std(ratios) + (len(ratios),)


def pct(triple):
    m, sd, n = triple
    if m is None:
        return "not run"
    return f"{m:+.1f} %" + (f" ± {sd:.1f}" if sd is not None else "") + f" (n = {n})"


def num(pair, digits=3):
    return fmt(*pair, digits=digits)


def energy_table(records):
    """Phi_I = 0.13, mu = 0.15 without RR: the cell's kinetic energy at the peak, M eps_dot^2/2
    (per unit area, F0/a), against Phi, every reading with the cell's remap (remap, pr, true,
    the masses), every cap."""
    rows = ["| reading | cap | seeds | M | peak ε̇ | M ε̇ (peak) | ½ M ε̇² (peak) | Φ | z |",
            "|---|---|---|---|---|---|---|---|---|"]
    keys = {(r["variant"], r["cap"]) for r in records if "frames" not in r and "error" not in r
            and r["phi_I"] == 0.13 and r["friction"] == "mu0.15_norr" and r["kappa"] == 1e4
            and not r["variant"].startswith("lab")}
    table = []
    for variant, cap in keys:
        rs = [r for r in records if "frames" not in r and "error" not in r
              and (r["variant"], r["cap"], r["phi_I"], r["friction"], r["kappa"]) ==
              (variant, cap, 0.13, "mu0.15_norr", 1e4)]
        energy = [0.5 * r["cell_mass"] * r["peak_rate"] ** 2 for r in rs]
        table.append((np.mean(energy), variant, cap, rs, energy))
    # equal energies (the capped rows) in the design's order, not a set's hash order
    for e, variant, cap, rs, energy in sorted(table, key=lambda row: (
            row[0], list(VARIANTS).index(row[1]), list(CAPS).index(row[2]))):
        rows.append(f"| {variant} | {cap} | {','.join(str(r['seed']) for r in rs)} | "
                    f"{np.mean([r['cell_mass'] for r in rs]):.2f} | "
                    f"{fmt(*mean_std([r['peak_rate'] for r in rs]), digits=4)} | "
                    f"{fmt(*mean_std([r['cell_momentum_peak'] for r in rs]), digits=3)} | "
                    f"{np.mean(energy):.2e} | {fmt(*mean_std([r['phi'] for r in rs]))} | "
                    f"{fmt(*mean_std([r['z'] for r in rs]), digits=2)} |")
    return "\n".join(rows)


def watched(records, variant, cap):
    """Summary of a watched run: largest median and 90th-percentile approach speed over V*,
    contacts broken over the run, final contacts, centre and border solid fractions."""
    r = next((r for r in records if "frames" in r and r["variant"] == variant
              and r["cap"] == cap), None)
    if r is None:
        return dict(median="–", p90="–", broken="–", contacts="–", centre="–", border="–")
    frames = r["frames"]
    return dict(median=f"{max(f.get('approach_median_over_vstar', 0) for f in frames):.1f}",
                p90=f"{max(f.get('approach_p90_over_vstar', 0) for f in frames):.1f}",
                broken=str(sum(f["broken"] or 0 for f in frames)),
                contacts=str(frames[-1]["contacts"]), centre=f"{r['phi_centre']:.3f}",
                border=f"{r['phi_border']:.3f}")


def reexpanding(records, variant, drop=0.05):
    """A clause naming the records of `variant` whose cell was re-expanding at the end (Phi
    fell by more than `drop` over the last quarter of the run), '' when none was."""
    rs = [r for r in records if r.get("variant") == variant and "frames" not in r
          and (r.get("phi_drift_last_quarter") or 0.0) < -drop]
    if not rs:
        return ""
    named = ", ".join(f"Φ_I = {r['phi_I']:g}, {r['friction'].replace('_', ', ')}, "
                      f"{r['cap']}, seed {r['seed']}: Φ fell by "
                      f"{-r['phi_drift_last_quarter']:.2f} to {r['phi']:.3f}" for r in rs)
    return (f"; {len(rs)} of its runs did not hold the pressure and ended with the cell "
            f"re-expanding over the last quarter of the run ({named}); no run of a reading "
            "with the kinetic term did")


def findings(records):
    w = {f"{v}_{c}": watched(records, v, c) for v in ("remap", "lab")
         for c in ("uncapped", "cap0.015")}
    flat = {f"w_{k.replace('.', '')}_{q}": x for k, d in w.items() for q, x in d.items()}
    c = lambda *a, **k: num(cell(records, *a, **k))  # noqa: E731
    c4 = lambda *a, **k: num(cell(records, *a, **k), digits=4)  # noqa: E731
    return FINDINGS.format(
        **flat,
        phi_lab36=c("lab", 0.36, "mu0.15_norr", "uncapped"),
        phi_lab36rr=c("lab", 0.36, "mu0.5_rr", "uncapped"),
        phi_labnk36=c("lab_nokin", 0.36, "mu0.15_norr", "uncapped"),
        phi_pr_rr=c("pr", 0.13, "mu0.5_rr", "uncapped"),
        phi_true_rr=c("true", 0.13, "mu0.5_rr", "uncapped"),
        peak_13=c4("remap", 0.13, "mu0.15_norr", "uncapped", key="peak_rate"),
        areal_13=c("remap", 0.13, "mu0.15_norr", "uncapped", key="peak_areal_rate"),
        areal_13rr=c("remap", 0.13, "mu0.5_rr", "uncapped", key="peak_areal_rate"),
        peak_36=c4("remap", 0.36, "mu0.15_norr", "uncapped", key="peak_rate"),
        areal_36=c("remap", 0.36, "mu0.15_norr", "uncapped", key="peak_areal_rate"),
        true_peak=c4("true", 0.13, "mu0.15_norr", "uncapped", key="peak_rate"),
        true_areal=c("true", 0.13, "mu0.15_norr", "uncapped", key="peak_areal_rate"),
        lab_peak=c4("lab", 0.13, "mu0.15_norr", "uncapped", key="peak_rate"),
        phi_remap=c("remap", 0.13, "mu0.15_norr", "uncapped"),
        phi_remap_rr=c("remap", 0.13, "mu0.5_rr", "uncapped"),
        phi_lab=c("lab", 0.13, "mu0.15_norr", "uncapped"),
        phi_lab_rr=c("lab", 0.13, "mu0.5_rr", "uncapped"),
        phi_labnk=c("lab_nokin", 0.13, "mu0.15_norr", "uncapped"),
        phi_labnk_rr=c("lab_nokin", 0.13, "mu0.5_rr", "uncapped"),
        labnk_reexpanding=reexpanding(records, "lab_nokin"),
        phi_pr=c("pr", 0.13, "mu0.15_norr", "uncapped"),
        phi_true=c("true", 0.13, "mu0.15_norr", "uncapped"),
        cap015=pct(relative(records, "remap", 0.13, "mu0.15_norr", "cap0.015")),
        cap015rr=pct(relative(records, "remap", 0.13, "mu0.5_rr", "cap0.015")),
        cap015_36=pct(relative(records, "remap", 0.36, "mu0.15_norr", "cap0.015")),
        cap015_36rr=pct(relative(records, "remap", 0.36, "mu0.5_rr", "cap0.015")),
        cap03=pct(relative(records, "remap", 0.13, "mu0.15_norr", "cap0.03")),
        cap03rr=pct(relative(records, "remap", 0.13, "mu0.5_rr", "cap0.03")),
        cap005=pct(relative(records, "remap", 0.13, "mu0.15_norr", "cap0.005")),
        cap005rr=pct(relative(records, "remap", 0.13, "mu0.5_rr", "cap0.005")),
        m10=c("mass10x", 0.13, "mu0.15_norr", "uncapped"),
        m10_peak=c4("mass10x", 0.13, "mu0.15_norr", "uncapped", key="peak_rate"),
        m10_mom=c("mass10x", 0.13, "mu0.15_norr", "uncapped", key="cell_momentum_peak"),
        m10c=c("mass10x", 0.13, "mu0.15_norr", "cap0.0045"),
        m10c_mom=c("mass10x", 0.13, "mu0.15_norr", "cap0.0045", key="cell_momentum_peak"),
        m01=c("mass0.1x", 0.13, "mu0.15_norr", "uncapped"),
        m01_peak=c4("mass0.1x", 0.13, "mu0.15_norr", "uncapped", key="peak_rate"),
        m01_mom=c("mass0.1x", 0.13, "mu0.15_norr", "uncapped", key="cell_momentum_peak"),
        mom=c("remap", 0.13, "mu0.15_norr", "uncapped", key="cell_momentum_peak"),
        mom_cap=c("remap", 0.13, "mu0.15_norr", "cap0.015", key="cell_momentum_peak"),
        phi_cap=c("remap", 0.13, "mu0.15_norr", "cap0.015"),
        mom_36=c("remap", 0.36, "mu0.15_norr", "uncapped", key="cell_momentum_peak"),
        phi_36=c("remap", 0.36, "mu0.15_norr", "uncapped"),
        phi_36rr=c("remap", 0.36, "mu0.5_rr", "uncapped"),
        phi_52=c("remap", 0.52, "mu0.15_norr", "uncapped"),
        phi_k5=c("remap", 0.13, "mu0.15_norr", "uncapped", kappa=1e5),
        phi_k5c=c("remap", 0.13, "mu0.15_norr", "cap0.015", kappa=1e5),
        phi_k5rr=c("remap", 0.13, "mu0.5_rr", "uncapped", kappa=1e5),
        phi_k5rrc=c("remap", 0.13, "mu0.5_rr", "cap0.015", kappa=1e5),
        cap_k5=pct(relative(records, "remap", 0.13, "mu0.15_norr", "cap0.015", kappa=1e5)),
        cap_k5rr=pct(relative(records, "remap", 0.13, "mu0.5_rr", "cap0.015", kappa=1e5)),
        m2d=c("mass2d", 0.13, "mu0.15_norr", "uncapped"),
        m2d_peak=c4("mass2d", 0.13, "mu0.15_norr", "uncapped", key="peak_rate"),
    )


FINDINGS = """## Findings

Numbers below are means ± standard deviations over the seeds (and frictions where said) of
the records of the tables further down; "Φ_I = 0.13" means μ = 0.15 without RR unless said.

**1. The paper's "uncapped ε̇ ≃ 0.15 T0⁻¹" is our default's peak rate of change of the
area.** Per axis, ε̇ = −L̇/L0 (the paper's definition, ours) peaks at {peak_13} T0⁻¹ for Φ_I =
0.13 ({peak_36} at Φ_I = 0.36): the cell falls freely at ε̇ = P t/M until the disks resist. No
reading of the cell equation with the paper's M gets this near 0.15: `lab` brakes the fall
({lab_peak}), `strain true` gives {true_peak}. But the areal true rate −Ȧ/A = d ln Φ/dt of the
same runs peaks at {areal_13} T0⁻¹ ({areal_13rr} with μ = 0.5 and RR): the paper's value. This
is a reading of the number the paper *reports*, not of its dynamics; it needs no change to the
model and it is the only one of the readings tried that gives 0.15.

**2. `erate 0.05` per axis never engages in our method 1.** The free-fall peak (0.045) is below
it: every `cap0.05` record of the remap readings is the uncapped run, bit for bit (Φ
difference 0.000 in the trend table). The cap that does act is 0.015 per axis, which near the
jamming (1 − ε ≈ 0.6–0.7) is −Ȧ/A ≈ 0.05: the paper's 0.05 read as in finding 1. It
*lowers* Φ, the paper's sign: by {cap015} at Φ_I = 0.13 and {cap015rr} with μ = 0.5 and RR;
{cap015_36} and {cap015_36rr} at Φ_I = 0.36. Cap 0.03 per axis (≈ the paper's 0.10 read
areally): {cap03} and {cap03rr}; cap 0.005 (≈ its 0.015): {cap005} and {cap005rr}. The paper
reports "close to the original" for 0.10 and about −10 % for both 0.05 and 0.015; ours has the
same sign, grows steadily as the cap is lowered (no plateau between the two lower caps) and
stays below 10 %: up to 7 % with μ = 0.5 and RR at the lowest cap. At the paper's κ = 1e5
(remap, seed 1): Φ = {phi_k5} uncapped and {phi_k5c} with cap 0.015 ({cap_k5}); with μ = 0.5
and RR {phi_k5rr} and {phi_k5rrc} ({cap_k5rr}).

**3. Why a faster collapse gives denser packings under the remap, and why a heavier cell does
too.** Watched (Φ_I = 0.13, seed 1, tables at the end): uncapped, the pairs about to touch
approach at up to {w_remap_uncapped_median} V* (median of a frame) and {w_remap_uncapped_p90}
V* (90th percentile) when the structure jams (Φ 0.42 → 0.63), and {w_remap_uncapped_broken}
bonds break in the jam (of {w_remap_uncapped_contacts} at the end); with the 0.015 cap the
approach stays below {w_remap_cap0015_median} V* (median) and {w_remap_cap0015_p90} V*
(p90), and {w_remap_cap0015_broken} bonds break. Impacts faster than V* = √(F0 D0) break
bonds and let the aggregates rearrange into a denser packing; slower ones stick where they
touch: this is the paper's mechanism, and it is present in ours. Under the remap the disks do
not carry the collapse: the cell (mass M = 0.3 Σm/L ≈ 3.5, 0.4 % of the disks' 820) does, and
the impacts last as long as the cell can keep pushing. Hence the table "What sets Φ": Φ
follows the cell's kinetic energy at the jamming ½ M ε̇² far better than ε̇ itself. The
issue's "slower is denser" was the 10× heavier cell: peak ε̇ {m10_peak}, Φ = {m10},
the most energetic collapse; the same heavy cell held at 0.0045 (the default's momentum M ε̇
= 0.158, a tenth of its energy) gives Φ = {m10c}, as loose as the capped default ({phi_cap});
M/10 (peak {m01_peak}, energy 2/3 of the default's) gives {m01}. Neither the rate nor the
momentum alone orders the records; the energy does, to about the seed spread (±0.01), with one
exception (`strain true` uncapped, {phi_true}). M = 0.3 Σm, the 2D-consistent reading of the
paper's "dimensionally correct" mass (finding 6), gives {m2d} (peak {m2d_peak}).

**4. The Φ_I trend is not the cell's.** In every reading that compacts the whole cell, Φ
rises with Φ_I (remap: {phi_remap} at Φ_I = 0.13, {phi_36} at 0.36, {phi_52} at 0.52; with μ =
0.5 and RR {phi_remap_rr} and {phi_36rr}), the opposite of the paper. At Φ_I = 0.36 the peak rate is
lower (M = 0.3 Σm/L0 is 5.8 instead of 3.5 because L0 is smaller, and the fall shorter), and so
is the cell's energy: by finding 3 Φ should be lower, and it is higher. What the I-state does
here is structural: from Φ_I = 0.13 the disks aggregate for ~15 T0 at approach speeds below V*
before the jam (watched table: contacts grow from 0 to 660 by Φ = 0.32 with none broken), and
those tenuous aggregates are what the jam has to crush. No reading of the cell dynamics
tried changes this sign.

**5. The lab frame is not the paper's homogeneous shrinking.** With `inertia lab` the disks
keep their lab momentum and the compaction enters from the periodic images: the periodic
boundary becomes a place, a wall that sweeps in. The watched run ends with the central quarter
of the cell at its initial solid fraction ({w_lab_uncapped_centre}) and the rest at
{w_lab_uncapped_border}: a dense frame around an untouched core, which holds P* = 0.01 with Φ
= {phi_lab} (μ = 0.5, RR: {phi_lab_rr}; Φ_I = 0.36: {phi_lab36}, {phi_lab36rr}); from Φ_I =
0.13 the lab runs were still compacting slowly at the end (Φ drift up to 0.04 over the last
quarter of the run): their Φ are lower bounds, but the front had not reached the core after
90 T0, where the remap is done in 25 T0. The impacts are
fast from the start (p90 {w_lab_uncapped_p90} V*, {w_lab_uncapped_broken} bonds broken), and
the kinetic stress of the swept disks brakes the cell to ε̇ ≈ {lab_peak}. Without the kinetic
term (`lab_nokin`) the frame is denser but the packing still loose ({phi_labnk}; RR
{phi_labnk_rr}; Φ_I = 0.36 {phi_labnk36}){labnk_reexpanding}. Both contradict statement 1 of the issue (cohesion
costs < 10 % of Φ) by a factor 4–5, and the paper's text ("causing the cell to shrink
homogeneously"). Its "paper's sign" for Φ_I in the trend table is within its seed spread.

**6. The other readings change nothing that matters.** Parrinello–Rahman peculiar velocities
(`pr`): Φ = {phi_pr} (RR {phi_pr_rr}) against the remap's {phi_remap} ({phi_remap_rr}): during
the collapse the peculiar velocities are small against the affine ones, so their 1/L scaling
is not felt. True strain (`strain true`): {phi_true} (RR {phi_true_rr}); its peak is 20 %
higher and its cap acts on −L̇/L. The mass: in 2D a stress is a force per length, so M in M ε̈
= σ is a mass; the paper's 0.3 Σm/L is a mass per length, "dimensionally correct" for a 3D
stress. Its argument (the time scale of strain fluctuations of a thermodynamic system,
Andersen's: the cell period ≈ the sound crossing time, M ≈ ρ L² with ρ = Σm/A) gives M ≈
0.3 Σm in 2D (70 times ours), a slower and more energetic collapse (finding 3), not the
paper's faster one.

**Conclusion and recommendation.** No reading of the cell dynamics reconciles the paper's
statements: the remap (today's default) already has the paper's mechanism and the paper's
sign for the cap once a cap engages, and its peak areal rate is the paper's 0.15, but its cap
effect is a few percent, not 10 %, and its Φ_I trend is reversed; the lab frame is wrong for
a periodic cell; Parrinello–Rahman and true strain are indistinguishable from the remap in
what matters.

**Adopted.** `inertia remap strain engineering kinetic yes` stays the default (the paper's
"shrink homogeneously", the only reading consistent with periodicity). The paper's strain
rates are read as areal rates −Ȧ/A: its "uncapped 0.15" is then what our cell does (finding 1),
and its caps are caps on −Ȧ/A, `fix pr/baro ... erate 0.05 cap area`, the default of
examples/method2/in.method2's P* = 0.01 stage (`-var cap axis` restores the literal per-axis
cap, which never engages in method 1). Method 1 is run uncapped, the paper's "original
procedure". The paper's own test of the caps (Φ_I = 0.13, κ = 1e5, areal caps 0.10, 0.05,
0.015) is in the paper reproduction's report ("The strain-rate cap"), with the other readings
reachable by keyword (docs/fix_pr_baro.rst). The Φ_I trend and the size of the cohesion
effect are not the cell's (finding 4); the report's "paper's statements, checked" says where
they stand at κ = 1e5."""


def cli():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    one = sub.add_parser("sample", help="run one sample of the design into records/NAME.json")
    one.add_argument("name", help="a sample of design.SETS")
    one.add_argument("--record", help="the record to write (default: records/NAME.json)")
    w = sub.add_parser("watch", help="run one watched sample (contact dumps) into "
                       "records/watch_NAME.json")
    w.add_argument("name", help="a sample of design.WATCHED")
    w.add_argument("--every", type=int, default=4000)
    w.add_argument("--analyse-only", action="store_true",
                   help="analyse the watched run already made again")
    w.add_argument("--record", help="the record to write (default: records/watch_NAME.json)")
    r = sub.add_parser("report", help="write report.md and figures/compaction_watch.png")
    r.add_argument("--report", default=REPORT, help="default: %(default)s")
    r.add_argument("--figures", default=FIGURES, help="default: %(default)s")
    sub.add_parser("snapshots", help="the fast and the slow compaction at a few instants "
                   "(figures/compaction_snapshots.png)")
    sub.add_parser("remeasure", help="measure every record again from its run folder")
    a = ap.parse_args()
    if a.command == "sample":
        design = samples()
        if a.name not in design:
            ap.error(f"sample {a.name!r} is not in the design (design.SETS)")
        record = run_sample(design[a.name])
        write_record(record, a.record)
        print(f"{a.name}: peak {record.get('peak_rate')} phi {record.get('phi')} "
              f"z {record.get('z')} {record.get('error', '')}{record.get(SKIPPED, '')}")
    elif a.command == "watch":
        watched = {s["name"]: s for s in WATCHED}
        if a.name not in watched:
            ap.error(f"sample {a.name!r} is not watched (design.WATCHED)")
        record = watch(watched[a.name], a.every, not a.analyse_only)
        write_record(record, a.record)
        print(record["name"], record.get("phi"), record.get("error", ""))
    elif a.command == "snapshots":
        snapshots()
    elif a.command == "remeasure":
        for r in load():
            if "frames" in r or "error" in r:
                continue
            folder = os.path.join(RUNS, r["name"])
            keys = ("name", "variant", "keywords", "phi_I", "seed", "friction", "mu", "mur",
                    "cap", "kappa", "N", "max_steps")
            write_record(measure({k: r[k] for k in keys}, folder, 0, r["wall_s"]))
    else:
        report(a.report, a.figures)


if __name__ == "__main__":
    cli()
