#!/usr/bin/python3
"""Pictures and the printed summary of the flagship example (examples/flagship/run.sh).

    summary.py OUT_DIR [--seconds S]

Reads OUT_DIR/log.lammps (thermo and EQUILIBRIUM lines), the states state_{agg,p0,p001} and
the JSON of cd-forces, cd-rigidity, cd-structure; writes phi_time.png, network_p0.png,
network_p001.png, structure.png in OUT_DIR and prints a summary.  Exit status 1 when a file
is missing or unreadable.
"""
import argparse
import json
import os
import re
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from aggregates import count_aggregates, last_frame  # noqa: E402

STAGES = ("AGGREGATE", "P0", "P001")


def thermo_series(log):
    """(time, phi) of every thermo line (columns step time phi ...), in order."""
    rows = re.findall(r"^\s+(\d+)\s+([0-9.e+-]+)\s+([0-9.e+-]+)\s", log, re.M)
    t, phi = [], []
    for step, time, p in rows:
        try:
            t.append(float(time))
            phi.append(float(p))
        except ValueError:
            pass
    return np.array(t), np.array(phi)


def equilibria(log):
    out = {}
    for stage, rest in re.findall(r"^EQUILIBRIUM (\S+) (.*)$", log, re.M):
        v = rest.split()
        out[stage] = dict(step=int(v[0]), time=float(v[1]), phi=float(v[2]), z=float(v[3]),
                          criteria=[float(x) for x in v[4:8]], eq=v[8] == "1",
                          settled=len(v) > 9 and v[9] == "1")
    return out


def draw_network(prefix, path, title):
    names, atoms = last_frame(prefix + ".atoms")
    col = {n: k for k, n in enumerate(names)}
    pnames, pairs = last_frame(prefix + ".contacts")
    pc = {n: k for k, n in enumerate(pnames)}
    with open(prefix + ".atoms") as fh:
        lines = fh.read().splitlines()
    k = max(i for i, l in enumerate(lines) if l.startswith("ITEM: BOX"))
    lo = np.array([float(lines[k + 1 + d].split()[0]) for d in range(2)])
    hi = np.array([float(lines[k + 1 + d].split()[1]) for d in range(2)])
    length = hi - lo
    index = {int(i): n for n, i in enumerate(atoms[:, col["id"]])}
    x = atoms[:, [col["x"], col["y"]]]
    fig, ax = plt.subplots(figsize=(5, 5 * length[1] / length[0]))
    for (cx, cy), r in zip(x, atoms[:, col["radius"]]):
        ax.add_patch(plt.Circle((cx, cy), r, fc="0.9", ec="0.6", lw=0.3))
    keep = pairs[:, pc["contact"]] >= 0
    segs, widths, colors = [], [], []
    for row in pairs[keep]:
        i, j = index[int(row[pc["id1"]])], index[int(row[pc["id2"]])]
        d = x[j] - x[i]
        d -= length * np.round(d / length)
        segs.append([x[i], x[i] + d])
        n = row[pc["N"]]
        widths.append(0.3 + 2.5 * min(abs(n), 1.0))
        colors.append("blue" if row[pc["contact"]] == 0 else ("red" if n > 0 else "green"))
    ax.add_collection(LineCollection(segs, linewidths=widths, colors=colors))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title + "\nred compression, green tension, blue distant; width ∝ |N|/F0",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out")
    ap.add_argument("--seconds", type=float, default=None)
    a = ap.parse_args()
    out = a.out
    log = open(os.path.join(out, "log.lammps")).read()
    eq = equilibria(log)
    t, phi = thermo_series(log)

    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot(t, phi, "-")
    for stage, e in eq.items():
        ax.plot(e["time"], e["phi"], "o", label=f"{stage}: Φ={e['phi']:.3f}")
    ax.set_xlabel("t / T0")
    ax.set_ylabel("Φ")
    ax.legend(fontsize=7)
    ax.set_title("Solid fraction versus time (method 2)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "phi_time.png"), dpi=90)
    plt.close(fig)

    forces = {s: json.load(open(os.path.join(out, f"forces_{s}.json"))) for s in ("p0", "p001")}
    rigidity = {s: json.load(open(os.path.join(out, f"rigidity_{s}.json"))) for s in ("p0", "p001")}
    structure = {s: json.load(open(os.path.join(out, f"structure_{s}.json")))
                 for s in ("p0", "p001")}
    for s, label in (("p0", "P* = 0"), ("p001", "P* = 0.01")):
        draw_network(os.path.join(out, f"state_{s}"), os.path.join(out, f"network_{s}.png"),
                     f"Force network at {label}")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    for s, label in (("p0", "P* = 0"), ("p001", "P* = 0.01")):
        st = structure[s]
        k, i, err = np.array(st["k"]), np.array(st["I"]), np.array(st.get("I_err") or [0] * len(st["k"]))
        fit = st.get("fit") or {}
        ax.errorbar(k, i, yerr=err if np.any(err) else None, fmt="o", ms=3,
                    label=f"{label}: d_F={fit.get('dF', float('nan')):.2f}, "
                          f"ξ={fit.get('xi', float('nan')):.1f} a")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("k a")
    ax.set_ylabel("I(k)")
    ax.set_title("Scattering function (fit: cd-structure; small N, rough fit)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "structure.png"), dpi=90)
    plt.close(fig)

    aggregates = count_aggregates(os.path.join(out, "state_agg.atoms"),
                                  os.path.join(out, "state_agg.contacts"))
    print("\n=== flagship summary ===")
    print(f"output folder: {out}")
    if a.seconds is not None:
        print(f"wall time: {a.seconds:.0f} s")
    print(f"aggregates after the aggregation stage (interacting pairs): {aggregates}")
    print(f"{'stage':10s} {'t/T0':>9s} {'Phi':>7s} {'z':>6s}  equilibrated  max|F|/F1  Ekin/(F1 a)")
    for stage in STAGES:
        e = eq.get(stage)
        if e:
            how = ("yes" + (" (damped settling)" if e["settled"] else "")) if e["eq"] else "NO (step cap)"
            print(f"{stage:10s} {e['time']:9.1f} {e['phi']:7.4f} {e['z']:6.3f}  {how:12s}  "
                  f"{e['criteria'][0]:.2e}  {e['criteria'][3]:.2e}")
    for s, label in (("p0", "P* = 0"), ("p001", "P* = 0.01")):
        f, r, st = forces[s], rigidity[s], structure[s]
        fit = st.get("fit") or {}
        holes = st.get("holes") or {}
        print(f"\n{label}: Phi = {f['phi']:.4f}, z = {f['z']:.3f} (z+ {f['z_plus']:.3f}, "
              f"z- {f['z_minus']:.3f}, z0 {f['z_zero']:.3f}), x_k = "
              + " ".join(f"{v:.3f}" for v in f["x_k"]))
        rumpf = f.get("rumpf_ratio")  # null at P* ~ 0, where the relation has no meaning
        rumpf = "n/a (P* ~ 0)" if rumpf is None else f"{rumpf:.4f}"
        print(f"  forces: <N+> = {f['N_plus_mean']:.4g} F0, <N-> = {f['N_minus_mean']:.4g} F0, "
              f"Rumpf ratio = {rumpf}, F_perc = {f.get('F_perc')}")
        print(f"  rigidity (friction model): h = {r['h']}, k = {r['k']}, "
              f"identity N_f + h = M + k holds: {r.get('identity_holds')}")
        print(f"  I(k) fit: d_F = {fit.get('dF')}, xi = {fit.get('xi')} a, converged "
              f"{fit.get('converged')}; <R>_w = {holes.get('Rw')} a (percolating holes: "
              f"{holes.get('percolating')})  [N = {int(f['N'])}: the fit is rough]")
    print(f"\npictures: {', '.join(n for n in sorted(os.listdir(out)) if n.endswith('.png'))}")
    if not all(eq.get(s, {}).get("eq") for s in ("P0", "P001")):
        print("NOTE: a stage did not meet the equilibrium criterion within its step cap; its "
              "numbers describe the state at the cap.")


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"flagship summary: {e}")
