// The filter's root isolation (Bernstein coefficients, Descartes' rule, de Casteljau) against
// polynomials built from known roots, and its refusals where intervals cannot decide.
// GCC 12 warns, wrongly, that moving a boost::container::small_vector reads past its inline buffer.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "../../certify/src/interval_filter.hpp"

using namespace ics::certify::exact;

namespace {
/// Interval coefficients (ascending) enclosing those of lead * prod (s - r_i) (call inside a
/// Protect_FPU_rounding scope): the polynomial whose roots are exactly the doubles r_i.
PolyT<Iv> from_roots(const std::vector<double>& roots, double lead) {
  PolyT<Iv> c{Iv(lead)};
  for (double r : roots) {
    PolyT<Iv> d(c.size() + 1, Iv(0));
    for (size_t i = 0; i < c.size(); ++i) d[i + 1] += c[i], d[i] -= Iv(r) * c[i];
    c.swap(d);
  }
  return c;
}
}  // namespace

TEST_CASE("Bernstein isolation finds each root in [0, 1] once, in disjoint sorted boxes", "[certify][filter]") {
  std::mt19937 rng(11);
  // Roots k / 1000 (doubles; those that are dyadic fractions are skipped, so that no split point
  // lands on a root), some outside [0, 1].
  std::uniform_int_distribution<int> U(-60, 1060);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::vector<double>> roots(1 + trial % 4);
    std::vector<PolyT<Iv>> polys;
    std::vector<double> all;
    for (auto& rs : roots) {
      const int degree = 1 + static_cast<int>(rng() % 4);
      for (int i = 0; i < degree; ++i) {
        const int k = U(rng);
        if (k % 125 == 0) continue;  // 0, 1/8, ..., 1: ends and split points are refused (below)
        rs.push_back(k / 1000.0);
      }
    }
    // Distinct roots across the polynomials (coincident ones cannot be separated by intervals).
    for (const auto& rs : roots) all.insert(all.end(), rs.begin(), rs.end());
    std::sort(all.begin(), all.end());
    if (std::adjacent_find(all.begin(), all.end()) != all.end()) continue;
    CGAL::Protect_FPU_rounding<true> upward;
    for (const auto& rs : roots) polys.push_back(from_roots(rs, (rng() % 2 ? 1.0 : -1.0) * (1 + rng() % 7)));
    const std::vector<RootBox> boxes = isolate_roots_bernstein(polys);
    std::vector<double> inside;
    for (double r : all)
      if (r > 0 && r < 1) inside.push_back(r);
    REQUIRE(boxes.size() == inside.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
      CHECK(boxes[i].lo < inside[i]);
      CHECK(inside[i] < boxes[i].hi);
      if (i > 0) CHECK(boxes[i - 1].hi <= boxes[i].lo);
      // The box belongs to the polynomial with that root.
      const auto& rs = roots[boxes[i].poly];
      CHECK(std::find(rs.begin(), rs.end(), inside[i]) != rs.end());
    }
    ++checked;
  }
  CHECK(checked > 200);
}

TEST_CASE("Bernstein isolation refuses what intervals cannot decide", "[certify][filter]") {
  CGAL::Protect_FPU_rounding<true> upward;
  // A root at an end of [0, 1], or on a split point (1/2, 5/16).
  CHECK_THROWS_AS(isolate_roots_bernstein({from_roots({0.0, 0.3}, 1)}), Undecided);
  CHECK_THROWS_AS(isolate_roots_bernstein({from_roots({1.0}, 1)}), Undecided);
  CHECK_THROWS_AS(isolate_roots_bernstein({from_roots({0.3, 0.5}, 1)}), Undecided);
  // A double root, and two polynomials sharing a root.
  CHECK_THROWS_AS(isolate_roots_bernstein({from_roots({0.3, 0.3}, 1)}), Undecided);
  CHECK_THROWS_AS(isolate_roots_bernstein({from_roots({0.3}, 1), from_roots({0.3, 0.75}, 2)}), Undecided);
  // Coefficients that are intervals around zero.
  CHECK_THROWS_AS(isolate_roots_bernstein({PolyT<Iv>{Iv(-1e-300, 1e-300), Iv(1)}}), Undecided);
  // No root at all: no box.
  CHECK(isolate_roots_bernstein({from_roots({-0.5, 1.5}, 1)}).empty());
}
