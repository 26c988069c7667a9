// Grasp selection (paper section 4): edge triples, immobilizing contacts by linear programming.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ics/planner/types.hpp"

namespace ics::planner {

/// An immobilizing three-edge grasp: the contact normals meet at `centre` (object frame).
struct Grasp {
  std::array<int, 3> edges{};
  std::array<double, 3> at{};  ///< contact fraction along each edge from its first vertex
  Vec2 centre = Vec2::Zero();  ///< where the three contact normals meet
  double end_margin = 0.0;     ///< the LP objective: smallest distance of a contact from an edge end
  /// Planning criterion: object translation of one cycle along each contact's inward normal
  /// (the smallest is the rank), filled by rank_grasps.
  std::array<double, 3> translation_step{};
  double rank_value = 0.0;
};

struct GraspResult {
  Status status = Status::InvalidInput;
  std::string message;
  std::vector<Grasp> grasps;  ///< best first
};

/// The immobilizing grasp on these three edges whose contacts are furthest from the edge ends
/// (an LP in the concurrency point and the margin). Infeasible when the normals do not
/// positively span or no point's feet all lie inside the edges.
GraspResult grasp_on_edges(const std::vector<Vec2>& polygon, const std::array<int, 3>& edges);

/// select_grasps examines every edge triple: polygons with more vertices are refused.
constexpr int kMaxGraspVertices = 150;

/// All edge triples whose normals positively span, each with its LP grasp, ranked by the
/// smallest per-cycle translation over the three inward-normal directions (grasps with the
/// best end margin are ranked; at most `top` are returned). Infeasible lists why.
GraspResult select_grasps(const std::vector<Vec2>& polygon, double disc_radius, int top, const Options& options);

/// The scene with the discs placed on the grasp (radius r outside the edges) at the pose.
Scene place_grasp(const std::vector<Vec2>& polygon, double r, const Pose& pose, const Grasp& grasp);

}  // namespace ics::planner
