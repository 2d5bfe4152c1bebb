// cd-bench-core-latency: how long one cache line takes to go from one core to another and back.
//
// Two threads, pinned to two CPUs, hand a counter back and forth through one cache line; the
// time per round trip is what every shared-memory MPI message between two ranks on those
// cores pays at least (the transport's flags and data move the same way).  On a virtual
// machine the host decides where the virtual CPUs run: when it places them on cores that share
// a cache the round trip is short, when it places them far apart it is several times longer,
// and it can move them at any moment.  A 2-rank benchmark that prints this number before and
// after each run says which of the two machines it measured (bench/README.md).
//
//     build/bin/cd-bench-core-latency [cpu_a cpu_b [round_trips]]    (default 0 1 200000)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

// the line both threads write: nothing else shares it
struct alignas(64) Line {
  std::atomic<long> value{0};
};

bool pin_to(int cpu)
{
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

}    // namespace

int main(int argc, char **argv)
{
  const int cpu_a = argc > 2 ? std::atoi(argv[1]) : 0;
  const int cpu_b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long trips = argc > 3 ? std::atol(argv[3]) : 200000;
  if (trips <= 0) {
    std::fprintf(stderr, "cd-bench-core-latency: round_trips must be > 0, got %s\n", argv[3]);
    return 2;
  }
  Line line;
  bool pinned_b = true;
  // the partner answers each odd value with the next even one
  std::thread partner([&] {
    pinned_b = pin_to(cpu_b);
    for (long k = 1; k <= trips; k++) {
      while (line.value.load(std::memory_order_acquire) != 2 * k - 1) {
      }
      line.value.store(2 * k, std::memory_order_release);
    }
  });
  const bool pinned_a = pin_to(cpu_a);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 1; k <= trips; k++) {
    line.value.store(2 * k - 1, std::memory_order_release);
    while (line.value.load(std::memory_order_acquire) != 2 * k) {
    }
  }
  const auto end = std::chrono::steady_clock::now();
  partner.join();
  if (!pinned_a || !pinned_b) {
    std::fprintf(stderr, "cd-bench-core-latency: cannot pin threads to CPUs %d and %d\n", cpu_a,
                 cpu_b);
    return 2;
  }
  std::printf("%.1f ns per round trip (CPUs %d and %d, %ld round trips)\n",
              std::chrono::duration<double, std::nano>(end - start).count() / trips, cpu_a, cpu_b,
              trips);
  return 0;
}
