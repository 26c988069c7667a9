// Plan files (normative format "ics-plan/1" of issue 3): steps of straight single-disc moves.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ics/io/scene_io.hpp"

namespace ics::io {

struct StepSpec {
  int disc = 0;
  Point to;
  std::string label;
  std::optional<std::array<Number, 3>> object_pose;
  bool approach = false;
};

struct PlanSpec {
  std::string format = "ics-plan/1";
  /// The caging criterion the plan was made for ("ics", "complete"; empty: not named, the
  /// paper's). The certifier checks this one unless told otherwise.
  std::string criterion;
  SceneSpec scene;  ///< the state before step 0
  std::vector<StepSpec> steps;
};

/// Parses a plan; errors name the field ("steps[3].to[1]: ..."). Checks: known format, disc
/// index in range, approach steps only at the start.
PlanSpec parse_plan(const JsonValue& v);
PlanSpec load_plan(const std::string& path);

/// JSON text of a plan (numbers keep their text).
std::string plan_to_json(const PlanSpec& plan, int indent = 1);

}  // namespace ics::io
