// The cage conditions of one disc motion as harmonics in the orientation, on any number type.
#pragma once

#include <array>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "number_traits.hpp"

namespace ics::certify::exact {

template <class NT>
struct P2T {
  NT x, y;
};

/// c0 + cc cos(theta) + cs sin(theta)
template <class NT>
struct HT {
  NT c0, cc, cs;
};
/// a + s b: a condition while the moving disc is at parameter s.
template <class NT>
struct LHT {
  HT<NT> a, b;
};

/// The numbers of the three contacts: unnormalised inward normals N_i, |N_i|, the grown line
/// N_i . p = D_i with D_i = N_i . A_i - r |N_i|, the edge parameter M_i = rot90(N_i) with the edge
/// between M_i . B_i (xi_lo, end 1) and M_i . A_i (xi_hi, end 0), and W_i = N_{i+1} x N_{i+2}
/// (MATH.md, section 2), sigma the common sign of the W_i.
template <class NT>
struct CageNumbers {
  std::array<P2T<NT>, 3> N, M;
  std::array<NT, 3> len, D, xi_lo, xi_hi, W;
  int sigma = 1;
  NT w_abs_sum;
};

/// The numbers of a polygon's three contact edges: `a[i]`, `b[i]` the ends of contacted edge i
/// (counter-clockwise), r the disc radius, sigma the common sign of the W_i (decided exactly by
/// the caller, who also names the problem when there is none).
template <class NT>
CageNumbers<NT> cage_numbers(const std::array<P2T<NT>, 3>& a, const std::array<P2T<NT>, 3>& b, const NT& r, int sigma);

struct Condition {
  int i = 0, j = 0, end = 0;
};

/// All conditions while disc `moving` is at q[moving] + s * step (moving = -1: static).
/// psi >= 0 iff the slice is non-empty (scaled by sigma); margin >= 0 iff the crossing of L_j
/// on L_i is on edge i's side of end `end`. The scales convert them to lengths.
template <class NT>
struct FamilyT {
  LHT<NT> psi;
  std::array<LHT<NT>, 12> margin;
  std::array<Condition, 12> condition;
  NT psi_scale;                     ///< psi * psi_scale = max-psi as a length
  std::array<NT, 12> margin_scale;  ///< margin * margin_scale = a length along the edge
  int moving = -1;
};
template <class NT>
FamilyT<NT> family(const CageNumbers<NT>& f, const std::array<P2T<NT>, 3>& q, int moving, const P2T<NT>& step);

/// Double approximations of a family's coefficients, computed once per step: the reports of
/// `evaluate` (worst condition, lengths, angles) come from them, never a sign.
struct FamilyApprox {
  std::array<double, 6> psi{};  ///< a.c0, a.cc, a.cs, b.c0, b.cc, b.cs
  std::array<std::array<double, 6>, 12> margin{};
  std::array<double, 12> margin_scale{};
  double psi_scale = 1.0;
};
template <class NT>
FamilyApprox approximate(const FamilyT<NT>& fam);

/// Evaluation at one motion parameter: arc kind, signs of the slice size and of the smallest
/// margin on the arc (in NT's arithmetic), and approximations for reports.
struct Evaluation {
  enum Arc { Empty, Point, Proper, Full } arc = Empty;
  int slack_sign = -1;     ///< sign of max_theta psi
  double slack = 0.0;      ///< max psi as a length (approximate)
  int margin_sign = 1;     ///< sign of the smallest margin over the arc (when not empty)
  double margin = 0.0;     ///< that margin as a length (approximate)
  int worst = -1;
  double worst_theta = 0.0;
  double arc_centre = 0.0;  ///< the feasible arc's centre (approximate; 0 for the full circle)
};
/// sd: s as a double, for the approximations.
template <class NT>
Evaluation evaluate(const FamilyT<NT>& fam, const NT& s, const FamilyApprox& approx, double sd);

/// Polynomials in s (ascending coefficients). The candidates have degree <= 4: their
/// coefficients live inline, without a heap allocation per polynomial.
template <class NT>
using PolyT = boost::container::small_vector<NT, 5>;

/// The candidate polynomials whose roots split the motion into cells where the verdict is
/// constant: slice topology (max or min of psi zero), interior tangency of each margin, and
/// each margin's critical curve crossing the contact curve (a quartic).
template <class NT>
struct CandidateT {
  PolyT<NT> poly;
  int condition = -1;  ///< -1 for the slice
  const char* kind = "";
};
template <class NT>
std::vector<CandidateT<NT>> candidates(const FamilyT<NT>& fam);

/// The 12 enclosure conditions from the harmonics at the orientation with cosine c and sine sn.
template <class NT>
std::array<bool, 12> enclosure_by_harmonics(const FamilyT<NT>& fam, const NT& s, const NT& c, const NT& sn);

}  // namespace ics::certify::exact
