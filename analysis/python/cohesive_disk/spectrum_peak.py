"""The bump of I(k) at the scale of the aggregates: the paper notes a maximum of I(k) at
2 pi / k ~ 10 a, not in the fitted eq. (sk-exp), which it relates to the packing of
aggregates.  It is located here as the largest I over the bins k <= k_max (default pi / a,
wavelengths of at least two diameters: below the disk scale, whose contact peak near
2 pi / a and its flank are left out).

A maximum in the first bin is no bump (I then decreases from the smallest k of the cell);
``excess_sigma`` says how far the maximum stands above that first bin in units of their
combined errors, since the bins at small k hold few modes (speckle errors of tens of percent).

>>> from cohesive_disk.spectrum_peak import spectrum_peak
>>> peak = spectrum_peak(avg["k"], avg["I"], avg["I_err_modes"])
"""
import numpy as np


def spectrum_peak(k, intensity, err, k_max=np.pi):
    """dict(k, wavelength = 2 pi / k, I, I_err, interior, excess_sigma, ratio_to_first) of the
    maximum of I over k <= k_max; None when no bin is there."""
    k, i, e = (np.asarray(v, float) for v in (k, intensity, err))
    sel = np.flatnonzero((k <= k_max) & (i > 0))
    if sel.size == 0:
        return None
    top = sel[np.argmax(i[sel])]
    first = sel[0]
    combined = np.hypot(e[top], e[first])
    return dict(k=float(k[top]), wavelength=float(2 * np.pi / k[top]), I=float(i[top]),
                I_err=float(e[top]), interior=bool(top != first),
                excess_sigma=float((i[top] - i[first]) / combined) if combined > 0 else 0.0,
                ratio_to_first=float(i[top] / i[first]))
