"""The aggregation rate of method 2 (cohesive_disk.aggregation_rate): the count of aggregates
read from the logs of a sample's parts, a power law fitted to its late decay and extrapolated
to one aggregate."""
import math

import numpy as np
import pytest

from cohesive_disk import aggregation_rate

HEADER = ("   Step          Time          v_phi           v_z          c_eq[1]        c_eq[2]        "
          "c_eq[3]        c_eq[4]          c_eq       v_aggregates       v_lx           v_ly\n")


def table(rows):
    """A thermo table of in.method2's aggregation stage: (step, time, aggregates) rows."""
    body = "".join(f"{s} {t} 0.36 2.0 0.1 0.01 0 1e-7 0 {n} 42.3 42.3\n" for s, t, n in rows)
    return HEADER + body + "Loop time of 1.0 on 1 procs for 100 steps with 1400 atoms\n\n"


def law(t, a=400.0, t0=10.0, z=0.8):
    return max(1, int(round(a * (t / t0) ** -z)))


def test_series_is_the_aggregation_stage_across_parts():
    """Part 1 aggregates to its cap; part 2 continues from the restart (repeating the cap's last
    row) and ends the stage (EQUILIBRIUM AGGREGATE, its time to 8 digits where thermo prints 6);
    the P* = 0 table after it is not part of the aggregation."""
    part1 = table([(k * 100, k * 10.0, law(max(k * 10.0, 10.0))) for k in range(0, 11)])
    part2 = (table([(k * 100, k * 10.0, law(k * 10.0)) for k in range(10, 21)])
             + "EQUILIBRIUM AGGREGATE 2000 199.99999 0.36 2.0 1e-4 1e-5 0 1e-9 1 1 3\n"
             + table([(k * 100, k * 10.0, 3) for k in range(21, 25)]))
    series = aggregation_rate.aggregation_series(part1 + part2)
    times = [t for t, _ in series]
    assert times == [k * 10.0 for k in range(0, 21)]       # strictly increasing, to 200
    assert series[-1] == (200.0, law(200.0))


def test_power_law_is_recovered_and_extrapolated_to_one_aggregate():
    t = np.linspace(10.0, 2000.0, 400)
    series = [(float(x), law(x)) for x in t]          # 400 (t/10)^-0.8: 6 at t = 2000
    proj = aggregation_rate.projected_time(series)
    assert proj["exponent"] == pytest.approx(0.8, rel=0.05)
    assert proj["time_one"] == pytest.approx(10.0 * 400.0 ** (1 / 0.8), rel=0.15)
    assert proj["aggregates_end"] == series[-1][1] and proj["time_end"] == 2000.0
    # thinned for a record, the projection is about the same
    thin = aggregation_rate.thinned(series, points=60)
    assert len(thin) <= 61 and thin[-1] == series[-1]
    assert aggregation_rate.projected_time(thin)["time_one"] == pytest.approx(
        proj["time_one"], rel=0.05)
    # a count that does not fall has no projection; one that reached 1 needs none
    assert aggregation_rate.projected_time([(float(k), 7) for k in range(1, 20)]) is None
    assert aggregation_rate.time_first_one(series[:-1] + [(2100.0, 1)]) == 2100.0
