// Escape paths (kernel/escape.hpp) checked by dense independent sampling (tests/support/path_check).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "ics/kernel/escape.hpp"
#include "oracle.hpp"
#include "reference_scenes.hpp"
#include "path_check.hpp"

using namespace ics;
using kernel::Vec2;

namespace {

void require_good_path(const kernel::Scene& s, const kernel::EscapePath& e) {
  INFO(e.message);
  REQUIRE(e.status == kernel::EscapeStatus::Found);
  REQUIRE(e.path.size() >= 2);
  CHECK(e.path.front().x == s.object_pose.x);
  CHECK(e.path.front().y == s.object_pose.y);
  CHECK(e.path.front().theta == s.object_pose.theta);
  const double d = kernel::diameter(s.polygon);
  const oracle::PathCheck c = oracle::check_path(s, e.path, 1e-4 * d);
  INFO("samples " << c.samples << ", clearance " << c.min_clearance);
  // The first pose may touch; no sample overlaps (beyond the scene's own rounding).
  CHECK(c.min_clearance > -std::max(1e-12 * d, kernel::scene_rounding(s)));
  CHECK(c.end_distance >= 3 * d);
  CHECK(e.clearance > 0);
}
}  // namespace

TEST_CASE("escape: the paths of random escaping scenes pass the independent sampled check", "[escape]") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> U(-1, 1);
  int found = 0, opening = 0, by_reason[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 400 && found < 30; ++trial) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 9);
    s.object_pose = {U(rng), U(rng), M_PI * U(rng)};
    const double r = trial % 2 ? 0.0 : 0.05;
    if (!oracle::random_immobilizing_grasp(rng, s, r)) continue;
    // Loosen the grasp: move each disc a little, outward and sideways.
    const double d = kernel::diameter(s.polygon);
    for (auto& q : s.discs) q += 0.1 * d * Vec2(U(rng), U(rng));
    const kernel::EscapePath e = kernel::escape_path(s);
    if (e.status == kernel::EscapeStatus::Caged || e.status == kernel::EscapeStatus::Collides) continue;
    INFO("trial " << trial << ", reason " << kernel::to_string(e.reason));
    require_good_path(s, e);
    ++found;
    opening += e.reason == kernel::EscapeReason::Opening;
    ++by_reason[static_cast<int>(e.reason)];
  }
  CHECK(found == 30);
  CHECK(opening >= 3);  // paths that rotate through the hole to an opening end
  CHECK(by_reason[static_cast<int>(kernel::EscapeReason::PairApart)] >= 3);
}

TEST_CASE("escape: past the complete MaxICS, through the opening that ends the motion", "[escape]") {
  for (const auto& c : std::vector<std::pair<int, Vec2>>{{0, {1, -2}}, {2, {-1, 1}}}) {
    kernel::Scene s = oracle::notes_pentagon();
    const kernel::CompleteMaxIcs m = kernel::max_ics_complete(s, c.first, c.second);
    REQUIRE(m.status == kernel::MaxIcsStatus::Ok);
    s.discs[c.first] += 1.02 * m.max_ics * c.second.normalized();
    // The object at the hole's centre (the immobilizing pose is no longer in contact).
    const kernel::CompleteSlices sl(s);
    kernel::OffsetFit f;
    REQUIRE(sl.jam_margin(0, &f) > 0);
    s.object_pose = sl.scene_pose(kernel::rotate(0, f.u), 0);
    const kernel::EscapePath e = kernel::escape_path(s);
    CHECK(e.reason == kernel::EscapeReason::Opening);
    require_good_path(s, e);
    // And before it, no escape.
    kernel::Scene before = oracle::notes_pentagon();
    before.discs[c.first] += 0.98 * m.max_ics * c.second.normalized();
    const kernel::CompleteSlices sb(before);
    REQUIRE(sb.jam_margin(0, &f) > 0);
    before.object_pose = sb.scene_pose(f.u, 0);
    CHECK(kernel::escape_path(before).status == kernel::EscapeStatus::Caged);
  }
}

TEST_CASE("escape: far from the origin and at small and large scales", "[escape][invariance]") {
  for (double scale : {1e-3, 1.0, 1e3})
    for (double offset : {0.0, 1e6}) {
      kernel::Scene s = kernel::paper_triangle_scene(0.05);
      s.discs[1] += Vec2(0, 0.6);  // disc 1 far up: the object escapes between 0 and 1 or 1 and 2
      for (auto& v : s.polygon) v *= scale;
      s.disc_radius *= scale;
      for (auto& q : s.discs) q = q * scale + Vec2(offset, offset);
      s.object_pose = {offset, offset, 0.0};
      INFO("scale " << scale << ", offset " << offset);
      require_good_path(s, kernel::escape_path(s));
    }
}

TEST_CASE("regression: a sliver triangle whose hole opens at both ends got no escape path", "[escape][regression]") {
  // scripts/complete_sweep.py (seed 23, case 6): the hole [-0.0336, 0.0469] opens at both ends; the
  // hole's centre, followed from the pose to the roomiest orientation past either opening, met a
  // disc, and `ics escape` said "not found" (exit 4). Nearer orientations past the opening are
  // tried now.
  kernel::Scene s;
  s.polygon = {{-0.77770462460653977, 0.41145914696660446}, {-0.75225689495194514, 0.24796049416526444},
               {0.29372799158386376, 0.56040907098159987}};
  s.disc_radius = 0;
  s.object_pose = {0, 0, 0};
  s.contact_edges = {0, 1, 2};
  s.discs = {Vec2(-0.81188486315356712, 0.32240943660612725), Vec2(0.21348983841694213, 0.50809534799279543),
             Vec2(0.20532242927092703, 0.59548556850196643)};
  const kernel::CompleteCage c = kernel::caged(s);
  REQUIRE(c.status == kernel::CompleteStatus::Escapes);
  CHECK(c.lower.kind == kernel::HoleEnd::Kind::Opening);
  CHECK(c.upper.kind == kernel::HoleEnd::Kind::Opening);
  require_good_path(s, kernel::escape_path(s));
}
