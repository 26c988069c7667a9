// Rigorous MPFI intervals at rising precision, for what involves cos and sin of a pose angle.
#pragma once

#include <mpfi.h>

#include <memory>

#include "cage_frame.hpp"

namespace ics::certify::exact {

/// An MPFI interval at the thread's current precision (shared, immutable once built).
class Mpfi {
 public:
  static mpfr_prec_t& precision() {
    static thread_local mpfr_prec_t p = 64;
    return p;
  }
  Mpfi() : v_(std::make_shared<Holder>()) {}
  explicit Mpfi(const Q& q) : Mpfi() { mpfi_set_q(v_->v, q.get_mp()); }
  explicit Mpfi(int i) : Mpfi() { mpfi_set_si(v_->v, i); }
  explicit Mpfi(double d) : Mpfi() { mpfi_set_d(v_->v, d); }
  friend Mpfi operator-(const Mpfi& a) { Mpfi r; mpfi_neg(r.v_->v, a.v_->v); return r; }
  friend Mpfi operator+(const Mpfi& a, const Mpfi& b) { Mpfi r; mpfi_add(r.v_->v, a.v_->v, b.v_->v); return r; }
  friend Mpfi operator-(const Mpfi& a, const Mpfi& b) { Mpfi r; mpfi_sub(r.v_->v, a.v_->v, b.v_->v); return r; }
  friend Mpfi operator*(const Mpfi& a, const Mpfi& b) { Mpfi r; mpfi_mul(r.v_->v, a.v_->v, b.v_->v); return r; }
  friend Mpfi operator/(const Mpfi& a, const Mpfi& b) { Mpfi r; mpfi_div(r.v_->v, a.v_->v, b.v_->v); return r; }
  static Mpfi sqrt(const Mpfi& a) { Mpfi r; mpfi_sqrt(r.v_->v, a.v_->v); return r; }
  static Mpfi cos(const Mpfi& a) { Mpfi r; mpfi_cos(r.v_->v, a.v_->v); return r; }
  static Mpfi sin(const Mpfi& a) { Mpfi r; mpfi_sin(r.v_->v, a.v_->v); return r; }
  /// The smallest interval holding both.
  static Mpfi hull(const Mpfi& a, const Mpfi& b) { Mpfi r; mpfi_union(r.v_->v, a.v_->v, b.v_->v); return r; }
  static Mpfi min(const Mpfi& a, const Mpfi& b) {
    Mpfi r;  // [min of lower ends, min of upper ends]
    mpfr_t lo, hi, x;
    mpfr_inits2(precision(), lo, hi, x, (mpfr_ptr)0);
    mpfi_get_left(lo, a.v_->v), mpfi_get_left(x, b.v_->v), mpfr_min(lo, lo, x, MPFR_RNDD);
    mpfi_get_right(hi, a.v_->v), mpfi_get_right(x, b.v_->v), mpfr_min(hi, hi, x, MPFR_RNDU);
    mpfi_interv_fr(r.v_->v, lo, hi);
    mpfr_clears(lo, hi, x, (mpfr_ptr)0);
    return r;
  }
  int sign() const {  // 0: undecided at this precision
    if (mpfi_is_strictly_pos(v_->v)) return 1;
    if (mpfi_is_strictly_neg(v_->v)) return -1;
    return 0;
  }
  double lower() const { mpfr_t x; mpfr_init2(x, 64); mpfi_get_left(x, v_->v); double d = mpfr_get_d(x, MPFR_RNDD); mpfr_clear(x); return d; }
  double upper() const { mpfr_t x; mpfr_init2(x, 64); mpfi_get_right(x, v_->v); double d = mpfr_get_d(x, MPFR_RNDU); mpfr_clear(x); return d; }
  double mid() const { return 0.5 * (lower() + upper()); }
  /// The ends as exact rationals (an MPFR number at the interval's precision is a binary rational).
  Q lower_q() const { return end_q(true); }
  Q upper_q() const { return end_q(false); }

 private:
  Q end_q(bool left) const {
    mpfr_t x;
    mpfr_init2(x, mpfi_get_prec(v_->v));
    if (left) mpfi_get_left(x, v_->v);
    else mpfi_get_right(x, v_->v);
    mpq_t q;
    mpq_init(q);
    mpfr_get_q(q, x);
    Q r(q);
    mpq_clear(q);
    mpfr_clear(x);
    return r;
  }
  struct Holder {
    mpfi_t v;
    Holder() { mpfi_init2(v, precision()); }
    ~Holder() { mpfi_clear(v); }
  };
  std::shared_ptr<Holder> v_;
};

/// MPFI as a number type of the cage algebra (family_mpfi.cpp): high-precision signs for
/// refining a root that the interval filter isolated. Like Interval_nt, a sign containing zero
/// is not decided (Undecided).
template <>
struct NumberTraits<Mpfi> {
  static int sign(const Mpfi& x) {
    const int s = x.sign();
    if (s == 0) throw Undecided{};
    return s;
  }
  static Mpfi sqrt(const Mpfi& x) { return Mpfi::sqrt(x); }
  static double to_double(const Mpfi& x) { return x.mid(); }
};

/// Runs `f` at rising precision until it returns a decided sign (or 16384 bits: 0).
template <class F>
int decide(F f) {
  for (mpfr_prec_t p = 64; p <= (1 << 14); p *= 2) {
    Mpfi::precision() = p;
    const int s = f();
    if (s != 0) {
      Mpfi::precision() = 64;
      return s;
    }
  }
  Mpfi::precision() = 64;
  return 0;
}

struct Pose3 {
  Q x, y, theta;
};

/// The pose of a scene's object_pose text, exactly.
Pose3 pose_of(const std::array<io::Number, 3>& p);

/// g_i at the pose: clearance of disc i from edge i's grown line (a length; >= 0 is outside).
Mpfi pose_gap(const Frame& f, const QPoint& qi, int i, const Pose3& p);
/// Sign of g_i at the pose, decided exactly (theta = 0) or by intervals; 2 when the intervals
/// cannot decide at 16384 bits (never taken as inside). *approx: its approximate value.
int pose_gap_sign(const Frame& f, const QPoint& qi, int i, const Pose3& p, double* approx);

}  // namespace ics::certify::exact
