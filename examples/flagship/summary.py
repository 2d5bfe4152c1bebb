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
import sys

from cohesive_disk import log, plot, read_state
from cohesive_disk.aggregates import count_aggregates

STAGES = ("AGGREGATE", "P0", "P001")


def draw_network(prefix, path, title):
    state = read_state(prefix)
    lx, ly = state.box.lengths
    plt = plot.pyplot()
    fig, ax = plt.subplots(figsize=(5, 5 * ly / lx))
    plot.force_network(state, ax=ax)
    ax.set_title(title + "\nred compressive, green tensile, blue distant; width ∝ |F|",
                 fontsize=8)
    plot.save(fig, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out")
    ap.add_argument("--seconds", type=float, default=None)
    a = ap.parse_args()
    out = a.out
    log_text = open(os.path.join(out, "log.lammps")).read()
    eq = log.equilibrium_lines(log_text)

    plt = plot.pyplot()
    fig, ax = plt.subplots(figsize=(5, 3))
    plot.phi_of_time(log_text, ax=ax)
    ax.set_title("Solid fraction versus time (method 2)", fontsize=9)
    plot.save(fig, os.path.join(out, "phi_time.png"))

    forces = {s: json.load(open(os.path.join(out, f"forces_{s}.json"))) for s in ("p0", "p001")}
    rigidity = {s: json.load(open(os.path.join(out, f"rigidity_{s}.json"))) for s in ("p0", "p001")}
    structure = {s: json.load(open(os.path.join(out, f"structure_{s}.json")))
                 for s in ("p0", "p001")}
    for s, label in (("p0", "P* = 0"), ("p001", "P* = 0.01")):
        draw_network(os.path.join(out, f"state_{s}"), os.path.join(out, f"network_{s}.png"),
                     f"Force network at {label}")

    fig, ax = plt.subplots(figsize=(5.5, 5))
    # the package's picture: error bars, the fit curve, dashed and unlabelled when not a result
    plot.scattering([structure[s] for s in ("p0", "p001")], ["P* = 0", "P* = 0.01"], ax=ax)
    ax.set_title("Scattering function (fit: cd-structure; small N, rough fit)", fontsize=9)
    plot.save(fig, os.path.join(out, "structure.png"))

    aggregates = count_aggregates(read_state(os.path.join(out, "state_agg")))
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
        result, why = plot.fit_is_result(fit)
        fitted = (f"d_F = {fit['dF']:.3g} ± {fit['dF_err']:.2g}, xi = {fit['xi']:.3g} ± "
                  f"{fit['xi_err']:.2g} a" if result else f"not converged ({why})")
        print(f"  I(k) fit: {fitted}; <R>_w = {holes.get('Rw')} a (percolating holes: "
              f"{holes.get('percolating')})  [N = {int(f['N'])}: the fit is rough]")
    print(f"\npictures: {', '.join(n for n in sorted(os.listdir(out)) if n.endswith('.png'))}")
    if not all(eq.get(s, {}).get("eq") for s in ("P0", "P001")):
        print("NOTE: a stage did not meet the equilibrium criterion within its step cap; its "
              "numbers describe the state at the cap.")


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError) as e:  # DumpError is a ValueError
        sys.exit(f"flagship summary: {e}")
