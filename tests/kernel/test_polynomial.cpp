// Real roots of polynomials against polynomials built from known roots.
#include <catch2/catch.hpp>
#include <random>

#include "ics/kernel/polynomial.hpp"

using namespace ics::kernel;

namespace {
std::vector<double> from_roots(const std::vector<double>& r, double lead) {
  std::vector<double> c = {lead};
  for (double x : r) {
    std::vector<double> n(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      n[i + 1] += c[i];
      n[i] -= x * c[i];
    }
    c = n;
  }
  return c;
}
}  // namespace

TEST_CASE("real_roots recovers the roots of random quartics with four real roots", "[polynomial]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int t = 0; t < 500; ++t) {
    std::vector<double> r = {U(rng), U(rng), U(rng), U(rng)};
    std::sort(r.begin(), r.end());
    if (r[1] - r[0] < 1e-2 || r[2] - r[1] < 1e-2 || r[3] - r[2] < 1e-2) continue;
    const auto got = real_roots(from_roots(r, U(rng) + 4));
    REQUIRE(got.size() == 4);
    for (int i = 0; i < 4; ++i) CHECK(got[i] == Approx(r[i]).margin(1e-9));
  }
}

TEST_CASE("real_roots finds two real roots of a quartic with a complex pair", "[polynomial]") {
  // (x - 1)(x + 2)(x^2 + 1)
  auto c = from_roots({1, -2}, 1.0);
  std::vector<double> q(c.size() + 2, 0.0);
  for (size_t i = 0; i < c.size(); ++i) {
    q[i] += c[i];
    q[i + 2] += c[i];
  }
  const auto got = real_roots(q);
  REQUIRE(got.size() == 2);
  CHECK(got[0] == Approx(-2));
  CHECK(got[1] == Approx(1));
}

TEST_CASE("real_roots handles degree drops and the zero polynomial", "[polynomial]") {
  CHECK(real_roots({0, 0, 0}).empty());
  CHECK(real_roots({3}).empty());
  const auto lin = real_roots({2, -4, 0, 0});
  REQUIRE(lin.size() == 1);
  CHECK(lin[0] == Approx(0.5));
}

TEST_CASE("real_roots reports a double root of a quartic", "[polynomial]") {
  const auto got = real_roots(from_roots({0.5, 0.5, -1, 2}, 1.0));
  REQUIRE(got.size() >= 3);
  CHECK(std::count_if(got.begin(), got.end(), [](double x) { return std::abs(x - 0.5) < 1e-6; }) >= 1);
}

TEST_CASE("real_roots solves cubics in closed form: one and three real roots", "[polynomial]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int t = 0; t < 300; ++t) {
    std::vector<double> r = {U(rng), U(rng), U(rng)};
    std::sort(r.begin(), r.end());
    if (r[1] - r[0] < 1e-2 || r[2] - r[1] < 1e-2) continue;
    const auto got = real_roots(from_roots(r, 1.5));
    REQUIRE(got.size() == 3);
    for (int i = 0; i < 3; ++i) CHECK(got[i] == Approx(r[i]).margin(1e-9));
  }
  // (x - 0.7)(x^2 + x + 1): one real root.
  const auto one = real_roots({-0.7, 0.3, 0.3, 1.0});
  REQUIRE(one.size() == 1);
  CHECK(one[0] == Approx(0.7));
}

TEST_CASE("regression: real_roots never reports more roots than the degree", "[polynomial]") {
  // Near-double roots next to simple ones once produced five roots for a quartic (and a stack
  // overflow in a caller with room for four), found by the sanitizer build.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 20000; ++t) {
    const double a = U(rng), e = std::pow(10.0, -16 * std::abs(U(rng)));
    std::vector<double> r = {a, a + e, U(rng), U(rng)};
    const auto c = from_roots(r, 1.0 + U(rng) * 0.5);
    CHECK(real_roots(c).size() <= 4);
    double out[8];
    CHECK(real_roots(c.data(), 5, out) <= 4);
  }
}
