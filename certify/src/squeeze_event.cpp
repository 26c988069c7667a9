// The exact squeeze of a hole bounded by three edge contacts (docs/math.md, section 9): with u
// the object's translation in its own frame, disc i against edge e_i holds the object on the side
// N_i . u < b_i(theta, s) = N_i . R(-theta) Q_i(s) - h_i - r |N_i|. With weights c_i = N_j x N_k
// (i, j, k cyclic; of one sign when the normals span the plane positively) sum c_i N_i = 0, so
// g = sum c_i b_i = sum c_i (b_i - N_i . u) for every u: the triangle of the three lines is empty
// iff g <= 0. g = alpha(s) cos theta + beta(s) sin theta - K with alpha = sum c_i N_i . Q_i(s),
// beta = sum c_i N_i x Q_i(s) affine in s and K = sum c_i (h_i + r |N_i|): largest over theta at
// the direction of (alpha, beta), where it is |(alpha, beta)| - K. The triangle vanishes where
// alpha(s)^2 + beta(s)^2 = K^2: a quadratic in s (rational coefficients for r = 0; K has square
// roots of rationals for r > 0), its root enclosed in MPFI at 256 bits.
#include "squeeze_event.hpp"

#include <cmath>

namespace ics::certify::complete {
namespace {
using exact::Ex;

Q qdot(const QPoint& a, const QPoint& b) { return a[0] * b[0] + a[1] * b[1]; }
Q qcross(const QPoint& a, const QPoint& b) { return a[0] * b[1] - a[1] * b[0]; }

/// MPFI at 256 bits while in scope; the checkers' boxes, inside, choose their own (Precision64).
struct Precision256 {
  Precision256() { Mpfi::precision() = 256; }
  ~Precision256() { Mpfi::precision() = 64; }
};
struct Precision64 {
  Precision64() { Mpfi::precision() = 64; }
  ~Precision64() { Mpfi::precision() = 256; }
};

/// The triangle of three edge contacts along a motion: (alpha, beta)(s) = w0 + s w1 exactly, K
/// enclosed; quad(s) = |w(s)|^2 - K^2 = A s^2 + B s + C, positive where the triangle is not empty.
struct Triangle {
  std::array<int, 3> edges{-1, -1, -1};
  Q a0, b0, a1, b1;
  Mpfi K;
  /// K exactly: a rational plus r times a sum of square roots of rationals (CORE::Expr decides
  /// the sign of |w|^2 - K^2 exactly, zero included, by its separation bounds).
  Ex K_exact;
  QPoint w_at(const Q& s) const { return {a0 + s * a1, b0 + s * b1}; }
  Mpfi quad(const Q& s) const {
    const QPoint w = w_at(s);
    return Mpfi(qdot(w, w)) - K * K;
  }
  Q A() const { return a1 * a1 + b1 * b1; }
  Q B() const { return Q(2) * (a0 * a1 + b0 * b1); }
  Mpfi C() const { return Mpfi(a0 * a0 + b0 * b0) - K * K; }
};

/// The triangle the object's part is at s0 (where the proof stopped), when the offset fit at the
/// part's deepest point names three edges whose normals span the plane positively, K > 0 and the
/// triangle is not empty at s0 (exact). At 256 bits (Precision256 in the caller).
std::optional<Triangle> triangle_at(Prover& pr, const Motion& m, const Slab& slab, double s0, double witness) {
  if (m.k < 0 || !(s0 < 1) || slab.whole) return std::nullopt;
  const Body& body = pr.body();
  const size_t n = body.polygon.size();
  // The edges: each disc's nearest feature at the offset fit of the hole's deepest point at s0
  // (floating point: a proposal; what follows proves the structure or fails).
  const k::Scene sc0 = pr.scene_at(m, s0);
  const double th0 = pr.witness_in(sc0, slab, witness);
  const k::CompleteSlices sl(sc0);
  k::OffsetFit fit;
  sl.jam_margin(th0, &fit);
  Triangle t;
  for (int i = 0; i < 3; ++i) {
    bool vertex = false;
    int index = 0;
    k::signed_distance_feature(sl.polygon(), k::rotate(-th0, sl.discs()[i]) - fit.u, &vertex, &index);
    if (vertex) return std::nullopt;  // a vertex contact: an arc of the C-obstacle, not built
    t.edges[i] = index;
  }
  // Exact data: outward normals N_i (not normalised), supports h_i, the weights c_i.
  std::array<QPoint, 3> N;
  std::array<Q, 3> h, len2, c;
  for (int i = 0; i < 3; ++i) {
    const QPoint& a = body.polygon[t.edges[i]];
    const QPoint& b = body.polygon[(t.edges[i] + 1) % n];
    N[i] = {b[1] - a[1], a[0] - b[0]};
    h[i] = qdot(N[i], a);
    len2[i] = qdot(N[i], N[i]);
  }
  for (int i = 0; i < 3; ++i) c[i] = qcross(N[(i + 1) % 3], N[(i + 2) % 3]);
  auto sign = [](const Q& x) { return x > Q(0) ? 1 : x < Q(0) ? -1 : 0; };
  const int sg = sign(c[0]);
  for (int i = 0; i < 3; ++i)
    if (sg == 0 || sign(c[i]) != sg) return std::nullopt;  // not a bounded triangle
  if (sg < 0)
    for (Q& x : c) x = -x;
  t.a0 = t.b0 = Q(0);
  for (int i = 0; i < 3; ++i) t.a0 += c[i] * qdot(N[i], m.q[i]), t.b0 += c[i] * qcross(N[i], m.q[i]);
  const QPoint d{m.to[0] - m.q[m.k][0], m.to[1] - m.q[m.k][1]};
  t.a1 = c[m.k] * qdot(N[m.k], d), t.b1 = c[m.k] * qcross(N[m.k], d);
  {
    Q k(0);
    for (int i = 0; i < 3; ++i) k += c[i] * h[i];
    t.K_exact = Ex(k);
    if (body.r != Q(0))
      for (int i = 0; i < 3; ++i) t.K_exact += Ex(body.r * c[i]) * CORE::sqrt(Ex(len2[i]));
  }
  t.K = Mpfi(0);
  for (int i = 0; i < 3; ++i) {
    Mpfi hi(h[i]);
    if (body.r != Q(0)) hi = hi + Mpfi(body.r) * Mpfi::sqrt(Mpfi(len2[i]));
    t.K = t.K + Mpfi(c[i]) * hi;
  }
  if (t.K.sign() <= 0 || t.quad(Q(s0)).sign() != 1) return std::nullopt;
  return t;
}

/// On [s0, s1] (the slab's ends and pairs proven by the caller): the slab's free set is the
/// triangle family (Checker::triangle_hole on an arc N, the jam on the rest of the slab), and the
/// direction of (alpha, beta), where the triangle is largest, stays strictly inside N (exact).
/// Where no arc N holds the directions of the whole piece (the hole turning as it grows again past
/// a pinch), the piece is halved, each half with its own N (down to `max_depth`). *theta: that
/// direction at s1 as an orientation of the slab.
bool structure_on(Prover& pr, const Motion& m, const Slab& slab, const Triangle& t, double s0, double s1,
                  double* theta, int max_depth, int depth = 0) {
  // The direction in the middle of the piece, as an orientation of the slab.
  auto direction = [&](double s) {
    const QPoint w = t.w_at(Q(s));
    double th = std::atan2(w[1].doubleValue(), w[0].doubleValue());
    while (th < slab.a) th += 2 * M_PI;
    while (th > slab.b) th -= 2 * M_PI;
    return th;
  };
  const double th = direction(0.5 * (s0 + s1));
  if (slab.a < th && th < slab.b) {
    // Widest first: the jam outside N is the easier the wider N (the hole widens as it grows
    // again), the triangle's structure the easier the narrower.
    for (double delta : {0.3, 0.1, 0.02, 4e-3, 8e-4}) {
      const double t1 = th - delta, t2 = th + delta;
      if (!(slab.a < t1 && t2 < slab.b)) continue;
      // (alpha, beta) stays strictly inside the arc N = (t1, t2) for s in [s0, s1]: a segment
      // between two points of a cone narrower than a half turn.
      const QPoint A = exact_unit(orientation(t1)), B = exact_unit(orientation(t2));
      bool inside = qcross(A, B) > Q(0);
      for (double s : {s0, s1}) {
        const QPoint w = t.w_at(Q(s));
        inside = inside && qcross(A, w) > Q(0) && qcross(w, B) > Q(0);
      }
      if (!inside) continue;
      const Precision64 p;
      const bool tri = pr.triangle_on(m, t1, t2, s0, s1, t.edges);
      if (tri && pr.jam_box(m, slab.a, t1, s0, s1) && pr.jam_box(m, t2, slab.b, s0, s1)) {
        *theta = direction(s1);
        return true;
      }
      if (tri) break;  // the jam failed: a narrower arc would not mend it
    }
  }
  if (depth >= max_depth || pr.boxes > pr.budget_end) return false;
  const double sm = 0.5 * (s0 + s1);
  return structure_on(pr, m, slab, t, s0, sm, theta, max_depth, depth + 1) &&
         structure_on(pr, m, slab, t, sm, s1, theta, max_depth, depth + 1);
}

/// structure_on with (Q1): the slab's ends jammed and its pairs meeting on [s0, s1].
bool structure(Prover& pr, const Motion& m, const Slab& slab, const Triangle& t, double s0, double s1,
               double* theta, int max_depth) {
  {
    const Precision64 p;
    if (!pr.piece(m, slab, s0, s1)) return false;
  }
  return structure_on(pr, m, slab, t, s0, s1, theta, max_depth);
}

/// The quadratic is positive on all of [a, b]: at both ends and, where it lies between, at its
/// vertex -B / 2A (rational).
bool positive_on(const Triangle& t, const Q& a, const Q& b) {
  if (t.quad(a).sign() != 1 || t.quad(b).sign() != 1) return false;
  const Q A = t.A();
  if (!(A > Q(0))) return true;
  const Q v = -t.B() / (Q(2) * A);
  return !(a < v && v < b) || t.quad(v).sign() == 1;
}

}  // namespace

std::optional<ExactSqueeze> exact_squeeze(Prover& pr, const Motion& m, const Slab& slab, double s0, double witness) {
  const Precision256 precision;
  pr.new_budget();
  const std::optional<Triangle> t = triangle_at(pr, m, slab, s0, witness);
  if (!t) return std::nullopt;
  // The smaller root of A s^2 + B s + C; with the quadratic positive at s0 and negative at s1 >
  // s0, s0 < root < s1 < the other root.
  const Mpfi A(t->A()), B(t->B()), C = t->C();
  const Mpfi disc = B * B - Mpfi(4) * A * C;
  if (disc.sign() != 1) return std::nullopt;
  const Mpfi root = (-B - Mpfi::sqrt(disc)) / (Mpfi(2) * A);
  // Before the move's end (exact: a closing move 1e-20 past the squeeze has it 1e-20 before).
  if (t->quad(Q(1)).sign() != -1) return std::nullopt;
  // The end s1 of the proofs: just past the root (floating point) where the quadratic is
  // negative, else the move's end.
  const double s_root = root.mid();
  double s1 = 1;
  for (double f : {0.01, 0.1}) {
    const double x = s_root + f * (s_root - s0);
    if (x > s_root && x < 1 && t->quad(Q(x)).sign() == -1) {
      s1 = x;
      break;
    }
  }
  ExactSqueeze out;
  if (t->quad(Q(s1)).sign() != -1 || !structure(pr, m, slab, *t, s0, s1, &out.theta, 10)) return std::nullopt;
  if (!(root.lower_q() > Q(s0) && root.upper_q() < Q(s1))) return std::nullopt;  // cannot happen
  out.s = root;
  out.edges = t->edges;
  return out;
}

std::optional<TriangleLasts> triangle_lasts(Prover& pr, const Motion& m, const Slab& slab, double s0, double witness) {
  const Precision256 precision;
  pr.new_budget();
  const std::optional<Triangle> t = triangle_at(pr, m, slab, s0, witness);
  if (!t) return std::nullopt;
  // The quadratic positive on all of [s0, 1] (else the triangle closes: exact_squeeze's case), or
  // on [s0, 1) with its root exactly at 1 (decided exactly: in rationals for r = 0, by CORE::Expr
  // over the square roots of the edges' squared lengths for r > 0), falling all the way (the
  // vertex -B / 2A at or past 1): the hole is a point at the step's end, the object held with zero
  // margin. Then pieces from s0 on, doubling after a success and halved after a failure
  // (as the walk's), each with the structure proven.
  TriangleLasts out;
  out.edges = t->edges;
  if (!positive_on(*t, Q(s0), Q(1))) {
    if (!(t->A() > Q(0))) return std::nullopt;
    const QPoint w = t->w_at(Q(1));
    const Ex end = Ex(qdot(w, w)) - t->K_exact * t->K_exact;
    if (end.sign() != 0 || t->quad(Q(s0)).sign() != 1 || -t->B() / (Q(2) * t->A()) < Q(1)) return std::nullopt;
    out.critical = true;
  }
  double s = s0, len = 1 - s0;
  while (s < 1 && len > 1e-6 * (1 - s0) && pr.boxes <= pr.budget_end) {
    const double s1 = std::min(1.0, s + len);
    double theta = 0;
    if (structure(pr, m, slab, *t, s, s1, &theta, 4)) {
      s = s1, out.theta = theta, len *= 2;
    } else {
      len /= 2;
    }
  }
  if (!(s > s0)) return std::nullopt;
  out.s_end = s;
  return out;
}

std::optional<std::array<int, 3>> triangle_from_point(Prover& pr, const Motion& m, const Slab& slab, double s_free,
                                                      double witness) {
  const Precision256 precision;
  pr.new_budget();
  if (!(s_free > 0)) return std::nullopt;
  const std::optional<Triangle> t = triangle_at(pr, m, slab, s_free, witness);
  if (!t) return std::nullopt;
  // Zero at s = 0 exactly: the triangle is the point where the three contact lines meet.
  const QPoint w0 = t->w_at(Q(0));
  if ((Ex(qdot(w0, w0)) - t->K_exact * t->K_exact).sign() != 0) return std::nullopt;
  // quad(s) = s (A s + B): positive on (0, s_free] (A >= 0 is a squared length).
  const Q A = t->A(), B = t->B();
  if (B < Q(0) || !(A * Q(s_free) + B > Q(0))) return std::nullopt;
  double theta = 0;
  if (!structure(pr, m, slab, *t, 0.0, s_free, &theta, 6)) return std::nullopt;
  return t->edges;
}

}  // namespace ics::certify::complete
