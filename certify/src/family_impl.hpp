// The cage algebra written once on the number type: included only by family_exact.cpp and
// family_interval.cpp, which instantiate it for CORE::Expr and CGAL::Interval_nt.
#pragma once

#include <algorithm>
#include <cmath>

#include "family.hpp"

namespace ics::certify::exact {
namespace algebra {

template <class NT>
NT cross(const P2T<NT>& a, const P2T<NT>& b) {
  return a.x * b.y - a.y * b.x;
}
template <class NT>
NT dot(const P2T<NT>& a, const P2T<NT>& b) {
  return a.x * b.x + a.y * b.y;
}
template <class NT>
P2T<NT> sub(const P2T<NT>& a, const P2T<NT>& b) {
  return {a.x - b.x, a.y - b.y};
}
template <class NT>
P2T<NT> rot90(const P2T<NT>& a) {
  return {-a.y, a.x};
}
template <class NT>
HT<NT> hadd(const HT<NT>& p, const HT<NT>& q) {
  return {p.c0 + q.c0, p.cc + q.cc, p.cs + q.cs};
}
template <class NT>
HT<NT> hscale(const HT<NT>& p, const NT& k) {
  return {p.c0 * k, p.cc * k, p.cs * k};
}
template <class NT>
HT<NT> hat(const LHT<NT>& h, const NT& s) {
  return {h.a.c0 + s * h.b.c0, h.a.cc + s * h.b.cc, h.a.cs + s * h.b.cs};
}
/// (R(theta) n) . v as a harmonic.
template <class NT>
HT<NT> rotated_dot(const P2T<NT>& n, const P2T<NT>& v) {
  return {NT(0), dot(n, v), cross(n, v)};
}

template <class NT>
PolyT<NT> pmul(const PolyT<NT>& a, const PolyT<NT>& b) {
  PolyT<NT> r(a.size() + b.size() - 1, NT(0));
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] = r[i + j] + a[i] * b[j];
  return r;
}
template <class NT>
PolyT<NT> padd(const PolyT<NT>& a, const PolyT<NT>& b, int sg = 1) {
  PolyT<NT> r(std::max(a.size(), b.size()), NT(0));
  for (size_t i = 0; i < a.size(); ++i) r[i] = r[i] + a[i];
  for (size_t i = 0; i < b.size(); ++i) r[i] = sg > 0 ? r[i] + b[i] : r[i] - b[i];
  return r;
}

/// Sign of x + y sqrt(z) for z >= 0, without taking the square root.
template <class NT>
int sign_plus_root(const NT& x, const NT& y, const NT& z) {
  const int sx = sign_of(x), sy = sign_of(y) * (sign_of(z) > 0 ? 1 : 0);
  if (sy == 0) return sx;
  if (sx == 0 || sx == sy) return sy;
  return sx * sign_of(x * x - y * y * z);
}

}  // namespace algebra

template <class NT>
CageNumbers<NT> cage_numbers(const std::array<P2T<NT>, 3>& a, const std::array<P2T<NT>, 3>& b, const NT& r, int sigma) {
  using namespace algebra;
  CageNumbers<NT> f;
  for (int i = 0; i < 3; ++i) {
    f.N[i] = rot90(sub(b[i], a[i]));
    f.M[i] = rot90(f.N[i]);
    f.len[i] = NumberTraits<NT>::sqrt(dot(f.N[i], f.N[i]));
    f.D[i] = dot(f.N[i], a[i]) - r * f.len[i];
    f.xi_hi[i] = dot(f.M[i], a[i]);
    f.xi_lo[i] = dot(f.M[i], b[i]);
  }
  f.W = {cross(f.N[1], f.N[2]), cross(f.N[2], f.N[0]), cross(f.N[0], f.N[1])};
  f.sigma = sigma;
  // The W_i share the sign sigma: the sum of their absolute values needs no abs.
  f.w_abs_sum = (f.W[0] + f.W[1] + f.W[2]) * NT(sigma);
  return f;
}

template <class NT>
FamilyT<NT> family(const CageNumbers<NT>& f, const std::array<P2T<NT>, 3>& q, int moving, const P2T<NT>& step) {
  using namespace algebra;
  FamilyT<NT> fam;
  fam.moving = moving;
  const NT sg(f.sigma);
  // psi = sum_i W_i (D_i - (R N_i) . q_i)  (MATH.md eq. (2.3): the slice is non-empty iff max psi >= 0)
  HT<NT> psi0{NT(0), NT(0), NT(0)};
  for (int i = 0; i < 3; ++i) {
    const HT<NT> d{f.D[i], NT(0), NT(0)};
    psi0 = hadd(psi0, hscale(hadd(d, hscale(rotated_dot(f.N[i], q[i]), NT(-1))), f.W[i]));
  }
  fam.psi.a = hscale(psi0, sg);
  fam.psi.b = {NT(0), NT(0), NT(0)};
  if (moving >= 0) fam.psi.b = hscale(rotated_dot(f.N[moving], step), -f.W[moving] * sg);
  // max psi / (sum |W_i| / ...) : with unit normals psi_unit = psi / sum|w| and w_i = W_i/(|N_j||N_k|).
  fam.psi_scale = NT(1) / f.w_abs_sum;
  int c = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      // xi'_ij = [ |N_i|^2 (D_j + (R N_j).(Q_i - Q_j)) - D_i (N_i . N_j) ] / (N_i x N_j)
      const NT kappa = cross(f.N[i], f.N[j]);
      const NT ni2 = dot(f.N[i], f.N[i]);
      // kappa is W_k (k the third contact) when j follows i, else -W_k: its sign is sigma or
      // -sigma by structure, not a decision.
      const int ks = (j == (i + 1) % 3 ? 1 : -1) * f.sigma;
      const HT<NT> x0 = hadd(HT<NT>{ni2 * f.D[j] - f.D[i] * dot(f.N[i], f.N[j]), NT(0), NT(0)},
                             hscale(rotated_dot(f.N[j], sub(q[i], q[j])), ni2));
      P2T<NT> dq{NT(0), NT(0)};
      if (moving == i) dq = step;
      if (moving == j) dq = {-step.x, -step.y};
      const HT<NT> x1 = hscale(rotated_dot(f.N[j], dq), ni2);
      const NT k(ks);
      const NT scale = NT(1) / (kappa * k * f.len[i]);
      // end 0: kappa xi_hi - X >= 0 (times sign kappa); end 1: X - kappa xi_lo >= 0.
      fam.margin[c] = {hscale(hadd(HT<NT>{kappa * f.xi_hi[i], NT(0), NT(0)}, hscale(x0, NT(-1))), k), hscale(x1, -k)};
      fam.condition[c] = {i, j, 0};
      fam.margin_scale[c] = scale;
      ++c;
      fam.margin[c] = {hscale(hadd(x0, HT<NT>{-kappa * f.xi_lo[i], NT(0), NT(0)}), k), hscale(x1, k)};
      fam.condition[c] = {i, j, 1};
      fam.margin_scale[c] = scale;
      ++c;
    }
  return fam;
}

template <class NT>
FamilyApprox approximate(const FamilyT<NT>& fam) {
  FamilyApprox ap;
  auto d = [](const NT& x) { return NumberTraits<NT>::to_double(x); };
  auto lh = [&](const LHT<NT>& h, std::array<double, 6>& out) {
    out = {d(h.a.c0), d(h.a.cc), d(h.a.cs), d(h.b.c0), d(h.b.cc), d(h.b.cs)};
  };
  lh(fam.psi, ap.psi);
  for (int c = 0; c < 12; ++c) {
    lh(fam.margin[c], ap.margin[c]);
    ap.margin_scale[c] = d(fam.margin_scale[c]);
  }
  ap.psi_scale = d(fam.psi_scale);
  return ap;
}

template <class NT>
Evaluation evaluate(const FamilyT<NT>& fam, const NT& s, const FamilyApprox& ap, double sd) {
  using namespace algebra;
  // Every sign is NT's; the doubles (from `ap` at sd) only name the worst condition and give
  // approximate lengths and angles for reports.
  Evaluation e;
  const HT<NT> ps = hat(fam.psi, s);
  const NT A2 = ps.cc * ps.cc + ps.cs * ps.cs;
  const NT A = NumberTraits<NT>::sqrt(A2);
  const NT top = ps.c0 + A;
  const double c0d = ap.psi[0] + sd * ap.psi[3], ccd = ap.psi[1] + sd * ap.psi[4], csd = ap.psi[2] + sd * ap.psi[5];
  const double a2d = ccd * ccd + csd * csd, ad = std::sqrt(a2d);
  e.slack_sign = sign_of(top);
  e.slack = (c0d + ad) * ap.psi_scale;
  if (e.slack_sign < 0) return e;
  const int full = sign_of(ps.c0 - A);
  if (sign_of(A2) == 0 || full >= 0) {
    e.arc = Evaluation::Full;
  } else {
    e.arc = e.slack_sign == 0 ? Evaluation::Point : Evaluation::Proper;
    e.arc_centre = std::atan2(csd, ccd);
  }
  // The arc's ends are the roots of psi: (cos, sin) = (-c0 (cc, cs) -+ (cs, -cc) sqrt(Z)) / A2 with
  // Z = A2 - c0^2 >= 0. A margin h at an end is (X +- Y sqrt(Z)) / A2 with
  // X = h.c0 A2 - c0 (h.cc cc + h.cs cs) and Y = h.cs cc - h.cc cs: its sign needs no root.
  const NT Z = A2 - ps.c0 * ps.c0;
  const double zd = std::sqrt(std::max(0.0, a2d - c0d * c0d));
  e.margin_sign = 1;
  e.margin = INFINITY;
  double worst_ty = 0.0, worst_tx = 1.0;
  for (int c = 0; c < 12; ++c) {
    const HT<NT> m = hat(fam.margin[c], s);
    const auto& a = ap.margin[c];
    const double mc0 = a[0] + sd * a[3], mcc = a[1] + sd * a[4], mcs = a[2] + sd * a[5];
    struct Value {
      int sign;
      double approx;
      double ty, tx;  ///< the orientation as atan2(ty, tx), taken only for the worst value
    };
    std::array<Value, 3> values;
    int nv = 0;
    if (e.arc != Evaluation::Full) {
      const NT X = m.c0 * A2 - ps.c0 * (m.cc * ps.cc + m.cs * ps.cs);
      const NT Y = m.cs * ps.cc - m.cc * ps.cs;
      const double xd = mc0 * a2d - c0d * (mcc * ccd + mcs * csd), yd = mcs * ccd - mcc * csd;
      for (int end : {-1, 1}) {
        if (e.arc == Evaluation::Point && end == 1) break;
        const int sg = e.arc == Evaluation::Point ? sign_of(X) * sign_of(A2) : sign_plus_root(X, end > 0 ? Y : NT(-Y), Z);
        values[nv++] = {sg, (xd + end * yd * zd) / a2d, (-c0d * csd + end * ccd * zd) / a2d,
                        (-c0d * ccd - end * csd * zd) / a2d};
      }
    }
    const NT amp2 = m.cc * m.cc + m.cs * m.cs;
    if (e.arc != Evaluation::Point && sign_of(amp2) > 0) {
      const NT amp = NumberTraits<NT>::sqrt(amp2);
      // The minimum direction -(cc, cs)/amp lies on the arc iff psi there is >= 0.
      const bool inside = e.arc == Evaluation::Full || sign_of(ps.c0 * amp - (ps.cc * m.cc + ps.cs * m.cs)) >= 0;
      if (inside) {
        const NT v = m.c0 - amp;
        values[nv++] = {sign_of(v), mc0 - std::sqrt(mcc * mcc + mcs * mcs), -mcs, -mcc};
      }
    } else if (e.arc == Evaluation::Full) {
      values[nv++] = {sign_of(m.c0), mc0, 0.0, 1.0};
    }
    for (int i = 0; i < nv; ++i) {
      const Value& v = values[i];
      const double len = v.approx * ap.margin_scale[c];
      if (v.sign < e.margin_sign || (v.sign == e.margin_sign && len < e.margin)) {
        e.margin_sign = std::min(e.margin_sign, v.sign);
        e.margin = len;
        e.worst = c;
        worst_ty = v.ty, worst_tx = v.tx;
      }
    }
  }
  if (e.worst >= 0) e.worst_theta = std::atan2(worst_ty, worst_tx);
  return e;
}

template <class NT>
std::vector<CandidateT<NT>> candidates(const FamilyT<NT>& fam) {
  using namespace algebra;
  using Poly = PolyT<NT>;
  std::vector<CandidateT<NT>> out;
  auto lin = [](const NT& a, const NT& b) { return Poly{a, b}; };
  // min or max over theta of a + s b vanishes: (cc)^2 + (cs)^2 - (c0)^2 = 0.
  auto extremum = [&](const LHT<NT>& h) {
    const Poly c0 = lin(h.a.c0, h.b.c0), cc = lin(h.a.cc, h.b.cc), cs = lin(h.a.cs, h.b.cs);
    return padd(padd(pmul(cc, cc), pmul(cs, cs)), pmul(c0, c0), -1);
  };
  out.push_back({extremum(fam.psi), -1, "slice"});
  const Poly D = lin(fam.psi.a.c0, fam.psi.b.c0), E = lin(fam.psi.a.cc, fam.psi.b.cc), F = lin(fam.psi.a.cs, fam.psi.b.cs);
  for (int c = 0; c < 12; ++c) {
    const LHT<NT>& m = fam.margin[c];
    const Condition& cd = fam.condition[c];
    // A margin changes with s only when the moving disc is one of its pair (structurally: its
    // b part is zero otherwise), so only then can its minimum over theta cross zero.
    if (fam.moving == cd.i || fam.moving == cd.j) out.push_back({extremum(m), c, "interior"});
    // m = 0 and psi = 0: cos, sin by Cramer, then cos^2 + sin^2 = 1. Where psi = 0 the slice
    // is a point, so both crossings on line i coincide: (i, j, end) and (i, j', end) meet the
    // contact curve at the same motion parameters and one of them suffices (the other would
    // only add equal roots, whose equality is expensive to prove).
    if (cd.j != (cd.i + 1) % 3) continue;
    const Poly A = lin(m.a.c0, m.b.c0), B = lin(m.a.cc, m.b.cc), C = lin(m.a.cs, m.b.cs);
    const Poly cn = padd(pmul(C, D), pmul(A, F), -1), sn = padd(pmul(A, E), pmul(B, D), -1);
    Poly det = padd(pmul(B, F), pmul(C, E), -1);
    // det's s^2 coefficient is c (N_j . v)(N_k x v) - c (N_j x v)(N_k . v) = -c (N_j x N_k) |v|^2
    // (k the moving disc, v its step): zero by structure unless the moving disc is i. Dropping it
    // spares the exact path a zero proof and gives the filter the candidate's true degree.
    if (fam.moving != cd.i) det.resize(2);
    out.push_back({padd(padd(pmul(cn, cn), pmul(sn, sn)), pmul(det, det), -1), c, "contact"});
  }
  return out;
}

template <class NT>
std::array<bool, 12> enclosure_by_harmonics(const FamilyT<NT>& fam, const NT& s, const NT& c, const NT& sn) {
  using namespace algebra;
  std::array<bool, 12> ok{};
  for (int k = 0; k < 12; ++k) {
    const HT<NT> m = hat(fam.margin[k], s);
    ok[k] = sign_of(m.c0 + m.cc * c + m.cs * sn) >= 0;
  }
  return ok;
}

#define ICS_INSTANTIATE_FAMILY(NT)                                                                                    \
  template CageNumbers<NT> cage_numbers<NT>(const std::array<P2T<NT>, 3>&, const std::array<P2T<NT>, 3>&, const NT&, \
                                            int);                                                                    \
  template FamilyT<NT> family<NT>(const CageNumbers<NT>&, const std::array<P2T<NT>, 3>&, int, const P2T<NT>&);       \
  template FamilyApprox approximate<NT>(const FamilyT<NT>&);                                                          \
  template Evaluation evaluate<NT>(const FamilyT<NT>&, const NT&, const FamilyApprox&, double);                        \
  template std::vector<CandidateT<NT>> candidates<NT>(const FamilyT<NT>&);                                            \
  template std::array<bool, 12> enclosure_by_harmonics<NT>(const FamilyT<NT>&, const NT&, const NT&, const NT&);

}  // namespace ics::certify::exact
