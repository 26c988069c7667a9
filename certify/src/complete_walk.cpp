// The complete criterion's plan walk: the floating-point kernel proposes slabs of orientations
// (ends deep in the jam bands, the hole between), the checkers prove them on boxes of (theta, s).
//
// A step is certified by a chain of pieces of s, each with two orientations a < b such that
// (J) at a and at b the three C-obstacles share a point for every s of the piece, (M) every pair
// meets on [a, b] x piece, and (T) where the slab changes and an end moves inwards, the jam holds
// on the arc between the old end and the new (an end moving outwards keeps the old slab inside the
// new one). Then the object's component stays between a and b (it cannot pass an
// orientation where the slice has no bounded part) and is bounded there: caged at every instant,
// whatever pushes the object around inside its component. The start adds (S): the object's
// vertex mean is enclosed by the triangle of the pairs' intersection points at its pose and its
// angle is inside the first slab. A refutation shows the hole at the object's orientation
// surviving from the plan's start to s* (no common point, pairs meet) and, at s*, no common point
// from there to an orientation where a pair is apart: the hole opens, the object can leave.
#include "complete_walk.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include "complete_certificate.hpp"
#include "complete_prover.hpp"
#include "exact_algebra.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/escape.hpp"
#include "interval_numbers.hpp"
#include "squeeze_check.hpp"
#include "squeeze_event.hpp"
#include "ics/io/error.hpp"

namespace ics::certify::complete {
namespace {

/// s for people: %g (std::to_string prints 1e-9 as 0.000000), never rounded onto an end of the
/// step it lies inside.
std::string shortest(double s) { return fraction_text(s); }

Verdict worse(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

Witness unproven(const std::string& why, double s) {
  Witness w;
  w.kind = "unproven";
  w.s = s;
  w.note = why;
  return w;
}

/// Certifies one step from the slab it starts in; on success `slab` is where it ends and the
/// object's component was never empty.
/// On failure *s_fail is where no piece could be proven.
/// `witness`: an orientation where the object's hole is (carried from step to step). Below
/// `s_free` the component's non-emptiness is not proven (an immobilizing start: the hole is the
/// object's pose itself at s = 0, where no strict certificate exists).
/// *critical: a pair touches at some instant (a zero margin; Prover::pairs_by_width).
bool prove_step(Prover& pr, const Motion& m, Slab& slab, double& witness, double* s_fail, double s_free = 0,
                bool* critical = nullptr, double s_start = 0,
                const std::function<bool(double, const Slab&, double)>& finish_early = nullptr) {
  pr.new_budget();
  // Where the walk has spent a twentieth of its budget, once, and `finish_early(s, slab, witness)`
  // says another proof takes over from where it is (the triangle of a closing move): it stops
  // there. A closing move creeps to its squeeze in ever smaller pieces: a 9-gon's last step spent
  // all 400000 boxes (40 s) before the triangle's exact proof took it from s = 0.99966 to 1.
  const long early_at = pr.boxes + pr.box_budget_ / 20;
  bool early_tried = !finish_early;
  double s = s_start, len = 1 - s_start;
  bool fresh = false;
  std::vector<double> touches;  // the ends of the proven pieces where a pair touches
  // The ends of the pieces proven with the current slab since it was adopted, and the witness
  // there: where a change of slab may be tried when it fails where the proof stopped.
  struct Proven {
    double s, witness;
  };
  std::vector<Proven> since{{s_start, witness}};
  while (s < 1) {
    const double s1 = std::min(1.0, s + len);
    bool touch = false;
    if (pr.piece(m, slab, s, s1, &touch) &&
        (s1 <= s_free || pr.hole_persists(m, slab, witness, std::max(s, s_free), s1))) {
      if (touch) touches.push_back(s1);
      s = s1;
      len = std::min(1.0, 2 * len);
      fresh = false;
      since.push_back({s, witness});
      continue;
    }
    if (!fresh) {
      // A new slab where the proof stopped; the jam must hold between the old ends and the new.
      const k::Scene here = pr.scene_at(m, s);
      const double ref = pr.hole_reference(here, slab);
      // The same three proposals around the proof's witness, when the hole is there and the
      // reference is elsewhere: the grid's largest margin can be another hole's (a hexagon's slab
      // 2.4 rad wide held a deeper hole 1.1 rad below the object's, which then opened; every slab
      // proposed around it was out of the proof's reach: `undecided` at s = 0.3336 of the step).
      const bool witness_too = std::abs(ref - witness) > 1e-9 && pr.in_hole(here, witness);
      // The slab around the hole, else one whose ends stay near the old ones, else one whose ends
      // are in the bands right next to the hole.
      // Each candidate the proof can move to is tried on the piece from there to past where the
      // proof stopped; the first that holds is taken, else the first it can move to (a slab that
      // fails there again was taken, dropped for the next candidate and taken again in turn).
      std::optional<std::pair<Slab, Proven>> chosen, first_viable;
      for (int candidate = 0; candidate < (witness_too ? 6 : 3) && !chosen; ++candidate) {
        const double around = candidate < 3 ? ref : witness;
        const std::optional<Slab> g = candidate % 3 == 0   ? pr.guess(here, around)
                                      : candidate % 3 == 1 ? pr.near_old_ends(here, slab, around)
                                                           : pr.first_band(here, around);
        // The same slab again is no change: the next candidate is tried.
        if (!g || (g->whole == slab.whole && std::abs(g->a - slab.a) < 1e-6 && std::abs(g->b - slab.b) < 1e-6))
          continue;
        // An end that moves outwards keeps the old slab inside the new one (a merge across a band
        // that vanished, say): nothing to show. An end that moves inwards needs the jam at the new
        // end when it lies between the old end and the witness: the object's component is
        // connected and bounded, holds the witness's hole and meets no jammed slice, so it lies
        // beyond the new end (a hole between the ends, not the object's, is left outside: a
        // pentagon's hole nucleated there, then opened). Else the jam on the whole arc between.
        // From the whole circle to a slab: the component could be anywhere; not shown.
        auto moves_to = [&](const Proven& p) {
          if (g->whole) return true;
          if (slab.whole) return false;
          double w = p.witness;
          while (w < slab.a) w += 2 * M_PI;
          while (w > slab.b) w -= 2 * M_PI;
          // The order of the orientations is read on their doubles with a gap far wider than the
          // rounding of orientation()'s half-angle tangent, so the exact points are in that order.
          constexpr double kOrderGap = 1e-9;
          const bool w_in = slab.a + kOrderGap < w && w < slab.b - kOrderGap;
          const bool a_ok = g->a <= slab.a ||
                            (w_in && g->a < w - kOrderGap && pr.jam_on(m, g->a, p.s, p.s)) ||
                            pr.jam_arc(m, slab.a, g->a, p.s);
          return a_ok && (g->b >= slab.b || (w_in && g->b > w + kOrderGap && pr.jam_on(m, g->b, p.s, p.s)) ||
                          pr.jam_arc(m, g->b, slab.b, p.s));
        };
        // Where the proof stopped, else at an earlier end of a proven piece (latest first): a
        // band near an old end may have opened into a hole of its own before the end failed,
        // and the arc between the old end and the new is jammed only before that.
        std::optional<Proven> at;
        for (size_t j = since.size(); j-- > 0 && since.size() - j <= 16;)
          if (moves_to(since[j])) {
            at = since[j];
            break;
          }
        if (!at) continue;
        if (!first_viable) first_viable = {*g, *at};
        if (pr.piece(m, *g, at->s, std::min(1.0, s + len))) chosen = {*g, *at};
      }
      if (!chosen) chosen = first_viable;
      fresh = true;
      if (chosen) {
        const auto& [g, at] = *chosen;
        len = std::max(len, s - at.s);
        const double back_to = at.s;  // (a structured binding: not capturable in C++17)
        touches.erase(std::remove_if(touches.begin(), touches.end(), [&](double e) { return e > back_to; }),
                      touches.end());
        s = at.s;
        witness = at.witness;
        slab = g;
        since = {at};
        continue;
      }
    }
    len /= 2;
    if (!early_tried && pr.boxes > early_at && s_start < s) {
      early_tried = true;
      if (finish_early(s, slab, witness)) len = 0;
    }
    if (len < 1e-9 || pr.boxes > pr.budget_end) {
      *s_fail = s;
      // The pieces proven up to s stand (a caller may go on from there): their touches count.
      if (critical && !touches.empty()) *critical = true;
      return false;
    }
  }
  if (critical && !touches.empty()) *critical = true;
  return true;
}

/// The first caged step from an immobilizing start: the object's hole is a point at s = 0 (its
/// pose, touching all three discs), where no strict certificate exists; when the step cannot be
/// proven from s = 0, the hole is proven non-empty from s = 1e-9 (then 1e-6) on, and `note` says so.
bool prove_first_step(Prover& pr, const Motion& m, Slab& slab, double& witness, double theta0, double* s_fail,
                      std::string* note, bool* critical = nullptr) {
  const Slab start = slab;
  if (prove_step(pr, m, slab, witness, s_fail, 0, critical)) return true;
  if (*s_fail > 0) return false;
  for (double s_free : {1e-9, 1e-6}) {
    slab = start;
    witness = theta0;
    if (prove_step(pr, m, slab, witness, s_fail, s_free, critical)) {
      const std::string from = s_free < 1e-8 ? "1e-9" : "1e-6";
      // Below s_free: the triangle of the three contacts, a point at s = 0 (the object's pose).
      if (const auto edges = triangle_from_point(pr, m, start, s_free, theta0)) {
        *note = "an immobilizing start: the object's hole is a point at s = 0 of the first caged step, then the "
                "triangle of the discs' contacts with edges " + std::to_string((*edges)[0]) + ", " +
                std::to_string((*edges)[1]) + ", " + std::to_string((*edges)[2]) +
                " of the object, proven not empty up to s = " + from + " (exact), and by the box certificates after";
        return true;
      }
      *note = "an immobilizing start: the object's hole is proven non-empty from s = " + from +
              " of the first caged step on";
      return true;
    }
  }
  return false;
}

constexpr double kRefEps = 1e-9;  ///< half-width of the orientation box around a reference

/// At the plan's start: the hole at the object's orientation (a box theta0 +- 1e-9 holding the
/// pose angle) from s_from to s_end of the first caged step m. At an immobilizing start it is a
/// point at s = 0 (no box around it is free of common points): then from a small s_from on,
/// where the object's vertex mean is again enclosed by the pairs' triangle. Returns s_from.
std::optional<double> start_hole(Prover& pr, const Motion& m, const exact::Pose3& pose, double theta0, double s_end) {
  const double lo = theta0 - kRefEps, hi = theta0 + kRefEps;
  if (!angle_inside(pose, orientation(lo), orientation(hi))) return std::nullopt;
  for (double f0 : {0.0, 1e-9, 1e-6, 1e-3}) {
    const double s0 = f0 * s_end;
    if (s0 > 0) {
      const k::Scene sc0 = pr.scene_at(m, s0);
      std::array<DPoint, 3> w;
      std::array<QPoint, 3> q0;
      for (int kk = 0; kk < 3; ++kk) {
        w[kk] = pr.pair_point(sc0, theta0, kPairs[kk][0], kPairs[kk][1]);
        q0[kk] = m.at(kk, Q(s0));  // the double s0 exactly
      }
      if (!start_enclosed(pr.body(), q0, pose, w)) continue;
    }
    if (pr.hole_on(m, lo, hi, s0, s_end)) return s0;
  }
  return std::nullopt;
}

/// The escape path of a proven refutation at s* of m (floating point, for people and the
/// sampled check): from the object's pose `pose` (the scene's; unset: the hole's centre at
/// theta_ref). Found in the local frame (the kernel's scene about the object's vertex mean: in
/// the user's doubles a 1e-3 object whose frame's origin is 1.4e6 away left the path search
/// crawling for over ten minutes), written as poses of the scene's object frame.
void add_escape_path(Prover& pr, const Motion& m, double s_star, const k::Pose* pose, double theta_ref, Witness& wt) {
  k::Scene esc = pr.scene_at(m, s_star);
  if (pose) {
    esc.object_pose = pr.frame().kernel_pose(*pose, pr.body());
  } else {
    const k::CompleteSlices sl(esc);
    k::OffsetFit fit;
    sl.jam_margin(theta_ref, &fit);
    esc.object_pose = sl.scene_pose(k::rotate(theta_ref, fit.u), theta_ref);
  }
  k::PathFrame frame;
  frame.lever = std::hypot(pr.body().centroid[0].doubleValue(), pr.body().centroid[1].doubleValue());
  frame.to_target = [&](const k::Pose& p) { return pr.frame().world_pose(p, pr.body()); };
  const k::Pose first = pose ? *pose : frame.to_target(esc.object_pose);
  const k::EscapePath path = k::in_frame(esc, k::escape_path(esc), first, frame);
  if (path.status == k::EscapeStatus::Found)
    for (const k::Pose& p : path.path) wt.path.push_back({p.x, p.y, p.theta});
  else
    wt.note += "; no escape path is written: " + path.message;
}

/// A step refuted: `hole_until(s*)` shows the hole at orientation theta_ref is the object's up to
/// s* (it returns a note, or nothing when it cannot); then at s* no common point from there to an
/// orientation where a pair is proven apart. `pose_scene`: the object's pose for the escape path
/// (unset: the hole's centre at theta_ref).
template <class HoleUntil>
std::optional<Witness> refute(Prover& pr, const Motion& m, double theta_ref, double s_fail, const k::Pose* pose,
                              bool with_path, HoleUntil hole_until, std::optional<double> s_break = std::nullopt) {
  pr.new_budget();
  // Just past where the kernel's walk sees the cage break, when it does (a hole that opens only
  // for a while: a release that frees the object's turning first, then opens a pair, say); then
  // well past where the proof stopped first: a wider gap makes the proof and the escape path easy.
  std::vector<double> candidates;
  if (s_break && *s_break >= s_fail)
    for (double frac : {1e-3, 1e-2, 5e-2, 0.2}) candidates.push_back(*s_break + frac * (1 - *s_break));
  for (double frac : {0.5, 1e-1, 1e-3, 1e-5, 1e-7, 1.0}) candidates.push_back(s_fail + frac * (1 - s_fail));
  if (m.k < 0) candidates = {s_fail};  // the discs still (the start): one configuration
  // The escape proven at s* through pair (i, j) apart at th: the hole at theta_ref is the
  // object's up to s* and no point is common to all three from there to th.
  auto escape = [&](double s_star, double th, int i, int j, double amount,
                    const std::string& how) -> std::optional<Witness> {
    const double sigma = th >= theta_ref ? 1 : -1;
    const double from = theta_ref + sigma * kRefEps;
    const double a = std::min(from, th), b = std::max(from, th);
    if (!pr.over_arc(a, b, [&](double x0, double x1) { return pr.no_triple_on(m, x0, x1, s_star); })) return std::nullopt;
    Witness wt;
    wt.kind = "escape";
    char buf[200];
    std::snprintf(buf, sizeof buf, "no cage could be proven past s = %.9g; the escape is proven at s = %.9g", s_fail, s_star);
    wt.note = buf + how;
    wt.s = s_star;
    wt.theta = th;
    wt.i = i, wt.j = j;
    wt.amount = amount;
    if (m.k >= 0) {
      const k::Scene world = pr.world_scene_at(m, s_star);
      wt.disc_x = world.discs[m.k].x(), wt.disc_y = world.discs[m.k].y();
    }
    if (with_path) add_escape_path(pr, m, s_star, pose, theta_ref, wt);
    return wt;
  };
  for (const double candidate : candidates) {
    const double s_star = m.k < 0 ? candidate : std::min(1.0, candidate + 1e-12);
    const k::Scene sc = pr.scene_at(m, s_star);
    const k::CompleteCage c = k::hole_interval(sc, theta_ref);
    if (c.status != k::CompleteStatus::Escapes || c.reason != k::EscapeReason::Opening) continue;
    const bool up = c.upper.kind == k::HoleEnd::Kind::Opening;
    const k::HoleEnd& end = up ? c.upper : c.lower;
    const double sigma = up ? 1 : -1;
    const k::CompleteSlices sl(sc);
    // Just past the separation: the pair apart by a small amount, the triple still empty.
    for (double gap : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
      double th = end.theta, w = 1e-12;
      const double target = -gap * sl.diameter();
      while (w < 0.5 && !(sl.pair_margin(end.i, end.j, th) < target)) th = end.theta + sigma * w, w *= 1.5;
      if (!(sl.pair_margin(end.i, end.j, th) < target)) continue;
      // The direction that separates: from the nearest point of P - P (floating point).
      const DPoint n = outward(sl.difference_body(), k::rotate(-th, sl.discs()[end.i] - sl.discs()[end.j]));
      const Orientation e = orientation(th);
      if (!pr.prove([&](const auto& ch) { return ch.pair_apart(end.i, end.j, e, m, s_star, n); }, true)) continue;
      const std::optional<std::string> how = hole_until(s_star);
      if (!how) return std::nullopt;
      if (std::optional<Witness> wt = escape(s_star, th, end.i, end.j, -sl.pair_margin(end.i, end.j, th), *how)) return wt;
    }
  }
  // A pair farther apart than the width of P across an edge of P - P (plus 2r), decided exactly,
  // is apart at the orientation turning the edge's normal onto it: a step ending just past such
  // an event, by less than floating point sees (1e-20, say), is refuted there.
  if (m.k >= 0)
    for (const double candidate : {1.0, s_fail + 1e-3 * (1 - s_fail), s_fail + 1e-7 * (1 - s_fail)}) {
      const double s_star = std::min(1.0, candidate);
      struct Option {
        double dist, th;
        int i, j, edge;
      };
      std::vector<Option> options;
      for (const auto& pr_ij : kPairs) {
        const int i = pr_ij[0], j = pr_ij[1];
        if (m.k != i && m.k != j) continue;
        const auto qi = m.approx(i, s_star), qj = m.approx(j, s_star);
        for (size_t e = 0; e < pr.body().difference.size(); ++e) {
          if (width_sign(pr.body(), m, i, j, static_cast<int>(e), s_star) >= 0) continue;
          const double th0 = normal_orientation(pr.body(), {qi[0] - qj[0], qi[1] - qj[1]}, static_cast<int>(e));
          const double th = theta_ref + std::remainder(th0 - theta_ref, 2 * M_PI);
          options.push_back({std::abs(th - theta_ref), th, i, j, static_cast<int>(e)});
        }
      }
      std::sort(options.begin(), options.end(), [](const Option& x, const Option& y) { return x.dist < y.dist; });
      for (const Option& o : options) {
        const Orientation e = normal_orientation_fine(pr.body(), m, o.i, o.j, o.edge, s_star);
        if (!pr.prove([&](const auto& ch) { return ch.pair_apart_edge(o.i, o.j, e, m, s_star, o.edge); }, true)) continue;
        const std::optional<std::string> how = hole_until(s_star);
        if (!how) break;
        const k::CompleteSlices sl(pr.scene_at(m, s_star));
        if (std::optional<Witness> wt = escape(s_star, o.th, o.i, o.j, std::max(0.0, -sl.pair_margin(o.i, o.j, o.th)), *how)) {
          wt->note += "; the pair is apart across the width of the object (decided exactly)";
          return wt;
        }
      }
    }
  return std::nullopt;
}

/// A squeeze, proven. The proof of the step got to s_fail with `slab`: there the part of the
/// object's component it followed (one the object can be in: the witness's chain reaches it from
/// the object's pose) lies in the slab's orientations. If from s_fail to s* the slab's ends stay jammed and
/// every pair meets across it (a piece), the component stays in the slab; if at s* every
/// orientation of the slab is jammed (the three C-obstacles share a point: no hole), the
/// component is empty at s*: the moving disc would have to pass through the object. s* is
/// proposed where every orientation of a floating-point grid over the slab is jammed.
std::optional<Witness> refute_squeeze(Prover& pr, const Motion& m, const Slab& slab, double s_fail, double witness) {
  pr.new_budget();
  const double a = slab.whole ? 0.0 : slab.a, b = slab.whole ? 2 * M_PI : slab.b;
  for (double frac : {1e-6, 1e-4, 1e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0}) {
    const double s_star = std::min(1.0, s_fail + frac * (1 - s_fail));
    const k::CompleteSlices sl(pr.scene_at(m, s_star));
    double most = -INFINITY;  // the largest jam margin on the grid (a hole where positive)
    constexpr int kGrid = 256;
    for (int i = 0; i <= kGrid; ++i) most = std::max(most, sl.jam_margin(a + (b - a) * i / kGrid));
    if (!(most < 0)) continue;
    // Just past the squeeze the jam is shallow and the arc's boxes cannot show it; further on
    // it is deeper, and the piece longer: each s* where the grid is jammed is tried.
    const bool pc = pr.piece(m, slab, s_fail, s_star);
    const bool ja = pc && pr.jam_arc(m, a, b, s_star);
    if (!pc) break;  // the slab does not hold that far: nor further
    if (!ja) continue;
    Witness w;
    w.kind = "squeeze";
    w.s = s_star;
    w.theta = witness;  // the orientation the proof followed to s_fail
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "the part of the object's hole the proof followed (the object can be there) is proven to stay "
                  "in the orientations [%.6g, %.6g] from s = %.9g to %.9g, and at %.9g every one of them is "
                  "jammed: no room is left for the object there",
                  a, b, s_fail, s_star, s_star);
    w.note = buf;
    w.amount = -most;
    if (m.k >= 0) {
      const k::Scene world = pr.world_scene_at(m, s_star);
      w.disc_x = world.discs[m.k].x(), w.disc_y = world.discs[m.k].y();
    }
    return w;
  }
  return std::nullopt;
}

/// The hole at orientation `mid` at the start of step m is the object's: the hole at the object's
/// orientation through the first step (start_hole), then, step by step, the hole on the arc from
/// the previous reference to the slab's middle at the step's start and on a box around that
/// middle for the whole step. Returns a note, or nothing when a link is not proven.
std::optional<std::string> hole_chain(Prover& pr, const std::vector<Motion>& done, const std::vector<double>& mids,
                                      const Motion& m, double mid, const exact::Pose3& pose, double theta0) {
  pr.new_budget();
  const std::optional<double> s_from = start_hole(pr, done[0], pose, theta0, 1.0);
  if (!s_from) return std::nullopt;
  auto arc = [&](const Motion& mm, double a, double b) {
    if (a == b) return true;
    return pr.over_arc(std::min(a, b), std::max(a, b), [&](double x, double y) { return pr.hole_on(mm, x, y, 0, 0); });
  };
  double th = theta0;
  for (size_t j = 1; j < done.size(); ++j) {
    if (!arc(done[j], th, mids[j]) || !pr.hole_on(done[j], mids[j] - kRefEps, mids[j] + kRefEps, 0, 1)) return std::nullopt;
    th = mids[j];
  }
  if (!arc(m, th, mid)) return std::nullopt;
  return "; the hole is followed from the object's orientation at the start through " + std::to_string(done.size()) +
         " certified step(s)" + (*s_from > 0 ? " (from s = " + shortest(*s_from) + " of the first: an immobilizing start)" : "");
}

/// (S) with the first slab: the object at its pose is enclosed and inside the slab, whose ends are
/// jammed and whose pairs meet at the start.
std::optional<Slab> prove_start(Prover& pr, const std::array<QPoint, 3>& q, const exact::Pose3& pose, double theta0) {
  pr.new_budget();
  Motion still;
  still.q = q;
  const k::Scene start_scene = pr.scene_at(still, 0);
  std::optional<Slab> slab = pr.guess(start_scene, theta0);
  if (!slab) return std::nullopt;
  std::array<DPoint, 3> w;
  for (int kk = 0; kk < 3; ++kk) w[kk] = pr.pair_point(start_scene, theta0, kPairs[kk][0], kPairs[kk][1]);
  // theta0 inside one of the slab's base pieces (those the pair proofs tile it with), or inside
  // two neighbours together when it is too close to the point between them.
  const std::vector<double> p = arc_points(slab->a, slab->b);
  bool inside = slab->whole;
  for (size_t j = 0; j + 1 < p.size() && !inside; ++j) {
    if (!(p[j] - 1e-6 <= theta0 && theta0 <= p[j + 1] + 1e-6)) continue;
    inside = angle_inside(pose, orientation(p[j]), orientation(p[j + 1])) ||
             (j > 0 && angle_inside(pose, orientation(p[j - 1]), orientation(p[j + 1]))) ||
             (j + 2 < p.size() && angle_inside(pose, orientation(p[j]), orientation(p[j + 2])));
  }
  if (inside && start_enclosed(pr.body(), q, pose, w) && pr.piece(still, *slab, 0, 0)) return slab;
  return std::nullopt;
}


/// The start refuted exactly (approach steps that leave the object uncaged): a pair proven apart
/// at every orientation of an arc holding the object's (then the nerve of the three C-obstacles
/// has no cycle, the free slice at the object's orientation is one unbounded region, and the
/// object translates away), or the object proven enclosed in the hole at its orientation (S)
/// and that hole proven to open (refute, the discs still). Nothing when neither is proven.
/// `p0`: the object's pose in the scene (the escape path's first pose).
std::optional<Witness> refute_start(Prover& pr, const std::array<QPoint, 3>& q, const exact::Pose3& pose,
                                    double theta0, const k::Pose& p0, bool with_path) {
  pr.new_budget();
  Motion still;
  still.q = q;
  const k::Scene sc = pr.scene_at(still, 0);
  const k::CompleteSlices sl(sc);
  std::array<int, 3> order{0, 1, 2};
  auto margin = [&](int kk) { return sl.pair_margin(kPairs[kk][0], kPairs[kk][1], theta0); };
  std::sort(order.begin(), order.end(), [&](int x, int y) { return margin(x) < margin(y); });
  for (const int kk : order) {
    const int i = kPairs[kk][0], j = kPairs[kk][1];
    if (!(margin(kk) < 0)) break;
    // The direction that separates: from the nearest point of P - P (floating point).
    const DPoint n = outward(sl.difference_body(), k::rotate(-theta0, sl.discs()[i] - sl.discs()[j]));
    for (const double eps : {1e-9, 1e-12, 1e-15}) {
      Box box;
      box.a = orientation(theta0 - eps);
      box.b = orientation(theta0 + eps);
      if (!angle_inside(pose, box.a, box.b)) continue;
      if (!pr.prove([&](const auto& ch) { return ch.pair_apart_arc(i, j, box, still, n); }, true)) continue;
      Witness w;
      w.kind = "escape";
      w.theta = theta0;
      w.i = i, w.j = j;
      w.amount = -margin(kk);
      w.note = "at the start discs " + std::to_string(i) + " and " + std::to_string(j) +
               " are proven apart at every orientation of an arc holding the object's (exact): the free space at "
               "its orientation is one unbounded region, the object translates away";
      if (with_path) add_escape_path(pr, still, 0, &p0, theta0, w);
      return w;
    }
  }
  // Enclosed in the hole at its orientation, which opens.
  std::optional<Witness> w = refute(pr, still, theta0, 0, &p0, with_path, [&](double) -> std::optional<std::string> {
    std::array<DPoint, 3> at;
    for (int kk = 0; kk < 3; ++kk) at[kk] = pr.pair_point(sc, theta0, kPairs[kk][0], kPairs[kk][1]);
    if (!start_enclosed(pr.body(), q, pose, at)) return std::nullopt;
    if (!start_hole(pr, still, pose, theta0, 0)) return std::nullopt;
    return std::string();
  });
  if (w) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "at the start the object is enclosed in the hole at its orientation (proven), and no point is "
                  "common to the three C-obstacles from there to theta = %.9g, where discs %d and %d are proven "
                  "apart: the hole opens, the object can leave",
                  w->theta, w->i, w->j);
    const std::string rest = w->note.find("; no escape path") == std::string::npos
                                 ? std::string()
                                 : w->note.substr(w->note.find("; no escape path"));
    w->note = buf + rest;
  }
  return w;
}

}  // namespace

namespace {
/// The walk over the caged steps with one policy for the slabs' ends (Prover::near_ends_).
void walk_caged_steps(const io::PlanSpec& plan, const exact::Frame& f, std::array<QPoint, 3> q, size_t first,
                      Report& rep, const CertifyOptions& options, bool near_ends) {
  const exact::Pose3 world_pose = exact::pose_of(plan.scene.object_pose);
  const Body body = make_body(f.vertices, f.radius);
  const LocalFrame lf(world_pose, body);
  const exact::Pose3 pose = lf.local(world_pose);
  for (QPoint& c : q) c = lf.local(c);
  Prover pr(plan.scene, body, lf, pose, q, options.exact_only, options.box_budget);
  pr.near_ends_ = near_ends;
  const double theta0 = plan.scene.object_pose[2].value;
  Motion still;
  still.q = q;
  // The user's scene at the start (its coordinates' rounding allowed for).
  const k::Scene start_scene = pr.world_scene_at(still, 0);
  // A disc overlapping the object at its pose (beyond the kernel's tolerance) makes the question
  // meaningless: invalid input without approach steps, a refuted start with them.
  const k::CompleteCage at_start = k::caged(start_scene);
  if (at_start.status == k::CompleteStatus::Collides && first == 0)
    throw io::InputError("discs", at_start.message + " (complete criterion)");
  // The start (S) and its slab.
  std::optional<Slab> slab;
  if (at_start.status != k::CompleteStatus::Collides) slab = prove_start(pr, q, pose, theta0);
  const bool start_ok = slab.has_value();
  if (!start_ok) {
    const k::CompleteCage& c = at_start;
    // Refuted only where an escape is proven; the kernel's word that the start is not caged was
    // taken for a refutation, and at 1e6 or 1e-3 its tolerance can be wrong either way.
    const std::optional<Witness> escape =
        c.caged() ? std::optional<Witness>()
                  : refute_start(pr, q, pose, theta0, start_scene.object_pose, options.escape_paths && first > 0);
    // As for the paper's criterion: a plan that starts uncaged needs approach steps. Invalid input
    // only where that is proven (the kernel's word alone made it an input error); unproven, the
    // start is undecided below.
    if (escape && first == 0)
      throw io::InputError("steps", "the plan does not start caged (complete criterion, proven: " + escape->note +
                                        ") and has no approach steps");
    rep.start = escape ? Verdict::Refuted : Verdict::Undecided;
    Witness w = escape ? *escape
                : c.caged() ? unproven("the start could not be proven caged", 0)
                            : unproven("floating point finds the start not caged (" + c.message +
                                           "), but no escape could be proven exactly",
                                       0);
    w.theta = theta0;
    rep.start_witness = w;
    rep.verdict = rep.start;
    rep.first_failure = static_cast<int>(first);
  }
  // The caged steps certified so far and the slab's middle at the start of each: the chain a
  // refutation in a later step follows from the object's hole at the start.
  std::vector<Motion> done;
  std::vector<double> mids;
  // Where the object's hole is: at the start its own orientation (it is there, enclosed).
  double witness = theta0;
  // Every reachable part of the hole, in floating point (squeeze_check.hpp): the proof follows
  // one; a step where the kernel sees another shrink to nothing is not certified.
  std::optional<k::ReachableSet> reach =
      options.walk_every_part ? start_reach(at_start, theta0) : std::optional<k::ReachableSet>();
  const bool immobilizing_start = at_start.caged() && at_start.hi - at_start.lo < 1e-6;
  for (size_t i = first; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    StepReport sr;
    sr.index = static_cast<int>(i);
    Motion m;
    m.q = q, m.k = st.disc;
    m.to = lf.local(QPoint{exact::rational(st.to[0].text), exact::rational(st.to[1].text)});
    const long boxes0 = pr.boxes;
    pr.high_precision = false;
    if (rep.start != Verdict::Certified || (rep.first_failure && *rep.first_failure < sr.index)) {
      // After a failure the cage is not known: the later steps are not decided.
      sr.verdict = Verdict::Undecided;
      sr.witness = unproven("after an earlier failure", 0);
    } else {
      double s_fail = 0;
      const double mid = slab->mid;
      std::string note;
      bool touches = false;
      bool ok = done.empty() && immobilizing_start
                    ? prove_first_step(pr, m, *slab, witness, theta0, &s_fail, &note, &touches)
                    : prove_step(pr, m, *slab, witness, &s_fail, 0, &touches, 0,
                                 [&](double s_at, const Slab& sl, double w_at) {
                                   return triangle_lasts(pr, m, sl, s_at, w_at).has_value();
                                 });
      // Where the proof stopped with the object's part the triangle of three edge contacts, which
      // stays non-empty to the end of the move (exact, squeeze_event.hpp): a closing move that
      // stops just short of the squeeze, which no box of (theta, s) can show.
      const bool chained = !(done.empty() && immobilizing_start);
      // Where the hole grows again before the end, the box certificates take over from where the
      // triangle's proof stopped (a few times at most).
      std::optional<double> triangle_from;  // where the triangle's proof took over to the end
      for (int round = 0; !ok && chained && round < 3; ++round) {
        const std::optional<TriangleLasts> lasts = triangle_lasts(pr, m, *slab, s_fail, witness);
        if (!lasts) break;
        witness = lasts->theta;
        char buf[360];
        std::snprintf(buf, sizeof buf,
                      "step %zu: from s = %.9g to %.9g the object's hole is the triangle of the discs' contacts "
                      "with edges %d, %d, %d of the object, proven not empty (exact)%s",
                      i, s_fail, lasts->s_end, lasts->edges[0], lasts->edges[1], lasts->edges[2],
                      lasts->critical && lasts->s_end >= 1
                          ? "; it closes exactly at the step's end, a point: the object held with zero margin"
                          : "");
        note += (note.empty() ? "" : "; ") + std::string(buf);
        if (lasts->s_end >= 1) {
          ok = true;
          triangle_from = s_fail;
          if (lasts->critical) touches = true;  // zero margin: `critical`
          break;
        }
        ok = prove_step(pr, m, *slab, witness, &s_fail, 0, &touches, lasts->s_end);
      }
      if (!note.empty()) rep.note += (rep.note.empty() ? "" : "; ") + note;
      // Past where the triangle's proof took over, the slab's free set is that one triangle
      // (proven): the floating-point walk of the parts, which cannot resolve a hole about to
      // close, runs up to there, and starts again from the hole at the step's end.
      const SqueezeCheck squeeze =
          ok ? check_reachable_parts(pr.scene_at(m, 0), pr.scene_at(m, triangle_from.value_or(1.0)), m.k, witness,
                                     reach)
             : SqueezeCheck{};
      if (ok && triangle_from && reach) reach = start_reach(k::hole_interval(pr.scene_at(m, 1), witness), witness);
      if (squeeze.squeezed) {
        // The proof holds for the part it followed; the object may be in the other.
        Witness w = unproven("", squeeze.s);
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "the floating-point walk of every reachable part of the hole sees one (about theta = %.6g) "
                      "shrink to nothing at s = %.6g: a squeeze of the object if it is there, which the proof "
                      "(following the part at theta = %.6g) does not cover",
                      squeeze.theta, squeeze.s, witness);
        w.note = buf;
        const k::Scene at = pr.world_scene_at(m, squeeze.s);
        w.disc_x = at.discs[st.disc].x(), w.disc_y = at.discs[st.disc].y();
        w.theta = witness;  // as for every `unproven` witness: the part the proof followed
        sr.verdict = Verdict::Undecided;
        sr.witness = w;
      } else if (ok) {
        // A pair that touches (exactly) inside the slab: caged with zero margin.
        sr.verdict = touches ? Verdict::Critical : Verdict::Certified;
        done.push_back(m);
        mids.push_back(mid);
      } else {
        std::optional<Witness> w;
        // Where the kernel's walk of every reachable part sees the cage break (a proposal).
        const std::optional<double> s_break = kernel_break(pr.scene_at(m, 0), pr.scene_at(m, 1), m.k, reach);
        // The object's part the triangle of three edge contacts from where the proof stopped on,
        // closing before the step's end: a squeeze located exactly (squeeze_event.hpp).
        if (const std::optional<ExactSqueeze> ex =
                chained ? exact_squeeze(pr, m, *slab, s_fail, witness) : std::optional<ExactSqueeze>()) {
          w = Witness{};
          w->kind = "squeeze";
          w->s = ex->s.mid();
          w->theta = ex->theta;
          Mpfi::precision() = 256;
          const std::string lo = exact::decimal_down(ex->s.lower_q(), 20), hi = exact::decimal_up(ex->s.upper_q(), 20);
          Mpfi::precision() = 64;
          w->note = "from s = " + shortest(s_fail) + " (where the proof stopped) the part of the object's hole it " +
                    "followed is the triangle of the discs' contacts with edges " + std::to_string(ex->edges[0]) +
                    ", " + std::to_string(ex->edges[1]) + ", " + std::to_string(ex->edges[2]) +
                    " of the object (proven), which closes at s in [" + lo + ", " + hi +
                    "] (a root of a quadratic, exact): no room is left for the object there";
          const k::Scene world = pr.world_scene_at(m, w->s);
          w->disc_x = world.discs[m.k].x(), w->disc_y = world.discs[m.k].y();
        } else if (done.empty()) {
          const k::Pose p0 = start_scene.object_pose;
          w = refute(pr, m, theta0, s_fail, &p0, options.escape_paths, [&](double s_star) -> std::optional<std::string> {
            const std::optional<double> s_from = start_hole(pr, m, pose, theta0, s_star);
            if (!s_from) return std::nullopt;
            if (*s_from == 0) return std::string();
            return "; the start is immobilizing: the hole at the object's orientation is proven from s = " +
                   shortest(*s_from) + " on, where the pairs' triangle encloses the object again (that the "
                   "object is still at its pose there is assumed)";
          }, s_break);
        } else if (const std::optional<std::string> chain = hole_chain(pr, done, mids, m, mid, pose, theta0)) {
          w = refute(pr, m, mid, s_fail, nullptr, options.escape_paths, [&](double s_star) -> std::optional<std::string> {
            if (!pr.hole_on(m, mid - kRefEps, mid + kRefEps, 0, s_star)) return std::nullopt;
            return *chain;
          }, s_break);
        }
        if (!w) w = refute_squeeze(pr, m, *slab, s_fail, witness);
        // From where the proof stopped: there the hole at the proof's witness is one the object
        // can be in (the proof followed it from the object's own, piece by piece: a hole at a
        // fixed orientation through each piece, linked at the pieces' ends by the hole on the arc
        // between), then at that orientation to s*. For a hole that has drifted off the slab's
        // middle since the step's start (a merge late in a long move, say). Not from an
        // immobilizing start, where the first step's chain begins at a small s only.
        if (!w && !(done.empty() && immobilizing_start))
          w = refute(pr, m, witness, s_fail, nullptr, options.escape_paths,
                     [&](double s_star) -> std::optional<std::string> {
                       if (!pr.hole_on(m, witness - kRefEps, witness + kRefEps, s_fail, s_star)) return std::nullopt;
                       return "; the object's hole is followed by the proof's witness to s = " + shortest(s_fail) +
                              ", then at its orientation";
                     }, s_break);
        if (!w) {
          // Where the proof stopped: the moving disc there (the user's coordinates) and the
          // orientation of the hole the walk followed.
          w = unproven("neither a cage nor an escape could be proven past this s", s_fail);
          const k::Scene at = pr.world_scene_at(m, s_fail);
          w->disc_x = at.discs[st.disc].x(), w->disc_y = at.discs[st.disc].y();
          w->theta = witness;
        }
        sr.verdict = w->kind == "unproven" ? Verdict::Undecided : Verdict::Refuted;
        sr.witness = *w;
      }
    }
    sr.decided_by = pr.high_precision || options.exact_only ? DecidedBy::Exact : DecidedBy::Filter;
    sr.cells = static_cast<int>(pr.boxes - boxes0);
    if (caged(sr.verdict)) (pr.high_precision || options.exact_only ? rep.exact_steps : rep.filtered_steps)++;
    if (const k::CompleteCage c = k::hole_interval(pr.scene_at(m, 1), slab ? slab->mid : theta0); c.caged())
      sr.min_margin = c.margin;
    q[st.disc] = m.to;
    if (!caged(sr.verdict) && !rep.first_failure) rep.first_failure = sr.index;
    rep.verdict = worse(rep.verdict, sr.verdict);
    rep.steps.push_back(sr);
    if (options.progress) options.progress(i + 1, plan.steps.size());
  }
  rep.boxes += pr.boxes;
}

/// Steps certified before the first failure (all of them when none failed).
size_t proven_steps(const Report& rep) {
  return rep.first_failure ? static_cast<size_t>(*rep.first_failure) : rep.steps.size();
}
}  // namespace

void certify_caged_steps(const io::PlanSpec& plan, const exact::Frame& f, std::array<QPoint, 3> q, size_t first,
                         Report& rep, const CertifyOptions& options) {
  const Report before = rep;
  walk_caged_steps(plan, f, q, first, rep, options, false);
  if (caged(rep.verdict) || rep.start != Verdict::Certified || !rep.first_failure) return;
  const StepReport& failed = rep.steps[*rep.first_failure];
  if (failed.verdict == Verdict::Refuted) return;  // proven (an escape or a squeeze): nothing to add
  // Unproven: the slabs' ends may have been chosen where a hole opened later, between them and
  // the object's (no transition to a slab without it is then jammed); the walk once more with
  // the ends nearer the hole, kept if it gets further.
  Report again = before;
  walk_caged_steps(plan, f, q, first, again, options, true);
  const long boxes = rep.boxes + (again.boxes - before.boxes);
  if (proven_steps(again) > proven_steps(rep) ||
      (!caged(again.verdict) && proven_steps(again) == proven_steps(rep) &&
       again.steps[*again.first_failure].verdict == Verdict::Refuted))
    rep = again;
  rep.boxes = boxes;
}

ExactMaxIcs complete_max_ics(const io::SceneSpec& scene, int disc, const io::Number& dx, const io::Number& dy,
                             int max_digits) {
  if (disc < 0 || disc > 2) throw io::InputError("--disc", "disc index " + std::to_string(disc) + " out of range 0..2");
  const exact::Frame f = exact::make_frame(scene, false);
  const exact::Pose3 world_pose = exact::pose_of(scene.object_pose);
  const Body body = make_body(f.vertices, f.radius);
  const LocalFrame lf(world_pose, body);
  const exact::Pose3 pose = lf.local(world_pose);
  std::array<QPoint, 3> q = exact::disc_centres_rational(f, scene);
  for (QPoint& c : q) c = lf.local(c);
  const Q vx = exact::rational(dx.text), vy = exact::rational(dy.text);
  if (vx == Q(0) && vy == Q(0)) throw io::InputError("--dir", "direction must be a finite non-zero vector");
  const k::Scene ks = lf.kernel_scene(scene, body, pose, q);
  const double norm = std::hypot(vx.doubleValue(), vy.doubleValue());
  const k::CompleteMaxIcs fp = k::max_ics_complete(ks, disc, k::Vec2(vx.doubleValue(), vy.doubleValue()) / norm);
  if (fp.status != k::MaxIcsStatus::Ok) throw io::InputError("discs", fp.message);
  if (fp.event.kind == k::CompleteMotionEvent::Kind::Limit)
    throw io::InputError("--dir", "the object stays caged under the complete criterion along this direction as far as "
                                  "the search goes (" + std::to_string(fp.max_ics) + "): nothing to bracket");
  const bool squeeze = fp.event.kind == k::CompleteMotionEvent::Kind::Vanishes;
  const double theta0 = scene.object_pose[2].value;
  Prover pr(scene, body, lf, pose, q);
  const double t_guess = fp.max_ics / norm;  // travel in units of |(dx, dy)|
  const bool immobilizing = fp.start.caged() && fp.start.hi - fp.start.lo < 1e-6;
  // The bracket [t_lo, t_hi] of travel (units of |(dx, dy)|) proven: a certified move to t_lo, an
  // escape or squeeze proven at s* t_hi. Width: the pair's distance reaches the object's width
  // across an edge of P - P plus 2r at a root of a quadratic, isolated exactly.
  auto attempt = [&](const Q& t_lo, const Q& t_hi, const std::optional<double>& width) -> std::optional<ExactMaxIcs> {
    Motion lo, hi;
    lo.q = hi.q = q;
    lo.k = hi.k = disc;
    lo.to = {q[disc][0] + t_lo * vx, q[disc][1] + t_lo * vy};
    hi.to = {q[disc][0] + t_hi * vx, q[disc][1] + t_hi * vy};
    std::optional<Slab> slab = prove_start(pr, q, pose, theta0);
    if (!slab) throw io::InputError("discs", "the start could not be proven caged under the complete criterion");
    Slab s_hi = *slab;
    double s_fail = 0, w_lo = theta0, w_hi = theta0;
    std::string note;
    auto first_step = [&](const Motion& mm, Slab& sl, double& w) {
      return immobilizing ? prove_first_step(pr, mm, sl, w, theta0, &s_fail, &note) : prove_step(pr, mm, sl, w, &s_fail);
    };
    // The lower end a certified move: first for an opening (a bracket whose lower end fails is
    // given up before the costlier refutation), after the exact squeeze is tried for a squeeze.
    if (!squeeze && !first_step(lo, *slab, w_lo)) return std::nullopt;
    if (first_step(hi, s_hi, w_hi)) return std::nullopt;
    // A squeeze of the triangle of three edge contacts: located exactly, a root of a quadratic
    // (squeeze_event.hpp), past where the proof stopped; the proof of the move to t_hi up to
    // there and the triangle's structure past it show the cage up to the root, nothing more is
    // needed.
    const std::optional<ExactSqueeze> exact_sq =
        squeeze && !immobilizing ? exact_squeeze(pr, hi, s_hi, s_fail, w_hi) : std::nullopt;
    // An opening (or a merge with one): a proven escape; a hole that shrinks to nothing: a
    // proven squeeze of the part the proof followed (from an immobilizing start only past the
    // small s where its chain begins: not tried).
    std::optional<Witness> w =
        exact_sq ? std::optional<Witness>(Witness{}) : squeeze ? (immobilizing ? std::nullopt : refute_squeeze(pr, hi, s_hi, s_fail, w_hi))
                : refute(pr, hi, theta0, s_fail, nullptr, false, [&](double s_star) {
                    return start_hole(pr, hi, pose, theta0, s_star) ? std::optional<std::string>("") : std::nullopt;
                  });
    // From where the proof stopped, at its witness (as the plan walk does; the hole there is the
    // object's, followed piece by piece), for an opening the hole at the start's orientation
    // does not reach (a merge with an interval that opens, say).
    if (!w && !squeeze && !immobilizing)
      w = refute(pr, hi, w_hi, s_fail, nullptr, false, [&](double s_star) -> std::optional<std::string> {
        if (!pr.hole_on(hi, w_hi - kRefEps, w_hi + kRefEps, s_fail, s_star)) return std::nullopt;
        return std::string();
      });
    if (!w) return std::nullopt;
    // Without the exact squeeze, the lower end a certified move (with it the proof of the move to
    // t_hi up to where it stopped and the triangle's structure past it show the cage instead).
    if (squeeze && !exact_sq && !first_step(lo, *slab, w_lo)) return std::nullopt;
    ExactMaxIcs r;
    // The bracket in length: t_lo |v| from below, s* t_hi |v| from above (MPFI, outward).
    Mpfi::precision() = 256;
    const Mpfi len = Mpfi::sqrt(Mpfi(vx * vx + vy * vy));
    Q lo_q = (Mpfi(t_lo) * len).lower_q(), hi_q = (Mpfi(Q(w->s) * t_hi) * len).upper_q();
    if (exact_sq) {
      const Mpfi travel = exact_sq->s * Mpfi(t_hi) * len;
      lo_q = travel.lower_q(), hi_q = travel.upper_q();
      r.squeeze_edges.assign(exact_sq->edges.begin(), exact_sq->edges.end());
    }
    Mpfi::precision() = 64;
    const double rel = ((hi_q - lo_q) / hi_q).doubleValue();
    // The digits the bracket supports (at most the ones asked for), and the bounds to two more.
    // The most digits (at most those asked for) to which every number of the bracket rounds
    // alike: the exact value correctly rounded ([0.1038, 0.1040] gave 0.10 from the bracket's
    // width alone; 0.104 is as sure).
    int digits = std::min(max_digits, std::max(1, static_cast<int>(std::floor(-std::log10(rel)))) + 2);
    while (digits > 1 && exact::rounded_decimal(lo_q, digits) != exact::rounded_decimal(hi_q, digits)) --digits;
    r.lo = exact::decimal_down(lo_q, digits + 2);
    r.hi = exact::decimal_up(hi_q, digits + 2);
    r.value = exact::rounded_decimal(lo_q, digits);
    r.value_double = fp.max_ics;
    r.event = squeeze ? "squeeze" : "opening";
    r.i = w->i, r.j = w->j;
    if (width) r.width = *width;
    r.decided_by = pr.high_precision ? DecidedBy::Exact : DecidedBy::Filter;
    return r;
  };
  if (!squeeze) {
    // The pair's width events (section 8): |q_k + t v - q_o| = h_e + 2r, a sign change of the
    // exact width_sign isolated by bisection on rationals, near the floating-point value.
    const int i = fp.event.i, j = fp.event.j;
    if (i == disc || j == disc) {
      const int o = i == disc ? j : i;
      auto w_at = [&](const Q& t) { return QPoint{q[disc][0] + t * vx - q[o][0], q[disc][1] + t * vy - q[o][1]}; };
      const Q a0(t_guess * (1 - 1e-6)), b0(t_guess * (1 + 1e-6));
      for (int e = 0; e < static_cast<int>(body.difference.size()); ++e) {
        if (!(width_sign(body, w_at(a0), e) > 0 && width_sign(body, w_at(b0), e) < 0)) continue;
        Q a = a0, b = b0;
        for (int it = 0; it < 160 && ((b - a) / b).doubleValue() > 1e-40; ++it) {
          const Q mid = (a + b) / Q(2);
          const int sg = width_sign(body, w_at(mid), e);
          if (sg == 0) a = b = mid;
          else (sg > 0 ? a : b) = mid;
        }
        if (a == b) {  // the root itself (a rational): step off it
          const Q eps = a * exact::rational("1e-" + std::to_string(max_digits + 4));
          a -= eps, b += eps;
        }
        // Strictly on either side of the root (a decimal each, a few digits beyond the asked).
        Q t_lo = exact::rational(exact::decimal_down(a, max_digits + 4));
        Q t_hi = exact::rational(exact::decimal_up(b, max_digits + 4));
        if (width_sign(body, w_at(t_lo), e) <= 0) t_lo = a - (b - a);
        if (width_sign(body, w_at(t_hi), e) >= 0) t_hi = b + (b - a);
        const size_t n = body.difference.size();
        const QPoint& va = body.difference[e];
        const QPoint& vb = body.difference[(e + 1) % n];
        const double nx = (vb[1] - va[1]).doubleValue(), ny = (va[0] - vb[0]).doubleValue();
        const double h = (nx * va[0].doubleValue() + ny * va[1].doubleValue()) / std::hypot(nx, ny);
        if (const auto r = attempt(t_lo, t_hi, h + 2 * body.r.doubleValue())) return *r;
      }
    }
  }
  for (double delta : {1e-9, 1e-7, 1e-5, 1e-3})
    if (const auto r = attempt(Q(t_guess * (1 - delta)), Q(t_guess * (1 + delta)), std::nullopt)) return *r;
  throw io::InputError("--dir", "the complete MaxICS could not be bracketed (no certificate found near the floating-point value " +
                                    std::to_string(fp.max_ics) + ")");
}

}  // namespace ics::certify::complete

namespace ics::certify {
ExactMaxIcs exact_complete_max_ics(const io::SceneSpec& scene, int k, const io::Number& dx, const io::Number& dy,
                                   int digits) {
  return complete::complete_max_ics(scene, k, dx, dy, digits);
}
}  // namespace ics::certify
