// First and second harmonics in an angle theta: the closed-form building blocks of every cage condition.
#pragma once

#include <vector>

namespace ics::kernel {

/// h(theta) = c0 + cc cos(theta) + cs sin(theta).
struct Harmonic {
  double c0 = 0.0;
  double cc = 0.0;
  double cs = 0.0;

  double operator()(double theta) const;
  /// Value from a precomputed (cos, sin) pair.
  double at(double cos_t, double sin_t) const { return c0 + cc * cos_t + cs * sin_t; }
  /// sqrt(cc^2 + cs^2): h oscillates between c0 - amplitude and c0 + amplitude.
  double amplitude() const;
  double max_value() const { return c0 + amplitude(); }
  double min_value() const { return c0 - amplitude(); }
  /// An orientation where h is largest (any, when the amplitude is zero).
  double argmax() const;
  /// An orientation where h is smallest.
  double argmin() const;

  Harmonic operator+(const Harmonic& o) const { return {c0 + o.c0, cc + o.cc, cs + o.cs}; }
  Harmonic operator-(const Harmonic& o) const { return {c0 - o.c0, cc - o.cc, cs - o.cs}; }
  Harmonic operator*(double s) const { return {c0 * s, cc * s, cs * s}; }
};

/// h(theta, delta) = a(theta) + delta b(theta): a cage condition while one disc moves by delta.
struct LinearHarmonic {
  Harmonic a;
  Harmonic b;

  Harmonic at(double delta) const { return a + b * delta; }
  double operator()(double theta, double delta) const;
  /// True when the condition does not depend on delta (a vertical critical curve).
  bool is_vertical() const { return b.c0 == 0.0 && b.cc == 0.0 && b.cs == 0.0; }
};

/// c0 + c1 cos(theta) + s1 sin(theta) + c2 cos(2 theta) + s2 sin(2 theta).
struct Harmonic2 {
  double c0 = 0.0, c1 = 0.0, s1 = 0.0, c2 = 0.0, s2 = 0.0;
  double operator()(double theta) const;
  double derivative(double theta) const;
};

/// The product of two first harmonics.
Harmonic2 product(const Harmonic& p, const Harmonic& q);

/// Wraps an angle to [-pi, pi).
double wrap_angle(double theta);

/// Real roots of a first harmonic, in [-pi, pi). A harmonic that vanishes identically has none.
std::vector<double> roots(const Harmonic& h);

/// Real roots of a second harmonic, in [-pi, pi), via a quartic in tan((theta - phi) / 2)
/// with the shift phi chosen away from the roots, then polished by Newton's method.
std::vector<double> roots(const Harmonic2& h);

/// The same roots as (cos theta, sin theta) pairs, without trigonometric calls (at most 2 for a
/// first harmonic, 4 for a second one; give arrays of 8). Returns how many were written.
int root_directions(const Harmonic& h, double* cos_out, double* sin_out);
int root_directions(const Harmonic2& h, double* cos_out, double* sin_out);

/// Values of delta at which min over theta of h(., delta) is zero, i.e.
/// (a.cc + delta b.cc)^2 + (a.cs + delta b.cs)^2 = (a.c0 + delta b.c0)^2 (a quadratic in delta).
/// These are where the set {h >= 0} changes between empty, an arc and the whole circle.
std::vector<double> extremum_zero_deltas(const LinearHarmonic& h);
/// Allocation-free form: writes at most 2 values, returns how many.
int extremum_zero_deltas(const LinearHarmonic& h, double* out);

/// A closed arc of orientations [centre - half_width, centre + half_width].
struct Arc {
  enum class Kind { Empty, Point, Proper, Full };
  Kind kind = Kind::Empty;
  double centre = 0.0;
  double half_width = 0.0;

  bool empty() const { return kind == Kind::Empty; }
  double lo() const { return centre - half_width; }
  double hi() const { return centre + half_width; }
  /// Whether theta (any representative) lies on the arc.
  bool contains(double theta) const;
};

/// The set {theta : h(theta) >= 0}: empty, one point, one arc or the whole circle.
Arc nonnegative_arc(const Harmonic& h);

/// Minimum of h over the arc (closed form: end points and the interior critical point).
/// Writes the minimizing orientation to *argmin when given. The arc must not be empty.
double min_on_arc(const Harmonic& h, const Arc& arc, double* argmin = nullptr);

}  // namespace ics::kernel
