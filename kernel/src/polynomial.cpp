// Real roots of low-degree polynomials by derivative isolation and safeguarded Newton.
#include "ics/kernel/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ics::kernel {
namespace {

/// Leading coefficients smaller than this fraction of the largest one are dropped: they
/// would put roots beyond 1e14 times the others' scale (callers shift variables to avoid that).
constexpr double kNegligibleLeading = 1e-14;
/// A critical point whose value is this small relative to the coefficients is reported as
/// a (double) root: extra candidates are harmless to callers, missed tangencies are not.
constexpr double kDoubleRootTolerance = 1e-12;

std::vector<double> derivative(const std::vector<double>& c) {
  std::vector<double> d;
  for (size_t i = 1; i < c.size(); ++i) d.push_back(c[i] * static_cast<double>(i));
  return d;
}

double refine(const std::vector<double>& c, const std::vector<double>& dc, double lo, double hi) {
  double flo = evaluate(c, lo);
  if (flo == 0.0) return lo;
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double fx = evaluate(c, x);
    if (fx == 0.0) return x;
    if ((fx < 0) == (flo < 0)) {
      lo = x;
      flo = fx;
    } else {
      hi = x;
    }
    const double dfx = evaluate(dc, x);
    double next = (dfx != 0.0) ? x - fx / dfx : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x)) ||
        hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) {
      return next;
    }
    x = next;
  }
  return x;
}

}  // namespace

double evaluate(const std::vector<double>& coeffs, double x) {
  double r = 0.0;
  for (size_t i = coeffs.size(); i-- > 0;) r = r * x + coeffs[i];
  return r;
}

std::vector<double> real_roots(std::vector<double> c) {
  double scale = 0.0;
  for (double v : c) scale = std::max(scale, std::abs(v));
  if (scale == 0.0) return {};
  while (!c.empty() && std::abs(c.back()) <= kNegligibleLeading * scale) c.pop_back();
  if (c.size() <= 1) return {};
  if (c.size() == 2) return {-c[0] / c[1]};
  if (c.size() == 3) {
    const double a = c[2], b = c[1], cc = c[0];
    const double disc = b * b - 4 * a * cc;
    if (disc < 0) {
      // A near-double root still counts as a candidate.
      const double x = -b / (2 * a);
      if (std::abs(evaluate(c, x)) <= kDoubleRootTolerance * scale) return {x};
      return {};
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    std::vector<double> r;
    r.push_back(q / a);
    if (q != 0.0) r.push_back(cc / q);
    std::sort(r.begin(), r.end());
    return r;
  }
  const std::vector<double> dc = derivative(c);
  const std::vector<double> crit = real_roots(dc);
  double bound = 0.0;
  for (size_t i = 0; i + 1 < c.size(); ++i) bound = std::max(bound, std::abs(c[i] / c.back()));
  bound += 1.0;
  std::vector<double> pts;
  pts.push_back(-bound);
  for (double x : crit)
    if (x > -bound && x < bound) pts.push_back(x);
  pts.push_back(bound);
  std::vector<double> out;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double fl = evaluate(c, pts[i]), fr = evaluate(c, pts[i + 1]);
    if ((fl < 0 && fr > 0) || (fl > 0 && fr < 0)) out.push_back(refine(c, dc, pts[i], pts[i + 1]));
  }
  for (double x : crit)
    if (std::abs(evaluate(c, x)) <= kDoubleRootTolerance * scale * std::max(1.0, std::pow(std::abs(x), c.size() - 1)))
      out.push_back(x);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ics::kernel
