// The certifier's floating-point check of every reachable part of the hole (squeeze_check.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "../../certify/src/squeeze_check.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/kernel/complete.hpp"
#include "one_step.hpp"

using namespace ics;
using kernel::Vec2;
using oracle::scene_before_step;

TEST_CASE("squeeze check: a closing move that crushes one part of a split hole is seen, the other part alone is not",
          "[certify][complete]") {
  // The nonagon plan of test_complete_certify ("... the kernel's walk dropped a reachable hole"):
  // at step 9 the object's hole is in two parts (about -0.52 and 1.85 rad); disc 1's move crushes
  // the second at 0.6..0.9 of the move (jam-margin grid, tests/kernel).
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-squeezes-split-hole.json");
  const kernel::Scene before = scene_before_step(plan, 9);
  kernel::Scene after = before;
  after.discs[1] = {plan.steps[9].to[0].value, plan.steps[9].to[1].value};
  const kernel::CompleteCage a = kernel::hole_interval(before, -0.52), b = kernel::hole_interval(before, 1.85);
  REQUIRE(a.caged());
  REQUIRE(b.caged());
  // Both parts: the squeeze, inside the move, at the second part.
  std::optional<kernel::ReachableSet> both = kernel::ReachableSet{{{a.lo, a.hi}, {b.lo, b.hi}}};
  const certify::complete::SqueezeCheck crushed = certify::complete::check_reachable_parts(before, after, 1, -0.52, both);
  CHECK(crushed.squeezed);
  CHECK(crushed.s > 0.5);
  CHECK(crushed.s < 0.95);
  CHECK(std::abs(crushed.theta - 1.85) < 0.3);
  // The first part alone lives through the move: no squeeze, and the set at the end is what is
  // left of it: the move closes disc 1 onto an immobilizing grasp, so a sliver (a hole within the
  // walk's tolerance) inside the part at the start.
  std::optional<kernel::ReachableSet> one = kernel::ReachableSet{{{a.lo, a.hi}}};
  const certify::complete::SqueezeCheck kept = certify::complete::check_reachable_parts(before, after, 1, -0.52, one);
  CHECK_FALSE(kept.squeezed);
  CHECK_FALSE(kept.restarted);
  REQUIRE(one);
  REQUIRE(one->intervals.size() == 1);
  const auto& I = one->intervals[0];
  INFO("the part at the start [" << a.lo << ", " << a.hi << "], at the end [" << I[0] << ", " << I[1] << "]");
  CHECK(I[1] - I[0] < 0.02);
  CHECK(I[1] - I[0] < a.hi - a.lo);
  CHECK(std::abs(0.5 * (I[0] + I[1]) + 0.52) < 0.02);
  // A disc that does not move changes nothing.
  std::optional<kernel::ReachableSet> same = one;
  CHECK_FALSE(certify::complete::check_reachable_parts(after, after, 1, -0.52, same).squeezed);
  REQUIRE(same);
  CHECK(same->intervals == one->intervals);
}
