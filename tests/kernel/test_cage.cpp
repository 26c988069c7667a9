// Slice test, immobilization, ImConfig and ImTransl against direct geometry.
#include <catch2/catch.hpp>
#include <random>

#include "ics/kernel/cage.hpp"
#include "oracle.hpp"

using namespace ics::kernel;
namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("midpoint contacts on an acute triangle are immobilizing", "[cage]") {
  // The edge normals through the midpoints meet at the circumcentre.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(-1, 1);
  int tested = 0;
  while (tested < 50) {
    std::vector<Vec2> p = {Vec2(U(rng), U(rng)), Vec2(U(rng), U(rng)), Vec2(U(rng), U(rng))};
    const double area2 = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
    if (area2 < 0) std::swap(p[1], p[2]);
    bool acute = std::abs(area2) > 0.2;
    for (int i = 0; i < 3; ++i)
      if ((p[(i + 1) % 3] - p[i]).dot(p[(i + 2) % 3] - p[i]) <= 0.05) acute = false;
    if (!acute) continue;
    Scene s;
    s.polygon = p;
    s.disc_radius = 0.05 * (1 + U(rng));
    s.object_pose = {U(rng), U(rng), kPi * U(rng)};
    for (int i = 0; i < 3; ++i) s.discs[i] = disc_centre_on_edge(p, i, 0.5, s.disc_radius, s.object_pose);
    const auto f = make_cage_frame(s);
    REQUIRE(f);
    const auto im = immobilization(*f, s.discs);
    CHECK(std::abs(im.gap) < 1e-12);
    CHECK(std::abs(wrap_angle(im.theta - s.object_pose.theta)) < 1e-6);
    const Pose q = im_config(*f, s.discs);
    CHECK(q.x == Approx(s.object_pose.x).margin(1e-9));
    CHECK(q.y == Approx(s.object_pose.y).margin(1e-9));
    ++tested;
  }
}

TEST_CASE("midpoint contacts on an obtuse triangle are immobilizing too (normals meet outside)", "[cage]") {
  Scene s;
  s.polygon = {Vec2(0, 0), Vec2(3, 0), Vec2(0.2, 0.5)};
  for (int i = 0; i < 3; ++i) s.discs[i] = disc_centre_on_edge(s.polygon, i, 0.5, 0, s.object_pose);
  const auto f = make_cage_frame(s);
  REQUIRE(f);
  // The midpoint normals meet at the circumcentre (outside the triangle): the slice is
  // still a single point, empty at every other orientation.
  CHECK(std::abs(immobilization(*f, s.discs).gap) < 1e-12);
}

TEST_CASE("non-spanning normals are rejected by the frame", "[cage]") {
  Scene s;
  s.polygon = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
  s.contact_edges = {0, 1, 2};  // bottom, right, top: bottom and top are anti-parallel
  std::string why;
  CHECK_FALSE(make_cage_frame(s, &why));
  CHECK_THAT(why, Catch::Contains("parallel"));
  s.polygon = {Vec2(0, 0), Vec2(4, 0), Vec2(4.5, 0.5), Vec2(4.5, 1), Vec2(0, 3)};
  s.contact_edges = {0, 1, 2};  // normals all in one half-plane
  CHECK_FALSE(make_cage_frame(s, &why));
  CHECK_THAT(why, Catch::Contains("positively span"));
}

TEST_CASE("slice test psi >= 0 agrees with direct line intersection", "[cage]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0;
  for (int t = 0; t < 60; ++t) {
    Scene s;
    s.polygon = ics::oracle::random_convex_polygon(rng, 3 + t % 8);
    if (!ics::oracle::random_immobilizing_grasp(rng, s, t % 2 ? 0.1 : 0.0)) continue;
    for (auto& q : s.discs) q += 0.05 * Vec2(U(rng), U(rng));
    const auto f = make_cage_frame(s);
    REQUIRE(f);
    const CageFamily fam = cage_family(*f, s.discs);
    for (int i = 0; i < 90; ++i) {
      const double th = -kPi + 2 * kPi * i / 90;
      const double psi = fam.psi.a(th);
      if (std::abs(psi) < 1e-9) continue;
      CHECK(ics::oracle::slice_geometry(s, s.discs, th).feasible == (psi >= 0));
      ++checked;
    }
  }
  CHECK(checked > 1000);
}

TEST_CASE("enclosure margins agree with the contact points computed directly", "[cage]") {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 40; ++t) {
    Scene s;
    s.polygon = ics::oracle::random_convex_polygon(rng, 3 + t % 6);
    if (!ics::oracle::random_immobilizing_grasp(rng, s, 0.05 * (t % 3))) continue;
    const auto f = make_cage_frame(s);
    REQUIRE(f);
    const CageFamily fam = cage_family(*f, s.discs);
    for (double th : {-0.3, 0.0, 0.2}) {
      double m = INFINITY;
      for (int c = 0; c < 12; ++c) m = std::min(m, fam.margin[c].a(th));
      CHECK(m == Approx(ics::oracle::slice_geometry(s, s.discs, th).margin).margin(1e-9));
    }
  }
}

TEST_CASE("ImTransl re-immobilizes: after the move the slice is a point", "[cage]") {
  Scene s = paper_triangle_scene(0.02);
  const auto f = make_cage_frame(s);
  REQUIRE(f);
  // Open disc 1 a little along its outward normal, then close disc 2 along its inward normal.
  const Vec2 n1 = rotate(0, inward_normal(s.polygon, 1)), n2 = inward_normal(s.polygon, 2);
  std::array<Vec2, 3> q = s.discs;
  q[1] -= 0.03 * n1;
  const auto g = im_transl(*f, q, 2, n2);
  REQUIRE(g);
  CHECK(*g > 0);
  q[2] += *g * n2;
  CHECK(std::abs(immobilization(*f, q).gap) < 1e-12);
  // The pose found by ImConfig has all three discs touching their edge lines.
  const Pose p = im_config(*f, q);
  for (int i = 0; i < 3; ++i) {
    const Vec2 obj = to_object(p, q[i]);
    CHECK(f->line[i].n.dot(obj) == Approx(f->line[i].d).margin(1e-12));
  }
}

TEST_CASE("ImTransl reports that no immobilizing position exists along a useless line", "[cage]") {
  Scene s = paper_triangle_scene(0);
  const auto f = make_cage_frame(s);
  std::array<Vec2, 3> q = s.discs;
  q[1] -= 0.03 * inward_normal(s.polygon, 1);
  // Disc 2 moving along its own edge never changes the slice.
  const Vec2 along = (s.polygon[0] - s.polygon[2]).normalized();
  CHECK_FALSE(im_transl(*f, q, 2, along));
}
