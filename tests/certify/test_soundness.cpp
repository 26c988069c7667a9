// Soundness properties of the exact certifier: verdicts do not depend on the labelling of the
// discs, the numbering of the polygon, exact rigid motions or exact scaling of the whole plan.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <random>

#include "both_paths.hpp"
#include "int128_text.hpp"
#include "ics/certify/certify.hpp"
#include "ics/planner/manipulation.hpp"
#include "oracle.hpp"

using namespace ics;
using certify::Verdict;
using testing::certify_both;

namespace {
using i128 = __int128;
constexpr double kPi = 3.14159265358979323846;
constexpr long long kScale = 1000000000000LL;  // plans are snapped to a 1e-12 grid

/// An exact number: mantissa / denominator.
struct Exact {
  i128 m = 0;
  i128 den = kScale;
  io::Number number() const {
    const std::string t = oracle::int128_text(m) + "/" + oracle::int128_text(den);
    return io::Number{t, static_cast<double>(m) / static_cast<double>(den)};
  }
};
Exact snap(double v) { return {static_cast<i128>(std::llround(v * static_cast<double>(kScale))), kScale}; }

/// A plan with every coordinate on the grid, as exact numbers, so that transforms stay exact.
struct GridPlan {
  std::vector<std::array<Exact, 2>> polygon;
  Exact radius;
  std::array<Exact, 2> pose_xy;
  double theta = 0;  // the pose angle: only the start check reads it
  std::array<std::array<Exact, 2>, 3> discs;
  std::array<int, 3> edges{};
  struct Step {
    int disc;
    std::array<Exact, 2> to;
    bool approach;
  };
  std::vector<Step> steps;

  io::PlanSpec spec() const {
    io::PlanSpec p;
    for (const auto& v : polygon) p.scene.polygon.push_back({v[0].number(), v[1].number()});
    p.scene.disc_radius = radius.number();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", theta);
    p.scene.object_pose = {pose_xy[0].number(), pose_xy[1].number(), io::Number{buf, theta}};
    std::array<io::Point, 3> d;
    for (int i = 0; i < 3; ++i) d[i] = {discs[i][0].number(), discs[i][1].number()};
    p.scene.discs = d;
    p.scene.contact_edges = edges;
    for (const auto& s : steps) {
      io::StepSpec st;
      st.disc = s.disc;
      st.to = {s.to[0].number(), s.to[1].number()};
      st.approach = s.approach;
      p.steps.push_back(st);
    }
    return p;
  }
  /// Applies an exact affine map (a b; c d)/den to every world point and, when `object` is
  /// set, to the object frame too (scaling); shift in grid units.
  GridPlan map_world(i128 a, i128 b, i128 c, i128 d, i128 den, i128 sx, i128 sy, bool object) const {
    GridPlan g = *this;
    auto f = [&](std::array<Exact, 2>& p) {
      const i128 x = p[0].m, y = p[1].m;
      p[0] = {a * x + b * y + sx * den, kScale * den};
      p[1] = {c * x + d * y + sy * den, kScale * den};
    };
    for (auto& q : g.discs) f(q);
    for (auto& s : g.steps) f(s.to);
    f(g.pose_xy);
    if (object) {
      for (auto& v : g.polygon) f(v);
      g.radius = {radius.m * a, kScale * den};
    }
    return g;
  }
};

GridPlan grid_plan(const planner::Plan& plan, size_t max_steps) {
  GridPlan g;
  for (const auto& v : plan.start.polygon) g.polygon.push_back({snap(v.x()), snap(v.y())});
  g.radius = snap(plan.start.disc_radius);
  g.pose_xy = {snap(plan.start.object_pose.x), snap(plan.start.object_pose.y)};
  g.theta = plan.start.object_pose.theta;
  for (int i = 0; i < 3; ++i) g.discs[i] = {snap(plan.start.discs[i].x()), snap(plan.start.discs[i].y())};
  g.edges = plan.start.contact_edges;
  for (size_t i = 0; i < plan.steps.size() && i < max_steps; ++i)
    g.steps.push_back({plan.steps[i].disc, {snap(plan.steps[i].to.x()), snap(plan.steps[i].to.y())}, plan.steps[i].approach});
  return g;
}

std::vector<Verdict> verdicts(const GridPlan& g, std::optional<int>* first = nullptr) {
  const certify::Report r = certify_both(g.spec());
  std::vector<Verdict> v{r.start};
  for (const auto& s : r.steps) v.push_back(s.verdict);
  if (first) *first = r.first_failure;
  return v;
}

/// Random plans from the planner (capture first), cut after a rotation cycle, and a copy with
/// one caged step made three times longer (usually refuted).
std::vector<GridPlan> random_plans() {
  std::mt19937 rng(91);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<GridPlan> out;
  for (int t = 0; t < 4; ++t) {
    const auto poly = oracle::random_convex_polygon(rng, 3 + t % 4);
    const double r = 0.04 * (t % 2);
    const planner::GraspResult g = planner::select_grasps(poly, r, 1, {});
    kernel::Scene s = planner::place_grasp(poly, r, {U(rng), U(rng), U(rng)}, g.grasps[0]);
    for (int i = 0; i < 3; ++i) s.discs[i] -= 2.0 * kernel::rotate(s.object_pose.theta, kernel::inward_normal(poly, s.contact_edges[i]));
    const planner::PlanResult pr = planner::plan_manipulation(s, {s.object_pose.x + 0.3, s.object_pose.y, s.object_pose.theta + 0.4}, {});
    if (pr.status != planner::Status::Solved) continue;
    GridPlan gp = grid_plan(pr.plan, 9);
    out.push_back(gp);
    for (size_t i = 4; i < gp.steps.size(); ++i)
      if (!gp.steps[i].approach) {
        GridPlan bad = gp;
        const auto& prev = [&]() {
          std::array<Exact, 2> q = gp.discs[gp.steps[i].disc];
          for (size_t j = 0; j < i; ++j)
            if (gp.steps[j].disc == gp.steps[i].disc) q = gp.steps[j].to;
          return q;
        }();
        for (int c = 0; c < 2; ++c) bad.steps[i].to[c].m = prev[c].m + 3 * (gp.steps[i].to[c].m - prev[c].m);
        out.push_back(bad);
        break;
      }
  }
  return out;
}
}  // namespace

TEST_CASE("soundness: verdicts are invariant under relabelling, renumbering, rigid motions, scaling",
          "[certify][property]") {
  const std::vector<GridPlan> plans = random_plans();
  REQUIRE(plans.size() >= 6);
  int refuted = 0;
  for (size_t p = 0; p < plans.size(); ++p) {
    const GridPlan& g = plans[p];
    INFO("plan " << p);
    std::optional<int> first;
    const auto base = verdicts(g, &first);
    if (first) ++refuted;
    // Relabel the discs: disc i becomes disc perm[i].
    const std::array<int, 3> perm{2, 0, 1};
    GridPlan rel = g;
    for (int i = 0; i < 3; ++i) {
      rel.discs[perm[i]] = g.discs[i];
      rel.edges[perm[i]] = g.edges[i];
    }
    for (auto& s : rel.steps) s.disc = perm[s.disc];
    CHECK(verdicts(rel) == base);
    // Mirror everything (x -> -x, theta -> -theta) and reverse the vertex numbering, which
    // keeps the polygon counter-clockwise; edge e becomes n - 2 - e (mod n).
    GridPlan mir = g.map_world(-1, 0, 0, 1, 1, 0, 0, false);
    const int n = static_cast<int>(g.polygon.size());
    for (int i = 0; i < n; ++i) mir.polygon[i] = {Exact{-g.polygon[n - 1 - i][0].m, kScale}, g.polygon[n - 1 - i][1]};
    for (int i = 0; i < 3; ++i) mir.edges[i] = ((n - 2 - g.edges[i]) % n + n) % n;
    mir.theta = -g.theta;
    CHECK(verdicts(mir) == base);
    // An exact rotation by (3/5, 4/5) and a rational shift of the world.
    GridPlan rot = g.map_world(3, -4, 4, 3, 5, 3 * kScale / 2, -9 * kScale / 4, false);
    rot.theta = g.theta + std::atan2(4.0, 3.0);
    CHECK(verdicts(rot) == base);
    // Scaling the whole scene, object and radius included, by 7/4.
    GridPlan sc = g.map_world(7, 0, 0, 7, 4, 0, 0, true);
    CHECK(verdicts(sc) == base);
  }
  CHECK(refuted >= 1);  // the property is exercised on failing plans too
}
