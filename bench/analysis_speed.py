#!/usr/bin/python3
"""Speed of the post-processors on a 5600-disk state (issue 5 targets: I(k) at a/100 under 10 s,
rigidity under 30 s, one core), with the peak memory of each run, and the FFT step of
cd-structure (FFTW r2c) next to numpy.fft.rfft2 of the same grid.

usage: source build/env.sh && bench/analysis_speed.py [--build BUILD] [--phi 0.26] [--n 5600] [--out bench/out]
The state is synthetic: random sequential addition of disks with diameters uniform in
[a/2, a] (a = 1) at solid fraction phi; pairs with a gap below 0.1 a are contacts (overlap set
to 1e-5; only the directions matter for G) and those with a gap in [g, g + 0.001] distant
pairs; g (--contact-gap, default 0.8 a) gives z of about 3.7. Rigidity is also timed on a
jittered periodic triangular lattice of 5600 disks (z = 6, the largest M).
"""

import argparse
import json
import os
import subprocess
import time
from pathlib import Path

import numpy as np

from cohesive_disk import Box, State, write_state

REPO = Path(__file__).resolve().parents[1]


def synthetic_state(n, phi, contact_gap, seed=1):
    rng = np.random.default_rng(seed)
    d = rng.uniform(0.5, 1.0, n)
    d = d[np.argsort(-d)]  # large disks first: sequential addition succeeds faster
    side = np.sqrt(np.sum(np.pi * d ** 2 / 4) / phi)
    cells = int(side // (1.0 + contact_gap))  # cell side >= largest diameter + contact gap
    grid = [[[] for _ in range(cells)] for _ in range(cells)]
    x = np.zeros((n, 2))
    for k in range(n):
        while True:
            p = rng.uniform(0, side, 2)
            cx, cy = int(p[0] / side * cells), int(p[1] / side * cells)
            ok = True
            for gx in range(cx - 1, cx + 2):
                for gy in range(cy - 1, cy + 2):
                    for q in grid[gx % cells][gy % cells]:
                        r = x[q] - p
                        r -= side * np.round(r / side)
                        if r @ r < (0.5 * (d[k] + d[q])) ** 2:
                            ok = False
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                x[k] = p
                grid[cx][cy].append(k)
                break
    # neighbour pairs from the cell lists
    box = Box(np.zeros(2), np.array([side, side]))
    i_list, j_list, contact = [], [], []
    for k in range(n):
        cx, cy = int(x[k, 0] / side * cells) % cells, int(x[k, 1] / side * cells) % cells
        for gx in range(cx - 1, cx + 2):
            for gy in range(cy - 1, cy + 2):
                for q in grid[gx % cells][gy % cells]:
                    if q <= k:
                        continue
                    gap = np.linalg.norm(box.minimum_image(x[q] - x[k])) - 0.5 * (d[k] + d[q])
                    if gap < contact_gap:
                        i_list.append(k), j_list.append(q), contact.append(1)
                    elif gap < contact_gap + 0.001:
                        i_list.append(k), j_list.append(q), contact.append(0)
    m = len(i_list)
    s = State(0, box, np.arange(1, n + 1), np.ones(n, int), x, d / 2, mass=d ** 2)
    contact = np.array(contact)
    s.pairs = {"id1": np.array(i_list) + 1, "id2": np.array(j_list) + 1,
               "N": np.where(contact == 1, 0.0, -0.5), "Ne": contact * 1.0, "Nv": np.zeros(m),
               "T": np.zeros(m), "Gr": np.zeros(m), "h": gaps(s, i_list, j_list),
               "contact": contact}
    return s


def gaps(s, i, j):
    """h = |r_ij| - R_i - R_j of the pairs (0-based indices), as a written state dumps it: the
    readers check the dumped gaps against the positions."""
    i, j = np.asarray(i), np.asarray(j)
    d = s.box.minimum_image(s.x[j] - s.x[i])
    return np.hypot(d[:, 0], d[:, 1]) - s.radius[i] - s.radius[j]


def dense_lattice(nx=70, ny=80, seed=3):
    """Jittered triangular lattice of unit disks, 6 contacts per disk: a hard rigidity case."""
    rng = np.random.default_rng(seed)
    x = np.array([[i + 0.5 * (j % 2), j * np.sqrt(3) / 2] for j in range(ny) for i in range(nx)])
    x += rng.normal(0, 0.01, x.shape)
    idx = lambda i, j: (j % ny) * nx + (i % nx)  # noqa: E731
    pairs = []
    for j in range(ny):
        for i in range(nx):
            up = i if j % 2 == 0 else i + 1
            pairs += [(idx(i, j), idx(i + 1, j)), (idx(i, j), idx(up - 1, j + 1)),
                      (idx(i, j), idx(up, j + 1))]
    n, m = nx * ny, len(pairs)
    box = Box(np.zeros(2), np.array([nx, ny * np.sqrt(3) / 2]))
    s = State(0, box, np.arange(1, n + 1), np.ones(n, int), x, np.full(n, 0.5), mass=np.ones(n))
    s.pairs = {"id1": np.array([p[0] for p in pairs]) + 1, "id2": np.array([p[1] for p in pairs]) + 1,
               "N": np.zeros(m), "Ne": np.ones(m), "Nv": np.zeros(m), "T": np.zeros(m),
               "Gr": np.zeros(m), "h": gaps(s, [p[0] for p in pairs], [p[1] for p in pairs]),
               "contact": np.ones(m, int)}
    return s


def timed_run(args):
    """Wall time (s) and peak resident memory (MB) of one program run (rusage of that child)."""
    start = time.perf_counter()
    with open(os.devnull, "w") as sink:
        proc = subprocess.Popen(args, stdout=sink, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        err = proc.stderr.read().decode()
        proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{args[0]} failed: {err}")
    return wall, usage.ru_maxrss / 1024.0


def numpy_grid(state, nx, ny):
    """The same solid indicator as cd-structure: nodes at cell centres, inside-or-on a disk."""
    lx, ly = state.box.lengths
    dx, dy = lx / nx, ly / ny
    chi = np.zeros((ny, nx), dtype=np.float64)
    for (xc, yc), rad in zip(state.x - state.box.lo, state.radius):
        iy = np.arange(int(np.ceil((yc - rad) / dy - 0.5)), int(np.floor((yc + rad) / dy - 0.5)) + 1)
        half2 = rad ** 2 - ((iy + 0.5) * dy - yc) ** 2
        for row, h2 in zip(iy % ny, half2):
            if h2 < 0:
                continue
            h = np.sqrt(h2)
            ix = np.arange(int(np.ceil((xc - h) / dx - 0.5)), int(np.floor((xc + h) / dx - 0.5)) + 1)
            chi[row, ix % nx] = 1.0
    return chi


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.environ.get("COHESIVE_DISK_BUILD", str(REPO / "build")))
    ap.add_argument("--n", type=int, default=5600)
    ap.add_argument("--phi", type=float, default=0.26)
    ap.add_argument("--contact-gap", type=float, default=0.8)
    ap.add_argument("--out", default=str(REPO / "bench" / "out"))
    args = ap.parse_args()
    binary = Path(args.build) / "bin"
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    prefix = out / f"synthetic_{args.n}"
    t0 = time.perf_counter()
    state = synthetic_state(args.n, args.phi, args.contact_gap)
    write_state(prefix, state)
    print(f"state: N = {state.n_disks}, pairs = {state.n_pairs} "
          f"(z = {2 * state.n_pairs / state.n_disks:.2f}), L = {state.box.lengths[0]:.1f} a, "
          f"phi = {state.solid_fraction():.3f} (generated in {time.perf_counter() - t0:.1f} s)")
    files = ["--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts"]

    rows = []
    struct_json = out / "structure.json"
    wall, rss = timed_run([str(binary / "cd-structure"), *files, "--json", str(struct_json)])
    s = json.load(open(struct_json))
    rows.append(("cd-structure (a/100, grid + FFT + bins + holes + fit)", wall, rss, 10.0))
    lattice = out / "lattice_5600"
    write_state(lattice, dense_lattice())
    for label, name in (("synthetic state", prefix), ("triangular lattice, z = 6", lattice)):
        for model in ("friction", "rolling", "frictionless"):
            rj = out / f"rigidity_{Path(name).name}_{model}.json"
            wall, rss = timed_run([str(binary / "cd-rigidity"), "--atoms", f"{name}.atoms",
                                   "--contacts", f"{name}.contacts", "--model", model,
                                   "--json", str(rj)])
            r = json.load(open(rj))
            rows.append((f"cd-rigidity --model {model}, {label} (M {r['M']}, k {r['k']})",
                         wall, rss, 30.0))
    wall, rss = timed_run([str(binary / "cd-forces"), *files, "--json", str(out / "forces.json")])
    rows.append(("cd-forces", wall, rss, None))
    print(f"\n{'program':76s} {'wall s':>8s} {'peak MB':>9s} {'target':>8s}")
    for name, wall, rss, target in rows:
        verdict = "" if target is None else (f"< {target:g} s ok" if wall < target else f"> {target:g} s SLOW")
        print(f"{name:76s} {wall:8.2f} {rss:9.0f} {verdict:>8s}")

    nx, ny = s["grid"]["nx"], s["grid"]["ny"]
    print(f"\nFFT of the {nx} x {ny} grid ({nx * ny / 1e6:.0f} M nodes):")
    print(f"  FFTW r2c in place (cd-structure: allocation, copy, plan FFTW_ESTIMATE, transform): "
          f"{s['seconds']['fft']:.2f} s "
          f"(+ binning {s['seconds']['binning']:.2f} s)")
    chi = numpy_grid(state, nx, ny)
    t0 = time.perf_counter()
    spectrum = np.fft.rfft2(chi)
    t_np = time.perf_counter() - t0
    print(f"  numpy.fft.rfft2 of the same grid (numpy {np.__version__}): {t_np:.2f} s")
    cell = (state.box.lengths[0] / nx) * (state.box.lengths[1] / ny)
    i0 = abs(spectrum[0, 0]) ** 2 * cell ** 2 / state.box.area
    print(f"  check: I(0) numpy {i0:.6g} vs cd-structure {s['I_zero']:.6g}")


if __name__ == "__main__":
    main()
