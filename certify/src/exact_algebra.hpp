// Exact numbers (CORE::Expr, CORE::BigRat), decimals, and Sturm root isolation over exact numbers.
#pragma once

#include <CGAL/CORE_Expr.h>

#include <string>
#include <utility>
#include <vector>

#include "family.hpp"

namespace ics::certify::exact {

using Ex = CORE::Expr;
using Q = CORE::BigRat;

template <>
struct NumberTraits<Ex> {
  static int sign(const Ex& x) { return x.sign(); }
  static Ex sqrt(const Ex& x) { return CORE::sqrt(x); }
  static double to_double(const Ex& x) { return x.doubleValue(); }
};

using P2 = P2T<Ex>;
using H = HT<Ex>;
using LH = LHT<Ex>;
using Family = FamilyT<Ex>;
using Poly = PolyT<Ex>;
using Candidate = CandidateT<Ex>;

/// The exact value of a decimal or rational text ("0.1" is 1/10).
Q rational(const std::string& text);
/// A decimal with `digits` significant digits (truncated toward zero).
std::string decimal(const Q& q, int digits);
/// The correctly rounded decimal with `digits` significant digits (half to even).
std::string rounded_decimal(const Q& q, int digits);
/// Decimals with `digits` significant digits that bound q from below and from above.
std::string decimal_down(const Q& q, int digits);
std::string decimal_up(const Q& q, int digits);
/// The rational value of a double's shortest round-trip decimal (0 for NaN and infinities).
Q rational_of_double(double d);

int degree(const Poly& p);

/// A real root of a candidate isolated in [lo, hi] (lo == hi when it is that rational).
struct Root {
  Q lo, hi;
  int candidate = -1;
};
/// Real roots in the open interval (a, b), isolated with Sturm sequences over exact numbers,
/// then refined until roots of different polynomials are disjoint or proven equal.
std::vector<Root> isolate_roots(const std::vector<Candidate>& cands, const Q& a, const Q& b,
                                std::vector<std::pair<int, int>>* proven_equal = nullptr);
/// Whether the root in r is a multiple root of its candidate (gcd with the derivative).
bool is_multiple_root(const Candidate& c, const Root& r);
/// Narrows a root's interval to relative width below tol.
void refine(const Candidate& c, Root& r, const Q& rel_width);

}  // namespace ics::certify::exact

namespace ics::certify::exact {
/// Exact evaluation at s with the approximations computed here.
inline Evaluation evaluate(const Family& fam, const Ex& s) { return evaluate<Ex>(fam, s, approximate<Ex>(fam), s.doubleValue()); }
}  // namespace ics::certify::exact
