"""Sliding and rolling friction: thresholds shifted by the adhesion, and the history rules."""
import math

import numpy as np
import pytest

from cohesive_disk import PairKind
from lammps_runner import HEAD_2D, requires_lammps, run_lammps

pytestmark = requires_lammps

KN, F0, D0 = 1.0e4, 1.0, 1.0e-3
UNIT_DISC_DENSITY = 4.0 / math.pi


def base_and_disk(coeffs, gap=-F0 / KN):
    """Disk 1 (group base) is never integrated and stays put; disk 2 (group free) touches it."""
    return HEAD_2D + f"""
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {1.0 + gap!r} 0 0
set atom * diameter 1.0
set atom * density/disc {UNIT_DISC_DENSITY}
group base id 1
group free id 2
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * {coeffs}
compute pf all pair/local p1 p2 p3 p4 p5 p6 p7
compute T all reduce sum c_pf[4] inputs local
compute Ne all reduce sum c_pf[2] inputs local
compute Gr all reduce sum c_pf[5] inputs local
compute kind all reduce sum c_pf[7] inputs local
timestep 1e-3
"""


# normal load on disk 2 along n (x): + pulls it away (tensile), - pushes it on disk 1
@pytest.mark.parametrize("normal_load", [0.5 * F0, 0.0, -1.0 * F0])
@pytest.mark.parametrize("fraction, slides", [(0.97, False), (1.03, True)])
def test_coulomb_cone_tip_at_minus_F0(tmp_path, normal_load, fraction, slides):
    """In equilibrium N = -load, so N^e = F0 - load and the contact holds |T| < mu (N + F0):
    a contact under no load sustains mu F0 although N = 0."""
    mu = 0.5
    threshold = mu * (F0 - normal_load)
    push = fraction * threshold
    script = base_and_disk(f"kn {KN} kt {KN} zeta 0.8 mu {mu} f0 {F0} d0 {D0}") + f"""
variable ramp equal ((time<0.5)*time/0.5+(time>=0.5))
variable fx equal {normal_load}*v_ramp
variable fy equal {push}*v_ramp
fix load free addforce v_fx v_fy 0.0
fix move free nve
fix 2d all enforce2d
run 3000
print "END $(y[2]) $(c_Ne) $(c_kind)"
"""
    y, ne, kind = run_lammps(script, tmp_path).printed("END")[0]
    if slides:
        assert abs(y) > 30 * threshold / KN
    else:
        assert kind == PairKind.CONTACT and abs(y) < 3 * push / KN
        assert ne == pytest.approx(F0 - normal_load, rel=1e-3)


@pytest.mark.parametrize("fraction, rolls", [(0.97, False), (1.03, True)])
def test_rolling_threshold_is_mur_Ne_over_R(tmp_path, fraction, rolls):
    """A tangential force F at the centre of a disk held by sticking friction is balanced by the
    rolling moment, |Gamma^r| = F R: the disk rolls away once F R > mu_r N^e (eq. (ineqRR))."""
    mur, radius = 0.05, 0.5
    threshold = mur * F0 / radius
    push = fraction * threshold
    script = base_and_disk(f"kn {KN} kt {KN} zeta 0.8 mu 10 f0 {F0} d0 {D0} kr 100 mur {mur}") + f"""
variable fy equal {push}*((time<2.0)*time/2.0+(time>=2.0))
fix load free addforce 0.0 v_fy 0.0
fix move free nve/sphere disc
fix 2d all enforce2d
run 8000
print "END $(y[2]) $(c_Gr) $(c_Ne)"
"""
    y, gr, ne = run_lammps(script, tmp_path).printed("END")[0]
    if rolls:
        assert abs(y) > 0.01
    else:
        assert abs(y) < 1e-3
        assert abs(gr) < mur * ne


def test_tangential_spring_follows_slip_then_saturates_at_mu_Ne(tmp_path):
    """Disk 2 driven at constant tangential speed u: T = -K_T u t until |T| = mu N^e."""
    mu, kt, u, dt = 0.5, 2.0e4, 1.0e-3, 1e-4
    script = base_and_disk(f"kn {KN} kt {kt} zeta 0.8 mu {mu} f0 {F0} d0 {D0}") + f"""
timestep {dt}
fix drive free move linear 0.0 {u} 0.0
thermo_style custom step c_T c_Ne
thermo_modify format float %.15g norm no
thermo 1
run 400
"""
    th = run_lammps(script, tmp_path).thermo()
    t = th["Step"] * dt
    expected = np.maximum(-kt * u * t, -mu * th["c_Ne"])
    assert np.allclose(th["c_T"], expected, rtol=1e-6, atol=1e-12)
    assert th["c_T"][-1] == pytest.approx(-mu * th["c_Ne"][-1], rel=1e-12)
    assert (th["c_T"] > -mu * th["c_Ne"]).sum() > 10  # both regimes were seen


def test_history_is_reset_when_the_contact_opens(tmp_path):
    """Shear a contact, pull the disks apart past D0, bring them back: T starts again at 0."""
    mu, u = 0.5, 1.0e-3
    script = base_and_disk(f"kn {KN} kt {KN} zeta 0.8 mu {mu} f0 {F0} d0 {D0} kr 1 mur 0.01") + f"""
timestep 1e-4
fix drive free move linear 0.0 {u} 0.0
run 100
print "SHEARED $(c_T) $(c_kind)"
unfix drive
fix drive free move linear 0.05 0.0 0.0
run 100
print "OPEN $(c_T) $(c_kind)"
unfix drive
fix drive free move linear -0.05 0.0 0.0
run 100
unfix drive
velocity free set 0 0 0
run 0
print "BACK $(c_T) $(c_Gr) $(c_kind)"
"""
    run = run_lammps(script, tmp_path)
    sheared, opened, back = run.printed("SHEARED")[0], run.printed("OPEN")[0], run.printed("BACK")[0]
    assert sheared[0] < -1e-3 and sheared[1] == PairKind.CONTACT
    assert opened[1] in (PairKind.DISTANT, PairKind.NONE)  # no contact left
    # what is left is the slip of the few steps since the new contact formed (the approach is
    # not exactly along the normal), not the sheared history
    assert back[2] == PairKind.CONTACT and abs(back[0]) < 1e-3 * abs(sheared[0]) and abs(back[1]) < 1e-9


def test_history_survives_pairs_flipping_in_the_neighbor_list(tmp_path):
    """Shear and twist a contact, then spin the pair rigidly about its centre while the lists
    are rebuilt every step: as the line of centres turns, the stored order of the pair flips
    (i <-> j) and FixNeighHistory hands the history to the other partner (transfer_history).
    The rolling rotation, integrated from omega_j - omega_i = 0, must stay constant; the
    tangential one only drifts by the small slip Omega h dt a step that the law's use of the radii
    (not |r|/2) gives a rigid rotation.  A wrong sign in the hand-over would show as a jump."""
    gap = -F0 / KN
    script = base_and_disk(f"kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0} kr 1 mur 0.05")
    script = script.replace("check yes", "check no")
    period, dt = 0.4, 1e-4
    script += f"""
timestep {dt}
fix shear free move linear 0.0 2e-4 0.0
run 20
unfix shear
set atom 2 omega 0 0 0.02
fix twist free nve/sphere disc
fix hold free setforce 0 0 NULL
run 20
unfix twist
unfix hold
fix spin all move rotate {0.5 + gap / 2} 0 0 0 0 1 {period}
compute ids all property/local patom1 patom2
compute id1 all reduce sum c_ids[1] inputs local
thermo_style custom step c_T c_Gr c_kind c_id1
thermo_modify format float %.15g norm no
thermo 1
run 4000
"""
    th = run_lammps(script, tmp_path).thermo()
    assert np.all(th["c_kind"] == PairKind.CONTACT)
    # Gamma^r is the moment on the second disk of the dumped pair: orient it as on disk 2
    rolling = np.where(th["c_id1"] == 1, 1.0, -1.0) * th["c_Gr"]
    assert len(set(th["c_id1"])) == 2  # the dumped order flipped too
    assert abs(th["c_T"][0]) > 1e-3 and abs(rolling[0]) > 1e-5
    assert np.allclose(rolling, rolling[0], rtol=1e-9)
    drift = KN * (2 * math.pi / period) * abs(gap) * dt
    assert np.max(np.abs(np.diff(th["c_T"]))) < 1.01 * drift


def test_fix_adapt_ramps_kn_and_keeps_the_history(tmp_path):
    """Series B ramps the stiffness of a built aggregate: with fix adapt on kn the pair settles
    at the new h0 = -F0/K_N while the tangential history of the contact is kept."""
    script = base_and_disk(f"kn {KN} kt {KN} zeta 0.8 mu 10 f0 {F0} d0 {D0}") + f"""
timestep 1e-4
fix shear free move linear 0.0 1e-3 0.0
run 50
unfix shear
print "BEFORE $(c_T)"
variable kn equal ramp({KN},{4 * KN})
fix stiffen all adapt 1 pair cohesive/disk kn * * v_kn reset no
fix move free nve
fix 2d all enforce2d
fix hold free setforce NULL 0 NULL
velocity free set 0 0 0
run 20000
unfix stiffen
run 20000
variable gap equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-1
print "AFTER $(c_T) ${{gap}}"
"""
    run = run_lammps(script, tmp_path)
    before, (after, gap) = run.printed("BEFORE")[0, 0], run.printed("AFTER")[0]
    assert gap == pytest.approx(-F0 / (4 * KN), rel=1e-4)
    # kept up to the slip of the normal approach projected on t: n is tilted by the shear,
    # |dT| = K_T |dh| n_y ~ 1e4 * 7.5e-5 * 5e-6
    assert before < -1e-3 and after == pytest.approx(before, abs=2 * KN * 7.5e-5 * 5e-6)
