// The complete MaxICS: the largest travel of one disc with the object's component bounded.
#include <algorithm>
#include <cmath>
#include <optional>

#include "complete_internal.hpp"

namespace ics::kernel {

const char* to_string(CompleteMotionEvent::Kind k) {
  switch (k) {
    case CompleteMotionEvent::Kind::Opening: return "opening";
    case CompleteMotionEvent::Kind::Merge: return "merge";
    case CompleteMotionEvent::Kind::Vanishes: return "vanishes";
    case CompleteMotionEvent::Kind::Limit: return "limit";
  }
  return "?";
}

namespace {
constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};

struct Interval {
  double lo, hi;
  /// Fits at the ends in the configuration the interval was found in, when known: the walks
  /// from the ends start from them (a cold fit costs ~15 warm ones; the walks' first fits were
  /// a third of the pool's jam margins fitted cold).
  FitHint at_lo = {}, at_hi = {};
};

/// Result of a walk in theta across one step of the motion.
struct Walk {
  bool pair_failed = false;  ///< a pair margin came within eta of zero at one of the step's ends
  int pair = -1;
  double theta = 0.0;        ///< where the walk stopped
  bool crossed_gap = false;  ///< the jam margin at the step's start was negative somewhere along the walk
  FitHint at_stop = {};      ///< a fit where the jam walk stopped (either end's), when it did
};

/// Walks from `from` in direction sigma for at most `length` radians over the step from
/// configuration `a` to configuration `b`. Fails as soon as a pair margin is within pair_eta of
/// zero at either end (in closed form); with `jam`, stops (success) at the first orientation
/// where the jam margins at both ends are below -wall. Both tests at the two ends decide the
/// whole step: at a fixed orientation the pair margin is concave and the jam margin convex in
/// the travel (docs/math.md, section 7).
Walk walk(const CompleteSlices& a, const CompleteSlices& b, double from, double sigma, double length, double wall,
          double pair_eta, bool jam, int* evaluations, const FitHint* start = nullptr) {
  Walk w;
  double t_pair = INFINITY;
  for (const CompleteSlices* sl : {&a, &b})
    for (int k = 0; k < 3; ++k) {
      const int i = kPairs[k][0], j = kPairs[k][1];
      const double t = sl->pair_margin(i, j, from) <= pair_eta
                           ? 0.0
                           : sl->pair_first_level(i, j, from, sigma, pair_eta, length);
      if (t < t_pair) t_pair = t, w.pair = k;
    }
  const double end = std::min(t_pair, length);
  // A pair apart where the start had no hole (the reachable interval's ends lie a tolerance into
  // the jam band, and the walk's samples can step over a neck only the start has) is a merge:
  // the opening belongs to a hole across the neck.
  auto classify = [&] {
    if (w.pair_failed && !w.crossed_gap) {
      ++*evaluations;
      FitHint h = start ? *start : FitHint{};
      w.crossed_gap = a.jam_margin(w.theta, nullptr, &h) < 0;
    }
  };
  if (!jam) {
    w.pair_failed = t_pair <= length;
    w.theta = from + sigma * end;
    classify();
    return w;
  }
  const complete_detail::JamWalk j =
      complete_detail::walk_jam_joint(a, b, from, sigma, end, -1.05 * wall, 0.05 * wall, evaluations, start, start);
  w.crossed_gap = j.went_negative;
  if (std::isfinite(j.t)) {
    w.theta = from + sigma * j.t;
    w.at_stop = complete_detail::hint_from(j.fit, w.theta);
    return w;
  }
  w.pair_failed = t_pair <= length;
  w.theta = from + sigma * end;
  classify();
  return w;
}

/// Does the hole at some orientation of [lo, hi] last through the step from travel s to s + D?
/// `at(t)` gives the configuration at travel t. At a fixed theta the jam margin f is convex in
/// the travel (docs/math.md, section 7), and it moves by at most the travel (one disc moves, the
/// fit by at most as much). So f stays positive on the step if f(s) + f(s + D) > D, or if f(s + D)
/// > 0 and f(s + 2D) <= f(s + D) (f does not rise past the end: it falls all through the step), or
/// if f(s) >= -band and f(s - D) <= f(s) (it does not fall before the start: it rises all
/// through; an immobilizing start has f(s) = 0 within the tolerance). Otherwise the step may
/// hold a dip of the margin, which shorter steps resolve. Tried at the middle of [lo, hi], then
/// at the deepest points of the holes at both ends of the step (`a`, `b`: the configurations
/// at s and s + D).
template <class At>
bool hole_lasts(const At& at, const CompleteSlices& a, const CompleteSlices& b, double s, double D, double lo,
                double hi, double band, int* evaluations, const FitHint& near = {}) {
  std::optional<CompleteSlices> before, after;
  auto lasts_at = [&](double theta) {
    // From a fit in the interval (its end's, in `a`; no worse than a cold fit where its basis
    // does not hold at theta, 15 times cheaper where it does), then each from the one before.
    FitHint h = near;
    const double j0 = a.jam_margin(theta, nullptr, &h), j1 = b.jam_margin(theta, nullptr, &h);
    *evaluations += 2;
    if (j0 + j1 > D) return true;
    if (j1 > 0) {
      if (!after) after.emplace(at(s + 2 * D));
      ++*evaluations;
      if (after->jam_margin(theta, nullptr, &h) <= j1) return true;
    }
    if (j0 >= -band) {
      if (!before) before.emplace(at(s - D));
      ++*evaluations;
      if (before->jam_margin(theta, nullptr, &h) <= j0) return true;
    }
    return false;
  };
  if (lasts_at(0.5 * (lo + hi))) return true;
  if (hi - lo <= 0) return false;
  auto deepest = [&](const CompleteSlices& sl) {
    *evaluations += 62;  // a golden section of 60 steps
    return sl.deepest_hole(lo, hi, 60);
  };
  return lasts_at(deepest(a)) || lasts_at(deepest(b));
}

/// Radians: the hole scan joins holes closer than this.
constexpr double kNoiseGap = 1e-9;

/// The sub-intervals of [a, b] where the jam margin is >= -eta (the hole, within eta), with the
/// fits at their ends. `start`, when set, is a fit at or near a (its basis is tried first).
std::vector<Interval> holes_in(const CompleteSlices& sl, double a, double b, double eta, int* evaluations,
                               const FitHint& start = {}) {
  std::vector<Interval> out;
  double theta = a;
  FitHint hint = start;  // each walk starts from the fit where the last one stopped
  bool inside = sl.jam_margin(a, nullptr, &hint) >= -eta;
  ++*evaluations;
  double start_theta = a;
  FitHint start_hint = hint;
  for (int guard = 0; guard < 100000 && theta < b; ++guard) {
    // Inside: to where the margin falls to -2 eta; outside: to where it climbs back to -eta
    // (walk_jam stops where sign * margin <= level + tolerance).
    const complete_detail::JamWalk w = inside
        ? complete_detail::walk_jam(sl, theta, +1, b - theta, -2.5 * eta, 0.5 * eta, 1.0, evaluations, &hint,
                                    complete_detail::SecantCheck::Sampled, true)
        : complete_detail::walk_jam(sl, theta, +1, b - theta, 0.5 * eta, 0.5 * eta, -1.0, evaluations, &hint);
    if (!std::isfinite(w.t)) break;
    theta += std::max(w.t, 1e-15);
    hint = complete_detail::hint_from(w.fit, theta);
    if (inside) {
      out.push_back({start_theta, theta, start_hint, hint});
    } else if (!out.empty() && theta - out.back().hi < kNoiseGap) {
      // A band narrower than that between two holes is the margin's rounding near a flat neck
      // (one scan cut 12399 holes there): one hole (conservative, as for shallow bands).
      start_theta = out.back().lo;
      start_hint = out.back().at_lo;
      out.pop_back();
    } else {
      start_theta = theta;
      start_hint = hint;
    }
    inside = !inside;
  }
  if (inside) out.push_back({start_theta, b, start_hint, {}});
  return out;
}

std::vector<Interval> merged(std::vector<Interval> v) {
  std::sort(v.begin(), v.end(), [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  std::vector<Interval> out;
  for (const Interval& x : v) {
    if (!out.empty() && x.lo <= out.back().hi) {
      if (x.hi > out.back().hi) out.back().hi = x.hi, out.back().at_hi = x.at_hi;
    } else {
      out.push_back(x);
    }
  }
  return out;
}
}  // namespace

bool ReachableSet::contains(double theta) const {
  for (const auto& I : intervals) {
    const double t = I[0] + std::fmod(std::fmod(theta - I[0], 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    if (t <= I[1]) return true;
  }
  return false;
}

namespace {
/// The walk of section 4 from the reachable intervals `reach`.
void walk_motion(const Scene& scene, int k, const Vec2& dir, std::vector<Interval> reach,
                 const CompleteMotionOptions& options, CompleteMaxIcs& out);

const char* motion_input_error(const Scene& scene, int k, const Vec2& dir) {
  if (k < 0 || k > 2) return "disc must be 0, 1 or 2";
  if (!std::isfinite(dir.x()) || !std::isfinite(dir.y()) || dir.norm() == 0) return "direction must be finite and non-zero";
  if (validate_polygon(scene.polygon)) return "polygon: not a valid convex polygon";
  return nullptr;
}
}  // namespace

CompleteMaxIcs max_ics_complete(const Scene& scene, int k, const Vec2& dir, const ReachableSet& from,
                                const CompleteMotionOptions& options) {
  CompleteMaxIcs out;
  if (const char* e = motion_input_error(scene, k, dir)) {
    out.message = e;
    return out;
  }
  if (from.intervals.empty()) {
    out.status = MaxIcsStatus::NotCaged;
    out.message = "not caged at the start (complete criterion): no reachable orientation";
    return out;
  }
  std::vector<Interval> reach;
  for (const auto& I : from.intervals) reach.push_back({I[0], I[1]});
  out.status = MaxIcsStatus::Ok;
  walk_motion(scene, k, dir, reach, options, out);
  return out;
}

CompleteMaxIcs max_ics_complete(const Scene& scene, int k, const Vec2& dir, const CompleteMotionOptions& options) {
  CompleteMaxIcs out;
  if (const char* e = motion_input_error(scene, k, dir)) {
    out.message = e;
    return out;
  }
  out.start = caged(scene, options.cage);
  out.evaluations = out.start.evaluations;
  switch (out.start.status) {
    case CompleteStatus::InvalidInput: out.message = out.start.message; return out;
    case CompleteStatus::Collides:
      out.status = MaxIcsStatus::Overlap;
      out.message = out.start.message;
      return out;
    case CompleteStatus::Escapes:
      out.status = MaxIcsStatus::NotCaged;
      out.message = "not caged at the start (complete criterion): " + out.start.message;
      return out;
    case CompleteStatus::Caged: break;
  }
  std::vector<Interval> reach{{out.start.lo, out.start.hi}};
  if (out.start.whole_circle) reach = {{scene.object_pose.theta - M_PI, scene.object_pose.theta + M_PI}};
  out.status = MaxIcsStatus::Ok;
  walk_motion(scene, k, dir, reach, options, out);
  return out;
}

namespace {
void walk_motion(const Scene& scene, int k, const Vec2& dir, std::vector<Interval> reach,
                 const CompleteMotionOptions& options, CompleteMaxIcs& out) {
  const Vec2 v = dir.normalized();
  const double d = kernel::diameter(scene.polygon);
  const double tol_travel = options.travel_tolerance * d, limit = options.max_travel * d;
  const double hole_tol = std::max(options.cage.contact_tolerance * d, scene_rounding(scene));
  const double robust = options.hole_tolerance * d;
  const double pair_tol = scene_rounding(scene);  // a pair margin within this of zero is a pair apart
  const double two_pi = 2 * M_PI;
  const double record = options.record_at > 0 ? std::min(options.record_at * d, limit) : -1.0;
  auto record_reach = [&] {
    out.reach.intervals.clear();
    for (const Interval& I : reach) out.reach.intervals.push_back({I.lo, I.hi});
  };
  double s = 0, step = 0.05 * d;
  // The smallest travel where a step failed: after a failure the steps bisect [s, bound] (a step
  // that succeeds with D is followed by one of half the rest, not by one of 2 D past the bound:
  // 30 steps to the travel tolerance, not 60).
  double bound = INFINITY;
  const CompleteSlices base(scene);
  auto slices_at = [&](double travel) { return base.with_disc(k, scene.discs[k] + travel * v); };
  Walk last_fail;
  bool vanished = false;
  double vanished_theta = 0;  ///< the middle of the reachable interval that vanished
  while (true) {
    if (s >= limit) {
      if (record == limit) record_reach();
      out.max_ics = limit;
      out.event.kind = CompleteMotionEvent::Kind::Limit;
      out.message = "still caged after the largest travel searched";
      return;
    }
    if (s == record) record_reach();
    // Steps land exactly on the recording travel and on the limit.
    const double stop = s < record ? record : limit;
    const double D = std::min(step, stop - s);
    const CompleteSlices sl = slices_at(s), next = slices_at(s + D);
    // The scan takes a jam margin above -band for a hole: a band shallower than that joins the
    // intervals on its sides (conservative: the reachable set only grows). It was 0.01 x the
    // step, and a triangle's band 6.5e-4 deep at the first step (0.065) joined an interval
    // 1.6 rad away whose opening ended the walk at 0.113, below the ICS MaxICS 0.311; now
    // 1e-4 x the step, never below the contact tolerance, and at least the hole tolerance.
    const double band = std::max(robust, std::min(0.01 * D, std::max(hole_tol, 1e-4 * D)));
    // How deep a band must be, at both ends of the step, to stop the extension: about the
    // step's length (as the Lipschitz rule's extension to jam margin -D was, so that at the
    // travel tolerance necks 1e-10 diameters deep are resolved), at most twice the scan's
    // tolerance, never less than the planner's hole tolerance.
    const double wall = std::max(robust, std::min(2 * band, 1.05 * D));
    // Extend each reachable interval, over the step, to the first orientation jammed at both of
    // its ends (there it is jammed throughout: a wall the object cannot pass during the step),
    // checking every pair meets over it at both ends (then throughout).
    std::vector<Interval> ext;
    bool ok = true, lasts = true;
    for (const Interval& I : reach) {
      const Walk inner = walk(sl, next, I.lo, +1, I.hi - I.lo, wall, pair_tol, false, &out.evaluations);
      if (inner.pair_failed) {
        ok = false, last_fail = inner;
        break;
      }
      const double room = two_pi - (I.hi - I.lo);
      const Walk up = walk(sl, next, I.hi, +1, room, wall, pair_tol, true, &out.evaluations,
                           I.at_hi.set ? &I.at_hi : nullptr);
      if (up.pair_failed) {
        ok = false, last_fail = up;
        break;
      }
      const Walk down = walk(sl, next, I.lo, -1, room - (up.theta - I.hi), wall, pair_tol, true, &out.evaluations,
                             I.at_lo.set ? &I.at_lo : nullptr);
      if (down.pair_failed) {
        ok = false, last_fail = down;
        break;
      }
      if (!hole_lasts(slices_at, sl, next, s, D, I.lo, I.hi, band, &out.evaluations, I.at_lo)) {
        ok = false, lasts = false, vanished_theta = 0.5 * (I.lo + I.hi);
        break;
      }
      ext.push_back({down.theta, up.theta, down.at_stop, up.at_stop});
    }
    if (ok) {
      std::vector<Interval> holes;
      for (const Interval& E : merged(ext)) {
        const auto h = holes_in(next, E.lo, E.hi, band, &out.evaluations, E.at_lo);
        holes.insert(holes.end(), h.begin(), h.end());
      }
      // A hole of the extension that meets no reachable interval lies past a jam band the
      // extension crossed (jammed at one end of the step only): reachable only if the band
      // opens, which smaller steps decide. Accepting it here would make it reachable for good, and report its
      // opening as the cage's (the certifier found one: a band 0.03 deep taken for a merge).
      bool crossed = false;
      for (const Interval& h : holes) {
        bool meets = false;
        for (const Interval& I : reach) meets = meets || (h.lo <= I.hi && h.hi >= I.lo);
        crossed = crossed || !meets;
      }
      if (crossed && D > tol_travel) {
        bound = std::min(bound, s + D);
        step = 0.5 * D;
        continue;
      }
      // Every reachable interval must keep a hole: one that shrinks to nothing while another lives
      // on squeezes the object if it is there (after a split it may be in either). The walk had
      // dropped such an interval; the certifier, following it, could not prove a closing move.
      bool lost = false;
      for (size_t i = 0; i < reach.size(); ++i) {
        bool kept = false;
        for (const Interval& h : holes) kept = kept || (h.lo <= ext[i].hi && h.hi >= ext[i].lo);
        if (!kept && !lost) lost = true, vanished_theta = 0.5 * (reach[i].lo + reach[i].hi);
      }
      // A part that splits off and vanishes within one step shows at neither end (a nonagon's
      // hole split and one part vanished in a step of 0.25 of the move; the walk reported the
      // other part's end, 0.04 later). So the holes at the step's middle that meet a reachable
      // interval must each meet one at its end; else shorter steps, down to a squeeze.
      if (!lost && !holes.empty()) {
        const CompleteSlices half = slices_at(s + 0.5 * D);
        for (const Interval& E : merged(ext)) {
          for (const Interval& h : holes_in(half, E.lo, E.hi, band, &out.evaluations, E.at_lo)) {
            bool reachable = false, kept = false;
            for (const Interval& I : reach) reachable = reachable || (h.lo <= I.hi && h.hi >= I.lo);
            for (const Interval& g : holes) kept = kept || (h.lo <= g.hi && h.hi >= g.lo);
            if (reachable && !kept && !lost) lost = true, vanished_theta = 0.5 * (h.lo + h.hi);
          }
        }
      }
      if (holes.empty() || lost) {
        ok = false;
        vanished = true;
      } else {
        s = D == stop - s ? stop : s + D;
        reach = merged(holes);
        ++out.steps;
        // Within the travel tolerance of the bound: past it again (the failure there may have
        // come from a step's longer extension, not from an event), so the walk always ends with
        // a failure at a step no longer than the tolerance, and never crawls up to a bound.
        if (std::isfinite(bound) && bound - s > 2 * tol_travel) {
          step = std::max(0.5 * (bound - s), std::min(2 * D, bound - s));
        } else {
          bound = INFINITY;
          step = 2 * D;
        }
        continue;
      }
    } else {
      vanished = !lasts;
    }
    if (D <= tol_travel) break;
    bound = std::min(bound, s + D);
    step = 0.5 * D;
  }
  out.max_ics = s;
  if (vanished) {
    out.event.kind = CompleteMotionEvent::Kind::Vanishes;
    out.event.theta = vanished_theta;
    out.message = reach.size() > 1 ? "one of the object's reachable holes shrinks to nothing: the object, if there, is squeezed"
                                   : "the hole shrinks to nothing: the object is squeezed";
  } else {
    out.event.kind = last_fail.crossed_gap ? CompleteMotionEvent::Kind::Merge : CompleteMotionEvent::Kind::Opening;
    out.event.theta = last_fail.theta;
    out.event.i = kPairs[last_fail.pair][0];
    out.event.j = kPairs[last_fail.pair][1];
    out.message = std::string(last_fail.crossed_gap ? "the reachable interval merges with one that opens between discs "
                                                    : "the object passes between discs ") +
                  std::to_string(out.event.i) + " and " + std::to_string(out.event.j);
  }
}
}  // namespace

}  // namespace ics::kernel
