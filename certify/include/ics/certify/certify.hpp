// Certification of plans and exact MaxICS: every decision rigorous (certified intervals where they
// decide, exact arithmetic elsewhere); no CGAL types in this header.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ics/io/plan_io.hpp"
#include "ics/kernel/complete.hpp"

namespace ics::certify {

enum class Verdict {
  Certified,  ///< caged at every instant, with positive margin
  Critical,   ///< caged at every instant, but some margin reaches exactly zero
  /// Complete criterion only: neither a cage nor an escape could be proven (the box
  /// certificates could not decide; the witness, kind "unproven", says where the proof stopped).
  /// Never a claim that the object escapes. The paper's criterion is always decided exactly.
  Undecided,
  Refuted,    ///< not caged at some instant (a witness says where)
};
const char* to_string(Verdict v);
/// The exit status of `ics certify` for a verdict: 0 certified, 3 critical, 1 refuted,
/// 4 undecided (2 is invalid input).
int exit_status(Verdict v);
/// A step's fraction s for people: 6 significant digits, more where those would round an s inside
/// the step onto one of its ends (a squeeze at s = 0.9999999998 is not "at s = 1").
std::string fraction_text(double s);
/// Certified or critical: caged at every instant (proven).
inline bool caged(Verdict v) { return v == Verdict::Certified || v == Verdict::Critical; }

/// Where and why a step fails (approximations of exact values, for people).
struct Witness {
  std::string kind;           ///< "crossing", "empty-slice", "collision", "not-in-cage"
  double s = 0.0;             ///< fraction of the step's segment
  double disc_x = 0.0, disc_y = 0.0;
  double theta = 0.0;         ///< object orientation at the failure
  int i = -1, j = -1, end = -1;  ///< crossing of disc j's line on disc i's edge, past edge end `end`
  int vertex = -1;            ///< the polygon vertex of that edge end
  double amount = 0.0;        ///< how far past (a length): overshoot, penetration or distance
  /// Collisions of approach moves, decided exactly (interval arithmetic at rising precision):
  /// the disc overlaps the object for s strictly between an entry in [enter[0], enter[1]] and an
  /// exit in [leave[0], leave[1]] (decimals, rigorous brackets); the overlap is at least
  /// `depth` (a decimal lower bound) at s, near polygon edge `edge`.
  std::optional<std::array<std::string, 2>> enter, leave;
  std::string depth;
  int edge = -1;
  /// Complete criterion, kind "escape": the object escapes at s past where pair (i, j) separates
  /// at theta (proven); `path` is an escape path of scene poses (x, y, theta) found in floating
  /// point for that configuration and checked by sampling (empty when none was found).
  std::vector<std::array<double, 3>> path;
  /// Complete criterion, kind "squeeze" (proven): at s no orientation the object's component can
  /// be in has a hole (the moving disc would have to pass through the object); `amount` is how
  /// deep the jam is there at least, in floating point.
  /// Complete criterion, kinds "escape", "unproven" and "squeeze": what could (not) be shown, in
  /// words ("unproven" where the proof stopped: s, the moving disc there, theta the followed
  /// hole's). A start left uncaged by approach steps is an "escape" at s = 0 when proven, else
  /// "unproven" ("not-caged", floating point's word, was reported until 2026-12-21). Approach
  /// steps: "collision" (proven), "undecided-collision" (a contact intervals cannot tell from an
  /// overlap; the step is undecided).
  std::string note;
};

/// The stage of the certifier that decided a step.
enum class DecidedBy {
  Filter,  ///< certified intervals decided every sign (`certified` or `refuted`, never `critical`)
  Exact,   ///< exact arithmetic (every `critical` verdict, undecided steps, approach steps)
};
const char* to_string(DecidedBy d);

struct StepReport {
  int index = 0;
  bool approach = false;
  Verdict verdict = Verdict::Certified;
  /// Smallest enclosure margin (a length) among the exactly evaluated points of the step.
  double min_margin = 0.0;
  /// Smallest slice size max psi (a length; 0: the object is immobilized) at those points.
  double min_slack = 0.0;
  std::optional<Witness> witness;
  /// Rigorous upper bound on how far the recorded object_pose lies outside the exact cage
  /// slice after the step (0: inside), when the step records a pose.
  std::optional<double> pose_outside_bound;
  /// The recorded pose is outside the exact cage after the step (decided exactly; a pose on
  /// the cage's boundary counts as inside). A warning: the verdict is about the discs.
  bool pose_outside = false;
  int cells = 0;  ///< cells of the motion parameter examined
  bool cross_checked = false;  ///< the arrangement test of the segments agreed at the samples
  /// Which stage decided the step: the interval filter (`certified` or `refuted`) or the exact
  /// path (every `critical`, and whatever the filter could not decide).
  DecidedBy decided_by = DecidedBy::Exact;
  /// The filter ran and could not decide (an interval contained zero).
  bool filter_fallback = false;
};

struct Report {
  Verdict verdict = Verdict::Certified;
  std::optional<int> first_failure;
  std::vector<StepReport> steps;
  /// The start (after the approach steps): the nominal pose is inside the ICS region.
  Verdict start = Verdict::Certified;
  std::optional<Witness> start_witness;
  std::string note;
  /// Steps whose recorded pose is outside the exact cage (StepReport::pose_outside).
  std::vector<int> pose_warnings;
  int filtered_steps = 0;    ///< caged steps the filter decided
  int exact_steps = 0;       ///< caged steps the exact path decided
  int filter_fallbacks = 0;  ///< of those, steps the filter tried first
  bool exact_only = false;   ///< the filter was off (CertifyOptions::exact_only)
  kernel::Criterion criterion = kernel::Criterion::Ics;  ///< the criterion that decided
  /// Complete criterion: decided by the paper's exact certifier (an ICS region is inescapable),
  /// not by the box certificates.
  bool by_paper_certifier = false;
  /// Complete criterion: boxes of (theta, s) tried by every walk over the caged steps, those of a
  /// walk given up for the one with the slabs' other policy included (the steps' `cells` count
  /// the kept walk's only): the cost of the proof.
  long boxes = 0;
};

struct CertifyOptions {
  /// Every step on the exact path (the reference the filtered path is tested against).
  bool exact_only = false;
  /// Called after each step with (steps done, steps in all), when given.
  std::function<void(size_t, size_t)> progress;
  /// The criterion to check; unset: the one the plan names, else the paper's (Ics).
  std::optional<kernel::Criterion> criterion;
  /// Complete criterion: attach a floating-point escape path to each proven escape (a search
  /// through the thin gap just past the break: up to seconds).
  bool escape_paths = true;
  /// Complete criterion: try the paper's exact certifier first (an ICS cage is a complete cage);
  /// off: the complete criterion's box certificates decide every step (for testing them).
  bool ics_first = true;
  /// Complete criterion: boxes one step (or one refutation) may try before it is given up as
  /// unproven (a step that creeps along a zero margin would subdivide without end).
  long box_budget = 400000;
  /// Complete criterion: beside the proof (which follows one part of a split hole), walk every
  /// reachable part in floating point (the kernel's max_ics_complete) and leave a step where one
  /// shrinks to nothing `undecided`. Costs about as much as the proof on closing moves (a plan
  /// of 68 moves: 1.8 s against 1.0 s); off: the proof alone.
  bool walk_every_part = true;
};

/// Certifies a plan as written: each caged step goes through the interval filter first and to
/// the exact path when the filter cannot decide it. Throws io::InputError for invalid plans
/// (exit status 2).
Report certify_plan(const io::PlanSpec& plan, const CertifyOptions& options = {});
/// The same with a progress callback.
Report certify_plan(const io::PlanSpec& plan, const std::function<void(size_t, size_t)>& progress);

/// Exact MaxICS of disc k along (dx, dy) (normalised exactly): an isolating interval with
/// rational end points of relative width below 10^-digits.
struct ExactMaxIcs {
  std::string value;       ///< the correctly rounded decimal with `digits` significant digits
  std::string lo, hi;      ///< decimals bounding the exact value from below and above
  std::string event;       ///< what ends the cage: "immobilized", or the candidate's kind
  int i = -1, j = -1, end = -1;
  int edge = -1, vertex = -1;  ///< edge of disc i and the vertex at its end `end`
  double value_double = 0.0;
  /// The complete criterion's width event: the object's width (plus 2r) the pair's distance
  /// reaches (NaN otherwise).
  double width = std::numeric_limits<double>::quiet_NaN();
  /// A squeeze located exactly (the hole is the triangle of three edge contacts, its end a root of
  /// a quadratic in s): the edge of P each disc touches where the hole vanishes; empty otherwise.
  std::vector<int> squeeze_edges;
  /// Filter: the interval filter isolated the event and MPFI refined it (every sign an interval
  /// excluding zero); Exact: Sturm sequences over exact numbers (whenever the filter cannot).
  DecidedBy decided_by = DecidedBy::Exact;
};
/// exact_only: skip the filtered route (the reference it is tested against).
ExactMaxIcs exact_max_ics(const io::SceneSpec& scene, int k, const io::Number& dx, const io::Number& dy, int digits,
                          bool exact_only = false);

/// The complete criterion's MaxICS of disc k along (dx, dy), bracketed rigorously: a certified
/// one-step plan of travel `lo` and a proven escape (or squeeze) below travel `hi` (box
/// certificates, see certify_plan); `value` has the digits the bracket supports, at most
/// `digits`: where the pair parts across the object's width (its distance reaching the width of
/// P across an edge of P - P plus 2r, `width` set), the event is a root of a quadratic isolated
/// exactly and the bracket is that narrow; elsewhere about 9 digits. `event` is "opening" with the
/// pair, or "squeeze" where the object's hole shrinks to nothing (i, j = -1). Throws
/// io::InputError when the start is not complete-caged or no bracket is found.
ExactMaxIcs exact_complete_max_ics(const io::SceneSpec& scene, int k, const io::Number& dx, const io::Number& dy,
                                   int digits = 30);

/// One exactly decided degeneracy of an input: what it is, where, and what it means.
struct Degeneracy {
  std::string kind;     ///< "parallel-edges", "exactly-immobilizing", "contact-at-edge-end",
                        ///< "zero-margin", "empty-slice", "coincident-events", "tangent-critical-curve",
                        ///< "zero-margin-step"
  std::string where;
  std::string meaning;
  int step = -1;        ///< the plan step, or -1 for the scene
};
/// Every degeneracy of a scene (the discs as given) or of a plan (its start and each caged step).
std::vector<Degeneracy> explain_scene(const io::SceneSpec& scene);
std::vector<Degeneracy> explain_plan(const io::PlanSpec& plan);

/// Exact MaxICS of disc k along the direction from its position to `towards`.
ExactMaxIcs exact_max_ics_towards(const io::SceneSpec& scene, int k, const io::Point& towards, int digits,
                                  bool exact_only = false);

/// The point from + (distance * factor + offset) * (to - from) / |to - from|, computed exactly
/// and written as decimals with `digits` significant digits (for exact mutations of plans:
/// lengthening a step to its exact MaxICS plus or minus a tiny amount).
std::array<std::string, 2> point_at_distance(const io::Point& from, const io::Point& to, const std::string& distance,
                                             const std::string& factor, const std::string& offset, int digits);

}  // namespace ics::certify
