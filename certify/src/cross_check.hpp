// The arrangement cross-check: CGAL's segment arrangement against the harmonics' decision.
#pragma once

#include <array>

#include <optional>
#include <vector>

#include "cage_frame.hpp"
#include "interval_numbers.hpp"

namespace ics::certify::exact {

/// At a rational orientation t = tan(theta/2): the contact segments E_i(theta) as CGAL segments
/// (exact kernel with square roots) and the crossings of their lines, decided with exact
/// predicates. Returns, for each of the 12 conditions, whether it holds (>= 0).
std::array<bool, 12> enclosure_by_segments(const Frame& f, const std::array<P2, 3>& q, const Q& t);

/// Cross-checks the exact decision at s against the arrangement at a rational orientation near
/// the arc's centre; throws std::logic_error on disagreement (a bug). False when the orientation
/// is off the arc (nothing checked).
bool cross_check(const Frame& f, const Family& fam, const std::array<QPoint, 3>& q0, int k, const QPoint& step,
                 const Q& s, const Evaluation& e);

/// The same cross-check in interval arithmetic (CGAL's Simple_cartesian kernel on Interval_nt,
/// microseconds), for the filter path, at the orientation tan(theta/2) = tan(arc_centre / 2)
/// (a double): nullopt when an interval cannot decide a predicate, false when that orientation is
/// off the arc, true when both tests decided and agreed; throws std::logic_error when they
/// decided differently (a bug). Call inside a CGAL::Protect_FPU_rounding scope.
std::optional<bool> cross_check_interval(const std::vector<P2T<Iv>>& vertices, const std::array<int, 3>& edges,
                                         const std::array<P2T<Iv>, 3>& unit_normals, const Iv& r,
                                         const FamilyT<Iv>& fam, const std::array<P2T<Iv>, 3>& q, const Iv& s,
                                         double arc_centre);

}  // namespace ics::certify::exact
