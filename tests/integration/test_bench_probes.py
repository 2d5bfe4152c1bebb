"""The benchmarks' machine probes: cd-bench-core-latency (a cache line's round trip between two
CPUs) and libcd-mpi-calls.so's time series (CD_MPI_CALLS_EVERY), which bench/README.md uses to
say which machine a 2-rank measurement ran on.

The probes are not built by default (-D COHESIVE_DISK_BENCH_PROBES=ON builds them into build/):
where build/ has none, the module builds them alone into a temporary folder (`cmake -S bench`,
about 3 s), and skips, saying why, when that cannot be done (no cmake, no MPI)."""
import os
import re
import shutil
import subprocess

import pytest

from lammps_runner import BUILD, ENV, ROOT


def probes_in(folder):
    return (os.path.join(folder, "bin", "cd-bench-core-latency"),
            os.path.join(folder, "lib", "libcd-mpi-calls.so"),
            os.path.join(folder, "bin", "cd-bench-mpi-exchange"))


@pytest.fixture(scope="module")
def probes(tmp_path_factory):
    """(core latency, MPI calls library, MPI exchange): build/'s, else built alone here."""
    if all(os.path.exists(p) for p in probes_in(BUILD)):
        return probes_in(BUILD)
    if shutil.which("cmake") is None:
        pytest.skip("the probes are not built (-D COHESIVE_DISK_BENCH_PROBES=ON) and cmake is "
                    "missing to build them here")
    folder = str(tmp_path_factory.mktemp("bench_probes"))
    for cmd in (["cmake", "-S", os.path.join(ROOT, "bench"), "-B", folder,
                 "-DCMAKE_BUILD_TYPE=Release"], ["cmake", "--build", folder, "-j2"]):
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        if proc.returncode != 0:
            pytest.skip(f"the probes are not built (-D COHESIVE_DISK_BENCH_PROBES=ON) and "
                        f"building them alone failed: {(proc.stdout + proc.stderr)[-400:]}")
    return probes_in(folder)


def test_core_latency_prints_a_round_trip_and_rejects_bad_arguments(probes):
    probe = probes[0]
    if not {0, 1} <= os.sched_getaffinity(0):
        pytest.skip("CPUs 0 and 1 are not both available to this process")
    out = subprocess.run([probe, "0", "1", "20000"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    m = re.fullmatch(r"(\S+) ns per round trip \(CPUs 0 and 1, 20000 round trips\)\n", out.stdout)
    assert m, out.stdout
    # a round trip through another core's cache: more than a few cycles, less than a millisecond
    assert 1.0 < float(m.group(1)) < 1e6
    bad = subprocess.run([probe, "0", "1", "0"], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "round_trips must be > 0" in bad.stderr


def test_mpi_calls_time_series_adds_up_to_the_totals(probes):
    _, calls, exchange = probes
    env = dict(ENV, CD_MPI_CALLS_EVERY="0.002")
    cmd = ["mpirun", "-np", "2", "--oversubscribe", "-x", f"LD_PRELOAD={calls}", "-x",
           "CD_MPI_CALLS_EVERY", exchange, "2000"]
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
