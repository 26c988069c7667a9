// COMPLETE.md's reference cases (section 5) against the flood-fill oracle: the ICS criterion is
// sufficient only, and the complete MaxICS of the notes is bracketed by caged and escaping fills.
#include <catch2/catch.hpp>

#include <cmath>

#include "flood_cage.hpp"
#include "oracle.hpp"
#include "reference_scenes.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/kernel/scene.hpp"

using namespace ics;
using kernel::Vec2;

namespace {
struct Reference {
  const char* name;
  kernel::Scene scene;
  int disc;
  Vec2 dir;
  double ics, complete;  ///< COMPLETE.md section 5 (independent 50-digit computation)
  double cell;           ///< the fills' translation half-size, relative to the diameter
  int angle_cells;
};



oracle::FloodVerdict flood_after(const Reference& c, double distance) {
  kernel::Scene s = c.scene;
  s.discs[c.disc] += distance * c.dir.normalized();
  // The fills start from a strictly free pose of the object's component: the centre of the
  // slice at its orientation (a convex set holding the pose, every point of it outside all
  // three discs).
  const oracle::SliceGeometry g = oracle::slice_geometry(s, s.discs, s.object_pose.theta);
  REQUIRE(g.feasible);
  s.object_pose.x = g.centroid.x();
  s.object_pose.y = g.centroid.y();
  const double d = kernel::diameter(s.polygon);
  return oracle::flood_cage(s, c.cell * d, c.angle_cells, 1.5 * d).verdict;
}
}  // namespace

TEST_CASE("COMPLETE.md section 5: flood fills bracket the complete MaxICS, past the ICS one", "[oracle][complete]") {
  const std::vector<Reference> cases{
      {"unit triangle, midpoints, disc 1 along (0, 1)", oracle::midpoint_triangle(0), 1, {0, 1}, 0.39614, 0.39614, 1.25e-3, 1200},
      {"pentagon, feet from (1.7, 1.3), disc 0 along (1, -2)", oracle::notes_pentagon(), 0, {1, -2}, 0.47932, 0.56278, 5e-4, 3000},
      {"unit triangle, r = 1/10, disc 1 along (0, 1)", oracle::midpoint_triangle(0.1), 1, {0, 1}, 0.37564, 0.42848, 1.25e-3, 1200},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    // Our ICS MaxICS is the notes' (the kernel, checked elsewhere against brute force).
    const kernel::MaxIcsResult m = kernel::max_ics(c.scene, c.disc, c.dir.normalized());
    REQUIRE(m.status == kernel::MaxIcsStatus::Ok);
    CHECK(m.max_ics == Approx(c.ics).epsilon(1e-4));
    CHECK(flood_after(c, 0.95 * c.complete) == oracle::FloodVerdict::Caged);
    CHECK(flood_after(c, 1.05 * c.complete) == oracle::FloodVerdict::Escapes);
    // Between the two MaxICS the ICS criterion fails and the object is still caged.
    if (c.complete > 1.05 * c.ics) CHECK(flood_after(c, 0.5 * (c.ics + c.complete)) == oracle::FloodVerdict::Caged);
  }
}
