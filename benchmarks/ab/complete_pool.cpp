// A/B driver: the complete MaxICS on the pool of bench_complete.cpp, built against two kernel trees.
// Not part of the build. Usage (from the repository's root, OLD and NEW two copies of kernel/src):
//   g++ -O2 -DNDEBUG -std=c++17 -Ikernel/include -Itests/support -Ibenchmarks -I/usr/include/eigen3 \
//       benchmarks/ab/complete_pool.cpp OLD/*.cpp tests/support/oracle.cpp -o pool_old   (and NEW)
// then run them alternately (docs/bench-2026-12-21/walk-bound-ab-48.txt).
#include <chrono>
#include <cstdio>
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"
#include "release_pool.hpp"
using namespace ics::kernel;
int main() {
  const std::vector<ics::bench::Release> pool = ics::bench::release_pool();
  long ev = 0;
  double sum = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (const auto& in : pool) {
    const CompleteMaxIcs m = max_ics_complete(in.scene, in.k, in.dir);
    ev += m.evaluations;
    sum += m.max_ics;
  }
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("pool: %.1f ms, %ld jam margins, sum of MaxICS %.12f\n", dt * 1e3, ev, sum);
}
