// MaxICS closed form against the brute-force oracle and the configuration-space flood fill.
#include <catch2/catch.hpp>
#include <random>

#include "ics/kernel/max_ics.hpp"
#include "oracle.hpp"

using namespace ics::kernel;
namespace {
constexpr double kPi = 3.14159265358979323846;

/// A random direction that releases disc k from an immobilizing grasp: (R n_k) . v < 0.
Vec2 releasing_direction(std::mt19937& rng, const Scene& s, int k) {
  std::uniform_real_distribution<double> U(-kPi / 2 + 0.2, kPi / 2 - 0.2);
  const Vec2 out = -rotate(s.object_pose.theta, inward_normal(s.polygon, s.contact_edges[k]));
  return rotate(U(rng), out);
}

struct Instance {
  Scene scene;
  int k;
  Vec2 dir;
};

std::vector<Instance> random_instances(unsigned seed, int count, double radius) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Instance> out;
  while (static_cast<int>(out.size()) < count) {
    Scene s;
    s.polygon = ics::oracle::random_convex_polygon(rng, 3 + static_cast<int>(out.size()) % 10);
    s.object_pose = {U(rng), U(rng), kPi * U(rng)};
    if (!ics::oracle::random_immobilizing_grasp(rng, s, radius)) continue;
    const int k = static_cast<int>(rng() % 3);
    out.push_back({s, k, releasing_direction(rng, s, k)});
  }
  return out;
}
}  // namespace

TEST_CASE("paper grasp: closed form equals brute force", "[max_ics]") {
  for (double r : {0.0, 0.05, 0.2}) {
    const Scene s = paper_triangle_scene(r);
    for (int k = 0; k < 3; ++k) {
      const Vec2 dir = -inward_normal(s.polygon, k);
      const MaxIcsResult res = max_ics(s, k, dir);
      REQUIRE(res.status == MaxIcsStatus::Ok);
      CHECK(res.max_ics == Approx(ics::oracle::brute_force_max_ics(s, k, dir)).epsilon(1e-7));
    }
  }
}

TEST_CASE("paper grasp at theta = 0: the translation-only bound is an upper bound", "[max_ics]") {
  // At theta = 0 the crossing of disc 1 on its edge moves delta / sin(60 deg) up the edge,
  // which has 1/2 to spare: delta <= sqrt(3)/4. Rotations can only lower MaxICS.
  const Scene s = paper_triangle_scene(0);
  const MaxIcsResult res = max_ics(s, 0, Vec2(0, -1));
  REQUIRE(res.status == MaxIcsStatus::Ok);
  CHECK(res.max_ics < std::sqrt(3.0) / 4);
  CHECK(res.max_ics > 0.3);
}

TEST_CASE("random polygons and grasps: closed form equals brute force to 1e-7", "[max_ics][property]") {
  for (double r : {0.0, 0.04}) {
    for (const Instance& in : random_instances(r == 0 ? 101 : 202, 25, r)) {
      const MaxIcsResult res = max_ics(in.scene, in.k, in.dir);
      INFO("n = " << in.scene.polygon.size() << " k = " << in.k << " r = " << r);
      REQUIRE(res.status == MaxIcsStatus::Ok);
      const double bf = ics::oracle::brute_force_max_ics(in.scene, in.k, in.dir.normalized());
      CHECK(res.max_ics == Approx(bf).epsilon(1e-7));
    }
  }
}

TEST_CASE("configuration space: caged just below MaxICS, open just above (r = 0)", "[max_ics][property]") {
  int open_checked = 0;
  for (const Instance& in : random_instances(303, 12, 0.0)) {
    const MaxIcsResult res = max_ics(in.scene, in.k, in.dir);
    REQUIRE(res.status == MaxIcsStatus::Ok);
    if (res.event.kind != CageEvent::Kind::Crossing) continue;
    const auto frame = make_cage_frame(in.scene);
    const Vec2 u = in.dir.normalized();
    std::array<Vec2, 3> below = in.scene.discs, above = in.scene.discs;
    below[in.k] += 0.95 * res.max_ics * u;
    above[in.k] += 1.05 * res.max_ics * u;
    // Below: every sampled orientation of the feasible arc is enclosed.
    const CageFamily fam = cage_family(*frame, in.scene.discs, in.k, u);
    const Arc arc = feasible_arc(fam, 0.95 * res.max_ics);
    REQUIRE(!arc.empty());
    for (int i = 0; i <= 6; ++i) {
      const double th = arc.lo() + (arc.hi() - arc.lo()) * (0.02 + 0.96 * i / 6.0);
      const auto g = ics::oracle::slice_geometry(in.scene, below, th);
      if (!g.feasible) continue;
      CHECK(ics::oracle::translation_slice_enclosed(in.scene, below, th, g.centroid, 2.5 * g.size, 240));
    }
    // Above: at the sampled orientation where the direct geometry fails worst, the object gets out.
    const Arc arc_above = feasible_arc(fam, 1.05 * res.max_ics);
    double worst = 0, worst_theta = 0;
    for (int i = 1; i < 400; ++i) {
      const double th = arc_above.lo() + (arc_above.hi() - arc_above.lo()) * i / 400.0;
      const auto g = ics::oracle::slice_geometry(in.scene, above, th);
      if (g.feasible && g.margin < worst) worst = g.margin, worst_theta = th;
    }
    REQUIRE(worst < 0);
    const auto g = ics::oracle::slice_geometry(in.scene, above, worst_theta);
    CHECK_FALSE(ics::oracle::translation_slice_enclosed(in.scene, above, worst_theta, g.centroid, 2.5 * g.size, 400));
    ++open_checked;
  }
  CHECK(open_checked >= 8);
}

TEST_CASE("MaxICS is invariant under rigid motions and scales with the scene", "[max_ics][property]") {
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> U(-1, 1);
  for (const Instance& in : random_instances(405, 20, 0.03)) {
    const double base = max_ics(in.scene, in.k, in.dir).max_ics;
    // Rigid motion of the world: rotate by phi about the origin and translate.
    const double phi = kPi * U(rng);
    const Vec2 shift(5 * U(rng), 5 * U(rng));
    Scene moved = in.scene;
    const Vec2 t = rotate(phi, Vec2(in.scene.object_pose.x, in.scene.object_pose.y)) + shift;
    moved.object_pose = {t.x(), t.y(), in.scene.object_pose.theta + phi};
    for (auto& q : moved.discs) q = rotate(phi, q) + shift;
    CHECK(max_ics(moved, in.k, rotate(phi, in.dir)).max_ics == Approx(base).epsilon(1e-9));
    // Scaling everything, radius too.
    const double sc = std::exp(2 * U(rng));
    Scene scaled = in.scene;
    for (auto& v : scaled.polygon) v *= sc;
    for (auto& q : scaled.discs) q *= sc;
    scaled.disc_radius *= sc;
    scaled.object_pose.x *= sc;
    scaled.object_pose.y *= sc;
    CHECK(max_ics(scaled, in.k, in.dir).max_ics == Approx(base * sc).epsilon(1e-9));
  }
}

TEST_CASE("from a loose cage MaxICS is what is left of the immobilizing one", "[max_ics]") {
  for (const Instance& in : random_instances(506, 10, 0.02)) {
    const MaxIcsResult full = max_ics(in.scene, in.k, in.dir);
    Scene loose = in.scene;
    loose.discs[in.k] += 0.4 * full.max_ics * in.dir.normalized();
    const MaxIcsResult rest = max_ics(loose, in.k, in.dir);
    REQUIRE(rest.status == MaxIcsStatus::Ok);
    CHECK(rest.max_ics == Approx(0.6 * full.max_ics).epsilon(1e-9));
    CHECK(rest.max_ics == Approx(ics::oracle::brute_force_max_ics(loose, in.k, in.dir.normalized())).epsilon(1e-7));
  }
}

TEST_CASE("a closing move from a loose cage ends where the object is immobilized", "[max_ics]") {
  const Scene s = paper_triangle_scene(0);
  Scene loose = s;
  loose.discs[0].y() -= 0.05;
  const MaxIcsResult r = max_ics(loose, 0, Vec2(0, 1));
  REQUIRE(r.status == MaxIcsStatus::Ok);
  CHECK(r.event.kind == CageEvent::Kind::Immobilized);
  CHECK(r.max_ics == Approx(0.05).epsilon(1e-9));
}

TEST_CASE("a rounded immobilizing grasp is snapped within the tolerance", "[max_ics]") {
  const Scene s = paper_triangle_scene(0);
  const double exact = max_ics(s, 0, Vec2(0, -1)).max_ics;
  Scene r = s;
  r.discs[1] += 3e-11 * inward_normal(s.polygon, 1);  // a hair into the object
  const MaxIcsResult res = max_ics(r, 0, Vec2(0, -1));
  REQUIRE(res.status == MaxIcsStatus::Ok);
  CHECK(res.snapped_start);
  CHECK(res.max_ics == Approx(exact).epsilon(1e-8));
  r.discs[1] += 1e-6 * inward_normal(s.polygon, 1);  // beyond the tolerance
  CHECK(max_ics(r, 0, Vec2(0, -1)).status == MaxIcsStatus::Overlap);
}

TEST_CASE("MaxICS errors: closing direction, not caged, bad disc, zero direction, non-spanning", "[max_ics]") {
  const Scene s = paper_triangle_scene(0);
  CHECK(max_ics(s, 0, Vec2(0, 1)).status == MaxIcsStatus::ClosesGrasp);
  CHECK(max_ics(s, 3, Vec2(0, 1)).status == MaxIcsStatus::InvalidInput);
  CHECK(max_ics(s, 0, Vec2(0, 0)).status == MaxIcsStatus::InvalidInput);
  CHECK(max_ics(s, 0, Vec2(NAN, 1)).status == MaxIcsStatus::InvalidInput);
  Scene far = s;
  far.discs[0].y() -= 2.0;  // the triangle's slice is huge: the object escapes past edge ends
  CHECK(max_ics(far, 0, Vec2(0, -1)).status == MaxIcsStatus::NotCaged);
  Scene rect;
  rect.polygon = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
  rect.contact_edges = {0, 1, 2};
  rect.discs = {Vec2(1, -0.1), Vec2(2.1, 0.5), Vec2(1, 1.1)};
  CHECK(max_ics(rect, 0, Vec2(0, -1)).status == MaxIcsStatus::NotSpanning);
}

TEST_CASE("regression: closing moves from loose cages (violations entering through a receding boundary)",
          "[max_ics][property]") {
  // Found by the planner's oracle test: a rotation's closing move was declared caged although
  // the enclosure broke half way; the candidate filter had dropped contact-curve events on the
  // receding branch.
  std::mt19937 rng(607);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0;
  for (const Instance& in : random_instances(608, 24, 0.02 * (rng() % 2))) {
    const MaxIcsResult open = max_ics(in.scene, in.k, in.dir);
    REQUIRE(open.status == MaxIcsStatus::Ok);
    // Loosen one disc, then close another one along a random closing direction.
    Scene loose = in.scene;
    loose.discs[in.k] += 0.6 * open.max_ics * in.dir.normalized();
    const int c = (in.k + 1 + static_cast<int>(rng() % 2)) % 3;
    const Vec2 inward = rotate(in.scene.object_pose.theta, inward_normal(in.scene.polygon, in.scene.contact_edges[c]));
    const Vec2 dir = rotate(0.8 * U(rng), inward);
    const MaxIcsResult r = max_ics(loose, c, dir);
    if (r.status != MaxIcsStatus::Ok) continue;
    const double bf = ics::oracle::brute_force_max_ics(loose, c, dir.normalized());
    INFO("event " << r.event.source << " kind " << static_cast<int>(r.event.kind));
    CHECK(r.max_ics == Approx(bf).epsilon(1e-6));
    ++checked;
  }
  CHECK(checked >= 15);
}
