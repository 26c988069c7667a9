// The walk over a plan: approach steps, the start, then each caged step through the filter and,
// when it cannot decide, the exact path; pose warnings along the way.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "approach_check.hpp"
#include "complete_walk.hpp"
#include "exact_step.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "interval_filter.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify {
using namespace exact;

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Certified: return "certified";
    case Verdict::Critical: return "critical";
    case Verdict::Undecided: return "undecided";
    case Verdict::Refuted: return "refuted";
  }
  return "?";
}

std::string fraction_text(double s) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, s);
    const double shown = std::strtod(buf, nullptr);
    if ((shown < 1 || !(s < 1)) && (shown > 0 || !(s > 0))) break;
  }
  return buf;
}

int exit_status(Verdict v) {
  switch (v) {
    case Verdict::Certified: return 0;
    case Verdict::Critical: return 3;
    case Verdict::Undecided: return 4;
    case Verdict::Refuted: return 1;
  }
  return 1;
}

const char* to_string(DecidedBy d) { return d == DecidedBy::Filter ? "filter" : "exact"; }

namespace {
Verdict worse(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

/// Complete criterion: the paper's exact certifier decided steps [0, k) (`by_ics`: certified or
/// critical there, refuted or undecided at k), the complete criterion's certificates the rest,
/// from the plan's recorded pose before step k. Sound: the object is in the ICS region R of the
/// discs at step k's start (the paper's certificate); R is connected (its slices are the triangles
/// T(theta) of one arc, docs/math.md section 2) and free (each disc on the free side of its edge's
/// supporting line misses the convex object); so a recorded pose proven in R (its three gaps >= 0,
/// exactly) lies in the object's component, and the complete walk may start from it. Unset when
/// the pose is missing or outside R, or the walk does not certify from it.
std::optional<Report> paper_then_complete(const io::PlanSpec& plan, const Report& by_ics, const CertifyOptions& options) {
  if (!by_ics.first_failure || !caged(by_ics.start)) return std::nullopt;
  const size_t k = static_cast<size_t>(*by_ics.first_failure);
  if (k == 0 || k >= plan.steps.size() || plan.steps[k - 1].approach || !plan.steps[k - 1].object_pose)
    return std::nullopt;
  for (size_t i = 0; i < k; ++i)
    if (!caged(by_ics.steps[i].verdict)) return std::nullopt;
  io::PlanSpec from_k = plan;
  std::array<io::Point, 3> texts = *plan.scene.discs;
  for (size_t i = 0; i < k; ++i) texts[plan.steps[i].disc] = plan.steps[i].to;
  from_k.scene.discs = texts;
  from_k.scene.object_pose = *plan.steps[k - 1].object_pose;
  const std::array<QPoint, 3> q = disc_centres(from_k.scene);
  const Pose3 pose = pose_of(from_k.scene.object_pose);
  try {
    const Frame ics_frame = make_frame(plan.scene, true);
    for (int d = 0; d < 3; ++d) {
      double approx = 0;
      const int sg = pose_gap_sign(ics_frame, q[d], d, pose, &approx);
      if (sg != 0 && sg != 1) return std::nullopt;  // outside R, or undecided (2)
    }
    Report tail;
    tail.criterion = kernel::Criterion::Complete;
    tail.exact_only = options.exact_only;
    tail.steps.assign(by_ics.steps.begin(), by_ics.steps.begin() + static_cast<long>(k));
    CertifyOptions boxes = options;
    boxes.ics_first = false;
    boxes.progress = nullptr;
    complete::certify_caged_steps(from_k, make_frame(plan.scene, false), q, k, tail, boxes);
    if (!caged(tail.verdict) || tail.start != Verdict::Certified) return std::nullopt;
    Report out = tail;
    out.start = by_ics.start;
    out.start_witness = by_ics.start_witness;
    for (size_t i = 0; i < k; ++i) {
      out.verdict = worse(out.verdict, by_ics.steps[i].verdict);
      if (by_ics.steps[i].approach) continue;
      if (by_ics.steps[i].decided_by == DecidedBy::Filter) ++out.filtered_steps;
      else ++out.exact_steps;
      if (by_ics.steps[i].filter_fallback) ++out.filter_fallbacks;
    }
    out.verdict = worse(out.verdict, out.start);
    out.pose_warnings.clear();
    for (int w : by_ics.pose_warnings)
      if (w < static_cast<int>(k)) out.pose_warnings.push_back(w);
    for (int w : tail.pose_warnings)
      if (w >= static_cast<int>(k)) out.pose_warnings.push_back(w);
    out.note = "steps 0 to " + std::to_string(k - 1) +
               " decided by the paper's criterion, exactly (an ICS region is inescapable); from step " +
               std::to_string(k) + " on by the complete criterion's certificates, from the plan's pose after step " +
               std::to_string(k - 1) + " (proven exactly inside the ICS region there, so in the object's component)";
    return out;
  } catch (const io::InputError&) {
    return std::nullopt;  // no ICS frame, or the complete walk cannot start there
  }
}
}  // namespace

Report certify_plan(const io::PlanSpec& plan, const std::function<void(size_t, size_t)>& progress) {
  CertifyOptions options;
  options.progress = progress;
  return certify_plan(plan, options);
}

Report certify_plan(const io::PlanSpec& plan, const CertifyOptions& options) {
  const auto& progress = options.progress;
  Report rep;
  rep.exact_only = options.exact_only;
  rep.criterion = options.criterion ? *options.criterion
                  : plan.criterion == "complete" ? kernel::Criterion::Complete
                                                 : kernel::Criterion::Ics;
  const bool complete = rep.criterion == kernel::Criterion::Complete;
  // Set when the paper's criterion cages every step exactly but with zero margin somewhere.
  std::optional<Report> ics_critical;
  if (complete && options.ics_first) {
    // An ICS region is inescapable: a plan the paper's criterion certifies (exactly) keeps the
    // object caged under the complete one too. Tried first: it is fast and exact, also where
    // the complete certificates would need margins below a double's resolution.
    CertifyOptions ics = options;
    ics.criterion = kernel::Criterion::Ics;
    ics.progress = nullptr;
    try {
      Report by_ics = certify_plan(plan, ics);
      if (by_ics.verdict == Verdict::Certified) {  // positive ICS margins: positive complete ones
        by_ics.criterion = kernel::Criterion::Complete;
        by_ics.by_paper_certifier = true;
        by_ics.note = "decided by the paper's criterion, exactly: an ICS region is inescapable";
        if (progress) progress(plan.steps.size(), plan.steps.size());
        return by_ics;
      }
      if (by_ics.verdict == Verdict::Critical) {
        ics_critical = std::move(by_ics);
      } else if (std::optional<Report> mixed = paper_then_complete(plan, by_ics, options)) {
        if (progress) progress(plan.steps.size(), plan.steps.size());
        return *mixed;
      }
    } catch (const io::InputError&) {
      // No ICS frame (contact normals that do not span) or no ICS cage at the start: the
      // complete certificates alone.
    }
  }
  if (ics_critical) {
    // Caged at every instant (exactly, by the paper's criterion), with zero ICS margin at some
    // step: a move that closes exactly onto immobilization, say, where the object's hole is a
    // point under either criterion. The box certificates may show positive complete margins
    // throughout (certified); where they cannot (they never prove a hole of zero size), the
    // exact answer stands: caged, critical. Never refuted: that would contradict an exact cage.
    CertifyOptions boxes = options;
    boxes.ics_first = false;
    boxes.escape_paths = false;
    Report by_boxes = certify_plan(plan, boxes);
    if (by_boxes.verdict == Verdict::Certified) return by_boxes;
    Report& r = *ics_critical;
    r.criterion = kernel::Criterion::Complete;
    r.by_paper_certifier = true;
    std::string steps;
    for (const StepReport& st : r.steps)
      if (st.verdict == Verdict::Critical) steps += (steps.empty() ? "" : ", ") + std::to_string(st.index);
    r.note = "decided by the paper's criterion, exactly: caged at every instant (an ICS region is inescapable), "
             "with zero margin " + (steps.empty() ? std::string("at the start") : "in step(s) " + steps) +
             "; the complete criterion's certificates show no positive margin there";
    if (progress) progress(plan.steps.size(), plan.steps.size());
    return r;
  }
  const Frame f = make_frame(plan.scene, !complete);
  std::optional<StepFilter> filter;
  if (!options.exact_only && !complete) try {
      filter.emplace(f);
    } catch (const Undecided&) {
      // Coordinates whose differences leave the doubles' range: the exact path alone.
    }
  std::array<QPoint, 3> q = disc_centres(plan.scene);
  const Pose3 nominal = pose_of(plan.scene.object_pose);
  size_t i = 0;
  // Approach steps: the moving disc keeps clear of the object at its nominal pose.
  for (; i < plan.steps.size() && plan.steps[i].approach; ++i) {
    const auto& st = plan.steps[i];
    StepReport sr;
    sr.index = static_cast<int>(i);
    sr.approach = true;
    const QPoint to{rational(st.to[0].text), rational(st.to[1].text)};
    double dist = 0;
    const int clear = approach_clearance(f, q[st.disc], to, nominal, &dist);
    sr.min_margin = dist - f.radius.doubleValue();
    if (clear == 0) {
      // Touching the object (exactly), never overlapping it: an approach from a grasp's contact.
      // Contacts are allowed (the caged steps start and end in them), so it is clear.
      sr.min_margin = 0;
    } else if (clear != 1) {
      // A collision (-1), or a contact that intervals cannot tell from one (2: undecided).
      sr.verdict = clear < 0 ? Verdict::Refuted : Verdict::Undecided;
      Witness w;
      w.kind = clear < 0 ? "collision" : "undecided-collision";
      w.amount = -sr.min_margin;
      w.s = 1;
      collision_witness(f, q[st.disc], to, nominal, w);
      if (clear == 2)
        w.note = "the disc comes within the rounding of the object's pose: intervals at 16384 bits cannot tell a "
                 "contact from an overlap";
      const double ax = q[st.disc][0].doubleValue(), ay = q[st.disc][1].doubleValue();
      w.disc_x = ax + w.s * (to[0].doubleValue() - ax);
      w.disc_y = ay + w.s * (to[1].doubleValue() - ay);
      sr.witness = w;
    }
    q[st.disc] = to;
    rep.steps.push_back(sr);
    if (!caged(sr.verdict) && !rep.first_failure) rep.first_failure = sr.index;
    rep.verdict = worse(rep.verdict, sr.verdict);
  }
  const bool had_approach = i > 0;
  if (complete) {
    // The complete criterion: certificates of boxes of (theta, s) (complete_walk.cpp).
    complete::certify_caged_steps(plan, f, q, i, rep, options);
    return rep;
  }
  // The start: the nominal pose lies in the cage, which is an ICS region.
  if (filter && filter->start_caged(q, nominal)) {
    // Decided by intervals: caged with positive margins and the pose strictly inside.
  } else {
    std::array<P2, 3> qe;
    for (int d = 0; d < 3; ++d) qe[d] = expr(q[d]);
    const Family fam = family(f, qe, -1, {Ex(0), Ex(0)});
    const Evaluation e = evaluate(fam, Ex(0));
    Witness w;
    bool inside = true;
    double worst_gap = INFINITY;
    for (int d = 0; d < 3; ++d) {
      double g = 0;
      const int sg = pose_gap_sign(f, q[d], d, nominal, &g);
      worst_gap = std::min(worst_gap, g);
      if (sg < 0) inside = false;  // 0: touching, the pose is on the cage's boundary: inside
      if (sg == 2) rep.start = worse(rep.start, Verdict::Critical);
    }
    if (e.slack_sign < 0 || e.margin_sign < 0 || !inside) {
      if (!had_approach)
        throw io::InputError("steps", "the plan does not start caged and has no approach steps (" +
                                          std::string(e.slack_sign < 0 ? "the discs overlap the object"
                                                      : !inside    ? "the object is not between the discs"
                                                                   : "the discs' slice is not an ICS region") +
                                          ")");
      rep.start = Verdict::Refuted;
      w.kind = e.slack_sign < 0 ? "empty-slice" : !inside ? "not-in-cage" : "crossing";
      w.amount = e.slack_sign < 0 ? -e.slack : !inside ? -worst_gap : -e.margin;
      rep.start_witness = w;
    } else if (e.margin_sign == 0) {
      rep.start = worse(rep.start, Verdict::Critical);
    }
    rep.verdict = worse(rep.verdict, rep.start);
    if (rep.start == Verdict::Refuted && !rep.first_failure) rep.first_failure = static_cast<int>(i);
  }
  // Caged steps.
  struct PoseGap {
    bool valid = false;
    Pose3 pose;
    QPoint disc;
    bool outside = false;
    double bound = 0;
  };
  std::array<PoseGap, 3> pose_gaps;
  // Whether the configuration a step starts in was decided (and not refuted) already: then its
  // s = 0 is not evaluated again.
  bool end_decided = rep.start != Verdict::Refuted;
  for (; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    StepReport sr;
    sr.index = static_cast<int>(i);
    const QPoint to{rational(st.to[0].text), rational(st.to[1].text)};
    MotionResult m;
    // The filter first; the exact path when it cannot decide.
    const FilterOutcome fo =
        filter ? filter->certify_step(f, q, st.disc, to, end_decided, &m) : FilterOutcome::Undecided;
    if (fo != FilterOutcome::Undecided) {
      sr.decided_by = DecidedBy::Filter;
      ++rep.filtered_steps;
    } else {
      m = certify_motion(f, q, st.disc, to, end_decided);
      sr.filter_fallback = filter.has_value();
      ++rep.exact_steps;
      if (filter) ++rep.filter_fallbacks;
    }
    end_decided = m.verdict != Verdict::Refuted;
    sr.verdict = m.verdict;
    sr.min_margin = m.min_margin;
    sr.min_slack = m.min_slack;
    sr.witness = m.witness;
    sr.cells = m.cells;
    sr.cross_checked = m.cross_checked;
    q[st.disc] = to;
    if (st.object_pose) {
      // The recorded pose against the exact slice after the step: outside (decided exactly, a
      // warning) and a rigorous bound on how far.
      double outside = 0;
      const Pose3 p = pose_of(*st.object_pose);
      for (int d = 0; d < 3; ++d) {
        // Once per distinct pose and disc position: a cycle moves one disc at a time and keeps
        // the pose, so most of these repeat the previous step's.
        PoseGap& cached = pose_gaps[d];
        if (!(cached.valid && cached.pose.x == p.x && cached.pose.y == p.y && cached.pose.theta == p.theta &&
              cached.disc == q[d])) {
          // Intervals first; MPFI at rising precision when they cannot decide.
          const auto quick = filter ? filter->pose_gap(q[d], d, p) : std::nullopt;
          if (quick) {
            cached.outside = quick->sign < 0;
            cached.bound = quick->outside_bound;
          } else {
            double approx = 0;
            cached.outside = pose_gap_sign(f, q[d], d, p, &approx) < 0;
            Mpfi::precision() = 128;
            cached.bound = -pose_gap(f, q[d], d, p).lower();
            Mpfi::precision() = 64;
          }
          cached = {true, p, q[d], cached.outside, cached.bound};
        }
        if (cached.outside) sr.pose_outside = true;
        outside = std::max(outside, cached.bound);
      }
      sr.pose_outside_bound = std::max(0.0, outside);
      if (sr.pose_outside) rep.pose_warnings.push_back(sr.index);
    }
    if (sr.verdict == Verdict::Refuted && !rep.first_failure) rep.first_failure = sr.index;
    rep.verdict = worse(rep.verdict, sr.verdict);
    rep.steps.push_back(sr);
    if (progress) progress(i + 1, plan.steps.size());
  }
  return rep;
}

}  // namespace ics::certify
