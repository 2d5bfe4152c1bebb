"""I(k) averaged over samples before the fit (the paper fits the average of 4 samples of 1400
disks and 2 of 5600), with the weights cd-structure's fit needs.

cd-structure bins every state from 2 pi / L of its own cell, so samples of different N have
different bins: each curve is interpolated (log I against log k) onto the bins of the first
one, over the k range all cover, and averaged with weight 1 per sample. Two errors come out:
``I_err``, the standard error across samples (noisy with 4 to 6 samples: two close values give
a tiny error, and then an absurd weight), and ``I_err_modes``, the speckle error of the average
from the mode counts, sqrt(sum_s err_s^2) / n with err_s the relative speckle error of sample s
at that k times I_s, which cd-structure --fit-input uses as the weights when the column is there.
The disks' self term ``I_self`` (the background shape of ``--fit-background self``), when every
sample has it, is averaged in the same way.

>>> from cohesive_disk.scattering_average import average_spectra, write_fit_input
>>> avg = average_spectra([json.load(open(p)) for p in structure_jsons])
>>> write_fit_input("avg.csv", avg)   # then: cd-structure --fit-input avg.csv --phi PHI
"""

import numpy as np


def average_spectra(results):
    """results: cd-structure JSON outputs (k, I, I_err_modes or I_err, phi, optionally
    I_self).  Returns dict(k, I, I_err, I_err_modes, n_samples, phi[, I_self])."""
    if not results:
        raise ValueError("average_spectra: no results")
    curves, selves = [], []
    with_self = all(r.get("I_self") is not None for r in results)
    for r in results:
        k, i = np.asarray(r["k"], float), np.asarray(r["I"], float)
        err = np.asarray(r.get("I_err_modes") or r["I_err"], float)
        keep = i > 0
        curves.append((k[keep], i[keep], err[keep] / i[keep], float(r["phi"])))
        if with_self:
            selves.append(np.asarray(r["I_self"], float)[keep])
    lo = max(c[0].min() for c in curves)
    hi = min(c[0].max() for c in curves)
    k0 = curves[0][0]
    k = k0[(k0 >= lo) & (k0 <= hi)]
    log_k = np.log(k)
    values = np.array([np.exp(np.interp(log_k, np.log(c[0]), np.log(c[1]))) for c in curves])
    relative = np.array([np.interp(log_k, np.log(c[0]), c[2]) for c in curves])
    n = len(curves)
    mean = values.mean(axis=0)
    spread = values.std(axis=0, ddof=1) / np.sqrt(n) if n > 1 else relative[0] * values[0]
    speckle = np.sqrt(np.sum((relative * values) ** 2, axis=0)) / n
    out = dict(k=k, I=mean, I_err=spread, I_err_modes=speckle, n_samples=n,
               phi=float(np.mean([c[3] for c in curves])))
    if with_self:
        out["I_self"] = np.mean([np.exp(np.interp(log_k, np.log(c[0]), np.log(np.maximum(s, 1e-300))))
                                 for c, s in zip(curves, selves)], axis=0)
    return out


def write_fit_input(path, average):
    """The CSV cd-structure --fit-input reads: k, I, I_err, I_err_modes (and I_self)."""
    columns = ["k", "I", "I_err", "I_err_modes"] + (["I_self"] if "I_self" in average else [])
    with open(path, "w") as fh:
        fh.write(",".join(columns) + "\n")
        for row in zip(*(average[c] for c in columns)):
            fh.write(",".join(f"{v:.12g}" for v in row) + "\n")
