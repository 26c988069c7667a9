// The floating-point check of a plan (kernel, with its tolerance): what `ics certify --fp` and the
// planner's own re-check decide, step by step, to compare with the exact certifier.
#pragma once

#include <vector>

#include "ics/io/plan_io.hpp"
#include "ics/planner/types.hpp"

namespace ics::planner {

struct FpStepCheck {
  bool caged = true;     ///< approach: clear of the object; other steps: caged all the way
  double length = 0.0;   ///< the move's length
  double allowed = 0.0;  ///< caged steps: MaxICS along the move (0 when undefined)
};

struct FpPlanCheck {
  bool start_caged = true;  ///< the configuration the caged steps start from is an ICS region
  std::vector<FpStepCheck> steps;
  /// The first step that is not caged, or -1.
  int first_failure() const;
  bool caged() const { return start_caged && first_failure() < 0; }
};

/// Every step in floating point: approach steps by the signed clearance against the object at its
/// nominal pose (a collision when it is at most r), caged steps by MaxICS from the configuration
/// they start in, at the recorded orientation when it is on the feasible arc, else the arc's
/// centre. `absolute_tolerance` is the kernel's overlap tolerance (a length).
/// With the complete criterion: the object's reachable orientations carried from step to step
/// (from its hole at the start pose of the first caged step); a step that fails restarts the
/// chain from the hole at the next recorded pose. `allowed` is how far the walk went.
FpPlanCheck check_plan_fp(const Plan& plan, double absolute_tolerance,
                          kernel::Criterion criterion = kernel::Criterion::Ics);
/// The same for a plan file, in its world doubles, with the tolerance relative to the diameter
/// (the criterion the file names, `ics` when it names none).
FpPlanCheck check_plan_fp(const io::PlanSpec& plan, double relative_tolerance = kernel::kDefaultOverlapTolerance);

}  // namespace ics::planner
