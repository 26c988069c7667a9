// The filter stage: a step decided in certified interval arithmetic, or handed to the exact path.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "cage_frame.hpp"
#include "exact_step.hpp"
#include "interval_numbers.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify::exact {

/// The enclosing interval of a rational: the point itself when it is a double, else the two
/// doubles around it. Throws Undecided beyond the doubles' range.
Iv to_interval(const Q& q);

/// A root of polynomial `poly` isolated by Bernstein subdivision on [0, 1]: exactly one root,
/// simple, strictly inside (lo, hi); lo and hi are dyadic (exact doubles).
/// Bernstein coefficients of a polynomial of degree n <= 8 on an interval.
struct Bernstein {
  std::array<Iv, 9> b;
  int n = 0;
  const Iv& front() const { return b[0]; }
  const Iv& back() const { return b[n]; }
};
struct RootBox {
  double lo = 0, hi = 1;
  int poly = -1;
  Bernstein bernstein;  ///< the polynomial's coefficients on [lo, hi]
};

/// Isolates the real roots in [0, 1] of polynomials with interval coefficients (ascending),
/// in pairwise disjoint boxes sorted by lo: Descartes' rule of signs on the Bernstein
/// coefficients (no variation: no root; one: one simple root), de Casteljau halving otherwise.
/// Throws Undecided when the intervals cannot decide: a coefficient or a split point whose sign
/// is unknown, a root at 0 or 1, roots too close to separate (multiple or clustered roots), a
/// degree above 8.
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

  /// The first event along disc k's motion in the direction (vx, vy) (MaxICS, in units of
  /// length): the candidate whose root ends the cage, isolated in [lo, hi] (exact doubles) with
  /// exactly one simple root and no other candidate's root, and whether the slice is empty just
  /// past it (the object immobilized). nullopt when the intervals cannot decide any part, or no
  /// event is found below the candidates' Cauchy bound. `extent`: the polygon's size (the first
  /// search window is an eighth of it).
  struct FirstEvent {
    int candidate = -1;
    double lo = 0, hi = 0;
    bool empty = false;
  };
  std::optional<FirstEvent> first_event(const std::array<QPoint, 3>& q, int k, const Q& vx, const Q& vy,
                                        double extent) const;

  /// Whether the discs at q cage the object with positive slack and margins and the pose lies
  /// strictly inside the slice, decided by intervals; false when they cannot tell (or it is not
  /// so: the exact path then decides and describes).
  bool start_caged(const std::array<QPoint, 3>& q, const Pose3& pose) const;
  /// The same without the pose: the discs' slice is non-empty (max psi > 0) and an ICS region
  /// with positive margins (what exact MaxICS needs of its start).
  bool cage_holds(const std::array<QPoint, 3>& q) const;

  /// The clearance g_i of disc i from edge i's grown line with the object at pose p (as
  /// pose_gap): its sign (1 outside the line's far side, i.e. inside the cage; -1 past it) and a
  /// rigorous upper bound on -g_i; nullopt when the intervals cannot decide the sign. cos and sin
  /// of the angle are MPFI enclosures, computed once per distinct angle.
  struct PoseGap {
    int sign = 0;
    double outside_bound = 0;
  };
  std::optional<PoseGap> pose_gap(const QPoint& qi, int i, const Pose3& p) const;

 private:
  CageNumbers<Iv> numbers_;
  std::array<Iv, 3> n_dot_a_;  ///< N_i . A_i of the polygon as given (exact, then one rounding)
  mutable std::optional<Q> theta_;
  mutable Iv cos_, sin_;
  std::vector<P2T<Iv>> vertices_;
  std::array<P2T<Iv>, 3> unit_normals_;
  Iv radius_;
  std::array<int, 3> edges_{};
};

}  // namespace ics::certify::exact
