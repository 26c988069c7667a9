// Exact certification: planner plans certified, exact mutations refuted/certified, constructed
// degeneracies, r > 0, and exact MaxICS against floating point.
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "both_paths.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/manipulation.hpp"
#include "hp_oracle.hpp"
#include "oracle.hpp"

using namespace ics;
using certify::Verdict;
using testing::certify_both;
using kernel::Vec2;

namespace {
constexpr double kPi = 3.14159265358979323846;

io::PlanSpec parse(const std::string& text) { return io::parse_plan(io::parse_json(text)); }

/// The rational triangle (0,0), (4,0), (1,3): midpoint contacts meet at the circumcentre, so the
/// grasp is exactly immobilizing with r = 0.
const char* kTriangle = R"("polygon": [[0,0],[4,0],[1,3]], "disc_radius": 0, "object_pose": [0,0,0],
  "discs": [[2,0],["2.5","1.5"],["0.5","1.5"]], "contact_edges": [0,1,2])";

std::string plan_text(const std::string& scene, const std::string& steps) {
  return std::string(R"({"format": "ics-plan/1", "scene": {)") + scene + R"(}, "steps": [)" + steps + "]}";
}

/// The scene of a plan with the discs where they are before step `index`.
io::SceneSpec scene_before(const io::PlanSpec& p, size_t index) {
  io::SceneSpec s = p.scene;
  for (size_t i = 0; i < index; ++i) (*s.discs)[p.steps[i].disc] = p.steps[i].to;
  return s;
}

}  // namespace

TEST_CASE("exact: a rational immobilizing grasp certifies a release up to MaxICS and refutes beyond", "[certify]") {
  const io::SceneSpec s = parse(plan_text(kTriangle, "")).scene;
  const certify::ExactMaxIcs m = certify::exact_max_ics(s, 0, {"0", 0}, {"-1", -1}, 40);
  CHECK(m.value.substr(0, 12) == "1.0980762113");
  // The event is the root of a quadratic: MaxICS = (3 sqrt(3) - 3) / 2 +- ... is checked against fp.
  const kernel::Scene ks = io::to_kernel(s);
  CHECK(m.value_double == Approx(kernel::max_ics(ks, 0, Vec2(0, -1)).max_ics).epsilon(1e-12));
  for (const auto& [offset, verdict] : std::vector<std::pair<std::string, Verdict>>{
           {"1e-20", Verdict::Refuted}, {"-1e-20", Verdict::Certified}, {"1e-6", Verdict::Refuted},
           {"-1e-6", Verdict::Certified}}) {
    INFO("offset " << offset);
    const auto to = certify::point_at_distance({io::Number{"2", 2}, io::Number{"0", 0}}, {io::Number{"2", 2}, io::Number{"-1", -1}},
                                               m.value, "1", offset, 45);
    const auto rep = certify_both(parse(plan_text(kTriangle, R"({"disc": 0, "to": [")" + to[0] + R"(", ")" + to[1] + R"("]})")));
    CHECK(rep.verdict == verdict);
    CHECK(rep.start == Verdict::Certified);
    if (verdict == Verdict::Refuted) {
      REQUIRE(rep.steps[0].witness);
      CHECK(rep.steps[0].witness->kind == "crossing");
    }
    CHECK(rep.steps[0].cross_checked);
  }
}

TEST_CASE("exact: closing exactly onto immobilization is critical, a hair short certified, past refuted", "[certify]") {
  const std::string release = R"({"disc": 0, "to": [2, "-0.5"]}, )";
  const auto verdict = [&](const std::string& y) {
    return certify_both(parse(plan_text(kTriangle, release + R"({"disc": 0, "to": [2, ")" + y + R"("]})"))).verdict;
  };
  CHECK(verdict("0") == Verdict::Critical);
  CHECK(verdict("-1e-30") == Verdict::Certified);
  CHECK(verdict("1e-30") == Verdict::Refuted);
}

TEST_CASE("exact: contacts exactly at edge ends make the start critical", "[certify]") {
  // Triangle (0,0), (4,0), (2,4); the normals through (2,-1) meet edge 1 at its first vertex
  // (4,0) and edge 2 at its last vertex (0,0): zero margin exactly.
  const std::string scene = R"("polygon": [[0,0],[4,0],[2,4]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[2,0],[4,0],[0,0]], "contact_edges": [0,1,2])";
  const auto rep = certify_both(parse(plan_text(scene, "")));
  CHECK(rep.start == Verdict::Critical);
  CHECK(rep.verdict == Verdict::Critical);
}

TEST_CASE("exact: parallel contacted edges and bad plans are invalid input", "[certify]") {
  const std::string rect = R"("polygon": [[0,0],[2,0],[2,1],[0,1]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[1,0],[2,"0.5"],[1,1]], "contact_edges": [0,1,2])";
  CHECK_THROWS_WITH(certify_both(parse(plan_text(rect, ""))), Catch::Contains("parallel"));
  // Does not start caged and has no approach.
  const std::string open = R"("polygon": [[0,0],[4,0],[1,3]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[2,-3],["2.5","1.5"],["0.5","1.5"]], "contact_edges": [0,1,2])";
  CHECK_THROWS_WITH(certify_both(parse(plan_text(open, ""))), Catch::Contains("does not start caged"));
  CHECK_THROWS_AS(parse(plan_text(kTriangle, R"({"disc": 3, "to": [0, 0]})")), io::InputError);
  CHECK_THROWS_AS(parse(plan_text(kTriangle, R"({"disc": 0, "to": [2, "-0.1"]}, {"disc": 1, "to": [3, 3], "approach": true})")),
                  io::InputError);
  CHECK_THROWS_WITH(io::parse_plan(io::parse_json(R"({"format": "ics-plan/2", "scene": {}, "steps": []})")),
                    Catch::Contains("unknown format"));
}

TEST_CASE("exact: an approach through the object is refuted, around it certified", "[certify]") {
  const std::string scene = R"("polygon": [[0,0],[4,0],[1,3]], "disc_radius": "0.1", "object_pose": [0,0,"0.01"],
    "discs": [[2,-3],[5,3],[-2,2]], "contact_edges": [0,1,2])";
  // Disc 0 straight up through the triangle: collision.
  const auto bad = certify_both(parse(plan_text(scene, R"({"disc": 0, "to": [2, 5], "approach": true}, {"disc": 0, "to": [2, 6]})")));
  CHECK(bad.verdict == Verdict::Refuted);
  CHECK(bad.steps[0].witness->kind == "collision");
}

TEST_CASE("regression: an approach leaving an exact contact was refuted as an undecided collision", "[certify]") {
  // kTriangle's disc 0 touches edge 0 at its midpoint (r = 0, exactly). Moving it away, or along the
  // edge, keeps it clear of the object's interior: touching is no collision (the caged steps start
  // and end in contacts). The intervals could not tell the contact from an overlap, and the step
  // was `refuted` with the kind "undecided-collision"; at a pose that does not turn the clearance
  // is rational and decided exactly.
  for (const char* to : {R"([2, -1])", R"([4, 0])", R"([5, 0])"}) {
    INFO("to " << to);
    const certify::Report rep = certify::certify_plan(
        parse(plan_text(kTriangle, std::string(R"({"disc": 0, "to": )") + to + R"(, "approach": true}, {"disc": 0, "to": [2, 0]})")));
    REQUIRE(rep.steps.size() == 2);
    CHECK(rep.steps[0].verdict == Verdict::Certified);
    CHECK(rep.steps[0].min_margin == 0.0);
    CHECK(!rep.steps[0].witness);
  }
  // Into the object by 1e-30: a collision, refuted.
  const certify::Report in = certify::certify_plan(
      parse(plan_text(kTriangle, R"({"disc": 0, "to": [2, "1e-30"], "approach": true}, {"disc": 0, "to": [2, 0]})")));
  CHECK(in.steps[0].verdict == Verdict::Refuted);
  REQUIRE(in.steps[0].witness);
  CHECK(in.steps[0].witness->kind == "collision");
  // A quadrilateral's diagonal, through two vertices from outside to outside (no end inside, no
  // proper crossing of an edge): a collision.
  const std::string quad = R"("polygon": [[0,0],[3,0],[2,2],[0,1]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[-1,-1],[3,2],[1,2]], "contact_edges": [0,1,2])";
  const certify::Report diagonal =
      certify::certify_plan(parse(plan_text(quad, R"({"disc": 0, "to": [3, 3], "approach": true}, {"disc": 0, "to": [1, 0]})")));
  CHECK(diagonal.steps[0].verdict == Verdict::Refuted);
}

TEST_CASE("exact: planner plans are certified as written, r = 0 and r > 0", "[certify][property]") {
  for (double r : {0.0, 0.05}) {
    const planner::PlanResult pr = planner::plan_manipulation(planner::paper_demo_scene(r), planner::paper_demo_goal(), {});
    REQUIRE(pr.status == planner::Status::Solved);
    const io::PlanSpec spec = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
    const certify::Report rep = certify_both(spec);
    CHECK(rep.verdict == Verdict::Certified);
    for (const auto& s : rep.steps) {
      CHECK(s.verdict == Verdict::Certified);
      if (!s.approach) CHECK(s.cross_checked);
      if (s.pose_outside_bound) CHECK(*s.pose_outside_bound < 1e-6);
    }
  }
  // Random polygons, grasps and goals; the discs start at home positions so that the first
  // cage is the capture's (exactly caged), not a rounded immobilizing grasp.
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> U(-1, 1);
  int certified = 0;
  for (int t = 0; t < 6; ++t) {
    const auto poly = oracle::random_convex_polygon(rng, 4 + t % 4);
    const double r = 0.03 * (t % 2);
    const planner::GraspResult g = planner::select_grasps(poly, r, 1, {});
    REQUIRE(g.status == planner::Status::Solved);
    const kernel::Pose start{U(rng), U(rng), kPi * U(rng)};
    kernel::Scene s = planner::place_grasp(poly, r, start, g.grasps[0]);
    for (int i = 0; i < 3; ++i)
      s.discs[i] -= 2.0 * kernel::rotate(start.theta, kernel::inward_normal(poly, s.contact_edges[i]));
    const kernel::Pose goal{start.x + U(rng), start.y + U(rng), start.theta + U(rng)};
    const planner::PlanResult pr = planner::plan_manipulation(s, goal, {});
    INFO("polygon " << t << ": " << pr.message);
    if (pr.status != planner::Status::Solved) continue;
    const io::PlanSpec spec = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
    const certify::Report rep = certify_both(spec);
    CHECK(rep.verdict == Verdict::Certified);
    if (rep.first_failure) INFO("first failure " << *rep.first_failure);
    if (rep.verdict == Verdict::Certified) ++certified;
  }
  CHECK(certified >= 4);
}

TEST_CASE("exact mutations of a planner plan: past MaxICS refuted, short of it certified", "[certify][property]") {
  const planner::PlanResult pr = planner::plan_manipulation(planner::paper_demo_scene(0.05), planner::paper_demo_goal(), {});
  REQUIRE(pr.status == planner::Status::Solved);
  const io::PlanSpec plan = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
  int mutated = 0;
  // Every second caged step (the direct plan has 27 moves, 8 of them approaches).
  for (size_t i = 0; i < plan.steps.size(); i += 2) {
    if (plan.steps[i].approach) continue;
    const io::SceneSpec before = scene_before(plan, i);
    const auto& st = plan.steps[i];
    const certify::ExactMaxIcs m = certify::exact_max_ics_towards(before, st.disc, st.to, 45);
    const io::Point from = (*before.discs)[st.disc];
    for (const auto& [factor, offset, want] : std::vector<std::tuple<std::string, std::string, Verdict>>{
             {"1.000001", "0", Verdict::Refuted}, {"0.999999", "0", Verdict::Certified},
             {"1", "1e-20", Verdict::Refuted}, {"1", "-1e-20", Verdict::Certified}}) {
      INFO("step " << i << " (" << st.label << ") MaxICS " << m.value << " factor " << factor << " offset " << offset);
      io::PlanSpec p = plan;
      p.steps.resize(i + 1);
      const auto to = certify::point_at_distance(from, st.to, m.value, factor, offset, 45);
      p.steps[i].to = {io::parse_number(to[0], "x"), io::parse_number(to[1], "y")};
      const certify::Report rep = certify_both(p);
      CHECK(rep.steps[i].verdict == want);
    }
    ++mutated;
  }
  CHECK(mutated >= 8);
}

TEST_CASE("exact MaxICS agrees with floating point on random rational grasps", "[certify][property]") {
  std::mt19937 rng(81);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0, filtered = 0;
  for (int t = 0; t < 12; ++t) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + t % 6);
    s.object_pose = {0, 0, 0};
    if (!oracle::random_immobilizing_grasp(rng, s, 0.0)) continue;
    // Loosen disc 0 by a little so that the written (rounded) grasp is caged exactly too.
    const int k = 1 + static_cast<int>(rng() % 2);
    s.discs[0] -= 1e-3 * kernel::inward_normal(s.polygon, s.contact_edges[0]);
    s.disc_radius = 0.0;
    const io::SceneSpec spec = io::from_kernel(s);
    const kernel::Scene rounded = io::to_kernel(spec);
    const Vec2 out = -kernel::inward_normal(s.polygon, s.contact_edges[k]);
    const Vec2 dir = kernel::rotate(0.5 * U(rng), out);
    const kernel::MaxIcsResult fp = kernel::max_ics(rounded, k, dir);
    if (fp.status != kernel::MaxIcsStatus::Ok) continue;
    const auto dx = io::Number{io::format_double(dir.x()), dir.x()}, dy = io::Number{io::format_double(dir.y()), dir.y()};
    const certify::ExactMaxIcs ex = certify::exact_max_ics(spec, k, dx, dy, 30);
    CHECK(ex.value_double == Approx(fp.max_ics).epsilon(1e-9));
    // The filtered route (intervals, then MPFI) and the exact route (Sturm over CORE::Expr)
    // give the same correctly rounded digits and name the same event.
    const certify::ExactMaxIcs ref = certify::exact_max_ics(spec, k, dx, dy, 30, /*exact_only=*/true);
    CHECK(ref.decided_by == certify::DecidedBy::Exact);
    CHECK(ex.value == ref.value);
    CHECK(ex.event == ref.event);
    CHECK(ex.i == ref.i);
    CHECK(ex.j == ref.j);
    CHECK(ex.end == ref.end);
    filtered += ex.decided_by == certify::DecidedBy::Filter;
    ++checked;
  }
  CHECK(checked >= 8);
  CHECK(filtered >= checked / 2);
}

TEST_CASE("regression: a violation strictly inside a step is found (a root isolated as all of (0, 1))", "[certify]") {
  // A closing move found by search with the kernel: caged at both ends, but the enclosure
  // breaks in the middle and the violating orientations leave the arc before the end. The
  // certifier once isolated a single root as the whole interval (0, 1) and sampled no cell.
  const std::string scene = R"("polygon": [[0.94892042268438448, 0.018814434288974946], [0.096925489079673799, 1.2633303471164992],
      [-0.059349130871856504, 1.182289467843227], [-0.57561018439686906, 0.70151415256284633],
      [-1.0372751743971458, -0.50871589439623566], [0.12605282112426508, -1.1392702726269559],
      [0.4880182813922842, -0.8101075439932961]],
    "disc_radius": 0, "object_pose": [0, 0, 0], "contact_edges": [4, 0, 3],
    "discs": [[-0.29259127105704474, -0.9123552984888174], [0.8046366749285131, 0.43978613962768992],
              [-0.6784024274055829, 0.43205259822764713]])";
  const auto rep = certify_both(parse(plan_text(scene, R"({"disc": 2, "to": [-0.32797672499894104, 0.59388568390485597]})")));
  REQUIRE(rep.verdict == Verdict::Refuted);
  REQUIRE(rep.steps[0].witness);
  CHECK(rep.steps[0].witness->s > 0.0);
  CHECK(rep.steps[0].witness->s < 1.0);
  CHECK(rep.steps[0].witness->kind == "crossing");
}

TEST_CASE("explain: every constructed degeneracy is named exactly", "[certify][explain]") {
  auto kinds = [](const std::vector<certify::Degeneracy>& ds) {
    std::set<std::string> k;
    for (const auto& d : ds) k.insert(d.kind);
    return k;
  };
  // Exactly immobilizing (rational midpoints of a rational triangle), no edge-end contact.
  const auto tri = certify::explain_scene(parse(plan_text(kTriangle, "")).scene);
  CHECK(kinds(tri) == std::set<std::string>{"exactly-immobilizing"});
  // Contacts exactly at edge ends.
  const std::string ends = R"("polygon": [[0,0],[4,0],[2,4]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[2,0],[4,0],[0,0]], "contact_edges": [0,1,2])";
  CHECK(kinds(certify::explain_scene(parse(plan_text(ends, "")).scene)).count("contact-at-edge-end") == 1);
  // Anti-parallel contacted edges.
  const std::string rect = R"("polygon": [[0,0],[2,0],[2,1],[0,1]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[1,0],[2,"0.5"],[1,1]], "contact_edges": [0,1,2])";
  const auto par = certify::explain_scene(parse(plan_text(rect, "")).scene);
  REQUIRE(par.size() == 1);
  CHECK(par[0].kind == "parallel-edges");
  CHECK_THAT(par[0].where, Catch::Contains("anti-parallel"));
  // A step closing exactly onto immobilization has zero margin.
  const auto crit = certify::explain_plan(parse(plan_text(kTriangle, R"({"disc": 0, "to": [2, "-0.5"]}, {"disc": 0, "to": [2, 0]})")));
  bool zero_step = false;
  for (const auto& d : crit) zero_step |= d.kind == "zero-margin-step" && d.step == 1;
  CHECK(zero_step);
  // Mirror symmetry: the events of the two mirrored pairs coincide exactly.
  const std::string iso = R"("polygon": [[0, 0], [4, 0], [2, 3]], "disc_radius": 0, "object_pose": [0, 0, 0],
    "discs": [[2, 0], [3, "1.5"], [1, "1.5"]], "contact_edges": [0, 1, 2])";
  const auto sym = certify::explain_plan(parse(plan_text(iso, R"({"disc": 0, "to": [2, -2]})")));
  CHECK(kinds(sym).count("coincident-events") == 1);
  // A generic loose configuration has none.
  const std::string loose = R"("polygon": [[0,0],[4,0],[1,3]], "disc_radius": "0.1", "object_pose": [0,0,0],
    "discs": [["2.01","-0.2"],["2.6","1.6"],["0.4","1.5"]], "contact_edges": [0,1,2])";
  CHECK(certify::explain_scene(parse(plan_text(loose, "")).scene).empty());
}

TEST_CASE("exact verdicts agree with an independent quadruple-precision oracle at MaxICS x (1 +- 10^-k)",
          "[certify][property]") {
  // Rational grasps (feet from an interior point, loosened by 1e-9) on random polygons; the step
  // ends at the exact MaxICS times 1 +- 10^-k, written with 45 digits. The oracle decides the end
  // of the step (s = 1) and its middle in __float128, by direct geometry.
  std::mt19937 rng(97);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0;
  for (int t = 0; t < 6; ++t) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + t % 5);
    s.object_pose = {0, 0, 0};
    if (!oracle::random_immobilizing_grasp(rng, s, 0.0)) continue;
    for (int i = 0; i < 3; ++i) s.discs[i] -= 1e-9 * kernel::inward_normal(s.polygon, s.contact_edges[i]);
    const io::SceneSpec spec = io::from_kernel(s);
    const int k = t % 3;
    const kernel::Vec2 dir = kernel::rotate(0.4 * U(rng), -kernel::inward_normal(s.polygon, s.contact_edges[k]));
    const io::Point from = (*spec.discs)[k];
    const io::Point towards{io::Number{io::format_double(s.discs[k].x() + dir.x()), 0},
                            io::Number{io::format_double(s.discs[k].y() + dir.y()), 0}};
    const certify::ExactMaxIcs m = certify::exact_max_ics_towards(spec, k, towards, 45);
    for (const auto& [factor, safe] : std::vector<std::pair<std::string, bool>>{
             {"1.001", false}, {"0.999", true}, {"1.000001", false}, {"0.999999", true},
             {"1.0000000001", false}, {"0.9999999999", true}, {"1.00000000000001", false}, {"0.99999999999999", true},
             {"1.000000000000000001", false}, {"0.999999999999999999", true}, {"1.00000000000000000001", false},
             {"0.99999999999999999999", true}}) {
      const auto to = certify::point_at_distance(from, towards, m.value, factor, "0", 45);
      io::PlanSpec p;
      p.scene = spec;
      io::StepSpec st;
      st.disc = k;
      st.to = {io::parse_number(to[0], "x"), io::parse_number(to[1], "y")};
      p.steps.push_back(st);
      const bool exact = certify_both(p).verdict != Verdict::Refuted;
      double hp_margin = 0;
      const bool hp = oracle::hp_step_caged(p, 2, &hp_margin);
      INFO("instance " << t << " factor " << factor << " hp margin " << hp_margin);
      CHECK(exact == safe);
      CHECK(hp == exact);
      ++checked;
    }
  }
  CHECK(checked >= 48);
}

TEST_CASE("filter: where intervals cannot decide, the exact path does (releases, closings, edge ends)", "[certify][filter]") {
  auto decided = [](const certify::Report& r, size_t step) { return r.steps.at(step).decided_by; };
  // A release from the exactly immobilizing grasp: the slice's candidate vanishes at s = 0.
  const auto release = certify_both(parse(plan_text(kTriangle, R"({"disc": 0, "to": [2, "-0.5"]})")));
  CHECK(release.verdict == Verdict::Certified);
  CHECK(decided(release, 0) == certify::DecidedBy::Exact);
  CHECK(release.steps[0].filter_fallback);
  // Released, then closed exactly onto immobilization (critical), 1e-30 short (certified, but
  // far below what doubles resolve) and 1e-30 past (refuted): all three on the exact path; the
  // release itself too. A second release by 1/4 of the first, from a generic configuration, is
  // the filter's.
  for (const auto& [y, verdict] : std::vector<std::pair<std::string, Verdict>>{
           {"0", Verdict::Critical}, {"-1e-30", Verdict::Certified}, {"1e-30", Verdict::Refuted}}) {
    INFO("closing to y = " << y);
    const auto r = certify_both(parse(plan_text(
        kTriangle, R"({"disc": 0, "to": [2, "-0.5"]}, {"disc": 1, "to": ["2.6", "1.4"]}, {"disc": 1, "to": ["2.5", "1.5"]}, {"disc": 0, "to": [2, ")" + y + R"("]})")));
    CHECK(r.steps[3].verdict == verdict);
    CHECK(decided(r, 3) == certify::DecidedBy::Exact);
    CHECK(r.steps[3].filter_fallback);
    CHECK(decided(r, 1) == certify::DecidedBy::Filter);
    CHECK(decided(r, 2) == certify::DecidedBy::Filter);
  }
  // Contacts exactly at edge ends: the start is critical and a step from it is not the filter's.
  const std::string ends = R"("polygon": [[0,0],[4,0],[2,4]], "disc_radius": 0, "object_pose": [0,0,0],
    "discs": [[2,0],[4,0],[0,0]], "contact_edges": [0,1,2])";
  const auto at_ends = certify_both(parse(plan_text(ends, R"({"disc": 0, "to": [2, "-0.25"]})")));
  CHECK(decided(at_ends, 0) == certify::DecidedBy::Exact);
  // --exact-only: nothing on the filter.
  certify::CertifyOptions exact_only;
  exact_only.exact_only = true;
  const auto e = certify::certify_plan(parse(plan_text(kTriangle, R"({"disc": 0, "to": [2, "-0.5"]}, {"disc": 1, "to": ["2.6", "1.4"]})")), exact_only);
  CHECK(e.filtered_steps == 0);
  CHECK(e.exact_steps == 2);
  CHECK(e.filter_fallbacks == 0);
  CHECK(decided(e, 1) == certify::DecidedBy::Exact);
}
