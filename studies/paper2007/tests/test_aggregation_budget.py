"""The report's budget of a slow aggregation: a capped aggregation's power-law decay
extrapolated to one aggregate (cohesive_disk.aggregation_rate), its steps and core-hours."""
import math

import numpy as np
import pytest

import report
from cohesive_disk import aggregation_rate


def law(t, a=400.0, t0=10.0, z=0.8):
    """A cluster-cluster aggregation's count of aggregates, n = a (t/t0)^-z, at least 1."""
    return max(1, int(round(a * (t / t0) ** -z)))


def test_report_budgets_a_capped_aggregation_from_its_rate():
    t = np.linspace(10.0, 2000.0, 200)
    series = [[float(x), law(x)] for x in t]
    capped = dict(case="v0scanA_slow", seed=1, method=2, series="V0A", v0=0.095, N=1400,
                  error="STOP: the aggregation stage reached its cap (agg_max_steps 1000)",
                  aggregation=dict(step=200000, time=2000.0), wall_s=100.0, nprocs=1,
                  aggregates_series=series)
    done = dict(capped, case="v0scanA_fast", v0=95.0, error=None,
                aggregates_series=[[10.0, 5], [20.0, 1], [30.0, 1]])
    text = report.aggregation_budget([capped, done], None, [1e-7])
    slow = [line for line in text.splitlines() if line.startswith("| v0scanA_slow")][0]
    cells = [c.strip() for c in slow.split("|")[1:-1]]
    proj = aggregation_rate.projected_time([tuple(row) for row in series])
    assert cells[3] == "capped: 6 at 2000 T0"
    assert float(cells[6]) == pytest.approx(proj["time_one"], rel=1e-3)
    assert proj["time_one"] == pytest.approx(10.0 * 400.0 ** (1 / 0.8), rel=0.15)
    steps = float(cells[7])                                   # dt = 2000 / 200000 = 0.01
    assert steps == pytest.approx((proj["time_one"] - 2000.0) / 0.01, rel=0.01)
    # at the sample's own 100 s / 200000 steps
    assert float(cells[8]) == pytest.approx(steps * 100.0 / 200000 / 3600, abs=0.06)
    fast = [line for line in text.splitlines() if line.startswith("| v0scanA_fast")][0]
    assert "| one aggregate | 20 |" in fast
    assert math.isfinite(float(cells[5]))
