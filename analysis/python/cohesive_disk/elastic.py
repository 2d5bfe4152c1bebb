"""Pictures of cd-elastic's output: the density of states D(omega), the elastic moduli of
several states side by side, and the displacement field of one vibrational mode on the disks
(matplotlib, imported on use).

cd-elastic --csv-prefix P writes P_modes.csv, P_dos.csv and P_mode_vectors.csv; the functions
below take that P (or, for the moduli, the JSON results).
"""

import json

import numpy as np

from .plot import pyplot, read_csv


def _result(res):
    if isinstance(res, dict):
        return res
    with open(res) as f:
        return json.load(f)


def density_of_states(prefixes, labels=None, ax=None, participation=True):
    """D(omega) (modes per degree of freedom per unit omega) from P_dos.csv for each prefix,
    with, on a second axis, the participation ratio of every mode from P_modes.csv."""
    plt = pyplot()
    prefixes = [prefixes] if isinstance(prefixes, (str, bytes)) or hasattr(prefixes, "__fspath__") \
        else list(prefixes)
    if ax is None:
        fig, ax = plt.subplots(figsize=(6, 4.5))
    else:
        fig = ax.figure
    twin = ax.twinx() if participation else None
    for n, prefix in enumerate(prefixes):
        label = labels[n] if labels else None
        dos = read_csv(f"{prefix}_dos.csv")
        (line,) = ax.step(dos["omega"], dos["D"], where="mid", label=label)
        if twin is not None:
            modes = read_csv(f"{prefix}_modes.csv")
            moving = (modes["zero"] == 0) & (modes["negative"] == 0)
            twin.plot(modes["omega"][moving], modes["participation"][moving], ".", ms=3,
                      color=line.get_color(), alpha=0.6)
    ax.set_xlabel(r"$\omega$")
    ax.set_ylabel(r"$D(\omega)$")
    if twin is not None:
        twin.set_ylabel("participation ratio (dots)")
        twin.set_ylim(0, 1.05)
    if labels:
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def moduli(results, labels=None, ax=None, unit=None):
    """Bulk and shear moduli (condensed, filled; affine estimate, hatched) of cd-elastic JSON
    results (dicts or file names), divided by `unit` (default: each result's kn)."""
    plt = pyplot()
    results = [_result(r) for r in ([results] if isinstance(results, dict) else results)]
    if ax is None:
        fig, ax = plt.subplots(figsize=(1.6 + 1.4 * len(results), 4))
    else:
        fig = ax.figure
    width = 0.2
    heights = []
    for n, res in enumerate(results):
        m = res["moduli"]
        scale = unit if unit else res.get("parameters", {}).get("kn", 1.0)
        values = [(m["bulk"] or 0.0), (m["shear"] or 0.0), m["bulk_affine"], m["shear_affine"]]
        colours = ["tab:blue", "tab:orange", "tab:blue", "tab:orange"]
        hatches = ["", "", "//", "//"]
        heights += [v / scale for v in values]
        for q, (v, c, h) in enumerate(zip(values, colours, hatches)):
            ax.bar(n + (q - 1.5) * width, v / scale, width, color=c if not h else "none",
                   edgecolor=c, hatch=h,
                   label=["B", "G", "B affine", "G affine"][q] if n == 0 else None)
        if not m["solved"]:
            ax.text(n, 0, "not solved", ha="center", va="bottom", fontsize=7, rotation=90)
    ax.set_xticks(range(len(results)))
    ax.set_xticklabels(labels if labels else [str(n) for n in range(len(results))])
    ax.set_ylabel("modulus / " + ("unit" if unit else r"$K_N$"))
    if heights and min(heights) > 0:  # a log scale shows condensed and affine together
        ax.set_yscale("log")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def mode_picture(prefix, mode=None, ax=None, scale=None):
    """The displacement field of one mode from P_mode_vectors.csv (the lowest non-zero mode
    written if `mode` is None): an arrow per disk (longest = `scale`, default the mean
    diameter), disks coloured by their rotation a dtheta (red / blue)."""
    plt = pyplot()
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    v = read_csv(f"{prefix}_mode_vectors.csv")
    if mode is None:
        mode = int(v["mode"].min())
    sel = v["mode"] == mode
    if not np.any(sel):
        raise ValueError(f"mode {mode} is not in {prefix}_mode_vectors.csv "
                         f"(modes written: {sorted(set(v['mode'].astype(int)))})")
    x, y, radius = v["x"][sel], v["y"][sel], v["radius"][sel]
    ux, uy, rot = v["ux"][sel], v["uy"][sel], v["a_dtheta"][sel]
    if ax is None:
        span = np.ptp(x) + 2 * radius.max(), np.ptp(y) + 2 * radius.max()
        _, ax = plt.subplots(figsize=(7, 7 * span[1] / max(span[0], 1e-12)))
    disks = PatchCollection([Circle((a, b), r) for a, b, r in zip(x, y, radius)], cmap="coolwarm",
                            edgecolor="0.5", linewidth=0.3)
    limit = max(np.abs(rot).max(initial=0.0), 1e-300)
    disks.set_array(rot)
    disks.set_clim(-limit, limit)
    ax.add_collection(disks)
    length = scale if scale else 2 * radius.mean()
    norm = max(np.hypot(ux, uy).max(initial=0.0), 1e-300)
    ax.quiver(x, y, ux / norm * length, uy / norm * length, angles="xy", scale_units="xy",
              scale=1, width=0.003, color="k")
    ax.set_title(rf"mode {mode}, $\omega$ = {v['omega'][sel][0]:.4g}")
    ax.set_xlim(x.min() - radius.max(), x.max() + radius.max())
    ax.set_ylim(y.min() - radius.max(), y.max() + radius.max())
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.figure.colorbar(disks, ax=ax, shrink=0.6, label=r"$a\,\delta\theta$")
    return ax.figure
