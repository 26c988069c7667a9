// The pipeline (plan, write, certify as written, fall back): the verdict is that of the text as
// read back, a lengthened step is named, and the fallback is asked for only where it should be.
#include <catch2/catch.hpp>

#include "ics/io/json.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/pipeline/certified_plan.hpp"
#include "ics/planner/plan_check.hpp"

using namespace ics;
namespace pl = ics::planner;
namespace pp = ics::pipeline;

namespace {
io::SceneSpec demo_scene() { return io::from_kernel(pl::paper_demo_scene(0.05)); }
std::array<io::Number, 3> demo_goal() {
  const kernel::Pose g = pl::paper_demo_goal();
  return {io::Number{io::format_double(g.x), g.x}, io::Number{io::format_double(g.y), g.y},
          io::Number{io::format_double(g.theta), g.theta}};
}
}  // namespace

TEST_CASE("pipeline: the paper's demo plan is certified as written, and its text reads back to it", "[pipeline]") {
  const pp::CertifiedPlan c = pp::plan_certified(demo_scene(), demo_goal(), pl::Options{});
  REQUIRE(c.result.status == pl::Status::Solved);
  CHECK(c.written.checked);
  CHECK(c.written.certified());
  CHECK(c.written.reason.empty());
  CHECK_FALSE(c.fallback_from);
  CHECK(c.plan_seconds > 0);
  // The text is the plan: read back, it has the planned steps, and the floating-point check (no
  // shared code with the exact certifier) finds every step caged too.
  const io::PlanSpec back = io::parse_plan(io::parse_json(c.written.text));
  CHECK(back.steps.size() == c.result.plan.steps.size());
  CHECK(pl::check_plan_fp(back).caged());
}

TEST_CASE("pipeline: a move lengthened to ten times its length is not certified, and the reason names it",
          "[pipeline]") {
  pl::PlanResult r = pl::plan_scene(demo_scene(), demo_goal(), pl::Options{});
  REQUIRE(r.status == pl::Status::Solved);
  // The first non-approach step after the capture, pushed on: the object is released or crushed.
  std::array<kernel::Vec2, 3> q = r.plan.start.discs;
  size_t i = 0;
  for (; i < r.plan.steps.size(); ++i) {
    if (!r.plan.steps[i].approach && i > 4) break;
    q[r.plan.steps[i].disc] = r.plan.steps[i].to;
  }
  REQUIRE(i < r.plan.steps.size());
  pl::Step& st = r.plan.steps[i];
  st.to = q[st.disc] + 10.0 * (st.to - q[st.disc]);
  const io::PlanSpec spec = pl::to_plan_spec(r, demo_scene());
  const pp::WrittenPlan w = pp::certify_written(spec, true);
  CHECK(w.checked);
  CHECK_FALSE(w.certified());
  CHECK_THAT(w.reason, Catch::Contains("step " + std::to_string(i) + " ("));
  // The floating-point check agrees that this step fails.
  CHECK(pl::check_plan_fp(io::parse_plan(io::parse_json(w.text))).first_failure() == static_cast<int>(i));
  // Not run: nothing decided.
  const pp::WrittenPlan unchecked = pp::certify_written(spec, false);
  CHECK_FALSE(unchecked.checked);
  CHECK_FALSE(unchecked.certified());
  CHECK(unchecked.text == w.text);
}

TEST_CASE("pipeline: the paper's plan replaces a complete one only when that was not planned or not certified",
          "[pipeline]") {
  pl::Options complete;
  complete.criterion = kernel::Criterion::Complete;
  const pl::Options by_ics;
  const pp::PipelineOptions on;
  pp::WrittenPlan certified, refuted;
  certified.checked = refuted.checked = true;
  refuted.report.verdict = certify::Verdict::Refuted;
  refuted.reason = "the planned plan is refuted by the exact certifier at step 3";
  pl::PlanResult solved, degenerate, infeasible, invalid;
  solved.status = pl::Status::Solved;
  degenerate.status = pl::Status::Degenerate;
  degenerate.message = "step 2 is not caged";
  infeasible.status = pl::Status::Infeasible;
  invalid.status = pl::Status::InvalidInput;

  CHECK_FALSE(pp::fallback_reason(solved, certified, complete, on));
  CHECK(pp::fallback_reason(solved, refuted, complete, on) == refuted.reason);
  const auto d = pp::fallback_reason(degenerate, {}, complete, on);
  REQUIRE(d);
  CHECK_THAT(*d, Catch::Contains("not planned") && Catch::Contains("degenerate") && Catch::Contains("step 2"));
  CHECK(pp::fallback_reason(infeasible, {}, complete, on));
  CHECK_FALSE(pp::fallback_reason(invalid, {}, complete, on));  // bad input is not retried
  // The paper's criterion's own plans, and a pipeline told not to, never fall back.
  CHECK_FALSE(pp::fallback_reason(solved, refuted, by_ics, on));
  CHECK_FALSE(pp::fallback_reason(degenerate, {}, by_ics, on));
  pp::PipelineOptions off = on;
  off.fall_back = false;
  CHECK_FALSE(pp::fallback_reason(solved, refuted, complete, off));
  // Not certified because not checked: no verdict to act on.
  pp::PipelineOptions unchecked = on;
  unchecked.certify = false;
  CHECK_FALSE(pp::fallback_reason(solved, pp::WrittenPlan{}, complete, unchecked));
}

TEST_CASE("pipeline: bad input under the complete criterion is an error, not a fallback", "[pipeline]") {
  pl::Options complete;
  complete.criterion = kernel::Criterion::Complete;
  std::array<io::Number, 3> goal = demo_goal();
  goal[0] = io::Number{"nan", std::nan("")};
  const pp::CertifiedPlan c = pp::plan_certified(demo_scene(), goal, complete);
  CHECK(c.result.status == pl::Status::InvalidInput);
  CHECK_FALSE(c.fallback_from);
  CHECK_FALSE(c.written.checked);
}

TEST_CASE("regression: a closing move the paper's criterion accepted pinched the complete hole, and the paper's "
          "plan was written instead of the complete one",
          "[pipeline][complete]") {
  // scripts/user_scenes.py --random 12 --seed 9074 --criterion complete, random-2: a 7-gon at 1e6,
  // scale 1e3, r = 50, discs at home positions. A rotation cycle passed the ICS check (its closing
  // move caged 2.4 times as far as it goes), but the object's hole thins to 6e-12 of the diameter
  // at 0.99976 of that move and widens again to its end: the plan's own check (the complete walk
  // and its pinch sampling) refused step 29, the planner reported the complete plan degenerate,
  // and the paper's plan (39 moves) was written. Now a closing move of a cycle the ICS check
  // accepts is sampled for pinches too under the complete criterion; the exact certifier is the
  // oracle.
  const io::SceneSpec scene = io::load_scene(std::string(ICS_TEST_CASES) + "/heptagon-closing-move-pinches-hole.json");
  const std::array<io::Number, 3> goal{io::Number{"1605618.4849699745", 1605618.4849699745},
                                       io::Number{"2275528.7010387266", 2275528.7010387266},
                                       io::Number{"-2.7999009535727399", -2.7999009535727399}};
  pl::Options complete;
  complete.criterion = kernel::Criterion::Complete;
  const pp::CertifiedPlan c = pp::plan_certified(scene, goal, complete);
  REQUIRE(c.result.status == pl::Status::Solved);
  CHECK_FALSE(c.fallback_from);
  CHECK(c.result.criterion == kernel::Criterion::Complete);
  CHECK(c.written.certified());
  CHECK(c.result.captured);
  // Fewer moves than the paper's criterion's plan of the scene.
  const pl::PlanResult by_ics = pl::plan_scene(scene, goal, pl::Options{});
  REQUIRE(by_ics.status == pl::Status::Solved);
  CHECK(c.result.plan.steps.size() < by_ics.plan.steps.size());
}
