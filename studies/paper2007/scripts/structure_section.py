"""The report section "Structure: ξ and ⟨R⟩_w" (issue 13): per series, RR case, pressure and N,
the blob size ξ and the fractal dimension d_F of eq. (sk-exp) fitted to the sample-averaged
I(k) and to each sample, the weighted hole radius ⟨R⟩_w of eq. (RHave) over the samples, their
ratio, the N dependence, the bump of I(k), and one sentence saying whether ξ and ⟨R⟩_w agree as
the paper says (section V: ⟨R⟩_w at P* = 0.01 is "an independent measurement of length scale
ξ", "similar to the values of ξ").

Every number comes from the records (per-sample fits, ⟨R⟩_w) and from the averaged spectra
(state_figures.averaged_spectra: the fit of the average and its bump).

The criterion of agreement is a factor: ξ and ⟨R⟩_w agree when 1/F <= ⟨R⟩_w / ξ <= F with
F = AGREEMENT_FACTOR = 1.5, in every group at P* = 0.01.  "Similar" is a statement about the
ratio of two lengths, and a test against the spread of the samples would be weakest where the
samples are fewest: with 2 to 4 samples the standard deviation of ⟨R⟩_w is itself uncertain by
tens of percent and a large spread would make any two values "agree".  A factor 1.5 is wider
than the typical errors of ξ of an averaged fit (15-40 % in studies/structure_audit/report.md) and of the
mean ⟨R⟩_w, and narrow enough that "agree" still means the same length.
"""
import math

import numpy as np

from cohesive_disk.stats import summarize

from state_figures import BUMP_SIGMA
from tables import group, mean_std, rr_label, rr_order, table

AGREEMENT_FACTOR = 1.5
PSTAR_COMPARED = 0.01  # the paper compares ξ and ⟨R⟩_w at P* = 0.01


def group_key(r):
    """(series, kappa, RR label, P*, N) of a record: a group of samples averaged together."""
    return (r["series"], r["kappa"], rr_label(r), r["pstar"], r["N"])


def structure_records(records):
    """The method-2 series A and B records (the loose packings of section V)."""
    return [r for r in records if r["method"] == 2 and r.get("series") in ("A", "B")]


def usable(values):
    """The values that are numbers (not None, not NaN)."""
    return [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]


def averaged_fit(average):
    """(dF, dF_err, xi, xi_err, converged, resolved) of the fit of an averaged spectrum;
    resolved: the fitted range reaches below k = 1/xi (as the records' xi_resolved)."""
    fit = (average or {}).get("fit") or {}
    if fit.get("dF") is None:
        return None
    k_fitted = fit.get("k_fitted") or []
    resolved = bool(fit.get("xi") and k_fitted and fit["xi"] * min(k_fitted) < 1.0)
    return dict(dF=fit["dF"], dF_err=fit.get("dF_err"), xi=fit["xi"], xi_err=fit.get("xi_err"),
                converged=bool(fit.get("converged")), resolved=resolved,
                reason=fit.get("reason") or "")


def structure_rows(records, averages):
    """One dict per group (group_key) of the equilibrated series A/B records: the averaged fit,
    the per-sample d_F (converged fits), xi (converged and resolved fits), <R>_w (holes not
    percolating), the ratio <R>_w / xi with its error and whether it is within the factor.
    averages: {group key: averaged spectrum with "fit" and "peak"} (may be empty)."""
    rows = []
    for key, rs in group(structure_records(records), group_key).items():
        eq = [r for r in rs if r.get("equilibrated")]
        if not eq:
            continue
        fits = [r for r in eq if r.get("fit_converged")]
        row = dict(key=key, series=key[0], kappa=key[1], rr=key[2], pstar=key[3], N=key[4],
                   n_eq=len(eq), n=len(rs), phi=usable([r.get("phi") for r in eq]),
                   dF_samples=usable([r.get("dF") for r in fits]),
                   xi_samples=usable([r.get("xi") for r in fits if r.get("xi_resolved", True)]),
                   n_fits=len(fits), Rw_samples=usable([r.get("Rw") for r in eq]),
                   average=averaged_fit(averages.get(key)),
                   peak=(averages.get(key) or {}).get("peak"),
                   n_averaged=(averages.get(key) or {}).get("n_samples"))
        row.update(length_ratio(row))
        rows.append(row)
    return sorted(rows, key=lambda r: (str(r["series"]), r["kappa"], rr_order(r["rr"]),
                                       r["pstar"], r["N"]))


def length_ratio(row):
    """ratio = <R>_w / xi, its error (standard error of the mean <R>_w and the error of xi; None
    when neither can be estimated: one sample and no fit error), the xi it uses ("averaged fit"
    when that fit converged and resolves xi, else "samples": the mean of the per-sample xi) and
    agrees (within AGREEMENT_FACTOR), all None when either length is missing."""
    none = dict(ratio=None, ratio_err=None, xi_source=None, agrees=None)
    xi, xi_err, source = xi_estimate(row)
    if xi is None or not row["Rw_samples"] or xi <= 0:
        return none
    mean_rw, rw_err = mean_and_error(row["Rw_samples"])
    ratio = mean_rw / xi
    ratio_err = None if rw_err is None and xi_err is None else ratio * math.hypot(
        (rw_err or 0.0) / mean_rw, (xi_err or 0.0) / xi)
    agrees = 1.0 / AGREEMENT_FACTOR <= ratio <= AGREEMENT_FACTOR
    return dict(ratio=ratio, ratio_err=ratio_err, xi_source=source, agrees=agrees)


def mean_and_error(values):
    """(mean, standard error of the mean; None for one value) of a list of numbers."""
    s = summarize(values)
    return s.mean, s.sem


def xi_estimate(row):
    """(xi, its error, source) of a row: the averaged fit's when it converged and resolves xi
    ("averaged fit"), else the mean of the per-sample fits and its standard error ("samples");
    (None, None, None) without either."""
    average = row["average"]
    if average and average["converged"] and average["resolved"]:
        return average["xi"], average["xi_err"], "averaged fit"
    if row["xi_samples"]:
        return (*mean_and_error(row["xi_samples"]), "samples")
    return None, None, None


def size_change(small, large, estimate):
    """How a length changes from the row of the smaller N to that of the larger one: dict of
    both (value, error) by `estimate(row)` -> (value, error), and converged: the change within
    twice the combined error (True/False), None when neither error is known.  A missing error
    (one sample) is taken as the other size's error times sqrt(its samples): one sample is as
    uncertain as one of the other size's samples."""
    (v0, e0), (v1, e1) = estimate(small), estimate(large)
    if v0 is None or v1 is None:
        return None
    n0, n1 = small["n_eq"], large["n_eq"]
    if e0 is None and e1 is not None:
        e0 = e1 * math.sqrt(n1 / n0)
    if e1 is None and e0 is not None:
        e1 = e0 * math.sqrt(n0 / n1)
    converged = None if e0 is None else abs(v1 - v0) <= 2 * math.hypot(e0, e1)
    return dict(small=(v0, e0), large=(v1, e1), converged=converged)


def xi_pair(row):
    """(xi, its error) of a row (xi_estimate without the source)."""
    xi, err, _ = xi_estimate(row)
    return xi, err


def rw_pair(row):
    """(mean <R>_w, its standard error) of a row's samples; (None, None) without any."""
    return mean_and_error(row["Rw_samples"]) if row["Rw_samples"] else (None, None)


def n_convergence(rows):
    """Per series, kappa, RR case and pressure with several N: the change of xi and of <R>_w
    from the second largest to the largest N (size_change), as Markdown bullet lines and one
    sentence saying in how many cases each is converged in N; None without several N."""
    by_case = {}
    for r in rows:
        by_case.setdefault((r["series"], r["kappa"], r["rr"], r["pstar"]), []).append(r)
    lines, verdicts = [], {"ξ": [], "⟨R⟩_w": []}
    for (series, kappa, rr, pstar), rs in by_case.items():
        rs = sorted(rs, key=lambda r: r["N"])
        if len(rs) < 2:
            continue
        small, large = rs[-2], rs[-1]
        parts = []
        for name, estimate in (("ξ", xi_pair), ("⟨R⟩_w", rw_pair)):
            change = size_change(small, large, estimate)
            if change is None:
                parts.append(f"{name} not measured at both")
                continue
            verdicts[name].append(change["converged"])
            word = {True: "converged", False: "not converged", None: "not judged (no errors)"}
            parts.append(f"{name} {plus_minus(*change['small'])} → {plus_minus(*change['large'])} a "
                         f"({word[change['converged']]})")
        lines.append(f"- series {series}, κ = {kappa:.0e}, {rr}, P* = {pstar:g}, N = "
                     f"{small['N']} → {large['N']}: " + "; ".join(parts))
    if not lines:
        return None
    counts = []
    for name, vs in verdicts.items():
        judged = [v for v in vs if v is not None]
        counts.append(f"{name} in {sum(judged)} of {len(judged)}")
    sentence = ("Converged in N (the change from the second largest to the largest N within "
                "twice the combined error; one sample's error taken from the other size's "
                "spread): " + ", ".join(counts) + " cases.")
    return "\n".join(lines) + "\n\n" + sentence


def xi_cell(row):
    """The xi of a row's ratio: the averaged fit's (xi ± err), else the samples' mean ± sd
    marked '(samples)'; '—' without one."""
    if row["xi_source"] == "averaged fit" or (row["average"] and not row["xi_samples"]):
        return averaged_cells(row)[1]
    if row["xi_samples"]:
        return mean_std(row["xi_samples"], 2) + " (samples)"
    return "—"


def plus_minus(value, err, digits=2):
    """'value ± err' with `digits` significant digits ('—' without a value)."""
    if value is None:
        return "—"
    if err is None or not math.isfinite(err):
        return f"{value:.{digits}g}"
    return f"{value:.{digits}g} ± {err:.{digits}g}"


def averaged_cells(row):
    """d_F and xi cells of the averaged fit of a row (with the fit's reason when it failed)."""
    a = row["average"]
    if a is None:
        return ["—", "—"]
    note = "" if a["converged"] else f" (not converged: {a['reason']})"
    xi_note = "" if a["resolved"] else " (not resolved)"
    d_f = f"{a['dF']:.2f}" + ("" if a["dF_err"] is None else f" ± {a['dF_err']:.2f}")
    return [d_f + note, plus_minus(a["xi"], a["xi_err"]) + xi_note]


def main_table(rows):
    """The Markdown table of xi, d_F, <R>_w and their ratio, one row per group."""
    cells = []
    for r in rows:
        ratio = "—" if r["ratio"] is None else (
            plus_minus(r["ratio"], r["ratio_err"]) + ("" if r["xi_source"] == "averaged fit"
                                                      else " (per-sample ξ)"))
        agrees = "—" if r["agrees"] is None else ("yes" if r["agrees"] else "no")
        cells.append([r["series"], f"{r['kappa']:.0e}", r["rr"], f"{r['pstar']:g}", r["N"],
                      f"{r['n_eq']}/{r['n']}", mean_std(r["phi"], 3)]
                     + averaged_cells(r)
                     + [mean_std(r["dF_samples"], 2),
                        f"{mean_std(r['xi_samples'], 2)} [{len(r['xi_samples'])}/{r['n_fits']}]",
                        mean_std(r["Rw_samples"], 2), ratio, agrees])
    return table(cells, ["series", "κ", "RR", "P*", "N", "n eq/n", "Φ", "d_F (averaged fit)",
                         "ξ/a (averaged fit)", "d_F (samples)",
                         "ξ/a (samples) [resolved/fits]", "⟨R⟩_w/a (samples)", "⟨R⟩_w/ξ",
                         f"within ×{AGREEMENT_FACTOR:g}"])


def n_dependence_table(rows):
    """xi (averaged fit, else '—') and <R>_w (mean ± sd) side by side for every N, for the
    series, RR cases and pressures with records of several N; None when there are none."""
    by_case = {}
    for r in rows:  # rows are in the table's order
        by_case.setdefault((r["series"], r["kappa"], r["rr"], r["pstar"]), []).append(r)
    several = {case: rs for case, rs in by_case.items() if len({r["N"] for r in rs}) > 1}
    if not several:
        return None
    sizes = sorted({r["N"] for rs in several.values() for r in rs})
    cells = []
    for (series, kappa, rr, pstar), rs in several.items():
        by_n = {r["N"]: r for r in rs}
        xi = [xi_cell(by_n[n]) if n in by_n else "—" for n in sizes]
        rw = [mean_std(by_n[n]["Rw_samples"], 2) if n in by_n else "—" for n in sizes]
        samples = [f"{by_n[n]['n_eq']}" if n in by_n else "0" for n in sizes]
        cells.append([series, f"{kappa:.0e}", rr, f"{pstar:g}"] + samples + xi + rw)
    return table(cells, ["series", "κ", "RR", "P*"] + [f"samples N={n}" for n in sizes]
                 + [f"ξ/a N={n}" for n in sizes] + [f"⟨R⟩_w/a N={n}" for n in sizes])


def bump_table(rows):
    """The maximum of the averaged I(k) below the disk scale (spectrum_peak), per group."""
    cells = []
    for r in rows:
        p = r["peak"]
        if p is None:
            continue
        where = "interior" if p["interior"] else "first bin (no bump)"
        cells.append([r["series"], f"{r['kappa']:.0e}", r["rr"], f"{r['pstar']:g}", r["N"],
                      r["n_averaged"], f"{p['k']:.3g}", f"{p['wavelength']:.3g}",
                      f"{p['ratio_to_first']:.3g}", f"{p['excess_sigma']:.2g}", where])
    if not cells:
        return None
    return table(cells, ["series", "κ", "RR", "P*", "N", "samples", "k a at the maximum",
                         "2π/k (a)", "I(max)/I(first bin)", "excess over the first bin (σ)",
                         "maximum"])


def agreement_sentence(rows, factor=AGREEMENT_FACTOR, pstar=PSTAR_COMPARED):
    """One sentence: do xi and <R>_w agree at P* = pstar as the paper says, by the criterion
    1/factor <= <R>_w / xi <= factor in every group where both are measured."""
    judged = [r for r in rows if abs(r["pstar"] - pstar) < 1e-12 and r["ratio"] is not None]
    from_average = sum(1 for r in judged if r["xi_source"] == "averaged fit")
    source = ("ξ from the fit of the averaged I(k)" if from_average == len(judged) else
              "ξ the mean of the per-sample fits" if from_average == 0 else
              f"ξ from the fit of the averaged I(k) in {from_average} groups, else the mean of "
              "the per-sample fits")
    criterion = f"criterion: 1/{factor:g} ≤ ⟨R⟩_w/ξ ≤ {factor:g} in every group, {source}"
    if not judged:
        return (f"At P* = {pstar:g} no group has both ξ and ⟨R⟩_w, so whether they agree as the "
                f"paper says is not measured ({criterion}).")
    ratios = [r["ratio"] for r in judged]
    agree = [r for r in judged if r["agrees"]]
    span = (f"{min(ratios):.2g}" if f"{min(ratios):.2g}" == f"{max(ratios):.2g}"
            else f"{min(ratios):.2g}–{max(ratios):.2g}")
    if len(agree) == len(judged):
        verdict = "ξ and ⟨R⟩_w agree as the paper says"
    elif not agree:
        verdict = "ξ and ⟨R⟩_w do not agree as the paper says"
    else:
        verdict = (f"ξ and ⟨R⟩_w agree in {len(agree)} of them only, so not as the paper "
                   "says")
    groups = "group" if len(judged) == 1 else "groups"
    return (f"At P* = {pstar:g}, ⟨R⟩_w/ξ = {span} in the {len(judged)} {groups} (series, κ, RR "
            f"case, N) where both are measured: {verdict} ({criterion}).")


def structure_section(records, averages, note=""):
    """The Markdown of the section (without its title): the tables and the sentence.
    averages: {group key: averaged spectrum} from state_figures.averaged_spectra ({} when the
    states are not there; note then says why)."""
    rows = structure_rows(records, averages)
    if not rows:
        return "No equilibrated method-2 series A/B records."
    parts = [
        "ξ and d_F of eq. (sk-exp) fitted by `cd-structure --fit-input` to I(k) averaged over "
        "the equilibrated samples of each group (`scattering_average.average_spectra`, weights "
        "`I_err_modes`, k ≤ 2π/a), and the mean ± sd of the records' fits of single samples "
        "(converged fits; ξ of those that resolve it, count in brackets); ⟨R⟩_w of eq. (RHave) "
        "mean ± sd over the samples whose holes do not percolate; ⟨R⟩_w/ξ with the standard "
        "error of the mean ⟨R⟩_w and the error of ξ.  Agreement: the ratio within a factor "
        f"{AGREEMENT_FACTOR:g} (a statement about the ratio of two lengths, as the paper's "
        "\"similar\"; the spread of 2–4 samples is too uncertain to serve as the yardstick)."
        + (f"  {note}" if note else ""),
        main_table(rows),
        "**" + agreement_sentence(rows) + "**",
    ]
    n_table = n_dependence_table(rows)
    convergence = n_convergence(rows)
    parts.append("### N dependence\n\n" + (n_table or "Records of one N only per series, RR "
                                             "case and pressure: no N dependence measured.")
                 + (f"\n\n{convergence}" if convergence else ""))
    b_table = bump_table(rows)
    parts.append("### Bump of I(k)\n\nThe maximum of the averaged I(k) over k ≤ π/a (2π/k ≥ 2 a, "
                 "below the disk scale; `spectrum_peak`); the paper finds a bump at 2π/k ≃ 10 a. "
                 "A maximum in the first bin is no bump; the excess is the height above the "
                 "first bin in units of their combined speckle errors (the figure marks the "
                 f"maximum when the excess is at least {BUMP_SIGMA:g}).\n\n"
                 + (b_table or "Not measured: no averaged spectra (run folders missing)."))
    return "\n\n".join(parts)
