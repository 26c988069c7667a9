// Real roots of univariate polynomials of low degree (double precision).
#pragma once

#include <vector>

namespace ics::kernel {

/// Real roots of sum_i coeffs[i] x^i, sorted ascending. Trailing zero coefficients lower the
/// degree; a polynomial that is identically zero has no roots reported. Roots are isolated
/// between the real roots of the derivative and refined by safeguarded Newton iteration.
std::vector<double> real_roots(std::vector<double> coeffs);

/// Evaluates sum_i coeffs[i] x^i by Horner's rule.
double evaluate(const std::vector<double>& coeffs, double x);

}  // namespace ics::kernel
