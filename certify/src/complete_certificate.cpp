// The complete criterion's box certificates, written once on the number type and instantiated for
// CGAL::Interval_nt (the filter stage) and MPFI (high precision, when the filter cannot decide).
#include "complete_certificate.hpp"

#include <CGAL/CORE_BigRat.h>

#include <algorithm>
#include <cmath>

#include "interval_numbers.hpp"

namespace ics::certify::complete {
namespace {

using exact::Iv;
using exact::Mpfi;

template <class NT>
NT num(const Q& q);
template <>
Iv num<Iv>(const Q& q) {
  return Iv(CGAL::to_interval(q));
}
template <>
Mpfi num<Mpfi>(const Q& q) {
  return Mpfi(q);
}
bool pos(const Iv& x) { return x.inf() > 0; }
bool pos(const Mpfi& x) { return x.sign() > 0; }
Iv root(const Iv& x) { return CGAL::sqrt(x); }
Mpfi root(const Mpfi& x) { return Mpfi::sqrt(x); }

template <class NT>
using V2 = std::array<NT, 2>;

template <class NT>
NT cross(const V2<NT>& a, const V2<NT>& b) {
  return a[0] * b[1] - a[1] * b[0];
}
Q qcross(const QPoint& a, const QPoint& b) { return a[0] * b[1] - a[1] * b[0]; }
Q qdot(const QPoint& a, const QPoint& b) { return a[0] * b[0] + a[1] * b[1]; }
QPoint qsub(const QPoint& a, const QPoint& b) { return {a[0] - b[0], a[1] - b[1]}; }

template <class NT>
V2<NT> vnum(const QPoint& p) {
  return {num<NT>(p[0]), num<NT>(p[1])};
}
/// R(-theta) w for the orientation (c, s).
template <class NT>
V2<NT> unrotate(const V2<NT>& e, const V2<NT>& w) {
  return {w[0] * e[0] + w[1] * e[1], w[1] * e[0] - w[0] * e[1]};
}

/// p lies strictly within rho of the convex counter-clockwise polygon: strictly inside, strictly
/// within rho of a vertex, or of an edge where the foot of the perpendicular is on the edge.
template <class NT>
bool in_offset(const std::vector<V2<NT>>& poly, const NT& rho, bool rho_zero, const V2<NT>& p) {
  const size_t n = poly.size();
  bool inside = true;
  for (size_t e = 0; e < n && inside; ++e) {
    const V2<NT>& a = poly[e];
    const V2<NT>& b = poly[(e + 1) % n];
    if (!pos(cross<NT>({b[0] - a[0], b[1] - a[1]}, {p[0] - a[0], p[1] - a[1]}))) inside = false;
  }
  if (inside) return true;
  if (rho_zero) return false;
  const NT r2 = rho * rho;
  for (const V2<NT>& v : poly) {
    const NT dx = p[0] - v[0], dy = p[1] - v[1];
    if (pos(r2 - dx * dx - dy * dy)) return true;
  }
  for (size_t e = 0; e < n; ++e) {
    const V2<NT>& a = poly[e];
    const V2<NT>& b = poly[(e + 1) % n];
    const V2<NT> d{b[0] - a[0], b[1] - a[1]}, w{p[0] - a[0], p[1] - a[1]};
    const NT t = d[0] * w[0] + d[1] * w[1], len2 = d[0] * d[0] + d[1] * d[1];
    if (!pos(t) || !pos(len2 - t)) continue;
    const NT cr = cross(d, w);
    if (pos(r2 * len2 - cr * cr)) return true;
  }
  return false;
}

/// The corners of the triangle holding the box's orientations (empty: the arc is not shorter
/// than a half turn, nothing is proven on it).
std::vector<QPoint> arc_corners(const Box& box) {
  const QPoint a{box.a.c, box.a.s}, b{box.b.c, box.b.s};
  if (box.point) return {a};
  if (!(qcross(a, b) > Q(0))) return {};
  const Q k = Q(1) + qdot(a, b);
  return {a, b, {(a[0] + b[0]) / k, (a[1] + b[1]) / k}};
}
std::vector<Q> s_values(const Box& box, bool moves) {
  if (!moves || box.s0 == box.s1) return {box.s0};
  return {box.s0, box.s1};
}
constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {2, 0}};

Q support(const std::vector<QPoint>& poly, const QPoint& n) {
  Q h = qdot(n, poly[0]);
  for (const QPoint& v : poly) h = std::max(h, qdot(n, v));
  return h;
}

}  // namespace

Orientation orientation(double theta) {
  const double quarter = M_PI / 2;
  const long k = std::lround(theta / quarter);
  const double phi = theta - static_cast<double>(k) * quarter;
  const Q t = exact::rational_of_double(std::tan(phi / 2));
  const Q d = Q(1) + t * t;
  Q c = (Q(1) - t * t) / d, s = Q(2) * t / d;
  switch (((k % 4) + 4) % 4) {
    case 1: std::tie(c, s) = std::make_pair(-s, c); break;
    case 2: std::tie(c, s) = std::make_pair(-c, -s); break;
    case 3: std::tie(c, s) = std::make_pair(s, -c); break;
    default: break;
  }
  return {c, s, theta};
}

Body make_body(const std::vector<QPoint>& vertices, const Q& r) {
  Body b;
  b.r = r;
  b.centroid = {Q(0), Q(0)};
  for (const QPoint& v : vertices) b.centroid[0] += v[0], b.centroid[1] += v[1];
  const Q n(static_cast<long>(vertices.size()));
  b.centroid[0] /= n, b.centroid[1] /= n;
  for (const QPoint& v : vertices) b.polygon.push_back(qsub(v, b.centroid));
  // P - P: the convex hull of the differences (monotone chain, exact, collinear points dropped).
  std::vector<QPoint> pts;
  for (const QPoint& x : b.polygon)
    for (const QPoint& y : b.polygon) pts.push_back(qsub(x, y));
  std::sort(pts.begin(), pts.end(), [](const QPoint& p, const QPoint& q) { return p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  std::vector<QPoint> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && !(qcross(qsub(hull[k - 1], hull[k - 2]), qsub(pts[i], hull[k - 2])) > Q(0))) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && !(qcross(qsub(hull[k - 1], hull[k - 2]), qsub(pts[i], hull[k - 2])) > Q(0))) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  b.difference = hull;
  return b;
}

QPoint Motion::at(int i, const Q& s) const {
  if (i != k) return q[i];
  return {q[i][0] + s * (to[0] - q[i][0]), q[i][1] + s * (to[1] - q[i][1])};
}

template <class NT>
Checker<NT>::Checker(const Body& body) : body_(&body) {
  for (const QPoint& v : body.polygon) poly_.push_back(vnum<NT>(v));
  for (const QPoint& v : body.difference) diff_.push_back(vnum<NT>(v));
  r_ = num<NT>(body.r);
  two_r_ = num<NT>(Q(2) * body.r);
  r_zero_ = body.r == Q(0);
}

template <class NT>
bool Checker<NT>::jam(const Box& box, const Motion& m, const QPoint& tau) const {
  const std::vector<QPoint> corners = arc_corners(box);
  if (corners.empty()) return false;
  std::vector<V2<NT>> es;
  for (const QPoint& e : corners) es.push_back(vnum<NT>(e));
  for (int i = 0; i < 3; ++i)
    for (const Q& s : s_values(box, i == m.k)) {
      const V2<NT> w = vnum<NT>(qsub(m.at(i, s), tau));
      for (const V2<NT>& e : es)
        if (!in_offset(poly_, r_, r_zero_, unrotate(e, w))) return false;
    }
  return true;
}

template <class NT>
bool Checker<NT>::pairs_meet(const Box& box, const Motion& m) const {
  const std::vector<QPoint> corners = arc_corners(box);
  if (corners.empty()) return false;
  std::vector<V2<NT>> es;
  for (const QPoint& e : corners) es.push_back(vnum<NT>(e));
  for (const auto& pr : kPairs) {
    const int i = pr[0], j = pr[1];
    for (const Q& s : s_values(box, i == m.k || j == m.k)) {
      const V2<NT> w = vnum<NT>(qsub(m.at(i, s), m.at(j, s)));
      for (const V2<NT>& e : es)
        if (!in_offset(diff_, two_r_, r_zero_, unrotate(e, w))) return false;
    }
  }
  return true;
}

template <class NT>
bool Checker<NT>::no_triple(const Box& box, const Motion& m, const std::array<QPoint, 3>& n) const {
  const std::vector<QPoint> corners = arc_corners(box);
  if (corners.empty()) return false;
  std::array<Q, 3> mu;
  for (int i = 0; i < 3; ++i) mu[i] = qcross(n[(i + 1) % 3], n[(i + 2) % 3]);
  int sg = 0;
  for (const Q& x : mu) {
    const int si = x > Q(0) ? 1 : x < Q(0) ? -1 : 0;
    if (si == 0 || (sg != 0 && si != sg)) return false;
    sg = si;
  }
  if (sg < 0)
    for (Q& x : mu) x = -x;
  std::array<V2<NT>, 3> nn;
  NT constant = num<NT>(Q(0)), lens = num<NT>(Q(0));
  for (int i = 0; i < 3; ++i) {
    nn[i] = vnum<NT>(n[i]);
    constant = constant - num<NT>(mu[i] * support(body_->polygon, n[i]));
    lens = lens + num<NT>(mu[i]) * root(num<NT>(qdot(n[i], n[i])));
  }
  constant = constant - r_ * lens;
  // sum mu_i n_i = 0: the bound does not change when every Q_i is taken relative to m.q[0].
  for (const QPoint& ec : corners) {
    const V2<NT> e = vnum<NT>(ec);
    for (const Q& s : s_values(box, m.k >= 0)) {
      NT b = constant;
      for (int i = 0; i < 3; ++i) {
        const V2<NT> x = unrotate(e, vnum<NT>(qsub(m.at(i, s), m.q[0])));
        b = b + num<NT>(mu[i]) * (nn[i][0] * x[0] + nn[i][1] * x[1]);
      }
      if (!pos(b)) return false;
    }
  }
  return true;
}

template <class NT>
bool Checker<NT>::pair_apart(int i, int j, const Orientation& e, const Motion& m, const Q& s, const QPoint& n) const {
  const V2<NT> x = unrotate(vnum<NT>({e.c, e.s}), vnum<NT>(qsub(m.at(i, s), m.at(j, s))));
  const V2<NT> nn = vnum<NT>(n);
  return pos(nn[0] * x[0] + nn[1] * x[1] - num<NT>(support(body_->difference, n)) - two_r_ * root(num<NT>(qdot(n, n))));
}

template class Checker<Iv>;
template class Checker<Mpfi>;

namespace {
template <class F>
bool at_rising_precision(F f) {
  bool ok = false;
  for (mpfr_prec_t p = 64; p <= 1024 && !ok; p *= 2) {
    Mpfi::precision() = p;
    ok = f();
  }
  Mpfi::precision() = 64;
  return ok;
}
}  // namespace

bool start_enclosed(const Body& body, const std::array<QPoint, 3>& q, const exact::Pose3& pose,
                    const std::array<QPoint, 3>& w) {
  return at_rising_precision([&] {
    const Mpfi th(pose.theta);
    const V2<Mpfi> e{Mpfi::cos(th), Mpfi::sin(th)};
    std::vector<V2<Mpfi>> poly;
    for (const QPoint& v : body.polygon) poly.push_back(vnum<Mpfi>(v));
    const Mpfi r(body.r);
    const V2<Mpfi> c = vnum<Mpfi>(body.centroid);
    const V2<Mpfi> tau{Mpfi(pose.x) + c[0] * e[0] - c[1] * e[1], Mpfi(pose.y) + c[0] * e[1] + c[1] * e[0]};
    for (int k = 0; k < 3; ++k)
      for (int i : kPairs[k])
        if (!in_offset(poly, r, body.r == Q(0), unrotate(e, vnum<Mpfi>(qsub(q[i], w[k]))))) return false;
    int sg = 0;
    for (int k = 0; k < 3; ++k) {
      const V2<Mpfi> a = vnum<Mpfi>(w[k]), b = vnum<Mpfi>(w[(k + 1) % 3]);
      const Mpfi t = cross<Mpfi>({b[0] - a[0], b[1] - a[1]}, {tau[0] - a[0], tau[1] - a[1]});
      const int si = t.sign();
      if (si == 0 || (sg != 0 && si != sg)) return false;
      sg = si;
    }
    return true;
  });
}

bool angle_inside(const exact::Pose3& pose, const Orientation& a, const Orientation& b) {
  if (!(qcross({a.c, a.s}, {b.c, b.s}) > Q(0))) return false;
  return at_rising_precision([&] {
    const Mpfi th(pose.theta);
    const V2<Mpfi> e{Mpfi::cos(th), Mpfi::sin(th)};
    return pos(cross(vnum<Mpfi>({a.c, a.s}), e)) && pos(cross(e, vnum<Mpfi>({b.c, b.s})));
  });
}

}  // namespace ics::certify::complete
