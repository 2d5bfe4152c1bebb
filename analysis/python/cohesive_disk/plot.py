"""Pictures of states and of the post-processors' outputs (matplotlib, imported on use).

The helpers never choose a backend (no ``matplotlib.use``): matplotlib's own choice, or the
user's ``MPLBACKEND``, stays in force; without a display matplotlib falls back to Agg, so the
scripts that write PNG files work headless.  Every helper takes ``ax=None``: the Axes to draw
on (a new figure when None).  Single-panel helpers return their Axes; multi-panel ones
(``force_distributions``, ``double_triangle_forces``) take a sequence of Axes and return the
Figure.  Forces are drawn in units of F0 (``f0``, the attraction of the pair law).

Force network conventions (the paper's figures): a line joins the centres of every interacting
pair, its width proportional to the total force |F| = |N n + T t|; red for a compressive
contact (N > 0), green for a tensile contact (N <= 0), blue for a distant attraction
(PairKind.DISTANT); disks whose pairs all carry forces below the threshold are filled light
grey. Pairs across the periodic boundary are drawn at both ends.

Files are written at DPI = 150 dots per inch or more (save(), the cd-plot-* scripts).

A fit of eq. (sk-exp) is drawn as a result (solid, labelled with d_F and xi) only when
fit_is_result() says so: cd-structure reported it converged (the optimiser reached a minimum,
reduced chi^2 <= 10, 0 < d_F <= 2, xi < 2 pi / k_min: fractal_fit.h) and its one-sigma errors
are finite and smaller than the values themselves (dF_err < dF, xi_err < xi).  Any other fit
is drawn dashed, labelled "fit not converged" with the reason, and its numbers are not shown.
"""

import numpy as np

from .state import PairKind

RED, GREEN, BLUE = (0.85, 0.1, 0.1), (0.1, 0.65, 0.1), (0.1, 0.3, 0.9)
DPI = 150    # the resolution of every written picture: legible on a screen


def pyplot():
    """matplotlib.pyplot, imported on first use, with the backend matplotlib or the user chose."""
    import matplotlib.pyplot as plt
    return plt


def save(fig, path, dpi=DPI):
    """Lay out `fig`, write it to `path` (at `dpi`, default DPI) and close it."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)


def run_script(program, body):
    """Run a cd-plot-* script's `body`; a missing or malformed input file (OSError, ValueError,
    KeyError: DumpError is a ValueError) ends it with one line "PROGRAM: error: ..." and exit
    status 1, not a traceback."""
    import sys
    try:
        body()
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"{program}: error: {e}")


def _panels(ax, count, figsize):
    """(figure, list of `count` Axes): new ones when `ax` is None, else the given ones."""
    if ax is None:
        fig, axes = pyplot().subplots(1, count, figsize=figsize)
        return fig, list(np.atleast_1d(axes))
    axes = list(np.atleast_1d(ax))
    if len(axes) != count:
        raise ValueError(f"ax: {count} Axes needed, got {len(axes)}")
    return axes[0].figure, axes


def force_network(state, ax=None, threshold=1e-4, max_width=None, f0=1.0, key=True):
    """Draw the force network of `state` on `ax` (a new figure if None); returns the Axes.

    Colours as in the module docstring.  threshold: force (absolute) below which a pair is
    'stress free' (its disks shaded when all their pairs are); max_width: line width in points
    of the largest force drawn (default: a disk radius on the figure scale, like the paper);
    f0: the force unit F0; the full width is drawn for max(largest |F|, f0).  key: a legend
    with the colours and the line widths of three forces in units of F0 (the force scale)."""
    plt = pyplot()
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.lines import Line2D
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
    if key:
        unit = f0 if f0 else 1.0
        handles = [Line2D([], [], color=c, lw=2, label=name) for c, name in
                   ((RED, "compressive"), (GREEN, "tensile"), (BLUE, "distant"))]
        handles += [Line2D([], [], color="k", lw=max(max_width * s, 0.4),
                           label=f"|F| = {scale * s / unit:.2g} F0") for s in (1.0, 0.5, 0.1)]
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7,
                  frameon=False, title="force scale", title_fontsize=7)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return ax


def nearest_gap(state, members):
    """(gap, disk of `members`, disk outside them) of the smallest gap h = r - R_i - R_j
    (minimum image) between the disks `members` (indices) and all the others."""
    others = np.setdiff1d(np.arange(state.n_disks), members)
    d = state.x[others][None, :, :] - state.x[members][:, None, :]
    lengths = state.box.lengths
    d -= lengths * np.round(d / lengths)
    gap = (np.hypot(d[..., 0], d[..., 1]) - state.radius[members][:, None]
           - state.radius[others][None, :])
    a, b = np.unravel_index(np.argmin(gap), gap.shape)
    return float(gap[a, b]), int(members[a]), int(others[b])


def aggregates(state, ax=None, zoom=None, d0=None):
    """Draw the force network of `state` with the aggregates other than the largest filled in
    colour (cohesive_disk.aggregates: the components of the interacting pairs) and circled; returns
    the Axes.  zoom: an Axes on which the smallest aggregate is drawn enlarged, with its
    smallest gap to the other disks marked (in units of d0 when given)."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    from .aggregates import aggregate_labels
    labels = aggregate_labels(state)
    sizes = np.bincount(labels)
    largest = int(np.argmax(sizes))
    if ax is None:
        _, ax = pyplot().subplots(figsize=(6, 6))
    panels = [ax] if zoom is None else [ax, zoom]
    colours = pyplot().get_cmap("tab10")
    smallest = int(np.argmin(sizes))
    for k, axes in enumerate(panels):
        force_network(state, ax=axes, key=k == len(panels) - 1)
        for n, label in enumerate(np.nonzero(np.arange(len(sizes)) != largest)[0]):
            members = np.nonzero(labels == label)[0]
            axes.add_collection(PatchCollection(
                [Circle(state.x[m], state.radius[m]) for m in members],
                facecolor=colours(n % 10), edgecolor="k", linewidth=0.5, alpha=0.8))
            if k == 0:
                centre = state.x[members].mean(axis=0)
                axes.add_patch(Circle(centre, 2.0 + np.ptp(state.x[members], axis=0).max() / 2,
                                      fill=False, edgecolor=colours(n % 10), linewidth=1.5))
    title = f"{len(sizes)} aggregates: {', '.join(str(s) for s in sorted(sizes, reverse=True))} disks"
    panels[0].set_title(title, fontsize=9)
    if zoom is not None and len(sizes) == 1:
        zoom.set_title("one aggregate: no gap to another", fontsize=9)
    elif zoom is not None:
        members = np.nonzero(labels == smallest)[0]
        gap, i, j = nearest_gap(state, members)
        centre = state.x[i]
        half = 2.5 * state.radius.max()
        zoom.set_xlim(centre[0] - half, centre[0] + half)
        zoom.set_ylim(centre[1] - half, centre[1] + half)
        # the gap, drawn between the two surfaces (j's image nearest to i)
        d = state.x[j] - state.x[i]
        d -= state.box.lengths * np.round(d / state.box.lengths)
        n = d / np.hypot(*d)
        ends = np.array([centre + state.radius[i] * n, centre + (np.hypot(*d) - state.radius[j]) * n])
        zoom.plot(ends[:, 0], ends[:, 1], color="k", linewidth=2.5, solid_capstyle="butt")
        unit = f" = {gap / d0:.3g} D0" if d0 else ""
        zoom.set_title(f"aggregate of {len(members)}: nearest gap h = {gap:.3g}{unit}", fontsize=9)
    return panels[0]


def read_csv(path):
    """Columns of a CSV written by cd-forces / cd-structure, as a dict of numpy arrays."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def force_distributions(prefix, ax=None, f0=1.0):
    """p(N), the N-T scatter and the histogram of the angle between n and F, from the CSV
    files of ``cd-forces --csv-prefix PREFIX``; returns the Figure.

    ax: None (a new 1 x 3 figure) or three Axes; f0: the force unit F0 of the N-T scatter
    (its axes follow the data, with the paper's |T/N| = sqrt(3) cross)."""
    pdf = read_csv(f"{prefix}_pdf_N.csv")
    nt = read_csv(f"{prefix}_NT.csv")
    theta = read_csv(f"{prefix}_theta.csv")
    fig, axes = _panels(ax, 3, (13, 4))
    variable = [n for n in pdf if n.startswith("N_over_") and not n.endswith(("_lo", "_hi"))][0]
    axes[0].step(pdf[variable], pdf["pdf"], where="mid", color="k")
    axes[0].set_yscale("log")
    axes[0].set_xlabel(f"N / {variable[len('N_over_'):]}")
    axes[0].set_ylabel("p(N)")
    n, t = nt["N"] / f0, nt["T"] / f0
    axes[1].plot(n, t, ".", ms=2, color="k")
    axes[1].set_xlabel("N / F0")
    axes[1].set_ylabel("T / F0")
    n_lim = max(np.max(np.abs(n), initial=0.0), 1e-12) * 1.1
    t_lim = max(np.max(np.abs(t), initial=0.0), 1e-12) * 1.1
    for slope in (np.sqrt(3), -np.sqrt(3)):  # the paper's |T/N| = sqrt(3) cross
        axes[1].plot([-n_lim, n_lim], [-slope * n_lim, slope * n_lim], "--", lw=0.6, color="0.5")
    axes[1].set_xlim(-n_lim, n_lim)
    axes[1].set_ylim(-t_lim, t_lim)
    axes[2].bar(theta["theta_deg"], theta["pdf"], width=theta["theta_deg_hi"] - theta["theta_deg_lo"],
                color="0.7", edgecolor="k")
    axes[2].set_xlabel("angle between n and F (degrees)")
    axes[2].set_ylabel("p(theta)")
    axes[2].set_xlim(0, 180)
    if ax is None:
        fig.tight_layout()
    return fig


def error_bar_column(result):
    """The errors of I(k) that the fit of `result` was weighted with (fit.weights: I_err_modes
    or I_err), else I_err."""
    name = (result.get("fit") or {}).get("weights")
    return np.asarray(result[name if name in result else "I_err"], dtype=float)


def clipped_error_bars(i, err, floor=0.1):
    """(lower, upper) error bars of I on a log axis: the lower one stops at floor * I, so that
    an error as large as I (a bin of few modes) does not run to zero and set the axis range."""
    i, err = np.asarray(i, float), np.asarray(err, float)
    return np.minimum(err, (1.0 - floor) * i), err


def fitted_range(k, fit):
    """The points of `k` inside the fitted range [min, max] of fit.k_fitted (relative
    tolerance 1e-9: k_fitted went through a CSV and a JSON)."""
    k = np.asarray(k, float)
    fitted = np.asarray(fit.get("k_fitted") or [], float)
    if fitted.size == 0:
        return np.zeros(k.size, bool)
    return (k >= fitted.min() * (1 - 1e-9)) & (k <= fitted.max() * (1 + 1e-9))


def fit_is_result(fit):
    """(True, "") when the fit of a cd-structure result (its "fit" object) is a result, else
    (False, why): the rule of the module docstring (converged, errors finite and below the
    values)."""
    fit = fit or {}
    if not fit.get("converged"):
        return False, fit.get("reason") or fit.get("error") or "not converged"
    for name in ("dF", "xi"):
        value, err = fit.get(name), fit.get(f"{name}_err")
        if value is None or err is None or not np.isfinite(err) or not abs(err) < abs(value):
            return False, f"{name}_err = {err} not below {name} = {value}"
    return True, ""


def scattering(results, labels=None, ax=None, k_max=None, marks=None):
    """I(k) with error bars and the fitted eq. (sk-exp), from cd-structure JSON result(s) or
    sample averages of them (scattering_average, with a "fit" from cd-structure --fit-input), on
    `ax` (a new figure if None); returns the Axes.

    Data up to k_max (all if None); the error bars are the errors the fit was weighted with
    (error_bar_column), the lower ones clipped at I/10 (clipped_error_bars); the fit is drawn
    over the fitted points only (fit.k_fitted), in the colour of its data, solid and labelled
    with d_F and xi when it is a result (fit_is_result), else dashed and labelled "fit not
    converged: REASON" without its numbers; marks: one k per
    result (or None) drawn as a dotted vertical line (e.g. the bump of I(k)).  Both log axes are
    bounded by the drawn data and bars, so that no single point sets the range; the legend sits
    below the axes, outside the data.  I = abs(chi_hat)^2 / A is an area: in units of a^2."""
    results = [results] if isinstance(results, dict) else list(results)
    if ax is None:
        _, ax = pyplot().subplots(figsize=(6, 5.5), layout="tight")
    low, high, ks, handles = [], [], [], []
    for n, res in enumerate(results):
        k, i = np.asarray(res["k"], float), np.asarray(res["I"], float)
        err = error_bar_column(res)
        shown = (i > 0) & (k <= k_max if k_max is not None else True)
        lower, upper = clipped_error_bars(i[shown], err[shown])
        lines = ax.errorbar(k[shown], i[shown], yerr=[lower, upper], fmt="o", ms=3, lw=0.8,
                            label=labels[n] if labels else None)
        colour = lines[0].get_color()
        handles.append(lines)
        low.append(i[shown] - lower)
        high.append(i[shown] + upper)
        ks.append(k[shown])
        fit = res.get("fit") or {}
        if fit.get("I_model") is not None and fit.get("dF") is not None:
            sel = fitted_range(k, fit) & shown
            result, why = fit_is_result(fit)
            if result:
                label = (f"fit: $d_F$ = {fit['dF']:.2f} ± {fit['dF_err']:.2g}, "
                         f"$\\xi$ = {fit['xi']:.2g} ± {fit['xi_err']:.2g} a")
            else:
                label = f"fit not converged: {why}"
            handles += ax.plot(k[sel], np.asarray(fit["I_model"], dtype=float)[sel],
                               "-" if result else "--", lw=1.5 if result else 1.0,
                               color=colour, label=label)
        if marks is not None and marks[n] is not None:
            ax.axvline(marks[n], ls=":", lw=1.0, color=colour)
    ax.set_xscale("log")
    ax.set_yscale("log")
    if ks and np.concatenate(ks).size:
        k_all = np.concatenate(ks)
        ax.set_xlim(k_all.min() / 1.15, k_all.max() * 1.15)
        ax.set_ylim(np.concatenate(low).min() / 1.5, np.concatenate(high).max() * 1.5)
    ax.set_xlabel("k a")
    ax.set_ylabel("I(k) / a$^2$")
    handles = [h for h in handles if h.get_label() and not str(h.get_label()).startswith("_")]
    if handles:
        # each data set followed by its fit, below the axes
        ax.legend(handles=handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14),
                  frameon=False)
    return ax


def fit_residuals(result, ax=None, label=None):
    """The residuals (ln model - ln I) / (sigma / I) of the fit of a cd-structure result at its
    fitted points (fit.k_fitted, fit.residuals), with the lines 0 and +-2; on `ax` (a new
    figure if None); returns the Axes."""
    if ax is None:
        _, ax = pyplot().subplots(figsize=(5, 2.5), layout="tight")
    fit = result.get("fit") or {}
    k = np.asarray(fit.get("k_fitted") or [], float)
    r = np.asarray(fit.get("residuals") or [], float)
    ax.axhline(0.0, color="0.5", lw=0.8)
    for level in (-2.0, 2.0):
        ax.axhline(level, color="0.5", lw=0.6, ls="--")
    ax.plot(k, r, "o", ms=3, color="k")
    ax.set_xscale("log")
    ax.set_xlabel("k a")
    ax.set_ylabel("(ln model − ln I) / (σ/I)", fontsize=7)
    chi2 = fit.get("reduced_chi2")
    title = label or ""
    if chi2 is not None:
        title += f"{', ' if title else ''}reduced χ² = {chi2:.2f}"
    ax.set_title(title, fontsize=7)
    return ax


TIME_COLUMNS, PHI_COLUMNS = ("Time", "time"), ("phi", "v_phi")


def _log_text(log):
    """The text of a log given as its text (a str holding a newline) or as a path."""
    if isinstance(log, str) and "\n" in log:
        return log
    with open(log) as f:
        return f.read()


def phi_time_series(log):
    """(t, phi) of every thermo row of a LAMMPS log, the runs in order: the columns Time and
    phi (examples/common/monitor.lmp's names; v_phi accepted); tables without them are skipped.
    log: a path to the log (a str without a newline is a path), its text, or the tables of
    log.thermo_tables.  ValueError naming the columns found when no table has both."""
    from . import log as log_reader
    given = isinstance(log, (list, tuple))
    tables = list(log) if given else log_reader.thermo_tables(_log_text(log))
    t, phi = [], []
    for table in tables:
        time = next((table[c] for c in TIME_COLUMNS if c in table), None)
        fraction = next((table[c] for c in PHI_COLUMNS if c in table), None)
        if time is not None and fraction is not None:
            t.append(np.asarray(time, float))
            phi.append(np.asarray(fraction, float))
    if not t:
        found = sorted({c for table in tables for c in table})
        raise ValueError(f"no thermo table has a time column ({', '.join(TIME_COLUMNS)}) and a "
                         f"phi column ({', '.join(PHI_COLUMNS)}); columns found: "
                         f"{', '.join(found) or 'none (no thermo table)'}")
    return np.concatenate(t), np.concatenate(phi)


def phi_of_time(log, ax=None, equilibrium=True):
    """The solid fraction Phi versus t / T0 from a LAMMPS log (phi_time_series: a path, the
    text or thermo tables), on `ax` (a new figure if None); returns the Axes.  equilibrium: mark
    the EQUILIBRIUM line of every stage (log.equilibrium_lines; a path or text only)."""
    from . import log as log_reader
    t, phi = phi_time_series(log)
    if ax is None:
        _, ax = pyplot().subplots(figsize=(5, 3), layout="tight")
    ax.plot(t, phi, "-", color="k", lw=1.0)
    if equilibrium and not isinstance(log, (list, tuple)):
        for stage, e in log_reader.equilibrium_lines(_log_text(log)).items():
            ax.plot(e["time"], e["phi"], "o", ms=5, label=f"{stage}: Φ = {e['phi']:.3f}"
                    + ("" if e["eq"] else " (not equilibrated)"))
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    ax.set_xlabel("t / T0")
    ax.set_ylabel("Φ")
    return ax


def double_triangle_forces(records, pairs, ax=None, zero_speed=0.03):
    """Final normal forces of the double-triangle scan versus impact speed, one panel per pair,
    a line per impact parameter; returns the Figure.

    records: dicts with speed (V/V*), delta (delta/a), equilibrated (forces balanced with 5
    contacts), error (non-empty: no state) and N<i><j> (in units of F0), as
    examples/double_triangle/scan.py writes them; pairs: [(i, j), ...]; ax: None or one Axes
    per pair.  Balanced runs are filled circles; runs stopped by the step cap (not
    equilibrated) are open squares, so a capped force is never read as a final one.
    Speed 0 is drawn at `zero_speed` on the logarithmic axis."""
    fig, axes = _panels(ax, len(pairs), (3 * len(pairs), 3))
    deltas = sorted({r["delta"] for r in records})
    for panel, (i, j) in zip(axes, pairs):
        for d in deltas:
            rs = sorted((r for r in records if r["delta"] == d and not r.get("error")),
                        key=lambda r: r["speed"])
            if not rs:
                continue
            v = np.array([max(r["speed"], zero_speed) for r in rs])
            n = np.array([r[f"N{i}{j}"] for r in rs], dtype=float)
            balanced = np.array([bool(r["equilibrated"]) for r in rs], dtype=bool)
            (line,) = panel.plot(v, n, "-", lw=0.8, label=f"δ = {d:g} a")
            panel.plot(v[balanced], n[balanced], "o", ms=4, color=line.get_color())
            panel.plot(v[~balanced], n[~balanced], "s", ms=5, mfc="none", color=line.get_color())
        panel.set_xscale("log")
        panel.set_title(f"pair {i}-{j}", fontsize=9)
        panel.set_xlabel(f"V/V* (0 drawn at {zero_speed:g})")
    axes[0].set_ylabel("final N / F0")
    from matplotlib.lines import Line2D
    handles, _ = axes[-1].get_legend_handles_labels()
    handles += [Line2D([], [], ls="none", marker="o", color="k", label="balanced"),
                Line2D([], [], ls="none", marker="s", mfc="none", color="k",
                       label="step cap (not balanced)")]
    axes[-1].legend(handles=handles, fontsize=7)
    if ax is None:
        fig.tight_layout()
    return fig
