"""The benchmarks' machine probes: cd-bench-core-latency (a cache line's round trip between two
CPUs) and libcd-mpi-calls.so's time series (CD_MPI_CALLS_EVERY), which bench/README.md uses to
say which machine a 2-rank measurement ran on."""
import os
import re
import subprocess

import pytest

from lammps_runner import BUILD, ENV

PROBE = os.path.join(BUILD, "bin", "cd-bench-core-latency")
CALLS = os.path.join(BUILD, "lib", "libcd-mpi-calls.so")
EXCHANGE = os.path.join(BUILD, "bin", "cd-bench-mpi-exchange")


@pytest.mark.skipif(not os.access(PROBE, os.X_OK), reason="cd-bench-core-latency not built")
def test_core_latency_prints_a_round_trip_and_rejects_bad_arguments():
    if not {0, 1} <= os.sched_getaffinity(0):
        pytest.skip("CPUs 0 and 1 are not both available to this process")
    out = subprocess.run([PROBE, "0", "1", "20000"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    m = re.fullmatch(r"(\S+) ns per round trip \(CPUs 0 and 1, 20000 round trips\)\n", out.stdout)
    assert m, out.stdout
    # a round trip through another core's cache: more than a few cycles, less than a millisecond
    assert 1.0 < float(m.group(1)) < 1e6
    bad = subprocess.run([PROBE, "0", "1", "0"], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "round_trips must be > 0" in bad.stderr


@pytest.mark.skipif(not (os.path.exists(CALLS) and os.access(EXCHANGE, os.X_OK)),
                    reason="libcd-mpi-calls.so or cd-bench-mpi-exchange not built")
def test_mpi_calls_time_series_adds_up_to_the_totals():
    env = dict(ENV, CD_MPI_CALLS_EVERY="0.002")
    cmd = ["mpirun", "-np", "2", "--oversubscribe", "-x", f"LD_PRELOAD={CALLS}", "-x",
           "CD_MPI_CALLS_EVERY", EXCHANGE, "2000"]
    out = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    for rank in (0, 1):
        series = re.findall(rf"^cd-mpi-calls-every rank {rank} t\s+(\S+) s Send\s+(\d+) calls"
                            rf"\s+\S+ us/call Allreduce\s+(\d+) calls", out.stderr, re.M)
        total = re.search(rf"^cd-mpi-calls rank {rank} Send\s+(\d+) calls", out.stderr, re.M)
        reduce_total = re.search(rf"^cd-mpi-calls rank {rank} Allreduce\s+(\d+) calls",
                                 out.stderr, re.M)
        assert series and total and reduce_total, out.stderr
        assert len(series) >= 3, out.stderr    # several intervals, not just the last
        times = [float(t) for t, _, _ in series]
        assert times == sorted(times)
        # every call falls in exactly one interval (the last one reported at MPI_Finalize)
        assert sum(int(n) for _, n, _ in series) == int(total.group(1))
        assert sum(int(n) for _, _, n in series) == int(reduce_total.group(1))
