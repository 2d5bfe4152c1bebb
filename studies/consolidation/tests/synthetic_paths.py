"""Hand-made path records of the study's protocol whose answers are known: Phi flat up to
P* = 0.1 (regime I), rising by SLOPE per decade of P* up to 10 (regime II), flat after
(III); every unloading elastic (Phi falls by ELASTIC per decade of unloading); the moduli
growing as P*^(1/2); xi falling as P*^(-1/4); a seed offset of Phi that vanishes in regime
III.  The report's tests write them as record files (tests/test_report.py)."""
import json
import math

import cases
from path import branches

SLOPE = 0.1
ELASTIC = 1e-4
PHI0 = 0.5
BREAKS = (-1.0, 1.0)      # log10 P* of regime II's ends


def envelope_phi(pstar, offset):
    """The first-loading Phi at pstar for a seed (or a case) of offset `offset` (the memory of
    the initial state, vanishing linearly in log P* up to P* = 10)."""
    x = min(max(math.log10(pstar), BREAKS[0]), BREAKS[1])
    memory = offset * (BREAKS[1] - x) / (BREAKS[1] - BREAKS[0])
    return PHI0 + SLOPE * (x - BREAKS[0]) + memory


def path_records(case, seed, offset, rolling=0.0, path=None):
    """The stage records of one synthetic path (the fields report.py reads)."""
    path = path or cases.protocol_path()
    out, top, phi_top = [], 0.0, None
    for k, (p, branch) in enumerate(zip(path, branches(path))):
        if p >= top:
            top, phi_top = p, envelope_phi(p, offset)
            phi = phi_top
        else:
            phi = phi_top - ELASTIC * math.log10(top / p)
        out.append(dict(case=case, seed=seed, series=case[0], rolling=rolling, N=1400,
                        stage=k + 1, pstar=p, branch=branch, phi=phi, e=1 / phi - 1,
                        z=3.1 + 0.1 * math.log10(p), steps=1000, wall_s=1.0,
                        path_wall_s=37.0, xi=20.0 * p ** -0.25, xi_resolved=True,
                        fit_converged=True, h=100, k=0,
                        contacts=None if k == 0 else {"changed_fraction": 0.05},
                        elastic={"bulk": 1000.0 * p ** 0.5 / 0.1, "shear": 400.0 * p ** 0.5 / 0.1,
                                 "stable": True, "negative_pivots": 0,
                                 "elastic_model": "friction",
                                 "pN": {"N_over_mean": [0.25, 0.75, 1.25, 1.75],
                                        "pdf": [math.exp(-x) for x in (0.25, 0.75, 1.25, 1.75)]}}))
    return out


def write(folder, case, seeds, offsets, rolling=0.0):
    """Write the record files folder/<case>/s<seed>.json of the seeds."""
    (folder / case).mkdir(parents=True, exist_ok=True)
    for seed, offset in zip(seeds, offsets):
        (folder / case / f"s{seed}.json").write_text(
            json.dumps(path_records(case, seed, offset, rolling)))


def write_reference(folder, case, rolling, phis):
    """Sample records of the cohesionless reference (series M1c), one per seed."""
    (folder / case).mkdir(parents=True, exist_ok=True)
    for seed, phi in enumerate(phis, 1):
        (folder / case / f"s{seed}.json").write_text(json.dumps(
            [dict(case=case, seed=seed, series="M1c", rolling=rolling, phi=phi)]))
