// The plan viewer: one self-contained HTML file (no network, no external scripts) for any plan.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ics/certify/certify.hpp"
#include "ics/io/plan_io.hpp"

namespace ics::view {

/// What the viewer shows of a certification: the plan's verdict and, per step, its verdict,
/// smallest margin and deciding stage (from certify::Report, or read from `ics certify --json`).
struct VerdictInfo {
  std::string source;   ///< where it comes from ("ics certify (interval filter, then exact)", a file name)
  std::string verdict;  ///< "certified", "critical", "undecided", "refuted"
  std::string start;    ///< the start's verdict
  struct Step {
    std::string verdict;
    double min_margin = 0;  ///< NaN when unknown
    std::string decided_by;
  };
  std::vector<Step> steps;
};
VerdictInfo verdict_info(const certify::Report& report);
/// Reads the JSON that `ics certify --json` prints; throws io::InputError naming the field when it
/// is not such a report or does not have one entry per step of the plan.
VerdictInfo verdict_info_from_json(const std::string& json_text, size_t plan_steps, const std::string& source);

/// The viewer page for a plan (the object at each step from the recorded poses; the discs from
/// the moves), with the verdicts when given.
std::string plan_viewer_html(const io::PlanSpec& plan, const std::optional<VerdictInfo>& verdicts,
                             const std::string& title);

}  // namespace ics::view
