// The benchmarks' pool of releases: random immobilizing grasps and a releasing direction each.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "ics/kernel/max_ics.hpp"
#include "oracle.hpp"

namespace ics::bench {

struct Release {
  kernel::Scene scene;
  int k;
  kernel::Vec2 dir;
};

/// 3..12-gons, random immobilizing grasps (r = 0 and 0.03), releasing directions (seeded): 48.
inline std::vector<Release> release_pool() {
  using namespace ics::kernel;
  std::mt19937 rng(1213);
  std::uniform_real_distribution<double> U(-1, 1), A(-M_PI / 2 + 0.2, M_PI / 2 - 0.2);
  std::vector<Release> out;
  while (out.size() < 48) {
    Scene s;
    s.polygon = ics::oracle::random_convex_polygon(rng, 3 + static_cast<int>(out.size()) % 10);
    s.object_pose = {U(rng), U(rng), M_PI * U(rng)};
    if (!ics::oracle::random_immobilizing_grasp(rng, s, out.size() % 2 ? 0.0 : 0.03)) continue;
    const int k = static_cast<int>(rng() % 3);
    const Vec2 outward = -rotate(s.object_pose.theta, inward_normal(s.polygon, s.contact_edges[k]));
    // One direction, drawn once: the one checked is the one benchmarked (they were two draws).
    const Vec2 dir = rotate(A(rng), outward);
    if (max_ics(s, k, dir).status != MaxIcsStatus::Ok) continue;
    out.push_back({s, k, dir});
  }
  return out;
}

}  // namespace ics::bench
