// The planning frame: exact rational conversions (GMP) and rigorous rotations (MPFR) between the
// scene's written numbers and the planner's local doubles.
#include "ics/planner/frame.hpp"

#include <gmpxx.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ics/io/error.hpp"

namespace ics::planner {
namespace {

/// The exact value of a number text: a decimal ("-1.25e-3") or a rational of two decimals.
mpq_class decimal_value(const std::string& s) {
  const io::DecimalParts d = io::decimal_parts(s);
  mpz_class m(d.digits, 10), p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(d.exponent)));
  mpq_class q = d.exponent >= 0 ? mpq_class(m * p) : mpq_class(m, p);
  q.canonicalize();
  return d.negative ? mpq_class(-q) : q;
}

mpq_class exact(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return decimal_value(text);
  mpq_class q = decimal_value(text.substr(0, slash)) / decimal_value(text.substr(slash + 1));
  q.canonicalize();
  return q;
}

mpq_class exact(double d) {
  mpq_class q(d);  // every finite double is a dyadic rational
  return q;
}

/// The text of q: a finite decimal when the denominator divides a power of ten, else "p/q".
std::string text_of(const mpq_class& q) {
  mpz_class den = q.get_den();
  long twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) den /= 2, ++twos;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) den /= 5, ++fives;
  if (den != 1) return q.get_num().get_str() + "/" + q.get_den().get_str();
  const long k = std::max(twos, fives);
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(k));
  mpz_class m = q.get_num() * p / q.get_den();
  const bool neg = m < 0;
  if (neg) m = -m;
  std::string digits = m.get_str();
  if (k > 0) {
    if (static_cast<long>(digits.size()) <= k) digits.insert(0, static_cast<size_t>(k - digits.size() + 1), '0');
    digits.insert(digits.size() - static_cast<size_t>(k), ".");
    while (digits.back() == '0') digits.pop_back();
    if (digits.back() == '.') digits.pop_back();
  }
  return (neg ? "-" : "") + digits;
}

/// Correctly rounded double of q.
double to_double(const mpq_class& q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

io::Number number(const mpq_class& q) { return io::Number{text_of(q), to_double(q)}; }

/// R(theta) c for exact theta and c, and the difference (a + R(theta) c) - b, rounded to double
/// once, at a precision that covers the magnitudes involved (MPFR).
std::array<double, 2> rotated_offset(const std::array<mpq_class, 2>& a, const mpq_class& theta,
                                     const std::array<mpq_class, 2>& c, const std::array<mpq_class, 2>& b, int sign) {
  if (theta == 0 || (c[0] == 0 && c[1] == 0))
    return {to_double(a[0] + sign * c[0] - b[0]), to_double(a[1] + sign * c[1] - b[1])};
  // Enough bits for the largest magnitude over the smallest result we care about (~2^-120 of it).
  long bits = 0;
  for (const auto* v : {&a[0], &a[1], &c[0], &c[1], &b[0], &b[1]})
    if (*v != 0) bits = std::max(bits, static_cast<long>(std::abs(std::ilogb(to_double(*v)))));
  const mpfr_prec_t prec = static_cast<mpfr_prec_t>(256 + 2 * bits);
  mpfr_t th, cs, sn, x, y, t;
  mpfr_inits2(prec, th, cs, sn, x, y, t, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(th, theta.get_mpq_t(), MPFR_RNDN);
  mpfr_sin_cos(sn, cs, th, MPFR_RNDN);
  auto set = [&](mpfr_t out, const mpq_class& q) { mpfr_set_q(out, q.get_mpq_t(), MPFR_RNDN); };
  // x = cos c0 - sin c1, y = sin c0 + cos c1
  set(t, c[0]);
  mpfr_mul(x, cs, t, MPFR_RNDN);
  mpfr_mul(y, sn, t, MPFR_RNDN);
  set(t, c[1]);
  mpfr_mul(t, t, sn, MPFR_RNDN);
  mpfr_sub(x, x, t, MPFR_RNDN);
  set(t, c[1]);
  mpfr_mul(t, t, cs, MPFR_RNDN);
  mpfr_add(y, y, t, MPFR_RNDN);
  if (sign < 0) mpfr_neg(x, x, MPFR_RNDN), mpfr_neg(y, y, MPFR_RNDN);
  const mpq_class dx = a[0] - b[0], dy = a[1] - b[1];
  set(t, dx);
  mpfr_add(x, x, t, MPFR_RNDN);
  set(t, dy);
  mpfr_add(y, y, t, MPFR_RNDN);
  const std::array<double, 2> out{mpfr_get_d(x, MPFR_RNDN), mpfr_get_d(y, MPFR_RNDN)};
  mpfr_clears(th, cs, sn, x, y, t, static_cast<mpfr_ptr>(nullptr));
  return out;
}

std::array<mpq_class, 2> exact_point(const io::Point& p) { return {exact(p[0].text), exact(p[1].text)}; }

}  // namespace

std::string exact_sum_text(const std::string& a, const std::string& b) { return text_of(exact(a) + exact(b)); }

PlanFrame PlanFrame::of_scene(const io::SceneSpec& spec) {
  if (spec.polygon.size() < 3) throw io::InputError("polygon", "needs at least 3 vertices");
  PlanFrame f;
  // Area centroid of the vertices relative to vertex 0 (exact differences, then doubles).
  const auto v0 = exact_point(spec.polygon[0]);
  std::vector<Vec2> rel;
  rel.reserve(spec.polygon.size());
  for (const auto& p : spec.polygon) {
    const auto q = exact_point(p);
    rel.emplace_back(to_double(q[0] - v0[0]), to_double(q[1] - v0[1]));
  }
  double area = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < rel.size(); ++i) {
    const Vec2& a = rel[i];
    const Vec2& b = rel[(i + 1) % rel.size()];
    const double w = a.x() * b.y() - a.y() * b.x();
    area += w, cx += (a.x() + b.x()) * w, cy += (a.y() + b.y()) * w;
  }
  Vec2 c = Vec2::Zero();
  if (area != 0 && std::isfinite(cx / (3 * area)) && std::isfinite(cy / (3 * area))) c = {cx / (3 * area), cy / (3 * area)};
  const std::array<mpq_class, 2> centre{v0[0] + exact(io::format_double(c.x())), v0[1] + exact(io::format_double(c.y()))};
  f.centre_ = {number(centre[0]), number(centre[1])};
  // Scale: the power of two nearest the diameter of the re-centred polygon.
  double diam = 0;
  std::vector<Vec2> local;
  for (const auto& p : spec.polygon) {
    const auto q = exact_point(p);
    local.emplace_back(to_double(q[0] - centre[0]), to_double(q[1] - centre[1]));
  }
  diam = kernel::diameter(local);
  if (!(diam > 0) || !std::isfinite(diam)) throw io::InputError("polygon", "has no extent (all vertices coincide)");
  f.scale_ = std::ldexp(1.0, static_cast<int>(std::lround(std::log2(diam))));
  // Origin: the world position of the centre when it is an exact decimal (pose angle 0), else
  // the decimal of the double nearest it.
  const std::array<mpq_class, 2> t0{exact(spec.object_pose[0].text), exact(spec.object_pose[1].text)};
  const mpq_class theta0 = exact(spec.object_pose[2].text);
  const std::array<mpq_class, 2> exact_origin{t0[0] + centre[0], t0[1] + centre[1]};
  if (theta0 == 0 && text_of(exact_origin[0]).find('/') == std::string::npos &&
      text_of(exact_origin[1]).find('/') == std::string::npos) {
    f.origin_ = {number(exact_origin[0]), number(exact_origin[1])};
  } else {
    const std::array<mpq_class, 2> zero{mpq_class(0), mpq_class(0)};
    const auto w = rotated_offset(t0, theta0, centre, zero, +1);
    f.origin_ = {number(exact(io::format_double(w[0]))), number(exact(io::format_double(w[1])))};
  }
  return f;
}

Vec2 PlanFrame::to_local(const io::Point& world) const {
  const mpq_class s = exact(scale_);
  return {to_double((exact(world[0].text) - exact(origin_[0].text)) / s),
          to_double((exact(world[1].text) - exact(origin_[1].text)) / s)};
}

io::Point PlanFrame::to_world(const Vec2& local) const {
  io::Point out;
  for (int c = 0; c < 2; ++c)
    out[c] = number(exact(origin_[c].text) + exact(io::format_double(scale_ * local[c])));
  return out;
}

Pose PlanFrame::pose_to_local(const std::array<io::Number, 3>& world) const {
  const std::array<mpq_class, 2> t{exact(world[0].text), exact(world[1].text)};
  const auto off = rotated_offset(t, exact(world[2].text), exact_point(centre_), exact_point(origin_), +1);
  return {off[0] / scale_, off[1] / scale_, to_double(exact(world[2].text))};
}

std::array<io::Number, 3> PlanFrame::pose_to_world(const Pose& local) const {
  const std::string theta_text = io::format_double(local.theta);
  // t = P - R(theta) centre with P = origin + scale * (x, y): the offset t - origin in MPFR.
  const std::array<mpq_class, 2> p{exact(scale_ * local.x), exact(scale_ * local.y)};
  const std::array<mpq_class, 2> zero{mpq_class(0), mpq_class(0)};
  const auto off = rotated_offset(p, exact(theta_text), exact_point(centre_), zero, -1);
  std::array<io::Number, 3> out;
  for (int c = 0; c < 2; ++c) out[c] = number(exact(origin_[c].text) + exact(io::format_double(off[c])));
  out[2] = number(exact(theta_text));
  return out;
}

kernel::Scene PlanFrame::local_scene(const io::SceneSpec& spec) const {
  kernel::Scene s;
  const auto c = exact_point(centre_);
  const mpq_class sc = exact(scale_);
  for (const auto& p : spec.polygon) {
    const auto q = exact_point(p);
    s.polygon.emplace_back(to_double((q[0] - c[0]) / sc), to_double((q[1] - c[1]) / sc));
  }
  s.disc_radius = to_double(exact(spec.disc_radius.text) / sc);
  s.object_pose = pose_to_local(spec.object_pose);
  s.contact_edges = spec.contact_edges;
  if (spec.discs) {
    for (int i = 0; i < 3; ++i) s.discs[i] = to_local((*spec.discs)[i]);
  } else if (spec.grasp_at) {
    if (auto e = kernel::validate_polygon(s.polygon)) throw io::InputError(e->field, e->message);
    for (int i = 0; i < 3; ++i)
      s.discs[i] = kernel::disc_centre_on_edge(s.polygon, s.contact_edges[i], (*spec.grasp_at)[i].value, s.disc_radius,
                                               s.object_pose);
  }
  return s;
}

kernel::Scene PlanFrame::in_scene_units(const kernel::Scene& local) const {
  kernel::Scene s = local;
  for (Vec2& v : s.polygon) v *= scale_;
  for (Vec2& q : s.discs) q *= scale_;
  s.disc_radius *= scale_;
  s.object_pose.x *= scale_, s.object_pose.y *= scale_;
  return s;
}

kernel::Scene checked_local_scene(const io::SceneSpec& spec, const PlanFrame& frame, double relative_tolerance) {
  const kernel::Scene s = frame.local_scene(spec);
  // Validated in the scene's units, so that an overlap is reported in them, not the frame's.
  if (auto e = kernel::validate_scene(frame.in_scene_units(s), relative_tolerance))
    throw io::InputError(e->field, e->message);
  return s;
}

}  // namespace ics::planner
