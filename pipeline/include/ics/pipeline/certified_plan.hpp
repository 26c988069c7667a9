// Planning as a user runs it: plan, write the plan's text, read it back and certify it exactly as
// written; under the complete criterion, the paper's plan where the complete one is not certified.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "ics/certify/certify.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/planner/manipulation.hpp"

namespace ics::pipeline {

/// A plan's file text and the exact verdict on that text (not on the planner's numbers).
struct WrittenPlan {
  std::string text;             ///< the plan file, as it is written (JSON and a newline)
  bool checked = false;         ///< the certifier ran
  certify::Report report;       ///< its report (when checked)
  double certify_seconds = 0.0;
  /// One line naming the first step that is not certified ("" when certified or not checked).
  std::string reason;
  bool certified() const { return checked && report.verdict == certify::Verdict::Certified; }
};

/// The plan's text, parsed back and certified when `run_certifier` (a plan the certifier refuses
/// as a whole, one that does not start caged, is `Refuted` with the refusal as its reason).
WrittenPlan certify_written(const io::PlanSpec& plan, bool run_certifier,
                            const std::function<void(std::size_t, std::size_t)>& progress = {});

/// What became of a complete-criterion plan that was replaced by the paper's.
struct Fallback {
  std::size_t moves = 0;  ///< the complete plan's moves (0: it was not planned)
  std::string reason;     ///< why it was replaced (the planner's failure, or the first uncertified step)
};

struct PipelineOptions {
  bool certify = true;  ///< certify the plan as written
  /// Under the complete criterion: where the complete plan is not planned (infeasible, degenerate)
  /// or not certified, plan with the paper's criterion and keep that plan if it certifies.
  bool fall_back = true;
  std::function<void(std::size_t, std::size_t)> certify_progress;  ///< per certified step
};

struct CertifiedPlan {
  planner::PlanResult result;  ///< the plan kept (the paper's criterion's after a fallback)
  WrittenPlan written;         ///< its text and verdict
  double plan_seconds = 0.0;   ///< planning time of every plan made (both after a fallback)
  std::optional<Fallback> fallback_from;  ///< set when the complete plan was replaced
};

/// Why the plan made with `options` is to be replaced by the paper's criterion's: under the
/// complete criterion (and `pipeline.fall_back`), a plan the planner found infeasible or
/// degenerate, or one certified and not `Certified`; nothing for bad input or any other case.
std::optional<std::string> fallback_reason(const planner::PlanResult& planned, const WrittenPlan& written,
                                           const planner::Options& options, const PipelineOptions& pipeline);

/// Plans `scene` to `goal` with `options`, writes and certifies the plan as written. Where the
/// planner does not solve the problem, `result.status` says so and nothing is certified (the
/// paper's plan replaces a complete one only when it is solved and certified).
CertifiedPlan plan_certified(const io::SceneSpec& scene, const std::array<io::Number, 3>& goal,
                             const planner::Options& options, const PipelineOptions& pipeline = {});

}  // namespace ics::pipeline
