// The complete criterion's certifier: against the exact ICS MaxICS where the two criteria agree,
// against the floating-point complete MaxICS on random grasps, escape paths by sampling, plans.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/manipulation.hpp"
#include "oracle.hpp"
#include "path_check.hpp"
#include "reference_scenes.hpp"

using namespace ics;
using certify::Verdict;
using kernel::Vec2;

namespace {

using i128 = __int128;
i128 gcd(i128 a, i128 b) {
  if (a < 0) a = -a;
  if (b < 0) b = -b;
  while (b != 0) a %= b, std::swap(a, b);
  return a;
}
/// Exact fractions for transforming scene text (numerators stay far below 2^127 here).
struct Frac {
  i128 n = 0, d = 1;
  Frac(i128 num = 0, i128 den = 1) : n(num), d(den) {
    if (d < 0) n = -n, d = -d;
    const i128 g = gcd(n, d);
    if (g > 1) n /= g, d /= g;
  }
  friend Frac operator+(const Frac& a, const Frac& b) { return {a.n * b.d + b.n * a.d, a.d * b.d}; }
  friend Frac operator-(const Frac& a, const Frac& b) { return {a.n * b.d - b.n * a.d, a.d * b.d}; }
  friend Frac operator*(const Frac& a, const Frac& b) { return {a.n * b.n, a.d * b.d}; }
  static std::string str(i128 v) {
    if (v == 0) return "0";
    const bool neg = v < 0;
    if (neg) v = -v;
    std::string s;
    while (v > 0) s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(v % 10))), v /= 10;
    return neg ? "-" + s : s;
  }
  std::string text() const { return d == 1 ? str(n) : str(n) + "/" + str(d); }
  double value() const { return static_cast<double>(n) / static_cast<double>(d); }
};
io::Number number(const Frac& f) { return {f.text(), f.value()}; }

/// The unit triangle with discs at the edge midpoints (r = 0), moved by the exact similarity
/// x -> scale (R x) + shift with R = ((c, -s), (s, c)), c = 3/5, s = 4/5 when rotated.
io::SceneSpec midpoint_triangle_spec(bool rotated, const Frac& scale, const Frac& shift) {
  const Frac h(8660254037844386, 10000000000000000LL);  // the height sqrt(3)/2, as a decimal
  const std::vector<std::array<Frac, 2>> poly{{Frac(0), Frac(0)}, {Frac(1), Frac(0)}, {Frac(1, 2), h}};
  const std::array<std::array<Frac, 2>, 3> discs{{{Frac(1, 2), Frac(0)}, {Frac(3, 4), h * Frac(1, 2)}, {Frac(1, 4), h * Frac(1, 2)}}};
  const Frac c = rotated ? Frac(3, 5) : Frac(1), s = rotated ? Frac(4, 5) : Frac(0);
  auto map = [&](const std::array<Frac, 2>& p) {
    return io::Point{number(scale * (c * p[0] - s * p[1]) + shift), number(scale * (s * p[0] + c * p[1]) + shift)};
  };
  io::SceneSpec spec;
  for (const auto& p : poly) spec.polygon.push_back(map(p));
  spec.discs = std::array<io::Point, 3>{map(discs[0]), map(discs[1]), map(discs[2])};
  // The polygon itself is moved (object frame = world frame): the pose stays the identity.
  spec.object_pose = {io::Number{"0", 0.0}, io::Number{"0", 0.0}, io::Number{"0", 0.0}};
  return spec;
}

/// A one-step plan: disc k of the scene to its centre + t (dx, dy) (t and the direction as doubles, exactly).
io::PlanSpec one_step(const io::SceneSpec& scene, int k, const Vec2& dir, double t, const std::string& criterion = "") {
  io::PlanSpec p;
  p.scene = scene;
  p.criterion = criterion;
  io::StepSpec st;
  st.disc = k;
  const double x = (*scene.discs)[k][0].value + t * dir.x(), y = (*scene.discs)[k][1].value + t * dir.y();
  char bx[64], by[64];
  std::snprintf(bx, sizeof bx, "%.17g", x);
  std::snprintf(by, sizeof by, "%.17g", y);
  st.to = {io::Number{bx, x}, io::Number{by, y}};
  p.steps.push_back(st);
  return p;
}

double decimal(const std::string& s) { return std::stod(s); }

}  // namespace

TEST_CASE("complete bracket holds the exact ICS MaxICS where the criteria agree (unit triangle, midpoints), after exact similarities",
          "[certify][complete][oracle][invariance]") {
  // COMPLETE.md section 5: the unit triangle with midpoint contacts, r = 0, disc 0 pulled straight
  // out: the paper's criterion is tight, the complete MaxICS equals it (0.396143...).
  struct Case {
    bool rotated;
    Frac scale, shift;
  };
  const std::vector<Case> cases{{false, Frac(1), Frac(0)},
                                {true, Frac(1), Frac(1000000)},
                                {true, Frac(1, 1000), Frac(0)},
                                {true, Frac(1000), Frac(-1000000)}};
  double reference = 0;
  for (const auto& c : cases) {
    INFO("rotated " << c.rotated << ", scale " << c.scale.text() << ", shift " << c.shift.text());
    const io::SceneSpec spec = midpoint_triangle_spec(c.rotated, c.scale, c.shift);
    // The direction (0, -1) moved by the rotation: (4/5, -3/5).
    const io::Number dx = c.rotated ? io::Number{"4/5", 0.8} : io::Number{"0", 0.0};
    const io::Number dy = c.rotated ? io::Number{"-3/5", -0.6} : io::Number{"-1", -1.0};
    const certify::ExactMaxIcs ics = certify::exact_max_ics(spec, 0, dx, dy, 30);
    const certify::ExactMaxIcs complete = certify::exact_complete_max_ics(spec, 0, dx, dy);
    INFO("ICS " << ics.value << ", complete in [" << complete.lo << ", " << complete.hi << "]");
    CHECK(complete.event == "opening");
    CHECK(decimal(complete.lo) <= decimal(ics.lo));
    CHECK(decimal(ics.hi) <= decimal(complete.hi));
    const double width = (decimal(complete.hi) - decimal(complete.lo)) / decimal(complete.hi);
    CHECK(width < 1e-6);
    // Invariance: the same value in the scene's units.
    const double unscaled = decimal(ics.value) / c.scale.value();
    if (reference == 0) reference = unscaled;
    CHECK(unscaled == Approx(reference).epsilon(1e-12));
    CHECK(decimal(complete.lo) / c.scale.value() <= reference * (1 + 1e-12));
    CHECK(decimal(complete.hi) / c.scale.value() >= reference * (1 - 1e-12));
  }
}

TEST_CASE("complete certifier: one-step plans just inside and just past the complete MaxICS on random grasps",
          "[certify][complete][property]") {
  std::mt19937 rng(1407);
  std::uniform_real_distribution<double> U(-1, 1);
  int tried = 0, paths = 0;
  for (int trial = 0; tried < 10 && trial < 200; ++trial) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 8);
    s.object_pose = {U(rng), U(rng), 0.0};
    const double r = trial % 2 ? 0.0 : 0.03;
    if (!oracle::random_immobilizing_grasp(rng, s, r)) continue;
    const int k = static_cast<int>(rng() % 3);
    const Vec2 out = -kernel::inward_normal(s.polygon, s.contact_edges[k]);
    const Vec2 dir = kernel::rotate(0.8 * U(rng), out).normalized();
    const io::SceneSpec spec = io::from_kernel(s);
    const kernel::Scene ks = io::to_kernel(spec);  // the decimals the plan carries
    const kernel::CompleteMaxIcs m = kernel::max_ics_complete(ks, k, dir);
    if (m.status != kernel::MaxIcsStatus::Ok || m.event.kind != kernel::CompleteMotionEvent::Kind::Opening) continue;
    ++tried;
    INFO("trial " << trial << ", n = " << s.polygon.size() << ", r = " << r << ", disc " << k << ", complete MaxICS "
                  << m.max_ics);
    certify::CertifyOptions opt;
    opt.criterion = kernel::Criterion::Complete;
    opt.ics_first = false;
    const certify::Report in = certify::certify_plan(one_step(spec, k, dir, 0.97 * m.max_ics), opt);
    CHECK(in.criterion == kernel::Criterion::Complete);
    CHECK(in.start == Verdict::Certified);
    CHECK(in.verdict == Verdict::Certified);
    if (tried <= 2) {
      // The filtered path against MPFI alone (no Interval_nt): the same verdicts.
      certify::CertifyOptions mp = opt;
      mp.exact_only = true;
      mp.escape_paths = false;
      CHECK(certify::certify_plan(one_step(spec, k, dir, 0.97 * m.max_ics), mp).verdict == in.verdict);
    }
    const certify::Report past = certify::certify_plan(one_step(spec, k, dir, 1.03 * m.max_ics), opt);
    REQUIRE(past.verdict == Verdict::Refuted);
    REQUIRE(past.steps.size() == 1);
    REQUIRE(past.steps[0].witness);
    const certify::Witness& w = *past.steps[0].witness;
    INFO("witness " << w.kind << " " << w.note);
    CHECK(w.kind == "escape");
    // The proven escape is past the floating-point event, not before it.
    CHECK(w.s * 1.03 * m.max_ics >= m.max_ics * (1 - 1e-6));
    if (!w.path.empty()) {
      ++paths;
      kernel::Scene at = ks;
      at.discs[k] += w.s * 1.03 * m.max_ics * dir;
      std::vector<kernel::Pose> path;
      for (const auto& p : w.path) path.push_back({p[0], p[1], p[2]});
      const double d = kernel::diameter(ks.polygon);
      const oracle::PathCheck pc = oracle::check_path(at, path, 1e-3 * d);
      CHECK(pc.min_clearance > -1e-12 * d);
      CHECK(pc.end_distance > 2.9 * d);
    }
  }
  CHECK(tried == 10);
  CHECK(paths >= 3);
}

TEST_CASE("complete certifier: r > 0, a move past the paper's MaxICS but inside the complete one",
          "[certify][complete]") {
  // COMPLETE.md section 5: the unit triangle with r = 1/10, disc 1 along (0, 1): ICS 0.37564,
  // complete 0.42848.
  const io::SceneSpec spec = io::from_kernel(oracle::midpoint_triangle(0.1));
  const Vec2 dir(0, 1);
  const io::PlanSpec between = one_step(spec, 1, dir, 0.40);
  // The paper's criterion stops short of 0.40 (its exact certifier refuses this start outright:
  // the decimals of an r > 0 grasp are not exactly immobilizing).
  const kernel::MaxIcsResult ics = kernel::max_ics(io::to_kernel(spec), 1, dir);
  REQUIRE(ics.status == kernel::MaxIcsStatus::Ok);
  CHECK(ics.max_ics < 0.38);
  certify::CertifyOptions opt;
  opt.criterion = kernel::Criterion::Complete;
  const certify::Report rep = certify::certify_plan(between, opt);
  CHECK(rep.verdict == Verdict::Certified);
  // The plan may name its criterion; the certifier then checks that one.
  CHECK(certify::certify_plan(one_step(spec, 1, dir, 0.40, "complete")).verdict == Verdict::Certified);
  CHECK(certify::certify_plan(one_step(spec, 1, dir, 0.44, "complete")).verdict == Verdict::Refuted);
  // And the exact bracket of the complete MaxICS holds COMPLETE.md's figure.
  const certify::ExactMaxIcs b = certify::exact_complete_max_ics(spec, 1, {"0", 0.0}, {"1", 1.0});
  CHECK(decimal(b.lo) <= 0.428477);
  CHECK(decimal(b.hi) >= 0.428475);
}

TEST_CASE("complete certifier: the paper's plans are complete-caged too", "[certify][complete][property]") {
  for (double r : {0.0, 0.05}) {
    const planner::PlanResult pr = planner::plan_manipulation(planner::paper_demo_scene(r), planner::paper_demo_goal(), {});
    REQUIRE(pr.status == planner::Status::Solved);
    const io::PlanSpec spec = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
    certify::CertifyOptions opt;
    opt.criterion = kernel::Criterion::Complete;
    opt.ics_first = false;  // the box certificates on every step, not the paper's certifier
    const certify::Report rep = certify::certify_plan(spec, opt);
    INFO("r = " << r << ", first failure " << (rep.first_failure ? *rep.first_failure : -1));
    CHECK(rep.verdict == Verdict::Certified);
    CHECK(rep.steps.size() == spec.steps.size());
  }
}

TEST_CASE("complete certifier: a criterion it does not know is refused", "[certify][complete][input]") {
  io::JsonValue bad = io::parse_json(R"({"format": "ics-plan/1", "criterion": "strict", "scene": {}, "steps": []})");
  CHECK_THROWS_AS(io::parse_plan(bad), io::InputError);
}

TEST_CASE("complete certifier: one step 1e-20 below and above the exact MaxICS where the criteria agree",
          "[certify][complete][exact]") {
  // The unit triangle with midpoint contacts, disc 0 along (0, -1): the complete MaxICS is the
  // paper's, known exactly (Sturm isolation, 30 digits).
  const io::SceneSpec spec = midpoint_triangle_spec(false, Frac(1), Frac(0));
  const certify::ExactMaxIcs ics = certify::exact_max_ics(spec, 0, {"0", 0.0}, {"-1", -1.0}, 40);
  const io::Point from = (*spec.discs)[0];
  const io::Point towards{io::Number{"1/2", 0.5}, io::Number{"-1", -1.0}};
  for (const char* offset : {"-1e-20", "1e-20"}) {
    INFO("MaxICS " << ics.value << " " << offset);
    const auto to = certify::point_at_distance(from, towards, ics.value, "1", offset, 60);
    io::PlanSpec p;
    p.scene = spec;
    p.criterion = "complete";
    io::StepSpec st;
    st.disc = 0;
    st.to = {io::Number{to[0], std::stod(to[0])}, io::Number{to[1], std::stod(to[1])}};
    p.steps.push_back(st);
    const certify::Report rep = certify::certify_plan(p);
    CHECK(rep.criterion == kernel::Criterion::Complete);
    if (offset[0] == '-') {
      CHECK(rep.verdict == Verdict::Certified);
      CHECK(rep.note.find("paper's criterion") != std::string::npos);
    } else {
      CHECK(rep.verdict == Verdict::Refuted);
      REQUIRE(rep.steps[0].witness);
      INFO("witness " << rep.steps[0].witness->kind << ": " << rep.steps[0].witness->note);
      // Past by 1e-20 the cage is broken, but the escape is below what the certificates resolve
      // (orientations and travel are proposed in doubles): refuted as not proven caged.
      CHECK((rep.steps[0].witness->kind == "unproven" || rep.steps[0].witness->kind == "escape"));
    }
  }
}

TEST_CASE("complete certifier: a loose cage where the object turns freely (the hole at every orientation)",
          "[certify][complete]") {
  // A square of side 1/4 between three discs of radius 1 whose centres are 2.2 apart: the gaps
  // (0.2) are narrower than the square at any orientation, the hole holds it at every one. The
  // paper's criterion has no frame here (contact edges 0, 1, 2 of a square do not span).
  const double h = 2.2 * std::sqrt(3.0) / 2;
  kernel::Scene s;
  s.polygon = {{-0.125, -0.125}, {0.125, -0.125}, {0.125, 0.125}, {-0.125, 0.125}};
  s.disc_radius = 1;
  s.object_pose = {1.1, h / 3, 0.3};
  s.discs = {Vec2(0, 0), Vec2(2.2, 0), Vec2(1.1, h)};
  const io::SceneSpec spec = io::from_kernel(s);
  const kernel::CompleteCage c = kernel::caged(io::to_kernel(spec));
  REQUIRE(c.caged());
  REQUIRE(c.whole_circle);
  const Vec2 out = Vec2(-std::cos(M_PI / 6), -std::sin(M_PI / 6));
  // Widening one gap to about 0.22 keeps the square in (its width is at least 1/4).
  CHECK(certify::certify_plan(one_step(spec, 0, out, 0.02, "complete")).verdict == Verdict::Certified);
  // To about 0.4: the square leaves, and the certifier proves it.
  const certify::Report far = certify::certify_plan(one_step(spec, 0, out, 0.2, "complete"));
  REQUIRE(far.verdict == Verdict::Refuted);
  REQUIRE(far.steps[0].witness);
  CHECK(far.steps[0].witness->kind == "escape");
}

TEST_CASE("complete certifier: an escape after certified steps is proven by following the hole from the start",
          "[certify][complete]") {
  // The unit triangle, r = 1/10: two small moves that keep the cage, then disc 1 far past the
  // complete MaxICS.
  io::PlanSpec p = one_step(io::from_kernel(oracle::midpoint_triangle(0.1)), 0, Vec2(0, -1), 0.02, "complete");
  io::PlanSpec second = one_step(p.scene, 2, Vec2(-1, -1).normalized(), 0.015);
  io::PlanSpec third = one_step(p.scene, 1, Vec2(0, 1), 0.5);
  p.steps.push_back(second.steps[0]);
  p.steps.push_back(third.steps[0]);
  const certify::Report rep = certify::certify_plan(p);
  REQUIRE(rep.steps.size() == 3);
  CHECK(rep.steps[0].verdict == Verdict::Certified);
  CHECK(rep.steps[1].verdict == Verdict::Certified);
  REQUIRE(rep.steps[2].verdict == Verdict::Refuted);
  REQUIRE(rep.steps[2].witness);
  const certify::Witness& w = *rep.steps[2].witness;
  INFO(w.kind << ": " << w.note);
  CHECK(w.kind == "escape");
  CHECK(w.note.find("followed from the object's orientation") != std::string::npos);
  if (!w.path.empty()) {
    kernel::Scene at = io::to_kernel(p.scene);
    at.discs[0] = {io::to_kernel(second.scene).discs[0].x(), io::to_kernel(second.scene).discs[0].y() - 0.02};
    at.discs[2] += 0.015 * Vec2(-1, -1).normalized();
    at.discs[1] = {w.disc_x, w.disc_y};
    std::vector<kernel::Pose> path;
    for (const auto& q : w.path) path.push_back({q[0], q[1], q[2]});
    const oracle::PathCheck pc = oracle::check_path(at, path, 1e-3);
    CHECK(pc.min_clearance > -1e-12);
  }
}
