"""Numerical soundness at the extremes of the parameters, with the documented time step rule:
dt = tau/50, tau = 2 pi sqrt(m_eff / k), m_eff = m_min/2 and k = max(K_N, F0/D0)."""
import math

import numpy as np
import pytest

from cohesive_disk.istate import make_istate, write_data
from lammps_runner import HEAD_2D, requires_lammps, run_lammps


pytestmark = requires_lammps

M_MIN = 0.25  # smallest disk, d = a/2


def period(kn, f0, d0):
    k = max(kn, f0 / d0) if f0 > 0 else kn
    return 2 * math.pi * math.sqrt(M_MIN / 2 / k)


def run_gas(tmp_path, kappa=1e4, zeta=0.8, mu=0.5, mur=0.005, d0=1e-3, f0=1.0, steps=3000,
            dt_fraction=50):
    tau = period(kappa, f0, d0)
    dt = tau / dt_fraction
    v0 = 0.3 / (steps * dt)  # each disk travels ~0.3 a: collisions at every kappa
    pos, diam, side = make_istate(150, 0.4, 7)
    rng = np.random.default_rng(8)
    vel = rng.normal(0, v0 / math.sqrt(2), (len(diam), 2))
    write_data(tmp_path / "gas.data", pos, diam, side, velocities=vel)
    rolling = f"kr {1e-4 * kappa} mur {mur}" if mur > 0 else ""
    script = HEAD_2D + f"""
read_data {tmp_path / 'gas.data'}
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * kn {kappa} kt {kappa} zeta {zeta} mu {mu} f0 {f0} d0 {d0} {rolling}
fix 1 all nve/sphere disc
fix 2 all enforce2d
compute rot all erotate/sphere
variable erot equal c_rot*1.25  # disk inertia m r^2/2, not the sphere's 2/5
variable etot equal ke+v_erot+pe
compute pf all pair/local p6
compute hmin all reduce min c_pf inputs local
timestep {dt}
thermo_style custom step ke v_erot pe v_etot c_hmin
thermo_modify norm no format float %.15g
thermo {steps // 20}
run {steps}
"""
    return run_lammps(script, tmp_path).thermo()


@pytest.mark.parametrize("kappa", [1e2, 1e4, 1e6])
@pytest.mark.parametrize("zeta", [0.0, 0.8, 0.99, 2.0])
def test_no_blow_up_at_the_time_step_rule(tmp_path, kappa, zeta):
    th = run_gas(tmp_path, kappa=kappa, zeta=zeta)
    for column in th.values():
        assert np.all(np.isfinite(column))
    # dissipative (friction and/or damping): the total energy never grows beyond the
    # integration error
    e = th["v_etot"]
    assert np.all(e - e[0] < 1e-3 * th["KinEng"][0])
    # overlaps stay small: the time step resolves the contacts
    assert np.min(th["c_hmin"]) > -0.05


@pytest.mark.parametrize("case", [dict(mu=0.0, mur=0.0), dict(mur=0.5), dict(d0=1e-5),
                                  dict(f0=0.0)])
def test_extreme_laws_stay_sound(tmp_path, case):
    """Frictionless, very large rolling resistance (mu_r = a/2), a very short attraction range
    (F0/D0 = 10 K_N sets the time step) and no cohesion."""
    th = run_gas(tmp_path, **case)
    for column in th.values():
        assert np.all(np.isfinite(column))
    e = th["v_etot"]
    assert np.all(e - e[0] < 1e-3 * th["KinEng"][0])


def lightest_disk_at_init(dt, zeta=0.8):
    """One disk of the smallest size (m = 1/4), set up with the paper's law: what the style
    warns about at init."""
    return HEAD_2D + f"""
region box block 0 5 0 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 1 1 0
set atom * diameter 0.5
set atom * density/disc {4 / math.pi}
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta {zeta} mu 0.5 f0 1 d0 1e-3
timestep {dt}
run 0
"""


def test_time_step_beyond_the_rule_is_warned_about(tmp_path):
    tau = period(1e4, 1.0, 1e-3)
    run = run_lammps(lightest_disk_at_init(tau / 5), tmp_path)
    assert "exceeds 1/10 of the shortest period" in run.output


def two_disks_released_from_overlap(zeta, dt):
    """Two unit disks (m = 1, m_eff = 1/2) overlapping by 0.01, at rest, cohesionless: the
    contact pushes them apart through the damping; the relative speed they leave with."""
    return HEAD_2D + f"""
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0.99 0 0
set type 1 diameter 1.0
set type 1 density/disc {4 / math.pi}
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta {zeta} mu 0 f0 0 d0 0
neighbor 0.1 bin
fix int all nve/disk
timestep {dt!r}
run 300
print "SPEED $(vx[2]-vx[1]:%.17g)"
"""


def damped_bound(zeta):
    """Velocity Verlet with the viscous force from half-step velocities is stable while
    omega dt < 2 / (zeta + sqrt(1 + zeta^2)) (src/verlet_stability.h)."""
    return 2 / (zeta + math.sqrt(1 + zeta * zeta))


@pytest.mark.parametrize("fraction, unstable", [(0.95, False), (1.05, True)])
def test_damping_bound_is_where_the_pair_blows_up(tmp_path, fraction, unstable):
    """zeta = 10, omega = sqrt(K_N/m_eff): at 0.95 of the bound the stored energy K_N h^2/2 =
    0.5 is dissipated and the disks part slowly (0.017); at 1.05 the explicit damping pumps
    energy in and they fly apart (16), and only that run is warned about, with the bound."""
    omega = math.sqrt(1e4 / 0.5)
    dt = fraction * damped_bound(10.0) / omega
    run = run_lammps(two_disks_released_from_overlap(10.0, dt), tmp_path)
    speed = run.printed("SPEED")[0][0]
    assert (speed > 1.0) == unstable and (speed < 0.1) == (not unstable), speed
    warned = "zeta 10 of types 1 1 makes velocity Verlet unstable" in run.output
    assert warned == unstable
    if unstable:
        assert f"is not below 2/(zeta + sqrt(1 + zeta^2)) = {damped_bound(10.0):.6g}" in run.output


@pytest.mark.parametrize("zeta, printed, warned", [(1e6, "1000000", True), (0.8, "0.8", False)])
def test_damping_beyond_the_stable_step_is_warned_about(tmp_path, zeta, printed, warned):
    """At the time step rule (tau_N/50, omega dt = 0.126 for the lightest pair) the paper's
    zeta = 0.8 (bound 0.961) is stable; zeta = 1e6 (bound 1e-6) is not, and says so."""
    tau = period(1e4, 1.0, 1e-3)
    script = lightest_disk_at_init(tau / 50, zeta)
    run = run_lammps(script, tmp_path)
    omega_dt = math.sqrt(1e4 / (M_MIN / 2)) * tau / 50
    message = (f"zeta {printed} of types 1 1 makes velocity Verlet unstable: on a contact of the "
               f"lightest disks omega dt = {omega_dt:.6g} is not below 2/(zeta + sqrt(1 + "
               f"zeta^2)) = {damped_bound(zeta):.6g}")
    assert (message in run.output) == warned, run.output[-1500:]
    assert warned or "makes velocity Verlet unstable" not in run.output
