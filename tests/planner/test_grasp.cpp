// Grasp selection: known grasps, impossible polygons, and immobilization checked by the oracle.
#include <catch2/catch.hpp>
#include <random>

#include "ics/planner/grasp.hpp"
#include "oracle.hpp"

using namespace ics::planner;
using ics::kernel::Vec2;

TEST_CASE("the unit triangle's best grasp has its contacts at the edge midpoints", "[grasp]") {
  const std::vector<Vec2> tri = {Vec2(0, 0), Vec2(1, 0), Vec2(0.5, std::sqrt(3.0) / 2)};
  const GraspResult r = select_grasps(tri, 0.0, 3, Options{});
  REQUIRE(r.status == Status::Solved);
  REQUIRE(r.grasps.size() == 1);
  for (double f : r.grasps[0].at) CHECK(f == Approx(0.5).margin(1e-9));
  CHECK(r.grasps[0].end_margin == Approx(0.5).margin(1e-9));
  CHECK(r.grasps[0].rank_value > 0.1);
}

TEST_CASE("a rectangle has no immobilizing three-edge grasp, and says why", "[grasp]") {
  const std::vector<Vec2> rect = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
  const GraspResult r = select_grasps(rect, 0.0, 3, Options{});
  CHECK(r.status == Status::Infeasible);
  CHECK_THAT(r.message, Catch::Contains("positively span"));
  const GraspResult e = grasp_on_edges(rect, {0, 1, 2});
  CHECK(e.status == Status::Infeasible);
}

TEST_CASE("a triple whose feet cannot all land on the edges is infeasible", "[grasp]") {
  // A long thin triangle-like pentagon: the two short edges near one end and the long base.
  const std::vector<Vec2> p = {Vec2(0, 0), Vec2(10, 0), Vec2(10.2, 0.1), Vec2(10, 0.2), Vec2(0, 0.3)};
  const GraspResult r = grasp_on_edges(p, {1, 2, 3});
  CHECK(r.status == Status::Infeasible);
}

TEST_CASE("LP grasps on random polygons are immobilizing (oracle: the slice is a single point)", "[grasp][property]") {
  std::mt19937 rng(31);
  int checked = 0;
  for (int t = 0; t < 30; ++t) {
    const auto poly = ics::oracle::random_convex_polygon(rng, 4 + t % 7);
    const GraspResult r = select_grasps(poly, 0.05, 2, Options{});
    REQUIRE(r.status == Status::Solved);
    for (const Grasp& g : r.grasps) {
      for (double f : g.at) {
        CHECK(f > 0.0);
        CHECK(f < 1.0);
      }
      const auto s = place_grasp(poly, 0.05, {0.3, -0.2, 0.7}, g);
      double lo, hi;
      REQUIRE(ics::oracle::feasible_arc(s, s.discs, lo, hi, 1e-12));
      CHECK(hi - lo < 1e-5);
      const auto pose = ics::oracle::immobilized_pose(s, s.discs);
      CHECK(pose.theta == Approx(0.7).margin(1e-6));
      CHECK(pose.x == Approx(0.3).margin(1e-6));
      ++checked;
    }
  }
  CHECK(checked >= 30);
}
