// Pictures of plans: immobilized configurations (paper Fig. 8), cycle stages (Fig. 9), animation.
#pragma once

#include <string>
#include <vector>

#include "ics/planner/manipulation.hpp"

namespace ics::figures {

/// All immobilized configurations of the plan overlaid in one frame (Fig. 8).
std::string plan_snapshots_svg(const planner::PlanResult& result, const std::string& caption);
/// The same for a plan file: the configurations after its closing moves (labels with "close" or
/// "push"; every caged step when the labels say nothing), for `ics show PLAN`.
std::string plan_picture(const io::PlanSpec& plan, const std::string& caption);
/// Panels of the configurations after steps [first, last] (Fig. 9), with the moving disc's path.
std::string plan_stages_svg(const planner::Plan& plan, int first, int last, const std::string& caption);

}  // namespace ics::figures
