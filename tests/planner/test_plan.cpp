// Full plans: every caged step checked by the oracle, poses, goals, both methods.
#include <catch2/catch.hpp>
#include <random>

#include "ics/kernel/cage.hpp"
#include "ics/planner/manipulation.hpp"
#include "oracle.hpp"

using namespace ics::planner;
using ics::kernel::Vec2;
namespace k = ics::kernel;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Replays the plan: approach steps clear of the object, caged steps caged (oracle, sampled),
/// and the pose after every closing move equal to where the discs immobilize the object.
void check_plan(const PlanResult& r, const Pose& goal, int samples) {
  REQUIRE(r.status == Status::Solved);
  const Plan& p = r.plan;
  const double diam = k::diameter(p.start.polygon);
  std::array<Vec2, 3> q = p.start.discs;
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const Step& s = p.steps[i];
    INFO("step " << i << ": " << s.label);
    if (s.approach) {
      CHECK(k::segment_polygon_distance(p.start.polygon, p.start.object_pose, q[s.disc], s.to) >=
            p.start.disc_radius - 1e-12);
    } else {
      double smallest = 0;
      CHECK(ics::oracle::move_caged(p.start, q, s.disc, s.to, samples, 1e-9 * diam, 1e-9 * diam, &smallest));
    }
    q[s.disc] = s.to;
    const bool closing = s.label.find("close") != std::string::npos || s.label.find("push") != std::string::npos;
    if (closing) {
      const Pose im = ics::oracle::immobilized_pose(p.start, q);
      CHECK(im.x == Approx(s.object_pose.x).margin(1e-6 * diam));
      CHECK(im.y == Approx(s.object_pose.y).margin(1e-6 * diam));
      CHECK(k::wrap_angle(im.theta - s.object_pose.theta) == Approx(0).margin(1e-5));
    }
  }
  const Pose& last = p.steps.back().object_pose;
  // The last recorded pose is inside the tiny cage the closing slack leaves around the goal.
  CHECK(std::abs(last.x - goal.x) < 1e-7 * diam);
  CHECK(std::abs(last.y - goal.y) < 1e-7 * diam);
  CHECK(std::abs(k::wrap_angle(last.theta - goal.theta)) < 1e-7);
  // The discs end at the grasp applied to the goal pose (within the slack and rounding).
  const Pose im = ics::oracle::immobilized_pose(p.start, q);
  CHECK(im.x == Approx(goal.x).margin(1e-6));
  CHECK(k::wrap_angle(im.theta - goal.theta) == Approx(0).margin(1e-5));
}
}  // namespace

TEST_CASE("the paper's demo plans and every step is caged (direct method)", "[plan]") {
  const PlanResult r = plan_manipulation(paper_demo_scene(0), paper_demo_goal(), Options{});
  REQUIRE(r.status == Status::Solved);
  CHECK(r.captured);
  CHECK(r.rotation_cycles >= 2);
  CHECK(r.translation_cycles >= 2);
  check_plan(r, paper_demo_goal(), 30);
}

TEST_CASE("the paper's demo with the paper's method and with r > 0", "[plan]") {
  Options o;
  o.method = Method::Paper;
  const PlanResult r = plan_manipulation(paper_demo_scene(0), paper_demo_goal(), o);
  check_plan(r, paper_demo_goal(), 20);
  const PlanResult rr = plan_manipulation(paper_demo_scene(0.05), paper_demo_goal(), Options{});
  check_plan(rr, paper_demo_goal(), 20);
}

TEST_CASE("regression: the paper method's step is cut short where q' does not exist (trap 2)", "[plan]") {
  // For the unit triangle the re-immobilizing configuration of the translation step stops
  // existing at delta = 1 - sqrt(3)/2, where the direct method goes on to MaxICS.
  const k::Scene s = k::paper_triangle_scene(0);
  Options paper;
  paper.method = Method::Paper;
  const TranslationCycle cp = max_translation_step(s, k::inward_normal(s.polygon, 0), paper);
  const TranslationCycle cd = max_translation_step(s, k::inward_normal(s.polygon, 0), Options{});
  REQUIRE(cp.status == Status::Solved);
  REQUIRE(cd.status == Status::Solved);
  CHECK(cp.step <= 1 - std::sqrt(3.0) / 2);
  CHECK(cp.step == Approx(1 - std::sqrt(3.0) / 2).epsilon(1e-3));
  CHECK(cd.step > 2 * cp.step);
}

TEST_CASE("random polygons, grasps and goals: plans are caged at every sampled instant", "[plan][property]") {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> U(-1, 1);
  int solved = 0;
  for (int t = 0; t < 8; ++t) {
    const auto poly = ics::oracle::random_convex_polygon(rng, 4 + t % 5);
    const GraspResult g = select_grasps(poly, 0.02 * (t % 2), 1, Options{});
    REQUIRE(g.status == Status::Solved);
    const Pose start{U(rng), U(rng), kPi * U(rng)};
    k::Scene s = place_grasp(poly, 0.02 * (t % 2), start, g.grasps[0]);
    const Pose goal{start.x + 2 * U(rng), start.y + 2 * U(rng), start.theta + 1.5 * U(rng)};
    Options o;
    o.method = t % 3 == 0 ? Method::Paper : Method::Direct;
    const PlanResult r = plan_manipulation(s, goal, o);
    INFO("polygon " << t << ": " << r.message);
    if (r.status == Status::Infeasible) continue;  // a grasp may not rotate this way; it says why
    check_plan(r, goal, 8);
    ++solved;
  }
  CHECK(solved >= 6);
}

TEST_CASE("planner bad input: invalid scene, non-finite goal, impossible capture", "[plan]") {
  k::Scene s = paper_demo_scene(0);
  s.disc_radius = -1;
  CHECK(plan_manipulation(s, paper_demo_goal(), Options{}).status == Status::InvalidInput);
  CHECK(plan_manipulation(paper_demo_scene(0), {NAN, 0, 0}, Options{}).status == Status::InvalidInput);
  k::Scene rect;
  rect.polygon = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
  rect.contact_edges = {0, 1, 2};
  rect.discs = {Vec2(1, -3), Vec2(5, 0.5), Vec2(1, 4)};
  const PlanResult r = plan_manipulation(rect, {0, 0, 0}, Options{});
  CHECK(r.status == Status::Infeasible);
  CHECK_THAT(r.message, Catch::Contains("parallel"));
}

TEST_CASE("regression: plan_scene with a goal Number built by hand as nan threw mpz_set_str", "[plan]") {
  const ics::io::SceneSpec s = ics::io::from_kernel(paper_demo_scene(0));
  std::array<ics::io::Number, 3> goal{ics::io::Number{"nan", std::nan("")}, ics::io::Number{"0", 0.0},
                                      ics::io::Number{"0", 0.0}};
  PlanResult r = plan_scene(s, goal, Options{});
  CHECK(r.status == Status::InvalidInput);
  CHECK_THAT(r.message, Catch::StartsWith("goal: "));
  goal[0] = ics::io::Number{"0.1", 0.2};  // a value its text does not say
  CHECK(plan_scene(s, goal, Options{}).status == Status::InvalidInput);
  goal[0] = ics::io::Number{"1/10", 0.1};
  CHECK(plan_scene(s, goal, Options{}).status == Status::Solved);
}

TEST_CASE("regression: the lower bound of a far goal's moves wrapped round an int", "[plan][regression]") {
  // The goal a million diameters away (a user's polygon written at 5e5 with the pose 0, the goal
  // given as the polygon's place): 4.35e9 moves were reported as 59 641 322 (3 * cycles in an
  // int); under the complete criterion, with a larger translation per cycle, the figure came out
  // negative, passed the --max-moves check, and the planner ran 40 s to its move limit. The
  // oracle, independent of the survey: no cycle translates the object more than 2 diameters (the
  // planner's cycles are searched up to that), and a cycle is three moves.
  const k::Scene s = paper_demo_scene(0);
  const double d = k::diameter(s.polygon);
  for (const double far : {1e4, 1e6, 1e9}) {
    const Pose goal{s.object_pose.x + far * d, s.object_pose.y, 0};
    Options o;
    const PlanResult r = plan_manipulation(s, goal, o);
    INFO("goal " << far << " diameters away: " << r.message);
    CHECK(r.status == Status::Infeasible);
    CHECK(r.lower_bound_moves >= static_cast<long long>(3 * far / 2) - 3);
    CHECK_THAT(r.message, Catch::Contains("the goal needs at least " + std::to_string(r.lower_bound_moves)));
    if (far >= 1e9) CHECK_THAT(r.message, Catch::Contains("more than any --max-moves allows"));
    // The paper's method counted its translation cycles in an int too (3 n wrapped round).
    o.method = Method::Paper;
    const PlanResult p = plan_manipulation(s, goal, o);
    CHECK(p.status == Status::Infeasible);
    CHECK(p.plan.steps.size() <= 20000u);
  }
}
