// Escape witnesses: an explicit collision-free path of object poses out of a configuration that is not caged.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "ics/kernel/complete.hpp"

namespace ics::kernel {

enum class EscapeStatus {
  Found,         ///< path is set: it starts at the object's pose and ends three diameters away
  Caged,         ///< the complete test says caged: no escape exists
  NotFound,      ///< not caged, but no path passed the check at the resolutions tried
  InvalidInput,  ///< the scene fails validation
  Collides,      ///< a disc overlaps the object at its pose
};
const char* to_string(EscapeStatus s);

struct EscapeOptions {
  CompleteOptions cage;
  /// The path ends with the object's vertex mean at least this many diameters from where it starts.
  double distance = 3.0;
  /// Relative to the diameter: every pose of the path keeps at least this clearance from every
  /// disc (a strictly free path; the start itself may be in contact).
  double min_clearance = 1e-9;
};

struct EscapePath {
  EscapeStatus status = EscapeStatus::InvalidInput;
  std::string message;
  EscapeReason reason = EscapeReason::None;  ///< from the complete test
  CompleteCage cage;                          ///< the complete test of the configuration
  /// Scene poses; the object moves linearly in (x, y, theta) between consecutive ones.
  std::vector<Pose> path;
  double clearance = 0.0;  ///< smallest clearance along the path after its first segment (which may leave a contact)
  double length = 0.0;     ///< travel of the vertex mean along the path
};

/// The smallest clearance (distance minus r, negative when a disc overlaps) of the object moving
/// linearly from pose a to pose b: stepping by the clearance over the largest speed of a point
/// of the object, so a collision between steps is not missed; stops early below `stop_below`.
/// -infinity when the segment could not be checked to its end (two million steps: a long slide
/// at a clearance near zero).
double segment_clearance(const Scene& scene, const Pose& a, const Pose& b, double stop_below = -INFINITY);

/// An escape path: through the hole to an opening end of the object's orientation interval,
/// then out between the separated pair, or straight out at the object's orientation when there
/// is no hole around it; every segment checked by segment_clearance (a grid search in the slice
/// is the fallback of the last leg).
EscapePath escape_path(const Scene& scene, const EscapeOptions& options = {});

/// Where a path found on one scene (the object's pose that of its vertex mean c, in a frame near
/// the object: the decisions are made there) is written for another frame, fixed to the object
/// `lever` from c (the scene's own object frame, 5e5 away, say) and scaled.
struct PathFrame {
  double scale = 1.0;                      ///< target lengths per length of the path's scene
  double lever = 0.0;                      ///< |c| in the target frame, in its units
  std::function<Pose(const Pose&)> to_target;  ///< a pose of the path's scene in the target frame
};

/// The path `found` (escape_path of `scene`) in the target frame, starting at `first` (the
/// target's own pose of the object). Poses linear in the target frame turn c on an arc of radius
/// `lever`: a turn by dtheta bends its motion by lever (1 - cos(dtheta / 2)) from the path's. Each
/// turning segment is cut into pieces bending by at most half its clearance (at most `max_pieces`:
/// past that the status becomes NotFound, saying why); clearance and length in target units.
EscapePath in_frame(const Scene& scene, EscapePath found, const Pose& first, const PathFrame& frame,
                    int max_pieces = 20000);

}  // namespace ics::kernel
