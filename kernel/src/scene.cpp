// Scene validation and small geometric helpers of the floating-point kernel.
#include "ics/kernel/scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ics::kernel {
namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
std::string idx(const char* name, size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }
}  // namespace

Vec2 rotate(double theta, const Vec2& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
Vec2 to_world(const Pose& pose, const Vec2& p) { return rotate(pose.theta, p) + Vec2(pose.x, pose.y); }
Vec2 to_object(const Pose& pose, const Vec2& q) { return rotate(-pose.theta, q - Vec2(pose.x, pose.y)); }

Vec2 inward_normal(const std::vector<Vec2>& polygon, int e) {
  const Vec2 tau = (polygon[(e + 1) % polygon.size()] - polygon[e]).normalized();
  return {-tau.y(), tau.x()};
}

Vec2 disc_centre_on_edge(const std::vector<Vec2>& polygon, int e, double f, double r, const Pose& pose) {
  const Vec2& a = polygon[e];
  const Vec2& b = polygon[(e + 1) % polygon.size()];
  const Vec2 p = a + f * (b - a) - r * inward_normal(polygon, e);
  return to_world(pose, p);
}

double diameter(const std::vector<Vec2>& polygon) {
  const size_t n = polygon.size();
  double d = 0.0;
  if (n <= 16) {
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) d = std::max(d, (polygon[i] - polygon[j]).squaredNorm());
    return std::sqrt(d);
  }
  // Rotating calipers on a convex counter-clockwise polygon: O(n). The inner loop is bounded
  // so that a polygon that is not convex cannot make it spin.
  size_t j = 1;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    for (size_t guard = 0; guard < n; ++guard) {
      const Vec2& c = polygon[j];
      const Vec2& c1 = polygon[(j + 1) % n];
      if (cross(b - a, c1 - a) > cross(b - a, c - a)) j = (j + 1) % n;
      else break;
    }
    d = std::max({d, (a - polygon[j]).norm(), (b - polygon[j]).norm()});
  }
  return d;
}

double signed_distance(const std::vector<Vec2>& polygon, const Vec2& p) {
  const size_t n = polygon.size();
  bool inside = true;
  double best = INFINITY;
  for (size_t e = 0; e < n; ++e) {
    const Vec2& a = polygon[e];
    const Vec2& b = polygon[(e + 1) % n];
    const Vec2 ab = b - a;
    if (cross(ab, p - a) < 0) inside = false;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).squaredNorm());
  }
  return inside ? -std::sqrt(best) : std::sqrt(best);
}

namespace {
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}
}  // namespace

double segment_polygon_distance(const std::vector<Vec2>& polygon, const Pose& pose, const Vec2& a, const Vec2& b) {
  const Vec2 pa = to_object(pose, a), pb = to_object(pose, b);
  if (signed_distance(polygon, pa) <= 0 || signed_distance(polygon, pb) <= 0) return 0.0;
  double best = INFINITY;
  const size_t n = polygon.size();
  for (size_t e = 0; e < n; ++e) {
    const Vec2& c = polygon[e];
    const Vec2& d = polygon[(e + 1) % n];
    if (segments_cross(pa, pb, c, d)) return 0.0;
    best = std::min({best, point_segment_distance(pa, c, d), point_segment_distance(pb, c, d),
                     point_segment_distance(c, pa, pb)});
  }
  return best;
}

double segment_polygon_clearance(const std::vector<Vec2>& polygon, const Pose& pose, const Vec2& a, const Vec2& b,
                                 double* at_s) {
  const Vec2 pa = to_object(pose, a), pb = to_object(pose, b);
  const size_t n = polygon.size();
  // Inside a convex polygon, minus the distance to the boundary is max_e of the signed distances
  // to the edge lines; along the segment that is convex and piecewise linear in s: its minimum
  // by ternary search (the maximum is taken over all edges, so outside it is only a lower bound,
  // and a positive minimum means the segment stays outside).
  auto depth = [&](double s) {
    const Vec2 p = pa + s * (pb - pa);
    double m = -INFINITY;
    for (size_t e = 0; e < n; ++e) {
      const Vec2& u = polygon[e];
      const Vec2 d = polygon[(e + 1) % n] - u;
      m = std::max(m, cross(p - u, d) / d.norm());  // > 0 on the outer side of edge e
    }
    return m;
  };
  double lo = 0, hi = 1;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (depth(m1) < depth(m2)) hi = m2;
    else lo = m1;
  }
  double s_best = 0.5 * (lo + hi), best = depth(s_best);
  for (double s : {0.0, 1.0})
    if (depth(s) < best) best = depth(s), s_best = s;
  if (best < 0) {
    if (at_s) *at_s = s_best;
    return best;
  }
  // Outside: the distance, attained at an end point or at a vertex's projection.
  double dist = INFINITY, s_at = 0;
  for (size_t e = 0; e < n; ++e) {
    const Vec2& c = polygon[e];
    const Vec2& d = polygon[(e + 1) % n];
    if (segments_cross(pa, pb, c, d)) {
      if (at_s) *at_s = s_best;
      return 0.0;
    }
    const double da = point_segment_distance(pa, c, d), db = point_segment_distance(pb, c, d);
    if (da < dist) dist = da, s_at = 0;
    if (db < dist) dist = db, s_at = 1;
    const Vec2 ab = pb - pa;
    const double t = ab.squaredNorm() > 0 ? std::clamp((c - pa).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double dc = (pa + t * ab - c).norm();
    if (dc < dist) dist = dc, s_at = t;
  }
  if (at_s) *at_s = s_at;
  return dist;
}

std::optional<ValidationError> validate_polygon(const std::vector<Vec2>& poly) {
  const size_t n = poly.size();
  if (n < 3) return ValidationError{"polygon", "needs at least 3 vertices, got " + std::to_string(n)};
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(poly[i].x()) || !std::isfinite(poly[i].y()))
      return ValidationError{idx("polygon", i), "is not a finite number"};
  // Consecutive repeats only: with every turn strictly left and one winding (both checked
  // below) no other vertex can repeat, and the check stays O(n) for 10^5 vertices.
  for (size_t i = 0; i < n; ++i)
    if (poly[i] == poly[(i + 1) % n])
      return ValidationError{"polygon", "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                                            " are repeated"};
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const Vec2& c = poly[(i + 2) % n];
    const double turn = cross(b - a, c - b);
    if (turn == 0.0)
      return ValidationError{"polygon", "vertices " + std::to_string(i) + ", " + std::to_string((i + 1) % n) + ", " +
                                            std::to_string((i + 2) % n) + " are collinear"};
    if (turn < 0.0) {
      double area2 = 0.0;
      for (size_t k = 0; k < n; ++k) area2 += cross(poly[k], poly[(k + 1) % n]);
      if (area2 < 0.0) return ValidationError{"polygon", "vertices are clockwise; list them counter-clockwise"};
      return ValidationError{"polygon", "is not convex (turns clockwise at vertex " + std::to_string((i + 1) % n) + ")"};
    }
  }
  // Left turns at every vertex can still wind more than once: count the passages of the edge
  // direction from the lower half-plane to the upper one (once per turn; no trigonometry).
  int wraps = 0;
  auto upper = [](const Vec2& d) { return d.y() > 0 || (d.y() == 0 && d.x() > 0); };
  for (size_t i = 0; i < n; ++i) {
    const Vec2 u = poly[(i + 1) % n] - poly[i];
    const Vec2 v = poly[(i + 2) % n] - poly[(i + 1) % n];
    if (!upper(u) && upper(v)) ++wraps;
  }
  if (wraps != 1) return ValidationError{"polygon", "is self-intersecting (winds " + std::to_string(wraps) + " times)"};
  return std::nullopt;
}

std::optional<ValidationError> validate_scene(const Scene& s, double relative_tolerance) {
  if (auto e = validate_polygon(s.polygon)) return e;
  if (!std::isfinite(s.disc_radius)) return ValidationError{"disc_radius", "is not a finite number"};
  if (s.disc_radius < 0) return ValidationError{"disc_radius", "must be >= 0"};
  if (!std::isfinite(s.object_pose.x) || !std::isfinite(s.object_pose.y) || !std::isfinite(s.object_pose.theta))
    return ValidationError{"object_pose", "is not finite"};
  const int n = static_cast<int>(s.polygon.size());
  for (size_t i = 0; i < 3; ++i) {
    const int e = s.contact_edges[i];
    if (e < 0 || e >= n)
      return ValidationError{idx("contact_edges", i),
                             "edge " + std::to_string(e) + " out of range 0.." + std::to_string(n - 1)};
    for (size_t j = 0; j < i; ++j)
      if (s.contact_edges[j] == e)
        return ValidationError{"contact_edges", "edge " + std::to_string(e) + " is used twice"};
    if (!std::isfinite(s.discs[i].x()) || !std::isfinite(s.discs[i].y()))
      return ValidationError{idx("discs", i), "is not finite"};
  }
  return disc_overlap(s, relative_tolerance);
}

std::optional<ValidationError> disc_overlap(const Scene& s, double relative_tolerance) {
  const double tol = relative_tolerance * diameter(s.polygon);
  for (size_t i = 0; i < 3; ++i) {
    const double sd = signed_distance(s.polygon, to_object(s.object_pose, s.discs[i]));
    if (sd < s.disc_radius - tol) {
      std::ostringstream os;
      os.precision(6);
      os << "disc " << i << " overlaps the object at its pose by " << (s.disc_radius - sd);
      return ValidationError{idx("discs", i), os.str()};
    }
  }
  return std::nullopt;
}

Scene paper_triangle_scene(double r) {
  Scene s;
  s.polygon = {Vec2(0, 0), Vec2(1, 0), Vec2(0.5, std::sqrt(3.0) / 2)};
  s.disc_radius = r;
  s.object_pose = {0, 0, 0};
  s.contact_edges = {0, 1, 2};
  for (int i = 0; i < 3; ++i) s.discs[i] = disc_centre_on_edge(s.polygon, i, 0.5, r, s.object_pose);
  return s;
}

}  // namespace ics::kernel
