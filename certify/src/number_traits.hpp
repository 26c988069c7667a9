// The seam between the cage algebra and its number types: signs, square roots, approximations.
#pragma once

namespace ics::certify::exact {

/// Specialised per number type (CORE::Expr in exact_algebra.hpp, CGAL::Interval_nt in
/// interval_numbers.hpp). `sign` returns -1, 0 or 1; for intervals it throws `Undecided` unless
/// the interval excludes zero: a zero is only ever decided by the exact type.
template <class NT>
struct NumberTraits;

/// Thrown by an interval sign that the interval cannot decide (it contains zero).
struct Undecided {};

template <class NT>
int sign_of(const NT& x) {
  return NumberTraits<NT>::sign(x);
}

}  // namespace ics::certify::exact
