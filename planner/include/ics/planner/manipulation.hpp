// Full plans: capture (when the discs are at home positions), rotation, then translation.
#pragma once

#include <optional>
#include <string>

#include "ics/planner/frame.hpp"
#include "ics/planner/grasp.hpp"
#include "ics/planner/moves.hpp"

namespace ics::planner {

struct PlanResult {
  Status status = Status::InvalidInput;
  std::string message;
  Plan plan;
  kernel::Criterion criterion = kernel::Criterion::Ics;  ///< the criterion every move was checked with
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
  /// Direct method: a lower bound on the moves of any plan made of the cycles this planner uses
  /// (capture moves, plus three moves per cycle, each cycle rotating at most the largest rotation
  /// per cycle about the centroid or translating at most the largest translation per cycle over
  /// 12 directions); 0 when not computed. 64 bits: a goal 1e6 diameters away needs billions of
  /// moves (an int wrapped round: 4.3e9 moves were reported as 59 641 322, and as a negative
  /// number that passed the --max-moves check, after which the planner ran to its limit).
  long long lower_bound_moves = 0;
  double lower_bound_translation = 0.0;  ///< the largest translation per cycle found (that bound)
  double lower_bound_rotation = 0.0;     ///< the largest rotation per cycle found (radians)
  /// The object's nominal path: the centroid's travel over the immobilized poses (scene units),
  /// and the straight distance from its start (after capture) to the goal.
  double path_length = 0.0;
  double straight_distance = 0.0;
  /// The largest distance of the centroid from the straight segment from start to goal.
  double path_deviation = 0.0;
  /// Set by plan_scene: the frame the plan was made in (its numbers are local to it).
  std::optional<PlanFrame> frame;
};

/// Plans from scene to goal. When the scene's discs immobilize the object at its pose, the
/// plan starts caged; otherwise the discs are home positions and the plan starts with a
/// capture on scene.contact_edges (the LP grasp on those edges). The paper's method rotates
/// first, then translates along the contact normals; the direct method rotates to the
/// orientation where translating needs the fewest cycles, translates in at most two straight legs
/// and rotates to the goal (rigid-motion cycles). Every caged step is re-checked by the kernel, and
/// every recorded pose is inside its cage, before return. The scene's numbers are taken as they
/// are: plan_scene is the entry point for scenes as written.
PlanResult plan_manipulation(const Scene& scene, const Pose& goal, const Options& options);

/// Plans from a scene as written (exact text) to a world goal pose of the object's frame, in the
/// object's own frame (PlanFrame): the same plan, up to rounding, wherever the scene sits and
/// whatever its scale. A `grasp` scene starts from its contacts placed the slack outside the
/// object (so that, exactly, the discs do not penetrate it). Throws io::InputError on bad numbers.
PlanResult plan_scene(const io::SceneSpec& scene, const std::array<io::Number, 3>& goal, Options options);

/// For an infeasible goal: where the object's frame lies far from its polygon (a polygon written at
/// 1e6 with the pose 0), a goal pose turns the polygon about that distant origin; the hint says so,
/// with the goal that turns it in place (its vertex mean kept). Empty when the frame is near or the
/// goal does not move the polygon far. `scene` as written (the world), `goal` the pose asked for.
std::string far_frame_hint(const Scene& scene, const Pose& goal);

/// The plan file of a plan_scene result: the scene as written (a `grasp` scene gets the disc
/// centres the plan starts from), every planned coordinate the frame's origin plus an offset.
io::PlanSpec to_plan_spec(const PlanResult& result, const io::SceneSpec& scene);

/// The paper's experiment (section 5): unit equilateral triangle at (0, 0, 0), discs at home
/// positions 1.5 out along the contact normals of the midpoint grasp, radius r.
Scene paper_demo_scene(double r);
Pose paper_demo_goal();

}  // namespace ics::planner
