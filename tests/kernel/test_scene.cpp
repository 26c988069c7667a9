// Scene validation: every rejected geometry names its problem.
#include <catch2/catch.hpp>

#include "ics/kernel/scene.hpp"

using namespace ics::kernel;

namespace {
std::string why(const Scene& s) {
  auto e = validate_scene(s);
  return e ? e->to_string() : "";
}
}  // namespace

TEST_CASE("the paper's scene is valid", "[scene]") {
  CHECK(why(paper_triangle_scene(0)).empty());
  CHECK(why(paper_triangle_scene(0.1)).empty());
}

TEST_CASE("bad polygons are rejected with a reason", "[scene]") {
  Scene s = paper_triangle_scene(0);
  s.polygon = {Vec2(0, 0), Vec2(1, 0)};
  CHECK_THAT(why(s), Catch::Contains("at least 3 vertices"));
  s.polygon = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(0, 1)};
  CHECK_THAT(why(s), Catch::Contains("repeated"));
  s.polygon = {Vec2(0, 0), Vec2(0.5, 0.8660254037844386), Vec2(1, 0)};
  CHECK_THAT(why(s), Catch::Contains("clockwise"));
  s.polygon = {Vec2(0, 0), Vec2(2, 0), Vec2(1, 0.2), Vec2(1, 2)};
  CHECK_THAT(why(s), Catch::Contains("not convex"));
  s.polygon = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1, 1)};
  CHECK_THAT(why(s), Catch::Contains("collinear"));
  s.polygon = {Vec2(0, 0), Vec2(NAN, 0), Vec2(1, 1)};
  CHECK_THAT(why(s), Catch::Contains("finite"));
}

TEST_CASE("bad radius, edges and overlapping discs are rejected", "[scene]") {
  Scene s = paper_triangle_scene(0);
  s.disc_radius = -1;
  CHECK_THAT(why(s), Catch::Contains("disc_radius"));
  s = paper_triangle_scene(0);
  s.contact_edges = {0, 1, 3};
  CHECK_THAT(why(s), Catch::Contains("out of range"));
  s.contact_edges = {0, 1, 1};
  CHECK_THAT(why(s), Catch::Contains("used twice"));
  s = paper_triangle_scene(0);
  s.discs[1] = Vec2(0.5, 0.3);  // inside the triangle
  CHECK_THAT(why(s), Catch::Contains("overlaps"));
  s = paper_triangle_scene(0.1);
  s.discs[0].y() += 0.01;  // 0.01 into the object
  CHECK_THAT(why(s), Catch::Contains("disc 0 overlaps"));
}

TEST_CASE("overlap within the tolerance is accepted", "[scene]") {
  Scene s = paper_triangle_scene(0);
  s.discs[0].y() += 1e-12;
  CHECK(why(s).empty());
  s.discs[0].y() += 1e-6;
  CHECK_FALSE(why(s).empty());
}

TEST_CASE("signed distance is negative inside and exact on simple points", "[scene]") {
  const std::vector<Vec2> sq = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)};
  CHECK(signed_distance(sq, Vec2(1, 1)) == Approx(-1));
  CHECK(signed_distance(sq, Vec2(3, 1)) == Approx(1));
  CHECK(signed_distance(sq, Vec2(3, 3)) == Approx(std::sqrt(2.0)));
}
