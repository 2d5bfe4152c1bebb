"""Measuring a written state into one record: its force balance summed from the dumped pair
forces, then the post-processors cd-forces, cd-rigidity and cd-structure (found on PATH; build/env.sh
puts them there), their outputs flattened into one dict.

A program that is missing or killed is an environment failure (raised, see
cohesive_disk.environment); a program that refuses the state (non-zero exit) is a finding of
the state: its message goes into the dict's "analysis_errors" and its fields are None.
"""
import json
import os

import numpy as np

from .dump import read_state
from .environment import from_os_error
from .lammps_run import run_command

# the fields of cd-forces' JSON kept in a record
FORCE_FIELDS = ("phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "rumpf_ratio", "z_star",
                "rattler_fraction", "N_plus_mean", "N_minus_mean", "N_plus_rms", "N_minus_rms")


def rigidity_model(mu, rolling):
    """cd-rigidity's --model for a law with friction coefficient `mu` and rolling resistance
    `rolling` (mu_r / a): rolling, frictionless or friction."""
    return "rolling" if rolling > 0 else ("frictionless" if mu == 0 else "friction")


def run_program_json(command, json_path):
    """Run a cd-* program `command` with --json `json_path` and return the parsed file;
    RuntimeError naming the program when it refuses (non-zero exit)."""
    returncode, _, stderr = run_command(list(command) + ["--json", json_path])
    if returncode != 0:
        raise RuntimeError(f"{os.path.basename(command[0])} failed: {stderr.strip()[-300:]}")
    try:
        with open(json_path) as fh:
            return json.load(fh)
    except OSError as e:
        raise from_os_error(e, f"reading {json_path}") from None


def force_unit(state, cohesive=True, kappa=None):
    """F1 = max(F0, P a) of the equilibrium criterion (a = 1): from the state's description;
    for a state without one, F0 = 1 with cohesion, else P = 1e-5 K_N (the examples' pressures)."""
    d = state.description
    if d is None:
        return 1.0 if cohesive else 1e-5 * kappa
    return max(d["coefficients"]["f0"], (d.get("pressure") or 0.0) * d.get("a", 1.0))


def post_processor_commands(prefix, model, coefficients=None):
    """{name: command} of cd-forces, cd-rigidity and cd-structure on the state PREFIX;
    coefficients ({"kn", "f0", "d0"}) are given to them only for a state without description."""
    a, k = prefix + ".atoms", prefix + ".contacts"
    c = coefficients
    return {
        "forces": ["cd-forces", "--atoms", a, "--contacts", k]
        + ([] if c is None else ["--f0", f"{c['f0']:g}"]),
        "rigidity": ["cd-rigidity", "--atoms", a, "--contacts", k, "--model", model]
        + ([] if c is None else ["--kn", str(c["kn"]), "--f0", f"{c['f0']:g}",
                                 "--d0", f"{c['d0']:g}"]),
        "structure": ["cd-structure", "--atoms", a, "--contacts", k],
    }


def measure_state(prefix, model, coefficients=None, cohesive=True, kappa=None):
    """One dict of the measurements of the state PREFIX (.atoms/.contacts[/.json]):
    max_pair_force_balance (the largest net force on a disk summed from the pair forces, in
    units of F1), cd-forces' FORCE_FIELDS, h, k and rigidity_identity_holds (cd-rigidity with
    `model`, see rigidity_model), dF, xi, fit_converged, xi_resolved and Rw (cd-structure; Rw
    None when the holes percolate), and analysis_errors when a program refused the state.
    coefficients: for a state written without its description, {"kn", "f0", "d0"} for the
    programs; cohesive and kappa then give F1.  Each program's JSON is kept as
    PREFIX_<name>.json."""
    state = read_state(prefix)
    net = state.net_forces()
    unit = force_unit(state, cohesive, kappa)
    out = {"max_pair_force_balance": float(np.linalg.norm(net, axis=1).max() / unit)}
    described = state.description is not None
    results, failures = {}, []
    for name, cmd in post_processor_commands(prefix, model,
                                             None if described else coefficients).items():
        try:
            results[name] = run_program_json(cmd, f"{prefix}_{name}.json")
        except RuntimeError as e:
            results[name] = {}
            failures.append(f"{name}: {e}")
    forces, rigidity, structure = results["forces"], results["rigidity"], results["structure"]
    if failures:
        out["analysis_errors"] = failures
    out.update({k: forces.get(k) for k in FORCE_FIELDS})
    out.update(h=rigidity.get("h"), k=rigidity.get("k"),
               rigidity_identity_holds=rigidity.get("identity_holds"))
    fit = structure.get("fit") or {}
    holes = structure.get("holes") or {}
    # a cut-off length is resolved only if the fitted k range reaches below 1/xi
    ks = [k for k in structure.get("k") or [] if k >= (fit.get("k_min") or 0.0)]
    out["xi_resolved"] = bool(fit.get("xi") and ks and fit["xi"] * min(ks) < 1.0)
    out.update(dF=fit.get("dF"), xi=fit.get("xi"), fit_converged=fit.get("converged"),
               Rw=None if holes.get("percolating", True) else holes.get("Rw"))
    return out
