"""Synthetic trade_m1 records of the speed-accuracy study, shared by its report and preset tests."""


def rec(label, seed, phi, wall, n=1400, phi_I=0.13, z=3.0):
    return dict(case=f"trade_m1_phi{phi_I}_{label}_N{n}", seed=seed, phi=phi, z=z,
                z_zero=0.1, x_k=[0, 0.1, 0.3, 0.4, 0.2], h=100, N=n, wall_s=wall,
                steps=wall * 1e3 * 1400 / n,    # the cost in disk-steps follows the wall time
                equilibrated=True, error=None)


def study():
    rs = [rec("reference", s, p, 100.0) for s, p in ((1, 0.70), (2, 0.72), (3, 0.71))]
    rs += [rec("dt_divisor50", s, p, 50.0) for s, p in ((1, 0.705), (2, 0.715), (3, 0.71))]
    rs += [rec("kappa10000", s, p, 30.0) for s, p in ((1, 0.75), (2, 0.76), (3, 0.74))]
    rs += [rec("n400", s, p, 20.0, n=400) for s, p in ((1, 0.69), (2, 0.73), (3, 0.71))]
    rs += [rec("kappa1e+06", s, p, 80.0, n=400) for s, p in ((1, 0.70), (2, 0.72), (3, 0.72))]
    return rs
