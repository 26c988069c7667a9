// The offset fit: the smallest s such that a translate of P offset by s holds two or three points.
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "complete_internal.hpp"

namespace ics::kernel {
namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

namespace {
/// Signed distance from p to a convex CCW polygon with its nearest feature; `line(e)` is the signed
/// distance from p to edge e's line (> 0 outside).
template <class Line>
double nearest_feature(const std::vector<Vec2>& polygon, const Vec2& p, Line line_of, bool* vertex, int* index) {
  const int n = static_cast<int>(polygon.size());
  double line_max = -INFINITY;
  int line_arg = 0;
  double best2 = INFINITY;
  int best_e = 0;
  double best_t = 0.5;
  for (int e = 0; e < n; ++e) {
    const double line = line_of(e);
    if (line > line_max) line_max = line, line_arg = e;
    if (line > 0) {
      const Vec2& a = polygon[e];
      const Vec2 ab = polygon[e + 1 == n ? 0 : e + 1] - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d2 = (a + t * ab - p).squaredNorm();
      if (d2 < best2) best2 = d2, best_e = e, best_t = t;
    }
  }
  if (line_max <= 0) {
    if (vertex) *vertex = false;
    if (index) *index = line_arg;
    return line_max;
  }
  const bool at_vertex = best_t <= 0.0 || best_t >= 1.0;
  if (vertex) *vertex = at_vertex;
  if (index) *index = at_vertex ? (best_t <= 0.0 ? best_e : (best_e + 1) % n) : best_e;
  return std::sqrt(best2);
}
}  // namespace

double signed_distance_feature(const std::vector<Vec2>& polygon, const Vec2& p, bool* vertex, int* index) {
  const int n = static_cast<int>(polygon.size());
  return nearest_feature(polygon, p, [&](int e) {
    const Vec2& a = polygon[e];
    const Vec2 ab = polygon[(e + 1) % n] - a;
    return -cross(ab, p - a) / ab.norm();
  }, vertex, index);
}

namespace complete_detail {

// signed_distance_feature with the solver's unit normals and offsets (no square root per edge:
// the offset fit's inner loop).
double OffsetSolver::sd(const Vec2& x, bool* vertex, int* index) const {
  return nearest_feature(poly, x, [&](int e) { return normals[e].dot(x) - offsets[e]; }, vertex, index);
}

double OffsetSolver::objective(const Vec2& u, double stop_above) const {
  double f = -INFINITY;
  for (const Vec2& q : points) {
    f = std::max(f, sd(q - u, nullptr, nullptr));
    if (f > stop_above) return f;
  }
  return f;
}

void OffsetSolver::add_candidate(const Vec2& u, double s_claim, Best& best) const {
  if (!std::isfinite(u.x()) || !std::isfinite(u.y())) return;
  if (s_claim >= best.f) return;  // the optimum's own pieces give s = s*, so it is never skipped
  const double f = objective(u, best.f);
  if (f < best.f) best.f = f, best.u = u;
}

// Solve value_a = value_b = value_c = s for three pieces (edges: n.(q - u) - h, vertices:
// |q - V - u|). Circles after the first are subtracted from it; what is left is two linear
// equations in (u, s) and at most one circle.
void OffsetSolver::solve_triple(const Piece& a, const Piece& b, const Piece& c, Best& best) const {
  const Piece* pieces[3] = {&a, &b, &c};
  struct Row {
    Vec2 a;
    double beta, gamma;
  };
  Row rows[3];
  int nrows = 0;
  const Piece* circle = nullptr;
  Vec2 y0 = Vec2::Zero();
  for (const Piece* p : pieces) {
    const Vec2& q = points[p->point];
    if (!p->vertex) {
      const Vec2& nrm = normals[p->index];
      rows[nrows++] = {-nrm, -1.0, offsets[p->index] - nrm.dot(q)};
    } else if (!circle) {
      circle = p;
      y0 = q - poly[p->index];
    } else {
      const Vec2 y = q - poly[p->index];
      rows[nrows++] = {2.0 * (y - y0), 0.0, y.squaredNorm() - y0.squaredNorm()};
    }
  }
  if (!circle) {
    Eigen::Matrix3d m;
    Eigen::Vector3d rhs;
    for (int k = 0; k < 3; ++k) {
      m.row(k) << rows[k].a.x(), rows[k].a.y(), rows[k].beta;
      rhs(k) = rows[k].gamma;
    }
    const double det = m.determinant();
    if (std::abs(det) < 1e-14) return;
    const Eigen::Vector3d x = m.inverse() * rhs;
    add_candidate(Vec2(x(0), x(1)), x(2), best);
    return;
  }
  // M u = gamma - beta s  =>  u = u0 + s w.
  const double det = cross(rows[0].a, rows[1].a);
  if (std::abs(det) < 1e-14 * (rows[0].a.squaredNorm() + rows[1].a.squaredNorm() + 1e-300)) return;
  auto solve2 = [&](double g0, double g1) {
    return Vec2((g0 * rows[1].a.y() - g1 * rows[0].a.y()) / det, (rows[0].a.x() * g1 - rows[1].a.x() * g0) / det);
  };
  const Vec2 u0 = solve2(rows[0].gamma, rows[1].gamma);
  const Vec2 w = solve2(-rows[0].beta, -rows[1].beta);
  const Vec2 p = y0 - u0;
  // |p - s w|^2 = s^2, s >= 0.
  const double qa = w.squaredNorm() - 1.0, qb = -2.0 * p.dot(w), qc = p.squaredNorm();
  auto take = [&](double s) {
    if (s >= 0 && std::isfinite(s)) add_candidate(u0 + s * w, s, best);
  };
  if (std::abs(qa) < 1e-12) {
    if (qb != 0) take(-qc / qb);
    return;
  }
  const double disc = qb * qb - 4 * qa * qc;
  if (disc < 0) return;
  const double sq = std::sqrt(disc);
  const double r1 = (-qb - std::copysign(sq, qb)) / (2 * qa);
  take(r1);
  if (r1 != 0) take(qc / (qa * r1));
}

// Two pieces of different points whose gradients in u are opposite (the KKT condition with
// two active constraints): edge-vertex s = (n.(q_i - y) - h) / 2 at u = y + s n; vertex-vertex
// at the midpoint.
void OffsetSolver::solve_pair(const Piece& a, const Piece& b, Best& best) const {
  if (a.point == b.point) return;
  if (a.vertex && b.vertex) {
    const Vec2 ya = points[a.point] - poly[a.index], yb = points[b.point] - poly[b.index];
    add_candidate(0.5 * (ya + yb), 0.5 * (ya - yb).norm(), best);
    return;
  }
  if (!a.vertex && !b.vertex) return;  // parallel edges: a segment of minimisers, ended by a triple
  const Piece& e = a.vertex ? b : a;
  const Piece& v = a.vertex ? a : b;
  const Vec2& nrm = normals[e.index];
  const Vec2 y = points[v.point] - poly[v.index];
  const double s = 0.5 * (nrm.dot(points[e.point] - y) - offsets[e.index]);
  if (s >= 0) add_candidate(y + s * nrm, s, best);
}

// Two pieces of one point are active together only where sd(q - u, P) has a kink: inside P, on
// its medial axis (two edge lines; through a vertex, the hull of its two edges' normals). Outside
// P the signed distance is C1 (a vertex's circle meets its edges' lines with equal gradients), so a
// point's vertex piece and another of its pieces are never both in a minimum's basis.
bool OffsetSolver::may_share_basis(const Piece& a, const Piece& b) {
  return a.point != b.point || (!a.vertex && !b.vertex);
}

void OffsetSolver::search(const std::vector<Piece>& pieces, Best& best, bool every_triple) const {
  const size_t m = pieces.size();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j) {
      solve_pair(pieces[i], pieces[j], best);
      const bool ij = every_triple || may_share_basis(pieces[i], pieces[j]);
      if (!ij) continue;
      for (size_t k = j + 1; k < m; ++k)
        if (every_triple || (may_share_basis(pieces[i], pieces[k]) && may_share_basis(pieces[j], pieces[k])))
          solve_triple(pieces[i], pieces[j], pieces[k], best);
    }
}

std::vector<Piece> OffsetSolver::local_pieces(const Vec2& u) const {
  const int n = static_cast<int>(poly.size());
  std::vector<Piece> out;
  out.reserve(3 * points.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Vec2 x = points[i] - u;
    bool vertex = false;
    int idx = 0;
    const double d = sd(x, &vertex, &idx);
    if (d <= 0) {  // inside: the three edges whose lines are nearest
      int top[3] = {-1, -1, -1};
      double val[3] = {-INFINITY, -INFINITY, -INFINITY};
      for (int e = 0; e < n; ++e) {
        const double v = normals[e].dot(x) - offsets[e];
        for (int k = 0; k < 3; ++k)
          if (v > val[k]) {
            for (int m = 2; m > k; --m) val[m] = val[m - 1], top[m] = top[m - 1];
            val[k] = v, top[k] = e;
            break;
          }
      }
      for (int k = 0; k < 3 && k < n; ++k) out.push_back({i, false, top[k]});
    } else if (vertex) {  // vertex idx: its circle, the two edges meeting there
      out.push_back({i, true, idx});
      out.push_back({i, false, (idx + n - 1) % n});
      out.push_back({i, false, idx});
    } else {  // edge idx: its line, its two ends
      out.push_back({i, false, idx});
      out.push_back({i, true, idx});
      out.push_back({i, true, (idx + 1) % n});
    }
  }
  return out;
}

// 0 in the convex hull of the subgradients of the active points' signed distances at u (each
// subgradient of sd(q - u) in u is minus an outward direction at q - u): u is a minimiser.
bool OffsetSolver::optimal(const Vec2& u, double f, double tau, std::vector<FeatureContact>* contacts) const {
  const int n = static_cast<int>(poly.size());
  thread_local std::vector<double> angles;  // kept between calls: no allocation per fit
  angles.clear();
  if (contacts) contacts->clear();
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Vec2 x = points[i] - u;
    bool vertex = false;
    int idx = 0;
    const double d = sd(x, &vertex, &idx);
    if (d < f - tau) continue;
    if (d > 0) {
      for (int v = 0; v < n; ++v) {
        const Vec2 y = x - poly[v];
        if (y.norm() <= d + tau) {
          angles.push_back(std::atan2(y.y(), y.x()));
          if (contacts && vertex && v == idx) contacts->push_back({i, true, v});
        }
      }
    }
    for (int e = 0; e < n; ++e) {
      const double line = normals[e].dot(x) - offsets[e];
      const double t = (x - poly[e]).dot(poly[(e + 1) % n] - poly[e]) / (poly[(e + 1) % n] - poly[e]).squaredNorm();
      if (line >= d - tau && (d <= 0 || (t >= -1e-12 && t <= 1 + 1e-12))) {
        angles.push_back(std::atan2(normals[e].y(), normals[e].x()));
        if (contacts && !vertex && e == idx) contacts->push_back({i, false, e});
      }
    }
  }
  if (angles.size() < 2) return false;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back();
  for (size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
  return gap <= M_PI + 1e-9;
}

OffsetFit OffsetSolver::solve(const Vec2& start, const Piece* basis, int basis_size) const {
  const double tau = 1e-10 * scale;
  Best best;
  best.u = start;
  best.f = objective(start, INFINITY);
  OffsetFit out;
  out.contacts.reserve(4);
  bool done = false;
  if (basis && (basis_size == 2 || basis_size == 3)) {
    Best b;
    if (basis_size == 3) solve_triple(basis[0], basis[1], basis[2], b);
    else solve_pair(basis[0], basis[1], b);
    if (b.f < INFINITY && optimal(b.u, b.f, tau, &out.contacts)) {
      out.s = b.f;
      out.u = b.u;
      return out;
    }
  }
  for (int iter = 0; iter < 12 && !done; ++iter) {
    const double before = best.f;
    search(local_pieces(best.u), best, false);
    done = optimal(best.u, best.f, tau, &out.contacts);
    if (!done && !(best.f < before - 1e-15 * scale)) break;
  }
  if (!done) {
    // Wider: every feature within two of the nearest, for each point.
    const int n = static_cast<int>(poly.size());
    std::vector<Piece> wide;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      bool vertex = false;
      int idx = 0;
      sd(points[i] - best.u, &vertex, &idx);
      for (int o = -2; o <= 2; ++o) {
        wide.push_back({i, false, ((idx + o) % n + n) % n});
        wide.push_back({i, true, ((idx + o) % n + n) % n});
      }
    }
    std::sort(wide.begin(), wide.end(), [](const Piece& a, const Piece& b) {
      return std::tie(a.point, a.vertex, a.index) < std::tie(b.point, b.vertex, b.index);
    });
    wide.erase(std::unique(wide.begin(), wide.end(), [](const Piece& a, const Piece& b) {
      return a.point == b.point && a.vertex == b.vertex && a.index == b.index;
    }), wide.end());
    search(wide, best, true);
    done = optimal(best.u, best.f, tau, &out.contacts);
  }
  if (!done) {
    // The local features were not the minimum's: every triple of pieces.
    std::vector<Piece> all;
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
      for (int k = 0; k < static_cast<int>(poly.size()); ++k) all.push_back({i, false, k}), all.push_back({i, true, k});
    search(all, best, true);
    optimal(best.u, best.f, tau, &out.contacts);
    out.enumerated = true;
  }
  out.s = best.f;
  out.u = best.u;
  return out;
}

}  // namespace complete_detail
}  // namespace ics::kernel
