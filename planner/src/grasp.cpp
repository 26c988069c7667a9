// Grasp selection: positively spanning edge triples, the LP for the concurrency point, ranking.
#include "ics/planner/grasp.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ics/kernel/cage.hpp"
#include "ics/planner/moves.hpp"

namespace ics::planner {
namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

GraspResult grasp_on_edges(const std::vector<Vec2>& poly, const std::array<int, 3>& edges) {
  GraspResult res;
  const int n = static_cast<int>(poly.size());
  std::array<Vec2, 3> a, tau, nrm;
  std::array<double, 3> len;
  for (int i = 0; i < 3; ++i) {
    if (edges[i] < 0 || edges[i] >= n) {
      res.message = "edge " + std::to_string(edges[i]) + " out of range";
      return res;
    }
    a[i] = poly[edges[i]];
    const Vec2 d = poly[(edges[i] + 1) % n] - a[i];
    len[i] = d.norm();
    tau[i] = d / len[i];
    nrm[i] = Vec2(-tau[i].y(), tau[i].x());
  }
  const double w0 = cross(nrm[1], nrm[2]), w1 = cross(nrm[2], nrm[0]), w2 = cross(nrm[0], nrm[1]);
  if (!((w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0))) {
    res.status = Status::Infeasible;
    res.message = "the inward normals of edges " + std::to_string(edges[0]) + ", " + std::to_string(edges[1]) + ", " +
                  std::to_string(edges[2]) + " do not positively span the plane";
    return res;
  }
  // LP: maximise s subject to s <= (X - a_i) . tau_i <= len_i - s, variables (X, s).
  // Six constraints in three unknowns: the optimum is at a vertex; enumerate the 20 triples.
  std::array<Eigen::Vector3d, 6> A;
  std::array<double, 6> b;
  for (int i = 0; i < 3; ++i) {
    // -(X . tau) + s <= -(a . tau)
    A[2 * i] = Eigen::Vector3d(-tau[i].x(), -tau[i].y(), 1.0);
    b[2 * i] = -a[i].dot(tau[i]);
    // (X . tau) + s <= len + a . tau
    A[2 * i + 1] = Eigen::Vector3d(tau[i].x(), tau[i].y(), 1.0);
    b[2 * i + 1] = len[i] + a[i].dot(tau[i]);
  }
  double best = -INFINITY;
  Eigen::Vector3d best_x;
  for (int p = 0; p < 6; ++p)
    for (int q = p + 1; q < 6; ++q)
      for (int r = q + 1; r < 6; ++r) {
        Eigen::Matrix3d M;
        M.row(0) = A[p];
        M.row(1) = A[q];
        M.row(2) = A[r];
        if (std::abs(M.determinant()) < 1e-12) continue;
        const Eigen::Vector3d x = M.partialPivLu().solve(Eigen::Vector3d(b[p], b[q], b[r]));
        bool feasible = true;
        for (int c = 0; c < 6; ++c)
          if (A[c].dot(x) > b[c] + 1e-12 * (1 + std::abs(b[c]))) feasible = false;
        if (feasible && x.z() > best) best = x.z(), best_x = x;
      }
  if (!(best > 0)) {
    res.status = Status::Infeasible;
    res.message = "no point has its feet on all three edges " + std::to_string(edges[0]) + ", " +
                  std::to_string(edges[1]) + ", " + std::to_string(edges[2]) + " (no immobilizing contacts)";
    return res;
  }
  Grasp g;
  g.edges = edges;
  g.centre = Vec2(best_x.x(), best_x.y());
  g.end_margin = best;
  for (int i = 0; i < 3; ++i) g.at[i] = (g.centre - a[i]).dot(tau[i]) / len[i];
  res.status = Status::Solved;
  res.grasps.push_back(g);
  return res;
}

Scene place_grasp(const std::vector<Vec2>& polygon, double r, const Pose& pose, const Grasp& g) {
  Scene s;
  s.polygon = polygon;
  s.disc_radius = r;
  s.object_pose = pose;
  s.contact_edges = g.edges;
  for (int i = 0; i < 3; ++i) s.discs[i] = kernel::disc_centre_on_edge(polygon, g.edges[i], g.at[i], r, pose);
  return s;
}

GraspResult select_grasps(const std::vector<Vec2>& polygon, double r, int top, const Options& options) {
  GraspResult res;
  if (auto e = kernel::validate_polygon(polygon)) {
    res.message = e->to_string();
    return res;
  }
  if (!(r >= 0)) {
    res.message = "disc_radius: must be >= 0";
    return res;
  }
  const int n = static_cast<int>(polygon.size());
  if (n > kMaxGraspVertices) {
    res.message = "polygon: grasp selection searches all edge triples; at most " + std::to_string(kMaxGraspVertices) +
                  " vertices (got " + std::to_string(n) + ")";
    return res;
  }
  std::vector<Grasp> all;
  int spanning = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        GraspResult g = grasp_on_edges(polygon, {i, j, k});
        if (g.status == Status::Solved) all.push_back(g.grasps[0]);
        if (g.status == Status::Solved || g.message.find("feet") != std::string::npos) ++spanning;
      }
  if (all.empty()) {
    res.status = Status::Infeasible;
    res.message = spanning == 0 ? "no three edges have inward normals that positively span the plane"
                                : "no edge triple with positively spanning normals has a point whose feet lie inside "
                                  "all three edges";
    return res;
  }
  // Rank the best-margin candidates by the planning criterion (a few MaxICS bisections each).
  std::sort(all.begin(), all.end(), [](const Grasp& a, const Grasp& b) { return a.end_margin > b.end_margin; });
  const size_t keep = std::min(all.size(), static_cast<size_t>(std::max(3 * top, 12)));
  all.resize(keep);
  for (Grasp& g : all) {
    const Scene s = place_grasp(polygon, r, Pose{}, g);
    g.rank_value = INFINITY;
    for (int p = 0; p < 3; ++p) {
      const Vec2 dir = kernel::inward_normal(polygon, g.edges[p]);
      const TranslationCycle c = max_translation_step(s, dir, options);
      g.translation_step[p] = c.status == Status::Solved ? c.step : 0.0;
      g.rank_value = std::min(g.rank_value, g.translation_step[p]);
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Grasp& a, const Grasp& b) { return a.rank_value > b.rank_value; });
  if (static_cast<int>(all.size()) > top) all.resize(top);
  res.status = Status::Solved;
  res.grasps = all;
  return res;
}

}  // namespace ics::planner
