// Certificates of the complete criterion, checked in rigorous interval arithmetic on boxes (an
// arc of orientations x an interval of one disc's motion): a jam holds, the pairs meet, no triple.
#pragma once

#include <array>
#include <vector>

#include "cage_frame.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify::complete {

using exact::Q;
using exact::QPoint;

/// An orientation as an exact point of the unit circle: the quarter turn nearest theta and t,
/// the tangent of half the rest rounded to a double; the point is R(quarter pi/2) applied to
/// ((1 - t^2), 2t) / (1 + t^2) (rational: c^2 + s^2 = 1 exactly, enclosed by the checkers'
/// intervals). `theta` is the angle it was made from (for people, never for a decision).
struct Orientation {
  double t = 0.0;
  double t2 = 0.0;  ///< a correction: the tangent is t + t2 exactly (orientations finer than a double)
  int quarter = 0;
  double theta = 0.0;
};
Orientation orientation(double theta);
/// The exact point of the unit circle an Orientation stands for, in rationals (its doubles taken
/// exactly, as the checkers' enclosures take them).
QPoint exact_unit(const Orientation& o);

/// The object as the certificates see it: its polygon centred at the vertex mean, P - P, r.
struct Body {
  std::vector<QPoint> polygon;     ///< P - centroid, counter-clockwise
  std::vector<QPoint> difference;  ///< P - P, counter-clockwise (exact convex hull)
  QPoint centroid;                 ///< the vertex mean, object frame
  Q r;
};
Body make_body(const std::vector<QPoint>& vertices, const Q& r);

/// The discs while disc k moves: q[k] + s (to - q[k]); k = -1 for none.
struct Motion {
  std::array<QPoint, 3> q;
  int k = -1;
  QPoint to;
  QPoint at(int i, const Q& s) const;
  /// Approximate centres (for proposing certificates).
  std::array<double, 2> approx(int i, double s) const;
  /// Enclosures [inf, sup] of the centres' and of the displacement's coordinates (computed once).
  using Enclosure = std::array<std::pair<double, double>, 2>;
  const std::array<Enclosure, 4>& enclosures() const;

 private:
  mutable bool enclosures_set_ = false;
  mutable std::array<Enclosure, 4> enc_{};
  mutable bool approx_set_ = false;
  mutable std::array<std::array<double, 2>, 3> qd_{};
  mutable std::array<double, 2> td_{};
};

/// Orientations on the counter-clockwise arc from a to b (less than a half turn; a point when
/// `point`), s in [s0, s1] (a point when s0 == s1; doubles, exact binary rationals).
struct Box {
  Orientation a, b;
  bool point = false;
  double s0 = 0, s1 = 0;
};
/// A point or direction proposed in floating point (its doubles are taken exactly).
using DPoint = std::array<double, 2>;

/// The checks on number type NT (CGAL::Interval_nt inside a rounding guard, or Mpfi at the
/// thread's precision). Each returns true only when its statement is proven for the whole box;
/// false means "not proven" (false, or too close to call at this precision).
///
/// The box's orientations lie in the triangle of the arc's ends and the meeting point of their
/// tangents, (a + b) / (1 + a.b); R(-theta) x is linear in (cos, sin) and the discs' positions
/// are linear in s, so a convex condition holding at the 3 x 2 corners holds on the box.
template <class NT>
class Checker {
 public:
  explicit Checker(const Body& body);
  /// Jam: the translation tau (world, of the vertex mean) puts the object within r of all three
  /// discs, at every orientation and s of the box (the three C-obstacles share tau).
  bool jam(const Box& box, const Motion& m, const DPoint& tau) const;
  /// Every pair of C-obstacles meets: R(-theta)(Q_i - Q_j) lies in (P - P) (+) B(2r).
  bool pairs_meet(const Box& box, const Motion& m) const;
  /// No common point (a Farkas certificate): with body-frame directions n_i and weights
  /// mu_i = n_{i+1} x n_{i+2} of one sign, sd(x, P) >= (n.x - h(n)) / |n| gives
  /// max_i sd(R(-theta)(Q_i - tau), P) >= sum mu_i (n_i . R(-theta) Q_i - h(n_i)) / sum mu_i |n_i|
  /// for every tau; the certificate holds when that exceeds r on the box.
  bool no_triple(const Box& box, const Motion& m, const std::array<DPoint, 3>& normals) const;
  /// Pair (i, j) apart at one orientation and s: n . x - h_{P-P}(n) > 2r |n| for x = R(-theta)(Q_i - Q_j).
  bool pair_apart(int i, int j, const Orientation& e, const Motion& m, double s, const DPoint& n) const;
  /// pairs_meet for the one pair (i, j).
  bool pair_meets(int i, int j, const Box& box, const Motion& m) const;
  /// Every direction R(-theta)(Q_i - Q_j) of the box lies strictly inside the cone from the origin
  /// through the ends of edge e of P - P shifted out by 2r along its unit normal (the cone of e's
  /// offset: there the boundary of (P - P) (+) B(2r) is at least h_e + 2r from the origin). With
  /// width_sign >= 0 at the box's ends in s (|Q_i - Q_j|^2 is convex in s), the pair meets on the
  /// box however small its margin: a pair about to part across the width of P (section 8).
  bool in_edge_cone(int i, int j, const Box& box, const Motion& m, int edge) const;
  /// The slice's hole is the triangle of three edge contacts (disc i against edge edges[i] of P:
  /// the structure of a squeeze, section 9 of docs/math.md), at every orientation and s of the
  /// box: with u the object's translation in its own frame, the contact lines are
  /// N_i . u = b_i = N_i . R(-theta) Q_i - h_i - r |N_i| (N_i the edge's outward normal, h_i its
  /// support). Proven: at each corner p_ij of the triangle the feet of discs i and j on their
  /// edges lie strictly inside them, and the third disc k's foot on its edge too, with disc k
  /// strictly outside its edge's line (r > 0) or strictly inside the polygon's other edges. Then,
  /// the three normals spanning the plane positively, the open triangle is free and enclosed by the
  /// three C-obstacles (a hole) when it is not empty, and its corners lie in all three when it is
  /// (a jam).
  bool triangle_hole(const Box& box, const Motion& m, const std::array<int, 3>& edges) const;
  /// Pair (i, j) apart along n at every orientation of the box's arc (at s = box.s0): the margin
  /// n . x - h(n) - 2r |n| is affine in x = R(-theta)(Q_i - Q_j), which is linear in (cos, sin),
  /// so its sign at the three corners of the arc's triangle holds on the arc. For an orientation
  /// known only to lie in an arc: the pose angle of a plan's start, a double whose rotation is not
  /// rational.
  bool pair_apart_arc(int i, int j, const Box& box, const Motion& m, const DPoint& n) const;
  /// pair_apart with n the exact outward normal of edge e of P - P (a double n loses, to first
  /// order in its rounding, more than a pair 1e-20 apart has).
  bool pair_apart_edge(int i, int j, const Orientation& e, const Motion& m, double s, int edge) const;

 private:
  std::vector<std::array<NT, 2>> poly_, diff_;
  NT r_, two_r_;
  bool r_zero_ = true;
  const Body* body_;
};

/// The width of P across edge e of P - P against the distance of two disc centres, exactly: the
/// sign of (h_e + 2r) - |x| for x = Q_i - Q_j (h_e = n . v_e / |n|, n the edge's outward normal):
/// +1 nearer, 0 exactly at it (the C-obstacles touch when x turns onto the normal), -1 farther.
int width_sign(const Body& body, const QPoint& x, int edge);
int width_sign(const Body& body, const Motion& m, int i, int j, int edge, double s);
/// The pair's C-obstacles touch at an orientation of the box's arc at s, given width_sign 0
/// there: the orientation turning edge e's normal onto Q_i - Q_j lies in the closed arc (exact).
bool touches_in_arc(const Body& body, const Motion& m, int i, int j, int edge, double s, const Box& box);
/// The orientation turning edge e's outward normal onto x (floating point, in [-pi, pi)).
double normal_orientation(const Body& body, const std::array<double, 2>& x, int edge);
/// The same for x = Q_i - Q_j at s, as an Orientation within about 1e-32 of it (its half-angle
/// tangent to two doubles, t + t2, from MPFI): where a pair is apart by less than a double
/// resolves, the orientation must be finer than one (a loss quadratic in its error).
Orientation normal_orientation_fine(const Body& body, const Motion& m, int i, int j, int edge, double s);

/// The start: the object at its pose (cos and sin of the pose angle in MPFI at rising
/// precision) has its vertex mean strictly inside the triangle of the points w[k] of the pairs'
/// C-obstacle intersections (each proven inside both), so the object is in a bounded component of
/// its slice; and its orientation is strictly inside the arc from `lo` to `hi` (each sub-arc of
/// `arcs` shorter than a half turn; the one holding the angle is given).
bool start_enclosed(const Body& body, const std::array<QPoint, 3>& q, const exact::Pose3& pose,
                    const std::array<DPoint, 3>& w);
/// The pose angle lies strictly inside the arc from a to b (shorter than a half turn).
bool angle_inside(const exact::Pose3& pose, const Orientation& a, const Orientation& b);

}  // namespace ics::certify::complete
