// Decimal text of 128-bit integers, for tests that write exact fractions into scene and plan text.
#pragma once

#include <string>

namespace ics::oracle {

/// The decimal digits of v, with a minus sign when negative.
inline std::string int128_text(__int128 v) {
  if (v == 0) return "0";
  const bool negative = v < 0;
  // Digits of |v| from the last, as non-negative remainders (v may be the most negative value).
  std::string s;
  while (v != 0) {
    const int digit = static_cast<int>(v % 10);
    s.insert(s.begin(), static_cast<char>('0' + (digit < 0 ? -digit : digit)));
    v /= 10;
  }
  return negative ? "-" + s : s;
}

}  // namespace ics::oracle
