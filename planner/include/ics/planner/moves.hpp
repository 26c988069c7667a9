// Elementary planned motions: a caged single-disc move, the translation cycle (paper 4.2), the
// rotation cycle (4.3), the correction of contacts along the edges, and capture (4.1).
#pragma once

#include <array>
#include <string>

#include "ics/kernel/max_ics.hpp"
#include "ics/planner/types.hpp"

namespace ics::planner {

/// Whether moving disc k straight from discs[k] to `to` keeps the object caged the whole way,
/// decided by the kernel's MaxICS from the current configuration. A closing move may end
/// anywhere before the object is immobilized.
struct MoveCheck {
  bool caged = false;
  double length = 0.0;
  double allowed = 0.0;  ///< MaxICS along the move's direction (0 when undefined)
  kernel::MaxIcsStatus status = kernel::MaxIcsStatus::InvalidInput;
  kernel::CageEvent event;
};
MoveCheck check_move(const kernel::CageFrame& frame, const std::array<Vec2, 3>& discs, double object_theta, int k,
                     const Vec2& to, double tolerance);

/// One translation cycle along unit world direction `dir`: leaders[0] then leaders[1] move by
/// step * dir (releasing), then the pusher closes by the same (minus the slack).
struct TranslationCycle {
  Status status = Status::InvalidInput;
  std::string message;
  Vec2 dir = Vec2::Zero();
  int pusher = 0;
  std::array<int, 2> leaders{1, 2};
  double step = 0.0;         ///< largest safe object translation per cycle
  double upper_bound = 0.0;  ///< min(MaxICS(q, leader0, v), MaxICS(q, pusher, -v)), paper lines 2-6
};
/// The largest cycle from the scene's configuration (immobilizing or a hair loose), by
/// bisection with the chosen method. Both leader orders are tried.
TranslationCycle max_translation_step(const Scene& scene, const Vec2& dir, const Options& options);

/// One rotation cycle: `mover` travels delta along dir (releasing), then `closer` travels
/// against dir until the object is immobilized again (gamma, minus the slack).
struct RotationCycle {
  Status status = Status::InvalidInput;
  std::string message;
  Vec2 dir = Vec2::Zero();
  int mover = 1;
  int closer = 2;
  double delta = 0.0;
  double gamma = 0.0;   ///< closing distance of `closer` (> 0, along -dir)
  double angle = 0.0;   ///< signed rotation of the object (radians)
  Pose after;           ///< immobilized pose after the cycle (ImConfig, exact closing)
};
/// The largest rotation cycle turning the object in the sense of `sense` (+1 counter-clockwise,
/// -1 clockwise) over the directions dir = inward contact normals and ordered disc pairs.
RotationCycle max_rotation_step(const Scene& scene, double sense, const Options& options);
/// The same cycle shortened (bisection on delta) to rotate by exactly `angle` (|angle| <=
/// |max.angle|, same sign).
RotationCycle rotation_for_angle(const Scene& scene, const RotationCycle& max, double angle, const Options& options);

/// Appends the moves of a cycle to the plan and updates `state` (discs and nominal pose).
void append_translation_cycle(Plan& plan, Scene& state, const TranslationCycle& cycle, double step, const Options& options);
void append_rotation_cycle(Plan& plan, Scene& state, const RotationCycle& cycle, const Options& options);

/// Moves the discs back to the grasp's contact fractions along their edges at the current
/// pose (Fig. 7), each move as long as the cage allows, repeating until all are there.
/// Returns Solved, or Infeasible when the discs cannot get there.
Status append_corrections(Plan& plan, Scene& state, const std::array<double, 3>& at, const Options& options,
                          std::string* message);

/// Capture from home positions (state.discs): approach the open configuration of the grasp
/// `at` on state.contact_edges, then close one disc. Reports the capture's tolerance.
struct CaptureReport {
  Status status = Status::InvalidInput;
  std::string message;
  int closing_disc = 0;
  Vec2 dir = Vec2::Zero();     ///< the closing disc opens along dir (its outward normal)
  double max_ics = 0.0;        ///< MaxICS of the closing disc from the grasp
  double opening = 0.0;        ///< capture_fraction * max_ics
  double theta_lo = 0.0, theta_hi = 0.0;  ///< orientations from which the capture succeeds
  std::array<Vec2, 3> positions;          ///< slice triangle at the nominal orientation
  double position_margin = 0.0;           ///< the nominal position may be off this much in any direction
};
CaptureReport append_capture(Plan& plan, Scene& state, const std::array<double, 3>& at, const Options& options);

/// Absolute slack and tolerance for a scene (options are relative to the polygon's diameter).
double absolute_slack(const Scene& scene, const Options& options);
double absolute_tolerance(const Scene& scene, const Options& options);

}  // namespace ics::planner
