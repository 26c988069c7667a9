// `ics bench`: floating point against exact arithmetic (speed, agreement on random and
// near-degenerate families) and the analytic cage against OMPL's escape search, in one process.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "commands.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/planner/manipulation.hpp"
#include "ompl_peer.hpp"
#include "ics/figures/svg.hpp"

namespace ics::apps {
using namespace ics::figures;
namespace k = ics::kernel;
namespace ce = ics::certify;
using json = nlohmann::ordered_json;

namespace {
constexpr double kPi = 3.14159265358979323846;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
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

/// A benchmark instance: a scene written with 17-digit decimals (its exact values are those
/// decimals) and one release step of disc k along unit direction dir.
struct Instance {
  k::Scene scene;  ///< the doubles of the written decimals
  int k = 0;
  k::Vec2 dir;
  std::optional<io::SceneSpec> exact;  ///< the exact texts, when they are not 17-digit doubles
};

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

/// How the filtered certifier did against the exact-only one over a run: steps the filter
/// decided, steps it handed on, and verdicts that differed (each one a bug).
struct FilterTally {
  int steps = 0, filtered = 0, fallbacks = 0, differs = 0;
  json to_json() const {
    return {{"caged_steps", steps}, {"filtered", filtered}, {"fallbacks", fallbacks},
            {"fallback_rate", steps ? double(fallbacks) / steps : 0.0}, {"filtered_vs_exact_only_differs", differs}};
  }
};
FilterTally* g_filter = nullptr;  ///< where exact_safe counts (set per section)
int g_filter_differs = 0;

/// The exact verdict of a one-step plan, by the exact path (the reference), with the filtered
/// certifier run beside it and compared.
bool exact_safe(const io::PlanSpec& p) {
  try {
    ce::CertifyOptions exact_only;
    exact_only.exact_only = true;
    const ce::Report exact = ce::certify_plan(p, exact_only);
    const ce::Report filtered = ce::certify_plan(p);
    if (g_filter) {
      g_filter->steps += filtered.filtered_steps + filtered.exact_steps;
      g_filter->filtered += filtered.filtered_steps;
      g_filter->fallbacks += filtered.filter_fallbacks;
      if (filtered.verdict != exact.verdict) ++g_filter->differs, ++g_filter_differs;
    }
    return exact.verdict != ce::Verdict::Refuted;
  } catch (const io::InputError&) {
    return false;  // not caged at the start: not safe
  }
}

struct Tally {
  int n = 0, differs_tol = 0, differs_zero = 0, false_safe = 0, exact_wrong = 0;
  void add(bool exact, bool fp_tol, bool fp_zero) {
    ++n;
    differs_tol += fp_tol != exact;
    differs_zero += fp_zero != exact;
    false_safe += (fp_tol && !exact) || (fp_zero && !exact);
  }
  json to_json() const {
    return {{"instances", n}, {"fp_disagreements_with_tolerance", differs_tol}, {"fp_disagreements_zero_tolerance", differs_zero},
            {"fp_false_safe", false_safe}, {"exact_wrong_by_construction", exact_wrong}};
  }
};

/// A scene from exact decimal texts (polygon, discs) with r = 0 and the object at the origin.
Instance exact_instance(const std::vector<std::array<std::string, 2>>& poly, const std::array<std::array<std::string, 2>, 3>& discs,
                        int k, std::array<int, 3> edges = {0, 1, 2}) {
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
void family_a(const Instance& in, int kexp, Tally& tally) {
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
    const bool exact = exact_safe(p);
    tally.add(exact, fp_safe(p, k::kDefaultOverlapTolerance), fp_safe(p, 0.0));
    if (exact != (sign < 0)) ++tally.exact_wrong;
  }
}

std::string plot_svg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                     const std::map<std::string, std::vector<std::pair<double, double>>>& series, bool logy) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& [name, pts] : series)
    for (const auto& [x, y] : pts) {
      const double yy = logy ? std::log10(std::max(y, 1e-9)) : y;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, yy), y1 = std::max(y1, yy);
    }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.08 * (y1 - y0);
  size_t longest = 0;
  for (const auto& [name, pts] : series) longest = std::max(longest, name.size());
  const double legend_width = 60 + 6.5 * static_cast<double>(longest);  // 11 px text, and the line
  Svg svg(700 + legend_width, 460, x0, x1, y0 - pad, y1 + pad, 70, legend_width);
  const char* colours[] = {"#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
  const char* dashes[] = {"", ";stroke-dasharray:6,3", ";stroke-dasharray:2,2", ";stroke-dasharray:8,2,2,2"};
  std::vector<Svg::LegendEntry> legend;
  int c = 0;
  svg.begin_clip();
  for (const auto& [name, pts] : series) {
    std::vector<std::pair<double, double>> p;
    for (const auto& [x, y] : pts) p.emplace_back(x, logy ? std::log10(std::max(y, 1e-9)) : y);
    // Colour and dash both differ between neighbours, so lines on top of each other stay apart.
    const std::string col = colours[c % 7], style = "stroke:" + col + ";stroke-width:2" + dashes[c % 4];
    svg.polyline(p, style);
    for (const auto& q : p) svg.dot(q.first, q.second, 3 + (c % 3), "fill:none;stroke:" + col);
    legend.push_back({style, name});
    ++c;
  }
  svg.end_clip();
  svg.legend(legend);
  svg.axes(xlabel, logy ? "log10 " + ylabel : ylabel);
  svg.text_px(80, 16, title, "font-size:14px");
  return svg.str();
}

/// One panel per series, on common axes (the same x and y ranges), three to a row.
std::string small_multiples_svg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                                const std::map<std::string, std::vector<std::pair<double, double>>>& series) {
  double x0 = INFINITY, x1 = -INFINITY, y1 = 0;
  for (const auto& [name, pts] : series)
    for (const auto& [x, y] : pts) x0 = std::min(x0, x), x1 = std::max(x1, x), y1 = std::max(y1, y);
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > 0)) y1 = 1;
  const double pw = 390, ph = 250;
  const int cols = 3, rows = (static_cast<int>(series.size()) + cols - 1) / cols;
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cols * pw << "\" height=\"" << rows * ph + 36
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"22\" style=\"font-family:sans-serif;font-size:14px\">" << title << "</text>\n";
  int p = 0;
  for (const auto& [name, pts] : series) {
    Svg svg(pw, ph, x0, x1, -0.05 * y1, 1.08 * y1, 48);
    std::vector<std::pair<double, double>> line(pts.begin(), pts.end());
    svg.begin_clip();
    svg.polyline(line, "stroke:#1f77b4;stroke-width:2");
    for (const auto& q : line) svg.dot(q.first, q.second, 3, "fill:#1f77b4");
    svg.end_clip();
    svg.axes(xlabel, ylabel);
    svg.text_px(12, 30, name, "font-size:11px;font-weight:bold");
    out << svg.embedded((p % cols) * pw, 36 + (p / cols) * ph);
    ++p;
  }
  out << "</svg>\n";
  return out.str();
}

int run_bench(bool quick, bool as_json, const std::string& out_dir) {
  const auto t_start = Clock::now();
  std::mt19937 rng(20261212);
  std::vector<Instance> pool;
  while (pool.size() < (quick ? 60u : 300u)) {
    Instance in;
    if (random_instance(rng, 3 + static_cast<int>(pool.size() % 10), in)) pool.push_back(in);
  }
  json j;
  // 1. Speed.
  std::vector<double> fp_ns, exact_ms, fp_step_us, exact_step_ms, filtered_step_us;
  ce::CertifyOptions exact_only;
  exact_only.exact_only = true;
  for (size_t i = 0; i < pool.size(); ++i) {
    const Instance& in = pool[i];
    auto t = Clock::now();
    const int reps = 200;
    double sink = 0;
    for (int r = 0; r < reps; ++r) sink += k::max_ics(in.scene, in.k, in.dir).max_ics;
    fp_ns.push_back(1e9 * since(t) / reps);
    const double m = sink / reps;
    const io::PlanSpec p = one_step(in, point_of(in.scene.discs[in.k] + 0.5 * m * in.dir.normalized()));
    t = Clock::now();
    for (int r = 0; r < reps; ++r) sink += fp_safe(p, 1e-9);
    fp_step_us.push_back(1e6 * since(t) / reps);
    t = Clock::now();
    for (int r = 0; r < 20; ++r) (void)ce::certify_plan(p);
    filtered_step_us.push_back(1e6 * since(t) / 20);
    if (i < (quick ? 20u : 60u)) {
      t = Clock::now();
      (void)ce::certify_plan(p, exact_only);
      exact_step_ms.push_back(1e3 * since(t));
      t = Clock::now();
      (void)ce::exact_max_ics_towards(spec_of(in), in.k, point_of(in.scene.discs[in.k] + in.dir.normalized()), 30);
      exact_ms.push_back(1e3 * since(t));
    }
  }
  j["fp_maxics_ns_median"] = median(fp_ns);
  j["exact_maxics_ms_median"] = median(exact_ms);
  j["fp_step_us_median"] = median(fp_step_us);
  j["exact_step_ms_median"] = median(exact_step_ms);
  j["exact_over_fp_ratio"] = median(exact_step_ms) * 1e3 / median(fp_step_us);
  j["filtered_step_us_median"] = median(filtered_step_us);
  j["filtered_over_fp_ratio"] = median(filtered_step_us) / median(fp_step_us);
  // Growth with the polygon's size and with the number of plan steps.
  json growth = json::array();
  std::map<std::string, std::vector<std::pair<double, double>>> size_series;
  for (int n : {3, 4, 8, 16, 32, 64}) {
    std::vector<double> f, e;
    for (int c = 0; c < (quick ? 3 : 8);) {
      Instance in;
      if (!random_instance(rng, n, in)) continue;
      ++c;
      auto t = Clock::now();
      for (int r = 0; r < 100; ++r) (void)k::max_ics(in.scene, in.k, in.dir);
      f.push_back(1e9 * since(t) / 100);
      const double m = k::max_ics(in.scene, in.k, in.dir).max_ics;
      t = Clock::now();
      (void)ce::certify_plan(one_step(in, point_of(in.scene.discs[in.k] + 0.5 * m * in.dir.normalized())), exact_only);
      e.push_back(1e3 * since(t));
    }
    growth.push_back({{"vertices", n}, {"fp_maxics_ns", median(f)}, {"exact_step_ms", median(e)}});
    size_series["floating-point MaxICS"].push_back({double(n), median(f) / 1e3});
    size_series["exact step (exact-only)"].push_back({double(n), 1e3 * median(e)});
  }
  j["growth_with_vertices"] = growth;
  json steps_growth = json::array();
  {
    const planner::PlanResult pr = planner::plan_manipulation(planner::paper_demo_scene(0.05), planner::paper_demo_goal(), {});
    const io::PlanSpec full = io::parse_plan(io::parse_json(io::plan_to_json(planner::to_plan_spec(pr.plan))));
    for (size_t n : {5u, 10u, 20u, 37u}) {
      io::PlanSpec p = full;
      p.steps.resize(std::min(n, p.steps.size()));
      auto t = Clock::now();
      (void)ce::certify_plan(p, exact_only);
      const double exact = 1e3 * since(t);
      t = Clock::now();
      (void)ce::certify_plan(p);
      const double filtered = 1e3 * since(t);
      t = Clock::now();
      (void)fp_plan_verdict(p);
      steps_growth.push_back(
          {{"steps", p.steps.size()}, {"exact_ms", exact}, {"filtered_ms", filtered}, {"fp_ms", 1e3 * since(t)}});
    }
  }
  j["growth_with_steps"] = steps_growth;
  // 2. Agreement on random instances: steps ending within +-2% of the floating-point MaxICS.
  Tally random_tally;
  FilterTally random_filter;
  g_filter = &random_filter;
  const int random_n = quick ? 400 : 10000;
  std::uniform_real_distribution<double> E(-0.02, 0.02);
  for (int i = 0; i < random_n; ++i) {
    const Instance& in = pool[i % pool.size()];
    const double m = k::max_ics(in.scene, in.k, in.dir).max_ics;
    const io::PlanSpec p = one_step(in, point_of(in.scene.discs[in.k] + m * (1 + E(rng)) * in.dir.normalized()));
    random_tally.add(exact_safe(p), fp_safe(p, k::kDefaultOverlapTolerance), fp_safe(p, 0.0));
  }
  j["instances"] = random_tally.n;
  j["random"] = random_tally.to_json();
  j["random"]["filter"] = random_filter.to_json();
  // Near-degenerate families, for k = 3 .. 20.
  json families = json::object();
  std::map<std::string, std::vector<std::pair<double, double>>> rate_series;
  const int per_k = quick ? 2 : 8;
  // step_exp > 0: the step ends at MaxICS (1 +- 10^-step_exp) whatever k is (the geometry
  // carries the degeneracy); 0: at MaxICS (1 +- 10^-k).
  auto run_family = [&](const std::string& name, const std::function<Instance(const Instance&, int)>& make,
                        int step_exp, int copies) {
    json rows = json::array();
    for (int kexp = 3; kexp <= 20; kexp += quick ? 3 : 1) {
      Tally t;
      FilterTally ft;
      g_filter = &ft;
      int skipped = 0;
      std::string why;
      for (int c = 0; c < copies; ++c) {
        try {
          family_a(make(pool[(c * 7 + kexp) % pool.size()], kexp), step_exp > 0 ? step_exp : kexp, t);
        } catch (const io::InputError& e) {
          ++skipped;  // the exact MaxICS is undefined there (reported, not hidden)
          why = e.what();
        }
      }
      json row = t.to_json();
      row["filter"] = ft.to_json();
      if (skipped) row["skipped"] = skipped, row["skip_reason"] = why;
      row["k"] = kexp;
      rows.push_back(row);
      rate_series[name].push_back({double(kexp), t.n ? double(t.differs_tol) / t.n : 0.0});
    }
    families[name] = rows;
  };
  run_family("a: MaxICS x (1 +- 10^-k)", [](const Instance& in, int) { return in; }, 0, per_k);
  run_family("b: contact 4 10^-k from an edge end", [](const Instance&, int kexp) { return contact_near_end(kexp); }, 3, 1);
  run_family("c: edges 2 10^-k from anti-parallel", [](const Instance&, int kexp) { return near_parallel(kexp); }, 3, 1);
  run_family("d: critical curve 10^-k from tangent to the contact curve", [](const Instance&, int kexp) { return near_tangent(kexp); }, 3, 1);
  run_family("e1: shifted by 1e6", [](const Instance& in, int) { return transformed(in, 1.0, 1e6); }, 0, per_k);
  run_family("e2: scaled by 1e-6", [](const Instance& in, int) { return transformed(in, 1e-6, 0.0); }, 0, per_k);
  j["families"] = families;
  j["families_not_built"] = json::array();
  int disagreements = random_tally.differs_tol, false_safe = random_tally.false_safe;
  for (const auto& [name, rows] : families.items())
    for (const auto& r : rows) {
      disagreements += r["fp_disagreements_with_tolerance"].get<int>();
      false_safe += r["fp_false_safe"].get<int>();
    }
  g_filter = nullptr;
  j["fp_disagreements"] = disagreements;
  j["filter_disagreements"] = g_filter_differs;
  j["fp_false_safe"] = false_safe;
  // 3. Peer: OMPL escape search on the paper's grasp (r = 0.02) opened along each disc's normal.
  ompl_seed(7);
  std::vector<double> decide_ms, rel_err, estimate_s;
  const double limit = quick ? 0.1 : 0.5;
  for (int d = 0; d < (quick ? 1 : 3); ++d) {
    k::Scene base = k::paper_triangle_scene(0.02);
    // Loosened by 1e-9 so that the written decimals are exactly caged (not overlapping by 1e-17).
    for (int i = 0; i < 3; ++i) base.discs[i] -= 1e-9 * k::inward_normal(base.polygon, i);
    base = io::to_kernel(io::from_kernel(base));
    const k::Vec2 out = -k::inward_normal(base.polygon, d);
    const io::SceneSpec spec = io::from_kernel(base);
    const double exact = std::stod(ce::exact_max_ics(spec, d, num(out.x()), num(out.y()), 20).value);
    auto opened = [&](double delta) {
      k::Scene s = base;
      s.discs[d] += delta * out;
      return s;
    };
    for (double f : {0.7, 1.3}) decide_ms.push_back(1e3 * ompl_escape(opened(f * exact), limit).seconds);
    const auto t = Clock::now();
    double lo = 0.0, hi = 2.0 * exact;
    for (int it = 0; it < (quick ? 5 : 8); ++it) {
      const double mid = 0.5 * (lo + hi);
      (ompl_escape(opened(mid), limit).escaped ? hi : lo) = mid;
    }
    estimate_s.push_back(since(t));
    rel_err.push_back(std::abs(0.5 * (lo + hi) - exact) / exact);
  }
  j["peer"] = {{"ompl_decide_ms_median", median(decide_ms)},
               {"ompl_maxics_rel_error_median", median(rel_err)},
               {"ompl_maxics_seconds_median", median(estimate_s)},
               {"time_limit_s", limit},
               {"planner", "RRTConnect in SE(2), OMPL 1.5"},
               {"decide_over_fp_maxics_ratio", median(decide_ms) * 1e6 / median(fp_ns)}};
  j["seconds"] = since(t_start);
  j["quick"] = quick;
  if (!out_dir.empty()) {
    Outputs files(true, {});  // checked with the user's --force before the run
    files.add(out_dir + "/time-vs-vertices.svg",
              plot_svg("Time against polygon size", "vertices", "time (us)", size_series, true));
    files.add(out_dir + "/disagreement-vs-k.svg",
              small_multiples_svg("Floating point (tolerance 1e-9) disagreeing with exact: one panel per family",
                                  "k (step or geometry 10^-k from the event)", "rate", rate_series));
    std::ostringstream md;
    md << "# ics bench results\n\n" << (quick ? "Quick run" : "Full run") << ", " << j["seconds"].get<double>()
       << " s.\n\n| quantity | median |\n|---|---|\n"
       << "| floating-point MaxICS | " << j["fp_maxics_ns_median"].get<double>() << " ns |\n"
       << "| exact MaxICS, 30 digits | " << j["exact_maxics_ms_median"].get<double>() << " ms |\n"
       << "| floating-point step check | " << j["fp_step_us_median"].get<double>() << " us |\n"
       << "| exact step certification | " << j["exact_step_ms_median"].get<double>() << " ms |\n"
       << "| exact / fp (step) | " << j["exact_over_fp_ratio"].get<double>() << " |\n"
       << "| filtered step certification | " << j["filtered_step_us_median"].get<double>() << " us |\n"
       << "| filtered / fp (step) | " << j["filtered_over_fp_ratio"].get<double>() << " |\n"
       << "| OMPL decide one configuration | " << j["peer"]["ompl_decide_ms_median"].get<double>() << " ms |\n"
       << "| OMPL MaxICS by bisection: relative error | " << j["peer"]["ompl_maxics_rel_error_median"].get<double>() << " |\n\n"
       << "Random steps within 2% of MaxICS: " << random_tally.n << " instances, " << random_tally.differs_tol
       << " disagreements (tolerance 1e-9), " << random_tally.differs_zero << " (zero tolerance), "
       << random_tally.false_safe << " called safe by floating point but refuted exactly; the interval filter "
       << "decided " << random_filter.filtered << " of " << random_filter.steps << " caged steps ("
       << random_filter.fallbacks << " fallbacks to the exact path).\n\n"
       << "| family | k | instances | fp differs (tol) | fp differs (0) | fp false safe | exact wrong | filter fallbacks |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, rows] : families.items())
      for (const auto& r : rows)
        md << "| " << name << " | " << r["k"] << " | " << r["instances"] << " | " << r["fp_disagreements_with_tolerance"]
           << " | " << r["fp_disagreements_zero_tolerance"] << " | " << r["fp_false_safe"] << " | "
           << r["exact_wrong_by_construction"] << " | " << r["filter"]["fallbacks"] << " of "
           << r["filter"]["caged_steps"] << " |\n";
    md << "\n![time](time-vs-vertices.svg)\n\n![disagreement](disagreement-vs-k.svg)\n";
    files.add(out_dir + "/benchmarks.md", md.str());
    files.add(out_dir + "/bench.json", j.dump(2) + "\n");
    files.write();
  }
  if (as_json) {
    print_json(j);
  } else {
    std::printf("fp MaxICS %.0f ns, exact MaxICS %.2f ms, fp step %.2f us, exact step %.2f ms (ratio %.0f)\n",
                j["fp_maxics_ns_median"].get<double>(), j["exact_maxics_ms_median"].get<double>(),
                j["fp_step_us_median"].get<double>(), j["exact_step_ms_median"].get<double>(),
                j["exact_over_fp_ratio"].get<double>());
    std::printf("agreement: %d random instances; %d fp disagreements in all, %d fp false safe\n", random_tally.n,
                disagreements, false_safe);
    std::printf("peer (OMPL RRTConnect): decide %.1f ms, MaxICS relative error %.3g\n",
                j["peer"]["ompl_decide_ms_median"].get<double>(), j["peer"]["ompl_maxics_rel_error_median"].get<double>());
    std::printf("filter: step %.1f us (%.1f x fp); random steps: %d fallbacks of %d caged steps\n",
                j["filtered_step_us_median"].get<double>(), j["filtered_over_fp_ratio"].get<double>(),
                random_filter.fallbacks, random_filter.steps);
  }
  if (g_filter_differs > 0) {
    std::fprintf(stderr, "ics: internal error: the filtered certifier and --exact-only differ on %d instance(s)\n",
                 g_filter_differs);
    return 4;
  }
  return 0;
}
}  // namespace

void add_bench_command(CLI::App& app, std::function<int()>& action) {
  struct Opts {
    bool quick = false, json = false, force = false;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  auto* b = app.add_subcommand("bench", "floating point against exact, and the analytic cage against OMPL escape search");
  b->add_flag("--quick", o->quick, "a shorter run (under a minute)");
  b->add_flag("--json", o->json, "print one JSON object");
  b->add_option("--out", o->out, "write benchmarks.md, bench.json and SVG plots into this folder");
  b->add_flag("--force", o->force, "replace those files when they exist");
  b->callback([o, &action] {
    action = [o] {
      if (!o->out.empty()) {  // before the run, not after it
        Outputs files(o->force, {});
        for (const char* f : {"/time-vs-vertices.svg", "/disagreement-vs-k.svg", "/benchmarks.md", "/bench.json"})
          files.add(o->out + f, "");
        files.check();
      }
      return run_bench(o->quick, o->json, o->out);
    };
  });
}

}  // namespace ics::apps
