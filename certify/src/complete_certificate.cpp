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
Iv vmax(const Iv& a, const Iv& b) { return Iv(std::max(a.inf(), b.inf()), std::max(a.sup(), b.sup())); }
Mpfi vmax(const Mpfi& a, const Mpfi& b) { return -Mpfi::min(-a, -b); }
Mpfi root(const Mpfi& x) { return Mpfi::sqrt(x); }

template <class NT>
using V2 = std::array<NT, 2>;

template <class NT>
NT cross(const V2<NT>& a, const V2<NT>& b) {
  return a[0] * b[1] - a[1] * b[0];
}
Q qcross(const QPoint& a, const QPoint& b) { return a[0] * b[1] - a[1] * b[0]; }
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

template <class NT>
NT dnum(double d);
template <>
Iv dnum<Iv>(double d) {
  return Iv(d);
}
template <>
Mpfi dnum<Mpfi>(double d) {
  return Mpfi(d);
}

/// The exact unit vector of an orientation, enclosed.
template <class NT>
V2<NT> unit(const Orientation& o) {
  const NT t = o.t2 == 0.0 ? dnum<NT>(o.t) : dnum<NT>(o.t) + dnum<NT>(o.t2), one = dnum<NT>(1.0), d = one + t * t;
  NT c = (one - t * t) / d, s = dnum<NT>(2.0) * t / d;
  switch (o.quarter) {
    case 1: return {-s, c};
    case 2: return {-c, -s};
    case 3: return {s, -c};
    default: return {c, s};
  }
}

/// The corners of the triangle holding the box's orientations (empty: the arc is not proven
/// shorter than a half turn, nothing is proven on it).
template <class NT>
std::vector<V2<NT>> arc_corners(const Box& box) {
  const V2<NT> a = unit<NT>(box.a);
  if (box.point) return {a};
  const V2<NT> b = unit<NT>(box.b);
  if (!pos(cross(a, b))) return {};
  const NT k = dnum<NT>(1.0) + a[0] * b[0] + a[1] * b[1];
  return {a, b, {(a[0] + b[0]) / k, (a[1] + b[1]) / k}};
}
std::vector<double> s_values(const Box& box, bool moves) {
  if (!moves || box.s0 == box.s1) return {box.s0};
  return {box.s0, box.s1};
}
constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {2, 0}};

/// An enclosure of max_v n . v (its upper end bounds the support from above).
template <class NT>
NT support(const std::vector<V2<NT>>& poly, const V2<NT>& n) {
  NT h = n[0] * poly[0][0] + n[1] * poly[0][1];
  for (const V2<NT>& v : poly) {
    const NT x = n[0] * v[0] + n[1] * v[1];
    h = vmax(h, x);
  }
  return h;
}

/// The discs of a motion in NT: the centres and the moving one's displacement.
template <class NT>
struct MotionNT {
  std::array<V2<NT>, 3> q;
  V2<NT> d;
  int k;
  explicit MotionNT(const Motion& m);
  V2<NT> at(int i, double s) const {
    if (i != k) return q[i];
    const NT sn = dnum<NT>(s);
    return {q[i][0] + sn * d[0], q[i][1] + sn * d[1]};
  }
};
template <>
MotionNT<Mpfi>::MotionNT(const Motion& m) : k(m.k) {
  for (int i = 0; i < 3; ++i) q[i] = vnum<Mpfi>(m.q[i]);
  d = k >= 0 ? vnum<Mpfi>(qsub(m.to, m.q[k])) : V2<Mpfi>{Mpfi(0), Mpfi(0)};
}
template <>
MotionNT<Iv>::MotionNT(const Motion& m) : k(m.k) {
  const auto& e = m.enclosures();  // converting a BigRat to an interval is costly: once per motion
  for (int i = 0; i < 3; ++i) q[i] = {Iv(e[i][0]), Iv(e[i][1])};
  d = {Iv(e[3][0]), Iv(e[3][1])};
}

template <class NT>
V2<NT> vsub(const V2<NT>& a, const V2<NT>& b) {
  return {a[0] - b[0], a[1] - b[1]};
}

}  // namespace

Orientation orientation(double theta) {
  const double quarter = M_PI / 2;
  const long k = std::lround(theta / quarter);
  Orientation o;
  o.t = std::tan((theta - static_cast<double>(k) * quarter) / 2);
  o.quarter = static_cast<int>(((k % 4) + 4) % 4);
  o.theta = theta;
  return o;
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

std::array<double, 2> Motion::approx(int i, double s) const {
  if (!approx_set_) {
    for (int j = 0; j < 3; ++j) qd_[j] = {q[j][0].doubleValue(), q[j][1].doubleValue()};
    if (k >= 0) td_ = {to[0].doubleValue(), to[1].doubleValue()};
    approx_set_ = true;
  }
  if (i != k) return qd_[i];
  return {qd_[i][0] + s * (td_[0] - qd_[i][0]), qd_[i][1] + s * (td_[1] - qd_[i][1])};
}

const std::array<Motion::Enclosure, 4>& Motion::enclosures() const {
  if (!enclosures_set_) {
    for (int j = 0; j < 3; ++j) enc_[j] = {CGAL::to_interval(q[j][0]), CGAL::to_interval(q[j][1])};
    const QPoint d = k >= 0 ? qsub(to, q[k]) : QPoint{Q(0), Q(0)};
    enc_[3] = {CGAL::to_interval(d[0]), CGAL::to_interval(d[1])};
    enclosures_set_ = true;
  }
  return enc_;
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
bool Checker<NT>::jam(const Box& box, const Motion& m, const DPoint& tau) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  if (es.empty()) return false;
  const MotionNT<NT> mn(m);
  const V2<NT> t{dnum<NT>(tau[0]), dnum<NT>(tau[1])};
  for (int i = 0; i < 3; ++i)
    for (double s : s_values(box, i == m.k)) {
      const V2<NT> w = vsub(mn.at(i, s), t);
      for (const V2<NT>& e : es)
        if (!in_offset(poly_, r_, r_zero_, unrotate(e, w))) return false;
    }
  return true;
}

/// Pair (i, j) meets at the box's corners es (its centres mn).
template <class NT>
bool pair_meets_at(const std::vector<V2<NT>>& diff, const NT& two_r, bool r_zero, const std::vector<V2<NT>>& es,
                   const MotionNT<NT>& mn, const Box& box, int i, int j) {
  for (double s : s_values(box, i == mn.k || j == mn.k)) {
    const V2<NT> w = vsub(mn.at(i, s), mn.at(j, s));
    for (const V2<NT>& e : es)
      if (!in_offset(diff, two_r, r_zero, unrotate(e, w))) return false;
  }
  return true;
}

/// n . x - h_{P-P}(n) > 2r |n|: the pair apart along n.
template <class NT>
bool apart_along(const std::vector<V2<NT>>& diff, const NT& two_r, const V2<NT>& x, const V2<NT>& n) {
  return pos(n[0] * x[0] + n[1] * x[1] - support(diff, n) - two_r * root(n[0] * n[0] + n[1] * n[1]));
}

template <class NT>
bool Checker<NT>::pairs_meet(const Box& box, const Motion& m) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  if (es.empty()) return false;
  const MotionNT<NT> mn(m);
  for (const auto& pr : kPairs)
    if (!pair_meets_at(diff_, two_r_, r_zero_, es, mn, box, pr[0], pr[1])) return false;
  return true;
}

template <class NT>
bool Checker<NT>::no_triple(const Box& box, const Motion& m, const std::array<DPoint, 3>& n) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  if (es.empty()) return false;
  std::array<V2<NT>, 3> nn;
  for (int i = 0; i < 3; ++i) nn[i] = {dnum<NT>(n[i][0]), dnum<NT>(n[i][1])};
  std::array<NT, 3> mu;
  int sg = 0;
  for (int i = 0; i < 3; ++i) {
    mu[i] = cross(nn[(i + 1) % 3], nn[(i + 2) % 3]);
    const int si = pos(mu[i]) ? 1 : pos(-mu[i]) ? -1 : 0;
    if (si == 0 || (sg != 0 && si != sg)) return false;
    sg = si;
  }
  if (sg < 0)
    for (NT& x : mu) x = -x;
  NT constant = dnum<NT>(0.0), lens = dnum<NT>(0.0);
  for (int i = 0; i < 3; ++i) {
    constant = constant - mu[i] * support(poly_, nn[i]);
    lens = lens + mu[i] * root(nn[i][0] * nn[i][0] + nn[i][1] * nn[i][1]);
  }
  constant = constant - r_ * lens;
  // sum mu_i n_i = 0 (exactly, for the exact mu): the bound does not change when every Q_i is
  // taken relative to disc 0's start, which keeps the intervals narrow far from the origin.
  const MotionNT<NT> mn(m);
  for (const V2<NT>& e : es)
    for (double s : s_values(box, m.k >= 0)) {
      NT b = constant;
      for (int i = 0; i < 3; ++i) {
        const V2<NT> x = unrotate(e, vsub(mn.at(i, s), mn.q[0]));
        b = b + mu[i] * (nn[i][0] * x[0] + nn[i][1] * x[1]);
      }
      if (!pos(b)) return false;
    }
  return true;
}

template <class NT>
bool Checker<NT>::pair_apart(int i, int j, const Orientation& e, const Motion& m, double s, const DPoint& n) const {
  const MotionNT<NT> mn(m);
  const V2<NT> x = unrotate(unit<NT>(e), vsub(mn.at(i, s), mn.at(j, s)));
  return apart_along<NT>(diff_, two_r_, x, {dnum<NT>(n[0]), dnum<NT>(n[1])});
}

template <class NT>
bool Checker<NT>::pair_apart_arc(int i, int j, const Box& box, const Motion& m, const DPoint& n) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  if (es.empty()) return false;
  const MotionNT<NT> mn(m);
  const V2<NT> w = vsub(mn.at(i, box.s0), mn.at(j, box.s0)), nn{dnum<NT>(n[0]), dnum<NT>(n[1])};
  for (const V2<NT>& e : es)
    if (!apart_along<NT>(diff_, two_r_, unrotate(e, w), nn)) return false;
  return true;
}

template <class NT>
bool Checker<NT>::pair_meets(int i, int j, const Box& box, const Motion& m) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  return !es.empty() && pair_meets_at(diff_, two_r_, r_zero_, es, MotionNT<NT>(m), box, i, j);
}

template <class NT>
bool Checker<NT>::in_edge_cone(int i, int j, const Box& box, const Motion& m, int edge) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  if (es.empty()) return false;
  const size_t n = diff_.size();
  const V2<NT>& a = diff_[edge];
  const V2<NT>& b = diff_[(edge + 1) % n];
  V2<NT> c1 = a, c2 = b;
  if (!r_zero_) {
    const V2<NT> nn{b[1] - a[1], a[0] - b[0]};  // outward (counter-clockwise polygon)
    const NT len = root(nn[0] * nn[0] + nn[1] * nn[1]);
    const V2<NT> off{two_r_ * nn[0] / len, two_r_ * nn[1] / len};
    c1 = {a[0] + off[0], a[1] + off[1]};
    c2 = {b[0] + off[0], b[1] + off[1]};
  }
  const MotionNT<NT> mn(m);
  for (double s : s_values(box, i == m.k || j == m.k)) {
    const V2<NT> w = vsub(mn.at(i, s), mn.at(j, s));
    for (const V2<NT>& e : es) {
      // R(-theta) w over the box lies in the hull of these points; the cone is convex.
      const V2<NT> x = unrotate(e, w);
      if (!pos(cross(c1, x)) || !pos(cross(x, c2))) return false;
    }
  }
  return true;
}

template <class NT>
bool Checker<NT>::pair_apart_edge(int i, int j, const Orientation& e, const Motion& m, double s, int edge) const {
  const MotionNT<NT> mn(m);
  const V2<NT> x = unrotate(unit<NT>(e), vsub(mn.at(i, s), mn.at(j, s)));
  const size_t n = diff_.size();
  const V2<NT>& a = diff_[edge];
  const V2<NT>& b = diff_[(edge + 1) % n];
  return apart_along<NT>(diff_, two_r_, x, {b[1] - a[1], a[0] - b[0]});  // the edge's exact outward normal
}

namespace {
Iv hull(const Iv& a, const Iv& b) { return Iv(std::min(a.inf(), b.inf()), std::max(a.sup(), b.sup())); }
Mpfi hull(const Mpfi& a, const Mpfi& b) { return Mpfi::hull(a, b); }
}  // namespace

template <class NT>
bool Checker<NT>::triangle_hole(const Box& box, const Motion& m, const std::array<int, 3>& edges) const {
  const std::vector<V2<NT>> es = arc_corners<NT>(box);
  if (es.empty()) return false;
  // (cos, sin) of the box's orientations: in the hull of the arc's triangle (dependency lost: an
  // enclosure, the box is small).
  V2<NT> rot = es[0];
  for (const V2<NT>& e : es) rot = {hull(rot[0], e[0]), hull(rot[1], e[1])};
  const MotionNT<NT> mn(m);
  const NT s = box.s0 == box.s1 ? dnum<NT>(box.s0) : hull(dnum<NT>(box.s0), dnum<NT>(box.s1));
  const size_t n = poly_.size();
  std::array<V2<NT>, 3> z, nrm, dir, start;
  std::array<NT, 3> b, len2;
  for (int i = 0; i < 3; ++i) {
    V2<NT> q = mn.q[i];
    if (i == mn.k) q = {q[0] + s * mn.d[0], q[1] + s * mn.d[1]};
    z[i] = unrotate(rot, q);  // disc i in the object's frame, before the object's translation u
    start[i] = poly_[edges[i]];
    dir[i] = vsub(poly_[(edges[i] + 1) % n], start[i]);
    nrm[i] = {dir[i][1], -dir[i][0]};
    len2[i] = dir[i][0] * dir[i][0] + dir[i][1] * dir[i][1];
    b[i] = nrm[i][0] * (z[i][0] - start[i][0]) + nrm[i][1] * (z[i][1] - start[i][1]);
    if (!r_zero_) b[i] = b[i] - r_ * root(len2[i]);
  }
  // y's foot on edge i lies strictly inside the edge.
  auto foot_inside = [&](int i, const V2<NT>& y) {
    const NT t = dir[i][0] * (y[0] - start[i][0]) + dir[i][1] * (y[1] - start[i][1]);
    return pos(t) && pos(len2[i] - t);
  };
  for (const auto& pr : kPairs) {
    const int i = pr[0], j = pr[1], o = 3 - i - j;
    const NT det = cross(nrm[i], nrm[j]);
    if (!pos(det) && !pos(-det)) return false;
    // The corner p_ij: N_i . p = b_i, N_j . p = b_j.
    const V2<NT> p{(b[i] * nrm[j][1] - b[j] * nrm[i][1]) / det, (nrm[i][0] * b[j] - nrm[j][0] * b[i]) / det};
    if (!foot_inside(i, vsub(z[i], p)) || !foot_inside(j, vsub(z[j], p))) return false;
    const V2<NT> y = vsub(z[o], p);
    if (!foot_inside(o, y)) return false;
    // Where p_ij is on the inner side of disc o's line (the triangle empty), disc o is within r of
    // its edge: outside the edge's line and over the edge (r > 0), or inside the polygon.
    if (!r_zero_ && pos(nrm[o][0] * (y[0] - start[o][0]) + nrm[o][1] * (y[1] - start[o][1]))) continue;
    for (size_t f = 0; f < n; ++f) {
      if (static_cast<int>(f) == edges[o]) continue;
      const V2<NT>& a = poly_[f];
      const V2<NT>& c = poly_[(f + 1) % n];
      if (!pos(cross<NT>({c[0] - a[0], c[1] - a[1]}, {y[0] - a[0], y[1] - a[1]}))) return false;
    }
  }
  return true;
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

namespace {
/// The outward normal of edge e of P - P (counter-clockwise), exact, unnormalised.
QPoint edge_normal(const Body& body, int edge) {
  const QPoint& a = body.difference[edge];
  const QPoint& b = body.difference[(edge + 1) % body.difference.size()];
  return {b[1] - a[1], a[0] - b[0]};
}
}  // namespace

QPoint exact_unit(const Orientation& o) {
  const Q t = Q(o.t) + Q(o.t2), d = Q(1) + t * t;
  const Q c = (Q(1) - t * t) / d, s = Q(2) * t / d;
  switch (o.quarter) {
    case 1: return {-s, c};
    case 2: return {-c, -s};
    case 3: return {s, -c};
    default: return {c, s};
  }
}

int width_sign(const Body& body, const QPoint& x, int edge) {
  const QPoint& a = body.difference[edge];
  const QPoint nn = edge_normal(body, edge);
  const Q N = nn[0] * a[0] + nn[1] * a[1], M = nn[0] * nn[0] + nn[1] * nn[1];  // h_e = N / sqrt(M) > 0
  const Q x2 = x[0] * x[0] + x[1] * x[1];
  auto sgn = [](const Q& v) { return v > Q(0) ? 1 : v < Q(0) ? -1 : 0; };
  if (body.r == Q(0)) return sgn(N * N - x2 * M);  // h_e^2 - |x|^2, times M
  // |x| <= h + 2r  <=>  L = |x|^2 - h^2 - 4r^2 <= 4 r h  (both sides of the first are positive).
  const Q r = body.r, L = x2 - N * N / M - Q(4) * r * r;
  if (L < Q(0)) return 1;
  return sgn(Q(16) * r * r * N * N / M - L * L);
}

int width_sign(const Body& body, const Motion& m, int i, int j, int edge, double s) {
  const Q sq(s);  // the double exactly
  return width_sign(body, qsub(m.at(i, sq), m.at(j, sq)), edge);
}

bool touches_in_arc(const Body& body, const Motion& m, int i, int j, int edge, double s, const Box& box) {
  const Q sq(s);
  const QPoint x = qsub(m.at(i, sq), m.at(j, sq)), n = edge_normal(body, edge);
  // R(-theta) x turns clockwise as theta grows: from x_a (at a) to x_b (at b), an arc shorter
  // than a half turn; n is in that closed wedge, and on x's side.
  auto turned = [&](const Orientation& o) {
    const QPoint e = exact_unit(o);
    return QPoint{x[0] * e[0] + x[1] * e[1], x[1] * e[0] - x[0] * e[1]};
  };
  const QPoint xa = turned(box.a), xb = box.point ? xa : turned(box.b);
  return !(qcross(xb, n) < Q(0)) && !(qcross(n, xa) < Q(0)) && n[0] * xa[0] + n[1] * xa[1] > Q(0);
}

double normal_orientation(const Body& body, const std::array<double, 2>& x, int edge) {
  const QPoint nq = edge_normal(body, edge);
  const double nx = nq[0].doubleValue(), ny = nq[1].doubleValue();
  return std::remainder(std::atan2(x[1], x[0]) - std::atan2(ny, nx), 2 * M_PI);
}

Orientation normal_orientation_fine(const Body& body, const Motion& m, int i, int j, int edge, double s) {
  const Q sq(s);
  const QPoint x = qsub(m.at(i, sq), m.at(j, sq)), nn = edge_normal(body, edge);
  // (cos, sin) of the turn from n to x, times |n| |x|: exact rationals.
  Q C = nn[0] * x[0] + nn[1] * x[1], S = qcross(nn, x);
  Orientation o = orientation(std::atan2(S.doubleValue(), C.doubleValue()));
  for (int k = 0; k < o.quarter; ++k) {  // R(-quarter pi / 2)
    const Q c2 = S, s2 = -C;
    C = c2, S = s2;
  }
  Mpfi::precision() = 256;
  const Mpfi L = Mpfi::sqrt(Mpfi(C * C + S * S));
  const Mpfi t = Mpfi(S) / (L + Mpfi(C));  // tan of half the rest
  o.t = t.mid();
  o.t2 = (t - Mpfi(o.t)).mid();
  Mpfi::precision() = 64;
  return o;
}

bool start_enclosed(const Body& body, const std::array<QPoint, 3>& q, const exact::Pose3& pose,
                    const std::array<DPoint, 3>& wd) {
  return at_rising_precision([&] {
    const Mpfi th(pose.theta);
    const V2<Mpfi> e{Mpfi::cos(th), Mpfi::sin(th)};
    std::vector<V2<Mpfi>> poly;
    for (const QPoint& v : body.polygon) poly.push_back(vnum<Mpfi>(v));
    const Mpfi r(body.r);
    const V2<Mpfi> c = vnum<Mpfi>(body.centroid);
    const V2<Mpfi> tau{Mpfi(pose.x) + c[0] * e[0] - c[1] * e[1], Mpfi(pose.y) + c[0] * e[1] + c[1] * e[0]};
    std::array<V2<Mpfi>, 3> w;
    for (int k = 0; k < 3; ++k) w[k] = {Mpfi(wd[k][0]), Mpfi(wd[k][1])};
    for (int k = 0; k < 3; ++k)
      for (int i : kPairs[k])
        if (!in_offset(poly, r, body.r == Q(0), unrotate(e, vsub(vnum<Mpfi>(q[i]), w[k])))) return false;
    int sg = 0;
    for (int k = 0; k < 3; ++k) {
      const V2<Mpfi> a = w[k], b = w[(k + 1) % 3];
      const Mpfi t = cross<Mpfi>({b[0] - a[0], b[1] - a[1]}, {tau[0] - a[0], tau[1] - a[1]});
      const int si = t.sign();
      if (si == 0 || (sg != 0 && si != sg)) return false;
      sg = si;
    }
    return true;
  });
}

bool angle_inside(const exact::Pose3& pose, const Orientation& a, const Orientation& b) {
  return at_rising_precision([&] {
    const Mpfi th(pose.theta);
    const V2<Mpfi> e{Mpfi::cos(th), Mpfi::sin(th)}, ua = unit<Mpfi>(a), ub = unit<Mpfi>(b);
    return pos(cross(ua, ub)) && pos(cross(ua, e)) && pos(cross(e, ub));
  });
}

}  // namespace ics::certify::complete
