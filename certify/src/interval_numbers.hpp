// Certified intervals (CGAL::Interval_nt, outward rounding) as a number type of the cage algebra.
#pragma once

#include <CGAL/Interval_nt.h>

#include "family.hpp"

namespace ics::certify::exact {

/// Unprotected intervals: every use runs inside a CGAL::Protect_FPU_rounding scope (rounding
/// towards +infinity), as CGAL's filtered predicates do.
using Iv = CGAL::Interval_nt<false>;

template <>
struct NumberTraits<Iv> {
  /// -1 or 1 when the interval excludes zero; anything else is for the exact path to decide.
  static int sign(const Iv& x) {
    if (x.inf() > 0) return 1;
    if (x.sup() < 0) return -1;
    throw Undecided{};
  }
  static Iv sqrt(const Iv& x) { return CGAL::sqrt(x); }
  static double to_double(const Iv& x) { return 0.5 * (x.inf() + x.sup()); }
};

}  // namespace ics::certify::exact
