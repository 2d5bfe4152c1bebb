/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the hot loops compiled twice, for any x86-64 and for AVX2, the one the
   processor can run chosen at run time.

   A hot loop (the pair kernel, the integrator's passes) is written once, as a function marked
   COHESIVE_DISK_BODY (always inlined, below), and called from two thin wrappers: one compiled
   for the plugin's target, one marked COHESIVE_DISK_AVX2 (GCC's and Clang's target attribute),
   which gets the VEX three-operand encoding and so spares the register copies and spills of
   SSE2's two-operand one.  The arithmetic is the same: AVX2 brings no fused multiply-add (FMA is
   a feature of its own, and the plugin is built with -ffp-contract=off besides), and every
   operation is the same IEEE operation in both, so results do not depend on the processor
   (tests/integration/test_hot_loops.py runs both on the same scenes).

   use_avx2(): whether the processor has AVX2, unless the environment sets
   COHESIVE_DISK_PORTABLE to anything but 0 (the portable code everywhere: a check, or a
   processor the test got wrong).  CMake's -D COHESIVE_DISK_AVX2=OFF, or a compiler or processor
   family without the target attribute, builds the portable code alone.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_HOT_H
#define COHESIVE_DISK_HOT_H

#include <cstdlib>
#include <cstring>

// A loop body, and what it calls once per pair (interact()), inlined whatever the inliner's
// budget: with two builds the plugin has twice the functions, and GCC then stopped inlining
// interact() into a third of the kernels (an out-of-line call, its result returned through
// memory: the pair loop of a cell under fix pr/baro ran twice as slow).
#if defined(__GNUC__) || defined(__clang__)
#define COHESIVE_DISK_BODY __attribute__((always_inline)) inline
#else
#define COHESIVE_DISK_BODY inline
#endif

// A condition a hot loop almost never meets: its branch laid out of the way (a value computed
// once per neighbor list build, ListPair::motion(); without the hint GCC's layout cost the
// jammed packing's pair loop 3 %).
#if defined(__GNUC__) || defined(__clang__)
#define COHESIVE_DISK_RARELY(condition) __builtin_expect(static_cast<bool>(condition), false)
#else
#define COHESIVE_DISK_RARELY(condition) (condition)
#endif

// clang-format off
#if defined(COHESIVE_DISK_AVX2_VARIANT) && (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define COHESIVE_DISK_HAS_AVX2_BUILD 1
#define COHESIVE_DISK_AVX2 __attribute__((target("avx2")))
#else
#define COHESIVE_DISK_HAS_AVX2_BUILD 0
#define COHESIVE_DISK_AVX2
#endif
// clang-format on

namespace CohesiveDisk {

constexpr bool AVX2_VARIANT = COHESIVE_DISK_HAS_AVX2_BUILD != 0;

inline bool use_avx2()
{
#if COHESIVE_DISK_HAS_AVX2_BUILD
  const char *portable = std::getenv("COHESIVE_DISK_PORTABLE");
  if (portable && *portable && std::strcmp(portable, "0") != 0) return false;
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

}    // namespace CohesiveDisk

#endif
