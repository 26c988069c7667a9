// The scene in floating point: polygon, disc radius, object pose, disc centres, contact edges.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ics::kernel {

using Vec2 = Eigen::Vector2d;

/// Object pose: world point = R(theta) p + (x, y).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

struct Scene {
  std::vector<Vec2> polygon;        ///< object frame, counter-clockwise, strictly convex
  double disc_radius = 0.0;         ///< r >= 0, the same for the three discs
  Pose object_pose;                 ///< the object's nominal pose
  std::array<Vec2, 3> discs;        ///< world centres of discs 0, 1, 2
  std::array<int, 3> contact_edges = {0, 1, 2};  ///< edge each disc works on
};

/// Default tolerance of the floating-point kernel, relative to the polygon's diameter:
/// discs overlapping the object by less than this are treated as touching it.
constexpr double kDefaultOverlapTolerance = 1e-9;

/// A failed check: the field it concerns and a one-line message.
struct ValidationError {
  std::string field;
  std::string message;
  std::string to_string() const { return field + ": " + message; }
};

/// Checks the polygon alone: at least 3 vertices, finite, no repeated vertices, no collinear
/// consecutive vertices, counter-clockwise and strictly convex.
std::optional<ValidationError> validate_polygon(const std::vector<Vec2>& polygon);

/// Checks the whole scene: the polygon, the radius, the contact edges (in range, distinct),
/// finiteness of every number, and that no disc overlaps the object at its pose by more than
/// relative_tolerance times the polygon's diameter.
std::optional<ValidationError> validate_scene(const Scene& scene,
                                              double relative_tolerance = kDefaultOverlapTolerance);

/// The overlap part of validate_scene: the first disc overlapping the object at its pose by more
/// than relative_tolerance times the diameter (field "discs[i]", the depth in the scene's units).
std::optional<ValidationError> disc_overlap(const Scene& scene, double relative_tolerance = kDefaultOverlapTolerance);

/// Largest distance between two vertices.
double diameter(const std::vector<Vec2>& polygon);

/// Signed distance from an object-frame point to the polygon boundary (negative inside).
double signed_distance(const std::vector<Vec2>& polygon, const Vec2& p);

/// Smallest distance from the world segment [a, b] to the polygon placed at pose (0 when the
/// segment meets or enters it).
double segment_polygon_distance(const std::vector<Vec2>& polygon, const Pose& pose, const Vec2& a, const Vec2& b);

/// Signed clearance of the world segment [a, b] from the polygon at pose: the distance when the
/// segment stays outside, minus the deepest penetration (the largest distance from the boundary
/// of a point of the segment inside the polygon) when it enters. A disc of radius r moving along
/// the segment collides with the object iff the clearance is < r. Writes where along the
/// segment (s in [0, 1]) the clearance is attained, when given.
double segment_polygon_clearance(const std::vector<Vec2>& polygon, const Pose& pose, const Vec2& a, const Vec2& b,
                                 double* at_s = nullptr);

/// World point of an object-frame point at a pose, and the inverse.
Vec2 to_world(const Pose& pose, const Vec2& p);
Vec2 to_object(const Pose& pose, const Vec2& q);
/// Rotation of a vector by theta.
Vec2 rotate(double theta, const Vec2& v);

/// Unit inward normal of edge e of a counter-clockwise polygon.
Vec2 inward_normal(const std::vector<Vec2>& polygon, int e);

/// World disc centre touching edge e at fraction f along it (from vertex e), at distance
/// r outside the edge, for the object at pose.
Vec2 disc_centre_on_edge(const std::vector<Vec2>& polygon, int e, double f, double r, const Pose& pose);

/// The paper's grasp (section 5): equilateral triangle with unit edges, vertices (0,0), (1,0),
/// (1/2, sqrt(3)/2), object at pose (0,0,0), disc i on edge i at its midpoint, radius r.
Scene paper_triangle_scene(double r = 0.0);

}  // namespace ics::kernel
