// Internal pieces of the complete caging test shared by offset_fit.cpp, complete.cpp, escape.cpp.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ics/kernel/complete.hpp"

namespace ics::kernel::complete_detail {

/// One convex piece of sd(q_i - u, P): the line of an edge or the circle of a vertex.
struct Piece {
  int point;
  bool vertex;
  int index;
};

/// min over u of max_i sd(q_i - u, P) by bases of at most three pieces: a local search from
/// the features nearest to the current minimiser, an optimality check (0 in the hull of the
/// active subgradients), and every triple of pieces when that check fails.
struct OffsetSolver {
  const std::vector<Vec2>& poly;
  const std::vector<Vec2>& normals;
  const std::vector<double>& offsets;
  std::vector<Vec2> points;
  double scale = 1.0;

  struct Best {
    double f = INFINITY;
    Vec2 u = Vec2::Zero();
  };
  double sd(const Vec2& x, bool* vertex, int* index) const;
  double objective(const Vec2& u, double stop_above) const;
  void add_candidate(const Vec2& u, double s_claim, Best& best) const;
  void solve_triple(const Piece& a, const Piece& b, const Piece& c, Best& best) const;
  void solve_pair(const Piece& a, const Piece& b, Best& best) const;
  void search(const std::vector<Piece>& pieces, Best& best) const;
  std::vector<Piece> local_pieces(const Vec2& u) const;
  bool optimal(const Vec2& u, double f, double tau, std::vector<FeatureContact>* contacts) const;
  OffsetFit solve(const Vec2& start) const;
};

}  // namespace ics::kernel::complete_detail
