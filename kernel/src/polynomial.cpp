// Real roots of low-degree polynomials by derivative isolation and safeguarded Newton.
#include "ics/kernel/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ics::kernel {
namespace {

/// Leading coefficients smaller than this fraction of the largest one are dropped: they
/// would put roots beyond 1e14 times the others' scale (callers shift variables to avoid that).
constexpr double kNegligibleLeading = 1e-14;
/// A critical point whose value is this small relative to the coefficients is reported as
/// a (double) root: extra candidates are harmless to callers, missed tangencies are not.
constexpr double kDoubleRootTolerance = 1e-12;

double horner(const double* c, int n, double x) {
  double r = 0.0;
  for (int i = n; i-- > 0;) r = r * x + c[i];
  return r;
}

/// Safeguarded Newton on a sign-changing bracket (rtsafe): a Newton step when it stays inside
/// the bracket and at least halves the previous step, a bisection otherwise.
double refine(const double* c, int n, const double* dc, double lo, double hi, double flo, double fhi) {
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  if (flo > 0) std::swap(lo, hi);  // orient so that f(lo) < 0 < f(hi)
  double x = 0.5 * (lo + hi), dxold = std::abs(hi - lo), dx = dxold;
  double f = horner(c, n, x), df = horner(dc, n - 1, x);
  for (int it = 0; it < 100; ++it) {
    if ((((x - hi) * df - f) * ((x - lo) * df - f) > 0.0) || (std::abs(2.0 * f) > std::abs(dxold * df))) {
      dxold = dx;
      dx = 0.5 * (hi - lo);
      x = lo + dx;
      if (lo == x) return x;
    } else {
      dxold = dx;
      dx = f / df;
      const double t = x;
      x -= dx;
      if (t == x) return x;
    }
    if (std::abs(dx) <= 2 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x))) return x;
    f = horner(c, n, x);
    df = horner(dc, n - 1, x);
    if (f == 0.0) return x;
    if (f < 0.0) lo = x;
    else hi = x;
  }
  return x;
}

/// Real roots of c[0] + c[1] x + c[2] x^2 + c[3] x^3 (c[3] != 0) in closed form (trigonometric
/// or Cardano), each polished by two Newton steps.
int cubic_roots(const double* c, double* out, double scale) {
  const double a = c[2] / c[3], b = c[1] / c[3], d = c[0] / c[3];
  // x = t - a/3: t^3 + p t + q = 0
  const double p = b - a * a / 3, q = 2 * a * a * a / 27 - a * b / 3 + d;
  const double shift = -a / 3;
  int m = 0;
  const double disc = q * q / 4 + p * p * p / 27;
  if (p == 0.0 && q == 0.0) {
    out[m++] = shift;
  } else if (disc > 0) {
    const double sq = std::sqrt(disc);
    out[m++] = std::cbrt(-q / 2 + sq) + std::cbrt(-q / 2 - sq) + shift;
  } else {
    const double r = std::sqrt(-p / 3);
    const double arg = std::clamp(3 * q / (2 * p * r), -1.0, 1.0);
    const double phi = std::acos(arg) / 3;
    for (int k = 0; k < 3; ++k) out[m++] = 2 * r * std::cos(phi - 2 * 3.14159265358979323846 * k / 3) + shift;
  }
  const double dc[3] = {c[1], 2 * c[2], 3 * c[3]};
  for (int i = 0; i < m; ++i)
    for (int it = 0; it < 2; ++it) {
      const double f = horner(c, 4, out[i]), df = horner(dc, 3, out[i]);
      if (df == 0.0 || f == 0.0) break;
      out[i] -= f / df;
    }
  (void)scale;
  std::sort(out, out + m);
  return m;
}

}  // namespace

double evaluate(const std::vector<double>& coeffs, double x) {
  double r = 0.0;
  for (size_t i = coeffs.size(); i-- > 0;) r = r * x + coeffs[i];
  return r;
}

int real_roots(const double* coeffs, int n, double* out) {
  double c[8];
  double scale = 0.0;
  for (int i = 0; i < n; ++i) c[i] = coeffs[i], scale = std::max(scale, std::abs(coeffs[i]));
  if (scale == 0.0) return 0;
  while (n > 0 && std::abs(c[n - 1]) <= kNegligibleLeading * scale) --n;
  if (n <= 1) return 0;
  if (n == 2) {
    out[0] = -c[0] / c[1];
    return 1;
  }
  if (n == 3) {
    const double a = c[2], b = c[1], cc = c[0];
    const double disc = b * b - 4 * a * cc;
    if (disc < 0) {
      // A near-double root still counts as a candidate.
      const double x = -b / (2 * a);
      if (std::abs(horner(c, n, x)) <= kDoubleRootTolerance * scale) {
        out[0] = x;
        return 1;
      }
      return 0;
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    int m = 0;
    out[m++] = q / a;
    if (q != 0.0) out[m++] = cc / q;
    if (m == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
    return m;
  }
  if (n == 4) return cubic_roots(c, out, scale);
  double dc[8];
  for (int i = 1; i < n; ++i) dc[i - 1] = c[i] * i;
  double crit[8];
  const int ncrit = real_roots(dc, n - 1, crit);
  double bound = 0.0;
  for (int i = 0; i + 1 < n; ++i) bound = std::max(bound, std::abs(c[i] / c[n - 1]));
  bound += 1.0;
  double pts[10];
  int np = 0;
  pts[np++] = -bound;
  for (int i = 0; i < ncrit; ++i)
    if (crit[i] > -bound && crit[i] < bound) pts[np++] = crit[i];
  pts[np++] = bound;
  int m = 0;
  double fv[10];
  bool change[10] = {false};
  for (int i = 0; i < np; ++i) fv[i] = horner(c, n, pts[i]);
  for (int i = 0; i + 1 < np; ++i) {
    const double fl = fv[i], fr = fv[i + 1];
    change[i] = (fl < 0 && fr > 0) || (fl > 0 && fr < 0);
    if (change[i]) out[m++] = refine(c, n, dc, pts[i], pts[i + 1], fl, fr);
  }
  // A critical point where the value nearly vanishes is a (near-)double root, unless a sign
  // change next to it already accounts for it: then at most deg(c) roots are reported
  // (regression: a quartic reported five roots and overran its caller's array).
  for (int i = 1; i + 1 < np; ++i) {
    if (change[i - 1] || change[i]) continue;
    const double x = pts[i];
    double xp = 1.0;  // max(1, |x|)^(n-1) without pow
    for (int d = 1; d < n; ++d) xp *= std::max(1.0, std::abs(x));
    if (std::abs(fv[i]) <= kDoubleRootTolerance * scale * xp && m < n - 1) out[m++] = x;
  }
  std::sort(out, out + m);
  return m;
}

std::vector<double> real_roots(std::vector<double> c) {
  if (c.size() > 8) throw std::invalid_argument("real_roots: degree above 7 is not supported");
  double out[8];
  const int m = real_roots(c.data(), static_cast<int>(c.size()), out);
  return std::vector<double>(out, out + m);
}

}  // namespace ics::kernel
