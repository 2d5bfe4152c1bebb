"""fix pr/baro's peak strain rates (vector elements 9 and 10) are those of the current run:
they start again at every run's setup, so that a stage's CELLRATE line is its own."""
import numpy as np
import pytest

from cohesive_disk.istate import make_istate, write_data
from lammps_runner import HEAD_2D, requires_lammps, run_lammps

pytestmark = requires_lammps


def test_peak_rates_start_again_with_each_run(tmp_path):
    """A loose cohesionless packing compacted under P/K_N = 1e-5: the first run's cell moves
    fast (the collapse), the second, from the nearly compacted state, slowly.  The second
    run's peaks must be those of its own steps (below half the first's), and match the largest
    rate recorded step by step during it (an independent maximum, from fix ave/time)."""
    pos, diam, side = make_istate(100, 0.5, 3)
    write_data(tmp_path / "istate.data", pos, diam, side)
    script = HEAD_2D + """
read_data istate.data
neighbor 0.1 bin
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 0 d0 0
fix int all nve/sphere disc
fix 2d all enforce2d
fix baro all pr/baro aniso 0.1
timestep 4e-4
thermo_style custom step f_baro[9] f_baro[10]
run 40000
print "PEAK1 $(f_baro[9]:%.17g) $(f_baro[10]:%.17g)"
variable rate_x equal abs(f_baro[1])
variable rate_y equal abs(f_baro[2])
variable rate_area equal abs(f_baro[8])
variable rate_axis equal ternary(v_rate_x>v_rate_y,v_rate_x,v_rate_y)
fix track all ave/time 1 1 1 v_rate_axis v_rate_area file rates.txt format " %.17g"
run 5000
print "PEAK2 $(f_baro[9]:%.17g) $(f_baro[10]:%.17g)"
"""
    run = run_lammps(script, tmp_path)
    assert run.returncode == 0, run.error()
    first, second = run.printed("PEAK1")[0], run.printed("PEAK2")[0]
    assert second[0] < 0.5 * first[0] and second[1] < 0.5 * first[1], (first, second)
    rates = np.loadtxt(run.path("rates.txt"))
    # fix ave/time samples at the end of each step; the fix's peak also sees the rate after
    # the first half kick of a step, so it may exceed that maximum a little, never fall below
    for peak, column in ((second[0], 1), (second[1], 2)):
        assert rates[:, column].max() * (1 - 1e-12) <= peak <= 1.1 * rates[:, column].max()
