"""cohesive_disk.modal_damping: the linearised dynamics of a state against two-disk analytics
(the normal mode is damped at exactly zeta, the tangential-rolling ones not at all), counts of
the undamped directions, and the dense and sparse eigensolvers against each other."""
import numpy as np
import pytest

from analysis_builders import chain, cluster_state, make_state, neighbour_pairs, triangle
from cohesive_disk import PairKind
from cohesive_disk import modal_damping as md

KN, KT, ZETA = 1e4, 1e4, 0.8


def test_two_disks_normal_mode_damped_at_zeta_the_others_not_at_all():
    """Two disks d = 1 and 0.6 (m = d^2) in contact along x: the only damped motion is the
    normal one, omega^2 = K_N/m_eff, damping ratio eta/(2 m_eff omega) = zeta exactly; the
    tangential-rotational mode (omega^2 from K_T with the spins' lever arms) has zeta = 0."""
    s = make_state([[50.0, 50.0], [50.8 - 1e-6, 50.0]], [0.5, 0.3],
                   [(0, 1, PairKind.CONTACT)])
    lin = md.linearise(s, KN, KT, ZETA)
    m = md.modes(lin)
    positive = ~np.isnan(m.zeta)
    assert positive.sum() == 2
    m_eff = 1.0 * 0.36 / 1.36
    normal = np.argmin(np.abs(m.omega2 - KN / m_eff))
    assert m.omega2[normal] == pytest.approx(KN / m_eff, rel=1e-12)
    assert m.zeta[normal] == pytest.approx(ZETA, rel=1e-12)
    other = [k for k in np.flatnonzero(positive) if k != normal]
    assert m.zeta[other[0]] == pytest.approx(0.0, abs=1e-12)
    # tangential: relative slip velocity (v_j - v_i).t - w_i R_i - w_j R_j with inverse
    # "mass" 1/m_i + 1/m_j + R_i^2/I_i + R_j^2/I_j = 3 (1/m_i + 1/m_j) for disks
    assert m.omega2[other[0]] == pytest.approx(3 * KT / m_eff, rel=1e-12)
    assert md.undamped_dimension(lin) == 5


@pytest.mark.parametrize("x, contacts", [(triangle(), 3), (chain(4), 3)])
def test_undamped_dimension_is_3N_minus_the_independent_normals(x, contacts):
    s = cluster_state(x)
    lin = md.linearise(s, KN, KT, ZETA)
    assert lin.normal_rows.shape[0] == contacts
    assert md.undamped_dimension(lin) == 3 * len(x) - contacts


def random_packing(seed=3, n=40, side=8.0):
    rng = np.random.default_rng(seed)
    radius = rng.uniform(0.25, 0.5, n)
    x = rng.uniform(0, side, (n, 2))
    pairs = neighbour_pairs(x, radius, (side, side), contact_gap=0.05)
    return make_state(x, radius, pairs, box=(side, side))


def test_modal_energies_sum_to_the_kinetic_energy_and_the_solvers_agree():
    s = random_packing()
    lin = md.linearise(s, KN, KT, ZETA, kr=1.0, rolling=True)
    dense = md.modes(lin)
    v = np.random.default_rng(1).normal(size=len(lin.mass))
    assert md.modal_kinetic_energy(lin, dense, v).sum() == pytest.approx(
        md.kinetic_energy(lin, v), rel=1e-10)
    count = int(np.isnan(dense.zeta).sum()) + 10     # the zero modes and 10 more
    low = md.modes(lin, count=count)
    top = np.abs(dense.omega2).max()
    np.testing.assert_allclose(low.omega2, dense.omega2[:count], atol=1e-8 * top)
    # the damping ratios of the non-degenerate, non-zero modes agree
    gaps = np.diff(dense.omega2[:count + 1])
    separated = ~np.isnan(dense.zeta[:count]) & (gaps > 1e-6 * top) & \
        (np.r_[np.inf, gaps[:-1]] > 1e-6 * top)
    assert separated.sum() >= 5
    np.testing.assert_allclose(low.zeta[separated], dense.zeta[:count][separated], rtol=1e-6,
                               atol=1e-12)


def test_a_distant_pair_is_a_negative_normal_stiffness():
    """Two disks 5e-4 apart (attraction range 1e-3): -F0/D0 along the normal, undamped."""
    s = make_state([[50.0, 50.0], [51.0005, 50.0]], 0.5, [(0, 1, PairKind.DISTANT)])
    lin = md.linearise(s, KN, KT, ZETA, f0=1.0, d0=1e-3)
    m = md.modes(lin)
    assert m.omega2[0] == pytest.approx(-1e3 / 0.5, rel=1e-12)   # m_eff = 1/2
    assert lin.damping.nnz == 0 and lin.normal_rows.shape[0] == 0


def test_frictionless_contacts_leave_the_tangential_directions_free():
    s = cluster_state(triangle())
    with_friction = md.modes(md.linearise(s, KN, KT, ZETA))
    frictionless = md.modes(md.linearise(s, KN, KT, ZETA, friction=False))
    # rigid motions: 3 with friction; without, also each disk's free spin: 3 + 3
    assert np.isnan(with_friction.zeta).sum() == 3
    assert np.isnan(frictionless.zeta).sum() == 6
