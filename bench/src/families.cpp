// The instance families of `ics bench` (see families.hpp).
#include "ics/bench/families.hpp"

#include <algorithm>
#include <cmath>

#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/number.hpp"
#include "ics/kernel/cage.hpp"
#include "ics/kernel/max_ics.hpp"

namespace ics::bench {
namespace k = ics::kernel;
namespace ce = ics::certify;
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::string txt(double v) { return io::format_double(v); }

/// base + coeff * 10^-e written exactly as a decimal (base: a short decimal; |coeff| < 100).
std::string exact_sum(const std::string& base, int coeff, int e) {
  // Work in units of 10^-(e + 2): base has at most 2 decimals, coeff at most 2 digits.
  const size_t dot = base.find('.');
  const std::string ip = base.substr(0, dot), fp = dot == std::string::npos ? "" : base.substr(dot + 1);
  const int total = e + 2;
  std::string units = ip + fp + std::string(total - fp.size(), '0');  // base * 10^total
  // Add coeff * 100 units (coeff * 10^-e); the families use e <= 21, well inside 128 bits.
  const long long add = static_cast<long long>(coeff) * 100;
  bool neg_result = false;
  __int128 v = 0;
  for (char ch : units) v = v * 10 + (ch - '0');
  v += add;
  if (v < 0) neg_result = true, v = -v;
  std::string out;
  while (v > 0) out.insert(out.begin(), static_cast<char>('0' + static_cast<int>(v % 10))), v /= 10;
  while (static_cast<int>(out.size()) <= total) out.insert(out.begin(), '0');
  out.insert(out.end() - total, '.');
  return (neg_result ? "-" : "") + out;
}
io::Number num(double v) { return {txt(v), v}; }


io::SceneSpec spec_of(const k::Scene& s) { return io::from_kernel(s); }
io::SceneSpec spec_of(const Instance& in) { return in.exact ? *in.exact : io::from_kernel(in.scene); }

/// Random convex n-gon, an immobilizing grasp (feet of the perpendiculars from an interior
/// point), loosened by 1e-9 of the diameter so that the written decimals are exactly caged.
bool random_instance(std::mt19937& rng, int n, Instance& out) {
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> ang(n);
  for (auto& a : ang) a = 2 * kPi * U(rng);
  std::sort(ang.begin(), ang.end());
  for (int i = 0; i < n; ++i) {
    const double gap = (i + 1 < n ? ang[i + 1] : ang[0] + 2 * kPi) - ang[i];
    if (gap < 0.6 / n || gap > 0.9 * kPi) return false;
  }
  const double sx = 0.6 + U(rng), sy = 0.6 + U(rng);
  k::Scene s;
  for (double a : ang) s.polygon.emplace_back(sx * std::cos(a), sy * std::sin(a));
  if (k::validate_polygon(s.polygon)) return false;
  s.disc_radius = U(rng) < 0.5 ? 0.0 : 0.03;
  s.object_pose = {0, 0, 0};
  std::array<int, 3> e{static_cast<int>(rng() % n), static_cast<int>(rng() % n), static_cast<int>(rng() % n)};
  if (e[0] == e[1] || e[1] == e[2] || e[0] == e[2]) return false;
  const k::Vec2 x(0.3 * (U(rng) - 0.5), 0.3 * (U(rng) - 0.5));
  s.contact_edges = e;
  for (int i = 0; i < 3; ++i) {
    const k::Vec2 a = s.polygon[e[i]], b = s.polygon[(e[i] + 1) % n];
    const double t = (x - a).dot(b - a) / (b - a).squaredNorm();
    if (t < 0.05 || t > 0.95) return false;
    s.discs[i] = a + t * (b - a) - (s.disc_radius + 1e-9 * 2) * k::inward_normal(s.polygon, e[i]);
  }
  if (!k::make_cage_frame(s)) return false;
  out.scene = io::to_kernel(spec_of(s));  // exactly the decimals that will be written
  out.k = static_cast<int>(rng() % 3);
  const k::Vec2 outward = -k::inward_normal(s.polygon, e[out.k]);
  out.dir = k::rotate(1.2 * (U(rng) - 0.5), outward);
  return k::max_ics(out.scene, out.k, out.dir).status == k::MaxIcsStatus::Ok;
}

/// The one-step plan moving disc k of the instance to `to` (exact decimal text).
io::PlanSpec one_step(const Instance& in, const io::Point& to) {
  io::PlanSpec p;
  p.scene = spec_of(in);
  io::StepSpec st;
  st.disc = in.k;
  st.to = to;
  p.steps.push_back(st);
  return p;
}

io::Point point_of(const k::Vec2& v) { return {num(v.x()), num(v.y())}; }

/// Floating-point verdict of one step with the given tolerance (absolute, a length).
bool fp_safe(const io::PlanSpec& p, double tol_rel) {
  const k::Scene s = io::to_kernel(p.scene);
  const auto frame = k::make_cage_frame(s);
  if (!frame) return false;
  const double tol = tol_rel * k::diameter(s.polygon);
  if (!k::check_enclosure(k::cage_family(*frame, s.discs), 0.0, tol).caged()) return false;
  const int d = p.steps[0].disc;
  const k::Vec2 to(p.steps[0].to[0].value, p.steps[0].to[1].value);
  const double len = (to - s.discs[d]).norm();
  if (len == 0) return true;
  const k::MaxIcsResult r = k::max_ics(*frame, s.discs, s.object_pose.theta, d, (to - s.discs[d]) / len, tol);
  return r.status == k::MaxIcsStatus::Ok && r.max_ics >= len;
}

/// The exact verdict of a one-step plan, by the exact path (the reference), with the filtered
/// certifier run beside it and compared.
bool exact_safe(const io::PlanSpec& p, FilterTally* tally) {
  try {
    ce::CertifyOptions exact_only;
    exact_only.exact_only = true;
    const ce::Report exact = ce::certify_plan(p, exact_only);
    const ce::Report filtered = ce::certify_plan(p);
    if (tally) {
      tally->steps += filtered.filtered_steps + filtered.exact_steps;
      tally->filtered += filtered.filtered_steps;
      tally->fallbacks += filtered.filter_fallbacks;
      if (filtered.verdict != exact.verdict) ++tally->differs;
    }
    return ce::caged(exact.verdict);
  } catch (const io::InputError&) {
    return false;  // not caged at the start: not safe
  }
}

/// A scene from exact decimal texts (polygon, discs) with r = 0 and the object at the origin.
Instance exact_instance(const std::vector<std::array<std::string, 2>>& poly, const std::array<std::array<std::string, 2>, 3>& discs,
                        int k, std::array<int, 3> edges) {
  io::SceneSpec spec;
  for (const auto& v : poly) spec.polygon.push_back({io::parse_number(v[0], "x"), io::parse_number(v[1], "y")});
  std::array<io::Point, 3> d;
  for (int i = 0; i < 3; ++i) d[i] = {io::parse_number(discs[i][0], "x"), io::parse_number(discs[i][1], "y")};
  spec.discs = d;
  spec.contact_edges = edges;
  Instance in;
  in.scene = io::to_kernel(spec);
  in.exact = spec;
  in.k = k;
  in.dir = -k::inward_normal(in.scene.polygon, k);
  return in;
}

/// Family (b): the rational triangle (0,0), (4,0), (1,3) immobilized through (4 - 4 10^-k, 1/2):
/// the contact on edge 0 lies 4 10^-k from its end; disc 1 releases.
Instance contact_near_end(int kexp) {
  // Feet of the perpendiculars, exactly: (4 - 4e-k, 0), (3.75 - 2e-k, 0.25 + 2e-k), (0.55 - 4e-(k+1), 1.65 - 12e-(k+1)).
  return exact_instance({{"0", "0"}, {"4", "0"}, {"1", "3"}},
                        {{{exact_sum("4", -4, kexp), "0"},
                          {exact_sum("3.75", -2, kexp), exact_sum("0.25", 2, kexp)},
                          {exact_sum("0.55", -4, kexp + 1), exact_sum("1.65", -12, kexp + 1)}}},
                        1);
}

/// Family (c): the quadrilateral (0,0), (4,0), (4,1), (0, 1 - 8 10^-k): edges 0 and 2 are within
/// 2 10^-k rad of anti-parallel; immobilized through (2 + 10^-k, 1/2 - 4 10^-k); disc 1 releases.
Instance near_parallel(int kexp) {
  return exact_instance({{"0", "0"}, {"4", "0"}, {"4", "1"}, {"0", exact_sum("1", -8, kexp)}},
                        {{{exact_sum("2", 1, kexp), "0"}, {"4", exact_sum("0.5", -4, kexp)}, {"2", exact_sum("1", -4, kexp)}}},
                        1);
}

/// Family (d): a critical curve nearly tangent to the contact curve. In the pentagon (0,0), (4,0),
/// V, (0.5,2), (0,2) with V = (2 - 4 10^-k, 1.5 + 3 10^-k) the contact normals meet at (2, 1.5),
/// which is disc 1's own contact on edge 1: there the crossings on edge 1 are stationary in
/// theta, so the critical curves of edge 1's end V touch the contact curve at its minimum, and
/// the contact is 5 10^-k from V. Disc 0 releases downwards.
Instance near_tangent(int kexp) {
  return exact_instance({{"0", "0"}, {"4", "0"}, {exact_sum("2", -4, kexp), exact_sum("1.5", 3, kexp)}, {"0.5", "2"}, {"0", "2"}},
                        {{{"2", "0"}, {"2", "1.5"}, {"0", "1.5"}}}, 0, {0, 1, 4});
}

/// A transformed copy of an instance: the world shifted by `shift`, everything scaled by `scale`.
Instance transformed(const Instance& in, double scale, double shift) {
  Instance t = in;
  t.exact.reset();
  for (auto& v : t.scene.polygon) v *= scale;
  for (auto& q : t.scene.discs) q = q * scale + k::Vec2(shift, shift);
  t.scene.disc_radius *= scale;
  t.scene.object_pose.x = in.scene.object_pose.x * scale + shift;
  t.scene.object_pose.y = in.scene.object_pose.y * scale + shift;
  t.scene = io::to_kernel(spec_of(t.scene));
  return t;
}

/// Family (a) at 10^-k: the step ends at MaxICS (1 + sign 10^-k); exactly, + is refuted, - is safe.
void family_a(const Instance& in, int kexp, Tally& tally, FilterTally* filter) {
  // (the step's factor is 1 +- 10^-kexp)
  const io::SceneSpec spec = spec_of(in);
  const io::Point from = (*spec.discs)[in.k];
  const k::Vec2 far = in.scene.discs[in.k] + in.dir.normalized();
  const io::Point towards = point_of(far);
  const ce::ExactMaxIcs m = ce::exact_max_ics_towards(spec, in.k, towards, 45);
  for (int sign : {1, -1}) {
    const std::string factor = std::string(sign > 0 ? "1" : "0.") + (sign > 0 ? "." : "") +
                               (sign > 0 ? std::string(kexp - 1, '0') + "1" : std::string(kexp, '9'));
    // 1 + 10^-k as "1.00..01", 1 - 10^-k as "0.99..9".
    const auto to = ce::point_at_distance(from, towards, m.value, factor, "0", 45);
    const io::PlanSpec p = one_step(in, {io::parse_number(to[0], "x"), io::parse_number(to[1], "y")});
    const bool exact = exact_safe(p, filter);
    tally.add(exact, fp_safe(p, k::kDefaultOverlapTolerance), fp_safe(p, 0.0));
    if (exact != (sign < 0)) ++tally.exact_wrong;
  }
}


}  // namespace ics::bench
