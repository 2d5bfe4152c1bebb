"""fix pr/baro: the periodic cell obeys M d^2 eps/dt^2 = sigma^I - sigma^M (paper eq. (cell)).

Each test compares the cell with a result that does not come from the fix itself: LAMMPS's own
pressure and kinetic-energy tensors, the analytic stiffness of a square lattice of disks, the
strain-rate cap, and trajectories that must not depend on ranks or restarts.
"""
import math
import os

import numpy as np
import pytest

from lammps_runner import HEAD_2D, requires_lammps, run_lammps
from final_states import DUMP_FINAL, assert_same_state, final_state
from packing_scenes import COHESIONLESS, COHESIVE, KN, LATTICE, packing_scene

pytestmark = requires_lammps

# ---------------------------------------------------------------------------------------------
# ideal gas: sigma^M is sum m v_x^2 / A, with the full m v^2 and the 2D area


def test_ideal_gas_kinetic_stress_balances_imposed_stress(tmp_path):
    """Tiny elastic disks at area fraction 2e-4 (collisions are rare but exchange v_x and v_y).
    The cell oscillates without damping about A = sum m v_x^2 / SXX, so the time average of
    LAMMPS's own kinetic stress (compute temp's tensor over the area) must equal SXX, within
    three standard errors of one-period block means."""
    script = HEAD_2D + """
region box block 0 40 0 40 -0.5 0.5
create_box 1 box
create_atoms 1 random 200 5531 NULL overlap 0.1
set type 1 diameter 0.05
set type 1 mass 1.0
velocity all create 1.0 8812 dist gaussian
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0 mu 0 f0 0 d0 0
neighbor 0.1 bin
fix int all nve/sphere disc
fix 2d all enforce2d
compute kinetic all temp
thermo_style custom step c_kinetic[1] vol
run 0
variable sxx equal $(1.1*c_kinetic[1]/vol)
print "SXX ${sxx}"
fix baro all pr/baro x ${sxx} mass 0.0125
variable kinetic_xx equal c_kinetic[1]/vol
compute stress all pressure kinetic
fix series all ave/time 1 1 1 v_kinetic_xx c_stress[1] f_baro[5] file series.txt format " %.17g"
timestep 1e-3
thermo 1000
run 40000
"""
    run = run_lammps(script, tmp_path)
    sxx = run.printed("SXX")[0, 0]
    kinetic, pxx, lx = np.loadtxt(run.path("series.txt"))[:, 1:].T
    assert lx.max() - lx.min() > 0.1 * 40.0, "the cell moves"
    # block means over ~one cell period (2 pi sqrt(M / sigma) ~ 2 time units = 2000 steps)
    blocks = kinetic[: len(kinetic) // 2000 * 2000].reshape(-1, 2000).mean(axis=1)
    error = 3.0 * blocks.std(ddof=1) / math.sqrt(len(blocks))
    assert abs(kinetic.mean() - sxx) < error, (kinetic.mean(), sxx, error)
    assert error < 0.01 * sxx
    # the gas is ideal: the contact virial (pxx minus kinetic part) is a small correction
    assert abs((pxx - kinetic).mean()) < 1e-3 * sxx


# ---------------------------------------------------------------------------------------------
# a square lattice: sigma_xx = N_x / s_y with N_x = K_N (d - s_x), stiffness K_N s_x0 / s_y


def lattice_stress_series(tmp_path, baro, steps, zeta=0.8, dt=1e-3):
    script = LATTICE.replace("zeta 0.8", f"zeta {zeta}") + f"""fix baro all pr/baro {baro}
compute stress all pressure thermo_temp
fix series all ave/time 1 1 1 f_baro[1] f_baro[3] f_baro[5] c_stress[1] &
  file series.txt format " %.17g"
timestep {dt}
run {steps}
"""
    run_lammps(script, tmp_path)
    return np.loadtxt(os.path.join(tmp_path, "series.txt"))


def oscillation_period(t, signal):
    """Mean spacing of the upward zero crossings (linearly interpolated)."""
    k = np.nonzero((signal[:-1] < 0) & (signal[1:] >= 0))[0]
    crossings = t[k] - signal[k] * (t[k + 1] - t[k]) / (signal[k + 1] - signal[k])
    return np.diff(crossings).mean()


@pytest.mark.parametrize("mass", [3.0, 12.0])
def test_lattice_cell_oscillates_with_the_analytic_period(tmp_path, mass):
    """Disks at spacing s0 = 0.999 (overlap 1e-3, sigma_xx = 10.01) under SXX = 20.04, whose
    equilibrium is s = 0.998: the lattice stays perfect, peculiar velocities stay zero, and
    without contact damping the cell is an undamped harmonic oscillator of period
    2 pi sqrt(M s_y / (K_N s0))."""
    series = lattice_stress_series(tmp_path, f"x 20.04 mass {mass}", 2000, zeta=0.0)
    step, sigma_xx, pxx = series[:, 0], series[:, 2], series[:, 4]
    np.testing.assert_allclose(sigma_xx, pxx, rtol=1e-12, atol=1e-12)   # LAMMPS's own stress
    assert sigma_xx.min() == pytest.approx(10.01001, rel=1e-4)
    assert sigma_xx.max() == pytest.approx(2 * 20.04 - 10.01001, rel=1e-3)
    period = oscillation_period(step * 1e-3, sigma_xx - 20.04)
    assert period == pytest.approx(2 * math.pi * math.sqrt(mass / KN), rel=2e-3)


@pytest.mark.parametrize("mass", [3.0, 12.0])
def test_lattice_cell_motion_is_damped_by_the_contacts(tmp_path, mass):
    """The same lattice with zeta = 0.8: the contacts see the affine approach s0 Ldot/L, so the
    cell is a damped oscillator, M eps'' + (eta s0/s_y) eps' + (K_N s0/s_y) eps = const, with
    eta = zeta sqrt(2 K_N m): damping ratio xi = zeta sqrt(s0 / (2 s_y M)); the period is
    2 pi / (omega0 sqrt(1 - xi^2)) and successive maxima of sigma_xx - SXX shrink by
    exp(-2 pi xi / sqrt(1 - xi^2)).  The damping force uses the half-kicked cell rate, so the
    period converges at first order in dt (measured -0.85 % at dt = 1e-3 for M = 3, -0.42 % at
    5e-4): the extrapolation 2 T(dt/2) - T(dt) is checked."""
    zeta = 0.8
    xi = zeta * math.sqrt(1.0 / (2 * mass))  # s0 = s_y
    omega0 = math.sqrt(KN / mass)
    periods = []
    for dt in (1e-3, 5e-4):
        # about five periods before the signal reaches round-off (then crossings are noise)
        series = lattice_stress_series(tmp_path / f"dt{dt}", f"x 20.04 mass {mass}",
                                       int(round(0.6 / dt)), zeta=zeta, dt=dt)
        t, signal = series[:, 0] * dt, series[:, 2] - 20.04
        periods.append(oscillation_period(t, signal))
        peaks = [k for k in range(1, len(signal) - 1)
                 if signal[k] > signal[k - 1] and signal[k] >= signal[k + 1] and signal[k] > 0]
        ratios = [signal[b] / signal[a] for a, b in zip(peaks[:2], peaks[1:3])]
        np.testing.assert_allclose(ratios, math.exp(-2 * math.pi * xi / math.sqrt(1 - xi ** 2)),
                                   rtol=3e-2)
    expected = 2 * math.pi / (omega0 * math.sqrt(1 - xi ** 2))
    assert periods[0] == pytest.approx(expected, rel=1e-2)
    assert 2 * periods[1] - periods[0] == pytest.approx(expected, rel=3e-4)


def test_cell_period_scales_as_sqrt_mass(tmp_path):
    periods = []
    for mass in (3.0, 12.0):
        series = lattice_stress_series(tmp_path / f"m{mass}", f"x 20.04 mass {mass}", 2000,
                                       zeta=0.0)
        periods.append(oscillation_period(series[:, 0] * 1e-3, series[:, 2] - 20.04))
    assert periods[1] / periods[0] == pytest.approx(2.0, rel=2e-3)


def test_axis_not_named_keeps_its_length_and_default_mass(tmp_path):
    """Default M = 0.3 sum m a / sqrt(Lx Ly) = 0.3 * 100 * 1 / 9.99 (a = 1, the diameter)."""
    series = lattice_stress_series(tmp_path, "x 20.04", 1000, zeta=0.0)
    period = oscillation_period(series[:, 0] * 1e-3, series[:, 2] - 20.04)
    assert period == pytest.approx(2 * math.pi * math.sqrt(0.3 * 100 / 9.99 / KN), rel=2e-3)
    run = run_lammps(LATTICE + "fix baro all pr/baro x 20.04\ntimestep 1e-3\nrun 300\n"
                     'print "L $(f_baro[5]) $(f_baro[6]) $(f_baro[2])"\n', tmp_path / "y")
    lx, ly, rate_y = run.printed("L")[0]
    assert ly == 9.99 and rate_y == 0.0 and lx < 9.99


# ---------------------------------------------------------------------------------------------
# the strain-rate cap


@pytest.mark.parametrize("coupling", ["aniso", "iso"])
@pytest.mark.parametrize("cap", [None, 0.05])
def test_strain_rate_never_exceeds_the_cap(tmp_path, packing_data, cap, coupling):
    """Compaction of a loose (Phi = 0.27) cohesionless packing at P/K_N = 1e-5: without a cap
    the cell reaches |eps_dot| ~ 0.15 before jamming, with erate 0.05 it is held at the cap,
    per axis (aniso) or for the one shared strain rate (iso)."""
    baro = f"{coupling} 0.1" + (f" erate {cap}" if cap else "")
    script = packing_scene(packing_data, COHESIONLESS, baro) + """
fix series all ave/time 1 1 1 f_baro[1] f_baro[2] file series.txt format " %.17g"
run 15000
"""
    run_lammps(script, tmp_path)
    rates = np.abs(np.loadtxt(os.path.join(tmp_path, "series.txt"))[:, 1:])
    if coupling == "iso":
        np.testing.assert_array_equal(rates[:, 0], rates[:, 1])
    if cap:
        assert rates.max() <= cap * (1 + 1e-14)
        assert rates.max() == pytest.approx(cap, rel=1e-12)   # the cap was active
        assert (rates >= cap * (1 - 1e-12)).sum() > 1000
    else:
        assert rates.max() > 0.1


def areal_rate_from_lengths(rates, lengths, initial):
    """-Adot/A = sum_a eps_dot_a L0_a / L_a (engineering strain: Ldot_a = -L0_a eps_dot_a),
    computed here from the fix's strain rates and lengths, not from its element 8."""
    return (rates * initial / lengths).sum(axis=1)


@pytest.mark.parametrize("coupling", ["aniso", "iso"])
def test_area_cap_holds_the_areal_rate(tmp_path, packing_data, coupling):
    """cap area: the same compaction as above, erate 0.05 now limits -Adot/A (element 8, equal
    to the rate computed from the strain rates and lengths), not each axis: the areal rate is
    held at the cap for a long stretch while each axis runs near 0.025 L/L0."""
    cap = 0.05
    script = packing_scene(packing_data, COHESIONLESS, f"{coupling} 0.1 erate {cap} cap area") + """
print "L0 $(lx:%.17g) $(ly:%.17g)"
fix series all ave/time 1 1 1 f_baro[1] f_baro[2] f_baro[5] f_baro[6] f_baro[8] &
    file series.txt format " %.17g"
run 15000
"""
    run = run_lammps(script, tmp_path)
    series = np.loadtxt(run.path("series.txt"))
    initial = np.array(run.printed("L0")[0])
    areal = series[:, 5]
    # element 8 is the rate of the lengths after this step's remap, from the rates of its kick
    np.testing.assert_allclose(areal, areal_rate_from_lengths(series[:, 1:3], series[:, 3:5],
                                                              initial), rtol=1e-9, atol=1e-15)
    assert np.abs(areal).max() <= cap * (1 + 1e-12)
    held = np.abs(areal) >= cap * (1 - 1e-9)
    assert held.sum() > 1000
    # each axis carries about half of it (an isotropic packing), below what an axis cap of
    # 0.05 would hold
    share = series[held, 1:3] * initial / series[held, 3:5] / cap
    assert 0.35 < share.mean() < 0.65
    assert np.abs(series[held, 1:3]).max() < cap


def test_free_fall_under_an_area_cap(tmp_path):
    """Disks at rest never touch: eps_dot_a = P t/M until -Adot/A = 2 eps_dot L0/L reaches the
    cap R, then the cell shrinks at exactly R: eps_dot_a = (R/2) L_a/L0 (engineering strain).
    The areal rate is the kinematic -d ln A/dt of the lengths (finite differences)."""
    cap = 0.02
    t, rates, _, _, _, _ = free_fall(tmp_path, f"erate {cap} cap area")
    series = np.loadtxt(os.path.join(tmp_path, "series.txt"))
    lengths, areal = series[:, 5:7], series[:, 7]
    free = 2 * FALL_P * t / FALL_M * FALL_SIDE / lengths[:, 0] < cap * (1 - 1e-9)
    assert 10 < free.sum() < len(t) - 10    # both regimes are seen
    np.testing.assert_allclose(rates[free], np.outer(FALL_P * t[free] / FALL_M, [1, 1]),
                               rtol=1e-12)
    np.testing.assert_allclose(rates[~free], np.outer(0.5 * cap * lengths[~free, 0] / FALL_SIDE,
                                                      [1, 1]), rtol=1e-6)
    np.testing.assert_allclose(areal[~free], cap, rtol=1e-12)
    # -d ln A/dt from the lengths every 10 steps, against the cap where it holds throughout
    ln_area = np.log(lengths.prod(axis=1))
    kinematic = -np.diff(ln_area) / np.diff(t)
    both_held = ~free[1:] & ~free[:-1]
    np.testing.assert_allclose(kinematic[both_held], cap, rtol=1e-4)


# ---------------------------------------------------------------------------------------------
# ranks and restarts


COMPACTION_STEPS = 6000  # from the I-state into the first contacts (they form near step 4000)
UNDAMPED = COHESIVE.replace("zeta 0.8", "zeta 0")


def compaction(tmp_path, data, nprocs=1, coeffs=COHESIVE, steps=COMPACTION_STEPS,
               baro="aniso 0.1", shrunk_below=0.85):
    script = packing_scene(data, coeffs, baro) + f'print "L0 $(lx:%.17g)"\nrun {steps}\n' + (
        'print "CELL $(f_baro[1]:%.17g) $(f_baro[2]:%.17g) $(f_baro[5]:%.17g) $(f_baro[6]:%.17g)"\n'
        + DUMP_FINAL)
    run = run_lammps(script, tmp_path, nprocs=nprocs)
    assert run.printed("CELL")[0][2] < shrunk_below * run.printed("L0")[0][0], "the cell shrank"
    return run.printed("CELL")[0], final_state(run)


def test_one_and_two_ranks_agree(tmp_path, packing_data):
    cell1, state1 = compaction(tmp_path / "np1", packing_data)
    cell2, state2 = compaction(tmp_path / "np2", packing_data, nprocs=2)
    np.testing.assert_allclose(cell2, cell1, rtol=1e-10, atol=1e-12)
    assert_same_state(state2, state1, rtol=1e-10)


@pytest.mark.parametrize("baro", ["aniso 0.1", "iso 0.1"])
def test_restart_continues_identically(tmp_path, packing_data, baro):
    """write_restart at mid-compaction; the restarted run (plugin loaded, fixes redefined with
    the same IDs, no mass given) takes eps_dot, L0 and M from the file. Undamped contacts make
    the continuation exact (with damping the first restarted force uses full-step velocities)."""
    half = COMPACTION_STEPS // 2
    ref_cell, ref_state = compaction(tmp_path / "ref", packing_data, coeffs=UNDAMPED, baro=baro)
    first = packing_scene(packing_data, UNDAMPED, baro) + (
        f"run {half}\nrun 0 post no\nwrite_restart half.restart\n")
    run_lammps(first, tmp_path / "a")
    second = HEAD_2D.replace("newton on\n", "") + f"""
read_restart {tmp_path / 'a' / 'half.restart'}
neighbor 0.1 bin
fix int all nve/sphere disc
fix 2d all enforce2d
fix baro all pr/baro {baro}
run {half}
print "CELL $(f_baro[1]:%.17g) $(f_baro[2]:%.17g) $(f_baro[5]:%.17g) $(f_baro[6]:%.17g)"
""" + DUMP_FINAL
    run = run_lammps(second, tmp_path / "b")
    np.testing.assert_allclose(run.printed("CELL")[0], ref_cell, rtol=1e-10, atol=1e-12)
    assert_same_state(final_state(run), ref_state, rtol=1e-10)


@pytest.mark.parametrize("written, asked", [("aniso 0.1", "iso 0.1"), ("iso 0.1", "x 0.1")])
def test_restart_under_another_coupling_is_a_clear_error(tmp_path, packing_data, written, asked):
    """A restarted cell continues only with the coupling it was written with: per-axis strain
    rates and reference lengths do not make one iso strain, nor the converse."""
    run_lammps(packing_scene(packing_data, UNDAMPED, written) + "run 10\nrun 0 post no\nwrite_restart c.restart\n",
               tmp_path / "a")
    script = HEAD_2D.replace("newton on\n", "") + f"""
read_restart {tmp_path / 'a' / 'c.restart'}
fix int all nve/sphere disc
fix baro all pr/baro {asked}
run 10
"""
    run = run_lammps(script, tmp_path / "b", check=False)
    assert run.returncode != 0
    per_axis, coupled = "per-axis (x, y, aniso)", "iso (coupled)"
    kinds = {"aniso": per_axis, "x": per_axis, "iso": coupled}
    expected = (f"Fix pr/baro baro: the restart file holds a cell under "
                f"{kinds[written.split()[0]]} control, the fix now asks for "
                f"{kinds[asked.split()[0]]}")
    assert run.error() is not None and expected in run.error(), run.error()


def test_aniso_is_x_P_y_P_bit_for_bit(tmp_path, packing_data):
    """aniso P is the paper's per-axis control (what iso was before iso coupled the axes): the
    same trajectory as x P y P, to the last bit."""
    cell_aniso, state_aniso = compaction(tmp_path / "aniso", packing_data, baro="aniso 0.1")
    cell_xy, state_xy = compaction(tmp_path / "xy", packing_data, baro="x 0.1 y 0.1")
    np.testing.assert_array_equal(cell_aniso, cell_xy)    # printed with 17 digits
    (box_aniso, disks_aniso), (box_xy, disks_xy) = state_aniso, state_xy
    np.testing.assert_array_equal(box_aniso, box_xy)
    for column in disks_aniso:
        np.testing.assert_array_equal(disks_aniso[column], disks_xy[column], err_msg=column)


# ---------------------------------------------------------------------------------------------
# iso: one strain for both axes, driven by the mean stress


def rectangular_lattice(spacing_x, spacing_y):
    """10 x 10 unit disks (m = 1) at spacings s_x, s_y < 1: contacts along x and y only, with
    sigma_xx = K_N (1 - s_x) / s_y and sigma_yy = K_N (1 - s_y) / s_x (no kinetic part)."""
    return LATTICE.replace(
        "lattice sq $(1.0/0.999^2)",
        f"lattice custom 1.0 a1 {spacing_x} 0 0 a2 0 {spacing_y} 0 a3 0 0 1 basis 0 0 0")


def lattice_stresses(scale, spacing_x, spacing_y):
    """(sigma_xx, sigma_yy) of the lattice with both spacings multiplied by `scale`."""
    sx, sy = scale * spacing_x, scale * spacing_y
    return KN * (1 - sx) / sy, KN * (1 - sy) / sx


@pytest.mark.parametrize("coupling", ["iso", "aniso"])
def test_iso_keeps_the_cell_shape_aniso_balances_each_axis(tmp_path, coupling):
    """A lattice squeezed more along x (s_x = 0.998, s_y = 0.9995: sigma_xx = 20.01, sigma_yy =
    5.01) under P = 10, damped by its contacts (zeta = 0.8).  iso scales both lengths by one
    factor lambda: Lx/Ly stays 0.998/0.9995 at every step, and the cell comes to rest where the
    mean stress (sigma_xx + sigma_yy)/2 of the scaled lattice is P (lambda by root finding on
    the analytic stresses), with sigma_xx != sigma_yy.  aniso brings each axis to P: the
    spacings become equal, s = K_N/(K_N + P)."""
    from scipy.optimize import brentq
    sx0, sy0, pressure = 0.998, 0.9995, 10.0
    script = rectangular_lattice(sx0, sy0) + f"""fix baro all pr/baro {coupling} {pressure} mass 3.0
fix series all ave/time 1 1 1 f_baro[1] f_baro[2] f_baro[5] f_baro[6] file series.txt &
  format " %.17g"
timestep 1e-3
run 3000
print "FINAL $(f_baro[3]:%.17g) $(f_baro[4]:%.17g) $(f_baro[5]:%.17g) $(f_baro[6]:%.17g)"
"""
    run = run_lammps(script, tmp_path)
    rate_x, rate_y, lx, ly = np.loadtxt(run.path("series.txt"))[:, 1:].T
    sxx, syy, lx_end, ly_end = run.printed("FINAL")[0]
    if coupling == "iso":
        np.testing.assert_array_equal(rate_x, rate_y)
        np.testing.assert_allclose(lx / ly, sx0 / sy0, rtol=1e-13)
        scale = brentq(lambda k: 0.5 * sum(lattice_stresses(k, sx0, sy0)) - pressure, 0.99, 1.01)
        assert scale > 1.0   # the mean stress 12.51 exceeds P: the cell grows
        assert lx_end == pytest.approx(10 * scale * sx0, rel=1e-10)
        assert ly_end == pytest.approx(10 * scale * sy0, rel=1e-10)
        np.testing.assert_allclose([sxx, syy], lattice_stresses(scale, sx0, sy0), rtol=1e-6)
        assert 0.5 * (sxx + syy) == pytest.approx(pressure, rel=1e-8)
        assert sxx - syy > 10.0
    else:
        spacing = KN / (KN + pressure)
        np.testing.assert_allclose([lx_end, ly_end], [10 * spacing, 10 * spacing], rtol=1e-10)
        np.testing.assert_allclose([sxx, syy], [pressure, pressure], rtol=1e-7)


# ---------------------------------------------------------------------------------------------
# bad input: each a LAMMPS ERROR naming what is wrong


BAD_INPUT = {
    "unknown keyword": ("fix baro all pr/baro x 1.0 couple xy", "unknown keyword 'couple'"),
    "negative mass": ("fix baro all pr/baro aniso 1.0 mass -2", "mass must be > 0, got -2"),
    "negative cap": ("fix baro all pr/baro aniso 1.0 erate -0.1", "erate (the strain-rate cap)"),
    "z stress in 2D": ("fix baro all pr/baro x 1.0 z 1.0", "keyword 'z' sets a z stress"),
    "no axis": ("fix baro all pr/baro mass 1.0", "no axis is stress controlled"),
    "missing value": ("fix baro all pr/baro x", "keyword 'x' needs a value"),
    "not a number": ("fix baro all pr/baro x high", "Expected floating point"),
    "iso and x": ("fix baro all pr/baro iso 1.0 x 1.0", "the x stress is given twice"),
    "aniso and iso": ("fix baro all pr/baro aniso 1.0 iso 1.0", "'iso' sets both axes"),
    "bad strain": ("fix baro all pr/baro aniso 1.0 strain log",
                   "strain must be 'engineering' or 'true', got 'log'"),
    "bad inertia": ("fix baro all pr/baro aniso 1.0 inertia andersen",
                    "inertia must be 'remap', 'pr' or 'lab', got 'andersen'"),
    "bad cap measure": ("fix baro all pr/baro aniso 1.0 erate 0.05 cap volume",
                        "cap must be 'axis' or 'area', got 'volume'"),
    "bad kinetic": ("fix baro all pr/baro aniso 1.0 kinetic 0",
                    "kinetic must be 'yes' or 'no', got '0'"),
    "missing inertia": ("fix baro all pr/baro aniso 1.0 inertia", "keyword 'inertia' needs a value"),
    "group": ("group half id 1:50\nfix baro half pr/baro aniso 1.0", "group must be 'all'"),
    "non-periodic axis": ("change_box all boundary p f p\nfix baro all pr/baro y 1.0",
                          "the y axis is stress controlled but not periodic"),
    # the boundary changed after the fix was defined: checked again at init
    "boundary made fixed afterwards": (
        "fix baro all pr/baro aniso 0.01\nchange_box all boundary f p p",
        "the x axis is stress controlled but not periodic (boundary ff)"),
    "boundary made shrink-wrapped afterwards (iso)": (
        "fix baro all pr/baro iso 0.01\nchange_box all boundary p s p",
        "the y axis is stress controlled but not periodic (boundary ss)"),
    "another fix changes x": ("fix baro all pr/baro x 1.0\nfix squeeze all deform 1 x scale 0.9",
                              "Must not have multiple fixes change box parameter x"),
    "missing stress variable": ("fix baro all pr/baro aniso v_nothere",
                                "variable nothere for the x stress does not exist"),
    "atom-style stress variable": ("variable q atom x\nfix baro all pr/baro y v_q",
                                   "variable q for the y stress must be equal-style"),
    "stress variable not finite": ("variable q equal 1/0.0\nfix baro all pr/baro aniso v_q",
                                   "Divide by 0"),
    "defined before the integrator": (
        "unfix int\nfix baro all pr/baro aniso 1.0\nfix int all nve/sphere disc",
        "Fix pr/baro must be defined after the time integration fix int"),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUT))
def test_bad_input_is_a_clear_error(tmp_path, case):
    command, message = BAD_INPUT[case]
    run = run_lammps(LATTICE + command + "\nrun 10\n", tmp_path, check=False)
    assert run.returncode != 0
    assert run.error() is not None and message in run.error(), run.error()


@pytest.mark.parametrize("dimension, atoms, message", [
    (3, "create_atoms 1 single 1 1 0", "Fix pr/baro requires 'dimension 2'"),
    (2, "", "the default mass 0.3 sum(m) a/L needs the disks"),
])
def test_bad_scene_is_a_clear_error(tmp_path, dimension, atoms, message):
    script = HEAD_2D.replace("dimension 2", f"dimension {dimension}") + f"""
region box block 0 4 0 4 -0.5 0.5
create_box 1 box
{atoms}
fix baro all pr/baro aniso 1.0
"""
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0
    assert run.error() is not None and message in run.error(), run.error()


# ---------------------------------------------------------------------------------------------
# compaction dynamics: Phi(t) is smooth, with or without the cap


@pytest.mark.parametrize("cap", ["", "erate 0.05"])
def test_compaction_is_smooth_and_monotonic(tmp_path, packing_data, cap):
    """Method 1 without cohesion (P/K_N = 1e-5 at once) from Phi_I = 0.27: the cell shrinks
    without oscillating and without jumps (the change of the 200-step increment stays below 1/3
    of the largest increment). The cap only slows it down.  Not oscillating: no 200-step
    increment of Phi falls below -5 % of the largest one, and Phi ends at its largest value.  A
    jammed force chain that yields can reverse the rate for a moment: measured with the cap,
    eps_dot = -3.6e-4 for one 200-step interval at Phi = 0.7665 (a decrease of 6.6e-5, 2 % of
    the largest increment), with a cell mass 0.2 % lighter than the one this test was first
    written with (0.3 sum(m) a/L, a = the largest diameter, 0.998)."""
    script = packing_scene(packing_data, COHESIONLESS, f"aniso 0.1 {cap}") + """
compute diameter all property/atom diameter
variable disk_area atom PI*c_diameter^2/4
compute solid all reduce sum v_disk_area
variable phi equal c_solid/vol
thermo_style custom step v_phi f_baro[1]
thermo_modify format float %.12g
thermo 200
run 40000
"""
    th = run_lammps(script, tmp_path).thermo()
    phi = th["v_phi"]
    rise = np.diff(phi)
    assert phi[-1] > 0.7
    assert rise.min() > -0.05 * rise.max(), (rise.min(), rise.max())
    assert phi[-1] >= phi.max() - 1e-12
    assert np.max(np.abs(np.diff(rise))) < np.max(rise) / 3
    if cap:
        assert np.max(np.abs(th["f_baro[1]"])) <= 0.05 * (1 + 1e-12)


def test_cell_rate_reaches_the_contact_kinematics(tmp_path):
    """pr/baro publishes Ldot (domain->h_rate, as fix deform does): a touching pair at rest
    in a shrinking cell feels the viscous force of its affine approach, -eta (Ldot/L) dx,
    so the cell's motion is damped by the contacts like any relative motion."""
    zeta, kn = 0.8, 1e4
    script = HEAD_2D + f"""
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single -0.4 0.3 0
create_atoms 1 single 0.59995 0.3 0
set atom * diameter 1.0
set atom * density/disc {4.0 / math.pi}
neighbor 0.2 bin
pair_style cohesive/disk
pair_coeff * * kn {kn} kt {kn} zeta {zeta} mu 0.5 f0 1 d0 1e-3
fix int all nve/sphere disc
fix 2d all enforce2d
fix baro all pr/baro aniso 0.5
timestep 1e-3
run 50
velocity all set 0 0 0
compute pf all pair/local p3
compute nv all reduce sum c_pf inputs local
variable dx equal x[2]-x[1]
thermo_style custom step c_nv
run 0
print "AFFINE $(c_nv:%.17g) $(f_baro[1]:%.17g) $(f_baro[5]:%.17g) $(v_dx:%.17g)"
"""
    nv, eps_dot, length, dx = run_lammps(script, tmp_path).printed("AFFINE")[0]
    assert eps_dot > 0 and dx < 1.0  # compressing, the pair still overlaps
    ldot = -eps_dot * 10.0  # Ldot = -eps_dot L0
    eta = zeta * math.sqrt(4 * kn * 1.0 * 1.0 / 2.0)
    assert nv == pytest.approx(-eta * ldot / length * dx, rel=1e-9)


# ---------------------------------------------------------------------------------------------
# readings of the cell dynamics (strain, inertia, kinetic): the free fall of a cell whose disks
# never touch, against its analytic (or independently integrated) motion

FALL_P, FALL_M, FALL_DT, FALL_STEPS, FALL_SIDE, FALL_DISK_MASS = 0.02, 1.0, 1e-3, 4000, 40.0, 25.0


def free_fall(tmp_path, keywords):
    """60 heavy disks (d = 0.5, m = 25) at rest on a 2-apart grid in the middle of a 40 x 40
    cell under aniso P = 0.02, M = 1, for t = 4: the cell shrinks by 16 % at most and the disks
    stay inside it (no crossing of the boundary) and apart (no contact).  Returns the times,
    the strain rates (x, y), the total peculiar momentum, the initial and final positions and
    the final cell lengths."""
    grid = [(14.0 + 2.0 * i + 0.3 * (j % 2), 15.0 + 2.0 * j) for i in range(6) for j in range(10)]
    atoms = "\n".join(f"create_atoms 1 single {x} {y} 0" for x, y in grid)
    script = HEAD_2D + f"""
region box block 0 {FALL_SIDE} 0 {FALL_SIDE} -0.5 0.5
create_box 1 box
{atoms}
set atom * diameter 0.5
set atom * mass {FALL_DISK_MASS}
neighbor 0.2 bin
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3
fix int all nve/sphere disc
fix 2d all enforce2d
fix baro all pr/baro aniso {FALL_P} mass {FALL_M} {keywords}
timestep {FALL_DT}
variable px equal vcm(all,x)
variable py equal vcm(all,y)
fix series all ave/time 10 1 10 f_baro[1] f_baro[2] v_px v_py f_baro[5] f_baro[6] f_baro[8] &
    file series.txt format " %.17g"
write_dump all custom initial.dump id x y vx vy omegaz modify sort id format float %.16g
run {FALL_STEPS}
print "CELL $(f_baro[5]:%.17g) $(f_baro[6]:%.17g)"
""" + DUMP_FINAL
    run = run_lammps(script, tmp_path)
    series = np.loadtxt(run.path("series.txt"))
    _, initial = final_state(run, "initial.dump")
    _, final = final_state(run)
    return (series[:, 0] * FALL_DT, series[:, 1:3], series[:, 3:5], initial, final,
            run.printed("CELL")[0])


def from_centre_of_mass(state, axis):
    return state[axis] - state[axis].mean()  # equal masses


@pytest.mark.parametrize("keywords", ["", "inertia pr", "kinetic no", "inertia remap strain "
                                      "engineering kinetic yes"])
def test_free_fall_peak_rate_is_sigma_t_over_M(tmp_path, keywords):
    """Disks at rest never touch, the kinetic and contact stresses stay zero: eps_dot = P t/M
    exactly (velocity Verlet is exact under a constant force), L = L0 (1 - P t^2/2M), and the
    disks follow the homogeneous remap: their distances scale with L/L0."""
    t, rates, momentum, initial, final, cell = free_fall(tmp_path, keywords)
    np.testing.assert_allclose(rates, np.outer(FALL_P * t / FALL_M, [1, 1]), rtol=1e-12)
    assert rates.max() == pytest.approx(FALL_P * t[-1] / FALL_M, rel=1e-12)  # the peak
    expected_length = FALL_SIDE * (1 - FALL_P * t[-1] ** 2 / (2 * FALL_M))
    np.testing.assert_allclose(cell, expected_length, rtol=1e-12)
    for axis in ("x", "y"):
        np.testing.assert_allclose(from_centre_of_mass(final, axis),
                                   from_centre_of_mass(initial, axis) * expected_length / FALL_SIDE,
                                   rtol=1e-10)


def test_free_fall_true_strain(tmp_path):
    """strain true: eps_dot = -Ldot/L = P t/M exactly, so L = L0 exp(-P t^2/2M) (to the
    first-order error of L_{n+1} = L_n (1 - dt eps_dot), ~dt eps_dot^2 t/2 = 1.3e-5)."""
    t, rates, _, _, _, cell = free_fall(tmp_path, "strain true")
    np.testing.assert_allclose(rates, np.outer(FALL_P * t / FALL_M, [1, 1]), rtol=1e-12)
    np.testing.assert_allclose(cell, FALL_SIDE * math.exp(-FALL_P * t[-1] ** 2 / (2 * FALL_M)),
                               rtol=3e-5)
    # the same rates shrink the cell less than in engineering strain (exp(-e) > 1 - e)
    assert cell[0] > FALL_SIDE * (1 - FALL_P * t[-1] ** 2 / (2 * FALL_M)) * (1 + 1e-2)


def lab_free_fall_rates(initial, t_end, times):
    """The free fall of inertia lab integrated independently (scipy): the disks stay at rest in
    the lab, so their peculiar velocities are u_a = -(Ldot_a/L_a)(x_a - c_a), their kinetic
    stress is (eps_dot_a/(1 - eps_a))^2 I_a / A with I_a = sum m (x_a - c_a)^2 constant and
    A = A0 (1 - eps_x)(1 - eps_y), and M eps_a'' = P - that stress."""
    from scipy.integrate import solve_ivp
    inertia = [FALL_DISK_MASS * (from_centre_of_mass(initial, a) ** 2).sum() for a in ("x", "y")]
    area0 = FALL_SIDE ** 2

    def rhs(_, y):
        eps, rate = y[:2], y[2:]
        area = area0 * (1 - eps[0]) * (1 - eps[1])
        kinetic = (rate / (1 - eps)) ** 2 * np.array(inertia) / area
        return np.concatenate([rate, (FALL_P - kinetic) / FALL_M])

    sol = solve_ivp(rhs, (0, t_end), [0, 0, 0, 0], t_eval=times, rtol=1e-11, atol=1e-13)
    return sol.y[2:].T


@pytest.mark.parametrize("kinetic", ["yes", "no"])
def test_free_fall_lab_inertia_keeps_the_disks_at_rest(tmp_path, kinetic):
    """inertia lab: Newton's law in the lab for disks at rest with no force: they do not move
    while the cell shrinks around them (their distances stay, to the first-order error of the
    frame term: Lddot one step old, u at the half step), the total peculiar momentum stays zero (the frame's fixed point is the
    centre of mass), and the cell obeys M eps'' = P - (kinetic stress of the disks' peculiar
    velocities), integrated independently: the strain rate saturates below P t/M.  With
    'kinetic no' the cell falls as P t/M."""
    t, rates, momentum, initial, final, cell = free_fall(tmp_path, f"inertia lab kinetic {kinetic}")
    assert cell[0] < 0.9 * FALL_SIDE
    for axis in ("x", "y"):  # measured drift 4e-5 of the distance at dt = 1e-3 ('kinetic yes')
        np.testing.assert_allclose(from_centre_of_mass(final, axis),
                                   from_centre_of_mass(initial, axis), rtol=1e-4)
    assert np.abs(momentum).max() < 1e-12
    if kinetic == "no":
        np.testing.assert_allclose(rates, np.outer(FALL_P * t / FALL_M, [1, 1]), rtol=1e-12)
        return
    expected = lab_free_fall_rates(initial, t[-1], t)
    np.testing.assert_allclose(rates[10:], expected[10:], rtol=2e-3)
    # the peak, well below the remap's P t/M: the kinetic stress of the swept disks brakes it
    assert rates[-1].max() == pytest.approx(expected[-1].max(), rel=2e-3)
    assert rates.max() < 0.8 * FALL_P * t[-1] / FALL_M


def test_reading_keywords_at_their_defaults_are_bit_for_bit_the_default(tmp_path, packing_data):
    cell, state = compaction(tmp_path / "default", packing_data)
    cell_k, state_k = compaction(tmp_path / "keywords", packing_data,
                                 baro="aniso 0.1 strain engineering inertia remap kinetic yes")
    np.testing.assert_array_equal(cell_k, cell)
    for k in ("x", "y", "vx", "vy", "omegaz"):
        np.testing.assert_array_equal(state_k[1][k], state[1][k])


@pytest.mark.parametrize("keywords", ["inertia pr", "inertia lab", "strain true", "kinetic no",
                                      "inertia lab strain true erate 0.05"])
def test_every_reading_compacts_a_packing_on_one_or_two_ranks(tmp_path, packing_data, keywords):
    """Each reading runs into the contacts (the cell shrinks, compaction() checks), and the same
    on 2 ranks (the centre of mass of 'lab' is reduced over ranks)."""
    # lab: the kinetic stress of the disks the images sweep brakes the cell (L/L0 = 0.91 here)
    cell1, state1 = compaction(tmp_path / "np1", packing_data, baro=f"aniso 0.1 {keywords}",
                               shrunk_below=0.95)
    cell2, state2 = compaction(tmp_path / "np2", packing_data, nprocs=2,
                               baro=f"aniso 0.1 {keywords}", shrunk_below=0.95)
    np.testing.assert_allclose(cell2, cell1, rtol=1e-10, atol=1e-12)
    assert_same_state(state2, state1, rtol=1e-10)


def test_a_stress_given_as_a_variable_is_that_number(tmp_path, packing_data):
    """'aniso v_p' with an equal-style variable p = 0.1 is the trajectory of 'aniso 0.1', bit for
    bit; vector element 7 is the imposed mean stress."""
    finals = []
    for label, baro in (("number", "aniso 0.1"), ("variable", "aniso v_p")):
        script = "variable p equal 0.1\n" + packing_scene(packing_data, COHESIONLESS, baro) + \
            "thermo_style custom step f_baro[7]\nthermo 500\nrun 2000\n" + DUMP_FINAL
        run = run_lammps(script, tmp_path / label)
        assert np.all(run.thermo()["f_baro[7]"] == 0.1)
        finals.append(final_state(run))
    for k in finals[0][1]:
        assert np.array_equal(finals[0][1][k], finals[1][1][k]), k


@pytest.mark.parametrize("coupling", ["aniso", "iso", "x"])
def test_a_stress_ramp_is_imposed_step_by_step(tmp_path, packing_data, coupling):
    """variable p equal ramp(0.01,0.05) (fix npt's Pstart Pstop): the imposed stress the fix
    uses (element 7, and the criterion's P_I) is the ramp's value at every step."""
    baro = f"{coupling} v_p" + (" y 0.01" if coupling == "x" else "")
    script = "variable p equal ramp(0.01,0.05)\n" + packing_scene(
        packing_data, COHESIONLESS, baro) + """variable expected equal ramp(0.01,0.05)
thermo_style custom step f_baro[7] v_expected
thermo_modify format float %.15g
thermo 100
run 2000
"""
    th = run_lammps(script, tmp_path).thermo()
    expected = th["v_expected"] if coupling != "x" else (th["v_expected"] + 0.01) / 2
    assert np.allclose(th["f_baro[7]"], expected, rtol=1e-12, atol=1e-15)
    assert th["f_baro[7]"][-1] == pytest.approx(0.05 if coupling != "x" else 0.03)
