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
}  // namespace

std::optional<k::ReachableSet> start_reach(const k::CompleteCage& start, double theta0) { return set_of(start, theta0); }

std::optional<double> kernel_break(const k::Scene& before, const k::Scene& after, int disc,
                                   const std::optional<k::ReachableSet>& reach) {
  if (!reach) return std::nullopt;
  const k::Vec2 dir = after.discs[disc] - before.discs[disc];
  const double length = dir.norm();
  if (!(length > 0)) return std::nullopt;
  k::CompleteMotionOptions o;
  o.max_travel = length / k::diameter(before.polygon);
  const k::CompleteMaxIcs r = k::max_ics_complete(before, disc, dir, *reach, o);
  if (r.status != k::MaxIcsStatus::Ok || r.event.kind == k::CompleteMotionEvent::Kind::Limit) return std::nullopt;
  return r.max_ics / length;
}

SqueezeCheck check_reachable_parts(const k::Scene& before, const k::Scene& after, int disc, double witness,
                                   std::optional<k::ReachableSet>& reach) {
  SqueezeCheck out;
  if (!reach) return out;
  const k::Vec2 dir = after.discs[disc] - before.discs[disc];
  const double length = dir.norm();
  if (!(length > 0)) return out;  // the disc does not move: the parts do not change
  const double d = k::diameter(before.polygon);
  k::CompleteMotionOptions o;
  o.max_travel = length / d;
  o.record_at = length / d;
  const k::CompleteMaxIcs r = k::max_ics_complete(before, disc, dir, *reach, o);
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
