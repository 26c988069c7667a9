// Escape witnesses: through the hole to an opening, then out between the separated pair.
#include "ics/kernel/escape.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "complete_internal.hpp"

namespace ics::kernel {

const char* to_string(EscapeStatus s) {
  switch (s) {
    case EscapeStatus::Found: return "found";
    case EscapeStatus::Caged: return "caged";
    case EscapeStatus::NotFound: return "not_found";
    case EscapeStatus::InvalidInput: return "invalid_input";
    case EscapeStatus::Collides: return "collides";
  }
  return "?";
}

namespace {
double pose_clearance(const Scene& s, const Pose& p) {
  double c = INFINITY;
  for (const Vec2& q : s.discs) c = std::min(c, signed_distance(s.polygon, to_object(p, q)) - s.disc_radius);
  return c;
}
Pose lerp(const Pose& a, const Pose& b, double l) {
  return {a.x + l * (b.x - a.x), a.y + l * (b.y - a.y), a.theta + l * (b.theta - a.theta)};
}
}  // namespace

double segment_clearance(const Scene& scene, const Pose& a, const Pose& b, double stop_below) {
  double rho = 0;
  for (const Vec2& v : scene.polygon) rho = std::max(rho, v.norm());
  // No point of the object moves faster than this per unit of the segment's parameter.
  const double speed = std::hypot(b.x - a.x, b.y - a.y) + rho * std::abs(b.theta - a.theta);
  double l = 0, worst = INFINITY;
  for (int guard = 0; guard < 2000000; ++guard) {
    const double c = pose_clearance(scene, lerp(a, b, l));
    worst = std::min(worst, c);
    if (c < stop_below || c <= 0 || speed == 0 || l >= 1) return worst;
    l = std::min(1.0, l + c / speed);
  }
  // Out of steps before the end (a long slide through a gap of ~1e-9): the rest is unchecked.
  // (Returning the smallest clearance seen here passed a segment through a disc: the certifier's
  // escape witness on the unit triangle with r = 1/10, caught by the CLI test's sampler.)
  return -INFINITY;
}

namespace {
struct Waypoint {
  Vec2 tau;
  double theta;
};

struct Builder {
  const Scene& scene;
  const CompleteSlices& sl;
  double d, need;  // diameter, required clearance
  double touch;    // an overlap the complete test takes for a contact (its contact tolerance)
  double far;      // how far the last leg goes

  /// The scene pose of a waypoint; the object's own pose exactly for the start (tau = 0 at theta_0).
  Pose pose(const Waypoint& w) const {
    if (w.tau == Vec2::Zero() && w.theta == scene.object_pose.theta) return scene.object_pose;
    return sl.scene_pose(w.tau, w.theta);
  }
  bool ok(const Waypoint& a, const Waypoint& b) const {
    const Pose pa = pose(a), pb = pose(b);
    if (pose_clearance(scene, pa) >= need) return segment_clearance(scene, pa, pb, need) >= need;
    // Leaving a contact (the object's own pose may touch a disc): checked from the first
    // parameter 2^-k where the clearance exceeds `need`, sampled at 2^-m before it.
    double l = 0.5;
    while (l > 1e-15 && pose_clearance(scene, lerp(pa, pb, l)) >= need) l *= 0.5;
    l *= 2;
    if (l > 0.5 || pose_clearance(scene, lerp(pa, pb, l)) < need) return false;
    for (double m = 0.5 * l; m > 1e-15; m *= 0.5)
      if (pose_clearance(scene, lerp(pa, pb, m)) < -touch) return false;
    return segment_clearance(scene, lerp(pa, pb, l), pb, need) >= need;
  }
  /// The hole's centre at theta: all three C-obstacles at the same offset distance.
  /// In the hole every disc is at the fit's offset there; past an opening the check matters.
  bool centre(double theta, Vec2* tau) const {
    OffsetFit f;
    if (!(sl.jam_margin(theta, &f) > need)) return false;
    *tau = rotate(theta, f.u);
    return sl.clearance(*tau, theta) > need;
  }
  /// Centres from theta a to theta b, halving where a segment fails the check.
  bool follow(double a, const Vec2& ta, double b, const Vec2& tb, int depth, std::vector<Waypoint>& out) const {
    if (ok({ta, a}, {tb, b})) {
      out.push_back({tb, b});
      return true;
    }
    if (std::abs(b - a) < 1e-9) {
      // The centre jumps (the fit's minimiser moves discontinuously where its basis changes):
      // across the slice at a, straight or by a grid search, then the tiny turn.
      std::vector<Waypoint> across;
      bool joined = ok({ta, a}, {tb, a});
      if (joined) across.push_back({tb, a});
      for (int n : {256, 1024})
        if (!joined) joined = grid(a, ta, n, across, &tb);
      if (!joined || !ok({tb, a}, {tb, b})) return false;
      out.insert(out.end(), across.begin(), across.end());
      out.push_back({tb, b});
      return true;
    }
    if (depth > 60) return false;
    const double m = 0.5 * (a + b);
    Vec2 tm = Vec2::Zero();
    if (!centre(m, &tm)) return false;
    return follow(a, ta, m, tm, depth + 1, out) && follow(m, tm, b, tb, depth + 1, out);
  }
  /// Out between the separated pair (i, j) at theta from tau: to the point of the pair fit (its
  /// line across the gap is free of both obstacles) and along that line away from the third.
  bool through_gap(double theta, int i, int j, const Vec2& from, std::vector<Waypoint>& out) const {
    const OffsetFit f = sl.fit(theta, {i, j});
    if (!(f.s - sl.radius() > need)) return false;
    // The normal of the separating line: the gradient of sd(q_i - u) at the fit's u.
    const Vec2 qi = rotate(-theta, sl.discs()[i]);
    const double h = 1e-7 * d;
    auto sdi = [&](const Vec2& u) { return signed_distance(sl.polygon(), qi - u); };
    Vec2 grad(sdi(f.u + Vec2(h, 0)) - sdi(f.u - Vec2(h, 0)), sdi(f.u + Vec2(0, h)) - sdi(f.u - Vec2(0, h)));
    if (grad.norm() == 0) return false;
    grad.normalize();
    const Vec2 along_u(-grad.y(), grad.x());
    const Vec2 gap = rotate(theta, f.u), along = rotate(theta, along_u);
    // Onto the line at the gap point or at the start's projection on it, then along it.
    const double proj = (from - gap).dot(along);
    for (double sign : {1.0, -1.0})
      for (double a : {0.0, proj, 0.5 * proj}) {
        const Waypoint on{gap + a * along, theta}, out_far{gap + sign * far * along, theta};
        if (ok({from, theta}, on) && ok(on, out_far)) {
          out.push_back(on);
          out.push_back(out_far);
          return true;
        }
      }
    return false;
  }
  /// A grid search of the slice at theta: surely free cells (clearance at the centre above the
  /// half-diagonal) joined across faces, from `from` to a cell `far` away; then shortcuts.
  /// With `to`: a path to that point instead (its cell is the goal, the point is appended).
  bool grid(double theta, const Vec2& from, int n, std::vector<Waypoint>& out, const Vec2* to = nullptr) const {
    // Every C-obstacle lies in the disc `bound` around the origin: a cell outside it leaves
    // radially without meeting one.
    double rc = 0;
    for (const Vec2& v : sl.polygon()) rc = std::max(rc, v.norm());
    double bound = 0;
    for (const Vec2& q : sl.discs()) bound = std::max(bound, q.norm() + rc + sl.radius());
    const Vec2 centre = Vec2::Zero();
    const double half = std::max(bound, (from - centre).norm()) + 0.05 * bound, h = 2 * half / n;
    auto centre_of = [&](int ix, int iy) -> Vec2 { return centre + Vec2(-half + (ix + 0.5) * h, -half + (iy + 0.5) * h); };
    std::vector<int> parent(static_cast<size_t>(n) * n, -2);
    std::vector<char> free_cell(static_cast<size_t>(n) * n, -1);
    auto is_free = [&](int ix, int iy) {
      char& c = free_cell[static_cast<size_t>(iy) * n + ix];
      if (c < 0) c = sl.clearance(centre_of(ix, iy), theta) > need + 0.7072 * h;
      return c == 1;
    };
    const int sx = std::clamp(static_cast<int>((from.x() - centre.x() + half) / h), 0, n - 1);
    const int sy = std::clamp(static_cast<int>((from.y() - centre.y() + half) / h), 0, n - 1);
    // The start: the nearest surely free cell reachable by a checked segment.
    int start = -1;
    for (int ring = 0; ring < n / 2 && start < 0; ++ring)
      for (int dx = -ring; dx <= ring && start < 0; ++dx)
        for (int dy = -ring; dy <= ring && start < 0; ++dy) {
          if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
          const int ix = sx + dx, iy = sy + dy;
          if (ix < 0 || iy < 0 || ix >= n || iy >= n) continue;
          if (is_free(ix, iy) && ok({from, theta}, {centre_of(ix, iy), theta})) start = iy * n + ix;
        }
    if (start < 0) return false;
    std::deque<int> queue{start};
    parent[start] = -1;
    int goal = -1;
    while (!queue.empty() && goal < 0) {
      const int c = queue.front();
      queue.pop_front();
      const int cx = c % n, cy = c / n;
      if (to ? (centre_of(cx, cy) - *to).lpNorm<Eigen::Infinity>() <= 0.5 * h : (centre_of(cx, cy) - centre).norm() > bound + h) {
        goal = c;
        break;
      }
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& o : nb) {
        const int x = cx + o[0], y = cy + o[1];
        if (x < 0 || y < 0 || x >= n || y >= n) continue;
        const int id = y * n + x;
        if (parent[id] != -2 || !is_free(x, y)) continue;
        parent[id] = c;
        queue.push_back(id);
      }
    }
    if (goal < 0) return false;
    std::vector<Vec2> cells;
    for (int c = goal; c >= 0; c = parent[c]) cells.push_back(centre_of(c % n, c / n));
    std::reverse(cells.begin(), cells.end());
    if (to) {
      cells.push_back(*to);
    } else {  // radially out from the last cell, to `far` from the start
      const Vec2 last = cells.back(), dir = (last - centre).normalized();
      cells.push_back(last + (far + (from - last).norm()) * dir);
    }
    // Shortcuts: from each kept point, the farthest later cell reachable by a checked segment.
    Vec2 cur = from;
    size_t k = 0;
    while (k < cells.size()) {
      size_t lo = k, hi = cells.size() - 1;
      if (!ok({cur, theta}, {cells[hi], theta})) {
        while (hi - lo > 1) {
          const size_t mid = (lo + hi) / 2;
          if (ok({cur, theta}, {cells[mid], theta})) lo = mid;
          else hi = mid;
        }
        hi = lo;
      }
      out.push_back({cells[hi], theta});
      cur = cells[hi];
      k = hi + 1;
    }
    return true;
  }
  bool leave(double theta, const Vec2& from, int i, int j, std::vector<Waypoint>& out) const {
    if (i >= 0 && through_gap(theta, i, j, from, out)) return true;
    for (int n : {256, 1024}) {
      std::vector<Waypoint> g;
      if (grid(theta, from, n, g)) {
        out.insert(out.end(), g.begin(), g.end());
        return true;
      }
    }
    return false;
  }
};
}  // namespace

EscapePath escape_path(const Scene& scene, const EscapeOptions& options) {
  EscapePath out;
  out.cage = caged(scene, options.cage);
  out.reason = out.cage.reason;
  switch (out.cage.status) {
    case CompleteStatus::InvalidInput: out.message = out.cage.message; return out;
    case CompleteStatus::Collides:
      out.status = EscapeStatus::Collides;
      out.message = out.cage.message;
      return out;
    case CompleteStatus::Caged:
      out.status = EscapeStatus::Caged;
      out.message = "caged (complete criterion): no escape exists";
      return out;
    case CompleteStatus::Escapes: break;
  }
  const CompleteSlices sl(scene);
  const double d = sl.diameter();
  double spread = 0;
  for (const Vec2& q : sl.discs()) spread = std::max(spread, q.norm());
  const double rounding = scene_rounding(scene);
  // Leaving the object's pose, a contact counts as the complete test counts it: a plan written
  // 1e6 away in doubles touches with overlaps of ~1e-11 (its rounding), which the scene's own
  // rounding in a frame at the object (1e-16) took for a collision: no path left it.
  const double touch = std::max(options.cage.contact_tolerance * d, rounding);
  Builder b{scene, sl, d, std::max(options.min_clearance * d, 4 * rounding), touch,
            options.distance * d + spread + sl.radius()};
  const double theta0 = scene.object_pose.theta;
  std::vector<Waypoint> w{{Vec2::Zero(), theta0}};
  bool built = false;
  if (out.cage.reason == EscapeReason::Opening) {
    // To the centre of the hole at the object's orientation, once: straight, or by a grid search
    // of the slice.
    Vec2 c0 = Vec2::Zero();
    bool to_centre = b.centre(theta0, &c0);
    if (to_centre) {
      to_centre = b.ok(w[0], {c0, theta0});
      if (to_centre) w.push_back({c0, theta0});
      for (int n : {256, 1024})
        if (!to_centre) to_centre = b.grid(theta0, Vec2::Zero(), n, w, &c0);
    }
    const size_t approach = w.size();
    // Then through an opening end: the upper one first, then the lower one when both open.
    std::vector<bool> ends;
    if (out.cage.upper.kind == HoleEnd::Kind::Opening) ends.push_back(true);
    if (out.cage.lower.kind == HoleEnd::Kind::Opening) ends.push_back(false);
    for (const bool upper : ends) {
      if (built || !to_centre) break;
      const HoleEnd& e = upper ? out.cage.upper : out.cage.lower;
      const double sigma = upper ? 1.0 : -1.0;
      // Past the opening: where both the hole's centre and the gap have the most room first, then
      // the others (a sliver triangle whose hole opens 0.03 rad below and 0.05 above its pose was
      // "not found": the hole's centre, followed to the roomiest orientation past either end,
      // met a disc).
      std::vector<std::pair<double, double>> past;  // (room, theta)
      int evaluations = 0;
      for (double delta : {1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3}) {
        const double t = e.theta + sigma * delta;
        // Past the opening the fit's minimiser may rest on two discs only and lie inside the third:
        // the centre must be free, and the jam margin not dip far below it on the way there.
        Vec2 c = Vec2::Zero();
        if (!b.centre(t, &c)) break;
        const double here = std::min(-sl.pair_margin(e.i, e.j, t), sl.clearance(c, t));
        if (!(here > 0)) continue;
        const auto walk = complete_detail::walk_jam(sl, e.theta, sigma, delta, std::max(b.need, 0.25 * here), 0.0, 1.0,
                                                    &evaluations);
        if (!std::isfinite(walk.t)) past.push_back({here, t});
      }
      std::sort(past.begin(), past.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
      for (const auto& [room, theta_x] : past) {
        Vec2 cx = Vec2::Zero();
        if (!b.centre(theta_x, &cx)) continue;
        w.erase(w.begin() + static_cast<std::ptrdiff_t>(approach), w.end());
        built = b.follow(theta0, c0, theta_x, cx, 0, w) && b.leave(theta_x, cx, e.i, e.j, w);
        if (built) break;
      }
    }
  } else {
    const int i = out.cage.reason == EscapeReason::PairApart ? out.cage.lower.i : -1;
    const int j = out.cage.reason == EscapeReason::PairApart ? out.cage.lower.j : -1;
    built = b.leave(theta0, Vec2::Zero(), i, j, w);
  }
  if (!built) {
    out.status = EscapeStatus::NotFound;
    out.message = "not caged (" + out.cage.message + "), but no escape path passed the check";
    return out;
  }
  out.clearance = INFINITY;
  for (size_t k = 0; k < w.size(); ++k) {
    out.path.push_back(k == 0 ? scene.object_pose : b.pose(w[k]));
    if (k > 1) out.clearance = std::min(out.clearance, segment_clearance(scene, out.path[k - 1], out.path[k]));
    if (k > 0) out.length += (w[k].tau - w[k - 1].tau).norm();
  }
  out.status = EscapeStatus::Found;
  // "escapes: " once (the test's opening message starts with it; "escapes: escapes: ..." it said).
  out.message = out.cage.message.rfind("escapes: ", 0) == 0 ? out.cage.message : "escapes: " + out.cage.message;
  return out;
}

}  // namespace ics::kernel
