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
#include <optional>

#include "complete_certificate.hpp"
#include "exact_algebra.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/escape.hpp"
#include "interval_numbers.hpp"
#include "squeeze_check.hpp"
#include "ics/io/error.hpp"

namespace ics::certify::complete {
namespace {

using exact::Iv;
using exact::Mpfi;
using exact::rational_of_double;
namespace k = ics::kernel;
constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {2, 0}};

/// Arcs (radians) from which (M) tries the width of P when the box check fails (pairs_by_width).
constexpr double kWidthArc = 1.0 / 64;
/// Arc pieces no longer than this (radians) before any subdivision: well below a half turn.
constexpr double kArcPiece = 0.25;

/// The ends of the base pieces of [a, b] (a < b), each no longer than kArcPiece.
std::vector<double> arc_points(double a, double b) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / kArcPiece)));
  std::vector<double> p;
  for (int i = 0; i < n; ++i) p.push_back(a + (b - a) * i / n);
  p.push_back(b);
  return p;
}

/// The outward direction at x of the convex polygon's nearest feature: the edge's normal, or from
/// the vertex to x (floating point: a proposal for a certificate).
DPoint outward(const std::vector<k::Vec2>& poly, const k::Vec2& x) {
  bool vertex = false;
  int index = 0;
  k::signed_distance_feature(poly, x, &vertex, &index);
  if (vertex) return {x.x() - poly[index].x(), x.y() - poly[index].y()};
  const k::Vec2 e = poly[(index + 1) % poly.size()] - poly[index];
  return {e.y(), -e.x()};
}

struct Slab {
  double a = 0, b = 0;  ///< orientations of the two jammed ends (a < b)
  double mid = 0;       ///< the middle of the hole interval they were chosen around
  /// The hole exists at every orientation: no ends; the pairs must meet all around, from 0 to
  /// 2 pi exactly (orientation(2 pi) is orientation(0): the pieces close the circle).
  bool whole = false;
};

/// The frame the proofs are made in: the world translated exactly by -origin, the origin the
/// object's vertex mean at its pose, rounded to doubles (a binary rational: any origin will do,
/// applied exactly). The question is invariant under translations; the intervals' and the
/// proposals' rounding is not: at 1e6 a world coordinate's ulp (1.2e-10) is wider than a closing
/// move's hole (~1e-9), and no box could be proven there. What is reported (disc positions,
/// escape paths) is computed in the user's coordinates (Prover::world_scene_at).
struct LocalFrame {
  double ox = 0, oy = 0;
  QPoint origin{Q(0), Q(0)};
  LocalFrame(const exact::Pose3& world_pose, const Body& body) {
    const k::Vec2 rc = turned_centroid(world_pose.theta.doubleValue(), body);
    ox = world_pose.x.doubleValue() + rc.x();
    oy = world_pose.y.doubleValue() + rc.y();
    origin = {rational_of_double(ox), rational_of_double(oy)};
  }
  /// R(theta) c, c the body's vertex mean (floating point: for proposals and what is reported).
  static k::Vec2 turned_centroid(double theta, const Body& body) {
    return k::rotate(theta, k::Vec2(body.centroid[0].doubleValue(), body.centroid[1].doubleValue()));
  }
  QPoint local(const QPoint& p) const { return {p[0] - origin[0], p[1] - origin[1]}; }
  exact::Pose3 local(const exact::Pose3& p) const { return {p.x - origin[0], p.y - origin[1], p.theta}; }
  /// The scene's floating-point form in this frame (for proposals only): the polygon about its
  /// vertex mean (exact differences rounded once, however far the object frame's origin is), its
  /// pose moved to match, and the discs at q (local).
  k::Scene kernel_scene(const io::SceneSpec& scene, const Body& body, const exact::Pose3& local_pose,
                        const std::array<QPoint, 3>& q) const {
    k::Scene sc = io::to_kernel(scene);
    for (size_t i = 0; i < sc.polygon.size(); ++i)
      sc.polygon[i] = {body.polygon[i][0].doubleValue(), body.polygon[i][1].doubleValue()};
    // world = R p + t with p = p' + c: the new pose's translation is t + R c (about 0 here).
    const k::Vec2 rc = turned_centroid(local_pose.theta.doubleValue(), body);
    sc.object_pose.x = (local_pose.x + rational_of_double(rc.x())).doubleValue();
    sc.object_pose.y = (local_pose.y + rational_of_double(rc.y())).doubleValue();
    for (int i = 0; i < 3; ++i) sc.discs[i] = {q[i][0].doubleValue(), q[i][1].doubleValue()};
    return sc;
  }
  /// A pose of the kernel scene (the polygon about its vertex mean c, local) in the world and
  /// the scene's object frame: x + origin - R(theta) c.
  k::Pose world_pose(const k::Pose& p, const Body& body) const {
    const k::Vec2 rc = turned_centroid(p.theta, body);
    return {p.x + ox - rc.x(), p.y + oy - rc.y(), p.theta};
  }
};

class Prover {
 public:
  /// mpfi_only: no Interval_nt filter, every check in MPFI (the reference the filter is tested against).
  /// The scene in the local frame `lf`: exact pose `local_pose`, discs at q (local); the user's
  /// own (world) scene is kept for what is reported in it: the start's collision check and escape
  /// paths, with the tolerances of its coordinates' rounding.
  Prover(const io::SceneSpec& scene, const Body& body, const LocalFrame& lf, const exact::Pose3& local_pose,
         const std::array<QPoint, 3>& q, bool mpfi_only = false, long box_budget = 400000)
      : box_budget_(box_budget), body_(body), lf_(lf), base_(lf.kernel_scene(scene, body, local_pose, q)),
        world_(io::to_kernel(scene)), iv_(body_), mpfi_only_(mpfi_only) {
    for (const QPoint& v : body_.difference) diff_d_.push_back({v[0].doubleValue(), v[1].doubleValue()});
    r_d_ = body_.r.doubleValue();
  }

  const Body& body() const { return body_; }
  const LocalFrame& frame() const { return lf_; }
  /// The world scene (the user's numbers) with the discs of m at s, each rounded once.
  k::Scene world_scene_at(const Motion& m, double s) const {
    k::Scene sc = world_;
    for (int i = 0; i < 3; ++i) {
      const QPoint p = m.at(i, Q(s));
      sc.discs[i] = {(p[0] + lf_.origin[0]).doubleValue(), (p[1] + lf_.origin[1]).doubleValue()};
    }
    return sc;
  }
  long boxes = 0;
  bool high_precision = false;
  /// Boxes one step (or one refutation) may try before it is given up as unproven
  /// (CertifyOptions::box_budget).
  const long box_budget_;
  long budget_end = box_budget_;
  void new_budget() { budget_end = boxes + box_budget_; }

  /// The floating-point scene with the discs of m at s.
  k::Scene scene_at(const Motion& m, double s) const {
    k::Scene sc = base_;
    for (int i = 0; i < 3; ++i) {
      const auto p = m.approx(i, s);
      sc.discs[i] = {p[0], p[1]};
    }
    return sc;
  }

  /// A check on the filter's intervals; at the leaves of a subdivision (`leaf`) MPFI at 128 and
  /// 512 bits when the intervals cannot.
  template <class F>
  bool prove(F f, bool leaf) {
    if (++boxes > budget_end) return false;
    if (!mpfi_only_) {
      CGAL::Protect_FPU_rounding<true> guard;
      if (f(iv_)) return true;
    }
    if (!leaf && !mpfi_only_) return false;
    for (mpfr_prec_t p : {128, 512}) {
      Mpfi::precision() = p;
      const Checker<Mpfi> mp(body_);
      const bool ok = f(mp);
      Mpfi::precision() = 64;
      if (ok) {
        high_precision = true;
        return true;
      }
    }
    return false;
  }

  /// The slab around theta_ref at the configuration: the hole interval, each end pushed into its
  /// jam band to where the jam is deepest.
  std::optional<Slab> guess(const k::Scene& sc, double theta_ref) const {
    const k::CompleteCage c = k::hole_interval(sc, theta_ref);
    if (c.status != k::CompleteStatus::Caged) return std::nullopt;
    if (c.whole_circle) {
      Slab w;
      w.whole = true, w.a = 0, w.b = 2 * M_PI, w.mid = theta_ref;
      return w;
    }
    const k::CompleteSlices sl(sc);
    Slab s;
    s.a = deepest(sl, c.lo, -1);
    s.b = deepest(sl, c.hi, +1);
    s.mid = 0.5 * (c.lo + c.hi);
    if (!(s.b - s.a < 2 * M_PI - 4 * kArcPiece)) return std::nullopt;
    return s;
  }

  /// The slab with each end moved to the deepest jam near where it was (a grid over 0.3 rad on
  /// either side, never into the hole interval around theta_ref): for when the guess's ends, in
  /// the bands next to the object's hole, cannot be reached from the old ones through jammed
  /// orientations, because another hole has opened between (a pentagon's band next to the
  /// slab's end split off a hole of its own, and later gave way beside it).
  std::optional<Slab> near_old_ends(const k::Scene& sc, const Slab& old, double theta_ref) const {
    if (old.whole) return std::nullopt;
    const k::CompleteCage c = k::hole_interval(sc, theta_ref);
    if (c.status != k::CompleteStatus::Caged || c.whole_circle) return std::nullopt;
    const k::CompleteSlices sl(sc);
    auto deepest_in = [&](double lo, double hi, double& at) {  // the smallest margin of 65 points
      double best = INFINITY;
      grid_extreme(sl, lo, hi, 64, true, -1, best, at);
      return best < 0;
    };
    Slab s;
    s.mid = 0.5 * (c.lo + c.hi);
    if (!deepest_in(old.a - 0.3, std::min(old.a + 0.3, c.lo), s.a) ||
        !deepest_in(std::max(old.b - 0.3, c.hi), old.b + 0.3, s.b) || !(s.b - s.a < 2 * M_PI - 4 * kArcPiece))
      return std::nullopt;
    return s;
  }

  /// The slab with each end at the first local minimum of the jam margin past the hole's end (a
  /// doubling grid from 1e-4 rad to half a radian out, 13 points: it is tried at every failure
  /// that the other proposals do not mend): the band right next to the hole, for when the
  /// deepest jam lies further out, past orientations where a pair is about to part (a heptagon's
  /// slab held one: pair 0-1 parted inside it, next to a band 0.0016 deep beside the hole).
  std::optional<Slab> first_band(const k::Scene& sc, double theta_ref) const {
    const k::CompleteCage c = k::hole_interval(sc, theta_ref);
    if (c.status != k::CompleteStatus::Caged || c.whole_circle) return std::nullopt;
    const k::CompleteSlices sl(sc);
    auto first_min = [&](double end, double sigma, double& at) {
      double prev = INFINITY, prev_at = end;
      for (double w = 1e-4; w <= 0.5; w *= 2) {
        const double th = end + sigma * w, v = sl.jam_margin(th);
        if (prev < 0 && v > prev) {
          at = prev_at;
          return true;
        }
        prev = v, prev_at = th;
      }
      return false;  // no band with a minimum within half a radian: the deepest-jam proposal's case
    };
    Slab s;
    s.mid = 0.5 * (c.lo + c.hi);
    if (!first_min(c.lo, -1, s.a) || !first_min(c.hi, +1, s.b) || !(s.b - s.a < 2 * M_PI - 4 * kArcPiece))
      return std::nullopt;
    return s;
  }

  /// Where to look for the hole in a slab (floating point: a proposal): its middle when the hole
  /// is there, else the orientation of the largest jam margin on a grid over the slab (the hole
  /// moves inside a slab as the discs move: after a rotation cycle it is far from the middle).
  double hole_reference(const k::Scene& sc, const Slab& slab) const {
    const k::CompleteSlices sl(sc);
    if (slab.whole || sl.jam_margin(slab.mid) > 0) return slab.mid;
    double best = -INFINITY, at = slab.mid;
    grid_max(sl, slab.a, slab.b, best, at);
    return at;
  }

  /// The largest (sign +1) or smallest (sign -1) jam margin on an n-grid of [a, b], its ends
  /// included when `ends`, where it beats `best` (then `best` and `at` are updated: true).
  static bool grid_extreme(const k::CompleteSlices& sl, double a, double b, int n, bool ends, int sign, double& best,
                           double& at) {
    bool found = false;
    for (int i = ends ? 0 : 1; i <= (ends ? n : n - 1); ++i) {
      const double th = a + (b - a) * i / n;
      const double j = sl.jam_margin(th);
      if (sign * j > sign * best) best = j, at = th, found = true;
    }
    return found;
  }
  /// The largest jam margin on the 255 inner points of a 256-grid of [a, b] (grid_extreme).
  static bool grid_max(const k::CompleteSlices& sl, double a, double b, double& best, double& at) {
    return grid_extreme(sl, a, b, 256, false, +1, best, at);
  }

  /// The orientation of the largest jam margin in the slab (a grid of 256, and w itself):
  /// where the hole is deepest (floating point: a proposal).
  double witness_in(const k::Scene& sc, const Slab& slab, double w) const {
    const k::CompleteSlices sl(sc);
    // Candidates: the kernel's hole around w, and the largest margin on a grid of the slab; the
    // best refined by golden section within its neighbourhood (near a closing move's end the hole
    // is a flat region of margins ~1e-9, and only its deepest point has a provable margin).
    double at = w, best = sl.jam_margin(w), half = 1e-3;
    if (const k::CompleteCage h = k::hole_interval(sc, w); h.caged() && !h.whole_circle) {
      const double mid = 0.5 * (h.lo + h.hi), v = sl.jam_margin(mid);
      if (v > best) best = v, at = mid;
      half = std::max(0.5 * (h.hi - h.lo), 1e-9);
    }
    const double a = slab.whole ? w - M_PI : slab.a, b = slab.whole ? w + M_PI : slab.b;
    if (grid_max(sl, a, b, best, at)) half = (b - a) / 256;
    const double refined = sl.deepest_hole(at - half, at + half, 80);
    return sl.jam_margin(refined) > best ? refined : at;
  }

  /// A common point of the C-obstacles at theta (world position of the vertex mean).
  DPoint jam_point(const k::Scene& sc, double theta) const {
    const k::CompleteSlices sl(sc);
    k::OffsetFit fit;
    sl.jam_margin(theta, &fit);
    const k::Vec2 t = sl.origin() + k::rotate(theta, fit.u);
    return {t.x(), t.y()};
  }
  /// A point in both C-obstacles of pair (i, j) at theta.
  DPoint pair_point(const k::Scene& sc, double theta, int i, int j) const {
    const k::CompleteSlices sl(sc);
    const k::OffsetFit fit = sl.fit(theta, {i, j});
    const k::Vec2 t = sl.origin() + k::rotate(theta, fit.u);
    return {t.x(), t.y()};
  }
  /// The Farkas directions at theta: the outward normal of each disc's nearest feature at the
  /// offset fit's minimiser (body frame).
  std::array<DPoint, 3> farkas_normals(const k::Scene& sc, double theta) const {
    const k::CompleteSlices sl(sc);
    k::OffsetFit fit;
    sl.jam_margin(theta, &fit);
    std::array<DPoint, 3> n;
    for (int i = 0; i < 3; ++i) n[i] = outward(sl.polygon(), k::rotate(-theta, sl.discs()[i]) - fit.u);
    return n;
  }

  // --- proofs with subdivision ---

  Box box(double a, double b, double s0, double s1) const {
    Box bx;
    bx.a = orientation(a);
    bx.b = orientation(b);
    bx.point = a == b;
    bx.s0 = s0, bx.s1 = s1;
    return bx;
  }

  /// (J) at orientation theta for s in [s0, s1].
  bool jam_on(const Motion& m, double theta, double s0, double s1, int depth = 0) {
    const double sm = 0.5 * (s0 + s1);
    const DPoint tau = jam_point(scene_at(m, sm), theta);
    const Box bx = box(theta, theta, s0, s1);
    const bool leaf = depth >= 10 || m.k < 0;
    if (prove([&](const auto& c) { return c.jam(bx, m, tau); }, leaf)) return true;
    if (leaf) return false;
    return jam_on(m, theta, s0, sm, depth + 1) && jam_on(m, theta, sm, s1, depth + 1);
  }
  /// (T) the jam on the arc from a to b at s.
  bool jam_arc(const Motion& m, double a, double b, double s, int depth = 0) {
    if (a == b) return true;
    if (b - a > kArcPiece) return over_arc(a, b, [&](double x, double y) { return jam_arc(m, x, y, s, depth); });
    const DPoint tau = jam_point(scene_at(m, s), 0.5 * (a + b));
    const Box bx = box(a, b, s, s);
    const bool leaf = depth >= 12;
    if (prove([&](const auto& c) { return c.jam(bx, m, tau); }, leaf)) return true;
    if (leaf) return false;
    const double mid = 0.5 * (a + b);
    return jam_arc(m, a, mid, s, depth + 1) && jam_arc(m, mid, b, s, depth + 1);
  }
  /// Splits [a, b] (a < b, or a == b) into the base pieces of arc_points and calls f on each.
  template <class F>
  bool over_arc(double a, double b, F f) {
    if (a == b) return f(a, b);
    const std::vector<double> p = arc_points(a, b);
    for (size_t i = 0; i + 1 < p.size(); ++i)
      if (!f(p[i], p[i + 1])) return false;
    return true;
  }
  /// The edge of P - P whose offset's cone holds the direction x (floating point: a proposal for
  /// Checker::in_edge_cone), or -1.
  int edge_towards(const std::array<double, 2>& x) const {
    const size_t n = diff_d_.size();
    for (size_t e = 0; e < n; ++e) {
      const auto& a = diff_d_[e];
      const auto& b = diff_d_[(e + 1) % n];
      double nx = b[1] - a[1], ny = a[0] - b[0];
      const double len = std::hypot(nx, ny);
      nx *= 2 * r_d_ / len, ny *= 2 * r_d_ / len;
      const double c1x = a[0] + nx, c1y = a[1] + ny, c2x = b[0] + nx, c2y = b[1] + ny;
      if (c1x * x[1] - c1y * x[0] > 0 && x[0] * c2y - x[1] * c2x >= 0) return static_cast<int>(e);
    }
    return -1;
  }

  /// (M) for the pairs one at a time, the box check or else the width of P across the edge of
  /// P - P the pair's direction points to (exact in the distance: a pair about to part at the
  /// edge's normal is proven however small its margin). *touch: the width is attained exactly at
  /// an end of the box in s and the orientation where the pair then touches lies in the box's
  /// closed arc (both exact): zero margin.
  bool pairs_by_width(const Motion& m, const Box& bx, double a, double b, bool leaf, bool* touch) {
    bool touched = false;
    for (const auto& pr : kPairs) {
      const int i = pr[0], j = pr[1];
      if (prove([&](const auto& c) { return c.pair_meets(i, j, bx, m); }, leaf)) continue;
      const bool moves = m.k == i || m.k == j;
      const double sm = 0.5 * (bx.s0 + bx.s1), tm = 0.5 * (a + b);
      const auto qi = m.approx(i, sm), qj = m.approx(j, sm);
      const k::Vec2 x = k::rotate(-tm, k::Vec2(qi[0] - qj[0], qi[1] - qj[1]));
      const int e = edge_towards({x.x(), x.y()});
      if (e < 0) return false;
      for (double s : moves && bx.s1 > bx.s0 ? std::vector<double>{bx.s0, bx.s1} : std::vector<double>{bx.s0}) {
        const int w = width_sign(body_, m, i, j, e, s);
        if (w < 0) return false;
        if (w == 0 && touches_in_arc(body_, m, i, j, e, s, bx)) touched = true;
      }
      if (!prove([&](const auto& c) { return c.in_edge_cone(i, j, bx, m, e); }, leaf)) return false;
      high_precision = true;  // width_sign is exact rational arithmetic
    }
    if (touched && touch) *touch = true;
    return true;
  }

  /// (M) every pair meets on [a, b] x [s0, s1]. *touch as for pairs_by_width.
  bool pairs_on(const Motion& m, double a, double b, double s0, double s1, bool* touch = nullptr, int depth = 0) {
    const Box bx = box(a, b, s0, s1);
    const bool leaf = depth >= 24;
    if (prove([&](const auto& c) { return c.pairs_meet(bx, m); }, leaf)) return true;
    // The width route once the arcs are short (kWidthArc): on long ones the box check fails for
    // its relaxation, which a split mends as cheaply; trying it at every failing box cost 20%.
    if ((b - a <= kWidthArc || leaf) && pairs_by_width(m, bx, a, b, leaf, touch)) return true;
    if (leaf) return false;
    const bool split_s = m.k >= 0 && s1 > s0 && (a == b || depth % 2 == 1);
    if (split_s) {
      const double sm = 0.5 * (s0 + s1);
      return pairs_on(m, a, b, s0, sm, touch, depth + 1) && pairs_on(m, a, b, sm, s1, touch, depth + 1);
    }
    if (a == b) return false;
    const double mid = 0.5 * (a + b);
    return pairs_on(m, a, mid, s0, s1, touch, depth + 1) && pairs_on(m, mid, b, s0, s1, touch, depth + 1);
  }
  /// The hole exists on [a, b] x [s0, s1]: the pairs meet and no point is common to all three.
  bool hole_on(const Motion& m, double a, double b, double s0, double s1, int depth = 0) {
    const double tm = 0.5 * (a + b), sm = 0.5 * (s0 + s1);
    const std::array<DPoint, 3> n = farkas_normals(scene_at(m, sm), tm);
    const Box bx = box(a, b, s0, s1);
    const bool leaf = depth >= 24;
    if (prove([&](const auto& c) { return c.no_triple(bx, m, n) && c.pairs_meet(bx, m); }, leaf)) return true;
    if (leaf) return false;
    const bool split_s = m.k >= 0 && s1 > s0 && (a == b || depth % 2 == 1);
    if (split_s)
      return hole_on(m, a, b, s0, sm, depth + 1) && hole_on(m, a, b, sm, s1, depth + 1);
    if (a == b) return false;
    return hole_on(m, a, tm, s0, s1, depth + 1) && hole_on(m, tm, b, s0, s1, depth + 1);
  }
  /// No common point on the arc [a, b] at s (pairs may be apart).
  bool no_triple_on(const Motion& m, double a, double b, double s, int depth = 0) {
    const double tm = 0.5 * (a + b);
    const std::array<DPoint, 3> n = farkas_normals(scene_at(m, s), tm);
    const Box bx = box(a, b, s, s);
    const bool leaf = depth >= 24;
    if (prove([&](const auto& c) { return c.no_triple(bx, m, n); }, leaf)) return true;
    if (leaf || a == b) return false;
    return no_triple_on(m, a, tm, s, depth + 1) && no_triple_on(m, tm, b, s, depth + 1);
  }

  /// The object's component is not empty on [s0, s1]: the hole at the witness orientation w
  /// exists for all s there (a no-common-point certificate is affine in s, so a box over the
  /// s-range proves it throughout). Where the hole has moved off w, a new witness where the
  /// jam margin is largest at s1 (floating point: a proposal), linked to w by the hole on the arc
  /// between them at s0 (one component). Without this a move that squeezes the object (its hole
  /// shrinks to nothing: a disc would have to pass through it) has jammed slab ends and meeting
  /// pairs, and would pass.
  bool hole_persists(const Motion& m, const Slab& slab, double& w, double s0, double s1) {
    if (!slab.whole) {
      // The witness as an orientation of the slab (it never leaves the object's component).
      while (w < slab.a) w += 2 * M_PI;
      while (w > slab.b) w -= 2 * M_PI;
      if (w < slab.a) return false;
    }
    if (hole_on(m, w, w, s0, s1)) return true;
    const double w2 = witness_in(scene_at(m, s1), slab, w);
    if (w2 == w) return false;
    const double lo = std::min(w, w2), hi = std::max(w, w2);
    if (!over_arc(lo, hi, [&](double a, double b) { return hole_on(m, a, b, s0, s0); })) return false;
    if (!hole_on(m, w2, w2, s0, s1)) return false;
    w = w2;
    return true;
  }

  /// (J) and (M) for the slab on [s0, s1].
  /// With every pair meeting at every orientation, a hole never touches the outside (both are
  /// open in the free space): no jams are needed.
  /// *touch: a pair touches somewhere (zero margin; pairs_by_width).
  bool piece(const Motion& m, const Slab& sl, double s0, double s1, bool* touch = nullptr) {
    return (sl.whole || (jam_on(m, sl.a, s0, s1) && jam_on(m, sl.b, s0, s1))) &&
           over_arc(sl.a, sl.b, [&](double a, double b) { return pairs_on(m, a, b, s0, s1, touch); });
  }

 private:
  /// Beyond the hole's end (sigma: which way), the orientation within half a radian where the
  /// three C-obstacles overlap most (the jam margin is least), searched on a doubling grid.
  /// With near_ends(): the first orientation of that grid where the jam is half as deep as its
  /// deepest: closer to the hole, so that a hole opening later far inside the band stays outside
  /// the slab.
  double deepest(const k::CompleteSlices& sl, double end, double sigma) const {
    double best = end + sigma * 1e-9, best_v = INFINITY;
    std::vector<std::pair<double, double>> grid;
    for (double w = 1e-7; w <= 0.5; w *= 2) {
      const double th = end + sigma * w;
      const double v = sl.jam_margin(th);
      grid.push_back({th, v});
      if (v < best_v) best_v = v, best = th;
      if (v > 0 && best_v < 0) break;  // out of the band again
    }
    if (near_ends_ && best_v < 0)
      for (const auto& [th, v] : grid)
        if (v <= 0.5 * best_v) return th;
    return best;
  }

 public:
  /// Slab ends proposed near the hole (see deepest) instead of where the jam is deepest.
  bool near_ends_ = false;

 private:

  Body body_;
  LocalFrame lf_;
  k::Scene base_, world_;
  Checker<Iv> iv_;
  bool mpfi_only_ = false;
  std::vector<std::array<double, 2>> diff_d_;  ///< P - P in doubles (proposals)
  double r_d_ = 0;
};

/// s for people: %g (std::to_string prints 1e-9 as 0.000000).
std::string shortest(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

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
                bool* critical = nullptr) {
  pr.new_budget();
  double s = 0, len = 1;
  bool fresh = false;
  std::vector<double> touches;  // the ends of the proven pieces where a pair touches
  // The ends of the pieces proven with the current slab since it was adopted, and the witness
  // there: where a change of slab may be tried when it fails where the proof stopped.
  struct Proven {
    double s, witness;
  };
  std::vector<Proven> since{{0.0, witness}};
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
      // The slab around the hole, else one whose ends stay near the old ones, else one whose ends
      // are in the bands right next to the hole.
      // Each candidate the proof can move to is tried on the piece from there to past where the
      // proof stopped; the first that holds is taken, else the first it can move to (a slab that
      // fails there again was taken, dropped for the next candidate and taken again in turn).
      std::optional<std::pair<Slab, Proven>> chosen, first_viable;
      for (int candidate = 0; candidate < 3 && !chosen; ++candidate) {
        const std::optional<Slab> g = candidate == 0   ? pr.guess(here, ref)
                                      : candidate == 1 ? pr.near_old_ends(here, slab, ref)
                                                       : pr.first_band(here, ref);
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
    if (len < 1e-9 || pr.boxes > pr.budget_end) {
      *s_fail = s;
      return false;
    }
  }
  if (critical) *critical = !touches.empty();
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
      *note = std::string("an immobilizing start: the object's hole is proven non-empty from s = ") +
              (s_free < 1e-8 ? "1e-9" : "1e-6") + " of the first caged step on";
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
    if (with_path) {
      // In the user's coordinates: the kernel's tolerances there allow for their rounding.
      k::Scene esc = pr.world_scene_at(m, s_star);
      if (pose) {
        esc.object_pose = *pose;
      } else {
        const k::CompleteSlices sl(pr.scene_at(m, s_star));
        k::OffsetFit fit;
        sl.jam_margin(theta_ref, &fit);
        esc.object_pose = pr.frame().world_pose(sl.scene_pose(k::rotate(theta_ref, fit.u), theta_ref), pr.body());
      }
      const k::EscapePath path = k::escape_path(esc);
      if (path.status == k::EscapeStatus::Found)
        for (const k::Pose& p : path.path) wt.path.push_back({p.x, p.y, p.theta});
    }
    return wt;
  };
  for (const double candidate : candidates) {
    const double s_star = std::min(1.0, candidate + 1e-12);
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
    // Refuted where the kernel finds no cage at the start, undecided where it does and the
    // certificates could not prove it.
    rep.start = c.caged() ? Verdict::Undecided : Verdict::Refuted;
    // As for the paper's criterion: a plan that starts uncaged needs approach steps.
    if (!c.caged() && first == 0)
      throw io::InputError("steps", "the plan does not start caged (complete criterion: " + c.message +
                                        ") and has no approach steps");
    Witness w = c.caged() ? unproven("the start could not be proven caged", 0) : Witness{};
    if (!c.caged()) {
      w.kind = "not-caged";
      w.note = c.message;
      w.theta = theta0;
    }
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
      const bool ok = done.empty() && immobilizing_start
                          ? prove_first_step(pr, m, *slab, witness, theta0, &s_fail, &note, &touches)
                          : prove_step(pr, m, *slab, witness, &s_fail, 0, &touches);
      if (!note.empty()) rep.note += (rep.note.empty() ? "" : "; ") + note;
      const SqueezeCheck squeeze =
          ok ? check_reachable_parts(pr.scene_at(m, 0), pr.scene_at(m, 1), m.k, witness, reach) : SqueezeCheck{};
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
        if (done.empty()) {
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
  if (proven_steps(again) > proven_steps(rep) ||
      (!caged(again.verdict) && proven_steps(again) == proven_steps(rep) &&
       again.steps[*again.first_failure].verdict == Verdict::Refuted))
    rep = again;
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
    if (!first_step(lo, *slab, w_lo)) return std::nullopt;
    if (first_step(hi, s_hi, w_hi)) return std::nullopt;
    // An opening (or a merge with one): a proven escape; a hole that shrinks to nothing: a
    // proven squeeze of the part the proof followed (from an immobilizing start only past the
    // small s where its chain begins: not tried).
    std::optional<Witness> w =
        squeeze ? (immobilizing ? std::nullopt : refute_squeeze(pr, hi, s_hi, s_fail, w_hi))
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
    ExactMaxIcs r;
    // The bracket in length: t_lo |v| from below, s* t_hi |v| from above (MPFI, outward).
    Mpfi::precision() = 256;
    const Mpfi len = Mpfi::sqrt(Mpfi(vx * vx + vy * vy));
    const Q lo_q = (Mpfi(t_lo) * len).lower_q(), hi_q = (Mpfi(Q(w->s) * t_hi) * len).upper_q();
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
