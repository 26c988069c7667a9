// Exact numbers: decimal text to rationals and back, and Sturm root isolation over CORE::Expr.
#include "exact_algebra.hpp"

#include <algorithm>
#include <cstdio>

#include "ics/io/number.hpp"

namespace ics::certify::exact {
namespace {

Q pow10(int e) {
  mpz_t z;
  mpz_init(z);
  mpz_ui_pow_ui(z, 10, static_cast<unsigned long>(std::abs(e)));
  const Q r{CORE::BigInt(z)};
  mpz_clear(z);
  return e >= 0 ? r : Q(1) / r;
}

Q decimal_rational(const std::string& s) {
  const io::DecimalParts d = io::decimal_parts(s);
  const Q v = Q{CORE::BigInt(d.digits.c_str())} * pow10(static_cast<int>(d.exponent));
  return d.negative ? -v : v;
}

// --- polynomials in s -------------------------------------------------------------------------
void trim(Poly& p) {
  while (!p.empty() && p.back() == Ex(0)) p.pop_back();
}
Ex peval(const Poly& p, const Ex& x) {
  Ex r(0);
  for (size_t i = p.size(); i-- > 0;) r = r * x + p[i];
  return r;
}
Poly derivative(const Poly& p) {
  Poly d;
  for (size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * Ex(static_cast<int>(i)));
  return d;
}
/// Remainder of a by b (b trimmed, non-empty). Dividing by the exact leading coefficient keeps
/// the expressions small; a division-free (lc^2-scaled) variant was 15 times slower on exact
/// MaxICS because every later Sturm polynomial carries the products.
Poly prem(Poly a, const Poly& b) {
  trim(a);
  const int db = static_cast<int>(b.size()) - 1;
  // CORE's floating-point filter warns into a file (Core_Diagnostics, in the working directory)
  // when it divides by a number whose filtered double is 0.0 (an underflow or a cancellation of a
  // number that is not zero). Such steps are done division-free instead: a is scaled by lc(b)^2,
  // which is positive, so the remainder keeps its sign (Sturm sequences need that).
  const Ex& lc = b.back();
  const bool no_division = lc.getRep().ffVal.getValue() == 0.0;
  while (static_cast<int>(a.size()) - 1 >= db && !a.empty()) {
    const int da = static_cast<int>(a.size()) - 1;
    Ex f;
    if (no_division) {
      f = a.back() * lc;
      const Ex lc2 = lc * lc;
      for (auto& c : a) c = c * lc2;
    } else {
      f = a.back() / lc;
    }
    // The leading term cancels by construction: drop it instead of proving it zero (an exact
    // zero test of an expression is CORE's most expensive operation).
    for (int i = 0; i < db; ++i) a[da - db + i] = a[da - db + i] - f * b[i];
    a.pop_back();
    trim(a);
  }
  return a;
}
Poly pgcd(Poly a, Poly b) {
  trim(a);
  trim(b);
  while (!b.empty()) {
    Poly r = prem(a, b);
    a = b;
    b = r;
  }
  return a;
}

/// Sturm sequence of p (trimmed, degree >= 1).
std::vector<Poly> sturm(const Poly& p) {
  std::vector<Poly> seq{p, derivative(p)};
  trim(seq[1]);
  while (!seq.back().empty() && seq.back().size() > 1) {
    Poly r = prem(seq[seq.size() - 2], seq.back());
    if (r.empty()) break;
    for (auto& c : r) c = -c;
    seq.push_back(r);
  }
  return seq;
}
int sign_changes(const std::vector<Poly>& seq, const Ex& x) {
  int changes = 0, last = 0;
  for (const auto& p : seq) {
    const int sg = peval(p, x).sign();
    if (sg == 0) continue;
    if (last != 0 && sg != last) ++changes;
    last = sg;
  }
  return changes;
}

/// Divides p by (s - x) when p(x) == 0 (synthetic division).
Poly deflate(const Poly& p, const Ex& x) {
  const int n = static_cast<int>(p.size()) - 1;
  Poly q(n, Ex(0));
  Ex carry(0);
  for (int i = n; i >= 1; --i) {
    carry = p[i] + carry * x;
    q[i - 1] = carry;
  }
  return q;
}

struct Prepared {
  Poly poly;
  std::vector<Poly> seq;
};
Prepared prepare(Poly p, const Q& a, const Q& b, std::vector<Q>* rational_roots) {
  trim(p);
  for (const Q& x : {a, b})
    while (degree(p) >= 1 && peval(p, Ex(x)) == Ex(0)) {
      p = deflate(p, Ex(x));
      trim(p);
      if (rational_roots) rational_roots->push_back(x);
    }
  Prepared pr;
  pr.poly = p;
  if (degree(p) >= 1) pr.seq = sturm(p);
  return pr;
}
int count(const Prepared& p, const Q& a, const Q& b) {
  if (p.seq.empty()) return 0;
  return sign_changes(p.seq, Ex(a)) - sign_changes(p.seq, Ex(b));
}
/// Splits (a, b) into intervals with one root each (roots strictly inside, or exact rationals).
void split(const Prepared& p, const Q& a, const Q& b, int n, int cand, std::vector<Root>& out) {
  if (n <= 0) return;
  if (n == 1) {
    out.push_back({a, b, cand});
    return;
  }
  Q mid = (a + b) / Q(2);
  if (peval(p.poly, Ex(mid)) == Ex(0)) {
    out.push_back({mid, mid, cand});
    // Move off the root a little to split the rest.
    const Q off = (b - a) / Q(1024);
    split(p, a, mid - off, count(p, a, mid - off), cand, out);
    split(p, mid + off, b, count(p, mid + off, b), cand, out);
    return;
  }
  const int nl = count(p, a, mid);
  split(p, a, mid, nl, cand, out);
  split(p, mid, b, n - nl, cand, out);
}
void bisect_root(const Prepared& p, Root& r) {
  if (r.lo == r.hi) return;
  const Q mid = (r.lo + r.hi) / Q(2);
  const int sm = peval(p.poly, Ex(mid)).sign();
  if (sm == 0) {
    r.lo = r.hi = mid;
    return;
  }
  // A sign change across the interval: one evaluation decides the half (the root is simple).
  const int slo = peval(p.poly, Ex(r.lo)).sign(), shi = peval(p.poly, Ex(r.hi)).sign();
  if (slo != 0 && shi != 0 && slo != shi) {
    (sm == slo ? r.lo : r.hi) = mid;
    return;
  }
  if (count(p, r.lo, mid) == 1) r.hi = mid;
  else r.lo = mid;
}

}  // namespace

Q rational(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return decimal_rational(text);
  return decimal_rational(text.substr(0, slash)) / decimal_rational(text.substr(slash + 1));
}

namespace {
enum class Rounding { TowardZero, Nearest, Down, Up };
std::string decimal_text(const Q& q0, int digits, Rounding mode) {
  Q q = q0;
  std::string sign;
  if (q < Q(0)) sign = "-", q = -q;
  if (q == Q(0)) return "0";
  // Find e with 10^(e-1) <= q < 10^e.
  int e = 0;
  while (q >= pow10(e)) ++e;
  while (q < pow10(e - 1)) --e;
  const Q scaled = q * pow10(digits - e);
  CORE::BigInt n = scaled.BigIntValue();  // truncation
  // The magnitude rounds away from zero: nearest (half to even), or up for an upper bound of a
  // positive number or a lower bound of a negative one.
  const Q frac = scaled - Q(n);
  const bool away = mode == Rounding::Nearest ? (frac > Q(1, 2) || (frac == Q(1, 2) && n % CORE::BigInt(2) != 0))
                    : mode == Rounding::Up    ? (sign.empty() && frac > Q(0))
                    : mode == Rounding::Down  ? (!sign.empty() && frac > Q(0))
                                              : false;
  if (away) n = n + CORE::BigInt(1);
  if (Q(n) == pow10(digits)) n = n / CORE::BigInt(10), ++e;
  std::string d = n.get_str();
  while (static_cast<int>(d.size()) < digits) d = "0" + d;
  std::string out;
  if (e <= 0) {
    out = "0." + std::string(-e, '0') + d;
  } else if (e >= digits) {
    out = d + std::string(e - digits, '0');
  } else {
    out = d.substr(0, e) + "." + d.substr(e);
  }
  return sign + out;
}
}  // namespace

std::string decimal(const Q& q, int digits) { return decimal_text(q, digits, Rounding::TowardZero); }
std::string rounded_decimal(const Q& q, int digits) { return decimal_text(q, digits, Rounding::Nearest); }
std::string decimal_down(const Q& q, int digits) { return decimal_text(q, digits, Rounding::Down); }
std::string decimal_up(const Q& q, int digits) { return decimal_text(q, digits, Rounding::Up); }

Q rational_of_double(double d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  std::string s(buf);
  if (s.find_first_of("ni") != std::string::npos) return Q(0);
  return rational(s);
}

int degree(const Poly& p) {
  for (int i = static_cast<int>(p.size()) - 1; i >= 0; --i)
    if (p[i] != Ex(0)) return i;
  return -1;
}

std::vector<Root> isolate_roots(const std::vector<Candidate>& cands, const Q& a, const Q& b,
                                std::vector<std::pair<int, int>>* proven_equal) {
  std::vector<Prepared> prep;
  std::vector<Root> roots;
  for (size_t i = 0; i < cands.size(); ++i) {
    std::vector<Q> at_ends;
    prep.push_back(prepare(cands[i].poly, a, b, &at_ends));
    split(prep.back(), a, b, count(prep.back(), a, b), static_cast<int>(i), roots);
  }
  // Make the intervals of different roots disjoint, or prove two roots equal (common root of
  // the gcd inside both intervals).
  for (int round = 0; round < 400; ++round) {
    std::sort(roots.begin(), roots.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
    bool changed = false;
    for (size_t i = 0; i + 1 < roots.size(); ++i) {
      Root& x = roots[i];
      Root& y = roots[i + 1];
      if (x.hi < y.lo || (x.lo == x.hi && y.lo == y.hi && x.lo == y.lo)) continue;
      if (!(x.hi >= y.lo)) continue;
      if (round > 60) {
        const Poly g = pgcd(prep[x.candidate].poly, prep[y.candidate].poly);
        if (degree(g) >= 1) {
          const Q lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
          Prepared pg = prepare(g, lo, hi, nullptr);
          if (lo < hi && count(pg, lo, hi) >= 1) {
            y.lo = x.lo = lo;
            y.hi = x.hi = hi;  // the same root: keep both, identical intervals
            if (proven_equal) proven_equal->push_back({x.candidate, y.candidate});
            continue;
          }
        }
      }
      bisect_root(prep[x.candidate], x);
      bisect_root(prep[y.candidate], y);
      changed = true;
    }
    if (!changed) break;
  }
  // Keep every interval strictly inside (a, b), so that the cells before the first root and
  // after the last one have sample points (regression: a single root isolated as all of (a, b)
  // left the motion without any sample between its ends).
  for (Root& r : roots)
    while (r.lo != r.hi && (r.lo <= a || r.hi >= b)) bisect_root(prep[r.candidate], r);
  std::sort(roots.begin(), roots.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
  return roots;
}

bool is_multiple_root(const Candidate& c, const Root& r) {
  Poly p = c.poly;
  trim(p);
  if (degree(p) < 2) return false;
  const Poly g = pgcd(p, derivative(p));
  if (degree(g) < 1) return false;
  if (r.lo == r.hi) return peval(g, Ex(r.lo)) == Ex(0);
  Prepared pg = prepare(g, r.lo, r.hi, nullptr);
  return count(pg, r.lo, r.hi) >= 1;
}

void refine(const Candidate& c, Root& r, const Q& rel) {
  Prepared p = prepare(c.poly, r.lo, r.hi, nullptr);
  if (degree(p.poly) < 1) return;
  int slo = peval(p.poly, Ex(r.lo)).sign();
  const int shi = peval(p.poly, Ex(r.hi)).sign();
  for (int it = 0; it < 4000 && r.lo != r.hi && (r.hi - r.lo) > rel * abs(r.lo); ++it) {
    if (slo != 0 && shi != 0 && slo != shi) {
      const Q mid = (r.lo + r.hi) / Q(2);
      const int sm = peval(p.poly, Ex(mid)).sign();
      if (sm == 0) r.lo = r.hi = mid;
      else if (sm == slo) r.lo = mid;
      else r.hi = mid;
    } else {
      bisect_root(p, r);
      slo = peval(p.poly, Ex(r.lo)).sign();
    }
  }
}

}  // namespace ics::certify::exact
