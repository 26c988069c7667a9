// Disc moves under the complete criterion: the reachable orientations carried move by move.
#include "ics/planner/complete_moves.hpp"

#include <algorithm>
#include <cmath>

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

CompleteMoveCheck check_move_complete(const Scene& scene, const std::array<Vec2, 3>& discs,
                                      const k::ReachableSet& reach, int disc, const Vec2& to, double margin,
                                      const Options& o) {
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
  m.max_travel = length * (1 + std::max(0.0, margin)) / diam;
  // A check needs the event located only to 1e-6 of the move, not to 1e-10 of the diameter.
  m.travel_tolerance = std::max(m.travel_tolerance, 1e-6 * m.max_travel);
  const k::CompleteMaxIcs r = k::max_ics_complete(s, disc, d / length, reach, m);
  out.allowed = r.max_ics;
  out.event = r.event;
  out.caged = r.status == k::MaxIcsStatus::Ok && r.event.kind == k::CompleteMotionEvent::Kind::Limit &&
              !r.reach.intervals.empty();
  if (out.caged) out.after = r.reach;
  return out;
}

}  // namespace ics::planner
