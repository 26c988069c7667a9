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
//
// Outside P the nearest feature is the edge whose line is farthest from x, or one of its ends:
// if the nearest point is a vertex p between edges a and b, x - p lies in the cone of their
// normals, and every other edge f has line value n_f.(x - p) - (h_f - n_f.p) <= n_f.(x - p) <
// max(n_a.(x - p), n_b.(x - p)) (n_f lies outside that cone, farther in angle from x - p); if it
// is inside an edge, that edge's line is the distance and bounds every other line. So one pass
// over the lines, then the foot on that edge. (The loop over every visible edge with its clamped
// foot was 38% of a complete MaxICS.) Near ties the farthest line may be a neighbour's: the
// distance is the same to rounding.
double OffsetSolver::sd(const Vec2& x, bool* vertex, int* index) const {
  const int n = static_cast<int>(poly.size());
  double line_max = -INFINITY;
  int e = 0;
  for (int k = 0; k < n; ++k) {
    const double line = normals[k].dot(x) - offsets[k];
    if (line > line_max) line_max = line, e = k;
  }
  if (line_max <= 0) {
    if (vertex) *vertex = false;
    if (index) *index = e;
    return line_max;
  }
  const int next = e + 1 == n ? 0 : e + 1;
  auto along = [&](const Vec2& p) { return -normals[e].y() * p.x() + normals[e].x() * p.y(); };
  const double t = along(x - poly[e]);
  if (t > 0 && t < along(poly[next] - poly[e])) {
    if (vertex) *vertex = false;
    if (index) *index = e;
    return line_max;
  }
  const int v = t <= 0 ? e : next;
  if (vertex) *vertex = true;
  if (index) *index = v;
  return (x - poly[v]).norm();
}

double OffsetSolver::objective(const Vec2& u, double stop_above) const {
  double f = -INFINITY;
  for (int i = 0; i < points.count; ++i) {
    last.d[i] = sd(points[i] - u, &last.vertex[i], &last.index[i]);
    f = std::max(f, last.d[i]);
    if (f > stop_above) {
      last.u = Vec2::Constant(NAN);
      return f;
    }
  }
  last.u = u;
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
    // Three lines: Cramer's rule, x = sum_k gamma_k (row_{k+1} x row_{k+2}) / det.
    Eigen::Vector3d r[3];
    for (int k = 0; k < 3; ++k) r[k] << rows[k].a.x(), rows[k].a.y(), rows[k].beta;
    const Eigen::Vector3d c0 = r[1].cross(r[2]), c1 = r[2].cross(r[0]), c2 = r[0].cross(r[1]);
    const double det = r[0].dot(c0);
    if (std::abs(det) < 1e-14) return;
    const Eigen::Vector3d x = (rows[0].gamma * c0 + rows[1].gamma * c1 + rows[2].gamma * c2) / det;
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

std::vector<Piece> OffsetSolver::local_pieces(const Vec2& u, bool neighbours) const {
  const int n = static_cast<int>(poly.size());
  auto wrap = [n](int i) { return (i % n + n) % n; };
  std::vector<Piece> out;
  out.reserve(5 * points.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Vec2 x = points[i] - u;
    bool vertex = false;
    int idx = 0;
    const double d = sd(x, &vertex, &idx);
    if (neighbours) {
      // The nearest feature's neighbourhood: a point near an edge's end, on either side of the
      // boundary, may have its minimum on the next edge's line (inside, the kink at the vertex)
      // or the vertex's circle (outside).
      if (vertex) {
        for (int o = -1; o <= 1; ++o) out.push_back({i, true, wrap(idx + o)});
        out.push_back({i, false, wrap(idx - 1)});
        out.push_back({i, false, idx});
      } else {
        for (int o = -1; o <= 1; ++o) out.push_back({i, false, wrap(idx + o)});
        out.push_back({i, true, idx});
        out.push_back({i, true, wrap(idx + 1)});
      }
    } else if (d <= 0) {  // inside: the three edges whose lines are nearest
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
      out.push_back({i, false, wrap(idx - 1)});
      out.push_back({i, false, idx});
    } else {  // edge idx: its line, its two ends
      out.push_back({i, false, idx});
      out.push_back({i, true, idx});
      out.push_back({i, true, wrap(idx + 1)});
    }
  }
  return out;
}

// Optimality by a lower bound (a dual certificate): sd(x, P) = max over unit w of w.x - h_P(w)
// (h_P the support function), so for directions w_k given to points i_k and weights lambda_k >= 0
// summing to 1 with sum lambda_k w_k = 0,  max_i sd(q_i - u, P) >= sum lambda_k (w_k.(q_{i_k} - u)
// - h_P(w_k)) for every u, and the right side does not depend on u. u is a minimiser when that
// bound, evaluated, is within kOptimalityGap of f. The directions come from the active points (the
// normals of lines within tau of their distance, the directions from vertices within tau), by
// pairs (one direction and its exact opposite) and triples (barycentric weights). The bound is
// checked by value, so a direction that is not quite a gradient costs a weaker bound, never a
// false optimum. The test this replaces (the angular gap between those directions at most pi)
// took a vertex's direction 2.3 degrees off the gradient of a point 5e-10 short of the vertex's
// region and passed a pair solution 0.0127 above the minimum; and it failed at true minima where
// a vertex's direction, from a distance of 1e-8, is only known to 1e-9 rad (test "regression:
// offset fits with a point at a vertex ...").
bool OffsetSolver::optimal(const Vec2& u, double f, double tau, std::vector<FeatureContact>* contacts) const {
  constexpr double kOptimalityGap = 1e-12;  // relative to scale: the bound's own rounding is ~1e-16
  constexpr double kResidual = 1e-12;       // |sum lambda_k w_k| left by rounding
  const int n = static_cast<int>(poly.size());
  struct Support {
    int point;
    Vec2 w;
    double value;  // w.x - h_P(w)
  };
  thread_local std::vector<Support> sup;  // kept between calls: no allocation per fit
  sup.clear();
  if (contacts) contacts->clear();
  Vec2 x_of[3];
  auto support_value = [&](int i, const Vec2& w) {
    double h = -INFINITY;
    for (const Vec2& v : poly) h = std::max(h, w.dot(v));
    return w.dot(x_of[i]) - h;
  };
  const bool known = last.u == u;  // the objective was just evaluated here
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Vec2 x = x_of[i] = points[i] - u;
    bool vertex = false;
    int idx = 0;
    const double d = known ? (vertex = last.vertex[i], idx = last.index[i], last.d[i]) : sd(x, &vertex, &idx);
    if (d < f - tau) continue;
    if (contacts) contacts->push_back({i, vertex, idx});
    if (d > tau) {
      // Outside: the vertices within d + tau of x and the edges whose lines are within tau of d
      // are contiguous runs of the boundary around the nearest feature (w.x - h_P(w), the
      // distance to the supporting line of normal w, is concave in the angle of w where it is
      // positive; the vertices lie within sqrt(2 d tau) of the nearest point), so they are
      // walked from it, not looped over (the loop, with a square root per vertex, was a fifth
      // of a warm fit).
      auto near_vertex = [&](int v) {
        const Vec2 y = x - poly[v];
        const double len = y.norm();
        if (len > d + tau || len == 0) return false;
        sup.push_back({i, y / len, 0.0});
        return true;
      };
      auto near_line = [&](int e) {
        if (normals[e].dot(x) - offsets[e] < d - tau) return false;
        sup.push_back({i, normals[e], 0.0});
        return true;
      };
      // From the run [lo, hi] both ways while `near` holds (and records).
      auto extend = [n](int lo, int hi, const auto& near) {
        for (int k = 1; k < n; ++k) {
          lo = (lo + n - 1) % n;
          if (lo == hi || !near(lo)) break;
        }
        for (int k = 1; k < n; ++k) {
          hi = (hi + 1) % n;
          if (hi == lo || !near(hi)) break;
        }
      };
      // Vertices: from vertex idx, or edge idx's two ends (both tested: each records itself).
      auto either = [](auto& near, int a, int b) {
        const bool at_a = near(a);
        const bool at_b = near(b);
        return at_a || at_b;
      };
      const int v_lo = idx, v_hi = vertex ? idx : (idx + 1) % n;
      if (vertex ? near_vertex(idx) : either(near_vertex, v_lo, v_hi)) extend(v_lo, v_hi, near_vertex);
      // Edge lines: from edge idx, or vertex idx's two edges.
      const int e_lo = vertex ? (idx + n - 1) % n : idx, e_hi = idx;
      if (vertex ? either(near_line, e_lo, e_hi) : near_line(idx)) extend(e_lo, e_hi, near_line);
    } else {
      if (d > 0)
        for (int v = 0; v < n; ++v) {
          const Vec2 y = x - poly[v];
          const double len = y.norm();
          if (len <= d + tau && len > 0) sup.push_back({i, y / len, 0.0});
        }
      for (int e = 0; e < n; ++e)
        if (normals[e].dot(x) - offsets[e] >= d - tau) sup.push_back({i, normals[e], 0.0});
    }
  }
  for (Support& k : sup) k.value = support_value(k.point, k.w);
  const double need = f - kOptimalityGap * scale;
  const size_t m = sup.size();
  for (size_t a = 0; a < m; ++a)
    for (size_t b = a + 1; b < m; ++b) {
      const Support &A = sup[a], &B = sup[b];
      if (A.w.dot(B.w) < -0.99) {  // nearly opposite: each direction with its exact opposite
        if (0.5 * (A.value + support_value(B.point, -A.w)) >= need) return true;
        if (0.5 * (support_value(A.point, -B.w) + B.value) >= need) return true;
      }
      for (size_t c = b + 1; c < m; ++c) {
        const Support& C = sup[c];
        const double la = cross(B.w, C.w), lb = cross(C.w, A.w), lc = cross(A.w, B.w);
        const double sum = la + lb + lc;
        if (sum == 0 || la / sum < 0 || lb / sum < 0 || lc / sum < 0) continue;
        const double wa = la / sum, wb = lb / sum, wc = lc / sum;
        if ((wa * A.w + wb * B.w + wc * C.w).norm() > kResidual) continue;
        if (wa * A.value + wb * B.value + wc * C.value >= need) return true;
      }
    }
  return false;
}

OffsetFit OffsetSolver::solve(const Vec2& start, const Piece* basis, int basis_size) const {
  const double tau = 1e-10 * scale;
  OffsetFit out;
  out.contacts.reserve(4);
  bool done = false;
  Best best;
  if (basis && (basis_size == 2 || basis_size == 3)) {
    // The previous fit's basis: in a walk, 96% of fits end here (the start's objective is not
    // needed then).
    if (basis_size == 3) solve_triple(basis[0], basis[1], basis[2], best);
    else solve_pair(basis[0], basis[1], best);
    if (best.f < INFINITY && optimal(best.u, best.f, tau, &out.contacts)) {
      out.s = best.f;
      out.u = best.u;
      return out;
    }
  }
  // The local search starts from the better of the basis's point and `start` (convex: any start
  // leads to the minimum; the better one to fewer rounds).
  const double at_start = objective(start, INFINITY);
  if (!(best.f <= at_start)) best.u = start, best.f = at_start;
  // Local search: the pieces of each point's nearest feature, then of its neighbourhood (a
  // point near a vertex, with r = 0 at a jam, has its minimum on the next edge's line: before the
  // second stage, such fits fell through to the wide search's ~4000 triples).
  for (const bool neighbours : {false, true}) {
    out.search = neighbours ? OffsetFit::Search::Neighbourhood : OffsetFit::Search::Local;
    for (int iter = 0; iter < (neighbours ? 4 : 12) && !done; ++iter) {
      const double before = best.f;
      search(local_pieces(best.u, neighbours), best, false);
      done = optimal(best.u, best.f, tau, &out.contacts);
      if (!done && !(best.f < before - 1e-15 * scale)) break;
    }
    if (done) break;
  }
  if (!done) {
    out.search = OffsetFit::Search::Wide;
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
    out.search = OffsetFit::Search::Every;
  }
  out.s = best.f;
  out.u = best.u;
  return out;
}

}  // namespace complete_detail
}  // namespace ics::kernel
