// Flood fills of free (x, y, theta) cells: the complete-caging oracle.
#include "flood_cage.hpp"

#include <cmath>
#include <queue>
#include <unordered_set>
#include <vector>

namespace ics::oracle {
namespace {
constexpr double kPi = 3.14159265358979323846;

/// Signed distance from p to the convex CCW polygon (negative inside), computed directly.
double signed_distance(const std::vector<kernel::Vec2>& poly, const kernel::Vec2& p) {
  const size_t n = poly.size();
  double inside = -INFINITY, outside = INFINITY;
  bool out = false;
  for (size_t i = 0; i < n; ++i) {
    const kernel::Vec2 a = poly[i], b = poly[(i + 1) % n], e = b - a;
    const double len = e.norm();
    const double line = (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / len;  // > 0: inner side
    inside = std::max(inside, -line);
    if (line < 0) out = true;
    const double t = std::clamp((p - a).dot(e) / (len * len), 0.0, 1.0);
    outside = std::min(outside, (p - (a + t * e)).norm());
  }
  return out ? outside : inside;
}

struct Cell {
  long x, y, t;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y && t == o.t; }
};
struct CellHash {
  size_t operator()(const Cell& c) const {
    return std::hash<long>()(c.x * 73856093L ^ c.y * 19349663L ^ c.t * 83492791L);
  }
};

}  // namespace

FloodResult flood_cage(const kernel::Scene& s, double h, int angle_cells, double escape_radius, long max_cells) {
  FloodResult out;
  const double a = kPi / angle_cells;  // half-size in angle
  const kernel::Vec2 t0(s.object_pose.x, s.object_pose.y);
  const double th0 = s.object_pose.theta;
  auto centre = [&](const Cell& c, kernel::Vec2& t, double& th) {
    t = t0 + 2 * h * kernel::Vec2(static_cast<double>(c.x), static_cast<double>(c.y));
    th = th0 + 2 * a * static_cast<double>(c.t);
  };
  // The smallest clearance minus r over the discs at the cell's centre, and how far a point of
  // the object (in its frame: a disc centre seen from the object) moves within the cell.
  auto clearance = [&](const Cell& c, double* slack) {
    kernel::Vec2 t;
    double th;
    centre(c, t, th);
    const double cs = std::cos(th), sn = std::sin(th);
    double worst = INFINITY, move = 0;
    for (const auto& q : s.discs) {
      const kernel::Vec2 d = q - t;
      const kernel::Vec2 local(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y());
      worst = std::min(worst, signed_distance(s.polygon, local) - s.disc_radius);
      move = std::max(move, std::sqrt(2.0) * h + a * (d.norm() + std::sqrt(2.0) * h));
    }
    *slack = move;
    return worst;
  };
  auto wrap = [&](long t) { return ((t % angle_cells) + angle_cells) % angle_cells; };
  auto dist = [&](const Cell& c) { return 2 * h * std::hypot(static_cast<double>(c.x), static_cast<double>(c.y)); };
  auto fill = [&](bool surely, bool* escaped) {
    struct Item {
      double d;
      Cell c;
      bool operator<(const Item& o) const { return d < o.d; }
    };
    std::priority_queue<Item> queue;
    std::unordered_set<Cell, CellHash> seen;
    auto accept = [&](const Cell& c) {
      double move = 0;
      const double g = clearance(c, &move);
      return surely ? g > move : g > -move;
    };
    const Cell start{0, 0, 0};
    if (!accept(start)) return false;
    queue.push({0, start});
    seen.insert(start);
    while (!queue.empty()) {
      const Cell c = queue.top().c;
      queue.pop();
      if (dist(c) > escape_radius) {
        *escaped = true;
        return true;
      }
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
          for (long dt = -1; dt <= 1; ++dt) {
            if (dx == 0 && dy == 0 && dt == 0) continue;
            if (surely && std::abs(dx) + std::abs(dy) + std::abs(dt) != 1) continue;  // faces only
            const Cell n{c.x + dx, c.y + dy, wrap(c.t + dt)};
            if (seen.count(n)) continue;
            seen.insert(n);
            if (++out.cells > max_cells) return false;
            if (accept(n)) queue.push({dist(n), n});
          }
    }
    *escaped = false;
    return true;
  };
  bool escaped = false;
  if (fill(true, &escaped) && escaped) {
    out.verdict = FloodVerdict::Escapes;
    return out;
  }
  if (fill(false, &escaped) && !escaped) out.verdict = FloodVerdict::Caged;
  return out;
}

}  // namespace ics::oracle
