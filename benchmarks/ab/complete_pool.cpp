// A/B driver: the complete MaxICS on the pool of bench_complete.cpp, built against two kernel trees.
// Not part of the build. Usage (from the repository's root, OLD and NEW two copies of kernel/src):
//   g++ -O2 -DNDEBUG -std=c++17 -Ikernel/include -Itests/support -I/usr/include/eigen3 \
//       benchmarks/ab/complete_pool.cpp OLD/*.cpp tests/support/oracle.cpp -o pool_old   (and NEW)
// then run them alternately (docs/bench-2026-12-21/walk-bound-ab-48.txt).
#include <chrono>
#include <cstdio>
#include <random>
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"
#include "oracle.hpp"
using namespace ics::kernel;
int main() {
  std::mt19937 rng(1213);
  std::uniform_real_distribution<double> U(-1, 1), A(-M_PI / 2 + 0.2, M_PI / 2 - 0.2);
  struct In { Scene s; int k; Vec2 d; };
  std::vector<In> pool;
  while (pool.size() < 48) {
    Scene s;
    s.polygon = ics::oracle::random_convex_polygon(rng, 3 + static_cast<int>(pool.size()) % 10);
    s.object_pose = {U(rng), U(rng), M_PI * U(rng)};
    if (!ics::oracle::random_immobilizing_grasp(rng, s, pool.size() % 2 ? 0.0 : 0.03)) continue;
    const int k = static_cast<int>(rng() % 3);
    const Vec2 outward = -rotate(s.object_pose.theta, inward_normal(s.polygon, s.contact_edges[k]));
    const Vec2 dir = rotate(A(rng), outward);
    if (max_ics(s, k, dir).status != MaxIcsStatus::Ok) continue;
    pool.push_back({s, k, dir});
  }
  long ev = 0; double sum = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (const In& in : pool) { auto m = max_ics_complete(in.s, in.k, in.d); ev += m.evaluations; sum += m.max_ics; }
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printf("pool: %.1f ms, %ld jam margins, sum of MaxICS %.12f\n", dt * 1e3, ev, sum);
}
