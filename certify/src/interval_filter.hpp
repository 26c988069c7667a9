// The filter stage: a step decided in certified interval arithmetic, or handed to the exact path.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "cage_frame.hpp"
#include "exact_step.hpp"
#include "interval_numbers.hpp"

namespace ics::certify::exact {

/// The enclosing interval of a rational: the point itself when it is a double, else the two
/// doubles around it. Throws Undecided beyond the doubles' range.
Iv to_interval(const Q& q);

/// A root of polynomial `poly` isolated by Bernstein subdivision on [0, 1]: exactly one root,
/// simple, strictly inside (lo, hi); lo and hi are dyadic (exact doubles).
struct RootBox {
  double lo = 0, hi = 1;
  int poly = -1;
  std::vector<Iv> bernstein;  ///< the polynomial's Bernstein coefficients on [lo, hi]
};

/// Isolates the real roots in [0, 1] of polynomials with interval coefficients (ascending),
/// in pairwise disjoint boxes sorted by lo: Descartes' rule of signs on the Bernstein
/// coefficients (no variation: no root; one: one simple root), de Casteljau halving otherwise.
/// Throws Undecided when the intervals cannot decide: a coefficient or a split point whose sign
/// is unknown, a root at 0 or 1, roots too close to separate (multiple or clustered roots).
/// Call inside a CGAL::Protect_FPU_rounding scope.
std::vector<RootBox> isolate_roots_bernstein(const std::vector<PolyT<Iv>>& polys);

/// What the filter made of a step. Certified and Refuted are final (every sign that decided them
/// is an interval that excludes zero); a zero is never the filter's to decide, so `critical`
/// always comes from the exact path.
enum class FilterOutcome {
  Certified,  ///< caged with positive margin at every instant
  Refuted,    ///< not caged at a sample of the motion (the witness says where)
  Undecided,  ///< some interval contains zero: the exact path decides
};

/// The frame in intervals (translated to the polygon's first vertex, which changes no
/// condition), built once per plan, and the decision of single steps with it.
class StepFilter {
 public:
  explicit StepFilter(const Frame& f);
  /// Disc k moves from q[k] to `to` (start_known: s = 0 was decided by the previous step).
  /// Unless Undecided, *out holds the step's report (min margin and slack as approximations,
  /// cells, whether the interval arrangement cross-check ran and agreed, the witness).
  FilterOutcome certify_step(const Frame& f, const std::array<QPoint, 3>& q, int k, const QPoint& to,
                             bool start_known, MotionResult* out) const;

 private:
  CageNumbers<Iv> numbers_;
  std::vector<P2T<Iv>> vertices_;
  std::array<P2T<Iv>, 3> unit_normals_;
  Iv radius_;
  std::array<int, 3> edges_{};
};

}  // namespace ics::certify::exact
