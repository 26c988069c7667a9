// A family of user scenes (random polygons, grasps and home positions, offsets to 1e6, scales
// 1e-3..1e3, r = 0 and r > 0, rotations up to pi): every plan certifies exactly as written,
// plans do not change with where the scene sits, and the object's path stays near the line.
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "both_paths.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/json.hpp"
#include "ics/planner/manipulation.hpp"
#include "oracle.hpp"

using namespace ics;
using certify::Verdict;
using testing::certify_both;
using kernel::Vec2;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "\"%.17g\"", v);
  return b;
}

/// How a user would write the scene: the polygon scaled by `scale` and either shifted by
/// `offset` in its own coordinates or placed by the object pose; discs from a grasp (fractions)
/// or at home positions two diameters out along the grasp's contact normals.
struct UserScene {
  std::vector<Vec2> polygon;  ///< unit-size, around the origin
  planner::Grasp grasp;
  double r = 0, scale = 1, offset = 0, theta0 = 0;
  bool offset_in_pose = false, home = false;

  Vec2 world(const Vec2& p) const {  // a point of the (unit) polygon in the world, as doubles
    const Vec2 local = scale * p + (offset_in_pose ? Vec2::Zero() : Vec2(offset, offset));
    const Vec2 t = offset_in_pose ? Vec2(offset, offset) : Vec2::Zero();
    return kernel::rotate(theta0, local) + t;
  }
  std::string json() const {
    std::string s = "{\"polygon\": [";
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 p = scale * polygon[i] + (offset_in_pose ? Vec2::Zero() : Vec2(offset, offset));
      s += (i ? ", [" : "[") + num(p.x()) + ", " + num(p.y()) + "]";
    }
    s += "], \"disc_radius\": " + num(r * scale);
    s += ", \"object_pose\": [" + num(offset_in_pose ? offset : 0) + ", " + num(offset_in_pose ? offset : 0) + ", " +
         num(theta0) + "]";
    const auto& e = grasp.edges;
    const std::string edges = "[" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ", " + std::to_string(e[2]) + "]";
    if (home) {
      s += ", \"contact_edges\": " + edges + ", \"discs\": [";
      for (int i = 0; i < 3; ++i) {
        const size_t n = polygon.size();
        const Vec2 a = polygon[e[i]], b = polygon[(e[i] + 1) % n];
        const Vec2 out = -kernel::inward_normal(polygon, e[i]);
        const Vec2 w = world(a + grasp.at[i] * (b - a) + (r + 2.0) * out);
        s += (i ? ", [" : "[") + num(w.x()) + ", " + num(w.y()) + "]";
      }
      s += "]";
    } else {
      s += ", \"grasp\": {\"edges\": " + edges + ", \"at\": [" + num(grasp.at[0]) + ", " + num(grasp.at[1]) + ", " +
           num(grasp.at[2]) + "]}";
    }
    return s + "}";
  }
  /// The goal: the centroid moved by `move` (unit-polygon units) and turned by `turn`.
  std::array<io::Number, 3> goal(const Vec2& move, double turn) const {
    Vec2 c = Vec2::Zero();
    for (const Vec2& p : polygon) c += p;
    c /= static_cast<double>(polygon.size());
    const Vec2 c_obj = scale * c + (offset_in_pose ? Vec2::Zero() : Vec2(offset, offset));
    const Vec2 c_world = world(c);
    const Vec2 t = c_world + scale * move - kernel::rotate(theta0 + turn, c_obj);
    auto n = [](double v) {
      char b[40];
      std::snprintf(b, sizeof b, "%.17g", v);
      return io::parse_number(b, "goal");
    };
    return {n(t.x()), n(t.y()), n(theta0 + turn)};
  }
};

struct Outcome {
  planner::PlanResult plan;
  io::PlanSpec written;
  certify::Report report;
};

Outcome plan_and_certify(const UserScene& u, const Vec2& move, double turn) {
  Outcome o;
  const io::SceneSpec spec = io::parse_scene(io::parse_json(u.json()));
  o.plan = planner::plan_scene(spec, u.goal(move, turn), {});
  if (o.plan.status != planner::Status::Solved) return o;
  o.written = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(o.plan, spec))));
  o.report = certify_both(o.written);
  return o;
}

/// The centroid's path over the immobilized poses, from the written discs (oracle), in the units of
/// the unit polygon; and its largest distance from the straight segment.
void oracle_path(const UserScene& u, const Outcome& o, double* length, double* straight) {
  const kernel::Scene world = io::to_kernel(o.written.scene);
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : world.polygon) c += p;
  c /= static_cast<double>(world.polygon.size());
  std::array<Vec2, 3> q = world.discs;
  std::vector<Vec2> centres;
  size_t next = 0;
  for (size_t i = 0; i < o.written.steps.size(); ++i) {
    q[o.written.steps[i].disc] = {o.written.steps[i].to[0].value, o.written.steps[i].to[1].value};
    if (next < o.plan.immobilized_after.size() && static_cast<int>(i) == o.plan.immobilized_after[next]) {
      ++next;
      const kernel::Pose p = oracle::immobilized_pose(world, q);
      centres.push_back(kernel::to_world(p, c));
    }
  }
  *length = 0;
  for (size_t i = 1; i < centres.size(); ++i) *length += (centres[i] - centres[i - 1]).norm();
  *straight = centres.empty() ? 0 : (centres.back() - centres.front()).norm();
  *length /= u.scale;
  *straight /= u.scale;
}

UserScene random_user_scene(std::mt19937& rng, int t) {
  std::uniform_real_distribution<double> U(0, 1);
  UserScene u;
  for (int attempt = 0; attempt < 20; ++attempt) {
    u.polygon = oracle::random_convex_polygon(rng, 3 + static_cast<int>(U(rng) * 10));
    const planner::GraspResult g = planner::select_grasps(u.polygon, 0.05, 1, {});
    if (g.status == planner::Status::Solved) {
      u.grasp = g.grasps[0];
      break;
    }
  }
  const double offsets[] = {0, 1e3, 1e6}, scales[] = {1e-3, 1, 1e3};
  u.r = t % 2 ? 0.05 : 0.0;
  u.scale = scales[t % 3];
  u.offset = offsets[(t / 3) % 3];
  u.offset_in_pose = t % 4 < 2;
  u.theta0 = U(rng) < 0.5 ? 0.0 : 2 * kPi * U(rng);
  u.home = t % 5 == 0;
  return u;
}

}  // namespace

TEST_CASE("user scenes: every plan certifies exactly, with the path near the straight line", "[plan][certify][family]") {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> U(-1, 1);
  int planned = 0;
  std::vector<double> ratios;
  for (int t = 0; t < 18; ++t) {
    const UserScene u = random_user_scene(rng, t);
    const Vec2 move(1.5 * U(rng), 1.5 * U(rng));
    const double turn = kPi * U(rng);
    INFO("scene " << t << ": " << u.json() << " move " << move.transpose() << " turn " << turn);
    const Outcome o = plan_and_certify(u, move, turn);
    INFO(o.plan.message);
    REQUIRE(o.plan.status == planner::Status::Solved);
    ++planned;
    CHECK(o.report.verdict == Verdict::Certified);
    if (o.report.first_failure) INFO("first failure at step " << *o.report.first_failure);
    double length = 0, straight = 0;
    oracle_path(u, o, &length, &straight);
    const double diam = kernel::diameter(u.polygon);
    CHECK(length <= 1.2 * straight + diam + 1e-6);
    const int moves = static_cast<int>(o.plan.plan.steps.size());
    REQUIRE(o.plan.lower_bound_moves > 0);
    CHECK(moves >= o.plan.lower_bound_moves);
    ratios.push_back(double(moves) / o.plan.lower_bound_moves);
  }
  std::sort(ratios.begin(), ratios.end());
  INFO("moves / lower bound: median " << ratios[ratios.size() / 2] << ", worst " << ratios.back());
  CHECK(ratios[ratios.size() / 2] <= 1.5);
  CHECK(ratios.back() <= 2.5);
  CHECK(planned == 18);
}

TEST_CASE("user scenes: the plan is the same wherever the scene sits and whatever its scale", "[plan][family]") {
  std::mt19937 rng(7);
  for (int t = 0; t < 4; ++t) {
    UserScene base = random_user_scene(rng, 1);
    base.offset = 0;
    base.scale = 1;
    base.theta0 = 0;
    const Vec2 move(0.8, -0.5);
    const double turn = 0.4 * (t + 1);
    const io::SceneSpec spec0 = io::parse_scene(io::parse_json(base.json()));
    const planner::PlanResult ref = planner::plan_scene(spec0, base.goal(move, turn), {});
    REQUIRE(ref.status == planner::Status::Solved);
    for (double offset : {1e3, 1e6})
      for (double scale : {1e-3, 1e3})
        for (bool in_pose : {false, true}) {
          UserScene u = base;
          u.offset = offset;
          u.scale = scale;
          u.offset_in_pose = in_pose;
          INFO("offset " << offset << " scale " << scale << (in_pose ? " (pose)" : " (polygon)"));
          const planner::PlanResult r =
              planner::plan_scene(io::parse_scene(io::parse_json(u.json())), u.goal(move, turn), {});
          REQUIRE(r.status == planner::Status::Solved);
          REQUIRE(r.plan.steps.size() == ref.plan.steps.size());
          for (size_t i = 0; i < r.plan.steps.size(); ++i) CHECK(r.plan.steps[i].label == ref.plan.steps[i].label);
        }
  }
}

TEST_CASE("regression: the README's grasp scene plan certifies (the plan rewrote 1/10 as a double)", "[plan][certify]") {
  const std::string scene = R"({"polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "disc_radius": "0.05",
    "object_pose": [0, 0, 0], "grasp": {"edges": [0, 1, 2], "at": ["1/2", "1/2", "1/2"]}})";
  const io::SceneSpec spec = io::parse_scene(io::parse_json(scene));
  const planner::PlanResult r = planner::plan_scene(
      spec, {io::parse_number("0.5", "x"), io::parse_number("0.2", "y"), io::parse_number("0.3", "t")}, {});
  REQUIRE(r.status == planner::Status::Solved);
  const io::PlanSpec written = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(r, spec))));
  CHECK(written.scene.disc_radius.text == "0.05");
  CHECK(written.scene.polygon[2][0].text == "1/2");
  CHECK(certify_both(written).verdict == Verdict::Certified);
}

TEST_CASE("regression: a 1e-6 triangle 1e6 away plans like the unit one and certifies", "[plan][certify]") {
  const std::string tiny = R"({"polygon": [["0", "0"], ["0.000004", "0"], ["0", "0.000003"]], "disc_radius": "0.0000001",
    "object_pose": [1000000, 1000000, 0], "grasp": {"edges": [0, 1, 2], "at": ["0.375", "0.58", "0.5"]}})";
  const std::string unit = R"({"polygon": [["0", "0"], ["4", "0"], ["0", "3"]], "disc_radius": "0.1",
    "object_pose": [0, 0, 0], "grasp": {"edges": [0, 1, 2], "at": ["0.375", "0.58", "0.5"]}})";
  const io::SceneSpec st = io::parse_scene(io::parse_json(tiny)), su = io::parse_scene(io::parse_json(unit));
  auto n = [](const char* t) { return io::parse_number(t, "goal"); };
  const planner::PlanResult rt = planner::plan_scene(st, {n("1000000.000001"), n("1000000.0000005"), n("0.3")}, {});
  const planner::PlanResult ru = planner::plan_scene(su, {n("1"), n("0.5"), n("0.3")}, {});
  REQUIRE(rt.status == planner::Status::Solved);
  REQUIRE(ru.status == planner::Status::Solved);
  CHECK(rt.plan.steps.size() == ru.plan.steps.size());
  CHECK(certify_both(io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(rt, st))))).verdict ==
        Verdict::Certified);
}
