// The arrangement cross-check: the contact segments E_i(theta) as CGAL segments and the
// crossings of their lines, against the harmonics' answer at the same orientation.
#include "cross_check.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel_with_sqrt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <cmath>
#include <stdexcept>

namespace ics::certify::exact {
namespace {
/// For each ordered pair (i, j): whether the crossing of the lines of E_i and E_j lies on E_i's
/// side of its end 0 and of its end 1, decided with kernel K's predicates (exact, or intervals
/// that throw when uncertain).
template <class K>
std::array<bool, 12> crossings_on_segments(const std::array<typename K::Segment_2, 3>& seg) {
  using FT = typename K::FT;
  std::array<bool, 12> ok{};
  int k = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const auto x = CGAL::intersection(seg[i].supporting_line(), seg[j].supporting_line());
      const typename K::Point_2* p = x ? boost::get<typename K::Point_2>(&*x) : nullptr;
      // The crossing lies on E_i, or past its end 0 (the edge's first vertex) or end 1.
      bool end0 = true, end1 = true;
      if (p) {
        const typename K::Vector_2 dir = seg[i].target() - seg[i].source();
        end0 = CGAL::compare(CGAL::scalar_product(*p - seg[i].source(), dir), FT(0)) != CGAL::SMALLER;
        end1 = CGAL::compare(CGAL::scalar_product(seg[i].target() - *p, dir), FT(0)) != CGAL::SMALLER;
      }
      ok[k++] = end0;
      ok[k++] = end1;
    }
  return ok;
}
}  // namespace

std::array<bool, 12> enclosure_by_segments(const Frame& f, const std::array<P2, 3>& q, const Q& t) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel_with_sqrt;
  using FT = K::FT;
  const Q one(1);
  const FT c(Ex((one - t * t) / (one + t * t))), sn(Ex(Q(2) * t / (one + t * t)));
  const size_t n = f.polygon.size();
  auto R = [&](const FT& x, const FT& y) { return K::Vector_2(c * x - sn * y, sn * x + c * y); };
  std::array<K::Segment_2, 3> seg;
  for (int i = 0; i < 3; ++i) {
    // Disc centre (object frame) at the edge's two ends: V - r n_hat; world translation Q - R p.
    const P2& A = f.polygon[f.edges[i]];
    const P2& B = f.polygon[(f.edges[i] + 1) % n];
    const FT nx(f.N[i].x / f.len[i]), ny(f.N[i].y / f.len[i]), r(f.r);
    const K::Point_2 Qi(FT(q[i].x), FT(q[i].y));
    const K::Point_2 ea = Qi - R(FT(A.x) - r * nx, FT(A.y) - r * ny);
    const K::Point_2 eb = Qi - R(FT(B.x) - r * nx, FT(B.y) - r * ny);
    seg[i] = K::Segment_2(ea, eb);
  }
  return crossings_on_segments<K>(seg);
}

/// Cross-checks the polynomial decision against the exact arrangement of the contact segments
/// at a rational orientation near the arc's centre; throws on disagreement (a bug).
bool cross_check(const Frame& f, const Family& fam, const std::array<QPoint, 3>& q0, int k, const QPoint& step,
                 const Q& s, const Evaluation& e) {
  if (e.arc == Evaluation::Empty) return false;
  const Q t = rational_of_double(std::tan(0.5 * e.arc_centre));
  const Q one(1);
  const Ex c = Ex((one - t * t) / (one + t * t)), sn = Ex(Q(2) * t / (one + t * t));
  const H ps{fam.psi.a.c0 + Ex(s) * fam.psi.b.c0, fam.psi.a.cc + Ex(s) * fam.psi.b.cc, fam.psi.a.cs + Ex(s) * fam.psi.b.cs};
  if ((ps.c0 + ps.cc * c + ps.cs * sn).sign() < 0) return false;  // that orientation is off the arc
  std::array<P2, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = expr(q0[i]);
  if (k >= 0) q[k] = {Ex(q0[k][0]) + Ex(s) * Ex(step[0]), Ex(q0[k][1]) + Ex(s) * Ex(step[1])};
  const auto by_segments = enclosure_by_segments(f, q, t);
  const auto by_harmonics = enclosure_by_harmonics<Ex>(fam, Ex(s), c, sn);
  if (by_segments != by_harmonics)
    throw std::logic_error("internal: the arrangement test and the polynomial test disagree");
  return true;
}

std::optional<bool> cross_check_interval(const std::vector<P2T<Iv>>& vertices, const std::array<int, 3>& edges,
                                         const std::array<P2T<Iv>, 3>& unit_normals, const Iv& r,
                                         const FamilyT<Iv>& fam, const std::array<P2T<Iv>, 3>& q, const Iv& s,
                                         double arc_centre) {
  using K = CGAL::Simple_cartesian<Iv>;
  if (!std::isfinite(arc_centre)) return std::nullopt;
  try {
    const Iv t(std::tan(0.5 * arc_centre)), one(1);
    const Iv c = (one - t * t) / (one + t * t), sn = Iv(2) * t / (one + t * t);
    const HT<Iv> ps{fam.psi.a.c0 + s * fam.psi.b.c0, fam.psi.a.cc + s * fam.psi.b.cc, fam.psi.a.cs + s * fam.psi.b.cs};
    if (sign_of(ps.c0 + ps.cc * c + ps.cs * sn) < 0) return false;  // that orientation is off the arc
    const size_t n = vertices.size();
    auto R = [&](const Iv& x, const Iv& y) { return K::Vector_2(c * x - sn * y, sn * x + c * y); };
    std::array<K::Segment_2, 3> seg;
    for (int i = 0; i < 3; ++i) {
      const P2T<Iv>& A = vertices[edges[i]];
      const P2T<Iv>& B = vertices[(edges[i] + 1) % n];
      const P2T<Iv>& u = unit_normals[i];
      const K::Point_2 Qi(q[i].x, q[i].y);
      seg[i] = K::Segment_2(Qi - R(A.x - r * u.x, A.y - r * u.y), Qi - R(B.x - r * u.x, B.y - r * u.y));
    }
    const std::array<bool, 12> by_segments = crossings_on_segments<K>(seg);
    const std::array<bool, 12> by_harmonics = enclosure_by_harmonics<Iv>(fam, s, c, sn);
    if (by_segments != by_harmonics)
      throw std::logic_error("internal: the interval arrangement test and the polynomial test disagree");
    return true;
  } catch (const Undecided&) {
    return std::nullopt;
  } catch (const CGAL::Uncertain_conversion_exception&) {
    return std::nullopt;
  }
}

}  // namespace ics::certify::exact
