// The exact frame of a scene: the polygon and radius as exact numbers and its three contacts.
#pragma once

#include <array>
#include <vector>

#include "exact_algebra.hpp"
#include "ics/io/scene_io.hpp"

namespace ics::certify::exact {

using QPoint = std::array<Q, 2>;

/// The contacts' numbers (CageNumbers) with the polygon they come from.
struct Frame : CageNumbers<Ex> {
  std::vector<QPoint> vertices;  ///< the polygon as exact rationals (object frame)
  Q radius;
  std::vector<P2> polygon;
  Ex r;
  std::array<int, 3> edges{};
};

/// Builds the frame from the exact text; throws io::InputError (naming the field) when the
/// polygon is not strictly convex and counter-clockwise, edges are bad, or the normals do not
/// positively span (exactly). contacts = false: the polygon and radius only (the complete
/// criterion does not use the contact edges).
Frame make_frame(const io::SceneSpec& scene, bool contacts = true);
P2 expr(const QPoint& p);
std::array<P2, 3> expr(const std::array<QPoint, 3>& q);
/// The explicit disc centres as rationals (InputError for a `grasp` scene).
std::array<QPoint, 3> disc_centres(const io::SceneSpec& scene);
/// The disc centres as rationals: explicit ones, or a `grasp` scene's when r = 0 at pose angle 0
/// (InputError otherwise, saying which irrational number stands in the way).
std::array<QPoint, 3> disc_centres_rational(const Frame& f, const io::SceneSpec& scene);
/// The disc centres as exact numbers: explicit ones, or a `grasp` scene's at pose angle 0
/// (InputError otherwise: cos and sin of the angle are not exact numbers here).
std::array<P2, 3> disc_centres_exact(const Frame& f, const io::SceneSpec& scene);

}  // namespace ics::certify::exact
