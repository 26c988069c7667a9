// Approach steps: the moving disc keeps clear of the object, decided in MPFI intervals, with a
// collision witness (entry, exit, depth) when it does not.
#include "approach_check.hpp"

#include <algorithm>
#include <cmath>

#include "mpfi_interval.hpp"

namespace ics::certify::exact {
namespace {
/// Squared distance from point p to segment [u, v] in intervals (sound: covers every branch
/// the interval of the projection parameter allows).
Mpfi point_segment_d2(const Mpfi& px, const Mpfi& py, const Mpfi& ux, const Mpfi& uy, const Mpfi& vx, const Mpfi& vy) {
  const Mpfi dx = vx - ux, dy = vy - uy, wx = px - ux, wy = py - uy;
  const Mpfi L2 = dx * dx + dy * dy, t = (wx * dx + wy * dy) / L2;
  const Mpfi du = wx * wx + wy * wy, dv = (px - vx) * (px - vx) + (py - vy) * (py - vy);
  const Mpfi perp = du - t * t * L2;
  // The distance is the smallest of the three where each applies; min of all three is a sound
  // lower bound and perp is exact when t in [0,1]; we need both bounds, so use the min of the
  // applicable ones: all three always bound the true distance from below except perp outside.
  Mpfi best = Mpfi::min(du, dv);
  if (t.sign() > 0 && (Mpfi(Q(1)) - t).sign() > 0) best = Mpfi::min(best, perp);
  else if (t.sign() == 0 || (Mpfi(Q(1)) - t).sign() == 0) best = Mpfi::min(best, Mpfi::min(perp, perp));
  return best;
}

/// |p - (u + t (v - u))|^2 at the nearest t of [0, 1], exactly.
Q point_segment_d2(const QPoint& p, const QPoint& u, const QPoint& v) {
  const Q dx = v[0] - u[0], dy = v[1] - u[1], wx = p[0] - u[0], wy = p[1] - u[1];
  const Q L2 = dx * dx + dy * dy, dot = wx * dx + wy * dy;
  const Q t = L2 == Q(0) || dot <= Q(0) ? Q(0) : dot >= L2 ? Q(1) : dot / L2;
  const Q ex = wx - t * dx, ey = wy - t * dy;
  return ex * ex + ey * ey;
}

Q cross(const QPoint& o, const QPoint& a, const QPoint& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// Whether the segment [a, b] meets the polygon w (counter-clockwise): its open interior when
/// `open`, else the closed polygon. Each edge keeps the points p(t) = a + t (b - a) with
/// cross(w_e, w_e+1, p(t)) > 0 (>= 0 when closed), an affine condition in t: the segment meets
/// the polygon when the conditions leave some t of [0, 1] (Cyrus-Beck, exactly).
bool segment_meets(const std::vector<QPoint>& w, const QPoint& a, const QPoint& b, bool open) {
  Q lo(0), hi(1);
  bool lo_open = false, hi_open = false;  // whether the bound itself is excluded
  const size_t n = w.size();
  for (size_t e = 0; e < n; ++e) {
    const Q alpha = cross(w[e], w[(e + 1) % n], a), beta = cross(w[e], w[(e + 1) % n], b) - alpha;
    // alpha + beta t > 0 (open) or >= 0.
    if (beta == Q(0)) {
      if (open ? !(alpha > Q(0)) : alpha < Q(0)) return false;
      continue;
    }
    const Q t = -alpha / beta;
    if (beta > Q(0)) {  // t > bound
      if (t > lo || (t == lo && open)) lo = t, lo_open = open;
    } else if (t < hi || (t == hi && open)) {  // t < bound
      hi = t, hi_open = open;
    }
  }
  return lo < hi || (lo == hi && !lo_open && !hi_open);
}

/// The clearance in rationals when the pose turns by nothing (its rotation is the identity): a
/// collision where the path meets the object's interior (r = 0) or the object (r > 0), else the
/// sign of the squared distance from the path to the polygon minus r^2 (0: touching, exactly).
int exact_clearance(const Frame& f, const QPoint& a, const QPoint& b, const Pose3& p, double* dist) {
  std::vector<QPoint> w;
  for (const auto& v : f.vertices) w.push_back({v[0] + p.x, v[1] + p.y});
  if (segment_meets(w, a, b, false)) {
    *dist = 0;
    // Through the interior: a collision; along the boundary only: a contact for r = 0.
    return f.radius == Q(0) && !segment_meets(w, a, b, true) ? 0 : -1;
  }
  const size_t n = w.size();
  Q best = point_segment_d2(a, w[0], w[1 % n]);
  for (size_t e = 0; e < n; ++e) {
    const QPoint& u = w[e];
    const QPoint& v = w[(e + 1) % n];
    best = std::min({best, point_segment_d2(a, u, v), point_segment_d2(b, u, v), point_segment_d2(u, a, b)});
  }
  *dist = std::sqrt(std::max(0.0, best.doubleValue()));
  const Q margin = best - f.radius * f.radius;
  return margin > Q(0) ? 1 : margin < Q(0) ? -1 : 0;
}

}  // namespace

/// Clearance of the disc path [a, b] from the object at pose p: sign of dist - r
/// (1 clear, -1 hits, 0 touching (exact: a pose that does not turn), 2 undecided).
int approach_clearance(const Frame& f, const QPoint& a, const QPoint& b, const Pose3& p, double* dist) {
  if (p.theta == Q(0)) return exact_clearance(f, a, b, p, dist);
  const int sign = decide([&] {
    const Mpfi th(p.theta), c = Mpfi::cos(th), s = Mpfi::sin(th);
    const Mpfi X(p.x), Y(p.y);
    const size_t n = f.vertices.size();
    std::vector<Mpfi> wx, wy;
    for (const auto& v : f.vertices) {
      wx.push_back(c * Mpfi(v[0]) - s * Mpfi(v[1]) + X);
      wy.push_back(s * Mpfi(v[0]) + c * Mpfi(v[1]) + Y);
    }
    const Mpfi ax(a[0]), ay(a[1]), bx(b[0]), by(b[1]);
    // Inside the polygon or crossing an edge: distance 0.
    int inside = 1;
    for (size_t e = 0; e < n; ++e) {
      const Mpfi ex = wx[(e + 1) % n] - wx[e], ey = wy[(e + 1) % n] - wy[e];
      const Mpfi cr = ex * (ay - wy[e]) - ey * (ax - wx[e]);
      if (cr.sign() < 0) inside = 0;
      if (cr.sign() == 0) inside = -1;
    }
    if (inside == 1) {
      *dist = 0;
      return -1;
    }
    Mpfi best = point_segment_d2(ax, ay, wx[0], wy[0], wx[1 % n], wy[1 % n]);
    for (size_t e = 0; e < n; ++e) {
      const size_t g = (e + 1) % n;
      best = Mpfi::min(best, point_segment_d2(ax, ay, wx[e], wy[e], wx[g], wy[g]));
      best = Mpfi::min(best, point_segment_d2(bx, by, wx[e], wy[e], wx[g], wy[g]));
      best = Mpfi::min(best, point_segment_d2(wx[e], wy[e], ax, ay, bx, by));
      // Proper crossing of the path and the edge.
      const Mpfi d1 = (bx - ax) * (wy[e] - ay) - (by - ay) * (wx[e] - ax);
      const Mpfi d2 = (bx - ax) * (wy[g] - ay) - (by - ay) * (wx[g] - ax);
      const Mpfi d3 = (wx[g] - wx[e]) * (ay - wy[e]) - (wy[g] - wy[e]) * (ax - wx[e]);
      const Mpfi d4 = (wx[g] - wx[e]) * (by - wy[e]) - (wy[g] - wy[e]) * (bx - wx[e]);
      if (d1.sign() * d2.sign() < 0 && d3.sign() * d4.sign() < 0) {
        *dist = 0;
        return -1;
      }
    }
    const Mpfi margin = best - Mpfi(f.radius) * Mpfi(f.radius);
    *dist = std::sqrt(std::max(0.0, best.mid()));
    return margin.sign();
  });
  return sign == 0 ? 2 : sign;
}

/// Penetration of a disc of radius r centred at the rational point c into the object at pose p:
/// r - signed distance (inside the polygon the distance counts negative). Also the nearest edge.
static Mpfi overlap_at(const Frame& f, const QPoint& c, const Pose3& p, int* nearest_edge) {
  const Mpfi th(p.theta), cs = Mpfi::cos(th), sn = Mpfi::sin(th);
  const size_t n = f.vertices.size();
  std::vector<Mpfi> wx, wy;
  for (const auto& v : f.vertices) {
    wx.push_back(cs * Mpfi(v[0]) - sn * Mpfi(v[1]) + Mpfi(p.x));
    wy.push_back(sn * Mpfi(v[0]) + cs * Mpfi(v[1]) + Mpfi(p.y));
  }
  const Mpfi cx(c[0]), cy(c[1]);
  // Inside (every edge's cross product > 0): the distance to the nearest edge line, negated.
  bool inside = true;
  double best_mid = INFINITY;
  for (size_t e = 0; e < n; ++e) {
    const size_t g = (e + 1) % n;
    const Mpfi ex = wx[g] - wx[e], ey = wy[g] - wy[e];
    const Mpfi cr = ex * (cy - wy[e]) - ey * (cx - wx[e]);
    if (cr.sign() <= 0) inside = false;
    const Mpfi d2 = point_segment_d2(cx, cy, wx[e], wy[e], wx[g], wy[g]);
    if (d2.mid() < best_mid) best_mid = d2.mid(), *nearest_edge = static_cast<int>(e);
  }
  // The smallest over all edges, soundly: min of the squared distances.
  Mpfi d2 = point_segment_d2(cx, cy, wx[0], wy[0], wx[1 % n], wy[1 % n]);
  for (size_t e = 1; e < n; ++e) d2 = Mpfi::min(d2, point_segment_d2(cx, cy, wx[e], wy[e], wx[(e + 1) % n], wy[(e + 1) % n]));
  const Mpfi dist = Mpfi::sqrt(d2);
  return inside ? Mpfi(f.radius) + dist : Mpfi(f.radius) - dist;
}

/// The exact collision witness of an approach from a to b: brackets of the entry and exit of
/// the overlap, found by bisection on the interval predicate, and the deepest sampled overlap.
void collision_witness(const Frame& f, const QPoint& a, const QPoint& b, const Pose3& p, Witness& w) {
  auto at = [&](const Q& s) { return QPoint{a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])}; };
  auto sign_at = [&](const Q& s, Mpfi* value, int* edge) {
    int nearest = -1;
    return decide([&] {
      const Mpfi v = overlap_at(f, at(s), p, edge ? edge : &nearest);
      if (value) *value = v;
      return v.sign();
    });
  };
  // A sample inside the overlap (the overlap is an interval of s: the grown object is convex).
  Q inside(-1);
  Mpfi deepest;
  double deepest_mid = -INFINITY;
  for (int m : {64, 1024}) {
    for (int k = 0; k <= m; ++k) {
      Mpfi v;
      int e = -1;
      const Q s(Q(k) / Q(m));
      if (sign_at(s, &v, &e) > 0 && v.mid() > deepest_mid) deepest_mid = v.mid(), deepest = v, inside = s, w.edge = e;
    }
    if (inside >= Q(0)) break;
  }
  if (inside < Q(0)) return;
  w.s = inside.doubleValue();
  w.depth = std::to_string(deepest.lower());
  const Q width = Q(1) / Q(1 << 20);
  auto bracket = [&](Q out, Q in) {  // out: no overlap (or the end), in: overlap
    if (sign_at(out, nullptr, nullptr) > 0) return std::array<std::string, 2>{decimal(out, 8), decimal(out, 8)};
    while (abs(in - out) > width) {
      const Q mid = (in + out) / Q(2);
      const int sg = sign_at(mid, nullptr, nullptr);
      if (sg > 0) in = mid;
      else if (sg < 0) out = mid;
      else break;  // touching, or undecided: stop refining here
    }
    const Q lo = std::min(in, out), hi = std::max(in, out);
    return std::array<std::string, 2>{decimal_down(lo, 8), decimal_up(hi, 8)};
  };
  w.enter = bracket(Q(0), inside);
  w.leave = bracket(Q(1), inside);
}

}  // namespace ics::certify::exact
