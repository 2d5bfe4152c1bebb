"""Measurement of a written state: its force balance summed from the pair forces, then the
post-processors cd-forces, cd-rigidity and cd-structure; the fields of a record they give."""
import json
import os

import numpy as np

from .. import read_state
from .processes import CHILDREN

# the criterion's force tolerance, checked again on the written state from its pair forces
FORCE_TOLERANCE = 1e-4


def run_json(cmd):
    """Run a post-processor command `cmd` (with --json FILE) and return the parsed FILE;
    RuntimeError naming the program when it fails."""
    returncode, _, stderr = CHILDREN.run(cmd)
    if returncode != 0:
        raise RuntimeError(f"{os.path.basename(cmd[0])} failed: {stderr.strip()[-300:]}")
    with open(cmd[cmd.index("--json") + 1]) as fh:
        return json.load(fh)


def analyse(c, prefix, described):
    """Forces, rigidity and structure of the state ${prefix}.atoms/.contacts: three dicts (empty
    when that program failed) and the list of failures.  described: the state has its
    description ${prefix}.json, whose coefficients the programs read; else (a state written
    before descriptions existed) they are given from the case c."""
    a, k = prefix + ".atoms", prefix + ".contacts"
    model = "rolling" if c["rolling"] > 0 else ("frictionless" if c["mu"] == 0 else "friction")
    f0 = "1" if c["cohesive"] else "0"
    commands = {
        "forces": ["cd-forces", "--atoms", a, "--contacts", k]
        + ([] if described else ["--f0", f0]),
        # d0 only sets the stiffness of distant pairs (none without cohesion)
        "rigidity": ["cd-rigidity", "--atoms", a, "--contacts", k, "--model", model]
        + ([] if described else ["--kn", str(c["kappa"]), "--f0", f0, "--d0", "1e-3"]),
        "structure": ["cd-structure", "--atoms", a, "--contacts", k],
    }
    results, failures = {}, []
    for name, cmd in commands.items():
        try:
            results[name] = run_json(cmd + ["--json", f"{prefix}_{name}.json"])
        except Exception as e:  # noqa: BLE001 (recorded, not fatal)
            results[name] = {}
            failures.append(f"{name}: {e}")
    return results["forces"], results["rigidity"], results["structure"], failures


def force_unit(state, r):
    """F1 = max(F0, P a) of the criterion (a = 1): from the state's description, else from
    the case of record r (F0 = 1 with cohesion, else P = 1e-5 K_N)."""
    d = state.description
    if d is None:
        return 1.0 if r["cohesive"] else 1e-5 * r["kappa"]
    return max(d["coefficients"]["f0"], (d.get("pressure") or 0.0) * d.get("a", 1.0))


def measure_state(r, prefix):
    """The measurements of record r from its written state ${prefix}.atoms/.contacts: the
    force balance summed from the pair forces (r["equilibrated"] can only be withdrawn here),
    then cd-forces, cd-rigidity and cd-structure.  r carries the case parameters (cohesive,
    rolling, mu, kappa)."""
    # independent of the criterion's per-atom forces: the net force on every disk
    # summed from the dumped pair forces, in units of F1 = max(F0, P a)
    state = read_state(prefix)
    net = state.net_forces()
    r["max_pair_force_balance"] = float(np.linalg.norm(net, axis=1).max() / force_unit(state, r))
    r["equilibrated"] = bool(r["equilibrated"] and r["max_pair_force_balance"]
                             < (r.get("tolerance") or FORCE_TOLERANCE))
    forces, rigidity, structure, failures = analyse(r, prefix, state.description is not None)
    r.pop("analysis_errors", None)
    if failures:
        r["analysis_errors"] = failures
    r.update({k: forces.get(k) for k in ("phi", "z", "z_plus", "z_minus", "z_zero",
                                         "x_k", "rumpf_ratio", "z_star",
                                         "rattler_fraction", "N_plus_mean",
                                         "N_minus_mean", "N_plus_rms",
                                         "N_minus_rms")})
    r.update(h=rigidity.get("h"), k=rigidity.get("k"),
             rigidity_identity_holds=rigidity.get("identity_holds"))
    fit = structure.get("fit") or {}
    holes = structure.get("holes") or {}
    # a cut-off length is resolved only if the fitted k range reaches below 1/xi
    ks = [k for k in structure.get("k") or [] if k >= (fit.get("k_min") or 0.0)]
    r["xi_resolved"] = bool(fit.get("xi") and ks and fit["xi"] * min(ks) < 1.0)
    r.update(dF=fit.get("dF"), xi=fit.get("xi"), fit_converged=fit.get("converged"),
             Rw=None if holes.get("percolating", True) else holes.get("Rw"))
    if failures and not forces:
        r["equilibrated"] = False  # not measured


def reanalyse(records, folders, only_missing):
    """Measure again the written state of the latest record of every sample and stage (after a
    change of the post-processors or of the measurements), without running LAMMPS.  A state
    is used only if its timestep is the record's last step (a later run of the sample has not
    overwritten it).  only_missing: only records without max_pair_force_balance/xi_resolved.
    records: a records.Records; folders: a folders.RunFolders."""
    latest = {}
    for r in records.load():
        latest[(r["case"], r["seed"], r["stage"])] = r
    updated, skipped = [], 0
    for (case_name, seed, stage), r in sorted(latest.items(), key=lambda kv: str(kv[0])):
        if only_missing and "xi_resolved" in r and "max_pair_force_balance" in r:
            continue
        prefix = folders.state_prefix(case_name, seed, stage)
        if not os.path.exists(prefix + ".contacts") or read_state(prefix).timestep != r.get("steps"):
            skipped += 1
            continue
        r = dict(r)
        measure_state(r, prefix)
        updated.append(r)
        print(f"  {case_name}/s{seed} {stage}: eq={r['equilibrated']} "
              f"balance={r['max_pair_force_balance']:.3g}", flush=True)
    records.replace(updated)
    print(f"{len(updated)} records measured again, {skipped} without their state")
