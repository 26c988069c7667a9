// Exact rationals from a scene's number text, in GMP: the tests' own arithmetic, not the certifier's.
#pragma once

#include <gmpxx.h>

#include <string>

namespace ics::oracle {

/// An exact rational from a scene's text ("a/b", "-1.25", "3e-4").
inline mpq_class gmp_rational(const std::string& text) {
  if (text.find('/') != std::string::npos) {
    mpq_class q(text);
    q.canonicalize();
    return q;
  }
  std::string mant = text;
  long exp10 = 0;
  if (const size_t e = text.find_first_of("eE"); e != std::string::npos) {
    mant = text.substr(0, e);
    exp10 = std::stol(text.substr(e + 1));
  }
  const bool neg = !mant.empty() && mant[0] == '-';
  if (neg || (!mant.empty() && mant[0] == '+')) mant = mant.substr(1);
  if (const size_t dot = mant.find('.'); dot != std::string::npos) {
    exp10 -= static_cast<long>(mant.size() - dot - 1);
    mant.erase(dot, 1);
  }
  mpz_class num(mant, 10), pow;  // base 10: a leading 0 is not octal
  mpz_ui_pow_ui(pow.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  mpq_class q = exp10 < 0 ? mpq_class(num, pow) : mpq_class(num * pow);
  q.canonicalize();
  return neg ? mpq_class(-q) : q;
}

}  // namespace ics::oracle
