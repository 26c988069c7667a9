// Closed forms for first and second harmonics: roots, arcs where they are non-negative, minima.
#include "ics/kernel/harmonic.hpp"

#include <algorithm>
#include <cmath>

#include "ics/kernel/polynomial.hpp"

namespace ics::kernel {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

double Harmonic::operator()(double theta) const { return c0 + cc * std::cos(theta) + cs * std::sin(theta); }
// Coefficients are lengths of ordinary scale: sqrt is as accurate as hypot here and cheaper.
double Harmonic::amplitude() const { return std::sqrt(cc * cc + cs * cs); }

double LinearHarmonic::operator()(double theta, double delta) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return a.at(c, s) + delta * b.at(c, s);
}
double Harmonic::argmax() const { return std::atan2(cs, cc); }
double Harmonic::argmin() const { return wrap_angle(std::atan2(cs, cc) + kPi); }

double Harmonic2::operator()(double t) const {
  return c0 + c1 * std::cos(t) + s1 * std::sin(t) + c2 * std::cos(2 * t) + s2 * std::sin(2 * t);
}
double Harmonic2::derivative(double t) const {
  return -c1 * std::sin(t) + s1 * std::cos(t) - 2 * c2 * std::sin(2 * t) + 2 * s2 * std::cos(2 * t);
}

Harmonic2 product(const Harmonic& p, const Harmonic& q) {
  Harmonic2 r;
  r.c0 = p.c0 * q.c0 + 0.5 * (p.cc * q.cc + p.cs * q.cs);
  r.c1 = p.c0 * q.cc + p.cc * q.c0;
  r.s1 = p.c0 * q.cs + p.cs * q.c0;
  r.c2 = 0.5 * (p.cc * q.cc - p.cs * q.cs);
  r.s2 = 0.5 * (p.cc * q.cs + p.cs * q.cc);
  return r;
}

double wrap_angle(double theta) {
  if (theta >= -kPi && theta < kPi) return theta;
  double r = std::fmod(theta + kPi, 2 * kPi);
  if (r < 0) r += 2 * kPi;
  return r - kPi;
}

std::vector<double> roots(const Harmonic& h) {
  double co[2], so[2];
  const int m = root_directions(h, co, so);
  std::vector<double> out;
  for (int i = 0; i < m; ++i) out.push_back(wrap_angle(std::atan2(so[i], co[i])));
  return out;
}

std::vector<double> roots(const Harmonic2& h) {
  double co[8], so[8];
  const int m = root_directions(h, co, so);
  std::vector<double> out;
  for (int i = 0; i < m; ++i) out.push_back(wrap_angle(std::atan2(so[i], co[i])));
  std::sort(out.begin(), out.end());
  return out;
}

int root_directions(const Harmonic& h, double* co, double* so) {
  const double a2 = h.cc * h.cc + h.cs * h.cs;
  if (a2 == 0.0) return 0;
  const double amp = std::sqrt(a2);
  const double ratio = -h.c0 / amp;  // cos(theta - phi)
  if (ratio > 1.0 || ratio < -1.0) return 0;
  const double cp = h.cc / amp, sp = h.cs / amp;  // (cos phi, sin phi)
  const double w = std::sqrt(std::max(0.0, 1.0 - ratio * ratio));  // |sin(theta - phi)|
  co[0] = cp * ratio + sp * w, so[0] = sp * ratio - cp * w;         // theta = phi - acos(ratio)
  if (w == 0.0) return 1;
  co[1] = cp * ratio - sp * w, so[1] = sp * ratio + cp * w;         // theta = phi + acos(ratio)
  return 2;
}

int root_directions(const Harmonic2& h, double* co, double* so) {
  const double scale = std::max({std::abs(h.c0), std::abs(h.c1), std::abs(h.s1), std::abs(h.c2), std::abs(h.s2)});
  if (scale == 0.0) return 0;
  constexpr double r = 0.70710678118654752440;
  static const double kCos[4] = {1, r, 0, -r}, kSin[4] = {0, r, 1, r};
  static const double kCos2[4] = {1, 0, -1, 0}, kSin2[4] = {0, 1, 0, -1};
  int sh = 0;
  double best = -1.0;
  for (int k = 0; k < 4; ++k) {
    const double v = std::abs(h.c0 - h.c1 * kCos[k] - h.s1 * kSin[k] + h.c2 * kCos2[k] + h.s2 * kSin2[k]);
    if (v > best) best = v, sh = k;
  }
  const double cp = kCos[sh], sp = kSin[sh], c2p = kCos2[sh], s2p = kSin2[sh];
  const double C1 = h.c1 * cp + h.s1 * sp, S1 = h.s1 * cp - h.c1 * sp;
  const double C2 = h.c2 * c2p + h.s2 * s2p, S2 = h.s2 * c2p - h.c2 * s2p;
  const double quartic[5] = {h.c0 + C1 + C2, 2 * S1 + 4 * S2, 2 * h.c0 - 6 * C2, 2 * S1 - 4 * S2, h.c0 - C1 + C2};
  double ts[8];
  const int m = real_roots(quartic, 5, ts);
  for (int i = 0; i < m; ++i) {
    const double t = ts[i], d = 1 + t * t;
    const double cpsi = (1 - t * t) / d, spsi = 2 * t / d;  // psi = 2 atan(t), theta = phi + psi
    co[i] = cp * cpsi - sp * spsi;
    so[i] = sp * cpsi + cp * spsi;
  }
  return m;
}

std::vector<double> extremum_zero_deltas(const LinearHarmonic& h) {
  double out[2];
  const int m = extremum_zero_deltas(h, out);
  return std::vector<double>(out, out + m);
}

int extremum_zero_deltas(const LinearHarmonic& h, double* out) {
  const Harmonic& a = h.a;
  const Harmonic& b = h.b;
  const double q2 = b.cc * b.cc + b.cs * b.cs - b.c0 * b.c0;
  const double q1 = 2 * (a.cc * b.cc + a.cs * b.cs - a.c0 * b.c0);
  const double q0 = a.cc * a.cc + a.cs * a.cs - a.c0 * a.c0;
  const double q[3] = {q0, q1, q2};
  return real_roots(q, 3, out);
}

bool Arc::contains(double theta) const {
  switch (kind) {
    case Kind::Empty: return false;
    case Kind::Full: return true;
    default: return std::abs(wrap_angle(theta - centre)) <= half_width;
  }
}

Arc nonnegative_arc(const Harmonic& h) {
  Arc arc;
  const double amp = h.amplitude();
  if (h.c0 >= amp) {
    arc.kind = Arc::Kind::Full;
    arc.half_width = kPi;
    return arc;
  }
  if (h.c0 < -amp) return arc;  // empty
  arc.centre = std::atan2(h.cs, h.cc);
  arc.half_width = std::acos(std::clamp(-h.c0 / amp, -1.0, 1.0));
  arc.kind = arc.half_width == 0.0 ? Arc::Kind::Point : Arc::Kind::Proper;
  return arc;
}

double min_on_arc(const Harmonic& h, const Arc& arc, double* argmin) {
  double best_theta = arc.centre;
  double best = 0.0;
  switch (arc.kind) {
    case Arc::Kind::Empty:
    case Arc::Kind::Point:
      best = h(arc.centre);
      break;
    case Arc::Kind::Full:
      best_theta = h.argmin();
      best = h.min_value();
      break;
    case Arc::Kind::Proper: {
      const double lo = arc.lo(), hi = arc.hi();
      const double vlo = h(lo), vhi = h(hi);
      best = vlo;
      best_theta = lo;
      if (vhi < best) {
        best = vhi;
        best_theta = hi;
      }
      if (h.amplitude() > 0.0) {
        const double m = h.argmin();
        if (arc.contains(m)) {
          const double vm = h.min_value();
          if (vm < best) {
            best = vm;
            best_theta = m;
          }
        }
      }
      break;
    }
  }
  if (argmin) *argmin = wrap_angle(best_theta);
  return best;
}

}  // namespace ics::kernel
