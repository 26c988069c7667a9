// Full plans: capture (when the discs are at home positions), rotation, then translation.
#pragma once

#include <string>

#include "ics/planner/grasp.hpp"
#include "ics/planner/moves.hpp"

namespace ics::planner {

struct PlanResult {
  Status status = Status::InvalidInput;
  std::string message;
  Plan plan;
  bool captured = false;           ///< the plan starts with a capture
  CaptureReport capture;
  Grasp grasp;                     ///< the grasp used throughout
  double max_translation_step = 0.0;   ///< largest object translation of one cycle (any direction used)
  double max_rotation_step = 0.0;      ///< largest rotation of one cycle (radians)
  int translation_cycles = 0;
  int rotation_cycles = 0;
  Pose final_pose;                 ///< nominal pose after the last step
  /// Indices of the steps after which the object is immobilized (closing moves), for pictures.
  std::vector<int> immobilized_after;
};

/// Plans from scene to goal. When the scene's discs immobilize the object at its pose, the
/// plan starts caged; otherwise the discs are home positions and the plan starts with a
/// capture on scene.contact_edges (the LP grasp on those edges). Rotation comes first, then
/// translation, as in the paper. Every caged step is re-checked by the kernel before return.
PlanResult plan_manipulation(const Scene& scene, const Pose& goal, const Options& options);

/// The paper's experiment (section 5): unit equilateral triangle at (0, 0, 0), discs at home
/// positions 1.5 out along the contact normals of the midpoint grasp, radius r.
Scene paper_demo_scene(double r);
Pose paper_demo_goal();

}  // namespace ics::planner
