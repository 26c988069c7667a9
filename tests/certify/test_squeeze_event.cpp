// Exact squeezes (certify/src/squeeze_event.cpp): the complete MaxICS of closing moves against the
// paper's exact immobilization on random grasps, and one-step plans 1e-20 either side of it.
#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>

#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"
#include "gmp_text.hpp"
#include "oracle.hpp"

using namespace ics;
using certify::Verdict;
using kernel::Vec2;

namespace {

std::string text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
io::Number number(double x) { return {text(x), x}; }
/// A closing move from a loose cage: a random immobilizing grasp (an n-gon, n = 3 + trial % 5,
/// r = 0.03 on even trials, else 0; the pose near the origin, or at 1e6 every third trial) with
/// disc k pulled back along its edge's outward normal by 0.1% to 3% of the diameter; it moves
/// back along the inward normal `dir` (decimals).
struct ClosingMove {
  io::SceneSpec spec;
  int k = 0;
  io::Number dx, dy;
  std::array<int, 3> edges{};
};
std::optional<ClosingMove> closing_move(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> U(-1, 1), L(std::log(1e-3), std::log(3e-2));
  kernel::Scene s;
  s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 5);
  const double off = trial % 3 == 2 ? 1e6 : 0.0;
  s.object_pose = {off + U(rng), off + U(rng), U(rng)};
  const double r = trial % 2 ? 0.0 : 0.03;
  if (!oracle::random_immobilizing_grasp(rng, s, r)) return std::nullopt;
  ClosingMove c;
  c.k = static_cast<int>(rng() % 3);
  const Vec2 inward = kernel::rotate(s.object_pose.theta, kernel::inward_normal(s.polygon, s.contact_edges[c.k]));
  s.discs[c.k] -= std::exp(L(rng)) * kernel::diameter(s.polygon) * inward;
  c.spec = io::from_kernel(s);
  c.dx = number(inward.x());
  c.dy = number(inward.y());
  for (int i = 0; i < 3; ++i) c.edges[i] = s.contact_edges[i];
  return c;
}

/// The paper's exact MaxICS (nothing where the start is not an ICS region).
std::optional<certify::ExactMaxIcs> paper_max_ics(const ClosingMove& c) {
  try {
    return certify::exact_max_ics(c.spec, c.k, c.dx, c.dy, 30);
  } catch (const io::InputError&) {
    return std::nullopt;
  }
}

}  // namespace

TEST_CASE("exact squeeze of a closing move equals the paper's exact immobilization to 30 digits (random grasps)",
          "[certify][complete][exact][oracle]") {
  // Under the complete criterion the hole of a closing move shrinks to nothing where the discs
  // immobilize the object: the paper's criterion ends the move there too (event "immobilized",
  // a root of the contact curves' polynomial isolated by Sturm sequences: other code). The
  // complete value is the root of the triangle's quadratic, proven by box certificates and the
  // triangle's structure (30 digits; before 2026-12-20 a bracket of about 3 digits at best).
  std::mt19937 rng(2026);
  int compared = 0, r_positive = 0, far = 0;
  for (int trial = 0; compared < 4 && trial < 60; ++trial) {
    const std::optional<ClosingMove> c = closing_move(rng, trial);
    if (!c) continue;
    const std::optional<certify::ExactMaxIcs> paper = paper_max_ics(*c);
    if (!paper || paper->event != "immobilized") continue;
    ++compared;
    INFO("trial " << trial << ", n = " << c->spec.polygon.size() << ", disc " << c->k << ", paper " << paper->value);
    const certify::ExactMaxIcs complete = certify::exact_complete_max_ics(c->spec, c->k, c->dx, c->dy, 30);
    INFO("complete " << complete.value << " in [" << complete.lo << ", " << complete.hi << "]");
    CHECK(complete.event == "squeeze");
    REQUIRE(complete.squeeze_edges.size() == 3);
    // The triangle that closes is the grasp's: each disc against its own contact edge.
    for (int i = 0; i < 3; ++i) CHECK(complete.squeeze_edges[i] == c->edges[i]);
    CHECK(complete.value == paper->value);
    CHECK(oracle::gmp_rational(complete.lo) <= oracle::gmp_rational(paper->hi));
    CHECK(oracle::gmp_rational(paper->lo) <= oracle::gmp_rational(complete.hi));
    CHECK(complete.decided_by == certify::DecidedBy::Exact);
    if (c->spec.disc_radius.value > 0) ++r_positive;
    if (c->spec.object_pose[0].value > 1e5) ++far;
  }
  CHECK(compared == 4);
  CHECK(r_positive >= 1);
  CHECK(far >= 1);
}

TEST_CASE("complete certifier: a closing move 1e-20 short of the exact squeeze is certified, 1e-20 past it refuted",
          "[certify][complete][exact][regression]") {
  // The box certificates cannot show a hole 1e-20 wide: before 2026-12-20 both plans were
  // `undecided` with the paper's criterion off. The triangle of three edge contacts decides both.
  std::mt19937 rng(77);
  int tried = 0;
  for (int trial = 0; tried < 2 && trial < 60; ++trial) {
    const std::optional<ClosingMove> c = closing_move(rng, trial);
    if (!c) continue;
    const std::optional<certify::ExactMaxIcs> paper = paper_max_ics(*c);
    if (!paper || paper->event != "immobilized") continue;
    ++tried;
    // The direction as the plan has it: towards = from + dir exactly.
    const io::Point from = (*c->spec.discs)[c->k];
    const mpq_class tx = oracle::gmp_rational(from[0].text) + oracle::gmp_rational(c->dx.text);
    const mpq_class ty = oracle::gmp_rational(from[1].text) + oracle::gmp_rational(c->dy.text);
    const io::Point towards{io::Number{tx.get_str(), tx.get_d()}, io::Number{ty.get_str(), ty.get_d()}};
    for (const char* offset : {"-1e-20", "1e-20"}) {
      INFO("trial " << trial << ", MaxICS " << paper->value << " " << offset);
      const auto to = certify::point_at_distance(from, towards, paper->value, "1", offset, 60);
      io::PlanSpec p;
      p.scene = c->spec;
      p.criterion = "complete";
      io::StepSpec st;
      st.disc = c->k;
      st.to = {io::Number{to[0], std::stod(to[0])}, io::Number{to[1], std::stod(to[1])}};
      p.steps.push_back(st);
      certify::CertifyOptions opt;
      opt.criterion = kernel::Criterion::Complete;
      opt.ics_first = false;  // the complete criterion's own certificates
      const certify::Report rep = certify::certify_plan(p, opt);
      INFO("note: " << rep.note);
      if (offset[0] == '-') {
        CHECK(rep.verdict == Verdict::Certified);
        CHECK(rep.note.find("triangle") != std::string::npos);
      } else {
        REQUIRE(rep.steps[0].witness);
        INFO("witness " << rep.steps[0].witness->kind << ": " << rep.steps[0].witness->note);
        CHECK(rep.verdict == Verdict::Refuted);
        CHECK(rep.steps[0].witness->kind == "squeeze");
        CHECK(rep.steps[0].witness->note.find("a root of a quadratic") != std::string::npos);
      }
    }
  }
  CHECK(tried == 2);
}

TEST_CASE("regression: a move closing exactly onto an immobilizing grasp with r > 0 was not critical under the "
          "complete criterion's own certificates",
          "[certify][complete][exact][regression]") {
  // The 5-5-6 triangle (edges of rational lengths 6, 5, 5, so the discs' centres of its
  // midpoint grasp, contact + r n / |n|, are rational) with r = 1/10: disc 0 backs off and
  // returns exactly. The paper's certifier says critical (its oracle here: zero margin at the
  // end). The triangle's closing value |w(1)|^2 - K^2 with K = sum c_i (h_i + r |N_i|) is zero;
  // MPFI cannot show it (1/10 is not a binary number), so until 2026-12-21 only r = 0 was decided
  // and this step was `undecided`; CORE::Expr decides the zero exactly.
  const char* text = R"({"format": "ics-plan/1", "scene": {"polygon": [[-3, 0], [3, 0], [0, 4]],
    "disc_radius": "1/10", "object_pose": [0, 0, 0], "discs": [[0, "-0.1"], ["1.58", "2.06"], ["-1.58", "2.06"]],
    "contact_edges": [0, 1, 2]}, "steps": [{"disc": 0, "to": [0, "-0.6"]}, {"disc": 0, "to": [0, "-0.1"]}]})";
  const io::PlanSpec plan = io::parse_plan(io::parse_json(text));
  certify::CertifyOptions paper;
  paper.criterion = kernel::Criterion::Ics;
  REQUIRE(certify::certify_plan(plan, paper).verdict == Verdict::Critical);
  certify::CertifyOptions own;
  own.criterion = kernel::Criterion::Complete;
  own.ics_first = false;
  const certify::Report rep = certify::certify_plan(plan, own);
  INFO(rep.note);
  REQUIRE(rep.steps.size() == 2);
  CHECK(rep.steps[0].verdict == Verdict::Certified);
  CHECK(rep.steps[1].verdict == Verdict::Critical);
  CHECK(rep.verdict == Verdict::Critical);
  CHECK(rep.note.find("closes exactly at the step's end") != std::string::npos);
  // The first step starts from that grasp: the hole is a point at s = 0 and the triangle after it
  // (exact); the box certificates alone leave s < 1e-9 unproven (the note said so until then).
  CHECK(rep.note.find("a point at s = 0 of the first caged step") != std::string::npos);
  // 1e-10 short: certified; 1e-10 past (into the object): refuted at the squeeze, s = 0.5 /
  // 0.5000000001 of the step, not at its end.
  for (const char* y : {"-0.1000000001", "-0.0999999999"}) {
    io::PlanSpec moved = plan;
    moved.steps[1].to[1] = io::Number{y, std::stod(y)};
    const certify::Report r = certify::certify_plan(moved, own);
    INFO(y << ": " << r.note);
    REQUIRE(r.steps.size() == 2);
    if (std::string(y) == "-0.1000000001") {
      CHECK(r.verdict == Verdict::Certified);
    } else {
      CHECK(r.verdict == Verdict::Refuted);
      REQUIRE(r.steps[1].witness);
      CHECK(r.steps[1].witness->kind == "squeeze");
      CHECK(r.steps[1].witness->note.find("0.9999999998") != std::string::npos);
    }
  }
}
