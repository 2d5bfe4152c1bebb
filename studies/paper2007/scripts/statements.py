"""The paper's statements of sections III-V that the records can measure, each checked: the
statement, our value (from the records, never typed in), the criterion and a verdict.

Verdicts: "agrees", "contradicts", or "not measured" (no equilibrated records of the kind the
statement needs).  Every check uses equilibrated records only; method 1 at the paper's
kappa = 1e5 where such records exist, else kappa = 1e4 (the check says which).
"""
import numpy as np

from cohesive_disk.stats import summarize

from cases import v0_scan_records

AGREES, CONTRADICTS, NOT_MEASURED = "agrees", "contradicts", "not measured"


def _eq(records, **where):
    """Equilibrated records whose fields equal `where` (a callable value is a predicate)."""
    out = []
    for r in records:
        if not r.get("equilibrated"):
            continue
        if all(v(r.get(k)) if callable(v) else r.get(k) == v for k, v in where.items()):
            out.append(r)
    return out


def _mean(rs, field):
    return summarize([r.get(field) for r in rs]).mean


def _method1(records, **where):
    """Uncapped method-1 records of the main tables (not the undamped or capped variants)."""
    return _eq(records, method=1, undamped=lambda u: not u, erate=lambda e: not e, **where)


def _sem(values):
    """Standard error of the mean (0 for one value: no spread to allow for)."""
    return summarize(values).sem or 0.0


def _values_by(rs, key, field):
    """{value of key: [values of field]} over the records rs."""
    out = {}
    for r in rs:
        out.setdefault(r[key], []).append(r[field])
    return out


def _conclude(checks, parts, criterion, missing):
    """The (verdict, value, criterion) of a statement from its per-group checks: not measured
    (with the reason `missing`) when there are none, else agrees when all of them hold."""
    if not checks:
        return NOT_MEASURED, missing, None
    return (AGREES if all(checks) else CONTRADICTS), "; ".join(parts), criterion


def _paper_kappa(rs):
    """The records at the paper's kappa (1e5) if there are any, else all; and that kappa.
    (Method 1 and series A: the paper's kappa is 1e5.)"""
    at_paper = [r for r in rs if r["kappa"] == 1e5]
    chosen = at_paper or rs
    return chosen, (chosen[0]["kappa"] if chosen else None)


def _friction_label(mu, rolling):
    return f"μ = {mu:g}{', RR' if rolling else ''}"


def cohesion_effect(records):
    """III.A: 'the introduction of cohesion reduces the solid fraction at equilibrium, but this
    is a limited effect (less than 10% density reduction)'."""
    coh, kappa = _paper_kappa(_method1(records, cohesive=True))
    rows = []
    for key in sorted({(r["phi_I"], r["mu"], r["rolling"]) for r in coh}):
        phi_c = _mean([r for r in coh if (r["phi_I"], r["mu"], r["rolling"]) == key], "phi")
        # cohesionless Phi at P/K_N = 1e-5 does not depend on kappa in reduced units: any kappa
        nocoh = _method1(records, cohesive=False, phi_I=key[0], mu=key[1], rolling=key[2])
        phi_n = _mean(nocoh, "phi")
        if phi_c is not None and phi_n is not None:
            rows.append((1.0 - phi_c / phi_n, key))
    if not rows:
        return NOT_MEASURED, "no pair of cohesive and cohesionless method-1 records", None
    worst, (phi_i, mu, rolling) = max(rows)
    mildest = min(rows)[0]
    value = (f"reduction {100 * mildest:.0f}–{100 * worst:.0f} % over {len(rows)} combinations "
             f"(κ = {kappa:.0e}); largest at Φ_I = {phi_i:g}, {_friction_label(mu, rolling)}")
    return (AGREES if worst < 0.10 else CONTRADICTS), value, "largest reduction < 10 %"


def initial_density_trend(records):
    """III.A/III.C: compaction 'results in denser samples when the lower density of the initial
    state allows the compaction process to accelerate more'."""
    coh, kappa = _paper_kappa(_method1(records, cohesive=True))
    signs, parts = [], []
    for mu, rolling in sorted({(r["mu"], r["rolling"]) for r in coh}):
        by_phi = _values_by([r for r in coh if (r["mu"], r["rolling"]) == (mu, rolling)],
                            "phi_I", "phi")
        if len(by_phi) < 2:
            continue
        phis = sorted(by_phi)
        lo, hi = np.mean(by_phi[phis[0]]), np.mean(by_phi[phis[-1]])
        signs.append(lo > hi)
        parts.append(f"{_friction_label(mu, rolling)}: Φ = {lo:.3f} (Φ_I = {phis[0]:g}) → "
                     f"{hi:.3f} (Φ_I = {phis[-1]:g})")
    return _conclude(signs, [f"κ = {kappa:.0e}" if kappa else ""] + parts,
                     "Φ lower at the highest Φ_I",
                     "fewer than two Φ_I per friction")


def uncapped_rate(records):
    """III.C: 'Without any limitation, we obtained a maximum value eps_dot ~ 0.15 T0^-1'
    (Phi_I = 0.13, kappa = 1e5)."""
    rs, kappa = _paper_kappa(_method1(records, cohesive=True, phi_I=0.13))
    rs = [r for r in rs if r.get("peak_rate_area") is not None]
    if not rs:
        return NOT_MEASURED, "no method-1 records at Φ_I = 0.13 with their peak rates", None
    axis, area = _mean(rs, "peak_rate_axis"), _mean(rs, "peak_rate_area")
    close = abs(area / 0.15 - 1.0) < 0.2
    value = (f"peak −Ȧ/A = {area:.3f} T0⁻¹, peak per-axis ε̇ = {axis:.3f} T0⁻¹ (κ = {kappa:.0e}, "
             f"{len(rs)} samples)")
    return ((AGREES if close else CONTRADICTS), value,
            "the areal rate (the adopted reading) within 20 % of 0.15; the per-axis rate "
            "would contradict it")


def cap_effect(records):
    """III.C: caps of 0.05 and 0.015 T0^-1 gave 'a relative decrease in density of about 10%
    compared to the original procedure', 0.10 'a final state close to the original one'."""
    capped = _eq(records, method=1, phi_I=0.13, erate=lambda e: bool(e))
    if not capped:
        return NOT_MEASURED, "no capped method-1 records", None
    parts, lows = [], []
    for (cap, mu, rolling, kappa) in sorted({(r["erate"], r["mu"], r["rolling"], r["kappa"])
                                             for r in capped}, reverse=True):
        base = _method1(records, cohesive=True, phi_I=0.13, mu=mu, rolling=rolling, kappa=kappa)
        phi_b = _mean(base, "phi")
        phi_c = _mean([r for r in capped if (r["erate"], r["mu"], r["rolling"], r["kappa"]) ==
                       (cap, mu, rolling, kappa)], "phi")
        if phi_b is None or phi_c is None:
            continue
        change = phi_c / phi_b - 1.0
        parts.append(f"cap {cap:g}, {_friction_label(mu, rolling)}: {100 * change:+.1f} %")
        if cap <= 0.05 + 1e-12:
            lows.append(change)
    if not lows:
        return NOT_MEASURED, "; ".join(parts) or "no uncapped counterpart", None
    verdict = AGREES if all(-0.15 <= c <= -0.05 for c in lows) else CONTRADICTS
    return (verdict, "areal caps (cap area): " + "; ".join(parts),
            "caps ≤ 0.05 lower Φ by 5–15 % (\"about 10 %\")")


def method_coordination(records):
    """III.C: under P* = 0.01, z of methods 1 and 2 are similar although Phi differs much."""
    m2, _ = _paper_kappa(_eq(records, method=2, series="A", pstar=0.01))
    if not m2:
        return NOT_MEASURED, "no series-A records at P* = 0.01", None
    parts, ok = [], []
    for rolling in sorted({r["rolling"] for r in m2}):
        a = [r for r in m2 if r["rolling"] == rolling]
        m1, kappa = _paper_kappa(_method1(records, cohesive=True, phi_I=0.36, mu=0.5,
                                          rolling=rolling))
        if not m1:
            continue
        z1, z2, p1, p2 = _mean(m1, "z"), _mean(a, "z"), _mean(m1, "phi"), _mean(a, "phi")
        ok.append(abs(z1 - z2) / z1 < 0.05 and abs(p1 - p2) / p1 > 0.10)
        parts.append(f"{_friction_label(0.5, rolling)}: method 1 z = {z1:.2f} (Φ = {p1:.3f}), "
                     f"series A z = {z2:.2f} (Φ = {p2:.3f})")
    return _conclude(ok, parts, "|Δz|/z < 5 % while |ΔΦ|/Φ > 10 %",
                     "no method-1 counterpart (Φ_I = 0.36, μ = 0.5)")


def method2_looser(records):
    """III.B: under P* = 0.01 'the final solid fraction ... is considerably lower than the one
    obtained with method 1', and at P* = 0 it is 'close to Phi_I'."""
    m2, _ = _paper_kappa(_eq(records, method=2, series="A"))
    parts, ok = [], []
    for rolling in sorted({r["rolling"] for r in m2}):
        a0 = [r for r in m2 if r["rolling"] == rolling and r["pstar"] == 0.0]
        a1 = [r for r in m2 if r["rolling"] == rolling and r["pstar"] == 0.01]
        m1, _ = _paper_kappa(_method1(records, cohesive=True, phi_I=0.36, mu=0.5,
                                      rolling=rolling))
        label = _friction_label(0.5, rolling)
        if a0:
            p0 = _mean(a0, "phi")
            ok.append(abs(p0 / a0[0]["phi_I"] - 1.0) < 0.05)
            parts.append(f"{label}: P* = 0 Φ = {p0:.3f} (Φ_I = {a0[0]['phi_I']:g})")
        if a1 and m1:
            p1, pm = _mean(a1, "phi"), _mean(m1, "phi")
            ok.append(p1 < 0.9 * pm)
            parts.append(f"{label}: P* = 0.01 Φ = {p1:.3f} against method 1's {pm:.3f}")
    return _conclude(ok, parts, "P* = 0: Φ within 5 % of Φ_I; P* = 0.01: Φ at least 10 % "
                     "below method 1's from the same Φ_I", "no series-A records")


def zero_force_fraction(records):
    """IV: in series A at P* = 0 a finite proportion of contacts carries vanishing forces; it
    'is smaller ... with RR, and drops as P* reaches 0.01' (without and with RR)."""
    a, _ = _paper_kappa(_eq(records, method=2, series="A"))
    frac = {}
    for r in a:
        if r.get("z_zero") is not None and r.get("z"):
            frac.setdefault((bool(r["rolling"]), r["pstar"]), []).append(r["z_zero"] / r["z"])
    mean = {k: float(np.mean(v)) for k, v in frac.items()}
    checks, parts = [], []
    if (False, 0.0) in mean and (True, 0.0) in mean:
        checks.append(mean[(True, 0.0)] < mean[(False, 0.0)])
    for rolling in (False, True):
        if (rolling, 0.0) in mean and (rolling, 0.01) in mean:
            checks.append(mean[(rolling, 0.01)] < mean[(rolling, 0.0)])
            parts.append(f"{'RR' if rolling else 'no RR'}: z0/z = {mean[(rolling, 0.0)]:.3f} "
                         f"(P* = 0) → {mean[(rolling, 0.01)]:.3f} (P* = 0.01)")
    return _conclude(checks, parts, "z0/z (z0: contacts with |N| below the tolerance) lower "
                     "with RR at P* = 0, and lower at P* = 0.01 than at 0 in each RR case",
                     "no series-A records of both RR cases or both pressures")


def coordination_with_v0(records):
    """III.B: z increases with the initial agitation V0 (fig. z-v0)."""
    rs = _eq(v0_scan_records(records), method=2)
    if not rs:
        return NOT_MEASURED, "no V0-scan records", None
    parts, ok = [], []
    for series, kappa, pstar in sorted({(r["series"], r["kappa"], r["pstar"]) for r in rs}):
        by_v0 = _values_by([r for r in rs
                            if (r["series"], r["kappa"], r["pstar"]) == (series, kappa, pstar)],
                           "v0", "z")
        if len(by_v0) < 2:
            continue
        z = [float(np.mean(by_v0[v])) for v in sorted(by_v0)]
        ok.append(all(b >= a for a, b in zip(z, z[1:])))
        parts.append(f"{series} (κ = {kappa:g}), P* = {pstar:g}: z = " + ", ".join(
            f"{zi:.2f} (V0/V* = {v:g})" for zi, v in zip(z, sorted(by_v0))))
    return _conclude(ok, parts, "z non-decreasing in V0", "fewer than two V0 per series")


def frictionless_floppy(records):
    """III.B: the frictionless cohesive aggregate at P* = 0 is 'obviously floppy' (z < 4, floppy
    modes), its rigidification 'too slow to be efficiently followed in our simulations'.  The
    verdict is on the state the paper describes, the paper's dynamics alone at its step cap
    (series B-frictionless-undamped); the settled state is listed beside it."""
    rs = [r for r in records if r.get("pstar") == 0.0 and r.get("z") is not None
          and r.get("series") in ("B-frictionless", "B-frictionless-undamped")]
    if not rs:
        return NOT_MEASURED, "no frictionless record at P* = 0", None
    parts, floppy = [], []
    for r in sorted(rs, key=lambda r: (r["series"], r["N"], r["seed"])):
        k = r.get("k")
        dynamics = "paper's dynamics" if r["series"].endswith("undamped") else "settled"
        if dynamics == "paper's dynamics" or not any(x["series"].endswith("undamped") for x in rs):
            floppy.append(r["z"] < 4.0 and (k or 0) > 0)
        parts.append(f"{dynamics}, N = {r['N']}, seed {r['seed']}: z = {r['z']:.3f}, k = {k}, "
                     f"{'equilibrated' if r.get('equilibrated') else 'not equilibrated'}"
                     f"{' after settling' if r.get('settled') else ''}")
    return (AGREES if all(floppy) else CONTRADICTS), "; ".join(parts), \
        "z < 4 and k > 0 in the state of the paper's dynamics (the settled one if there is none)"


def fractal_dimension_kept(records):
    """V: the fractal dimension is conserved between P* = 0 and P* = 0.01."""
    rs = [r for r in _eq(records, method=2, series=lambda s: s in ("A", "B"))
          if r.get("fit_converged") and r.get("dF") is not None]
    paper = [r for r in rs if r["series"] == "A" and r["kappa"] == 1e5]
    if paper:   # series A at the paper's kappa, series B as it is (kappa_agg 1e2, then 1e4)
        rs = paper + [r for r in rs if r["series"] == "B"]
    parts, ok = [], []
    for series, rolling in sorted({(r["series"], r["rolling"]) for r in rs}):
        d = {p: [r["dF"] for r in rs if (r["series"], r["rolling"], r["pstar"]) ==
                 (series, rolling, p)] for p in (0.0, 0.01)}
        if not d[0.0] or not d[0.01]:
            continue
        d0, d1 = float(np.mean(d[0.0])), float(np.mean(d[0.01]))
        ok.append(abs(d1 - d0) <= max(0.05, 2.0 * np.hypot(_sem(d[0.0]), _sem(d[0.01]))))
        parts.append(f"series {series}, {'RR' if rolling else 'no RR'}: d_F = {d0:.2f} (P* = 0) "
                     f"→ {d1:.2f} (P* = 0.01)")
    return _conclude(ok, parts,
                     "|Δd_F| ≤ max(0.05, twice the combined standard error of the sample means)",
                     "no converged fits at both pressures")


def blob_size(records):
    """Abstract and V: density correlations are fractal 'up to a characteristic correlation
    length xi of the order of ten particle diameters'."""
    rs = [r for r in _eq(records, method=2, series=lambda s: s in ("A", "B"))
          if r.get("fit_converged") and r.get("xi") is not None]
    paper = [r for r in rs if r["series"] == "A" and r["kappa"] == 1e5]
    rs = paper + [r for r in rs if r["series"] == "B"] if paper else rs
    if not rs:
        return NOT_MEASURED, "no converged fits of series A or B", None
    parts, ok = [], []
    for series, rolling, pstar in sorted({(r["series"], r["rolling"], r["pstar"]) for r in rs}):
        xi = [r["xi"] for r in rs if (r["series"], r["rolling"], r["pstar"]) ==
              (series, rolling, pstar)]
        mean = float(np.mean(xi))
        ok.append(3.0 <= mean <= 30.0)
        parts.append(f"series {series}, {'RR' if rolling else 'no RR'}, P* = {pstar:g}: "
                     f"ξ = {mean:.1f} a ({len(xi)} fits)")
    return _conclude(ok, parts,
                     "per-sample ξ (the records' fits) between 3 a and 30 a (\"of the order of ten\")",
                     "no converged fits of series A or B")


CHECKS = [
    ("III.A", "cohesion lowers Φ by less than 10 % (method 1)", cohesion_effect),
    ("III.A, III.C", "a lower Φ_I gives denser cohesive samples (method 1)", initial_density_trend),
    ("III.C", "uncapped, the peak strain rate is ≃ 0.15 T0⁻¹ (Φ_I = 0.13, κ = 1e5)", uncapped_rate),
    ("III.C", "caps 0.05 and 0.015 T0⁻¹ lower Φ by about 10 %, 0.10 hardly", cap_effect),
    ("III.C", "at P* = 0.01, z of methods 1 and 2 are similar despite very different Φ",
     method_coordination),
    ("III.B", "method 2 stays near Φ_I at P* = 0 and ends much looser than method 1 at "
     "P* = 0.01", method2_looser),
    ("IV", "fewer force-free contacts with RR and at P* = 0.01", zero_force_fraction),
    ("III.B", "z rises with V0", coordination_with_v0),
    ("III.B", "the frictionless aggregate at P* = 0 is floppy (z < 4)", frictionless_floppy),
    ("V", "the fractal dimension is kept from P* = 0 to 0.01", fractal_dimension_kept),
    ("abstract, V", "the blob size ξ is of the order of ten particle diameters", blob_size),
]


def check_statements(records):
    """[dict(section, statement, verdict, value, criterion)] for every statement of CHECKS."""
    out = []
    for section, statement, check in CHECKS:
        verdict, value, criterion = check(records)
        out.append(dict(section=section, statement=statement, verdict=verdict, value=value,
                        criterion=criterion or "—"))
    return out


def statements_section(records):
    """The report's section "The paper's statements, checked" (Markdown)."""
    rows = check_statements(records)
    lines = ["| § | the paper says | ours | criterion | verdict |", "|---|---|---|---|---|"]
    def cell(text):
        return str(text).replace("|", "\\|")  # a literal | would end a Markdown cell
    lines += [f"| {r['section']} | {cell(r['statement'])} | {cell(r['value'])} | "
              f"{cell(r['criterion'])} | **{r['verdict']}** |" for r in rows]
    counts = {v: sum(r["verdict"] == v for r in rows) for v in (AGREES, CONTRADICTS,
                                                                NOT_MEASURED)}
    return (f"{counts[AGREES]} agree, {counts[CONTRADICTS]} contradict, "
            f"{counts[NOT_MEASURED]} not measured.\n\n" + "\n".join(lines))
