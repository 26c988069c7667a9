// Real roots of univariate polynomials of low degree (double precision).
#pragma once

#include <vector>

namespace ics::kernel {

/// Real roots of sum_i coeffs[i] x^i, sorted ascending. Trailing zero coefficients lower the
/// degree; a polynomial that is identically zero has no roots reported. Roots are isolated
/// between the real roots of the derivative and refined by safeguarded Newton iteration.
std::vector<double> real_roots(std::vector<double> coeffs);

/// Allocation-free form for degree <= 7 (n <= 8): coeffs[0..n), roots written to out (at most n - 1),
/// returns how many.
int real_roots(const double* coeffs, int n, double* out);

/// Evaluates sum_i coeffs[i] x^i by Horner's rule.
double evaluate(const std::vector<double>& coeffs, double x);

}  // namespace ics::kernel
