"""The consolidation study's report.md and figures/ from its records alone: the path records
(records/paths/<case>/s<seed>.json, scripts/path.py), the moduli records (records/moduli/,
scripts/moduli.py; a path record's own "elastic" block first), the samples' records (the
cohesionless reference's Phi) and the force-network figure's record (scripts/networks.py).

    report.py --paths DIR --to FOLDER [--moduli DIR] [--samples DIR] [--networks FILE]
              [--cap-check DIR]

The claims of issue 31, each with its criterion (scripts/claims.py) and a verdict; the cost
per curve; the accuracy of the RR paths' lower step cap (scripts/cap_check.py); per case the stages with the mean and seed-to-seed spread of every column (the
path and moduli in one table, the structure and forces in a second); the
figures: Phi and e, the moduli, xi and z against P* (every case, seeds as error bars)."""
import argparse
import collections
import glob
import json
import math
import os
import re
import sys

from cohesive_disk import markdown
from cohesive_disk.plot import DPI, pyplot, save
from cohesive_disk.record_store import main_guard, read_records
from cohesive_disk.stats import summarize

import claims

GENERATOR = "studies/consolidation/scripts/report.py"
COLUMNS = [("phi", "Φ", 4), ("e", "e", 4), ("z", "z", 3), ("sxy_over_p", "σxy/P", 3),
           ("lx_over_ly", "Lx/Ly", 3), ("bulk", "B (F0/a)", 0), ("shear", "G (F0/a)", 0),
           ("h_over_N", "h/N", 3), ("k", "k", 0), ("xi", "ξ (a)", 1),
           ("changed", "contacts changed", 3), ("nonaffine_rms", "non-affine rms (a)", 4),
           ("steps", "steps", 0), ("wall_s", "wall (s)", 1)]
# the structure and forces of each stage (cd-forces, cd-rigidity, cd-structure on its state):
# the table beside the one above
STRUCTURE_COLUMNS = [("z_star", "z*", 3), ("rattler_fraction", "rattlers", 3),
                     ("z0_over_z", "z0/z", 3), ("x_2", "x_2", 3), ("x_3", "x_3", 3),
                     ("x_4", "x_4", 3), ("N_plus_mean", "⟨N+⟩ (F0)", 3),
                     ("N_minus_mean", "⟨N−⟩ (F0)", 3), ("dF", "d_F (where ξ is)", 2),
                     ("Rw", "⟨R⟩_w (a)", 2)]
# the fields of a stage's moduli record merged into its path record
ELASTIC_FIELDS = ("bulk", "shear", "stable", "negative_pivots", "elastic_model", "pN")
BRANCH_STYLE = {"load": ("o", "-"), "unload": ("s", "--"), "reload": ("^", ":")}
REFERENCE_SERIES = "M1c"


def read_paths(folder):
    """{case: {seed: [records]}} of every record file <case>/s<seed>.json under `folder`
    (paths, moduli or samples), {} without the folder."""
    if not folder or not os.path.isdir(folder):
        return {}
    out = {}
    for path in sorted(glob.glob(os.path.join(folder, "*", "s*.json"))):
        records = read_records(path)
        out.setdefault(records[0]["case"], {})[records[0]["seed"]] = records
    return out


def with_moduli(paths, moduli):
    """The path records with each stage's moduli (its own "elastic" block, else the moduli
    record of the same case, seed and stage) and h/N merged in."""
    for case, seeds in paths.items():
        for seed, records in seeds.items():
            extra = {r["stage"]: r for r in moduli.get(case, {}).get(seed, [])}
            for r in records:
                m = r.get("elastic") or extra.get(r.get("stage")) or {}
                r.update({k: m.get(k) for k in ELASTIC_FIELDS})
                if r.get("h_over_N") is None:
                    r["h_over_N"] = m.get("h_over_N")
    return paths


def references(samples):
    """{rolling: [Phi of every seed]} of the cohesionless reference's sample records."""
    out = {}
    for seeds in samples.values():
        for records in seeds.values():
            r = records[-1]
            if r.get("series") == REFERENCE_SERIES and r.get("phi") is not None:
                out.setdefault(r.get("rolling") or 0.0, []).append(r["phi"])
    return out


def value(r, key):
    if key == "changed":
        return (r.get("contacts") or {}).get("changed_fraction")
    if key in ("xi", "dF"):
        # both only where I(k) has a fractal range (claims.fractal_xi)
        xi = claims.fractal_xi(r.get("xi"), r.get("fit_converged"), r.get("xi_resolved"))
        return None if xi is None else r.get(key)
    if key == "z0_over_z":
        z0, z = r.get("z_zero"), r.get("z")
        return z0 / z if z0 is not None and z else None
    if key.startswith("x_") and key[2:].isdigit():
        fractions, k = r.get("x_k") or [], int(key[2:])
        return fractions[k] if k < len(fractions) else None
    return r.get(key)


def stages(seeds):
    """The stage records of the seed with the most stages (the path's P* and branches)."""
    return max(seeds.values(), key=len)


def at(seeds, k, key):
    """The values of `key` at stage index k over the seeds (None where missing)."""
    return [value(rs[k], key) if len(rs) > k and rs[k].get("stage") else None
            for rs in seeds.values()]


def envelope(seeds):
    """Indices of the first-loading envelope: the stages of branch "load"."""
    return [k for k, r in enumerate(stages(seeds)) if r.get("branch") == "load"]


def mean_curve(seeds, key, indices):
    """(log10 P*, mean) of the stages `indices` where `key` has a value."""
    out = []
    for k in indices:
        s = summarize(at(seeds, k, key))
        if s.n:
            out.append((math.log10(stages(seeds)[k]["pstar"]), s.mean))
    return [x for x, _ in out], [y for _, y in out]


def fmt(x, digits=3):
    return "—" if x is None else markdown.number(x, digits)


def p_range(seeds, indices, span):
    """'P* a–b' of the point range `span` (inclusive) of the envelope `indices`."""
    if span is None:
        return "none"
    p = [stages(seeds)[indices[i]]["pstar"] for i in span]
    return f"P* {p[0]:g}–{p[1]:g}"


def case_claims(case, seeds, refs):
    """The verdict rows [claim, case, criterion, measured, verdict] of one case."""
    rows, n = [], len(seeds)
    env = envelope(seeds)
    first, top = 0, env[-1] if env else None
    row = lambda claim, criterion, measured, verdict: rows.append(
        [claim, f"{case} ({n} seed{'s' if n != 1 else ''})", criterion, measured, verdict])
    x, phi = mean_curve(seeds, "phi", env)
    if len(x) < 3:
        row("three regimes of Φ(P*)", "—", f"{len(x)} loading stages", "undecided")
        return rows
    found = claims.regimes(x, phi)
    steep = int(max(range(len(found["slopes"])), key=lambda i: found["slopes"][i]))
    row("three regimes of Φ(P*)",
        f"regime II: from the first to the last loading segment with dΦ/dlog10 P* > "
        f"{claims.REGIME_SLOPE:g} per decade (mean Φ over seeds), I before, III after",
        f"I {p_range(seeds, env, found['I'])}; II {p_range(seeds, env, found['II'])}; "
        f"III {p_range(seeds, env, found['III'])}; steepest {found['slopes'][steep]:.3f} "
        f"per decade at P* {10 ** x[steep]:.3g}–{10 ** x[steep + 1]:.3g}",
        "holds" if claims.three_regimes(found) else "contradicted")
    ii = found["II"]
    if ii is not None and ii[1] - ii[0] >= 2:
        xs, es = mean_curve(seeds, "e", [env[i] for i in range(ii[0], ii[1] + 1)])
        fit = claims.linear_fit(xs, es)
        per_seed = []
        for rs in seeds.values():
            pts = [(math.log10(rs[env[i]]["pstar"]), rs[env[i]].get("e"))
                   for i in range(ii[0], ii[1] + 1) if len(rs) > env[i]]
            pts = [p for p in pts if p[1] is not None]
            if len(pts) >= 2:
                per_seed.append(claims.linear_fit(*zip(*pts))["slope"])
        row("e linear in log10 P* in regime II",
            f"least-squares line over regime II's {fit['points']} stages, "
            f"r² ≥ {claims.LINEAR_R2}",
            f"slope {fit['slope']:.3f} per decade (per seed {markdown.mean_std_cell(per_seed)}), "
            f"{p_range(seeds, env, ii)}, rms residual {fit['rms']:.4f}, r² {fmt(fit['r2'])}",
            "holds" if claims.is_linear(fit) else "contradicted")
    else:
        row("e linear in log10 P* in regime II", f"r² ≥ {claims.LINEAR_R2} over ≥ 3 stages",
            "regime II has fewer than 3 stages", "undecided")
    high = at(seeds, top, "phi")
    p_top = stages(seeds)[top]["pstar"]
    rolling = stages(seeds)[0].get("rolling") or 0.0
    ref = refs.get(rolling)
    if ref:
        p, differs = claims.differ(high, ref)
        row("Φ at the highest P* is that of cohesionless packs",
            f"Welch p ≥ {claims.SIGNIFICANCE} against cohesionless method 1 (same μ, RR; "
            "P = 1e-5 K_N)",
            f"Φ(P* {p_top:g}) {markdown.mean_std_cell(high, 4)} against "
            f"{markdown.mean_std_cell(ref, 4)} ({len(ref)} seeds), p {fmt(p)}",
            "undecided" if differs is None else ("contradicted" if differs else "holds"))
    else:
        row("Φ at the highest P* is that of cohesionless packs", "against cohesionless method 1",
            f"Φ(P* {p_top:g}) {markdown.mean_std_cell(high, 4)}; no cohesionless record "
            "(set cohesionless, not run)", "not measured")
    for key, name in (("bulk", "B"), ("shear", "G")):
        values, s = claims.ratios(at(seeds, first, key), at(seeds, top, key))
        unstable = sum(1 for v in at(seeds, top, "stable") if v is False)
        row(f"the moduli grow by a large factor ({name})",
            f"{name}(P* {p_top:g}) / {name}(P* {stages(seeds)[first]['pstar']:g}) per seed, "
            f"mean ≥ {claims.LARGE_FACTOR:g}",
            f"{markdown.mean_std_cell(values, 1)} ({s.n} seed{'s' if s.n != 1 else ''}; "
            "prestressed stiffness not "
            f"positive at the top in {unstable})",
            "not measured" if s.n == 0 else
            ("holds" if s.mean >= claims.LARGE_FACTOR else "contradicted"))
    fractal = ("a converged fit of eq. (sk-exp) with its cut-off in the cell and "
               f"ξ ≥ {claims.FRACTAL_MIN_XI:g} a")
    resolved = [k for k in env if summarize(at(seeds, k, "xi")).n * 2 > n]
    gone = claims.range_vanishes([at(seeds, k, "xi") for k in env])
    if gone is not None:
        row("the fractal range (ξ) shrinks",
            f"a fractal range ({fractal}) in most seeds at the first loading stage, and in no "
            "seed from a later loading stage on",
            f"ξ {markdown.mean_std_cell(at(seeds, env[0], 'xi'), 1)} at P* "
            f"{stages(seeds)[env[0]]['pstar']:g}; no fractal range in any seed from P* "
            f"{stages(seeds)[env[gone]]['pstar']:g} on",
            "holds (it vanishes)")
    elif len(resolved) >= 2:
        diff, err, down = claims.decreases(at(seeds, resolved[0], "xi"),
                                           at(seeds, resolved[-1], "xi"))
        row("the fractal range (ξ) shrinks",
            f"ξ ({fractal}) at the last loading stage where most seeds have one below the "
            "first by more than 2 combined standard errors",
            f"ξ {markdown.mean_std_cell(at(seeds, resolved[0], 'xi'), 1)} at P* "
            f"{stages(seeds)[resolved[0]]['pstar']:g}, "
            f"{markdown.mean_std_cell(at(seeds, resolved[-1], 'xi'), 1)} at P* "
            f"{stages(seeds)[resolved[-1]]['pstar']:g}",
            "undecided" if down is None else ("holds" if down else "contradicted"))
    else:
        first_xi = at(seeds, env[0], "xi")
        with_range = sum(v is not None for v in first_xi)
        last_seen = [k for k in env if summarize(at(seeds, k, "xi")).n > 0]
        seen = (f"the last in any seed at P* {stages(seeds)[last_seen[-1]]['pstar']:g}"
                if last_seen else "none in any seed at any loading stage")
        row("the fractal range (ξ) shrinks",
            f"a fractal range ({fractal}) in most seeds at 2 loading stages",
            f"{len(resolved)} loading stage(s) where most seeds have one; at P* "
            f"{stages(seeds)[env[0]]['pstar']:g} {with_range} of {len(first_xi)} seeds have "
            f"one; {seen}", "undecided")
    changed, steps = [], 0
    for rs in seeds.values():
        env_seed = [k for k in env if len(rs) > k]
        phis = [rs[k].get("phi") for k in env_seed]
        for i in claims.plastic_steps(phis):
            steps += 1
            changed.append(value(rs[env_seed[i]], "changed"))
    s = summarize(changed)
    row("plastic steps change the contact network little",
        f"contacts opened + closed + slid over those before, on loading stages where Φ rose by "
        f"more than {claims.PLASTIC_DPHI:g}; mean below {claims.LITTLE_CHANGE:g}",
        f"{markdown.mean_std_cell(changed)} over {steps} plastic steps",
        "not measured" if s.n == 0 else ("holds" if s.mean < claims.LITTLE_CHANGE
                                         else "contradicted"))
    for name, (start, peak, back) in unloadings(seeds).items():
        frac = [claims.recovered_fraction(a, b, c) for a, b, c in zip(
            at(seeds, start, "phi"), at(seeds, peak, "phi"), at(seeds, back, "phi"))
            if None not in (a, b, c)]
        s = summarize(frac)
        row(f"compaction irreversible ({name})",
            f"fraction of Φ(P* {stages(seeds)[peak]['pstar']:g}) − Φ(stage {start + 1}) given "
            f"back at stage {back + 1} (P* {stages(seeds)[back]['pstar']:g}), mean below "
            f"{claims.LITTLE_RECOVERY:g}",
            f"{markdown.mean_std_cell(frac)}",
            "not measured" if s.n == 0 else ("holds" if s.mean < claims.LITTLE_RECOVERY
                                             else "contradicted"))
    ratio = claims.spread_ratio(at(seeds, first, "phi"), high)
    row("the seed spread of Φ shrinks (the initial state forgotten)",
        f"sd of Φ at P* {p_top:g} over sd at P* {stages(seeds)[first]['pstar']:g} below "
        f"{claims.SPREAD_SHRINK:g}",
        f"sd {fmt(summarize(at(seeds, first, 'phi')).std, 4)} → {fmt(summarize(high).std, 4)}, "
        f"ratio {fmt(ratio)}",
        "undecided" if ratio is None else ("holds" if ratio < claims.SPREAD_SHRINK
                                           else "contradicted"))
    return rows


def unloadings(seeds):
    """{name: (start, peak, back)} stage indices of each unloading branch: the loading's first
    stage, the stage before the unloading, the unloading's last stage."""
    rs = stages(seeds)
    out, k = {}, 0
    while k < len(rs):
        if rs[k].get("branch") == "unload":
            peak = k - 1
            while k + 1 < len(rs) and rs[k + 1].get("branch") == "unload":
                k += 1
            out[f"unloading from P* {rs[peak]['pstar']:g}"] = (0, peak, k)
        k += 1
    return out


def pair_claims(paths, label, pairs, what):
    """Rows comparing cases two by two on their first-loading envelope: the difference of the
    mean Φ at each loading stage against 2 combined standard errors; the first P* from which
    they stay within it (merge); Welch at the first and the highest P*."""
    rows = []
    for one, two in pairs:
        if one not in paths or two not in paths:
            rows.append([label, f"{one} vs {two}", what, f"{two if one in paths else one}: "
                         "no record", "not measured"])
            continue
        a, b = paths[one], paths[two]
        env = [k for k in envelope(a) if k in envelope(b)]
        dist, tol = [], []
        for k in env:
            sa, sb = summarize(at(a, k, "phi")), summarize(at(b, k, "phi"))
            dist.append(None if sa.n == 0 or sb.n == 0 else sa.mean - sb.mean)
            tol.append(None if sa.sem is None or sb.sem is None else 2 * math.hypot(sa.sem, sb.sem))
        merge = claims.merge_index(dist, tol)
        # how many loading stages are within, so that a verdict flipped by one stage shows
        within = sum(1 for d, t in zip(dist, tol)
                     if d is not None and t is not None and abs(d) <= t)
        p0, d0 = claims.differ(at(a, 0, "phi"), at(b, 0, "phi"))
        pt, dt = claims.differ(at(a, env[-1], "phi"), at(b, env[-1], "phi"))
        p = [stages(a)[k]["pstar"] for k in env]
        rows.append([label, f"{one} ({len(a)}) vs {two} ({len(b)})", what,
                     f"ΔΦ {fmt(dist[0], 4)} (p {fmt(p0)}) at P* {p[0]:g}, {fmt(dist[-1], 4)} "
                     f"(p {fmt(pt)}) at P* {p[-1]:g}; within 2 combined s.e. from "
                     + ("no P*" if merge is None else f"P* {p[merge]:g} on")
                     + f" (within at {within} of {len(env)} loading stages)",
                     "undecided" if dt is None else ("merge" if merge is not None else
                                                     "distinct")])
    return rows


def cross_claims(paths):
    names = sorted(paths)
    # RR against no RR where the campaign has both (N = 1400; N = 5600 is without RR only)
    rr = [(n, n.replace("_norr_", "_rr_")) for n in names if "_norr_" in n
          and not n.startswith("smoke") and not n.endswith("_iso")
          and (n.endswith("_N1400") or n.replace("_norr_", "_rr_") in paths)]
    ab = [(f"A_{r}_N1400", f"B_{r}_N1400") for r in ("norr", "rr")
          if f"A_{r}_N1400" in paths]
    what = (f"the first-loading Φ curves merge where ΔΦ stays within ± 2 combined standard "
            f"errors; Welch p < {claims.SIGNIFICANCE} at the first and highest P*")
    # the loosest and the densest start at P* = 0.01 (method 2 and method 1): regime II is
    # "independent of the initial state" if their curves merge
    am = [(f"A_{r}_N1400", f"M1_{r}_N1400") for r in ("norr", "rr")
          if f"A_{r}_N1400" in paths or f"M1_{r}_N1400" in paths]
    iso = [(n[:-len("_iso")], n) for n in names if n.endswith("_iso")]
    # the size effect: series A without RR at N = 1400 and 5600
    size = [("A_norr_N1400", "A_norr_N5600")] if "A_norr_N1400" in paths else []
    return (pair_claims(paths, "RR against no RR", rr, what)
            + pair_claims(paths, "series A against series B (regime I's memory)", ab, what)
            + pair_claims(paths, "series A against method 1 (the initial state forgotten)", am,
                          what)
            + pair_claims(paths, "aniso against iso loading", iso, what)
            + pair_claims(paths, "N = 1400 against N = 5600 (the size effect)", size, what))


def stage_table(seeds, columns=COLUMNS):
    """The rows of one case's stage table: stage, P*, branch, seeds, then mean ± sd of each of
    `columns`."""
    rows = []
    for k, r in enumerate(stages(seeds)):
        n = summarize(at(seeds, k, "phi")).n
        rows.append([k + 1, f"{r['pstar']:g}", r["branch"], n]
                    + [markdown.mean_std_cell(at(seeds, k, key), digits)
                       for key, _, digits in columns])
    return rows


def cost_rows(paths):
    """Per case: seeds, stages, the steps and wall seconds of a whole curve (mean ± sd)."""
    rows = []
    for case, seeds in sorted(paths.items()):
        steps = [sum(r.get("steps") or 0 for r in rs) for rs in seeds.values()]
        walls = [rs[0].get("path_wall_s") for rs in seeds.values()]
        rows.append([case, len(seeds), max(len(rs) for rs in seeds.values()),
                     markdown.mean_std_cell(steps, 0), markdown.mean_std_cell(walls, 1)])
    return rows


def branch_runs(seeds):
    """[(branch, [stage indices])] of the contiguous runs of one branch, each run starting at
    the stage before it (so the curve is continuous)."""
    rs, out = stages(seeds), []
    for k, r in enumerate(rs):
        if out and out[-1][0] == r["branch"]:
            out[-1][1].append(k)
        else:
            out.append((r["branch"], ([k - 1] if k else []) + [k]))
    return out


def curves(axes_keys, paths, name, folder, log_y=False):
    """One figure of panels (ax key, y label): every case, every branch run, mean ± sd."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(axes_keys), figsize=(4.6 * len(axes_keys), 3.8))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, (key, label) in zip(axes, axes_keys):
        for c, (case, seeds) in enumerate(sorted(paths.items())):
            shown = set()
            for branch, ks in branch_runs(seeds):
                pts = [(stages(seeds)[k]["pstar"], summarize(at(seeds, k, key))) for k in ks]
                pts = [(p, s.mean, s.std or 0.0) for p, s in pts if s.n]
                if not pts:
                    continue
                marker, line = BRANCH_STYLE[branch]
                x, y, err = zip(*pts)
                ax.errorbar(x, y, yerr=err, marker=marker, ls=line, ms=3, lw=1, capsize=2,
                            color=colours[c % len(colours)],
                            label=None if branch in shown else
                            f"{case} {branch} ({len(seeds)})")
                shown.add(branch)
        ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        ax.set_xlabel("P* = P a / F0")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=6)
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    save(fig, os.path.join(folder, "figures", name), dpi=DPI)
    return name


FIGURES = [("phi_e.png", [("phi", "Φ"), ("e", "e = 1/Φ − 1")], False,
            "Φ and e against P*: loading (o, solid), unloading (s, dashed), reloading (^, "
            "dotted); mean over seeds (their number in the legend), the seed standard "
            "deviation as error bars"),
           ("moduli.png", [("bulk", "B (F0/a)"), ("shear", "G (F0/a)")], True,
            "bulk and shear moduli (cd-elastic with the prestress term, the state's model) "
            "against P*"),
           ("xi_z.png", [("xi", "ξ (a), where a fractal range exists"), ("z", "z")], False,
            "ξ of I(k) (only where I(k) has a fractal range: a converged fit, its cut-off in "
            "the cell, ξ ≥ a) and the coordination z against P*")]


def force_pdfs(paths, folder, name="pN.png"):
    """p(N) (mean over seeds) at three stages of every case's first loading, one panel per
    case; None when no stage has a p(N)."""
    drawn = {case: seeds for case, seeds in paths.items()
             if any(r.get("pN") for rs in seeds.values() for r in rs)}
    if not drawn:
        return None
    plt = pyplot()
    fig, axes = plt.subplots(1, len(drawn), figsize=(4.2 * len(drawn), 3.6), squeeze=False)
    for ax, (case, seeds) in zip(axes[0], sorted(drawn.items())):
        env = envelope(seeds)
        middle = min(env, key=lambda k: abs(math.log10(stages(seeds)[k]["pstar"])))
        for k in sorted({env[0], middle, env[-1]}):
            pdfs = [rs[k]["pN"] for rs in seeds.values() if len(rs) > k and rs[k].get("pN")]
            if not pdfs:
                continue
            x = pdfs[0]["N_over_mean"]
            y = [summarize(v).mean for v in zip(*(p["pdf"] for p in pdfs))]
            ax.semilogy(x, y, "-", lw=1, label=f"P* {stages(seeds)[k]['pstar']:g} ({len(pdfs)})")
        ax.set_xlabel("N / ⟨N⟩")
        ax.set_ylabel("p(N)")
        ax.set_title(case, fontsize=8)
        ax.legend(fontsize=7)
    save(fig, os.path.join(folder, "figures", name), dpi=DPI)
    return name


def without_stages(paths):
    """(the paths with at least one stage, ["case seed: error"] of those without: a path that
    failed before its first stage ended records one record of stage None)."""
    kept, failed = {}, []
    for case, seeds in sorted(paths.items()):
        for seed, rs in sorted(seeds.items()):
            if any(r.get("stage") for r in rs):
                kept.setdefault(case, {})[seed] = rs
            else:
                failed.append(f"{case} seed {seed}: {rs[0].get('error') or 'no stage'}")
    return kept, failed


def cap_check_rows(checks, paths):
    """Per case and lower cap of scripts/cap_check.py's records (`checks`): the stages re-run,
    the steps of the full and the lower cap (mean per stage), and the largest change of Phi, z,
    B and G between the settled states; Phi's and z's against the seed standard deviation of
    the case's paths at the same stages (mean over those stages; "no path record" without)."""
    rows = []
    groups = {}
    for r in checks:
        groups.setdefault((r["case"], r["cap"]), []).append(r)
    for (case, cap), rs in sorted(groups.items()):
        def largest(key, relative=False):
            d = [abs(r["low"][key] - r["full"][key]) / (abs(r["full"][key]) if relative else 1)
                 for r in rs if r["low"].get(key) is not None and r["full"].get(key) is not None]
            return max(d) if d else None
        spread = {}
        for key in ("phi", "z"):
            sds = []
            for r in rs:
                vals = [v for v in (value(next((x for x in seed if x.get("stage") == r["stage"]),
                                               {}), key) for seed in paths.get(case, {}).values())
                        if v is not None]
                if len(vals) >= 2:
                    sds.append(summarize(vals).std)
            spread[key] = sum(sds) / len(sds) if sds else None

        def small(d):
            return "—" if d is None else f"{d:.2g}"

        def against(key):
            d = largest(key)
            if d is None or not spread[key]:
                return f"{small(d)} (no seed spread recorded)" if d is not None else small(d)
            return f"{small(d)} ({d / spread[key]:.2g} sd)"
        seeds = sorted({r["run_folder"] for r in rs})
        rows.append([case, f"{cap:.3g}", f"{rs[0]['full_cap']:.3g}", len(rs), len(seeds),
                     fmt(sum(r["full"]["steps"] for r in rs) / len(rs), 3),
                     fmt(sum(r["low"]["steps"] for r in rs) / len(rs), 3),
                     against("phi"), against("z"), small(largest("bulk", True)),
                     small(largest("shear", True))])
    return rows


def row_key(row):
    """A verdict row's claim and case(s) without the seed counts: the same key for the rows of
    a subset of the seeds."""
    return row[0], re.sub(r" \(\d+( seeds?)?\)", "", row[1])


def leave_one_out(paths, refs, rows):
    """Per verdict row of `rows` (case_claims and cross_claims of `paths`), the verdicts of
    the same row with one seed left out, every seed of each case it reads in turn: "k of m
    the same" (with the other verdicts and the seeds left out that give them: "s2" of the
    row's case, "CASE s2" in a row comparing two cases), "—" for a single seed.
    A verdict that one seed can flip says so in its row."""
    others = {row_key(r): [] for r in rows}
    for case, seeds in paths.items():
        if len(seeds) < 2:
            continue
        for seed in sorted(seeds):
            subset = {s: rs for s, rs in seeds.items() if s != seed}
            fewer = dict(paths, **{case: subset})
            for r in case_claims(case, subset, refs) + cross_claims(fewer):
                key = row_key(r)
                if key not in others:       # a row the whole set does not have
                    continue
                if key[1] == case:
                    others[key].append((r[4], f"s{seed}"))
                elif case in key[1].split(" vs "):
                    others[key].append((r[4], f"{case} s{seed}"))
    out = []
    for r in rows:
        subsets = others[row_key(r)]
        if not subsets:
            out.append("—")
            continue
        same = sum(1 for v, _ in subsets if v == r[4])
        flips = collections.defaultdict(list)
        for v, who in subsets:
            if v != r[4]:
                flips[v].append(who)
        text = f"{same} of {len(subsets)} the same"
        if flips:
            text += " (" + "; ".join(f"{v} without {', '.join(w)}"
                                     for v, w in sorted(flips.items())) + ")"
        out.append(text)
    return out


def report(paths, folder, refs=None, networks=None, cap_checks=None):
    lines = [f"<!-- generated by {GENERATOR}: do not edit -->",
             "# Consolidation of the loose packings under stepwise isotropic load (issue 31)", "",
             f"Generated by `{GENERATOR}` from the study's records (`records/paths/`, "
             "`records/moduli/`, `records/samples/`); README.md gives the protocol, the "
             "numerical choices and the measured cost.  Cells are mean ± seed-to-seed standard "
             "deviation; (1) marks a single seed.  Moduli in F0/a (cd-elastic, prestress term "
             "on, the model of the state's description).", ""]
    if networks:
        lines += ["## Force networks", "", f"![force networks](figures/{networks['figure']})",
                  "", f"Force networks of {networks['source']} at P* "
                  + ", ".join(f"{p:g}" for p in networks["pstar"])
                  + f" (stages {', '.join(str(s) for s in networks['stages'])}; Φ "
                  + ", ".join(f"{p:.4f}" for p in networks["phi"])
                  + "): red compressive, green tensile, blue distant, width ∝ |F|, the scale "
                  "in F0 per panel (`scripts/networks.py`, rule networks).", ""]
    paths, failed = without_stages(paths)
    if failed:
        lines += ["Paths without any finished stage (left out): " + "; ".join(failed) + ".", ""]
    if not paths:
        lines += ["No path record yet: the campaign has not been run (`snakemake --cores 2` "
                  "in this folder runs it; README.md).", ""]
        return "\n".join(lines) + "\n"
    rows = ([r for case, seeds in sorted(paths.items())
             for r in case_claims(case, seeds, refs or {})] + cross_claims(paths))
    robust = leave_one_out(paths, refs or {}, rows)
    lines += ["## Claims checked", "",
              "Each claim of issue 31 with its criterion (`scripts/claims.py`), on the "
              "first-loading envelope (the stages of branch load) of the mean over seeds.  "
              "Verdicts: holds, contradicted (the value says by how much), undecided (too few "
              "stages or seeds), not measured (no record).  One seed left out: the verdicts "
              "of the same criterion with each seed of the case(s) left out in turn, and the "
              "seeds without which it changes (a verdict one seed can flip is a weak one).", "",
              markdown.table([r + [k] for r, k in zip(rows, robust)],
                             ["claim", "case", "criterion", "measured", "verdict",
                              "one seed left out"]), ""]
    lines += ["## Cost per curve", "",
              markdown.table(cost_rows(paths), ["case", "seeds", "stages", "steps per curve",
                                                "wall s per curve"]), ""]
    if cap_checks:
        lines += ["## The paths' step cap (RR, N = 5600)", "",
                  "Each stage of a path's run folder that reached the full cap and was settled, "
                  "run again alone from the restart file of the stage before with a lower cap "
                  "and settled the same way (`scripts/cap_check.py`, records/cap_check/): the "
                  "largest change of the settled state's Φ and z (and in seed standard "
                  "deviations of the case's paths at the same stages, mean over those stages), "
                  "and the largest relative change of B and G.", "",
                  markdown.table(cap_check_rows(cap_checks, paths),
                                 ["case", "lower cap", "full cap", "stages", "run folders",
                                  "steps per stage (full)", "steps per stage (lower)",
                                  "largest ΔΦ (abs.)", "largest Δz (abs.)", "largest ΔB/B (abs.)",
                                  "largest ΔG/G (abs.)"]), ""]
    lines += ["## Figures", ""]
    for name, keys, log_y, caption in FIGURES:
        curves(keys, paths, name, folder, log_y)
        lines += [f"![{caption}](figures/{name})", "", caption + ".", ""]
    name = force_pdfs(paths, folder)
    if name:
        lines += [f"![p(N)](figures/{name})", "", "p(N), the pdf of the normal forces of all "
                  "pairs in units of ⟨N⟩ (cd-forces), mean over seeds at the first stage, the "
                  "first-loading stage nearest P* = 1 and the highest P*, per case.", ""]
    for case, seeds in sorted(paths.items()):
        lines += [f"## {case}", ""]
        for columns in (COLUMNS, STRUCTURE_COLUMNS):
            lines += [markdown.table(stage_table(seeds, columns),
                                     ["stage", "P*", "branch", "seeds"]
                                     + [label for _, label, _ in columns]), ""]
    return "\n".join(lines) + "\n"


def read_cap_checks(folder):
    """Every record of scripts/cap_check.py's record files in `folder` (none without it)."""
    out = []
    for name in sorted(glob.glob(os.path.join(folder or "", "*.json"))) if folder else []:
        with open(name) as fh:
            out += json.load(fh)
    return out


def read_networks(path):
    """The force-network figure's record (scripts/networks.py), None without one."""
    if not path or not os.path.exists(path):
        return None
    with open(path) as fh:
        return json.load(fh)


def main(argv):
    ap = argparse.ArgumentParser(prog="report.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--paths", required=True, help="the folder of the path records")
    ap.add_argument("--to", required=True, help="the folder of report.md and figures/")
    ap.add_argument("--moduli", help="the folder of the moduli records")
    ap.add_argument("--samples", help="the folder of the samples' records (the reference)")
    ap.add_argument("--networks", help="the force-network figure's record")
    ap.add_argument("--cap-check", help="the folder of scripts/cap_check.py's records")
    a = ap.parse_args(argv)

    def run():
        paths = with_moduli(read_paths(a.paths), read_paths(a.moduli))
        refs = references(read_paths(a.samples))
        os.makedirs(a.to, exist_ok=True)
        markdown.write_generated(os.path.join(a.to, "report.md"),
                                 report(paths, a.to, refs, read_networks(a.networks),
                                        read_cap_checks(a.cap_check)),
                                 f"{sum(len(s) for s in paths.values())} path(s) of "
                                 f"{len(paths)} case(s)")
    main_guard(run, "report.py")


if __name__ == "__main__":
    main(sys.argv[1:])
