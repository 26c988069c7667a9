// Plain data of the planner: statuses, options, steps and plans (they serialise to ics-plan/1).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ics/io/plan_io.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::planner {

using kernel::Pose;
using kernel::Scene;
using kernel::Vec2;

/// Every outcome of a planning call.
enum class Status {
  Solved,
  Infeasible,    ///< no plan of this kind exists for the input (the message says why)
  InvalidInput,  ///< the input is malformed or violates a precondition
  Degenerate,    ///< the computation met a degenerate configuration it cannot resolve
};
const char* to_string(Status s);

/// Which translation / rotation step computation to use.
enum class Method {
  Paper,   ///< section 4.2/4.3 via the re-immobilizing configuration q' (with MATH.md's fixes)
  Direct,  ///< checks each disc motion directly against the ICS criterion (no q' needed)
};
const char* to_string(Method m);

struct Options {
  Method method = Method::Direct;
  /// Which criterion keeps every move caged: the paper's (ICS) or the complete one. Complete:
  /// the direct method, each cycle checked with the ICS criterion first (it is sufficient) and
  /// with the complete motion walk, carrying the reachable orientations from move to move, when
  /// the ICS check fails.
  kernel::Criterion criterion = kernel::Criterion::Ics;
  /// Complete criterion: jam bands shallower than this (relative to the diameter) count as open,
  /// so that no planned cage rests on one (the exact certificates resolve about 1e-9; a cage
  /// whose end is a jam 1e-9 deep is one they cannot prove).
  double complete_jam_depth = 1e-6;
  /// Complete criterion: the survey of translation cycles runs on this many threads (0: one per
  /// core of the machine).
  int threads = 0;
  /// Closing moves stop this far (relative to the polygon's diameter) short of immobilization.
  double slack = 1e-9;
  /// Kernel overlap tolerance (relative to the diameter).
  double overlap_tolerance = kernel::kDefaultOverlapTolerance;
  /// Bisections stop at this relative width.
  double bisection_tolerance = 1e-10;
  /// Every planned motion is shortened by this relative amount below its computed maximum.
  double safety = 1e-6;
  /// Capture opens the grasp to this fraction of MaxICS (1 would be a critical cage).
  double capture_fraction = 0.98;
  /// Capture approaches keep this far (relative to the diameter) from the object at its nominal
  /// pose, going around it where the straight line would come closer.
  double approach_clearance = 0.05;
  /// Direct method: outward releases tried for four-move cycles (relative to the diameter).
  std::vector<double> release_fractions{0.05, 0.15, 0.3};
  /// Direct method: bisection steps for the largest cycle (2^-n resolution relative to it).
  int cycle_bisections = 10;
  /// A plan may have at most this many moves; planning stops cleanly past it.
  int max_moves = 20000;
  /// Called now and then with a one-line progress message (long plans); may be empty.
  std::function<void(const std::string&)> progress;
};

/// One straight move of one disc.
struct Step {
  int disc = 0;
  Vec2 to = Vec2::Zero();
  std::string label;
  Pose object_pose;  ///< expected nominal pose after the step
  bool approach = false;
};

struct Plan {
  Scene start;  ///< the state before step 0
  std::vector<Step> steps;
  /// Disc centres after all steps.
  std::array<Vec2, 3> final_discs() const;
};

/// The plan in the normative file format (numbers with 17 significant digits).
io::PlanSpec to_plan_spec(const Plan& plan);

}  // namespace ics::planner
