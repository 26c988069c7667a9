// The complete criterion's certifier: against the exact ICS MaxICS where the two criteria agree,
// against the floating-point complete MaxICS on random grasps, escape paths by sampling, plans.
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>

#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/complete_moves.hpp"
#include "ics/planner/manipulation.hpp"
#include "ics/planner/plan_check.hpp"
#include "flood_cage.hpp"
#include "gmp_text.hpp"
#include "int128_text.hpp"
#include "one_step.hpp"
#include "oracle.hpp"
#include "path_check.hpp"
#include "reference_scenes.hpp"

using namespace ics;
using certify::Verdict;
using kernel::Vec2;
using oracle::scene_before_step;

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
  std::string text() const {
    return d == 1 ? oracle::int128_text(n) : oracle::int128_text(n) + "/" + oracle::int128_text(d);
  }
  double value() const { return static_cast<double>(n) / static_cast<double>(d); }
};
io::Number number(const Frac& f) { return {f.text(), f.value()}; }

/// A random immobilizing grasp (an n-gon, n = 3 + trial % 8; r = 0.03 on even trials, else 0) and
/// a releasing direction (the contact normal turned by up to 0.8 rad) of a random disc; nothing
/// when no grasp was drawn. `ks`: the scene as its decimals read back.
struct RandomRelease {
  io::SceneSpec spec;
  kernel::Scene ks;
  int k = 0;
  Vec2 dir;
  double r = 0;
};
std::optional<RandomRelease> random_release(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> U(-1, 1);
  kernel::Scene s;
  s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 8);
  s.object_pose = {U(rng), U(rng), 0.0};
  const double r = trial % 2 ? 0.0 : 0.03;
  if (!oracle::random_immobilizing_grasp(rng, s, r)) return std::nullopt;
  RandomRelease out;
  out.k = static_cast<int>(rng() % 3);
  const Vec2 normal = -kernel::inward_normal(s.polygon, s.contact_edges[out.k]);
  out.dir = kernel::rotate(0.8 * U(rng), normal).normalized();
  out.spec = io::from_kernel(s);
  out.ks = io::to_kernel(out.spec);  // the decimals the plan carries
  out.r = r;
  return out;
}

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

double decimal(const std::string& s) { return std::stod(s); }

/// A witness's escape path checked by sampling in scene `at` (tests/support/path_check.hpp), no
/// point of the object moving more than 1e-3 diameters between samples.
oracle::PathCheck sampled_path(const kernel::Scene& at, const certify::Witness& w) {
  std::vector<kernel::Pose> path;
  for (const auto& p : w.path) path.push_back({p[0], p[1], p[2]});
  return oracle::check_path(at, path, 1e-3 * kernel::diameter(at.polygon));
}

/// The kernel's floating-point walk (no code shared with the box certificates) finds the plan
/// caged from its start through every step: the independent check of a plan certified exactly.
void check_kernel_walk_cages(const io::PlanSpec& plan) {
  const planner::FpPlanCheck fp = planner::check_plan_fp(plan);
  CHECK(fp.start_caged);
  CHECK(fp.first_failure() == -1);
}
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
  int tried = 0, paths = 0;
  for (int trial = 0; tried < 10 && trial < 200; ++trial) {
    const std::optional<RandomRelease> rr = random_release(rng, trial);
    if (!rr) continue;
    const auto& [spec, ks, k, dir, r] = *rr;
    const kernel::CompleteMaxIcs m = kernel::max_ics_complete(ks, k, dir);
    if (m.status != kernel::MaxIcsStatus::Ok || m.event.kind != kernel::CompleteMotionEvent::Kind::Opening) continue;
    ++tried;
    INFO("trial " << trial << ", n = " << ks.polygon.size() << ", r = " << r << ", disc " << k << ", complete MaxICS "
                  << m.max_ics);
    certify::CertifyOptions opt;
    opt.criterion = kernel::Criterion::Complete;
    opt.ics_first = false;
    const certify::Report in = certify::certify_plan(oracle::one_step_plan(spec, k, dir, 0.97 * m.max_ics), opt);
    CHECK(in.criterion == kernel::Criterion::Complete);
    CHECK(in.start == Verdict::Certified);
    CHECK(in.verdict == Verdict::Certified);
    if (tried <= 2) {
      // The filtered path against MPFI alone (no Interval_nt): the same verdicts.
      certify::CertifyOptions mp = opt;
      mp.exact_only = true;
      mp.escape_paths = false;
      CHECK(certify::certify_plan(oracle::one_step_plan(spec, k, dir, 0.97 * m.max_ics), mp).verdict == in.verdict);
    }
    const certify::Report past = certify::certify_plan(oracle::one_step_plan(spec, k, dir, 1.03 * m.max_ics), opt);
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
      const double d = kernel::diameter(ks.polygon);
      const oracle::PathCheck pc = sampled_path(at, w);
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
  const io::PlanSpec between = oracle::one_step_plan(spec, 1, dir, 0.40);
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
  CHECK(certify::certify_plan(oracle::one_step_plan(spec, 1, dir, 0.40, "complete")).verdict == Verdict::Certified);
  CHECK(certify::certify_plan(oracle::one_step_plan(spec, 1, dir, 0.44, "complete")).verdict == Verdict::Refuted);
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
      REQUIRE(rep.steps[0].witness);
      INFO("witness " << rep.steps[0].witness->kind << ": " << rep.steps[0].witness->note);
      // Past by 1e-20 the pair parts across the triangle's width: the escape is proven exactly
      // (the pair apart at the orientation turning the width's normal onto it, to ~1e-32).
      CHECK(rep.verdict == Verdict::Refuted);
      CHECK(rep.steps[0].witness->kind == "escape");
      CHECK(rep.steps[0].decided_by == certify::DecidedBy::Exact);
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
  CHECK(certify::certify_plan(oracle::one_step_plan(spec, 0, out, 0.02, "complete")).verdict == Verdict::Certified);
  // To about 0.4: the square leaves, and the certifier proves it.
  const certify::Report far = certify::certify_plan(oracle::one_step_plan(spec, 0, out, 0.2, "complete"));
  REQUIRE(far.verdict == Verdict::Refuted);
  REQUIRE(far.steps[0].witness);
  CHECK(far.steps[0].witness->kind == "escape");
}

TEST_CASE("complete certifier: an escape after certified steps is proven by following the hole from the start",
          "[certify][complete]") {
  // The unit triangle, r = 1/10: two small moves that keep the cage, then disc 1 far past the
  // complete MaxICS.
  io::PlanSpec p = oracle::one_step_plan(io::from_kernel(oracle::midpoint_triangle(0.1)), 0, Vec2(0, -1), 0.02, "complete");
  io::PlanSpec second = oracle::one_step_plan(p.scene, 2, Vec2(-1, -1).normalized(), 0.015);
  io::PlanSpec third = oracle::one_step_plan(p.scene, 1, Vec2(0, 1), 0.5);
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
    const oracle::PathCheck pc = sampled_path(at, w);  // the unit triangle: diameter 1
    CHECK(pc.min_clearance > -1e-12);
  }
}

TEST_CASE("regression: after a rotation cycle the certifier looked for the hole at the slab's old middle",
          "[certify][complete][regression]") {
  // A plan of `ics plan --criterion complete` (pentagon, r = 0.1): a rotation cycle by -15 degrees
  // (steps 0-2), then the first move of a translation cycle, past the paper's MaxICS (ICS refutes
  // it). The slab carried from the start was [-0.42, 0.42] with its middle at 0; the hole, now
  // around -0.26, grew past the slab's end, and the new slab was guessed around orientation 0,
  // outside the hole: step 3 was `unproven`. The same step from a fresh start was certified.
  const char* text = R"({"format": "ics-plan/1", "criterion": "complete", "scene": {
    "polygon": [[0, 0], [2, 0], [2.5, 1.2], [1, 2], [-0.5, 1.1]], "disc_radius": 0.1, "object_pose": [0, 0, 0],
    "discs": [["1.043523999999999912", "-0.10000000300166622"], ["1.79705882494196069", "1.68823529676617612"],
              ["0.21968092291290288", "1.64842759514516191"]], "contact_edges": [0, 2, 3]},
    "steps": [{"disc": 2, "to": ["0.44925820888097558", "1.82630870455766714"]},
              {"disc": 0, "to": ["0.79250315241694482", "-0.07576894062962724"]},
              {"disc": 1, "to": ["1.98319125276424137", "1.45650455215554509"]},
              {"disc": 2, "to": [0.07350287118650002, "1.98330695693503414"]}]})";
  const io::PlanSpec plan = io::parse_plan(io::parse_json(text));
  certify::CertifyOptions ics;
  ics.criterion = kernel::Criterion::Ics;
  const certify::Report by_ics = certify::certify_plan(plan, ics);
  REQUIRE(by_ics.steps.size() == 4);
  CHECK(by_ics.steps[2].verdict == Verdict::Certified);
  CHECK(by_ics.steps[3].verdict == Verdict::Refuted);  // past the paper's criterion
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.criterion == kernel::Criterion::Complete);
  CHECK(rep.verdict == Verdict::Certified);
}

TEST_CASE("planner's complete move checks, reachable orientations carried, agree with the exact certifier",
          "[certify][complete][planner]") {
  // Two moves from random immobilizing grasps: one disc released halfway to its complete MaxICS,
  // then another disc along a random direction to 0.8x and 1.2x of the complete MaxICS from where
  // the object may be (the kernel's walk from the reachable set). The floating-point chain
  // (planner::check_move_complete) and the exact certifier (box certificates only) decide the
  // same, wherever the exact one proves either.
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> U(-1, 1);
  int compared = 0, caged = 0, refuted = 0;
  for (int trial = 0; compared < 4 && trial < 200; ++trial) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 6);
    s.object_pose = {U(rng), U(rng), 0.0};
    const double r = trial % 2 ? 0.0 : 0.05;
    if (!oracle::random_immobilizing_grasp(rng, s, r)) continue;
    const int k = static_cast<int>(rng() % 3), j = (k + 1 + static_cast<int>(rng() % 2)) % 3;
    const Vec2 out_k = -kernel::inward_normal(s.polygon, s.contact_edges[k]);
    const Vec2 dir_k = kernel::rotate(0.6 * U(rng), out_k).normalized();
    const Vec2 dir_j = kernel::rotate(M_PI * U(rng), Vec2(1, 0));
    const io::SceneSpec spec = io::from_kernel(s);
    const kernel::Scene ks = io::to_kernel(spec);
    const kernel::CompleteMaxIcs m1 = kernel::max_ics_complete(ks, k, dir_k);
    if (m1.status != kernel::MaxIcsStatus::Ok || m1.event.kind == kernel::CompleteMotionEvent::Kind::Limit) continue;
    const io::PlanSpec first = oracle::one_step_plan(spec, k, dir_k, 0.5 * m1.max_ics);
    const Vec2 q1(first.steps[0].to[0].value, first.steps[0].to[1].value);
    planner::Options po;
    const auto reach0 = planner::complete_reach(ks, ks.discs, ks.object_pose, po);
    REQUIRE(reach0);
    const planner::CompleteMoveCheck c1 = planner::check_move_complete(ks, ks.discs, *reach0, k, q1, {0.0, true}, po);
    REQUIRE(c1.caged);
    std::array<Vec2, 3> q = ks.discs;
    q[k] = q1;
    kernel::Scene after = ks;
    after.discs = q;
    const kernel::CompleteMaxIcs m2 = kernel::max_ics_complete(after, j, dir_j, c1.after);
    if (m2.status != kernel::MaxIcsStatus::Ok || m2.event.kind == kernel::CompleteMotionEvent::Kind::Limit ||
        m2.max_ics < 1e-3)
      continue;
    INFO("trial " << trial << ", n = " << s.polygon.size() << ", r = " << r << ", discs " << k << " then " << j
                  << ", second MaxICS " << m2.max_ics);
    ++compared;
    for (double f : {0.8, 1.2}) {
      io::PlanSpec two = first;
      const Vec2 to = q[j] + f * m2.max_ics * dir_j;
      char bx[64], by[64];
      std::snprintf(bx, sizeof bx, "%.17g", to.x());
      std::snprintf(by, sizeof by, "%.17g", to.y());
      io::StepSpec st;
      st.disc = j;
      st.to = {io::Number{bx, std::stod(bx)}, io::Number{by, std::stod(by)}};
      two.steps.push_back(st);
      const Vec2 written(st.to[0].value, st.to[1].value);
      const bool fp = planner::check_move_complete(ks, q, c1.after, j, written, {0.0, true}, po).caged;
      certify::CertifyOptions opt;
      opt.criterion = kernel::Criterion::Complete;
      opt.ics_first = false;
      opt.escape_paths = false;
      opt.box_budget = 20000;  // refused steps spend their whole budget (sanitizer runs)
      const certify::Report rep = certify::certify_plan(two, opt);
      REQUIRE(rep.steps.size() == 2);
      CHECK(rep.steps[0].verdict == Verdict::Certified);
      INFO("at " << f << ": fp " << fp << ", exact " << certify::to_string(rep.steps[1].verdict));
      CHECK(fp == (f < 1));
      // Past the event the exact certifier never certifies: it proves the escape, or (where the
      // object's hole shrinks to nothing, a squeeze) it cannot show the object has room.
      if (f > 1) CHECK(rep.steps[1].verdict != Verdict::Certified);
      if (rep.steps[1].verdict == Verdict::Certified) {
        CHECK(fp);
        ++caged;
      } else if (rep.steps[1].witness && rep.steps[1].witness->kind == "escape") {
        CHECK_FALSE(fp);
        ++refuted;
      }
    }
  }
  CHECK(compared == 4);
  CHECK(caged >= 3);    // most of the 0.8x moves proven caged exactly
  CHECK(refuted >= 1);  // and an escape proven past an opening (the other events are squeezes)
}

TEST_CASE("regression: the complete certifier certified a move that squeezes the object", "[certify][complete][regression]") {
  // A random hexagon held by three point discs; disc 2 released a little, then disc 0 pushed in
  // 1.2 times as far as the object's hole lasts: the hole shrinks to nothing (a disc would have to
  // pass through the object). Slab ends jammed and pairs meeting held all the way, and the step
  // was certified; the object's component must also be shown non-empty at every instant.
  const char* text = R"({"format": "ics-plan/1", "criterion": "complete", "scene": {"polygon": [
    [-1.1516480590581226, 0.24218283083286885], [-0.43404802819234267, -1.0325474367450926],
    [0.22462678514222495, -1.278994290525592], ["0.97255875485721965", "0.40347077751742921"],
    [0.19013923628696927, 1.1730912009952585], ["-0.56514054395111324", "1.2360445581402231"]], "disc_radius": 0,
    "object_pose": ["0.59195223399523877", "0.98335433925654625", 0],
    "discs": [["1.3746134821110629", 1.5736162129659024], ["0.67502805905360608", 2.1653693872030733],
              [0.24783799118689148, "-0.082842324706223991"]], "contact_edges": [3, 4, 1]},
    "steps": [{"disc": 2, "to": [0.24668678309452494, "-0.085857419163514165"]},
              {"disc": 0, "to": [1.3954942719233152, 1.5401152196194587]}]})";
  const io::PlanSpec plan = io::parse_plan(io::parse_json(text));
  certify::CertifyOptions opt;
  opt.escape_paths = false;
  opt.box_budget = 20000;  // a refused step spends its whole budget: keep it small (sanitizer runs)
  const certify::Report rep = certify::certify_plan(plan, opt);
  REQUIRE(rep.steps.size() == 2);
  CHECK(rep.steps[0].verdict == Verdict::Certified);
  CHECK(rep.steps[1].verdict != Verdict::Certified);
  // The floating-point walk (the kernel's, another method) from where the object may be after
  // step 0: the hole vanishes at 1/1.2 of step 1.
  const kernel::Scene ks = io::to_kernel(plan.scene);
  planner::Options po;
  const auto reach0 = planner::complete_reach(ks, ks.discs, ks.object_pose, po);
  REQUIRE(reach0);
  const Vec2 q2(plan.steps[0].to[0].value, plan.steps[0].to[1].value);
  const planner::CompleteMoveCheck c0 = planner::check_move_complete(ks, ks.discs, *reach0, 2, q2, {0.0, true}, po);
  REQUIRE(c0.caged);
  kernel::Scene after = ks;
  after.discs[2] = q2;
  const Vec2 to(plan.steps[1].to[0].value, plan.steps[1].to[1].value);
  const double len = (to - after.discs[0]).norm();
  const kernel::CompleteMaxIcs m = kernel::max_ics_complete(after, 0, (to - after.discs[0]) / len, c0.after);
  CHECK(m.event.kind == kernel::CompleteMotionEvent::Kind::Vanishes);
  CHECK(m.max_ics == Approx(len / 1.2).epsilon(1e-3));
}

TEST_CASE("regression: complete plans far from the origin were unproven (the certifier rounded world coordinates)",
          "[certify][complete][regression][invariance]") {
  // `ics plan --criterion complete` of the pentagon grasp (edges 0, 2, 3; r = 0.1) posed at
  // (1e6, 1e6), goal 1 left, 0.5 up, turned pi/3: 30 moves. The certifier proved its boxes in world
  // coordinates, whose enclosures at 1e6 are 1.2e-10 wide, wider than the hole near the end of a
  // closing move (~1e-9): step 26 was `unproven` (the same plan moved to the origin certified).
  // The second file is the same plan with the polygon itself at 1e6 (pose at the origin): the
  // translation comes from the object frame, not the pose. Both exact translations of one plan.
  for (const char* name : {"pentagon-complete-pose-1e6.json", "pentagon-complete-polygon-1e6.json"}) {
    INFO(name);
    const io::PlanSpec plan = io::load_plan(std::string(ICS_TEST_CASES) + "/" + name);
    REQUIRE(plan.steps.size() == 30);
    const certify::Report rep = certify::certify_plan(plan);
    CHECK(rep.criterion == kernel::Criterion::Complete);
    CHECK(rep.verdict == Verdict::Certified);
  }
}

TEST_CASE("complete certifier: an escape far from the origin is reported in world coordinates",
          "[certify][complete][invariance]") {
  // The unit triangle, r = 1/10, at the origin and moved by (1e6, 1e6); disc 1 pulled past the
  // complete MaxICS (0.4285): the escape is proven at the same s, its path starts at the object's
  // pose and passes the sampled collision check.
  double s_origin = -1;
  for (double offset : {0.0, 1e6}) {
    INFO("offset " << offset);
    kernel::Scene s = oracle::midpoint_triangle(0.1);
    const Vec2 shift(offset, offset);
    s.object_pose.x += shift.x(), s.object_pose.y += shift.y();
    for (Vec2& d : s.discs) d += shift;
    const io::SceneSpec spec = io::from_kernel(s);
    const kernel::Scene ks = io::to_kernel(spec);
    const Vec2 dir(0, 1);
    const double t = 0.44;
    certify::CertifyOptions opt;
    opt.criterion = kernel::Criterion::Complete;
    const certify::Report rep = certify::certify_plan(oracle::one_step_plan(spec, 1, dir, t), opt);
    REQUIRE(rep.steps.size() == 1);
    REQUIRE(rep.steps[0].witness);
    const certify::Witness& w = *rep.steps[0].witness;
    INFO(w.kind << ": " << w.note);
    REQUIRE(w.kind == "escape");
    if (s_origin < 0) s_origin = w.s;
    CHECK(w.s == Approx(s_origin).epsilon(1e-6));
    const Vec2 disc_at = ks.discs[1] + w.s * t * dir;
    CHECK(std::abs(w.disc_x - disc_at.x()) < 1e-6);
    CHECK(std::abs(w.disc_y - disc_at.y()) < 1e-6);
    REQUIRE(!w.path.empty());
    CHECK(w.path.front()[0] == ks.object_pose.x);  // the first pose is the object's, exactly
    CHECK(w.path.front()[1] == ks.object_pose.y);
    CHECK(w.path.front()[2] == ks.object_pose.theta);
    kernel::Scene at = ks;
    at.discs[1] = disc_at;
    const double d = kernel::diameter(ks.polygon);
    const oracle::PathCheck pc = sampled_path(at, w);
    CHECK(pc.min_clearance > -1e-9 * d);  // the rounding of coordinates near 1e6: 1.2e-10
    CHECK(pc.end_distance > 2.9 * d);
  }
}

TEST_CASE("regression: a move closing exactly onto immobilization was refuted under the complete criterion",
          "[certify][complete][regression]") {
  // tests/cli/cases/plan-critical.json: disc 0 backs off, then returns exactly to the immobilizing
  // grasp. The paper's exact certifier: caged with zero margin at the end (critical). The box
  // certificates never prove a hole of zero size, so the complete criterion said `refuted`
  // (unproven at s = 1) of a plan that cages the object at every instant, exactly.
  const char* text = R"({"format": "ics-plan/1", "scene": {"polygon": [[0,0],[4,0],[1,3]], "disc_radius": 0,
    "object_pose": [0,0,0], "discs": [[2,0],["2.5","1.5"],["0.5","1.5"]], "contact_edges": [0,1,2]},
    "steps": [{"disc": 0, "to": [2, "-0.5"]}, {"disc": 0, "to": [2, 0]}]})";
  const io::PlanSpec plan = io::parse_plan(io::parse_json(text));
  certify::CertifyOptions ics;
  ics.criterion = kernel::Criterion::Ics;
  REQUIRE(certify::certify_plan(plan, ics).verdict == Verdict::Critical);
  certify::CertifyOptions complete;
  complete.criterion = kernel::Criterion::Complete;
  const certify::Report rep = certify::certify_plan(plan, complete);
  CHECK(rep.criterion == kernel::Criterion::Complete);
  CHECK(rep.verdict == Verdict::Critical);
  CHECK(rep.by_paper_certifier);
  REQUIRE(rep.steps.size() == 2);
  CHECK(rep.steps[0].verdict == Verdict::Certified);
  CHECK(rep.steps[1].verdict == Verdict::Critical);
  // The box certificates alone prove the first step, not the closing one: no box shows a hole of
  // zero size. Until 2026-12-20 that step was `undecided` (a limit, not a refutation); past where
  // the boxes stop, the hole is the triangle of the three edge contacts, and its quadratic's root
  // is exactly the step's end (r = 0: decided in rationals): critical.
  complete.ics_first = false;
  complete.escape_paths = false;
  complete.box_budget = 20000;
  const certify::Report boxes = certify::certify_plan(plan, complete);
  REQUIRE(boxes.steps.size() == 2);
  CHECK(boxes.steps[0].verdict == Verdict::Certified);
  CHECK(boxes.steps[1].verdict == Verdict::Critical);
  CHECK(boxes.verdict == Verdict::Critical);
  CHECK_FALSE(boxes.by_paper_certifier);
  INFO(boxes.note);
  CHECK(boxes.note.find("closes exactly at the step's end") != std::string::npos);
  // And it starts from the grasp: a point hole at s = 0, then the triangle, exactly (no gap below
  // s = 1e-9 of the first step, as the box certificates alone leave).
  CHECK(boxes.note.find("a point at s = 0 of the first caged step") != std::string::npos);
  // Stopped 1e-9 of the closing move short (2, -1e-9 / 2): certified, not critical.
  io::PlanSpec short_of = plan;
  short_of.steps[1].to[1] = io::Number{"-0.0000000005", -5e-10};
  const certify::Report shy = certify::certify_plan(short_of, complete);
  CHECK(shy.verdict == Verdict::Certified);
}

TEST_CASE("regression: a random heptagon's complete plan was unproven where a hole opened near a slab's end",
          "[certify][complete][regression]") {
  // scripts/user_scenes.py --criterion complete, random-4: a heptagon at 1e6, scale 1e3, r = 50;
  // 57 moves. Step 10 was `unproven` at s = 0.894: the slab's lower end sat in a band that split
  // off a hole of its own, and the slab around the object's hole could not be reached from it
  // through jammed orientations at the s where the old end failed (only earlier: the change of
  // slab is now also tried at the ends of the pieces proven before), and the kernel's scan had
  // proposed slabs across two holes (tests/kernel: the scan that jumped a band).
  const io::PlanSpec plan = io::load_plan(std::string(ICS_TEST_CASES) + "/random-complete-plan-r4.json");
  REQUIRE(plan.steps.size() == 57);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.criterion == kernel::Criterion::Complete);
  CHECK(rep.verdict == Verdict::Certified);
}

TEST_CASE("regression: a complete plan whose closing move crushes a hole split off before is not certified",
          "[certify][complete][regression]") {
  // scripts/user_scenes.py --criterion complete, random-1 (a nonagon at 1e6, scale 1e3, r = 50),
  // planned before the kernel's walk carried every reachable part: an earlier move split the object's
  // hole in two (near -0.5 and 1.8 rad), and step 9 (translate: close disc 1) shrinks the second
  // to nothing (tests/kernel: the reachable hole that vanished). The object may be in either: the
  // plan must not be certified. The certifier follows one part with its witness: here that part,
  // which it could not prove past s = 0.61 (then 0.77, `unproven`); since 2026-12-19 the squeeze of
  // that part is proven (the object can be there: the witness's chain reaches it), past where the
  // kernel's jam-margin grid sees the hole vanish (0.77 of the move).
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-squeezes-split-hole.json");
  REQUIRE(plan.steps.size() == 28);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.criterion == kernel::Criterion::Complete);
  CHECK(rep.verdict != Verdict::Certified);
  CHECK(rep.verdict != Verdict::Critical);
  REQUIRE(rep.first_failure);
  // Since 2026-12-20 the kernel's walk of every reachable part sees an earlier squeeze: step 7
  // (translate: close disc 2) splits the hole twice, and a part near 0.96 rad vanishes at 0.27
  // of the move (before, the splits and the end fell inside one step of the walk). The proof
  // follows another part, so the step is `undecided` there, and the squeeze of step 9 is not
  // reached. The jam margins on a grid (no walk) show the part's end.
  CHECK(*rep.first_failure == 7);
  REQUIRE(rep.steps[7].witness);
  CHECK(rep.steps[7].witness->kind == "unproven");
  CHECK(rep.steps[7].witness->note.find("shrink to nothing") != std::string::npos);
  const double at7 = rep.steps[7].witness->s;
  CHECK(at7 > 0.25);
  CHECK(at7 < 0.29);
  {
    const kernel::Scene before = scene_before_step(plan, 7), after = scene_before_step(plan, 8);
    auto largest_margin = [&](double f, double lo, double hi) {
      kernel::Scene at = before;
      at.discs[2] = before.discs[2] + f * (after.discs[2] - before.discs[2]);
      const kernel::CompleteSlices sl(at);
      double best = -INFINITY;
      for (int i = 0; i <= 2000; ++i) best = std::max(best, sl.jam_margin(lo + (hi - lo) * i / 2000));
      return best;
    };
    // Before: a part between two jam bands (0.88 and 1.05 rad at 0.24 of the move), then none.
    CHECK(largest_margin(at7 - 0.02, 0.85, 1.1) > 0);
    CHECK(largest_margin(at7 + 0.02, 0.85, 1.1) < 0);
    CHECK(largest_margin(at7 - 0.02, 0.5, 0.85) < 0);  // the band on one side
    CHECK(largest_margin(at7 - 0.02, 1.1, 1.15) < 0);  // and on the other
  }
  // The kernel's walk of step 9 from its two holes agrees: a squeeze on the way.
  kernel::Scene s = scene_before_step(plan, 9);
  REQUIRE(plan.steps[8].object_pose);
  const auto& pose = *plan.steps[8].object_pose;
  s.object_pose = {pose[0].value, pose[1].value, pose[2].value};
  const kernel::CompleteCage a = kernel::hole_interval(s, -0.52), b = kernel::hole_interval(s, 1.85);
  REQUIRE(a.caged());
  REQUIRE(b.caged());
  const Vec2 to(plan.steps[9].to[0].value, plan.steps[9].to[1].value);
  const double length = (to - s.discs[1]).norm();
  kernel::CompleteMotionOptions m;
  m.max_travel = m.record_at = length / kernel::diameter(s.polygon);
  const kernel::CompleteMaxIcs walk =
      kernel::max_ics_complete(s, 1, (to - s.discs[1]) / length, kernel::ReachableSet{{{a.lo, a.hi}, {b.lo, b.hi}}}, m);
  CHECK(walk.event.kind == kernel::CompleteMotionEvent::Kind::Vanishes);
  // Planned again on 2026-12-14 (the same scene and goal): 26 moves, which were certified until
  // the walk saw that step 7 squeezes a part split off in it (1.0 to 1.24 rad vanishes at 0.19).
  const io::PlanSpec squeezes = io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-squeezes-split-part.json");
  CHECK(squeezes.steps.size() == 26);
  const certify::Report rs = certify::certify_plan(squeezes);
  CHECK(rs.verdict == Verdict::Undecided);
  REQUIRE(rs.first_failure);
  CHECK(*rs.first_failure == 7);
  // Planned again on 2026-12-20 (`ics plan --criterion complete`, the same scene and goal): 29
  // moves, certified until 2026-12-21. Then the motion walk's scans stepped by the margin's
  // harmonic lower bound (jam_walk.cpp) and saw what its Lipschitz steps and crawl probes had
  // walked over: step 7 (disc 0) splits the object's hole near 0.39 rad (a band 0.02 rad wide)
  // and the part above it vanishes at 0.838 of the move. The jam margins on a grid (no walk) show
  // it: the part is there at 0.8375 (0.456 to 0.468 rad) and gone at 0.838.
  const io::PlanSpec again = io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-replanned.json");
  CHECK(again.steps.size() == 29);
  const certify::Report ra = certify::certify_plan(again);
  CHECK(ra.verdict == Verdict::Undecided);
  REQUIRE(ra.first_failure);
  CHECK(*ra.first_failure == 7);
  REQUIRE(ra.steps[7].witness);
  CHECK(ra.steps[7].witness->note.find("shrink to nothing") != std::string::npos);
  CHECK(ra.steps[7].witness->s > 0.83);
  CHECK(ra.steps[7].witness->s < 0.845);
  {
    const kernel::Scene before = scene_before_step(again, 7), after = scene_before_step(again, 8);
    const int k = again.steps[7].disc;
    auto largest_margin = [&](double f, double lo, double hi) {
      kernel::Scene at = before;
      at.discs[k] = before.discs[k] + f * (after.discs[k] - before.discs[k]);
      const kernel::CompleteSlices sl(at);
      double best = -INFINITY;
      for (int i = 0; i <= 2000; ++i) best = std::max(best, sl.jam_margin(lo + (hi - lo) * i / 2000));
      return best;
    };
    CHECK(largest_margin(0.5, 0.3, 0.5) > 0);      // one hole from -0.81 to 0.58 rad
    CHECK(largest_margin(0.8, 0.377, 0.393) < 0);  // split by a band
    CHECK(largest_margin(0.8375, 0.44, 0.48) > 0);
    CHECK(largest_margin(0.838, 0.37, 0.6) < 0);   // the part above it gone
  }
}

TEST_CASE("regression: a slab's end could not move in past a hole that was not the object's",
          "[certify][complete][regression]") {
  // scripts/user_scenes.py --criterion complete, random-10 (a pentagon at 1000, r = 0.05), 19
  // moves. In step 1 (rotate: move disc 1) the slab [-0.55, 1.33] held the object's hole (near
  // 0.4) and, past a jam band, a second hole that nucleated near -0.35 and later opened (pair 0-1
  // apart below -0.5): the pairs no longer met on the slab. The slab around the object's hole,
  // [0.06, 1.12], needed the jam on the whole arc from -0.55 to 0.06, which the second hole
  // breaks: `unproven` at s = 0.81, and the paper's plan (22 moves) was written instead. An end
  // may now move in to a jammed orientation between the old end and the witness.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/pentagon-complete-plan-hole-beside-slab-end.json");
  REQUIRE(plan.steps.size() == 19);
  // The situation, in floating point: at s = 0.8 of step 1 the object's hole near 0.4, a hole
  // near -0.35 (no common point) and pair 0-1 apart at -0.7, inside the old slab.
  kernel::Scene s = scene_before_step(plan, 1);
  const Vec2 from = s.discs[plan.steps[1].disc], to(plan.steps[1].to[0].value, plan.steps[1].to[1].value);
  s.discs[plan.steps[1].disc] = from + 0.8 * (to - from);
  const kernel::CompleteSlices sl(s);
  CHECK(kernel::hole_interval(s, 0.4).caged());
  CHECK(sl.jam_margin(-0.35) > 0);
  CHECK(sl.pair_margin(0, 1, -0.7) < 0);
  CHECK(sl.jam_margin(0.0) < 0);  // the band between them
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.criterion == kernel::Criterion::Complete);
  CHECK(rep.verdict == Verdict::Certified);
}

TEST_CASE("regression: a pair parted inside the slab beside a shallow band next to the hole",
          "[certify][complete][regression]") {
  // scripts/user_scenes.py --criterion complete, random-5 (a heptagon, r = 0, discs from home
  // positions), 68 moves. In step 15 (translate: move disc 1) the slab [0.05, 1.16] held, below
  // the object's hole (about [0.47, 1.11]), orientations near 0.4 where pair 0-1 parts at s =
  // 0.9576; the band between them and the hole is 0.0016 deep. The slab proposals put the lower
  // end at the deepest jam (near 0.05) or near the old end, each taken in turn and failing again:
  // `unproven`, and the paper's plan (79 moves) was written. Now the ends may go to the first
  // band next to the hole, and a candidate is kept only if it holds past where the proof stopped.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/heptagon-complete-plan-pair-parts-inside-slab.json");
  REQUIRE(plan.steps.size() == 68);
  // The situation, in floating point, at step 15: pair 0-1 meets at 0.4 at s = 0.95 and is apart
  // at s = 0.97; the band at 0.45 stays jammed; the object's hole is caged.
  const kernel::Scene s = scene_before_step(plan, 15);
  const Vec2 from = s.discs[plan.steps[15].disc], to(plan.steps[15].to[0].value, plan.steps[15].to[1].value);
  auto slices_at = [&](double f) {
    kernel::Scene at = s;
    at.discs[plan.steps[15].disc] = from + f * (to - from);
    return kernel::CompleteSlices(at);
  };
  CHECK(slices_at(0.95).pair_margin(0, 1, 0.4) > 0);
  CHECK(slices_at(0.97).pair_margin(0, 1, 0.4) < 0);
  CHECK(slices_at(0.97).jam_margin(0.45) < 0);
  // Step 15 alone, from where step 14 leaves the discs and the object (the same decimals), proven
  // by the complete criterion's certificates (not the paper's criterion first).
  REQUIRE(plan.steps[14].object_pose);
  io::PlanSpec rest = plan;
  std::array<io::Point, 3> discs = *plan.scene.discs;
  for (int i = 0; i < 15; ++i) discs[plan.steps[i].disc] = plan.steps[i].to;
  rest.scene.discs = discs;
  rest.scene.object_pose = *plan.steps[14].object_pose;
  rest.steps = {plan.steps[15]};
  certify::CertifyOptions opt;
  opt.ics_first = false;
  const certify::Report rep = certify::certify_plan(rest, opt);
  CHECK(rep.criterion == kernel::Criterion::Complete);
  CHECK(rep.verdict == Verdict::Certified);
  // The whole plan is not certified since 2026-12-20: in step 14 (close disc 2) the object's hole
  // splits at 0.12 of the move (a band near 1.21 rad, 1.7e-2 deep by 0.38) and the part beyond it
  // shrinks to nothing at 0.39, a squeeze the kernel's walk had stepped over (docs/math.md,
  // section 7); step 18 repeats it (the next translation cycle). The proof follows the other
  // part: `undecided`. The jam margins on a grid show it.
  const certify::Report whole = certify::certify_plan(plan);
  CHECK(whole.verdict == Verdict::Undecided);
  REQUIRE(whole.first_failure);
  CHECK(*whole.first_failure == 14);
  const kernel::Scene b14 = scene_before_step(plan, 14);
  const Vec2 from14 = b14.discs[2], to14(plan.steps[14].to[0].value, plan.steps[14].to[1].value);
  REQUIRE(plan.steps[14].disc == 2);
  auto largest_margin = [&](double f, double lo, double hi) {
    kernel::Scene at = b14;
    at.discs[2] = from14 + f * (to14 - from14);
    const kernel::CompleteSlices sl(at);
    double best = -INFINITY;
    for (int i = 0; i <= 2000; ++i) best = std::max(best, sl.jam_margin(lo + (hi - lo) * i / 2000));
    return best;
  };
  CHECK(largest_margin(0.36, 1.3, 1.7) > 0);      // the part, before
  CHECK(largest_margin(0.36, 1.22, 1.25) < 0);    // the band beside it
  CHECK(largest_margin(0.36, 0.62, 1.10) > 0);    // the other part
  CHECK(largest_margin(0.42, 1.25, 1.8) < 0);     // the part is gone
}

TEST_CASE("regression: a closing move taken past the immobilizing grasp was not refuted (the squeeze is proven now)",
          "[certify][complete][regression]") {
  // The first four moves of pentagon-complete-plan-hole-beside-slab-end.json, the fourth (rotate:
  // close disc 0) lengthened 1.5 times: at 2/3 of it the discs immobilize the object, and past
  // that there is no room for it. Neither a cage nor an escape could be proven: the verdict was
  // `refuted` with witness `unproven` (claiming more than was shown), then `undecided`. Now the
  // squeeze is proven: the object's component stays in a slab whose every orientation is jammed.
  const std::string cases = ICS_TEST_CASES;
  const io::PlanSpec plan = io::load_plan(cases + "/pentagon-complete-plan-closing-move-past-immobilization.json");
  REQUIRE(plan.steps.size() == 4);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Refuted);
  REQUIRE(rep.first_failure);
  CHECK(*rep.first_failure == 3);
  REQUIRE(rep.steps[3].witness);
  const certify::Witness& w = *rep.steps[3].witness;
  INFO(w.kind << ": " << w.note);
  REQUIRE(w.kind == "squeeze");
  // The move as planned (2/3 of this one) is certified: the squeeze must lie past it.
  io::PlanSpec planned = io::load_plan(cases + "/pentagon-complete-plan-hole-beside-slab-end.json");
  planned.steps.resize(4);
  CHECK(certify::certify_plan(planned).verdict == Verdict::Certified);
  CHECK(w.s > 2.0 / 3);
  CHECK(w.s < 0.7);
  // An independent sampler (direct polygon-disc distances, tests/support) finds free poses between
  // the discs around the followed orientation at the start of the move, and none at the squeeze.
  kernel::Scene at = scene_before_step(plan, 3);
  const Vec2 from = at.discs[0], to(plan.steps[3].to[0].value, plan.steps[3].to[1].value);
  CHECK(oracle::free_poses_between_discs(at, w.theta - 0.4, w.theta + 0.4, 80) > 0);
  at.discs[0] = from + w.s * (to - from);
  CHECK(oracle::free_poses_between_discs(at, w.theta - 0.4, w.theta + 0.4, 80) == 0);
  CHECK(w.disc_x == Approx(at.discs[0].x()).epsilon(1e-12));
  CHECK(w.disc_y == Approx(at.discs[0].y()).epsilon(1e-12));
}

namespace {
/// A plan whose last step (disc 1's) the certifier refutes with a proven escape: the kernel's walk
/// from the object's recorded pose before it sees the cage break earlier in the step, and the
/// escape path passes the independent sampler against the discs where the escape is proven.
void check_proven_escape_in_last_step(const io::PlanSpec& plan) {
  const int last = static_cast<int>(plan.steps.size()) - 1;
  REQUIRE(plan.steps[last].disc == 1);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Refuted);
  REQUIRE(rep.first_failure);
  CHECK(*rep.first_failure == last);
  REQUIRE(rep.steps[last].witness);
  const certify::Witness& w = *rep.steps[last].witness;
  INFO(w.kind << ": " << w.note);
  REQUIRE(w.kind == "escape");
  const kernel::Scene before = scene_before_step(plan, last);
  const Vec2 to(plan.steps[last].to[0].value, plan.steps[last].to[1].value);
  const double length = (to - before.discs[1]).norm();
  REQUIRE(plan.steps[last - 1].object_pose);
  kernel::Scene posed = before;
  const auto& pose = *plan.steps[last - 1].object_pose;
  posed.object_pose = {pose[0].value, pose[1].value, pose[2].value};
  const kernel::CompleteMaxIcs walk = kernel::max_ics_complete(posed, 1, (to - before.discs[1]) / length);
  REQUIRE(walk.status == kernel::MaxIcsStatus::Ok);
  CHECK(walk.max_ics < w.s * length);
  REQUIRE_FALSE(w.path.empty());
  kernel::Scene at = before;
  at.discs[1] = {w.disc_x, w.disc_y};
  const double d = kernel::diameter(at.polygon);
  const oracle::PathCheck pc = sampled_path(at, w);
  CHECK(pc.min_clearance > -1e-9 * d);  // the rounding of coordinates near 1e6
  CHECK(pc.end_distance > 2.9 * d);
}
}  // namespace

TEST_CASE("regression: an escape through a merge late in a long move was not proven (the hole had left the slab's middle)",
          "[certify][complete][regression]") {
  // The first four moves of nonagon-complete-plan-squeezes-split-part.json (a nonagon at 1e6, scale 1e3),
  // the fourth (translate: move disc 1) lengthened twice: past the complete MaxICS, where the
  // object's interval merges with one that opens. The refutation of a later step looked for the
  // hole at the slab's middle at the step's start, where there was none by then: `unproven` at
  // s = 0.58. It now also starts where the proof stopped, from the proof's witness.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-release-past-merge.json");
  REQUIRE(plan.steps.size() == 4);
  check_proven_escape_in_last_step(plan);
}

TEST_CASE("regression: a release that frees the object's turning before a pair opens was not refuted",
          "[certify][complete][regression]") {
  // The same four moves, the fourth three times as long. Past where the proof stops (s = 0.418)
  // the hole first reaches every orientation (caged, turning freely, at s = 0.476), then a pair
  // parts at the object's own orientation (s = 0.709): the escape proposals, from the proof's
  // stop onwards, found no opening (undecided). They are now also tried just past where the
  // kernel's walk of every reachable part sees the cage break.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-release-turns-free-then-opens.json");
  REQUIRE(plan.steps.size() == 4);
  check_proven_escape_in_last_step(plan);
}

TEST_CASE("exact complete MaxICS of a closing move: the squeeze brackets the paper's exact immobilization",
          "[certify][complete][oracle]") {
  // The pentagon plan's fourth move (rotate: close disc 0) from where the first three leave the
  // discs and the object: its complete MaxICS ends where the hole shrinks to nothing, which is where
  // the paper's criterion ends it too, exactly: the grasp immobilizes the object there (the exact
  // certifier's MaxICS, event "immobilized": another code path, exact algebraic numbers). It was
  // refused ("only openings are bracketed"); the upper end is now a proven squeeze.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/pentagon-complete-plan-hole-beside-slab-end.json");
  io::SceneSpec scene = plan.scene;
  for (int i = 0; i < 3; ++i) (*scene.discs)[plan.steps[i].disc] = plan.steps[i].to;
  REQUIRE(plan.steps[2].object_pose);
  scene.object_pose = *plan.steps[2].object_pose;
  const auto& from = (*scene.discs)[0];
  const auto& to = plan.steps[3].to;
  REQUIRE(plan.steps[3].disc == 0);
  char bx[40], by[40];
  std::snprintf(bx, sizeof bx, "%.17g", to[0].value - from[0].value);
  std::snprintf(by, sizeof by, "%.17g", to[1].value - from[1].value);
  const io::Number dx{bx, std::stod(bx)}, dy{by, std::stod(by)};
  const certify::ExactMaxIcs paper = certify::exact_max_ics(scene, 0, dx, dy, 30);
  CHECK(paper.event == "immobilized");
  const certify::ExactMaxIcs complete = certify::exact_complete_max_ics(scene, 0, dx, dy, 30);
  CHECK(complete.event == "squeeze");
  INFO("complete " << complete.value << " in [" << complete.lo << ", " << complete.hi << "], paper " << paper.value
                    << " in [" << paper.lo << ", " << paper.hi << "]");
  // The hole is the triangle of three edge contacts: the squeeze is located exactly (a root of a
  // quadratic), and agrees with the paper's immobilization (a root of another polynomial, isolated
  // by Sturm sequences) to every digit both give.
  CHECK(complete.squeeze_edges.size() == 3);
  CHECK(complete.value == paper.value);
  CHECK(oracle::gmp_rational(complete.lo) <= oracle::gmp_rational(paper.hi));
  CHECK(oracle::gmp_rational(paper.lo) <= oracle::gmp_rational(complete.hi));
}

namespace {
/// The sign of a + b sqrt(c), c > 0 (exact).
int sign_with_root(const mpq_class& a, const mpq_class& b, const mpq_class& c) {
  const int sa = sgn(a), sb = sgn(b);
  if (sa >= 0 && sb >= 0) return sa + sb > 0 ? 1 : 0;
  if (sa <= 0 && sb <= 0) return sa + sb < 0 ? -1 : 0;
  const mpq_class d = a * a - b * b * c;  // a and b sqrt(c) of opposite signs: the larger wins
  return sa > 0 ? sgn(d) : -sgn(d);
}
io::PlanSpec with_target(io::PlanSpec p, const std::array<std::string, 2>& to) {
  p.steps[0].to = {io::Number{to[0], std::stod(to[0])}, io::Number{to[1], std::stod(to[1])}};
  return p;
}
}  // namespace

TEST_CASE("complete certifier: a move onto the object's width is critical, 1e-20 short certified, 1e-20 past refuted",
          "[certify][complete][exact][regression]") {
  // The loose pentagon (r = 1/10, rational discs); disc 0 moves to T with |T - q1| = 11/5 exactly:
  // 2 + 2r, 2 being the width of the pentagon across its edge 0. The pair 0-1 then touches at the
  // orientation turning that edge's normal onto q0 - q1, inside the object's hole: zero margin.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/pentagon-complete-plan-pair-touches-across-width.json");
  const auto& discs = *plan.scene.discs;
  const io::Point T = plan.steps[0].to;
  {
    // The premise, in GMP: the width across edge 0 (from (0, 0) to (2, 0)) is the largest y of a
    // vertex, and the distance at the end is exactly that plus 2r.
    mpq_class width = 0;
    for (const auto& v : plan.scene.polygon) width = std::max(width, oracle::gmp_rational(v[1].text));
    REQUIRE(oracle::gmp_rational(plan.scene.polygon[0][1].text) == 0);
    REQUIRE(oracle::gmp_rational(plan.scene.polygon[1][1].text) == 0);
    const mpq_class w = width + 2 * oracle::gmp_rational(plan.scene.disc_radius.text);
    const mpq_class dx = oracle::gmp_rational(T[0].text) - oracle::gmp_rational(discs[1][0].text);
    const mpq_class dy = oracle::gmp_rational(T[1].text) - oracle::gmp_rational(discs[1][1].text);
    REQUIRE(w == mpq_class(11, 5));
    REQUIRE(dx * dx + dy * dy == w * w);
  }
  // Floating point (the kernel, another implementation): caged just before the end, escapes
  // through pair 0-1 just past it.
  {
    kernel::Scene s = io::to_kernel(plan.scene);
    const Vec2 q0 = s.discs[0], end(T[0].value, T[1].value);
    s.discs[0] = q0 + 0.999 * (end - q0);
    CHECK(kernel::caged(s).caged());
    s.discs[0] = q0 + 1.001 * (end - q0);
    const kernel::CompleteCage c = kernel::caged(s);
    CHECK(c.status == kernel::CompleteStatus::Escapes);
  }
  for (const bool exact_only : {false, true}) {
    certify::CertifyOptions o;
    o.exact_only = exact_only;
    INFO("exact only " << exact_only);
    const certify::Report at = certify::certify_plan(plan, o);
    CHECK(at.verdict == Verdict::Critical);
    CHECK(at.steps[0].decided_by == certify::DecidedBy::Exact);
    const certify::Report shorter =
        certify::certify_plan(with_target(plan, certify::point_at_distance(discs[1], T, "2.2", "1", "-1e-20", 60)), o);
    CHECK(shorter.verdict == Verdict::Certified);
    const certify::Report past =
        certify::certify_plan(with_target(plan, certify::point_at_distance(discs[1], T, "2.2", "1", "1e-20", 60)), o);
    REQUIRE(past.steps[0].witness);
    CHECK(past.verdict == Verdict::Refuted);
    CHECK(past.steps[0].witness->kind == "escape");
    CHECK(past.steps[0].witness->i + past.steps[0].witness->j == 1);  // the pair 0-1
  }
}

TEST_CASE("complete certifier: the same touching move shifted by 1e6 and scaled by 1000 and 1/1000 is critical",
          "[certify][complete][exact]") {
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/pentagon-complete-plan-pair-touches-across-width.json");
  // x -> k x + shift, exactly (text of GMP rationals): the polygon and r scale, the angle stays.
  auto map = [](const io::PlanSpec& p, const mpq_class& k, const mpq_class& shift) {
    io::PlanSpec q = p;
    auto num = [](const mpq_class& v) { return io::Number{v.get_str(), v.get_d()}; };
    for (auto& v : q.scene.polygon)
      for (auto& c : v) c = num(k * oracle::gmp_rational(c.text));
    q.scene.disc_radius = num(k * oracle::gmp_rational(p.scene.disc_radius.text));
    for (int a = 0; a < 2; ++a)
      q.scene.object_pose[a] = num(k * oracle::gmp_rational(p.scene.object_pose[a].text) + shift);
    for (auto& d : *q.scene.discs)
      for (auto& c : d) c = num(k * oracle::gmp_rational(c.text) + shift);
    for (auto& st : q.steps)
      for (auto& c : st.to) c = num(k * oracle::gmp_rational(c.text) + shift);
    return q;
  };
  for (const auto& [k, shift] : {std::pair<mpq_class, mpq_class>{1, 1000000}, {1000, 0}, {mpq_class(1, 1000), -3}}) {
    INFO("scale " << k.get_str() << " shift " << shift.get_str());
    CHECK(certify::certify_plan(map(plan, k, shift)).verdict == Verdict::Critical);
  }
}

TEST_CASE("complete certifier: the exact complete MaxICS of a width event to 30 digits, plans 1e-20 either side",
          "[certify][complete][exact]") {
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/pentagon-complete-plan-pair-touches-across-width.json");
  const io::SceneSpec& spec = plan.scene;
  const certify::ExactMaxIcs r = certify::exact_complete_max_ics(spec, 0, {"1", 1.0}, {"-2", -2.0}, 30);
  INFO(r.lo << " " << r.value << " " << r.hi);
  CHECK(r.event == "opening");
  CHECK(r.i + r.j == 1);
  REQUIRE(std::isfinite(r.width));
  CHECK(r.width == Approx(2.2).epsilon(1e-15));
  const mpq_class lo = oracle::gmp_rational(r.lo), hi = oracle::gmp_rational(r.hi), value = oracle::gmp_rational(r.value);
  const mpq_class e28(1, mpz_class("10000000000000000000000000000"));  // 1e-28
  CHECK(lo < hi);
  CHECK(mpq_class((hi - lo) / hi) < e28);
  CHECK(abs(value - lo) < e28 * value);  // 30 digits, correctly rounded
  // The oracle: f(L) = |q0 + L (1, -2) / sqrt 5 - q1|^2 - (11/5)^2 = A + B sqrt 5 changes sign in
  // [lo, hi] (GMP; A = |w|^2 + L^2 - W^2, B = 2 L w . (1, -2) / 5, w = q0 - q1).
  const auto& d = *spec.discs;
  const mpq_class wx = oracle::gmp_rational(d[0][0].text) - oracle::gmp_rational(d[1][0].text);
  const mpq_class wy = oracle::gmp_rational(d[0][1].text) - oracle::gmp_rational(d[1][1].text);
  auto f_sign = [&](const mpq_class& L) {
    const mpq_class A = wx * wx + wy * wy + L * L - mpq_class(121, 25), B = 2 * L * (wx - 2 * wy) / 5;
    return sign_with_root(A, B, 5);
  };
  CHECK(f_sign(lo) < 0);
  CHECK(f_sign(hi) > 0);
  // One step along (1, -2) to the MaxICS -+ 1e-20: certified and refuted.
  const io::Point from = d[0];
  const io::Point towards{io::Number{mpq_class(oracle::gmp_rational(from[0].text) + 1).get_str(), from[0].value + 1},
                          io::Number{mpq_class(oracle::gmp_rational(from[1].text) - 2).get_str(), from[1].value - 2}};
  for (const char* offset : {"-1e-20", "1e-20"}) {
    INFO(offset);
    const certify::Report rep =
        certify::certify_plan(with_target(plan, certify::point_at_distance(from, towards, r.value, "1", offset, 60)));
    CHECK(rep.verdict == (offset[0] == '-' ? Verdict::Certified : Verdict::Refuted));
  }
}

TEST_CASE("complete certifier: on random grasps a pair parting across the width is bracketed to 25 digits, decided 1e-20 either side",
          "[certify][complete][exact][property]") {
  std::mt19937 rng(1219);
  auto text = [](double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return io::Number{b, x};
  };
  int widths = 0, tried = 0;
  for (int trial = 0; widths < 4 && trial < 60; ++trial) {
    const std::optional<RandomRelease> rr = random_release(rng, trial);
    if (!rr) continue;
    const auto& [spec, ks, k, dir, r] = *rr;
    const kernel::CompleteMaxIcs m = kernel::max_ics_complete(ks, k, dir);
    if (m.status != kernel::MaxIcsStatus::Ok || m.event.kind != kernel::CompleteMotionEvent::Kind::Opening) continue;
    ++tried;
    INFO("trial " << trial << ", n = " << ks.polygon.size() << ", r = " << r << ", disc " << k);
    const io::Number dx = text(dir.x()), dy = text(dir.y());
    const certify::ExactMaxIcs e = certify::exact_complete_max_ics(spec, k, dx, dy, 30);
    if (!std::isfinite(e.width)) continue;  // another kind of event (a jam end turning into an opening)
    ++widths;
    INFO("bracket [" << e.lo << ", " << e.hi << "], width " << e.width);
    // The oracle in floating point: the pair's distance at the value is the polygon's width
    // across one of its edges plus 2r (the widths computed here from the vertices).
    const double L = std::stod(e.value);
    const int o = e.i == k ? e.j : e.i;
    const Vec2 at = ks.discs[k] + L * dir;
    const double dist = (at - ks.discs[o]).norm();
    double nearest = INFINITY;
    const size_t n = ks.polygon.size();
    for (size_t a = 0; a < n; ++a) {
      const Vec2 ea = ks.polygon[(a + 1) % n] - ks.polygon[a];
      double w = 0;
      for (const Vec2& v : ks.polygon) w = std::max(w, std::abs(ea.x() * (v - ks.polygon[a]).y() - ea.y() * (v - ks.polygon[a]).x()) / ea.norm());
      nearest = std::min(nearest, std::abs(dist - (w + 2 * r)));
    }
    CHECK(nearest < 1e-12 * dist);
    CHECK(std::abs(L - m.max_ics) < 1e-8 * kernel::diameter(ks.polygon));
    const mpq_class lo = oracle::gmp_rational(e.lo), hi = oracle::gmp_rational(e.hi);
    CHECK(mpq_class((hi - lo) / hi) < mpq_class(1, mpz_class("10000000000000000000000000")));  // 1e-25
    const io::Point from = (*spec.discs)[k];
    // Exactly from + (dx, dy): the direction the bracket is of (a double sum turned it by 1e-16,
    // moving the event by more than 1e-20).
    auto sum = [&](const io::Number& a, const io::Number& b) {
      const mpq_class v = oracle::gmp_rational(a.text) + oracle::gmp_rational(b.text);
      return io::Number{v.get_str(), v.get_d()};
    };
    const io::Point towards{sum(from[0], dx), sum(from[1], dy)};
    for (const char* offset : {"-1e-20", "1e-20"}) {
      INFO(offset);
      io::PlanSpec p = oracle::one_step_plan(spec, k, dir, 0.5 * m.max_ics, "complete");
      const certify::Report rep =
          certify::certify_plan(with_target(p, certify::point_at_distance(from, towards, e.value, "1", offset, 60)));
      CHECK(rep.verdict == (offset[0] == '-' ? Verdict::Certified : Verdict::Refuted));
    }
  }
  WARN(widths << " width events among " << tried << " openings");
  CHECK(widths == 4);
  CHECK(tried <= 12);  // most openings are width events
}

TEST_CASE("regression: a complete plan whose first moves slide a disc from an immobilizing grasp was undecided",
          "[certify][complete][regression]") {
  // `ics plan --criterion complete` of a random hexagon (scripts/user_scenes.py --seed 9062,
  // random-6: r = 0, a grasp scene at 1e3). Its steps 0 to 5 are caged by the paper's criterion
  // (step 0 slides disc 0 along its edge from the immobilizing grasp: the object's pose stays a
  // triple contact, a hole of no size at its orientation that no box can prove), steps 6 on only
  // by the complete one. The certifier tried the paper's criterion on the whole plan, then the
  // boxes on the whole plan: undecided at step 0, and `ics plan` wrote the paper's plan instead
  // (4 of the 12 random scenes of that seed). Now the paper's certificate covers steps 0 to 5 and
  // the boxes go on from the recorded pose after step 5, proven inside the ICS region there.
  const io::PlanSpec plan = io::load_plan(std::string(ICS_TEST_CASES) + "/hexagon-complete-plan-slides-from-grasp.json");
  REQUIRE(plan.criterion == "complete");
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Certified);
  CHECK(rep.note.find("steps 0 to 5 decided by the paper's criterion") != std::string::npos);
  // The parts, each on its own: the paper's criterion certifies steps 0 to 5 and fails at 6; the
  // boxes alone (the old path) did not get past step 0 until 2026-12-21: the hole 1e-9 diameters
  // across moves off the witness orientation at once, and the search for a new witness spanned the
  // kernel's hole at the old one (a point: jammed within the kernel's tolerance) and a grid over
  // the slab. Searched within 1e-3 of the old witness too, they certify the plan.
  certify::CertifyOptions ics;
  ics.criterion = kernel::Criterion::Ics;
  const certify::Report by_ics = certify::certify_plan(plan, ics);
  REQUIRE(by_ics.first_failure);
  CHECK(*by_ics.first_failure == 6);
  certify::CertifyOptions boxes;
  boxes.ics_first = false;
  boxes.box_budget = 20000;  // 400000 took a minute at step 0, undecided
  const certify::Report by_boxes = certify::certify_plan(plan, boxes);
  CHECK(by_boxes.verdict == Verdict::Certified);
  CHECK(by_boxes.boxes < 20000);
  // The independent oracle: at the end of every step whose recorded pose is clear of the discs, a
  // flood fill of (x, y, theta) cells finds the object caged (never an escape).
  int flooded = 0;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    if (!plan.steps[i].object_pose) continue;
    kernel::Scene s = scene_before_step(plan, static_cast<int>(i) + 1);
    const auto& p = *plan.steps[i].object_pose;
    s.object_pose = {p[0].value, p[1].value, p[2].value};
    // The oracle's cells are about the object's reference point: the polygon about its vertex
    // mean (it is written 1e3 from its frame's origin, where a cell's turn would sweep it away).
    Vec2 c = Vec2::Zero();
    for (const Vec2& v : s.polygon) c += v / static_cast<double>(s.polygon.size());
    for (Vec2& v : s.polygon) v -= c;
    const Vec2 rc = kernel::rotate(s.object_pose.theta, c);
    s.object_pose.x += rc.x(), s.object_pose.y += rc.y();
    const double d = kernel::diameter(s.polygon);
    double clear = INFINITY;
    for (const Vec2& q : s.discs)
      clear = std::min(clear, kernel::signed_distance(s.polygon, kernel::to_object(s.object_pose, q)) - s.disc_radius);
    if (clear < 0.005 * d) continue;  // a pose in contact has no surely free cell around it
    INFO("after step " << i);
    const oracle::FloodResult fr = oracle::flood_cage(s, 2e-3 * d, 900, 1.5 * d + 1.0, 4000000);
    CHECK(fr.verdict == oracle::FloodVerdict::Caged);
    ++flooded;
  }
  CHECK(flooded >= 3);
}

TEST_CASE("regression: approach steps that leave the object uncaged were refuted by floating point",
          "[certify][complete][soundness]") {
  // The unit triangle, r = 1/20, discs 0.01 off its edges' midpoints; an approach step takes disc 0
  // down to y, then one caged step. The start (after the approach) was `refuted` whenever the
  // kernel's floating-point test found no cage, with a witness "not-caged" and no path. Now it is
  // refuted only by a proof: a pair apart on an arc of orientations holding the object's (y = -1),
  // or the object enclosed in its hole and the hole proven to open (y = -1/2); the witness is an
  // escape with its path. The flood fill of free (x, y, theta) cells decides each start
  // independently; the path is checked by sampling.
  const std::string scene = R"("polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]], "disc_radius": "1/20",
    "object_pose": [0, 0, 0], "contact_edges": [0, 1, 2],
    "discs": [["0.5", "-0.06"], ["0.80196152422706632", "0.46301270189221932"],
              ["0.19803847577293368", "0.46301270189221932"]])";
  struct Case {
    const char* y;
    Verdict start;
    const char* how;  ///< what the witness's note says
  };
  for (const Case& c : {Case{"-1", Verdict::Refuted, "proven apart at every orientation of an arc"},
                        Case{"-1/2", Verdict::Refuted, "enclosed in the hole at its orientation"},
                        Case{"-1/5", Verdict::Certified, ""}}) {
    INFO("disc 0 to y = " << c.y);
    const io::PlanSpec plan = io::parse_plan(io::parse_json(
        std::string(R"({"format": "ics-plan/1", "criterion": "complete", "scene": {)") + scene +
        R"(}, "steps": [{"disc": 0, "to": ["1/2", ")" + c.y + R"("], "approach": true},
                        {"disc": 0, "to": ["1/2", "-0.15"]}]})"));
    const kernel::Scene at = scene_before_step(plan, 1);
    const double d = kernel::diameter(at.polygon);
    const oracle::FloodResult fr = oracle::flood_cage(at, 2e-3 * d, 900, 1.5 * d + 1.0, 4000000);
    CHECK(fr.verdict == (c.start == Verdict::Refuted ? oracle::FloodVerdict::Escapes : oracle::FloodVerdict::Caged));
    const certify::Report rep = certify::certify_plan(plan);
    CHECK(rep.steps[0].verdict == Verdict::Certified);  // the approach keeps clear
    CHECK(rep.start == c.start);
    if (c.start != Verdict::Refuted) {
      CHECK(certify::caged(rep.verdict));
      continue;
    }
    CHECK(rep.verdict == Verdict::Refuted);
    REQUIRE(rep.start_witness);
    const certify::Witness& w = *rep.start_witness;
    CHECK(w.kind == "escape");
    CHECK(w.note.find(c.how) != std::string::npos);
    CHECK(w.s == 0.0);
    CHECK((w.i == 0 || w.j == 0));  // the pair that parts holds the disc pulled away
    REQUIRE(w.path.size() >= 2);
    CHECK(w.path.front()[0] == 0.0);  // from the object's pose
    CHECK(w.path.front()[2] == 0.0);
    const oracle::PathCheck pc = sampled_path(at, w);
    CHECK(pc.min_clearance > -1e-12);
    CHECK(pc.end_distance > 2.9 * d);
  }
}

TEST_CASE("complete certifier: the paper's steps then the boxes never certify a plan that lets the object go",
          "[certify][complete][soundness]") {
  const io::PlanSpec plan = io::load_plan(std::string(ICS_TEST_CASES) + "/hexagon-complete-plan-slides-from-grasp.json");
  const kernel::Scene s0 = scene_before_step(plan, 0);
  const double d = kernel::diameter(s0.polygon);
  SECTION("a disc pulled three diameters away after the paper's steps") {
    io::PlanSpec bad = plan;
    bad.steps.resize(8);
    const kernel::Scene before = scene_before_step(plan, 7);
    const int disc = bad.steps[7].disc;
    const Vec2 mean = (before.discs[0] + before.discs[1] + before.discs[2]) / 3;
    const Vec2 away = before.discs[disc] + 3 * d * (before.discs[disc] - mean).normalized();
    bad.steps[7].to = {io::Number{io::format_double(away.x()), away.x()},
                       io::Number{io::format_double(away.y()), away.y()}};
    bad.steps[7].object_pose.reset();
    certify::CertifyOptions opt;
    opt.box_budget = 20000;  // the boxes on the whole plan, from its start
    const certify::Report rep = certify::certify_plan(bad, opt);
    CHECK(!certify::caged(rep.verdict));
    CHECK(rep.note.find("decided by the paper's criterion") == std::string::npos);
  }
  SECTION("a recorded pose outside the ICS region is not a start for the boxes") {
    io::PlanSpec moved = plan;
    auto& p = *moved.steps[5].object_pose;
    const double x = p[0].value + 2 * d;
    p[0] = io::Number{io::format_double(x), x};
    certify::CertifyOptions opt;
    opt.box_budget = 20000;
    const certify::Report rep = certify::certify_plan(moved, opt);
    CHECK(rep.note.find("from the plan's pose after step 5") == std::string::npos);
    // The boxes decide the whole plan from its start instead (the recorded pose is a claim about
    // where the object is, not part of the cage): certified, as by the boxes alone above.
    CHECK(rep.verdict == Verdict::Certified);
    CHECK(rep.note.find("decided by the paper's criterion") == std::string::npos);
  }
}

TEST_CASE("regression: a closing move's boxes crept to its squeeze and spent the whole budget before the triangle's proof",
          "[certify][complete][regression]") {
  // `ics plan --criterion complete` of a random 9-gon at 1e6 (scripts/user_scenes.py --seed 9062,
  // random-2): 33 moves. Its step 29 closes onto a grasp; the box certificates crept towards the
  // squeeze in ever smaller pieces and spent all 400000 boxes (40 s) before the exact proof that
  // the object's hole is the triangle of three edge contacts took over at s = 0.99966. Now the
  // triangle is tried once a twentieth of the budget is spent: the same verdict, the same triangle.
  // Since the witness is also searched near where it was (2026-12-21), the boxes alone reach the
  // end of that move in 5155 boxes: the triangle's hand-over is checked with a budget of 40000
  // (tried at 2000 boxes; from s = 0.99609375).
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/nonagon-complete-plan-closing-creeps-to-squeeze.json");
  REQUIRE(plan.steps.size() == 33);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Certified);
  CHECK(rep.steps[29].cells < 10000);  // boxes, counted (deterministic): 400107, then 24833 before
  certify::CertifyOptions small;
  small.box_budget = 40000;
  const certify::Report handed = certify::certify_plan(plan, small);
  CHECK(handed.verdict == Verdict::Certified);
  CHECK(handed.note.find("step 29: from s = 0.99") != std::string::npos);
  CHECK(handed.note.find("the triangle of the discs' contacts with edges 1, 3, 6") != std::string::npos);
}

TEST_CASE("regression: a slab reached past a pair about to part because the band below the hole had its minimum "
          "0.54 rad away",
          "[certify][complete][regression]") {
  // `ics plan --criterion complete` of a random 7-gon (r = 50, at 1e3, scale 1e3:
  // scripts/user_scenes.py --seed 9064, random-10), 24 moves, planned by the kernel's walk. In
  // step 1 pair (0, 2) parts at theta = 0.776 at s = 0.9543, inside the jam band above the
  // object's hole (0.23..0.65; the cage holds: the band is jammed to 0.77). Both slab proposals
  // that reach the band had their upper end past the parting pair (1.065, 1.168); the one with its
  // ends in the bands next to the hole looked for the lower band's minimum within 0.5 rad of the
  // hole and found none (it is 0.54 rad away), so it proposed nothing: `undecided` at s = 0.954,
  // and `ics plan` wrote the paper's plan (28 moves) instead. Now its end is the band's deepest
  // sample when the samples fall all the way.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/heptagon-complete-plan-band-minimum-far-below-hole.json");
  REQUIRE(plan.steps.size() == 24);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Certified);
  REQUIRE(rep.steps.size() == 24);
  CHECK(rep.steps[1].verdict == Verdict::Certified);
  // The kernel's floating-point walk (no code shared with the box certificates) finds every step
  // caged too.
  check_kernel_walk_cages(plan);
}

TEST_CASE("regression: a release from a grasp 1e-9 diameters short of immobilization crept to where the hole left "
          "the witness",
          "[certify][complete][regression]") {
  // `ics plan --criterion complete` of a random 7-gon at 1e6 and scale 1e-3, r = 5e-5, discs at
  // home positions (scripts/user_scenes.py --seed 9064, random-4): 43 moves. Step 4 closes onto
  // the grasp, 1e-9 diameters short; step 5 releases disc 0. At s = 8.38e-5 of step 5 the hole (1e-4
  // rad wide, jam margins 1e-10 of the diameter) moves off the witness orientation 0. The new
  // witness was searched within the kernel's hole at 0 (jammed within its tolerance there: the
  // point 0 itself, a search 1e-9 wide) and on a grid over the slab (steps 5.6e-3 wide): neither
  // found the hole, the proof crept towards 8.38e-5 in halving pieces and spent its whole budget
  // (400 000 boxes, 43 s) before the walk with the other slab policy proved the step. Now the
  // witness is also searched within 1e-3 of where it was.
  const io::PlanSpec plan =
      io::load_plan(std::string(ICS_TEST_CASES) + "/heptagon-complete-plan-release-hole-leaves-witness.json");
  REQUIRE(plan.steps.size() == 43);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Certified);
  CHECK(rep.boxes < 40000);  // boxes of every walk, counted (deterministic): over 400 000 before
  // (The floating-point check in the plan's world doubles cannot follow this plan: at 1e6 their
  // rounding is 2.4e-6 of the diameter, and the closing moves stop 1e-9 short of a grasp; `ics
  // certify --fp` lists 7 steps where it says refuted. The planner's own check, in its frame
  // around the object, passed.)
}

TEST_CASE("regression: new slabs were proposed around a deeper hole that is not the object's", "[certify][complete][regression]") {
  // `ics plan --criterion complete` of random scenes (scripts/user_scenes.py --criterion complete).
  // Where a piece of the proof failed, the new slabs were proposed around the slab's middle when
  // the hole was there, else around the largest jam margin on a grid over the slab: the object's
  // hole had moved off the middle, and the grid's largest margin was another, deeper hole's.
  // (1) --seed 9071, random-10: a hexagon 1e3 across, r = 0: step 34 (a rotation move) has the
  // slab [-2.52, -0.10], the object's hole [-0.83, -0.38] with the proof's witness at -0.549, and
  // another hole near -1.62 that opens at s = 0.33362; every proposal was around -1.62 and none
  // could be reached: `undecided` at s = 0.3336. (2) --seed 9068, random-8: a triangle at 1e3,
  // r = 0.05, step 0 `undecided` at s = 0.981. Both plans' fallbacks, the paper's plans, had 44
  // and 24 moves against 40 and 23. Now the same proposals are also made around the proof's
  // witness when the hole is there (after those around the old reference: taking the witness's
  // alone left a nonagon's split hole unproven at step 6, see the test above).
  for (const auto& [file, steps] : {std::pair<const char*, size_t>{"hexagon-complete-plan-deeper-hole-in-slab.json", 40},
                                    {"triangle-complete-plan-rotation-near-merge.json", 23}}) {
    INFO(file);
    const io::PlanSpec plan = io::load_plan(std::string(ICS_TEST_CASES) + "/" + file);
    REQUIRE(plan.steps.size() == steps);
    const certify::Report rep = certify::certify_plan(plan);
    CHECK(rep.verdict == Verdict::Certified);
    // The kernel's floating-point walk (no code shared with the box certificates) finds every
    // step caged too.
    check_kernel_walk_cages(plan);
  }
}

TEST_CASE("regression: a closing move's new witnesses were proposed in a deeper part of the slab, not in the "
          "object's shrinking hole",
          "[certify][complete][regression]") {
  // scripts/user_scenes.py --random 12 --seed 9084 --criterion complete, random-4: a 10-gon, r = 0,
  // discs at home positions. Step 10 (rotate: close disc 2) shrinks the object's hole from
  // [-0.06, 0.39] to a point at 0.166 while another, deeper part [0.70, 1.44] lives on in the slab
  // [-0.28, 1.73]. At s = 0.4625 the hole leaves the witness 0; every new witness was proposed at
  // the slab's largest jam margin (1.06, in the other part), the arc between was jammed, and the
  // step was `undecided` (the paper's plan was written). Now, on pieces shorter than 1e-6 of the
  // move, the middle of the kernel's hole around the witness at the piece's start is tried too.
  const io::PlanSpec plan = io::load_plan(std::string(ICS_TEST_CASES) +
                                          "/decagon-complete-plan-closing-hole-leaves-witness-beside-deeper-part.json");
  REQUIRE(plan.steps.size() == 38);
  const certify::Report rep = certify::certify_plan(plan);
  CHECK(rep.verdict == Verdict::Certified);
  REQUIRE(rep.steps.size() == 38);
  CHECK(rep.steps[10].verdict == Verdict::Certified);
  // The jam margins on a grid (no walk, no proof) show the two parts at s = 0.4625 of step 10.
  const kernel::Scene before = scene_before_step(plan, 10), after = scene_before_step(plan, 11);
  kernel::Scene at = before;
  at.discs[2] = before.discs[2] + 0.4625 * (after.discs[2] - before.discs[2]);
  const kernel::CompleteSlices sl(at);
  auto largest = [&](double lo, double hi) {
    double best = -INFINITY;
    for (int i = 0; i <= 4000; ++i) best = std::max(best, sl.jam_margin(lo + (hi - lo) * i / 4000));
    return best;
  };
  CHECK(largest(0.05, 0.30) > 0);   // the object's part
  CHECK(largest(0.40, 0.60) < 0);   // jammed between
  CHECK(largest(0.80, 1.30) > largest(0.05, 0.30));  // the deeper part
  // The kernel's floating-point walk finds every step caged too.
  check_kernel_walk_cages(plan);
}
