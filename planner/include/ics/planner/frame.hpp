// The planning frame attached to the object: exact world text <-> local doubles (issue 9).
#pragma once

#include <array>
#include <string>

#include "ics/io/scene_io.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::planner {

using kernel::Pose;
using kernel::Vec2;

/// The planner works in a frame attached to the object: world = origin + scale * local, with
/// the origin an exact decimal near the object's centroid and the scale the power of two nearest
/// its diameter (so that scaling is exact in binary). The polygon is re-centred in its own frame
/// on an exact decimal point `centre` near its area centroid, so the kernel sees numbers of
/// size ~1 wherever the scene sits and whatever its scale.
///
/// Every world number the planner writes is the exact sum of the origin's text and the 17-digit
/// decimal of a double offset (scale * local), so a position 1e6 from the world origin keeps
/// the resolution of the offset. Input numbers are converted exactly (rational arithmetic)
/// before the one rounding to double.
class PlanFrame {
 public:
  /// The frame of a scene as written. Throws io::InputError on a degenerate polygon.
  static PlanFrame of_scene(const io::SceneSpec& spec);

  /// The scene in local coordinates: polygon relative to `centre` divided by the scale, the
  /// object pose of that centre, the radius divided by the scale, and the discs (explicit
  /// ones converted exactly; a grasp's placed on the local polygon, touching).
  kernel::Scene local_scene(const io::SceneSpec& spec) const;

  Vec2 to_local(const io::Point& world) const;
  io::Point to_world(const Vec2& local) const;
  /// The local image of what to_world writes (the written value rounded back to double). With
  /// an exact origin and a power-of-two scale this is `local` itself: the written number is
  /// origin + the 17-digit decimal of scale * local, which rounds back to scale * local. So the
  /// planner's doubles are the written values up to half an ulp of the offset (~1e-16 of the
  /// object's size), far inside the closing slack (1e-9); the tests check this identity.
  Vec2 snap(const Vec2& local) const { return to_local(to_world(local)); }

  /// Poses: a world pose is that of the object's own frame; a local pose is that of `centre`.
  Pose pose_to_local(const std::array<io::Number, 3>& world) const;
  std::array<io::Number, 3> pose_to_world(const Pose& local) const;

  /// A local scene in the scene's units: lengths times the scale, not moved (a power of two:
  /// the same numbers up to their exponents, so the same decisions); for messages with lengths.
  kernel::Scene in_scene_units(const kernel::Scene& local) const;

  double scale() const { return scale_; }
  const io::Point& origin() const { return origin_; }
  const io::Point& centre() const { return centre_; }

 private:
  io::Point origin_;  ///< world, exact decimal text
  io::Point centre_;  ///< object frame, exact decimal text
  double scale_ = 1.0;
};

/// The scene in its frame, validated by the kernel: the one path (and vocabulary) by which every
/// floating-point command checks a scene. Throws io::InputError naming the field.
kernel::Scene checked_local_scene(const io::SceneSpec& spec, const PlanFrame& frame, double relative_tolerance);

/// Exact decimal text of a + b for two number texts (decimals or rationals); a rational "p/q"
/// when the sum is not a finite decimal. For plan writers and tests.
std::string exact_sum_text(const std::string& a, const std::string& b);

}  // namespace ics::planner
