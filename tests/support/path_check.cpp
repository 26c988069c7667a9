// Dense sampling of escape paths with direct distances (no code shared with kernel/escape.cpp).
#include "path_check.hpp"

#include <algorithm>
#include <cmath>

namespace ics::oracle {
namespace {
/// Distance from p to the polygon placed at pose (0 inside), by its edges in world coordinates.
double distance_to_placed(const std::vector<kernel::Vec2>& poly, const kernel::Pose& pose, const kernel::Vec2& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<kernel::Vec2> w;
  for (const auto& v : poly) w.push_back({c * v.x() - s * v.y() + pose.x, s * v.x() + c * v.y() + pose.y});
  bool inside = true;
  double best = INFINITY;
  for (size_t i = 0; i < w.size(); ++i) {
    const kernel::Vec2 a = w[i], e = w[(i + 1) % w.size()] - a;
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * e - p).norm());
  }
  return inside ? -best : best;
}
kernel::Vec2 centroid_at(const std::vector<kernel::Vec2>& poly, const kernel::Pose& pose) {
  kernel::Vec2 m = kernel::Vec2::Zero();
  for (const auto& v : poly) m += v;
  m /= static_cast<double>(poly.size());
  return {std::cos(pose.theta) * m.x() - std::sin(pose.theta) * m.y() + pose.x,
          std::sin(pose.theta) * m.x() + std::cos(pose.theta) * m.y() + pose.y};
}
}  // namespace

PathCheck check_path(const kernel::Scene& s, const std::vector<kernel::Pose>& path, double step) {
  PathCheck out;
  out.min_clearance = INFINITY;
  double reach = 0;
  for (const auto& v : s.polygon) reach = std::max(reach, v.norm());
  for (size_t k = 1; k < path.size(); ++k) {
    const kernel::Pose& a = path[k - 1];
    const kernel::Pose& b = path[k];
    const double move = std::hypot(b.x - a.x, b.y - a.y) + reach * std::abs(b.theta - a.theta);
    const long n = std::max(2L, static_cast<long>(std::ceil(move / step)) + 1);
    for (long i = (k == 1 ? 1 : 0); i <= n; ++i) {
      const double l = static_cast<double>(i) / n;
      const kernel::Pose p{a.x + l * (b.x - a.x), a.y + l * (b.y - a.y), a.theta + l * (b.theta - a.theta)};
      for (const auto& q : s.discs) out.min_clearance = std::min(out.min_clearance, distance_to_placed(s.polygon, p, q) - s.disc_radius);
      ++out.samples;
    }
  }
  if (!path.empty()) out.end_distance = (centroid_at(s.polygon, path.back()) - centroid_at(s.polygon, path.front())).norm();
  return out;
}

namespace {
double side(const kernel::Vec2& a, const kernel::Vec2& b, const kernel::Vec2& p) {
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}
}  // namespace

long free_poses_between_discs(const kernel::Scene& s, double theta_lo, double theta_hi, int n) {
  kernel::Vec2 lo = s.discs[0], hi = s.discs[0];
  for (const auto& q : s.discs) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  long free = 0;
  for (int k = 0; k < n; ++k) {
    const double theta = theta_lo + (theta_hi - theta_lo) * k / (n - 1);
    const kernel::Vec2 turned_mean = centroid_at(s.polygon, {0, 0, theta});
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const kernel::Vec2 mean(lo.x() + (hi.x() - lo.x()) * i / (n - 1), lo.y() + (hi.y() - lo.y()) * j / (n - 1));
        const double c0 = side(s.discs[0], s.discs[1], mean), c1 = side(s.discs[1], s.discs[2], mean),
                     c2 = side(s.discs[2], s.discs[0], mean);
        if (!((c0 > 0 && c1 > 0 && c2 > 0) || (c0 < 0 && c1 < 0 && c2 < 0))) continue;
        const kernel::Pose p{mean.x() - turned_mean.x(), mean.y() - turned_mean.y(), theta};
        bool clear = true;
        for (const auto& q : s.discs) clear = clear && distance_to_placed(s.polygon, p, q) > s.disc_radius;
        free += clear;
      }
  }
  return free;
}

}  // namespace ics::oracle
