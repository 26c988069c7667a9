// The floating-point check of every reachable part of the object's hole (complete criterion).
#include "squeeze_check.hpp"

#include <cmath>

namespace ics::certify::complete {
namespace k = ics::kernel;

namespace {
std::optional<k::ReachableSet> set_of(const k::CompleteCage& c, double theta) {
  if (!c.caged()) return std::nullopt;
  k::ReachableSet r;
  if (c.whole_circle) r.intervals.push_back({theta - M_PI, theta + M_PI});
  else r.intervals.push_back({c.lo, c.hi});
  return r;
}

/// The kernel's walk of disc k's move from `reach`, as far as the move goes (the set at its end
/// recorded); none when the disc does not move. `length`: the move's.
std::optional<k::CompleteMaxIcs> walk_move(const k::Scene& before, const k::Scene& after, int disc,
                                           const k::ReachableSet& reach, double& length) {
  const k::Vec2 dir = after.discs[disc] - before.discs[disc];
  length = dir.norm();
  if (!(length > 0)) return std::nullopt;
  k::CompleteMotionOptions o;
  o.max_travel = o.record_at = length / k::diameter(before.polygon);
  return k::max_ics_complete(before, disc, dir, reach, o);
}
}  // namespace

std::optional<k::ReachableSet> start_reach(const k::CompleteCage& start, double theta0) { return set_of(start, theta0); }

std::optional<double> kernel_break(const k::Scene& before, const k::Scene& after, int disc,
                                   const std::optional<k::ReachableSet>& reach) {
  double length = 0;
  const std::optional<k::CompleteMaxIcs> r = reach ? walk_move(before, after, disc, *reach, length) : std::nullopt;
  if (!r || r->status != k::MaxIcsStatus::Ok || r->event.kind == k::CompleteMotionEvent::Kind::Limit)
    return std::nullopt;
  return r->max_ics / length;
}

SqueezeCheck check_reachable_parts(const k::Scene& before, const k::Scene& after, int disc, double witness,
                                   std::optional<k::ReachableSet>& reach) {
  SqueezeCheck out;
  double length = 0;
  const std::optional<k::CompleteMaxIcs> walked = reach ? walk_move(before, after, disc, *reach, length) : std::nullopt;
  if (!walked) return out;  // no set, or the disc does not move: the parts do not change
  const k::CompleteMaxIcs& r = *walked;
  if (r.status == k::MaxIcsStatus::Ok && r.event.kind == k::CompleteMotionEvent::Kind::Limit) {
    reach = r.reach;
    return out;
  }
  if (r.status == k::MaxIcsStatus::Ok && r.event.kind == k::CompleteMotionEvent::Kind::Vanishes) {
    out.squeezed = true;
    out.s = r.max_ics / length;
    out.theta = r.event.theta;
    return out;
  }
  out.restarted = true;
  reach = set_of(k::hole_interval(after, witness), witness);
  return out;
}

}  // namespace ics::certify::complete
