"""Pictures of states and of the post-processors' outputs (matplotlib, imported on use).

Force network conventions (the paper's figures): a line joins the centres of every interacting
pair, its width proportional to the total force |F| = |N n + T t|; red for a compressive
contact (N > 0), green for a tensile contact (N <= 0), blue for a distant attraction
(PairKind.DISTANT); disks whose pairs all carry forces below the threshold are filled light
grey. Pairs across the periodic boundary are drawn at both ends.
"""

import numpy as np

from .state import PairKind

RED, GREEN, BLUE = (0.85, 0.1, 0.1), (0.1, 0.65, 0.1), (0.1, 0.3, 0.9)


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, path, dpi):
    """Lay out `fig`, write it to `path` and close it."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)


def force_network(state, ax=None, threshold=1e-4, max_width=None, f0=1.0):
    """Draw the force network of `state` on `ax` (a new figure if None); returns the axes.
    Colours as in the module docstring. threshold: force (absolute) below which a pair is
    'stress free' (its disks shaded when all their pairs are); max_width: line width in points
    of the largest force (default: a disk radius on the figure scale, like the paper)."""
    plt = pyplot()
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 8 * state.box.lengths[1] / state.box.lengths[0]))
    i, j = state.pair_indices()
    r = state.branch_vectors()
    f = np.hypot(state.pairs["N"], state.pairs["T"])
    carried = f > threshold
    stressed = np.zeros(state.n_disks, bool)
    stressed[i[carried]] = True
    stressed[j[carried]] = True
    lo, hi = state.box.lo, state.box.hi
    free = [Circle(p, rad) for p, rad, s in zip(state.x, state.radius, stressed) if not s]
    disks = [Circle(p, rad) for p, rad in zip(state.x, state.radius)]
    ax.add_collection(PatchCollection(disks, facecolor="none", edgecolor="0.6", linewidth=0.3))
    ax.add_collection(PatchCollection(free, facecolor="0.85", edgecolor="0.6", linewidth=0.3))
    distant = (state.pairs["contact"] == PairKind.DISTANT)[:, None]
    colour = np.where(distant, [BLUE], np.where(state.pairs["N"][:, None] > 0, [RED], [GREEN]))
    start = state.x[i]
    end = start + r
    segments = [np.stack([start, end], 1)]
    # pairs leaving the cell are drawn again from the other end
    crossing = np.any((end < lo) | (end > hi), axis=1)
    segments.append(np.stack([state.x[j][crossing] - r[crossing], state.x[j][crossing]], 1))
    colours = np.vstack([colour, colour[crossing]])
    force = np.r_[f, f[crossing]]
    if max_width is None:
        # points per length unit of the plot, times the mean radius
        fig = ax.figure
        width_in = fig.get_size_inches()[0] * ax.get_position().width
        max_width = 72.0 * width_in / state.box.lengths[0] * state.radius.mean()
    scale = max(force.max(initial=0.0), f0 if f0 else 0.0, 1e-300)
    widths = np.maximum(max_width * force / scale, 0.4)
    ax.add_collection(LineCollection(np.concatenate(segments), colors=colours, linewidths=widths,
                                     capstyle="round"))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return ax


def read_csv(path):
    """Columns of a CSV written by cd-forces / cd-structure, as a dict of numpy arrays."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def force_distributions(prefix, unit="F0"):
    """p(N), the N-T scatter and the theta histogram from cd-forces --csv-prefix PREFIX."""
    plt = pyplot()
    pdf = read_csv(f"{prefix}_pdf_N.csv")
    nt = read_csv(f"{prefix}_NT.csv")
    theta = read_csv(f"{prefix}_theta.csv")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    variable = [n for n in pdf if n.startswith("N_over_") and not n.endswith(("_lo", "_hi"))][0]
    axes[0].step(pdf[variable], pdf["pdf"], where="mid", color="k")
    axes[0].set_yscale("log")
    axes[0].set_xlabel(f"N / {variable[len('N_over_'):]}")
    axes[0].set_ylabel("p(N)")
    axes[1].plot(nt["N"], nt["T"], ".", ms=2, color="k")
    axes[1].set_xlabel("N")
    axes[1].set_ylabel("T")
    lim = np.max(np.abs(nt["N"]), initial=1.0)
    for slope in (np.sqrt(3), -np.sqrt(3)):  # the paper's |T/N| = sqrt(3) cross
        axes[1].plot([-lim, lim], [-slope * lim, slope * lim], "--", lw=0.6, color="0.5")
    axes[1].set_xlim(-1.1 * lim, 1.1 * lim)
    axes[1].set_ylim(np.array([-1, 1]) * np.max(np.abs(nt["T"]), initial=1.0) * 1.1)
    axes[2].bar(theta["theta_deg"], theta["pdf"], width=theta["theta_deg_hi"] - theta["theta_deg_lo"],
                color="0.7", edgecolor="k")
    axes[2].set_xlabel("angle between n and F (degrees)")
    axes[2].set_ylabel("p(theta)")
    axes[2].set_xlim(0, 180)
    fig.tight_layout()
    return fig


def scattering(results, labels=None, ax=None, k_max=None):
    """I(k) with error bars and the fitted eq. (sk-exp), from cd-structure JSON result(s);
    on `ax` (a new figure if None), data up to k_max (all if None).  Returns the figure."""
    plt = pyplot()
    results = [results] if isinstance(results, dict) else list(results)
    if ax is None:
        fig, ax = plt.subplots(figsize=(6, 4.5))
    else:
        fig = ax.figure
    for n, res in enumerate(results):
        label = labels[n] if labels else None
        k, i, err = (np.asarray(res[key]) for key in ("k", "I", "I_err"))
        if k_max is not None:
            keep = k <= k_max
            k, i, err = k[keep], i[keep], err[keep]
            if res.get("fit") and "I_model" in res["fit"]:  # one model value per k
                model = np.asarray(res["fit"]["I_model"], dtype=float)[keep]
                res = dict(res, fit=dict(res["fit"], I_model=model))
        lines = ax.errorbar(k, i, yerr=err, fmt="o", ms=3, label=label)
        fit = res.get("fit")
        if fit and "I_model" in fit:
            sel = (k >= fit["k_min"]) & (k <= fit["k_max"])
            err = lambda key: "?" if fit.get(key) is None else f"{fit[key]:.2g}"  # noqa: E731
            ax.plot(k[sel], np.asarray(fit["I_model"], dtype=float)[sel], "-",
                    color=lines[0].get_color(),
                    label=f"eq. (sk-exp): $d_F$ = {fit['dF']:.2f} ± {err('dF_err')}, "
                          f"$\\xi$ = {fit['xi']:.2g} ± {err('xi_err')}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("k")
    ax.set_ylabel("I(k)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
