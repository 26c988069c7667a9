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

Q qdot(const QPoint& a, const QPoint& b) { return a[0] * b[0] + a[1] * b[1]; }
Q qcross(const QPoint& a, const QPoint& b) { return a[0] * b[1] - a[1] * b[0]; }

/// The exact point of the unit circle an Orientation stands for (complete_certificate.hpp): its
/// doubles taken exactly, as the checkers take them.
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

/// MPFI at 256 bits while in scope (the checkers' boxes run at their own precisions inside).
struct Precision256 {
  Precision256() { Mpfi::precision() = 256; }
  ~Precision256() { Mpfi::precision() = 64; }
};

}  // namespace

std::optional<ExactSqueeze> exact_squeeze(Prover& pr, const Motion& m, const Slab& slab, double s0, double witness) {
  if (m.k < 0 || !(s0 < 1) || slab.whole) return std::nullopt;
  pr.new_budget();
  const Body& body = pr.body();
  const size_t n = body.polygon.size();

  // The edges: each disc's nearest feature at the offset fit of the hole's deepest point at s0
  // (floating point: a proposal; what follows proves the structure or fails).
  const k::Scene sc0 = pr.scene_at(m, s0);
  const double th0 = pr.witness_in(sc0, slab, witness);
  const k::CompleteSlices sl(sc0);
  k::OffsetFit fit;
  sl.jam_margin(th0, &fit);
  ExactSqueeze out;
  for (int i = 0; i < 3; ++i) {
    bool vertex = false;
    int index = 0;
    k::signed_distance_feature(sl.polygon(), k::rotate(-th0, sl.discs()[i]) - fit.u, &vertex, &index);
    if (vertex) return std::nullopt;  // a vertex contact: an arc of the C-obstacle, not built
    out.edges[i] = index;
  }

  // Exact data: outward normals N_i (not normalised), supports h_i, the weights c_i.
  std::array<QPoint, 3> N;
  std::array<Q, 3> h, len2, c;
  for (int i = 0; i < 3; ++i) {
    const QPoint& a = body.polygon[out.edges[i]];
    const QPoint& b = body.polygon[(out.edges[i] + 1) % n];
    N[i] = {b[1] - a[1], a[0] - b[0]};
    h[i] = qdot(N[i], a);
    len2[i] = qdot(N[i], N[i]);
  }
  for (int i = 0; i < 3; ++i) c[i] = qcross(N[(i + 1) % 3], N[(i + 2) % 3]);
  const int sg = c[0] > Q(0) ? 1 : c[0] < Q(0) ? -1 : 0;
  for (int i = 0; i < 3; ++i)
    if (sg == 0 || (c[i] > Q(0) ? 1 : c[i] < Q(0) ? -1 : 0) != sg) return std::nullopt;  // not a bounded triangle
  if (sg < 0)
    for (Q& x : c) x = -x;
  Q a0(0), b0(0);
  for (int i = 0; i < 3; ++i) a0 += c[i] * qdot(N[i], m.q[i]), b0 += c[i] * qcross(N[i], m.q[i]);
  const QPoint d{m.to[0] - m.q[m.k][0], m.to[1] - m.q[m.k][1]};
  const Q a1 = c[m.k] * qdot(N[m.k], d), b1 = c[m.k] * qcross(N[m.k], d);
  auto w_at = [&](const Q& s) { return QPoint{a0 + s * a1, b0 + s * b1}; };

  const Precision256 precision;
  Mpfi K(0);
  for (int i = 0; i < 3; ++i) {
    Mpfi hi(h[i]);
    if (body.r != Q(0)) hi = hi + Mpfi(body.r) * Mpfi::sqrt(Mpfi(len2[i]));
    K = K + Mpfi(c[i]) * hi;
  }
  if (K.sign() <= 0) return std::nullopt;  // the triangle never closes
  // alpha^2 + beta^2 - K^2: > 0 where the triangle is not empty. Once from + to - on [s0, s1].
  auto quad = [&](const Q& s) {
    const QPoint w = w_at(s);
    return Mpfi(qdot(w, w)) - K * K;
  };
  if (quad(Q(s0)).sign() != 1) return std::nullopt;
  // The end s1 of the proofs: just past the root (floating point), where the quadratic is negative.
  const Mpfi A2(a1 * a1 + b1 * b1), B2(Q(2) * (a0 * a1 + b0 * b1));
  const Mpfi C2 = Mpfi(a0 * a0 + b0 * b0) - K * K;
  const Mpfi disc = B2 * B2 - Mpfi(4) * A2 * C2;
  if (disc.sign() != 1) return std::nullopt;
  const Mpfi root = (-B2 - Mpfi::sqrt(disc)) / (Mpfi(2) * A2);
  const double s_root = root.mid();
  if (!(s0 < s_root && s_root < 1)) return std::nullopt;
  double s1 = 1;
  for (double f : {0.01, 0.1, 1.0}) {
    const double x = std::min(1.0, s_root + f * (s_root - s0));
    if (x > s_root && quad(Q(x)).sign() == -1) {
      s1 = x;
      break;
    }
  }
  if (quad(Q(s1)).sign() != -1) return std::nullopt;
  // (Q1): the slab's ends are jammed and its pairs meet on [s0, s1].
  Mpfi::precision() = 64;
  const bool held = pr.piece(m, slab, s0, s1);
  Mpfi::precision() = 256;
  if (!held) return std::nullopt;

  // The orientation where the triangle is largest, near the end (the slab's orientations).
  const QPoint w1 = w_at(Q(s1));
  double theta = std::atan2(w1[1].doubleValue(), w1[0].doubleValue());
  while (theta < slab.a) theta += 2 * M_PI;
  while (theta > slab.b) theta -= 2 * M_PI;
  if (!(slab.a < theta && theta < slab.b)) return std::nullopt;
  bool proven = false;
  for (double delta : {0.1, 0.02, 4e-3, 8e-4}) {
    const double t1 = theta - delta, t2 = theta + delta;
    if (!(slab.a < t1 && t2 < slab.b)) continue;
    // (alpha, beta) stays strictly inside the arc N = (t1, t2) for s in [s0, s1]: a segment
    // between two points of a cone narrower than a half turn (exact).
    const QPoint A = exact_unit(orientation(t1)), B = exact_unit(orientation(t2));
    bool inside = qcross(A, B) > Q(0);
    for (double s : {s0, s1}) {
      const QPoint w = w_at(Q(s));
      inside = inside && qcross(A, w) > Q(0) && qcross(w, B) > Q(0);
    }
    if (!inside) continue;
    Mpfi::precision() = 64;  // the boxes choose their own
    const bool ok = pr.triangle_on(m, t1, t2, s0, s1, out.edges) && pr.jam_box(m, slab.a, t1, s0, s1) &&
                    pr.jam_box(m, t2, slab.b, s0, s1);
    Mpfi::precision() = 256;
    if (ok) {
      proven = true;
      break;
    }
  }
  if (!proven) return std::nullopt;

  // The smaller root of (a1^2 + b1^2) s^2 + 2 (a0 a1 + b0 b1) s + (a0^2 + b0^2 - K^2): the quadratic
  // is positive at s0 and negative at s1, so s0 < root < s1 < the other root.
  out.s = root;
  if (!(out.s.lower_q() > Q(s0) && out.s.upper_q() < Q(s1))) return std::nullopt;  // cannot happen
  out.theta = theta;
  return out;
}

}  // namespace ics::certify::complete
