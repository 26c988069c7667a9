// Disc moves under the complete criterion: the reachable orientations carried move by move.
#include "ics/planner/complete_moves.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ics::planner {
namespace k = ics::kernel;

namespace {
k::CompleteOptions cage_options(const Options& o) {
  k::CompleteOptions c;
  c.contact_tolerance = o.overlap_tolerance;
  return c;
}
}  // namespace

std::optional<k::ReachableSet> complete_reach(const Scene& scene, const std::array<Vec2, 3>& discs, const Pose& pose,
                                              const Options& o) {
  Scene s = scene;
  s.discs = discs;
  s.object_pose = pose;
  const k::CompleteCage c = k::caged(s, cage_options(o));
  if (!c.caged()) return std::nullopt;
  k::ReachableSet r;
  if (c.whole_circle) r.intervals.push_back({pose.theta - M_PI, pose.theta + M_PI});
  else r.intervals.push_back({c.lo, c.hi});
  return r;
}

namespace {
/// Whether the object's hole, followed from orientation theta, shrinks to nothing somewhere
/// along the move (sampled at 128 fractions; at each, the largest jam margin within 0.05 rad of
/// where the hole was): a closing move that pushes on after the object is held. The walk does not
/// see a squeeze shallower than its merge tolerance, nor one it steps over. At each fraction a
/// short golden section (12 steps: the deepest point to 3e-4 rad, enough to follow the hole) is
/// tried first; a margin it reaches bounds the largest from below, so where that clears the
/// threshold the full one (50 steps) is not needed (it was 15% of a complete plan's time).
bool squeezes(const Scene& s, int disc, const Vec2& to, double theta, double tol, double pinch) {
  Scene at = s;
  const Vec2 from = s.discs[disc];
  // 128 even fractions, and 1 - 2^-j towards the end, where a closing move's hole is smallest.
  std::vector<double> fractions;
  for (int i = 1; i <= 128; ++i) fractions.push_back(i / 128.0);
  for (int j = 8; j <= 30; ++j) fractions.push_back(1 - std::ldexp(1.0, -j));
  std::sort(fractions.begin(), fractions.end());
  for (double f : fractions) {
    at.discs[disc] = from + f * (to - from);
    const k::CompleteSlices sl(at);
    // Before the end, a hole thinner than `pinch` is a near-immobilization on the way (the disc
    // pushes on through it): the exact certificates cannot show the object has room there.
    const double need = f < 1 ? pinch : -tol;
    const double quick = sl.deepest_hole(theta - 0.05, theta + 0.05, 12);
    if (sl.jam_margin(quick) >= need) {
      theta = quick;
      continue;
    }
    theta = sl.deepest_hole(theta - 0.05, theta + 0.05, 50);
    if (sl.jam_margin(theta) < need) return true;
  }
  return false;
}
}  // namespace

bool pinches_on_the_way(const Scene& scene, const std::array<Vec2, 3>& discs, const k::ReachableSet& reach, int disc,
                        const Vec2& to, const Options& o) {
  if (reach.intervals.empty()) return false;
  Scene s = scene;
  s.discs = discs;
  const double diam = k::diameter(s.polygon);
  const double tol = std::max(o.overlap_tolerance * diam, k::scene_rounding(s));
  return squeezes(s, disc, to, 0.5 * (reach.intervals[0][0] + reach.intervals[0][1]), tol, 0.05 * o.slack * diam);
}

CompleteMoveCheck check_move_complete(const Scene& scene, const std::array<Vec2, 3>& discs,
                                      const k::ReachableSet& reach, int disc, const Vec2& to,
                                      const MoveDemand& demand, const Options& o) {
  CompleteMoveCheck out;
  const Vec2 d = to - discs[disc];
  const double length = d.norm();
  if (length == 0.0) {
    out.caged = true;
    out.after = reach;
    return out;
  }
  Scene s = scene;
  s.discs = discs;
  const double diam = k::diameter(s.polygon);
  k::CompleteMotionOptions m;
  m.cage = cage_options(o);
  m.hole_tolerance = o.complete_jam_depth;
  m.record_at = length / diam;
  m.max_travel = length * (1 + std::max(0.0, demand.margin)) / diam;
  // A check needs the event located only to 1e-6 of the move, not to 1e-10 of the diameter.
  m.travel_tolerance = std::max(m.travel_tolerance, 1e-6 * m.max_travel);
  const k::CompleteMaxIcs r = k::max_ics_complete(s, disc, d / length, reach, m);
  out.allowed = r.max_ics;
  out.event = r.event;
  out.caged = r.status == k::MaxIcsStatus::Ok && r.event.kind == k::CompleteMotionEvent::Kind::Limit &&
              !r.reach.intervals.empty();
  if (out.caged && demand.sample_squeezes && r.reach.intervals.size() == 1) {
    // The hole must not vanish on the way (sampled over the move itself, not its margin).
    if (pinches_on_the_way(scene, discs, reach, disc, to, o)) {
      out.caged = false;
      out.event.kind = k::CompleteMotionEvent::Kind::Vanishes;
    }
  }
  if (out.caged) out.after = r.reach;
  return out;
}

}  // namespace ics::planner
