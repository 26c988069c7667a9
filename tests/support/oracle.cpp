// Brute-force and configuration-space oracles (deliberately naive: sampling and bisection).
#include "oracle.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

namespace ics::oracle {
namespace {
constexpr double kPi = 3.14159265358979323846;
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 rot(double t, const Vec2& v) { return {std::cos(t) * v.x() - std::sin(t) * v.y(), std::sin(t) * v.x() + std::cos(t) * v.y()}; }

struct Edge {
  Vec2 a, b, n;  // object frame; n inward unit
};
Edge edge(const Scene& s, int i) {
  const int e = s.contact_edges[i];
  Edge E;
  E.a = s.polygon[e];
  E.b = s.polygon[(e + 1) % s.polygon.size()];
  const Vec2 t = (E.b - E.a).normalized();
  E.n = Vec2(-t.y(), t.x());
  return E;
}

/// The three contact lines at theta in translation space: (R n_i) . t = h_i, where disc i
/// touches the grown edge: (R n_i) . (Q_i - t) = n_i . a_i - r (the centre r outside the line).
struct Lines {
  std::array<Vec2, 3> N;
  std::array<double, 3> h;
  std::array<Edge, 3> E;
  Lines(const Scene& s, const std::array<Vec2, 3>& q, double theta) {
    for (int i = 0; i < 3; ++i) {
      E[i] = edge(s, i);
      N[i] = rot(theta, E[i].n);
      h[i] = N[i].dot(q[i]) - (E[i].n.dot(E[i].a) - s.disc_radius);
    }
  }
  Vec2 meet(int i, int j) const {
    const double det = cross(N[i], N[j]);
    return Vec2((h[i] * N[j].y() - h[j] * N[i].y()) / det, (N[i].x() * h[j] - N[j].x() * h[i]) / det);
  }
};
}  // namespace

SliceGeometry slice_geometry(const Scene& s, const std::array<Vec2, 3>& q, double theta) {
  const Lines L(s, q, theta);
  const auto& N = L.N;
  const auto& E = L.E;
  auto meet = [&](int i, int j) { return L.meet(i, j); };
  SliceGeometry g;
  const Vec2 t01 = meet(0, 1);
  // Free side of line 2: the disc centre is outside: (R n_2).(Q_2 - t) <= n_2.a_2 - r.
  g.feasible = N[2].dot(q[2] - t01) <= E[2].n.dot(E[2].a) - s.disc_radius;
  const Vec2 t02 = meet(0, 2), t12 = meet(1, 2);
  g.centroid = (t01 + t02 + t12) / 3.0;
  g.size = std::max({(t01 - g.centroid).norm(), (t02 - g.centroid).norm(), (t12 - g.centroid).norm()});
  g.margin = INFINITY;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const Vec2 t = meet(i, j);
      const Vec2 centre_obj = rot(-theta, q[i] - t);
      const Vec2 touch = centre_obj + s.disc_radius * E[i].n;
      const double len = (E[i].b - E[i].a).norm();
      const double lambda = (touch - E[i].a).dot(E[i].b - E[i].a) / (len * len);
      g.margin = std::min(g.margin, std::min(lambda, 1 - lambda) * len);
    }
  return g;
}

namespace {

double min_margin_on(const Scene& s, const std::array<Vec2, 3>& q, double lo, double hi) {
  const int n = 400;
  double best = INFINITY;
  int bi = 0;
  std::vector<double> v(n + 1);
  for (int i = 0; i <= n; ++i) {
    v[i] = slice_geometry(s, q, lo + (hi - lo) * i / n).margin;
    if (v[i] < best) best = v[i], bi = i;
  }
  // Golden section on the bracket around the best sample.
  double a = lo + (hi - lo) * std::max(0, bi - 1) / n, b = lo + (hi - lo) * std::min(n, bi + 1) / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = slice_geometry(s, q, c).margin, fd = slice_geometry(s, q, d).margin;
  for (int it = 0; it < 80; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = slice_geometry(s, q, c).margin;
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = slice_geometry(s, q, d).margin;
    }
  }
  return std::min({best, fc, fd});
}

}  // namespace

namespace {
/// Slack of line 2 at the crossing of lines 0 and 1 (>= 0: the slice is non-empty).
double third_line_slack(const Scene& s, const std::array<Vec2, 3>& q, double theta) {
  const Lines L(s, q, theta);
  const Vec2 t = L.meet(0, 1);
  return (L.E[2].n.dot(L.E[2].a) - s.disc_radius) - L.N[2].dot(q[2] - t);
}

double argmax_slack(const Scene& s, const std::array<Vec2, 3>& q) {
  const int n = 256;
  double best = -INFINITY, bt = 0;
  for (int i = 0; i < n; ++i) {
    const double th = -kPi + 2 * kPi * i / n;
    const double v = third_line_slack(s, q, th);
    if (v > best) best = v, bt = th;
  }
  double a = bt - 2 * kPi / n, b = bt + 2 * kPi / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 100; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (third_line_slack(s, q, c) > third_line_slack(s, q, d)) b = d;
    else a = c;
  }
  return 0.5 * (a + b);
}
}  // namespace

bool feasible_arc(const Scene& s, const std::array<Vec2, 3>& q, double& lo, double& hi, double point_tol) {
  const double top = argmax_slack(s, q);
  const double vmax = third_line_slack(s, q, top);
  if (vmax < -point_tol) return false;
  if (vmax <= 0) {
    lo = hi = top;
    return true;
  }
  auto end = [&](double dir) {
    double in = 0, out = kPi;
    if (third_line_slack(s, q, top + dir * out) >= 0) return out;
    for (int it = 0; it < 200 && out - in > 1e-15; ++it) {
      const double m = 0.5 * (in + out);
      (third_line_slack(s, q, top + dir * m) >= 0 ? in : out) = m;
    }
    return in;
  };
  hi = top + end(+1);
  lo = top - end(-1);
  return true;
}

double min_margin(const Scene& s, const std::array<Vec2, 3>& q, double lo, double hi) {
  if (hi - lo < 1e-14) return slice_geometry(s, q, lo).margin;
  return min_margin_on(s, q, lo, hi);
}

bool move_caged(const Scene& s, std::array<Vec2, 3> q, int k, const Vec2& to, int samples, double margin_tol,
                double point_tol, double* smallest) {
  const Vec2 from = q[k];
  double worst = INFINITY;
  bool ok = true;
  for (int i = 0; i <= samples; ++i) {
    q[k] = from + (to - from) * (static_cast<double>(i) / samples);
    double lo, hi;
    if (!feasible_arc(s, q, lo, hi, point_tol)) {
      ok = false;
      worst = -INFINITY;
      break;
    }
    const double m = min_margin(s, q, lo, hi);
    worst = std::min(worst, m);
    if (m < -margin_tol) ok = false;
  }
  if (smallest) *smallest = worst;
  return ok;
}

kernel::Pose immobilized_pose(const Scene& s, const std::array<Vec2, 3>& q) {
  const double th = argmax_slack(s, q);
  const Vec2 t = Lines(s, q, th).meet(0, 1);
  return {t.x(), t.y(), th};
}

double brute_force_max_ics(const Scene& s, int k, const Vec2& dir, double step_rel, double rel_tol) {
  double diam = 0;
  for (auto& a : s.polygon)
    for (auto& b : s.polygon) diam = std::max(diam, (a - b).norm());
  auto broken = [&](double delta, double* theta_hint) -> bool {
    std::array<Vec2, 3> q = s.discs;
    q[k] += delta * dir;
    double lo, hi;
    if (!feasible_arc(s, q, lo, hi)) return true;
    *theta_hint = 0.5 * (lo + hi);
    return min_margin(s, q, lo, hi) < 0;
  };
  double hint = s.object_pose.theta;
  // An immobilizing start has a one-point arc that sampling cannot find: start just above it.
  double d0 = 1e-9 * diam;
  if (broken(d0, &hint)) return -1;
  const double step = step_rel * diam;
  double a = d0, b = d0;
  while (true) {
    b = a + step;
    double h = hint;
    if (broken(b, &h)) break;
    hint = h;
    a = b;
    if (a > 100 * diam) return INFINITY;
  }
  for (int it = 0; it < 200 && b - a > rel_tol * a; ++it) {
    const double m = 0.5 * (a + b);
    double h = hint;
    if (broken(m, &h)) b = m;
    else a = m, hint = h;
  }
  return a;
}

bool translation_slice_enclosed(const Scene& s, const std::array<Vec2, 3>& q, double theta, const Vec2& seed,
                                double half, int cells) {
  // Object at (t, theta) collides with disc i when the disc centre, in the object frame, is
  // closer than r to the polygon or inside it.
  std::vector<Vec2> poly = s.polygon;
  auto blocked = [&](const Vec2& t) {
    for (int i = 0; i < 3; ++i) {
      const Vec2 p = rot(-theta, q[i] - t);
      bool inside = true;
      double dist = INFINITY;
      for (size_t e = 0; e < poly.size(); ++e) {
        const Vec2& a = poly[e];
        const Vec2& b = poly[(e + 1) % poly.size()];
        if (cross(b - a, p - a) < 0) inside = false;
        const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        dist = std::min(dist, (a + u * (b - a) - p).norm());
      }
      if (inside || dist < s.disc_radius) return true;
    }
    return false;
  };
  const double h = 2 * half / cells;
  auto centre_of = [&](int ix, int iy) { return Vec2(seed.x() - half + (ix + 0.5) * h, seed.y() - half + (iy + 0.5) * h); };
  std::vector<char> seen(static_cast<size_t>(cells) * cells, 0);
  std::deque<std::pair<int, int>> queue;
  const int sx = cells / 2, sy = cells / 2;
  if (blocked(centre_of(sx, sy))) return true;
  queue.emplace_back(sx, sy);
  seen[sy * cells + sx] = 1;
  while (!queue.empty()) {
    auto [x, y] = queue.front();
    queue.pop_front();
    if (x == 0 || y == 0 || x == cells - 1 || y == cells - 1) return false;
    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int d = 0; d < 4; ++d) {
      char& f = seen[ny[d] * cells + nx[d]];
      if (f) continue;
      f = 1;
      if (!blocked(centre_of(nx[d], ny[d]))) queue.emplace_back(nx[d], ny[d]);
    }
  }
  return true;
}

std::vector<Vec2> random_convex_polygon(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> U(0, 1);
  while (true) {
    std::vector<double> ang(n);
    for (auto& a : ang) a = 2 * kPi * U(rng);
    std::sort(ang.begin(), ang.end());
    bool ok = true;
    for (int i = 0; i < n; ++i) {
      const double gap = (i + 1 < n ? ang[i + 1] : ang[0] + 2 * kPi) - ang[i];
      if (gap < 0.15 || gap > kPi * 0.9) ok = false;
    }
    if (!ok) continue;
    const double sx = 0.5 + U(rng), sy = 0.5 + U(rng), rot0 = 2 * kPi * U(rng);
    std::vector<Vec2> p;
    for (double a : ang) p.push_back(rot(rot0, Vec2(sx * std::cos(a), sy * std::sin(a))) + Vec2(U(rng) - 0.5, U(rng) - 0.5) * 0);
    return p;
  }
}

bool random_immobilizing_grasp(std::mt19937& rng, Scene& s, double r) {
  std::uniform_real_distribution<double> U(0, 1);
  const int n = static_cast<int>(s.polygon.size());
  Vec2 c = Vec2::Zero();
  for (auto& v : s.polygon) c += v;
  c /= n;
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::array<int, 3> e;
    e[0] = rng() % n;
    e[1] = rng() % n;
    e[2] = rng() % n;
    if (e[0] == e[1] || e[1] == e[2] || e[0] == e[2]) continue;
    // Interior point: a random convex combination near the centroid.
    const Vec2 x = c + 0.3 * (s.polygon[rng() % n] - c) * U(rng);
    std::array<Vec2, 3> nrm, foot;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const Vec2 a = s.polygon[e[i]], b = s.polygon[(e[i] + 1) % n];
      const Vec2 t = (b - a).normalized();
      nrm[i] = Vec2(-t.y(), t.x());
      const double lambda = (x - a).dot(b - a) / (b - a).squaredNorm();
      if (lambda < 0.08 || lambda > 0.92) ok = false;
      foot[i] = a + lambda * (b - a);
    }
    if (!ok) continue;
    const double w0 = cross(nrm[1], nrm[2]), w1 = cross(nrm[2], nrm[0]), w2 = cross(nrm[0], nrm[1]);
    const double m = std::min({std::abs(w0), std::abs(w1), std::abs(w2)});
    if (!((w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0)) || m < 0.05) continue;
    s.contact_edges = e;
    s.disc_radius = r;
    for (int i = 0; i < 3; ++i) s.discs[i] = rot(s.object_pose.theta, foot[i] - r * nrm[i]) + Vec2(s.object_pose.x, s.object_pose.y);
    return true;
  }
  return false;
}

}  // namespace ics::oracle
