// The complete criterion's prover: the floating-point kernel proposes slabs, witnesses and
// certificates; the checkers (complete_certificate.hpp) prove them on boxes, subdivided.
#pragma once

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "cage_frame.hpp"
#include "complete_certificate.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/complete.hpp"
#include "interval_numbers.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify::complete {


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
inline std::vector<double> arc_points(double a, double b) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / kArcPiece)));
  std::vector<double> p;
  for (int i = 0; i < n; ++i) p.push_back(a + (b - a) * i / n);
  p.push_back(b);
  return p;
}

/// The outward direction at x of the convex polygon's nearest feature: the edge's normal, or from
/// the vertex to x (floating point: a proposal for a certificate).
inline DPoint outward(const std::vector<k::Vec2>& poly, const k::Vec2& x) {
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
/// move's hole (~1e-9), and no box could be proven there. Disc positions are reported in the
/// user's coordinates (Prover::world_scene_at); escape paths are found here and written as poses
/// of the scene's object frame (kernel::in_frame).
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
    const k::Vec2 t = centre_at(local_pose, body);
    sc.object_pose.x = t.x();
    sc.object_pose.y = t.y();
    for (int i = 0; i < 3; ++i) sc.discs[i] = {q[i][0].doubleValue(), q[i][1].doubleValue()};
    return sc;
  }
  /// A pose of the kernel scene (the polygon about its vertex mean c, local) in the world and
  /// the scene's object frame: x + origin - R(theta) c.
  k::Pose world_pose(const k::Pose& p, const Body& body) const {
    const k::Vec2 t = shifted(rational_of_double(p.x) + origin[0], rational_of_double(p.y) + origin[1],
                              rational_of_double(p.theta), body, -1);
    return {t.x(), t.y(), p.theta};
  }
  /// The inverse: a world pose of the scene's object frame as a pose of the kernel scene.
  k::Pose kernel_pose(const k::Pose& w, const Body& body) const {
    const exact::Pose3 p{rational_of_double(w.x) - origin[0], rational_of_double(w.y) - origin[1],
                         rational_of_double(w.theta)};
    const k::Vec2 t = centre_at(p, body);
    return {t.x(), t.y(), w.theta};
  }
  /// Where the vertex mean c is, local, with the object frame at the exact local pose p: t + R c.
  static k::Vec2 centre_at(const exact::Pose3& p, const Body& body) { return shifted(p.x, p.y, p.theta, body, +1); }
  /// (x, y) + sign R(theta) c in MPFI at 256 bits, rounded once. A double R c is off by 1e-10
  /// when the frame's origin is 1e6 from the object, 1e-7 of a 1e-3 object: its start, in
  /// contact, overlapped in the kernel.
  static k::Vec2 shifted(const Q& x, const Q& y, const Q& theta, const Body& body, int sign) {
    const mpfr_prec_t keep = Mpfi::precision();
    Mpfi::precision() = 256;
    const Mpfi th(theta), c = Mpfi::cos(th), s = Mpfi::sin(th), k(sign);
    const Mpfi cx(body.centroid[0]), cy(body.centroid[1]);
    const k::Vec2 out((Mpfi(x) + k * (c * cx - s * cy)).mid(), (Mpfi(y) + k * (s * cx + c * cy)).mid());
    Mpfi::precision() = keep;
    return out;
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
      // No minimum within half a radian: the samples fell all the way, the last is the deepest
      // (a 7-gon's band below its hole had its minimum 0.54 rad away, while the slabs of the
      // other proposals reached past a pair about to part above the hole: the step was
      // `undecided` at 0.954, its complete plan replaced by the paper's).
      if (prev < 0) {
        at = prev_at;
        return true;
      }
      return false;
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

  /// The kernel's jam margin at theta is positive: a hole there (floating point: a proposal).
  bool in_hole(const k::Scene& sc, double theta) const { return k::CompleteSlices(sc).jam_margin(theta) > 0; }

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
    double out = sl.jam_margin(refined) > best ? refined : at;
    // Also within 1e-3 of w: where the hole has just moved off w, the kernel's hole at w is the
    // one point w (a jam margin within its tolerance of zero is a jam), the search above spans
    // 1e-9, and the grid over the slab steps over the hole. A release from a grasp 1e-9 diameters
    // short of immobilization crept towards the s where the hole left w (400 000 boxes, 43 s,
    // before the other slab policy took the step).
    if (half < 1e-3) {
      const double near = sl.deepest_hole(w - 1e-3, w + 1e-3, 80);
      if (sl.jam_margin(near) > std::max(best, sl.jam_margin(out))) out = near;
    }
    return out;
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
  /// The jam on the arc from a to b for every s in [s0, s1] (boxes split in orientation, and in s
  /// every other level).
  bool jam_box(const Motion& m, double a, double b, double s0, double s1, int depth = 0) {
    if (!(a < b)) return true;  // no orientations: nothing to show
    if (b - a > kArcPiece) return over_arc(a, b, [&](double x, double y) { return jam_box(m, x, y, s0, s1, depth); });
    const double sm = 0.5 * (s0 + s1), tm = 0.5 * (a + b);
    const DPoint tau = jam_point(scene_at(m, sm), tm);
    const Box bx = box(a, b, s0, s1);
    const bool leaf = depth >= 16;
    if (prove([&](const auto& c) { return c.jam(bx, m, tau); }, leaf)) return true;
    if (leaf) return false;
    if (m.k >= 0 && s1 > s0 && depth % 2 == 1)
      return jam_box(m, a, b, s0, sm, depth + 1) && jam_box(m, a, b, sm, s1, depth + 1);
    return a < b && jam_box(m, a, tm, s0, s1, depth + 1) && jam_box(m, tm, b, s0, s1, depth + 1);
  }
  /// Checker::triangle_hole on the arc from a to b for every s in [s0, s1], subdivided.
  bool triangle_on(const Motion& m, double a, double b, double s0, double s1, const std::array<int, 3>& edges,
                   int depth = 0) {
    if (b - a > kArcPiece)
      return over_arc(a, b, [&](double x, double y) { return triangle_on(m, x, y, s0, s1, edges, depth); });
    const Box bx = box(a, b, s0, s1);
    const bool leaf = depth >= 12;
    if (prove([&](const auto& c) { return c.triangle_hole(bx, m, edges); }, leaf)) return true;
    if (leaf) return false;
    const double tm = 0.5 * (a + b);
    return triangle_on(m, a, tm, s0, s1, edges, depth + 1) && triangle_on(m, tm, b, s0, s1, edges, depth + 1);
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
  /// Pieces (fractions of the move) shorter than this try the object's own part's middle as a
  /// new witness (hole_persists).
  static constexpr double kOwnPartAfter = 1e-6;
  bool hole_persists(const Motion& m, const Slab& slab, double& w, double s0, double s1) {
    if (!slab.whole) {
      // The witness as an orientation of the slab (it never leaves the object's component).
      while (w < slab.a) w += 2 * M_PI;
      while (w > slab.b) w -= 2 * M_PI;
      if (w < slab.a) return false;
    }
    if (hole_on(m, w, w, s0, s1)) return true;
    // A new witness w2, linked to w by the hole on the arc between them at s0, its own hole proven
    // over the piece.
    auto moves_to = [&](double w2) {
      if (w2 == w) return false;
      const double lo = std::min(w, w2), hi = std::max(w, w2);
      if (!over_arc(lo, hi, [&](double a, double b) { return hole_on(m, a, b, s0, s0); })) return false;
      if (!hole_on(m, w2, w2, s0, s1)) return false;
      w = w2;
      return true;
    };
    if (moves_to(witness_in(scene_at(m, s1), slab, w))) return true;
    // Else, once the pieces are shorter than 1e-6 of the move (the proposal above holds in most
    // steps on longer pieces and is the better witness there: the middle below cost a nonagon's
    // closing move 55% more boxes), the middle of the kernel's hole around w at s0, where w is
    // (the object's own part): the largest margin in the slab can be another part's. A closing
    // move shrank the object's hole from [-0.06, 0.39] to a point at 0.166 while a deeper part
    // [0.70, 1.44] lived on in the slab; from s = 0.4625, where the hole left the witness 0,
    // every new witness was proposed in the other part, the arc between was jammed, and the step
    // was `undecided`.
    if (!(s1 - s0 < kOwnPartAfter)) return false;
    const k::CompleteCage h = k::hole_interval(scene_at(m, s0), w);
    if (!h.caged() || h.whole_circle) return false;
    const double mid = 0.5 * (h.lo + h.hi);
    return (slab.whole || (slab.a <= mid && mid <= slab.b)) && moves_to(mid);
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

}  // namespace ics::certify::complete
