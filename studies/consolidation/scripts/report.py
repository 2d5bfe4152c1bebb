"""The consolidation study's report.md and figures/ from its path records alone
(records/paths/<case>/s<seed>.json, scripts/path.py).

    report.py --paths DIR --to FOLDER

Per case: the stages of the path with the mean and seed-to-seed spread of every column; the
cost per curve; the first claims of issue 31 that the records can decide, each with its
criterion and value; Phi and e against log P* per branch (figures/phi_e_<case>.png)."""
import argparse
import glob
import os
import sys

from cohesive_disk import markdown
from cohesive_disk.record_store import main_guard, read_records
from cohesive_disk.stats import summarize

GENERATOR = "studies/consolidation/scripts/report.py"
COLUMNS = [("phi", "Φ", 4), ("e", "e", 4), ("z", "z", 3), ("sxy_over_p", "σxy/P", 3),
           ("lx_over_ly", "Lx/Ly", 3), ("changed", "contacts changed", 3),
           ("nonaffine_rms", "non-affine rms (a)", 4), ("steps", "steps", 0),
           ("wall_s", "wall (s)", 1)]


def read_paths(folder):
    """{case: {seed: [stage records]}} of every record file under `folder`."""
    out = {}
    for path in sorted(glob.glob(os.path.join(folder, "*", "s*.json"))):
        records = read_records(path)
        out.setdefault(records[0]["case"], {})[records[0]["seed"]] = records
    return out


def value(r, key):
    if key == "changed":
        return (r.get("contacts") or {}).get("changed_fraction")
    return r.get(key)


def stage_table(seeds):
    """The rows of one case's stage table: stage, P*, branch, then mean ± sd per column."""
    n = max(len(rs) for rs in seeds.values())
    rows = []
    for k in range(n):
        at = [rs[k] for rs in seeds.values() if len(rs) > k and rs[k].get("stage")]
        if not at:
            continue
        rows.append([k + 1, f"{at[0]['pstar']:g}", at[0]["branch"], len(at)]
                    + [markdown.mean_std_cell([value(r, key) for r in at], digits)
                       for key, _, digits in COLUMNS])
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


def irreversibility_rows(paths):
    """Claim "unloading gives back little of the compaction": per case, Phi at the end of the
    first unloading (back at the first P*) minus Phi at the start, against the compaction of
    the first loading (the same P* reached again); the claim holds where the ratio of the
    recovered Phi to the compaction is below 0.1."""
    rows = []
    for case, seeds in sorted(paths.items()):
        kept, gained = [], []
        for rs in seeds.values():
            branch = [r.get("branch") for r in rs]
            if "unload" not in branch:
                continue
            first_unload = branch.index("unload")
            top = rs[first_unload - 1]
            back = next((r for r in rs[first_unload:] if r["pstar"] == rs[0]["pstar"]), None)
            if back is None or rs[0].get("phi") is None:
                continue
            gained.append(top["phi"] - rs[0]["phi"])
            kept.append(back["phi"] - rs[0]["phi"])
        if not gained:
            continue
        g, k = summarize(gained), summarize(kept)
        recovered = (g.mean - k.mean) / g.mean if g.mean else None
        verdict = "—" if recovered is None else ("holds" if recovered < 0.1 else "contradicted")
        rows.append([case, len(gained), markdown.mean_std_cell(gained, 4),
                     markdown.mean_std_cell(kept, 4),
                     "—" if recovered is None else f"{recovered:.3f}", verdict])
    return rows


def figure(case, seeds, folder):
    """Phi and e against log P*, one line per branch, seeds as error bars."""
    from cohesive_disk.plot import pyplot
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    rows = stage_table(seeds)
    for ax, key in zip(axes, ("phi", "e")):
        for branch, style in (("load", "o-"), ("unload", "s--"), ("reload", "^:")):
            pts = []
            n = max(len(rs) for rs in seeds.values())
            for k in range(n):
                at = [rs[k] for rs in seeds.values() if len(rs) > k and rs[k].get("stage")
                      and rs[k]["branch"] == branch]
                s = summarize([r.get(key) for r in at])
                if s.n:
                    pts.append((at[0]["pstar"], s.mean, s.std or 0.0))
            if pts:
                x, y, err = zip(*pts)
                ax.errorbar(x, y, yerr=err, fmt=style, ms=3, label=branch)
        ax.set_xscale("log")
        ax.set_xlabel("P*")
        ax.set_ylabel({"phi": "Φ", "e": "e = 1/Φ − 1"}[key])
        ax.legend(fontsize=7)
    fig.suptitle(f"{case}: {len(seeds)} seed(s), {len(rows)} stages", fontsize=9)
    fig.tight_layout()
    name = f"phi_e_{case}.png"
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    fig.savefig(os.path.join(folder, "figures", name), dpi=110)
    plt.close(fig)
    return name


def report(paths, folder):
    lines = [f"<!-- generated by {GENERATOR}: do not edit -->",
             "# Consolidation of the loose packings under stepwise isotropic load (issue 31)", "",
             f"Generated by `{GENERATOR}` from the path records (`records/paths/`); README.md "
             "gives the protocol, the numerical choices and the measured cost.  Cells are "
             "mean ± seed-to-seed standard deviation; (1) marks a single seed.", ""]
    if not paths:
        lines += ["No path record yet: the campaign has not been run (`snakemake --cores 2` "
                  "in this folder runs it; README.md).", ""]
        return "\n".join(lines) + "\n"
    lines += ["## Cost per curve", "",
              markdown.table(cost_rows(paths), ["case", "seeds", "stages", "steps per curve",
                                                "wall s per curve"]), ""]
    irr = irreversibility_rows(paths)
    lines += ["## Claims checked", "",
              "Irreversibility (criterion: less than 10 % of the first loading's compaction "
              "is recovered on unloading back to the first P*):", "",
              markdown.table(irr, ["case", "seeds", "ΔΦ loading", "ΔΦ kept after unloading",
                                   "recovered fraction", "verdict"]) if irr else
              "no path with an unloading branch yet.", "",
              "Not decided by this report yet (they need the campaign's records and their "
              "analyses: README.md, \"What is left\"): the regimes of Φ(P*), the A–B distance, "
              "the fit of e against log10 P*, Φ at the highest P* against cohesionless method 1, "
              "the moduli ratio, ξ against P*.", ""]
    for case, seeds in sorted(paths.items()):
        name = figure(case, seeds, folder)
        lines += [f"## {case}", "", f"![Φ and e against P*](figures/{name})", "",
                  markdown.table(stage_table(seeds), ["stage", "P*", "branch", "seeds"]
                                 + [label for _, label, _ in COLUMNS]), ""]
    return "\n".join(lines) + "\n"


def main(argv):
    ap = argparse.ArgumentParser(prog="report.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--paths", required=True, help="the folder of the path records")
    ap.add_argument("--to", required=True, help="the folder of report.md and figures/")
    a = ap.parse_args(argv)

    def run():
        paths = read_paths(a.paths)
        os.makedirs(a.to, exist_ok=True)
        markdown.write_generated(os.path.join(a.to, "report.md"), report(paths, a.to),
                                 f"{sum(len(s) for s in paths.values())} path(s) of "
                                 f"{len(paths)} case(s)")
    main_guard(run, "report.py")


if __name__ == "__main__":
    main(sys.argv[1:])
