// The jam margin's harmonic lower bound (kernel/src/complete_internal.hpp), which the walks step by:
// never above the margin at any orientation, equal to it where the fit has three active contacts,
// and its closed-form step ends where the bound reaches the target.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "complete_internal.hpp"
#include "oracle.hpp"

using namespace ics;
using kernel::Vec2;
using kernel::complete_detail::bound_step;
using kernel::complete_detail::jam_bound;
using kernel::complete_detail::JamBound;

namespace {
/// Random immobilizing grasps (3..12-gons, r = 0 or 0.05), each disc then moved by up to 0.1
/// diameters: holes, jams and pairs apart, at random poses.
std::vector<kernel::Scene> loosened_grasps(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<kernel::Scene> out;
  for (int trial = 0; static_cast<int>(out.size()) < count; ++trial) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 10);
    s.object_pose = {U(rng), U(rng), M_PI * U(rng)};
    if (!oracle::random_immobilizing_grasp(rng, s, trial % 2 ? 0.0 : 0.05)) continue;
    const double d = kernel::diameter(s.polygon);
    for (Vec2& q : s.discs) q += 0.1 * d * Vec2(U(rng), U(rng));
    out.push_back(s);
  }
  return out;
}
}  // namespace

TEST_CASE("jam bound: below the jam margin at every orientation, the margin itself at three active contacts",
          "[kernel][complete]") {
  std::mt19937 rng(2112);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0, tight = 0;
  for (const kernel::Scene& s : loosened_grasps(30, 2111)) {
    const kernel::CompleteSlices sl(s);
    const double d = sl.diameter();
    for (int k = 0; k < 6; ++k) {
      const double theta = M_PI * U(rng);
      kernel::OffsetFit fit;
      const double j = sl.jam_margin(theta, &fit);
      const JamBound b = jam_bound(sl, theta, fit);
      if (!b.valid) continue;
      ++checked;
      for (int m = 0; m <= 720; ++m) {
        const double th = theta + 2 * M_PI * m / 720;
        INFO("theta " << theta << " at " << th);
        CHECK(b.at(th) <= sl.jam_margin(th) + 1e-12 * d);
      }
      // Three active contacts (each disc at the fit's value from its nearest feature).
      int active = 0;
      for (int i = 0; i < 3; ++i) {
        const Vec2 x = kernel::rotate(-theta, sl.discs()[i]) - fit.u;
        if (std::abs(kernel::signed_distance(sl.polygon(), x) - fit.s) < 1e-12 * d) ++active;
      }
      if (active == 3) {
        CHECK(b.at(theta) == Approx(j).margin(1e-11 * d));
        ++tight;
      }
    }
  }
  CHECK(checked > 120);
  CHECK(tight > 30);
}

TEST_CASE("jam bound: a step stays above the target and ends at its first crossing", "[kernel][complete]") {
  std::mt19937 rng(2113);
  std::uniform_real_distribution<double> U(-1, 1), F(0, 1);
  int crossings = 0;
  for (const kernel::Scene& s : loosened_grasps(20, 2114)) {
    const kernel::CompleteSlices sl(s);
    const double d = sl.diameter();
    for (int k = 0; k < 10; ++k) {
      const double theta = M_PI * U(rng), sigma = k % 2 ? 1.0 : -1.0, length = 2 * M_PI * F(rng);
      kernel::OffsetFit fit;
      sl.jam_margin(theta, &fit);
      const JamBound b = jam_bound(sl, theta, fit);
      if (!b.valid) continue;
      const double target = b.at(theta) - 0.2 * d * F(rng);
      const double t = bound_step(b, theta, sigma, target, length);
      REQUIRE(t >= 0);
      REQUIRE(t <= length);
      for (int m = 0; m < 400; ++m) CHECK(b.at(theta + sigma * t * m / 400) > target);
      if (t < length) {
        ++crossings;
        // Just past where it stopped the bound is at the target or below (the first crossing).
        CHECK(b.at(theta + sigma * (t * (1 + 1e-6) + 1e-12)) <= target + 1e-9 * d);
      }
      // Not above the target where it starts: no step.
      CHECK(bound_step(b, theta, sigma, b.at(theta) + 1e-6 * d, length) == 0.0);
    }
  }
  CHECK(crossings > 50);
}
