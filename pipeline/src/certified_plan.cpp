// Planning as a user runs it: the plan written, read back, certified as written; the fallback.
#include "ics/pipeline/certified_plan.hpp"

#include <chrono>
#include <utility>

#include "ics/io/error.hpp"
#include "ics/io/json.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"

namespace ics::pipeline {
namespace pl = ics::planner;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Where a report first fails, for a one-line reason.
std::string first_failure(const certify::Report& r, const io::PlanSpec& written) {
  std::string where = "the start";
  for (const auto& st : r.steps)
    if (st.verdict != certify::Verdict::Certified) {
      where = "step " + std::to_string(st.index) + " (" + written.steps[st.index].label + ")";
      if (st.witness) where += ": " + st.witness->kind;
      break;
    }
  if (r.start != certify::Verdict::Certified && (!r.first_failure || !certify::caged(r.start)))
    where = "the start of the caged steps" + std::string(r.start_witness ? ": " + r.start_witness->kind : "");
  return std::string("the planned plan is ") + certify::to_string(r.verdict) + " by the exact certifier at " + where;
}

pl::PlanResult timed_plan(const io::SceneSpec& s, const std::array<io::Number, 3>& goal, const pl::Options& o,
                          double& seconds) {  // adds the time taken to `seconds`
  const auto t0 = std::chrono::steady_clock::now();
  pl::PlanResult r = pl::plan_scene(s, goal, o);
  seconds += seconds_since(t0);
  return r;
}
}  // namespace

WrittenPlan certify_written(const io::PlanSpec& plan, bool run_certifier,
                            const std::function<void(std::size_t, std::size_t)>& progress) {
  WrittenPlan w;
  w.text = io::plan_to_json(plan) + "\n";
  if (!run_certifier) return w;
  w.checked = true;
  const io::PlanSpec written = io::parse_plan(io::parse_json(w.text));
  const auto t0 = std::chrono::steady_clock::now();
  try {
    certify::CertifyOptions co;
    co.progress = progress;
    w.report = certify::certify_plan(written, co);
  } catch (const io::InputError& e) {
    // The certifier refuses the plan as a whole (it does not start caged): not certified.
    w.report.verdict = certify::Verdict::Refuted;
    w.reason = std::string("the planned plan is refused by the exact certifier: ") + e.what();
    w.certify_seconds = seconds_since(t0);
    return w;
  }
  w.certify_seconds = seconds_since(t0);
  if (w.report.verdict != certify::Verdict::Certified) w.reason = first_failure(w.report, written);
  return w;
}

std::optional<std::string> fallback_reason(const pl::PlanResult& planned, const WrittenPlan& written,
                                           const pl::Options& options, const PipelineOptions& pipeline) {
  if (!pipeline.fall_back || options.criterion != kernel::Criterion::Complete) return std::nullopt;
  switch (planned.status) {
    case pl::Status::Solved:
      if (pipeline.certify && written.checked && !written.certified()) return written.reason;
      return std::nullopt;
    case pl::Status::Infeasible:
    case pl::Status::Degenerate:
      return std::string("the complete plan was not planned: ") + pl::to_string(planned.status) + ": " + planned.message;
    case pl::Status::InvalidInput:
      return std::nullopt;  // bad input is not retried
  }
  return std::nullopt;
}

CertifiedPlan plan_certified(const io::SceneSpec& scene, const std::array<io::Number, 3>& goal,
                             const pl::Options& options, const PipelineOptions& pipeline) {
  CertifiedPlan out;
  out.result = timed_plan(scene, goal, options, out.plan_seconds);
  if (out.result.status == pl::Status::Solved)
    out.written = certify_written(pl::to_plan_spec(out.result, scene), pipeline.certify, pipeline.certify_progress);
  // A complete plan the planner could not make (a move it cannot decide) or the exact certifier
  // cannot certify (its box certificates resolve about 1e-9 and do not follow every change of a
  // cage's shape): the paper's criterion's plan, which certifies exactly and cages the object
  // under the complete criterion too.
  std::optional<std::string> reason = fallback_reason(out.result, out.written, options, pipeline);
  // An infeasible goal given where the object's frame is far from its polygon: the hint that says
  // so (here, not in the CLI, so that every caller gets it: `ics.plan` did not).
  auto hinted = [&]() -> CertifiedPlan {
    if (out.result.status == pl::Status::Infeasible)
      out.result.message += pl::far_frame_hint(io::to_kernel(scene), kernel::Pose{goal[0].value, goal[1].value, goal[2].value});
    return std::move(out);
  };
  if (!reason) return hinted();
  pl::Options by_ics = options;
  by_ics.criterion = kernel::Criterion::Ics;
  pl::PlanResult ri = timed_plan(scene, goal, by_ics, out.plan_seconds);
  if (ri.status != pl::Status::Solved) return hinted();
  WrittenPlan wi = certify_written(pl::to_plan_spec(ri, scene), pipeline.certify, pipeline.certify_progress);
  if (pipeline.certify && !wi.certified()) return hinted();
  Fallback f;
  f.moves = out.result.status == pl::Status::Solved ? out.result.plan.steps.size() : 0;
  f.reason = std::move(*reason);
  out.fallback_from = std::move(f);
  out.result = std::move(ri);
  out.written = std::move(wi);
  return out;
}

}  // namespace ics::pipeline
