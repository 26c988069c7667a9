// Harmonic closed forms against dense sampling.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "ics/kernel/harmonic.hpp"

using namespace ics::kernel;
namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("roots of a first harmonic are its sign changes", "[harmonic]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 200; ++t) {
    const Harmonic h{U(rng), U(rng), U(rng)};
    const auto r = roots(h);
    for (double th : r) CHECK(std::abs(h(th)) < 1e-12);
    int changes = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double a = -kPi + 2 * kPi * i / n, b = -kPi + 2 * kPi * (i + 1) / n;
      if ((h(a) < 0) != (h(b) < 0)) ++changes;
    }
    CHECK(static_cast<int>(r.size()) == changes);
  }
}

TEST_CASE("roots of a second harmonic match sign changes of dense samples", "[harmonic]") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 300; ++t) {
    Harmonic2 h{U(rng), U(rng), U(rng), U(rng), U(rng)};
    const auto r = roots(h);
    for (double th : r) CHECK(std::abs(h(th)) < 1e-9);
    int changes = 0;
    const int n = 40000;
    for (int i = 0; i < n; ++i) {
      const double a = -kPi + 2 * kPi * i / n, b = -kPi + 2 * kPi * (i + 1) / n;
      if ((h(a) < 0) != (h(b) < 0)) ++changes;
    }
    // Every sign change is a reported root (near-double roots may add candidates).
    CHECK(static_cast<int>(r.size()) >= changes);
  }
}

TEST_CASE("second harmonic with a root exactly at theta = pi", "[harmonic]") {
  // (1 + cos t)(0.3 + sin t): roots at pi (double) and asin(-0.3) branches.
  const Harmonic2 h = product(Harmonic{1, 1, 0}, Harmonic{0.3, 0, 1});
  const auto r = roots(h);
  const bool has_pi = std::any_of(r.begin(), r.end(), [](double x) { return std::abs(std::abs(x) - kPi) < 1e-6; });
  CHECK(has_pi);
  const bool has_asin = std::any_of(r.begin(), r.end(), [](double x) { return std::abs(x - std::asin(-0.3)) < 1e-9; });
  CHECK(has_asin);
}

TEST_CASE("product of harmonics equals the pointwise product", "[harmonic]") {
  const Harmonic p{0.2, -1.3, 0.7}, q{-0.4, 0.5, 2.0};
  const Harmonic2 h = product(p, q);
  for (double th = -3; th < 3; th += 0.1) CHECK(h(th) == Approx(p(th) * q(th)).margin(1e-12));
}

TEST_CASE("nonnegative_arc and min_on_arc agree with sampling", "[harmonic]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 300; ++t) {
    const Harmonic h{U(rng), U(rng), U(rng)};
    const Arc arc = nonnegative_arc(h);
    for (int i = 0; i < 720; ++i) {
      const double th = -kPi + 2 * kPi * i / 720;
      if (std::abs(h(th)) > 1e-9) CHECK(arc.contains(th) == (h(th) >= 0));
    }
    if (arc.kind != Arc::Kind::Proper) continue;
    const Harmonic g{U(rng), U(rng), U(rng)};
    double arg = 0;
    const double m = min_on_arc(g, arc, &arg);
    double sampled = INFINITY;
    for (int i = 0; i <= 20000; ++i) sampled = std::min(sampled, g(arc.lo() + (arc.hi() - arc.lo()) * i / 20000.0));
    CHECK(m == Approx(sampled).margin(1e-7));
    CHECK(m <= sampled + 1e-15);
    CHECK(g(arg) == Approx(m).margin(1e-12));
  }
}

TEST_CASE("extremum_zero_deltas: where the minimum over theta of a + delta b vanishes", "[harmonic]") {
  const LinearHarmonic h{{1.0, 0.2, 0.1}, {-0.5, 0.3, 0.4}};
  const auto ds = extremum_zero_deltas(h);
  REQUIRE(!ds.empty());
  for (double d : ds) {
    const Harmonic g = h.at(d);
    CHECK(std::min(std::abs(g.min_value()), std::abs(g.max_value())) < 1e-12);
  }
}
